/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_RECEIVED_INTENT_H
#define INTENT_SHARING_RECEIVED_INTENT_H

#include "ns3/mscm-message.h"
#include "ns3/ptr.h"
#include "ns3/road-geometry.h"
#include "ns3/simple-ref-count.h"
#include "ns3/vehicle-params.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief A decoded Intent as its receivers use it: the sender's planned trajectory, ready to be
 * queried at any time.
 *
 * Built once per transmission (Create) and shared by every receiver through a
 * Ptr<const ReceivedIntent>, so it is immutable and At() is cheap: a binary search
 * over at most MscmMessage::MAX_POINTS points and a cubic, or, at the times of the traffic's
 * clock (multiples of the grid step given to Create), a table lookup. The table holds what the
 * cubic gives at those times, computed once on construction by the same code, so At() returns
 * the same numbers bit for bit with or without it; it pays because one Intent is read by every
 * receiver at every step of every prediction and plan (some 150 receivers, five plans a second
 * each, 60 steps a plan) while its grid holds some 60 times. Positions are unwrapped on
 * construction: the first point is wrapped into [0, L) and every later one continues from its
 * predecessor by the minimum-image distance, so they grow continuously across the seam whether
 * the sender wrapped them or not. The vehicle class is guessed from the length, as a receiver
 * knows a vehicle's length (J2735 VehicleSize) but not its driver's parameters. Plain C++,
 * counted by ns-3's SimpleRefCount (not atomic: a simulation is one thread, and every
 * reception copies one reference into its receiver's IntentStore).
 */
class ReceivedIntent : public SimpleRefCount<ReceivedIntent>
{
  public:
    /// One point of the planned trajectory.
    struct Point
    {
        double t;      //!< time (simulation clock) [s]
        double s;      //!< front bumper, unwrapped [m]
        double v;      //!< speed [m/s]
        uint32_t lane; //!< lane within the direction
    };

    /**
     * \brief Builds the receivers' view of an Intent, or rejects it.
     *
     * Rejected (nullptr): a message that is not an Intent, a direction or lane outside the road,
     * a non-finite number, a negative speed or length, point times that do not strictly
     * increase. Without trajectory points the sender's current state is the only point; when
     * the message's timestamp precedes the first point, the current state is put in front.
     * \param msg the decoded message
     * \param road the road (lanes, directions, seam)
     * \param types the traffic's vehicle type table (for the class guess)
     * \param gridStep the step of the clock At() will mostly be asked about (the traffic's time
     * step: times static_cast<double>(k) * gridStep, as TrafficStepper keeps its clock): the
     * interpolant at those times between the first and the last point is tabulated; 0 (or not
     * finite and > 0): no table
     * \return the shared, immutable intent, or nullptr if the message is not usable
     */
    static Ptr<const ReceivedIntent> Create(const MscmMessage& msg,
                                            const RoadGeometry& road,
                                            const std::vector<VehicleParams>& types,
                                            double gridStep = 0.0);

    /**
     * \brief The type whose length is nearest to a vehicle's, obstacles excluded (ties: the
     * lower index).
     * \param length the vehicle length [m]
     * \param types the type table
     * \return the type index (0 if the table holds obstacles only)
     */
    static uint32_t GuessType(double length, const std::vector<VehicleParams>& types);

    /// \return the sender's identifier
    uint32_t GetSender() const
    {
        return m_sender;
    }

    /// \return the message timestamp (simulation clock) [s]
    double GetTimestamp() const
    {
        return m_timestamp;
    }

    /// \return the sender's direction of travel
    uint32_t GetDirection() const
    {
        return m_direction;
    }

    /// \return the sender's length [m]
    double GetLength() const
    {
        return m_length;
    }

    /// \return the guessed type index in the traffic's table
    uint32_t GetType() const
    {
        return m_type;
    }

    /// \return the number of points (>= 1)
    uint32_t GetN() const
    {
        return static_cast<uint32_t>(m_points.size());
    }

    /// \param k index \return point k
    const Point& GetPoint(uint32_t k) const
    {
        return m_points[k];
    }

    /// \return time of the first point [s]
    double GetStartTime() const
    {
        return m_points.front().t;
    }

    /// \return time of the last point [s]
    double GetEndTime() const
    {
        return m_points.back().t;
    }

