/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/boolean.h"
#include "ns3/constant-acceleration-predictor.h"
#include "ns3/constant-speed-predictor.h"
#include "ns3/double.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-predictor.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/test.h"
#include "ns3/uinteger.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ns3;

namespace
{

/// A one-direction, three-lane road with hand-placed vehicles.
TrafficState
MakeWorld(bool periodic, double length = 5000.0)
{
    TrafficState st(RoadGeometry(length, 3, 3.5, 1, periodic, 0.0));
    st.SetTypes({VehicleParams()});
    return st;
}

uint32_t
AddVehicle(TrafficState& st, uint32_t lane, double s, double v, double v0)
{
    TrafficState::VehicleInit init;
    init.id = st.GetN();
    init.lane = lane;
    init.position = s;
    init.speed = v;
    init.desiredSpeed = v0;
    uint32_t i = st.Add(init);
    st.SortLanes();
    return i;
}

/// \return the scene trajectory of vehicle id, or nullptr
const Trajectory*
Find(const PredictedScene& scene, uint32_t id)
{
    uint32_t k = scene.Find(id);
    return k == NO_VEHICLE ? nullptr : &scene.GetTrajectory(k);
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief The baselines: exact for constant speed (resp. acceleration), off by the expected
 * amount when a leader brakes.
 */
class BaselinePredictorTestCase : public TestCase
{
  public:
    BaselinePredictorTestCase()
        : TestCase("baseline exact at constant speed, wrong by a t^2 over 2 when a leader brakes; "
                   "baseline-ca exact at constant acceleration")
    {
    }

  private:
    void DoRun() override
    {
        TrafficStepper stepper;
        // Traffic at constant speed (frozen vehicles keep speed and lane).
        TrafficState st = MakeWorld(true);
        uint32_t ego = AddVehicle(st, 0, 1000.0, 25.0, 25.0);
        uint32_t lead = AddVehicle(st, 0, 1400.0, 22.0, 25.0);
        uint32_t left = AddVehicle(st, 1, 900.0, 30.0, 30.0);
        AddVehicle(st, 2, 3000.0, 20.0, 20.0); // not a neighbour: not predicted
        for (uint32_t i = 0; i < st.GetN(); ++i)
        {
            st.SetFrozen(i, true);
        }
        ConstantSpeedPredictor baseline;
        PredictedScene scene;
        baseline.Predict(st, ego, 5.0, scene);
        NS_TEST_ASSERT_MSG_EQ(scene.GetN(), 3u, "ego, its leader and the left-lane vehicle");
        NS_TEST_ASSERT_MSG_EQ(std::string(scene.GetSource()), "baseline", "source named");
        TrafficState future = st;
        for (int k = 0; k < 50; ++k)
        {
            stepper.Step(future);
        }
        for (uint32_t i : {ego, lead, left})
        {
            const Trajectory* tr = Find(scene, st.GetId(i));
            NS_TEST_ASSERT_MSG_NE(tr, nullptr, "predicted");
            NS_TEST_ASSERT_MSG_EQ_TOL(st.GetRoad().Signed(future.GetPosition(i), tr->At(5.0).s),
                                      0.0,
                                      1e-9,
                                      "exact");
        }

        // The leader brakes at 2 m/s^2 for 3 s: the constant-speed forecast is 9 m ahead.
        TrafficState br = MakeWorld(true);
        ego = AddVehicle(br, 0, 1000.0, 25.0, 25.0);
        lead = AddVehicle(br, 0, 1400.0, 25.0, 25.0);
        br.ImposeProfile(lead, AccelerationProfile::DecelerateThenHold(0.0, -2.0, 3.0, 3.0));
        baseline.Predict(br, ego, 5.0, scene);
        future = br;
        for (int k = 0; k < 30; ++k)
        {
            stepper.Step(future);
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(Find(scene, lead)->At(3.0).s - future.GetPosition(lead),
                                  0.5 * 2.0 * 9.0,
                                  1e-9,
                                  "baseline error = a t^2 / 2");

        // baseline-ca learns the deceleration from the speeds it observed, then is exact.
        TrafficState ca = MakeWorld(true);
        ego = AddVehicle(ca, 0, 1000.0, 25.0, 25.0);
        lead = AddVehicle(ca, 0, 1400.0, 25.0, 25.0);
        ca.ImposeProfile(lead, AccelerationProfile::DecelerateThenHold(0.0, -1.0, 10.0, 10.0));
        ConstantAccelerationPredictor cap(10, 0.1);
        for (int k = 0; k < 12; ++k)
        {
            stepper.Step(ca);
            cap.Observe(ca);
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(cap.GetHistory().EstimateAcceleration(ca.GetId(lead)),
                                  -1.0,
                                  1e-9,
                                  "least-squares estimate");
        cap.Predict(ca, ego, 5.0, scene);
        NS_TEST_ASSERT_MSG_EQ(std::string(scene.GetSource()), "baseline-ca", "source named");
        future = ca;
        for (int k = 0; k < 30; ++k)
        {
            stepper.Step(future);
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(Find(scene, lead)->At(ca.GetTime() + 3.0).s,
                                  future.GetPosition(lead),
                                  1e-6,
                                  "baseline-ca exact for constant acceleration");
        NS_TEST_ASSERT_MSG_EQ_TOL(Find(scene, lead)->At(ca.GetTime() + 3.0).v,
                                  future.GetSpeed(lead),
                                  1e-6,
                                  "and its speed");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The intent predictor is the traffic's future when nothing outside its window acts.
 */
class IntentExactTestCase : public TestCase
{
  public:
    IntentExactTestCase()
        : TestCase("intent reproduces the traffic's future exactly within a closed window")
    {
    }

  private:
    void DoRun() override
    {
        // An open road: a platoon of 3 x 8 vehicles with unequal gaps and speeds, lane
        // changes and a braking truck-like leader included; the window holds all of them.
        TrafficState st = MakeWorld(false, 20000.0);
        uint32_t ego = 0;
        for (uint32_t l = 0; l < 3; ++l)
        {
            for (uint32_t k = 0; k < 8; ++k)
            {
                double s = 1000.0 + 45.0 * k + 13.0 * l + (k % 3) * 7.0;
                double v0 = (k == 7 && l == 0) ? 18.0 : 28.0 + 2.0 * ((k + l) % 3);
                uint32_t i = AddVehicle(st, l, s, 22.0 + (k % 4), v0);
                if (l == 1 && k == 1)
                {
                    ego = i;
                }
            }
        }
        TrafficStepper stepper;
        IntentPredictor intent(stepper, 2000.0, 8);
        PredictedScene scene;
        intent.Predict(st, ego, 8.0, scene);
        NS_TEST_ASSERT_MSG_EQ(scene.GetN(), st.GetN(), "the window holds every vehicle");
        TrafficState future = st;
        uint32_t changes = 0;
        for (int k = 1; k <= 80; ++k)
        {
            stepper.Step(future);
            changes += stepper.GetLaneChanges().size();
            for (uint32_t i = 0; i < future.GetN(); ++i)
            {
                const TrajectoryPoint& p = Find(scene, future.GetId(i))->GetPoint(k);
                NS_TEST_ASSERT_MSG_EQ_TOL(p.s, future.GetPosition(i), 1e-9, "position " << i);
                NS_TEST_ASSERT_MSG_EQ_TOL(p.v, future.GetSpeed(i), 1e-9, "speed " << i);
                NS_TEST_ASSERT_MSG_EQ(p.lane, future.GetLane(i), "lane " << i);
            }
        }
        NS_TEST_ASSERT_MSG_GT(changes, 0u, "the forecast included lane changes");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The intent predictor's error comes only through its window's edge.
 */
class IntentWindowTestCase : public TestCase
{
  public:
    IntentWindowTestCase()
        : TestCase("intent error grows as dPred shrinks and vanishes with the full ring")
    {
    }

  private:
    void DoRun() override
    {
        uint64_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(3);
        HighwayTrafficHelper helper;
        helper.SetTrafficAttribute("Density", DoubleValue(25.0));
        helper.SetTrafficAttribute("Directions", UintegerValue(1));
        Ptr<HighwayTraffic> traffic = helper.Create(0);
        RngSeedManager::SetRun(oldRun);
        TrafficState st = traffic->GetState();
        TrafficStepper stepper = traffic->GetStepper();
        for (int k = 0; k < 600; ++k)
        {
            stepper.Step(st); // leave the initial state behind
        }
        TrafficState future = st;
        for (int k = 0; k < 50; ++k)
        {
            stepper.Step(future);
        }
        std::vector<double> errors;
        for (double dPred : {30.0, 150.0, 500.0, 5000.0})
        {
            IntentPredictor intent(stepper, dPred, 1000);
            PredictedScene scene;
            double sum = 0.0;
            uint32_t egos = 0;
            for (uint32_t ego = 0; ego < st.GetN(); ego += 7)
            {
                intent.Predict(st, ego, 5.0, scene);
                const Trajectory& tr = *Find(scene, st.GetId(ego));
                sum += std::abs(
                    st.GetRoad().Signed(future.GetPosition(ego), tr.At(st.GetTime() + 5.0).s));
                ++egos;
            }
            errors.push_back(sum / egos);
        }
        NS_TEST_ASSERT_MSG_GT(errors[0], errors[2], "30 m window worse than 500 m");
        NS_TEST_ASSERT_MSG_GT(errors[1], errors[2] - 1e-12, "150 m window no better than 500 m");
        NS_TEST_ASSERT_MSG_LT(errors[3], 1e-9, "whole ring: exact");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The vehicles a baseline knows: the study's set, or the extended one.
 */
class NeighbourSetTestCase : public TestCase
{
  public:
    NeighbourSetTestCase()
        : TestCase("baseline neighbours: the study's set (leader and follower in the own and "
                   "both adjacent lanes) and the extended one (plus the followers' followers)")
    {
    }

  private:
    void DoRun() override
    {
        // Three vehicles per lane on an open road, the ego in the middle of lane 1.
        TrafficState st = MakeWorld(false);
        uint32_t id[3][3];
        const double offset[3] = {0.0, 10.0, -30.0};
        for (uint32_t l = 0; l < 3; ++l)
        {
            for (uint32_t k = 0; k < 3; ++k)
            {
                id[l][k] = AddVehicle(st, l, 900.0 + 100.0 * k + offset[l], 25.0, 30.0);
            }
        }
        // Lane 0: 900, 1000, 1100; lane 1: 910, 1010 (ego), 1110; lane 2: 870, 970, 1070.
        const uint32_t ego = id[1][1];
        std::vector<uint32_t> got;
        TrajectoryPredictor::NearestNeighbours(st, ego, TrajectoryPredictor::STUDY, got);
        std::vector<uint32_t> study = {ego,
                                       id[1][2],
                                       id[1][0],
                                       id[2][2], // lane 2 (left first): 1070 ahead, 970 behind
                                       id[2][1],
                                       id[0][2], // lane 0: 1100 ahead, 1000 behind
                                       id[0][1]};
        NS_TEST_ASSERT_MSG_EQ(got.size(), study.size(), "seven vehicles");
        for (size_t k = 0; k < std::min(got.size(), study.size()); ++k)
        {
            NS_TEST_ASSERT_MSG_EQ(got[k], study[k], "vehicle " << k << " of the study's set");
        }
        TrajectoryPredictor::NearestNeighbours(st, ego, TrajectoryPredictor::EXTENDED, got);
        NS_TEST_ASSERT_MSG_EQ(got.size(), 9u, "nine with the followers' followers");
        NS_TEST_ASSERT_MSG_EQ((std::find(got.begin(), got.end(), id[0][0]) != got.end() &&
                               std::find(got.begin(), got.end(), id[2][0]) != got.end()),
                              true,
                              "the adjacent-lane followers' followers");

        // The baseline's scene holds exactly its set, from positions and speeds only.
        ConstantSpeedPredictor baseline;
        PredictedScene scene;
        baseline.Predict(st, ego, 5.0, scene);
        NS_TEST_ASSERT_MSG_EQ(scene.GetN(), 7u, "the study's set by default");
        NS_TEST_ASSERT_MSG_EQ(scene.Find(st.GetId(id[0][0])), NO_VEHICLE, "no follower's follower");
        ConstantSpeedPredictor extended(0.1, TrajectoryPredictor::EXTENDED);
        extended.Predict(st, ego, 5.0, scene);
        NS_TEST_ASSERT_MSG_EQ(scene.GetN(), 9u, "the extended set as an option");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The intent window with the default vehicles behind, and its rear-edge option.
 */
class IntentWindowMembersTestCase : public TestCase
{
  public:
    IntentWindowMembersTestCase()
        : TestCase("intent window with the default WindowBehind: the ego, one vehicle behind "
                   "per lane, everything up to dPred and one edge vehicle per lane")
    {
    }

  private:
    void DoRun() override
    {
        // Vehicles every 50 m from 0 to 1950 m in each lane of an open road; the ego at 1000 m
        // in lane 1, dPred 320 m.
        TrafficState st = MakeWorld(false, 20000.0);
        uint32_t ego = 0;
        for (uint32_t l = 0; l < 3; ++l)
        {
            for (uint32_t k = 0; k < 40; ++k)
            {
                uint32_t i = AddVehicle(st, l, 50.0 * k + 5.0 * l, 25.0, 30.0);
                if (l == 1 && k == 20)
                {
                    ego = i; // at 1005 m
                }
            }
        }
        TrafficStepper stepper;
        IntentPredictor intent(stepper, 320.0);
        PredictedScene scene;
        intent.Predict(st, ego, 5.0, scene);
        const double sEgo = st.GetPosition(ego);
        // Per lane: one behind, those ahead within 320 m, plus one edge beyond: lane 0 has
        // 1000 behind and 1050..1300 (6) ahead within 320 m (1300 - 1005 = 295) and 1350
        // beyond; lane 1: 955 behind, 1055..1305 (6), 1355; lane 2: 960 behind, 1010..1310
        // (7), 1360.
        uint32_t behind = 0;
        uint32_t ahead = 0;
        uint32_t beyond = 0;
        for (uint32_t k = 0; k < scene.GetN(); ++k)
        {
            uint32_t i = st.IndexOf(scene.GetTrajectory(k).GetVehicleId());
            double d = st.GetRoad().Signed(sEgo, st.GetPosition(i));
            behind += d <= 0.0 && i != ego;
            ahead += d > 0.0 && d <= 320.0;
            beyond += d > 320.0;
            NS_TEST_ASSERT_MSG_EQ((d >= -50.0 && d <= 370.0), true, "member " << i << " at " << d);
        }
        NS_TEST_ASSERT_MSG_EQ(behind, 3u, "one vehicle behind per lane");
        NS_TEST_ASSERT_MSG_EQ(ahead, 19u, "every vehicle up to dPred");
        NS_TEST_ASSERT_MSG_EQ(beyond, 3u, "one edge vehicle per lane");
        NS_TEST_ASSERT_MSG_EQ(scene.GetN(), 26u, "and the ego");
        NS_TEST_ASSERT_MSG_EQ(intent.GetLastWindowSize(), 26u, "window size");

        // The rearmost member behind the ego in lane 1 (955 m, 45 m behind the ego's rear at
        // the same 25 m/s, desired speed 30 m/s): the model changes its speed; as an edge
        // vehicle (WindowRear constant-speed) it keeps 25 m/s.
        const uint32_t rear = st.IndexOf(st.GetId(ego) - 1);
        intent.Predict(st, ego, 5.0, scene);
        double vModel = scene.GetTrajectory(scene.Find(st.GetId(rear))).At(5.0).v;
        intent.SetRearMotion(IntentPredictor::REAR_CONSTANT_SPEED);
        intent.Predict(st, ego, 5.0, scene);
        double vFrozen = scene.GetTrajectory(scene.Find(st.GetId(rear))).At(5.0).v;
        NS_TEST_ASSERT_MSG_EQ_TOL(st.GetPosition(rear), sEgo - 50.0, 1e-9, "the one behind");
        NS_TEST_ASSERT_MSG_NE(vModel, 25.0, "the model moves it");
        NS_TEST_ASSERT_MSG_EQ_TOL(vFrozen, 25.0, 1e-12, "constant speed at the rear edge");
        NS_TEST_ASSERT_MSG_EQ(intent.GetWindowOverlapCount(), 0u, "no overlap in the windows");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Predictor suite.
 */
class PredictorTestSuite : public TestSuite
{
  public:
    PredictorTestSuite()
        : TestSuite("intent-sharing-predictor", UNIT)
    {
        AddTestCase(new BaselinePredictorTestCase, TestCase::QUICK);
        AddTestCase(new IntentExactTestCase, TestCase::QUICK);
        AddTestCase(new IntentWindowTestCase, TestCase::QUICK);
        AddTestCase(new NeighbourSetTestCase, TestCase::QUICK);
        AddTestCase(new IntentWindowMembersTestCase, TestCase::QUICK);
    }
};

static PredictorTestSuite g_predictorTestSuite; //!< Static variable for registration
