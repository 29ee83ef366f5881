/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/test.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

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
 * \brief The RV profile's first phase lasts exactly 1 s in steps, wherever it starts.
 */
class StepperProfileStepsTestCase : public TestCase
{
  public:
    StepperProfileStepsTestCase()
        : TestCase("the RV profile decelerates for exactly 10 steps of 0.1 s, for start times on "
                   "and off the step grid")
    {
    }

  private:
    /**
     * \param startStep the step count of the state when the profile is imposed
     * \param start the profile's start time [s]
     * \param decel output: steps with the profile's deceleration applied
     * \param active output: steps with the profile active
     * \param firstStep output: step count before the first decelerated step
     */
    static void Run(uint64_t startStep,
                    double start,
                    uint32_t& decel,
                    uint32_t& active,
                    uint64_t& firstStep)
    {
        RoadGeometry road(5000.0, 1, 3.5, 1, true, 0.0);
        TrafficState st(road);
        st.SetTypes({VehicleParams()});
        TrafficState::VehicleInit init;
        init.desiredSpeed = 30.0;
        init.speed = 30.0; // at v0 on a free road: the IDM asks for 0, the profile decides
        st.Add(init);
        st.SortLanes();
        st.SetClock(startStep * 0.1, startStep);
        st.ImposeProfile(0, AccelerationProfile::DecelerateThenHold(start, -2.0, 1.0, start + 3.0));
        TrafficStepper stepper;
        decel = 0;
        active = 0;
        firstStep = 0;
        for (int k = 0; k < 40; ++k)
        {
            const uint64_t before = st.GetStep();
            const bool on = st.GetProfile(0).IsActiveAt(st.GetTime());
            stepper.Step(st);
            if (st.GetAcceleration(0) == -2.0)
            {
                firstStep = decel == 0 ? before : firstStep;
                ++decel;
            }
            active += on;
        }
    }

