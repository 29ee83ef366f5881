/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "periodic-propagation-delay-model.h"

#include "periodic-propagation-loss-model.h"

#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/mobility-model.h"

#include <cmath>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("PeriodicPropagationDelayModel");

NS_OBJECT_ENSURE_REGISTERED(PeriodicPropagationDelayModel);

TypeId
PeriodicPropagationDelayModel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::PeriodicPropagationDelayModel")
            .SetParent<PropagationDelayModel>()
            .SetGroupName("IntentSharing")
            .AddConstructor<PeriodicPropagationDelayModel>()
            .AddAttribute("RoadLength",
                          "Period L of the road along x [m]",
                          DoubleValue(5000.0),
                          MakeDoubleAccessor(&PeriodicPropagationDelayModel::m_length),
                          MakeDoubleChecker<double>(1.0))
            .AddAttribute("Speed",
                          "The propagation speed [m/s]",
                          DoubleValue(299792458.0),
                          MakeDoubleAccessor(&PeriodicPropagationDelayModel::m_speed),
                          MakeDoubleChecker<double>(1.0));
    return tid;
}

PeriodicPropagationDelayModel::PeriodicPropagationDelayModel()
    : m_length(5000.0),
      m_speed(299792458.0)
{
    NS_LOG_FUNCTION(this);
}

PeriodicPropagationDelayModel::~PeriodicPropagationDelayModel()
{
    NS_LOG_FUNCTION(this);
}

double
PeriodicPropagationDelayModel::GetRoadLength() const
{
    return m_length;
}

Time
PeriodicPropagationDelayModel::GetDelay(Ptr<MobilityModel> a, Ptr<MobilityModel> b) const
{
    return GetDelay(a->GetPosition(), b->GetPosition());
}

Time
PeriodicPropagationDelayModel::GetDelay(const Vector& pa, const Vector& pb) const
{
    // MobilityModel::GetDistanceFrom is CalculateDistance of the two positions.
    double distance;
    if (std::abs(pb.x - pa.x) <= 0.5 * m_length)
    {
        distance = CalculateDistance(pa, pb);
    }
    else
    {
        distance =
            CalculateDistance(pa, PeriodicPropagationLossModel::MinimumImage(pa, pb, m_length));
    }
    double seconds = distance / m_speed;
    return SecondsToTime(seconds);
}

Time
PeriodicPropagationDelayModel::SecondsToTime(double seconds)
{
    if (Time::GetResolution() == Time::NS && seconds >= 0.0 && seconds < 1.0)
    {
        const double ns = seconds * 1e9;
        const double whole = std::floor(ns);
        const double fraction = ns - whole;
        if (std::abs(fraction - 0.5) > 1e-3)
        {
            return TimeStep(static_cast<uint64_t>(whole) + (fraction > 0.5 ? 1 : 0));
        }
    }
    return Seconds(seconds);
}

int64_t
PeriodicPropagationDelayModel::DoAssignStreams(int64_t stream)
{
    return 0;
}

} // namespace ns3
