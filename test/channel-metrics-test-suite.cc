/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/boolean.h"
#include "ns3/channel-metrics.h"
#include "ns3/constant-position-mobility-model.h"
#include "ns3/double.h"
#include "ns3/highway-wifi-helper.h"
#include "ns3/log-histogram.h"
#include "ns3/mscm-codec.h"
#include "ns3/mscm-message.h"
#include "ns3/node-container.h"
#include "ns3/packet.h"
#include "ns3/simulator.h"
#include "ns3/stack-channel-metrics-probe.h"
#include "ns3/string.h"
#include "ns3/test.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-phy.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace ns3;

namespace
{

using Outcome = ChannelMetrics::RxOutcome;

/// \return a ChannelMetrics with the default attributes and the window [start, end) s
Ptr<ChannelMetrics>
MakeMetrics(double start, double end)
{
    Ptr<ChannelMetrics> m = CreateObject<ChannelMetrics>();
    m->SetWindow(Seconds(start), Seconds(end));
    return m;
}

/// \return the value of a row of GetRows (NaN if absent)
double
RowValue(const std::vector<OutcomeDatabase::ChannelMetric>& rows,
         const std::string& metric,
         double lower)
{
    for (const auto& r : rows)
    {
        if (r.metric == metric && (std::isnan(lower) ? std::isnan(r.lower) : r.lower == lower))
        {
            return r.value;
        }
    }
    return NAN;
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief LogHistogram: percentiles within half the resolution, exact mean, clamping.
 */
class LogHistogramTestCase : public TestCase
{
  public:
    LogHistogramTestCase()
        : TestCase("LogHistogram: nearest-rank percentiles within half the resolution")
    {
    }

  private:
    void DoRun() override
    {
        LogHistogram h(1e-6, 1e3, 0.002);
        for (int i = 1; i <= 1000; ++i)
        {
            h.Add(i * 1e-3); // 1 ms .. 1 s
        }
        NS_TEST_ASSERT_MSG_EQ(h.GetCount(), 1000, "count");
        NS_TEST_ASSERT_MSG_EQ_TOL(h.GetMean(), 0.5005, 1e-12, "mean is exact");
        for (double q : {0.01, 0.5, 0.95, 0.99})
        {
            const double exact = std::ceil(q * 1000) * 1e-3;
            NS_TEST_ASSERT_MSG_EQ_TOL(h.GetPercentile(q) / exact, 1.0, 0.001, "p" << q * 100);
        }
        NS_TEST_ASSERT_MSG_EQ(h.GetPercentile(0.0), 1e-3, "p0 is the smallest sample");
        NS_TEST_ASSERT_MSG_EQ(h.GetPercentile(1.0), 1.0, "p100 is the largest sample");
        LogHistogram one;
        one.Add(0.25);
        NS_TEST_ASSERT_MSG_EQ(one.GetPercentile(0.5), 0.25, "one sample: itself (clamped)");
        LogHistogram outside(1e-3, 1.0, 0.01);
        outside.Add(0.0);
        outside.Add(5.0);
        NS_TEST_ASSERT_MSG_EQ(outside.GetPercentile(0.5), 0.0, "underflow: the smallest");
        NS_TEST_ASSERT_MSG_EQ(outside.GetPercentile(1.0), 5.0, "overflow: the largest");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief ChannelMetrics: potential receptions and causes by 25 m bin, window on send time.
 */
class ChannelMetricsBinsTestCase : public TestCase
{
  public:
    ChannelMetricsBinsTestCase()
        : TestCase("ChannelMetrics: PDR and causes per 25 m bin, only frames sent in the window")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<ChannelMetrics> m = MakeMetrics(10.0, 20.0);
        NS_TEST_ASSERT_MSG_EQ(m->GetBinCount(), 40, "1000 m / 25 m");
        const Time t = Seconds(15);
        m->NotifyOutcome(0, 1, 1, false, 0.0, Outcome::RECEIVED, t);
        m->NotifyOutcome(0, 2, 1, false, 24.999, Outcome::COLLISION, t);
        m->NotifyOutcome(0, 3, 1, false, 25.0, Outcome::RECEIVED, t);
        m->NotifyOutcome(0, 4, 1, false, 30.0, Outcome::RECEIVER_BUSY, t);
        m->NotifyOutcome(0, 5, 1, false, 40.0, Outcome::PROPAGATION, t);
        m->NotifyOutcome(0, 6, 1, false, 49.0, Outcome::RECEIVED, t);
        m->NotifyOutcome(0, 7, 1, false, 999.9, Outcome::BELOW_SENSITIVITY, t);
        m->NotifyOutcome(0, 8, 1, false, 1000.0, Outcome::RECEIVED, t); // not potential
        // Outside the window (sent before the start, at the end): not counted.
        m->NotifyOutcome(0, 1, 2, false, 10.0, Outcome::COLLISION, Seconds(9.999));
        m->NotifyOutcome(0, 1, 3, false, 10.0, Outcome::COLLISION, Seconds(20.0));
        m->NotifyOutcome(0, 1, 4, false, 10.0, Outcome::RECEIVED, Seconds(10.0)); // counted

        NS_TEST_ASSERT_MSG_EQ(m->GetPotential(0), 3, "bin 0: 0, 24.999 and 10 m at t = 10 s");
        NS_TEST_ASSERT_MSG_EQ(m->GetCount(0, Outcome::RECEIVED), 2, "bin 0 received");
        NS_TEST_ASSERT_MSG_EQ(m->GetCount(0, Outcome::COLLISION), 1, "bin 0 collision");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetPdr(0), 2.0 / 3.0, 1e-12, "bin 0 PDR");
        NS_TEST_ASSERT_MSG_EQ(m->GetPotential(1), 4, "bin 1: 25, 30, 40, 49 m");
        NS_TEST_ASSERT_MSG_EQ(m->GetCount(1, Outcome::RECEIVER_BUSY), 1, "bin 1 busy");
        NS_TEST_ASSERT_MSG_EQ(m->GetCount(1, Outcome::PROPAGATION), 1, "bin 1 propagation");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetPdr(1), 0.5, 1e-12, "bin 1 PDR");
        NS_TEST_ASSERT_MSG_EQ(m->GetPotential(39), 1, "bin 39: 999.9 m");
        NS_TEST_ASSERT_MSG_EQ(m->GetCount(39, Outcome::BELOW_SENSITIVITY), 1, "bin 39 cause");
        NS_TEST_ASSERT_MSG_EQ(std::isnan(m->GetPdr(2)), true, "empty bin: no PDR");
        uint64_t all = 0;
        for (uint32_t b = 0; b < m->GetBinCount(); ++b)
        {
            all += m->GetPotential(b);
        }
        NS_TEST_ASSERT_MSG_EQ(all, 8, "1000 m and the frames outside the window not counted");

        const auto rows = m->GetRows();
        NS_TEST_ASSERT_MSG_EQ_TOL(RowValue(rows, "pdr", 25.0), 0.5, 1e-12, "pdr row");
        NS_TEST_ASSERT_MSG_EQ_TOL(RowValue(rows, "collision", 0.0),
                                  1.0 / 3.0,
                                  1e-12,
                                  "collision row: share of the potential receptions");
        NS_TEST_ASSERT_MSG_EQ(RowValue(rows, "potential", 975.0), 1.0, "potential row");

        // Other bins by attribute.
        Ptr<ChannelMetrics> wide = CreateObject<ChannelMetrics>();
        wide->SetAttribute("BinWidth", DoubleValue(100.0));
        wide->SetAttribute("MaxDistance", DoubleValue(250.0));
        NS_TEST_ASSERT_MSG_EQ(wide->GetBinCount(), 3, "ceil(250 / 100)");
        wide->NotifyOutcome(0, 1, 1, false, 249.0, Outcome::RECEIVED, Seconds(1));
        wide->NotifyOutcome(0, 1, 1, false, 250.0, Outcome::RECEIVED, Seconds(1));
        NS_TEST_ASSERT_MSG_EQ(wide->GetPotential(2), 1, "249 m in the last bin, 250 m out");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief ChannelMetrics: busy ratio per node (merging, clipping), its mean and percentiles.
 */
class ChannelMetricsBusyTestCase : public TestCase
{
  public:
    ChannelMetricsBusyTestCase()
        : TestCase("ChannelMetrics: busy ratio clipped to the window, overlaps merged")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<ChannelMetrics> m = MakeMetrics(10.0, 20.0);
        m->SetNodeCount(4); // node 3 is never busy
        // Node 0: 1 s in the window, the parts before 10 s and after 20 s clipped.
        m->NotifyBusy(0, Seconds(9.5), Seconds(10.5));
        m->NotifyBusy(0, Seconds(19.5), Seconds(21.0));
        // Node 1: overlapping intervals count once: [11, 13) u [12, 14) = 3 s.
        m->NotifyBusy(1, Seconds(11), Seconds(13));
        m->NotifyBusy(1, Seconds(12), Seconds(14));
        m->NotifyBusy(1, Seconds(12.5), Seconds(13.5)); // inside: nothing more
        // Node 2: the whole window.
        m->NotifyBusy(2, Seconds(0), Seconds(30));
        NS_TEST_ASSERT_MSG_EQ(m->GetNodeCount(), 4, "nodes");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatio(0), 0.1, 1e-12, "node 0");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatio(1), 0.3, 1e-12, "node 1");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatio(2), 1.0, 1e-12, "node 2");
        NS_TEST_ASSERT_MSG_EQ(m->GetBusyRatio(3), 0.0, "node 3");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatioMean(), 1.4 / 4, 1e-12, "mean");
        // Nearest rank over {0, 0.1, 0.3, 1}: p5 -> 1st, p50 -> 2nd, p95 -> 4th.
        NS_TEST_ASSERT_MSG_EQ(m->GetBusyRatioPercentile(0.05), 0.0, "p5");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatioPercentile(0.5), 0.1, 1e-12, "p50");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatioPercentile(0.95), 1.0, 1e-12, "p95");
        const std::vector<uint64_t> h = m->GetBusyRatioHistogram();
        NS_TEST_ASSERT_MSG_EQ(h.size(), 100, "100 bins of 0.01");
        NS_TEST_ASSERT_MSG_EQ(h[0], 1, "0 in [0, 0.01)");
        NS_TEST_ASSERT_MSG_EQ(h[10], 1, "0.1 in [0.1, 0.11)");
        NS_TEST_ASSERT_MSG_EQ(h[30], 1, "0.3 in [0.3, 0.31)");
        NS_TEST_ASSERT_MSG_EQ(h[99], 1, "1 in the last bin");

        // A mixed fleet: node 1 has no radio, the others are the stations.
        m->SetStations({0, 2, 3});
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatioMean(), 1.1 / 3, 1e-12, "mean of stations");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetBusyRatioPercentile(0.5), 0.1, 1e-12, "p50 of stations");
        const std::vector<uint64_t> hs = m->GetBusyRatioHistogram();
        NS_TEST_ASSERT_MSG_EQ(hs[30], 0, "node 1 left out");
        uint64_t cbrRows = 0;
        for (const OutcomeDatabase::ChannelMetric& r : m->GetRows())
        {
            if (r.metric == "cbr_mean")
            {
                cbrRows = r.count;
            }
        }
        NS_TEST_ASSERT_MSG_EQ(cbrRows, 3, "cbr_mean over the 3 stations");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief ChannelMetrics: inter-reception time of Intents per pair and band; access delay.
 */
