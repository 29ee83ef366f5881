/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/boolean.h"
#include "ns3/coordination-controller.h"
#include "ns3/double.h"
#include "ns3/highway-mobility-model.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/highway-traffic.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/test.h"

#include <cmath>
#include <vector>

using namespace ns3;

namespace
{

/// \return a populated traffic with a fixed stream for the given run number
Ptr<HighwayTraffic>
MakeTraffic(double density, bool obstacle, uint64_t run, double length = 5000.0)
{
    uint64_t oldRun = RngSeedManager::GetRun();
    RngSeedManager::SetRun(run);
    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(density));
    helper.SetTrafficAttribute("Obstacle", BooleanValue(obstacle));
    helper.SetTrafficAttribute("RoadLength", DoubleValue(length));
    helper.SetTrafficAttribute("ObstaclePosition", DoubleValue(length / 2));
    Ptr<HighwayTraffic> t = helper.Create(0);
    RngSeedManager::SetRun(oldRun);
    return t;
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Long runs at both densities and both scenarios keep every invariant.
 */
class TrafficInvariantsTestCase : public TestCase
{
  public:
    TrafficInvariantsTestCase(double density, bool obstacle, double seconds)
        : TestCase(std::string("invariants over ") + std::to_string(int(seconds)) + " s, density " +
                   std::to_string(int(density)) + (obstacle ? ", obstacle" : ", no obstacle")),
          m_density(density),
          m_obstacle(obstacle),
          m_seconds(seconds)
    {
    }

