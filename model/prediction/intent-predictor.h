/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_INTENT_PREDICTOR_H
#define INTENT_SHARING_INTENT_PREDICTOR_H

#include "trajectory-predictor.h"

#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Intent sharing ("intent"): every vehicle's planned trajectory, computed by running the
 * traffic's own driving model (TrafficStepper, the very code that moves the vehicles) on a
 * window of the world.
 *
 * The window holds the ego, the vehicles immediately behind it in each lane of its direction
 * (one per lane by default) and every vehicle ahead up to dPred; the first vehicle beyond
 * dPred in each lane is extrapolated at constant speed (frozen), as the study extrapolates the
 * window's edge; by default it still brakes when a vehicle changes lanes in front of it
 * (SetEdgeMotion). Behind the rearmost members the road is empty unless SetRearMotion makes
 * them edge vehicles too. The copy keeps the world's road, clock, lane-change phases, imposed
 * profiles and directed lane changes, so that without influence from outside the window the
 * forecast is the traffic's future. Allocation-free after the first calls.
 */
class IntentPredictor : public TrajectoryPredictor
{
  public:
    /**
     * \param stepper the traffic's stepper: its settings are read at every prediction, so
     * it must outlive the predictor
     * \param dPred window length ahead of the ego [m]
     * \param behind vehicles kept behind the ego in each lane
     */
    IntentPredictor(const TrafficStepper& stepper, double dPred = 500.0, uint32_t behind = 1);

    const char* GetName() const override
    {
        return "intent";
    }

    bool ReadsWorld() const override
    {
        return true;
    }

    void Predict(const TrafficState& world,
                 uint32_t ego,
                 double horizon,
                 PredictedScene& scene) override;

    /// \param dPred window length ahead of the ego [m]
    void SetDPred(double dPred)
    {
        m_dPred = dPred;
    }

    /// \return the window length [m]
    double GetDPred() const
    {
        return m_dPred;
    }

    /// \return the number of vehicles in the last window
    uint32_t GetLastWindowSize() const
    {
        return m_window.GetN();
    }

    /// How the edge vehicle beyond dPred moves.
    enum EdgeMotion : uint8_t
    {
        /// Constant speed, unless the driving model asks for more than comfortable braking
        /// (a member changed lanes in front of it): it never drives into a member.
        EDGE_BRAKING = 0,
        /// Constant speed whatever happens (TrafficStepper::Config::frozenBrake false).
        EDGE_CONSTANT_SPEED = 1,
    };

    /// How the rearmost window member of each lane moves.
    enum RearMotion : uint8_t
    {
        /// It runs the driving model, with empty road behind it.
        REAR_MODEL = 0,
        /// It is an edge vehicle too, moving as EdgeMotion says and changing no lane.
        REAR_CONSTANT_SPEED = 1,
    };

    /// \param motion how the edge vehicle beyond dPred moves (default EDGE_BRAKING)
    void SetEdgeMotion(EdgeMotion motion)
    {
        m_edgeBrakes = motion == EDGE_BRAKING;
    }

    /// \param motion how the rearmost member of each lane moves (default REAR_MODEL)
    void SetRearMotion(RearMotion motion)
    {
        m_rearFrozen = motion == REAR_CONSTANT_SPEED;
    }

    /**
     * \brief Mixed fleets: the vehicles without the MSCM service share no plan, so the ego
     * cannot know theirs; in the window they move as its edge does (EdgeMotion: constant
     * speed and lane, braking only not to drive into a member).
     * \param equipped by vehicle identifier, 1 if equipped; null (default): every vehicle
     * (the pointee must outlive the predictor's use)
     */
    void SetEquipped(const std::vector<uint8_t>* equipped)
    {
        m_equipped = equipped;
    }

    /// \return overlaps inside the forecast windows so far (0 unless the edge never brakes)
    uint64_t GetWindowOverlapCount() const
    {
        return m_stepper.GetOverlapCount();
    }

  private:
    const TrafficStepper* m_source;  //!< the traffic's stepper
    TrafficStepper m_stepper;        //!< same model, own scratch space
    double m_dPred;                  //!< window ahead [m]
    uint32_t m_behind;               //!< vehicles behind per lane
    bool m_edgeBrakes = true;        //!< edge vehicles brake when they must
    bool m_rearFrozen = false;       //!< the rearmost member of each lane is an edge vehicle
    TrafficState m_window;           //!< the forecast world
    std::vector<uint32_t> m_indices; //!< window members (world indices)
    std::vector<uint8_t> m_edge;     //!< 1 for frozen edge vehicles (by position in m_indices)
    const std::vector<uint8_t>* m_equipped = nullptr; //!< by identifier (null: all)
};

} // namespace ns3

#endif /* INTENT_SHARING_INTENT_PREDICTOR_H */
