/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "coordination-manager.h"

#include "idm-model.h"
#include "mobil-model.h"

#include <cmath>
#include <stdexcept>

namespace ns3
{

void
IdealCoordinationTransport::Request(CoordinationManager& manager, const CoordinationRecord& record)
{
    // The RV does not accept while it takes part in another coordination.
    manager.OnResponse(record.id, !manager.IsBusy(record.rv));
}

CoordinationManager::CoordinationManager(std::unique_ptr<TrajectoryPredictor> predictor,
                                         const LaneChangeTrigger::Config& trigger,
                                         const Config& config,
                                         std::unique_ptr<CoordinationTransport> transport)
    : m_predictor(std::move(predictor)),
      m_transport(std::move(transport)),
      m_trigger(trigger),
      m_config(config)
{
    if (!m_predictor)
    {
        throw std::invalid_argument("CoordinationManager: no predictor");
    }
    if (!m_transport)
    {
        m_transport = std::make_unique<IdealCoordinationTransport>();
    }
    if (config.horizon + 1e-9 < trigger.window)
    {
        throw std::invalid_argument("CoordinationManager: the prediction horizon must cover the "
                                    "trigger window");
    }
}

bool
CoordinationManager::IsBusy(uint32_t id) const
{
    return id < m_busy.size() && m_busy[id];
}

void
CoordinationManager::AfterStep(TrafficState& world, const TrafficStepper& stepper)
{
    if (stepper.GetConfig().directedBenefit != m_trigger.GetConfig().benefit)
    {
        // The HV must execute with the same notion of "beneficial" the trigger used.
        throw std::logic_error("CoordinationManager: the traffic's directed-change benefit "
                               "differs from the trigger's");
    }
    m_world = &world;
    m_ended.clear();
    m_started.clear();
    if (m_busy.size() < world.GetN())
    {
        m_busy.resize(world.GetN(), 0);
    }
    m_predictor->Observe(world);
    UpdateSessions(world, stepper);
    const auto every = std::max<uint64_t>(
        1,
        static_cast<uint64_t>(std::lround(m_config.checkInterval / stepper.GetConfig().timeStep)));
    if (world.GetStep() % every == 0)
    {
        CheckTriggers(world, stepper);
    }
}

void
CoordinationManager::End(TrafficState& world,
                         size_t k,
                         CoordinationRecord::Outcome outcome,
                         CoordinationRecord::Reason reason)
{
    CoordinationRecord r = m_active[k];
    r.outcome = outcome;
    r.reason = reason;
    r.endTime = world.GetTime();
    uint32_t hv = world.IndexOf(r.hv);
    uint32_t rv = world.IndexOf(r.rv);
    if (hv != TrafficState::NONE)
    {
        world.SetDirectedLane(hv, -1);
        m_busy[r.hv] = 0;
    }
    if (rv != TrafficState::NONE && m_active[k].outcome == CoordinationRecord::EXECUTING)
    {
        world.ReleaseProfile(rv);
        m_busy[r.rv] = 0;
    }
    m_active.erase(m_active.begin() + k);
    m_transport->Ended(r);
    m_ended.push_back(r);
}

void
CoordinationManager::OnResponse(uint32_t id, bool accepted)
{
    for (size_t k = 0; k < m_active.size(); ++k)
    {
        CoordinationRecord& r = m_active[k];
        if (r.id != id || r.outcome != CoordinationRecord::NEGOTIATING)
        {
            continue;
        }
        TrafficState& world = *m_world;
        // Whatever the transport says, an RV never takes part in two coordinations at once.
        if (!accepted || IsBusy(r.rv))
        {
            End(world,
                k,
                CoordinationRecord::UNSUCCESSFUL_NEGOTIATION,
                CoordinationRecord::RV_BUSY);
            return;
        }
        r.outcome = CoordinationRecord::EXECUTING;
        m_busy[r.rv] = 1;
        const LaneChangeTrigger::Config& tc = m_trigger.GetConfig();
        world.ImposeProfile(world.IndexOf(r.rv),
                            AccelerationProfile::DecelerateThenHold(world.GetTime(),
                                                                    tc.rvDeceleration,
                                                                    tc.rvDecelerationDuration,
                                                                    r.timeoutTime));
        world.SetDirectedLane(world.IndexOf(r.hv), static_cast<int32_t>(r.targetLane));
        return;
    }
}

void
CoordinationManager::UpdateSessions(TrafficState& world, const TrafficStepper& stepper)
{
    const double now = world.GetTime();
    const double eps = 1e-9;
    for (size_t k = 0; k < m_active.size();)
    {
        CoordinationRecord& r = m_active[k];
        if (r.outcome == CoordinationRecord::NEGOTIATING)
        {
            if (now + eps >= r.triggerTime + m_config.negotiationTimeout)
            {
                End(world,
                    k,
                    CoordinationRecord::UNSUCCESSFUL_NEGOTIATION,
                    CoordinationRecord::NO_RESPONSE);
                continue;
            }
            ++k;
            continue;
        }
        uint32_t hv = world.IndexOf(r.hv);
        uint32_t lane = world.GetLane(hv);
        if (lane == r.targetLane)
        {
            r.actualTime = world.GetLastLaneChange(hv);
            End(world, k, CoordinationRecord::SUCCESSFUL, CoordinationRecord::LANE_CHANGED);
            continue;
        }
        if (lane != r.fromLane)
        {
            End(world,
                k,
                CoordinationRecord::UNSUCCESSFUL_EXECUTION,
                CoordinationRecord::CHANGED_LANES_ELSEWHERE);
            continue;
        }
        if (now + eps >= r.timeoutTime)
        {
            End(world, k, CoordinationRecord::UNSUCCESSFUL_EXECUTION, CoordinationRecord::TIMEOUT);
            continue;
        }
        if (now + eps >= r.intendedTime)
        {
            MobilModel::Evaluation e = MobilModel::Evaluate(world, stepper, hv, r.targetLane);
            if (!e.allowed || !e.IsBeneficial(m_trigger.GetConfig().benefit))
            {
                End(world,
                    k,
                    CoordinationRecord::UNSUCCESSFUL_EXECUTION,
                    CoordinationRecord::NOT_BENEFICIAL);
                continue;
            }
        }
        ++k;
    }
}

bool
CoordinationManager::NearActive(const TrafficState& world, uint32_t i) const
{
    const RoadGeometry& road = world.GetRoad();
    const double xi = road.X(world.GetDirection(i), world.GetPosition(i));
    for (const CoordinationRecord& r : m_active)
    {
        uint32_t hv = world.IndexOf(r.hv);
        double x = road.X(world.GetDirection(hv), world.GetPosition(hv));
        if (std::abs(road.Signed(xi, x)) < m_config.separation)
        {
            return true;
        }
    }
    return false;
}

bool
CoordinationManager::PassesPrefilter(const TrafficState& world,
                                     const TrafficStepper& stepper,
                                     uint32_t i)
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

void
CoordinationManager::CheckTriggers(TrafficState& world, const TrafficStepper& stepper)
{
    const uint32_t n = world.GetN();
    for (uint32_t i = 0; i < n; ++i)
    {
        const VehicleParams& p = world.GetParams(i);
        const uint32_t id = world.GetId(i);
        if (p.IsObstacle() || world.IsFrozen(i) || IsBusy(id) ||
            world.GetProfile(i).IsActiveAt(world.GetTime()))
        {
            continue;
        }
        ++m_counters.checks;
        if (NearActive(world, i) || (m_config.prefilter && !PassesPrefilter(world, stepper, i)))
        {
            continue;
        }
        ++m_counters.predictions;
        m_predictor->Predict(world, i, m_config.horizon, m_scene);
        m_lastDecision = m_trigger.Evaluate(m_scene, world.GetTypes(), stepper);
        const LaneChangeTrigger::Decision& d = m_lastDecision;
        if (!d.fire)
        {
            continue;
        }
        ++m_counters.triggers;
        CoordinationRecord r;
        r.id = m_nextId++;
        r.hv = id;
        r.rv = d.rv;
        r.direction = world.GetDirection(i);
        r.fromLane = world.GetLane(i);
        r.targetLane = d.targetLane;
        r.triggerTime = world.GetTime();
        r.triggerPosition = world.GetPosition(i);
        r.intendedTime = d.intendedTime;
        r.completionTime = d.completionTime;
        r.timeoutTime = d.completionTime + m_config.timeoutMargin;
        r.outcome = CoordinationRecord::NEGOTIATING;
        m_busy[id] = 1;
        m_active.push_back(r);
        m_started.push_back(r);
        m_transport->Request(*this, r);
    }
}

} // namespace ns3
