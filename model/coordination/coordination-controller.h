/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_COORDINATION_CONTROLLER_H
#define INTENT_SHARING_COORDINATION_CONTROLLER_H

#include "coordination-record.h"
#include "lane-change-trigger.h"
#include "shadow-counters.h"
#include "trigger-check.h"

#include "ns3/highway-traffic.h"
#include "ns3/intent-predictor.h"
#include "ns3/mscm-message.h"
#include "ns3/mscm-statistics.h"
#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/predictor-set.h"
#include "ns3/traced-callback.h"
#include "ns3/trajectory-predictor.h"

#include <array>
#include <memory>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The run-wide records and statistics of the coordinations on a highway, and the
 * settings every vehicle's predictor and trigger share: the coordination records, the message
 * counters, the trigger checks' counters (and the one TriggerCheck every vehicle runs in turn),
 * the predictors' settings (GetPredictorConfig) and the traffic's clock.
 *
 * The coordinations themselves belong to the vehicles: each vehicle's MscmApplication runs
 * its own J3186 state machines (MscmAgent) and decides from its own state, its sensors and the
 * messages it received; the MscmFleet of the equipped vehicles runs their timers, trigger
 * checks (every CheckInterval) and Intents after every traffic step and holds the predictors
 * they use. What each vehicle knows of the others is its VehiclePerception's.
 */
class CoordinationController : public Object
{
  public:
    /// The predictors.
    enum Predictor
    {
        BASELINE = 0,    //!< constant speed, nearest vehicles
        BASELINE_CA = 1, //!< constant estimated acceleration, nearest vehicles
        INTENT = 2,      //!< the traffic's own model on a dPred window (simulator's view)
        INTENT_V2X = 3,  //!< the Intents the ego received over the air
        NONE = 4,        //!< no predictor (ShadowPredictor only)
    };

    /// How often the run's trigger and the shadow's fired on the same checks.
    using ShadowCounters = ns3::ShadowCounters;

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
     * \return an empty string if the attributes are consistent, else a message naming the
     * attribute and what it must be (programs report it before anything runs)
     */
    std::string CheckConfiguration() const;

    /// \return the trigger's settings from the attributes
    LaneChangeTrigger::Config GetTriggerConfig() const;

    /**
     * \param step the traffic's time step
     * \return as CheckConfiguration(), and whether CheckInterval is a whole multiple of the
     * step (the trigger checks run after traffic steps)
     */
    std::string CheckConfiguration(Time step) const;

    /**
     * \brief Attaches to a traffic (call before the simulation starts, before the vehicles'
     * applications start). Aborts with a message if CheckConfiguration() fails.
     * \param traffic the traffic
     */
    void Install(Ptr<HighwayTraffic> traffic);

    /// \return every coordination that ended so far, in order of their end
    const std::vector<CoordinationRecord>& GetRecords() const
    {
        return m_records;
    }

    /// \return check counters
    const TriggerCheck::Counters& GetCounters() const;

    /// \return the message counters of all vehicles (since the start or the last reset)
    const MscmStatistics& GetMessageStatistics() const
    {
        return m_stats;
    }

    /// \brief Sets the message counters to zero (e.g. at the end of a warm-up), keeping the
    /// distance bins of the Intent delivery counters.
    void ResetMessageStatistics();

    /// \return the predictor
    Predictor GetPredictor() const
    {
        return m_predictor;
    }

    /**
     * \param name baseline, baseline-ca, intent or intent-v2x
     * \param predictor output
     * \return true if the name is known
     */
    static bool ParsePredictor(const std::string& name, Predictor& predictor);

    /// \param predictor a predictor \return its name (as the attributes spell it)
    static const char* PredictorName(Predictor predictor);

    /// \return the shadow predictor (NONE: no shadow)
    Predictor GetShadowPredictor() const
    {
        return m_shadow;
    }

    /**
     * \return the shadow's trigger check (null without a shadow): the same settings as the
     * run's, its own counters, evaluated on the checks the run's trigger evaluates
     */
    TriggerCheck* GetShadowCheck()
    {
        return m_shadowCheck.get();
    }

    /// \return how often the run's trigger and the shadow's agreed (zero without a shadow)
    ShadowCounters& GetShadowCounters()
    {
        return m_shadowCounters;
    }

