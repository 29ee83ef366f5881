/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "channel-metrics.h"

#include "ns3/abort.h"
#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/string.h"
#include "ns3/uinteger.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("ChannelMetrics");

NS_OBJECT_ENSURE_REGISTERED(ChannelMetrics);

namespace
{

/// \return the band edges in text ("0,100,300") as numbers, or an empty vector if malformed
std::vector<double>
ParseEdges(const std::string& text)
{
    std::vector<double> edges;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
    {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v) ||
            (!edges.empty() && !(v > edges.back())) || v < 0.0)
        {
            return {};
        }
        edges.push_back(v);
    }
    return edges.size() >= 2 ? edges : std::vector<double>{};
}

/// \return the home slot of a receiver's key in a table of mask + 1 slots (splitmix64's finalizer)
std::size_t
ReceiverSlot(uint64_t key, std::size_t mask)
{
    key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
    key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<std::size_t>(key ^ (key >> 31)) & mask;
}

} // namespace

TypeId
ChannelMetrics::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::ChannelMetrics")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<ChannelMetrics>()
            .AddAttribute("BinWidth",
                          "Width of the distance bins of the delivery ratio and the loss causes "
                          "[m]",
                          DoubleValue(25.0),
                          MakeDoubleAccessor(&ChannelMetrics::m_binWidth),
                          MakeDoubleChecker<double>(1e-3))
            .AddAttribute("MaxDistance",
                          "Potential receivers are the nodes closer than this to the sender "
                          "when it starts sending [m]",
                          DoubleValue(1000.0),
                          MakeDoubleAccessor(&ChannelMetrics::m_maxDistance),
                          MakeDoubleChecker<double>(1e-3))
            .AddAttribute("IrtBands",
                          "Edges of the distance bands of the inter-reception time, ascending, "
                          "comma-separated [m]",
                          StringValue("0,100,300,500,1000"),
                          MakeStringAccessor(&ChannelMetrics::m_irtBands),
                          MakeStringChecker())
            .AddAttribute("CbrBins",
                          "Bins of the busy ratio histogram over [0, 1]",
                          UintegerValue(100),
                          MakeUintegerAccessor(&ChannelMetrics::m_cbrBins),
                          MakeUintegerChecker<uint32_t>(1, 10000))
            .AddAttribute("HistogramResolution",
                          "Relative bin width of the histograms behind the percentiles of the "
                          "inter-reception time and the access delay",
                          DoubleValue(0.002),
                          MakeDoubleAccessor(&ChannelMetrics::m_resolution),
                          MakeDoubleChecker<double>(1e-5, 1.0))
            .AddAttribute("IrtOfAllFrames",
                          "Inter-reception time of every frame (a broadcast benchmark without "
                          "MSCM), not only of Intents",
                          BooleanValue(false),
                          MakeBooleanAccessor(&ChannelMetrics::m_irtOfAllFrames),
                          MakeBooleanChecker());
    return tid;
}

ChannelMetrics::ChannelMetrics()
    : m_binWidth(25.0),
      m_maxDistance(1000.0),
      m_irtBands("0,100,300,500,1000"),
      m_cbrBins(20),
      m_resolution(0.002),
      m_irtOfAllFrames(false),
      m_prepared(false),
      m_start(Seconds(0)),
      m_end(Time::Max()),
      m_nodes(0),
      m_framesSent(0),
      m_intentsSent(0)
{
}

ChannelMetrics::~ChannelMetrics() = default;

const char*
ChannelMetrics::OutcomeName(RxOutcome outcome)
{
    switch (outcome)
    {
    case RxOutcome::RECEIVED:
        return "received";
    case RxOutcome::BELOW_SENSITIVITY:
        return "below_sensitivity";
    case RxOutcome::RECEIVER_BUSY:
        return "receiver_busy";
    case RxOutcome::PROPAGATION:
        return "propagation";
    case RxOutcome::COLLISION:
        return "collision";
    }
    return "unknown";
}

