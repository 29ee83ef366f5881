/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-wifi-helper.h"

#include "highway-wifi-phy-helper.h"

#include "ns3/abstract-wifi-channel.h"
#include "ns3/abstract-wifi-net-device.h"
#include "ns3/double.h"
#include "ns3/highway-wifi-channel.h"
#include "ns3/highway-wifi-phy.h"
#include "ns3/llc-snap-header.h"
#include "ns3/log-normal-shadowing-loss-model.h"
#include "ns3/log.h"
#include "ns3/ocb-wifi-mac.h"
#include "ns3/periodic-propagation-delay-model.h"
#include "ns3/periodic-propagation-loss-model.h"
#include "ns3/pointer.h"
#include "ns3/propagation-loss-model.h"
#include "ns3/string.h"
#include "ns3/threshold-preamble-detection-model.h"
#include "ns3/txop.h"
#include "ns3/uinteger.h"
#include "ns3/wave-mac-helper.h"
#include "ns3/wifi-80211p-helper.h"
#include "ns3/wifi-mac-header.h"
#include "ns3/wifi-mac-queue.h"
#include "ns3/wifi-mac-trailer.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-remote-station-manager.h"
#include "ns3/wifi-utils.h"
#include "ns3/winner-b1-propagation-loss-model.h"
#include "ns3/yans-wifi-channel.h"
#include "ns3/yans-wifi-helper.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayWifiHelper");

HighwayWifiHelper::HighwayWifiHelper()
    : m_kind("highway"),
      m_length(5000.0),
      m_txPower(23.0),
      m_dataRate(6.0),
      m_rxSensitivity(-101.0),
      m_floor(-1000.0),
      m_interferenceOnly(std::numeric_limits<double>::quiet_NaN()),
      m_antennaHeight(1.5),
      m_nakagami(false),
      m_propagation("two-ray"),
      m_shadowing(0.0),
      m_shadowingDistance(0.0),
      m_fadingMarginOverride(std::numeric_limits<double>::quiet_NaN())
{
    m_channelFactory.SetTypeId("ns3::HighwayWifiChannel");
    m_abstractFactory.SetTypeId("ns3::AbstractWifiChannel");
}

bool
HighwayWifiHelper::IsChannelKind(const std::string& kind)
{
    return kind == "stock" || kind == "highway" || kind == "abstract";
}

void
HighwayWifiHelper::SetChannelKind(const std::string& kind)
{
    NS_ABORT_MSG_UNLESS(IsChannelKind(kind),
                        "HighwayWifiHelper: channel '"
                            << kind << "' is not one of stock, highway, abstract");
    NS_ABORT_MSG_IF(m_channel, "HighwayWifiHelper: the channel exists already");
    m_kind = kind;
}

std::string
HighwayWifiHelper::GetChannelKind() const
{
    return m_kind;
}

void
HighwayWifiHelper::SetRoadLength(double length)
{
    NS_ABORT_MSG_UNLESS(length > 0, "HighwayWifiHelper: road length must be positive");
    m_length = length;
}

void
HighwayWifiHelper::SetTxPower(double dbm)
{
    m_txPower = dbm;
}

namespace
{
/// The OFDM rates of 802.11p on 10 MHz [Mb/s]
constexpr std::array<double, 8> DATA_RATES{3.0, 4.5, 6.0, 9.0, 12.0, 18.0, 24.0, 27.0};
} // namespace

bool
HighwayWifiHelper::IsDataRate(double mbps)
{
    return std::find(DATA_RATES.begin(), DATA_RATES.end(), mbps) != DATA_RATES.end();
}

std::string
HighwayWifiHelper::GetDataRateList()
{
    std::ostringstream list;
    for (std::size_t k = 0; k < DATA_RATES.size(); ++k)
    {
        list << (k == 0 ? "" : (k + 1 == DATA_RATES.size() ? " or " : ", ")) << DATA_RATES[k];
    }
    return list.str();
}

