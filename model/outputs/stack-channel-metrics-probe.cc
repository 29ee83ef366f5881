/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "stack-channel-metrics-probe.h"

#include "ns3/abort.h"
#include "ns3/double.h"
#include "ns3/highway-wifi-channel.h"
#include "ns3/highway-wifi-phy.h"
#include "ns3/log.h"
#include "ns3/mobility-model.h"
#include "ns3/mscm-codec.h"
#include "ns3/mscm-message.h"
#include "ns3/node.h"
#include "ns3/packet.h"
#include "ns3/periodic-propagation-loss-model.h"
#include "ns3/propagation-loss-model.h"
#include "ns3/simulator.h"
#include "ns3/uinteger.h"
#include "ns3/wifi-mac.h"
#include "ns3/wifi-mpdu.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-phy-state-helper.h"
#include "ns3/wifi-phy.h"
#include "ns3/wifi-tx-vector.h"
#include "ns3/wifi-utils.h"
#include "ns3/yans-wifi-channel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("StackChannelMetricsProbe");

NS_OBJECT_ENSURE_REGISTERED(StackChannelMetricsProbe);

namespace
{

/// Speed of light (ns-3's ConstantSpeedPropagationDelayModel default) [m/s].
const double SPEED_OF_LIGHT = 299792458.0;

/// A frame is over at every potential receiver this long after its last bit at the sender
/// (more than the propagation delay over any MaxDistance of interest) [ns].
const int64_t FINISH_MARGIN_NS = 20000;

/// ns-3's InterferenceHelper Boltzmann constant [J/K].
const double BOLTZMANN = 1.3803e-23;

/**
 * \brief A pass-through loss at the end of YansWifiChannel's loss chain: records the power
 * the chain computed for each (sender, receiver) and returns it unchanged.
 */
class LossRecorder : public PropagationLossModel
{
  public:
    /// \return the TypeId
    static TypeId GetTypeId()
    {
        static TypeId tid = TypeId("ns3::IntentSharingChannelMetricsLossRecorder")
                                .SetParent<PropagationLossModel>()
                                .SetGroupName("IntentSharing");
        return tid;
    }

    /// \param probe where to record (null: nowhere)
    void SetProbe(StackChannelMetricsProbe* probe)
    {
        m_probe = probe;
    }

  private:
    double DoCalcRxPower(double txPowerDbm,
                         Ptr<MobilityModel> a,
                         Ptr<MobilityModel> b) const override
    {
        if (m_probe)
        {
            m_probe->RecordStockPower(a, b, txPowerDbm);
        }
        return txPowerDbm;
    }

    int64_t DoAssignStreams(int64_t) override
    {
        return 0;
    }

    StackChannelMetricsProbe* m_probe = nullptr; //!< the probe
};

} // namespace

TypeId
StackChannelMetricsProbe::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::StackChannelMetricsProbe")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<StackChannelMetricsProbe>()
            .AddAttribute("IndexMargin",
                          "Distance a node may move between refreshes of the index of potential "
                          "receivers [m]",
                          DoubleValue(50.0),
                          MakeDoubleAccessor(&StackChannelMetricsProbe::m_margin),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("MaxSpeed",
                          "Upper bound of any node's speed (index refresh interval = "
                          "IndexMargin / MaxSpeed) [m/s]",
                          DoubleValue(70.0),
                          MakeDoubleAccessor(&StackChannelMetricsProbe::m_maxSpeed),
                          MakeDoubleChecker<double>(0.001))
            .AddAttribute("NoiseFigure",
                          "Receiver noise figure of the collision test [dB]; NaN: the default "
                          "of ns3::WifiPhy::RxNoiseFigure",
                          DoubleValue(std::numeric_limits<double>::quiet_NaN()),
                          MakeDoubleAccessor(&StackChannelMetricsProbe::m_noiseFigure),
                          MakeDoubleChecker<double>())
            .AddAttribute("Protocol",
                          "EtherType (LLC/SNAP) of MSCM frames, whose type byte tells Intents; "
                          "0: any",
                          UintegerValue(0x88b5),
                          MakeUintegerAccessor(&StackChannelMetricsProbe::m_protocol),
                          MakeUintegerChecker<uint16_t>());
    return tid;
}