void
ChannelMetrics::Prepare()
{
    if (m_prepared)
    {
        return;
    }
    m_prepared = true;
    const auto bins = static_cast<std::size_t>(std::ceil(m_maxDistance / m_binWidth - 1e-9));
    m_potential.assign(bins, 0);
    m_outcomes.assign(bins, std::array<uint64_t, OUTCOME_COUNT>{});
    m_bandEdges = ParseEdges(m_irtBands);
    NS_ABORT_MSG_IF(m_bandEdges.empty(),
                    "ChannelMetrics: IrtBands '" << m_irtBands
                                                 << "' is not ascending non-negative edges");
    m_irt.assign(m_bandEdges.size() - 1, LogHistogram(1e-6, 1e4, m_resolution));
    m_accessDelay = LogHistogram(1e-7, 1e3, m_resolution);
}

void
ChannelMetrics::SetWindow(Time start, Time end)
{
    NS_ABORT_MSG_UNLESS(end > start, "ChannelMetrics: the window must end after it starts");
    m_start = start;
    m_end = end;
}

void
ChannelMetrics::SetNodeCount(uint32_t n)
{
    if (n > 0)
    {
        GrowNodes(n - 1);
    }
}

void
ChannelMetrics::GrowNodes(uint32_t node)
{
    if (node >= m_nodes)
    {
        m_nodes = node + 1;
        m_busy.resize(m_nodes, 0);
        m_busyUntil.resize(m_nodes, std::numeric_limits<int64_t>::min());
        m_queue.resize(m_nodes);
    }
}

bool
ChannelMetrics::InWindow(Time t) const
{
    return t >= m_start && t < m_end;
}

double
ChannelMetrics::WindowSeconds() const
{
    return m_end == Time::Max() ? 0.0 : (m_end - m_start).GetSeconds();
}

void
ChannelMetrics::NotifyEnqueue(uint32_t node, uint64_t frameId, Time t)
{
    GrowNodes(node);
    m_queue[node].emplace_back(frameId, t.GetTimeStep());
}

void
ChannelMetrics::NotifyTxStart(uint32_t node,
                              uint64_t frameId,
                              bool isIntent,
                              Time t,
                              Time /* duration */)
{
    Prepare();
    GrowNodes(node);
    std::deque<std::pair<uint64_t, int64_t>>& queue = m_queue[node];
    auto it = std::find_if(queue.begin(), queue.end(), [frameId](const auto& e) {
        return e.first == frameId;
    });
    const bool known = it != queue.end();
    const int64_t enqueued = known ? it->second : 0;
    if (known)
    {
        // FIFO: the frames enqueued before this one and still waiting were dropped.
        queue.erase(queue.begin(), it + 1);
    }
    if (!InWindow(t))
    {
        return;
    }
    ++m_framesSent;
    m_intentsSent += isIntent;
    if (known)
    {
        m_accessDelay.Add(Time(t.GetTimeStep() - enqueued).GetSeconds());
    }
}

void
ChannelMetrics::NotifyOutcome(uint32_t sender,
                              uint32_t receiver,
                              uint64_t /* frameId */,
                              bool isIntent,
                              double distance,
                              RxOutcome outcome,
                              Time t)
{
    Prepare();
    if (!(distance >= 0.0) || distance >= m_maxDistance)
    {
        return;
    }
    const bool in = InWindow(t);
    if (in)
    {
        const auto bin =
            std::min(static_cast<std::size_t>(distance / m_binWidth), m_potential.size() - 1);
        ++m_potential[bin];
        ++m_outcomes[bin][static_cast<std::size_t>(outcome)];
    }
    if (outcome != RxOutcome::RECEIVED || !(isIntent || m_irtOfAllFrames) || t >= m_end)
    {
        return;
    }
    const int64_t now = t.GetTimeStep();
    bool inserted = false;
    int64_t& last = LastReception(sender, receiver, now, inserted);
    if (!inserted)
    {
        const int64_t previous = last;
        last = now;
        if (in && distance >= m_bandEdges.front())
        {
            auto band = std::upper_bound(m_bandEdges.begin(), m_bandEdges.end(), distance);
            if (band != m_bandEdges.end())
            {
                m_irt[band - m_bandEdges.begin() - 1].Add(Time(now - previous).GetSeconds());
            }
        }
    }
}

