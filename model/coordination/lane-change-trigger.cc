/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "lane-change-trigger.h"

#include "ns3/idm-model.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

LaneChangeTrigger::LaneChangeTrigger()
    : m_config()
{
}

LaneChangeTrigger::LaneChangeTrigger(const Config& config)
    : m_config(config)
{
}

double
LaneChangeTrigger::DesiredSpeedOf(const PredictedScene& scene,
                                  const std::vector<VehicleParams>& types,
                                  uint32_t j) const
{
    if (m_config.neighbourModel == TRUE_VALUES ||
        scene.GetTrajectory(j).GetVehicleId() == scene.GetEgo())
    {
        return scene.GetDesiredSpeed(j);
    }
    return types[scene.GetType(j)].desiredSpeed;
}

void
LaneChangeTrigger::RvProfile(const PredictedScene& scene,
                             uint32_t rv,
                             double t,
                             double& s,
                             double& v) const
{
    const TrajectoryPoint& p = scene.GetTrajectory(rv).GetPoint(0);
    const double a = m_config.rvDeceleration;
    const double t1 = m_config.rvDecelerationDuration;
    // Decelerate (never below standstill), then keep the speed reached.
    double tb = std::min(t, t1);
    if (a < 0.0 && p.v + a * tb < 0.0)
    {
        tb = -p.v / a;
    }
    double s1 = p.s + p.v * tb + 0.5 * a * tb * tb;
    double v1 = std::max(0.0, p.v + a * tb);
    s = s1 + v1 * (t - tb);
    v = v1;
}

uint32_t
LaneChangeTrigger::Snapshot(const PredictedScene& scene,
                            const std::vector<VehicleParams>& types,
                            uint32_t k,
                            uint32_t targetLane,
                            uint32_t rv)
{
    const RoadGeometry& road = scene.GetRoad();
    const uint32_t lanes = road.GetLanesPerDirection();
    const uint32_t ego = scene.Find(scene.GetEgo());
    const double t = k * scene.GetTimeStep();
    auto pointOf = [&](uint32_t j, double& s, double& v, uint32_t& lane) {
        if (j == rv)
        {
            RvProfile(scene, rv, t, s, v);
            lane = targetLane;
            return;
        }
        const Trajectory& tr = scene.GetTrajectory(j);
        const TrajectoryPoint& p = tr.GetPoint(std::min(k, tr.GetN() - 1));
        s = p.s + (k >= tr.GetN() ? p.v * (t - (tr.GetN() - 1) * scene.GetTimeStep()) : 0.0);
        v = p.v;
        lane = p.lane;
    };
    double sEgo;
    double vEgo;
    uint32_t laneEgo;
    pointOf(ego, sEgo, vEgo, laneEgo);

    // The nearest vehicle ahead and the two nearest behind in each lane are all that the
    // MOBIL evaluation of the ego reads (leaders, followers, keep-right leaders, the RV's
    // follower), so the snapshot gives the same result as the full neighbourhood would.
    constexpr uint32_t MAX_LANES = 8;
    uint32_t ahead[MAX_LANES];
    uint32_t behind[MAX_LANES];
    uint32_t behind2[MAX_LANES];
    double dAhead[MAX_LANES];
    double dBehind[MAX_LANES];
    double dBehind2[MAX_LANES];
    for (uint32_t l = 0; l < lanes && l < MAX_LANES; ++l)
    {
        ahead[l] = behind[l] = behind2[l] = NO_VEHICLE;
        dAhead[l] = INFINITY;
        dBehind[l] = dBehind2[l] = -INFINITY;
    }
    for (uint32_t j = 0; j < scene.GetN(); ++j)
    {
        if (j == ego)
        {
            continue;
        }
        double s;
        double v;
        uint32_t lane;
        pointOf(j, s, v, lane);
        if (lane >= MAX_LANES)
        {
            continue;
        }
        double d = road.Signed(sEgo, s);
        if (d > 0.0)
        {
            if (d < dAhead[lane])
            {
                dAhead[lane] = d;
                ahead[lane] = j;
            }
        }
        else if (d > dBehind[lane])
        {
            dBehind2[lane] = dBehind[lane];
            behind2[lane] = behind[lane];
            dBehind[lane] = d;
            behind[lane] = j;
        }
        else if (d > dBehind2[lane])
        {
            dBehind2[lane] = d;
            behind2[lane] = j;
        }
    }

    // An open road centred on the ego: no wrap-around, "no vehicle" really means none.
    const double L = road.GetLength();
    m_snapshot.Reset(RoadGeometry(L, lanes, road.GetLaneWidth(), 1, false, 0.0));
    // Every time: a table of the same size may hold other values (another traffic, changed
    // attributes); copying three entries into the same storage allocates nothing.
    m_snapshot.SetTypes(types);
    m_sceneOf.clear();
    auto add = [&](uint32_t j) {
        double s;
        double v;
        uint32_t lane;
        pointOf(j, s, v, lane);
        TrafficState::VehicleInit init;
        init.id = static_cast<uint32_t>(m_sceneOf.size());
        init.type = scene.GetType(j);
        init.desiredSpeed = DesiredSpeedOf(scene, types, j);
        init.lane = lane;
        init.position = 0.5 * L + road.Signed(sEgo, s);
        init.speed = v;
        m_snapshot.Add(init);
        m_sceneOf.push_back(j);
    };
    add(ego);
    for (uint32_t l = 0; l < lanes && l < MAX_LANES; ++l)
    {
        for (uint32_t j : {ahead[l], behind[l], behind2[l]})
        {
            if (j != NO_VEHICLE)
            {
                add(j);
            }
        }
    }
    // Obstacles the predictor knows of decide mandatory merges and blocked lanes.
    for (uint32_t j = 0; j < scene.GetN(); ++j)
    {
        if (types[scene.GetType(j)].IsObstacle() &&
            std::find(m_sceneOf.begin(), m_sceneOf.end(), j) == m_sceneOf.end())
        {
            add(j);
        }
    }
    m_snapshot.SortLanes();
    return 0;
}

