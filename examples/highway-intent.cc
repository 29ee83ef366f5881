/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

/**
 * \file
 * \ingroup intent-sharing
 * The study's scenario: a periodic six-lane highway with IDM + MOBIL traffic of cars and
 * trucks, with or without an obstacle, where every vehicle checks every 100 ms whether to
 * start a coordinated lane change, with the chosen predictor (ideal channel). Prints, for the
 * time after the warm-up: vehicles, mean speed and flow per lane, lane changes per
 * vehicle-hour, successful and unsuccessful coordinations per vehicle-hour and in percent,
 * and quantiles of intended minus actual lane-change time.
 *
 *   ./ns3 run highway-intent --density=25 --predictor=intent --duration=300
 */

#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-sharing-module.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <stdexcept>
#include <vector>

using namespace ns3;

NS_LOG_COMPONENT_DEFINE("HighwayIntent");

namespace
{

/// Every parameter of a run, filled from the command line and checked before anything runs.
struct Parameters
{
    std::string scenario = "no-obstacle";  //!< no-obstacle | obstacle
    double density = 25.0;                 //!< vehicles per km per lane
    double duration = 300.0;               //!< measured time after the warm-up [s]
    double warmup = 120.0;                 //!< warm-up [s]
    double length = 5000.0;                //!< road length [m]
    double truckShare = 0.2;               //!< share of trucks
    std::string predictor = "baseline";    //!< baseline | baseline-ca | intent
    double dPred = 500.0;                  //!< intent window ahead [m]
    std::string benefit = "own-gain";      //!< own-gain | full-incentive
    std::string directions = "overtaking"; //!< overtaking | both

    /// \return an empty string if valid, else what is wrong
    std::string Validate() const
    {
        if (scenario != "no-obstacle" && scenario != "obstacle")
        {
            return "unknown --scenario=" + scenario + " (use no-obstacle or obstacle)";
        }
        if (!(density > 0.0))
        {
            return "--density must be > 0 vehicles/km/lane";
        }
        if (!(duration > 0.0))
        {
            return "--duration must be > 0 s";
        }
        if (!(warmup >= 0.0))
        {
            return "--warmup must be >= 0 s";
        }
        if (!(length > 0.0))
        {
            return "--length must be > 0 m";
        }
        if (!(truckShare >= 0.0 && truckShare <= 1.0))
        {
            return "--truckShare must be within [0, 1]";
        }
        CoordinationController::Predictor pr;
        if (!CoordinationController::ParsePredictor(predictor, pr))
        {
            return "unknown --predictor=" + predictor + " (use baseline, baseline-ca or intent)";
        }
        if (!(dPred > 0.0))
        {
            return "--dPred must be > 0 m";
        }
        if (benefit != "own-gain" && benefit != "full-incentive")
        {
            return "unknown --benefit=" + benefit + " (use own-gain or full-incentive)";
        }
        if (directions != "overtaking" && directions != "both")
        {
            return "unknown --directions=" + directions + " (use overtaking or both)";
        }
        return "";
    }
};

/// Space-mean speed per lane, sampled at every traffic step after the warm-up.
struct LaneStats
{
    std::vector<double> speedSum;  //!< sum of speeds per global lane
    std::vector<uint64_t> samples; //!< vehicle samples per global lane
    bool measuring = false;        //!< after the warm-up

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
};

} // namespace

