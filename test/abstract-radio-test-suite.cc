/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/abstract-wifi-channel.h"
#include "ns3/abstract-wifi-net-device.h"
#include "ns3/config.h"
#include "ns3/constant-position-mobility-model.h"
#include "ns3/dcf-backoff.h"
#include "ns3/double.h"
#include "ns3/highway-wifi-helper.h"
#include "ns3/medium-busy-intervals.h"
#include "ns3/node-container.h"
#include "ns3/node.h"
#include "ns3/packet.h"
#include "ns3/periodic-propagation-delay-model.h"
#include "ns3/propagation-loss-model.h"
#include "ns3/random-variable-stream.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/test.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-phy.h"
#include "ns3/wifi-psdu.h"
#include "ns3/wifi-tx-vector.h"
#include "ns3/wifi-utils.h"

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace ns3;

namespace
{

/// Ethertype of the test frames.
const uint16_t PROTOCOL = 0x88b5;

/// ns-3.37's 802.11p timing on 10 MHz (what the reference stack must yield).
DcfBackoff::Timing
Timing80211p()
{
    DcfBackoff::Timing t;
    t.slot = MicroSeconds(13);
    t.sifs = MicroSeconds(32);
    t.eifsNoDifs = MicroSeconds(32) + MicroSeconds(88);
    t.aifsn = 2;
    return t;
}

/**
 * \ingroup intent-sharing-tests
 * \brief MediumBusyIntervals keeps a union of disjoint intervals.
 */
class BusyIntervalsTestCase : public TestCase
{
  public:
    BusyIntervalsTestCase()
        : TestCase("busy intervals: union, order, busy time")
    {
    }

