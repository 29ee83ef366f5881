/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-transport.h"

#include "mscm-codec.h"

#include "ns3/abort.h"
#include "ns3/log.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("MscmTransport");

NS_OBJECT_ENSURE_REGISTERED(MscmTransport);

TypeId
MscmTransport::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::MscmTransport").SetParent<Object>().SetGroupName("IntentSharing");
    return tid;
}

MscmTransport::MscmTransport()
{
    NS_LOG_FUNCTION(this);
}

MscmTransport::~MscmTransport()
{
    NS_LOG_FUNCTION(this);
}

void
MscmTransport::DoDispose()
{
    m_decoder = nullptr;
    m_receive = ReceiveCallback();
    Object::DoDispose();
}

void
MscmTransport::Setup(uint32_t vehicle, Ptr<MscmDecoder> decoder)
{
    m_vehicle = vehicle;
    m_decoder = decoder;
}

void
MscmTransport::SetReceiveCallback(ReceiveCallback callback)
{
    m_receive = callback;
}

int64_t
MscmTransport::AssignStreams(int64_t stream)
{
    return 0;
}

uint32_t
MscmTransport::Send(const MscmMessage& m)
{
    const uint32_t bytes = MscmCodec::GetSerializedSize(m);
    m_buffer.resize(bytes);
    MscmCodec::Serialize(m, m_buffer.data());
    DoSend(Create<Packet>(m_buffer.data(), bytes), m);
    return bytes;
}

void
MscmTransport::Receive(Ptr<const Packet> packet)
{
    NS_ABORT_MSG_IF(!m_decoder, "MscmTransport: received before Setup()");
    const MscmDecoder::Decoded& d = m_decoder->Decode(packet);
    if (!m_receive.IsNull())
    {
        m_receive(d);
    }
}

} // namespace ns3