class ChannelMetricsTimesTestCase : public TestCase
{
  public:
    ChannelMetricsTimesTestCase()
        : TestCase("ChannelMetrics: inter-reception time per pair and band, MAC access delay")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<ChannelMetrics> m = MakeMetrics(10.0, 20.0);
        // Pair (0, 1) at 50 m (band 0-100): Intents received at 9.9 (before the window: no
        // sample, but the previous reception of the next), 10.0, 10.1, 10.4 (10.2 lost,
        // 10.3 a non-Intent), 10.5.
        m->NotifyOutcome(0, 1, 1, true, 50, Outcome::RECEIVED, Seconds(9.9));
        m->NotifyOutcome(0, 1, 2, true, 50, Outcome::RECEIVED, Seconds(10.0));
        m->NotifyOutcome(0, 1, 3, true, 50, Outcome::RECEIVED, Seconds(10.1));
        m->NotifyOutcome(0, 1, 4, true, 50, Outcome::COLLISION, Seconds(10.2));
        m->NotifyOutcome(0, 1, 5, false, 50, Outcome::RECEIVED, Seconds(10.3));
        m->NotifyOutcome(0, 1, 6, true, 50, Outcome::RECEIVED, Seconds(10.4));
        m->NotifyOutcome(0, 1, 7, true, 50, Outcome::RECEIVED, Seconds(10.5));
        // Pair (1, 0) is another pair: its first reception gives no sample.
        m->NotifyOutcome(1, 0, 8, true, 50, Outcome::RECEIVED, Seconds(10.45));
        // Pair (2, 1) at 400 m (band 300-500): 1 s gaps.
        for (int i = 0; i < 4; ++i)
        {
            m->NotifyOutcome(2, 1, 10 + i, true, 400, Outcome::RECEIVED, Seconds(11 + i));
        }
        const std::vector<double>& edges = m->GetIrtBandEdges();
        NS_TEST_ASSERT_MSG_EQ(edges.size(), 5, "bands 0-100-300-500-1000");
        const LogHistogram& near = m->GetIrt(0);
        NS_TEST_ASSERT_MSG_EQ(near.GetCount(), 4, "samples 0.1, 0.1, 0.3, 0.1");
        NS_TEST_ASSERT_MSG_EQ_TOL(near.GetPercentile(0.5), 0.1, 0.1 * 0.001, "p50");
        NS_TEST_ASSERT_MSG_EQ_TOL(near.GetPercentile(0.95), 0.3, 0.3 * 0.001, "p95");
        NS_TEST_ASSERT_MSG_EQ_TOL(near.GetMean(), 0.15, 1e-9, "mean");
        NS_TEST_ASSERT_MSG_EQ(m->GetIrt(1).GetCount(), 0, "band 100-300 empty");
        NS_TEST_ASSERT_MSG_EQ(m->GetIrt(2).GetCount(), 3, "band 300-500: 3 gaps");
        NS_TEST_ASSERT_MSG_EQ_TOL(m->GetIrt(2).GetPercentile(0.99), 1.0, 0.001, "p99");

