/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MEDIUM_BUSY_INTERVALS_H
#define INTENT_SHARING_MEDIUM_BUSY_INTERVALS_H

#include "ns3/nstime.h"

#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The times one station's medium is busy (its own transmissions, CCA busy from the
 * signals it hears), as a union of disjoint intervals in time order.
 *
 * The link abstraction knows a signal's whole extent when it starts (its duration is fixed),
 * so a station's busy periods are known ahead of time: the backoff of its channel access is a
 * pure function of them (DcfBackoff). Plain C++: tests drive it without a simulator.
 */
class MediumBusyIntervals
{
  public:
    /// A busy interval [start, end).
    struct Interval
    {
        Time start; //!< first busy instant
        Time end;   //!< first idle instant after it
    };

    /**
     * \brief Adds [start, end) to the union (nothing if end <= start).
     * \param start the start
     * \param end the end
     * \return true if the union changed
     */
    bool Add(Time start, Time end);

    /**
     * \param t a time
     * \return true if t lies in a busy interval
     */
    bool IsBusy(Time t) const;

    /// \return the intervals, disjoint, in time order
    const std::vector<Interval>& Get() const
    {
        return m_intervals;
    }

    /**
     * \brief Removes the intervals that end at or before a time, returning their total length
     * (clipped to [from, before)).
     * \param before the bound
     * \param from only busy time at or after this counts in the returned total
     * \return the busy time removed
     */
    Time Forget(Time before, Time from);

    /**
     * \brief Busy time in [from, to), over the intervals still held.
     * \param from start of the window
     * \param to end of the window
     * \return the busy time
     */
    Time BusyTime(Time from, Time to) const;

  private:
    std::vector<Interval> m_intervals; //!< disjoint, in time order
};

} // namespace ns3

#endif /* INTENT_SHARING_MEDIUM_BUSY_INTERVALS_H */
