/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_PERIODIC_ROAD_INDEX_H
#define INTENT_SHARING_PERIODIC_ROAD_INDEX_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The stations of a periodic road by their position along it: buckets of a fixed
 * width along x, so that the stations within reach of a transmitter are found in time
 * proportional to the reach instead of to the number of stations.
 *
 * Both radio channels (HighwayWifiChannel, AbstractWifiChannel) keep one and refresh it from
 * their stations' mobility; distances are minimum-image distances along x on the ring of
 * length L. Plain C++: tests drive it without a simulator.
 */
class PeriodicRoadIndex
{
  public:
    /**
     * \brief Empties the index for a ring of the given length (the buckets' memory is kept).
     * \param length the period L along x [m] (> 0)
     * \param bucketWidth the width of a bucket [m] (> 0)
     * \param stations the number of stations, each to be placed before the next Collect
     */
    void Reset(double length, double bucketWidth, std::size_t stations);

    /**
     * \brief Places a station.
     * \param i the station (< the number given to Reset)
     * \param x its x [m], any real: wrapped onto the ring
     */
    void Place(uint32_t i, double x);

    /**
     * \param x a coordinate [m]
     * \return x wrapped into [0, L)
     */
    double Wrap(double x) const;

    /**
     * \param a a coordinate in [0, L) [m]
     * \param b another [m]
     * \param length L [m]
     * \return their minimum-image distance along x, in [0, L / 2]
     */
    static double RingDistance(double a, double b, double length);

    /**
     * \param i a station
     * \param x a coordinate in [0, L) [m]
     * \return the minimum-image distance along x from where station i was placed to x
     */
    double Distance(uint32_t i, double x) const
    {
        return RingDistance(m_x[i], x, m_length);
    }

    /// \param i a station \return its wrapped x when placed [m]
    double GetX(uint32_t i) const
    {
        return m_x[i];
    }

    /// \return L [m]
    double GetLength() const
    {
        return m_length;
    }

    /// \return the number of stations
    std::size_t GetN() const
    {
        return m_x.size();
    }

    /**
     * \brief The stations within reach of x (minimum-image distance along x at most reach),
     * in ascending order; every station if the reach spans the ring.
     * \param x a coordinate in [0, L) [m]
     * \param reach the reach [m]
     * \param out filled (cleared first)
     */
    void Collect(double x, double reach, std::vector<uint32_t>& out) const;

  private:
    /**
     * \param x a coordinate in [0, L) [m]
     * \return its bucket (the last one also takes what rounding puts beyond it)
     */
    std::size_t BucketOf(double x) const;

    /**
     * \brief Marks in m_found the stations of buckets first to last (inclusive) within reach
     * of x.
     * \param first the first bucket
     * \param last the last bucket
     * \param x a coordinate in [0, L) [m]
     * \param reach the reach [m]
     */
    void CollectBuckets(std::size_t first, std::size_t last, double x, double reach) const;

    double m_length = 0.0;                        //!< L [m]
    double m_bucketWidth = 0.0;                   //!< bucket width [m]
    std::vector<double> m_x;                      //!< wrapped x by station [m]
    std::vector<std::vector<uint32_t>> m_buckets; //!< stations by bucket along x
    mutable std::vector<uint64_t> m_found;        //!< scratch of Collect: a bit per station
};

} // namespace ns3

#endif /* INTENT_SHARING_PERIODIC_ROAD_INDEX_H */
