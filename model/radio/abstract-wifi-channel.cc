/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "abstract-wifi-channel.h"

#include "abstract-wifi-net-device.h"
#include "log-normal-shadowing-loss-model.h"
#include "periodic-propagation-delay-model.h"
#include "periodic-propagation-loss-model.h"

#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/mobility-model.h"
#include "ns3/node.h"
#include "ns3/pointer.h"
#include "ns3/random-variable-stream.h"
#include "ns3/simulator.h"
#include "ns3/wifi-utils.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("AbstractWifiChannel");

NS_OBJECT_ENSURE_REGISTERED(AbstractWifiChannel);

TypeId
AbstractWifiChannel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::AbstractWifiChannel")
            .SetParent<Channel>()
            .SetGroupName("IntentSharing")
            .AddConstructor<AbstractWifiChannel>()
            .AddAttribute("EagerMargin",
                          "Signals weaker than this much below the lower of the preamble "
                          "detection threshold and the CCA threshold are evaluated only when "
                          "they overlap a frame or a detection, or signals already on the air "
                          "that they may tip over the CCA threshold (alone they can neither be "
                          "detected nor, fewer than four overlapping, hold the medium busy) [dB]",
                          DoubleValue(6.0),
                          MakeDoubleAccessor(&AbstractWifiChannel::m_eagerMarginDb),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("FadingMargin",
                          "When the loss has a random part, stations whose deterministic power "
                          "is up to this much below a threshold are still evaluated [dB]",
                          DoubleValue(13.0),
                          MakeDoubleAccessor(&AbstractWifiChannel::m_fadingMargin),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("TwoRayInWatts",
                          "With two-ray ground alone as the loss: each signal's power computed "
                          "in watts in one expression (TwoRayWatts, within 1e-12 of ns-3's dBm "
                          "path), instead of the model's dBm and a power of ten",
                          BooleanValue(true),
                          MakeBooleanAccessor(&AbstractWifiChannel::m_twoRayInWatts),
                          MakeBooleanChecker())
            .AddAttribute("OutcomeRange",
                          "Frames' fates are reported (Outcome trace) for stations up to this "
                          "distance from the sender [m]",
                          DoubleValue(1000.0),
                          MakeDoubleAccessor(&AbstractWifiChannel::m_outcomeRange),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("BucketWidth",
                          "Width of the spatial index buckets along x [m]",
                          DoubleValue(100.0),
                          MakeDoubleAccessor(&AbstractWifiChannel::m_bucketWidth),
                          MakeDoubleChecker<double>(1.0))
            .AddAttribute("IndexMargin",
                          "Distance a station may move between index refreshes [m]",
                          DoubleValue(50.0),
                          MakeDoubleAccessor(&AbstractWifiChannel::m_margin),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("MaxSpeed",
                          "Upper bound of any station's speed [m/s]",
                          DoubleValue(70.0),
                          MakeDoubleAccessor(&AbstractWifiChannel::m_maxSpeed),
                          MakeDoubleChecker<double>(0.001))
            .AddTraceSource("Outcome",
                            "The fate of a frame at a station within OutcomeRange: sender and "
                            "receiver node ids, payload, distance [m], Outcome, receive power "
                            "[W]",
                            MakeTraceSourceAccessor(&AbstractWifiChannel::m_outcomeTrace),
                            "ns3::AbstractWifiChannel::OutcomeTracedCallback")
            .AddTraceSource("Busy",
                            "A busy period of a station's medium (transmitting, or CCA busy): "
                            "node id, start, end",
                            MakeTraceSourceAccessor(&AbstractWifiChannel::m_busyTrace),
                            "ns3::AbstractWifiChannel::BusyTracedCallback");
    return tid;
}

AbstractWifiChannel::AbstractWifiChannel()
    : m_serial(0),
      m_stale(true),
      m_bucketWidth(100.0),
      m_margin(50.0),
      m_maxSpeed(70.0),
      m_eagerMarginDb(6.0),
      m_fadingMargin(13.0),
      m_outcomeRange(1000.0),
      m_maxZ(0.0),
      m_eagerRange(-1.0),
      m_fadingIsPerFrame(false),
      m_twoRayInWatts(true),
      m_useTwoRayWatts(false),
      m_sensitivityW(0.0),
      m_sensitivityRange(-1.0),
      m_eagerW(0.0),
      m_busyHorizon(MilliSeconds(20)),
      m_transmissions(0),
      m_evaluations(0),
      m_receptions(0)
{
    NS_LOG_FUNCTION(this);
    m_random = CreateObject<UniformRandomVariable>();
}

AbstractWifiChannel::~AbstractWifiChannel()
{
    NS_LOG_FUNCTION(this);
}

void
AbstractWifiChannel::DoDispose()
{
    m_stations.clear();
    for (auto& tx : m_recent)
    {
        tx->overlaps.clear(); // the pointers between overlapping transmissions
    }
    m_recent.clear();
    m_slotPool.clear();
    m_loss = nullptr;
    m_delay = nullptr;
    m_random = nullptr;
    m_p.errorModel = nullptr;
    Channel::DoDispose();
}

std::size_t
AbstractWifiChannel::GetNDevices() const
{
    return m_stations.size();
}

Ptr<NetDevice>
AbstractWifiChannel::GetDevice(std::size_t i) const
{
    return m_stations.at(i).device;
}

void
AbstractWifiChannel::SetParameters(const AbstractWifiParameters& parameters)
{
    m_p = parameters;
    m_eagerRange = -1.0;
    m_rateKnown = {false, false};
}

const AbstractWifiParameters&
AbstractWifiChannel::GetParameters() const
{
    return m_p;
}

void
AbstractWifiChannel::SetPropagationLossModel(Ptr<PeriodicPropagationLossModel> loss)
{
    m_loss = loss;
    m_eagerRange = -1.0;
    m_stale = true;
}

void
AbstractWifiChannel::SetPropagationDelayModel(Ptr<PeriodicPropagationDelayModel> delay)
{
    m_delay = delay;
}

uint32_t
AbstractWifiChannel::Add(Ptr<AbstractWifiNetDevice> device)
{
    Station st;
    st.device = device;
    m_stations.push_back(st);
    m_stale = true;
    return static_cast<uint32_t>(m_stations.size() - 1);
}

const MediumBusyIntervals&
AbstractWifiChannel::GetBusy(uint32_t station) const
{
    return m_stations[station].busy;
}

DcfBackoff::LastRx
AbstractWifiChannel::GetLastRx(uint32_t station) const
{
    return m_stations[station].lastRx;
}

int64_t
AbstractWifiChannel::AssignStreams(int64_t stream)
{
    m_random->SetStream(stream);
    return 1 + (m_loss ? m_loss->AssignStreams(stream + 1) : 0);
}

uint64_t
AbstractWifiChannel::GetTransmissions() const
{
    return m_transmissions;
}

uint64_t
AbstractWifiChannel::GetEvaluations() const
{
    return m_evaluations;
}

uint64_t
AbstractWifiChannel::GetReceptions() const
{
    return m_receptions;
}

void
AbstractWifiChannel::RefreshIfStale()
{
    const Time now = Simulator::Now();
    if (!m_stale && (now - m_refreshed).GetSeconds() * m_maxSpeed <= m_margin)
    {
        return;
    }
    NS_ABORT_MSG_IF(!m_loss, "AbstractWifiChannel: no PropagationLossModel");
    NS_ABORT_MSG_IF(!m_delay, "AbstractWifiChannel: no PropagationDelayModel");
    m_index.Reset(m_loss->GetRoadLength(), m_bucketWidth, m_stations.size());
    double maxZ = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m_stations.size(); ++i)
    {
        Station& st = m_stations[i];
        if (!st.mobility)
        {
            Ptr<Node> node = st.device->GetNode();
            NS_ABORT_MSG_IF(!node, "AbstractWifiChannel: a device has no node");
            st.mobility = node->GetObject<MobilityModel>();
            NS_ABORT_MSG_IF(!st.mobility,
                            "AbstractWifiChannel: node " << node->GetId()
                                                         << " has no mobility model");
            st.node = node->GetId();
            st.address = Mac48Address::ConvertFrom(st.device->GetAddress());
        }
        const Vector p = st.mobility->GetPosition();
        NS_ABORT_MSG_IF(st.mobility->GetVelocity().GetLength() > m_maxSpeed,
                        "AbstractWifiChannel: a node moves faster than MaxSpeed ("
                            << m_maxSpeed << " m/s); raise MaxSpeed");
        m_index.Place(static_cast<uint32_t>(i), p.x);
        maxZ = std::max(maxZ, p.z);
    }
    if (maxZ != m_maxZ)
    {
        m_eagerRange = -1.0;
    }
    m_maxZ = maxZ;
    m_refreshed = now;
    m_stale = false;
}

void
AbstractWifiChannel::Prune()
{
    // A transmission matters while some frame still on the air may overlap it at a station:
    // keep everything that ended less than the longest delay before the oldest live start.
    Time oldestLive = Simulator::Now();
    for (const auto& tx : m_recent)
    {
        if (!tx->ended)
        {
            oldestLive = std::min(oldestLive, tx->start);
        }
    }
    while (!m_recent.empty() && m_recent.front()->ended &&
           m_recent.front()->start + m_recent.front()->duration + m_maxDelay + m_maxDelay <
               oldestLive)
    {
        // Nothing reads the slots of a transmission out of m_recent: its buffer serves again.
        if (m_slotPool.size() < 64)
        {
            m_slotPool.push_back(std::move(m_recent.front()->slots));
        }
        m_recent.front()->overlaps.clear();
        m_recent.pop_front();
    }
}

int64_t
AbstractWifiChannel::FindEntry(const Transmission& tx, uint32_t station)
{
    if (station >= tx.slots.size())
    {
        return -1;
    }
    const Slot& slot = tx.slots[station];
    return (slot.serial == tx.serial && slot.entry >= 0) ? slot.entry : -1;
}

double
AbstractWifiChannel::PowerAt(Transmission& tx, uint32_t station, int64_t entry, Time& arrival)
{
    if (entry >= 0)
    {
        const Reception& r = tx.rx[entry];
        arrival = r.arrival;
        return r.fate == FATE_BELOW ? 0.0 : r.powerW;
    }
    if (station < tx.slots.size())
    {
        const Slot& slot = tx.slots[station];
        if (slot.serial == tx.serial && slot.entry == SLOT_LAZY)
        {
            arrival = slot.arrival;
            return slot.powerW;
        }
    }
    // A weak signal, needed now: its power and arrival, from where the station is now.
    const Station& st = m_stations[station];
    double powerW = 0.0;
    arrival = Time();
    if (!OutOfReach(tx, station) && station != tx.sender)
    {
        ++m_evaluations;
        const Vector pos = st.mobility->GetPosition();
        const Vector image =
            PeriodicPropagationLossModel::MinimumImage(tx.position, pos, m_index.GetLength());
        bool below;
        const double w = RxPowerW(m_stations[tx.sender],
                                  tx.position,
                                  st,
                                  pos,
                                  CalculateDistance(tx.position, image),
                                  below);
        if (!below)
        {
            powerW = w;
            arrival = tx.start + m_delay->GetDelay(tx.position, pos);
        }
    }
    if (station < tx.slots.size())
    {
        tx.slots[station] = {tx.serial, SLOT_LAZY, powerW, arrival};
    }
    return powerW;
}

bool
AbstractWifiChannel::OutOfReach(const Transmission& tx, uint32_t station) const
{
    return m_index.Distance(station, tx.x) > m_sensitivityRange + m_margin;
}

void
AbstractWifiChannel::CollectInterference(const Transmission& tx,
                                         uint32_t station,
                                         Time from,
                                         Time to,
                                         std::vector<Piece>& pieces)
{
    pieces.clear();
    if (!tx.overlapped)
    {
        return;
    }
    // Only the transmissions that overlap tx in time and space can reach a station of tx
    // during it (the overlap test at their starts is looser than the tests below), and they
    // are visited in the order of their starts, as the recent list holds them.
    for (const auto& other : tx.overlaps)
    {
        // A coarse test on the sender's clock first (delays are at most m_maxDelay).
        if (other->start > to + m_maxDelay || other->start + other->duration + m_maxDelay < from ||
            OutOfReach(*other, station))
        {
            continue;
        }
        Time arrival;
        const double powerW = PowerAt(*other, station, FindEntry(*other, station), arrival);
        if (powerW <= 0.0)
        {
            continue;
        }
        const Time s = std::max(arrival, from);
        const Time en = std::min(arrival + other->duration, to);
        if (en > s)
        {
            pieces.push_back({s, en, powerW});
        }
    }
}

double
AbstractWifiChannel::PowerOfPieces(const std::vector<Piece>& pieces, Time at)
{
    double sum = 0.0;
    for (const auto& p : pieces)
    {
        if (p.start <= at && at < p.end)
        {
            sum += p.powerW;
        }
    }
    return sum;
}

double
AbstractWifiChannel::SuccessRate(double signalW,
                                 Time from,
                                 Time to,
                                 const std::vector<Piece>& pieces,
                                 WifiMode mode,
                                 bool header) const
{
    // InterferenceHelper::CalculatePhyHeaderSectionPsr / CalculatePayloadPer: the product of
    // the chunk success rates over the pieces of constant SINR.
    // The two rates, asked of the mode once (WifiMode::GetDataRate goes through callbacks).
    const std::size_t k = header ? 1 : 0;
    if (!m_rateKnown[k] || !(m_rateModes[k] == mode))
    {
        m_rates[k] = header ? mode.GetDataRate(m_p.txVector.GetChannelWidth())
                            : mode.GetDataRate(m_p.txVector);
        m_rateModes[k] = mode;
        m_rateKnown[k] = true;
    }
    const uint64_t rate = m_rates[k];
    if (pieces.empty())
    {
        // The common case: nothing else on the air, one chunk.
        return ChunkSuccessRate(mode, signalW / m_p.noiseW, Bits(rate, to - from), header);
    }
    m_cuts.assign({from, to});
    for (const auto& p : pieces)
    {
        if (p.start > from && p.start < to)
        {
            m_cuts.push_back(p.start);
        }
        if (p.end > from && p.end < to)
        {
            m_cuts.push_back(p.end);
        }
    }
    std::sort(m_cuts.begin(), m_cuts.end());
    double psr = 1.0;
    for (std::size_t k = 0; k + 1 < m_cuts.size(); ++k)
    {
        const Time d = m_cuts[k + 1] - m_cuts[k];
        if (!d.IsStrictlyPositive())
        {
            continue;
        }
        const double snr = signalW / (m_p.noiseW + PowerOfPieces(pieces, m_cuts[k]));
        psr *= ChunkSuccessRate(mode, snr, Bits(rate, d), header);
    }
    return psr;
}

uint64_t
AbstractWifiChannel::Bits(uint64_t rate, Time duration)
{
    // InterferenceHelper: static_cast<uint64_t>(rate * duration.GetSeconds()). Where rate x
    // nanoseconds is not a multiple of 10^9 the exact quotient is at least 1e-9 from an integer
    // and, for chunks under 10 ms, the double product within 1e-10 of it: both truncate to the
    // integer quotient.
    const int64_t ns = duration.GetTimeStep();
    if (Time::GetResolution() == Time::NS && ns >= 0 && ns < 10000000 && rate < 10000000000)
    {
        const uint64_t q = rate * static_cast<uint64_t>(ns);
        if (q % 1000000000 != 0)
        {
            return q / 1000000000;
        }
    }
    return static_cast<uint64_t>(rate * duration.GetSeconds());
}

double
AbstractWifiChannel::ChunkSuccessRate(WifiMode mode, double snr, uint64_t nbits, bool header) const
{
    const WifiPpduField field = header ? WIFI_PPDU_FIELD_NON_HT_HEADER : WIFI_PPDU_FIELD_DATA;
    auto rate = [&](double x) {
        return m_p.errorModel->GetChunkSuccessRate(mode, m_p.txVector, x, nbits, 1, field);
    };
    std::vector<double>& certain = m_certain[header ? 1 : 0];
    if (nbits >= certain.size())
    {
        certain.resize(nbits + 1, std::numeric_limits<double>::quiet_NaN());
    }
    double& threshold = certain[nbits];
    if (std::isnan(threshold))
    {
        // The lowest SNR from which the model says 1 exactly (error models do not decrease with
        // the SNR): above it the call is skipped, with the same result.
        double lo = 1e-3;
        double hi = 1e6;
        if (rate(hi) != 1.0)
        {
            hi = std::numeric_limits<double>::infinity();
        }
        else
        {
            for (int k = 0; k < 60; ++k)
            {
                const double mid = std::sqrt(lo * hi);
                (rate(mid) == 1.0 ? hi : lo) = mid;
            }
        }
        threshold = hi;
    }
    return snr >= threshold ? 1.0 : rate(snr);
}

double
AbstractWifiChannel::RxPowerDbm(const Station& sender,
                                const Vector& senderPosition,
                                const Station& st,
                                const Vector& position,
                                double distance) const
{
    Ptr<PropagationLossModel> fading = m_loss->GetFading();
    if (fading && !m_fadingIsPerFrame)
    {
        // A random part that depends on the pair (correlated shadowing, Nakagami's m by
        // distance): the loss model's own path, minimum image and all.
        return m_loss->CalcRxPower(m_p.txPowerDbm, sender.mobility, st.mobility) + m_p.rxGainDb;
    }
    if (fading)
    {
        // Independent per-frame shadowing depends on nothing but its stream.
        return fading->CalcRxPower(m_loss->GetDeterministicRxPower(m_p.txPowerDbm,
                                                                   distance,
                                                                   senderPosition.z,
                                                                   position.z),
                                   sender.mobility,
                                   st.mobility) +
               m_p.rxGainDb;
    }
    return m_loss->GetDeterministicRxPower(m_p.txPowerDbm, distance, senderPosition.z, position.z) +
           m_p.rxGainDb;
}

double
AbstractWifiChannel::RxPowerW(const Station& sender,
                              const Vector& senderPosition,
                              const Station& st,
                              const Vector& position,
                              double distance,
                              bool& below) const
{
    if (m_useTwoRayWatts)
    {
        const double w = m_twoRay(distance, senderPosition.z, position.z);
        below = w < m_sensitivityW;
        return w;
    }
    const double dbm = RxPowerDbm(sender, senderPosition, st, position, distance);
    below = dbm < m_p.rxSensitivityDbm;
    return DbmToW(dbm);
}

AbstractWifiChannel::TwoRayWatts
AbstractWifiChannel::TwoRayWatts::From(Ptr<const TwoRayGroundPropagationLossModel> model,
                                       double txPowerDbm,
                                       double rxGainDb)
{
    DoubleValue frequency;
    DoubleValue systemLoss;
    DoubleValue minDistance;
    DoubleValue heightAboveZ;
    model->GetAttribute("Frequency", frequency);
    model->GetAttribute("SystemLoss", systemLoss);
    model->GetAttribute("MinDistance", minDistance);
    model->GetAttribute("HeightAboveZ", heightAboveZ);
    TwoRayWatts p;
    p.lambda = 299792458.0 / frequency.Get(); // as TwoRayGroundPropagationLossModel::SetFrequency
    p.systemLoss = systemLoss.Get();
    p.minDistance = minDistance.Get();
    p.heightAboveZ = heightAboveZ.Get();
    p.scaleW = DbmToW(txPowerDbm + rxGainDb);
    return p;
}

double
AbstractWifiChannel::TwoRayWatts::operator()(double distance, double txZ, double rxZ) const
{
    // GetDeterministicRxPower's query positions: (0, 0, txZ) and (distance, 0, rxZ).
    const double dz = rxZ - txZ;
    const double d = std::sqrt(distance * distance + dz * dz);
    if (d <= minDistance)
    {
        return scaleW;
    }
    const double ht = txZ + heightAboveZ;
    const double hr = rxZ + heightAboveZ;
    const double dCross = (4 * M_PI * ht * hr) / lambda;
    if (d <= dCross)
    {
        const double pd = M_PI * d;
        return scaleW * ((lambda * lambda) / (16 * pd * pd * systemLoss));
    }
    const double h2 = ht * hr;
    const double d2 = d * d;
    return scaleW * ((h2 * h2) / (d2 * d2 * systemLoss));
}

void
AbstractWifiChannel::AddBusy(Station& st, Time start, Time end)
{
    if (!st.busy.Add(start, end))
    {
        return;
    }
    st.changed = true;
    if (st.busy.Get().size() > 16)
    {
        // Old periods no longer set any backoff: settle the device's counter, report, forget.
        const Time before = Simulator::Now() - m_busyHorizon;
        if (st.busy.Get().front().end <= before)
        {
            st.device->SettleBackoff(before);
            for (const auto& i : st.busy.Get())
            {
                if (i.end > before)
                {
                    break;
                }
                m_busyTrace(st.node, i.start, i.end);
            }
            st.busy.Forget(before, Time(0));
        }
    }
}

void
AbstractWifiChannel::FlushBusy()
{
    for (auto& st : m_stations)
    {
        for (const auto& i : st.busy.Get())
        {
            m_busyTrace(st.node, i.start, i.end);
        }
        st.busy.Forget(Time::Max(), Time(0));
    }
}

void
AbstractWifiChannel::StartOwnTransmission(Station& st, Time now, Time duration)
{
    // WifiPhy::Send: the frame being received (or detected) is lost, detections cancelled.
    ResolvePending(st, now);
    if (st.lock)
    {
        const Reception& r = st.lock->rx[st.lockEntry];
        if (now >= r.arrival + st.lock->duration)
        {
            FinishLock(st);
        }
        else
        {
            if (st.header < 0 && now >= r.arrival + m_p.headerEnd)
            {
                ResolveHeader(st);
            }
            if (st.lock)
            {
                st.lock->rx[st.lockEntry].fate = FATE_BUSY;
                st.lock = nullptr;
            }
        }
    }
    for (auto& p : st.pending)
    {
        p.tx->rx[p.entry].fate = FATE_BUSY;
    }
    st.pending.clear();
    st.txStart = now;
    st.txEnd = now + duration;
    if (st.lastRx.end > now)
    {
        st.lastRx.end = now;
    }
    st.lastRx.ok = true;
    AddBusy(st, now, now + duration);
}

void
AbstractWifiChannel::Transmit(uint32_t station,
                              Ptr<const Packet> packet,
                              uint16_t protocol,
                              Time duration)
{
    NS_LOG_FUNCTION(this << station << packet << duration);
    const Time now = Simulator::Now();
    RefreshIfStale();
    ++m_transmissions;
    Station& sender = m_stations[station];
    if (m_eagerRange < 0.0)
    {
        Ptr<LogNormalShadowingLossModel> shadowing =
            DynamicCast<LogNormalShadowingLossModel>(m_loss->GetFading());
        DoubleValue decorrelation;
        if (shadowing)
        {
            shadowing->GetAttribute("DecorrelationDistance", decorrelation);
        }
        m_fadingIsPerFrame = shadowing && decorrelation.Get() <= 0.0 && !shadowing->GetNext();
        Ptr<TwoRayGroundPropagationLossModel> twoRay =
            DynamicCast<TwoRayGroundPropagationLossModel>(m_loss->GetDeterministic());
        m_useTwoRayWatts = m_twoRayInWatts && twoRay && !m_loss->GetFading();
        if (m_useTwoRayWatts)
        {
            m_twoRay = TwoRayWatts::From(twoRay, m_p.txPowerDbm, m_p.rxGainDb);
        }
        m_sensitivityW = DbmToW(m_p.rxSensitivityDbm);
        // Stations a signal can matter to without another one: detectable or CCA busy alone,
        // less a margin for sums of weak signals (and for fading, when the loss has a random part).
        const double eager = WToDbm(std::min(m_p.pdMinRssiW, m_p.ccaThresholdW)) - m_eagerMarginDb;
        m_eagerW = DbmToW(eager);
        const double fading = m_loss->GetFading() ? m_fadingMargin : 0.0;
        m_eagerRange =
            m_loss->GetRange(m_p.txPowerDbm, eager - m_p.rxGainDb - fading, m_maxZ, m_maxZ);
        m_sensitivityRange = m_loss->GetRange(m_p.txPowerDbm,
                                              m_p.rxSensitivityDbm - m_p.rxGainDb - fading,
                                              m_maxZ,
                                              m_maxZ);
        m_maxDelay =
            m_delay->GetDelay(Vector(0, 0, 0), Vector(m_sensitivityRange + m_margin, 0, 0)) +
            NanoSeconds(1);
    }
    const bool outcomes = !m_outcomeTrace.IsEmpty();
    const double reach = std::max(m_eagerRange, outcomes ? m_outcomeRange : 0.0) + m_margin;

    Ptr<Transmission> tx = Create<Transmission>();
    tx->serial = m_serial++;
    tx->sender = station;
    tx->position = sender.mobility->GetPosition();
    tx->start = now;
    tx->duration = duration;
    tx->packet = packet;
    tx->protocol = protocol;
    tx->x = m_index.Wrap(tx->position.x);
    Prune();
    if (!m_slotPool.empty())
    {
        tx->slots = std::move(m_slotPool.back());
        m_slotPool.pop_back();
    }
    if (tx->slots.size() < m_stations.size())
    {
        // Serial ~0 is never a transmission's: the new slots are invalid.
        tx->slots.resize(m_stations.size(), Slot{~static_cast<uint64_t>(0), -1, 0.0, Time()});
    }
    // Overlapping in time and near enough that some station has both (a reception entry, or a
    // signal within the sensitivity range, both found by the index's x): beyond that neither
    // can interfere with the other anywhere, and the flag only skips work that finds nothing.
    const double senderX = tx->x;
    const double interferenceReach = 2.0 * std::max(reach, m_sensitivityRange + m_margin) + 1.0;
    for (auto& other : m_recent)
    {
        if (other->start + other->duration + m_maxDelay + m_maxDelay > now)
        {
            if (PeriodicRoadIndex::RingDistance(other->x, senderX, m_index.GetLength()) <=
                interferenceReach)
            {
                other->overlapped = true;
                tx->overlapped = true;
                other->overlaps.push_back(tx);
                tx->overlaps.push_back(other);
            }
        }
    }
    m_recent.push_back(tx);
    StartOwnTransmission(sender, now, duration);
    if (sender.changed)
    {
        m_changed.push_back(station);
    }

    m_index.Collect(tx->x, reach, m_candidates);
    if (tx->overlapped)
    {
        AddTippable(*tx);
    }
    tx->rx.reserve(m_candidates.size());
    const double length = m_index.GetLength();
    for (uint32_t c : m_candidates)
    {
        if (c == station)
        {
            continue;
        }
        Station& st = m_stations[c];
        const Vector pos = st.mobility->GetPosition();
        double dx = std::abs(pos.x - tx->position.x);
        dx = std::min(std::fmod(dx, length), length - std::fmod(dx, length));
        const double dy = pos.y - tx->position.y;
        const double dz = pos.z - tx->position.z;
        const double distance = std::sqrt(dx * dx + dy * dy);
        ++m_evaluations;
        bool below;
        const double powerW = RxPowerW(sender,
                                       tx->position,
                                       st,
                                       pos,
                                       std::sqrt(distance * distance + dz * dz),
                                       below);
        Reception r;
        r.station = c;
        r.distance = distance;
        r.arrival = now + m_delay->GetDelay(tx->position, pos);
        if (below)
        {
            if (outcomes && distance <= m_outcomeRange)
            {
                r.fate = FATE_BELOW;
                r.powerW = powerW;
                tx->slots[c] = {tx->serial, static_cast<int64_t>(tx->rx.size()), 0.0, Time()};
                tx->rx.push_back(r);
            }
            else
            {
                tx->slots[c] = {tx->serial, SLOT_LAZY, 0.0, Time()};
            }
            continue;
        }
        r.fate = FATE_UNDETECTED;
        r.powerW = powerW;
        tx->slots[c] = {tx->serial, static_cast<int64_t>(tx->rx.size()), 0.0, Time()};
        tx->rx.push_back(r);
        Arrive(tx, static_cast<uint32_t>(tx->rx.size() - 1));
    }

    // The medium: busy where the summed power reaches the CCA threshold, from the end of the
    // detection window on.
    for (auto& r : tx->rx)
    {
        if (r.fate == FATE_BELOW)
        {
            continue;
        }
        Station& st = m_stations[r.station];
        const Time busyFrom = r.arrival + m_p.preambleDetectionDuration;
        const Time end = r.arrival + duration;
        if (r.powerW >= m_p.ccaThresholdW)
        {
            AddBusy(st, busyFrom, end);
        }
        else if (tx->overlapped)
        {
            CollectInterference(*tx, r.station, busyFrom, end, m_pieces);
            std::vector<Time> cuts;
            for (const auto& p : m_pieces)
            {
                cuts.push_back(p.start);
                cuts.push_back(p.end);
            }
            cuts.push_back(busyFrom);
            std::sort(cuts.begin(), cuts.end());
            for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
            {
                if (cuts[k + 1] > cuts[k] &&
                    r.powerW + PowerOfPieces(m_pieces, cuts[k]) >= m_p.ccaThresholdW)
                {
                    AddBusy(st, cuts[k], cuts[k + 1]);
                }
            }
        }
        if (st.changed)
        {
            m_changed.push_back(r.station);
        }
    }
    for (uint32_t s : m_changed)
    {
        m_stations[s].changed = false;
        if (s != station)
        {
            m_stations[s].device->NotifyMediumChanged();
        }
    }
    m_changed.clear();
    Simulator::Schedule(duration, &AbstractWifiChannel::EndTransmission, this, tx);
}

void
AbstractWifiChannel::AddTippable(const Transmission& tx)
{
    const std::size_t n = m_stations.size();
    if (m_mark.size() < n)
    {
        m_mark.resize(n, 0);
        m_tipW.resize(n, 0.0);
        m_tipEntries.resize(n, 0);
    }
    // The stations within reach (and the sender) are evaluated anyway.
    const uint64_t stamp = tx.serial + 1;
    for (uint32_t c : m_candidates)
    {
        m_mark[c] = stamp;
    }
    m_mark[tx.sender] = stamp;
    // What the overlapping transmissions with an entry put at each other station.
    m_tipped.clear();
    for (const auto& other : tx.overlaps)
    {
        for (const Reception& r : other->rx)
        {
            if (r.fate == FATE_BELOW || m_mark[r.station] == stamp)
            {
                continue;
            }
            if (m_tipEntries[r.station] == 0)
            {
                m_tipped.push_back(r.station);
            }
            m_tipW[r.station] += r.powerW;
            ++m_tipEntries[r.station];
        }
    }
    // At most the eager threshold from each signal without an entry, the new one included.
    const std::size_t within = m_candidates.size();
    const auto overlaps = static_cast<uint32_t>(tx.overlaps.size());
    for (uint32_t s : m_tipped)
    {
        const double bound = m_tipW[s] + (overlaps - m_tipEntries[s] + 1) * m_eagerW;
        if (bound >= m_p.ccaThresholdW && !OutOfReach(tx, s))
        {
            m_candidates.push_back(s);
        }
        m_tipW[s] = 0.0;
        m_tipEntries[s] = 0;
    }
    if (m_candidates.size() > within)
    {
        std::sort(m_candidates.begin() + within, m_candidates.end());
        std::inplace_merge(m_candidates.begin(), m_candidates.begin() + within, m_candidates.end());
    }
}

void
AbstractWifiChannel::Arrive(const Ptr<Transmission>& tx, uint32_t entry)
{
    Reception& r = tx->rx[entry];
    Station& st = m_stations[r.station];
    // A signal too weak to be detected only interferes; its loss is the receiver's being busy
    // if it arrives while the station transmits or is locked to a frame (as ns-3's PHY drops it,
    // TXING / RXING), else the signal's own weakness (FATE_UNDETECTED).
    const bool detectable = r.powerW >= m_p.pdMinRssiW;
    if (st.txStart <= r.arrival && r.arrival < st.txEnd)
    {
        r.fate = FATE_BUSY; // TXING
        return;
    }
    ResolvePending(st, r.arrival);
    if (st.lock)
    {
        const Reception& locked = st.lock->rx[st.lockEntry];
        if (r.arrival >= locked.arrival + st.lock->duration)
        {
            FinishLock(st); // ended at the station already (its end event is still to come)
        }
        else
        {
            if (st.header < 0 && r.arrival >= locked.arrival + m_p.headerEnd)
            {
                ResolveHeader(st);
            }
            if (st.lock)
            {
                r.fate = FATE_BUSY; // RXING / BUSY_DECODING_PREAMBLE
                return;
            }
        }
    }
    if (!detectable)
    {
        return;
    }
    r.fate = FATE_PENDING;
    auto pos =
        std::upper_bound(st.pending.begin(),
                         st.pending.end(),
                         r.arrival,
                         [](Time t, const Pending& p) { return t < p.tx->rx[p.entry].arrival; });
    st.pending.insert(pos, Pending{tx, entry});
}

void
AbstractWifiChannel::ResolvePending(Station& st, Time upTo)
{
    // PhyEntity::EndPreambleDetectionPeriod for each window that closed, in order.
    while (!st.pending.empty())
    {
        Pending first = st.pending.front();
        Reception& r = first.tx->rx[first.entry];
        const Time windowEnd = r.arrival + m_p.preambleDetectionDuration;
        if (windowEnd > upTo)
        {
            return;
        }
        // The strongest of the frames in detection at that instant.
        const Pending* best = &st.pending.front();
        for (const auto& p : st.pending)
        {
            const Reception& q = p.tx->rx[p.entry];
            if (q.arrival <= windowEnd && q.powerW > best->tx->rx[best->entry].powerW)
            {
                best = &p;
            }
        }
        if (best != &st.pending.front())
        {
            r.fate = FATE_BUSY; // BUSY_DECODING_PREAMBLE: a stronger frame is in detection
            st.pending.erase(st.pending.begin());
            continue;
        }
        CollectInterference(*first.tx, r.station, windowEnd, windowEnd + NanoSeconds(1), m_pieces);
        const double snr = r.powerW / (m_p.noiseW + PowerOfPieces(m_pieces, windowEnd));
        if (r.powerW >= m_p.pdMinRssiW && snr >= m_p.pdSnrThreshold)
        {
            r.fate = FATE_LOCKED;
            st.lock = first.tx;
            st.lockEntry = first.entry;
            st.header = -1;
            for (std::size_t k = 1; k < st.pending.size(); ++k)
            {
                st.pending[k].tx->rx[st.pending[k].entry].fate = FATE_BUSY;
            }
            st.pending.clear();
            return;
        }
        r.fate = FATE_FAILED; // PREAMBLE_DETECT_FAILURE
        st.pending.erase(st.pending.begin());
    }
}

void
AbstractWifiChannel::ResolveHeader(Station& st)
{
    Transmission& tx = *st.lock;
    Reception& r = tx.rx[st.lockEntry];
    const Time from = r.arrival + m_p.headerStart;
    const Time to = r.arrival + m_p.headerEnd;
    CollectInterference(tx, r.station, from, to, m_pieces);
    const double psr = SuccessRate(r.powerW, from, to, m_pieces, m_p.headerMode, true);
    // OfdmPhy::EndReceiveHeader: success if the draw exceeds the PER (a draw in (0, 1) always
    // does when the PER is 0).
    if (psr == 1.0 || m_random->GetValue() > 1.0 - psr)
    {
        st.header = 1;
        return;
    }
    st.header = 0;
    r.fate = FATE_FAILED; // L_SIG_FAILURE
    st.lock = nullptr;
}

void
AbstractWifiChannel::FinishLock(Station& st)
{
    if (st.header < 0)
    {
        ResolveHeader(st);
    }
    if (!st.lock)
    {
        return;
    }
    Ptr<Transmission> tx = st.lock;
    Reception& r = tx->rx[st.lockEntry];
    st.lock = nullptr;
    const Time from = r.arrival + m_p.headerEnd;
    const Time to = r.arrival + tx->duration;
    CollectInterference(*tx, r.station, from, to, m_pieces);
    const double psr = SuccessRate(r.powerW, from, to, m_pieces, m_p.txVector.GetMode(), false);
    const bool ok = psr == 1.0 || m_random->GetValue() > 1.0 - psr;
    st.lastRx.end = to;
    st.lastRx.ok = ok;
    st.changed = true;
    if (!ok)
    {
        r.fate = FATE_FAILED;
        return;
    }
    r.fate = FATE_RECEIVED;
    ++m_receptions;
    NS_ASSERT(to >= Simulator::Now());
    // Handed up at the frame's last bit at the receiver (the PHY's EndReceive), in the
    // receiver's context. The fate is decided earlier (at the sender's end, or when a later
    // frame reaches a receiver whose lock has already ended), never after that instant.
    Simulator::ScheduleWithContext(st.node,
                                   to - Simulator::Now(),
                                   &AbstractWifiNetDevice::Receive,
                                   st.device,
                                   tx->packet,
                                   tx->protocol,
                                   m_stations[tx->sender].address);
}

void
AbstractWifiChannel::EndTransmission(Ptr<Transmission> tx)
{
    NS_LOG_FUNCTION(this << tx->serial);
    const Time now = Simulator::Now();
    const bool outcomes = !m_outcomeTrace.IsEmpty();
    const uint32_t senderNode = m_stations[tx->sender].node;
    for (uint32_t e = 0; e < tx->rx.size(); ++e)
    {
        Reception& r = tx->rx[e];
        Station& st = m_stations[r.station];
        if (r.fate == FATE_PENDING)
        {
            ResolvePending(st, std::max(now, r.arrival + m_p.preambleDetectionDuration));
        }
        if (r.fate == FATE_LOCKED && st.lock == tx)
        {
            FinishLock(st);
            if (st.changed)
            {
                m_changed.push_back(r.station);
            }
        }
        if (!outcomes || r.distance > m_outcomeRange)
        {
            continue;
        }
        uint8_t outcome = PROPAGATION;
        switch (r.fate)
        {
        case FATE_RECEIVED:
            outcome = RECEIVED;
            break;
        case FATE_BELOW:
            outcome = BELOW_SENSITIVITY;
            break;
        case FATE_BUSY:
            outcome = RECEIVER_BUSY;
            break;
        default:
            // Lost by the PHY: a collision if other signals exceeded the noise during it.
            if (tx->overlapped)
            {
                CollectInterference(*tx, r.station, r.arrival, r.arrival + tx->duration, m_pieces);
                for (const auto& p : m_pieces)
                {
                    if (PowerOfPieces(m_pieces, p.start) > m_p.noiseW)
                    {
                        outcome = COLLISION;
                        break;
                    }
                }
            }
            break;
        }
        m_outcomeTrace(senderNode, st.node, tx->packet, r.distance, outcome, r.powerW);
    }
    tx->ended = true;
    for (uint32_t s : m_changed)
    {
        m_stations[s].changed = false;
        m_stations[s].device->NotifyMediumChanged();
    }
    m_changed.clear();
    m_stations[tx->sender].device->NotifyTxEnd();
}

} // namespace ns3
