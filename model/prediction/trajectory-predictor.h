/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_TRAJECTORY_PREDICTOR_H
#define INTENT_SHARING_TRAJECTORY_PREDICTOR_H

#include "predicted-scene.h"

#include "ns3/traffic-state.h"

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Where an ego's beliefs about its neighbours come from.
 *
 * A predictor fills a PredictedScene for an ego from what it may know: the constant-speed and
 * constant-acceleration baselines read the position, speed, lane and length of the nearest
 * vehicles (as sensors or CAMs give them), the intent predictor runs the traffic's own driving
 * model, and an over-the-air predictor reads the Intent messages its ego received. It never changes
 * the world. The trigger only sees the scene, so it does not care which predictor filled it.
 */
class TrajectoryPredictor
{
  public:
    virtual ~TrajectoryPredictor() = default;

    /// \return the predictor's name (baseline, baseline-ca, intent, ...)
    virtual const char* GetName() const = 0;

    /**
     * \brief Fills the scene for one ego.
     * \param world the traffic state now
     * \param ego the ego's index in world
     * \param horizon how far ahead [s]
     * \param scene the output
     */
    virtual void Predict(const TrafficState& world,
                         uint32_t ego,
                         double horizon,
                         PredictedScene& scene) = 0;

    /**
     * \brief Whether the predictor reads the world itself rather than the ego's sensed view:
     * the `intent` predictor's simulator window (an oracle), intent-v2x (which limits itself
     * to the ego, its sensed neighbours and its Intents).
     * \return true if Predict takes the traffic state, false if the sensed view
     */
    virtual bool ReadsWorld() const
    {
        return false;
    }

    /**
     * \brief Observes the world after each traffic step (for predictors with a memory).
     * \param world the traffic state
     */
    virtual void Observe(const TrafficState& world)
    {
    }

    /// Which vehicles a sensor-based predictor knows.
    enum NeighbourSet : uint8_t
    {
        /// The study's: the ego, its leader and follower in its own lane and in each adjacent
        /// lane (both are candidate target lanes).
        STUDY = 0,
        /// As STUDY, plus the follower of each adjacent-lane follower (the vehicle a
        /// decelerating RV would affect): up to nine vehicles.
        EXTENDED = 1,
    };

    /**
     * \brief The neighbours a sensor-based predictor knows (searches wrap on a periodic
     * road; a vehicle is listed once).
     * \param world the traffic state
     * \param ego the ego's index
     * \param set which neighbours
     * \param out indices (cleared first), the ego first
     */
    static void NearestNeighbours(const TrafficState& world,
                                  uint32_t ego,
                                  NeighbourSet set,
                                  std::vector<uint32_t>& out);
};

} // namespace ns3

#endif /* INTENT_SHARING_TRAJECTORY_PREDICTOR_H */
