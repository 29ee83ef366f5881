/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_TRAFFIC_STEPPER_H
#define INTENT_SHARING_TRAFFIC_STEPPER_H

#include "mobil-model.h"
#include "traffic-state.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The one implementation of the driving model: advances a TrafficState by one step.
 *
 * A step computes every acceleration from the same state (IDM, keep-right rule, imposed
 * profiles), integrates with the ballistic scheme, restores the lane order, then takes the
 * lane-change decisions that are due, in vehicle-identifier order, each seeing the previous.
 * The traffic and the intent predictor both run this code, so a forecast cannot drift from
 * the traffic it forecasts. Every step also checks the safety invariant that no two vehicles
 * of a lane overlap, and counts the pairs that do (GetOverlapCount): zero in a valid run. No
 * allocation after the first steps at a given size.
 */
class TrafficStepper
{
  public:
    /// Settings of the driving model that are not per vehicle class.
    struct Config
    {
        double timeStep = 0.1;             //!< dt [s]
        double laneChangeInterval = 1.0;   //!< time between MOBIL decisions of a vehicle [s]
        bool keepRightRule = true;         //!< no passing on the right above vCrit
        double criticalSpeed = 60.0 / 3.6; //!< vCrit of the keep-right rule [m/s]
        double mandatoryDistance = 300.0;  //!< look-ahead at which an obstacle forces a merge [m]
        double mandatoryBias = 2.0;        //!< extra incentive to leave a blocked lane [m/s^2]
        double mandatorySafeDeceleration = 8.0; //!< b_safe of a merge out of a blocked lane
        MobilModel::Benefit directedBenefit = MobilModel::OWN_GAIN; //!< directed changes
        /// A frozen vehicle (the edge of a predicted window) brakes with the IDM when it asks
        /// for more than the comfortable deceleration b, instead of keeping its speed
        /// whatever happens in front of it (false: it never brakes, and can drive into a
        /// vehicle that changed lanes in front of it, as MOBIL counts it as a follower that
        /// reacts).
        bool frozenBrake = true;
    };

    /// A lane change taken during the last step.
    struct LaneChange
    {
        uint32_t index;    //!< vehicle index
        uint32_t fromLane; //!< lane within the direction before
        uint32_t toLane;   //!< lane within the direction after
        bool directed;     //!< taken as a directed (coordinated) change
    };

    /// Default settings.
    TrafficStepper();

    /// \param config settings
    explicit TrafficStepper(const Config& config);

    /// \return the settings
    const Config& GetConfig() const
    {
        return m_config;
    }

    /**
     * \brief Sets the settings; invalid settings abort with the message of Check().
     * \param config new settings
     */
    void SetConfig(const Config& config);

    /**
     * \brief The checked alternative to SetConfig for settings that come from a user.
     * \param config settings
     * \return an empty string if they are valid, else what is wrong (names the setting and
     * the allowed range)
     */
    static std::string Check(const Config& config);

    /**
     * \brief Advances the state by one time step.
     * \param state the state
     */
    void Step(TrafficState& state);

    /**
     * \brief The first half of Step(): accelerations, integration, lane order (the clock
     * advances); no lane change yet.
     * \param state the state
     * \param sortLanes restore the lane order (false: the caller calls
     * TrafficState::SortLanes itself before anything reads the order, e.g. after putting
     * vehicles where their Intents say; the order is the same either way)
     */
    void Move(TrafficState& state, bool sortLanes = true);

    /**
     * \brief Move() for a state some of whose vehicles the caller puts in place itself after
     * the step (a predictor following received Intents): only the others are gathered,
     * overridden, checked for overlaps and wrapped. Their accelerations, positions and speeds
     * are what Move() gives them, bit for bit: the car-following model is still evaluated over
     * the whole arrays (the same vectorised expressions, each vehicle at its own index), with
     * no leader for a placed vehicle. The lane order is not restored (as Move(state, false));
     * overlaps with a placed vehicle are not counted (GetOverlapCount).
     * \param state the state (its lanes sorted, as after SortLanes)
     * \param placed per vehicle index: nonzero if the caller sets its kinematics (SetKinematics)
     * before anything reads them; their positions, speeds and accelerations are left unspecified
     */
    void MoveExcept(TrafficState& state, const std::vector<uint8_t>& placed);

    /**
     * \brief The second half of Step(): the due lane-change decisions, then the release of
     * the profiles that ended. Between the halves a predictor may put the vehicles it follows
     * from outside (received Intents) where they are, so that the decisions see them there.
     * \param state the state
     */
    void Decide(TrafficState& state);

    /// \return the lane changes of the last step
    const std::vector<LaneChange>& GetLaneChanges() const
    {
        return m_changes;
    }

    /**
     * \brief Seam crossings per global lane since the last ResetCrossings() (a detector at s=0).
     * \return counts indexed by global lane
     */
    const std::vector<uint64_t>& GetCrossings() const
    {
        return m_crossings;
    }

    /// \brief Sets the seam-crossing counters to zero.
    void ResetCrossings();

