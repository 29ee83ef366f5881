/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_WIFI_HELPER_H
#define INTENT_SHARING_HIGHWAY_WIFI_HELPER_H

#include "ns3/abstract-wifi-parameters.h"
#include "ns3/channel.h"
#include "ns3/net-device-container.h"
#include "ns3/node-container.h"
#include "ns3/node.h"
#include "ns3/object-factory.h"
#include "ns3/periodic-propagation-loss-model.h"
#include "ns3/propagation-delay-model.h"
#include "ns3/wifi-80211p-helper.h"

#include <string>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Installs single-channel 802.11p devices (Wifi80211pHelper, NqosWaveMacHelper: OCB,
 * 10 MHz, 6 Mb/s) on vehicles of the periodic road, in one call.
 *
 * Both channels use the same periodic propagation (PeriodicPropagationLossModel on the minimum
 * image: two-ray ground at 5.9 GHz or WINNER+ B1, optional log-normal shadowing and Nakagami
 * fading; PeriodicPropagationDelayModel), built by the helper whatever the radio:
 * "stock" connects YansWifiPhy devices to ns-3's YansWifiChannel (every transmission visits
 * every PHY), "highway" connects HighwayWifiPhy devices to a HighwayWifiChannel (only the PHYs
 * in range; signals below the preamble detection threshold as interference only). With the
 * floor and the interference-only threshold off both give the same receptions. "abstract"
 * installs the link abstraction instead (AbstractWifiNetDevice on an AbstractWifiChannel: the
 * same physics decided per transmission, without ns-3's per-receiver PHY and MAC events), with
 * every number read from an ns-3 stack configured like the "highway" devices. All devices
 * installed by one helper share one channel.
 */
class WifiNetDevice;
class WifiPhy;
class WifiPhyHelper;

class HighwayWifiHelper
{
  public:
    HighwayWifiHelper();

    /**
     * \param kind a channel name
     * \return true if kind is "stock", "highway" or "abstract"
     */
    static bool IsChannelKind(const std::string& kind);

    /**
     * \param kind "stock" (YansWifiChannel), "highway" (HighwayWifiChannel) or "abstract" (the
     * link abstraction); anything else aborts with a message
     */
    void SetChannelKind(const std::string& kind);

    /// \return the channel kind
    std::string GetChannelKind() const;

    /// \param length the period L of the road along x [m] (default 5000)
    void SetRoadLength(double length);

    /// \param dbm the transmit power [dBm] (default 23)
    void SetTxPower(double dbm);

    /**
     * \param mbps a data rate of 802.11p on 10 MHz: 3, 4.5, 6, 9, 12, 18, 24 or 27 [Mb/s]
     * \return whether it is one
     */
    static bool IsDataRate(double mbps);

    /// \return IsDataRate's rates as text, "3, 4.5, 6, 9, 12, 18, 24 or 27" [Mb/s]
    static std::string GetDataRateList();

    /**
     * \brief The rate of every frame (ConstantRateWifiManager's DataMode, ControlMode and
     * NonUnicastMode, which broadcasts use), for every radio kind and the abstraction's
     * reference stack. Wifi80211pHelper::Default() sets 6 Mb/s explicitly, over any default the
     * user gave the station manager: this is where the choice is made.
     * \param mbps one of IsDataRate's (default 6); anything else aborts with a message
     */
    void SetDataRate(double mbps);

    /// \return the data rate [Mb/s]
    double GetDataRate() const;

    /// \param dbm the receivers' RxSensitivity, for 20 MHz as ns-3 defines it [dBm] (-101)
    void SetRxSensitivity(double dbm);

    /**
     * \param dbm the highway channel's InterferenceFloor [dBm]; -1000 (the default) delivers
     * everything above RxSensitivity, as the stock channel does. The stock channel has no floor.
     */
    void SetInterferenceFloor(double dbm);

    /**
     * \param dbm the highway channel's InterferenceOnlyThreshold [dBm]: weaker signals only
     * add interference, without preamble detection; keep it at most the preamble detection
     * threshold. Default: the MinimumRssi of ThresholdPreambleDetectionModel as configured
     * (-82 dBm unless changed), below which no signal can be detected; -1000 is off (every
     * signal through StartReceivePreamble, as the stock channel, which has no threshold).
     */
    void SetInterferenceOnlyThreshold(double dbm);

    /// \param metres antenna height above the node's z for the two-ray model (default 1.5)
    void SetAntennaHeight(double metres);

    /// \param enable Nakagami fading (ns-3 defaults) on top of the path loss (default false)
    void SetNakagami(bool enable);

    /**
     * \param name a propagation model name
     * \return true if name is "two-ray" or "winner-b1"
     */
    static bool IsPropagation(const std::string& name);

    /**
     * \param name the deterministic path loss: "two-ray" (ns-3's TwoRayGroundPropagationLossModel
     * at 5.9 GHz, the default) or "winner-b1" (WinnerB1PropagationLossModel); anything else
     * aborts with a message
     */
    void SetPropagation(const std::string& name);

    /// \return the propagation model name
    std::string GetPropagation() const;

    /**
     * \param sigmaDb standard deviation of log-normal shadowing (LogNormalShadowingLossModel)
     * [dB]; 0 (the default) is none. With Nakagami as well, shadowing comes first and Nakagami
     * fades around the shadowed power (a chain in the Fading slot).
     */
    void SetShadowing(double sigmaDb);

    /// \return the shadowing standard deviation [dB] (0: none)
    double GetShadowing() const;

    /**
     * \param metres the shadowing's DecorrelationDistance: 0 (the default) draws anew for every
     * frame and receiver; > 0 keeps one value per link, correlated over this change of the
     * pair's distance (TR 36.885: 25 m on a freeway)
     */
    void SetShadowingDecorrelation(double metres);

    /// \return the shadowing decorrelation distance [m] (0: independent per frame)
    double GetShadowingDecorrelation() const;

    /**
     * \brief The margin a spatial index must add below a receiver's threshold for the random
     * part of the loss: 13/3 sigma dB for shadowing (a signal beyond the search then reaches the
     * threshold with probability 7e-6), plus HighwayWifiChannel's FadingMargin default (13 dB)
     * for Nakagami; 0 without a random part. A FadingMargin given to SetChannelAttribute
     * replaces it. The highway channel gets it as FadingMargin when shadowing is on.
     * \return the margin [dB]
     */
    double GetFadingMargin() const;

    /**
     * \brief Sets an attribute of every PHY (e.g. "CcaEdThreshold").
     * \param name the attribute name
     * \param value the value
     */
    void SetPhyAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \brief Sets an attribute of the highway channel (e.g. "IndexMargin"), or of the abstract
     * channel if the kind is "abstract" (set the kind first); ignored by "stock".
     * \param name the attribute name
     * \param value the value
     */
    void SetChannelAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \brief Installs one 802.11p device on each node; the first call creates the channel.
     * \param nodes the nodes (each with a mobility model before the first transmission)
     * \return the devices
     */
    NetDeviceContainer Install(const NodeContainer& nodes);

    /**
     * \brief Writes a pcap file per device with radiotap headers (Wireshark and tshark show
     * 802.11 frames).
     * \param prefix the file name prefix
     * \param devices the devices to capture
     */
    void EnablePcap(const std::string& prefix, const NetDeviceContainer& devices) const;

    /**
     * \brief Fixes the random streams of the devices (PHY, MAC, station manager) and of the
     * channel's loss model.
     * \param devices the devices installed by this helper
     * \param stream the first stream
     * \return the number of streams used
     */
    int64_t AssignStreams(const NetDeviceContainer& devices, int64_t stream) const;

    /// \return the channel (null before the first Install)
    Ptr<Channel> GetChannel() const;

    /**
     * \return the ns-3 802.11p device the link abstraction read its parameters from (radio
     * "abstract", after the first Install; else null)
     */
    Ptr<WifiNetDevice> GetReferenceDevice() const;

    /// \return the propagation loss (null before the first Install)
    Ptr<PeriodicPropagationLossModel> GetPropagationLoss() const;

  private:
    /// \brief Creates the propagation models and the channel.
    void CreateChannel();

    /**
     * \brief Installs link-abstraction devices (radio "abstract").
     * \param nodes the nodes
     * \return the devices
     */
    NetDeviceContainer InstallAbstract(const NodeContainer& nodes);

    /**
     * \brief Reads what the link abstraction needs from a configured ns-3 802.11p device.
     * \param device the reference device
     * \return the parameters
     */
    AbstractWifiParameters ReadParameters(Ptr<WifiNetDevice> device) const;

    /**
     * \param phy a PHY this helper configured
     * \return its RxNoiseFigure [dB]
     */
    double GetNoiseFigure(Ptr<WifiPhy> phy) const;

    /**
     * \brief Applies the radio options to a PHY helper (every kind, and the reference stack).
     * \param phy the PHY helper
     */
    void ConfigurePhy(WifiPhyHelper& phy) const;

    /// \return Wifi80211pHelper::Default() at the chosen data rate
    Wifi80211pHelper MakeWifiHelper() const;

    std::string m_kind;              //!< "stock" or "highway"
    double m_length;                 //!< road period [m]
    double m_txPower;                //!< transmit power [dBm]
    double m_dataRate;               //!< data rate [Mb/s]
    double m_rxSensitivity;          //!< RxSensitivity [dBm]
    double m_floor;                  //!< interference floor [dBm]
    double m_interferenceOnly;       //!< interference-only threshold [dBm]
    double m_antennaHeight;          //!< antenna height [m]
    bool m_nakagami;                 //!< Nakagami fading
    std::string m_propagation;       //!< "two-ray" or "winner-b1"
    double m_shadowing;              //!< shadowing standard deviation [dB]
    double m_shadowingDistance;      //!< shadowing decorrelation distance [m]
    double m_fadingMarginOverride;   //!< FadingMargin given to SetChannelAttribute, or NaN
    ObjectFactory m_channelFactory;  //!< highway channel attributes
    ObjectFactory m_abstractFactory; //!< abstract channel attributes
    Ptr<Node> m_reference;           //!< the node of the abstraction's reference stack
    std::vector<std::pair<std::string, Ptr<AttributeValue>>> m_phyAttributes; //!< PHY attributes
    Ptr<PeriodicPropagationLossModel> m_loss;                                 //!< propagation loss
    Ptr<PropagationDelayModel> m_delay;                                       //!< propagation delay
    Ptr<Channel> m_channel;                                                   //!< the channel
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_WIFI_HELPER_H */
