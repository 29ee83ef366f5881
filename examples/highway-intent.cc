/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * The study's scenario: a periodic six-lane highway with IDM + MOBIL traffic of cars and
 * trucks, with or without an obstacle, where every vehicle checks every 100 ms whether to
 * start a coordinated lane change, with the chosen predictor. Writes the run's outcomes to an
 * SQLite database (--db, default outcomes.db) and prints, for the time after the warm-up:
 * vehicles, mean speed and flow per lane, lane changes per vehicle-hour, successful and
 * unsuccessful coordinations per vehicle-hour and in percent, and quantiles of intended minus
 * actual lane-change time. Progress goes to stderr (off with --quiet).
 *
 *   ./ns3 run highway-intent --density=25 --predictor=intent --duration=300
 */

#include "highway-intent-parameters.h"
#include "highway-intent-profile.h"

#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-sharing-module.h"
#include "ns3/mscm-helper.h"
#include "ns3/outcome-database.h"
#include "ns3/run-parameters.h"
#include "ns3/stack-channel-metrics-probe.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-remote-station-manager.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace ns3;

NS_LOG_COMPONENT_DEFINE("HighwayIntent");

namespace
{

/// \param c a vehicle class \return its name in the database (car, truck, obstacle)
const char*
VehicleClassName(VehicleParams::Class c)
{
    switch (c)
    {
    case VehicleParams::CAR:
        return "car";
    case VehicleParams::TRUCK:
        return "truck";
    case VehicleParams::OBSTACLE:
        return "obstacle";
    }
    return "unknown";
}

/// Traffic figures per lane after the warm-up.
struct LaneStats
{
    std::vector<double> speedSum;     //!< sum of speeds per global lane
    std::vector<uint64_t> samples;    //!< vehicle samples per global lane
    std::vector<uint64_t> changesOut; //!< lane changes leaving each global lane
    std::vector<uint64_t> changesIn;  //!< lane changes entering each global lane
    uint32_t lanesPerDirection = 0;   //!< lanes of a direction
    bool measuring = false;           //!< after the warm-up

    /// \param traffic the traffic, at the end of a step
    void Sample(Ptr<const HighwayTraffic> traffic)
    {
        if (!measuring)
        {
            return;
        }
        const TrafficState& st = traffic->GetState();
        for (uint32_t i = 0; i < st.GetN(); ++i)
        {
            if (st.GetParams(i).IsObstacle())
            {
                continue;
            }
            speedSum[st.GetGlobalLane(i)] += st.GetSpeed(i);
            ++samples[st.GetGlobalLane(i)];
        }
    }

    /// \brief LaneChange trace sink.
    void LaneChanged(uint32_t id, uint32_t direction, uint32_t from, uint32_t to, bool directed)
    {
        if (measuring)
        {
            ++changesOut[direction * lanesPerDirection + from];
            ++changesIn[direction * lanesPerDirection + to];
        }
    }
};

/// Progress on stderr: simulated time, speed, coordinations so far and time left.
struct Progress
{
    std::chrono::steady_clock::time_point start; //!< wall clock at the start
    std::chrono::steady_clock::time_point last;  //!< last line printed
    double end = 0.0;                            //!< simulated end [s]
    double warmup = 0.0;                         //!< end of the warm-up [s]
    uint64_t coordinations = 0;                  //!< triggered after the warm-up
    uint64_t steps = 0;                          //!< traffic steps so far
    bool quiet = false;                          //!< print nothing

    double warmupWall = 0.0; //!< wall-clock seconds at the warm-up's end
    double warmupCpu = 0.0;  //!< CPU seconds at the warm-up's end

    /// \return wall-clock seconds since the start
    double Elapsed() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    /// \return CPU seconds of this process so far
    static double Cpu()
    {
        return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
    }

