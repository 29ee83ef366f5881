/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "ns3/constant-speed-predictor.h"
#include "ns3/lane-change-trigger.h"
#include "ns3/test.h"

#include <cmath>

using namespace ns3;

namespace
{

/// A hand-built one-direction, three-lane periodic road seen through the baseline predictor.
struct TriggerScene
{
    TrafficState world{RoadGeometry(5000.0, 3, 3.5, 1, true, 0.0)};
    TrafficStepper stepper;
    ConstantSpeedPredictor baseline;
    PredictedScene scene;
    LaneChangeTrigger trigger;
    double shift = 0.0; //!< moves the whole scene along the road (for the seam)

    TriggerScene()
    {
        VehicleParams car;
        VehicleParams truck = car;
        truck.vehicleClass = VehicleParams::TRUCK;
        truck.length = 12.0;
        truck.desiredSpeed = 80.0 / 3.6;
        truck.highestLane = 1;
        world.SetTypes({car, truck});
    }

    uint32_t Add(uint32_t lane, double s, double v, double v0, uint32_t type = 0)
    {
        TrafficState::VehicleInit init;
        init.id = world.GetN();
        init.type = type;
        init.lane = lane;
        init.position = s + shift;
        init.speed = v;
        init.desiredSpeed = v0;
        uint32_t i = world.Add(init);
        world.SortLanes();
        return i;
    }

    LaneChangeTrigger::Decision Check(uint32_t ego)
    {
        baseline.Predict(world, ego, 6.0, scene);
        return trigger.Evaluate(scene, world.GetTypes(), stepper);
    }
};

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Conditions 1 and 2 true and false in hand-built situations.
 */
class TriggerConditionsTestCase : public TestCase
{
  public:
    TriggerConditionsTestCase()
        : TestCase("trigger: each condition true or false, seam, trucks, the RV's follower")
    {
    }

  private:
    /// The reference situation: stuck behind a slower car, an RV right behind in the left lane.
    static LaneChangeTrigger::Decision Reference(double shift, uint32_t& rv)
    {
        TriggerScene sc;
        sc.shift = shift;
        uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
        sc.Add(0, 1040.0, 24.0, 24.0);
        rv = sc.Add(1, 990.0, 30.0, 33.3);
        return sc.Check(ego);
    }

    void DoRun() override
    {
        // Both conditions hold: the trigger names the RV, the left lane and the times.
        uint32_t rv = 0;
        LaneChangeTrigger::Decision d = Reference(0.0, rv);
        NS_TEST_ASSERT_MSG_EQ(d.fire, true, "fires (reason " << int(d.reason) << ")");
        NS_TEST_ASSERT_MSG_EQ(d.rv, rv, "the RV is the left-lane follower");
        NS_TEST_ASSERT_MSG_EQ(d.targetLane, 1u, "overtaking to the left");
        NS_TEST_ASSERT_MSG_EQ((d.intendedTime > 0.0 && d.intendedTime <= 5.0), true, "in 5 s");
        NS_TEST_ASSERT_MSG_EQ_TOL(d.completionTime, d.intendedTime, 1e-12, "instant change");
        NS_TEST_ASSERT_MSG_LT(d.obstructedTime, d.intendedTime + 1e-9, "obstructed first");

        // The same across the seam: the decision does not depend on where the seam is.
        uint32_t rv2 = 0;
        LaneChangeTrigger::Decision ds = Reference(5000.0 - 1020.0, rv2);
        NS_TEST_ASSERT_MSG_EQ(ds.fire, true, "fires across the seam");
        NS_TEST_ASSERT_MSG_EQ(ds.rv, rv2, "same RV across the seam");
        NS_TEST_ASSERT_MSG_EQ_TOL(ds.intendedTime, d.intendedTime, 1e-9, "same intended time");

        // Condition 1 false: nothing slows the ego down.
        {
            TriggerScene sc;
            uint32_t ego = sc.Add(0, 1000.0, 30.0, 30.0);
            sc.Add(1, 990.0, 30.0, 33.3);
            NS_TEST_ASSERT_MSG_EQ(sc.Check(ego).reason,
                                  LaneChangeTrigger::NOT_BENEFICIAL,
                                  "no gain");
        }
        // Condition 1 false: beneficial and already safe, no help needed.
        {
            TriggerScene sc;
            uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
            sc.Add(0, 1040.0, 24.0, 24.0);
            sc.Add(1, 900.0, 30.0, 33.3);
            NS_TEST_ASSERT_MSG_EQ(sc.Check(ego).reason, LaneChangeTrigger::FREE, "free gap");
        }
        // Condition 2 false: the RV is too fast for 1 s at -2 m/s^2 to open the gap in time.
        {
            TriggerScene sc;
            uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
            sc.Add(0, 1040.0, 24.0, 24.0);
            sc.Add(1, 900.0, 45.0, 45.0);
            LaneChangeTrigger::Decision x = sc.Check(ego);
            NS_TEST_ASSERT_MSG_EQ(x.fire, false, "no trigger");
            NS_TEST_ASSERT_MSG_EQ(x.reason, LaneChangeTrigger::INFEASIBLE, "infeasible");
        }
        // A truck may not enter the left lane: no target.
        {
            TriggerScene sc;
            uint32_t ego = sc.Add(1, 1000.0, 22.0, 22.2, 1);
            sc.Add(1, 1040.0, 15.0, 15.0, 1);
            sc.Add(2, 990.0, 30.0, 33.3);
            NS_TEST_ASSERT_MSG_EQ(sc.Check(ego).reason, LaneChangeTrigger::NO_TARGET, "truck");
        }
        // The RV's deceleration would endanger its own follower, 25 m behind it.
        {
            TriggerScene sc;
            uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
            sc.Add(0, 1040.0, 24.0, 24.0);
            sc.Add(1, 990.0, 30.0, 33.3);
            sc.Add(1, 960.0, 30.0, 33.3);
            LaneChangeTrigger::Decision x = sc.Check(ego);
            NS_TEST_ASSERT_MSG_EQ(x.fire, false, "no trigger");
            NS_TEST_ASSERT_MSG_EQ(x.reason, LaneChangeTrigger::RV_FOLLOWER, "RV follower unsafe");
        }
        // Rightward changes only when both directions may trigger.
        {
            TriggerScene sc;
            uint32_t ego = sc.Add(2, 1000.0, 30.0, 33.3);
            sc.Add(2, 1065.0, 16.0, 16.0); // below vCrit: passing on the right is allowed
            sc.Add(1, 990.0, 30.0, 33.3);
            NS_TEST_ASSERT_MSG_EQ(sc.Check(ego).reason, LaneChangeTrigger::NO_TARGET, "left only");
            LaneChangeTrigger::Config c;
            c.overtakingOnly = false;
            sc.trigger.SetConfig(c);
            LaneChangeTrigger::Decision x = sc.Check(ego);
            NS_TEST_ASSERT_MSG_EQ(x.fire,
                                  true,
                                  "rightward trigger (reason " << int(x.reason) << ")");
            NS_TEST_ASSERT_MSG_EQ(x.targetLane, 1u, "to the right");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Trigger suite.
 */
class TriggerTestSuite : public TestSuite
{
  public:
    TriggerTestSuite()
        : TestSuite("intent-sharing-trigger", UNIT)
    {
        AddTestCase(new TriggerConditionsTestCase, TestCase::QUICK);
    }
};

static TriggerTestSuite g_triggerTestSuite; //!< Static variable for registration
