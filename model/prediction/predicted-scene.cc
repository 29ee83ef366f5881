/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "predicted-scene.h"

namespace ns3
{

void
PredictedScene::Reset(const RoadGeometry& road,
                      uint32_t ego,
                      double t0,
                      double dt,
                      const char* source)
{
    m_road = road;
    m_ego = ego;
    m_t0 = t0;
    m_dt = dt;
    m_source = source;
    m_n = 0;
}

Trajectory&
PredictedScene::Add(uint32_t id, uint32_t type, double desiredSpeed, double length)
{
    if (m_n == m_trajectories.size())
    {
        m_trajectories.emplace_back();
        m_ids.push_back(0);
        m_types.push_back(0);
        m_v0.push_back(0.0);
    }
    m_ids[m_n] = id;
    m_types[m_n] = type;
    m_v0[m_n] = desiredSpeed;
    Trajectory& t = m_trajectories[m_n];
    t.Reset(id, length, m_t0, m_dt);
    ++m_n;
    return t;
}

uint32_t
PredictedScene::Find(uint32_t id) const
{
    for (uint32_t k = 0; k < m_n; ++k)
    {
        if (m_ids[k] == id)
        {
            return k;
        }
    }
    return NO_VEHICLE;
}

void
PredictedScene::AddWindow(const TrafficState& window, uint32_t only)
{
    m_members.clear();
    if (only == NO_VEHICLE)
    {
        for (uint32_t k = 0; k < window.GetN(); ++k)
        {
            m_members.push_back(k);
        }
    }
    else if (only < window.GetN())
    {
        m_members.push_back(only);
    }
    const auto m = static_cast<uint32_t>(m_members.size());
    m_unwrap.assign(m, 0.0);
    m_lastS.resize(m);
    for (uint32_t r = 0; r < m; ++r)
    {
        const uint32_t k = m_members[r];
        Trajectory& tr =
            Add(window.GetId(k), window.GetType(k), window.GetDesiredSpeed(k), window.GetLength(k));
        m_lastS[r] = window.GetPosition(k);
        tr.Append(m_lastS[r], window.GetLane(k), window.GetSpeed(k), window.GetAcceleration(k));
    }
}

void
PredictedScene::AppendWindow(const TrafficState& window)
{
    const RoadGeometry& road = window.GetRoad();
    const double half = 0.5 * road.GetLength();
    for (uint32_t r = 0; r < m_members.size(); ++r)
    {
        const uint32_t k = m_members[r];
        if (k >= window.GetN())
        {
            continue;
        }
        double s = window.GetPosition(k);
        if (road.IsPeriodic() && s < m_lastS[r] - half)
        {
            m_unwrap[r] += road.GetLength(); // crossed the seam
        }
        m_lastS[r] = s;
        GetTrajectory(r).Append(s + m_unwrap[r],
                                window.GetLane(k),
                                window.GetSpeed(k),
                                window.GetAcceleration(k));
    }
}

} // namespace ns3
