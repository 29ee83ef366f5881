/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * Benchmark of the 802.11p radio on the periodic highway: every vehicle broadcasts B-byte
 * packets at R Hz through a PacketSocket; prints the wall seconds per simulated second, the
 * signals the PHYs handled and the receptions, for the stock YansWifiChannel and the
 * HighwayWifiChannel side by side, and their ratio. With --pdr it also prints the packet
 * delivery ratio by distance.
 *
 *   ./ns3 --optimized run radio-benchmark --density=25 --length=5000 --rate=1 --channel=both
 */

#include "ns3/abstract-channel-metrics-probe.h"
#include "ns3/abstract-wifi-channel.h"
#include "ns3/channel-metrics.h"
#include "ns3/core-module.h"
#include "ns3/highway-mobility-model.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/highway-wifi-channel.h"
#include "ns3/highway-wifi-helper.h"
#include "ns3/mobility-model.h"
#include "ns3/network-module.h"
#include "ns3/periodic-propagation-loss-model.h"
#include "ns3/stack-channel-metrics-probe.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-phy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

using namespace ns3;

namespace
{

/// Ethertype of the benchmark broadcasts (local experimental).
const uint16_t PROTOCOL = 0x88b5;

/// Program options.
struct Parameters
{
    double density = 25.0;         //!< vehicles per km per lane
    double length = 5000.0;        //!< road length [m]
    double rate = 1.0;             //!< broadcasts per second per vehicle
    uint32_t size = 200;           //!< payload bytes
    double seconds = 10.0;         //!< simulated seconds
    std::string channel = "both";  //!< stock, highway or both
    double txPower = 23.0;         //!< transmit power [dBm]
    double dataRate = 6.0;         //!< data rate on 10 MHz [Mb/s]
    double rxSensitivity = -101.0; //!< RxSensitivity [dBm]
    double floor = -1000.0;        //!< InterferenceFloor [dBm]
    double interferenceOnly = NAN; //!< InterferenceOnlyThreshold [dBm], NaN: the helper's
    bool nakagami = false;         //!< Nakagami fading
    bool pdr = false;              //!< packet delivery ratio by distance
    double binWidth = 100.0;       //!< PDR bin width [m]
    double maxDistance = 1000.0;   //!< PDR up to this distance [m]
    bool metrics = true;           //!< channel metrics (ChannelMetrics via the stack probe)

    std::string propagation = "two-ray"; //!< two-ray | winner-b1
    double shadowing = 0.0;              //!< log-normal shadowing deviation [dB], 0: none
    double shadowingDistance = 0.0;      //!< shadowing decorrelation [m], 0: per frame