void
HighwayWifiHelper::SetDataRate(double mbps)
{
    NS_ABORT_MSG_UNLESS(IsDataRate(mbps),
                        "HighwayWifiHelper: " << mbps << " Mb/s is not an 802.11p rate on 10 MHz ("
                                              << GetDataRateList() << ")");
    m_dataRate = mbps;
}

double
HighwayWifiHelper::GetDataRate() const
{
    return m_dataRate;
}

Wifi80211pHelper
HighwayWifiHelper::MakeWifiHelper() const
{
    Wifi80211pHelper wifi = Wifi80211pHelper::Default();
    std::ostringstream name;
    name << "OfdmRate";
    if (m_dataRate == 4.5)
    {
        name << "4_5";
    }
    else
    {
        name << static_cast<int>(m_dataRate);
    }
    name << "MbpsBW10MHz";
    const StringValue mode(name.str());
    wifi.SetRemoteStationManager("ns3::ConstantRateWifiManager",
                                 "DataMode",
                                 mode,
                                 "ControlMode",
                                 mode,
                                 "NonUnicastMode",
                                 mode);
    return wifi;
}

void
HighwayWifiHelper::SetRxSensitivity(double dbm)
{
    m_rxSensitivity = dbm;
}

void
HighwayWifiHelper::SetInterferenceFloor(double dbm)
{
    m_floor = dbm;
}

void
HighwayWifiHelper::SetInterferenceOnlyThreshold(double dbm)
{
    m_interferenceOnly = dbm;
}

void
HighwayWifiHelper::SetAntennaHeight(double metres)
{
    NS_ABORT_MSG_UNLESS(metres > 0, "HighwayWifiHelper: antenna height must be positive");
    m_antennaHeight = metres;
}

void
HighwayWifiHelper::SetNakagami(bool enable)
{
    m_nakagami = enable;
}

bool
HighwayWifiHelper::IsPropagation(const std::string& name)
{
    return name == "two-ray" || name == "winner-b1";
}

void
HighwayWifiHelper::SetPropagation(const std::string& name)
{
    NS_ABORT_MSG_UNLESS(IsPropagation(name),
                        "HighwayWifiHelper: propagation '" << name
                                                           << "' is not one of two-ray, winner-b1");
    NS_ABORT_MSG_IF(m_channel, "HighwayWifiHelper: the channel exists already");
    m_propagation = name;
}

std::string
HighwayWifiHelper::GetPropagation() const
{
    return m_propagation;
}

void
HighwayWifiHelper::SetShadowing(double sigmaDb)
{
    NS_ABORT_MSG_UNLESS(sigmaDb >= 0.0, "HighwayWifiHelper: shadowing must be >= 0 dB");
    NS_ABORT_MSG_IF(m_channel, "HighwayWifiHelper: the channel exists already");
    m_shadowing = sigmaDb;
}

double
HighwayWifiHelper::GetShadowing() const
{
    return m_shadowing;
}

void
HighwayWifiHelper::SetShadowingDecorrelation(double metres)
{
    NS_ABORT_MSG_UNLESS(metres >= 0.0,
                        "HighwayWifiHelper: shadowing decorrelation distance must be >= 0 m");
    NS_ABORT_MSG_IF(m_channel, "HighwayWifiHelper: the channel exists already");
    m_shadowingDistance = metres;
}

double
HighwayWifiHelper::GetShadowingDecorrelation() const
{
    return m_shadowingDistance;
}

double
HighwayWifiHelper::GetFadingMargin() const
{
    if (!std::isnan(m_fadingMarginOverride))
    {
        return m_fadingMarginOverride;
    }
    double margin = 0.0;
    if (m_nakagami)
    {
        // The channel's default as configured (Config::SetDefault, --ns3::...).
        TypeId::AttributeInformation info;
        HighwayWifiChannel::GetTypeId().LookupAttributeByName("FadingMargin", &info);
        margin += DynamicCast<const DoubleValue>(info.initialValue)->Get();
    }
    if (m_shadowing > 0.0)
    {
        margin += 13.0 / 3.0 * m_shadowing;
    }
    return margin;
}

