/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-wifi-channel.h"

#include "highway-wifi-phy.h"
#include "periodic-propagation-delay-model.h"
#include "periodic-propagation-loss-model.h"

#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/mobility-model.h"
#include "ns3/net-device.h"
#include "ns3/node.h"
#include "ns3/phy-entity.h"
#include "ns3/pointer.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-ppdu.h"
#include "ns3/wifi-utils.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayWifiChannel");

NS_OBJECT_ENSURE_REGISTERED(HighwayWifiChannel);

TypeId
HighwayWifiChannel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::HighwayWifiChannel")
            .SetParent<Channel>()
            .SetGroupName("IntentSharing")
            .AddConstructor<HighwayWifiChannel>()
            .AddAttribute("PropagationLossModel",
                          "The periodic propagation loss of the channel (its RoadLength is the "
                          "period of the index)",
                          StringValue("ns3::PeriodicPropagationLossModel"),
                          MakePointerAccessor(&HighwayWifiChannel::SetPropagationLossModel,
                                              &HighwayWifiChannel::GetPropagationLossModel),
                          MakePointerChecker<PeriodicPropagationLossModel>())
            .AddAttribute("PropagationDelayModel",
                          "The propagation delay of the channel",
                          StringValue("ns3::PeriodicPropagationDelayModel"),
                          MakePointerAccessor(&HighwayWifiChannel::SetPropagationDelayModel),
                          MakePointerChecker<PropagationDelayModel>())
            .AddAttribute("InterferenceFloor",
                          "Signals whose receive power (after RxGain) is below this are not "
                          "delivered at all, neither as frames nor as interference [dBm]; "
                          "-1000 delivers everything the receiver's RxSensitivity lets through, "
                          "as YansWifiChannel does",
                          DoubleValue(-1000.0),
                          MakeDoubleAccessor(&HighwayWifiChannel::m_floor),
                          MakeDoubleChecker<double>())
            .AddAttribute("InterferenceOnlyThreshold",
                          "Signals whose receive power (after RxGain) is below this are only "
                          "added to the receiver's interference, without preamble detection; "
                          "at most the receivers' preamble detection threshold (ns-3's "
                          "ThresholdPreambleDetectionModel MinimumRssi, -82 dBm), below which "
                          "they could never be detected [dBm]; -1000: off, every signal goes "
                          "through WifiPhy::StartReceivePreamble as with YansWifiChannel",
                          DoubleValue(-1000.0),
                          MakeDoubleAccessor(&HighwayWifiChannel::m_interferenceOnly),
                          MakeDoubleChecker<double>())
            .AddAttribute("LazyInterference",
                          "Signals below InterferenceOnlyThreshold that overlap no other signal "
                          "at their receiver are delivered only if and when a later signal "
                          "overlaps them there (exact: such a signal changes nothing at a "
                          "receiver where nothing else is on the air); false delivers each at "
                          "once",
                          BooleanValue(true),
                          MakeBooleanAccessor(&HighwayWifiChannel::m_lazy),
                          MakeBooleanChecker())
            .AddAttribute("FadingMargin",
                          "When the loss has a random part, receivers whose deterministic power is "
                          "up to this much below their threshold are still evaluated [dB]",
                          DoubleValue(13.0),
                          MakeDoubleAccessor(&HighwayWifiChannel::m_fadingMargin),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("BucketWidth",
                          "Width of the index buckets along x [m]",
                          DoubleValue(100.0),
                          MakeDoubleAccessor(&HighwayWifiChannel::m_bucketWidth),
                          MakeDoubleChecker<double>(1.0))
            .AddAttribute("IndexMargin",
                          "Distance a node may move between index refreshes; added to the range "
                          "of every search [m]",
                          DoubleValue(50.0),
                          MakeDoubleAccessor(&HighwayWifiChannel::m_margin),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("MaxSpeed",
                          "Upper bound of any node's speed; the index is refreshed when a node at "
                          "this speed could have moved IndexMargin [m/s]",
                          DoubleValue(70.0),
                          MakeDoubleAccessor(&HighwayWifiChannel::m_maxSpeed),
                          MakeDoubleChecker<double>(0.001))
            .AddTraceSource("Signal",
                            "A signal scheduled for reception: receiving PHY, PPDU, receive power "
                            "before RxGain [dBm]",
                            MakeTraceSourceAccessor(&HighwayWifiChannel::m_signalTrace),
                            "ns3::HighwayWifiChannel::SignalTracedCallback");
    return tid;
}

HighwayWifiChannel::HighwayWifiChannel()
    : m_loneCcaWidth(0),
      m_bucketWidth(100.0),
      m_margin(50.0),
      m_maxSpeed(70.0),
      m_floor(-1000.0),
      m_interferenceOnly(-1000.0),
      m_fadingMargin(13.0),
      m_lazy(true),
      m_stale(true),
      m_minThresholdDbm(0.0),
      m_maxRxGain(0.0),
      m_maxZ(0.0),
      m_rangeTxPower(std::numeric_limits<double>::quiet_NaN()),
      m_rangeThreshold(std::numeric_limits<double>::quiet_NaN()),
      m_range(0.0),
      m_transmissions(0),
      m_candidatePairs(0),
      m_signals(0),
      m_interferenceSignals(0),
      m_deferredSignals(0),
      m_caughtUpSignals(0),
      m_refreshes(0)
{
    NS_LOG_FUNCTION(this);
}

HighwayWifiChannel::~HighwayWifiChannel()
{
    NS_LOG_FUNCTION(this);
}

void
HighwayWifiChannel::DoDispose()
{
    for (auto& mobility : m_mobility)
    {
        if (mobility)
        {
            mobility->TraceDisconnectWithoutContext(
                "CourseChange",
                MakeCallback(&HighwayWifiChannel::NotifyCourseChange, this));
        }
    }
    m_mobility.clear();
    m_phys.clear();
    m_index = PeriodicRoadIndex();
    m_onAir.clear();
    m_spare.clear();
    m_loss = nullptr;
    m_delay = nullptr;
    m_periodicDelay = nullptr;
    Channel::DoDispose();
}

std::size_t
HighwayWifiChannel::GetNDevices() const
{
    return m_phys.size();
}

Ptr<NetDevice>
HighwayWifiChannel::GetDevice(std::size_t i) const
{
    return m_phys[i]->GetDevice();
}

void
HighwayWifiChannel::Add(Ptr<HighwayWifiPhy> phy)
{
    NS_LOG_FUNCTION(this << phy);
    m_phys.push_back(phy);
    m_stale = true;
}

void
HighwayWifiChannel::SetPropagationLossModel(Ptr<PeriodicPropagationLossModel> loss)
{
    m_loss = loss;
    m_rangeTxPower = std::numeric_limits<double>::quiet_NaN();
    m_stale = true;
}

void
HighwayWifiChannel::SetPropagationDelayModel(Ptr<PropagationDelayModel> delay)
{
    m_delay = delay;
    m_periodicDelay = DynamicCast<PeriodicPropagationDelayModel>(delay);
}

Ptr<PeriodicPropagationLossModel>
HighwayWifiChannel::GetPropagationLossModel() const
{
    return m_loss;
}

int64_t
HighwayWifiChannel::AssignStreams(int64_t stream)
{
    return m_loss->AssignStreams(stream);
}

uint64_t
HighwayWifiChannel::GetTransmissions() const
{
    return m_transmissions;
}

uint64_t
HighwayWifiChannel::GetCandidates() const
{
    return m_candidatePairs;
}

uint64_t
HighwayWifiChannel::GetSignals() const
{
    return m_signals;
}

uint64_t
HighwayWifiChannel::GetInterferenceOnlySignals() const
{
    return m_interferenceSignals;
}

uint64_t
HighwayWifiChannel::GetDeferredSignals() const
{
    return m_deferredSignals;
}

uint64_t
HighwayWifiChannel::GetCaughtUpSignals() const
{
    return m_caughtUpSignals;
}

uint64_t
HighwayWifiChannel::GetRefreshes() const
{
    return m_refreshes;
}

void
HighwayWifiChannel::NotifyCourseChange(Ptr<const MobilityModel> mobility)
{
    m_stale = true;
}

void
HighwayWifiChannel::RefreshIfStale()
{
    // A node at MaxSpeed moves IndexMargin in IndexMargin / MaxSpeed: until then the x stored
    // at the last refresh is within the margin of the truth.
    if (m_stale || (Simulator::Now() - m_refreshed).GetSeconds() * m_maxSpeed > m_margin)
    {
        Refresh();
    }
}

void
HighwayWifiChannel::Refresh()
{
    NS_LOG_FUNCTION(this);
    NS_ABORT_MSG_IF(!m_loss, "HighwayWifiChannel: no PropagationLossModel");
    NS_ABORT_MSG_IF(!m_delay, "HighwayWifiChannel: no PropagationDelayModel");
    ++m_refreshes;
    std::size_t known = m_mobility.size();
    m_mobility.resize(m_phys.size());
    m_index.Reset(m_loss->GetRoadLength(), m_bucketWidth, m_phys.size());
    m_context.resize(m_phys.size());
    m_loneCcaWidth = 0; // recomputed at the next transmission
    m_minThresholdDbm = std::numeric_limits<double>::infinity();
    m_maxRxGain = -std::numeric_limits<double>::infinity();
    m_maxZ = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m_phys.size(); ++i)
    {
        Ptr<MobilityModel> mobility = m_phys[i]->GetMobility();
        NS_ABORT_MSG_IF(!mobility,
                        "HighwayWifiChannel: a PHY has no mobility model (install mobility on "
                        "the node before the first transmission)");
        if (i >= known || mobility != m_mobility[i])
        {
            if (i < known && m_mobility[i])
            {
                m_mobility[i]->TraceDisconnectWithoutContext(
                    "CourseChange",
                    MakeCallback(&HighwayWifiChannel::NotifyCourseChange, this));
            }
            mobility->TraceConnectWithoutContext(
                "CourseChange",
                MakeCallback(&HighwayWifiChannel::NotifyCourseChange, this));
            m_mobility[i] = mobility;
        }
        Vector position = mobility->GetPosition();
        double speed = mobility->GetVelocity().GetLength();
        NS_ABORT_MSG_IF(speed > m_maxSpeed,
                        "HighwayWifiChannel: a node moves at "
                            << speed << " m/s, above the MaxSpeed attribute (" << m_maxSpeed
                            << " m/s); raise MaxSpeed");
        Ptr<WifiNetDevice> device = m_phys[i]->GetDevice();
        m_context[i] = device && device->GetNode() ? device->GetNode()->GetId() : 0xffffffff;
        m_index.Place(static_cast<uint32_t>(i), position.x);
        m_minThresholdDbm =
            std::min(m_minThresholdDbm, m_phys[i]->GetRxSensitivity() - m_phys[i]->GetRxGain());
        m_maxRxGain = std::max(m_maxRxGain, m_phys[i]->GetRxGain());
        m_maxZ = std::max(m_maxZ, position.z);
    }
    // The thresholds or heights may have changed: the cached range is recomputed on demand.
    m_rangeTxPower = std::numeric_limits<double>::quiet_NaN();
    m_refreshed = Simulator::Now();
    m_stale = false;
}