    void DoRun() override
    {
        uint32_t wrongDecel = 0;
        uint32_t wrongActive = 0;
        uint32_t wrongStart = 0;
        for (uint64_t j = 0; j < 3000; ++j)
        {
            const double onGrid = j * 0.1; // the state's clock
            const double simulator = static_cast<double>(j * 100000000ULL) / 1e9; // ns clock
            // On the grid (either clock, an ulp either way), and half a step off it.
            const double starts[] = {onGrid, simulator, onGrid + 1e-12, onGrid - 1e-12};
            for (double start : starts)
            {
                uint32_t decel;
                uint32_t active;
                uint64_t first;
                Run(j, start, decel, active, first);
                wrongDecel += decel != 10;
                wrongActive += active != 30;
                wrongStart += first != j;
            }
            uint32_t decel;
            uint32_t active;
            uint64_t first;
            Run(j, onGrid + 0.05, decel, active, first);
            wrongDecel += decel != 10;
            wrongActive += active != 30;
            wrongStart += first != j + 1; // starts at the first step after its start time
        }
        NS_TEST_ASSERT_MSG_EQ(wrongDecel, 0u, "start times whose first phase is not 10 steps");
        NS_TEST_ASSERT_MSG_EQ(wrongActive, 0u, "start times whose profile is not 30 steps");
        NS_TEST_ASSERT_MSG_EQ(wrongStart, 0u, "start times that start on the wrong step");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The run-time safety invariant: overlaps are seen, counted and not hidden by the sort.
 */
class StepperOverlapTestCase : public TestCase
{
  public:
    StepperOverlapTestCase()
        : TestCase("overlaps are counted, a pass-through included; a frozen vehicle brakes for a "
                   "vehicle that cuts in unless told not to")
    {
    }

  private:
    void DoRun() override
    {
        RoadGeometry road(5000.0, 2, 3.5, 1, true, 0.0);
        VehicleParams car;
        VehicleParams obstacle = car;
        obstacle.vehicleClass = VehicleParams::OBSTACLE;

        // A vehicle frozen at 30 m/s at s = 100 m, `gap` metres (bumper to bumper) behind a
        // stopped obstacle; returns their indices (frozen, obstacle).
        auto frozenBehindObstacle = [&](TrafficState& st, double gap) {
            st.SetTypes({car, obstacle});
            TrafficState::VehicleInit init;
            init.desiredSpeed = 30.0;
            init.speed = 30.0;
            init.position = 100.0;
            const uint32_t frozen = st.Add(init);
            init.id = 1;
            init.type = 1;
            init.speed = 0.0;
            init.position = 100.0 + obstacle.length + gap;
            const uint32_t stopped = st.Add(init);
            st.SortLanes();
            st.SetFrozen(frozen, true);
            return std::make_pair(frozen, stopped);
        };

        // A frozen vehicle at 30 m/s, 20 m behind a stopped obstacle: with frozenBrake off it
        // drives through it. The sort then puts it ahead again; the counter must still see it.
        for (bool brake : {false, true})
        {
            TrafficState st(road);
            const auto [f, o] = frozenBehindObstacle(st, 20.0);
            TrafficStepper::Config cfg;
            cfg.frozenBrake = brake;
            TrafficStepper stepper(cfg);
            bool passed = false;
            for (int k = 0; k < 30; ++k)
            {
                stepper.Step(st);
                passed = passed || st.GetRoad().Signed(st.GetPosition(o), st.GetPosition(f)) > 0.0;
            }
            if (!brake)
            {
                NS_TEST_ASSERT_MSG_EQ(passed, true, "the frozen vehicle drove through");
                NS_TEST_ASSERT_MSG_GT(stepper.GetOverlapCount(), 0u, "and it was counted");
                uint64_t step;
                uint32_t rear;
                uint32_t front;
                NS_TEST_ASSERT_MSG_EQ(stepper.GetFirstOverlap(step, rear, front), true, "first");
                NS_TEST_ASSERT_MSG_EQ(rear, 0u, "the frozen vehicle is the rear one");
                NS_TEST_ASSERT_MSG_EQ(front, 1u, "the obstacle the front one");
            }
            else
            {
                NS_TEST_ASSERT_MSG_EQ(passed, false, "a braking edge vehicle stops behind it");
                NS_TEST_ASSERT_MSG_EQ(stepper.GetOverlapCount(), 0u, "no overlap");
            }
        }

        // A slight overlap: a frozen vehicle at 30 m/s, 2.9 m behind a stopped obstacle, is
        // 0.1 m into it after one step; that counts once.
        {
            TrafficState st2(road);
            frozenBehindObstacle(st2, 2.9);
            TrafficStepper::Config cfg;
            cfg.frozenBrake = false;
            TrafficStepper stepper(cfg);
            stepper.Step(st2);
            NS_TEST_ASSERT_MSG_EQ(stepper.GetOverlapCount(), 1u, "an overlap of 0.1 m counts");
        }

        // A state with two vehicles 3 m apart (front bumpers, 5 m long) overlaps.
        TrafficState st(road);
        st.SetTypes({car});
        TrafficState::VehicleInit init;
        init.desiredSpeed = 30.0;
        init.position = 100.0;
        st.Add(init);
        init.id = 1;
        init.position = 103.0;
        st.Add(init);
        init.id = 2;
        init.lane = 1;
        st.Add(init);
        st.SortLanes();
        NS_TEST_ASSERT_MSG_EQ(TrafficStepper::CountLaneOverlaps(st), 1u, "one overlapping pair");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief MoveExcept gives the vehicles it moves Move's numbers bit for bit.
 */
class StepperMoveExceptTestCase : public TestCase
{
  public:
    StepperMoveExceptTestCase()
        : TestCase("MoveExcept moves the vehicles not placed exactly as Move does (leaders, "
                   "keep-right rule, frozen, obstacles, exponents, profiles, the seam)")
    {
    }

  private:
    /// \return true if two doubles have the same bits
    static bool Same(double x, double y)
    {
        return std::memcmp(&x, &y, sizeof(double)) == 0;
    }

    void DoRun() override
    {
        RoadGeometry road(1500.0, 3, 3.5, 2, true, 3.0);
        VehicleParams car;
        VehicleParams truck = car;
        truck.vehicleClass = VehicleParams::TRUCK;
        truck.length = 12.0;
        truck.desiredSpeed = 25.0;
        truck.timeGap = 1.8;
        truck.maxAcceleration = 0.6;
        VehicleParams odd = car;
        odd.exponent = 3.0; // the scalar path of the stepper
        VehicleParams obstacle = car;
        obstacle.vehicleClass = VehicleParams::OBSTACLE;
        TrafficState world(road);
        world.SetTypes({car, truck, odd, obstacle});
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        uint32_t id = 0;
        for (uint32_t dir = 0; dir < 2; ++dir)
        {
            for (uint32_t lane = 0; lane < 3; ++lane)
            {
                for (uint32_t k = 0; k < 9; ++k)
                {
                    TrafficState::VehicleInit init;
                    init.id = id++;
                    init.type = k % 4 == 3 ? 1 : (k == 5 ? 2 : 0);
                    if (dir == 0 && lane == 0 && k == 0)
                    {
                        init.type = 3; // one obstacle
                    }
                    init.desiredSpeed = 25.0 + 12.0 * u(rng);
                    init.direction = dir;
                    init.lane = lane;
                    init.position = road.Wrap(k * 160.0 + 60.0 * u(rng) + lane * 17.0);
                    init.speed = init.type == 3 ? 0.0 : 18.0 + 14.0 * u(rng);
                    init.lanePhase = k % 5;
                    world.Add(init);
                }
            }
        }
        world.SortLanes();
        const uint32_t n = world.GetN();
        for (uint32_t i = 0; i < n; i += 7)
        {
            world.SetFrozen(i, true);
        }
        AccelerationProfile brake;
        brake.active = true;
        brake.start = 0.0;
        brake.switchTime = 2.0;
        brake.end = 4.0;
        brake.first = -2.0;
        brake.second = 0.5;
        world.ImposeProfile(4, brake);
        TrafficStepper reference;
        TrafficStepper except;
        std::vector<uint8_t> placed(n, 0);
        uint64_t compared = 0;
        uint64_t differing = 0;
        for (uint32_t step = 0; step < 300; ++step)
        {
            for (uint32_t i = 0; i < n; ++i)
            {
                placed[i] = u(rng) < 0.6;
            }
            TrafficState a = world;
            TrafficState b = world;
            reference.Move(a, false);
            except.MoveExcept(b, placed);
            for (uint32_t i = 0; i < n; ++i)
            {
                if (placed[i])
                {
                    continue;
                }
                ++compared;
                differing += !Same(a.GetPosition(i), b.GetPosition(i)) ||
                             !Same(a.GetSpeed(i), b.GetSpeed(i)) ||
                             !Same(a.GetAcceleration(i), b.GetAcceleration(i));
            }
            NS_TEST_ASSERT_MSG_EQ(a.GetTime(), b.GetTime(), "the clock advances alike");
            reference.Step(world);
        }
        NS_TEST_ASSERT_MSG_GT(compared, 5000u, "enough vehicles compared");
        NS_TEST_ASSERT_MSG_EQ(differing, 0u, "moved vehicles identical bit for bit");
        NS_TEST_ASSERT_MSG_GT(reference.GetCrossings()[0] + reference.GetCrossings()[1],
                              0u,
                              "the seam was crossed");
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
        AddTestCase(new StepperProfileStepsTestCase, TestCase::QUICK);
        AddTestCase(new StepperOverlapTestCase, TestCase::QUICK);
        AddTestCase(new StepperMoveExceptTestCase, TestCase::QUICK);
    }
};

static TrafficStepperTestSuite g_trafficStepperTestSuite; //!< Static variable for registration
