/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "periodic-road-index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ns3
{

void
PeriodicRoadIndex::Reset(double length, double bucketWidth, std::size_t stations)
{
    if (!(length > 0.0) || !std::isfinite(length) || !(bucketWidth > 0.0))
    {
        throw std::invalid_argument(
            "PeriodicRoadIndex: the length must be finite and > 0 m, the bucket width > 0 m");
    }
    m_length = length;
    m_bucketWidth = bucketWidth;
    const auto nBuckets = static_cast<std::size_t>(std::ceil(length / bucketWidth));
    m_buckets.resize(nBuckets);
    for (auto& bucket : m_buckets)
    {
        bucket.clear();
    }
    m_x.assign(stations, 0.0);
}

double
PeriodicRoadIndex::Wrap(double x) const
{
    const double w = x - m_length * std::floor(x / m_length);
    return w < m_length ? w : 0.0;
}

double
PeriodicRoadIndex::RingDistance(double a, double b, double length)
{
    const double dx = std::abs(a - b);
    return std::min(dx, length - dx);
}

void
PeriodicRoadIndex::Place(uint32_t i, double x)
{
    const double w = Wrap(x);
    m_x[i] = w;
    m_buckets[BucketOf(w)].push_back(i);
}

std::size_t
PeriodicRoadIndex::BucketOf(double x) const
{
    return std::min(static_cast<std::size_t>(x / m_bucketWidth), m_buckets.size() - 1);
}

void
PeriodicRoadIndex::CollectBuckets(std::size_t first, std::size_t last, double x, double reach) const
{
    for (std::size_t k = first; k <= last; ++k)
    {
        for (uint32_t i : m_buckets[k])
        {
            if (RingDistance(m_x[i], x, m_length) <= reach)
            {
                m_found[i >> 6] |= uint64_t{1} << (i & 63);
            }
        }
    }
}

void
PeriodicRoadIndex::Collect(double x, double reach, std::vector<uint32_t>& out) const
{
    out.clear();
    if (2.0 * reach >= m_length)
    {
        // No point of the ring is farther than L / 2: every station, already in order.
        for (std::size_t i = 0; i < m_x.size(); ++i)
        {
            out.push_back(static_cast<uint32_t>(i));
        }
        return;
    }
    // [x - reach, x + reach] on the ring: one interval of [0, L), or two where it crosses the
    // seam ([0, b] and [a, L)). The buckets are cut from 0 (the last one may be narrower), so
    // each interval is cut at the seam before it is mapped to buckets.
    // The stations found are marked in a bit set and read out in ascending order: cheaper than
    // sorting the buckets' lists (a transmission reaches ~200 of a few thousand stations).
    m_found.assign((m_x.size() + 63) / 64, 0);
    const std::size_t last = m_buckets.size() - 1;
    const double lo = x - reach;
    const double hi = x + reach;
    if (lo >= 0.0 && hi < m_length)
    {
        CollectBuckets(BucketOf(lo), BucketOf(hi), x, reach);
    }
    else
    {
        const std::size_t b = BucketOf(hi < m_length ? hi : hi - m_length);
        const std::size_t a = BucketOf(lo >= 0.0 ? lo : lo + m_length);
        if (a <= b)
        {
            CollectBuckets(0, last, x, reach); // the two ends share a bucket
        }
        else
        {
            CollectBuckets(0, b, x, reach);
            CollectBuckets(a, last, x, reach);
        }
    }
    for (std::size_t w = 0; w < m_found.size(); ++w)
    {
        for (uint64_t bits = m_found[w]; bits != 0; bits &= bits - 1)
        {
            out.push_back(static_cast<uint32_t>(64 * w + __builtin_ctzll(bits)));
        }
    }
}

} // namespace ns3
