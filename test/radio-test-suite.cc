/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/boolean.h"
#include "ns3/constant-position-mobility-model.h"
#include "ns3/constant-velocity-mobility-model.h"
#include "ns3/double.h"
#include "ns3/highway-wifi-channel.h"
#include "ns3/highway-wifi-helper.h"
#include "ns3/mac48-address.h"
#include "ns3/node-container.h"
#include "ns3/packet-socket-address.h"
#include "ns3/packet-socket-factory.h"
#include "ns3/packet-socket-helper.h"
#include "ns3/packet.h"
#include "ns3/periodic-propagation-delay-model.h"
#include "ns3/periodic-propagation-loss-model.h"
#include "ns3/periodic-road-index.h"
#include "ns3/pointer.h"
#include "ns3/propagation-delay-model.h"
#include "ns3/propagation-loss-model.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/socket.h"
#include "ns3/test.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-phy.h"
#include "ns3/wifi-utils.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace ns3;

namespace
{

/**
 * \brief Constant velocity whose position is a function of the time alone.
 *
 * ns-3's ConstantVelocityMobilityModel advances its stored position at every query, so its
 * last digits depend on when it was asked; channels that ask at different times (the highway
 * channel asks fewer nodes when a floor shrinks its search) would then see positions a few
 * ulps apart. The vehicles' HighwayMobilityModel, like this one, has no such history.
 */
class LinearMobility : public MobilityModel
{
  public:
    /// \return the TypeId
    static TypeId GetTypeId()
    {
        static TypeId tid = TypeId("ns3::IntentSharingTestLinearMobility")
                                .SetParent<MobilityModel>()
                                .SetGroupName("IntentSharing");
        return tid;
    }

    /**
     * \param start position at time 0
     * \param velocity velocity
     */
    void Set(const Vector& start, const Vector& velocity)
    {
        m_start = start;
        m_velocity = velocity;
    }

  private:
    Vector DoGetPosition() const override
    {
        const double t = Simulator::Now().GetSeconds();
        return Vector(m_start.x + m_velocity.x * t,
                      m_start.y + m_velocity.y * t,
                      m_start.z + m_velocity.z * t);
    }

    void DoSetPosition(const Vector& position) override
    {
        const double t = Simulator::Now().GetSeconds();
        m_start = Vector(position.x - m_velocity.x * t,
                         position.y - m_velocity.y * t,
                         position.z - m_velocity.z * t);
        NotifyCourseChange();
    }

    Vector DoGetVelocity() const override
    {
        return m_velocity;
    }

    Vector m_start;    //!< position at time 0
    Vector m_velocity; //!< velocity
};

/// Ethertype of the test broadcasts (local experimental).
const uint16_t PROTOCOL = 0x88b5;

/// \return a ConstantPosition mobility model at p
Ptr<MobilityModel>
At(const Vector& p)
{
    Ptr<ConstantPositionMobilityModel> m = CreateObject<ConstantPositionMobilityModel>();
    m->SetPosition(p);
    return m;
}

/// \return a stock two-ray model as the module's default (5.9 GHz, antennas 1.5 m)
Ptr<TwoRayGroundPropagationLossModel>
StockTwoRay()
{
    Ptr<TwoRayGroundPropagationLossModel> m = CreateObject<TwoRayGroundPropagationLossModel>();
    m->SetFrequency(5.9e9);
    m->SetHeightAboveZ(1.5);
    return m;
}

/// \return a number as an exact string (hexadecimal floating point)
std::string
Exact(double x)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%a", x);
    return buf;
}

/// Everything one broadcast scenario records.
struct Record
{
    std::vector<std::string> lines;           //!< all events, in the order they happened
    uint64_t socketRx = 0;                    //!< packets received by sockets
    uint64_t seamRx = 0;                      //!< of which the pair was more than L/2 apart in x
    uint64_t drops = 0;                       //!< PhyRxDrop events
    uint64_t candidates = 0;                  //!< highway channel: candidate pairs
    uint64_t transmissions = 0;               //!< highway channel: transmissions
    uint64_t refreshes = 0;                   //!< highway channel: index refreshes
    uint64_t interferenceOnly = 0;            //!< highway channel: interference-only signals
    uint64_t deferred = 0;                    //!< highway channel: of which deferred
    uint64_t caughtUp = 0;                    //!< highway channel: deferred, delivered later
    double lastRxPowerDbm = NAN;              //!< signal of the last MonitorSnifferRx
    std::map<Mac48Address, uint32_t> nodeOf;  //!< MAC address -> node index
    std::vector<Ptr<MobilityModel>> mobility; //!< mobility per node index
    std::vector<Ptr<Socket>> sockets;         //!< kept alive: nodes do not own packet sockets
    double length = 0;                        //!< road period [m]