    /// \brief Keeps the clocks at the end of the warm-up (the measured part's cost).
    void MarkWarmupEnd()
    {
        warmupWall = Elapsed();
        warmupCpu = Cpu();
    }

    /// \brief CoordinationStarted trace sink.
    void Started(const CoordinationRecord& r)
    {
        if (r.triggerTime + 1e-9 >= warmup)
        {
            ++coordinations;
        }
    }

    /// \brief Step trace sink: a line every few wall-clock seconds.
    void Step(Ptr<const HighwayTraffic>)
    {
        if (quiet || ++steps % 10 != 0)
        {
            return;
        }
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::seconds(5))
        {
            return;
        }
        last = now;
        const double t = Simulator::Now().GetSeconds();
        const double wall = Elapsed();
        const double speed = wall > 0.0 ? t / wall : 0.0;
        std::cerr << std::fixed << std::setprecision(1) << "highway-intent: " << t << " of " << end
                  << " s simulated" << (t < warmup ? " (warm-up)" : "") << ", " << speed << " s/s, "
                  << coordinations << " coordinations, about "
                  << (speed > 0.0 ? (end - t) / speed : 0.0) << " s left" << std::endl;
        std::cerr.unsetf(std::ios::floatfield);
    }
};

/// \return the current UTC time in ISO 8601 with microseconds
std::string
UtcNow()
{
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const auto us =
        std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count() %
        1000000;
    std::tm tm;
    gmtime_r(&t, &tm);
    char buffer[40];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%S", &tm);
    std::ostringstream os;
    os << buffer << "." << std::setw(6) << std::setfill('0') << us << "Z";
    return os.str();
}

} // namespace

