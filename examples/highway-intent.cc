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
 * The program reads as its parts: HighwayIntentParameters (options and their checks),
 * HighwayIntentScenario (the run built from them), HighwayIntentResults (database and
 * summary).
 *
 *   ./ns3 run highway-intent --density=25 --predictor=intent --duration=300
 */

#include "highway-intent-parameters.h"
#include "highway-intent-profile.h"
#include "highway-intent-results.h"
#include "highway-intent-scenario.h"

#include "ns3/command-line.h"
#include "ns3/global-value.h"
#include "ns3/log.h"
#include "ns3/simulator.h"
#include "ns3/string.h"

#include <chrono>
#include <exception>
#include <iostream>
#include <string>

using namespace ns3;

NS_LOG_COMPONENT_DEFINE("HighwayIntent");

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
    // The event list: ns-3's binary heap rather than its default std::map, about 6 % less CPU
    // on a full run. Every ns-3 scheduler orders events alike (by time, then by insertion), so
    // the outcomes are the same bit for bit; --SchedulerType=ns3::MapScheduler chooses another.
    GlobalValue::Bind("SchedulerType", StringValue("ns3::HeapScheduler"));

    // 1. Every option is checked before anything runs or is written.
    HighwayIntentParameters p;
    CommandLine cmd(__FILE__);
    p.AddTo(cmd);
    std::string error = HighwayIntentParameters::CheckAttributeValues(argc, argv);
    if (error.empty())
    {
        cmd.Parse(argc, argv);
        error = p.Check();
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }

    // 2. The run, built from them (what only the built objects can check is refused first).
    HighwayIntentScenario scenario(p, wallStart);
    if (!scenario.Build())
    {
        return 1;
    }

    // 3. A `running` row first; everything else with `complete` at the end.
    HighwayIntentResults results(p, scenario);
    if (!results.Begin(argc, argv))
    {
        return 1;
    }
    try
    {
        scenario.Run();
    }
    catch (const std::exception& e)
    {
        results.Fail(e.what());
        return 1;
    }
    if (!results.Complete())
    {
        return 1;
    }

    // 4. The one-screen summary.
    results.PrintSummary(std::cout);
    Simulator::Destroy();
    return 0;
}
