/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_CONSTANT_SPEED_PREDICTOR_H
#define INTENT_SHARING_CONSTANT_SPEED_PREDICTOR_H

#include "trajectory-predictor.h"

#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The study's baseline ("baseline"): the ego and its nearest neighbours keep their
 * current speed and lane. It knows of each of them the position, speed, lane and length (its
 * class), as sensors or CAMs give them.
 */
class ConstantSpeedPredictor : public TrajectoryPredictor
{
  public:
    /**
     * \param timeStep time between trajectory points [s] (the traffic's time step)
     * \param set the neighbours it knows (default: the study's)
     */
    explicit ConstantSpeedPredictor(double timeStep = 0.1, NeighbourSet set = STUDY)
        : m_timeStep(timeStep),
          m_set(set)
    {
    }

    /// \return the neighbours it knows
    NeighbourSet GetNeighbourSet() const
    {
        return m_set;
    }

    const char* GetName() const override
    {
        return "baseline";
    }

    void Predict(const TrafficState& world,
                 uint32_t ego,
                 double horizon,
                 PredictedScene& scene) override;

  protected:
    /**
     * \brief The acceleration assumed for a vehicle (zero here).
     * \param world the traffic state
     * \param i vehicle index
     * \return acceleration [m/s^2]
     */
    virtual double AssumedAcceleration(const TrafficState& world, uint32_t i) const
    {
        return 0.0;
    }

  private:
    double m_timeStep;                  //!< time between points [s]
    NeighbourSet m_set;                 //!< the neighbours it knows
    std::vector<uint32_t> m_neighbours; //!< scratch
};

} // namespace ns3

#endif /* INTENT_SHARING_CONSTANT_SPEED_PREDICTOR_H */