    void Add(const std::string& line)
    {
        lines.push_back(std::to_string(Simulator::Now().GetPicoSeconds()) + " " + line);
    }
};

void
OnSniffRx(Record* r,
          uint32_t node,
          Ptr<const Packet> p,
          uint16_t frequency,
          WifiTxVector txVector,
          MpduInfo mpdu,
          SignalNoiseDbm sn,
          uint16_t staId)
{
    r->Add("sniff node " + std::to_string(node) + " size " + std::to_string(p->GetSize()) +
           " signal " + Exact(sn.signal) + " noise " + Exact(sn.noise));
    r->lastRxPowerDbm = sn.signal;
}

void
OnRxDrop(Record* r, uint32_t node, Ptr<const Packet> p, WifiPhyRxfailureReason reason)
{
    ++r->drops;
    r->Add("drop node " + std::to_string(node) + " size " + std::to_string(p ? p->GetSize() : 0) +
           " reason " + std::to_string(reason));
}

void
OnRxBegin(Record* r, uint32_t node, Ptr<const Packet> p, RxPowerWattPerChannelBand powers)
{
    double w = powers.empty() ? 0.0 : powers.begin()->second;
    r->Add("begin node " + std::to_string(node) + " size " + std::to_string(p->GetSize()) +
           " power " + Exact(w));
}

void
OnRxEnd(Record* r, uint32_t node, Ptr<const Packet> p)
{
    r->Add("end node " + std::to_string(node) + " size " + std::to_string(p->GetSize()));
}

void
OnSocketRx(Record* r, uint32_t node, Ptr<Socket> socket)
{
    Address from;
    while (Ptr<Packet> p = socket->RecvFrom(from))
    {
        ++r->socketRx;
        Mac48Address mac =
            Mac48Address::ConvertFrom(PacketSocketAddress::ConvertFrom(from).GetPhysicalAddress());
        auto it = r->nodeOf.find(mac);
        uint32_t sender = it == r->nodeOf.end() ? 0xffffffff : it->second;
        if (sender < r->mobility.size() && node < r->mobility.size())
        {
            // x wrapped into [0, L) differs by more than L/2: the pair talks across the seam.
            double xs =
                std::fmod(std::fmod(r->mobility[sender]->GetPosition().x, r->length) + r->length,
                          r->length);
            double xr =
                std::fmod(std::fmod(r->mobility[node]->GetPosition().x, r->length) + r->length,
                          r->length);
            r->seamRx += std::abs(xs - xr) > 0.5 * r->length;
        }
        r->Add("socket node " + std::to_string(node) + " from " + std::to_string(sender) +
               " size " + std::to_string(p->GetSize()));
    }
}

/// A broadcast scenario on the periodic road, run on one channel kind.
struct Scenario
{
    double length = 6000.0;            //!< road period [m]
    uint32_t nodes = 60;               //!< nodes
    double txPower = 10.0;             //!< transmit power [dBm]
    double duration = 4.0;             //!< simulated time [s]
    double floor = -1000.0;            //!< interference floor [dBm]
    double rxSensitivity = -101.0;     //!< RxSensitivity, 20 MHz definition [dBm]
    double interferenceOnly = -1000.0; //!< highway channel InterferenceOnlyThreshold [dBm]
    double indexMargin = 10.0;         //!< highway channel IndexMargin [m]
    double maxSpeed = 70.0;            //!< highway channel MaxSpeed [m/s]
    bool lazy = true;                  //!< highway channel LazyInterference
    bool staggered = false;            //!< spread the nodes' send times over the period

