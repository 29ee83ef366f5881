/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_WINNER_B1_PROPAGATION_LOSS_MODEL_H
#define INTENT_SHARING_WINNER_B1_PROPAGATION_LOSS_MODEL_H

#include "ns3/propagation-loss-model.h"

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The WINNER+ B1 line-of-sight path loss as 3GPP TR 36.885 applies it to highway V2V
 * links: deterministic, a function of the horizontal distance and the antenna heights.
 *
 * With fc in GHz, d the horizontal distance in m (at least MinDistance), h' the effective
 * antenna heights (antenna height above the road minus EnvironmentHeight) and c = 3e8 m/s:
 *
 *   PL = 22.7 log10(d) + 27 + 20 log10(fc)                                   if d < d_BP,
 *   PL = 40 log10(d) + 7.56 - 17.3 log10(h'tx) - 17.3 log10(h'rx) + 2.7 log10(fc)  otherwise,
 *
 * d_BP = 4 h'tx h'rx fc / c, and never below free space as WINNER writes it,
 * 20 log10(d) + 46.4 + 20 log10(fc / 5). The antennas are AntennaHeight above the node's z (as
 * TwoRayGround's HeightAboveZ). The two branches differ by +0.02 dB at d_BP whatever the
 * heights and frequency, so the loss never decreases with distance (GetRange's bisection in
 * PeriodicPropagationLossModel holds).
 */
class WinnerB1PropagationLossModel : public PropagationLossModel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    WinnerB1PropagationLossModel();
    ~WinnerB1PropagationLossModel() override;

    /**
     * \brief The path loss between two antennas.
     * \param distance horizontal distance [m] (MinDistance if less)
     * \param txZ z of the transmitter's node [m]
     * \param rxZ z of the receiver's node [m]
     * \return the loss [dB], at least the free-space loss
     */
    double GetLoss(double distance, double txZ = 0.0, double rxZ = 0.0) const;

    /**
     * \param txZ z of the transmitter's node [m]
     * \param rxZ z of the receiver's node [m]
     * \return the breakpoint distance d_BP = 4 h'tx h'rx fc / c [m]
     */
    double GetBreakpointDistance(double txZ = 0.0, double rxZ = 0.0) const;

    /**
     * \param distance distance [m] (MinDistance if less)
     * \return WINNER's free-space loss 20 log10(d) + 46.4 + 20 log10(fc / 5 GHz) [dB]
     */
    double GetFreeSpaceLoss(double distance) const;

  private:
    double DoCalcRxPower(double txPowerDbm,
                         Ptr<MobilityModel> a,
                         Ptr<MobilityModel> b) const override;
    int64_t DoAssignStreams(int64_t stream) override;

    /// \return the effective height h' of an antenna on a node at z [m] (aborts if <= 0)
    double EffectiveHeight(double z) const;

    double m_frequency;         //!< carrier frequency [Hz]
    double m_antennaHeight;     //!< antenna height above the node's z [m]
    double m_environmentHeight; //!< effective environment height [m]
    double m_minDistance;       //!< shorter distances are taken as this one [m]
};

} // namespace ns3

#endif /* INTENT_SHARING_WINNER_B1_PROPAGATION_LOSS_MODEL_H */
