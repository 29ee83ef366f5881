/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ABSTRACT_WIFI_PARAMETERS_H
#define INTENT_SHARING_ABSTRACT_WIFI_PARAMETERS_H

#include "dcf-backoff.h"

#include "ns3/error-rate-model.h"
#include "ns3/nstime.h"
#include "ns3/wifi-mode.h"
#include "ns3/wifi-phy-band.h"
#include "ns3/wifi-tx-vector.h"

#include <cstdint>
#include <map>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Everything the 802.11p link abstraction needs to know of the radio, read from a
 * configured ns-3 stack (HighwayWifiHelper builds one reference device with the same helpers,
 * attributes and defaults as the real devices, and fills this from its objects), so that the
 * abstraction and the stack use the same numbers.
 */
struct AbstractWifiParameters
{
    // MAC: the OCB MAC's non-QoS access function (our frames), its queue.
    DcfBackoff::Timing timing;  //!< slot, SIFS, EIFS - DIFS, AIFSN
    uint32_t cwMin = 15;        //!< contention window (broadcast: never doubled)
    uint32_t queueSize = 500;   //!< MAC queue limit [packets]
    Time queueMaxDelay;         //!< MAC queue lifetime of a packet
    uint32_t overheadBytes = 0; //!< MAC header + FCS + LLC/SNAP added to a payload

    // PHY
    double txPowerDbm = 23.0;       //!< transmit power after the transmit gain [dBm]
    double rxGainDb = 0.0;          //!< receive gain [dB]
    double rxSensitivityDbm = -104; //!< RxSensitivity scaled to the signal's width [dBm]
    double ccaThresholdW = 0;       //!< CCA threshold for an 802.11 signal of this width [W]
    double noiseW = 0;              //!< thermal noise x noise figure at the channel width [W]
    Time preambleDetectionDuration; //!< ns-3's preamble detection window
    double pdMinRssiW = 0;          //!< ThresholdPreambleDetectionModel MinimumRssi [W]
    double pdSnrThreshold = 0;      //!< ThresholdPreambleDetectionModel Threshold (linear)
    Time headerStart;               //!< L-SIG start after the first bit
    Time headerEnd;                 //!< L-SIG end = payload start after the first bit
    WifiMode headerMode;            //!< L-SIG mode
    WifiTxVector txVector;          //!< the frames' TXVECTOR
    WifiPhyBand band = WIFI_PHY_BAND_5GHZ; //!< the PHY band
    Ptr<ErrorRateModel> errorModel;        //!< the PHY's error rate model object

    /**
     * \param payloadBytes bytes handed to NetDevice::Send
     * \return the frame's duration on the air (WifiPhy::CalculateTxDuration), cached by size
     */
    Time GetTxDuration(uint32_t payloadBytes) const;

  private:
    mutable std::map<uint32_t, Time> m_durations; //!< cache of GetTxDuration
};

} // namespace ns3

#endif /* INTENT_SHARING_ABSTRACT_WIFI_PARAMETERS_H */