    /**
     * \param kind "stock" or "highway"
     * \return what happened
     */
    Record Run(const std::string& kind) const
    {
        RngSeedManager::SetSeed(1);
        RngSeedManager::SetRun(1);
        Record r;
        r.length = length;
        NodeContainer nodes;
        nodes.Create(this->nodes);
        for (uint32_t i = 0; i < this->nodes; ++i)
        {
            Ptr<LinearMobility> m = CreateObject<LinearMobility>();
            // Spread over the ring with a cluster around the seam; both directions, 6 lanes;
            // speeds up to 45 m/s so that nodes cross the seam and the index goes stale.
            double x = i % 4 == 0 ? std::fmod(length - 150.0 + 23.0 * i, length)
                                  : std::fmod(101.3 * i + 37.0, length);
            uint32_t lane = i % 6;
            double dir = lane < 3 ? 1.0 : -1.0;
            m->Set(Vector(x, dir * (2.0 + 3.5 * (lane % 3)), 0.0),
                   Vector(dir * (25.0 + (i * 7) % 21), 0.0, 0.0));
            nodes.Get(i)->AggregateObject(m);
            r.mobility.push_back(m);
        }
        HighwayWifiHelper wifi;
        wifi.SetChannelKind(kind);
        wifi.SetRoadLength(length);
        wifi.SetTxPower(txPower);
        wifi.SetInterferenceFloor(floor);
        wifi.SetRxSensitivity(rxSensitivity);
        wifi.SetInterferenceOnlyThreshold(interferenceOnly);
        wifi.SetChannelAttribute("IndexMargin", DoubleValue(indexMargin));
        wifi.SetChannelAttribute("MaxSpeed", DoubleValue(maxSpeed));
        wifi.SetChannelAttribute("LazyInterference", BooleanValue(lazy));
        NetDeviceContainer devices = wifi.Install(nodes);
        wifi.AssignStreams(devices, 100);
        PacketSocketHelper sockets;
        sockets.Install(nodes);
        std::mt19937_64 phases(7); // fixed: the same phases in every run
        for (uint32_t i = 0; i < this->nodes; ++i)
        {
            Ptr<WifiNetDevice> dev = DynamicCast<WifiNetDevice>(devices.Get(i));
            r.nodeOf[Mac48Address::ConvertFrom(dev->GetAddress())] = i;
            Ptr<WifiPhy> phy = dev->GetPhy();
            phy->TraceConnectWithoutContext("MonitorSnifferRx",
                                            MakeBoundCallback(&OnSniffRx, &r, i));
            phy->TraceConnectWithoutContext("PhyRxDrop", MakeBoundCallback(&OnRxDrop, &r, i));
            phy->TraceConnectWithoutContext("PhyRxBegin", MakeBoundCallback(&OnRxBegin, &r, i));
            phy->TraceConnectWithoutContext("PhyRxEnd", MakeBoundCallback(&OnRxEnd, &r, i));

            Ptr<Socket> socket =
                Socket::CreateSocket(nodes.Get(i), PacketSocketFactory::GetTypeId());
            PacketSocketAddress local;
            local.SetSingleDevice(dev->GetIfIndex());
            local.SetProtocol(PROTOCOL);
            socket->Bind(local);
            PacketSocketAddress remote;
            remote.SetSingleDevice(dev->GetIfIndex());
            remote.SetPhysicalAddress(dev->GetBroadcast());
            remote.SetProtocol(PROTOCOL);
            socket->Connect(remote);
            r.sockets.push_back(socket);
            socket->SetRecvCallback(
                Callback<void, Ptr<Socket>>([&r, i](Ptr<Socket> s) { OnSocketRx(&r, i, s); }));
            // 5 Hz; nodes with the same i % 7 send at the same instant (collisions, backoff),
            // or, staggered, at uniform random phases (fixed seed).
            uint32_t size = 100 + (i * 37) % 300;
            const double phase = staggered ? 0.2 * ((phases() >> 11) * 0x1.0p-53) : 0.003 * (i % 7);
            for (double t = 0.1 + phase; t < duration; t += 0.2)
            {
                Simulator::Schedule(Seconds(t),
                                    [socket, size]() { socket->Send(Create<Packet>(size)); });
            }
        }
        Simulator::Stop(Seconds(duration));
        Simulator::Run();
        if (Ptr<HighwayWifiChannel> ch = DynamicCast<HighwayWifiChannel>(wifi.GetChannel()))
        {
            r.candidates = ch->GetCandidates();
            r.transmissions = ch->GetTransmissions();
            r.refreshes = ch->GetRefreshes();
            r.interferenceOnly = ch->GetInterferenceOnlySignals();
            r.deferred = ch->GetDeferredSignals();
            r.caughtUp = ch->GetCaughtUpSignals();
        }
        Simulator::Destroy();
        return r;
    }
};

