/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/constant-speed-predictor.h"
#include "ns3/idm-model.h"
#include "ns3/lane-change-trigger.h"
#include "ns3/test.h"
#include "ns3/trigger-check.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

    /// \param set the neighbours the baseline knows
    explicit TriggerScene(TrajectoryPredictor::NeighbourSet set = TrajectoryPredictor::STUDY)
        : baseline(0.1, set)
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

  public:
    /**
     * \brief The intended lane-change time of the reference situation, computed by hand: the
     * first 0.1 s grid time at which the RV on its profile (-2 m/s^2 for 1 s from 30 m/s,
     * then 28 m/s), 10 m behind the ego's front bumper now, stays behind the ego's rear and
     * brakes no harder than b_safe (4 m/s^2) behind it, while the ego's gain (free road in
     * lane 1 against the IDM behind its leader at 24 m/s) exceeds a_th + a_bias (0.4 m/s^2).
     * The ego and its leader keep their speeds (the baseline's forecast).
     * \param rvDesiredSpeed the desired speed the trigger assumes for the RV [m/s]
     * \return the intended time [s], or -1 if none within 5 s
     */
    static double HandIntendedTime(double rvDesiredSpeed)
    {
        const VehicleParams car;
        const double sqrtAb = std::sqrt(car.maxAcceleration * car.comfortableDeceleration);
        for (int k = 0; k <= 50; ++k)
        {
            const double t = 0.1 * k;
            const double tb = std::min(t, 1.0);
            const double sRv = 990.0 + 30.0 * tb - tb * tb + (30.0 - 2.0 * tb) * (t - tb);
            const double vRv = 30.0 - 2.0 * tb;
            const double sEgo = 1000.0 + 30.0 * t;
            const double gapRv = sEgo - car.length - sRv;
            // The RV behind the ego: IDM with its approach rate vRv - 30.
            const double dynRv = vRv * car.timeGap + vRv * (vRv - 30.0) / (2.0 * sqrtAb);
            const double starRv = car.minimumGap + std::max(0.0, dynRv);
            const double accRv = car.maxAcceleration * (1.0 - std::pow(vRv / rvDesiredSpeed, 4)) -
                                 car.maxAcceleration * std::pow(starRv / gapRv, 2);
            // The ego: behind its leader (gap 35 - 6 t, approach 6 m/s) or on a free lane 1.
            const double gapLead = 1040.0 + 24.0 * t - car.length - sEgo;
            const double starEgo =
                car.minimumGap + std::max(0.0, 30.0 * car.timeGap + 30.0 * 6.0 / (2.0 * sqrtAb));
            const double freeEgo = car.maxAcceleration * (1.0 - std::pow(30.0 / 33.3, 4));
            const double gain = car.maxAcceleration * std::pow(starEgo / gapLead, 2);
            if (gapRv > 0.0 && accRv >= -car.safeDeceleration &&
                gain > car.changeThreshold + car.keepRightBias && freeEgo > -car.safeDeceleration)
            {
                return t;
            }
        }
        return -1.0;
    }

  private:
    void DoRun() override
    {
        // Both conditions hold: the trigger names the RV, the left lane and the times.
        uint32_t rv = 0;
        LaneChangeTrigger::Decision d = Reference(0.0, rv);
        NS_TEST_ASSERT_MSG_EQ(d.fire, true, "fires (reason " << int(d.reason) << ")");
        NS_TEST_ASSERT_MSG_EQ(d.rv, rv, "the RV is the left-lane follower");
        NS_TEST_ASSERT_MSG_EQ(d.targetLane, 1u, "overtaking to the left");
        NS_TEST_ASSERT_MSG_EQ_TOL(d.intendedTime, HandIntendedTime(120.0 / 3.6), 1e-9, "by hand");
        NS_TEST_ASSERT_MSG_EQ_TOL(d.obstructedTime, 0.0, 1e-9, "obstructed from now on");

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
        // The RV's deceleration would endanger its own follower, 25 m behind it: seen with
        // the extended neighbour set, which holds that follower; the study's set does not,
        // so its trigger fires.
        for (auto set : {TrajectoryPredictor::EXTENDED, TrajectoryPredictor::STUDY})
        {
            TriggerScene sc(set);
            uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
            sc.Add(0, 1040.0, 24.0, 24.0);
            sc.Add(1, 990.0, 30.0, 33.3);
            sc.Add(1, 960.0, 30.0, 33.3);
            sc.Add(1, 3000.0, 30.0, 33.3); // lane 1's leader (else the ring makes it the follower)
            LaneChangeTrigger::Decision x = sc.Check(ego);
            const bool extended = set == TrajectoryPredictor::EXTENDED;
            const LaneChangeTrigger::Reason expected =
                extended ? LaneChangeTrigger::RV_FOLLOWER : LaneChangeTrigger::FIRED;
            NS_TEST_ASSERT_MSG_EQ(x.fire, !extended, "trigger only without the follower");
            NS_TEST_ASSERT_MSG_EQ(int(x.reason), int(expected), "RV follower unsafe, if known");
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
 * \brief What the trigger assumes of a neighbour's driving model, and that it reads the type
 * table it is given.
 */
class TriggerKnowledgeTestCase : public TestCase
{
  public:
    TriggerKnowledgeTestCase()
        : TestCase("trigger: neighbours' class defaults or true desired speed; a new type table "
                   "of the same size is used")
    {
    }

  private:
    void DoRun() override
    {
        // The reference situation with an RV whose driver wants 30.5 m/s (class mean 33.3):
        // behind the ego it accelerates less, so it brakes harder for the same gap and the
        // change becomes safe later, but only if the trigger knows the true value.
        auto make = [](TriggerScene& sc) {
            uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
            sc.Add(0, 1040.0, 24.0, 24.0);
            sc.Add(1, 990.0, 30.0, 30.5);
            return ego;
        };
        TriggerScene classDefaults;
        uint32_t ego = make(classDefaults);
        LaneChangeTrigger::Decision dc = classDefaults.Check(ego);
        TriggerScene trueValues;
        make(trueValues);
        LaneChangeTrigger::Config c;
        c.neighbourModel = LaneChangeTrigger::TRUE_VALUES;
        trueValues.trigger.SetConfig(c);
        LaneChangeTrigger::Decision dt = trueValues.Check(ego);
        NS_TEST_ASSERT_MSG_EQ((dc.fire && dt.fire), true, "both fire");
        NS_TEST_ASSERT_MSG_EQ_TOL(dc.intendedTime,
                                  TriggerConditionsTestCase::HandIntendedTime(120.0 / 3.6),
                                  1e-9,
                                  "class defaults: the class mean desired speed");
        NS_TEST_ASSERT_MSG_EQ_TOL(dt.intendedTime,
                                  TriggerConditionsTestCase::HandIntendedTime(30.5),
                                  1e-9,
                                  "true values: the RV's own desired speed");
        NS_TEST_ASSERT_MSG_GT(dt.intendedTime, dc.intendedTime + 0.05, "and later");

        // The same trigger object, first with the default types, then with a table of the
        // same size whose cars tolerate only 1 m/s^2 of braking: its decision must be that of
        // a fresh trigger given the second table.
        TriggerScene sc;
        ego = make(sc);
        sc.Check(ego);
        std::vector<VehicleParams> strict = sc.world.GetTypes();
        strict[0].safeDeceleration = 1.0;
        LaneChangeTrigger::Decision reused = sc.trigger.Evaluate(sc.scene, strict, sc.stepper);
        LaneChangeTrigger fresh;
        LaneChangeTrigger::Decision first = fresh.Evaluate(sc.scene, strict, sc.stepper);
        NS_TEST_ASSERT_MSG_EQ(reused.reason, first.reason, "same decision as a fresh trigger");
        NS_TEST_ASSERT_MSG_EQ_TOL(reused.intendedTime, first.intendedTime, 1e-12, "same time");
        NS_TEST_ASSERT_MSG_NE(first.intendedTime, dc.intendedTime, "the table matters here");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The optional persistence rule (not the study's): a change that stays safe and
 * beneficial fires at the same intended time; one that stops being beneficial soon after does
 * not; the longer the persistence, the fewer the triggers; and a persistence the horizon
 * cannot hold is refused.
 */
class TriggerPersistenceTestCase : public TestCase
{
  public:
    TriggerPersistenceTestCase()
        : TestCase("trigger: persistence keeps the intended time, drops short-lived benefits")
    {
    }

  private:
    /// The reference situation with a slower car ahead in the target lane at `ahead` m.
    static LaneChangeTrigger::Decision Check(double ahead, double persistence)
    {
        TriggerScene sc;
        uint32_t ego = sc.Add(0, 1000.0, 30.0, 33.3);
        sc.Add(0, 1040.0, 24.0, 24.0);
        sc.Add(1, 990.0, 30.0, 33.3);
        if (ahead > 0.0)
        {
            sc.Add(1, ahead, 21.0, 21.0);
        }
        LaneChangeTrigger::Config c;
        c.persistence = persistence;
        sc.trigger.SetConfig(c);
        return sc.Check(ego);
    }

    void DoRun() override
    {
        // The reference: the gap to the RV keeps opening and the leader keeps closing in, so
        // the change stays safe and beneficial; the same decision with any persistence.
        const LaneChangeTrigger::Decision ref = Check(0.0, 0.0);
        NS_TEST_ASSERT_MSG_EQ(ref.fire, true, "the reference fires");
        for (double p : {0.3, 1.0})
        {
            const LaneChangeTrigger::Decision d = Check(0.0, p);
            NS_TEST_ASSERT_MSG_EQ(d.fire, true, "persistent (reason " << int(d.reason) << ")");
            NS_TEST_ASSERT_MSG_EQ_TOL(d.intendedTime, ref.intendedTime, 1e-12, "same time");
            NS_TEST_ASSERT_MSG_EQ(d.rv, ref.rv, "same RV");
        }
        // A slower car ahead in the target lane: the change is beneficial at first and stops
        // being so as the ego would close in on it; the farther it is, the longer it lasts.
        uint32_t dropped = 0;
        uint32_t kept = 0;
        for (double ahead = 1060.0; ahead <= 1400.0; ahead += 10.0)
        {
            const LaneChangeTrigger::Decision d0 = Check(ahead, 0.0);
            const LaneChangeTrigger::Decision dShort = Check(ahead, 0.3);
            const LaneChangeTrigger::Decision dLong = Check(ahead, 1.0);
            if (!d0.fire)
            {
                NS_TEST_ASSERT_MSG_EQ((dShort.fire || dLong.fire), false, "never more triggers");
                continue;
            }
            // Persistence only drops triggers, never moves or redirects them.
            for (const auto* d : {&dShort, &dLong})
            {
                if (d->fire)
                {
                    NS_TEST_ASSERT_MSG_EQ_TOL(d->intendedTime, d0.intendedTime, 1e-12, "same");
                    NS_TEST_ASSERT_MSG_EQ(d->rv, d0.rv, "same RV");
                }
                else
                {
                    NS_TEST_ASSERT_MSG_EQ(int(d->reason),
                                          int(LaneChangeTrigger::NOT_PERSISTENT),
                                          "dropped for persistence at " << ahead << " m");
                }
            }
            NS_TEST_ASSERT_MSG_EQ((dLong.fire && !dShort.fire), false, "longer drops more");
            dropped += !dLong.fire;
            kept += dLong.fire;
        }
        NS_TEST_ASSERT_MSG_GT(dropped, 0u, "some short-lived benefits were dropped");
        NS_TEST_ASSERT_MSG_GT(kept, 0u, "some lasting ones were kept");

        // The persistence must fit in the horizon after the window.
        LaneChangeTrigger::Config tc;
        TriggerCheck::Config mc;
        mc.horizon = 6.0;
        tc.persistence = 1.0;
        NS_TEST_ASSERT_MSG_EQ(TriggerCheck::Validate(tc, mc), "", "5 s + 1 s fit in 6 s");
        tc.persistence = 1.5;
        NS_TEST_ASSERT_MSG_NE(TriggerCheck::Validate(tc, mc).find("TriggerPersistence"),
                              std::string::npos,
                              "5 s + 1.5 s do not fit in 6 s");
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
        AddTestCase(new TriggerKnowledgeTestCase, TestCase::QUICK);
        AddTestCase(new TriggerPersistenceTestCase, TestCase::QUICK);
    }
};

static TriggerTestSuite g_triggerTestSuite; //!< Static variable for registration