void
HighwayWifiChannel::Send(Ptr<HighwayWifiPhy> sender, Ptr<const WifiPpdu> ppdu, double txPowerDbm)
{
    NS_LOG_FUNCTION(this << sender << ppdu << txPowerDbm);
    Ptr<MobilityModel> senderMobility = sender->GetMobility();
    NS_ASSERT(senderMobility);
    RefreshIfStale();
    ++m_transmissions;

    uint16_t txWidth = ppdu->GetTransmissionChannelWidth();
    double widthDb = RatioToDb(txWidth / 20.0);
    // The lowest receive power (before RxGain) that any receiver would keep.
    double threshold = std::max(m_minThresholdDbm + widthDb, m_floor - m_maxRxGain);
    if (m_loss->GetFading())
    {
        threshold -= m_fadingMargin;
    }
    if (txPowerDbm != m_rangeTxPower || threshold != m_rangeThreshold)
    {
        m_range = m_loss->GetRange(txPowerDbm, threshold, m_maxZ, m_maxZ);
        m_rangeTxPower = txPowerDbm;
        m_rangeThreshold = threshold;
    }
    Vector senderPosition = senderMobility->GetPosition();
    // YansWifiChannel visits the PHYs in the order they were added; equal-time events run in
    // the order they were scheduled, so the same (ascending) order gives the same simulation.
    m_index.Collect(m_index.Wrap(senderPosition.x), m_range + m_margin, m_candidates);

    // Asked once here rather than by every receiver.
    Ptr<Transmission> tx = Create<Transmission>();
    tx->ppdu = ppdu;
    tx->txVector = ppdu->GetTxVector();
    tx->duration = ppdu->GetTxDuration();

    // Lazy interference: what may still be on the air somewhere, and this one's signals.
    const Time now = Simulator::Now();
    const bool lazy = m_lazy && m_interferenceOnly > -1000.0;
    OnAir self;
    if (lazy)
    {
        ForgetEnded(now);
        UpdateLoneCca(txWidth);
        if (!m_spare.empty())
        {
            self.where = std::move(m_spare.back());
            m_spare.pop_back();
        }
        self.tx = tx;
        self.lastEnd = now;
    }

    uint16_t senderChannel = sender->GetChannelNumber();
    for (uint32_t i : m_candidates)
    {
        const Ptr<HighwayWifiPhy>& phy = m_phys[i];
        if (phy == sender)
        {
            continue;
        }
        // As YansWifiChannel: no inter-channel interference, no channel bonding.
        if (phy->GetChannelNumber() != senderChannel)
        {
            continue;
        }
        ++m_candidatePairs;
        const Ptr<MobilityModel>& receiverMobility = m_mobility[i];
        Time delay = m_periodicDelay ? m_periodicDelay->GetDelay(senderPosition,
                                                                 receiverMobility->GetPosition())
                                     : m_delay->GetDelay(senderMobility, receiverMobility);
        double rxPowerDbm = m_loss->CalcRxPower(txPowerDbm, senderMobility, receiverMobility);
        double rxGain = phy->GetRxGain();
        // YansWifiChannel::Receive's test, done here so that a signal it would discard is
        // never scheduled.
        if ((rxPowerDbm + rxGain) < phy->GetRxSensitivity() + widthDb)
        {
            continue;
        }
        if (rxPowerDbm + rxGain < m_floor)
        {
            continue;
        }
        ++m_signals;
        m_signalTrace(phy, ppdu, rxPowerDbm);
        const bool interferenceOnly = rxPowerDbm + rxGain < m_interferenceOnly;
        if (interferenceOnly)
        {
            ++m_interferenceSignals;
        }
        if (lazy)
        {
            const Time arrival = now + delay;
            const Time end = arrival + tx->duration;
            const bool overlap = CatchUp(i, arrival, end);
            const bool defer =
                interferenceOnly && !overlap && DbmToW(rxPowerDbm + rxGain) < m_loneCcaW[i];
            self.where.push_back({i, arrival, end, rxPowerDbm, defer, arrival, nullptr});
            self.lastEnd = std::max(self.lastEnd, end);
            if (defer)
            {
                ++m_deferredSignals;
                continue;
            }
        }
        if (interferenceOnly)
        {
            Simulator::ScheduleWithContext(m_context[i],
                                           delay,
                                           &HighwayWifiChannel::ReceiveInterference,
                                           phy,
                                           tx,
                                           rxPowerDbm,
                                           tx->duration);
            continue;
        }
        Simulator::ScheduleWithContext(m_context[i],
                                       delay,
                                       &HighwayWifiChannel::Receive,
                                       phy,
                                       tx,
                                       rxPowerDbm);
    }
    if (lazy)
    {
        m_onAir.push_back(std::move(self));
    }
}

