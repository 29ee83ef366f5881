/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "kinematic-history.h"

#include "ns3/abort.h"

#include <Eigen/Core>

namespace ns3
{

void
KinematicHistory::Reset(uint32_t vehicles, uint32_t samples, double period)
{
    NS_ABORT_MSG_IF(samples < 2 || !(period > 0.0),
                    "KinematicHistory: at least two samples (HistorySamples) and a period > 0");
    m_vehicles = vehicles;
    m_capacity = samples;
    m_period = period;
    m_head = 0;
    m_filled = 0;
    m_data.assign(static_cast<size_t>(vehicles) * samples, 0.0);
}

void
KinematicHistory::Set(uint32_t id, double speed)
{
    m_data[static_cast<size_t>(m_head) * m_vehicles + id] = speed;
}

void
KinematicHistory::Advance()
{
    m_head = (m_head + 1) % m_capacity;
    if (m_filled < m_capacity)
    {
        ++m_filled;
    }
}

void
KinematicHistory::Record(const std::vector<double>& speeds)
{
    for (uint32_t id = 0; id < m_vehicles && id < speeds.size(); ++id)
    {
        Set(id, speeds[id]);
    }
    Advance();
}

double
KinematicHistory::EstimateAcceleration(uint32_t id) const
{
    const uint32_t n = m_filled;
    if (n < 2 || id >= m_vehicles)
    {
        return 0.0;
    }
    // Oldest to newest: slot (head - n + k) mod capacity, time k * period.
    Eigen::ArrayXd v(n);
    for (uint32_t k = 0; k < n; ++k)
    {
        uint32_t slot = (m_head + m_capacity - n + k) % m_capacity;
        v[k] = m_data[static_cast<size_t>(slot) * m_vehicles + id];
    }
    Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(n, 0.0, (n - 1) * m_period);
    Eigen::ArrayXd dt = t - t.mean();
    return (dt * (v - v.mean())).sum() / (dt * dt).sum();
}

} // namespace ns3
