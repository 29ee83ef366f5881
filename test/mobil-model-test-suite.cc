/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/mobil-model.h"
#include "ns3/test.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

using namespace ns3;

namespace
{

/// A hand-built one-direction, three-lane open road.
struct Scene
{
    TrafficState state{RoadGeometry(10000.0, 3, 3.5, 1, false, 0.0)};
    TrafficStepper stepper;
    uint32_t nextId = 0;

    explicit Scene(double politeness = 0.2, double bias = 0.3)
    {
        VehicleParams car;
        car.politeness = politeness;
        car.keepRightBias = bias;
        VehicleParams truck = car;
        truck.vehicleClass = VehicleParams::TRUCK;
        truck.desiredSpeed = 80.0 / 3.6;
        truck.length = 12.0;
        truck.highestLane = 1;
        state.SetTypes({car, truck});
    }

    uint32_t Add(uint32_t lane, double s, double v, uint32_t type = 0, double v0 = 120.0 / 3.6)
    {
        TrafficState::VehicleInit init;
        init.id = nextId++;
        init.type = type;
        init.desiredSpeed = v0;
        init.lane = lane;
        init.position = s;
        init.speed = v;
        uint32_t i = state.Add(init);
        state.SortLanes();
        return i;
    }
};

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Lane changes that must and must not happen in hand-built gaps.
 */
class MobilDecisionTestCase : public TestCase
{
  public:
    MobilDecisionTestCase()
        : TestCase("MOBIL benefit, safety veto, politeness, keep-right bias, trucks")
    {
    }

