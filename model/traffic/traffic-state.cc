/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "traffic-state.h"

#include "ns3/abort.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace ns3
{

TrafficState::TrafficState(const RoadGeometry& road)
    : m_road(road)
{
    m_order.resize(road.GetTotalLanes());
}

void
TrafficState::Reset(const RoadGeometry& road)
{
    m_road = road;
    m_time = 0.0;
    m_step = 0;
    for (auto* v : {&m_s, &m_v, &m_acc, &m_v0, &m_T, &m_a, &m_b, &m_s0, &m_len, &m_lastChange})
    {
        v->clear();
    }
    for (auto* v : {&m_id, &m_type, &m_lane, &m_rank, &m_phase})
    {
        v->clear();
    }
    m_frozen.clear();
    m_directed.clear();
    m_profile.clear();
    m_obstacles.clear();
    if (m_order.size() < road.GetTotalLanes())
    {
        m_order.resize(road.GetTotalLanes());
    }
    for (auto& lane : m_order)
    {
        lane.clear();
    }
}

void
TrafficState::SetTypes(const std::vector<VehicleParams>& types)
{
    m_types = types;
}

uint32_t
TrafficState::Add(const VehicleInit& init)
{
    NS_ABORT_MSG_IF(init.type >= m_types.size(),
                    "TrafficState::Add: unknown vehicle type " << init.type);
    NS_ABORT_MSG_IF(init.direction >= m_road.GetDirections() ||
                        init.lane >= m_road.GetLanesPerDirection(),
                    "TrafficState::Add: lane " << init.lane << " of direction " << init.direction
                                               << " is outside the road");
    const VehicleParams& p = m_types[init.type];
    auto i = static_cast<uint32_t>(m_s.size());
    m_id.push_back(init.id);
    m_type.push_back(init.type);
    m_s.push_back(m_road.Wrap(init.position));
    m_v.push_back(init.speed);
    m_acc.push_back(0.0);
    m_v0.push_back(init.desiredSpeed);
    m_T.push_back(p.timeGap);
    m_a.push_back(p.maxAcceleration);
    m_b.push_back(p.comfortableDeceleration);
    m_s0.push_back(p.minimumGap);
    m_len.push_back(p.length);
    m_lane.push_back(m_road.GlobalLane(init.direction, init.lane));
    m_rank.push_back(0);
    m_phase.push_back(init.lanePhase);
    m_lastChange.push_back(-std::numeric_limits<double>::infinity());
    m_frozen.push_back(0);
    m_directed.push_back(-1);
    m_profile.emplace_back();
    m_order[m_lane[i]].push_back(i);
    if (p.IsObstacle())
    {
        m_obstacles.push_back(i);
    }
    return i;
}

void
TrafficState::Rerank(uint32_t globalLane)
{
    const auto& lane = m_order[globalLane];
    for (uint32_t r = 0; r < lane.size(); ++r)
    {
        m_rank[lane[r]] = r;
    }
}

void
TrafficState::SortLanes()
{
    for (uint32_t l = 0; l < m_order.size(); ++l)
    {
        auto& lane = m_order[l];
        // Insertion sort: the lists are nearly sorted after a step (at most a vehicle that
        // crossed the seam moves from the end to the front), so this is linear in practice.
        for (size_t k = 1; k < lane.size(); ++k)
        {
            uint32_t x = lane[k];
            double sx = m_s[x];
            size_t j = k;
            while (j > 0 && (m_s[lane[j - 1]] > sx || (m_s[lane[j - 1]] == sx && lane[j - 1] > x)))
            {
                lane[j] = lane[j - 1];
                --j;
            }
            lane[j] = x;
        }
        Rerank(l);
    }
}

void
TrafficState::CopyWindow(const TrafficState& src,
                         const std::vector<uint32_t>& indices,
                         const RoadGeometry& road)
{
    Reset(road);
    m_types = src.m_types;
    m_time = src.m_time;
    m_step = src.m_step;
    for (uint32_t j : indices)
    {
        auto i = static_cast<uint32_t>(m_s.size());
        m_id.push_back(src.m_id[j]);
        m_type.push_back(src.m_type[j]);
        m_s.push_back(road.Wrap(src.m_s[j]));
        m_v.push_back(src.m_v[j]);
        m_acc.push_back(src.m_acc[j]);
        m_v0.push_back(src.m_v0[j]);
        m_T.push_back(src.m_T[j]);
        m_a.push_back(src.m_a[j]);
        m_b.push_back(src.m_b[j]);
        m_s0.push_back(src.m_s0[j]);
        m_len.push_back(src.m_len[j]);
        m_lane.push_back(src.m_lane[j]);
        m_rank.push_back(0);
        m_phase.push_back(src.m_phase[j]);
        m_lastChange.push_back(src.m_lastChange[j]);
        m_frozen.push_back(src.m_frozen[j]);
        m_directed.push_back(src.m_directed[j]);
        m_profile.push_back(src.m_profile[j]);
        m_order[m_lane[i]].push_back(i);
        if (m_types[m_type[i]].IsObstacle())
        {
            m_obstacles.push_back(i);
        }
    }
    SortLanes();
}

uint32_t
TrafficState::IndexOf(uint32_t id) const
{
    // The road's own state: vehicle k has identifier k (the population numbers them so).
    if (id < m_id.size() && m_id[id] == id)
    {
        return id;
    }
    // Identifiers are appended in ascending order by the population and by CopyWindow.
    auto it = std::lower_bound(m_id.begin(), m_id.end(), id);
    if (it != m_id.end() && *it == id)
    {
        return static_cast<uint32_t>(it - m_id.begin());
    }
    for (uint32_t i = 0; i < m_id.size(); ++i)
    {
        if (m_id[i] == id)
        {
            return i;
        }
    }
    return NONE;
}

uint32_t
TrafficState::Leader(uint32_t i) const
{
    const auto& lane = m_order[m_lane[i]];
    uint32_t r = m_rank[i] + 1;
    if (r < lane.size())
    {
        return lane[r];
    }
    return (m_road.IsPeriodic() && lane.size() > 1) ? lane[0] : NONE;
}

uint32_t
TrafficState::Follower(uint32_t i) const
{
    const auto& lane = m_order[m_lane[i]];
    uint32_t r = m_rank[i];
    if (r > 0)
    {
        return lane[r - 1];
    }
    return (m_road.IsPeriodic() && lane.size() > 1) ? lane.back() : NONE;
}

size_t
TrafficState::FirstAhead(uint32_t globalLane, double s) const
{
    const auto& lane = m_order[globalLane];
    auto it = std::upper_bound(lane.begin(), lane.end(), s, [this](double x, uint32_t j) {
        return x < m_s[j];
    });
    return static_cast<size_t>(it - lane.begin());
}

uint32_t
TrafficState::LeaderAt(uint32_t globalLane, double s, uint32_t exclude) const
{
    const auto& lane = m_order[globalLane];
    size_t n = lane.size();
    size_t k = FirstAhead(globalLane, s);
    for (size_t tries = 0; tries < n; ++tries, ++k)
    {
        if (k == n)
        {
            if (!m_road.IsPeriodic())
            {
                return NONE;
            }
            k = 0;
        }
        if (lane[k] != exclude)
        {
            return lane[k];
        }
    }
    return NONE;
}

uint32_t
TrafficState::FollowerAt(uint32_t globalLane, double s, uint32_t exclude) const
{
    const auto& lane = m_order[globalLane];
    size_t n = lane.size();
    auto k = static_cast<long>(FirstAhead(globalLane, s)) - 1;
    for (size_t tries = 0; tries < n; ++tries, --k)
    {
        if (k < 0)
        {
            if (!m_road.IsPeriodic())
            {
                return NONE;
            }
            k = static_cast<long>(n) - 1;
        }
        if (lane[k] != exclude)
        {
            return lane[k];
        }
    }
    return NONE;
}

double
TrafficState::ObstacleAhead(uint32_t globalLane, double s) const
{
    double best = INFINITY;
    for (uint32_t o : m_obstacles)
    {
        if (m_lane[o] != globalLane)
        {
            continue;
        }
        double d = m_road.Ahead(s, m_s[o]);
        if (d > 0.0 || !m_road.IsPeriodic())
        {
            double gap = d - m_len[o];
            if (d > 0.0 && gap < best)
            {
                best = gap;
            }
        }
    }
    return best;
}

void
TrafficState::MoveToLane(uint32_t i, uint32_t lane)
{
    uint32_t from = m_lane[i];
    uint32_t to = GetDirection(i) * m_road.GetLanesPerDirection() + lane;
    if (from == to)
    {
        return;
    }
    auto& src = m_order[from];
    src.erase(src.begin() + m_rank[i]);
    Rerank(from);
    auto& dst = m_order[to];
    dst.insert(dst.begin() + FirstAhead(to, m_s[i]), i);
    m_lane[i] = to;
    Rerank(to);
    m_lastChange[i] = m_time;
}

uint64_t
TrafficState::Hash() const
{
    // FNV-1a over the bit patterns: equal only if the states are identical bit for bit.
    uint64_t h = 1469598103934665603ULL;
    auto mix = [&h](const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t k = 0; k < bytes; ++k)
        {
            h ^= p[k];
            h *= 1099511628211ULL;
        }
    };
    mix(m_id.data(), m_id.size() * sizeof(uint32_t));
    mix(m_s.data(), m_s.size() * sizeof(double));
    mix(m_v.data(), m_v.size() * sizeof(double));
    mix(m_acc.data(), m_acc.size() * sizeof(double));
    mix(m_lane.data(), m_lane.size() * sizeof(uint32_t));
    mix(&m_step, sizeof(m_step));
    return h;
}

} // namespace ns3
