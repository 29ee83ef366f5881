/*
 * SPDX-License-Identifier: GPL-2.0-only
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

  private:
    int64_t DoAssignStreams(int64_t stream) override;

    double m_length; //!< period L along x [m]
    double m_speed;  //!< propagation speed [m/s]
};

} // namespace ns3

#endif /* INTENT_SHARING_PERIODIC_PROPAGATION_DELAY_MODEL_H */
