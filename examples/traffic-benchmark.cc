/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * Benchmark of the traffic core: vehicle updates (IDM, keep-right rule, integration, lane
 * order and the MOBIL decisions that are due) per second of wall time, on one core.
 *
 *   ./ns3 --optimized run traffic-benchmark --density=25 --seconds=600
 */

#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-sharing-module.h"

#include <chrono>
#include <iostream>

using namespace ns3;

int
main(int argc, char* argv[])
{
    double density = 25.0;
    double seconds = 600.0;
    bool obstacle = false;
    CommandLine cmd(__FILE__);
    cmd.AddValue("density", "vehicles per km per lane", density);
    cmd.AddValue("seconds", "simulated seconds to step", seconds);
    cmd.AddValue("obstacle", "obstacle scenario", obstacle);
    cmd.Parse(argc, argv);
    if (!(seconds > 0.0))
    {
        std::cerr << "traffic-benchmark: --seconds must be > 0" << std::endl;
        return 1;
    }

    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(density));
    helper.SetTrafficAttribute("Obstacle", BooleanValue(obstacle));
    Ptr<HighwayTraffic> traffic = helper.CreateOrReport("traffic-benchmark");
    if (!traffic)
    {
        return 1;
    }
    TrafficState state = traffic->GetState();
    TrafficStepper stepper = traffic->GetStepper();
    const auto steps = static_cast<uint64_t>(seconds / stepper.GetConfig().timeStep);
    // Warm the caches and the scratch buffers first.
    for (int k = 0; k < 100; ++k)
    {
        stepper.Step(state);
    }
    uint64_t changes = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (uint64_t k = 0; k < steps; ++k)
    {
        stepper.Step(state);
        changes += stepper.GetLaneChanges().size();
    }
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double updates = static_cast<double>(steps) * state.GetN();
    std::cout << "vehicles " << state.GetN() << ", steps " << steps << ", lane changes " << changes
              << ", overlaps " << stepper.GetOverlapCount() << ", wall " << wall << " s\n"
              << "vehicle updates per second: " << updates / wall << "\n"
              << "simulated seconds per wall second: " << seconds / wall << std::endl;
    return 0;
}
