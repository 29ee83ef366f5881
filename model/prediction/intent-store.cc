/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "intent-store.h"

#include <algorithm>
#include <stdexcept>

namespace ns3
{

bool
IntentStore::Add(Ptr<const ReceivedIntent> intent, double receptionTime)
{
    if (!intent)
    {
        throw std::invalid_argument("IntentStore::Add: null intent");
    }
    const uint32_t sender = intent->GetSender();
    const double timestamp = intent->GetTimestamp();
    // The held Intent's timestamp is in the entry: no visit to the old Intent (a cache miss per
    // reception, every receiver holding ~200 senders); the search runs over the senders alone
    // (4 bytes each, a few cache lines) rather than the entries.
    const auto at = std::lower_bound(m_senders.begin(), m_senders.end(), sender);
    const auto k = static_cast<std::size_t>(at - m_senders.begin());
    if (at != m_senders.end() && *at == sender)
    {
        Entry& held = m_entries[k];
        if (!(timestamp > held.timestamp))
        {
            return false;
        }
        held.receivedAt = receptionTime;
        held.timestamp = timestamp;
        held.intent = std::move(intent);
        return true;
    }
    Entry e;
    e.sender = sender;
    e.receivedAt = receptionTime;
    e.timestamp = timestamp;
    e.intent = std::move(intent);
    m_entries.insert(m_entries.begin() + k, std::move(e));
    m_senders.insert(at, sender);
    return true;
}

const IntentStore::Entry*
IntentStore::Find(uint32_t sender) const
{
    const auto at = std::lower_bound(m_senders.begin(), m_senders.end(), sender);
    return (at != m_senders.end() && *at == sender) ? &m_entries[at - m_senders.begin()] : nullptr;
}

uint32_t
IntentStore::Expire(double now, double maxAge)
{
    const size_t before = m_entries.size();
    m_entries.erase(
        std::remove_if(m_entries.begin(),
                       m_entries.end(),
                       [now, maxAge](const Entry& e) { return !IsFresh(e, now, maxAge); }),
        m_entries.end());
    m_senders.clear();
    for (const Entry& e : m_entries)
    {
        m_senders.push_back(e.sender);
    }
    return static_cast<uint32_t>(before - m_entries.size());
}

} // namespace ns3