void
HighwayWifiChannel::ForgetEnded(Time now)
{
    // Keep, in their order, the transmissions still on the air at some receiver; the storage
    // of the others is reused.
    std::size_t kept = 0;
    for (std::size_t k = 0; k < m_onAir.size(); ++k)
    {
        if (m_onAir[k].lastEnd > now)
        {
            if (kept != k)
            {
                std::swap(m_onAir[kept], m_onAir[k]);
            }
            ++kept;
        }
    }
    for (std::size_t k = kept; k < m_onAir.size(); ++k)
    {
        m_onAir[k].where.clear();
        m_spare.push_back(std::move(m_onAir[k].where));
    }
    m_onAir.resize(kept);
    m_cursor.assign(kept, 0);
}

void
HighwayWifiChannel::UpdateLoneCca(uint16_t txWidth)
{
    if (m_loneCcaWidth == txWidth)
    {
        return;
    }
    // The CCA threshold PhyEntity::GetCcaIndication applies to a PPDU it cannot detect
    // (OfdmPhy::GetCcaThreshold scales the CCA sensitivity below 20 MHz), in the same
    // arithmetic, so that the comparison in Send is the PHY's own.
    m_loneCcaW.resize(m_phys.size());
    for (std::size_t i = 0; i < m_phys.size(); ++i)
    {
        const Ptr<HighwayWifiPhy>& phy = m_phys[i];
        double dbm = phy->GetCcaSensitivityThreshold();
        if (txWidth < 20)
        {
            const uint16_t bw = std::min(txWidth, phy->GetChannelWidth());
            dbm = WToDbm(DbmToW(dbm) * (bw / 20.0));
        }
        m_loneCcaW[i] = DbmToW(dbm);
    }
    m_loneCcaWidth = txWidth;
}

