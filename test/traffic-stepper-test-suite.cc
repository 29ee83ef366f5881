/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "ns3/test.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

#include <cmath>

using namespace ns3;

/**
 * \ingroup intent-sharing-tests
 * \brief Leaders across the seam, and order kept while crossing it.
 */
class StepperSeamTestCase : public TestCase
{
  public:
    StepperSeamTestCase()
        : TestCase("a leader across x = L is found and the order survives the crossing")
    {
    }

  private:
    void DoRun() override
    {
        // One lane: no lane change may reorder the pair.
        RoadGeometry road(5000.0, 1, 3.5, 2, true, 3.0);
        TrafficState st(road);
        st.SetTypes({VehicleParams()});
        TrafficState::VehicleInit a;
        a.id = 0;
        a.desiredSpeed = 30.0;
        a.position = 4990.0;
        a.speed = 30.0;
        TrafficState::VehicleInit b = a;
        b.id = 1;
        b.position = 10.0;
        uint32_t ia = st.Add(a);
        uint32_t ib = st.Add(b);
        st.SortLanes();
        NS_TEST_ASSERT_MSG_EQ(st.Leader(ia), ib, "leader across the seam");
        NS_TEST_ASSERT_MSG_EQ(st.Follower(ib), ia, "follower across the seam");
        NS_TEST_ASSERT_MSG_EQ_TOL(st.Gap(ia, ib), 15.0, 1e-9, "gap across the seam");
        NS_TEST_ASSERT_MSG_EQ(st.LeaderAt(0, 4995.0), ib, "LeaderAt wraps");
        NS_TEST_ASSERT_MSG_EQ(st.FollowerAt(0, 5.0), ia, "FollowerAt wraps");
        TrafficStepper stepper;
        double minGap = 1e9;
        for (int k = 0; k < 100; ++k)
        {
            stepper.Step(st);
            NS_TEST_ASSERT_MSG_EQ(st.Leader(ia), ib, "order kept at step " << k);
            minGap = std::min(minGap, st.Gap(ia, ib));
        }
        NS_TEST_ASSERT_MSG_GT(minGap, 0.0, "no overlap");
        NS_TEST_ASSERT_MSG_LT(st.GetPosition(ia), 1000.0, "the follower crossed the seam too");
        NS_TEST_ASSERT_MSG_EQ(stepper.GetCrossings()[0], 1u, "one crossing counted (a)");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Ballistic integration, imposed profiles and directed lane changes.
 */
class StepperControlTestCase : public TestCase
{
  public:
    StepperControlTestCase()
        : TestCase("ballistic update, imposed profile and its release, directed change")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(5000.0, 3, 3.5, 1, true, 0.0);
        TrafficState st(road);
        VehicleParams car;
        st.SetTypes({car});
        TrafficState::VehicleInit init;
        init.desiredSpeed = 30.0;
        init.speed = 30.0; // at v0 on a free road: zero IDM acceleration
        init.position = 100.0;
        init.lane = 1;
        uint32_t i = st.Add(init);
        st.SortLanes();
        TrafficStepper::Config cfg;
        cfg.keepRightRule = false;
        TrafficStepper stepper(cfg);
        // -2 m/s^2 for 1 s, then hold: 30 -> 28 m/s, 29 m after 1 s, then 28 m/s until 3 s.
        st.ImposeProfile(i, AccelerationProfile::DecelerateThenHold(0.0, -2.0, 1.0, 3.0));
        for (int k = 0; k < 10; ++k)
        {
            stepper.Step(st);
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(st.GetSpeed(i), 28.0, 1e-9, "speed after the deceleration");
        NS_TEST_ASSERT_MSG_EQ_TOL(st.GetPosition(i), 129.0, 1e-9, "ballistic position");
        NS_TEST_ASSERT_MSG_EQ(st.GetLane(i), 1u, "no lane change under a profile");
        for (int k = 0; k < 20; ++k)
        {
            stepper.Step(st);
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(st.GetSpeed(i), 28.0, 1e-9, "held speed");
        NS_TEST_ASSERT_MSG_EQ(st.GetProfile(i).active, false, "released at its end");
        stepper.Step(st);
        NS_TEST_ASSERT_MSG_GT(st.GetSpeed(i), 28.0, "IDM again after the release");

        // Stopping within a step: the ballistic update never reverses.
        TrafficState st2(road);
        st2.SetTypes({car});
        init.speed = 0.1;
        init.lane = 0;
        uint32_t j = st2.Add(init);
        st2.SortLanes();
        st2.ImposeProfile(j, AccelerationProfile::DecelerateThenHold(0.0, -2.0, 5.0, 5.0));
        stepper.Step(st2);
        NS_TEST_ASSERT_MSG_EQ(st2.GetSpeed(j), 0.0, "stopped");
        NS_TEST_ASSERT_MSG_EQ_TOL(st2.GetPosition(j), 100.0 + 0.01 / 4.0, 1e-12, "v^2/2b");

        // Directed change: taken at the first step where it is safe and beneficial.
        TrafficState st3(road);
        st3.SetTypes({car});
        init.lane = 0;
        init.speed = 30.0;
        init.position = 100.0;
        init.lanePhase = 5;
        uint32_t h = st3.Add(init);
        init.id = 1;
        init.position = 160.0;
        init.speed = 25.0;
        init.desiredSpeed = 25.0;
        st3.Add(init);
        st3.SortLanes();
        st3.SetDirectedLane(h, 1);
        stepper.Step(st3);
        NS_TEST_ASSERT_MSG_EQ(st3.GetLane(h), 1u, "directed change at once");
        NS_TEST_ASSERT_MSG_EQ(stepper.GetLaneChanges().size(), 1u, "reported");
        NS_TEST_ASSERT_MSG_EQ(stepper.GetLaneChanges()[0].directed, true, "as directed");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Traffic stepper suite.
 */
class TrafficStepperTestSuite : public TestSuite
{
  public:
    TrafficStepperTestSuite()
        : TestSuite("intent-sharing-stepper", UNIT)
    {
        AddTestCase(new StepperSeamTestCase, TestCase::QUICK);
        AddTestCase(new StepperControlTestCase, TestCase::QUICK);
    }
};

static TrafficStepperTestSuite g_trafficStepperTestSuite; //!< Static variable for registration
