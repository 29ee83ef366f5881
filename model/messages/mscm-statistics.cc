/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-statistics.h"

#include <iomanip>

namespace ns3
{

void
MscmStatistics::Print(std::ostream& os) const
{
    const std::ios::fmtflags flags = os.flags();
    const std::streamsize precision = os.precision();
    os << "messages: type                      sent    received   bytes sent\n";
    for (uint32_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
    {
        const PerType& p = types[t];
        if (p.sent == 0 && p.received == 0)
        {
            continue;
        }
        os << "  " << std::left << std::setw(26) << MscmMessage::TypeName(MscmMessage::Type(t))
           << std::right << std::setw(10) << p.sent << std::setw(12) << p.received << std::setw(13)
           << p.bytesSent << "\n";
    }
    os << "malformed packets: " << malformed << "; ignored:";
    for (uint32_t r = 0; r < IGNORED_COUNT; ++r)
    {
        os << " " << IgnoredName(Ignored(r)) << " " << ignored[r];
    }
    os << "\n";
    if (!intentsInRange.empty())
    {
        os << "Intent delivery ratio by distance [m]:";
        os << std::fixed << std::setprecision(3);
        for (size_t b = 0; b < intentsInRange.size(); ++b)
        {
            if (intentsInRange[b] == 0)
            {
                continue;
            }
            os << " " << static_cast<uint32_t>(b * distanceBin) << "-"
               << static_cast<uint32_t>((b + 1) * distanceBin) << ": "
               << static_cast<double>(intentsDelivered[b]) / intentsInRange[b];
        }
        os << "\n";
    }
    os << std::fixed << std::setprecision(1);
    for (const auto& [name, h] :
         {std::pair<const char*, const LogHistogram*>{"Intent latency", &intentLatency},
          {"Request->Response", &responseLatency},
          {"Intent age at use", &intentAge}})
    {
        if (h->GetCount() == 0)
        {
            continue;
        }
        os << name << " [ms]: mean " << h->GetMean() * 1e3 << ", p50 "
           << h->GetPercentile(0.5) * 1e3 << ", p95 " << h->GetPercentile(0.95) * 1e3 << ", p99 "
           << h->GetPercentile(0.99) * 1e3 << " (" << h->GetCount() << ")\n";
    }
    os.flags(flags);
    os.precision(precision);
}

} // namespace ns3
