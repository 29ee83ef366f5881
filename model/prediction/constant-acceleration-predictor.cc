/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "constant-acceleration-predictor.h"

namespace ns3
{

ConstantAccelerationPredictor::ConstantAccelerationPredictor(uint32_t samples,
                                                             double period,
                                                             NeighbourSet set)
    : ConstantSpeedPredictor(period, set),
      m_samples(samples),
      m_period(period)
{
}

void
ConstantAccelerationPredictor::Observe(const TrafficState& world)
{
    if (!m_initialised)
    {
        m_history.Reset(world.GetN(), m_samples, m_period);
        m_initialised = true;
    }
    for (uint32_t i = 0; i < world.GetN(); ++i)
    {
        m_history.Set(world.GetId(i), world.GetSpeed(i));
    }
    m_history.Advance();
}

double
ConstantAccelerationPredictor::AssumedAcceleration(const TrafficState& world, uint32_t i) const
{
    return m_history.EstimateAcceleration(world.GetId(i));
}

} // namespace ns3