StackChannelMetricsProbe::StackChannelMetricsProbe()
    : m_highway(false),
      m_length(5000.0),
      m_maxDistance(1000.0),
      m_margin(50.0),
      m_maxSpeed(70.0),
      m_noiseFigure(std::numeric_limits<double>::quiet_NaN()),
      m_protocol(0x88b5),
      m_headerNs(0),
      m_lockTracking(false),
      m_detectionNs(0),
      m_current(-1),
      m_currentPsdu(nullptr),
      m_scan(0),
      m_lastWidthDb(0.0),
      m_refreshed(-1),
      m_bucketWidth(100.0)
{
}

StackChannelMetricsProbe::~StackChannelMetricsProbe()
{
    // The recorder stays in the loss chain: it must not call a probe that is gone.
    if (m_recorder)
    {
        DynamicCast<LossRecorder>(m_recorder)->SetProbe(nullptr);
    }
}

void
StackChannelMetricsProbe::DoDispose()
{
    if (m_recorder)
    {
        DynamicCast<LossRecorder>(m_recorder)->SetProbe(nullptr);
        m_recorder = nullptr;
    }
    m_nodes.clear();
    m_kOfMobility.clear();
    m_frames.clear();
    m_metrics = nullptr;
    m_loss = nullptr;
    Object::DoDispose();
}

Ptr<ChannelMetrics>
StackChannelMetricsProbe::GetMetrics() const
{
    return m_metrics;
}

bool
StackChannelMetricsProbe::IsHighway() const
{
    return m_highway;
}

