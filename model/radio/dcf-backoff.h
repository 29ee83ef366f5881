/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_DCF_BACKOFF_H
#define INTENT_SHARING_DCF_BACKOFF_H

#include "medium-busy-intervals.h"

#include "ns3/nstime.h"

#include <cstdint>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The DCF channel access of one station, with the timing rules of ns-3.37's
 * ChannelAccessManager and Txop for a non-QoS access function (the OCB MAC's, which our
 * broadcasts use): access grant start = end of the last busy period + SIFS (+ EIFS - DIFS after a
 * failed reception), the backoff counts whole slots from that start + AIFSN x slot, is frozen
 * while the medium is busy (partial slots are lost, as in ns-3) and resumes after it.
 *
 * Where ns-3 updates the counter at each medium notification, this class computes it from the
 * station's busy intervals, which the link abstraction knows ahead of time: GetEnd is the instant
 * the backoff expires given the busy periods known so far, so one simulator event per deferred
 * access suffices. Plain C++: tests drive it without a simulator.
 */
class DcfBackoff
{
  public:
    /// The timing of the access function (from the configured ns-3 PHY and MAC).
    struct Timing
    {
        Time slot;       //!< slot time
        Time sifs;       //!< SIFS
        Time eifsNoDifs; //!< EIFS - DIFS (SIFS + ACK duration, as ns-3 defines it)
        uint32_t aifsn;  //!< AIFSN of the access category
    };

    /// The last reception of the station, which sets EIFS.
    struct LastRx
    {
        Time end;       //!< its end (zero: none)
        bool ok = true; //!< received correctly
    };

    /// \param timing the timing
    explicit DcfBackoff(const Timing& timing = Timing());

    /// \param timing the timing
    void SetTiming(const Timing& timing);

    /// \return the timing
    const Timing& GetTiming() const
    {
        return m_timing;
    }

    /**
     * \brief A new backoff of some slots from now (Txop::GenerateBackoff).
     * \param slots the slots drawn in [0, CW]
     * \param now the current time
     */
    void Start(uint32_t slots, Time now);

    /**
     * \brief Immediate access: no slots, the medium must stay idle a DIFS from now (what
     * ChannelAccessManager::NeedBackoffUponAccess does for a DCF when the medium is idle).
     * \param now the current time
     */
    void StartImmediate(Time now);

    /**
     * \brief Consumes the whole slots that elapsed up to now (ChannelAccessManager::UpdateBackoff).
     * \param busy the station's busy intervals
     * \param rx its last reception
     * \param now the current time
     */
    void Update(const MediumBusyIntervals& busy, const LastRx& rx, Time now);

    /**
     * \param busy the station's busy intervals
     * \param rx its last reception
     * \return the instant the backoff expires, given the busy periods known so far
     */
    Time GetEnd(const MediumBusyIntervals& busy, const LastRx& rx) const;

    /// \return the slots left as of GetStart()
    uint32_t GetSlots() const
    {
        return m_slots;
    }

    /// \return the instant from which the slots left count
    Time GetStart() const
    {
        return m_start;
    }

  private:
    /**
     * \brief Walks the busy intervals from the backoff start, consuming idle slots.
     * \param busy the busy intervals
     * \param rx the last reception
     * \param until stop there (the state is then returned through start and slots)
     * \param[in,out] start the backoff start
     * \param[in,out] slots the slots left
     * \return the expiry instant if it is at or before until, else a negative time
     */
    Time Walk(const MediumBusyIntervals& busy,
              const LastRx& rx,
              Time until,
              Time& start,
              uint32_t& slots) const;

    /**
     * \param busyEnd the end of a busy period
     * \param rx the last reception
     * \return the earliest instant a backoff may count from after that busy period
     */
    Time CountFrom(Time busyEnd, const LastRx& rx) const;

    Timing m_timing;  //!< the timing
    Time m_start;     //!< backoff start
    uint32_t m_slots; //!< slots left as of m_start
};

} // namespace ns3

#endif /* INTENT_SHARING_DCF_BACKOFF_H */
