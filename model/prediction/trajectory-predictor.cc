/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "trajectory-predictor.h"

#include <algorithm>

namespace ns3
{

void
TrajectoryPredictor::NearestNeighbours(const TrafficState& world,
                                       uint32_t ego,
                                       NeighbourSet set,
                                       std::vector<uint32_t>& out)
{
    out.clear();
    out.push_back(ego);
    auto add = [&out, ego](uint32_t j) {
        if (j != TrafficState::NONE && j != ego &&
            std::find(out.begin(), out.end(), j) == out.end())
        {
            out.push_back(j);
        }
    };
    add(world.Leader(ego));
    add(world.Follower(ego));
    const uint32_t lanes = world.GetRoad().GetLanesPerDirection();
    const uint32_t lane = world.GetLane(ego);
    const double s = world.GetPosition(ego);
    for (int d : {+1, -1})
    {
        int adj = static_cast<int>(lane) + d;
        if (adj < 0 || adj >= static_cast<int>(lanes))
        {
            continue;
        }
        uint32_t gl = world.GetRoad().GlobalLane(world.GetDirection(ego), adj);
        add(world.LeaderAt(gl, s, ego));
        uint32_t f = world.FollowerAt(gl, s, ego);
        add(f);
        if (set == EXTENDED && f != TrafficState::NONE)
        {
            add(world.Follower(f));
        }
    }
}

} // namespace ns3
