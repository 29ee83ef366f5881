/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "road-geometry.h"

#include "ns3/abort.h"

#include <cmath>
#include <string>

namespace ns3
{

RoadGeometry::RoadGeometry(double length,
                           uint32_t lanesPerDirection,
                           double laneWidth,
                           uint32_t directions,
                           bool periodic,
                           double medianWidth)
    : m_length(length),
      m_lanes(lanesPerDirection),
      m_laneWidth(laneWidth),
      m_directions(directions),
      m_periodic(periodic),
      m_median(medianWidth)
{
    const std::string error = Check(length, lanesPerDirection, laneWidth, directions, medianWidth);
    NS_ABORT_MSG_IF(!error.empty(), "RoadGeometry: " << error);
}

std::string
RoadGeometry::Check(double length,
                    uint32_t lanesPerDirection,
                    double laneWidth,
                    uint32_t directions,
                    double medianWidth)
{
    if (!(length > 0.0) || !std::isfinite(length))
    {
        return "the road length must be > 0 m (got " + std::to_string(length) + ")";
    }
    if (lanesPerDirection == 0)
    {
        return "at least one lane per direction is needed";
    }
    if (!(laneWidth > 0.0))
    {
        return "the lane width must be > 0 m";
    }
    if (directions == 0 || directions > 2)
    {
        return "one or two directions (got " + std::to_string(directions) + ")";
    }
    if (!(medianWidth >= 0.0))
    {
        return "the median width must be >= 0 m";
    }
    return "";
}

double
RoadGeometry::WrapOutside(double s) const
{
    if (s < 0.0 && s >= -m_length)
    {
        double w = s + m_length;
        return w >= m_length ? 0.0 : w; // a value just below zero can round to L itself
    }
    if (s >= m_length && s < 2.0 * m_length)
    {
        return s - m_length;
    }
    double w = std::fmod(s, m_length);
    if (w < 0.0)
    {
        w += m_length;
    }
    return w >= m_length ? 0.0 : w;
}

double
RoadGeometry::X(uint32_t direction, double s) const
{
    return direction == 0 ? s : m_length - s;
}

double
RoadGeometry::Y(uint32_t direction, double lane) const
{
    // Lane 0 is the outermost lane: the farthest from the median on the driver's right.
    double offset = 0.5 * m_median + (m_lanes - 0.5 - lane) * m_laneWidth;
    return direction == 0 ? -offset : offset;
}

} // namespace ns3
