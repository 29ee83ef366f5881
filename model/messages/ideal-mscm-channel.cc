/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ideal-mscm-channel.h"

#include "ideal-mscm-transport.h"

#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/simulator.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("IdealMscmChannel");

NS_OBJECT_ENSURE_REGISTERED(IdealMscmChannel);

TypeId
IdealMscmChannel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::IdealMscmChannel")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<IdealMscmChannel>()
            .AddAttribute("Range",
                          "Every vehicle within this distance of the sender receives [m]",
                          DoubleValue(1000.0),
                          MakeDoubleAccessor(&IdealMscmChannel::m_range),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("Delay",
                          "Time from sending to reception",
                          TimeValue(Seconds(0)),
                          MakeTimeAccessor(&IdealMscmChannel::m_delay),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("LossProbability",
                          "Probability that a delivery is lost (independently per receiver)",
                          DoubleValue(0.0),
                          MakeDoubleAccessor(&IdealMscmChannel::m_loss),
                          MakeDoubleChecker<double>(0.0, 1.0))
            .AddAttribute("LossIntentsOnly",
                          "Apply LossProbability to Intents only (protocol messages arrive): "
                          "for studies of what lost Intents do to the predictions",
                          BooleanValue(false),
                          MakeBooleanAccessor(&IdealMscmChannel::m_lossIntentsOnly),
                          MakeBooleanChecker());
    return tid;
}

IdealMscmChannel::IdealMscmChannel()
    : m_random(CreateObject<UniformRandomVariable>())
{
    NS_LOG_FUNCTION(this);
}

IdealMscmChannel::~IdealMscmChannel()
{
    NS_LOG_FUNCTION(this);
}

void
IdealMscmChannel::DoDispose()
{
    m_traffic = nullptr;
    m_receivers.clear();
    Object::DoDispose();
}

int64_t
IdealMscmChannel::AssignStreams(int64_t stream)
{
    m_random->SetStream(stream);
    return 1;
}

void
IdealMscmChannel::SetTraffic(Ptr<const HighwayTraffic> traffic)
{
    m_traffic = traffic;
}

void
IdealMscmChannel::Attach(Ptr<IdealMscmTransport> transport)
{
    const uint32_t id = transport->GetVehicleId();
    if (m_receivers.size() <= id)
    {
        m_receivers.resize(id + 1);
    }
    m_receivers[id] = transport;
}

void
IdealMscmChannel::Detach(Ptr<IdealMscmTransport> transport)
{
    const uint32_t id = transport->GetVehicleId();
    if (id < m_receivers.size())
    {
        m_receivers[id] = nullptr;
    }
}

void
IdealMscmChannel::Send(uint32_t sender, Ptr<const Packet> packet, MscmMessage::Type type)
{
    // Delivered after the sender's current event: an agent never re-enters itself.
    Simulator::Schedule(m_delay, &IdealMscmChannel::Deliver, this, sender, packet, type);
}

void
IdealMscmChannel::Deliver(uint32_t sender, Ptr<const Packet> packet, MscmMessage::Type type)
{
    const bool lossy = m_loss > 0.0 && (!m_lossIntentsOnly || type == MscmMessage::INTENT);
    const HighwayTraffic::PlanePoint from = m_traffic->GetPlanePoint(sender);
    for (uint32_t id = 0; id < m_receivers.size(); ++id)
    {
        if (id != sender && m_receivers[id] && m_traffic->GetDistance(from, id) <= m_range &&
            (!lossy || m_random->GetValue() >= m_loss))
        {
            m_receivers[id]->Deliver(packet);
        }
    }
}

} // namespace ns3