  private:
    void DoRun() override
    {
        Ptr<HighwayTraffic> traffic = MakeTraffic(m_density, m_obstacle, 1);
        TrafficState st = traffic->GetState();
        TrafficStepper stepper = traffic->GetStepper();
        const RoadGeometry& road = st.GetRoad();
        const uint32_t n = st.GetN();
        const uint32_t perLane = std::lround(m_density * 5.0);
        // The obstacle takes the place of at most one vehicle of its lane.
        NS_TEST_ASSERT_MSG_EQ((n + 1 >= 6 * perLane && n <= 6 * perLane + 1), true, "population");
        const uint32_t obstacle = traffic->GetObstacleId();
        const double sObstacle = m_obstacle ? st.GetPosition(obstacle) : 0.0;
        std::vector<double> stoppedSince(n, -1.0);
        double longestStop = 0.0;
        uint64_t passedObstacle = 0;
        uint64_t lanesChanged = 0;
        uint64_t merges = 0;
        bool truckInLeftLane = false;
        const int steps = static_cast<int>(std::lround(m_seconds * 10.0));
        for (int k = 0; k < steps; ++k)
        {
            std::vector<double> before(n);
            for (uint32_t i = 0; i < n; ++i)
            {
                before[i] = st.GetPosition(i);
            }
            stepper.Step(st);
            lanesChanged += stepper.GetLaneChanges().size();
            for (const auto& c : stepper.GetLaneChanges())
            {
                // A merge out of the blocked lane within 300 m of the obstacle.
                double d = road.Signed(sObstacle, st.GetPosition(c.index));
                merges += m_obstacle && st.GetDirection(c.index) == 0 && c.fromLane == 0 &&
                          d < 0.0 && d > -300.0;
            }
            uint32_t inLanes = 0;
            for (uint32_t gl = 0; gl < road.GetTotalLanes(); ++gl)
            {
                const auto& lane = st.GetLaneVehicles(gl);
                inLanes += lane.size();
                for (size_t r = 0; r < lane.size() && lane.size() > 1; ++r)
                {
                    uint32_t i = lane[r];
                    uint32_t l = lane[(r + 1) % lane.size()];
                    NS_TEST_ASSERT_MSG_GT(st.Gap(i, l),
                                          0.0,
                                          "overlap in lane " << gl << " at step " << k);
                }
            }
            NS_TEST_ASSERT_MSG_EQ(inLanes, n, "every vehicle in exactly one lane");
            for (uint32_t i = 0; i < n; ++i)
            {
                double v = st.GetSpeed(i);
                NS_TEST_ASSERT_MSG_EQ(std::isfinite(v) && std::isfinite(st.GetPosition(i)),
                                      true,
                                      "NaN");
                NS_TEST_ASSERT_MSG_EQ((v >= 0.0 && v <= 1.05 * st.GetDesiredSpeed(i)) ||
                                          i == obstacle,
                                      true,
                                      "speed out of [0, 1.05 v0]: " << v);
                if (st.GetParams(i).vehicleClass == VehicleParams::TRUCK && st.GetLane(i) == 2)
                {
                    truckInLeftLane = true;
                }
                if (i == obstacle)
                {
                    continue;
                }
                if (v < 0.5)
                {
                    if (stoppedSince[i] < 0)
                    {
                        stoppedSince[i] = st.GetTime();
                    }
                    longestStop = std::max(longestStop, st.GetTime() - stoppedSince[i]);
                }
                else
                {
                    stoppedSince[i] = -1.0;
                }
                if (m_obstacle && st.GetDirection(i) == 0)
                {
                    double d0 = road.Signed(sObstacle, before[i]);
                    double d1 = road.Signed(sObstacle, st.GetPosition(i));
                    passedObstacle += (d0 < 0.0 && d1 >= 0.0 && d1 < 100.0);
                }
            }
        }
        NS_TEST_ASSERT_MSG_EQ(stepper.GetOverlapCount(),
                              0u,
                              "overlaps seen by the stepper (pass-throughs included)");
        NS_TEST_ASSERT_MSG_EQ(truckInLeftLane, false, "a truck used the left lane");
        NS_TEST_ASSERT_MSG_GT(lanesChanged, n / 5 * m_seconds / 600.0, "traffic changes lanes");
        if (m_obstacle)
        {
            NS_TEST_ASSERT_MSG_EQ_TOL(st.GetPosition(obstacle), sObstacle, 1e-12, "obstacle moved");
            NS_TEST_ASSERT_MSG_EQ(st.GetLane(obstacle), 0u, "obstacle changed lanes");
            // Flow past the obstacle: at least 1000 vehicles/h over the three lanes.
            NS_TEST_ASSERT_MSG_GT(passedObstacle,
                                  1000.0 * m_seconds / 3600,
                                  "the obstacle is passed");
            // The bottleneck queues (a closed ring keeps its demand), but it is served: vehicles
            // merge out of the blocked lane steadily and nobody stands still for long.
            NS_TEST_ASSERT_MSG_GT(merges,
                                  300.0 * m_seconds / 3600,
                                  "merges out of the blocked lane");
            NS_TEST_ASSERT_MSG_LT(longestStop, 300.0, "nobody waits for ever behind the obstacle");
        }
    }

    double m_density; //!< vehicles/km/lane
    bool m_obstacle;  //!< scenario
    double m_seconds; //!< simulated time
};

/**
 * \ingroup intent-sharing-tests
 * \brief Same seed and parameters give the same state bit for bit; other runs differ.
 */
class TrafficDeterminismTestCase : public TestCase
{
  public:
    TrafficDeterminismTestCase()
        : TestCase("same run, same final state hash; another run, another state")
    {
    }

