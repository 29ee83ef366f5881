/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * Cost (and accuracy) of over-the-air intent sharing on an ideal channel: every vehicle plans
 * its own trajectory with intent-v2x from the Intents it holds and broadcasts it every
 * `refresh` seconds (staggered over the vehicles); every vehicle within `range` along the road
 * (either carriageway) receives it at once. Every `check` seconds every vehicle predicts its
 * neighbourhood with `intent` and with `intent-v2x`, as the trigger checks would without a
 * pre-filter. Prints the wall time per simulated second of each, the cost of a plan per
 * vehicle-second, and the mean error at +5 s of the predicted positions of the ego and of its
 * immediate neighbours (the baseline's vehicles), for the three predictors.
 *
 *   ./ns3 --optimized run "intent-v2x-benchmark --density=25 --seconds=30"
 */

#include "ns3/constant-speed-predictor.h"
#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-predictor.h"
#include "ns3/intent-store.h"
#include "ns3/intent-v2x-predictor.h"
#include "ns3/received-intent.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

using namespace ns3;

namespace
{

/// Wall-clock seconds of a callable.
template <typename F>
double
Timed(F&& f)
{
    auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Predicted positions at a later time, to be compared with the world then.
struct Pending
{
    double t;                  //!< time the forecast is for [s]
    uint32_t predictor;        //!< 0 baseline, 1 intent, 2 intent-v2x
    std::vector<uint32_t> ids; //!< vehicles
    std::vector<double> s;     //!< their predicted positions (unwrapped) [m]
    std::vector<uint8_t> ego;  //!< 1 for the ego
};

} // namespace

int
main(int argc, char* argv[])
{
    double density = 25.0;
    double seconds = 30.0;
    double warmup = 60.0;
    double range = 500.0;
    double refresh = 1.0;
    double check = 0.1;
    double horizon = 6.0;
    double planHorizon = 5.0;
    double pointInterval = 0.5;
    double maxAge = 1.5;
    double dPred = 500.0;
    uint32_t behind = 2;
    uint32_t sampleEvery = 10;
    CommandLine cmd(__FILE__);
    cmd.AddValue("density", "vehicles per km per lane", density);
    cmd.AddValue("seconds", "simulated seconds measured", seconds);
    cmd.AddValue("warmup", "simulated seconds of traffic before the Intents start", warmup);
    cmd.AddValue("range", "every vehicle this close along the road hears an Intent [m]", range);
    cmd.AddValue("refresh", "time between two Intents of a vehicle [s]", refresh);
    cmd.AddValue("check", "time between two predictions of a vehicle [s]", check);
    cmd.AddValue("horizon", "prediction horizon of the checks [s]", horizon);
    cmd.AddValue("planHorizon", "horizon of a plan (an Intent's trajectory) [s]", planHorizon);
    cmd.AddValue("pointInterval", "time between the points of an Intent [s]", pointInterval);
    cmd.AddValue("maxAge", "intent-v2x ignores Intents older than this [s]", maxAge);
    cmd.AddValue("dPred", "window ahead of the ego, both intent predictors [m]", dPred);
    cmd.AddValue("behind", "vehicles behind per lane, both intent predictors", behind);
    cmd.AddValue("sampleEvery", "accuracy: every n-th vehicle, once per second", sampleEvery);
    cmd.Parse(argc, argv);
    if (!(seconds > 0.0) || !(warmup >= 0.0) || !(range > 0.0) || !(refresh > 0.0) ||
        !(check > 0.0) || !(horizon >= 5.0) || !(planHorizon > 0.0) || !(pointInterval > 0.0) ||
        !(maxAge >= 0.0) || !(dPred > 0.0) || sampleEvery == 0)
    {
        std::cerr << "intent-v2x-benchmark: --seconds, --range, --refresh, --check, "
                     "--planHorizon, --pointInterval, --dPred and --sampleEvery must be > 0, "
                     "--warmup and --maxAge >= 0, --horizon >= 5"
                  << std::endl;
        return 1;
    }

    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(density));
    Ptr<HighwayTraffic> traffic = helper.CreateOrReport("intent-v2x-benchmark", 0);
    if (!traffic)
    {
        return 1;
    }
    TrafficState world = traffic->GetState();
    TrafficStepper stepper = traffic->GetStepper();
    const RoadGeometry& road = world.GetRoad();
    const double dt = stepper.GetConfig().timeStep;
    const uint32_t n = world.GetN();
    uint32_t maxId = 0;
    for (uint32_t i = 0; i < n; ++i)
    {
        maxId = std::max(maxId, world.GetId(i));
    }

    IntentPredictor intent(stepper, dPred, behind);
    IntentV2xPredictor::Config vc;
    vc.dPred = dPred;
    vc.behind = behind;
    vc.maxIntentAge = maxAge;
    IntentV2xPredictor v2x(stepper, vc);
    IntentV2xPredictor planner(stepper, vc);
    ConstantSpeedPredictor baseline(dt);
    std::vector<IntentStore> stores(maxId + 1);
    std::vector<MscmTrajectoryPoint> plan;
    PredictedScene scene;

    const auto refreshSteps = std::max<uint64_t>(1, std::lround(refresh / dt));
    const auto checkSteps = std::max<uint64_t>(1, std::lround(check / dt));
    const auto sampleSteps = std::max<uint64_t>(1, std::lround(1.0 / dt));
    const auto warmSteps = static_cast<uint64_t>(std::lround(warmup / dt));
    const auto steps = static_cast<uint64_t>(std::lround(seconds / dt));

    // Plans and broadcasts the Intents due at this step (vehicle id's turn: step + id).
    double tPlan = 0.0;
    uint64_t plans = 0;
    uint64_t deliveries = 0;
    auto broadcast = [&]() {
        const uint64_t step = world.GetStep();
        for (uint32_t i = 0; i < n; ++i)
        {
            if (world.GetParams(i).IsObstacle() || (step + world.GetId(i)) % refreshSteps != 0)
            {
                continue;
            }
            planner.SetStore(&stores[world.GetId(i)]);
            tPlan += Timed([&]() { planner.Plan(world, i, planHorizon, pointInterval, plan); });
            ++plans;
            MscmMessage m;
            m.type = MscmMessage::INTENT;
            m.timestamp = world.GetTime();
            m.source = world.GetId(i);
            m.state.direction = static_cast<uint8_t>(world.GetDirection(i));
            m.state.lane = static_cast<uint8_t>(world.GetLane(i));
            m.state.position = world.GetPosition(i);
            m.state.speed = world.GetSpeed(i);
            m.state.acceleration = world.GetAcceleration(i);
            m.state.length = world.GetLength(i);
            m.trajectory = plan;
            auto in = ReceivedIntent::Create(m, road, world.GetTypes(), dt);
            if (!in)
            {
                std::cerr << "intent-v2x-benchmark: a plan made an invalid Intent" << std::endl;
                std::exit(1);
            }
            const double si = world.GetPosition(i);
            for (uint32_t j = 0; j < n; ++j)
            {
                if (j != i && std::abs(road.Signed(si, world.GetPosition(j))) <= range)
                {
                    stores[world.GetId(j)].Add(in, world.GetTime());
                    ++deliveries;
                }
            }
        }
    };

    for (uint64_t k = 0; k < warmSteps; ++k)
    {
        stepper.Step(world);
    }
    // One refresh period to fill the stores before measuring.
    for (uint64_t k = 0; k < refreshSteps; ++k)
    {
        stepper.Step(world);
        broadcast();
    }
    tPlan = 0.0;
    plans = 0;
    deliveries = 0;

    double tIntent = 0.0;
    double tV2x = 0.0;
    uint64_t predictions = 0;
    uint64_t windowIntent = 0;
    uint64_t windowV2x = 0;
    uint64_t heard = 0;
    uint64_t held = 0;
    std::vector<Pending> pending;
    double errSum[3][2] = {{0, 0}, {0, 0}, {0, 0}}; // [predictor][neighbours, ego]
    uint64_t errN[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    // The errors are taken over the baseline's vehicles (the ego's immediate neighbours, whom
    // every predictor knows), so that the three figures compare like with like.
    std::vector<uint32_t> common;
    auto remember = [&](uint32_t predictor, const PredictedScene& sc, double t) {
        Pending p;
        p.t = t;
        p.predictor = predictor;
        for (uint32_t id : common)
        {
            const uint32_t k = sc.Find(id);
            if (k == 0xffffffffu)
            {
                continue;
            }
            p.ids.push_back(id);
            p.s.push_back(sc.GetTrajectory(k).At(t).s);
            p.ego.push_back(id == sc.GetEgo() ? 1 : 0);
        }
        pending.push_back(std::move(p));
    };

    for (uint64_t k = 0; k < steps; ++k)
    {
        stepper.Step(world);
        const double now = world.GetTime();
        // Forecasts that have come due.
        for (size_t q = 0; q < pending.size();)
        {
            if (pending[q].t > now + 1e-9)
            {
                ++q;
                continue;
            }
            const Pending& p = pending[q];
            for (size_t m = 0; m < p.ids.size(); ++m)
            {
                const uint32_t j = world.IndexOf(p.ids[m]);
                errSum[p.predictor][p.ego[m]] +=
                    std::abs(road.Signed(world.GetPosition(j), road.Wrap(p.s[m])));
                ++errN[p.predictor][p.ego[m]];
            }
            pending[q] = std::move(pending.back());
            pending.pop_back();
        }
        broadcast();
        if (world.GetStep() % refreshSteps == 0)
        {
            for (auto& st : stores)
            {
                st.Expire(now, maxAge);
            }
        }
        if (world.GetStep() % checkSteps != 0)
        {
            continue;
        }
        const bool sample = world.GetStep() % sampleSteps == 0 && now + 5.0 <= warmup + seconds;
        for (uint32_t i = 0; i < n; ++i)
        {
            if (world.GetParams(i).IsObstacle())
            {
                continue;
            }
            const bool sampled = sample && world.GetId(i) % sampleEvery == 0;
            if (sampled)
            {
                baseline.Predict(world, i, horizon, scene);
                common.clear();
                for (uint32_t m = 0; m < scene.GetN(); ++m)
                {
                    common.push_back(scene.GetTrajectory(m).GetVehicleId());
                }
                remember(0, scene, now + 5.0);
            }
            tIntent += Timed([&]() { intent.Predict(world, i, horizon, scene); });
            windowIntent += intent.GetLastWindowSize();
            if (sampled)
            {
                remember(1, scene, now + 5.0);
            }
            v2x.SetStore(&stores[world.GetId(i)]);
            tV2x += Timed([&]() { v2x.Predict(world, i, horizon, scene); });
            windowV2x += v2x.GetLastWindowSize();
            heard += v2x.GetLastHeard();
            held += stores[world.GetId(i)].GetN();
            if (sampled)
            {
                remember(2, scene, now + 5.0);
            }
            ++predictions;
        }
    }

    const double vehicleSeconds = static_cast<double>(plans) * refresh;
    std::cout << "intent-v2x-benchmark: density " << density << " veh/km/lane, " << n
              << " vehicles, " << seconds << " simulated s after " << warmup << " s; Intents every "
              << refresh << " s heard within " << range << " m; predictions every " << check
              << " s over " << horizon << " s\n"
              << std::fixed << std::setprecision(4)
              << "  intent       predictions: " << tIntent / seconds << " wall s per simulated s ("
              << 1e6 * tIntent / predictions << " us each, window " << std::setprecision(1)
              << static_cast<double>(windowIntent) / predictions << " vehicles)\n"
              << std::setprecision(4) << "  intent-v2x   predictions: " << tV2x / seconds
              << " wall s per simulated s (" << 1e6 * tV2x / predictions << " us each, window "
              << std::setprecision(1) << static_cast<double>(windowV2x) / predictions
              << " vehicles, " << static_cast<double>(heard) / predictions << " heard, "
              << static_cast<double>(held) / predictions << " Intents held)\n"
              << std::setprecision(4) << "  intent-v2x   plans: " << tPlan / seconds
              << " wall s per simulated s, " << 1e6 * tPlan / vehicleSeconds
              << " us per vehicle-second (" << 1e6 * tPlan / plans << " us per plan of "
              << planHorizon << " s, " << plan.size() << " points), " << deliveries / seconds
              << " deliveries per s\n"
              << "  mean |error| at +5 s over the baseline's vehicles [m] (neighbours / ego):\n";
    const char* names[3] = {"baseline", "intent", "intent-v2x"};
    for (uint32_t p = 0; p < 3; ++p)
    {
        std::cout << "    " << std::left << std::setw(12) << names[p] << std::right
                  << std::setprecision(3) << std::setw(9)
                  << (errN[p][0] ? errSum[p][0] / errN[p][0] : 0.0) << std::setw(9)
                  << (errN[p][1] ? errSum[p][1] / errN[p][1] : 0.0) << "   (" << errN[p][0] << " / "
                  << errN[p][1] << " samples)\n";
    }
    return 0;
}
