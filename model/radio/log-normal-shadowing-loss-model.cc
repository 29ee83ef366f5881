/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "log-normal-shadowing-loss-model.h"

#include "periodic-image-mobility-model.h"

#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/mobility-model.h"
#include "ns3/random-variable-stream.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("LogNormalShadowingLossModel");

NS_OBJECT_ENSURE_REGISTERED(LogNormalShadowingLossModel);

TypeId
LogNormalShadowingLossModel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::LogNormalShadowingLossModel")
            .SetParent<PropagationLossModel>()
            .SetGroupName("IntentSharing")
            .AddConstructor<LogNormalShadowingLossModel>()
            .AddAttribute("StandardDeviation",
                          "Standard deviation of the shadowing [dB] (TR 36.885: 3 dB in line of "
                          "sight)",
                          DoubleValue(3.0),
                          MakeDoubleAccessor(&LogNormalShadowingLossModel::m_sigma),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("DecorrelationDistance",
                          "0: a new draw at every call (per frame and receiver); > 0: one "
                          "value per link, correlated over this change of the pair's distance "
                          "(TR 36.885: 25 m on a freeway) [m]",
                          DoubleValue(0.0),
                          MakeDoubleAccessor(&LogNormalShadowingLossModel::m_decorrelation),
                          MakeDoubleChecker<double>(0.0));
    return tid;
}

LogNormalShadowingLossModel::LogNormalShadowingLossModel()
    : m_sigma(3.0),
      m_decorrelation(0.0),
      m_normal(CreateObject<NormalRandomVariable>())
{
    NS_LOG_FUNCTION(this);
    m_normal->SetAttribute("Mean", DoubleValue(0.0));
    m_normal->SetAttribute("Variance", DoubleValue(1.0));
}

LogNormalShadowingLossModel::~LogNormalShadowingLossModel()
{
    NS_LOG_FUNCTION(this);
}

void
LogNormalShadowingLossModel::DoDispose()
{
    m_normal = nullptr;
    m_links.clear();
    PropagationLossModel::DoDispose();
}

double
LogNormalShadowingLossModel::Step(double previous,
                                  double distanceChange,
                                  double decorrelation,
                                  double sigma,
                                  double normal)
{
    const double rho = std::exp(-std::abs(distanceChange) / decorrelation);
    return rho * previous + std::sqrt(std::max(0.0, 1.0 - rho * rho)) * sigma * normal;
}

std::size_t
LogNormalShadowingLossModel::GetLinkCount() const
{
    return m_links.size();
}

double
LogNormalShadowingLossModel::DoCalcRxPower(double txPowerDbm,
                                           Ptr<MobilityModel> a,
                                           Ptr<MobilityModel> b) const
{
    if (m_decorrelation <= 0.0)
    {
        return txPowerDbm + m_sigma * m_normal->GetValue();
    }
    const double distance = a->GetDistanceFrom(b);
    const auto pa =
        reinterpret_cast<uintptr_t>(PeekPointer(PeriodicImageMobilityModel::SourceOf(a)));
    const auto pb =
        reinterpret_cast<uintptr_t>(PeekPointer(PeriodicImageMobilityModel::SourceOf(b)));
    const PairKey key{std::min(pa, pb), std::max(pa, pb)};
    auto it = m_links.find(key);
    if (it == m_links.end())
    {
        const double s = m_sigma * m_normal->GetValue();
        m_links.emplace(key, Link{s, distance});
        return txPowerDbm + s;
    }
    Link& link = it->second;
    const double change = distance - link.distance;
    if (change != 0.0)
    {
        // No draw when the distance has not changed (the same instant seen from both ends).
        link.shadowing =
            Step(link.shadowing, change, m_decorrelation, m_sigma, m_normal->GetValue());
        link.distance = distance;
    }
    return txPowerDbm + link.shadowing;
}

int64_t
LogNormalShadowingLossModel::DoAssignStreams(int64_t stream)
{
    m_normal->SetStream(stream);
    return 1;
}

} // namespace ns3
