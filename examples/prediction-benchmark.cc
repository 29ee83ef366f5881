/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * Benchmark of the prediction layer: the wall time that trigger checks of all vehicles every
 * 100 ms (pre-filter, predictor, trigger, coordination bookkeeping) add per simulated second,
 * for each predictor, at a given density, on one core. The traffic steps are timed apart.
 *
 *   ./ns3 --optimized run prediction-benchmark --density=25 --seconds=300
 */

#include "ns3/constant-acceleration-predictor.h"
#include "ns3/constant-speed-predictor.h"
#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-predictor.h"
#include "ns3/trigger-check.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

using namespace ns3;

int
main(int argc, char* argv[])
{
    double density = 25.0;
    double seconds = 300.0;
    double warmup = 60.0;
    std::string predictors = "baseline,baseline-ca,intent";
    bool prefilter = true;
    CommandLine cmd(__FILE__);
    cmd.AddValue("density", "vehicles per km per lane", density);
    cmd.AddValue("seconds", "simulated seconds measured", seconds);
    cmd.AddValue("warmup", "simulated seconds before measuring", warmup);
    cmd.AddValue("predictors", "comma-separated list of predictors", predictors);
    cmd.AddValue("prefilter", "use the cheap pre-filter", prefilter);
    cmd.Parse(argc, argv);
    if (!(seconds > 0.0) || warmup < 0.0)
    {
        std::cerr << "prediction-benchmark: --seconds must be > 0 and --warmup >= 0" << std::endl;
        return 1;
    }

    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(density));
    Ptr<HighwayTraffic> traffic = helper.CreateOrReport("prediction-benchmark", 0);
    if (!traffic)
    {
        return 1;
    }

    std::cout << "density " << density << " veh/km/lane, " << traffic->GetNVehicles()
              << " vehicles, checks every 100 ms, " << seconds << " simulated s after " << warmup
              << " s\n"
              << std::left << std::setw(13) << "predictor" << std::right << std::setw(16)
              << "checks [s/s]" << std::setw(16) << "traffic [s/s]" << std::setw(13)
              << "predictions" << std::setw(10) << "triggers"
              << "\n";
    std::stringstream list(predictors);
    std::string name;
    while (std::getline(list, name, ','))
    {
        TrafficState state = traffic->GetState();
        TrafficStepper stepper = traffic->GetStepper();
        std::unique_ptr<TrajectoryPredictor> predictor;
        if (name == "baseline")
        {
            predictor = std::make_unique<ConstantSpeedPredictor>();
        }
        else if (name == "baseline-ca")
        {
            predictor = std::make_unique<ConstantAccelerationPredictor>();
        }
        else if (name == "intent")
        {
            predictor = std::make_unique<IntentPredictor>(stepper);
        }
        else
        {
            std::cerr << "prediction-benchmark: unknown predictor " << name << std::endl;
            return 1;
        }
        TriggerCheck::Config mc;
        mc.prefilter = prefilter;
        TriggerCheck check(LaneChangeTrigger::Config(), mc);
        // Every vehicle checks on its own knowledge every 100 ms (no coordination starts here:
        // this measures the cost of the checks alone).
        auto checkAll = [&]() {
            predictor->Observe(state);
            if (!check.IsDue(state, stepper))
            {
                return;
            }
            for (uint32_t i = 0; i < state.GetN(); ++i)
            {
                if (TriggerCheck::IsEligible(state, i))
                {
                    check.Check(state,
                                i,
                                stepper,
                                *predictor,
                                state,
                                LaneChangeTrigger::CLASS_DEFAULTS);
                }
            }
        };
        const auto warmSteps = static_cast<uint64_t>(warmup / stepper.GetConfig().timeStep);
        const auto steps = static_cast<uint64_t>(seconds / stepper.GetConfig().timeStep);
        for (uint64_t k = 0; k < warmSteps; ++k)
        {
            stepper.Step(state);
            checkAll();
        }
        const TriggerCheck::Counters before = check.GetCounters();
        double tTraffic = 0.0;
        double tChecks = 0.0;
        for (uint64_t k = 0; k < steps; ++k)
        {
            auto t0 = std::chrono::steady_clock::now();
            stepper.Step(state);
            auto t1 = std::chrono::steady_clock::now();
            checkAll();
            auto t2 = std::chrono::steady_clock::now();
            tTraffic += std::chrono::duration<double>(t1 - t0).count();
            tChecks += std::chrono::duration<double>(t2 - t1).count();
        }
        const TriggerCheck::Counters& c = check.GetCounters();
        std::cout << std::left << std::setw(13) << name << std::right << std::fixed
                  << std::setprecision(4) << std::setw(16) << tChecks / seconds << std::setw(16)
                  << tTraffic / seconds << std::setw(13) << c.predictions - before.predictions
                  << std::setw(10) << c.triggers - before.triggers << "\n";
    }
    return 0;
}
