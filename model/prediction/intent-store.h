/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_INTENT_STORE_H
#define INTENT_SHARING_INTENT_STORE_H

#include "received-intent.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief What one receiving vehicle holds of the others' plans: the latest Intent of each
 * sender, with its reception time.
 *
 * "Latest" is by message timestamp, so an Intent overtaken on the way (older, arriving later)
 * never replaces a newer one. The age of an entry is the current time minus its message
 * timestamp: what matters for a forecast is how old the plan is, not when it arrived. Entries
 * are kept sorted by sender (deterministic iteration, O(log n) lookups) in one vector that only
 * grows when a new sender appears; the Intents themselves are shared, not copied. Plain C++.
 */
class IntentStore
{
  public:
    /// One sender's latest Intent.
    struct Entry
    {
        uint32_t sender = 0;              //!< sender identifier
        double receivedAt = 0.0;          //!< reception time [s]
        double timestamp = 0.0;           //!< intent->GetTimestamp(), kept here
        Ptr<const ReceivedIntent> intent; //!< the Intent
    };

    /**
     * \brief Stores an Intent unless the store holds a newer or equally new one of its sender.
     * \param intent the received Intent (not null)
     * \param receptionTime reception time [s]
     * \return true if stored, false if it was older than (or as old as) the one held
     */
    bool Add(Ptr<const ReceivedIntent> intent, double receptionTime);

    /**
     * \param sender a sender identifier
     * \return its entry, or nullptr if none is held
     */
    const Entry* Find(uint32_t sender) const;

    /// \return the number of senders held
    uint32_t GetN() const
    {
        return static_cast<uint32_t>(m_entries.size());
    }

    /// \param k index (senders in ascending order) \return entry k
    const Entry& Get(uint32_t k) const
    {
        return m_entries[k];
    }

    /**
     * \param entry an entry
     * \param now current time [s]
     * \param maxAge maximum age [s]
     * \return true if the entry's Intent is at most maxAge old (by the entry's copy of its
     * timestamp: no visit to the Intent)
     */
    static bool IsFresh(const Entry& entry, double now, double maxAge)
    {
        return now - entry.timestamp <= maxAge;
    }

    /**
     * \brief Calls f(entry) for every entry at most maxAge old, in ascending sender order.
     * \param now current time [s]
     * \param maxAge maximum age [s]
     * \param f the callable
     */
    template <typename F>
    void ForEachFresh(double now, double maxAge, F&& f) const
    {
        for (const Entry& e : m_entries)
        {
            if (IsFresh(e, now, maxAge))
            {
                f(e);
            }
        }
    }

    /**
     * \brief Drops the entries older than maxAge.
     * \param now current time [s]
     * \param maxAge maximum age [s]
     * \return the number of entries dropped
     */
    uint32_t Expire(double now, double maxAge);

    /// \brief Drops every entry (capacity is kept).
    void Clear()
    {
        m_entries.clear();
        m_senders.clear();
    }

  private:
    std::vector<Entry> m_entries;    //!< sorted by sender
    std::vector<uint32_t> m_senders; //!< m_entries' senders, in the same order (the search key)
};

} // namespace ns3

#endif /* INTENT_SHARING_INTENT_STORE_H */