        // Every frame with IrtOfAllFrames: the non-Intent at 10.3 splits the 0.3 s gap.
        Ptr<ChannelMetrics> all = MakeMetrics(10.0, 20.0);
        all->SetAttribute("IrtOfAllFrames", BooleanValue(true));
        for (double t : {10.0, 10.1, 10.3, 10.4})
        {
            all->NotifyOutcome(0, 1, 1, false, 50, Outcome::RECEIVED, Seconds(t));
        }
        NS_TEST_ASSERT_MSG_EQ(all->GetIrt(0).GetCount(), 3, "all frames");
        NS_TEST_ASSERT_MSG_EQ_TOL(all->GetIrt(0).GetPercentile(1.0), 0.2, 1e-9, "max gap");

        // Access delay: enqueue -> first bit on the air, FIFO per node.
        m->NotifyEnqueue(0, 100, Seconds(12.0));
        m->NotifyEnqueue(0, 101, Seconds(12.0));
        m->NotifyEnqueue(0, 102, Seconds(12.0));
        m->NotifyTxStart(0, 100, true, Seconds(12.0) + MicroSeconds(110), MicroSeconds(300));
        // 101 was dropped from the queue: 102 goes next.
        m->NotifyTxStart(0, 102, false, Seconds(12.0) + MicroSeconds(500), MicroSeconds(300));
        m->NotifyTxStart(0, 101, false, Seconds(12.1), MicroSeconds(300)); // no longer queued
        m->NotifyEnqueue(1, 200, Seconds(9.0));
        m->NotifyTxStart(1, 200, false, Seconds(9.001), MicroSeconds(300)); // before the window
        m->NotifyEnqueue(1, 201, Seconds(19.0));
        m->NotifyTxStart(1, 201, true, Seconds(19.0) + MilliSeconds(2), MicroSeconds(300));
        const LogHistogram& delay = m->GetAccessDelay();
        NS_TEST_ASSERT_MSG_EQ(delay.GetCount(), 3, "110 us, 500 us, 2 ms");
        NS_TEST_ASSERT_MSG_EQ_TOL(delay.GetMean(), (110e-6 + 500e-6 + 2e-3) / 3, 1e-12, "mean");
        NS_TEST_ASSERT_MSG_EQ_TOL(delay.GetPercentile(0.5), 500e-6, 500e-6 * 0.001, "p50");
        NS_TEST_ASSERT_MSG_EQ_TOL(delay.GetPercentile(0.99), 2e-3, 2e-3 * 0.001, "p99");
        NS_TEST_ASSERT_MSG_EQ(m->GetFramesSent(), 4, "frames sent in the window");
        NS_TEST_ASSERT_MSG_EQ(m->GetIntentsSent(), 2, "Intents sent in the window");
    }
};

