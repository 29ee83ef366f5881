/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ROAD_GEOMETRY_H
#define INTENT_SHARING_ROAD_GEOMETRY_H

#include <cstdint>
#include <string>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Geometry of a straight highway section with two directions and a periodic seam.
 *
 * Every vehicle is located by its direction, its lane (0 is the rightmost lane of a direction)
 * and its longitudinal coordinate s in [0, L) measured along its own direction of travel.
 * Direction 0 travels towards +x, direction 1 towards -x, both with right-hand traffic and the
 * median at y = 0. With a periodic road a vehicle leaving at s = L re-enters at s = 0 and all
 * distances along the road are minimum-image distances.
 *
 * Plain C++: no simulator is needed to use it.
 */
class RoadGeometry
{
  public:
    /**
     * \param length road length L [m]
     * \param lanesPerDirection lanes per direction (>= 1)
     * \param laneWidth lane width [m]
     * \param directions number of directions (1 or 2)
     * \param periodic whether the seam at s = L joins s = 0
     * \param medianWidth width of the median between the two carriageways [m]
     */
    RoadGeometry(double length = 5000.0,
                 uint32_t lanesPerDirection = 3,
                 double laneWidth = 3.5,
                 uint32_t directions = 2,
                 bool periodic = true,
                 double medianWidth = 3.0);

    /**
     * \brief The checked alternative to the constructor, which aborts on an invalid road.
     * \param length road length L [m]
     * \param lanesPerDirection lanes per direction
     * \param laneWidth lane width [m]
     * \param directions number of directions
     * \param medianWidth median width [m]
     * \return an empty string if the road is valid, else what is wrong
     */
    static std::string Check(double length,
                             uint32_t lanesPerDirection,
                             double laneWidth,
                             uint32_t directions,
                             double medianWidth);

    /// \return the road length L [m]
    double GetLength() const
    {
        return m_length;
    }

    /// \return the number of lanes per direction
    uint32_t GetLanesPerDirection() const
    {
        return m_lanes;
    }

    /// \return the number of directions
    uint32_t GetDirections() const
    {
        return m_directions;
    }

    /// \return the total number of lanes (all directions)
    uint32_t GetTotalLanes() const
    {
        return m_lanes * m_directions;
    }

    /// \return the lane width [m]
    double GetLaneWidth() const
    {
        return m_laneWidth;
    }

    /// \return true if the road is periodic
    bool IsPeriodic() const
    {
        return m_periodic;
    }

    /**
     * \param s a longitudinal coordinate
     * \return s wrapped into [0, L) on a periodic road, s unchanged otherwise
     */
    double Wrap(double s) const
    {
        // Values within one period of the road (nearly all calls) are returned here, inline:
        // the traffic and the predictors call this for every gap they take.
        if (!m_periodic || (s >= 0.0 && s < m_length))
        {
            return s;
        }
        return WrapOutside(s);
    }

    /**
     * \brief Forward distance from a rear point to a front point along the travel direction.
     * \param sRear coordinate of the rear point
     * \param sFront coordinate of the front point
     * \return sFront - sRear, wrapped into [0, L) on a periodic road
     */
    double Ahead(double sRear, double sFront) const
    {
        return Wrap(sFront - sRear);
    }

    /**
     * \brief Minimum-image signed distance from a to b.
     * \param a first coordinate
     * \param b second coordinate
     * \return b - a, wrapped into [-L/2, L/2) on a periodic road
     */
    double Signed(double a, double b) const
    {
        double d = b - a;
        if (!m_periodic)
        {
            return d;
        }
        d = Wrap(d);
        return d >= 0.5 * m_length ? d - m_length : d;
    }

    /**
     * \param direction 0 or 1
     * \param lane lane index within the direction (0 is the rightmost)
     * \return the global lane index used for per-lane bookkeeping
     */
    uint32_t GlobalLane(uint32_t direction, uint32_t lane) const
    {
        return direction * m_lanes + lane;
    }

    /**
     * \param direction 0 or 1
     * \param s longitudinal coordinate along the direction of travel
     * \return the Cartesian x coordinate [m]
     */
    double X(uint32_t direction, double s) const;

    /**
     * \param direction 0 or 1
     * \param lane lane index within the direction, fractional during a lane change
     * \return the Cartesian y coordinate of the lane centre [m]
     */
    double Y(uint32_t direction, double lane) const;

    /**
     * \param direction 0 or 1
     * \return +1 for the direction travelling towards +x, -1 for the other
     */
    double Heading(uint32_t direction) const
    {
        return direction == 0 ? 1.0 : -1.0;
    }

  private:
    /**
     * \brief Wrap() of a value outside [0, L) on a periodic road.
     * \param s the coordinate
     * \return s wrapped into [0, L)
     */
    double WrapOutside(double s) const;

    double m_length;       //!< road length L [m]
    uint32_t m_lanes;      //!< lanes per direction
    double m_laneWidth;    //!< lane width [m]
    uint32_t m_directions; //!< number of directions
    bool m_periodic;       //!< periodic seam
    double m_median;       //!< median width [m]
};

} // namespace ns3

#endif /* INTENT_SHARING_ROAD_GEOMETRY_H */
