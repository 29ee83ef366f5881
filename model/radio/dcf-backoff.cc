/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "dcf-backoff.h"

#include <algorithm>

namespace ns3
{

DcfBackoff::DcfBackoff(const Timing& timing)
    : m_timing(timing),
      m_slots(0)
{
}

void
DcfBackoff::SetTiming(const Timing& timing)
{
    m_timing = timing;
}

void
DcfBackoff::Start(uint32_t slots, Time now)
{
    m_slots = slots;
    m_start = now;
}

void
DcfBackoff::StartImmediate(Time now)
{
    m_slots = 0;
    m_start = now + m_timing.sifs + m_timing.aifsn * m_timing.slot;
}

Time
DcfBackoff::CountFrom(Time busyEnd, const LastRx& rx) const
{
    // ChannelAccessManager::GetAccessGrantStart: the latest of the busy period's end + SIFS and,
    // after a failed reception, its end + SIFS + EIFS - DIFS; then AIFSN slots.
    Time grant = busyEnd + m_timing.sifs;
    if (!rx.ok && rx.end <= busyEnd)
    {
        grant = std::max(grant, rx.end + m_timing.sifs + m_timing.eifsNoDifs);
    }
    return grant + m_timing.aifsn * m_timing.slot;
}

Time
DcfBackoff::Walk(const MediumBusyIntervals& busy,
                 const LastRx& rx,
                 Time until,
                 Time& start,
                 uint32_t& slots) const
{
    const auto& iv = busy.Get();
    const Time slot = m_timing.slot;
    // The busy periods that ended before the backoff start still set where counting begins.
    auto it = std::upper_bound(iv.begin(), iv.end(), start, [](Time t, const auto& i) {
        return t < i.end;
    });
    Time cur = start;
    if (it != iv.begin())
    {
        cur = std::max(cur, CountFrom((it - 1)->end, rx));
    }
    for (; it != iv.end(); ++it)
    {
        if (it->start > cur)
        {
            // Idle from cur to the next busy period (or to until, if earlier).
            const Time idleEnd = std::min(it->start, until);
            if (cur + slots * slot <= idleEnd)
            {
                return cur + slots * slot;
            }
            if (idleEnd > cur)
            {
                const auto k =
                    static_cast<uint32_t>((idleEnd - cur).GetInteger() / slot.GetInteger());
                slots -= k;
                start = cur + k * slot;
            }
        }
        if (it->start > until)
        {
            return Time(-1);
        }
        cur = std::max(start, CountFrom(it->end, rx));
        if (it->end > until)
        {
            return Time(-1);
        }
    }
    if (cur + slots * slot <= until)
    {
        return cur + slots * slot;
    }
    if (until > cur)
    {
        const auto k = static_cast<uint32_t>((until - cur).GetInteger() / slot.GetInteger());
        slots -= k;
        start = cur + k * slot;
    }
    return Time(-1);
}

void
DcfBackoff::Update(const MediumBusyIntervals& busy, const LastRx& rx, Time now)
{
    Time start = m_start;
    uint32_t slots = m_slots;
    const Time end = Walk(busy, rx, now, start, slots);
    if (end >= Time(0))
    {
        // Expired at or before now: nothing left to count.
        m_slots = 0;
        m_start = end;
        return;
    }
    m_start = start;
    m_slots = slots;
}

Time
DcfBackoff::GetEnd(const MediumBusyIntervals& busy, const LastRx& rx) const
{
    Time start = m_start;
    uint32_t slots = m_slots;
    return Walk(busy, rx, Time::Max(), start, slots);
}

} // namespace ns3
