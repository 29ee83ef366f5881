/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "abstract-wifi-net-device.h"

#include "abstract-wifi-channel.h"

#include "ns3/log.h"
#include "ns3/node.h"
#include "ns3/random-variable-stream.h"
#include "ns3/simulator.h"
#include "ns3/uinteger.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("AbstractWifiNetDevice");

NS_OBJECT_ENSURE_REGISTERED(AbstractWifiNetDevice);

TypeId
AbstractWifiNetDevice::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::AbstractWifiNetDevice")
            .SetParent<NetDevice>()
            .SetGroupName("IntentSharing")
            .AddConstructor<AbstractWifiNetDevice>()
            .AddAttribute("Mtu",
                          "The MAC-level MTU (as WifiNetDevice's)",
                          UintegerValue(2296),
                          MakeUintegerAccessor(&AbstractWifiNetDevice::SetMtu,
                                               &AbstractWifiNetDevice::GetMtu),
                          MakeUintegerChecker<uint16_t>(1, 2296))
            .AddTraceSource("MacTx",
                            "A packet queued for transmission",
                            MakeTraceSourceAccessor(&AbstractWifiNetDevice::m_macTxTrace),
                            "ns3::Packet::TracedCallback")
            .AddTraceSource("MacTxDrop",
                            "A packet dropped by the MAC queue (full, or its lifetime expired)",
                            MakeTraceSourceAccessor(&AbstractWifiNetDevice::m_macTxDropTrace),
                            "ns3::Packet::TracedCallback")
            .AddTraceSource("MacRx",
                            "A packet received intact",
                            MakeTraceSourceAccessor(&AbstractWifiNetDevice::m_macRxTrace),
                            "ns3::Packet::TracedCallback")
            .AddTraceSource("PhyTxBegin",
                            "A frame's first bit on the air: packet, time it was queued, duration",
                            MakeTraceSourceAccessor(&AbstractWifiNetDevice::m_phyTxBeginTrace),
                            "ns3::AbstractWifiNetDevice::PhyTxBeginTracedCallback");
    return tid;
}

AbstractWifiNetDevice::AbstractWifiNetDevice()
    : m_station(0),
      m_ifIndex(0),
      m_mtu(2296),
      m_requested(false),
      m_transmitting(false),
      m_accessPending(false),
      m_accessToken(0)
{
    NS_LOG_FUNCTION(this);
    m_random = CreateObject<UniformRandomVariable>();
}

AbstractWifiNetDevice::~AbstractWifiNetDevice()
{
    NS_LOG_FUNCTION(this);
}

void
AbstractWifiNetDevice::DoDispose()
{
    ++m_accessToken; // a pending access event finds itself stale
    m_accessPending = false;
    m_queue.clear();
    m_channel = nullptr;
    m_node = nullptr;
    m_random = nullptr;
    m_rxCallback.Nullify();
    m_promiscCallback.Nullify();
    NetDevice::DoDispose();
}

void
AbstractWifiNetDevice::DoInitialize()
{
    // Txop::DoInitialize: a first backoff is drawn when the device starts.
    GenerateBackoff();
    NetDevice::DoInitialize();
}

void
AbstractWifiNetDevice::SetChannel(Ptr<AbstractWifiChannel> channel)
{
    m_channel = channel;
    m_station = channel->Add(this);
    m_backoff.SetTiming(channel->GetParameters().timing);
}

int64_t
AbstractWifiNetDevice::AssignStreams(int64_t stream)
{
    m_random->SetStream(stream);
    return 1;
}

void
AbstractWifiNetDevice::GenerateBackoff()
{
    const uint32_t cw = m_channel ? m_channel->GetParameters().cwMin : 15;
    m_backoff.Start(m_random->GetInteger(0, cw), Simulator::Now());
}

bool
AbstractWifiNetDevice::Send(Ptr<Packet> packet, const Address& dest, uint16_t protocolNumber)
{
    NS_LOG_FUNCTION(this << packet << dest << protocolNumber);
    NS_ABORT_MSG_IF(!m_channel, "AbstractWifiNetDevice: no channel");
    const AbstractWifiParameters& p = m_channel->GetParameters();
    const Time now = Simulator::Now();
    // WifiMacQueue: a full queue first drops its expired packets, then refuses the new one.
    DropExpired(now);
    if (m_queue.size() >= p.queueSize)
    {
        m_macTxDropTrace(packet);
        return false;
    }
    m_macTxTrace(packet);
    // ChannelAccessManager::NeedBackoffUponAccess (DCF): an empty queue, no access pending and
    // no backoff left -> immediate access after DIFS if the medium is idle, else a backoff.
    const MediumBusyIntervals& busy = m_channel->GetBusy(m_station);
    const DcfBackoff::LastRx rx = m_channel->GetLastRx(m_station);
    m_backoff.Update(busy, rx, now);
    if (m_queue.empty() && !m_requested && !m_transmitting && m_backoff.GetSlots() == 0)
    {
        if (busy.IsBusy(now))
        {
            GenerateBackoff();
        }
        else
        {
            m_backoff.StartImmediate(now);
        }
    }
    m_queue.push_back({packet, protocolNumber, now});
    if (!m_requested && !m_transmitting)
    {
        RequestAccess();
    }
    return true;
}

bool
AbstractWifiNetDevice::SendFrom(Ptr<Packet> packet,
                                const Address& source,
                                const Address& dest,
                                uint16_t protocolNumber)
{
    return Send(packet, dest, protocolNumber);
}

void
AbstractWifiNetDevice::DropExpired(Time now)
{
    const Time lifetime = m_channel->GetParameters().queueMaxDelay;
    while (!m_queue.empty() && m_queue.front().enqueued + lifetime <= now)
    {
        m_macTxDropTrace(m_queue.front().packet);
        m_queue.pop_front();
    }
}

