/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "constant-speed-predictor.h"

#include <cmath>

namespace ns3
{

void
ConstantSpeedPredictor::Predict(const TrafficState& world,
                                uint32_t ego,
                                double horizon,
                                PredictedScene& scene)
{
    const double dt = m_timeStep;
    const auto steps = static_cast<uint32_t>(std::lround(horizon / dt));
    scene.Reset(world.GetRoad(), world.GetId(ego), world.GetTime(), dt, GetName());
    NearestNeighbours(world, ego, m_set, m_neighbours);
    for (uint32_t i : m_neighbours)
    {
        Trajectory& tr = scene.Add(world.GetId(i),
                                   world.GetType(i),
                                   world.GetDesiredSpeed(i),
                                   world.GetLength(i));
        const double s0 = world.GetPosition(i);
        const double v0 = world.GetSpeed(i);
        const double a = world.GetParams(i).IsObstacle() ? 0.0 : AssumedAcceleration(world, i);
        const uint32_t lane = world.GetLane(i);
        // Constant acceleration until the vehicle stops (never backwards).
        const double tStop = a < 0.0 ? -v0 / a : INFINITY;
        for (uint32_t k = 0; k <= steps; ++k)
        {
            double t = k * dt;
            if (t < tStop)
            {
                tr.Append(s0 + v0 * t + 0.5 * a * t * t, lane, v0 + a * t, a);
            }
            else
            {
                tr.Append(s0 + 0.5 * v0 * tStop, lane, 0.0, 0.0);
            }
        }
    }
}

} // namespace ns3
