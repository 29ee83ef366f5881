/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_LANE_CHANGE_TRIGGER_H
#define INTENT_SHARING_LANE_CHANGE_TRIGGER_H

#include "ns3/mobil-model.h"
#include "ns3/predicted-scene.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"
#include "ns3/vehicle-params.h"

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The decision to start a coordinated lane change, taken on predicted trajectories.
 *
 * Condition 1: at some time within the window (5 s) a change of the ego (future HV) to the
 * target lane would be beneficial but unsafe because of V_adj, the vehicle that would become
 * its new follower (the changer's own side of the safety criterion holding). Condition 2: if
 * V_adj decelerated at -2 m/s^2 for 1 s from now and then kept its speed, the change would be
 * safe and still beneficial at some time within the window, without V_adj's follower having
 * to brake harder than its b_safe. The earliest such time is the intended lane-change time.
 * "Safe" and "beneficial" are the traffic's own MOBIL evaluation (MobilModel::Evaluate) on a
 * snapshot of the predicted neighbourhood at each time of the trajectories' grid, with the
 * neighbours' driving model as far as the ego knows it (Config::neighbourModel). Plain C++.
 */
class LaneChangeTrigger
{
  public:
    /// What the ego knows of a neighbour's driving model (the ego always knows its own).
    enum NeighbourModel : uint8_t
    {
        /// The class's defaults (desired speed: the class mean): a sensor or a CAM gives a
        /// neighbour's position, speed, lane and length, not its driver's desired speed.
        CLASS_DEFAULTS = 0,
        /// The neighbour's true desired speed, as the scene carries it.
        TRUE_VALUES = 1,
    };

    /// Settings.
    struct Config
    {
        NeighbourModel neighbourModel = CLASS_DEFAULTS;     //!< neighbours' model in the checks
        MobilModel::Benefit benefit = MobilModel::OWN_GAIN; //!< meaning of "beneficial"
        bool overtakingOnly = true;          //!< only leftward (overtaking) changes trigger
        double window = 5.0;                 //!< look-ahead of both conditions [s]
        double rvDeceleration = -2.0;        //!< RV profile, first phase [m/s^2]
        double rvDecelerationDuration = 1.0; //!< RV profile, first phase length [s]
        double laneChangeDuration = 0.0;     //!< completion estimate minus intended time [s]
        /// Not the study's rule (0, its first passage): the change, once safe and beneficial
        /// with the RV's profile, must stay so at every step for this long [s].
        double persistence = 0.0;
    };

    /// Why a check did not fire.
    enum Reason : uint8_t
    {
        FIRED = 0,          //!< both conditions hold
        NO_TARGET = 1,      //!< no allowed target lane
        NOT_BENEFICIAL = 2, //!< never beneficial within the window
        FREE = 3,           //!< beneficial and already safe: no help needed
        NOT_OBSTRUCTED = 4, //!< unsafe, but not because of a follower in the target lane
        INFEASIBLE = 5,     //!< the RV profile does not make it safe and beneficial in time
        RV_FOLLOWER = 6,    //!< the RV's deceleration would endanger its own follower
        OWN_CHANGE = 7,     //!< the ego is predicted to change lanes by itself first
        RV_UNEQUIPPED = 8,  //!< V_adj has no MSCM service: there is no one to ask to yield
        NOT_PERSISTENT = 9, //!< feasible, but not safe and beneficial for Config::persistence
    };

    /// The outcome of one check.
    struct Decision
    {
        bool fire = false;           //!< start a coordination
        Reason reason = NO_TARGET;   //!< why (not)
        uint32_t hv = 0;             //!< ego (HV) identifier
        uint32_t rv = 0;             //!< RV identifier (V_adj)
        uint32_t targetLane = 0;     //!< target lane within the direction
        double obstructedTime = 0.0; //!< first time condition 1 held [s]
        double intendedTime = 0.0;   //!< intended lane-change time [s]
        double completionTime = 0.0; //!< estimated maneuver completion time [s]
    };

    /// Default settings.
    LaneChangeTrigger();

    /// \param config settings
    explicit LaneChangeTrigger(const Config& config);

    /// \return the settings
    const Config& GetConfig() const
    {
        return m_config;
    }

    /// \param config settings
    void SetConfig(const Config& config)
    {
        m_config = config;
    }

    /**
     * \brief Mixed fleets: which vehicles can be asked to yield. An HV learns it as it learns
     * their station identifiers (their own messages: CAM/BSM awareness, Intents); a vehicle
     * without the service has neither. Condition 1 holding with an unequipped V_adj gives
     * RV_UNEQUIPPED: the study's RV is V_adj, so no other vehicle is asked instead.
     * \param equipped by vehicle identifier, 1 if equipped; null (default): every vehicle
     * (the pointee must outlive its use)
     */
    void SetEquipped(const std::vector<uint8_t>* equipped)
    {
        m_equipped = equipped;
    }

    /**
     * \brief Checks every allowed target lane (left first) and returns the first firing
     * decision, or the last non-firing one.
     * \param scene the ego's predicted neighbourhood
     * \param types the traffic's vehicle type table
     * \param stepper the traffic's stepper (its settings define the driving model)
     * \return the decision
     */
    Decision Evaluate(const PredictedScene& scene,
                      const std::vector<VehicleParams>& types,
                      const TrafficStepper& stepper);

    /**
     * \brief Checks one target lane.
     * \param scene the ego's predicted neighbourhood
     * \param types the traffic's vehicle type table
     * \param stepper the traffic's stepper
     * \param targetLane target lane within the direction
     * \return the decision
     */
    Decision EvaluateLane(const PredictedScene& scene,
                          const std::vector<VehicleParams>& types,
                          const TrafficStepper& stepper,
                          uint32_t targetLane);

  private:
    /**
     * \brief Builds the snapshot of the ego's neighbourhood at grid point k.
     * \param scene the scene
     * \param types type table
     * \param k grid index
     * \param targetLane target lane
     * \param rv scene index of a vehicle to move along the RV profile, or NONE
     * \return the ego's index in the snapshot
     */
    uint32_t Snapshot(const PredictedScene& scene,
                      const std::vector<VehicleParams>& types,
                      uint32_t k,
                      uint32_t targetLane,
                      uint32_t rv);

    /**
     * \brief Condition 2's test at one grid point (also the persistence rule's).
     * \param scene the scene
     * \param types type table
     * \param stepper the driving model
     * \param k grid index
     * \param targetLane target lane
     * \param rv scene index of the RV, which follows the RV profile
     * \return true if the change is allowed, safe and beneficial there
     */
    bool SafeAndBeneficialAt(const PredictedScene& scene,
                             const std::vector<VehicleParams>& types,
                             const TrafficStepper& stepper,
                             uint32_t k,
                             uint32_t targetLane,
                             uint32_t rv);

    /**
     * \param scene the scene
     * \param rv scene index of the RV
     * \param t time since the start of the scene [s]
     * \param s output position [m]
     * \param v output speed [m/s]
     */
    void RvProfile(const PredictedScene& scene, uint32_t rv, double t, double& s, double& v) const;

    /**
     * \param scene the scene
     * \param types type table
     * \param j scene index
     * \return the desired speed the checks use for vehicle j: its own for the ego, else as
     * Config::neighbourModel says
     */
    double DesiredSpeedOf(const PredictedScene& scene,
                          const std::vector<VehicleParams>& types,
                          uint32_t j) const;

    Config m_config;                                  //!< settings
    TrafficState m_snapshot;                          //!< scratch snapshot
    std::vector<uint32_t> m_members;                  //!< scratch: scene indices in the snapshot
    std::vector<uint32_t> m_sceneOf;                  //!< snapshot index -> scene index
    const std::vector<uint8_t>* m_equipped = nullptr; //!< by identifier (null: all)
};

} // namespace ns3

#endif /* INTENT_SHARING_LANE_CHANGE_TRIGGER_H */