void
AbstractWifiNetDevice::RequestAccess()
{
    m_requested = true;
    ScheduleAccess();
}

void
AbstractWifiNetDevice::ScheduleAccess()
{
    const Time end =
        m_backoff.GetEnd(m_channel->GetBusy(m_station), m_channel->GetLastRx(m_station));
    const Time at = std::max(end, Simulator::Now());
    if (m_accessPending && m_accessAt == at)
    {
        return;
    }
    // Rescheduled from another node's transmission as often as from our own: the event runs in
    // our node's context (as ns-3's PHY events do), and an earlier one is made stale by the
    // token (ScheduleWithContext gives no EventId to cancel).
    m_accessPending = true;
    m_accessAt = at;
    Simulator::ScheduleWithContext(m_node->GetId(),
                                   at - Simulator::Now(),
                                   &AbstractWifiNetDevice::AccessGranted,
                                   this,
                                   ++m_accessToken);
}

void
AbstractWifiNetDevice::NotifyMediumChanged()
{
    if (m_requested && !m_transmitting)
    {
        ScheduleAccess();
    }
}

void
AbstractWifiNetDevice::SettleBackoff(Time before)
{
    if (m_backoff.GetStart() < before)
    {
        m_backoff.Update(m_channel->GetBusy(m_station), m_channel->GetLastRx(m_station), before);
    }
}

void
AbstractWifiNetDevice::AccessGranted(uint64_t token)
{
    if (token != m_accessToken)
    {
        return; // rescheduled since
    }
    NS_LOG_FUNCTION(this);
    m_accessPending = false;
    const Time now = Simulator::Now();
    const AbstractWifiParameters& p = m_channel->GetParameters();
    DropExpired(now);
    m_requested = false;
    if (m_queue.empty())
    {
        return;
    }
    Item item = m_queue.front();
    m_queue.pop_front();
    m_backoff.Update(m_channel->GetBusy(m_station), m_channel->GetLastRx(m_station), now);
    const Time duration = p.GetTxDuration(item.packet->GetSize());
    m_transmitting = true;
    m_phyTxBeginTrace(item.packet, item.enqueued, duration);
    m_channel->Transmit(m_station, item.packet, item.protocol, duration);
}

void
AbstractWifiNetDevice::NotifyTxEnd()
{
    // Txop::NotifyChannelReleased: post-backoff, and the next frame asks for the medium.
    m_transmitting = false;
    GenerateBackoff();
    if (!m_queue.empty())
    {
        RequestAccess();
    }
}

void
AbstractWifiNetDevice::Receive(Ptr<const Packet> packet, uint16_t protocol, Mac48Address from)
{
    m_macRxTrace(packet);
    if (!m_promiscCallback.IsNull())
    {
        m_promiscCallback(this, packet, protocol, from, m_address, NetDevice::PACKET_BROADCAST);
    }
    if (!m_rxCallback.IsNull())
    {
        m_rxCallback(this, packet, protocol, from);
    }
}

uint32_t
AbstractWifiNetDevice::GetQueueLength() const
{
    return static_cast<uint32_t>(m_queue.size());
}

void
AbstractWifiNetDevice::SetIfIndex(const uint32_t index)
{
    m_ifIndex = index;
}

uint32_t
AbstractWifiNetDevice::GetIfIndex() const
{
    return m_ifIndex;
}

Ptr<Channel>
AbstractWifiNetDevice::GetChannel() const
{
    return m_channel;
}

void
AbstractWifiNetDevice::SetAddress(Address address)
{
    m_address = Mac48Address::ConvertFrom(address);
}

Address
AbstractWifiNetDevice::GetAddress() const
{
    return m_address;
}

bool
AbstractWifiNetDevice::SetMtu(const uint16_t mtu)
{
    m_mtu = mtu;
    return true;
}

uint16_t
AbstractWifiNetDevice::GetMtu() const
{
    return m_mtu;
}

bool
AbstractWifiNetDevice::IsLinkUp() const
{
    return m_channel != nullptr;
}

void
AbstractWifiNetDevice::AddLinkChangeCallback(Callback<void> callback)
{
}

bool
AbstractWifiNetDevice::IsBroadcast() const
{
    return true;
}

Address
AbstractWifiNetDevice::GetBroadcast() const
{
    return Mac48Address::GetBroadcast();
}

bool
AbstractWifiNetDevice::IsMulticast() const
{
    return true;
}

Address
AbstractWifiNetDevice::GetMulticast(Ipv4Address multicastGroup) const
{
    return Mac48Address::GetMulticast(multicastGroup);
}

Address
AbstractWifiNetDevice::GetMulticast(Ipv6Address addr) const
{
    return Mac48Address::GetMulticast(addr);
}

bool
AbstractWifiNetDevice::IsBridge() const
{
    return false;
}

bool
AbstractWifiNetDevice::IsPointToPoint() const
{
    return false;
}

Ptr<Node>
AbstractWifiNetDevice::GetNode() const
{
    return m_node;
}

void
AbstractWifiNetDevice::SetNode(Ptr<Node> node)
{
    m_node = node;
}

bool
AbstractWifiNetDevice::NeedsArp() const
{
    return false;
}

void
AbstractWifiNetDevice::SetReceiveCallback(NetDevice::ReceiveCallback cb)
{
    m_rxCallback = cb;
}

void
AbstractWifiNetDevice::SetPromiscReceiveCallback(PromiscReceiveCallback cb)
{
    m_promiscCallback = cb;
}

bool
AbstractWifiNetDevice::SupportsSendFrom() const
{
    return false;
}

} // namespace ns3