void
HighwayWifiHelper::SetPhyAttribute(const std::string& name, const AttributeValue& value)
{
    m_phyAttributes.emplace_back(name, value.Copy());
}

void
HighwayWifiHelper::SetChannelAttribute(const std::string& name, const AttributeValue& value)
{
    if (m_kind == "abstract")
    {
        m_abstractFactory.Set(name, value);
    }
    else
    {
        m_channelFactory.Set(name, value);
    }
    if (name == "FadingMargin")
    {
        const auto* margin = dynamic_cast<const DoubleValue*>(&value);
        NS_ABORT_MSG_UNLESS(margin, "HighwayWifiHelper: FadingMargin takes a DoubleValue");
        m_fadingMarginOverride = margin->Get();
    }
}

void
HighwayWifiHelper::CreateChannel()
{
    // The loss depends on the propagation options only, never on the radio kind.
    Ptr<PropagationLossModel> deterministic;
    if (m_propagation == "winner-b1")
    {
        // Frequency (5.9 GHz), EnvironmentHeight and MinDistance as configured (defaults).
        Ptr<WinnerB1PropagationLossModel> winner = CreateObject<WinnerB1PropagationLossModel>();
        winner->SetAttribute("AntennaHeight", DoubleValue(m_antennaHeight));
        deterministic = winner;
    }
    else
    {
        Ptr<TwoRayGroundPropagationLossModel> twoRay =
            CreateObject<TwoRayGroundPropagationLossModel>();
        twoRay->SetFrequency(5.9e9);
        twoRay->SetHeightAboveZ(m_antennaHeight);
        deterministic = twoRay;
    }
    m_loss = CreateObject<PeriodicPropagationLossModel>();
    m_loss->SetAttribute("RoadLength", DoubleValue(m_length));
    m_loss->SetAttribute("Deterministic", PointerValue(deterministic));
    // Shadowing (large scale) first, Nakagami around the shadowed power, chained inside the
    // Fading slot so that both see the minimum image.
    Ptr<PropagationLossModel> fading;
    if (m_shadowing > 0.0)
    {
        Ptr<LogNormalShadowingLossModel> shadowing = CreateObject<LogNormalShadowingLossModel>();
        shadowing->SetAttribute("StandardDeviation", DoubleValue(m_shadowing));
        shadowing->SetAttribute("DecorrelationDistance", DoubleValue(m_shadowingDistance));
        fading = shadowing;
    }
    if (m_nakagami)
    {
        Ptr<NakagamiPropagationLossModel> nakagami = CreateObject<NakagamiPropagationLossModel>();
        if (fading)
        {
            fading->SetNext(nakagami);
        }
        else
        {
            fading = nakagami;
        }
    }
    if (fading)
    {
        m_loss->SetAttribute("Fading", PointerValue(fading));
    }
    m_delay = CreateObject<PeriodicPropagationDelayModel>();
    m_delay->SetAttribute("RoadLength", DoubleValue(m_length));
    if (m_kind == "abstract")
    {
        Ptr<AbstractWifiChannel> channel = m_abstractFactory.Create<AbstractWifiChannel>();
        channel->SetPropagationLossModel(m_loss);
        channel->SetPropagationDelayModel(DynamicCast<PeriodicPropagationDelayModel>(m_delay));
        if (m_shadowing > 0.0 && std::isnan(m_fadingMarginOverride))
        {
            // The same search widening as the highway channel's.
            channel->SetAttribute("FadingMargin", DoubleValue(GetFadingMargin()));
        }
        m_channel = channel;
        return;
    }
    if (m_kind == "stock")
    {
        if (m_floor > -1000.0 || m_interferenceOnly > -1000.0)
        {
            NS_LOG_WARN("HighwayWifiHelper: the stock channel has no interference floor or "
                        "interference-only threshold");
        }
        Ptr<YansWifiChannel> channel = CreateObject<YansWifiChannel>();
        channel->SetPropagationLossModel(m_loss);
        channel->SetPropagationDelayModel(m_delay);
        m_channel = channel;
    }
    else
    {
        Ptr<HighwayWifiChannel> channel = m_channelFactory.Create<HighwayWifiChannel>();
        channel->SetPropagationLossModel(m_loss);
        channel->SetPropagationDelayModel(m_delay);
        channel->SetAttribute("InterferenceFloor", DoubleValue(m_floor));
        double interferenceOnly = m_interferenceOnly;
        if (std::isnan(interferenceOnly))
        {
            // The receivers' preamble detection threshold, as configured (the PHYs get a
            // ThresholdPreambleDetectionModel built from the same defaults): weaker signals can
            // never be detected.
            DoubleValue minimumRssi;
            CreateObject<ThresholdPreambleDetectionModel>()->GetAttribute("MinimumRssi",
                                                                          minimumRssi);
            interferenceOnly = minimumRssi.Get();
        }
        channel->SetAttribute("InterferenceOnlyThreshold", DoubleValue(interferenceOnly));
        if (m_shadowing > 0.0 && std::isnan(m_fadingMarginOverride))
        {
            channel->SetAttribute("FadingMargin", DoubleValue(GetFadingMargin()));
        }
        m_channel = channel;
    }
}

