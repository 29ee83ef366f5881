/*
 * SPDX-License-Identifier: GPL-2.0-only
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

#include <cmath>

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
    return k == 0xffffffffu ? nullptr : &scene.GetTrajectory(k);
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
    }
};

static PredictorTestSuite g_predictorTestSuite; //!< Static variable for registration