void
StackChannelMetricsProbe::Attach(Ptr<ChannelMetrics> metrics,
                                 const NetDeviceContainer& devices,
                                 Ptr<PeriodicPropagationLossModel> loss)
{
    NS_ABORT_MSG_UNLESS(metrics && loss, "StackChannelMetricsProbe: metrics and loss needed");
    NS_ABORT_MSG_IF(m_metrics, "StackChannelMetricsProbe: attached already");
    NS_ABORT_MSG_IF(devices.GetN() == 0, "StackChannelMetricsProbe: no devices");
    m_metrics = metrics;
    m_loss = loss;
    m_length = loss->GetRoadLength();
    m_maxDistance = metrics->GetMaxDistance();
    double noiseFigure = m_noiseFigure;
    if (std::isnan(noiseFigure))
    {
        TypeId::AttributeInformation info;
        NS_ABORT_UNLESS(WifiPhy::GetTypeId().LookupAttributeByName("RxNoiseFigure", &info));
        noiseFigure = DynamicCast<const DoubleValue>(info.initialValue)->Get();
    }

    Ptr<Channel> channel = DynamicCast<WifiNetDevice>(devices.Get(0))->GetChannel();
    Ptr<HighwayWifiChannel> highway = DynamicCast<HighwayWifiChannel>(channel);
    NS_ABORT_MSG_UNLESS(highway || DynamicCast<YansWifiChannel>(channel),
                        "StackChannelMetricsProbe: the devices are on neither a "
                        "HighwayWifiChannel nor a YansWifiChannel");
    m_highway = static_cast<bool>(highway);
    m_lockTracking = false;
    // Signals that may reach a PHY without any PHY trace: the highway channel's
    // interference-only path, classified by the receiver's locks.
    bool interferenceOnly = false;
    if (highway)
    {
        DoubleValue threshold;
        highway->GetAttribute("InterferenceOnlyThreshold", threshold);
        interferenceOnly = threshold.Get() > -1000.0;
    }
    m_lockTracking = interferenceOnly;
    m_detectionNs = WifiPhy::GetPreambleDetectionDuration().GetTimeStep();

    m_nodes.resize(devices.GetN());
    for (uint32_t k = 0; k < devices.GetN(); ++k)
    {
        Ptr<WifiNetDevice> device = DynamicCast<WifiNetDevice>(devices.Get(k));
        NS_ABORT_MSG_UNLESS(device && device->GetChannel() == channel,
                            "StackChannelMetricsProbe: every device must be a WifiNetDevice "
                            "on the same channel");
        Node& n = m_nodes[k];
        n.id = device->GetNode()->GetId();
        n.phy = device->GetPhy();
        n.mobility = device->GetNode()->GetObject<MobilityModel>();
        NS_ABORT_MSG_UNLESS(n.mobility, "StackChannelMetricsProbe: node without mobility");
        n.rxGainDb = n.phy->GetRxGain();
        n.rxSensitivityDbm = n.phy->GetRxSensitivity();
        n.noiseW = BOLTZMANN * 290.0 * n.phy->GetChannelWidth() * 1e6 * DbToRatio(noiseFigure);
        if (m_kOfNode.size() <= n.id)
        {
            m_kOfNode.resize(n.id + 1, std::numeric_limits<uint32_t>::max());
        }
        m_kOfNode[n.id] = k;
        m_kOfMobility[PeekPointer(n.mobility)] = k;

        device->GetMac()->TraceConnectWithoutContext(
            "MacTx",
            Callback<void, Ptr<const Packet>>([this, k](Ptr<const Packet> p) { MacTx(k, p); }));
        n.phy->TraceConnectWithoutContext(
            "PhyTxPsduBegin",
            Callback<void, WifiConstPsduMap, WifiTxVector, double>(
                [this, k](WifiConstPsduMap psdus, WifiTxVector txVector, double txPowerW) {
                    TxBegin(k, psdus, txVector, txPowerW);
                }));
        n.phy->TraceConnectWithoutContext(
            "PhyRxDrop",
            Callback<void, Ptr<const Packet>, WifiPhyRxfailureReason>(
                [this, k](Ptr<const Packet> p, WifiPhyRxfailureReason reason) {
                    RxDrop(k, p, reason);
                }));
        if (interferenceOnly)
        {
            // Locks from the payload start (its duration, no packet built for the trace).
            n.phy->TraceConnectWithoutContext(
                "PhyRxPayloadBegin",
                Callback<void, WifiTxVector, Time>([this, k](WifiTxVector txVector, Time payload) {
                    RxPayloadBegin(k, txVector, payload);
                }));
        }
        // Received intact: the MAC's MacRx, which for these broadcast data frames fires for
        // exactly the frames of WifiPhyStateHelper's RxOk, with the MSDU itself (RxOk and
        // PhyRxEnd build a packet copy per receiver for their sinks).
        device->GetMac()->TraceConnectWithoutContext(
            "MacRx",
            Callback<void, Ptr<const Packet>>([this, k](Ptr<const Packet> p) { RxOk(k, p); }));
        Ptr<WifiPhyStateHelper> state = n.phy->GetState();
        state->TraceConnectWithoutContext(
            "RxError",
            Callback<void, Ptr<const Packet>, double>(
                [this, k](Ptr<const Packet> p, double) { RxError(k, p); }));
        state->TraceConnectWithoutContext("State",
                                          Callback<void, Time, Time, WifiPhyState>(
                                              [this, k](Time start, Time duration, WifiPhyState s) {
                                                  StateChange(k, start, duration, s);
                                              }));
    }
    // Busy ratios for the nodes 0 .. highest node id (node id = vehicle index in the programs).
    m_metrics->SetNodeCount(static_cast<uint32_t>(m_kOfNode.size()));

    if (highway)
    {
        highway->TraceConnectWithoutContext(
            "Signal",
            MakeCallback(&StackChannelMetricsProbe::HighwaySignal, this));
    }
    else
    {
        // The end of the loss chain: YansWifiChannel::Send asks it for every PHY.
        Ptr<LossRecorder> recorder = CreateObject<LossRecorder>();
        recorder->SetProbe(this);
        Ptr<PropagationLossModel> last = loss;
        while (last->GetNext())
        {
            last = last->GetNext();
        }
        last->SetNext(recorder);
        m_recorder = recorder;
    }
}

double
StackChannelMetricsProbe::DistanceTo(const Vector& from, const Ptr<MobilityModel>& mobility) const
{
    const Vector image =
        PeriodicPropagationLossModel::MinimumImage(from, mobility->GetPosition(), m_length);
    return CalculateDistance(from, image);
}