bool
HighwayWifiChannel::CatchUp(uint32_t phy, Time arrival, Time end)
{
    bool overlap = false;
    const Time now = Simulator::Now();
    for (std::size_t k = 0; k < m_onAir.size(); ++k)
    {
        // The candidates come in ascending index order, and so do the signals of every
        // transmission on the air: one forward pass over each per transmission.
        std::vector<Presence>& where = m_onAir[k].where;
        std::size_t& c = m_cursor[k];
        while (c < where.size() && where[c].phy < phy)
        {
            ++c;
        }
        if (c == where.size() || where[c].phy != phy)
        {
            continue;
        }
        Presence& p = where[c];
        if (!(p.arrival < end && arrival < p.end))
        {
            continue;
        }
        overlap = true;
        // From the moment it starts to matter: the new signal's arrival, or its own if later
        // (never in the past). Scheduled before the new signal's reception, so at equal times
        // it comes first, as it would have.
        const Time start = std::max(p.arrival, arrival);
        if (p.deferred || start < p.from)
        {
            if (p.deferred)
            {
                p.deferred = false;
                ++m_caughtUpSignals;
            }
            else
            {
                // Caught up already, but from a later moment than this signal needs (it was
                // sent later and arrives earlier): that delivery has not happened yet.
                NS_ASSERT(p.from > now);
                p.delivery->revoked = true;
            }
            p.from = start;
            p.delivery = Create<Revocable>();
            Simulator::ScheduleWithContext(m_context[phy],
                                           start - now,
                                           &HighwayWifiChannel::ReceiveCaughtUp,
                                           m_phys[phy],
                                           m_onAir[k].tx,
                                           p.rxPowerDbm,
                                           p.end - start,
                                           p.delivery);
        }
    }
    return overlap;
}

