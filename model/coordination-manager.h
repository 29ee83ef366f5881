/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#ifndef INTENT_SHARING_COORDINATION_MANAGER_H
#define INTENT_SHARING_COORDINATION_MANAGER_H

#include "coordination-record.h"
#include "coordination-transport.h"
#include "lane-change-trigger.h"
#include "predicted-scene.h"
#include "traffic-state.h"
#include "traffic-stepper.h"
#include "trajectory-predictor.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ns3
{

/**
 * \brief The coordination logic of all vehicles: periodic trigger checks, negotiation through
 * a transport, execution on the traffic state, outcomes.
 *
 * Plain C++ driven by one call after every traffic step (AfterStep): it observes the world,
 * ends the coordinations whose outcome is known, then, when a check is due, runs a cheap
 * pre-filter, the predictor and the trigger for every vehicle. Agreed coordinations act on the
 * traffic through its control hooks: the RV gets the decelerate-then-hold profile, the HV a
 * directed lane change. Data flows one way: state -> predictor -> trigger -> session -> state.
 */
class CoordinationManager
{
  public:
    /// Settings.
    struct Config
    {
        double checkInterval = 0.1;      //!< time between two checks of a vehicle [s]
        double horizon = 6.0;            //!< prediction horizon [s] (>= trigger window)
        double separation = 500.0;       //!< no trigger this close to an active HV [m]
        double timeoutMargin = 3.0;      //!< execution timeout after the completion estimate [s]
        double negotiationTimeout = 1.0; //!< no Response within this: unsuccessful [s]
        bool prefilter = true;           //!< skip vehicles that cannot trigger (cheap test)
        double prefilterRange = 150.0;   //!< target-lane follower at most this far behind [m]
        double prefilterMargin = 0.3;    //!< own gain may be this far below a_th now [m/s^2]
    };

    /// Counters of the checks (for calibration and benchmarks).
    struct Counters
    {
        uint64_t checks = 0;      //!< vehicle checks due
        uint64_t predictions = 0; //!< checks that passed the pre-filter
        uint64_t triggers = 0;    //!< checks that fired
    };

    /**
     * \param predictor where the trajectories come from
     * \param trigger trigger settings
     * \param config settings
     * \param transport how Requests and Responses travel (default: ideal)
     */
    CoordinationManager(std::unique_ptr<TrajectoryPredictor> predictor,
                        const LaneChangeTrigger::Config& trigger,
                        const Config& config,
                        std::unique_ptr<CoordinationTransport> transport = nullptr);

    /**
     * \brief To be called after every traffic step.
     * \param world the traffic state (the manager imposes and releases profiles in it)
     * \param stepper the traffic's stepper
     */
    void AfterStep(TrafficState& world, const TrafficStepper& stepper);

    /**
     * \brief The RV's answer to a Request (from the transport).
     * \param id coordination id
     * \param accepted whether the RV agreed
     */
    void OnResponse(uint32_t id, bool accepted);

    /// \param id vehicle identifier \return true if it takes part in an active coordination
    bool IsBusy(uint32_t id) const;

    /// \return the active coordinations
    const std::vector<CoordinationRecord>& GetActive() const
    {
        return m_active;
    }

    /// \return the coordinations that ended during the last AfterStep
    const std::vector<CoordinationRecord>& GetEnded() const
    {
        return m_ended;
    }

    /// \return the coordinations that started during the last AfterStep
    const std::vector<CoordinationRecord>& GetStarted() const
    {
        return m_started;
    }

    /// \return the counters
    const Counters& GetCounters() const
    {
        return m_counters;
    }

    /// \return the predictor
    TrajectoryPredictor& GetPredictor()
    {
        return *m_predictor;
    }

    /// \return the trigger
    LaneChangeTrigger& GetTrigger()
    {
        return m_trigger;
    }

    /// \return the settings
    const Config& GetConfig() const
    {
        return m_config;
    }

    /// \return the last decision of the trigger (diagnostics)
    const LaneChangeTrigger::Decision& GetLastDecision() const
    {
        return m_lastDecision;
    }

  private:
    /// \brief Ends the coordinations whose outcome is known.
    void UpdateSessions(TrafficState& world, const TrafficStepper& stepper);
    /// \brief Runs the due trigger checks.
    void CheckTriggers(TrafficState& world, const TrafficStepper& stepper);
    /// \return true if vehicle i could possibly trigger now (cheap)
    bool PassesPrefilter(const TrafficState& world, const TrafficStepper& stepper, uint32_t i);
    /// \return true if i is within the separation distance of an active coordination's HV
    bool NearActive(const TrafficState& world, uint32_t i) const;
    /// \brief Ends coordination k of m_active.
    void End(TrafficState& world,
             size_t k,
             CoordinationRecord::Outcome outcome,
             CoordinationRecord::Reason reason);

    std::unique_ptr<TrajectoryPredictor> m_predictor;   //!< predictor
    std::unique_ptr<CoordinationTransport> m_transport; //!< transport
    LaneChangeTrigger m_trigger;                        //!< trigger
    Config m_config;                                    //!< settings
    PredictedScene m_scene;                             //!< scratch scene
    std::vector<CoordinationRecord> m_active;           //!< active coordinations
    std::vector<CoordinationRecord> m_ended;            //!< ended in the last step
    std::vector<CoordinationRecord> m_started;          //!< started in the last step
    std::vector<uint8_t> m_busy;                        //!< per vehicle: in a coordination
    TrafficState* m_world = nullptr;                    //!< world during AfterStep
    uint32_t m_nextId = 0;                              //!< next coordination id
    Counters m_counters;                                //!< counters
    LaneChangeTrigger::Decision m_lastDecision;         //!< last decision
};

} // namespace ns3

#endif /* INTENT_SHARING_COORDINATION_MANAGER_H */
