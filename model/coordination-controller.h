/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#ifndef INTENT_SHARING_COORDINATION_CONTROLLER_H
#define INTENT_SHARING_COORDINATION_CONTROLLER_H

#include "coordination-manager.h"
#include "coordination-record.h"
#include "highway-traffic.h"
#include "mscm-statistics.h"

#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/traced-callback.h"

#include <memory>
#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The lane-change coordinations of a highway, as an ns-3 object.
 *
 * Owns the CoordinationManager (predictor, trigger, sessions) with every setting an
 * attribute, runs it after each traffic step and reports coordinations through trace sources.
 * With the ideal transport (this channel) Requests and Responses arrive at once.
 */
class CoordinationController : public Object
{
  public:
    /// The predictors.
    enum Predictor
    {
        BASELINE = 0,    //!< constant speed, nearest vehicles
        BASELINE_CA = 1, //!< constant estimated acceleration, nearest vehicles
        INTENT = 2,      //!< the traffic's own model on a dPred window
    };

    /// Which lane changes may trigger.
    enum Directions
    {
        OVERTAKING = 0, //!< leftward only
        BOTH = 1,       //!< leftward and rightward
    };

    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    CoordinationController();
    ~CoordinationController() override;

    /**
     * TracedCallback signature for coordination events.
     * \param [in] record the coordination
     */
    typedef void (*RecordTracedCallback)(const CoordinationRecord& record);

    /**
     * \brief Checks the attribute values together, before Install: combinations that each
     * checker accepts alone but the coordination logic cannot run with.
     * \return an empty string if the configuration can run, else what is wrong, naming the
     * attribute and its allowed range
     */
    std::string CheckConfiguration() const;

    /**
     * \brief Attaches to a traffic (call before the simulation starts).
     * \param traffic the traffic
     */
    void Install(Ptr<HighwayTraffic> traffic);

    /// \return every coordination that ended so far, in order of their end
    const std::vector<CoordinationRecord>& GetRecords() const
    {
        return m_records;
    }

    /// \return the coordinations still active
    const std::vector<CoordinationRecord>& GetActive() const;

    /// \return the MSCM message counters of the run (all zero on the ideal channel)
    const MscmStatistics& GetMessageStatistics() const
    {
        return m_messageStatistics;
    }

    /// \return check counters
    const CoordinationManager::Counters& GetCounters() const;

    /// \return the predictor's name
    std::string GetPredictorName() const;

    /// \return the manager (for tests and benchmarks)
    CoordinationManager& GetManager()
    {
        return *m_manager;
    }

    /**
     * \param name baseline, baseline-ca or intent
     * \param predictor output
     * \return true if the name is known
     */
    static bool ParsePredictor(const std::string& name, Predictor& predictor);

  protected:
    void DoDispose() override;

  private:
    /// \brief After every traffic step.
    void OnStep(Ptr<const HighwayTraffic> traffic);

    Ptr<HighwayTraffic> m_traffic;                  //!< the traffic
    std::unique_ptr<CoordinationManager> m_manager; //!< the logic
    std::vector<CoordinationRecord> m_records;      //!< ended coordinations
    MscmStatistics m_messageStatistics;             //!< message counters of the run

    Predictor m_predictor;         //!< predictor
    double m_dPred;                //!< window ahead [m]
    uint32_t m_behind;             //!< window vehicles behind per lane
    uint32_t m_historySamples;     //!< speed samples of baseline-ca
    Time m_checkInterval;          //!< check cadence
    Time m_horizon;                //!< prediction horizon
    Time m_window;                 //!< trigger look-ahead
    MobilModel::Benefit m_benefit; //!< meaning of "beneficial"
    Directions m_directions;       //!< triggering directions
    double m_rvDeceleration;       //!< RV profile deceleration [m/s^2]
    Time m_rvDecelerationDuration; //!< RV profile first phase
    Time m_laneChangeDuration;     //!< completion estimate minus intended time
    double m_separation;           //!< separation between coordinations [m]
    Time m_timeoutMargin;          //!< execution timeout margin
    Time m_negotiationTimeout;     //!< negotiation timeout
    bool m_prefilter;              //!< cheap pre-filter
    double m_prefilterRange;       //!< pre-filter range [m]
    double m_prefilterMargin;      //!< pre-filter margin [m/s^2]

    TracedCallback<const CoordinationRecord&> m_startedTrace; //!< coordination triggered
    TracedCallback<const CoordinationRecord&> m_endedTrace;   //!< coordination ended
};

} // namespace ns3

#endif /* INTENT_SHARING_COORDINATION_CONTROLLER_H */