int64_t&
ChannelMetrics::LastReception(uint32_t sender, uint32_t receiver, int64_t now, bool& inserted)
{
    if (sender >= m_lastReception.size())
    {
        m_lastReception.resize(static_cast<std::size_t>(sender) + 1);
    }
    ReceiverTable& table = m_lastReception[sender];
    const uint32_t key = receiver + 1; // 0: an empty slot
    if (2 * (table.n + 1) > table.slots.size())
    {
        // Kept at most half full: twice the slots, every receiver put again.
        std::vector<std::pair<uint32_t, int64_t>> old(
            std::max<std::size_t>(64, 2 * table.slots.size()),
            {0, 0});
        old.swap(table.slots);
        const std::size_t mask = table.slots.size() - 1;
        for (const auto& slot : old)
        {
            if (slot.first != 0)
            {
                std::size_t k = ReceiverSlot(slot.first, mask);
                while (table.slots[k].first != 0)
                {
                    k = (k + 1) & mask;
                }
                table.slots[k] = slot;
            }
        }
    }
    const std::size_t mask = table.slots.size() - 1;
    std::size_t k = ReceiverSlot(key, mask);
    while (true)
    {
        auto& slot = table.slots[k];
        if (slot.first == key)
        {
            inserted = false;
            return slot.second;
        }
        if (slot.first == 0)
        {
            slot = {key, now};
            ++table.n;
            inserted = true;
            return slot.second;
        }
        k = (k + 1) & mask;
    }
}

void
ChannelMetrics::NotifyBusy(uint32_t node, Time start, Time end)
{
    GrowNodes(node);
    int64_t s = std::max(start.GetTimeStep(), m_busyUntil[node]);
    const int64_t e = end.GetTimeStep();
    if (e <= s)
    {
        return;
    }
    m_busyUntil[node] = e;
    s = std::max(s, m_start.GetTimeStep());
    const int64_t clippedEnd = std::min(e, m_end.GetTimeStep());
    if (clippedEnd > s)
    {
        m_busy[node] += clippedEnd - s;
    }
}

uint32_t
ChannelMetrics::GetBinCount() const
{
    return static_cast<uint32_t>(std::ceil(m_maxDistance / m_binWidth - 1e-9));
}

double
ChannelMetrics::GetBinWidth() const
{
    return m_binWidth;
}

double
ChannelMetrics::GetMaxDistance() const
{
    return m_maxDistance;
}

uint64_t
ChannelMetrics::GetPotential(uint32_t bin) const
{
    return bin < m_potential.size() ? m_potential[bin] : 0;
}

uint64_t
ChannelMetrics::GetCount(uint32_t bin, RxOutcome outcome) const
{
    return bin < m_outcomes.size() ? m_outcomes[bin][static_cast<std::size_t>(outcome)] : 0;
}

double
ChannelMetrics::GetPdr(uint32_t bin) const
{
    const uint64_t n = GetPotential(bin);
    return n ? static_cast<double>(GetCount(bin, RxOutcome::RECEIVED)) / n
             : std::numeric_limits<double>::quiet_NaN();
}

