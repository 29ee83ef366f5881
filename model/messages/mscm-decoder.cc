/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-decoder.h"

#include "mscm-header.h"

#include "ns3/log.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("MscmDecoder");

NS_OBJECT_ENSURE_REGISTERED(MscmDecoder);

TypeId
MscmDecoder::GetTypeId()
{
    static TypeId tid = TypeId("ns3::MscmDecoder")
                            .SetParent<Object>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<MscmDecoder>();
    return tid;
}

MscmDecoder::MscmDecoder()
{
    NS_LOG_FUNCTION(this);
}

MscmDecoder::~MscmDecoder()
{
    NS_LOG_FUNCTION(this);
}

void
MscmDecoder::DoDispose()
{
    for (auto& c : m_cache)
    {
        c.second = Decoded();
    }
    m_stations.clear();
    Object::DoDispose();
}

void
MscmDecoder::SetRoad(const RoadGeometry& road,
                     const std::vector<VehicleParams>& types,
                     double gridStep)
{
    m_road = road;
    m_types = types;
    m_gridStep = gridStep;
}

const MscmDecoder::Decoded&
MscmDecoder::Decode(Ptr<const Packet> packet)
{
    const uint64_t uid = packet->GetUid();
    const uint32_t bytes = packet->GetSize();
    // Newest first: the frame a receiver hands up is nearly always one of the last few decoded
    // (its receivers hand it up within microseconds of each other). A packet is cached at most
    // once, so the order of the search does not change what is found.
    const size_t n = m_cache.size();
    for (size_t k = 1; k <= n; ++k)
    {
        const auto& [key, d] = m_cache[(m_cacheNext + n - k) % n];
        if (key == uid && d.bytes == bytes)
        {
            return d;
        }
    }
    auto& slot = m_cache[m_cacheNext];
    m_cacheNext = (m_cacheNext + 1) % m_cache.size();
    slot.first = uid;
    slot.second = Decoded();
    slot.second.bytes = packet->GetSize();
    auto m = std::make_shared<MscmMessage>();
    MscmCodec::Error why = MscmCodec::OK;
    if (!MscmHeader::Decode(packet, *m, &why))
    {
        NS_LOG_LOGIC("malformed packet of " << packet->GetSize()
                                            << " B: " << MscmCodec::ErrorName(why));
        return slot.second;
    }
    if (m->type == MscmMessage::INTENT)
    {
        // An Intent that decodes but describes no vehicle of this road is malformed too.
        slot.second.intent = ReceivedIntent::Create(*m, m_road, m_types, m_gridStep);
        if (!slot.second.intent)
        {
            return slot.second;
        }
    }
    slot.second.message = std::move(m);
    return slot.second;
}

void
MscmDecoder::RegisterStation(uint32_t id, const Address& address)
{
    if (m_stations.size() <= id)
    {
        m_stations.resize(id + 1);
    }
    m_stations[id] = address;
}

bool
MscmDecoder::IsStation(uint32_t id, const Address& transmitter) const
{
    return id < m_stations.size() && !m_stations[id].IsInvalid() && m_stations[id] == transmitter;
}

} // namespace ns3
