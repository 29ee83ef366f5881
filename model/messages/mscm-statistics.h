/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_STATISTICS_H
#define INTENT_SHARING_MSCM_STATISTICS_H

#include "mscm-message.h"

#include "ns3/log-histogram.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <ostream>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Message counters of a run (all vehicles together), for the summary and the
 * `messages` table: filled on the ideal channel and on 802.11p alike.
 */
struct MscmStatistics
{
    /// Counters of one message type.
    struct PerType
    {
        uint64_t sent = 0;          //!< messages sent
        uint64_t received = 0;      //!< messages received and decoded (any receiver)
        uint64_t bytesSent = 0;     //!< bytes of the MSCM payloads sent
        uint64_t bytesReceived = 0; //!< bytes of the MSCM payloads received
    };

    /// Why a received message was not acted upon.
    enum Ignored : uint8_t
    {
        NOT_FOR_US = 0,       //!< addressed to other vehicles
        UNKNOWN_MANEUVER = 1, //!< a maneuver id this vehicle takes no part in
        STALE = 2,            //!< older than the acceptance age
        OUT_OF_ORDER = 3,     //!< older than a message already received from the sender
        WRONG_SENDER = 4,     //!< e.g. a Response from a vehicle that was not asked
        IGNORED_COUNT = 5,    //!< number of reasons
    };

    std::array<PerType, MscmMessage::TYPE_COUNT> types{}; //!< indexed by MscmMessage::Type
    uint64_t malformed = 0;                               //!< packets that failed to decode
    std::array<uint64_t, IGNORED_COUNT> ignored{};        //!< indexed by Ignored

    double distanceBin = 100.0;             //!< width of the Intent delivery bins [m]
    std::vector<uint64_t> intentsInRange;   //!< per bin: (Intent, vehicle in the bin) pairs
    std::vector<uint64_t> intentsDelivered; //!< per bin: of those, Intents decoded there

    /// End-to-end latency of every Intent received: reception time minus the Intent's
    /// timestamp as decoded (J3186 timestamps have 1 ms resolution, rounded down) [s].
    LogHistogram intentLatency{1e-5, 100.0, 0.002};
    /// HV: from the coordination's first Request (the trigger) to its first Response [s].
    LogHistogram responseLatency{1e-5, 100.0, 0.002};
    /// Intent age at use: for every Intent a trigger check's intent-v2x forecast followed,
    /// the check's time minus the Intent's timestamp [s].
    LogHistogram intentAge{1e-5, 100.0, 0.002};
    /// The same ages in bins of AGE_BIN (the last bin: everything beyond).
    std::array<uint64_t, 21> intentAgeBins{};
    /// Width of the Intent age bins [s].
    static constexpr double AGE_BIN = 0.1;

    /// \param age an Intent's age at use [s]
    void AddIntentAge(double age)
    {
        intentAge.Add(age);
        const auto b = static_cast<size_t>(std::max(0.0, age) / AGE_BIN);
        ++intentAgeBins[std::min(b, intentAgeBins.size() - 1)];
    }

    /**
     * \brief Prints the run's message summary: per type sent, received and bytes; malformed
     * and ignored counts; the Intent delivery ratio per distance bin.
     * \param os the stream
     */
    void Print(std::ostream& os) const;

    /// \param r a reason \return its name
    static const char* IgnoredName(Ignored r)
    {
        switch (r)
        {
        case NOT_FOR_US:
            return "not-for-us";
        case UNKNOWN_MANEUVER:
            return "unknown-maneuver";
        case STALE:
            return "stale";
        case OUT_OF_ORDER:
            return "out-of-order";
        case WRONG_SENDER:
            return "wrong-sender";
        case IGNORED_COUNT:
            break;
        }
        return "unknown";
    }
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_STATISTICS_H */