int
main(int argc, char* argv[])
{
    Parameters p;
    CommandLine cmd(__FILE__);
    cmd.AddValue("scenario", "no-obstacle or obstacle", p.scenario);
    cmd.AddValue("density", "vehicles per km per lane", p.density);
    cmd.AddValue("duration", "measured time after the warm-up [s]", p.duration);
    cmd.AddValue("warmup", "warm-up before measuring [s]", p.warmup);
    cmd.AddValue("length", "road length [m]", p.length);
    cmd.AddValue("truckShare", "share of trucks", p.truckShare);
    cmd.AddValue("predictor", "baseline, baseline-ca or intent", p.predictor);
    cmd.AddValue("dPred", "intent predictor window ahead of the ego [m]", p.dPred);
    cmd.AddValue("benefit", "own-gain or full-incentive", p.benefit);
    cmd.AddValue("directions", "overtaking or both", p.directions);
    cmd.Parse(argc, argv);

    std::string error = p.Validate();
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
    NodeContainer vehicles = helper.Install(traffic);

    Ptr<CoordinationController> coordination = CreateObject<CoordinationController>();
    coordination->SetAttribute("Predictor", StringValue(p.predictor));
    coordination->SetAttribute("DPred", DoubleValue(p.dPred));
    coordination->SetAttribute("Benefit", StringValue(p.benefit));
    coordination->SetAttribute("Directions", StringValue(p.directions));
    coordination->Install(traffic);

    const RoadGeometry& road = traffic->GetRoad();
    LaneStats stats;
    stats.speedSum.assign(road.GetTotalLanes(), 0.0);
    stats.samples.assign(road.GetTotalLanes(), 0);
    traffic->TraceConnectWithoutContext("Step", MakeCallback(&LaneStats::Sample, &stats));
    Simulator::Schedule(Seconds(p.warmup), [&stats, traffic]() {
        traffic->ResetCounters();
        stats.measuring = true;
    });
    traffic->Start();
    Simulator::Stop(Seconds(p.warmup + p.duration));
    Simulator::Run();

    const TrafficState& st = traffic->GetState();
    uint32_t cars = 0;
    uint32_t trucks = 0;
    for (uint32_t i = 0; i < st.GetN(); ++i)
    {
        cars += st.GetParams(i).vehicleClass == VehicleParams::CAR;
        trucks += st.GetParams(i).vehicleClass == VehicleParams::TRUCK;
    }
    double vehicleHours = (cars + trucks) * p.duration / 3600.0;
    std::cout << "highway-intent: scenario " << p.scenario << ", density " << p.density
              << " veh/km/lane, road " << p.length << " m, RngRun " << RngSeedManager::GetRun()
              << "\n"
              << "vehicles: " << cars + trucks << " (" << cars << " cars, " << trucks << " trucks)"
              << (traffic->GetObstacleId() != TrafficState::NONE ? " + obstacle" : "")
              << ", warm-up " << p.warmup << " s, measured " << p.duration << " s\n"
              << "direction lane  mean speed [km/h]  flow [veh/h]\n";
    std::cout << std::fixed << std::setprecision(1);
    for (uint32_t gl = 0; gl < road.GetTotalLanes(); ++gl)
    {
        double v = stats.samples[gl] ? stats.speedSum[gl] / stats.samples[gl] * 3.6 : 0.0;
        double flow = traffic->GetCrossings()[gl] / p.duration * 3600.0;
        std::cout << std::setw(9) << gl / road.GetLanesPerDirection() << std::setw(5)
                  << gl % road.GetLanesPerDirection() << std::setw(19) << v << std::setw(14) << flow
                  << "\n";
    }
    std::cout << "lane changes per vehicle-hour: " << traffic->GetLaneChangeCount() / vehicleHours
              << "\n"
              << "overlaps (vehicle pairs of a lane, over every step since the start; must be 0): "
              << traffic->GetOverlapCount() << "\n";

    // Coordinations triggered after the warm-up and ended before the end of the run.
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
    const uint32_t total = ok + failedNegotiation + failedExecution;
    const uint32_t failed = failedNegotiation + failedExecution;
    // What the predictor and the trigger may know (CoordinationController attributes).
    std::string knowledge;
    for (const char* name :
         {"Neighbours", "NeighbourModel", "WindowBehind", "WindowEdge", "WindowRear"})
    {
        StringValue value;
        coordination->GetAttribute(name, value);
        knowledge += std::string(knowledge.empty() ? "" : ", ") + name + " " + value.Get();
    }
    std::cout << "predictor " << coordination->GetPredictorName() << ", benefit " << p.benefit
              << ", directions " << p.directions << ", dPred " << p.dPred << " m\n"
              << "knowledge: " << knowledge << "\n"
              << "coordinations: " << total << " (" << coordination->GetActive().size()
              << " still active at the end, not counted)\n"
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
            size_t k = std::min(offsets.size() - 1,
                                static_cast<size_t>(std::floor(q * (offsets.size() - 1) + 0.5)));
            std::cout << " p" << static_cast<int>(q * 100) << " " << offsets[k];
        }
        std::cout << "\n";
    }
    std::cout << "since the start: trigger checks " << coordination->GetCounters().checks
              << ", predictions " << coordination->GetCounters().predictions << ", triggers "
              << coordination->GetCounters().triggers << std::endl;
    Simulator::Destroy();
    return 0;
}