bool
LaneChangeTrigger::SafeAndBeneficialAt(const PredictedScene& scene,
                                       const std::vector<VehicleParams>& types,
                                       const TrafficStepper& stepper,
                                       uint32_t k,
                                       uint32_t targetLane,
                                       uint32_t rv)
{
    const uint32_t i = Snapshot(scene, types, k, targetLane, rv);
    const MobilModel::Evaluation e = MobilModel::Evaluate(m_snapshot, stepper, i, targetLane);
    return e.allowed && e.safe && e.IsBeneficial(m_config.benefit);
}

LaneChangeTrigger::Decision
LaneChangeTrigger::EvaluateLane(const PredictedScene& scene,
                                const std::vector<VehicleParams>& types,
                                const TrafficStepper& stepper,
                                uint32_t targetLane)
{
    Decision d;
    d.hv = scene.GetEgo();
    d.targetLane = targetLane;
    const uint32_t ego = scene.Find(scene.GetEgo());
    if (ego == NO_VEHICLE)
    {
        return d;
    }
    const VehicleParams& p = types[scene.GetType(ego)];
    const Trajectory& egoTr = scene.GetTrajectory(ego);
    const uint32_t lane0 = egoTr.GetPoint(0).lane;
    const uint32_t lanes = scene.GetRoad().GetLanesPerDirection();
    if (p.IsObstacle() || targetLane >= lanes || targetLane > p.highestLane ||
        (targetLane != lane0 + 1 && targetLane + 1 != lane0))
    {
        d.reason = NO_TARGET;
        return d;
    }
    const double dt = scene.GetTimeStep();
    const auto kMax = static_cast<uint32_t>(std::lround(m_config.window / dt));

    // Condition 1: beneficial but obstructed by the future new follower (V_adj).
    d.reason = NOT_BENEFICIAL;
    uint32_t rv = NO_VEHICLE;
    uint32_t k1 = 0;
    for (uint32_t k = 0; k <= kMax; ++k)
    {
        if (k < egoTr.GetN() && egoTr.GetPoint(k).lane != lane0)
        {
            d.reason = OWN_CHANGE;
            return d;
        }
        uint32_t i = Snapshot(scene, types, k, targetLane, NO_VEHICLE);
        MobilModel::Evaluation e = MobilModel::Evaluate(m_snapshot, stepper, i, targetLane);
        if (!e.allowed || !e.IsBeneficial(m_config.benefit))
        {
            continue;
        }
        if (e.safe)
        {
            d.reason = FREE;
            return d;
        }
        // V_adj must be in the target lane now: an RV can only yield in its own lane.
        if (e.frontSafe && !e.rearSafe && e.newFollower != TrafficState::NONE &&
            scene.GetTrajectory(m_sceneOf[e.newFollower]).GetPoint(0).lane == targetLane)
        {
            rv = m_sceneOf[e.newFollower];
            k1 = k;
            break;
        }
        d.reason = NOT_OBSTRUCTED;
    }
    if (rv == NO_VEHICLE)
    {
        return d;
    }
    d.rv = scene.GetTrajectory(rv).GetVehicleId();
    d.obstructedTime = scene.GetStartTime() + k1 * dt;
    if (m_equipped && !(*m_equipped)[d.rv])
    {
        d.reason = RV_UNEQUIPPED;
        return d;
    }

    // Condition 2: safe and still beneficial once V_adj follows the RV profile.
    bool feasible = false;
    uint32_t kStar = 0;
    for (uint32_t k = 0; k <= kMax; ++k)
    {
        if (k < egoTr.GetN() && egoTr.GetPoint(k).lane != lane0)
        {
            break;
        }
        if (SafeAndBeneficialAt(scene, types, stepper, k, targetLane, rv))
        {
            kStar = k;
            feasible = true;
            break;
        }
    }
    if (!feasible)
    {
        d.reason = INFEASIBLE;
        return d;
    }
    // Optional, not the study's rule: the change must stay safe and beneficial (and the ego in
    // its lane) at every step for Config::persistence after kStar (TriggerCheck::Validate
    // keeps those steps inside the scene).
    const auto kKeep = static_cast<uint32_t>(std::lround(m_config.persistence / dt));
    for (uint32_t k = kStar + 1; k <= kStar + kKeep; ++k)
    {
        if (k >= egoTr.GetN() || egoTr.GetPoint(k).lane != lane0 ||
            !SafeAndBeneficialAt(scene, types, stepper, k, targetLane, rv))
        {
            d.reason = NOT_PERSISTENT;
            return d;
        }
    }

    // The RV's own follower must not have to brake harder than its b_safe.
    const RoadGeometry& road = scene.GetRoad();
    const double sRv0 = scene.GetTrajectory(rv).GetPoint(0).s;
    uint32_t follower = NO_VEHICLE;
    double best = -INFINITY;
    for (uint32_t j = 0; j < scene.GetN(); ++j)
    {
        const TrajectoryPoint& q = scene.GetTrajectory(j).GetPoint(0);
        if (j == rv || j == ego || q.lane != targetLane)
        {
            continue;
        }
        double dist = road.Signed(sRv0, q.s);
        if (dist <= 0.0 && dist > best)
        {
            best = dist;
            follower = j;
        }
    }
    if (follower != NO_VEHICLE)
    {
        const VehicleParams& fp = types[scene.GetType(follower)];
        const Trajectory& ft = scene.GetTrajectory(follower);
        const double rvLength = scene.GetTrajectory(rv).GetLength();
        const auto kCheck = std::max<uint32_t>(
            kStar,
            static_cast<uint32_t>(std::lround(m_config.rvDecelerationDuration / dt)));
        for (uint32_t k = 0; k <= kCheck && k < ft.GetN(); ++k)
        {
            const TrajectoryPoint& q = ft.GetPoint(k);
            if (q.lane != targetLane)
            {
                break;
            }
            double sRv;
            double vRv;
            RvProfile(scene, rv, k * dt, sRv, vRv);
            const TrajectoryPoint& planned =
                scene.GetTrajectory(rv).GetPoint(std::min(k, scene.GetTrajectory(rv).GetN() - 1));
            auto followerAcc = [&](double s, double v, double& gap) {
                gap = road.Ahead(q.s, s) - rvLength;
                return IdmModel::Acceleration(q.v,
                                              gap,
                                              q.v - v,
                                              DesiredSpeedOf(scene, types, follower),
                                              fp.timeGap,
                                              fp.maxAcceleration,
                                              fp.comfortableDeceleration,
                                              fp.minimumGap,
                                              fp.exponent);
            };
            double gap;
            double gapPlanned;
            double acc = followerAcc(sRv, vRv, gap);
            double accPlanned = followerAcc(planned.s, planned.v, gapPlanned);
            // Only what the RV's deceleration itself makes unsafe counts.
            if ((gap <= 0.0 && gapPlanned > 0.0) ||
                (acc < -fp.safeDeceleration && acc < accPlanned - 1e-9))
            {
                d.reason = RV_FOLLOWER;
                return d;
            }
        }
    }

    d.fire = true;
    d.reason = FIRED;
    d.intendedTime = scene.GetStartTime() + kStar * dt;
    d.completionTime = d.intendedTime + m_config.laneChangeDuration;
    return d;
}

LaneChangeTrigger::Decision
LaneChangeTrigger::Evaluate(const PredictedScene& scene,
                            const std::vector<VehicleParams>& types,
                            const TrafficStepper& stepper)
{
    Decision last;
    const uint32_t ego = scene.Find(scene.GetEgo());
    if (ego == NO_VEHICLE)
    {
        return last;
    }
    const uint32_t lane = scene.GetTrajectory(ego).GetPoint(0).lane;
    last = EvaluateLane(scene, types, stepper, lane + 1);
    if (last.fire || m_config.overtakingOnly || lane == 0)
    {
        return last;
    }
    return EvaluateLane(scene, types, stepper, lane - 1);
}

} // namespace ns3
