/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_WIFI_PHY_H
#define INTENT_SHARING_HIGHWAY_WIFI_PHY_H

#include "ns3/error-rate-model.h"
#include "ns3/yans-wifi-phy.h"

namespace ns3
{

class HighwayWifiChannel;

/**
 * \ingroup intent-sharing
 * \brief A YANS PHY that transmits through a HighwayWifiChannel.
 *
 * Everything but the channel is YansWifiPhy's (interference, preamble detection, error rate,
 * state machine), so a frame is received exactly as a YansWifiPhy would receive it; only
 * StartTx, which ns-3.37 declares virtual, hands the PPDU to the highway channel instead of a
 * YansWifiChannel. No patch to the ns-3 tree is needed.
 */
class HighwayWifiPhy : public YansWifiPhy
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    HighwayWifiPhy();
    ~HighwayWifiPhy() override;

    void StartTx(Ptr<const WifiPpdu> ppdu, const WifiTxVector& txVector) override;
    Ptr<Channel> GetChannel() const override;

    /**
     * \brief Connects the PHY to a highway channel (and adds it there).
     * \param channel the channel
     */
    void SetHighwayChannel(Ptr<HighwayWifiChannel> channel);

    /**
     * \brief Accounts for a signal as interference only, without the preamble detection a
     * signal handed to StartReceivePreamble goes through.
     *
     * For signals the receiver can never detect (below the preamble detection threshold): they
     * still raise the noise of every reception they overlap and, when they outlast the current
     * busy period, get the CCA check a failed detection gets, as in StartReceivePreamble, but
     * cost no detection event and no drop trace.
     * \param ppdu the PPDU
     * \param txVector its TXVECTOR
     * \param duration its duration
     * \param rxPowerW the receive power after RxGain [W]
     */
    void ReceiveInterference(Ptr<const WifiPpdu> ppdu,
                             const WifiTxVector& txVector,
                             Time duration,
                             double rxPowerW);

    /// \return the error rate model of this PHY's interference helper (the link abstraction
    /// calls the very object the stack would)
    Ptr<ErrorRateModel> GetErrorRateModel() const;

  protected:
    void DoDispose() override;

  private:
    Ptr<HighwayWifiChannel> m_highwayChannel; //!< the channel this PHY is connected to
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_WIFI_PHY_H */
