/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_WIFI_PHY_HELPER_H
#define INTENT_SHARING_HIGHWAY_WIFI_PHY_HELPER_H

#include "ns3/wifi-helper.h"

namespace ns3
{

class HighwayWifiChannel;

/**
 * \ingroup intent-sharing
 * \brief Creates HighwayWifiPhy objects for WifiHelper::Install (or Wifi80211pHelper::Install),
 * as YansWifiPhyHelper does for YansWifiPhy: same interference helper, error rate model
 * (TableBasedErrorRateModel) and preamble detection model (ThresholdPreambleDetectionModel).
 */
class HighwayWifiPhyHelper : public WifiPhyHelper
{
  public:
    HighwayWifiPhyHelper();

    /// \param channel the channel the created PHYs connect to
    void SetChannel(Ptr<HighwayWifiChannel> channel);

    /**
     * \param node the node of the device
     * \param device the device
     * \return the new PHY, connected to the channel
     */
    std::vector<Ptr<WifiPhy>> Create(Ptr<Node> node, Ptr<WifiNetDevice> device) const override;

  private:
    Ptr<HighwayWifiChannel> m_channel; //!< the channel
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_WIFI_PHY_HELPER_H */
