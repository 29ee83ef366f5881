/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-wifi-phy.h"

#include "highway-wifi-channel.h"

#include "ns3/interference-helper.h"
#include "ns3/log.h"
#include "ns3/simulator.h"
#include "ns3/wifi-phy-state-helper.h"
#include "ns3/wifi-ppdu.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayWifiPhy");

NS_OBJECT_ENSURE_REGISTERED(HighwayWifiPhy);

TypeId
HighwayWifiPhy::GetTypeId()
{
    static TypeId tid = TypeId("ns3::HighwayWifiPhy")
                            .SetParent<YansWifiPhy>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<HighwayWifiPhy>();
    return tid;
}

HighwayWifiPhy::HighwayWifiPhy()
{
    NS_LOG_FUNCTION(this);
}

HighwayWifiPhy::~HighwayWifiPhy()
{
    NS_LOG_FUNCTION(this);
}

void
HighwayWifiPhy::DoDispose()
{
    NS_LOG_FUNCTION(this);
    m_highwayChannel = nullptr;
    YansWifiPhy::DoDispose();
}

void
HighwayWifiPhy::SetHighwayChannel(Ptr<HighwayWifiChannel> channel)
{
    NS_LOG_FUNCTION(this << channel);
    m_highwayChannel = channel;
    m_highwayChannel->Add(this);
}

Ptr<Channel>
HighwayWifiPhy::GetChannel() const
{
    return m_highwayChannel;
}

void
HighwayWifiPhy::StartTx(Ptr<const WifiPpdu> ppdu, const WifiTxVector& txVector)
{
    NS_LOG_FUNCTION(this << ppdu);
    NS_ABORT_MSG_IF(!m_highwayChannel, "HighwayWifiPhy: no HighwayWifiChannel set");
    // The same power as YansWifiPhy::StartTx hands to its channel.
    m_highwayChannel->Send(this, ppdu, GetTxPowerForTransmission(ppdu) + GetTxGain());
}

} // namespace ns3

namespace ns3
{

void
HighwayWifiPhy::ReceiveInterference(Ptr<const WifiPpdu> ppdu,
                                    const WifiTxVector& txVector,
                                    Time duration,
                                    double rxPowerW)
{
    NS_LOG_FUNCTION(this << ppdu << duration << rxPowerW);
    // The dummy band of YANS, as YansWifiChannel::Receive builds it.
    RxPowerWattPerChannelBand rxPowersW;
    rxPowersW.insert({std::make_pair(0, 0), rxPowerW});
    m_interference->Add(ppdu, txVector, duration, rxPowersW);
    // What a failed preamble detection does (PhyEntity::DropPreambleEvent): a signal that
    // outlasts the current busy period may hold the medium busy (the CCA threshold for a PPDU
    // is the CCA sensitivity); without it the MAC would see an idle medium earlier than stock.
    if (!IsStateSleep() && !IsStateOff() && duration > m_state->GetDelayUntilIdle())
    {
        SwitchMaybeToCcaBusy(ppdu);
    }
}

Ptr<ErrorRateModel>
HighwayWifiPhy::GetErrorRateModel() const
{
    return m_interference->GetErrorRateModel();
}

} // namespace ns3
