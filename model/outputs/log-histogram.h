/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_LOG_HISTOGRAM_H
#define INTENT_SHARING_LOG_HISTOGRAM_H

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief A histogram of positive samples with logarithmically spaced bins, for percentiles of
 * long runs without storing the samples.
 *
 * Bin k >= 1 holds [lo * r^(k-1), lo * r^k) with r = 1 + resolution; bin 0 holds everything below
 * lo (zero included), the last bin everything at or above hi. A percentile is the nearest rank:
 * the k-th smallest sample with k = max(1, ceil(q n)), reported as the geometric centre of its
 * bin, clamped to the smallest and largest sample seen (rank 1 and rank n are those exactly);
 * within [lo, hi) its relative error is at most sqrt(r) - 1 (0.1 % for the default resolution
 * 0.002). The mean is exact (sum / n).
 */
class LogHistogram
{
  public:
    /**
     * \param lo lower edge of the first regular bin (> 0)
     * \param hi upper end of the regular bins (> lo)
     * \param resolution relative bin width (> 0)
     */
    LogHistogram(double lo = 1e-6, double hi = 1e3, double resolution = 0.002);

    /// \param x a sample (negative samples count as 0)
    void Add(double x);

    /// \return the number of samples
    uint64_t GetCount() const;

    /// \return the mean of the samples (0 if none)
    double GetMean() const;

    /**
     * \param q the quantile in [0, 1]
     * \return the nearest-rank percentile (0 if no sample)
     */
    double GetPercentile(double q) const;

    /// \return the number of bins (underflow and overflow included)
    std::size_t GetBinCount() const;

  private:
    /// \return the bin of x
    std::size_t BinOf(double x) const;

    double m_lo;                   //!< lower edge of bin 1
    double m_logLo;                //!< ln(m_lo)
    double m_logStep;              //!< ln(1 + resolution)
    std::vector<uint64_t> m_count; //!< samples per bin
    uint64_t m_n;                  //!< samples
    double m_sum;                  //!< sum of the samples
    double m_min;                  //!< smallest sample
    double m_max;                  //!< largest sample
};

} // namespace ns3

#endif /* INTENT_SHARING_LOG_HISTOGRAM_H */