/**
 * \param a one run's record
 * \param b another run's
 * \return the index of the first trace line where they differ, or the shorter trace's length
 */
std::size_t
FirstDifference(const Record& a, const Record& b)
{
    const std::size_t n = std::min(a.lines.size(), b.lines.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        if (a.lines[i] != b.lines[i])
        {
            return i;
        }
    }
    return n;
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief The periodic loss and delay are the stock models on the minimum image.
 */
class PeriodicPropagationTestCase : public TestCase
{
  public:
    PeriodicPropagationTestCase()
        : TestCase(
              "Periodic loss and delay: stock two-ray and constant speed within half a period, the "
              "minimum image across the seam")
    {
    }

  private:
    void DoRun() override
    {
        const double L = 5000.0;
        Ptr<PeriodicPropagationLossModel> loss = CreateObject<PeriodicPropagationLossModel>();
        loss->SetAttribute("RoadLength", DoubleValue(L));
        Ptr<PeriodicPropagationDelayModel> delay = CreateObject<PeriodicPropagationDelayModel>();
        delay->SetAttribute("RoadLength", DoubleValue(L));
        Ptr<TwoRayGroundPropagationLossModel> stock = StockTwoRay();
        Ptr<ConstantSpeedPropagationDelayModel> stockDelay =
            CreateObject<ConstantSpeedPropagationDelayModel>();

        // Pairs that do not cross the seam: bit-identical to the stock models.
        uint32_t pairs = 0;
        for (double xa = 3.0; xa < L; xa += 613.7)
        {
            for (double xb = 1.0; xb < L; xb += 287.3)
            {
                if (std::abs(xb - xa) > 0.5 * L)
                {
                    continue;
                }
                Ptr<MobilityModel> a = At(Vector(xa, -5.25, 0.0));
                Ptr<MobilityModel> b = At(Vector(xb, 8.75, 0.0));
                NS_TEST_ASSERT_MSG_EQ(loss->CalcRxPower(23.0, a, b),
                                      stock->CalcRxPower(23.0, a, b),
                                      "loss differs from stock two-ray at " << xa << ", " << xb);
                NS_TEST_ASSERT_MSG_EQ(delay->GetDelay(a, b),
                                      stockDelay->GetDelay(a, b),
                                      "delay differs from stock at " << xa << ", " << xb);
                ++pairs;
            }
        }
        NS_TEST_ASSERT_MSG_GT(pairs, 50u, "too few pairs compared");

        // Across the seam: 20 m apart, as a stock pair 20 m apart.
        Ptr<MobilityModel> a = At(Vector(L - 10.0, -2.0, 0.0));
        Ptr<MobilityModel> b = At(Vector(10.0, -2.0, 0.0));
        Ptr<MobilityModel> a20 = At(Vector(100.0, -2.0, 0.0));
        Ptr<MobilityModel> b20 = At(Vector(120.0, -2.0, 0.0));
        double seam = loss->CalcRxPower(23.0, a, b);
        NS_TEST_ASSERT_MSG_EQ_TOL(seam,
                                  stock->CalcRxPower(23.0, a20, b20),
                                  1e-9,
                                  "across the seam the loss is not that of 20 m");
        NS_TEST_ASSERT_MSG_EQ_TOL(loss->CalcRxPower(23.0, b, a), seam, 1e-9, "not symmetric");
        NS_TEST_ASSERT_MSG_GT(seam - stock->CalcRxPower(23.0, a, b),
                              60.0,
                              "the stock model should see 4980 m (much weaker)");
        NS_TEST_ASSERT_MSG_EQ(delay->GetDelay(a, b).GetPicoSeconds(),
                              stockDelay->GetDelay(a20, b20).GetPicoSeconds(),
                              "across the seam the delay is not that of 20 m");
        // Several periods away (a mobility model that does not wrap x): still 20 m.
        Ptr<MobilityModel> far = At(Vector(10.0 + 3 * L, -2.0, 0.0));
        NS_TEST_ASSERT_MSG_EQ_TOL(loss->CalcRxPower(23.0, a, far),
                                  seam,
                                  1e-6,
                                  "an image three periods away is not 20 m");

        // The deterministic query and the range.
        NS_TEST_ASSERT_MSG_EQ(loss->GetDeterministicRxPower(23.0, 20.0),
                              stock->CalcRxPower(23.0, At(Vector(0, 0, 0)), At(Vector(20, 0, 0))),
                              "deterministic query differs from stock at 20 m");
        double range = loss->GetRange(23.0, -95.0, 0.0, 0.0);
        NS_TEST_ASSERT_MSG_GT_OR_EQ(loss->GetDeterministicRxPower(23.0, range - 0.01),
                                    -95.0,
                                    "power just inside the range is below the threshold");
        NS_TEST_ASSERT_MSG_LT(loss->GetDeterministicRxPower(23.0, range),
                              -95.0,
                              "power at the range is not below the threshold");
        // Two-ray beyond the crossover: Pr = Pt + 10 log10(h^4 / d^4), so d = h
        // (10^((Pt-P)/10))^(1/4).
        double expected = 1.5 * std::pow(std::pow(10.0, (23.0 + 95.0) / 10.0), 0.25);
        NS_TEST_ASSERT_MSG_EQ_TOL(range, expected, 1e-6, "range differs from the closed form");
        NS_TEST_ASSERT_MSG_EQ(loss->GetRange(23.0, -200.0, 0.0, 0.0),
                              0.5 * L,
                              "a threshold never reached within L/2 gives L/2");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The index of both radio channels finds exactly the stations within reach (by the
 * minimum image along x), each once and in ascending order, against a scan of every station:
 * across the seam, with a partial last bucket, and with reaches up to and beyond L / 2.
 */
class PeriodicRoadIndexTestCase : public TestCase
{
  public:
    PeriodicRoadIndexTestCase()
        : TestCase("Periodic road index: the stations within reach, each once, ascending, "
                   "as a scan of all finds them")
    {
    }

  private:
    void DoRun() override
    {
        std::mt19937 rng(7);
        // 2050 m: the last bucket is 50 m wide; 5000 m: whole buckets.
        for (const double length : {2050.0, 5000.0})
        {
            PeriodicRoadIndex index;
            const uint32_t n = 300;
            index.Reset(length, 100.0, n);
            std::uniform_real_distribution<double> anywhere(-length, 2.0 * length);
            for (uint32_t i = 0; i < n; ++i)
            {
                // Unwrapped positions, a few exactly on the seam and on a bucket edge.
                const double x = i == 0 ? length : (i == 1 ? -100.0 : anywhere(rng));
                index.Place(i, x);
                NS_TEST_ASSERT_MSG_EQ((index.GetX(i) >= 0.0 && index.GetX(i) < length),
                                      true,
                                      "a placed x is wrapped into [0, L)");
            }
            NS_TEST_ASSERT_MSG_EQ(index.GetX(0), 0.0, "x = L is the seam, 0");
            NS_TEST_ASSERT_MSG_EQ_TOL(index.GetX(1), length - 100.0, 1e-9, "x = -100 m");
            std::uniform_real_distribution<double> where(0.0, length);
            std::vector<uint32_t> found;
            uint32_t seamHits = 0;
            for (const double reach : {0.0,
                                       20.0,
                                       99.0,
                                       100.0,
                                       333.0,
                                       0.5 * length - 120.0,
                                       0.5 * length - 30.0,
                                       0.5 * length,
                                       length})
            {
                for (uint32_t trial = 0; trial < 40; ++trial)
                {
                    const double x = trial == 0 ? 0.0 : (trial == 1 ? length - 1.0 : where(rng));
                    index.Collect(x, reach, found);
                    std::vector<uint32_t> expected;
                    for (uint32_t i = 0; i < n; ++i)
                    {
                        double dx = std::abs(index.GetX(i) - x);
                        dx = std::min(dx, length - dx);
                        if (dx <= reach)
                        {
                            expected.push_back(i);
                            seamHits += std::abs(index.GetX(i) - x) > 0.5 * length;
                        }
                    }
                    NS_TEST_ASSERT_MSG_EQ(found.size(),
                                          expected.size(),
                                          "L " << length << ", reach " << reach << ", x " << x
                                               << ": how many are within reach");
                    NS_TEST_ASSERT_MSG_EQ((found == expected),
                                          true,
                                          "L " << length << ", reach " << reach << ", x " << x
                                               << ": which, in ascending order");
                }
            }
            NS_TEST_ASSERT_MSG_GT(seamHits, 100u, "the scenes reach across the seam");
        }
        PeriodicRoadIndex index;
        bool refused = false;
        try
        {
            index.Reset(0.0, 100.0, 1);
        }
        catch (const std::invalid_argument&)
        {
            refused = true;
        }
        NS_TEST_ASSERT_MSG_EQ(refused, true, "a ring of length 0 is refused");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Two 802.11p vehicles 20 m apart across x = L receive each other as at 20 m.
 */
class SeamReceptionTestCase : public TestCase
{
  public:
    SeamReceptionTestCase()
        : TestCase("Two devices 20 m apart across the seam receive each other at the power of 20 m")
    {
    }

  private:
    void DoRun() override
    {
        for (const std::string kind : {"stock", "highway"})
        {
            const double L = 5000.0;
            RngSeedManager::SetSeed(1);
            RngSeedManager::SetRun(1);
            Record r;
            r.length = L;
            NodeContainer nodes;
            nodes.Create(2);
            nodes.Get(0)->AggregateObject(At(Vector(L - 10.0, -5.25, 0.0)));
            nodes.Get(1)->AggregateObject(At(Vector(10.0, -5.25, 0.0)));
            r.mobility = {nodes.Get(0)->GetObject<MobilityModel>(),
                          nodes.Get(1)->GetObject<MobilityModel>()};
            HighwayWifiHelper wifi;
            wifi.SetChannelKind(kind);
            wifi.SetRoadLength(L);
            NetDeviceContainer devices = wifi.Install(nodes);
            wifi.AssignStreams(devices, 0);
            if (Ptr<HighwayWifiChannel> ch = DynamicCast<HighwayWifiChannel>(wifi.GetChannel()))
            {
                DoubleValue threshold;
                ch->GetAttribute("InterferenceOnlyThreshold", threshold);
                NS_TEST_ASSERT_MSG_EQ(threshold.Get(),
                                      -82.0,
                                      "the helper's default is the preamble detection threshold");
            }
            PacketSocketHelper sockets;
            sockets.Install(nodes);
            for (uint32_t i = 0; i < 2; ++i)
            {
                Ptr<WifiNetDevice> dev = DynamicCast<WifiNetDevice>(devices.Get(i));
                r.nodeOf[Mac48Address::ConvertFrom(dev->GetAddress())] = i;
                dev->GetPhy()->TraceConnectWithoutContext("MonitorSnifferRx",
                                                          MakeBoundCallback(&OnSniffRx, &r, i));
                Ptr<Socket> socket =
                    Socket::CreateSocket(nodes.Get(i), PacketSocketFactory::GetTypeId());
                PacketSocketAddress local;
                local.SetSingleDevice(dev->GetIfIndex());
                local.SetProtocol(PROTOCOL);
                socket->Bind(local);
                PacketSocketAddress remote = local;
                remote.SetPhysicalAddress(dev->GetBroadcast());
                socket->Connect(remote);
                r.sockets.push_back(socket);
                socket->SetRecvCallback(
                    Callback<void, Ptr<Socket>>([&r, i](Ptr<Socket> s) { OnSocketRx(&r, i, s); }));
                Simulator::Schedule(Seconds(0.1 + 0.05 * i),
                                    [socket]() { socket->Send(Create<Packet>(200)); });
            }
            Simulator::Stop(Seconds(1.0));
            Simulator::Run();
            double expected = wifi.GetPropagationLoss()->GetDeterministicRxPower(23.0, 20.0);
            Simulator::Destroy();
            NS_TEST_ASSERT_MSG_EQ(r.socketRx, 2u, kind << ": both broadcasts should arrive");
            NS_TEST_ASSERT_MSG_EQ(r.seamRx, 2u, kind << ": both across the seam");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.lastRxPowerDbm,
                                      expected,
                                      1e-9,
                                      kind << ": received power is not that of 20 m");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The highway channel gives exactly the receptions of YansWifiChannel.
 */
class ChannelIdentityTestCase : public TestCase
{
  public:
    ChannelIdentityTestCase()
        : TestCase("Highway channel and YansWifiChannel: identical PHY and socket traces on a "
                   "broadcast scenario across the seam, on rings of whole and partial buckets")
    {
    }

  private:
    void DoRun() override
    {
        // 6050 m: the index's last bucket is 50 m wide, and reaches across the seam must still
        // find every PHY the stock channel reaches.
        for (const double length : {6000.0, 6050.0})
        {
            Compare(length);
        }
    }

    /// \param length the ring's length [m]
    void Compare(double length)
    {
        Scenario s;
        s.length = length;
        Record stock = s.Run("stock");
        Record highway = s.Run("highway");
        NS_TEST_ASSERT_MSG_GT(stock.socketRx, 1000u, "too few receptions to compare");
        NS_TEST_ASSERT_MSG_GT(stock.seamRx, 10u, "too few receptions across the seam");
        NS_TEST_ASSERT_MSG_GT(stock.drops, 100u, "no collisions or weak signals exercised");
        NS_TEST_ASSERT_MSG_EQ(highway.socketRx,
                              stock.socketRx,
                              "L " << length << ": socket receptions differ");
        NS_TEST_ASSERT_MSG_EQ(highway.lines.size(), stock.lines.size(), "trace lengths differ");
        const std::size_t n = std::min(highway.lines.size(), stock.lines.size());
        const std::size_t firstDiff = FirstDifference(highway, stock);
        NS_TEST_ASSERT_MSG_EQ(firstDiff,
                              n,
                              "L " << length << ": traces differ at event " << firstDiff
                                   << ": stock '" << (firstDiff < n ? stock.lines[firstDiff] : "")
                                   << "' highway '"
                                   << (firstDiff < n ? highway.lines[firstDiff] : "") << "'");
        // The index did its work: far fewer pairs than every transmission to every PHY.
        NS_TEST_ASSERT_MSG_GT(highway.refreshes, 10u, "the index was never refreshed");
        NS_TEST_ASSERT_MSG_LT(highway.candidates,
                              highway.transmissions * (s.nodes - 1) * 6 / 10,
                              "the index did not cut the candidates");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The interference floor removes weak signals and only them.
 */
class InterferenceFloorTestCase : public TestCase
{
  public:
    InterferenceFloorTestCase()
        : TestCase("InterferenceFloor: fewer signals tracked, decodable frames still received")
    {
    }

  private:
    void DoRun() override
    {
        Scenario s;
        s.duration = 2.0;
        Record all = s.Run("highway");
        s.floor = -90.0;
        Record floored = s.Run("highway");
        // Frames are decoded only above -82 dBm (preamble detection): the floor takes away
        // interference below -90 dBm only, so receptions change little while drops fall.
        NS_TEST_ASSERT_MSG_LT(floored.drops, all.drops * 8 / 10, "the floor removed few signals");
        NS_TEST_ASSERT_MSG_GT(floored.socketRx, all.socketRx * 95 / 100, "receptions were lost");
        NS_TEST_ASSERT_MSG_LT(floored.candidates,
                              all.candidates,
                              "the floor did not shrink the search");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The floor is a clean cut: the highway channel with InterferenceFloor F behaves as the
 * stock channel whose receivers ignore everything below F (RxSensitivity F + 3.01 dB, ns-3's
 * 20 MHz definition scaled to 10 MHz).
 */
class FloorCutTestCase : public TestCase
{
  public:
    FloorCutTestCase()
        : TestCase("InterferenceFloor F (highway) and RxSensitivity F + 3.01 dB (stock): "
                   "identical PHY and socket traces")
    {
    }

  private:
    void DoRun() override
    {
        Scenario s;
        s.duration = 2.0;
        Record all = s.Run("stock");
        s.floor = -90.0;
        Record floored = s.Run("highway");
        s.floor = -1000.0;
        s.rxSensitivity = -90.0 - RatioToDb(10.0 / 20.0);
        Record sensitive = s.Run("stock");
        NS_TEST_ASSERT_MSG_LT(sensitive.drops,
                              all.drops * 8 / 10,
                              "the cut removed few signals: not a test of it");
        NS_TEST_ASSERT_MSG_EQ(floored.socketRx, sensitive.socketRx, "socket receptions differ");
        NS_TEST_ASSERT_MSG_EQ(floored.lines.size(), sensitive.lines.size(), "trace lengths differ");
        const std::size_t n = std::min(floored.lines.size(), sensitive.lines.size());
        const std::size_t firstDiff = FirstDifference(floored, sensitive);
        NS_TEST_ASSERT_MSG_EQ(
            firstDiff,
            n,
            "traces differ at event "
                << firstDiff << ": floor '" << (firstDiff < n ? floored.lines[firstDiff] : "")
                << "' RxSensitivity '" << (firstDiff < n ? sensitive.lines[firstDiff] : "") << "'");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Undetectable signals as interference only: the same frames decoded, for less work.
 */
class InterferenceOnlyTestCase : public TestCase
{
  public:
    InterferenceOnlyTestCase()
        : TestCase("InterferenceOnlyThreshold at the preamble detection threshold: nearly the "
                   "same receptions, without the detection of undetectable signals")
    {
    }

  private:
    void DoRun() override
    {
        Scenario s;
        Record full = s.Run("highway");
        s.interferenceOnly = -82.0;
        Record fast = s.Run("highway");
        NS_TEST_ASSERT_MSG_EQ(full.interferenceOnly, 0u, "off by default");
        NS_TEST_ASSERT_MSG_GT(fast.interferenceOnly,
                              fast.socketRx,
                              "few signals took the interference-only path");
        // Every signal the full path tracks is still there as interference; only detection
        // bookkeeping differs, so receptions agree to within one in a thousand (equal in this
        // scenario).
        double ratio = static_cast<double>(fast.socketRx) / std::max<uint64_t>(full.socketRx, 1);
        NS_TEST_ASSERT_MSG_EQ_TOL(ratio, 1.0, 0.001, "receptions changed");
        // Undetectable signals no longer end in a PHY drop.
        NS_TEST_ASSERT_MSG_LT(fast.drops + fast.interferenceOnly / 2,
                              full.drops,
                              "drops did not fall by the interference-only signals");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Lazy interference is exact: the same traces with and without it.
 */
class LazyInterferenceTestCase : public TestCase
{
  public:
    LazyInterferenceTestCase()
        : TestCase("LazyInterference: isolated undetectable signals skipped, the same PHY and "
                   "socket traces as delivering every one")
    {
    }

  private:
    void DoRun() override
    {
        // The seam scenario, and a denser ring at 23 dBm where many signals arrive between the
        // CCA sensitivity of 10 MHz (-85 dBm) and the preamble detection threshold (-82 dBm):
        // alone they hold the medium busy, so they must never be deferred.
        for (int variant = 0; variant < 2; ++variant)
        {
            Scenario s;
            s.interferenceOnly = -82.0;
            if (variant == 1)
            {
                s.length = 2000.0;
                s.nodes = 120;
                s.txPower = 23.0;
                s.duration = 1.0;
                s.staggered = true;
            }
            s.lazy = false;
            Record eager = s.Run("highway");
            s.lazy = true;
            Record lazy = s.Run("highway");
            const std::string v = "variant " + std::to_string(variant) + ": ";
            NS_TEST_ASSERT_MSG_EQ(eager.deferred, 0u, v << "deferred without LazyInterference");
            NS_TEST_ASSERT_MSG_GT(lazy.deferred, 100u, v << "few signals deferred");
            NS_TEST_ASSERT_MSG_GT(lazy.caughtUp, 10u, v << "no deferred signal was caught up");
            NS_TEST_ASSERT_MSG_EQ(lazy.socketRx, eager.socketRx, v << "socket receptions differ");
            NS_TEST_ASSERT_MSG_EQ(lazy.lines.size(),
                                  eager.lines.size(),
                                  v << "trace lengths differ");
            const std::size_t n = std::min(lazy.lines.size(), eager.lines.size());
            const std::size_t firstDiff = FirstDifference(lazy, eager);
            NS_TEST_ASSERT_MSG_EQ(firstDiff,
                                  n,
                                  v << "traces differ at event " << firstDiff << ": eager '"
                                    << (firstDiff < n ? eager.lines[firstDiff] : "") << "' lazy '"
                                    << (firstDiff < n ? lazy.lines[firstDiff] : "") << "'");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Radio suite.
 */
class RadioTestSuite : public TestSuite
{
  public:
    RadioTestSuite()
        : TestSuite("intent-sharing-radio", UNIT)
    {
        AddTestCase(new PeriodicPropagationTestCase, TestCase::QUICK);
        AddTestCase(new PeriodicRoadIndexTestCase, TestCase::QUICK);
        AddTestCase(new SeamReceptionTestCase, TestCase::QUICK);
        AddTestCase(new ChannelIdentityTestCase, TestCase::QUICK);
        AddTestCase(new InterferenceFloorTestCase, TestCase::QUICK);
        AddTestCase(new FloorCutTestCase, TestCase::QUICK);
        AddTestCase(new LazyInterferenceTestCase, TestCase::QUICK);
        AddTestCase(new InterferenceOnlyTestCase, TestCase::QUICK);
    }
};

static RadioTestSuite g_radioTestSuite; //!< Static variable for registration
