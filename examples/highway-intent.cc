/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

/**
 * \file
 * \ingroup intent-sharing
 * The study's scenario: a periodic six-lane highway with IDM + MOBIL traffic of cars and
 * trucks, with or without an obstacle. Prints vehicles, mean speed and flow per lane and lane
 * changes per vehicle-hour, measured after the warm-up.
 *
 *   ./ns3 run highway-intent --density=25 --scenario=obstacle --duration=300
 */

#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-sharing-module.h"

#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <vector>

using namespace ns3;

NS_LOG_COMPONENT_DEFINE("HighwayIntent");

namespace
{

/// Every parameter of a run, filled from the command line and checked before anything runs.
struct Parameters
{
    std::string scenario = "no-obstacle"; //!< no-obstacle | obstacle
    double density = 25.0;                //!< vehicles per km per lane
    double duration = 300.0;              //!< measured time after the warm-up [s]
    double warmup = 120.0;                //!< warm-up [s]
    double length = 5000.0;               //!< road length [m]
    double truckShare = 0.2;              //!< share of trucks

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
    Ptr<HighwayTraffic> traffic;
    try
    {
        traffic = helper.Create();
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << "highway-intent: " << e.what() << std::endl;
        return 1;
    }
    NodeContainer vehicles = helper.Install(traffic);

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
              << std::endl;
    Simulator::Destroy();
    return 0;
}