double
ChannelMetrics::GetPdrAt(double distance) const
{
    if (!(distance >= 0.0) || distance >= m_maxDistance)
    {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return GetPdr(static_cast<uint32_t>(distance / m_binWidth));
}

uint64_t
ChannelMetrics::GetFramesSent() const
{
    return m_framesSent;
}

uint64_t
ChannelMetrics::GetIntentsSent() const
{
    return m_intentsSent;
}

uint32_t
ChannelMetrics::GetNodeCount() const
{
    return m_nodes;
}

double
ChannelMetrics::GetBusyRatio(uint32_t node) const
{
    const double w = WindowSeconds();
    if (node >= m_nodes || !(w > 0.0))
    {
        return 0.0;
    }
    return Time(m_busy[node]).GetSeconds() / w;
}

void
ChannelMetrics::SetStations(const std::vector<uint32_t>& nodes)
{
    m_stations = nodes;
    for (uint32_t n : nodes)
    {
        GrowNodes(n);
    }
}

uint32_t
ChannelMetrics::GetStationCount() const
{
    return m_stations.empty() ? m_nodes : static_cast<uint32_t>(m_stations.size());
}

std::vector<double>
ChannelMetrics::ReportedBusyRatios() const
{
    std::vector<double> r;
    if (m_stations.empty())
    {
        for (uint32_t i = 0; i < m_nodes; ++i)
        {
            r.push_back(GetBusyRatio(i));
        }
    }
    for (uint32_t n : m_stations)
    {
        r.push_back(GetBusyRatio(n));
    }
    return r;
}

double
ChannelMetrics::GetBusyRatioMean() const
{
    const std::vector<double> r = ReportedBusyRatios();
    if (r.empty())
    {
        return 0.0;
    }
    double sum = 0.0;
    for (double x : r)
    {
        sum += x;
    }
    return sum / r.size();
}

double
ChannelMetrics::GetBusyRatioPercentile(double q) const
{
    std::vector<double> r = ReportedBusyRatios();
    if (r.empty())
    {
        return 0.0;
    }
    std::sort(r.begin(), r.end());
    q = std::min(std::max(q, 0.0), 1.0);
    const auto rank = std::max<std::size_t>(
        1,
        static_cast<std::size_t>(std::ceil(q * static_cast<double>(r.size()) - 1e-9)));
    return r[rank - 1];
}

std::vector<uint64_t>
ChannelMetrics::GetBusyRatioHistogram() const
{
    std::vector<uint64_t> h(m_cbrBins, 0);
    for (double x : ReportedBusyRatios())
    {
        const auto b = static_cast<std::size_t>(x * m_cbrBins);
        ++h[std::min<std::size_t>(b, m_cbrBins - 1)];
    }
    return h;
}

const std::vector<double>&
ChannelMetrics::GetIrtBandEdges() const
{
    const_cast<ChannelMetrics*>(this)->Prepare();
    return m_bandEdges;
}

const LogHistogram&
ChannelMetrics::GetIrt(uint32_t band) const
{
    const_cast<ChannelMetrics*>(this)->Prepare();
    NS_ABORT_MSG_UNLESS(band < m_irt.size(), "ChannelMetrics: no band " << band);
    return m_irt[band];
}

const LogHistogram&
ChannelMetrics::GetAccessDelay() const
{
    const_cast<ChannelMetrics*>(this)->Prepare();
    return m_accessDelay;
}

std::vector<OutcomeDatabase::ChannelMetric>
ChannelMetrics::GetRows() const
{
    const_cast<ChannelMetrics*>(this)->Prepare();
    const double none = std::numeric_limits<double>::quiet_NaN();
    std::vector<OutcomeDatabase::ChannelMetric> rows;
    rows.push_back({"frames_sent", none, none, m_framesSent, static_cast<double>(m_framesSent)});
    rows.push_back({"intents_sent", none, none, m_intentsSent, static_cast<double>(m_intentsSent)});
    for (uint32_t b = 0; b < m_potential.size(); ++b)
    {
        const double lo = b * m_binWidth;
        const double hi = std::min((b + 1) * m_binWidth, m_maxDistance);
        const uint64_t n = m_potential[b];
        rows.push_back({"potential", lo, hi, n, static_cast<double>(n)});
        rows.push_back({"pdr", lo, hi, m_outcomes[b][0], GetPdr(b)});
        for (std::size_t o = 1; o < OUTCOME_COUNT; ++o)
        {
            const uint64_t k = m_outcomes[b][o];
            rows.push_back({OutcomeName(static_cast<RxOutcome>(o)),
                            lo,
                            hi,
                            k,
                            n ? static_cast<double>(k) / n : none});
        }
    }
    const uint64_t stations = GetStationCount();
    rows.push_back({"cbr_mean", none, none, stations, GetBusyRatioMean()});
    for (auto [name, q] : {std::pair<const char*, double>{"cbr_p5", 0.05},
                           std::pair<const char*, double>{"cbr_p50", 0.5},
                           std::pair<const char*, double>{"cbr_p95", 0.95}})
    {
        rows.push_back({name, none, none, stations, GetBusyRatioPercentile(q)});
    }
    const std::vector<uint64_t> h = GetBusyRatioHistogram();
    for (uint32_t b = 0; b < h.size(); ++b)
    {
        rows.push_back({"cbr_hist",
                        static_cast<double>(b) / m_cbrBins,
                        static_cast<double>(b + 1) / m_cbrBins,
                        h[b],
                        stations ? static_cast<double>(h[b]) / stations : none});
    }
    for (uint32_t k = 0; k < m_irt.size(); ++k)
    {
        const LogHistogram& irt = m_irt[k];
        const uint64_t n = irt.GetCount();
        for (auto [name, q] : {std::pair<const char*, double>{"irt_p50", 0.5},
                               std::pair<const char*, double>{"irt_p95", 0.95},
                               std::pair<const char*, double>{"irt_p99", 0.99}})
        {
            rows.push_back(
                {name, m_bandEdges[k], m_bandEdges[k + 1], n, n ? irt.GetPercentile(q) : none});
        }
    }
    const uint64_t n = m_accessDelay.GetCount();
    rows.push_back({"access_delay_mean", none, none, n, n ? m_accessDelay.GetMean() : none});
    for (auto [name, q] : {std::pair<const char*, double>{"access_delay_p50", 0.5},
                           std::pair<const char*, double>{"access_delay_p95", 0.95},
                           std::pair<const char*, double>{"access_delay_p99", 0.99}})
    {
        rows.push_back({name, none, none, n, n ? m_accessDelay.GetPercentile(q) : none});
    }
    return rows;
}

void
ChannelMetrics::PrintSummary(std::ostream& os, const std::string& radio) const
{
    const_cast<ChannelMetrics*>(this)->Prepare();
    const std::ios_base::fmtflags flags = os.flags();
    const std::streamsize precision = os.precision();
    os << std::fixed << std::setprecision(3) << "channel metrics (" << radio << ", frames sent "
       << m_framesSent << ", Intents " << m_intentsSent << "):\n  PDR";
    for (double d : {100.0, 300.0, 500.0})
    {
        const auto b = static_cast<uint32_t>(d / m_binWidth);
        os << std::setprecision(0) << " " << b * m_binWidth << "-" << (b + 1) * m_binWidth << " m "
           << std::setprecision(3) << GetPdrAt(d);
    }
    os << "\n  channel busy ratio mean " << GetBusyRatioMean() << " (p5 "
       << GetBusyRatioPercentile(0.05) << ", p50 " << GetBusyRatioPercentile(0.5) << ", p95 "
       << GetBusyRatioPercentile(0.95) << ", " << GetStationCount() << " nodes)\n"
       << std::setprecision(1) << "  MAC access delay [us] mean " << m_accessDelay.GetMean() * 1e6
       << ", p50 " << m_accessDelay.GetPercentile(0.5) * 1e6 << ", p95 "
       << m_accessDelay.GetPercentile(0.95) * 1e6 << " (" << m_accessDelay.GetCount()
       << " frames)\n"
       << std::setprecision(0) << "  inter-reception time p95 [ms]"
       << (m_irtOfAllFrames ? " (all frames)" : " (Intents)");
    for (uint32_t k = 0; k < m_irt.size(); ++k)
    {
        os << " " << m_bandEdges[k] << "-" << m_bandEdges[k + 1] << " m ";
        if (m_irt[k].GetCount())
        {
            os << std::setprecision(1) << m_irt[k].GetPercentile(0.95) * 1e3
               << std::setprecision(0);
        }
        else
        {
            os << "-";
        }
    }
    // Losses by cause over all bins, as shares of the potential receptions.
    std::array<uint64_t, OUTCOME_COUNT> all{};
    uint64_t potential = 0;
    for (std::size_t b = 0; b < m_potential.size(); ++b)
    {
        potential += m_potential[b];
        for (std::size_t o = 0; o < OUTCOME_COUNT; ++o)
        {
            all[o] += m_outcomes[b][o];
        }
    }
    os << "\n  within " << m_maxDistance << " m: " << potential << " potential receptions;"
       << std::setprecision(4);
    for (std::size_t o = 0; o < OUTCOME_COUNT; ++o)
    {
        os << " " << OutcomeName(static_cast<RxOutcome>(o)) << " "
           << (potential ? static_cast<double>(all[o]) / potential : 0.0);
    }
    os << "\n";
    os.flags(flags);
    os.precision(precision);
}

} // namespace ns3
