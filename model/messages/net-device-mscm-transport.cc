/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "net-device-mscm-transport.h"

#include "ns3/abort.h"
#include "ns3/log.h"
#include "ns3/node.h"
#include "ns3/simulator.h"
#include "ns3/uinteger.h"

#include <algorithm>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("NetDeviceMscmTransport");

NS_OBJECT_ENSURE_REGISTERED(NetDeviceMscmTransport);

TypeId
NetDeviceMscmTransport::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::NetDeviceMscmTransport")
            .SetParent<MscmTransport>()
            .SetGroupName("IntentSharing")
            .AddConstructor<NetDeviceMscmTransport>()
            .AddAttribute("MaxJitter",
                          "Each message leaves after a uniform random delay in [0, MaxJitter), "
                          "so that vehicles deciding on the same traffic step do not all seize "
                          "the idle channel at the same instant; a vehicle's own messages leave "
                          "in the order it created them (never before its previous one), as a "
                          "MAC queue keeps them",
                          TimeValue(MilliSeconds(10)),
                          MakeTimeAccessor(&NetDeviceMscmTransport::m_maxJitter),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("Protocol",
                          "Protocol number (EtherType in the LLC/SNAP header) of MSCM frames",
                          UintegerValue(0x88b5),
                          MakeUintegerAccessor(&NetDeviceMscmTransport::m_protocol),
                          MakeUintegerChecker<uint16_t>())
            .AddTraceSource("Impersonated",
                            "A received frame claims as its source a vehicle whose device did "
                            "not transmit it (nothing authenticates the identifier: J3186 "
                            "relies on IEEE 1609.2, which is not modelled; the message is "
                            "handled as any other, this trace only counts it)",
                            MakeTraceSourceAccessor(&NetDeviceMscmTransport::m_impersonatedTrace),
                            "ns3::NetDeviceMscmTransport::ImpersonatedTracedCallback");
    return tid;
}

NetDeviceMscmTransport::NetDeviceMscmTransport()
    : m_random(CreateObject<UniformRandomVariable>())
{
    NS_LOG_FUNCTION(this);
}

NetDeviceMscmTransport::~NetDeviceMscmTransport()
{
    NS_LOG_FUNCTION(this);
}

void
NetDeviceMscmTransport::DoDispose()
{
    m_device = nullptr;
    MscmTransport::DoDispose();
}

void
NetDeviceMscmTransport::SetDevice(Ptr<NetDevice> device)
{
    m_device = device;
}

int64_t
NetDeviceMscmTransport::AssignStreams(int64_t stream)
{
    m_random->SetStream(stream);
    return 1;
}

bool
NetDeviceMscmTransport::IsLoadedByMessages() const
{
    return true;
}

void
NetDeviceMscmTransport::Start()
{
    NS_ABORT_MSG_IF(!m_device,
                    "NetDeviceMscmTransport: vehicle " << GetVehicleId() << " has no device");
    m_running = true;
    m_device->GetNode()->RegisterProtocolHandler(
        MakeCallback(&NetDeviceMscmTransport::ReceiveFrame, this),
        m_protocol,
        m_device,
        false);
}

void
NetDeviceMscmTransport::Stop()
{
    if (m_running && m_device)
    {
        m_device->GetNode()->UnregisterProtocolHandler(
            MakeCallback(&NetDeviceMscmTransport::ReceiveFrame, this));
    }
    m_running = false;
}

void
NetDeviceMscmTransport::DoSend(Ptr<Packet> packet, const MscmMessage& m)
{
    if (!m_running)
    {
        return;
    }
    // A uniform delay spreads the vehicles that decide on one step; the vehicle's own
    // messages keep the order it created them in (a MAC queue does): never before the previous.
    const Time now = Simulator::Now();
    const Time departure =
        std::max(now + Seconds(m_random->GetValue(0.0, m_maxJitter.GetSeconds())), m_lastDeparture);
    m_lastDeparture = departure;
    Simulator::Schedule(departure - now, &NetDeviceMscmTransport::Transmit, this, packet);
}

void
NetDeviceMscmTransport::Transmit(Ptr<Packet> packet)
{
    if (m_running)
    {
        m_device->Send(packet, m_device->GetBroadcast(), m_protocol);
    }
}

void
NetDeviceMscmTransport::ReceiveFrame(Ptr<NetDevice> device,
                                     Ptr<const Packet> packet,
                                     uint16_t protocol,
                                     const Address& from,
                                     const Address& to,
                                     NetDevice::PacketType type)
{
    // The simulator knows who transmitted; the vehicle does not (nothing authenticates the
    // source identifier): traced, not acted upon.
    const MscmDecoder::Decoded& d = GetDecoder()->Decode(packet);
    if (d.message && !GetDecoder()->IsStation(d.message->source, from))
    {
        m_impersonatedTrace(GetVehicleId(), *d.message, from);
    }
    Receive(packet);
}

} // namespace ns3