    /// \return const access to the same
    const ShadowCounters& GetShadowCounters() const
    {
        return m_shadowCounters;
    }

    /// \return the traffic
    Ptr<HighwayTraffic> GetTraffic() const
    {
        return m_traffic;
    }

    // What the vehicles' applications use.

    /// \return the trigger check every vehicle runs in turn (its counters are the run's)
    TriggerCheck& GetTriggerCheck()
    {
        return *m_check;
    }

    /**
     * \return the settings of the run's predictors (PredictorSet, which the MscmFleet
     * builds), from the attributes and the traffic's step (after Install)
     */
    PredictorSet::Config GetPredictorConfig() const;

    /// \return the same settings for the shadow predictor (kind: the shadow's)
    PredictorSet::Config GetShadowPredictorConfig() const;

    /// \return intent-v2x: the age beyond which an Intent is not used [s]
    double GetMaxIntentAge() const
    {
        return m_maxIntentAge.GetSeconds();
    }

    /// \return the separation distance [m]
    double GetSeparation() const
    {
        return m_separation;
    }

    /// \return true if the checks the separation rule skips are evaluated (CountBlocked)
    bool GetCountBlocked() const
    {
        return m_countBlocked;
    }

    /// \param r a coordination that starts (its HV sent the first Request)
    void NotifyStarted(const CoordinationRecord& r);

    /// \param r a coordination that ended
    void NotifyEnded(const CoordinationRecord& r);

    /// \return the counters every application adds to
    MscmStatistics& GetStatistics()
    {
        return m_stats;
    }

    /**
     * \param sender sender identifier
     * \param receiver receiver identifier
     * \return the distance between them now (minimum image along the road) [m]
     */
    double Distance(uint32_t sender, uint32_t receiver) const;

  protected:
    void DoDispose() override;

  private:
    Ptr<HighwayTraffic> m_traffic;               //!< the traffic
    std::unique_ptr<TriggerCheck> m_check;       //!< shared trigger check
    std::unique_ptr<TriggerCheck> m_shadowCheck; //!< the shadow's trigger check (or null)
    ShadowCounters m_shadowCounters;             //!< agreement of the two triggers
    std::vector<CoordinationRecord> m_records;   //!< ended coordinations
    MscmStatistics m_stats;                      //!< message counters

    Predictor m_predictor;         //!< predictor
    Predictor m_shadow;            //!< shadow predictor (NONE: none)
    double m_dPred;                //!< window ahead [m]
    uint32_t m_behind;             //!< window vehicles behind per lane
    uint32_t m_historySamples;     //!< speed samples of baseline-ca
    Time m_maxIntentAge;           //!< intent-v2x: Intents older than this are ignored
    Time m_checkInterval;          //!< check cadence
    Time m_horizon;                //!< prediction horizon
    Time m_window;                 //!< trigger look-ahead
    MobilModel::Benefit m_benefit; //!< meaning of "beneficial"
    Directions m_directions;       //!< triggering directions
    double m_rvDeceleration;       //!< RV profile deceleration [m/s^2]
    Time m_rvDecelerationDuration; //!< RV profile first phase
    Time m_laneChangeDuration;     //!< completion estimate minus intended time
    Time m_persistence;            //!< TriggerPersistence (0: the study's first passage)
    double m_separation;           //!< separation between coordinations [m]
    bool m_countBlocked;           //!< attribute CountBlocked
    bool m_prefilter;              //!< cheap pre-filter
    double m_prefilterRange;       //!< pre-filter range [m]
    double m_prefilterMargin;      //!< pre-filter margin [m/s^2]
    double m_distanceBin;          //!< Intent delivery statistics: bin width [m]
    uint32_t m_distanceBins;       //!< number of bins (0: no statistics)

    // What each predictor and the trigger may know (the manual's information sets).
    TrajectoryPredictor::NeighbourSet m_neighbours; //!< baselines: neighbours known
    IntentPredictor::EdgeMotion m_windowEdge;       //!< intent: edge vehicle motion
    IntentPredictor::RearMotion m_windowRear;       //!< intent: rearmost member motion

    TracedCallback<const CoordinationRecord&> m_startedTrace; //!< coordination triggered
    TracedCallback<const CoordinationRecord&> m_endedTrace;   //!< coordination ended
};

} // namespace ns3

#endif /* INTENT_SHARING_COORDINATION_CONTROLLER_H */