void
StackChannelMetricsProbe::RefreshIndex(int64_t now)
{
    const auto interval = static_cast<int64_t>(m_margin / m_maxSpeed * 1e9);
    if (m_refreshed >= 0 && now - m_refreshed <= interval)
    {
        return;
    }
    m_refreshed = now;
    m_index.Reset(m_length, m_bucketWidth, m_nodes.size());
    for (uint32_t k = 0; k < m_nodes.size(); ++k)
    {
        m_index.Place(k, m_nodes[k].mobility->GetPosition().x);
    }
}

void
StackChannelMetricsProbe::MacTx(uint32_t k, Ptr<const Packet> packet)
{
    m_metrics->NotifyEnqueue(m_nodes[k].id, packet->GetUid(), Simulator::Now());
}

void
StackChannelMetricsProbe::TxBegin(uint32_t k,
                                  WifiConstPsduMap psdus,
                                  WifiTxVector txVector,
                                  double /* txPowerW */)
{
    const Time now = Simulator::Now();
    const int64_t t = now.GetTimeStep();
    FinalizeEnded(t, false);
    Node& sender = m_nodes[k];
    const Ptr<const WifiPsdu>& psdu = psdus.begin()->second;
    Ptr<const Packet> msdu = (*psdu->begin())->GetPacket();
    // LLC/SNAP (8 bytes, EtherType last) then the MSCM: version, mSCMType.
    uint8_t head[10];
    const bool isIntent = msdu->CopyData(head, sizeof(head)) == sizeof(head) &&
                          (m_protocol == 0 || ((head[6] << 8) | head[7]) == m_protocol) &&
                          head[8] == MscmCodec::VERSION && head[9] == MscmMessage::INTENT;
    const Time duration = WifiPhy::CalculateTxDuration(psdus, txVector, sender.phy->GetPhyBand());
    m_metrics->NotifyTxStart(sender.id, msdu->GetUid(), isIntent, now, duration);

    sender.tx[sender.txNext] = {t, t + duration.GetTimeStep()};
    sender.txNext = (sender.txNext + 1) % sender.tx.size();

    uint32_t f;
    if (m_free.empty())
    {
        f = static_cast<uint32_t>(m_frames.size());
        m_frames.emplace_back();
    }
    else
    {
        f = m_free.back();
        m_free.pop_back();
    }
    Frame& frame = m_frames[f];
    frame.uid = msdu->GetUid();
    frame.sender = k;
    frame.isIntent = isIntent;
    frame.start = t;
    frame.duration = duration.GetTimeStep();
    frame.position = sender.mobility->GetPosition();
    frame.receivers.clear();
    frame.signals.clear();
    frame.sorted = true;
    frame.cursor = 0;
    m_scan = 0;
    m_currentPsdu = PeekPointer(psdu);
    RefreshIndex(t);
    // The stored x are within IndexMargin of the truth: every node nearer than MaxDistance is
    // among these.
    m_index.Collect(m_index.Wrap(frame.position.x), m_maxDistance + m_margin, m_candidates);
    for (uint32_t j : m_candidates)
    {
        if (j == k)
        {
            continue;
        }
        const double d = DistanceTo(frame.position, m_nodes[j].mobility);
        if (d < m_maxDistance)
        {
            frame.receivers.push_back(
                {j, NONE, d, t + static_cast<int64_t>(std::llround(d / SPEED_OF_LIGHT * 1e9))});
        }
    }
    m_active.push_back(f);
    m_current = f;
    m_lastWidthDb = RatioToDb(txVector.GetChannelWidth() / 20.0);
    if (m_lockTracking)
    {
        m_headerNs = WifiPhy::CalculatePhyPreambleAndHeaderDuration(txVector).GetTimeStep();
    }
}

int64_t
StackChannelMetricsProbe::FindFrame(uint64_t uid) const
{
    for (auto it = m_active.rbegin(); it != m_active.rend(); ++it)
    {
        if (m_frames[*it].uid == uid)
        {
            return *it;
        }
    }
    return -1;
}

