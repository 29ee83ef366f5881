/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "trigger-check.h"

#include "ns3/idm-model.h"
#include "ns3/mobil-model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ns3
{

TriggerCheck::TriggerCheck(const LaneChangeTrigger::Config& trigger, const Config& config)
    : m_trigger(trigger),
      m_config(config)
{
}

std::string
TriggerCheck::Validate(const LaneChangeTrigger::Config& trigger, const Config& config)
{
    std::ostringstream os;
    if (config.horizon + 1e-9 < trigger.window)
    {
        os << "ns3::CoordinationController::Horizon (" << config.horizon
           << " s) must be at least ns3::CoordinationController::TriggerWindow (" << trigger.window
           << " s): allowed range [" << trigger.window << " s, +inf)";
    }
    else if (!(config.checkInterval > 0.0))
    {
        os << "ns3::CoordinationController::CheckInterval must be > 0";
    }
    else if (!(trigger.persistence >= 0.0) ||
             config.horizon + 1e-9 < trigger.window + trigger.persistence)
    {
        os << "ns3::CoordinationController::TriggerPersistence (" << trigger.persistence
           << " s) must be >= 0 and fit in the Horizon (" << config.horizon
           << " s) after the TriggerWindow (" << trigger.window << " s): allowed range [0 s, "
           << std::max(0.0, config.horizon - trigger.window) << " s]";
    }
    return os.str();
}

bool
TriggerCheck::IsDue(const TrafficState& world, const TrafficStepper& stepper) const
{
    const auto every = std::max<uint64_t>(
        1,
        static_cast<uint64_t>(std::lround(m_config.checkInterval / stepper.GetConfig().timeStep)));
    return world.GetStep() % every == 0;
}

bool
TriggerCheck::IsEligible(const TrafficState& world, uint32_t i)
{
    return !world.GetParams(i).IsObstacle() && !world.IsFrozen(i) &&
           !world.GetProfile(i).IsActiveAt(world.GetTime());
}

bool
TriggerCheck::PassesPrefilter(const TrafficState& world, const TrafficStepper& stepper, uint32_t i)
{
    const VehicleParams& p = world.GetParams(i);
    const RoadGeometry& road = world.GetRoad();
    const uint32_t lane = world.GetLane(i);
    const uint32_t lanes = road.GetLanesPerDirection();
    const LaneChangeTrigger::Config& tc = m_trigger.GetConfig();
    for (int d : {+1, -1})
    {
        int target = static_cast<int>(lane) + d;
        if (target < 0 || target >= static_cast<int>(lanes) ||
            static_cast<uint32_t>(target) > p.highestLane || (d < 0 && tc.overtakingOnly))
        {
            continue;
        }
        // Something in the target lane must be able to obstruct within the window...
        uint32_t gl = road.GlobalLane(world.GetDirection(i), target);
        uint32_t f = world.FollowerAt(gl, world.GetPosition(i), i);
        if (f == TrafficState::NONE || world.Gap(f, i) > m_config.prefilterRange)
        {
            continue;
        }
        MobilModel::Evaluation e = MobilModel::Evaluate(world, stepper, i, target);
        if (!e.allowed)
        {
            continue;
        }
        double benefit =
            tc.benefit == MobilModel::OWN_GAIN ? e.ownGain - e.ownThreshold : e.incentive;
        if (benefit > 0.0 && e.safe)
        {
            continue; // free now: no help needed
        }
        // ... and the change must be, or become, worth it: nearly beneficial now, or the ego
        // closes in on a slower leader within the window.
        if (benefit > -m_config.prefilterMargin)
        {
            return true;
        }
        uint32_t l = world.Leader(i);
        double v = world.GetSpeed(i);
        if (l != TrafficState::NONE && v > world.GetSpeed(l))
        {
            double gapLater = world.Gap(i, l) - (v - world.GetSpeed(l)) * tc.window;
            if (gapLater < IdmModel::DesiredGap(v,
                                                0.0,
                                                p.timeGap,
                                                p.maxAcceleration,
                                                p.comfortableDeceleration,
                                                p.minimumGap))
            {
                return true;
            }
        }
    }
    return false;
}

const LaneChangeTrigger::Decision&
TriggerCheck::Check(const TrafficState& view,
                    uint32_t self,
                    const TrafficStepper& stepper,
                    TrajectoryPredictor& predictor,
                    const TrafficState& input,
                    LaneChangeTrigger::NeighbourModel model,
                    const std::vector<uint8_t>* equipped)
{
    // A counterfactual check leaves the counters as they were, counting only whether it would
    // have fired (at every return below).
    struct Settle
    {
        TriggerCheck& check;     //!< this
        const Counters previous; //!< the counters before

        ~Settle()
        {
            if (check.m_counterfactual)
            {
                check.m_counters = previous;
                check.m_counters.blocked += check.m_decision.fire;
            }
        }
    } settle{*this, m_counters};

    ++m_counters.checks;
    if (m_config.prefilter && !PassesPrefilter(view, stepper, self))
    {
        m_decision = LaneChangeTrigger::Decision();
        m_decision.hv = view.GetId(self);
        return m_decision;
    }
    ++m_counters.predictions;
    if (m_trigger.GetConfig().neighbourModel != model)
    {
        LaneChangeTrigger::Config c = m_trigger.GetConfig();
        c.neighbourModel = model;
        m_trigger.SetConfig(c);
    }
    m_trigger.SetEquipped(equipped);
    predictor.Predict(input, input.IndexOf(view.GetId(self)), m_config.horizon, m_scene);
    m_decision = m_trigger.Evaluate(m_scene, input.GetTypes(), stepper);
    if (m_decision.fire)
    {
        ++m_counters.triggers;
    }
    return m_decision;
}

} // namespace ns3