namespace
{

/// One frame a scene sends.
struct Send
{
    uint32_t node;  //!< sender
    double time;    //!< when [s]
    uint32_t bytes; //!< payload
    bool intent;    //!< an MSCM Intent-looking payload
};

/**
 * \brief Runs a scene: nodes on a line (x positions), frames sent, the probe attached.
 * \param kind "stock" or "highway"
 * \param xs node x positions [m]
 * \param sends the frames
 * \param rxSensitivity RxSensitivity [dBm]
 * \param duration simulated time [s]
 * \return the metrics
 */
Ptr<ChannelMetrics>
RunScene(const std::string& kind,
         const std::vector<double>& xs,
         const std::vector<Send>& sends,
         double rxSensitivity = -101.0,
         double duration = 3.0)
{
    NodeContainer nodes;
    nodes.Create(xs.size());
    for (uint32_t i = 0; i < xs.size(); ++i)
    {
        Ptr<ConstantPositionMobilityModel> m = CreateObject<ConstantPositionMobilityModel>();
        m->SetPosition(Vector(xs[i], 0.0, 0.0));
        nodes.Get(i)->AggregateObject(m);
    }
    HighwayWifiHelper wifi;
    wifi.SetChannelKind(kind);
    wifi.SetRoadLength(5000.0);
    wifi.SetRxSensitivity(rxSensitivity);
    NetDeviceContainer devices = wifi.Install(nodes);
    wifi.AssignStreams(devices, 100);
    Ptr<ChannelMetrics> metrics = MakeMetrics(0.5, duration);
    Ptr<StackChannelMetricsProbe> probe = CreateObject<StackChannelMetricsProbe>();
    probe->Attach(metrics, devices, wifi.GetPropagationLoss());
    for (const Send& s : sends)
    {
        std::vector<uint8_t> payload(s.bytes, 0);
        if (s.intent)
        {
            payload[0] = MscmCodec::VERSION;
            payload[1] = MscmMessage::INTENT;
        }
        Ptr<NetDevice> device = devices.Get(s.node);
        Simulator::Schedule(Seconds(s.time), [device, payload]() {
            device->Send(Create<Packet>(payload.data(), payload.size()),
                         device->GetBroadcast(),
                         0x88b5);
        });
    }
    Simulator::Stop(Seconds(duration));
    Simulator::Run();
    probe->Finish();
    Simulator::Destroy();
    return metrics;
}

/// \return the count of an outcome over all bins
uint64_t
Total(Ptr<ChannelMetrics> m, Outcome o)
{
    uint64_t n = 0;
    for (uint32_t b = 0; b < m->GetBinCount(); ++b)
    {
        n += m->GetCount(b, o);
    }
    return n;
}

/// \return the count of an outcome in the bin of a distance
uint64_t
At(Ptr<ChannelMetrics> m, double distance, Outcome o)
{
    return m->GetCount(static_cast<uint32_t>(distance / m->GetBinWidth()), o);
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief The stack probe on small scenes, for the stock and the highway radio: received in
 * range, failed detection without interference, below sensitivity, a receiver locked on
 * another frame, a colliding frame, a receiver that is transmitting; Intents' inter-reception
 * time, busy time and access delay.
 */
class StackProbeTestCase : public TestCase
{
  public:
    /// \param kind "stock" or "highway"
    explicit StackProbeTestCase(const std::string& kind)
        : TestCase("StackChannelMetricsProbe on the " + kind +
                   " radio: received, propagation, below sensitivity, receiver locked or "
                   "transmitting, collision"),
          m_kind(kind)
    {
    }

  private:
    void DoRun() override
    {
        // 1. In range (100 m: -65 dBm) and beyond the preamble detection range (900 m:
        // -88 dBm, above RxSensitivity, below the -82 dBm detection threshold), five Intents
        // from node 0 at 100 ms intervals.
        std::vector<Send> sends;
        for (int i = 0; i < 5; ++i)
        {
            sends.push_back({0, 1.0 + 0.1 * i, 100, true});
        }
        Ptr<ChannelMetrics> m = RunScene(m_kind, {0.0, 100.0, 900.0}, sends);
        NS_TEST_ASSERT_MSG_EQ(m->GetFramesSent(), 5, "frames sent");
        NS_TEST_ASSERT_MSG_EQ(m->GetIntentsSent(), 5, "Intents recognised by the payload");
        NS_TEST_ASSERT_MSG_EQ(At(m, 100, Outcome::RECEIVED), 5, "100 m: received");
        NS_TEST_ASSERT_MSG_EQ(At(m, 900, Outcome::PROPAGATION), 5, "900 m: not detected");
        NS_TEST_ASSERT_MSG_EQ(Total(m, Outcome::RECEIVED) + Total(m, Outcome::PROPAGATION),
                              10,
                              "nothing else");
        const LogHistogram& irt = m->GetIrt(1); // 100-300 m
        NS_TEST_ASSERT_MSG_EQ(irt.GetCount(), 4, "4 gaps at 100 m");
        // Send times differ by the backoff drawn per frame (a few 13 us slots).
        NS_TEST_ASSERT_MSG_EQ_TOL(irt.GetPercentile(0.5), 0.1, 0.001, "IRT p50");
        const LogHistogram& delay = m->GetAccessDelay();
        NS_TEST_ASSERT_MSG_EQ(delay.GetCount(), 5, "access delays");
        // On an idle medium (non-QoS OCB, DCF): at least DIFS (SIFS 32 us + 2 slots of 13 us),
        // at most DIFS + CWmin (15) slots.
        NS_TEST_ASSERT_MSG_GT_OR_EQ(delay.GetPercentile(0.0), 58e-6 - 1e-12, "at least DIFS");
        NS_TEST_ASSERT_MSG_LT_OR_EQ(delay.GetPercentile(1.0), 58e-6 + 15 * 13e-6, "at most");
        // Busy: node 0 five transmissions, node 1 five receptions of the same duration.
        const double window = 3.0 - 0.5;
        NS_TEST_ASSERT_MSG_GT(m->GetBusyRatio(0), 0.0, "the sender is busy");
        // ns-3 holds the receiver busy from the end of the 4 us preamble detection window (CCA
        // busy, then RX) to the frame's end.
        NS_TEST_ASSERT_MSG_EQ_TOL(
            m->GetBusyRatio(1) * window,
            m->GetBusyRatio(0) * window - 5 * 4e-6,
            1e-9,
            "receiver busy as long as the sender's TX but the 4 us detection");
        NS_TEST_ASSERT_MSG_EQ(m->GetBusyRatio(2), 0.0, "900 m: -88 dBm holds no CCA busy");

        // 2. Below sensitivity: RxSensitivity -80 dBm (-83 dBm on 10 MHz) stops 900 m.
        m = RunScene(m_kind, {0.0, 100.0, 900.0}, {{0, 1.0, 100, false}}, -80.0);
        NS_TEST_ASSERT_MSG_EQ(At(m, 100, Outcome::RECEIVED), 1, "100 m: received");
        NS_TEST_ASSERT_MSG_EQ(At(m, 900, Outcome::BELOW_SENSITIVITY), 1, "900 m: never at the PHY");

        // 3. Hidden terminals at a receiver in the middle: A (0 m) sends a long frame, B
        // (1200 m, -93 dBm at A: it senses the medium idle) sends 200 us later; at R (600 m,
        // -81 dBm from each) B's frame arrives while R is locked on A's (RXING), and A's frame
        // fails under B's (COLLISION).
        m = RunScene(m_kind,
                     {0.0, 600.0, 1200.0},
                     {{0, 1.0, 1000, false}, {2, 1.0002, 100, false}});
        NS_TEST_ASSERT_MSG_EQ(m->GetPotential(600 / 25), 2, "A->R and B->R (A-B beyond 1 km)");
        NS_TEST_ASSERT_MSG_EQ(At(m, 600, Outcome::RECEIVER_BUSY), 1, "B->R: R locked on A");
        NS_TEST_ASSERT_MSG_EQ(At(m, 600, Outcome::COLLISION), 1, "A->R: B's frame on top");

        // 4. A receiver that is transmitting: R (0 m) sends a long frame, A (900 m, senses
        // -88 dBm: idle) sends during it; A's frame at R: RECEIVER_BUSY (stock: TXING; highway:
        // the interference-only path, R transmitting); R's frame at A was not detectable
        // (-88 dBm) and nothing else was on the air at A before: PROPAGATION.
        m = RunScene(m_kind, {0.0, 900.0}, {{0, 1.0, 1000, false}, {1, 1.0002, 100, false}});
        NS_TEST_ASSERT_MSG_EQ(At(m, 900, Outcome::RECEIVER_BUSY), 1, "A->R: R transmitting");
        NS_TEST_ASSERT_MSG_EQ(At(m, 900, Outcome::PROPAGATION), 1, "R->A: not detectable");

        // 5. The collision test's threshold, the receiver's noise (-96.98 dBm on 10 MHz with
        // a 7 dB noise figure): A (900 m from R, -88 dBm, not detectable) sends; B, beyond
        // 1 km of R and out of A's reach (below RxSensitivity there), sends during it. At
        // 1683 m B's signal at R is -99.0 dBm, below the noise: PROPAGATION; at 1400 m it is
        // -95.8 dBm: COLLISION.
        m = RunScene(m_kind,
                     {0.0, 900.0, 5000.0 - 1683.0},
                     {{1, 1.0, 1000, false}, {2, 1.0002, 100, false}});
        NS_TEST_ASSERT_MSG_EQ(m->GetPotential(900 / 25), 1, "A->R only");
        NS_TEST_ASSERT_MSG_EQ(At(m, 900, Outcome::PROPAGATION), 1, "-99 dBm: below the noise");
        m = RunScene(m_kind,
                     {0.0, 900.0, 5000.0 - 1400.0},
                     {{1, 1.0, 1000, false}, {2, 1.0002, 100, false}});
        NS_TEST_ASSERT_MSG_EQ(At(m, 900, Outcome::COLLISION), 1, "-95.8 dBm: above the noise");
    }

    std::string m_kind; //!< radio
};

/**
 * \ingroup intent-sharing-tests
 * \brief The channel metrics test suite.
 */
class ChannelMetricsTestSuite : public TestSuite
{
  public:
    ChannelMetricsTestSuite()
        : TestSuite("intent-sharing-channel-metrics", UNIT)
    {
        AddTestCase(new LogHistogramTestCase, TestCase::QUICK);
        AddTestCase(new ChannelMetricsBinsTestCase, TestCase::QUICK);
        AddTestCase(new ChannelMetricsBusyTestCase, TestCase::QUICK);
        AddTestCase(new ChannelMetricsTimesTestCase, TestCase::QUICK);
        AddTestCase(new StackProbeTestCase("stock"), TestCase::QUICK);
        AddTestCase(new StackProbeTestCase("highway"), TestCase::QUICK);
    }
};

static ChannelMetricsTestSuite g_channelMetricsTestSuite; //!< Static variable for registration
