/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ideal-mscm-transport.h"

#include "ideal-mscm-channel.h"

#include "ns3/abort.h"
#include "ns3/log.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("IdealMscmTransport");

NS_OBJECT_ENSURE_REGISTERED(IdealMscmTransport);

TypeId
IdealMscmTransport::GetTypeId()
{
    static TypeId tid = TypeId("ns3::IdealMscmTransport")
                            .SetParent<MscmTransport>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<IdealMscmTransport>();
    return tid;
}

IdealMscmTransport::IdealMscmTransport()
{
    NS_LOG_FUNCTION(this);
}

IdealMscmTransport::~IdealMscmTransport()
{
    NS_LOG_FUNCTION(this);
}

void
IdealMscmTransport::DoDispose()
{
    m_channel = nullptr;
    MscmTransport::DoDispose();
}

void
IdealMscmTransport::SetChannel(Ptr<IdealMscmChannel> channel)
{
    m_channel = channel;
}

void
IdealMscmTransport::Start()
{
    NS_ABORT_MSG_IF(!m_channel, "IdealMscmTransport started without a channel");
    m_running = true;
    m_channel->Attach(this);
}

void
IdealMscmTransport::Stop()
{
    m_running = false;
    if (m_channel)
    {
        m_channel->Detach(this);
    }
}

bool
IdealMscmTransport::IsLoadedByMessages() const
{
    return false;
}

void
IdealMscmTransport::DoSend(Ptr<Packet> packet, const MscmMessage& m)
{
    if (m_running)
    {
        m_channel->Send(GetVehicleId(), packet, m.type);
    }
}

void
IdealMscmTransport::Deliver(Ptr<const Packet> packet)
{
    if (m_running)
    {
        Receive(packet);
    }
}

} // namespace ns3
