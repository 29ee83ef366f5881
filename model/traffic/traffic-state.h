/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_TRAFFIC_STATE_H
#define INTENT_SHARING_TRAFFIC_STATE_H

#include "acceleration-profile.h"
#include "aligned-allocator.h"
#include "no-vehicle.h"
#include "road-geometry.h"
#include "vehicle-params.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ns3
{

class TrafficStepper;

/**
 * \ingroup intent-sharing
 * \brief The state of a set of vehicles on a road: contiguous per-vehicle arrays plus the
 * order of the vehicles in each lane.
 *
 * The set may be the whole road or a copy of part of it (the window a predictor forecasts):
 * CopyWindow() builds one. Positions s are the front bumpers along the direction of travel.
 * Per-lane lists are sorted by s, so own-lane leaders and followers are O(1) lookups, with the
 * seam of a periodic road handled by wrapping around the list. Plain C++.
 */
class TrafficState
{
  public:
    static constexpr uint32_t NONE = NO_VEHICLE; //!< "no vehicle" (the module's one sentinel)

    /// Initial values of one vehicle.
    struct VehicleInit
    {
        uint32_t id = 0;         //!< stable vehicle identifier
        uint32_t type = 0;       //!< index into the vehicle type table
        double desiredSpeed = 0; //!< this vehicle's v0 [m/s]
        uint32_t direction = 0;  //!< direction of travel
        uint32_t lane = 0;       //!< lane within the direction
        double position = 0;     //!< s of the front bumper [m]
        double speed = 0;        //!< [m/s]
        uint32_t lanePhase = 0;  //!< offset of the lane-change decision schedule [steps]
    };

    /// \param road the road the vehicles are on
    explicit TrafficState(const RoadGeometry& road = RoadGeometry());

    /**
     * \brief Removes every vehicle and sets the road (capacity is kept: no allocation later).
     * \param road the road
     */
    void Reset(const RoadGeometry& road);

    /**
     * \brief Sets the vehicle type table.
     * \param types one entry per type index used in VehicleInit::type
     */
    void SetTypes(const std::vector<VehicleParams>& types);

    /**
     * \brief Appends a vehicle; call SortLanes() after the last one.
     * \param init initial values
     * \return the vehicle's index in this state
     */
    uint32_t Add(const VehicleInit& init);

    /// \brief Rebuilds the per-lane order from the positions.
    void SortLanes();

    /**
     * \brief Makes this state a copy of some vehicles of another one (allocation-free once the
     * capacity is reached).
     * \param src the source state
     * \param indices indices in src, in ascending order
     * \param road the road of the copy (src's own road keeps the arithmetic identical)
     */
    void CopyWindow(const TrafficState& src,
                    const std::vector<uint32_t>& indices,
                    const RoadGeometry& road);

    /// \return the number of vehicles
    uint32_t GetN() const
    {
        return static_cast<uint32_t>(m_s.size());
    }

    /// \return the road
    const RoadGeometry& GetRoad() const
    {
        return m_road;
    }

    /// \return the current time [s]
    double GetTime() const
    {
        return m_time;
    }

    /// \return the number of steps taken
    uint64_t GetStep() const
    {
        return m_step;
    }

    /**
     * \brief Sets the clock (a copy starts at the time of its source).
     * \param time time [s]
     * \param step step count
     */
    void SetClock(double time, uint64_t step)
    {
        m_time = time;
        m_step = step;
    }

    /// \param i index \return the stable vehicle identifier
    uint32_t GetId(uint32_t i) const
    {
        return m_id[i];
    }

    /// \param id a vehicle identifier \return its index here, or NONE
    uint32_t IndexOf(uint32_t id) const;

    /// \param i index \return position s of the front bumper [m]
    double GetPosition(uint32_t i) const
    {
        return m_s[i];
    }

    /// \param i index \return speed [m/s]
    double GetSpeed(uint32_t i) const
    {
        return m_v[i];
    }

    /// \param i index \return acceleration applied in the last step [m/s^2]
    double GetAcceleration(uint32_t i) const
    {
        return m_acc[i];
    }

    /// \param i index \return desired speed v0 [m/s]
    double GetDesiredSpeed(uint32_t i) const
    {
        return m_v0[i];
    }

    /// \param i index \return length [m]
    double GetLength(uint32_t i) const
    {
        return m_len[i];
    }

    /// \param i index \return direction of travel
    uint32_t GetDirection(uint32_t i) const
    {
        return m_lane[i] / m_road.GetLanesPerDirection();
    }

    /// \param i index \return lane within the direction (0 is the rightmost)
    uint32_t GetLane(uint32_t i) const
    {
        return m_lane[i] % m_road.GetLanesPerDirection();
    }

    /// \param i index \return global lane index
    uint32_t GetGlobalLane(uint32_t i) const
    {
        return m_lane[i];
    }

    /// \param i index \return the vehicle's type index
    uint32_t GetType(uint32_t i) const
    {
        return m_type[i];
    }

    /// \param i index \return the vehicle's class parameters
    const VehicleParams& GetParams(uint32_t i) const
    {
        return m_types[m_type[i]];
    }

    /// \return the vehicle type table
    const std::vector<VehicleParams>& GetTypes() const
    {
        return m_types;
    }

    /// \param i index \return the offset of its lane-change schedule [steps]
    uint32_t GetLanePhase(uint32_t i) const
    {
        return m_phase[i];
    }

    /// \param i index \return the time of its last lane change [s] (-inf if none)
    double GetLastLaneChange(uint32_t i) const
    {
        return m_lastChange[i];
    }

    /**
     * \brief A frozen vehicle keeps its speed and lane (the edge of a predicted window).
     * \param i index
     * \param frozen whether it is frozen
     */
    void SetFrozen(uint32_t i, bool frozen)
    {
        m_frozen[i] = frozen ? 1 : 0;
    }

    /// \param i index \return true if frozen
    bool IsFrozen(uint32_t i) const
    {
        return m_frozen[i] != 0;
    }

    /**
     * \brief Puts a vehicle where a trajectory it announced says it is (a predictor following
     * a received Intent); call SortLanes() after the last one.
     * \param i index
     * \param s position [m] (wrapped onto the road)
     * \param v speed [m/s]
     * \param a acceleration [m/s^2]
     */
    void SetKinematics(uint32_t i, double s, double v, double a)
    {
        m_s[i] = m_road.Wrap(s);
        m_v[i] = v;
        m_acc[i] = a;
    }

    /**
     * \brief Imposes an acceleration profile (a controller's hook).
     * \param i index
     * \param profile the profile
     */
    void ImposeProfile(uint32_t i, const AccelerationProfile& profile)
    {
        m_profile[i] = profile;
    }

    /// \param i index
    void ReleaseProfile(uint32_t i)
    {
        m_profile[i].active = false;
    }

    /// \param i index \return its profile
    const AccelerationProfile& GetProfile(uint32_t i) const
    {
        return m_profile[i];
    }

    /**
     * \brief Directs a vehicle to change to a lane as soon as that is safe and beneficial,
     * checked every step (the HV of a coordination).
     * \param i index
     * \param lane target lane within the direction, or -1 to return to plain MOBIL
     */
    void SetDirectedLane(uint32_t i, int32_t lane)
    {
        m_directed[i] = lane;
    }

    /// \param i index \return the directed target lane, or -1
    int32_t GetDirectedLane(uint32_t i) const
    {
        return m_directed[i];
    }

    /**
     * \param globalLane a global lane index
     * \return the vehicles of the lane, sorted by position
     */
    const std::vector<uint32_t>& GetLaneVehicles(uint32_t globalLane) const
    {
        return m_order[globalLane];
    }

    /// \param i index \return its position in GetLaneVehicles() of its lane
    uint32_t GetRank(uint32_t i) const
    {
        return m_rank[i];
    }

    /// \param i index \return its own-lane leader, or NONE
    uint32_t Leader(uint32_t i) const;

    /// \param i index \return its own-lane follower, or NONE
    uint32_t Follower(uint32_t i) const;

    /**
     * \param globalLane lane
     * \param s position
     * \param exclude a vehicle to skip (NONE: none)
     * \return the first vehicle of the lane strictly ahead of s, or NONE
     */
    uint32_t LeaderAt(uint32_t globalLane, double s, uint32_t exclude = NONE) const;

    /**
     * \param globalLane lane
     * \param s position
     * \param exclude a vehicle to skip (NONE: none)
     * \return the last vehicle of the lane at or behind s, or NONE
     */
    uint32_t FollowerAt(uint32_t globalLane, double s, uint32_t exclude = NONE) const;

    /**
     * \param rear index of the rear vehicle
     * \param front index of the front vehicle
     * \return bumper-to-bumper gap from rear to front along the road [m]
     */
    double Gap(uint32_t rear, uint32_t front) const
    {
        return m_road.Ahead(m_s[rear], m_s[front]) - m_len[front];
    }

    /**
     * \param globalLane lane
     * \param s position
     * \return the gap from s to the nearest obstacle ahead in that lane [m], or +inf
     */
    double ObstacleAhead(uint32_t globalLane, double s) const;

    /**
     * \brief Moves a vehicle to another lane of its direction, keeping the lane lists sorted.
     * \param i index
     * \param lane target lane within the direction
     */
    void MoveToLane(uint32_t i, uint32_t lane);

    /// \return a hash of the full kinematic state (bit patterns), for determinism checks
    uint64_t Hash() const;

  private:
    friend class TrafficStepper;

    /// \return the rank in the lane of the first vehicle strictly ahead of s (size if none)
    size_t FirstAhead(uint32_t globalLane, double s) const;

    /// \brief Recomputes m_rank for one lane.
    void Rerank(uint32_t globalLane);

    RoadGeometry m_road;                        //!< the road
    std::vector<VehicleParams> m_types;         //!< vehicle type table
    double m_time = 0.0;                        //!< current time [s]
    uint64_t m_step = 0;                        //!< steps taken
    std::vector<uint32_t> m_id;                 //!< stable identifiers
    std::vector<uint32_t> m_type;               //!< type index
    AlignedDoubles m_s;                         //!< front-bumper position [m]
    AlignedDoubles m_v;                         //!< speed [m/s]
    AlignedDoubles m_acc;                       //!< last applied acceleration [m/s^2]
    AlignedDoubles m_v0;                        //!< desired speed [m/s]
    AlignedDoubles m_T;                         //!< time gap [s]
    AlignedDoubles m_a;                         //!< maximum acceleration [m/s^2]
    AlignedDoubles m_b;                         //!< comfortable deceleration [m/s^2]
    AlignedDoubles m_s0;                        //!< minimum gap [m]
    AlignedDoubles m_len;                       //!< length [m]
    std::vector<uint32_t> m_lane;               //!< global lane
    std::vector<uint32_t> m_rank;               //!< index within its lane list
    std::vector<uint32_t> m_phase;              //!< lane-change schedule offset [steps]
    AlignedDoubles m_lastChange;                //!< time of the last lane change [s]
    std::vector<uint8_t> m_frozen;              //!< constant speed, no lane change
    std::vector<int32_t> m_directed;            //!< directed target lane or -1
    std::vector<AccelerationProfile> m_profile; //!< imposed profiles
    std::vector<std::vector<uint32_t>> m_order; //!< per lane, vehicles sorted by s
    std::vector<uint32_t> m_obstacles;          //!< indices of the obstacles
};

} // namespace ns3

#endif /* INTENT_SHARING_TRAFFIC_STATE_H */
