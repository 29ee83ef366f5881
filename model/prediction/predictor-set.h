/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_PREDICTOR_SET_H
#define INTENT_SHARING_PREDICTOR_SET_H

#include "intent-predictor.h"
#include "intent-store.h"
#include "intent-v2x-predictor.h"
#include "trajectory-predictor.h"

#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The run's predictors, one instance of each kind the run needs, shared by every
 * vehicle in turn: the predictor its trigger checks use (baseline, baseline-ca, intent or
 * intent-v2x) and the intent-v2x planner every vehicle computes its own planned trajectory
 * (its Intents) with. A vehicle gets them set up with what it knows (For, PlannerFor: its
 * Intents, its sensor range). Plain C++.
 */
class PredictorSet
{
  public:
    /// The trigger checks' predictor.
    enum Kind : uint8_t
    {
        BASELINE = 0,    //!< constant speed (ConstantSpeedPredictor)
        BASELINE_CA = 1, //!< constant acceleration (ConstantAccelerationPredictor)
        INTENT = 2,      //!< the traffic's own model on a window of the world (IntentPredictor)
        INTENT_V2X = 3,  //!< the received Intents (IntentV2xPredictor, also the planner)
    };

    /// Settings.
    struct Config
    {
        Kind kind = BASELINE;  //!< checks' predictor
        double timeStep = 0.1; //!< traffic step [s]
        TrajectoryPredictor::NeighbourSet neighbours = TrajectoryPredictor::STUDY; //!< baselines
        uint32_t historySamples = 10;                                              //!< baseline-ca
        double dPred = 500.0;                                             //!< intent windows [m]
        uint32_t behind = 1;                                              //!< window: behind
        IntentPredictor::EdgeMotion edge = IntentPredictor::EDGE_BRAKING; //!< intent: edge
        IntentPredictor::RearMotion rear = IntentPredictor::REAR_MODEL;   //!< intent: rear
        double maxIntentAge = 1.5;                                        //!< intent-v2x [s]
    };

    /**
     * \param stepper the traffic's stepper (must outlive the set)
     * \param config settings
     */
    PredictorSet(const TrafficStepper& stepper, const Config& config);

    /// \return the settings
    const Config& GetConfig() const
    {
        return m_config;
    }

    /// \param world the traffic after a step (baseline-ca keeps its speed history)
    void Observe(const TrafficState& world);

    /**
     * \param intents the Intents the vehicle received
     * \param sensorRange its sensor range [m]
     * \return the predictor of its trigger checks, set up with what it knows
     */
    TrajectoryPredictor& For(const IntentStore& intents, double sensorRange);

    /**
     * \param intents the Intents the vehicle received
     * \param sensorRange its sensor range [m]
     * \return the intent-v2x planner of its own trajectory, set up with what it knows
     */
    IntentV2xPredictor& PlannerFor(const IntentStore& intents, double sensorRange);

    /// \param equipped by identifier, 1 if equipped (null: all); IntentPredictor::SetEquipped
    void SetEquipped(const std::vector<uint8_t>* equipped);

    /// \param observer Intent ages at use of the checks' intent-v2x forecasts
    void SetAgeObserver(std::function<void(double)> observer);

    /// \return the checks' predictor's name
    std::string GetName() const;

  private:
    Config m_config;                                  //!< settings
    std::unique_ptr<IntentV2xPredictor> m_planner;    //!< planner (and intent-v2x)
    std::unique_ptr<TrajectoryPredictor> m_predictor; //!< the others
    IntentPredictor* m_intent = nullptr;              //!< m_predictor if it is intent
};

} // namespace ns3

#endif /* INTENT_SHARING_PREDICTOR_SET_H */
