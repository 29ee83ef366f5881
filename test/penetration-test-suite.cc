/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/constant-speed-predictor.h"
#include "ns3/coordination-controller.h"
#include "ns3/double.h"
#include "ns3/fleet-statistics.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-predictor.h"
#include "ns3/lane-change-trigger.h"
#include "ns3/mscm-application.h"
#include "ns3/mscm-helper.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/test.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ns3;

namespace
{

/// A populated highway (RngRun 1) with its controller and the MSCM service of a share.
struct Fleet
{
    Ptr<HighwayTraffic> traffic;            //!< the traffic
    Ptr<CoordinationController> controller; //!< the controller
    NodeContainer nodes;                    //!< one node per vehicle
    MscmHelper mscm;                        //!< the MSCM set-up
    ApplicationContainer apps;              //!< the applications

    /**
     * \param length road length [m]
     * \param carShare equipped share of the cars
     * \param truckShare equipped share of the trucks
     * \param channel ideal or wave (wave: the link abstraction)
     * \param predictor the controller's predictor
     */
    Fleet(double length,
          double carShare,
          double truckShare,
          const std::string& channel = "ideal",
          const std::string& predictor = "baseline")
    {
        const uint64_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(1);
        HighwayTrafficHelper helper;
        helper.SetTrafficAttribute("Density", DoubleValue(25.0));
        helper.SetTrafficAttribute("RoadLength", DoubleValue(length));
        traffic = helper.Create(0);
        nodes = helper.Install(traffic);
        controller = CreateObject<CoordinationController>();
        controller->SetAttribute("Predictor", StringValue(predictor));
        controller->Install(traffic);
        mscm.SetChannel(channel);
        if (channel == "wave")
        {
            mscm.GetRadio().SetChannelKind("abstract");
        }
        mscm.SetPenetration(carShare, truckShare);
        apps = mscm.Install(controller, nodes);
        mscm.AssignStreams(apps, 1000);
        RngSeedManager::SetRun(oldRun);
    }

    ~Fleet()
    {
        Simulator::Destroy();
    }

    /// \return the vehicles that are not obstacles
    uint32_t Vehicles() const
    {
        const TrafficState& st = traffic->GetState();
        uint32_t n = 0;
        for (uint32_t i = 0; i < st.GetN(); ++i)
        {
            n += !st.GetParams(i).IsObstacle();
        }
        return n;
    }

    /// \return the identifiers of the equipped vehicles
    std::vector<uint32_t> Equipped() const
    {
        std::vector<uint32_t> out;
        for (uint32_t id = 0; id < traffic->GetNVehicles(); ++id)
        {
            if (mscm.IsEquipped(id))
            {
                out.push_back(id);
            }
        }
        return out;
    }
};

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Who is equipped: the share within its binomial interval, nested fleets for one seed,
 * shares by class, no application and no radio on an unequipped vehicle, and the fleet
 * registering exactly the applications on the nodes.
 */
class PenetrationDrawTestCase : public TestCase
{
  public:
    PenetrationDrawTestCase()
        : TestCase("penetration: equipped share binomial, nested by share, by class; no app or "
                   "radio on the unequipped")
    {
    }