  private:
    void DoRun() override
    {
        // Benefit: stuck 35 m behind a slower vehicle, free lane to the left.
        {
            Scene sc;
            uint32_t ego = sc.Add(0, 100, 30);
            sc.Add(0, 140, 20, 0, 20.0);
            auto e = MobilModel::Evaluate(sc.state, sc.stepper, ego, 1);
            NS_TEST_ASSERT_MSG_EQ(e.allowed && e.safe, true, "free lane: allowed and safe");
            NS_TEST_ASSERT_MSG_GT(e.incentive, 0.0, "overtaking pays");
            NS_TEST_ASSERT_MSG_GT(e.ownGain, 3.0, "large own gain");
            // The stepper takes the change at the vehicle's next decision (phase 0: step 10).
            for (int k = 0; k < 10; ++k)
            {
                sc.stepper.Step(sc.state);
            }
            NS_TEST_ASSERT_MSG_EQ(sc.state.GetLane(ego), 1u, "the stepper changed lanes");
            NS_TEST_ASSERT_MSG_EQ(sc.stepper.GetLaneChanges().size(), 1u, "one change reported");
        }
        // Safety veto: a fast vehicle 3 m behind in the target lane.
        {
            Scene sc;
            uint32_t ego = sc.Add(0, 100, 30);
            sc.Add(0, 140, 20, 0, 20.0);
            uint32_t fast = sc.Add(1, 92, 36);
            auto e = MobilModel::Evaluate(sc.state, sc.stepper, ego, 1);
            NS_TEST_ASSERT_MSG_EQ(e.newFollower, fast, "new follower found");
            NS_TEST_ASSERT_MSG_LT(e.newFollowerAcc, -4.0, "it would brake beyond b_safe");
            NS_TEST_ASSERT_MSG_EQ(e.safe, false, "vetoed");
            for (int k = 0; k < 10; ++k)
            {
                sc.stepper.Step(sc.state);
            }
            NS_TEST_ASSERT_MSG_EQ(sc.state.GetLane(ego), 0u, "no unsafe change");
        }
        // Politeness: a gain of 1.04 m/s^2 against a loss of 1.80 m/s^2 for the new follower.
        for (double p : {0.0, 1.0})
        {
            Scene sc(p);
            uint32_t ego = sc.Add(0, 100, 30);
            sc.Add(0, 175, 28, 0, 28.0);
            sc.Add(1, 60, 30);
            auto e = MobilModel::Evaluate(sc.state, sc.stepper, ego, 1);
            NS_TEST_ASSERT_MSG_EQ(e.safe, true, "safe");
            NS_TEST_ASSERT_MSG_EQ_TOL(e.ownGain, 1.0432, 1e-3, "own gain");
            NS_TEST_ASSERT_MSG_EQ((e.incentive > 0.0), (p == 0.0), "politeness " << p);
        }
        // Keep-right bias: on a free road a car in the middle lane returns to the right...
        {
            Scene sc;
            uint32_t ego = sc.Add(1, 100, 30);
            auto right = MobilModel::Evaluate(sc.state, sc.stepper, ego, 0);
            auto left = MobilModel::Evaluate(sc.state, sc.stepper, ego, 2);
            NS_TEST_ASSERT_MSG_EQ_TOL(right.incentive, 0.2, 1e-12, "bias - threshold");
            NS_TEST_ASSERT_MSG_EQ_TOL(left.incentive, -0.4, 1e-12, "threshold + bias");
        }
        // ... but not without the bias.
        {
            Scene sc(0.2, 0.0);
            uint32_t ego = sc.Add(1, 100, 30);
            auto right = MobilModel::Evaluate(sc.state, sc.stepper, ego, 0);
            NS_TEST_ASSERT_MSG_LT(right.incentive, 0.0, "no bias, no change");
        }
        // Trucks never enter the left lane, even when it would pay.
        {
            Scene sc;
            uint32_t truck = sc.Add(1, 100, 22, 1, 80.0 / 3.6);
            sc.Add(1, 130, 15, 1, 15.0);
            auto e = MobilModel::Evaluate(sc.state, sc.stepper, truck, 2);
            NS_TEST_ASSERT_MSG_EQ(e.allowed, false, "lane 2 forbidden for trucks");
            for (int k = 0; k < 30; ++k)
            {
                sc.stepper.Step(sc.state);
                NS_TEST_ASSERT_MSG_LT(sc.state.GetLane(truck), 2u, "truck stays right");
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The keep-right rule: no passing on the right above the critical speed.
 */
class MobilKeepRightTestCase : public TestCase
{
  public:
    MobilKeepRightTestCase()
        : TestCase("no overtaking on the right above the critical speed")
    {
    }

  private:
    void DoRun() override
    {
        for (double vLeft : {22.0, 10.0})
        {
            Scene sc;
            uint32_t ego = sc.Add(0, 100, 30);
            uint32_t slow = sc.Add(1, 140, vLeft, 0, vLeft);
            double acc = sc.stepper.Acceleration(sc.state,
                                                 ego,
                                                 sc.state.GetGlobalLane(ego),
                                                 TrafficState::NONE,
                                                 TrafficState::NONE);
            double free = sc.stepper.IdmAcceleration(sc.state, ego, TrafficState::NONE);
            if (vLeft > sc.stepper.GetConfig().criticalSpeed)
            {
                NS_TEST_ASSERT_MSG_EQ_TOL(acc, -1.5, 1e-12, "brakes (at most b) behind it");
                // The rule holds over time: the ego never gets ahead of the slower vehicle.
                for (int k = 0; k < 300; ++k)
                {
                    sc.stepper.Step(sc.state);
                    if (sc.state.GetLane(ego) == 0)
                    {
                        NS_TEST_ASSERT_MSG_LT(sc.state.GetPosition(ego),
                                              sc.state.GetPosition(slow),
                                              "no passing on the right at step " << k);
                    }
                }
            }
            else
            {
                NS_TEST_ASSERT_MSG_EQ_TOL(acc, free, 1e-12, "congested: passing allowed");
            }
        }
        // Without the rule, the left lane does not matter.
        Scene sc;
        TrafficStepper::Config c;
        c.keepRightRule = false;
        sc.stepper.SetConfig(c);
        uint32_t ego = sc.Add(0, 100, 30);
        sc.Add(1, 140, 22, 0, 22.0);
        NS_TEST_ASSERT_MSG_EQ_TOL(
            sc.stepper.Acceleration(sc.state, ego, 0, TrafficState::NONE, TrafficState::NONE),
            sc.stepper.IdmAcceleration(sc.state, ego, TrafficState::NONE),
            1e-12,
            "rule off");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief MOBIL suite.
 */
class MobilModelTestSuite : public TestSuite
{
  public:
    MobilModelTestSuite()
        : TestSuite("intent-sharing-mobil", UNIT)
    {
        AddTestCase(new MobilDecisionTestCase, TestCase::QUICK);
        AddTestCase(new MobilKeepRightTestCase, TestCase::QUICK);
    }
};

static MobilModelTestSuite g_mobilModelTestSuite; //!< Static variable for registration
