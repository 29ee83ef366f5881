/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "predictor-set.h"

#include "constant-acceleration-predictor.h"
#include "constant-speed-predictor.h"

namespace ns3
{

PredictorSet::PredictorSet(const TrafficStepper& stepper, const Config& config)
    : m_config(config)
{
    IntentV2xPredictor::Config vc;
    vc.dPred = config.dPred;
    vc.behind = config.behind;
    vc.maxIntentAge = config.maxIntentAge;
    m_planner = std::make_unique<IntentV2xPredictor>(stepper, vc);
    switch (config.kind)
    {
    case BASELINE:
        m_predictor = std::make_unique<ConstantSpeedPredictor>(config.timeStep, config.neighbours);
        break;
    case BASELINE_CA:
        m_predictor = std::make_unique<ConstantAccelerationPredictor>(config.historySamples,
                                                                      config.timeStep,
                                                                      config.neighbours);
        break;
    case INTENT: {
        auto intent = std::make_unique<IntentPredictor>(stepper, config.dPred, config.behind);
        intent->SetEdgeMotion(config.edge);
        intent->SetRearMotion(config.rear);
        m_intent = intent.get();
        m_predictor = std::move(intent);
        break;
    }
    case INTENT_V2X:
        break; // the planner is the predictor
    }
}

void
PredictorSet::Observe(const TrafficState& world)
{
    if (m_predictor)
    {
        m_predictor->Observe(world);
    }
}

IntentV2xPredictor&
PredictorSet::PlannerFor(const IntentStore& intents, double sensorRange)
{
    m_planner->SetStore(&intents);
    if (m_planner->GetConfig().sensorRange != sensorRange)
    {
        IntentV2xPredictor::Config c = m_planner->GetConfig();
        c.sensorRange = sensorRange;
        m_planner->SetConfig(c);
    }
    return *m_planner;
}

TrajectoryPredictor&
PredictorSet::For(const IntentStore& intents, double sensorRange)
{
    if (m_config.kind == INTENT_V2X)
    {
        return PlannerFor(intents, sensorRange);
    }
    return *m_predictor;
}

void
PredictorSet::SetEquipped(const std::vector<uint8_t>* equipped)
{
    if (m_intent)
    {
        m_intent->SetEquipped(equipped);
    }
}

void
PredictorSet::SetAgeObserver(std::function<void(double)> observer)
{
    m_planner->SetAgeObserver(std::move(observer));
}

std::string
PredictorSet::GetName() const
{
    return m_config.kind == INTENT_V2X ? m_planner->GetName() : m_predictor->GetName();
}

} // namespace ns3