    /// \return the radio kinds to run, in order (empty if --channel is not valid)
    std::vector<std::string> Kinds() const
    {
        if (channel == "both")
        {
            return {"stock", "highway"};
        }
        if (channel == "all")
        {
            return {"stock", "highway", "abstract"};
        }
        std::vector<std::string> kinds;
        std::stringstream list(channel);
        std::string kind;
        while (std::getline(list, kind, ','))
        {
            if (!HighwayWifiHelper::IsChannelKind(kind) ||
                std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
            {
                return {};
            }
            kinds.push_back(kind);
        }
        return kinds;
    }

    /// \return an error message, empty if the parameters are valid
    std::string Validate() const
    {
        std::ostringstream e;
        if (Kinds().empty())
        {
            e << "--channel must be stock, highway, abstract, a comma-separated list of them, "
                 "both (stock,highway) or all (got '"
              << channel << "')";
        }
        else if (!HighwayWifiHelper::IsDataRate(dataRate))
        {
            e << "--dataRate=" << dataRate << " is not an 802.11p rate on 10 MHz (use "
              << HighwayWifiHelper::GetDataRateList() << " Mb/s)";
        }
        else if (!(density > 0) || !(length > 0) || !(rate > 0) || !(seconds > 0))
        {
            e << "--density, --length, --rate and --seconds must be > 0";
        }
        else if (size == 0 || size > 2304)
        {
            e << "--size must be in 1..2304 bytes";
        }
        else if (!(binWidth > 0) || !(maxDistance > 0))
        {
            e << "--binWidth and --maxDistance must be > 0";
        }
        else if (!HighwayWifiHelper::IsPropagation(propagation))
        {
            e << "unknown --propagation=" << propagation << " (use two-ray or winner-b1)";
        }
        else if (!(shadowing >= 0.0 && shadowing <= 20.0))
        {
            e << "--shadowing must be within [0, 20] dB (0: none)";
        }
        else if (!(shadowingDistance >= 0.0 && shadowingDistance <= 1000.0))
        {
            e << "--shadowingDistance must be within [0, 1000] m (0: independent per frame)";
        }
        else if (shadowingDistance > 0.0 && shadowing == 0.0)
        {
            e << "--shadowingDistance correlates shadowing, which is off (needs --shadowing > 0)";
        }
        return e.str();
    }
};

/// What one run measured.
struct Result
{
    uint32_t nodes = 0;               //!< vehicles
    double setupSeconds = 0;          //!< wall time to build the scenario
    double runSeconds = 0;            //!< wall time of Simulator::Run
    double runCpuSeconds = 0;         //!< CPU time of Simulator::Run
    uint64_t sent = 0;                //!< broadcasts sent by sockets
    uint64_t phyRxEnd = 0;            //!< frames decoded by PHYs
    uint64_t phyRxDrop = 0;           //!< signals dropped by PHYs (all reasons)
    uint64_t received = 0;            //!< packets received by sockets
    uint64_t candidates = 0;          //!< highway channel: candidate pairs evaluated
    uint64_t channelSignals = 0;      //!< highway channel: signals scheduled
    uint64_t interferenceOnly = 0;    //!< highway channel: of which as interference only
    uint64_t deferred = 0;            //!< highway channel: of which deferred (lazy)
    uint64_t caughtUp = 0;            //!< highway channel: deferred, delivered later
    double interferenceOnlyDbm = NAN; //!< highway channel: its InterferenceOnlyThreshold
    std::vector<uint64_t> eligible;   //!< PDR: pairs per distance bin at send time
    std::vector<uint64_t> delivered;  //!< PDR: receptions per distance bin
    Ptr<ChannelMetrics> metrics;      //!< channel metrics (null if off)
};

/// Per-run state the callbacks reach.
struct Run
{
    const Parameters* p = nullptr;            //!< parameters
    Result* r = nullptr;                      //!< result
    std::vector<Ptr<MobilityModel>> mobility; //!< per node
    std::map<Mac48Address, uint32_t> nodeOf;  //!< MAC -> node index
    std::vector<Ptr<Socket>> sockets;         //!< kept alive: nodes do not own packet sockets

    /// \return the bin of the minimum-image distance between nodes a and b, or -1
    int Bin(uint32_t a, uint32_t b) const
    {
        Vector pa = mobility[a]->GetPosition();
        Vector pb =
            PeriodicPropagationLossModel::MinimumImage(pa, mobility[b]->GetPosition(), p->length);
        double d = CalculateDistance(pa, pb);
        return d < p->maxDistance ? static_cast<int>(d / p->binWidth) : -1;
    }

    void Send(Ptr<Socket> socket, uint32_t node)
    {
        socket->Send(Create<Packet>(p->size));
        ++r->sent;
        if (p->pdr)
        {
            for (uint32_t j = 0; j < mobility.size(); ++j)
            {
                int b = j == node ? -1 : Bin(node, j);
                if (b >= 0)
                {
                    ++r->eligible[b];
                }
            }
        }
        Simulator::Schedule(Seconds(1.0 / p->rate), &Run::Send, this, socket, node);
    }

    void Receive(uint32_t node, Ptr<Socket> socket)
    {
        Address from;
        while (Ptr<Packet> packet = socket->RecvFrom(from))
        {
            ++r->received;
            if (p->pdr)
            {
                auto it = nodeOf.find(Mac48Address::ConvertFrom(
                    PacketSocketAddress::ConvertFrom(from).GetPhysicalAddress()));
                int b = it == nodeOf.end() ? -1 : Bin(it->second, node);
                if (b >= 0)
                {
                    ++r->delivered[b];
                }
            }
        }
    }

    void RxEnd(Ptr<const Packet>)
    {
        ++r->phyRxEnd;
    }

