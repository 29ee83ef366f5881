/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_LOG_NORMAL_SHADOWING_LOSS_MODEL_H
#define INTENT_SHARING_LOG_NORMAL_SHADOWING_LOSS_MODEL_H

#include "ns3/propagation-loss-model.h"

#include <cstdint>
#include <unordered_map>

namespace ns3
{

class NormalRandomVariable;

/**
 * \ingroup intent-sharing
 * \brief Log-normal shadowing: adds a zero-mean normal variable of StandardDeviation dB to the
 * received power.
 *
 * With DecorrelationDistance 0 (the default) every call draws anew, so every frame at every
 * receiver has its own shadowing. With a decorrelation distance D > 0 the shadowing belongs to
 * the link, the unordered pair of nodes (a->b and b->a see the same value), and evolves as a
 * Gauss-Markov process in the change of the pair's distance: at a call where the distance is d
 * and was d0 at the pair's previous call,
 *
 *   s = rho s0 + sqrt(1 - rho^2) sigma n,   rho = exp(-|d - d0| / D),   n ~ N(0, 1),
 *
 * the first value being sigma n (the autocorrelation of s over a distance change x is
 * exp(-|x| / D), Gudmundson's model as TR 36.885 uses it). The distance is the one between
 * the positions given; in the Fading slot of PeriodicPropagationLossModel that is the
 * minimum-image distance, and the pair is identified through
 * PeriodicImageMobilityModel::SourceOf, so a link is one link on both sides of the seam.
 * Each link keeps 16 bytes of state plus the map's overhead.
 */
class LogNormalShadowingLossModel : public PropagationLossModel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    LogNormalShadowingLossModel();
    ~LogNormalShadowingLossModel() override;

    /**
     * \brief One step of the Gauss-Markov process.
     * \param previous the previous shadowing [dB]
     * \param distanceChange the change of the pair's distance since then [m]
     * \param decorrelation the decorrelation distance D (> 0) [m]
     * \param sigma the standard deviation [dB]
     * \param normal a standard normal draw
     * \return rho previous + sqrt(1 - rho^2) sigma normal, rho = exp(-|distanceChange| / D)
     */
    static double Step(double previous,
                       double distanceChange,
                       double decorrelation,
                       double sigma,
                       double normal);

    /// \return the number of links with a shadowing state (0 when independent)
    std::size_t GetLinkCount() const;

  protected:
    void DoDispose() override;

  private:
    double DoCalcRxPower(double txPowerDbm,
                         Ptr<MobilityModel> a,
                         Ptr<MobilityModel> b) const override;
    int64_t DoAssignStreams(int64_t stream) override;

    /// The state of one link.
    struct Link
    {
        double shadowing; //!< the current value [dB]
        double distance;  //!< the pair's distance at the last call [m]
    };

    /// An unordered pair of mobility models.
    struct PairKey
    {
        uintptr_t low;  //!< the smaller address
        uintptr_t high; //!< the larger address

        /// \return true if both are equal \param o the other key
        bool operator==(const PairKey& o) const
        {
            return low == o.low && high == o.high;
        }
    };

    /// Hash of a pair key.
    struct PairHash
    {
        /// \return the hash \param k the key
        std::size_t operator()(const PairKey& k) const
        {
            return std::hash<uintptr_t>()(k.low) ^
                   (std::hash<uintptr_t>()(k.high) * 0x9e3779b97f4a7c15ULL);
        }
    };

    double m_sigma;                                              //!< standard deviation [dB]
    double m_decorrelation;                                      //!< decorrelation distance [m]
    Ptr<NormalRandomVariable> m_normal;                          //!< N(0, 1)
    mutable std::unordered_map<PairKey, Link, PairHash> m_links; //!< per link, when correlated
};

} // namespace ns3

#endif /* INTENT_SHARING_LOG_NORMAL_SHADOWING_LOSS_MODEL_H */
