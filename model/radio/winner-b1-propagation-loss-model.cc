/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "winner-b1-propagation-loss-model.h"

#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/mobility-model.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("WinnerB1PropagationLossModel");

NS_OBJECT_ENSURE_REGISTERED(WinnerB1PropagationLossModel);

namespace
{
/// The speed of light as WINNER+ writes the breakpoint distance [m/s].
const double SPEED_OF_LIGHT = 3.0e8;
} // namespace

TypeId
WinnerB1PropagationLossModel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::WinnerB1PropagationLossModel")
            .SetParent<PropagationLossModel>()
            .SetGroupName("IntentSharing")
            .AddConstructor<WinnerB1PropagationLossModel>()
            .AddAttribute("Frequency",
                          "Carrier frequency [Hz] (5.89 GHz, the value of several 802.11p "
                          "studies, changes the loss by 0.002 dB beyond the breakpoint)",
                          DoubleValue(5.9e9),
                          MakeDoubleAccessor(&WinnerB1PropagationLossModel::m_frequency),
                          MakeDoubleChecker<double>(1e6))
            .AddAttribute("AntennaHeight",
                          "Antenna height above the node's z [m]",
                          DoubleValue(1.5),
                          MakeDoubleAccessor(&WinnerB1PropagationLossModel::m_antennaHeight),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("EnvironmentHeight",
                          "Effective environment height subtracted from the antenna heights in "
                          "the breakpoint distance and the far branch [m]",
                          DoubleValue(0.5),
                          MakeDoubleAccessor(&WinnerB1PropagationLossModel::m_environmentHeight),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("MinDistance",
                          "Shorter distances are taken as this one (TR 36.885 uses the loss at "
                          "3 m below 3 m) [m]",
                          DoubleValue(3.0),
                          MakeDoubleAccessor(&WinnerB1PropagationLossModel::m_minDistance),
                          MakeDoubleChecker<double>(1e-3));
    return tid;
}

WinnerB1PropagationLossModel::WinnerB1PropagationLossModel()
    : m_frequency(5.9e9),
      m_antennaHeight(1.5),
      m_environmentHeight(0.5),
      m_minDistance(3.0)
{
    NS_LOG_FUNCTION(this);
}

WinnerB1PropagationLossModel::~WinnerB1PropagationLossModel()
{
    NS_LOG_FUNCTION(this);
}

double
WinnerB1PropagationLossModel::EffectiveHeight(double z) const
{
    const double h = z + m_antennaHeight - m_environmentHeight;
    NS_ABORT_MSG_UNLESS(h > 0.0,
                        "WinnerB1PropagationLossModel: the effective antenna height "
                            << h << " m (z " << z << " + AntennaHeight " << m_antennaHeight
                            << " - EnvironmentHeight " << m_environmentHeight
                            << ") must be positive");
    return h;
}

double
WinnerB1PropagationLossModel::GetBreakpointDistance(double txZ, double rxZ) const
{
    return 4.0 * EffectiveHeight(txZ) * EffectiveHeight(rxZ) * m_frequency / SPEED_OF_LIGHT;
}

double
WinnerB1PropagationLossModel::GetFreeSpaceLoss(double distance) const
{
    const double d = std::max(distance, m_minDistance);
    return 20.0 * std::log10(d) + 46.4 + 20.0 * std::log10(m_frequency / 5e9);
}

double
WinnerB1PropagationLossModel::GetLoss(double distance, double txZ, double rxZ) const
{
    const double d = std::max(distance, m_minDistance);
    const double fc = m_frequency / 1e9;
    const double hTx = EffectiveHeight(txZ);
    const double hRx = EffectiveHeight(rxZ);
    const double breakpoint = 4.0 * hTx * hRx * m_frequency / SPEED_OF_LIGHT;
    double loss;
    if (d < breakpoint)
    {
        loss = 22.7 * std::log10(d) + 27.0 + 20.0 * std::log10(fc);
    }
    else
    {
        loss = 40.0 * std::log10(d) + 7.56 - 17.3 * std::log10(hTx) - 17.3 * std::log10(hRx) +
               2.7 * std::log10(fc);
    }
    return std::max(loss, GetFreeSpaceLoss(d));
}

double
WinnerB1PropagationLossModel::DoCalcRxPower(double txPowerDbm,
                                            Ptr<MobilityModel> a,
                                            Ptr<MobilityModel> b) const
{
    const Vector pa = a->GetPosition();
    const Vector pb = b->GetPosition();
    const double distance = std::hypot(pb.x - pa.x, pb.y - pa.y);
    return txPowerDbm - GetLoss(distance, pa.z, pb.z);
}

int64_t
WinnerB1PropagationLossModel::DoAssignStreams(int64_t /* stream */)
{
    return 0;
}

} // namespace ns3