  private:
    void DoRun() override
    {
        std::vector<std::vector<uint32_t>> sets;
        for (double share : {0.25, 0.5, 0.75})
        {
            Fleet f(5000.0, share, share);
            const double n = f.Vehicles();
            const double k = f.Equipped().size();
            // 99.9 % two-sided binomial interval (normal approximation, n ~ 750).
            NS_TEST_ASSERT_MSG_LT(std::abs(k - share * n),
                                  3.29 * std::sqrt(n * share * (1.0 - share)),
                                  "equipped " << k << " of " << n << " at share " << share);
            NS_TEST_ASSERT_MSG_EQ(f.apps.GetN(), k, "one application per equipped vehicle");
            sets.push_back(f.Equipped());
        }
        for (size_t s = 1; s < sets.size(); ++s)
        {
            NS_TEST_ASSERT_MSG_EQ(std::includes(sets[s].begin(),
                                                sets[s].end(),
                                                sets[s - 1].begin(),
                                                sets[s - 1].end()),
                                  true,
                                  "the fleet of a smaller share is part of the larger one's");
        }
        {
            Fleet f(5000.0, 1.0, 0.0);
            const TrafficState& st = f.traffic->GetState();
            uint32_t trucks = 0;
            for (uint32_t id = 0; id < st.GetN(); ++id)
            {
                const bool truck =
                    st.GetParams(st.IndexOf(id)).vehicleClass == VehicleParams::TRUCK;
                trucks += truck;
                NS_TEST_ASSERT_MSG_EQ(f.mscm.IsEquipped(id), !truck, "cars only, vehicle " << id);
            }
            NS_TEST_ASSERT_MSG_GT(trucks, 0u, "the fleet has trucks");
        }
        {
            Fleet f(2000.0, 0.5, 0.5, "wave");
            uint32_t devices = 0;
            for (uint32_t id = 0; id < f.nodes.GetN(); ++id)
            {
                Ptr<Node> node = f.nodes.Get(id);
                const bool e = f.mscm.IsEquipped(id);
                const uint32_t expected = e ? 1 : 0;
                NS_TEST_ASSERT_MSG_EQ(node->GetNApplications(), expected, "applications " << id);
                NS_TEST_ASSERT_MSG_EQ(static_cast<bool>(f.mscm.GetDevice(id)), e, "radio " << id);
                // The fleet runs exactly the applications on the nodes, by vehicle identifier.
                const Ptr<Application> app = e ? node->GetApplication(0) : nullptr;
                NS_TEST_ASSERT_MSG_EQ(Ptr<Application>(f.mscm.GetFleet()->GetApplication(id)),
                                      app,
                                      "the fleet's application of vehicle " << id);
                devices += e;
            }
            NS_TEST_ASSERT_MSG_EQ(f.mscm.GetDevices().GetN(), devices, "devices");
        }
        {
            Fleet f(2000.0, 1.0, 1.0);
            NS_TEST_ASSERT_MSG_EQ(f.mscm.GetEquipped().empty(), true, "share 1: nothing drawn");
            NS_TEST_ASSERT_MSG_EQ(f.apps.GetN(), f.Vehicles(), "share 1: every vehicle");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Runs of mixed fleets: nothing at all at share 0 (also once the fleet is disposed); at
 * 0.5 every HV and RV equipped.
 */
class PenetrationRunTestCase : public TestCase
{
  public:
    PenetrationRunTestCase()
        : TestCase("penetration: share 0 sends nothing and coordinates nothing; at 0.5 HV and "
                   "RV are equipped")
    {
    }

  private:
    void DoRun() override
    {
        {
            Fleet f(2000.0, 0.0, 0.0);
            f.traffic->Start();
            Simulator::Stop(Seconds(10.0));
            Simulator::Run();
            NS_TEST_ASSERT_MSG_EQ(f.apps.GetN(), 0, "no application");
            NS_TEST_ASSERT_MSG_EQ(f.controller->GetRecords().size(), 0, "no coordination");
            NS_TEST_ASSERT_MSG_EQ(f.mscm.GetFleet()->GetActive().size(), 0, "none active");
            uint64_t sent = 0;
            for (const MscmStatistics::PerType& t : f.controller->GetMessageStatistics().types)
            {
                sent += t.sent;
            }
            NS_TEST_ASSERT_MSG_EQ(sent, 0, "no message");
        }
        {
            // A fleet without applications lives only as long as its helper: disposed (as
            // when it is freed), it must leave the traffic's steps, which run on without it.
            Fleet f(2000.0, 0.0, 0.0);
            f.mscm.GetFleet()->Dispose();
            f.traffic->Start();
            Simulator::Stop(Seconds(1.0));
            Simulator::Run();
            NS_TEST_ASSERT_MSG_GT(f.traffic->GetState().GetStep(), 5u, "the traffic ran on");
        }
        {
            Fleet f(2000.0, 0.5, 0.5);
            std::vector<CoordinationRecord> started;
            f.controller->TraceConnectWithoutContext(
                "CoordinationStarted",
                Callback<void, const CoordinationRecord&>(
                    [&started](const CoordinationRecord& r) { started.push_back(r); }));
            f.traffic->Start();
            Simulator::Stop(Seconds(40.0));
            Simulator::Run();
            NS_TEST_ASSERT_MSG_GT(started.size(), 3u, "coordinations in a mixed fleet");
            for (const CoordinationRecord& r : started)
            {
                NS_TEST_ASSERT_MSG_EQ(f.mscm.IsEquipped(r.hv), true, "HV " << r.hv);
                NS_TEST_ASSERT_MSG_EQ(f.mscm.IsEquipped(r.rv), true, "RV " << r.rv);
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The Intent audience by distance (the delivery ratio's denominator), counted through
 * the lanes' sorted vehicles, is a count over every vehicle at each Intent sent, on a road long
 * enough for the lane windows (and their wrap across the seam) to matter, in a mixed fleet.
 */
class IntentAudienceTestCase : public TestCase
{
  public:
    IntentAudienceTestCase()
        : TestCase("penetration: the Intent audience by distance is a count over every equipped "
                   "vehicle at each Intent sent (5 km, share 0.7)")
    {
    }

  private:
    void DoRun() override
    {
        Fleet f(5000.0, 0.7, 0.7, "ideal", "intent-v2x");
        const MscmStatistics& stats = f.controller->GetMessageStatistics();
        const uint32_t bins = stats.intentsInRange.size();
        NS_TEST_ASSERT_MSG_GT(bins, 5u, "distance bins");
        std::vector<uint64_t> expected(bins, 0);
        uint64_t intents = 0;
        const TrafficState& w = f.traffic->GetState();
        const RoadGeometry& road = w.GetRoad();
        auto count = [&](uint32_t sender) {
            const uint32_t i = w.IndexOf(sender);
            const double xi = road.X(w.GetDirection(i), w.GetPosition(i));
            const double yi = road.Y(w.GetDirection(i), w.GetLane(i));
            for (uint32_t j = 0; j < w.GetN(); ++j)
            {
                if (j == i || !f.mscm.IsEquipped(w.GetId(j)) || w.GetParams(j).IsObstacle())
                {
                    continue;
                }
                const double dx = road.Signed(xi, road.X(w.GetDirection(j), w.GetPosition(j)));
                const double dy = yi - road.Y(w.GetDirection(j), w.GetLane(j));
                const auto bin =
                    static_cast<uint32_t>(std::sqrt(dx * dx + dy * dy) / stats.distanceBin);
                if (std::abs(dx) < bins * stats.distanceBin && bin < bins)
                {
                    ++expected[bin];
                }
            }
        };
        for (uint32_t k = 0; k < f.apps.GetN(); ++k)
        {
            f.apps.Get(k)->TraceConnectWithoutContext(
                "Tx",
                Callback<void, uint32_t, const MscmMessage&, uint32_t>(
                    [&](uint32_t id, const MscmMessage& m, uint32_t) {
                        if (m.type == MscmMessage::INTENT)
                        {
                            ++intents;
                            count(id);
                        }
                    }));
        }
        f.traffic->Start();
        Simulator::Stop(Seconds(2.0));
        Simulator::Run();
        NS_TEST_ASSERT_MSG_GT(intents, 300u, "Intents sent");
        uint64_t total = 0;
        for (uint32_t b = 0; b < bins; ++b)
        {
            NS_TEST_ASSERT_MSG_EQ(stats.intentsInRange[b], expected[b], "bin " << b);
            total += expected[b];
        }
        NS_TEST_ASSERT_MSG_GT(total, intents * 50, "receivers in range per Intent");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The trigger with an unequipped V_adj, and the intent predictor with an unequipped
 * window member.
 */
class PenetrationKnowledgeTestCase : public TestCase
{
  public:
    PenetrationKnowledgeTestCase()
        : TestCase("penetration: no RV without the service; intent moves the unequipped at "
                   "constant speed")
    {
    }

  private:
    void DoRun() override
    {
        // The trigger's reference situation: stuck behind a slower car, an RV right behind
        // in the left lane.
        TrafficState world(RoadGeometry(5000.0, 3, 3.5, 1, true, 0.0));
        world.SetTypes({VehicleParams()});
        auto add = [&world](uint32_t lane, double s, double v, double v0) {
            TrafficState::VehicleInit init;
            init.id = world.GetN();
            init.lane = lane;
            init.position = s;
            init.speed = v;
            init.desiredSpeed = v0;
            uint32_t i = world.Add(init);
            world.SortLanes();
            return i;
        };
        const uint32_t ego = add(0, 1000.0, 30.0, 33.3);
        const uint32_t leader = add(0, 1040.0, 24.0, 24.0);
        const uint32_t rv = add(1, 990.0, 30.0, 33.3);
        TrafficStepper stepper;
        ConstantSpeedPredictor baseline(0.1);
        PredictedScene scene;
        LaneChangeTrigger trigger;
        baseline.Predict(world, ego, 6.0, scene);
        NS_TEST_ASSERT_MSG_EQ(trigger.Evaluate(scene, world.GetTypes(), stepper).reason,
                              LaneChangeTrigger::FIRED,
                              "every vehicle equipped");
        std::vector<uint8_t> equipped(3, 1);
        equipped[leader] = 0;
        trigger.SetEquipped(&equipped);
        NS_TEST_ASSERT_MSG_EQ(trigger.Evaluate(scene, world.GetTypes(), stepper).reason,
                              LaneChangeTrigger::FIRED,
                              "the leader unequipped: the RV can still be asked");
        equipped[leader] = 1;
        equipped[rv] = 0;
        const LaneChangeTrigger::Decision d = trigger.Evaluate(scene, world.GetTypes(), stepper);
        NS_TEST_ASSERT_MSG_EQ(d.fire, false, "no one to ask");
        NS_TEST_ASSERT_MSG_EQ(d.reason, LaneChangeTrigger::RV_UNEQUIPPED, "V_adj unequipped");

        // The intent predictor: a free vehicle ahead below its desired speed accelerates
        // in the traffic's model, and keeps its speed when unequipped (no plan to share).
        TrafficState road(RoadGeometry(5000.0, 3, 3.5, 1, true, 0.0));
        road.SetTypes({VehicleParams()});
        TrafficState::VehicleInit a;
        a.id = 0;
        a.lane = 1;
        a.position = 1000.0;
        a.speed = 25.0;
        a.desiredSpeed = 25.0;
        road.Add(a);
        TrafficState::VehicleInit b = a;
        b.id = 1;
        b.position = 1200.0;
        b.speed = 20.0;
        b.desiredSpeed = 33.0;
        road.Add(b);
        road.SortLanes();
        IntentPredictor intent(stepper, 500.0, 1);
        for (uint8_t e : {1, 0})
        {
            std::vector<uint8_t> fleet = {1, e};
            intent.SetEquipped(&fleet);
            intent.Predict(road, road.IndexOf(0), 4.0, scene);
            const Trajectory& t = scene.GetTrajectory(scene.Find(1));
            const double v = t.GetPoint(t.GetN() - 1).v;
            if (e)
            {
                NS_TEST_ASSERT_MSG_GT(v, 22.0, "equipped: its plan accelerates");
            }
            else
            {
                NS_TEST_ASSERT_MSG_EQ_TOL(v, 20.0, 1e-12, "unequipped: constant speed");
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief FleetStatistics: the figures per class and equipment of a hand-made state.
 */
class FleetStatisticsTestCase : public TestCase
{
  public:
    FleetStatisticsTestCase()
        : TestCase("FleetStatistics: vehicles, vehicle-hours, mean speed and lane changes per "
                   "class and equipment")
    {
    }

  private:
    void DoRun() override
    {
        TrafficState st(RoadGeometry(5000.0, 3, 3.5, 1, true, 0.0));
        VehicleParams car;
        VehicleParams truck;
        truck.vehicleClass = VehicleParams::TRUCK;
        VehicleParams obstacle;
        obstacle.vehicleClass = VehicleParams::OBSTACLE;
        st.SetTypes({car, truck, obstacle});
        const double speeds[] = {20.0, 30.0, 25.0, 0.0};
        const uint32_t types[] = {0, 0, 1, 2};
        for (uint32_t id = 0; id < 4; ++id)
        {
            TrafficState::VehicleInit init;
            init.id = id;
            init.type = types[id];
            init.lane = 0;
            init.position = 100.0 * (id + 1);
            init.speed = speeds[id];
            init.desiredSpeed = 30.0;
            st.Add(init);
        }
        st.SortLanes();
        // Car 0 equipped, car 1 and the truck not.
        FleetStatistics f(st, {1, 0, 0, 0});
        f.Sample(st);
        st.SetKinematics(st.IndexOf(0), st.GetPosition(st.IndexOf(0)), 22.0, 0.0);
        f.Sample(st);
        f.CountLaneChange(0);
        f.CountLaneChange(2);
        f.CountLaneChange(2);
        f.CountLaneChange(3); // the obstacle: not counted
        const std::vector<FleetStatistics::Group> g = f.GetGroups();
        NS_TEST_ASSERT_MSG_EQ(g.size(), 3, "car unequipped, car equipped, truck unequipped");
        NS_TEST_ASSERT_MSG_EQ(g[0].equipped, false, "first: unequipped cars");
        NS_TEST_ASSERT_MSG_EQ(g[0].vehicles, 1, "one unequipped car");
        NS_TEST_ASSERT_MSG_EQ_TOL(g[0].MeanSpeed(), 30.0, 1e-12, "car 1");
        NS_TEST_ASSERT_MSG_EQ(g[0].laneChanges, 0, "car 1 kept its lane");
        NS_TEST_ASSERT_MSG_EQ(g[1].equipped, true, "second: equipped cars");
        NS_TEST_ASSERT_MSG_EQ_TOL(g[1].MeanSpeed(), 21.0, 1e-12, "car 0 at 20 then 22 m/s");
        NS_TEST_ASSERT_MSG_EQ(g[1].laneChanges, 1, "car 0 changed once");
        NS_TEST_ASSERT_MSG_EQ_TOL(g[1].VehicleHours(0.1), 0.2 / 3600.0, 1e-15, "2 samples");
        NS_TEST_ASSERT_MSG_EQ(g[2].vehicleClass, VehicleParams::TRUCK, "third: trucks");
        NS_TEST_ASSERT_MSG_EQ(g[2].laneChanges, 2, "the truck changed twice");
        FleetStatistics all(st, {});
        NS_TEST_ASSERT_MSG_EQ(all.GetGroups().size(), 2, "no flags: every vehicle equipped");
        NS_TEST_ASSERT_MSG_EQ(all.GetGroups()[0].vehicles, 2, "two equipped cars");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Mixed fleets: who is equipped and what that changes.
 */
class PenetrationTestSuite : public TestSuite
{
  public:
    PenetrationTestSuite()
        : TestSuite("intent-sharing-penetration", UNIT)
    {
        AddTestCase(new PenetrationDrawTestCase, TestCase::QUICK);
        AddTestCase(new PenetrationKnowledgeTestCase, TestCase::QUICK);
        AddTestCase(new FleetStatisticsTestCase, TestCase::QUICK);
        AddTestCase(new PenetrationRunTestCase, TestCase::QUICK);
        AddTestCase(new IntentAudienceTestCase, TestCase::QUICK);
    }
};

static PenetrationTestSuite g_penetrationTestSuite; //!< Static variable for registration
