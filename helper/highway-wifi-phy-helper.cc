/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-wifi-phy-helper.h"

#include "ns3/error-rate-model.h"
#include "ns3/frame-capture-model.h"
#include "ns3/highway-wifi-channel.h"
#include "ns3/highway-wifi-phy.h"
#include "ns3/interference-helper.h"
#include "ns3/log.h"
#include "ns3/preamble-detection-model.h"
#include "ns3/wifi-net-device.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayWifiPhyHelper");

HighwayWifiPhyHelper::HighwayWifiPhyHelper()
    : WifiPhyHelper(1)
{
    m_phy.at(0).SetTypeId("ns3::HighwayWifiPhy");
    SetInterferenceHelper("ns3::InterferenceHelper");
    SetErrorRateModel("ns3::TableBasedErrorRateModel");
}

void
HighwayWifiPhyHelper::SetChannel(Ptr<HighwayWifiChannel> channel)
{
    m_channel = channel;
}

std::vector<Ptr<WifiPhy>>
HighwayWifiPhyHelper::Create(Ptr<Node> node, Ptr<WifiNetDevice> device) const
{
    NS_ABORT_MSG_IF(!m_channel, "HighwayWifiPhyHelper: no channel set");
    // The same assembly as YansWifiPhyHelper::Create, so that the PHYs differ only in StartTx.
    Ptr<HighwayWifiPhy> phy = m_phy.at(0).Create<HighwayWifiPhy>();
    Ptr<InterferenceHelper> interference = m_interferenceHelper.Create<InterferenceHelper>();
    phy->SetInterferenceHelper(interference);
    Ptr<ErrorRateModel> error = m_errorRateModel.at(0).Create<ErrorRateModel>();
    phy->SetErrorRateModel(error);
    if (m_frameCaptureModel.at(0).IsTypeIdSet())
    {
        auto frameCapture = m_frameCaptureModel.at(0).Create<FrameCaptureModel>();
        phy->SetFrameCaptureModel(frameCapture);
    }
    if (m_preambleDetectionModel.at(0).IsTypeIdSet())
    {
        auto preambleDetection = m_preambleDetectionModel.at(0).Create<PreambleDetectionModel>();
        phy->SetPreambleDetectionModel(preambleDetection);
    }
    phy->SetHighwayChannel(m_channel);
    phy->SetDevice(device);
    return std::vector<Ptr<WifiPhy>>({phy});
}

} // namespace ns3