int
main(int argc, char* argv[])
{
    const auto wallStart = std::chrono::steady_clock::now();
    HighwayIntentProfile profile; // --profile: its options go before the user's own
    if (!profile.Expand(argc, argv))
    {
        std::cerr << "highway-intent: " << profile.GetError() << std::endl;
        return 1;
    }
    HighwayIntentParameters p;
    CommandLine cmd(__FILE__);
    p.AddTo(cmd);
    // 1. Everything is checked before anything runs or is written.
    std::string error = HighwayIntentParameters::CheckAttributeValues(argc, argv);
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }
    cmd.Parse(argc, argv);
    error = p.Check();
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }
    if (p.intentPolicy == "periodic")
    {
        // Every vehicle's application (a --ns3::MscmApplication:: default given as well is
        // overridden by these options).
        Config::SetDefault("ns3::MscmApplication::IntentPolicy", StringValue("periodic"));
        Config::SetDefault("ns3::MscmApplication::IntentPeriod",
                           TimeValue(Seconds(1.0 / p.intentRate)));
    }

    Ptr<CoordinationController> coordination = CreateObject<CoordinationController>();
    coordination->SetAttribute("Predictor", StringValue(p.predictor));
    coordination->SetAttribute("DPred", DoubleValue(p.dPred));
    coordination->SetAttribute("Benefit", StringValue(p.benefit));
    coordination->SetAttribute("Directions", StringValue(p.directions));
    error = coordination->CheckConfiguration();
    if (error.empty())
    {
        error = HighwayIntentParameters::CheckMemory(p);
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }

    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(p.density));
    helper.SetTrafficAttribute("RoadLength", DoubleValue(p.length));
    helper.SetTrafficAttribute("TruckShare", DoubleValue(p.truckShare));
    helper.SetTrafficAttribute("Obstacle", BooleanValue(p.scenario == "obstacle"));
    helper.SetTrafficAttribute("ObstaclePosition", DoubleValue(p.length / 2));
    Ptr<HighwayTraffic> traffic = helper.CreateOrReport("highway-intent");
    if (!traffic)
    {
        return 1;
    }
    {
        // Trucks keep to the lanes up to TruckHighestLane: a larger share cannot be placed.
        UintegerValue highest;
        UintegerValue lanes;
        traffic->GetAttribute("TruckHighestLane", highest);
        traffic->GetAttribute("LanesPerDirection", lanes);
        const auto truckLanes = std::min<uint64_t>(highest.Get() + 1, lanes.Get());
        const double maxShare = static_cast<double>(truckLanes) / lanes.Get();
        if (p.truckShare > maxShare + 1e-12)
        {
            std::cerr << "highway-intent: --truckShare=" << p.truckShare << " does not fit: "
                      << "trucks may use " << truckLanes << " of the " << lanes.Get()
                      << " lanes (ns3::HighwayTraffic::TruckHighestLane=" << highest.Get()
                      << "), so the share is at most " << maxShare << std::endl;
            return 1;
        }
    }
    // Timers and checks run after traffic steps: periods shorter than a step are refused.
    if (p.intentPolicy == "periodic" &&
        1.0 / p.intentRate < traffic->GetTimeStep().GetSeconds() - 1e-12)
    {
        std::cerr << "highway-intent: --intentRate=" << RunParameters::FormatDouble(p.intentRate)
                  << ": above the traffic's step rate ("
                  << RunParameters::FormatDouble(1.0 / traffic->GetTimeStep().GetSeconds())
                  << " Hz), after whose steps the Intent timer runs" << std::endl;
        return 1;
    }
    error = coordination->CheckConfiguration(traffic->GetTimeStep());
    if (error.empty())
    {
        error = MscmHelper().CheckConfiguration(traffic->GetTimeStep());
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }
    if (!p.db.empty())
    {
        error = OutcomeDatabase::CheckPath(p.db);
        if (!error.empty())
        {
            std::cerr << "highway-intent: --db=" << p.db << ": " << error << std::endl;
            return 1;
        }
    }

    // 2. The run's identity: every option, global value and attribute.
    RunParameters parameters;
    p.Record(parameters);
    parameters.AddGlobalValues();
    parameters.AddObject(traffic);
    parameters.AddObject(coordination);

    NodeContainer vehicles = helper.Install(traffic);
    coordination->Install(traffic);
    MscmHelper mscm;
    mscm.SetChannel(p.channel);
    mscm.SetPenetration(p.penetration, p.truckPenetration);
    mscm.GetRadio().SetChannelKind(p.radio);
    mscm.GetRadio().SetTxPower(p.txPower);
    mscm.GetRadio().SetDataRate(p.dataRate);
    mscm.GetRadio().SetRxSensitivity(p.rxSensitivity);
    mscm.GetRadio().SetInterferenceFloor(p.floor);
    mscm.GetRadio().SetPropagation(p.propagation);
    mscm.GetRadio().SetShadowing(p.shadowing);
    mscm.GetRadio().SetShadowingDecorrelation(p.shadowingDistance);
    if (!p.pcap.empty())
    {
        mscm.EnablePcap(p.pcap);
    }
    ApplicationContainer apps = mscm.Install(coordination, vehicles);
    mscm.AssignStreams(apps, 1000);
    // The attributes every vehicle's objects have (also when no vehicle is equipped).
    for (const Ptr<Object>& object : mscm.CreateTemplates())
    {
        parameters.AddObject(object);
    }
    if (mscm.GetIdealChannel())
    {
        parameters.AddObject(mscm.GetIdealChannel());
    }
    // The radio as built (the options above and any --ns3:: defaults of its classes); the
    // link abstraction's numbers come from its reference stack (also with no equipped vehicle).
    Ptr<WifiNetDevice> device = mscm.GetDevices().GetN() > 0
                                    ? DynamicCast<WifiNetDevice>(mscm.GetDevices().Get(0))
                                    : nullptr;
    if (!device && p.channel == "wave")
    {
        device = mscm.GetRadio().GetReferenceDevice();
    }
    if (device)
    {
        parameters.AddObject(device->GetPhy(),
                             {"TxPowerStart",
                              "TxPowerEnd",
                              "TxPowerLevels",
                              "TxGain",
                              "RxGain",
                              "RxSensitivity",
                              "CcaSensitivity",
                              "CcaEdThreshold",
                              "RxNoiseFigure"});
        parameters.AddObject(mscm.GetRadio().GetChannel());
        // The rate of every frame, as the station manager was built.
        parameters.AddObject(device->GetRemoteStationManager(),
                             {"DataMode", "ControlMode", "NonUnicastMode"});
    }

    if (p.channel == "wave")
    {
        // The propagation as built, whatever the radio: path loss, shadowing, fading.
        Ptr<PeriodicPropagationLossModel> loss = mscm.GetRadio().GetPropagationLoss();
        parameters.AddObject(loss->GetDeterministic());
        for (Ptr<PropagationLossModel> part = loss->GetFading(); part; part = part->GetNext())
        {
            parameters.AddObject(part);
        }
    }

    // Channel metrics of the radio over the measured part (after the warm-up), the same for
    // every radio: the ns-3 stack (highway, stock) is measured from its own traces by the probe;
    // the link abstraction from its own Outcome and Busy traces, with the same causes.
    Ptr<ChannelMetrics> channelMetrics;
    Ptr<StackChannelMetricsProbe> channelProbe;
    Ptr<AbstractChannelMetricsProbe> abstractProbe;
    if (p.channel == "wave" && p.channelMetrics && mscm.GetDevices().GetN() > 0 && apps.GetN() > 0)
    {
        channelMetrics = CreateObject<ChannelMetrics>();
        channelMetrics->SetWindow(Seconds(p.warmup), Seconds(p.warmup + p.duration));
        channelMetrics->SetNodeCount(vehicles.GetN());
        if (!mscm.GetEquipped().empty())
        {
            // Mixed fleet: the busy ratio of the nodes with a radio only.
            std::vector<uint32_t> stations;
            for (uint32_t k = 0; k < mscm.GetDevices().GetN(); ++k)
            {
                stations.push_back(mscm.GetDevices().Get(k)->GetNode()->GetId());
            }
            channelMetrics->SetStations(stations);
        }
        if (Ptr<AbstractWifiChannel> abstract =
                DynamicCast<AbstractWifiChannel>(mscm.GetRadio().GetChannel()))
        {
            abstractProbe = CreateObject<AbstractChannelMetricsProbe>();
            abstractProbe->Attach(channelMetrics, mscm.GetDevices(), abstract);
        }
        else
        {
            channelProbe = CreateObject<StackChannelMetricsProbe>();
            UintegerValue protocol;
            DynamicCast<MscmApplication>(apps.Get(0))
                ->GetTransport()
                ->GetAttribute("Protocol", protocol);
            channelProbe->SetAttribute("Protocol", protocol);
            channelProbe->Attach(channelMetrics,
                                 mscm.GetDevices(),
                                 mscm.GetRadio().GetPropagationLoss());
        }
    }

    const RoadGeometry& road = traffic->GetRoad();
    LaneStats stats;
    stats.speedSum.assign(road.GetTotalLanes(), 0.0);
    stats.samples.assign(road.GetTotalLanes(), 0);
    stats.changesOut.assign(road.GetTotalLanes(), 0);
    stats.changesIn.assign(road.GetTotalLanes(), 0);
    stats.lanesPerDirection = road.GetLanesPerDirection();
    traffic->TraceConnectWithoutContext("Step", MakeCallback(&LaneStats::Sample, &stats));
    traffic->TraceConnectWithoutContext("LaneChange",
                                        MakeCallback(&LaneStats::LaneChanged, &stats));
    // Mixed fleets: the same figures per class and equipment.
    FleetStatistics fleet(traffic->GetState(), mscm.GetEquipped());
    traffic->TraceConnectWithoutContext(
        "Step",
        Callback<void, Ptr<const HighwayTraffic>>([&stats, &fleet](Ptr<const HighwayTraffic> t) {
            if (stats.measuring)
            {
                fleet.Sample(t->GetState());
            }
        }));
    traffic->TraceConnectWithoutContext(
        "LaneChange",
        Callback<void, uint32_t, uint32_t, uint32_t, uint32_t, bool>(
            [&stats, &fleet](uint32_t id, uint32_t, uint32_t, uint32_t, bool) {
                if (stats.measuring)
                {
                    fleet.CountLaneChange(id);
                }
            }));
    Progress progress;
    progress.start = wallStart;
    progress.last = std::chrono::steady_clock::now();
    progress.end = p.warmup + p.duration;
    progress.warmup = p.warmup;
    progress.quiet = p.quiet;
    traffic->TraceConnectWithoutContext("Step", MakeCallback(&Progress::Step, &progress));
    coordination->TraceConnectWithoutContext("CoordinationStarted",
                                             MakeCallback(&Progress::Started, &progress));
    // The measured part starts: its counters from zero, the warm-up's messages kept apart.
    MscmStatistics warmupMessages;
    Simulator::Schedule(Seconds(p.warmup),
                        [&stats, &progress, &warmupMessages, traffic, coordination]() {
                            traffic->ResetCounters();
                            warmupMessages = coordination->GetMessageStatistics();
                            coordination->ResetMessageStatistics();
                            stats.measuring = true;
                            progress.MarkWarmupEnd();
                        });

    const TrafficState& st = traffic->GetState();
    uint32_t cars = 0;
    uint32_t trucks = 0;
    for (uint32_t i = 0; i < st.GetN(); ++i)
    {
        cars += st.GetParams(i).vehicleClass == VehicleParams::CAR;
        trucks += st.GetParams(i).vehicleClass == VehicleParams::TRUCK;
    }
    const double vehicleHours = (cars + trucks) * p.duration / 3600.0;

    OutcomeDatabase::Run run;
    run.runId = parameters.GetRunId();
    run.configId = parameters.GetConfigId();
    run.scenario = p.scenario;
    run.density = p.density;
    run.predictor = p.predictor;
    run.channel = p.channel;
    if (p.channel == "wave")
    {
        // The ideal channel has no radio: NULL in the database.
        run.radio = p.radio;
        run.propagation = p.propagation;
        run.shadowingDb = p.shadowing;
        run.shadowingDistance = p.shadowingDistance;
    }
    run.dPred = p.dPred;
    run.benefit = p.benefit;
    run.directions = p.directions;
    run.seed = RngSeedManager::GetSeed();
    run.run = RngSeedManager::GetRun();
    run.duration = p.duration;
    run.warmup = p.warmup;
    run.length = p.length;
    run.vehicles = cars + trucks;
    run.vehicleHours = vehicleHours;
    run.penetration = p.penetration;
    run.truckPenetration = p.truckPenetration;
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        run.equipped += !st.GetParams(st.IndexOf(id)).IsObstacle() && mscm.IsEquipped(id);
    }
    run.ns3Version = RunParameters::GetNs3Version();
    run.moduleVersion = RunParameters::GetModuleVersion();
    run.parameters = parameters.ToJson();
    run.startedAt = UtcNow();
    for (int i = 0; i < argc; ++i)
    {
        run.commandLine += (i ? " " : "") + std::string(argv[i]);
    }

    // 3. A `running` row first; everything else with `complete` at the end.
    std::unique_ptr<OutcomeDatabase> db;
    if (!p.db.empty())
    {
        try
        {
            db = std::make_unique<OutcomeDatabase>(p.db);
            db->BeginRun(run);
        }
        catch (const std::runtime_error& e)
        {
            std::cerr << "highway-intent: --db=" << p.db << ": " << e.what() << std::endl;
            return 1;
        }
    }
    try
    {
        traffic->Start();
        Simulator::Stop(Seconds(p.warmup + p.duration));
        Simulator::Run();
    }
    catch (const std::exception& e)
    {
        std::cerr << "highway-intent: the run failed at " << Simulator::Now().GetSeconds()
                  << " s: " << e.what() << std::endl;
        if (db)
        {
            db->FailRun(run.runId, e.what(), progress.Elapsed());
        }
        return 1;
    }

    // 4. Outcomes: coordinations triggered after the warm-up (those still in progress at the
    // end are written as such, and counted in no rate).
    OutcomeDatabase::Results results;
    uint32_t ok = 0;
    uint32_t failedNegotiation = 0;
    uint32_t failedExecution = 0;
    std::vector<double> offsets;
    std::map<std::string, uint32_t> reasons;
    for (const CoordinationRecord& r : coordination->GetRecords())
    {
        if (r.triggerTime + 1e-9 < p.warmup)
        {
            continue;
        }
        results.coordinations.push_back(r);
        reasons[std::string(CoordinationRecord::OutcomeName(r.outcome)) + "/" +
                CoordinationRecord::ReasonName(r.reason)]++;
        if (r.outcome == CoordinationRecord::SUCCESSFUL)
        {
            ++ok;
            offsets.push_back(r.intendedTime - r.actualTime);
        }
        else if (r.outcome == CoordinationRecord::UNSUCCESSFUL_NEGOTIATION)
        {
            ++failedNegotiation;
        }
        else
        {
            ++failedExecution;
        }
    }
    for (const CoordinationRecord& r : coordination->GetActive())
    {
        if (r.triggerTime + 1e-9 >= p.warmup)
        {
            results.coordinations.push_back(r);
            ++results.activeAtEnd;
        }
    }
    for (uint32_t gl = 0; gl < road.GetTotalLanes(); ++gl)
    {
        OutcomeDatabase::Lane lane;
        lane.direction = gl / road.GetLanesPerDirection();
        lane.lane = gl % road.GetLanesPerDirection();
        lane.vehicleHours = stats.samples[gl] * traffic->GetTimeStep().GetSeconds() / 3600.0;
        lane.meanSpeed = stats.samples[gl] ? stats.speedSum[gl] / stats.samples[gl] * 3.6 : 0.0;
        lane.flow = traffic->GetCrossings()[gl] / p.duration * 3600.0;
        lane.laneChangesOut = stats.changesOut[gl];
        lane.laneChangesIn = stats.changesIn[gl];
        results.lanes.push_back(lane);
    }
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        const VehicleParams& vp = st.GetParams(st.IndexOf(id));
        OutcomeDatabase::Vehicle v;
        v.id = id;
        v.className = VehicleClassName(vp.vehicleClass);
        v.equipped = !vp.IsObstacle() && mscm.IsEquipped(id);
        v.desiredSpeed = vp.IsObstacle() ? 0.0 : st.GetDesiredSpeed(st.IndexOf(id)) * 3.6;
        results.vehicles.push_back(v);
    }
    for (const FleetStatistics::Group& g : fleet.GetGroups())
    {
        OutcomeDatabase::Fleet f;
        f.className = VehicleClassName(g.vehicleClass);
        f.equipped = g.equipped;
        f.vehicles = g.vehicles;
        f.vehicleHours = g.VehicleHours(traffic->GetTimeStep().GetSeconds());
        f.meanSpeed = g.MeanSpeed() * 3.6;
        f.laneChanges = g.laneChanges;
        results.fleet.push_back(f);
    }
    results.messages = coordination->GetMessageStatistics();
    results.warmupMessages = warmupMessages;
    results.laneChanges = traffic->GetLaneChangeCount();
    results.checks = coordination->GetCounters().checks;
    results.predictions = coordination->GetCounters().predictions;
    results.triggers = coordination->GetCounters().triggers;
    results.simulatedEvents = Simulator::GetEventCount();
    results.overlaps = traffic->GetOverlapCount();
    results.wallSeconds = progress.Elapsed();
    if (channelProbe)
    {
        channelProbe->Finish();
    }
    if (abstractProbe)
    {
        abstractProbe->Finish();
    }
    if (channelMetrics)
    {
        results.radio = p.radio;
        results.channelMetrics = channelMetrics->GetRows();
    }
    if (db)
    {
        try
        {
            db->CompleteRun(run, results);
        }
        catch (const std::runtime_error& e)
        {
            // CompleteRun has set the run `failed` with this error (if the database lets it).
            std::cerr << "highway-intent: --db=" << p.db << ": " << e.what()
                      << " (the run is marked failed)" << std::endl;
            return 1;
        }
    }

    // 5. The one-screen summary.
    std::cout << "highway-intent: scenario " << p.scenario << ", density " << p.density
              << " veh/km/lane, road " << p.length << " m, RngRun " << run.run << "\n"
              << "vehicles: " << cars + trucks << " (" << cars << " cars, " << trucks << " trucks)"
              << (traffic->GetObstacleId() != TrafficState::NONE ? " + obstacle" : "")
              << ", warm-up " << p.warmup << " s, measured " << p.duration << " s\n"
              << "direction lane  mean speed [km/h]  flow [veh/h]\n";
    std::cout << std::fixed << std::setprecision(1);
    for (const OutcomeDatabase::Lane& lane : results.lanes)
    {
        std::cout << std::setw(9) << lane.direction << std::setw(5) << lane.lane << std::setw(19)
                  << lane.meanSpeed << std::setw(14) << lane.flow << "\n";
    }
    if (!mscm.GetEquipped().empty())
    {
        std::cout << "equipped: " << run.equipped << " of " << cars + trucks << " vehicles ("
                  << 100.0 * run.equipped / std::max(1U, cars + trucks) << " %; penetration "
                  << RunParameters::FormatDouble(p.penetration) << ", trucks "
                  << RunParameters::FormatDouble(p.truckPenetration) << ")\n"
                  << "class  equipped  vehicles  mean speed [km/h]  lane changes/veh-h\n";
        for (const OutcomeDatabase::Fleet& f : results.fleet)
        {
            std::cout << std::setw(5) << f.className << std::setw(10) << (f.equipped ? "yes" : "no")
                      << std::setw(10) << f.vehicles << std::setw(19) << f.meanSpeed
                      << std::setw(20) << (f.vehicleHours > 0 ? f.laneChanges / f.vehicleHours : 0)
                      << "\n";
        }
    }
    std::cout << "lane changes per vehicle-hour: " << results.laneChanges / vehicleHours << "\n"
              << "overlaps (vehicle pairs of a lane, over every step since the start; must be 0): "
              << traffic->GetOverlapCount() << "\n";
    const uint32_t total = ok + failedNegotiation + failedExecution;
    const uint32_t failed = failedNegotiation + failedExecution;
    // What the predictor and the trigger may know (CoordinationController and
    // VehiclePerception attributes).
    std::string knowledge;
    Ptr<Object> perception;
    if (apps.GetN() > 0)
    {
        perception = DynamicCast<MscmApplication>(apps.Get(0))->GetPerception();
    }
    for (const char* name : {"Neighbours",
                             "NeighbourModel",
                             "SeparationMode",
                             "SensorRange",
                             "WindowBehind",
                             "WindowEdge",
                             "WindowRear"})
    {
        const bool perceived = std::string(name) == "NeighbourModel" ||
                               std::string(name) == "SeparationMode" ||
                               std::string(name) == "SensorRange";
        if (perceived && !perception)
        {
            continue;
        }
        StringValue value;
        (perceived ? perception : Ptr<Object>(coordination))->GetAttribute(name, value);
        knowledge += std::string(knowledge.empty() ? "" : ", ") + name + " " + value.Get();
    }
    std::cout << "predictor " << coordination->GetPredictorName() << ", benefit " << p.benefit
              << ", directions " << p.directions << ", dPred " << p.dPred << " m, channel "
              << p.channel << "\n";
    if (p.channel == "wave")
    {
        std::cout << "radio: " << p.radio << " channel, " << p.dataRate << " Mb/s, tx " << p.txPower
                  << " dBm, RxSensitivity " << p.rxSensitivity
                  << " dBm (20 MHz definition), interference floor "
                  << (p.floor == -1000.0 ? std::string("none")
                                         : RunParameters::FormatDouble(p.floor) + " dBm")
                  << "\n"
                  << "propagation: " << p.propagation << ", shadowing "
                  << (p.shadowing == 0.0
                          ? std::string("none")
                          : RunParameters::FormatDouble(p.shadowing) + " dB " +
                                (p.shadowingDistance == 0.0
                                     ? std::string("independent per frame")
                                     : "per link, decorrelation " +
                                           RunParameters::FormatDouble(p.shadowingDistance) + " m"))
                  << "\n";
        if (channelMetrics)
        {
            channelMetrics->PrintSummary(std::cout, p.radio);
        }
    }
    std::cout << "knowledge: " << knowledge << "\n"
              << "coordinations: " << total << " (" << results.activeAtEnd
              << " still in progress at the end, recorded as in_progress, not counted)\n"
              << "successful per vehicle-hour: " << ok / vehicleHours << "\n"
              << "unsuccessful per vehicle-hour: " << failed / vehicleHours << " (negotiation "
              << failedNegotiation / vehicleHours << ", execution "
              << failedExecution / vehicleHours << ")\n"
              << "successful: " << (total ? 100.0 * ok / total : 0.0) << " %\n";
    for (const auto& [name, count] : reasons)
    {
        std::cout << "  " << name << ": " << count << "\n";
    }
    std::sort(offsets.begin(), offsets.end());
    if (!offsets.empty())
    {
        std::cout << std::setprecision(2) << "intended - actual lane-change time [s]:";
        for (double q : {0.1, 0.25, 0.5, 0.75, 0.9})
        {
            // Nearest rank max(1, ceil(q n)), as the database's and the report's percentiles.
            const auto rank = std::max<size_t>(
                1,
                static_cast<size_t>(std::ceil(q * static_cast<double>(offsets.size()) - 1e-9)));
            const size_t k = std::min(offsets.size(), rank) - 1;
            std::cout << " p" << static_cast<int>(q * 100) << " " << offsets[k];
        }
        std::cout << "\n";
    }
    std::cout << "after the warm-up (the warm-up's counters: phase 'warmup' in the database):\n";
    coordination->GetMessageStatistics().Print(std::cout);
    std::cout << "since the start: trigger checks " << results.checks << ", predictions "
              << results.predictions << ", triggers " << results.triggers << "\n";
    {
        // The measured part's cost: simulated seconds per wall-clock (CPU) second.
        const double cpuTotal = Progress::Cpu();
        const double wall = results.wallSeconds - progress.warmupWall;
        const double cpu = cpuTotal - progress.warmupCpu;
        std::cout << std::setprecision(2) << "cost: wall " << results.wallSeconds << " s, CPU "
                  << cpuTotal << " s; after the warm-up wall " << wall << " s, CPU " << cpu
                  << " s, real-time factor " << (wall > 0.0 ? p.duration / wall : 0.0)
                  << " (wall), " << (cpu > 0.0 ? p.duration / cpu : 0.0) << " (CPU)\n";
    }
    if (db)
    {
        std::cout << "outcomes: " << p.db << " (run " << run.runId << ", wall "
                  << std::setprecision(1) << results.wallSeconds << " s)\n";
    }
    std::cout << std::flush;
    Simulator::Destroy();
    return 0;
}