void
HighwayWifiChannel::Receive(Ptr<HighwayWifiPhy> phy, Ptr<Transmission> tx, double rxPowerDbm)
{
    NS_LOG_FUNCTION(phy << tx->ppdu << rxPowerDbm);
    RxPowerWattPerChannelBand rxPowerW;
    rxPowerW.insert({std::make_pair(0, 0), DbmToW(rxPowerDbm + phy->GetRxGain())});
    phy->StartReceivePreamble(tx->ppdu, rxPowerW, tx->duration);
}

void
HighwayWifiChannel::ReceiveInterference(Ptr<HighwayWifiPhy> phy,
                                        Ptr<Transmission> tx,
                                        double rxPowerDbm,
                                        Time duration)
{
    NS_LOG_FUNCTION(phy << tx->ppdu << rxPowerDbm << duration);
    phy->ReceiveInterference(tx->ppdu,
                             tx->txVector,
                             duration,
                             DbmToW(rxPowerDbm + phy->GetRxGain()));
}

void
HighwayWifiChannel::ReceiveCaughtUp(Ptr<HighwayWifiPhy> phy,
                                    Ptr<Transmission> tx,
                                    double rxPowerDbm,
                                    Time duration,
                                    Ptr<Revocable> token)
{
    if (!token->revoked)
    {
        ReceiveInterference(phy, tx, rxPowerDbm, duration);
    }
}

} // namespace ns3
