/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "medium-busy-intervals.h"

#include <algorithm>

namespace ns3
{

bool
MediumBusyIntervals::Add(Time start, Time end)
{
    if (end <= start)
    {
        return false;
    }
    // Signals arrive nearly in time order: the common cases are "after the last" and
    // "overlapping the last"; anything else is merged in place.
    if (m_intervals.empty() || start > m_intervals.back().end)
    {
        m_intervals.push_back({start, end});
        return true;
    }
    auto first = std::lower_bound(m_intervals.begin(),
                                  m_intervals.end(),
                                  start,
                                  [](const Interval& i, Time t) { return i.end < t; });
    if (first == m_intervals.end() || end < first->start)
    {
        m_intervals.insert(first, {start, end});
        return true;
    }
    // [first, last) overlap or touch [start, end): merge them into *first.
    auto last = first;
    while (last != m_intervals.end() && last->start <= end)
    {
        ++last;
    }
    const Time mergedStart = std::min(start, first->start);
    const Time mergedEnd = std::max(end, (last - 1)->end);
    const bool changed =
        last - first != 1 || mergedStart != first->start || mergedEnd != first->end;
    first->start = mergedStart;
    first->end = mergedEnd;
    m_intervals.erase(first + 1, last);
    return changed;
}

bool
MediumBusyIntervals::IsBusy(Time t) const
{
    auto it =
        std::upper_bound(m_intervals.begin(), m_intervals.end(), t, [](Time v, const Interval& i) {
            return v < i.end;
        });
    return it != m_intervals.end() && it->start <= t;
}

Time
MediumBusyIntervals::Forget(Time before, Time from)
{
    Time removed;
    std::size_t k = 0;
    while (k < m_intervals.size() && m_intervals[k].end <= before)
    {
        const Time s = std::max(m_intervals[k].start, from);
        if (m_intervals[k].end > s)
        {
            removed += m_intervals[k].end - s;
        }
        ++k;
    }
    m_intervals.erase(m_intervals.begin(), m_intervals.begin() + k);
    return removed;
}

Time
MediumBusyIntervals::BusyTime(Time from, Time to) const
{
    Time busy;
    for (const auto& i : m_intervals)
    {
        const Time s = std::max(i.start, from);
        const Time e = std::min(i.end, to);
        if (e > s)
        {
            busy += e - s;
        }
    }
    return busy;
}

} // namespace ns3