  private:
    void DoRun() override
    {
        uint64_t h[3];
        for (int k = 0; k < 3; ++k)
        {
            Ptr<HighwayTraffic> t = MakeTraffic(25.0, true, k < 2 ? 1 : 2);
            TrafficState st = t->GetState();
            TrafficStepper stepper = t->GetStepper();
            for (int s = 0; s < 1000; ++s)
            {
                stepper.Step(st);
            }
            h[k] = st.Hash();
        }
        NS_TEST_ASSERT_MSG_EQ(h[0], h[1], "same run, same hash");
        NS_TEST_ASSERT_MSG_NE(h[0], h[2], "another run, another hash");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The mobility model reports the traffic state, velocity included.
 */
class HighwayMobilityTestCase : public TestCase
{
  public:
    HighwayMobilityTestCase()
        : TestCase("mobility position and velocity match the traffic state")
    {
    }

  private:
    void CourseChange(Ptr<const MobilityModel>)
    {
        ++m_courseChanges;
    }

    void LaneChange(uint32_t, uint32_t, uint32_t, uint32_t, bool)
    {
        ++m_laneChanges;
    }

    /**
     * Half-way between two steps, each node must be where the traffic puts its vehicle
     * half-way: at the midpoint of its positions at the two steps (within the a dt^2 / 8
     * that the curvature of one step allows, at most 0.05 m at 20 m/s^2), moving at its mean
     * velocity over the step (within a dt / 2, 1 m/s) and on its lane's centre. The next
     * step comes from a copy of the traffic, so these are the traffic's own positions, not
     * a restatement of how the mobility model extrapolates.
     */
    void Check(Ptr<HighwayTraffic> traffic, NodeContainer nodes)
    {
        const TrafficState& st = traffic->GetState();
        const RoadGeometry& road = st.GetRoad();
        const double dt = traffic->GetTimeStep().GetSeconds();
        NS_TEST_ASSERT_MSG_EQ_TOL(Simulator::Now().GetSeconds() - st.GetTime(),
                                  dt / 2,
                                  1e-9,
                                  "checked half-way between two steps");
        TrafficState next = st;
        TrafficStepper stepper = traffic->GetStepper();
        stepper.Step(next);
        uint32_t moving = 0;
        for (uint32_t id = 0; id < nodes.GetN(); ++id)
        {
            Ptr<MobilityModel> m = nodes.Get(id)->GetObject<MobilityModel>();
            const Vector p = m->GetPosition();
            const Vector v = m->GetVelocity();
            const uint32_t d = st.GetDirection(id);
            const double x0 = road.X(d, st.GetPosition(id));
            const double x1 = road.X(d, next.GetPosition(id));
            if (std::abs(x1 - x0) > road.GetLength() / 2)
            {
                continue; // crosses the seam within this step
            }
            NS_TEST_ASSERT_MSG_EQ_TOL(p.x, (x0 + x1) / 2, 0.05, "x of vehicle " << id);
            NS_TEST_ASSERT_MSG_EQ_TOL(v.x, (x1 - x0) / dt, 1.0, "vx of vehicle " << id);
            NS_TEST_ASSERT_MSG_EQ_TOL(p.y, road.Y(d, st.GetLane(id)), 1e-9, "y of " << id);
            NS_TEST_ASSERT_MSG_EQ_TOL(v.y, 0.0, 1e-12, "vy");
            moving += std::abs(x1 - x0) > 0.1;
        }
        NS_TEST_ASSERT_MSG_GT(moving, nodes.GetN() / 2, "most vehicles move");
        ++m_checks;
    }

    void DoRun() override
    {
        Ptr<HighwayTraffic> traffic = MakeTraffic(15.0, false, 1, 2000.0);
        HighwayTrafficHelper helper;
        NodeContainer nodes = helper.Install(traffic);
        for (uint32_t id = 0; id < nodes.GetN(); ++id)
        {
            nodes.Get(id)->GetObject<MobilityModel>()->TraceConnectWithoutContext(
                "CourseChange",
                MakeCallback(&HighwayMobilityTestCase::CourseChange, this));
        }
        traffic->TraceConnectWithoutContext(
            "LaneChange",
            MakeCallback(&HighwayMobilityTestCase::LaneChange, this));
        traffic->Start();
        for (double t : {5.05, 30.05, 59.95})
        {
            Simulator::Schedule(Seconds(t), &HighwayMobilityTestCase::Check, this, traffic, nodes);
        }
        Simulator::Stop(Seconds(60.0));
        Simulator::Run();
        Simulator::Destroy();
        NS_TEST_ASSERT_MSG_EQ(m_checks, 3, "all checks ran");
        NS_TEST_ASSERT_MSG_GT(m_laneChanges, 0u, "lane changes happened");
        NS_TEST_ASSERT_MSG_EQ(m_courseChanges, m_laneChanges, "one course change per lane change");
    }

    int m_checks = 0;             //!< checks done
    uint32_t m_courseChanges = 0; //!< CourseChange callbacks
    uint32_t m_laneChanges = 0;   //!< LaneChange callbacks
};

/**
 * \ingroup intent-sharing-tests
 * \brief The distance between two vehicles: the minimum image along the periodic road and the
 * lateral offset of their lanes, the same from a point taken once (as the ideal channel takes
 * its sender's) as from the two identifiers.
 */
class TrafficDistanceTestCase : public TestCase
{
  public:
    TrafficDistanceTestCase()
        : TestCase("vehicle distances: minimum image, lanes, one point for many")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<HighwayTraffic> traffic = MakeTraffic(15.0, false, 1, 2000.0);
        traffic->Start();
        Simulator::Stop(Seconds(20.0));
        Simulator::Run();
        const TrafficState& st = traffic->GetState();
        const RoadGeometry& road = st.GetRoad();
        const double length = road.GetLength();
        uint32_t seam = 0;
        uint32_t sameLane = 0;
        for (uint32_t a = 0; a < st.GetN(); a += 7)
        {
            const HighwayTraffic::PlanePoint pa = traffic->GetPlanePoint(a);
            for (uint32_t b = 0; b < st.GetN(); ++b)
            {
                const uint32_t i = st.IndexOf(a);
                const uint32_t j = st.IndexOf(b);
                double dx = road.X(st.GetDirection(i), st.GetPosition(i)) -
                            road.X(st.GetDirection(j), st.GetPosition(j));
                const bool across = std::abs(dx) > length / 2;
                dx -= length * std::round(dx / length);
                const double dy = road.Y(st.GetDirection(i), st.GetLane(i)) -
                                  road.Y(st.GetDirection(j), st.GetLane(j));
                const double d = traffic->GetDistance(a, b);
                NS_TEST_ASSERT_MSG_EQ_TOL(d,
                                          std::hypot(dx, dy),
                                          1e-9,
                                          "vehicles " << a << ", " << b);
                NS_TEST_ASSERT_MSG_EQ(traffic->GetDistance(pa, b), d, "from the point, to the bit");
                NS_TEST_ASSERT_MSG_EQ_TOL(traffic->GetDistance(b, a), d, 1e-9, "symmetric");
                seam += across;
                sameLane += (dy == 0.0 && a != b);
            }
            NS_TEST_ASSERT_MSG_EQ(traffic->GetDistance(a, a), 0.0, "to itself");
        }
        NS_TEST_ASSERT_MSG_GT(seam, 100u, "pairs across the seam were checked");
        NS_TEST_ASSERT_MSG_GT(sameLane, 100u, "pairs in one lane were checked");
        Simulator::Destroy();
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Impossible populations are refused with a message.
 */
class TrafficPopulationTestCase : public TestCase
{
  public:
    TrafficPopulationTestCase()
        : TestCase("population: counts, truck lanes, desired speeds, refusals")
    {
    }

  private:
    void DoRun() override
    {
        Ptr<HighwayTraffic> t = MakeTraffic(25.0, false, 1);
        const TrafficState& st = t->GetState();
        NS_TEST_ASSERT_MSG_EQ(st.GetN(), 750u, "750 vehicles at 25 veh/km/lane");
        uint32_t trucks = 0;
        for (uint32_t i = 0; i < st.GetN(); ++i)
        {
            const VehicleParams& p = st.GetParams(i);
            double rel = st.GetDesiredSpeed(i) / p.desiredSpeed;
            NS_TEST_ASSERT_MSG_EQ((rel >= 0.8 && rel <= 1.2), true, "desired speed within 20 %");
            if (p.vehicleClass == VehicleParams::TRUCK)
            {
                ++trucks;
                NS_TEST_ASSERT_MSG_LT(st.GetLane(i), 2u, "trucks start in lanes 0 and 1");
            }
            uint32_t l = st.Leader(i);
            NS_TEST_ASSERT_MSG_GT(st.Gap(i, l), 0.0, "no overlap at start");
        }
        NS_TEST_ASSERT_MSG_EQ_TOL(trucks / 750.0, 0.2, 0.05, "truck share");
        for (double bad : {0.0, -3.0, 200.0})
        {
            Ptr<HighwayTraffic> refused = CreateObject<HighwayTraffic>();
            refused->SetAttribute("Density", DoubleValue(bad));
            const std::string error = refused->TryPopulate();
            NS_TEST_ASSERT_MSG_EQ((error.find("density") != std::string::npos),
                                  true,
                                  "density " << bad << " refused with a message: " << error);
            NS_TEST_ASSERT_MSG_EQ(refused->GetNVehicles(), 0u, "and nothing populated");
        }
        NS_TEST_ASSERT_MSG_EQ(TrafficStepper::CountLaneOverlaps(st), 0u, "no overlap at start");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief An hour of simulated traffic with coordinations: no two vehicles ever overlap.
 */
class TrafficSoakTestCase : public TestCase
{
  public:
    TrafficSoakTestCase(double density, bool obstacle, const std::string& predictor)
        : TestCase("soak: no overlap in 3600 s with " + predictor + " coordinations, density " +
                   std::to_string(int(density)) + (obstacle ? ", obstacle" : ", no obstacle")),
          m_density(density),
          m_obstacle(obstacle),
          m_predictor(predictor)
    {
    }

  private:
    void DoRun() override
    {
        Ptr<HighwayTraffic> traffic = MakeTraffic(m_density, m_obstacle, 1);
        Ptr<CoordinationController> coordination = CreateObject<CoordinationController>();
        coordination->SetAttribute("Predictor", StringValue(m_predictor));
        coordination->Install(traffic);
        traffic->Start();
        Simulator::Stop(Seconds(3600.0));
        Simulator::Run();
        NS_TEST_ASSERT_MSG_EQ(traffic->GetOverlapCount(), 0u, traffic->DescribeFirstOverlap());
        NS_TEST_ASSERT_MSG_GT(coordination->GetRecords().size(), 100u, "coordinations happened");
        NS_TEST_ASSERT_MSG_EQ(TrafficStepper::CountLaneOverlaps(traffic->GetState()), 0u, "end");
        Simulator::Destroy();
    }

    double m_density;        //!< vehicles/km/lane
    bool m_obstacle;         //!< scenario
    std::string m_predictor; //!< predictor name
};

/**
 * \ingroup intent-sharing-tests
 * \brief Highway traffic suite.
 */
class HighwayTrafficTestSuite : public TestSuite
{
  public:
    HighwayTrafficTestSuite()
        : TestSuite("intent-sharing-traffic", UNIT)
    {
        AddTestCase(new TrafficPopulationTestCase, TestCase::QUICK);
        for (double d : {15.0, 25.0})
        {
            for (bool o : {false, true})
            {
                AddTestCase(new TrafficInvariantsTestCase(d, o, 60.0), TestCase::QUICK);
                AddTestCase(new TrafficInvariantsTestCase(d, o, 600.0), TestCase::EXTENSIVE);
                for (const char* predictor : {"baseline", "baseline-ca", "intent"})
                {
                    AddTestCase(new TrafficSoakTestCase(d, o, predictor), TestCase::EXTENSIVE);
                }
            }
        }
        AddTestCase(new TrafficDeterminismTestCase, TestCase::QUICK);
        AddTestCase(new HighwayMobilityTestCase, TestCase::QUICK);
        AddTestCase(new TrafficDistanceTestCase, TestCase::QUICK);
    }
};

static HighwayTrafficTestSuite g_highwayTrafficTestSuite; //!< Static variable for registration
