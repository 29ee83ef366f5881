/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mobil-model.h"

#include "traffic-state.h"
#include "traffic-stepper.h"

#include <algorithm>

namespace ns3
{

MobilModel::Evaluation
MobilModel::Evaluate(const TrafficState& st,
                     const TrafficStepper& stepper,
                     uint32_t i,
                     uint32_t lane)
{
    Evaluation e;
    const VehicleParams& p = st.GetParams(i);
    const RoadGeometry& road = st.GetRoad();
    const uint32_t cur = st.GetLane(i);
    if (p.IsObstacle() || lane >= road.GetLanesPerDirection() || lane > p.highestLane ||
        (lane != cur + 1 && lane + 1 != cur))
    {
        return e;
    }
    const uint32_t glCur = st.GetGlobalLane(i);
    const uint32_t glNew = road.GlobalLane(st.GetDirection(i), lane);
    const double si = st.GetPosition(i);
    const double mandatory = stepper.GetConfig().mandatoryDistance;

    uint32_t newLeader = st.LeaderAt(glNew, si, i);
    uint32_t newFollower = st.FollowerAt(glNew, si, i);
    e.newLeader = newLeader;
    e.newFollower = newFollower;
    // Never into a lane blocked ahead by an obstacle.
    if (st.ObstacleAhead(glNew, si) < mandatory)
    {
        return e;
    }
    e.allowed = true;

    // A merge out of a lane blocked just ahead by an obstacle is mandatory: it accepts
    // harder braking (otherwise a vehicle stopped behind the obstacle may wait for ever).
    uint32_t leader = st.Leader(i);
    const bool blocked = st.ObstacleAhead(glCur, si) < mandatory;
    double bSafe = blocked
                       ? std::max(p.safeDeceleration, stepper.GetConfig().mandatorySafeDeceleration)
                       : p.safeDeceleration;

    // Safety: no overlap, and nobody (the changer included) brakes harder than b_safe.
    e.newOwnAcc = stepper.Acceleration(st, i, glNew, newLeader, i);
    double ownIdmNew = stepper.IdmAcceleration(st, i, newLeader);
    e.frontSafe =
        (newLeader == TrafficState::NONE || st.Gap(i, newLeader) > 0.0) && ownIdmNew >= -bSafe;
    double aNewFollowerBefore = 0.0;
    e.rearSafe = true;
    if (newFollower != TrafficState::NONE)
    {
        e.newFollowerAcc = stepper.IdmAcceleration(st, newFollower, i);
        // In a lane holding a single vehicle it is both the new leader and the new follower.
        aNewFollowerBefore =
            stepper.IdmAcceleration(st,
                                    newFollower,
                                    newLeader == newFollower ? TrafficState::NONE : newLeader);
        e.rearSafe = st.Gap(newFollower, i) > 0.0 && e.newFollowerAcc >= -bSafe;
    }
    e.safe = e.frontSafe && e.rearSafe;

    // Incentive.
    double accNow = stepper.Acceleration(st, i, glCur, leader, i);
    e.ownGain = e.newOwnAcc - accNow;
    double politeness = blocked ? 0.0 : p.politeness;
    double delta;
    e.ownThreshold =
        lane > cur ? p.changeThreshold + p.keepRightBias : p.changeThreshold - p.keepRightBias;
    if (lane > cur)
    {
        delta = e.ownGain + politeness * (e.newFollowerAcc - aNewFollowerBefore) -
                (p.changeThreshold + p.keepRightBias);
        if (blocked)
        {
            delta += stepper.GetConfig().mandatoryBias;
        }
    }
    else
    {
        uint32_t oldFollower = st.Follower(i);
        double gainOld = 0.0;
        if (oldFollower != TrafficState::NONE && oldFollower != leader)
        {
            gainOld = stepper.IdmAcceleration(st, oldFollower, leader) -
                      stepper.IdmAcceleration(st, oldFollower, i);
        }
        delta = e.ownGain + politeness * gainOld - (p.changeThreshold - p.keepRightBias);
    }
    e.incentive = delta;
    return e;
}

} // namespace ns3