NetDeviceContainer
HighwayWifiHelper::Install(const NodeContainer& nodes)
{
    if (!m_channel)
    {
        CreateChannel();
    }
    if (m_kind == "abstract")
    {
        return InstallAbstract(nodes);
    }
    Wifi80211pHelper wifi = MakeWifiHelper();
    NqosWaveMacHelper mac = NqosWaveMacHelper::Default();
    if (m_kind == "stock")
    {
        YansWifiPhyHelper phy;
        phy.SetChannel(DynamicCast<YansWifiChannel>(m_channel));
        ConfigurePhy(phy);
        return wifi.Install(phy, mac, nodes);
    }
    HighwayWifiPhyHelper phy;
    phy.SetChannel(DynamicCast<HighwayWifiChannel>(m_channel));
    ConfigurePhy(phy);
    return wifi.Install(phy, mac, nodes);
}

NetDeviceContainer
HighwayWifiHelper::InstallAbstract(const NodeContainer& nodes)
{
    Ptr<AbstractWifiChannel> channel = DynamicCast<AbstractWifiChannel>(m_channel);
    NetDeviceContainer devices;
    for (uint32_t i = 0; i < nodes.GetN(); ++i)
    {
        Ptr<AbstractWifiNetDevice> device = CreateObject<AbstractWifiNetDevice>();
        device->SetAddress(Mac48Address::Allocate());
        nodes.Get(i)->AddDevice(device);
        devices.Add(device);
    }
    if (channel->GetNDevices() == 0)
    {
        // The numbers of the abstraction come from an ns-3 stack built exactly as the "highway"
        // radio's devices (same helpers, attributes and defaults), on a node of its own that never
        // transmits (created after the vehicles, so their node ids and addresses are unchanged).
        m_reference = CreateObject<Node>();
        Ptr<HighwayWifiChannel> unused = CreateObject<HighwayWifiChannel>();
        unused->SetPropagationLossModel(m_loss);
        unused->SetPropagationDelayModel(m_delay);
        Wifi80211pHelper wifi = MakeWifiHelper();
        NqosWaveMacHelper mac = NqosWaveMacHelper::Default();
        HighwayWifiPhyHelper phy;
        phy.SetChannel(unused);
        ConfigurePhy(phy);
        NetDeviceContainer reference = wifi.Install(phy, mac, NodeContainer(m_reference));
        channel->SetParameters(ReadParameters(DynamicCast<WifiNetDevice>(reference.Get(0))));
    }
    for (uint32_t i = 0; i < devices.GetN(); ++i)
    {
        DynamicCast<AbstractWifiNetDevice>(devices.Get(i))->SetChannel(channel);
    }
    return devices;
}

