/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_PREDICTED_SCENE_H
#define INTENT_SHARING_PREDICTED_SCENE_H

#include "trajectory.h"

#include "ns3/no-vehicle.h"
#include "ns3/road-geometry.h"
#include "ns3/traffic-state.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief What an ego vehicle believes about its neighbourhood: one trajectory per vehicle it
 * knows of (itself included), all on the same time grid, plus what the trigger needs to apply
 * the driving model to them (type and desired speed).
 *
 * Filled by a TrajectoryPredictor, read by the LaneChangeTrigger. Storage is reused between
 * predictions (no allocation once the largest scene has been seen).
 */
class PredictedScene
{
  public:
    /**
     * \brief Empties the scene.
     * \param road the road
     * \param ego the ego's vehicle identifier
     * \param t0 time of the first point [s]
     * \param dt time between points [s]
     * \param source the predictor's name
     */
    void Reset(const RoadGeometry& road, uint32_t ego, double t0, double dt, const char* source);

    /**
     * \brief Adds a vehicle and returns its (empty) trajectory to fill.
     * \param id vehicle identifier
     * \param type type index in the traffic's type table
     * \param desiredSpeed the vehicle's v0 (as far as the predictor knows) [m/s]
     * \param length length [m]
     * \return the trajectory
     */
    Trajectory& Add(uint32_t id, uint32_t type, double desiredSpeed, double length);

    /**
     * \brief Adds every vehicle of a window state, or one of them, each with its current point
     * (the start of a forecast the predictor then steps; with every vehicle, vehicle k of the
     * window is trajectory k).
     * \param window the window
     * \param only the index in the window of the one vehicle to record (a planner needs only
     * its own trajectory), or NO_VEHICLE for all
     */
    void AddWindow(const TrafficState& window, uint32_t only = NO_VEHICLE);

    /**
     * \brief Appends the current point of every window vehicle AddWindow() recorded, unwrapped
     * across the seam of a periodic road (positions continue past L instead of jumping back
     * to 0).
     * \param window the window AddWindow() started from, one step later
     */
    void AppendWindow(const TrafficState& window);

    /// \return the number of vehicles
    uint32_t GetN() const
    {
        return m_n;
    }

    /// \param k index \return its trajectory
    const Trajectory& GetTrajectory(uint32_t k) const
    {
        return m_trajectories[k];
    }

    /// \param k index \return mutable trajectory
    Trajectory& GetTrajectory(uint32_t k)
    {
        return m_trajectories[k];
    }

    /// \param k index \return its type index
    uint32_t GetType(uint32_t k) const
    {
        return m_types[k];
    }

    /// \param k index \return its desired speed [m/s]
    double GetDesiredSpeed(uint32_t k) const
    {
        return m_v0[k];
    }

    /// \param id vehicle identifier \return its index, or NO_VEHICLE
    uint32_t Find(uint32_t id) const;

    /// \return the ego's identifier
    uint32_t GetEgo() const
    {
        return m_ego;
    }

    /// \return the road
    const RoadGeometry& GetRoad() const
    {
        return m_road;
    }

    /// \return time of the first point [s]
    double GetStartTime() const
    {
        return m_t0;
    }

    /// \return time between points [s]
    double GetTimeStep() const
    {
        return m_dt;
    }

    /// \return the name of the predictor that filled it
    const char* GetSource() const
    {
        return m_source;
    }

  private:
    RoadGeometry m_road;                    //!< the road
    uint32_t m_ego = 0;                     //!< ego identifier
    double m_t0 = 0.0;                      //!< first point time
    double m_dt = 0.1;                      //!< time step
    const char* m_source = "";              //!< predictor name
    uint32_t m_n = 0;                       //!< vehicles in use
    std::vector<Trajectory> m_trajectories; //!< trajectories (capacity reused)
    std::vector<uint32_t> m_ids;            //!< identifiers
    std::vector<uint32_t> m_types;          //!< type indices
    std::vector<double> m_v0;               //!< desired speeds
    std::vector<uint32_t> m_members;        //!< AppendWindow: window index of each trajectory
    std::vector<double> m_unwrap;           //!< AppendWindow: offset added to unwrap positions
    std::vector<double> m_lastS;            //!< AppendWindow: last recorded position
};

} // namespace ns3

#endif /* INTENT_SHARING_PREDICTED_SCENE_H */
