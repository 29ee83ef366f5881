/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_TRAJECTORY_H
#define INTENT_SHARING_TRAJECTORY_H

#include "ns3/road-geometry.h"

#include <cstdint>
#include <vector>

namespace ns3
{

/// One time-stamped point of a trajectory.
struct TrajectoryPoint
{
    double t = 0.0;    //!< time [s]
    double s = 0.0;    //!< longitudinal position of the front bumper, unwrapped [m]
    uint32_t lane = 0; //!< lane within the direction
    double v = 0.0;    //!< speed [m/s]
    double a = 0.0;    //!< acceleration [m/s^2]
};

/**
 * \ingroup intent-sharing
 * \brief A vehicle's (planned or predicted) trajectory: points at a fixed time step.
 *
 * Positions are unwrapped (they may exceed the road length) so that the trajectory is
 * continuous across the seam; gaps between trajectories are taken on the road with
 * RoadGeometry::Ahead, so they are seam-aware. Lane changes are instantaneous: between two
 * points the lane is the earlier point's. Plain C++; reuses its storage (Clear keeps capacity).
 */
class Trajectory
{
  public:
    Trajectory() = default;

    /**
     * \brief Starts a new trajectory.
     * \param vehicleId the vehicle
     * \param length its length [m]
     * \param t0 time of the first point [s]
     * \param dt time between points [s]
     */
    void Reset(uint32_t vehicleId, double length, double t0, double dt);

    /**
     * \brief Appends the next point (its time is t0 + k dt).
     * \param s position [m]
     * \param lane lane
     * \param v speed [m/s]
     * \param a acceleration [m/s^2]
     */
    void Append(double s, uint32_t lane, double v, double a);

    /// \return the vehicle identifier
    uint32_t GetVehicleId() const
    {
        return m_id;
    }

    /// \return the vehicle length [m]
    double GetLength() const
    {
        return m_length;
    }

    /// \return the number of points
    uint32_t GetN() const
    {
        return static_cast<uint32_t>(m_points.size());
    }

    /// \param k index \return point k
    const TrajectoryPoint& GetPoint(uint32_t k) const
    {
        return m_points[k];
    }

    /// \return time of the first point [s]
    double GetStartTime() const
    {
        return m_t0;
    }

    /// \return time of the last point [s]
    double GetEndTime() const;

    /// \return time between points [s]
    double GetTimeStep() const
    {
        return m_dt;
    }

    /**
     * \brief The state at any time: positions and speeds interpolated linearly between the
     * points, the lane and acceleration of the earlier point; before the first point or after
     * the last, extrapolated at constant speed.
     * \param t time [s]
     * \return the interpolated point
     */
    TrajectoryPoint At(double t) const;

    /**
     * \brief Bumper-to-bumper gap from a rear to a front trajectory at time t, on the road.
     * \param road the road (for the seam)
     * \param rear rear vehicle's trajectory
     * \param front front vehicle's trajectory
     * \param t time [s]
     * \return gap [m]
     */
    static double Gap(const RoadGeometry& road,
                      const Trajectory& rear,
                      const Trajectory& front,
                      double t);

  private:
    uint32_t m_id = 0;                     //!< vehicle
    double m_length = 0.0;                 //!< vehicle length [m]
    double m_t0 = 0.0;                     //!< first point time [s]
    double m_dt = 0.1;                     //!< time step [s]
    std::vector<TrajectoryPoint> m_points; //!< points
};

} // namespace ns3

#endif /* INTENT_SHARING_TRAJECTORY_H */