    void RxDrop(Ptr<const Packet>, WifiPhyRxfailureReason)
    {
        ++r->phyRxDrop;
    }
};

/// \return seconds of wall time since t0
double
Since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/**
 * \brief Builds and runs the scenario on one channel kind.
 * \param p parameters
 * \param kind "stock" or "highway"
 * \param[out] r the result
 * \return false if the traffic could not be built (reported)
 */
bool
RunOne(const Parameters& p, const std::string& kind, Result& r)
{
    auto t0 = std::chrono::steady_clock::now();
    HighwayTrafficHelper traffics;
    traffics.SetTrafficAttribute("Density", DoubleValue(p.density));
    traffics.SetTrafficAttribute("RoadLength", DoubleValue(p.length));
    Ptr<HighwayTraffic> traffic = traffics.CreateOrReport("radio-benchmark", 0);
    if (!traffic)
    {
        return false;
    }
    NodeContainer nodes = traffics.Install(traffic);
    r.nodes = nodes.GetN();
    r.eligible.assign(static_cast<std::size_t>(std::ceil(p.maxDistance / p.binWidth)), 0);
    r.delivered = r.eligible;

    HighwayWifiHelper wifi;
    wifi.SetChannelKind(kind);
    wifi.SetRoadLength(p.length);
    wifi.SetTxPower(p.txPower);
    wifi.SetDataRate(p.dataRate);
    wifi.SetRxSensitivity(p.rxSensitivity);
    wifi.SetInterferenceFloor(p.floor);
    if (!std::isnan(p.interferenceOnly))
    {
        wifi.SetInterferenceOnlyThreshold(p.interferenceOnly);
    }
    wifi.SetNakagami(p.nakagami);
    wifi.SetPropagation(p.propagation);
    wifi.SetShadowing(p.shadowing);
    wifi.SetShadowingDecorrelation(p.shadowingDistance);
    NetDeviceContainer devices = wifi.Install(nodes);
    wifi.AssignStreams(devices, 1000);
    // Channel metrics over the whole run, every broadcast counting for the inter-reception
    // time (no MSCM here); the same measurement as highway-intent's.
    Ptr<StackChannelMetricsProbe> probe;
    Ptr<AbstractChannelMetricsProbe> abstractProbe;
    if (p.metrics)
    {
        r.metrics = CreateObject<ChannelMetrics>();
        r.metrics->SetAttribute("IrtOfAllFrames", BooleanValue(true));
        r.metrics->SetWindow(Seconds(0), Seconds(p.seconds));
        r.metrics->SetNodeCount(nodes.GetN());
        if (Ptr<AbstractWifiChannel> ch = DynamicCast<AbstractWifiChannel>(wifi.GetChannel()))
        {
            abstractProbe = CreateObject<AbstractChannelMetricsProbe>();
            abstractProbe->Attach(r.metrics, devices, ch);
        }
        else
        {
            probe = CreateObject<StackChannelMetricsProbe>();
            probe->Attach(r.metrics, devices, wifi.GetPropagationLoss());
        }
    }
    PacketSocketHelper sockets;
    sockets.Install(nodes);

    Run run;
    run.p = &p;
    run.r = &r;
    Ptr<UniformRandomVariable> phase = CreateObject<UniformRandomVariable>();
    phase->SetStream(999);
    for (uint32_t i = 0; i < nodes.GetN(); ++i)
    {
        Ptr<NetDevice> dev = devices.Get(i);
        run.mobility.push_back(nodes.Get(i)->GetObject<MobilityModel>());
        run.nodeOf[Mac48Address::ConvertFrom(dev->GetAddress())] = i;
        if (Ptr<WifiNetDevice> wifiDev = DynamicCast<WifiNetDevice>(dev))
        {
            wifiDev->GetPhy()->TraceConnectWithoutContext("PhyRxEnd",
                                                          MakeCallback(&Run::RxEnd, &run));
            wifiDev->GetPhy()->TraceConnectWithoutContext("PhyRxDrop",
                                                          MakeCallback(&Run::RxDrop, &run));
        }
        Ptr<Socket> socket = Socket::CreateSocket(nodes.Get(i), PacketSocketFactory::GetTypeId());
        PacketSocketAddress local;
        local.SetSingleDevice(dev->GetIfIndex());
        local.SetProtocol(PROTOCOL);
        socket->Bind(local);
        PacketSocketAddress remote = local;
        remote.SetPhysicalAddress(dev->GetBroadcast());
        socket->Connect(remote);
        run.sockets.push_back(socket);
        socket->SetRecvCallback(
            Callback<void, Ptr<Socket>>([&run, i](Ptr<Socket> s) { run.Receive(i, s); }));
        Simulator::Schedule(Seconds(phase->GetValue(0.0, 1.0 / p.rate)),
                            &Run::Send,
                            &run,
                            socket,
                            i);
    }
    traffic->Start();
    Simulator::Stop(Seconds(p.seconds));
    r.setupSeconds = Since(t0);
    auto t1 = std::chrono::steady_clock::now();
    std::clock_t c1 = std::clock();
    Simulator::Run();
    r.runCpuSeconds = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
    r.runSeconds = Since(t1);
    if (abstractProbe)
    {
        abstractProbe->Finish();
    }
    if (probe)
    {
        probe->Finish();
    }
    if (Ptr<HighwayWifiChannel> ch = DynamicCast<HighwayWifiChannel>(wifi.GetChannel()))
    {
        r.candidates = ch->GetCandidates();
        r.channelSignals = ch->GetSignals();
        r.interferenceOnly = ch->GetInterferenceOnlySignals();
        r.deferred = ch->GetDeferredSignals();
        r.caughtUp = ch->GetCaughtUpSignals();
        DoubleValue threshold;
        ch->GetAttribute("InterferenceOnlyThreshold", threshold);
        r.interferenceOnlyDbm = threshold.Get();
    }
    if (Ptr<AbstractWifiChannel> ch = DynamicCast<AbstractWifiChannel>(wifi.GetChannel()))
    {
        // The abstraction has no per-receiver PHY events: its decoded frames are its receptions.
        r.candidates = ch->GetEvaluations();
        r.phyRxEnd = ch->GetReceptions();
    }
    Simulator::Destroy();
    return true;
}

} // namespace

int
main(int argc, char* argv[])
{
    Parameters p;
    CommandLine cmd(__FILE__);
    cmd.AddValue("density", "vehicles per km per lane (6 lanes)", p.density);
    cmd.AddValue("length", "road length [m]", p.length);
    cmd.AddValue("rate", "broadcasts per second per vehicle [Hz]", p.rate);
    cmd.AddValue("size", "payload bytes per broadcast", p.size);
    cmd.AddValue("seconds", "simulated seconds", p.seconds);
    cmd.AddValue("channel",
                 "stock, highway, abstract, a comma-separated list, both (stock,highway) or all",
                 p.channel);
    cmd.AddValue("txPower", "transmit power [dBm]", p.txPower);
    cmd.AddValue("dataRate",
                 "data rate on 10 MHz: " + HighwayWifiHelper::GetDataRateList() + " [Mb/s]",
                 p.dataRate);
    cmd.AddValue("rxSensitivity", "PHY RxSensitivity (for 20 MHz) [dBm]", p.rxSensitivity);
    cmd.AddValue("floor", "highway channel InterferenceFloor [dBm] (-1000: none)", p.floor);
    cmd.AddValue("interferenceOnly",
                 "highway channel InterferenceOnlyThreshold [dBm] (-1000: off; default: the "
                 "helper's, the preamble detection threshold)",
                 p.interferenceOnly);
    cmd.AddValue("nakagami", "Nakagami fading on top of the path loss", p.nakagami);
    cmd.AddValue("propagation", "path loss: two-ray or winner-b1 (WINNER+ B1 LOS)", p.propagation);
    cmd.AddValue("shadowing",
                 "log-normal shadowing standard deviation [dB] within [0, 20] (0: none)",
                 p.shadowing);
    cmd.AddValue("shadowingDistance",
                 "shadowing decorrelation distance [m] (0: independent per frame; > 0: per "
                 "link, needs --shadowing)",
                 p.shadowingDistance);
    cmd.AddValue("pdr", "measure the packet delivery ratio by distance", p.pdr);
    cmd.AddValue("binWidth", "PDR distance bin [m]", p.binWidth);
    cmd.AddValue("maxDistance", "PDR up to this distance [m]", p.maxDistance);
    cmd.AddValue("metrics",
                 "channel metrics (PDR and losses per 25 m, busy ratio, inter-reception time, "
                 "access delay) from the stack's traces",
                 p.metrics);
    cmd.Parse(argc, argv);
    std::string error = p.Validate();
    if (!error.empty())
    {
        std::cerr << "radio-benchmark: " << error << std::endl;
        return 1;
    }

    const std::vector<std::string> kinds = p.Kinds();
    std::vector<Result> results(kinds.size());
    for (std::size_t k = 0; k < kinds.size(); ++k)
    {
        if (!RunOne(p, kinds[k], results[k]))
        {
            return 1;
        }
    }

    std::cout << "radio-benchmark: density " << p.density << " veh/km/lane, road " << p.length
              << " m, " << results[0].nodes << " nodes, " << p.rate << " Hz, " << p.size << " B, "
              << p.seconds << " s simulated, " << p.dataRate << " Mb/s, tx " << p.txPower
              << " dBm, RxSensitivity " << p.rxSensitivity << " dBm, floor " << p.floor
              << " dBm, interference only below " << results.back().interferenceOnlyDbm
              << " dBm (highway)"
              << ", propagation " << p.propagation << ", shadowing ";
    if (p.shadowing > 0.0)
    {
        std::cout << p.shadowing << " dB "
                  << (p.shadowingDistance > 0.0 ? "per link, decorrelation " : "per frame");
        if (p.shadowingDistance > 0.0)
        {
            std::cout << p.shadowingDistance << " m";
        }
    }
    else
    {
        std::cout << "none";
    }
    std::cout << (p.nakagami ? ", Nakagami" : "") << "\n";
    std::cout << std::left << std::setw(34) << "";
    for (const auto& k : kinds)
    {
        std::cout << std::right << std::setw(14) << k;
    }
    std::cout << "\n";
    auto row = [&](const std::string& name, auto get) {
        std::cout << std::left << std::setw(34) << name;
        for (const auto& r : results)
        {
            std::cout << std::right << std::setw(14) << get(r);
        }
        std::cout << "\n";
    };
    std::cout << std::fixed;
    row("wall s per simulated s", [&](const Result& r) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(4) << r.runSeconds / p.seconds;
        return s.str();
    });
    row("CPU s per simulated s", [&](const Result& r) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(4) << r.runCpuSeconds / p.seconds;
        return s.str();
    });
    row("set-up wall s", [](const Result& r) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(2) << r.setupSeconds;
        return s.str();
    });
    row("broadcasts sent", [](const Result& r) { return r.sent; });
    row("signals handled by PHYs", [](const Result& r) { return r.phyRxEnd + r.phyRxDrop; });
    row("  per broadcast", [](const Result& r) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(1)
          << static_cast<double>(r.phyRxEnd + r.phyRxDrop) / std::max<uint64_t>(r.sent, 1);
        return s.str();
    });
    row("frames decoded (PhyRxEnd)", [](const Result& r) { return r.phyRxEnd; });
    row("socket receptions", [](const Result& r) { return r.received; });
    row("  per broadcast", [](const Result& r) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(1)
          << static_cast<double>(r.received) / std::max<uint64_t>(r.sent, 1);
        return s.str();
    });
    for (std::size_t k = 0; k < kinds.size(); ++k)
    {
        if (kinds[k] != "highway")
        {
            continue;
        }
        const Result& h = results[k];
        std::cout << "highway channel: " << h.candidates << " candidate pairs evaluated ("
                  << std::setprecision(1)
                  << static_cast<double>(h.candidates) / std::max<uint64_t>(h.sent, 1)
                  << " per broadcast, stock: " << h.nodes - 1 << "), " << h.channelSignals
                  << " signals (" << h.interferenceOnly << " as interference only, of which "
                  << h.deferred << " deferred by LazyInterference and " << h.caughtUp
                  << " of those delivered later)\n";
    }
    for (std::size_t k = 1; k < kinds.size(); ++k)
    {
        std::cout << kinds[0] << " / " << kinds[k] << " ratio: wall " << std::setprecision(2)
                  << results[0].runSeconds / results[k].runSeconds << ", CPU "
                  << results[0].runCpuSeconds / results[k].runCpuSeconds << "\n";
    }
    for (std::size_t k = 0; k < kinds.size(); ++k)
    {
        if (results[k].metrics)
        {
            results[k].metrics->PrintSummary(std::cout, kinds[k]);
        }
    }
    if (p.pdr)
    {
        std::cout << "packet delivery ratio by distance [m]:\n"
                  << std::left << std::setw(14) << "distance";
        for (const auto& k : kinds)
        {
            std::cout << std::right << std::setw(14) << k;
        }
        std::cout << "\n";
        for (std::size_t b = 0; b < results[0].eligible.size(); ++b)
        {
            std::ostringstream bin;
            bin << b * p.binWidth << "-" << (b + 1) * p.binWidth;
            std::cout << std::left << std::setw(14) << bin.str();
            for (const auto& r : results)
            {
                std::cout << std::right << std::setw(14) << std::setprecision(4)
                          << (r.eligible[b] ? static_cast<double>(r.delivered[b]) / r.eligible[b]
                                            : 0.0);
            }
            std::cout << "\n";
        }
    }
    return 0;
}
