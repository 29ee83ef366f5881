/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * Prediction error against horizon: for sampled egos, every predictor forecasts the ego and
 * its nearest neighbours (the vehicles the baseline knows: leader and follower in the own and
 * adjacent lanes, and the adjacent followers' followers); the forecasts are compared with the
 * traffic's actual positions 1 to 5 s later. Prints the mean and 95th percentile of the
 * absolute position error per predictor and horizon.
 *
 *   ./ns3 --optimized run prediction-error --density=25
 */

#include "ns3/constant-acceleration-predictor.h"
#include "ns3/constant-speed-predictor.h"
#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-predictor.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace ns3;

int
main(int argc, char* argv[])
{
    double density = 25.0;
    double warmup = 120.0;
    uint32_t samples = 20;
    double interval = 10.0;
    uint32_t egoStride = 15;
    bool obstacle = false;
    CommandLine cmd(__FILE__);
    cmd.AddValue("density", "vehicles per km per lane", density);
    cmd.AddValue("warmup", "simulated seconds before the first sample", warmup);
    cmd.AddValue("samples", "sample times", samples);
    cmd.AddValue("interval", "simulated seconds between sample times", interval);
    cmd.AddValue("egoStride", "every egoStride-th vehicle is an ego", egoStride);
    cmd.AddValue("obstacle", "obstacle scenario", obstacle);
    cmd.Parse(argc, argv);
    if (samples == 0 || egoStride == 0 || !(interval > 0.0) || warmup < 0.0)
    {
        std::cerr << "prediction-error: --samples, --egoStride and --interval must be > 0, "
                     "--warmup >= 0"
                  << std::endl;
        return 1;
    }
    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(density));
    helper.SetTrafficAttribute("Obstacle", BooleanValue(obstacle));
    Ptr<HighwayTraffic> traffic = helper.CreateOrReport("prediction-error");
    if (!traffic)
    {
        return 1;
    }
    TrafficState state = traffic->GetState();
    TrafficStepper stepper = traffic->GetStepper();
    const double dt = stepper.GetConfig().timeStep;

    struct Named
    {
        std::string name;
        std::unique_ptr<TrajectoryPredictor> predictor;
    };

    std::vector<Named> predictors;
    predictors.push_back({"baseline", std::make_unique<ConstantSpeedPredictor>()});
    predictors.push_back({"baseline-ca", std::make_unique<ConstantAccelerationPredictor>()});
    for (double d : {100.0, 250.0, 500.0})
    {
        predictors.push_back({"intent dPred " + std::to_string(static_cast<int>(d)),
                              std::make_unique<IntentPredictor>(stepper, d)});
    }
    const uint32_t horizons = 5;
    std::vector<std::vector<std::vector<double>>> errors(
        predictors.size(),
        std::vector<std::vector<double>>(horizons));

    auto advance = [&](double seconds) {
        const auto steps = static_cast<uint64_t>(std::lround(seconds / dt));
        for (uint64_t k = 0; k < steps; ++k)
        {
            stepper.Step(state);
            for (auto& p : predictors)
            {
                p.predictor->Observe(state);
            }
        }
    };
    advance(warmup);
    PredictedScene scene;
    std::vector<uint32_t> neighbours;
    std::vector<std::vector<double>> future(horizons);
    for (uint32_t sample = 0; sample < samples; ++sample)
    {
        TrafficState ahead = state;
        TrafficStepper aheadStepper = stepper;
        for (uint32_t h = 0; h < horizons; ++h)
        {
            for (int k = 0; k < std::lround(1.0 / dt); ++k)
            {
                aheadStepper.Step(ahead);
            }
            future[h].resize(ahead.GetN());
            for (uint32_t i = 0; i < ahead.GetN(); ++i)
            {
                future[h][i] = ahead.GetPosition(i);
            }
        }
        for (uint32_t ego = sample % egoStride; ego < state.GetN(); ego += egoStride)
        {
            if (state.GetParams(ego).IsObstacle())
            {
                continue;
            }
            TrajectoryPredictor::NearestNeighbours(state,
                                                   ego,
                                                   TrajectoryPredictor::STUDY,
                                                   neighbours);
            for (size_t p = 0; p < predictors.size(); ++p)
            {
                predictors[p].predictor->Predict(state, ego, horizons, scene);
                for (uint32_t i : neighbours)
                {
                    uint32_t k = scene.Find(state.GetId(i));
                    if (k == NO_VEHICLE)
                    {
                        continue;
                    }
                    for (uint32_t h = 0; h < horizons; ++h)
                    {
                        double s = scene.GetTrajectory(k).At(state.GetTime() + h + 1.0).s;
                        errors[p][h].push_back(std::abs(state.GetRoad().Signed(future[h][i], s)));
                    }
                }
            }
        }
        advance(interval);
    }

    std::cout << "density " << density << " veh/km/lane" << (obstacle ? ", obstacle" : "") << ", "
              << samples << " sample times, absolute position error [m] of the ego and "
              << "its nearest neighbours, mean (95th percentile)\n"
              << std::left << std::setw(18) << "predictor" << std::right;
    for (uint32_t h = 0; h < horizons; ++h)
    {
        std::cout << std::setw(16) << (std::to_string(h + 1) + " s");
    }
    std::cout << "\n" << std::fixed << std::setprecision(2);
    for (size_t p = 0; p < predictors.size(); ++p)
    {
        std::cout << std::left << std::setw(18) << predictors[p].name << std::right;
        for (uint32_t h = 0; h < horizons; ++h)
        {
            std::vector<double>& e = errors[p][h];
            double mean = 0.0;
            for (double x : e)
            {
                mean += x;
            }
            mean /= std::max<size_t>(1, e.size());
            std::sort(e.begin(), e.end());
            double p95 = e.empty() ? 0.0 : e[static_cast<size_t>(0.95 * (e.size() - 1))];
            std::ostringstream cell;
            cell << std::fixed << std::setprecision(2) << mean << " (" << p95 << ")";
            std::cout << std::setw(16) << cell.str();
        }
        std::cout << "\n";
    }
    return 0;
}
