/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "abstract-channel-metrics-probe.h"

#include "channel-metrics.h"

#include "ns3/abstract-wifi-channel.h"
#include "ns3/abstract-wifi-net-device.h"
#include "ns3/log.h"
#include "ns3/mscm-codec.h"
#include "ns3/mscm-message.h"
#include "ns3/node.h"
#include "ns3/simulator.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("AbstractChannelMetricsProbe");

NS_OBJECT_ENSURE_REGISTERED(AbstractChannelMetricsProbe);

TypeId
AbstractChannelMetricsProbe::GetTypeId()
{
    static TypeId tid = TypeId("ns3::AbstractChannelMetricsProbe")
                            .SetParent<Object>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<AbstractChannelMetricsProbe>();
    return tid;
}

AbstractChannelMetricsProbe::AbstractChannelMetricsProbe()
    : m_protocol(0)
{
}

AbstractChannelMetricsProbe::~AbstractChannelMetricsProbe()
{
}

void
AbstractChannelMetricsProbe::DoDispose()
{
    m_metrics = nullptr;
    m_channel = nullptr;
    m_frames.clear();
    Object::DoDispose();
}

void
AbstractChannelMetricsProbe::Attach(Ptr<ChannelMetrics> metrics,
                                    const NetDeviceContainer& devices,
                                    Ptr<AbstractWifiChannel> channel)
{
    m_metrics = metrics;
    m_channel = channel;
    for (uint32_t i = 0; i < devices.GetN(); ++i)
    {
        Ptr<NetDevice> device = devices.Get(i);
        const uint32_t node = device->GetNode()->GetId();
        device->TraceConnectWithoutContext(
            "PhyTxBegin",
            Callback<void, Ptr<const Packet>, Time, Time>(
                [this, node](Ptr<const Packet> p, Time queued, Time duration) {
                    TxBegin(node, p, queued, duration);
                }));
    }
    channel->TraceConnectWithoutContext("Outcome",
                                        MakeCallback(&AbstractChannelMetricsProbe::Outcome, this));
    channel->TraceConnectWithoutContext("Busy",
                                        MakeCallback(&AbstractChannelMetricsProbe::Busy, this));
}

void
AbstractChannelMetricsProbe::TxBegin(uint32_t node,
                                     Ptr<const Packet> packet,
                                     Time queued,
                                     Time duration)
{
    const Time now = Simulator::Now();
    // The payload starts with the MSCM header: version, mSCMType.
    uint8_t head[2];
    const bool isIntent = packet->CopyData(head, sizeof(head)) == sizeof(head) &&
                          head[0] == MscmCodec::VERSION && head[1] == MscmMessage::INTENT;
    m_metrics->NotifyEnqueue(node, packet->GetUid(), queued);
    m_metrics->NotifyTxStart(node, packet->GetUid(), isIntent, now, duration);
    m_frames[packet->GetUid()] = Frame{now, isIntent};
    if (now - m_pruned > MilliSeconds(100))
    {
        // Every outcome of a frame is reported at its end: older frames are done.
        for (auto it = m_frames.begin(); it != m_frames.end();)
        {
            it = it->second.start < now - MilliSeconds(100) ? m_frames.erase(it) : std::next(it);
        }
        m_pruned = now;
    }
}

void
AbstractChannelMetricsProbe::Outcome(uint32_t sender,
                                     uint32_t receiver,
                                     Ptr<const Packet> packet,
                                     double distance,
                                     uint8_t outcome,
                                     double /* rxPowerW */)
{
    auto it = m_frames.find(packet->GetUid());
    if (it == m_frames.end())
    {
        return;
    }
    ChannelMetrics::RxOutcome o = ChannelMetrics::RxOutcome::PROPAGATION;
    switch (outcome)
    {
    case AbstractWifiChannel::RECEIVED:
        o = ChannelMetrics::RxOutcome::RECEIVED;
        break;
    case AbstractWifiChannel::BELOW_SENSITIVITY:
        o = ChannelMetrics::RxOutcome::BELOW_SENSITIVITY;
        break;
    case AbstractWifiChannel::RECEIVER_BUSY:
        o = ChannelMetrics::RxOutcome::RECEIVER_BUSY;
        break;
    case AbstractWifiChannel::COLLISION:
        o = ChannelMetrics::RxOutcome::COLLISION;
        break;
    default:
        break;
    }
    m_metrics->NotifyOutcome(sender,
                             receiver,
                             packet->GetUid(),
                             it->second.isIntent,
                             distance,
                             o,
                             it->second.start);
}

void
AbstractChannelMetricsProbe::Busy(uint32_t node, Time start, Time end)
{
    m_metrics->NotifyBusy(node, start, end);
}

void
AbstractChannelMetricsProbe::Finish()
{
    m_channel->FlushBusy();
}

} // namespace ns3
