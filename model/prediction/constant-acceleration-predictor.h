/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_CONSTANT_ACCELERATION_PREDICTOR_H
#define INTENT_SHARING_CONSTANT_ACCELERATION_PREDICTOR_H

#include "constant-speed-predictor.h"
#include "kinematic-history.h"

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The constant-acceleration baseline ("baseline-ca"): like the baseline, but each
 * vehicle keeps the acceleration estimated from its recent speeds (least squares over the
 * history window), not the simulator's hidden acceleration. A vehicle that would stop stays
 * stopped.
 */
class ConstantAccelerationPredictor : public ConstantSpeedPredictor
{
  public:
    /**
     * \param samples speed samples used for the estimate
     * \param period time between samples and between trajectory points [s] (the traffic's
     * time step: one sample per step)
     * \param set the neighbours it knows (default: the study's)
     */
    explicit ConstantAccelerationPredictor(uint32_t samples = 10,
                                           double period = 0.1,
                                           NeighbourSet set = STUDY);

    const char* GetName() const override
    {
        return "baseline-ca";
    }

    void Observe(const TrafficState& world) override;

    /// \return the history
    const KinematicHistory& GetHistory() const
    {
        return m_history;
    }

  protected:
    double AssumedAcceleration(const TrafficState& world, uint32_t i) const override;

  private:
    uint32_t m_samples;         //!< samples per estimate
    double m_period;            //!< sample period
    KinematicHistory m_history; //!< recent speeds
    bool m_initialised = false; //!< history sized to the world
};

} // namespace ns3

#endif /* INTENT_SHARING_CONSTANT_ACCELERATION_PREDICTOR_H */
