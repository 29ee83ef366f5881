/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_PERIODIC_PROPAGATION_DELAY_MODEL_H
#define INTENT_SHARING_PERIODIC_PROPAGATION_DELAY_MODEL_H

#include "ns3/propagation-delay-model.h"
#include "ns3/vector.h"

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Constant-speed propagation delay on the minimum-image distance of a road periodic in
 * x.
 *
 * For a pair closer than L/2 along x it computes exactly what ns-3's
 * ConstantSpeedPropagationDelayModel does (same distance call, same division), so the two give
 * the same Time; across the seam it uses the minimum-image distance.
 */
class PeriodicPropagationDelayModel : public PropagationDelayModel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    PeriodicPropagationDelayModel();
    ~PeriodicPropagationDelayModel() override;

    Time GetDelay(Ptr<MobilityModel> a, Ptr<MobilityModel> b) const override;

    /**
     * \brief The delay between two positions (the arithmetic of GetDelay, for callers that
     * already hold both positions).
     * \param pa the transmitter's position
     * \param pb the receiver's position
     * \return the propagation delay
     */
    Time GetDelay(const Vector& pa, const Vector& pb) const;

    /// \return the period L along x [m]
    double GetRoadLength() const;

    /**
     * \brief Seconds(seconds), the conversion ConstantSpeedPropagationDelayModel makes, without
     * its 128-bit fixed-point arithmetic where a double gives the same time step.
     *
     * Seconds() rounds seconds x 10^9 to the nearest nanosecond in 64.64 fixed point (error
     * below 1e-10 ns for delays under a second); the double product is as close. Both round
     * alike unless the product lies within 1e-3 ns of a half, where the fixed-point path is
     * taken. Any other time resolution takes it always.
     * \param seconds a non-negative delay [s]
     * \return the delay
     */
    static Time SecondsToTime(double seconds);

  private:
    int64_t DoAssignStreams(int64_t stream) override;

    double m_length; //!< period L along x [m]
    double m_speed;  //!< propagation speed [m/s]
};

} // namespace ns3

#endif /* INTENT_SHARING_PERIODIC_PROPAGATION_DELAY_MODEL_H */
