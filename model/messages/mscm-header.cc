/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-header.h"

#include "ns3/log.h"
#include "ns3/packet.h"

#include <algorithm>
#include <array>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("MscmHeader");

NS_OBJECT_ENSURE_REGISTERED(MscmHeader);

TypeId
MscmHeader::GetTypeId()
{
    static TypeId tid = TypeId("ns3::MscmHeader")
                            .SetParent<Header>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<MscmHeader>();
    return tid;
}

MscmHeader::MscmHeader()
{
    NS_LOG_FUNCTION(this);
}

MscmHeader::MscmHeader(const MscmMessage& message)
    : m_message(message)
{
    NS_LOG_FUNCTION(this);
}

void
MscmHeader::SetMessage(const MscmMessage& message)
{
    m_message = message;
    m_error = MscmCodec::OK;
}

const MscmMessage&
MscmHeader::GetMessage() const
{
    return m_message;
}

bool
MscmHeader::IsValid() const
{
    return m_error == MscmCodec::OK;
}

MscmCodec::Error
MscmHeader::GetError() const
{
    return m_error;
}

bool
MscmHeader::Decode(Ptr<const Packet> packet, MscmMessage& out, MscmCodec::Error* why)
{
    // No valid MSCM is longer than MAX_SERIALIZED_SIZE, so that many bytes decide: either
    // they hold a complete message (and any byte after it is trailing) or they are rejected.
    std::array<uint8_t, MscmCodec::MAX_SERIALIZED_SIZE> bytes;
    uint32_t size = packet->GetSize();
    uint32_t n = std::min<uint32_t>(size, bytes.size());
    packet->CopyData(bytes.data(), n);
    MscmCodec::Error e = MscmCodec::OK;
    uint32_t consumed = MscmCodec::DeserializePrefix(bytes.data(), n, out, &e);
    if (e == MscmCodec::OK && consumed != size)
    {
        e = MscmCodec::TRAILING_BYTES;
        out = MscmMessage();
    }
    if (why)
    {
        *why = e;
    }
    NS_LOG_LOGIC("decoded " << size << " bytes: " << MscmCodec::ErrorName(e));
    return e == MscmCodec::OK;
}

TypeId
MscmHeader::GetInstanceTypeId() const
{
    return GetTypeId();
}

void
MscmHeader::Print(std::ostream& os) const
{
    if (m_error != MscmCodec::OK)
    {
        os << "MSCM malformed (" << MscmCodec::ErrorName(m_error) << ")";
        return;
    }
    const MscmMessage& m = m_message;
    os << "MSCM " << MscmMessage::TypeName(m.type) << " t=" << m.timestamp << " src=" << m.source
       << " dir=" << +m.state.direction << " lane=" << +m.state.lane << " x=" << m.state.position
       << " v=" << m.state.speed;
    if (!m.destinations.empty())
    {
        os << " dst=";
        for (size_t i = 0; i < m.destinations.size(); ++i)
        {
            os << (i ? "," : "") << m.destinations[i];
        }
    }
    if (m.hasManeuver)
    {
        os << " maneuver=" << m.maneuverId << " executant=" << m.maneuver.executant
           << " affected=" << m.maneuver.affected << " target=" << +m.maneuver.targetLane
           << " start=" << m.maneuver.startTime << " end=" << m.maneuver.endTime;
    }
    if (m.hasResponse)
    {
        os << (m.accepted ? " accepted" : " refused");
    }
    if (m.hasReason)
    {
        os << " reason=" << +m.reason;
    }
    if (m.hasStatus)
    {
        os << " status=" << +m.status;
    }
    if (!m.trajectory.empty())
    {
        os << " points=" << m.trajectory.size();
    }
}

uint32_t
MscmHeader::GetSerializedSize() const
{
    return MscmCodec::GetSerializedSize(m_message);
}

void
MscmHeader::Serialize(Buffer::Iterator start) const
{
    std::array<uint8_t, MscmCodec::MAX_SERIALIZED_SIZE> bytes;
    uint32_t size = MscmCodec::GetSerializedSize(m_message);
    MscmCodec::Serialize(m_message, bytes.data());
    start.Write(bytes.data(), size);
}

uint32_t
MscmHeader::Deserialize(Buffer::Iterator start)
{
    return DeserializeBytes(start, start.GetRemainingSize(), false);
}

uint32_t
MscmHeader::Deserialize(Buffer::Iterator start, Buffer::Iterator end)
{
    return DeserializeBytes(start, start.GetDistanceFrom(end), true);
}

uint32_t
MscmHeader::DeserializeBytes(Buffer::Iterator start, uint32_t size, bool exact)
{
    NS_LOG_FUNCTION(this << size << exact);
    // Never ask the iterator for more than it holds: Buffer::Iterator asserts (debug) or
    // reads out of bounds (optimized) past its end.
    std::array<uint8_t, MscmCodec::MAX_SERIALIZED_SIZE> bytes;
    uint32_t n = std::min({size, start.GetRemainingSize(), MscmCodec::MAX_SERIALIZED_SIZE});
    start.Read(bytes.data(), n);
    uint32_t consumed = MscmCodec::DeserializePrefix(bytes.data(), n, m_message, &m_error);
    if (m_error == MscmCodec::OK && exact && consumed != size)
    {
        m_error = MscmCodec::TRAILING_BYTES;
        m_message = MscmMessage();
        consumed = 0;
    }
    return consumed;
}

} // namespace ns3
