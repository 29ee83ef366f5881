/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "intent-predictor.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

IntentPredictor::IntentPredictor(const TrafficStepper& stepper, double dPred, uint32_t behind)
    : m_source(&stepper),
      m_stepper(stepper.GetConfig()),
      m_dPred(dPred),
      m_behind(behind)
{
}

void
IntentPredictor::Predict(const TrafficState& world,
                         uint32_t ego,
                         double horizon,
                         PredictedScene& scene)
{
    // Same settings as the traffic now (a controller may have changed them since); only the
    // edge vehicles, which the traffic does not have, follow the predictor's own rule.
    TrafficStepper::Config config = m_source->GetConfig();
    config.frozenBrake = m_edgeBrakes;
    m_stepper.SetConfig(config);
    const RoadGeometry& road = world.GetRoad();
    const uint32_t lanes = road.GetLanesPerDirection();
    const uint32_t dir = world.GetDirection(ego);
    const double sEgo = world.GetPosition(ego);
    const double dt = m_stepper.GetConfig().timeStep;
    const auto steps = static_cast<uint32_t>(std::lround(horizon / dt));

    // 1. Select the window, per lane: walk forward from the ego's position up to dPred (the
    // first vehicle beyond is the frozen edge), and backward for the vehicles behind.
    m_indices.clear();
    m_edge.clear();
    for (uint32_t l = 0; l < lanes; ++l)
    {
        const uint32_t gl = road.GlobalLane(dir, l);
        const auto& list = world.GetLaneVehicles(gl);
        const size_t n = list.size();
        if (n == 0)
        {
            continue;
        }
        uint32_t first = world.LeaderAt(gl, sEgo, ego);
        if (l == world.GetLane(ego))
        {
            m_indices.push_back(ego);
            m_edge.push_back(0);
        }
        if (first != TrafficState::NONE)
        {
            // Walk the sorted lane from `first`, wrapping around on a periodic road.
            const size_t r = world.GetRank(first);
            for (size_t c = 0; c < n; ++c)
            {
                uint32_t j = list[(r + c) % n];
                if (j == ego)
                {
                    break; // around the whole ring
                }
                double ahead = road.Ahead(sEgo, world.GetPosition(j));
                bool edge = ahead > m_dPred;
                m_indices.push_back(j);
                m_edge.push_back(edge ? 1 : 0);
                if (edge || (!road.IsPeriodic() && r + c + 1 >= n))
                {
                    break;
                }
            }
        }
        uint32_t back = world.FollowerAt(gl, sEgo, ego);
        bool closed = false;
        size_t rear = m_indices.size();
        for (uint32_t c = 0; c < m_behind && back != TrafficState::NONE; ++c)
        {
            if (std::find(m_indices.begin(), m_indices.end(), back) != m_indices.end())
            {
                closed = true; // the window went round the ring: no road beyond it here
                break;
            }
            rear = m_indices.size();
            m_indices.push_back(back);
            m_edge.push_back(0);
            back = world.Follower(back);
        }
        if (m_rearFrozen && !closed && rear < m_indices.size() && m_indices[rear] != ego)
        {
            m_edge[rear] = 1;
        }
    }
    // Ascending world index (= identifier order): the lane-change decisions of the window
    // then run in the same order as in the world.
    {
        std::vector<uint32_t>& idx = m_indices;
        // Sort indices and edge flags together (small arrays: insertion sort, no allocation).
        for (size_t k = 1; k < idx.size(); ++k)
        {
            uint32_t x = idx[k];
            uint8_t e = m_edge[k];
            size_t j = k;
            while (j > 0 && idx[j - 1] > x)
            {
                idx[j] = idx[j - 1];
                m_edge[j] = m_edge[j - 1];
                --j;
            }
            idx[j] = x;
            m_edge[j] = e;
        }
    }

    // 2. Copy (the world's own road keeps the gap arithmetic identical) and freeze the edge.
    m_window.CopyWindow(world, m_indices, road);
    for (uint32_t k = 0; k < m_window.GetN(); ++k)
    {
        if (m_edge[k] ||
            (m_equipped && m_indices[k] != ego && !(*m_equipped)[world.GetId(m_indices[k])]))
        {
            m_window.SetFrozen(k, true);
        }
    }

    // 3. Run the driving model and record every window vehicle's trajectory.
    scene.Reset(road, world.GetId(ego), world.GetTime(), dt, GetName());
    scene.AddWindow(m_window);
    for (uint32_t step = 0; step < steps; ++step)
    {
        m_stepper.Step(m_window);
        scene.AppendWindow(m_window);
    }
}

} // namespace ns3
