/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "log-histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ns3
{

LogHistogram::LogHistogram(double lo, double hi, double resolution)
    : m_lo(lo),
      m_logLo(std::log(lo)),
      m_logStep(std::log1p(resolution)),
      m_n(0),
      m_sum(0.0),
      m_min(std::numeric_limits<double>::infinity()),
      m_max(-std::numeric_limits<double>::infinity())
{
    if (!(lo > 0.0) || !(hi > lo) || !(resolution > 0.0))
    {
        throw std::invalid_argument("LogHistogram: need 0 < lo < hi and resolution > 0");
    }
    const auto regular = static_cast<std::size_t>(std::ceil((std::log(hi) - m_logLo) / m_logStep));
    m_count.assign(regular + 2, 0);
}

std::size_t
LogHistogram::BinOf(double x) const
{
    if (!(x >= m_lo))
    {
        return 0;
    }
    const double k = std::floor((std::log(x) - m_logLo) / m_logStep);
    return std::min(static_cast<std::size_t>(k) + 1, m_count.size() - 1);
}

void
LogHistogram::Add(double x)
{
    x = std::max(x, 0.0);
    ++m_count[BinOf(x)];
    ++m_n;
    m_sum += x;
    m_min = std::min(m_min, x);
    m_max = std::max(m_max, x);
}

uint64_t
LogHistogram::GetCount() const
{
    return m_n;
}

double
LogHistogram::GetMean() const
{
    return m_n ? m_sum / static_cast<double>(m_n) : 0.0;
}

std::size_t
LogHistogram::GetBinCount() const
{
    return m_count.size();
}

double
LogHistogram::GetPercentile(double q) const
{
    if (m_n == 0)
    {
        return 0.0;
    }
    q = std::min(std::max(q, 0.0), 1.0);
    const auto rank =
        std::max<uint64_t>(1,
                           static_cast<uint64_t>(std::ceil(q * static_cast<double>(m_n) - 1e-9)));
    // The extremes are known exactly.
    if (rank == 1)
    {
        return m_min;
    }
    if (rank == m_n)
    {
        return m_max;
    }
    uint64_t seen = 0;
    std::size_t b = 0;
    for (; b < m_count.size(); ++b)
    {
        seen += m_count[b];
        if (seen >= rank)
        {
            break;
        }
    }
    double value;
    if (b == 0)
    {
        value = m_min;
    }
    else if (b == m_count.size() - 1)
    {
        value = m_max;
    }
    else
    {
        // Geometric centre of [lo r^(b-1), lo r^b).
        value = std::exp(m_logLo + (static_cast<double>(b) - 0.5) * m_logStep);
    }
    return std::min(std::max(value, m_min), m_max);
}

} // namespace ns3
