/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_TRIGGER_CHECK_H
#define INTENT_SHARING_TRIGGER_CHECK_H

#include "lane-change-trigger.h"

#include "ns3/predicted-scene.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"
#include "ns3/trajectory-predictor.h"

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief One vehicle's periodic check whether to start a coordination: a cheap pre-filter,
 * then its predictor and the trigger.
 *
 * Every vehicle runs the same computation on its own knowledge (the predictor it is given
 * reads only what that vehicle may know), so one instance, with its scratch scene, serves all
 * vehicles in turn. Plain C++.
 */
class TriggerCheck
{
  public:
    /// Settings.
    struct Config
    {
        double checkInterval = 0.1;    //!< time between two checks of a vehicle [s]
        double horizon = 6.0;          //!< prediction horizon [s] (>= trigger window)
        bool prefilter = true;         //!< skip vehicles that cannot trigger (cheap test)
        double prefilterRange = 150.0; //!< target-lane follower at most this far behind [m]
        double prefilterMargin = 0.3;  //!< own gain may be this far below a_th now [m/s^2]
    };

    /// Counters of the checks (for calibration and benchmarks).
    struct Counters
    {
        uint64_t checks = 0;      //!< vehicle checks due
        uint64_t predictions = 0; //!< checks that passed the pre-filter
        uint64_t triggers = 0;    //!< checks that fired
        /// due checks skipped because a coordination was near (the separation rule)
        uint64_t separated = 0;
        /// of those, the ones that would have fired (counted only where asked: CountIfBlocked)
        uint64_t blocked = 0;
    };

    /**
     * \param trigger trigger settings
     * \param config settings
     */
    TriggerCheck(const LaneChangeTrigger::Config& trigger, const Config& config);

    /**
     * \param trigger trigger settings
     * \param config settings
     * \return an empty string if the settings are consistent, else what is wrong
     */
    static std::string Validate(const LaneChangeTrigger::Config& trigger, const Config& config);

    /**
     * \param world the traffic state
     * \param stepper the traffic's stepper
     * \return true if the vehicles check at this step (every checkInterval)
     */
    bool IsDue(const TrafficState& world, const TrafficStepper& stepper) const;

    /**
     * \param world the traffic state
     * \param i vehicle index
     * \return true if the vehicle may start a coordination at all now (not an obstacle, not
     * a frozen window vehicle, no imposed profile)
     */
    static bool IsEligible(const TrafficState& world, uint32_t i);

    /**
     * \brief Checks one vehicle (counted as a check) on what it knows.
     * \param view the vehicle's sensed view (the pre-filter reads it)
     * \param self the vehicle's index in view
     * \param stepper the traffic's stepper
     * \param predictor the vehicle's predictor
     * \param input what the predictor predicts from (the view, or the world for a
     * predictor that reads it itself)
     * \param model what the trigger assumes of the neighbours' driving model
     * \param equipped which vehicles can be asked to yield, by identifier (null: all;
     * LaneChangeTrigger::SetEquipped)
     * \return the trigger's decision (fire == false if the pre-filter rejected it)
     */
    const LaneChangeTrigger::Decision& Check(const TrafficState& view,
                                             uint32_t self,
                                             const TrafficStepper& stepper,
                                             TrajectoryPredictor& predictor,
                                             const TrafficState& input,
                                             LaneChangeTrigger::NeighbourModel model,
                                             const std::vector<uint8_t>* equipped = nullptr);

    /// \brief Counts a due check that the separation rule skipped.
    void CountSkipped()
    {
        ++m_counters.checks;
        ++m_counters.separated;
    }

    /**
     * \brief Marks the checks that follow as counterfactual (one the separation rule skipped,
     * evaluated only to be counted): Check() then leaves the counters as they were and counts
     * `blocked` if it would have fired.
     * \param on true while such a check runs
     */
    void SetCounterfactual(bool on)
    {
        m_counterfactual = on;
    }

    /**
     * \param world what the vehicle knows (its sensed view: neighbours with their class's
     * driving model, so that the pre-filter judges as the trigger does)
     * \param stepper the traffic's stepper
     * \param i vehicle index
     * \return true if vehicle i could possibly trigger now (cheap)
     */
    bool PassesPrefilter(const TrafficState& world, const TrafficStepper& stepper, uint32_t i);

    /// \return the counters
    const Counters& GetCounters() const
    {
        return m_counters;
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

    /// \return the scene of the last prediction
    const PredictedScene& GetScene() const
    {
        return m_scene;
    }

  private:
    LaneChangeTrigger m_trigger;            //!< trigger
    Config m_config;                        //!< settings
    PredictedScene m_scene;                 //!< scratch scene
    bool m_counterfactual = false;          //!< SetCounterfactual
    Counters m_counters;                    //!< counters
    LaneChangeTrigger::Decision m_decision; //!< last decision
};

} // namespace ns3

#endif /* INTENT_SHARING_TRIGGER_CHECK_H */