StackChannelMetricsProbe::Pending*
StackChannelMetricsProbe::FindReceiver(uint32_t f, uint32_t k)
{
    std::vector<Pending>& r = m_frames[f].receivers;
    auto it = std::lower_bound(r.begin(), r.end(), k, [](const Pending& p, uint32_t key) {
        return p.k < key;
    });
    return it != r.end() && it->k == k ? &*it : nullptr;
}

uint32_t
StackChannelMetricsProbe::IndexOf(const WifiPhy* phy, const MobilityModel* mobility)
{
    // Both channels visit the PHYs in the order they were added, which is the devices' order
    // here: scan on from the previous receiver of this transmission, else look it up.
    const auto n = static_cast<uint32_t>(m_nodes.size());
    for (uint32_t j = m_scan; j < n; ++j)
    {
        if ((phy && PeekPointer(m_nodes[j].phy) == phy) ||
            (mobility && PeekPointer(m_nodes[j].mobility) == mobility))
        {
            m_scan = j + 1;
            return j;
        }
    }
    if (mobility)
    {
        auto it = m_kOfMobility.find(mobility);
        return it == m_kOfMobility.end() ? std::numeric_limits<uint32_t>::max() : it->second;
    }
    for (uint32_t j = 0; j < n; ++j)
    {
        if (PeekPointer(m_nodes[j].phy) == phy)
        {
            return j;
        }
    }
    return std::numeric_limits<uint32_t>::max();
}

void
StackChannelMetricsProbe::AddSignal(uint32_t k, double powerW)
{
    Frame& frame = m_frames[m_current];
    if (!frame.signals.empty() && frame.signals.back().first >= k)
    {
        frame.sorted = false;
    }
    frame.signals.emplace_back(k, powerW);
    // Potential receivers are sorted by k: walk on (or search when out of order).
    std::vector<Pending>& r = frame.receivers;
    Pending* p = nullptr;
    if (frame.sorted)
    {
        while (frame.cursor < r.size() && r[frame.cursor].k < k)
        {
            ++frame.cursor;
        }
        if (frame.cursor < r.size() && r[frame.cursor].k == k)
        {
            p = &r[frame.cursor];
        }
    }
    else
    {
        p = FindReceiver(static_cast<uint32_t>(m_current), k);
    }
    if (p && p->state == NONE)
    {
        p->state = SIGNAL;
    }
}

void
StackChannelMetricsProbe::HighwaySignal(Ptr<const HighwayWifiPhy> phy,
                                        Ptr<const WifiPpdu> ppdu,
                                        double rxPowerDbm)
{
    // The channel's Signal traces of a PPDU follow its PhyTxPsduBegin at once.
    if (m_current < 0 || PeekPointer(ppdu->GetPsdu()) != m_currentPsdu)
    {
        return;
    }
    const uint32_t k = IndexOf(PeekPointer(phy), nullptr);
    if (k == std::numeric_limits<uint32_t>::max())
    {
        return;
    }
    AddSignal(k, DbmToW(rxPowerDbm + m_nodes[k].rxGainDb));
}

void
StackChannelMetricsProbe::RecordStockPower(Ptr<MobilityModel> sender,
                                           Ptr<MobilityModel> receiver,
                                           double rxPowerDbm)
{
    if (m_current < 0)
    {
        return;
    }
    const Frame& frame = m_frames[m_current];
    if (frame.start != Simulator::Now().GetTimeStep() ||
        PeekPointer(m_nodes[frame.sender].mobility) != PeekPointer(sender))
    {
        return;
    }
    const uint32_t k = IndexOf(nullptr, PeekPointer(receiver));
    if (k == std::numeric_limits<uint32_t>::max())
    {
        return;
    }
    const Node& n = m_nodes[k];
    // YansWifiChannel::Receive's test: weaker signals never reach the PHY.
    if (rxPowerDbm + n.rxGainDb < n.rxSensitivityDbm + m_lastWidthDb)
    {
        return;
    }
    AddSignal(k, DbmToW(rxPowerDbm + n.rxGainDb));
}

