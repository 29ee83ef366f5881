/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "abstract-wifi-parameters.h"

#include "ns3/wifi-phy.h"

namespace ns3
{

Time
AbstractWifiParameters::GetTxDuration(uint32_t payloadBytes) const
{
    auto it = m_durations.find(payloadBytes);
    if (it != m_durations.end())
    {
        return it->second;
    }
    const Time d = WifiPhy::CalculateTxDuration(payloadBytes + overheadBytes, txVector, band);
    m_durations.emplace(payloadBytes, d);
    return d;
}

} // namespace ns3