    /**
     * \brief Overlaps seen since the construction (or ResetOverlapCount): after each step,
     * every pair of successive vehicles of a lane whose bumper gap is not positive, and every
     * vehicle that passed through its leader during the step (which the lane order would
     * otherwise hide by reordering them). Zero in a valid run.
     * \return the number of overlapping pairs, summed over the steps
     */
    uint64_t GetOverlapCount() const
    {
        return m_overlaps;
    }

    /// \brief Sets the overlap counter to zero.
    void ResetOverlapCount()
    {
        m_overlaps = 0;
    }

    /**
     * \brief The overlap seen first (for a message): step and vehicle identifiers.
     * \param step output: the step count after the step that showed it
     * \param rear output: identifier of the rear vehicle
     * \param front output: identifier of the front vehicle
     * \return false if there was none
     */
    bool GetFirstOverlap(uint64_t& step, uint32_t& rear, uint32_t& front) const;

    /**
     * \brief Checks a state as it is (e.g. after a population): successive vehicles of every
     * lane, wrapping on a periodic road, with a bumper gap that is not positive.
     * \param state the state
     * \return the number of such pairs
     */
    static uint32_t CountLaneOverlaps(const TrafficState& state);

    /**
     * \brief The acceleration rule (IDM and keep-right rule) of vehicle i if it were in lane
     * `globalLane` behind `leader`; imposed profiles and frozen vehicles are not applied here.
     * \param state the state
     * \param i vehicle index
     * \param globalLane the lane considered
     * \param leader its leader there, or NONE
     * \param exclude a vehicle to ignore when looking for the left-lane leader (NONE: none)
     * \return acceleration [m/s^2]
     */
    double Acceleration(const TrafficState& state,
                        uint32_t i,
                        uint32_t globalLane,
                        uint32_t leader,
                        uint32_t exclude) const;

    /**
     * \brief Plain IDM acceleration of vehicle i behind vehicle `leader` (NONE: free road).
     * \param state the state
     * \param i vehicle index
     * \param leader leader index or NONE
     * \return acceleration [m/s^2]
     */
    double IdmAcceleration(const TrafficState& state, uint32_t i, uint32_t leader) const;

    /**
     * \param state the state
     * \param i vehicle index
     * \return true if vehicle i takes a MOBIL decision in the coming lane-change phase
     */
    bool IsDecisionDue(const TrafficState& state, uint32_t i) const;

    /// \return the lane-change interval in steps
    uint32_t GetDecisionSteps() const
    {
        return m_decisionSteps;
    }

  private:
    /**
     * \brief Move() and MoveExcept().
     * \param state the state
     * \param sortLanes restore the lane order
     * \param placed nullptr (every vehicle), or the vehicles the caller puts in place
     */
    void DoMove(TrafficState& state, bool sortLanes, const std::vector<uint8_t>* placed);

    /// \brief Takes the due lane-change decisions.
    void ChangeLanes(TrafficState& state);

    /**
     * \brief Counts an overlap.
     * \param state the state
     * \param rear rear vehicle index
     * \param front front vehicle index
     */
    void NoteOverlap(const TrafficState& state, uint32_t rear, uint32_t front);

    /**
     * \brief Counts the overlaps of a vehicle that just changed lanes with its new leader
     * and follower.
     * \param state the state
     * \param i vehicle index
     */
    void CheckInsertion(const TrafficState& state, uint32_t i);

    Config m_config;                   //!< settings
    uint32_t m_decisionSteps = 10;     //!< lane-change interval in steps
    std::vector<LaneChange> m_changes; //!< lane changes of the last step
    std::vector<uint64_t> m_crossings; //!< seam crossings per lane
    AlignedDoubles m_gap;              //!< scratch: own-lane gap
    AlignedDoubles m_dv;               //!< scratch: own-lane approach rate
    AlignedDoubles m_gapLeft;          //!< scratch: gap to the left-lane leader
    AlignedDoubles m_dvLeft;           //!< scratch: approach rate to the left-lane leader
    AlignedDoubles m_useLeft;          //!< scratch: 1 where the keep-right rule applies
    AlignedDoubles m_free;             //!< scratch: free-road acceleration
    AlignedDoubles m_root;             //!< scratch: 2 sqrt(a b)
    AlignedDoubles m_vNew;             //!< scratch: speed after the step
    AlignedDoubles m_sOld;             //!< scratch: position before the integration
    std::vector<uint32_t> m_leader;    //!< scratch: own-lane leader before the step
    uint64_t m_overlaps = 0;           //!< overlapping pairs seen
    bool m_hasFirst = false;           //!< an overlap was seen
    uint64_t m_firstStep = 0;          //!< step of the first overlap
    uint32_t m_firstRear = 0;          //!< rear vehicle of the first overlap (identifier)
    uint32_t m_firstFront = 0;         //!< front vehicle of the first overlap (identifier)
};

} // namespace ns3

#endif /* INTENT_SHARING_TRAFFIC_STEPPER_H */