double
HighwayWifiHelper::GetNoiseFigure(Ptr<WifiPhy> phy) const
{
    // RxNoiseFigure has no getter in ns-3.37: the value the PHY got is the one this helper set,
    // or else the attribute's initial value (which Config::SetDefault and --ns3:: change).
    for (auto it = m_phyAttributes.rbegin(); it != m_phyAttributes.rend(); ++it)
    {
        if (it->first == "RxNoiseFigure")
        {
            return DynamicCast<const DoubleValue>(it->second)->Get();
        }
    }
    TypeId::AttributeInformation info;
    NS_ABORT_MSG_UNLESS(phy->GetInstanceTypeId().LookupAttributeByName("RxNoiseFigure", &info),
                        "HighwayWifiHelper: the PHY has no RxNoiseFigure");
    return DynamicCast<const DoubleValue>(info.initialValue)->Get();
}

AbstractWifiParameters
HighwayWifiHelper::ReadParameters(Ptr<WifiNetDevice> device) const
{
    Ptr<HighwayWifiPhy> phy = DynamicCast<HighwayWifiPhy>(device->GetPhy());
    Ptr<OcbWifiMac> mac = DynamicCast<OcbWifiMac>(device->GetMac());
    NS_ABORT_MSG_IF(!phy || !mac, "HighwayWifiHelper: the reference stack is not an OCB YANS one");
    Ptr<Txop> txop = mac->GetTxop();
    AbstractWifiParameters p;
    p.timing.slot = phy->GetSlot();
    p.timing.sifs = phy->GetSifs();
    // ChannelAccessManager::GetEifsNoDifs.
    p.timing.eifsNoDifs = phy->GetSifs() + phy->GetAckTxTime();
    p.timing.aifsn = txop->GetAifsn();
    p.cwMin = txop->GetMinCw();
    Ptr<WifiMacQueue> queue = txop->GetWifiMacQueue();
    p.queueSize = queue->GetMaxSize().GetValue();
    p.queueMaxDelay = queue->GetMaxDelay();
    // What WifiNetDevice::Send and the MAC add to a payload: LLC/SNAP, the data header, the FCS.
    WifiMacHeader hdr;
    hdr.SetType(WIFI_MAC_DATA);
    hdr.SetAddr1(Mac48Address::GetBroadcast());
    p.overheadBytes = LlcSnapHeader().GetSerializedSize() + hdr.GetSize() + WIFI_MAC_FCS_LENGTH;
    p.txVector = device->GetRemoteStationManager()->GetDataTxVector(hdr, phy->GetChannelWidth());
    p.band = phy->GetPhyBand();
    NS_ABORT_MSG_IF(phy->GetNTxPower() != 1 && phy->GetTxPowerStart() != phy->GetTxPowerEnd(),
                    "HighwayWifiHelper: the link abstraction needs one transmit power level");
    p.txPowerDbm = phy->GetTxPowerStart() + phy->GetTxGain();
    p.rxGainDb = phy->GetRxGain();
    const uint16_t txWidth = p.txVector.GetChannelWidth();
    // YansWifiChannel::Receive's test; OfdmPhy::GetCcaThreshold's scaling below 20 MHz.
    p.rxSensitivityDbm = phy->GetRxSensitivity() + RatioToDb(txWidth / 20.0);
    const uint16_t rxWidth = std::min(txWidth, phy->GetChannelWidth());
    p.ccaThresholdW = DbmToW(phy->GetCcaSensitivityThreshold());
    if (txWidth < 20)
    {
        p.ccaThresholdW *= rxWidth / 20.0;
    }
    // InterferenceHelper::CalculateSnr: thermal noise at 290 K over the width, times the NF.
    p.noiseW = 1.3803e-23 * 290 * rxWidth * 1e6 * DbToRatio(GetNoiseFigure(phy));
    p.preambleDetectionDuration = WifiPhy::GetPreambleDetectionDuration();
    PointerValue detection;
    phy->GetAttribute("PreambleDetectionModel", detection);
    Ptr<ThresholdPreambleDetectionModel> threshold =
        DynamicCast<ThresholdPreambleDetectionModel>(detection.Get<Object>());
    NS_ABORT_MSG_IF(!threshold,
                    "HighwayWifiHelper: the link abstraction models ns-3's "
                    "ThresholdPreambleDetectionModel only");
    DoubleValue minimumRssi;
    DoubleValue snrThreshold;
    threshold->GetAttribute("MinimumRssi", minimumRssi);
    threshold->GetAttribute("Threshold", snrThreshold);
    p.pdMinRssiW = DbmToW(minimumRssi.Get());
    p.pdSnrThreshold = DbToRatio(snrThreshold.Get());
    PointerValue capture;
    phy->GetAttribute("FrameCaptureModel", capture);
    NS_ABORT_MSG_IF(capture.Get<Object>(),
                    "HighwayWifiHelper: the link abstraction has no frame capture model");
    const auto sections = phy->GetPhyEntity(p.txVector.GetModulationClass())
                              ->GetPhyHeaderSections(p.txVector, Time(0));
    auto header = sections.find(WIFI_PPDU_FIELD_NON_HT_HEADER);
    NS_ABORT_MSG_IF(header == sections.end(),
                    "HighwayWifiHelper: the frames' PPDU has no non-HT PHY header");
    p.headerStart = header->second.first.first;
    p.headerEnd = header->second.first.second;
    p.headerMode = header->second.second;
    NS_ABORT_MSG_IF(p.headerEnd != WifiPhy::CalculatePhyPreambleAndHeaderDuration(p.txVector),
                    "HighwayWifiHelper: the payload does not follow the L-SIG");
    p.errorModel = phy->GetErrorRateModel();
    return p;
}

