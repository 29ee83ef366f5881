/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "mobil-model.h"

#include "traffic-state.h"
#include "traffic-stepper.h"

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
    // Never into a lane blocked just ahead by an obstacle.
    if (newLeader != TrafficState::NONE && st.GetParams(newLeader).IsObstacle() &&
        st.Gap(i, newLeader) < mandatory)
    {
        return e;
    }
    e.allowed = true;

    // Safety: no overlap, and nobody (the changer included) brakes harder than b_safe.
    bool gapsOk = (newLeader == TrafficState::NONE || st.Gap(i, newLeader) > 0.0) &&
                  (newFollower == TrafficState::NONE || st.Gap(newFollower, i) > 0.0);
    e.newOwnAcc = stepper.Acceleration(st, i, glNew, newLeader, i);
    double ownIdmNew = stepper.IdmAcceleration(st, i, newLeader);
    double aNewFollowerBefore = 0.0;
    if (newFollower != TrafficState::NONE)
    {
        e.newFollowerAcc = stepper.IdmAcceleration(st, newFollower, i);
        aNewFollowerBefore = stepper.IdmAcceleration(st, newFollower, newLeader);
    }
    e.safe = gapsOk && ownIdmNew >= -p.safeDeceleration &&
             (newFollower == TrafficState::NONE || e.newFollowerAcc >= -p.safeDeceleration);

    // Incentive.
    uint32_t leader = st.Leader(i);
    double accNow = stepper.Acceleration(st, i, glCur, leader, i);
    e.ownGain = e.newOwnAcc - accNow;
    bool blocked = leader != TrafficState::NONE && st.GetParams(leader).IsObstacle() &&
                   st.Gap(i, leader) < mandatory;
    double politeness = blocked ? 0.0 : p.politeness;
    double delta;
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
