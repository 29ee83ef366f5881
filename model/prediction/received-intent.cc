/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "received-intent.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ns3
{

uint32_t
ReceivedIntent::GuessType(double length, const std::vector<VehicleParams>& types)
{
    uint32_t best = 0;
    double bestError = std::numeric_limits<double>::infinity();
    for (uint32_t k = 0; k < types.size(); ++k)
    {
        // Obstacles do not send Intents; a stopped car must not be taken for one.
        if (types[k].IsObstacle())
        {
            continue;
        }
        double error = std::abs(types[k].length - length);
        if (error < bestError)
        {
            bestError = error;
            best = k;
        }
    }
    return best;
}

Ptr<const ReceivedIntent>
ReceivedIntent::Create(const MscmMessage& msg,
                       const RoadGeometry& road,
                       const std::vector<VehicleParams>& types,
                       double gridStep)
{
    const uint32_t lanes = road.GetLanesPerDirection();
    const MscmVehicleState& st = msg.state;
    if (msg.type != MscmMessage::INTENT || st.direction >= road.GetDirections() ||
        st.lane >= lanes || !std::isfinite(msg.timestamp) || !std::isfinite(st.position) ||
        !std::isfinite(st.speed) || !(st.speed >= 0.0) || !std::isfinite(st.length) ||
        !(st.length >= 0.0))
    {
        return nullptr;
    }
    for (size_t k = 0; k < msg.trajectory.size(); ++k)
    {
        const MscmTrajectoryPoint& p = msg.trajectory[k];
        if (!std::isfinite(p.t) || !std::isfinite(p.s) || !std::isfinite(p.v) || !(p.v >= 0.0) ||
            p.lane >= lanes || (k > 0 && !(p.t > msg.trajectory[k - 1].t)))
        {
            return nullptr;
        }
    }

    Ptr<ReceivedIntent> intent(new ReceivedIntent(), false);
    intent->m_sender = msg.source;
    intent->m_timestamp = msg.timestamp;
    intent->m_direction = st.direction;
    intent->m_length = st.length;
    intent->m_type = GuessType(st.length, types);
    intent->m_points.reserve(msg.trajectory.size() + 1);
    auto append = [&intent, &road](double t, double s, double v, uint32_t lane) {
        auto& pts = intent->m_points;
        // Unwrap: continue from the previous point by the minimum-image distance, so that
        // wrapped and unwrapped senders give the same continuous trajectory.
        double u = pts.empty() ? road.Wrap(s) : pts.back().s + road.Signed(pts.back().s, s);
        pts.push_back({t, u, v, lane});
    };
    if (msg.trajectory.empty() || msg.timestamp < msg.trajectory.front().t)
    {
        append(msg.timestamp, st.position, st.speed, st.lane);
    }
    for (const MscmTrajectoryPoint& p : msg.trajectory)
    {
        append(p.t, p.s, p.v, p.lane);
    }
    if (gridStep > 0.0 && std::isfinite(gridStep))
    {
        intent->FillGrid(gridStep);
    }
    return intent;
}

void
ReceivedIntent::FillGrid(double gridStep)
{
    const double t0 = m_points.front().t;
    const double t1 = m_points.back().t;
    // Times far from the clock's range or a table larger than a long plan's: no table.
    constexpr double MAX_INDEX = 4503599627370496.0; // 2^52: grid indices stay exact
    constexpr double MAX_POINTS = 100000.0;
    if (!(std::abs(t0 / gridStep) < MAX_INDEX && std::abs(t1 / gridStep) < MAX_INDEX &&
          (t1 - t0) / gridStep < MAX_POINTS))
    {
        return;
    }
    // Grid indices of the times within [t0, t1) (the rounding of k * gridStep decides, so the
    // bounds are found from a guess and checked on the products themselves).
    auto k = static_cast<int64_t>(std::floor(t0 / gridStep));
    while (static_cast<double>(k) * gridStep < t0)
    {
        ++k;
    }
    while (static_cast<double>(k - 1) * gridStep >= t0)
    {
        --k;
    }
    m_gridStep = gridStep;
    m_gridInverse = 1.0 / gridStep;
    m_gridFirst = k;
    m_grid.clear();
    for (double t = static_cast<double>(k) * gridStep; t < t1;
         t = static_cast<double>(++k) * gridStep)
    {
        GridPoint g;
        g.a = Interpolate(t, g.s, g.v, g.lane);
        m_grid.push_back(g);
    }
}

double
ReceivedIntent::At(double t, double& s, double& v, uint32_t& lane) const
{
    if (!m_grid.empty())
    {
        // A time of the traffic's clock reads the table; any other time is computed.
        // The index is a guess (any rounding will do); the product of the clock decides.
        const double r = std::floor(t * m_gridInverse + 0.5) - static_cast<double>(m_gridFirst);
        if (r >= 0.0 && r < static_cast<double>(m_grid.size()) &&
            static_cast<double>(m_gridFirst + static_cast<int64_t>(r)) * m_gridStep == t)
        {
            const GridPoint& g = m_grid[static_cast<size_t>(r)];
            s = g.s;
            v = g.v;
            lane = g.lane;
            return g.a;
        }
    }
    return Interpolate(t, s, v, lane);
}

double
ReceivedIntent::Interpolate(double t, double& s, double& v, uint32_t& lane) const
{
    const Point& first = m_points.front();
    if (t < first.t)
    {
        s = first.s + first.v * (t - first.t);
        v = first.v;
        lane = first.lane;
        return 0.0;
    }
    const Point& last = m_points.back();
    if (t >= last.t)
    {
        s = last.s + last.v * (t - last.t);
        v = last.v;
        lane = last.lane;
        return 0.0;
    }
    // The first point strictly after t; its predecessor is at or before t.
    auto it = std::upper_bound(m_points.begin(), m_points.end(), t, [](double x, const Point& p) {
        return x < p.t;
    });
    const Point& p1 = *it;
    const Point& p0 = *(it - 1);
    lane = p0.lane;
    const double h = p1.t - p0.t;
    const double x = (t - p0.t) / h;
    const double x2 = x * x;
    const double x3 = x2 * x;
    const double ds = p1.s - p0.s;
    // Hermite basis written around s0 (h00 + h01 = 1) to keep the digits of large positions.
    s = p0.s + (x3 - 2.0 * x2 + x) * h * p0.v + (-2.0 * x3 + 3.0 * x2) * ds + (x3 - x2) * h * p1.v;
    v = (3.0 * x2 - 4.0 * x + 1.0) * p0.v + (-6.0 * x2 + 6.0 * x) * ds / h +
        (3.0 * x2 - 2.0 * x) * p1.v;
    double a = ((6.0 * x - 4.0) * p0.v + (-12.0 * x + 6.0) * ds / h + (6.0 * x - 2.0) * p1.v) / h;
    // Quantised or stopping trajectories can make the cubic overshoot: a vehicle never moves
    // backwards nor leaves the stretch between its two announced positions.
    s = std::min(std::max(s, std::min(p0.s, p1.s)), std::max(p0.s, p1.s));
    v = std::max(v, 0.0);
    return a;
}

bool
ReceivedIntent::Compare(const std::vector<MscmTrajectoryPoint>& plan,
                        const RoadGeometry& road,
                        double& maxDs,
                        double& maxDv) const
{
    maxDs = 0.0;
    maxDv = 0.0;
    bool laneDiffers = false;
    for (const MscmTrajectoryPoint& p : plan)
    {
        double s;
        double v;
        uint32_t lane;
        At(p.t, s, v, lane);
        maxDs = std::max(maxDs, std::abs(road.Signed(road.Wrap(s), road.Wrap(p.s))));
        maxDv = std::max(maxDv, std::abs(v - p.v));
        laneDiffers = laneDiffers || lane != p.lane;
    }
    return laneDiffers;
}

} // namespace ns3
