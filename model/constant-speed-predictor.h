/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#ifndef INTENT_SHARING_CONSTANT_SPEED_PREDICTOR_H
#define INTENT_SHARING_CONSTANT_SPEED_PREDICTOR_H

#include "trajectory-predictor.h"

#include <vector>

namespace ns3
{

/**
 * \brief The study's baseline ("baseline"): the ego and its nearest neighbours keep their
 * current speed and lane.
 */
class ConstantSpeedPredictor : public TrajectoryPredictor
{
  public:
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
    std::vector<uint32_t> m_neighbours; //!< scratch
};

} // namespace ns3

#endif /* INTENT_SHARING_CONSTANT_SPEED_PREDICTOR_H */
