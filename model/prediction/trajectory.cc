/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "trajectory.h"

#include <cmath>

namespace ns3
{

void
Trajectory::Reset(uint32_t vehicleId, double length, double t0, double dt)
{
    m_id = vehicleId;
    m_length = length;
    m_t0 = t0;
    m_dt = dt;
    m_points.clear();
}

void
Trajectory::Append(double s, uint32_t lane, double v, double a)
{
    TrajectoryPoint p;
    p.t = m_t0 + m_points.size() * m_dt;
    p.s = s;
    p.lane = lane;
    p.v = v;
    p.a = a;
    m_points.push_back(p);
}

double
Trajectory::GetEndTime() const
{
    return m_points.empty() ? m_t0 : m_points.back().t;
}

TrajectoryPoint
Trajectory::At(double t) const
{
    if (m_points.empty())
    {
        return TrajectoryPoint();
    }
    const double x = (t - m_t0) / m_dt;
    if (x <= 0.0)
    {
        TrajectoryPoint p = m_points.front();
        p.s += p.v * (t - p.t);
        p.t = t;
        return p;
    }
    auto k = static_cast<size_t>(std::floor(x + 1e-9));
    if (k + 1 >= m_points.size())
    {
        TrajectoryPoint p = m_points.back();
        p.s += p.v * (t - p.t);
        p.t = t;
        return p;
    }
    const TrajectoryPoint& p0 = m_points[k];
    const TrajectoryPoint& p1 = m_points[k + 1];
    double w = x - static_cast<double>(k);
    if (w < 1e-9)
    {
        TrajectoryPoint p = p0;
        p.t = t;
        return p;
    }
    TrajectoryPoint p = p0;
    p.t = t;
    p.s = p0.s + w * (p1.s - p0.s);
    p.v = p0.v + w * (p1.v - p0.v);
    return p;
}

double
Trajectory::Gap(const RoadGeometry& road, const Trajectory& rear, const Trajectory& front, double t)
{
    return road.Ahead(rear.At(t).s, front.At(t).s) - front.GetLength();
}

} // namespace ns3