    /**
     * \brief The planned state at any time.
     *
     * Between two points, position and speed follow the cubic Hermite interpolant of (s, v)
     * (exact when the acceleration is constant between the points), with the speed kept >= 0
     * and the position between the two points' positions; the lane is that of the point at or
     * before t. Before the first point the first point is extrapolated back at its speed; past
     * the last, forward at the last point's speed, in that point's lane.
     * \param t time [s]
     * \param s position, unwrapped (wrap it with RoadGeometry::Wrap for the road) [m]
     * \param v speed [m/s]
     * \param lane lane within the direction
     * \return the acceleration of the interpolant at t (0 outside the points) [m/s^2]
     */
    double At(double t, double& s, double& v, uint32_t& lane) const;

    /**
     * \brief At(static_cast<double>(step) * gridStep): a time of the clock given by its step
     * number, so that a table built with the same grid step is read without a search or a
     * check of the time (k * gridStep are distinct doubles for distinct |k| < 2^52, so the
     * step number names the table entry At() would find). Same results as At() bit for bit.
     * \param step the clock's step number
     * \param gridStep the clock's step [s]
     * \param s position, unwrapped [m]
     * \param v speed [m/s]
     * \param lane lane within the direction
     * \return the acceleration [m/s^2]
     */
    double AtStep(int64_t step, double gridStep, double& s, double& v, uint32_t& lane) const
    {
        const int64_t r = step - m_gridFirst;
        if (gridStep == m_gridStep && r >= 0 && r < static_cast<int64_t>(m_grid.size()))
        {
            const GridPoint& g = m_grid[static_cast<std::size_t>(r)];
            s = g.s;
            v = g.v;
            lane = g.lane;
            return g.a;
        }
        return At(static_cast<double>(step) * gridStep, s, v, lane);
    }

    /**
     * \brief At() without the table: always the binary search and the cubic (the reference the
     * table is checked against).
     * \param t time [s]
     * \param s position, unwrapped [m]
     * \param v speed [m/s]
     * \param lane lane within the direction
     * \return the acceleration [m/s^2]
     */
    double Interpolate(double t, double& s, double& v, uint32_t& lane) const;

    /// \return the number of tabulated grid times (0: no table)
    uint32_t GetGridSize() const
    {
        return static_cast<uint32_t>(m_grid.size());
    }

    /**
     * \brief How far a new plan departs from this Intent (the sender's check of the tracking
     * rule: send again when the plan changed significantly since the last Intent sent).
     * \param plan the new plan's points
     * \param road the road (positions compared on it, so wrapped or not does not matter)
     * \param maxDs output: the largest position difference at the plan's point times [m]
     * \param maxDv output: the largest speed difference at those times [m/s]
     * \return true if the lane differs at any of those times
     */
    bool Compare(const std::vector<MscmTrajectoryPoint>& plan,
                 const RoadGeometry& road,
                 double& maxDs,
                 double& maxDv) const;

  private:
    ReceivedIntent() = default;

    /// The interpolant at one grid time.
    struct GridPoint
    {
        double s;      //!< position, unwrapped [m]
        double v;      //!< speed [m/s]
        double a;      //!< acceleration [m/s^2]
        uint32_t lane; //!< lane within the direction
    };

    /**
     * \brief Tabulates the interpolant at the grid times within [first point, last point).
     * \param gridStep the grid step [s]
     */
    void FillGrid(double gridStep);

    uint32_t m_sender = 0;         //!< sender identifier
    double m_timestamp = 0.0;      //!< message timestamp [s]
    uint32_t m_direction = 0;      //!< direction of travel
    double m_length = 0.0;         //!< vehicle length [m]
    uint32_t m_type = 0;           //!< guessed type index
    std::vector<Point> m_points;   //!< the planned trajectory (unwrapped)
    double m_gridStep = 0.0;       //!< grid step [s] (0: no table)
    double m_gridInverse = 0.0;    //!< 1 / m_gridStep (to guess a time's grid index)
    int64_t m_gridFirst = 0;       //!< grid index of m_grid[0]
    std::vector<GridPoint> m_grid; //!< the interpolant at consecutive grid times
};

} // namespace ns3

#endif /* INTENT_SHARING_RECEIVED_INTENT_H */