  private:
    void DoRun() override
    {
        MediumBusyIntervals b;
        NS_TEST_ASSERT_MSG_EQ(b.Add(MicroSeconds(10), MicroSeconds(20)), true, "first");
        NS_TEST_ASSERT_MSG_EQ(b.Add(MicroSeconds(15), MicroSeconds(18)), false, "inside");
        NS_TEST_ASSERT_MSG_EQ(b.Add(MicroSeconds(40), MicroSeconds(50)), true, "after");
        NS_TEST_ASSERT_MSG_EQ(b.Add(MicroSeconds(25), MicroSeconds(30)), true, "between");
        NS_TEST_ASSERT_MSG_EQ(b.Get().size(), 3u, "three disjoint");
        NS_TEST_ASSERT_MSG_EQ(b.Add(MicroSeconds(19), MicroSeconds(41)), true, "bridges all");
        NS_TEST_ASSERT_MSG_EQ(b.Get().size(), 1u, "merged");
        NS_TEST_ASSERT_MSG_EQ(b.Get()[0].start, MicroSeconds(10), "start");
        NS_TEST_ASSERT_MSG_EQ(b.Get()[0].end, MicroSeconds(50), "end");
        NS_TEST_ASSERT_MSG_EQ(b.IsBusy(MicroSeconds(10)), true, "start is busy");
        NS_TEST_ASSERT_MSG_EQ(b.IsBusy(MicroSeconds(50)), false, "end is idle");
        b.Add(MicroSeconds(60), MicroSeconds(70));
        NS_TEST_ASSERT_MSG_EQ(b.BusyTime(MicroSeconds(45), MicroSeconds(65)),
                              MicroSeconds(10),
                              "busy time in a window");
        NS_TEST_ASSERT_MSG_EQ(b.Forget(MicroSeconds(55), MicroSeconds(0)),
                              MicroSeconds(40),
                              "forgotten busy time");
        NS_TEST_ASSERT_MSG_EQ(b.Get().size(), 1u, "one left");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief DcfBackoff follows ns-3.37's DCF timing: DIFS, whole idle slots, freeze, EIFS.
 */
class BackoffTestCase : public TestCase
{
  public:
    BackoffTestCase()
        : TestCase("backoff: immediate access, freeze and resume, EIFS")
    {
    }

  private:
    void DoRun() override
    {
        const DcfBackoff::Timing t = Timing80211p();
        const Time difs = t.sifs + t.aifsn * t.slot; // 58 us
        MediumBusyIntervals idle;
        DcfBackoff::LastRx none;

        DcfBackoff immediate(t);
        immediate.StartImmediate(MilliSeconds(1));
        NS_TEST_ASSERT_MSG_EQ(immediate.GetEnd(idle, none),
                              MilliSeconds(1) + difs,
                              "an idle medium gives access after DIFS");

        // 5 slots drawn when a transmission of ours ends at 1 ms (post-backoff): counting
        // starts after DIFS. The medium goes busy after DIFS + 2 slots + 5 us, for 300 us: 2
        // slots counted, the partial third lost, 3 left after the busy period's DIFS.
        DcfBackoff b(t);
        const Time start = MilliSeconds(1);
        b.Start(5, start);
        MediumBusyIntervals ownTx;
        ownTx.Add(start - MicroSeconds(300), start);
        NS_TEST_ASSERT_MSG_EQ(b.GetEnd(ownTx, none),
                              start + difs + 5 * t.slot,
                              "idle after our frame: DIFS + 5 slots");
        DcfBackoff fresh(t);
        fresh.Start(5, start);
        NS_TEST_ASSERT_MSG_EQ(fresh.GetEnd(idle, none),
                              start + 5 * t.slot,
                              "no busy period yet: ns-3 counts from the draw");
        MediumBusyIntervals busy = ownTx;
        const Time busyStart = start + difs + 2 * t.slot + MicroSeconds(5);
        const Time busyEnd = busyStart + MicroSeconds(300);
        busy.Add(busyStart, busyEnd);
        NS_TEST_ASSERT_MSG_EQ(b.GetEnd(busy, none),
                              busyEnd + difs + 3 * t.slot,
                              "frozen while busy, resumed after DIFS");
        b.Update(busy, none, busyStart + MicroSeconds(1));
        NS_TEST_ASSERT_MSG_EQ(b.GetSlots(), 3u, "two slots consumed when the medium went busy");
        NS_TEST_ASSERT_MSG_EQ(b.GetEnd(busy, none),
                              busyEnd + difs + 3 * t.slot,
                              "the same end after an update");

        // After a failed reception that ends the busy period: EIFS instead of DIFS.
        DcfBackoff::LastRx failed;
        failed.end = busyEnd;
        failed.ok = false;
        NS_TEST_ASSERT_MSG_EQ(b.GetEnd(busy, failed),
                              busyEnd + t.sifs + t.eifsNoDifs + t.aifsn * t.slot + 3 * t.slot,
                              "EIFS after a failed reception");
        // A backoff that expires before the medium goes busy is not affected.
        DcfBackoff early(t);
        early.Start(1, start);
        NS_TEST_ASSERT_MSG_EQ(early.GetEnd(busy, none), start + difs + t.slot, "expires first");
        (void)idle;
    }
};

/// A scene of nodes at fixed positions on the periodic road, on one radio kind.
struct Scene
{
    std::string kind;       //!< radio kind
    double length = 5000.0; //!< road period [m]
    std::vector<double> x;  //!< node positions along x [m]
    double txPower = 23.0;  //!< transmit power [dBm]
    uint32_t size = 200;    //!< payload bytes
    /// (time, sender) of each frame
    std::vector<std::pair<Time, uint32_t>> sends;
    uint32_t seed = 1; //!< RngRun

    /// receptions: (sender, receiver) -> count
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> rx;
    /// first-bit times of the transmissions, per sender
    std::map<uint32_t, std::vector<Time>> txStart;
    Time duration; //!< duration of one frame

    /// \brief Runs the scene.
    void Run()
    {
        const uint32_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(seed);
        NodeContainer nodes;
        nodes.Create(x.size());
        for (uint32_t i = 0; i < x.size(); ++i)
        {
            Ptr<ConstantPositionMobilityModel> m = CreateObject<ConstantPositionMobilityModel>();
            m->SetPosition(Vector(x[i], 0.0, 0.0));
            nodes.Get(i)->AggregateObject(m);
        }
        HighwayWifiHelper wifi;
        wifi.SetChannelKind(kind);
        wifi.SetRoadLength(length);
        wifi.SetTxPower(txPower);
        NetDeviceContainer devices = wifi.Install(nodes);
        wifi.AssignStreams(devices, 100);
        for (uint32_t i = 0; i < nodes.GetN(); ++i)
        {
            Ptr<NetDevice> d = devices.Get(i);
            nodes.Get(i)->RegisterProtocolHandler(
                Callback<void,
                         Ptr<NetDevice>,
                         Ptr<const Packet>,
                         uint16_t,
                         const Address&,
                         const Address&,
                         NetDevice::PacketType>([this, i](Ptr<NetDevice>,
                                                          Ptr<const Packet> p,
                                                          uint16_t,
                                                          const Address&,
                                                          const Address&,
                                                          NetDevice::PacketType) {
                    uint32_t sender = 0;
                    p->CopyData(reinterpret_cast<uint8_t*>(&sender), sizeof(sender));
                    ++rx[{sender, i}];
                }),
                PROTOCOL,
                d,
                false);
            if (Ptr<WifiNetDevice> w = DynamicCast<WifiNetDevice>(d))
            {
                w->GetPhy()->TraceConnectWithoutContext(
                    "PhyTxBegin",
                    Callback<void, Ptr<const Packet>, double>([this, i](Ptr<const Packet>, double) {
                        txStart[i].push_back(Simulator::Now());
                    }));
            }
            else
            {
                d->TraceConnectWithoutContext("PhyTxBegin",
                                              Callback<void, Ptr<const Packet>, Time, Time>(
                                                  [this, i](Ptr<const Packet>, Time, Time) {
                                                      txStart[i].push_back(Simulator::Now());
                                                  }));
            }
        }
        for (const auto& [at, sender] : sends)
        {
            Ptr<NetDevice> d = devices.Get(sender);
            Simulator::Schedule(at, [d, sender, this]() {
                std::vector<uint8_t> payload(size, 0);
                std::memcpy(payload.data(), &sender, sizeof(sender));
                d->Send(Create<Packet>(payload.data(), size), d->GetBroadcast(), PROTOCOL);
            });
        }
        Simulator::Stop(Seconds(10));
        Simulator::Run();
        // IEEE 802.11 OFDM at 6 Mb/s on 10 MHz: 40 us of preamble and L-SIG, then 8 us
        // symbols of 48 bits carrying SERVICE (16), the MPDU (payload + 36 B) and tail (6).
        duration =
            MicroSeconds(40 + 8 * static_cast<int>(std::ceil((16 + 8 * (size + 36) + 6) / 48.0)));
        Simulator::Destroy();
        RngSeedManager::SetRun(oldRun);
    }

    /// \return the set of (sender, receiver) pairs with a reception
    std::set<std::pair<uint32_t, uint32_t>> Pairs() const
    {
        std::set<std::pair<uint32_t, uint32_t>> s;
        for (const auto& [k, n] : rx)
        {
            s.insert(k);
        }
        return s;
    }
};

/// \return a printable list of pairs
std::string
Print(const std::set<std::pair<uint32_t, uint32_t>>& s)
{
    std::string out;
    for (const auto& [a, b] : s)
    {
        out += std::to_string(a) + "->" + std::to_string(b) + " ";
    }
    return out;
}

/**
 * \ingroup intent-sharing-tests
 * \brief Small deterministic scenes: the abstraction gives the same receptions as ns-3's stack.
 */
class SceneTestCase : public TestCase
{
  public:
    /**
     * \param name the scene's name
     * \param x node positions [m]
     * \param sends (time, sender) of the frames
     * \param expected the receptions both radios must give
     */
    SceneTestCase(std::string name,
                  std::vector<double> x,
                  std::vector<std::pair<Time, uint32_t>> sends,
                  std::set<std::pair<uint32_t, uint32_t>> expected)
        : TestCase("scene: " + name),
          m_x(std::move(x)),
          m_sends(std::move(sends)),
          m_expected(std::move(expected))
    {
    }

  private:
    void DoRun() override
    {
        for (const std::string kind : {"highway", "abstract"})
        {
            Scene s;
            s.kind = kind;
            s.x = m_x;
            s.sends = m_sends;
            s.Run();
            NS_TEST_EXPECT_MSG_EQ(Print(s.Pairs()),
                                  Print(m_expected),
                                  "receptions on the " << kind << " radio");
        }
    }

    std::vector<double> m_x;                            //!< positions
    std::vector<std::pair<Time, uint32_t>> m_sends;     //!< frames
    std::set<std::pair<uint32_t, uint32_t>> m_expected; //!< receptions
};

/**
 * \ingroup intent-sharing-tests
 * \brief A station that has a frame while the medium is busy defers until it is idle for DIFS
 * and then counts at most CW slots, on both radios.
 */
class DeferTestCase : public TestCase
{
  public:
    DeferTestCase()
        : TestCase("a transmitter defers to a busy medium")
    {
    }

  private:
    void DoRun() override
    {
        const DcfBackoff::Timing t = Timing80211p();
        const Time difs = t.sifs + t.aifsn * t.slot;
        for (const std::string kind : {"highway", "abstract"})
        {
            for (uint32_t seed = 1; seed <= 5; ++seed)
            {
                Scene s;
                s.kind = kind;
                s.seed = seed;
                s.x = {0.0, 100.0};
                s.sends = {{Seconds(1), 0}, {Seconds(1) + MicroSeconds(150), 1}};
                s.Run();
                NS_TEST_ASSERT_MSG_EQ(s.txStart[0].size(), 1u, kind << ": node 0 sent once");
                NS_TEST_ASSERT_MSG_EQ(s.txStart[1].size(), 1u, kind << ": node 1 sent once");
                const Time end0 = s.txStart[0][0] + s.duration;
                const Time start1 = s.txStart[1][0];
                NS_TEST_EXPECT_MSG_EQ((start1 >= end0 + difs),
                                      true,
                                      kind << " seed " << seed << ": node 1 started at " << start1
                                           << ", node 0's frame ended at " << end0);
                NS_TEST_EXPECT_MSG_EQ((start1 <= end0 + difs + 15 * t.slot + MicroSeconds(1)),
                                      true,
                                      kind << " seed " << seed << ": at most CW slots after DIFS");
                NS_TEST_EXPECT_MSG_EQ(s.rx.size(), 2u, kind << ": both frames received");
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief A signal too weak to matter alone, from beyond the abstraction's eager range, tips the
 * medium busy where a signal just below the CCA threshold is on the air (ns-3 sums every
 * signal above RxSensitivity when a new one arrives), on both radios.
 *
 * Node 0 hears node 1 (774 m: -85.5 dBm, below the CCA threshold of -85.0 dBm) and node 2
 * (1191 m the other way: -93.0 dBm, beyond EagerMargin's 6 dB and the eager range of 1062 m),
 * together -84.8 dBm. Node 1 sends at 1 s, node 2 50 us later, node 0 has a frame 100 us after
 * node 1's: it must wait for node 1's frame to end. Without node 2 it sends at once.
 */
class SummedSignalsTestCase : public TestCase
{
  public:
    SummedSignalsTestCase()
        : TestCase("a weak signal tips a nearly busy medium")
    {
    }

  private:
    void DoRun() override
    {
        const DcfBackoff::Timing t = Timing80211p();
        const Time difs = t.sifs + t.aifsn * t.slot;
        const Time t1 = Seconds(1);
        for (const std::string kind : {"highway", "abstract"})
        {
            for (const bool weak : {true, false})
            {
                Scene s;
                s.kind = kind;
                s.x = {0.0, 774.0, 5000.0 - 1191.0};
                s.sends = {{t1, 1}, {t1 + MicroSeconds(100), 0}};
                if (weak)
                {
                    s.sends.emplace_back(t1 + MicroSeconds(50), 2);
                }
                s.Run();
                NS_TEST_ASSERT_MSG_EQ(s.txStart[0].size(), 1u, kind << ": node 0 sent once");
                NS_TEST_ASSERT_MSG_EQ(s.txStart[1].size(), 1u, kind << ": node 1 sent once");
                const Time end1 = s.txStart[1][0] + s.duration;
                const Time start0 = s.txStart[0][0];
                if (weak)
                {
                    NS_TEST_EXPECT_MSG_EQ((start0 >= end1 + difs),
                                          true,
                                          kind << ": node 0 started at " << start0
                                               << ", node 1's frame ended at " << end1);
                }
                else
                {
                    NS_TEST_EXPECT_MSG_EQ(start0,
                                          t1 + MicroSeconds(100) + difs,
                                          kind << ": node 1 alone leaves the medium idle");
                }
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The reference stack yields ns-3.37's 802.11p numbers.
 */
class ParametersTestCase : public TestCase
{
  public:
    ParametersTestCase()
        : TestCase("the abstraction reads ns-3's 802.11p parameters")
    {
    }

  private:
    void DoRun() override
    {
        NodeContainer nodes;
        nodes.Create(2);
        for (uint32_t i = 0; i < 2; ++i)
        {
            nodes.Get(i)->AggregateObject(CreateObject<ConstantPositionMobilityModel>());
        }
        HighwayWifiHelper wifi;
        wifi.SetChannelKind("abstract");
        NetDeviceContainer devices = wifi.Install(nodes);
        Ptr<AbstractWifiChannel> ch = DynamicCast<AbstractWifiChannel>(wifi.GetChannel());
        const AbstractWifiParameters& p = ch->GetParameters();
        const DcfBackoff::Timing t = Timing80211p();
        NS_TEST_EXPECT_MSG_EQ(p.timing.slot, t.slot, "slot");
        NS_TEST_EXPECT_MSG_EQ(p.timing.sifs, t.sifs, "SIFS");
        NS_TEST_EXPECT_MSG_EQ(p.timing.aifsn, t.aifsn, "AIFSN of the non-QoS access function");
        NS_TEST_EXPECT_MSG_EQ(p.cwMin, 15u, "CWmin");
        NS_TEST_EXPECT_MSG_EQ(p.overheadBytes, 36u, "LLC/SNAP 8 + header 24 + FCS 4");
        NS_TEST_EXPECT_MSG_EQ_TOL(WToDbm(p.ccaThresholdW), -85.01, 0.01, "CCA on 10 MHz");
        NS_TEST_EXPECT_MSG_EQ_TOL(p.rxSensitivityDbm, -104.01, 0.01, "sensitivity on 10 MHz");
        NS_TEST_EXPECT_MSG_EQ_TOL(WToDbm(p.pdMinRssiW), -82.0, 1e-9, "preamble RSSI");
        NS_TEST_EXPECT_MSG_EQ_TOL(WToDbm(p.noiseW), -96.98, 0.01, "noise: -174 + 70 + 7 dB");
        NS_TEST_EXPECT_MSG_EQ(p.headerEnd, MicroSeconds(40), "preamble + L-SIG on 10 MHz");
        // 200 B + 36 B at 6 Mb/s on 10 MHz: 40 us + ceil((16 + 8 x 236 + 6) / 48) x 8 us.
        NS_TEST_EXPECT_MSG_EQ(p.GetTxDuration(200), MicroSeconds(40 + 40 * 8), "duration");
        Simulator::Destroy();
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief HighwayWifiHelper::SetDataRate reaches the air: the stack's broadcast leaves with that
 * mode (Wifi80211pHelper::Default's 6 Mb/s does not win), and the abstraction's frame duration
 * and payload rate follow from its reference stack.
 */
class DataRateTestCase : public TestCase
{
  public:
    DataRateTestCase()
        : TestCase("SetDataRate: broadcasts leave at the rate, on the stack and the abstraction")
    {
    }

  private:
    /// \param psdus the frame \param txVector its TXVECTOR \param powerW its power
    void TxBegin(WifiConstPsduMap psdus, WifiTxVector txVector, double powerW)
    {
        m_sentRate = txVector.GetMode().GetDataRate(txVector);
    }

    /**
     * \param kind the radio kind \param mbps the rate \param wifi the helper to install with
     * \return the two devices (at 100 and 150 m)
     */
    NetDeviceContainer Build(const std::string& kind, double mbps, HighwayWifiHelper& wifi)
    {
        NodeContainer nodes;
        nodes.Create(2);
        for (uint32_t i = 0; i < 2; ++i)
        {
            Ptr<ConstantPositionMobilityModel> m = CreateObject<ConstantPositionMobilityModel>();
            m->SetPosition(Vector(100.0 + 50.0 * i, 0.0, 1.5));
            nodes.Get(i)->AggregateObject(m);
        }
        wifi.SetChannelKind(kind);
        wifi.SetDataRate(mbps);
        return wifi.Install(nodes);
    }

    void DoRun() override
    {
        for (const std::string kind : {"highway", "stock"})
        {
            for (double mbps : {6.0, 12.0, 4.5})
            {
                HighwayWifiHelper wifi;
                Ptr<WifiNetDevice> d = DynamicCast<WifiNetDevice>(Build(kind, mbps, wifi).Get(0));
                d->GetPhy()->TraceConnectWithoutContext(
                    "PhyTxPsduBegin",
                    MakeCallback(&DataRateTestCase::TxBegin, this));
                m_sentRate = 0;
                Simulator::Schedule(Seconds(0.1), [d]() {
                    d->Send(Create<Packet>(100), d->GetBroadcast(), 0x88B5);
                });
                Simulator::Stop(Seconds(0.2));
                Simulator::Run();
                NS_TEST_EXPECT_MSG_EQ(m_sentRate,
                                      static_cast<uint64_t>(mbps * 1e6),
                                      kind << " at " << mbps << " Mb/s: the broadcast's rate");
                Simulator::Destroy();
            }
        }
        for (double mbps : {6.0, 12.0})
        {
            HighwayWifiHelper wifi;
            Build("abstract", mbps, wifi);
            const AbstractWifiParameters& p =
                DynamicCast<AbstractWifiChannel>(wifi.GetChannel())->GetParameters();
            NS_TEST_EXPECT_MSG_EQ(p.txVector.GetMode().GetDataRate(p.txVector),
                                  static_cast<uint64_t>(mbps * 1e6),
                                  "abstraction's payload rate");
            // 200 B + 36 B: 40 us + ceil((16 + 8 x 236 + 6) / (4 us x rate)) x 8 us.
            const int64_t symbols = mbps == 6.0 ? 40 : 20;
            NS_TEST_EXPECT_MSG_EQ(p.GetTxDuration(200),
                                  MicroSeconds(40 + 8 * symbols),
                                  "abstraction's frame duration at " << mbps << " Mb/s");
            Simulator::Destroy();
        }
        NS_TEST_EXPECT_MSG_EQ(HighwayWifiHelper::IsDataRate(5.0), false, "5 Mb/s is no rate");
        NS_TEST_EXPECT_MSG_EQ(HighwayWifiHelper::IsDataRate(27.0), true, "27 Mb/s is one");
    }

    uint64_t m_sentRate = 0; //!< rate of the last frame sent [b/s]
};

/**
 * \ingroup intent-sharing-tests
 * \brief The abstraction's two-ray power in watts agrees with ns-3's
 * TwoRayGroundPropagationLossModel in dBm (DbmToW of it) within 1e-12, in both of its branches
 * (Friis to the crossover distance, d^-4 beyond), with the model's attributes read.
 */
class TwoRayWattsTestCase : public TestCase
{
  public:
    TwoRayWattsTestCase()
        : TestCase("Two-ray ground in watts equals ns-3's model in dBm within 1e-12, both branches")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<TwoRayGroundPropagationLossModel> model =
            CreateObject<TwoRayGroundPropagationLossModel>();
        model->SetAttribute("Frequency", DoubleValue(5.89e9));
        model->SetAttribute("SystemLoss", DoubleValue(1.3));
        model->SetAttribute("MinDistance", DoubleValue(0.7));
        model->SetAttribute("HeightAboveZ", DoubleValue(0.5));
        const double txDbm = 23.0;
        const double gainDb = 2.5;
        const auto watts = AbstractWifiChannel::TwoRayWatts::From(model, txDbm, gainDb);
        Ptr<ConstantPositionMobilityModel> a = CreateObject<ConstantPositionMobilityModel>();
        Ptr<ConstantPositionMobilityModel> b = CreateObject<ConstantPositionMobilityModel>();
        Ptr<UniformRandomVariable> u = CreateObject<UniformRandomVariable>();
        u->SetStream(777);
        const double sensitivityDbm = -85.0;
        double worst = 0.0;
        uint32_t friis = 0;
        uint32_t ray = 0;
        uint32_t thresholdMismatches = 0;
        for (uint32_t i = 0; i < 100000; ++i)
        {
            const double d = i % 10 == 0 ? u->GetValue(0.0, 2.0) : u->GetValue(0.0, 2000.0);
            const double zt = i % 2 ? 1.5 : u->GetValue(0.5, 4.0);
            const double zr = i % 2 ? 1.5 : u->GetValue(0.5, 4.0);
            a->SetPosition(Vector(0.0, 0.0, zt));
            b->SetPosition(Vector(d, 0.0, zr));
            const double dbm = model->CalcRxPower(txDbm, a, b) + gainDb;
            const double reference = DbmToW(dbm);
            const double w = watts(d, zt, zr);
            worst = std::max(worst, std::abs(w - reference) / reference);
            const double cross = 4 * M_PI * (zt + 0.5) * (zr + 0.5) / watts.lambda;
            (d <= cross ? friis : ray) += 1;
            thresholdMismatches += (dbm < sensitivityDbm) != (w < DbmToW(sensitivityDbm)) &&
                                   std::abs(dbm - sensitivityDbm) > 1e-9;
        }
        NS_TEST_ASSERT_MSG_LT(worst, 1e-12, "relative difference from DbmToW of the model's dBm");
        NS_TEST_ASSERT_MSG_GT(friis, 1000u, "the Friis branch was tried");
        NS_TEST_ASSERT_MSG_GT(ray, 1000u, "the two-ray branch was tried");
        NS_TEST_ASSERT_MSG_EQ(thresholdMismatches, 0u, "sides of RxSensitivity that differ");
    }
};

/**
 * \ingroup intent-sharing-tests
 * The two conversions the hot path makes in integers or doubles give ns-3's own results: the
 * propagation delay's Seconds() (rounding to the nearest nanosecond) and the InterferenceHelper's
 * bit count (truncation), on random values and on the values where a shortcut goes wrong
 * (halves of a nanosecond, chunks whose exact bit count is an integer).
 */
class ExactConversionsTestCase : public TestCase
{
  public:
    ExactConversionsTestCase()
        : TestCase("Delay and chunk-bit conversions equal Seconds() and rate x GetSeconds()")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<UniformRandomVariable> u = CreateObject<UniformRandomVariable>();
        u->SetStream(12345);
        uint32_t delayMismatches = 0;
        uint32_t halves = 0;
        for (uint32_t i = 0; i < 200000; ++i)
        {
            // Random delays up to 20 km, then delays of k + 0.5 ns (ties in double).
            const double seconds = i % 4 == 3 ? (std::floor(u->GetValue(0, 60000)) + 0.5) * 1e-9
                                              : u->GetValue(0.0, 20000.0) / 299792458.0;
            halves += i % 4 == 3;
            if (PeriodicPropagationDelayModel::SecondsToTime(seconds) != Seconds(seconds))
            {
                ++delayMismatches;
            }
        }
        NS_TEST_ASSERT_MSG_EQ(delayMismatches, 0, "SecondsToTime differs from Seconds()");
        NS_TEST_ASSERT_MSG_GT(halves, 0, "no tie case tried");

        const uint64_t rates[] = {3000000, 4500000, 6000000, 9000000, 12000000, 27000000};
        uint32_t bitMismatches = 0;
        uint32_t integral = 0;
        for (uint32_t i = 0; i < 200000; ++i)
        {
            const uint64_t rate = rates[i % 6];
            // Random chunk lengths, and whole multiples of 4 us (an OFDM symbol on 10 MHz is
            // 8 us), where rate x seconds is an integer.
            const Time d = i % 3 == 2 ? NanoSeconds(4000 * u->GetInteger(0, 1500))
                                      : NanoSeconds(u->GetInteger(0, 6000000));
            const uint64_t q = rate * static_cast<uint64_t>(d.GetNanoSeconds());
            integral += q % 1000000000 == 0;
            if (AbstractWifiChannel::Bits(rate, d) != static_cast<uint64_t>(rate * d.GetSeconds()))
            {
                ++bitMismatches;
            }
        }
        NS_TEST_ASSERT_MSG_EQ(bitMismatches, 0, "Bits differs from rate x GetSeconds()");
        NS_TEST_ASSERT_MSG_GT(integral, 1000, "too few integral bit counts tried");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Evaluating weak signals only where they may matter changes nothing: on bursty random
 * traffic (the messages of a traffic step leave within 10 ms) the abstraction gives the same
 * receptions and transmission starts with EagerMargin 6 dB as with every signal above
 * RxSensitivity evaluated at once (40 dB).
 */
class LazyExactTestCase : public TestCase
{
  public:
    LazyExactTestCase()
        : TestCase("weak signals evaluated lazily give the eager results")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<UniformRandomVariable> u = CreateObject<UniformRandomVariable>();
        u->SetStream(11);
        std::vector<double> x;
        for (uint32_t i = 0; i < 400; ++i)
        {
            x.push_back(u->GetValue(0.0, 5000.0));
        }
        std::vector<std::pair<Time, uint32_t>> sends;
        for (uint32_t burst = 0; burst < 5; ++burst)
        {
            for (uint32_t i = burst % 4; i < x.size(); i += 4)
            {
                sends.emplace_back(Seconds(1.0 + 0.1 * burst + u->GetValue(0.0, 0.01)), i);
            }
        }
        Scene runs[2];
        const double margins[2] = {6.0, 40.0};
        for (uint32_t k = 0; k < 2; ++k)
        {
            Config::SetDefault("ns3::AbstractWifiChannel::EagerMargin", DoubleValue(margins[k]));
            runs[k].kind = "abstract";
            runs[k].x = x;
            runs[k].sends = sends;
            runs[k].Run();
        }
        Config::SetDefault("ns3::AbstractWifiChannel::EagerMargin", DoubleValue(6.0));
        uint32_t receptions = 0;
        for (const auto& [pair, n] : runs[1].rx)
        {
            receptions += n;
        }
        NS_TEST_ASSERT_MSG_GT(receptions, 20000u, "too few receptions to compare");
        uint32_t rxDiffer = 0;
        for (const auto& [pair, n] : runs[1].rx)
        {
            auto it = runs[0].rx.find(pair);
            rxDiffer += (it == runs[0].rx.end() || it->second != n) ? 1 : 0;
        }
        rxDiffer += runs[0].rx.size() != runs[1].rx.size() ? 1 : 0;
        uint32_t startsDiffer = 0;
        for (uint32_t i = 0; i < x.size(); ++i)
        {
            startsDiffer += runs[0].txStart[i] != runs[1].txStart[i] ? 1 : 0;
        }
        NS_TEST_EXPECT_MSG_EQ(rxDiffer, 0u, "sender-receiver pairs with other receptions");
        NS_TEST_EXPECT_MSG_EQ(startsDiffer, 0u, "senders with other transmission starts");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief On a random scene the abstraction's delivery ratio by distance matches the stack's.
 */
class PdrTestCase : public TestCase
{
  public:
    PdrTestCase()
        : TestCase("delivery ratio by distance agrees with the stack")
    {
    }

  private:
    void DoRun() override
    {
        const double length = 2000.0;
        Ptr<UniformRandomVariable> u = CreateObject<UniformRandomVariable>();
        u->SetStream(7);
        std::vector<double> x;
        for (uint32_t i = 0; i < 80; ++i)
        {
            x.push_back(u->GetValue(0.0, length));
        }
        std::vector<std::pair<Time, uint32_t>> sends;
        for (uint32_t i = 0; i < x.size(); ++i)
        {
            for (double t = 1.0 + u->GetValue(0.0, 0.05); t < 3.0; t += 0.05)
            {
                sends.emplace_back(Seconds(t), i);
            }
        }
        const double bin = 100.0;
        const std::size_t nBins = 10;
        std::map<std::string, std::vector<double>> pdr;
        for (const std::string kind : {"highway", "abstract"})
        {
            Scene s;
            s.kind = kind;
            s.length = length;
            s.x = x;
            s.sends = sends;
            s.Run();
            std::vector<double> sent(nBins, 0.0);
            std::vector<double> got(nBins, 0.0);
            std::map<uint32_t, uint32_t> perSender;
            for (const auto& [at, sender] : sends)
            {
                ++perSender[sender];
            }
            for (uint32_t a = 0; a < x.size(); ++a)
            {
                for (uint32_t b = 0; b < x.size(); ++b)
                {
                    double d = std::abs(x[a] - x[b]);
                    d = std::min(d, length - d);
                    const auto k = static_cast<std::size_t>(d / bin);
                    if (a == b || k >= nBins)
                    {
                        continue;
                    }
                    sent[k] += perSender[a];
                    auto it = s.rx.find({a, b});
                    got[k] += it == s.rx.end() ? 0 : it->second;
                }
            }
            for (std::size_t k = 0; k < nBins; ++k)
            {
                pdr[kind].push_back(sent[k] > 0 ? got[k] / sent[k] : 1.0);
            }
        }
        for (std::size_t k = 0; k < nBins; ++k)
        {
            NS_TEST_EXPECT_MSG_EQ_TOL(pdr["abstract"][k],
                                      pdr["highway"][k],
                                      0.03,
                                      "PDR at " << k * bin << "-" << (k + 1) * bin << " m");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The link abstraction against ns-3's 802.11p stack.
 */
class AbstractRadioTestSuite : public TestSuite
{
  public:
    AbstractRadioTestSuite()
        : TestSuite("intent-sharing-abstract-radio", UNIT)
    {
        AddTestCase(new BusyIntervalsTestCase, TestCase::QUICK);
        AddTestCase(new BackoffTestCase, TestCase::QUICK);
        AddTestCase(new ParametersTestCase, TestCase::QUICK);
        // Two nodes in range: each receives the other.
        AddTestCase(new SceneTestCase("two nodes in range",
                                      {0.0, 200.0},
                                      {{Seconds(1), 0}, {Seconds(2), 1}},
                                      {{0, 1}, {1, 0}}),
                    TestCase::QUICK);
        // Across the seam of a 5 km ring: 80 m apart.
        AddTestCase(new SceneTestCase("the seam",
                                      {4950.0, 30.0},
                                      {{Seconds(1), 0}, {Seconds(2), 1}},
                                      {{0, 1}, {1, 0}}),
                    TestCase::QUICK);
        // Hidden terminals: 0 and 2 cannot sense each other (-91 dBm < CCA), both send at once;
        // 1 between them, equally strong, decodes neither; 0 and 2 transmit and hear nothing.
        AddTestCase(new SceneTestCase("hidden terminals",
                                      {0.0, 500.0, 1000.0},
                                      {{Seconds(1), 0}, {Seconds(1), 2}},
                                      {}),
                    TestCase::QUICK);
        // 1 locks to node 0's frame (620 m, -81.7 dBm); 150 us later node 2 (150 m from 1,
        // 770 m from 0: -85.4 dBm, below the CCA threshold) sends: 1 stays locked (no capture)
        // and 0's frame is destroyed; 2's frame, 24 dB stronger at 1, is lost too.
        AddTestCase(new SceneTestCase("locked to the first of two frames",
                                      {-620.0 + 5000.0, 0.0, 150.0},
                                      {{Seconds(1), 0}, {Seconds(1) + MicroSeconds(150), 2}},
                                      {}),
                    TestCase::QUICK);
        // An interferer too weak to be detected (-82.3 dBm at 1) still destroys a frame at 1
        // (-81.1 dBm from 0): node 2 sends 100 us after node 0, out of each other's CCA range.
        AddTestCase(new SceneTestCase("an undetectable interferer",
                                      {-600.0 + 5000.0, 0.0, 640.0},
                                      {{Seconds(1), 0}, {Seconds(1) + MicroSeconds(100), 2}},
                                      {}),
                    TestCase::QUICK);
        AddTestCase(new DeferTestCase, TestCase::QUICK);
        AddTestCase(new SummedSignalsTestCase, TestCase::QUICK);
        AddTestCase(new LazyExactTestCase, TestCase::QUICK);
        AddTestCase(new DataRateTestCase, TestCase::QUICK);
        AddTestCase(new ExactConversionsTestCase, TestCase::QUICK);
        AddTestCase(new TwoRayWattsTestCase, TestCase::QUICK);
        AddTestCase(new PdrTestCase, TestCase::QUICK);
    }
};

/// The suite's instance.
AbstractRadioTestSuite g_abstractRadioTestSuite;

} // namespace
