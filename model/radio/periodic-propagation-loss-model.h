/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_PERIODIC_PROPAGATION_LOSS_MODEL_H
#define INTENT_SHARING_PERIODIC_PROPAGATION_LOSS_MODEL_H

#include "ns3/propagation-loss-model.h"
#include "ns3/vector.h"

namespace ns3
{

class ConstantPositionMobilityModel;
class PeriodicImageMobilityModel;

/**
 * \ingroup intent-sharing
 * \brief A propagation loss on the periodic road: the inner models see the receiver at its
 * minimum image along x, so two vehicles 20 m apart across the seam x = L are 20 m apart.
 *
 * The loss is a deterministic part (attribute Deterministic, by default ns-3's two-ray ground
 * model at 5.9 GHz with 1.5 m antennas) followed by an optional random part (attribute Fading,
 * e.g. ns-3's NakagamiPropagationLossModel). Both are evaluated on the minimum image, so a
 * distance-dependent fading such as Nakagami picks its m from the image distance too; chain
 * fading through Fading, not through SetNext(), which would see the Euclidean distance (a chain
 * inside Fading sees the image). The image is a PeriodicImageMobilityModel: a model that keeps
 * state per link finds the receiver's own mobility model through it.
 * A pair closer than L/2 along x is passed to the inner models unchanged, so their result is
 * bit for bit the stock one. The deterministic part can be queried for a distance (the
 * spatial index of HighwayWifiChannel needs the range at which it falls below a threshold).
 */
class PeriodicPropagationLossModel : public PropagationLossModel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    PeriodicPropagationLossModel();
    ~PeriodicPropagationLossModel() override;

    /// \return the period L along x [m]
    double GetRoadLength() const;

    /// \return the deterministic part of the loss
    Ptr<PropagationLossModel> GetDeterministic() const;

    /// \return the random part of the loss, or null
    Ptr<PropagationLossModel> GetFading() const;

    /**
     * \brief The receive power of the deterministic part alone, for two antennas at a
     * horizontal distance.
     * \param txPowerDbm transmit power [dBm]
     * \param distance horizontal distance [m]
     * \param txZ z coordinate of the transmitter's node [m]
     * \param rxZ z coordinate of the receiver's node [m]
     * \return receive power [dBm]
     */
    double GetDeterministicRxPower(double txPowerDbm,
                                   double distance,
                                   double txZ = 0.0,
                                   double rxZ = 0.0) const;

    /**
     * \brief The horizontal distance beyond which the deterministic receive power is below a
     * threshold.
     *
     * Found by bisection, assuming the deterministic power does not increase with distance
     * (true of two-ray, Friis, log-distance). The result is an upper bound: every distance
     * with a power at or above the threshold is at most the returned value.
     * \param txPowerDbm transmit power [dBm]
     * \param thresholdDbm receive power threshold [dBm]
     * \param txZ z coordinate of the transmitter's node [m]
     * \param rxZ z coordinate of the receiver's node [m]
     * \return the range [m]; L/2 if the power at L/2 is still at or above the threshold
     */
    double GetRange(double txPowerDbm, double thresholdDbm, double txZ, double rxZ) const;

    /**
     * \brief The minimum image of a point relative to another on a road periodic in x.
     * \param from the reference point
     * \param to the point to map
     * \param period the period L along x [m]
     * \return to, shifted along x by a multiple of L so that |x - from.x| <= L/2
     */
    static Vector MinimumImage(const Vector& from, const Vector& to, double period);

  protected:
    void DoDispose() override;

  private:
    double DoCalcRxPower(double txPowerDbm,
                         Ptr<MobilityModel> a,
                         Ptr<MobilityModel> b) const override;
    int64_t DoAssignStreams(int64_t stream) override;

    double m_length;                              //!< period L along x [m]
    Ptr<PropagationLossModel> m_deterministic;    //!< deterministic part
    Ptr<PropagationLossModel> m_fading;           //!< random part, or null
    Ptr<PeriodicImageMobilityModel> m_image;      //!< the receiver's image, when it differs
    Ptr<ConstantPositionMobilityModel> m_queryTx; //!< transmitter for distance queries
    Ptr<ConstantPositionMobilityModel> m_queryRx; //!< receiver for distance queries
};

} // namespace ns3

#endif /* INTENT_SHARING_PERIODIC_PROPAGATION_LOSS_MODEL_H */