void
HighwayWifiHelper::ConfigurePhy(WifiPhyHelper& phy) const
{
    phy.Set("TxPowerStart", DoubleValue(m_txPower));
    phy.Set("TxPowerEnd", DoubleValue(m_txPower));
    phy.Set("TxPowerLevels", UintegerValue(1));
    phy.Set("RxSensitivity", DoubleValue(m_rxSensitivity));
    for (const auto& attribute : m_phyAttributes)
    {
        phy.Set(attribute.first, *attribute.second);
    }
}

void
HighwayWifiHelper::EnablePcap(const std::string& prefix, const NetDeviceContainer& devices) const
{
    NS_ABORT_MSG_IF(m_kind == "abstract",
                    "HighwayWifiHelper: the link abstraction writes no pcap (use radio highway)");
    // Any WifiPhyHelper writes the capture of any wifi device; radiotap keeps the radio fields.
    YansWifiPhyHelper pcap;
    pcap.SetPcapDataLinkType(WifiPhyHelper::DLT_IEEE802_11_RADIO);
    pcap.EnablePcap(prefix, devices, true);
}

int64_t
HighwayWifiHelper::AssignStreams(const NetDeviceContainer& devices, int64_t stream) const
{
    int64_t used = 0;
    if (m_kind == "abstract")
    {
        for (uint32_t i = 0; i < devices.GetN(); ++i)
        {
            if (Ptr<AbstractWifiNetDevice> d = DynamicCast<AbstractWifiNetDevice>(devices.Get(i)))
            {
                used += d->AssignStreams(stream + used);
            }
        }
        if (Ptr<AbstractWifiChannel> channel = DynamicCast<AbstractWifiChannel>(m_channel))
        {
            // The channel's draws; the loss model's streams follow below.
            channel->AssignStreams(stream + used);
            ++used;
        }
    }
    else
    {
        WifiHelper wifi;
        used += wifi.AssignStreams(devices, stream);
    }
    if (m_loss)
    {
        used += m_loss->AssignStreams(stream + used);
    }
    return used;
}

Ptr<Channel>
HighwayWifiHelper::GetChannel() const
{
    return m_channel;
}

Ptr<WifiNetDevice>
HighwayWifiHelper::GetReferenceDevice() const
{
    return m_reference ? DynamicCast<WifiNetDevice>(m_reference->GetDevice(0)) : nullptr;
}

Ptr<PeriodicPropagationLossModel>
HighwayWifiHelper::GetPropagationLoss() const
{
    return m_loss;
}

} // namespace ns3