void
StackChannelMetricsProbe::SetState(uint32_t k, uint64_t uid, State state)
{
    const int64_t f = FindFrame(uid);
    if (f < 0)
    {
        return;
    }
    if (Pending* p = FindReceiver(static_cast<uint32_t>(f), k))
    {
        if (p->state < RECEIVED)
        {
            p->state = state;
        }
    }
}

void
StackChannelMetricsProbe::AddLock(uint32_t k, int64_t start, int64_t end)
{
    Node& n = m_nodes[k];
    // A weaker signal that arrived up to one preamble detection window before this frame is
    // dropped too (BUSY_DECODING_PREAMBLE: the stronger frame wins the detection window).
    n.lock[n.lockNext] = {start - m_detectionNs, end};
    n.lockNext = (n.lockNext + 1) % n.lock.size();
}

void
StackChannelMetricsProbe::RxPayloadBegin(uint32_t k, WifiTxVector txVector, Time payload)
{
    // Locked since the signal's arrival (preamble and header before this trace) to its end.
    const int64_t now = Simulator::Now().GetTimeStep();
    AddLock(k,
            now - WifiPhy::CalculatePhyPreambleAndHeaderDuration(txVector).GetTimeStep(),
            now + payload.GetTimeStep());
}

void
StackChannelMetricsProbe::RxDrop(uint32_t k,
                                 Ptr<const Packet> packet,
                                 WifiPhyRxfailureReason reason)
{
    State state = FAILED;
    switch (reason)
    {
    case TXING:
    case RXING:
    case BUSY_DECODING_PREAMBLE:
    case PREAMBLE_DETECTION_PACKET_SWITCH:
    case RECEPTION_ABORTED_BY_TX:
    case FRAME_CAPTURE_PACKET_SWITCH:
    case SLEEPING:
    case POWERED_OFF:
    case CHANNEL_SWITCHING:
        state = BUSY;
        break;
    default:
        break;
    }
    if (reason == L_SIG_FAILURE && m_lockTracking)
    {
        // Detected, header lost: the PHY stays locked on the frame to its end.
        const int64_t f = FindFrame(packet->GetUid());
        if (f >= 0)
        {
            const int64_t start = Simulator::Now().GetTimeStep() - m_headerNs;
            AddLock(k, start, start + m_frames[f].duration);
        }
    }
    SetState(k, packet->GetUid(), state);
}

void
StackChannelMetricsProbe::RxOk(uint32_t k, Ptr<const Packet> packet)
{
    SetState(k, packet->GetUid(), RECEIVED);
}

void
StackChannelMetricsProbe::RxError(uint32_t k, Ptr<const Packet> packet)
{
    SetState(k, packet->GetUid(), FAILED);
}

void
StackChannelMetricsProbe::StateChange(uint32_t k, Time start, Time duration, WifiPhyState state)
{
    if (state == WifiPhyState::CCA_BUSY || state == WifiPhyState::RX || state == WifiPhyState::TX)
    {
        m_metrics->NotifyBusy(m_nodes[k].id, start, start + duration);
    }
}

bool
StackChannelMetricsProbe::WasBusy(uint32_t k, int64_t t) const
{
    const Node& n = m_nodes[k];
    for (const Interval& i : n.tx)
    {
        if (i.start <= t && t < i.end)
        {
            return true;
        }
    }
    for (const Interval& i : n.lock)
    {
        if (i.start <= t && t < i.end)
        {
            return true;
        }
    }
    return false;
}

