/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "fleet-statistics.h"

namespace ns3
{

FleetStatistics::FleetStatistics(const TrafficState& state, const std::vector<uint8_t>& equipped)
{
    for (uint32_t g = 0; g < m_groups.size(); ++g)
    {
        m_groups[g].vehicleClass = g >= 2 ? VehicleParams::TRUCK : VehicleParams::CAR;
        m_groups[g].equipped = g % 2 == 1;
    }
    m_groupOf.assign(state.GetN(), NONE);
    for (uint32_t i = 0; i < state.GetN(); ++i)
    {
        const VehicleParams& p = state.GetParams(i);
        if (p.IsObstacle())
        {
            continue;
        }
        const uint32_t id = state.GetId(i);
        if (id >= m_groupOf.size())
        {
            m_groupOf.resize(id + 1, NONE);
        }
        const bool e = equipped.empty() || (id < equipped.size() && equipped[id]);
        const uint32_t g = IndexOf(p.vehicleClass, e);
        m_groupOf[id] = static_cast<uint8_t>(g);
        ++m_groups[g].vehicles;
    }
}

void
FleetStatistics::Sample(const TrafficState& state)
{
    for (uint32_t i = 0; i < state.GetN(); ++i)
    {
        const uint32_t id = state.GetId(i);
        if (id < m_groupOf.size() && m_groupOf[id] != NONE)
        {
            Group& g = m_groups[m_groupOf[id]];
            ++g.samples;
            g.speedSum += state.GetSpeed(i);
        }
    }
}

void
FleetStatistics::CountLaneChange(uint32_t id)
{
    if (id < m_groupOf.size() && m_groupOf[id] != NONE)
    {
        ++m_groups[m_groupOf[id]].laneChanges;
    }
}

std::vector<FleetStatistics::Group>
FleetStatistics::GetGroups() const
{
    std::vector<Group> out;
    for (const Group& g : m_groups)
    {
        if (g.vehicles > 0)
        {
            out.push_back(g);
        }
    }
    return out;
}

} // namespace ns3