bool
StackChannelMetricsProbe::Interfered(uint32_t k, uint32_t f, int64_t a, int64_t d)
{
    const Node& n = m_nodes[k];
    const int64_t e = a + d;
    m_overlap.clear();
    // The other transmissions that may overlap the frame at k: on the air or reported, kept
    // while a frame on the air may overlap them.
    for (const std::vector<uint32_t>* list : {&m_recent, &m_active})
    {
        for (uint32_t g : *list)
        {
            Frame& other = m_frames[g];
            if (g == f || other.start >= e || other.start + other.duration + FINISH_MARGIN_NS <= a)
            {
                continue;
            }
            if (!other.sorted)
            {
                std::sort(other.signals.begin(), other.signals.end());
                other.sorted = true;
            }
            auto it = std::lower_bound(other.signals.begin(),
                                       other.signals.end(),
                                       std::make_pair(k, -1.0));
            if (it == other.signals.end() || it->first != k)
            {
                continue; // no signal of it at k
            }
            int64_t arrival;
            if (const Pending* p = FindReceiver(g, k))
            {
                arrival = p->arrival;
            }
            else
            {
                const double dist = DistanceTo(other.position, n.mobility);
                arrival =
                    other.start + static_cast<int64_t>(std::llround(dist / SPEED_OF_LIGHT * 1e9));
            }
            if (arrival < e && arrival + other.duration > a)
            {
                m_overlap.push_back({arrival, arrival + other.duration, it->second});
            }
        }
    }
    // The summed power is a step function that only rises at an arrival: its maximum over
    // [a, e) is at a or at an arrival inside.
    for (const Overlap& at : m_overlap)
    {
        const int64_t t = std::max(at.arrival, a);
        double sum = 0.0;
        for (const Overlap& o : m_overlap)
        {
            if (o.arrival <= t && t < o.end)
            {
                sum += o.powerW;
            }
        }
        if (sum > n.noiseW)
        {
            return true;
        }
    }
    return false;
}

void
StackChannelMetricsProbe::Report(uint32_t f)
{
    const Frame& frame = m_frames[f];
    const Time sent = TimeStep(frame.start);
    const uint32_t senderId = m_nodes[frame.sender].id;
    for (const Pending& p : frame.receivers)
    {
        ChannelMetrics::RxOutcome outcome;
        switch (p.state)
        {
        case RECEIVED:
            outcome = ChannelMetrics::RxOutcome::RECEIVED;
            break;
        case BUSY:
            outcome = ChannelMetrics::RxOutcome::RECEIVER_BUSY;
            break;
        case NONE:
            outcome = ChannelMetrics::RxOutcome::BELOW_SENSITIVITY;
            break;
        case SIGNAL:
            if (WasBusy(p.k, p.arrival))
            {
                outcome = ChannelMetrics::RxOutcome::RECEIVER_BUSY;
                break;
            }
            [[fallthrough]];
        case FAILED:
        default:
            outcome = Interfered(p.k, f, p.arrival, frame.duration)
                          ? ChannelMetrics::RxOutcome::COLLISION
                          : ChannelMetrics::RxOutcome::PROPAGATION;
            break;
        }
        m_metrics->NotifyOutcome(senderId,
                                 m_nodes[p.k].id,
                                 frame.uid,
                                 frame.isIntent,
                                 p.distance,
                                 outcome,
                                 sent);
    }
}

void
StackChannelMetricsProbe::FinalizeEnded(int64_t now, bool all)
{
    auto ended = [this, now](uint32_t f) {
        const Frame& frame = m_frames[f];
        return frame.start + frame.duration + FINISH_MARGIN_NS < now;
    };
    // Report first, with the lists as they are (Interfered reads them), then move.
    for (uint32_t f : m_active)
    {
        if (ended(f))
        {
            Report(f);
        }
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < m_active.size(); ++i)
    {
        const uint32_t f = m_active[i];
        if (all || ended(f))
        {
            if (static_cast<int64_t>(f) == m_current)
            {
                m_current = -1;
            }
            m_recent.push_back(f);
        }
        else
        {
            m_active[kept++] = f;
        }
    }
    m_active.resize(kept);
    // Reported frames are kept as interference while a frame on the air (or a later one) may
    // overlap them at a receiver.
    int64_t oldest = now;
    for (uint32_t f : m_active)
    {
        oldest = std::min(oldest, m_frames[f].start);
    }
    kept = 0;
    for (uint32_t f : m_recent)
    {
        const Frame& frame = m_frames[f];
        if (all || frame.start + frame.duration + FINISH_MARGIN_NS < oldest)
        {
            m_free.push_back(f);
        }
        else
        {
            m_recent[kept++] = f;
        }
    }
    m_recent.resize(kept);
}

void
StackChannelMetricsProbe::Finish()
{
    FinalizeEnded(Simulator::Now().GetTimeStep(), true);
}

} // namespace ns3
