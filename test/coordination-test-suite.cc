/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "ns3/boolean.h"
#include "ns3/constant-speed-predictor.h"
#include "ns3/coordination-controller.h"
#include "ns3/coordination-manager.h"
#include "ns3/double.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/test.h"

#include <cmath>
#include <set>

using namespace ns3;

namespace
{

/// A hand-built one-direction, three-lane road with a coordination manager (baseline).
struct World
{
    TrafficState state{RoadGeometry(5000.0, 3, 3.5, 1, true, 0.0)};
    TrafficStepper stepper;
    std::unique_ptr<CoordinationManager> manager;
    std::vector<CoordinationRecord> ended;
    std::vector<CoordinationRecord> started;

    explicit World(bool bothDirections = false, double separation = 500.0)
    {
        state.SetTypes({VehicleParams()});
        LaneChangeTrigger::Config tc;
        tc.overtakingOnly = !bothDirections;
        CoordinationManager::Config mc;
        mc.separation = separation;
        manager = std::make_unique<CoordinationManager>(std::make_unique<ConstantSpeedPredictor>(),
                                                        tc,
                                                        mc);
    }

    uint32_t Add(uint32_t lane, double s, double v, double v0)
    {
        TrafficState::VehicleInit init;
        init.id = state.GetN();
        init.lane = lane;
        init.position = s;
        init.speed = v;
        init.desiredSpeed = v0;
        // MOBIL decisions at steps 5, 15, ...: out of phase with the first steps of a test.
        init.lanePhase = 5;
        uint32_t i = state.Add(init);
        state.SortLanes();
        return i;
    }

    /// One traffic step followed by the coordination logic.
    void Step()
    {
        stepper.Step(state);
        manager->AfterStep(state, stepper);
        ended.insert(ended.end(), manager->GetEnded().begin(), manager->GetEnded().end());
        started.insert(started.end(), manager->GetStarted().begin(), manager->GetStarted().end());
    }

    /// Steps until n coordinations started (at most maxSteps).
    void RunUntilStarted(size_t n, int maxSteps = 100)
    {
        for (int k = 0; k < maxSteps && started.size() < n; ++k)
        {
            Step();
        }
    }

    /// Steps until n coordinations ended (at most maxSteps).
    void RunUntilEnded(size_t n, int maxSteps = 200)
    {
        for (int k = 0; k < maxSteps && ended.size() < n; ++k)
        {
            Step();
        }
    }
};

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Hand-built coordinations and their outcomes.
 */
class CoordinationOutcomeTestCase : public TestCase
{
  public:
    CoordinationOutcomeTestCase()
        : TestCase("coordinations that succeed, time out, or whose HV changes its maneuver")
    {
    }

  private:
    void DoRun() override
    {
        // Success: the RV yields, the HV merges in front of it; the profile is released.
        {
            World w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1040.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 990.0, 30.0, 33.3);
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            if (w.started.size() < 1)
            {
                return;
            }
            const CoordinationRecord s = w.started.at(0);
            NS_TEST_ASSERT_MSG_EQ(s.hv, hv, "HV");
            NS_TEST_ASSERT_MSG_EQ(s.rv, rv, "RV");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetProfile(rv).active, true, "the RV yields");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetDirectedLane(hv), 1, "the HV is directed");
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (w.ended.size() < 1)
            {
                return;
            }
            const CoordinationRecord r = w.ended.at(0);
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::SUCCESSFUL, "successful");
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::LANE_CHANGED, "lane changed");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetLane(hv), 1u, "the HV is in the target lane");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.actualTime, r.endTime, 1e-9, "ends when it changes");
            NS_TEST_ASSERT_MSG_EQ((r.actualTime > r.triggerTime && r.actualTime <= r.timeoutTime),
                                  true,
                                  "actual time within the execution");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetProfile(rv).active, false, "profile released");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetDirectedLane(hv), -1, "HV released");
            NS_TEST_ASSERT_MSG_EQ(w.manager->IsBusy(rv), false, "RV free again");
        }
        // Timeout: an RV that cannot yield (frozen) stays alongside; the HV never gets a gap.
        {
            World w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1035.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 995.0, 24.0, 24.0);
            w.state.SetFrozen(rv, true);
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (w.ended.size() < 1)
            {
                return;
            }
            const CoordinationRecord r = w.ended.at(0);
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::UNSUCCESSFUL_EXECUTION, "failed");
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::TIMEOUT, "timeout");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.endTime, r.completionTime + 3.0, 0.1 + 1e-9, "at +3 s");
            NS_TEST_ASSERT_MSG_EQ(std::isnan(r.actualTime), true, "no lane change");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetLane(hv), 0u, "HV still in its lane");
        }
        // The maneuver stops being beneficial: the slow leader leaves the HV's lane.
        {
            World w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            uint32_t slow = w.Add(0, 1040.0, 24.0, 24.0);
            w.Add(1, 990.0, 30.0, 33.3);
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            if (w.started.size() < 1)
            {
                return;
            }
            w.state.MoveToLane(slow, 2);
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (w.ended.size() < 1)
            {
                return;
            }
            const CoordinationRecord r = w.ended.at(0);
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::UNSUCCESSFUL_EXECUTION, "failed");
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::NOT_BENEFICIAL, "not beneficial");
            NS_TEST_ASSERT_MSG_GT(r.endTime,
                                  r.intendedTime - 1e-9,
                                  "checked from the intended time");
            NS_TEST_ASSERT_MSG_EQ(w.state.GetLane(hv), 0u, "HV stays");
        }
        // The HV changes lanes elsewhere.
        {
            World w;
            uint32_t hv = w.Add(1, 1000.0, 30.0, 33.3);
            w.Add(1, 1040.0, 24.0, 24.0);
            w.Add(2, 990.0, 30.0, 33.3);
            w.Add(0, 1002.0, 30.0, 30.0); // keeps the HV from moving right by itself
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            if (w.started.size() < 1)
            {
                return;
            }
            w.state.MoveToLane(hv, 0);
            // The logic sees the change at its next call (before plain MOBIL could undo it).
            w.manager->AfterStep(w.state, w.stepper);
            w.ended.insert(w.ended.end(),
                           w.manager->GetEnded().begin(),
                           w.manager->GetEnded().end());
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(),
                                  1u,
                                  "ended (HV " << w.started[0].hv << " from lane "
                                               << w.started[0].fromLane << " at "
                                               << w.started[0].triggerTime << ")");
            if (w.ended.empty())
            {
                return;
            }
            const CoordinationRecord& r = w.ended.at(0);
            NS_TEST_ASSERT_MSG_EQ(r.reason,
                                  CoordinationRecord::CHANGED_LANES_ELSEWHERE,
                                  "elsewhere");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief An RV never takes part in two coordinations; coordinations keep their distance.
 */
class CoordinationExclusionTestCase : public TestCase
{
  public:
    CoordinationExclusionTestCase()
        : TestCase("one coordination per RV at a time; none within the separation distance")
    {
    }

  private:
    void DoRun() override
    {
        // Two HVs on both sides want the same RV (separation off to let both try).
        {
            World w(true, 0.0);
            w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1040.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 990.0, 30.0, 33.3);
            // A frozen RV keeps its speed: B's situation stays the same once A has the RV.
            w.state.SetFrozen(rv, true);
            w.Add(2, 1000.0, 30.0, 33.3);
            w.Add(2, 1065.0, 16.0, 16.0); // below vCrit: B may pass it on the right
            uint32_t busy = 0;
            for (int k = 0; k < 100; ++k)
            {
                w.Step();
                std::set<uint32_t> rvs;
                for (const CoordinationRecord& a : w.manager->GetActive())
                {
                    if (a.outcome == CoordinationRecord::EXECUTING)
                    {
                        NS_TEST_ASSERT_MSG_EQ(rvs.count(a.rv), 0u, "an RV in two coordinations");
                        rvs.insert(a.rv);
                    }
                }
            }
            for (const CoordinationRecord& r : w.ended)
            {
                if (r.reason == CoordinationRecord::RV_BUSY)
                {
                    ++busy;
                    NS_TEST_ASSERT_MSG_EQ(r.rv, rv, "the shared RV");
                    NS_TEST_ASSERT_MSG_EQ(r.outcome,
                                          CoordinationRecord::UNSUCCESSFUL_NEGOTIATION,
                                          "a negotiation failure");
                }
            }
            NS_TEST_ASSERT_MSG_GT(busy, 0u, "the second HV was refused");
        }
        // Two identical situations 300 m apart: only the first starts.
        {
            World w;
            for (double x : {1000.0, 1300.0})
            {
                w.Add(0, x, 30.0, 33.3);
                w.Add(0, x + 40.0, 24.0, 24.0);
                w.Add(1, x - 10.0, 30.0, 33.3);
            }
            w.RunUntilStarted(2, 30);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "separation");
            if (w.started.size() < 1)
            {
                return;
            }
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief A long run at density 25: every trigger names an RV in the adjacent target lane and
 * none fires within 500 m of an active coordination.
 */
class CoordinationLongRunTestCase : public TestCase
{
  public:
    CoordinationLongRunTestCase()
        : TestCase("long run at density 25 (intent): RV adjacent, 500 m separation")
    {
    }

  private:
    void Started(const CoordinationRecord& r)
    {
        const TrafficState& st = m_traffic->GetState();
        uint32_t hv = st.IndexOf(r.hv);
        uint32_t rv = st.IndexOf(r.rv);
        ++m_started;
        m_rvAdjacent &= st.GetDirection(rv) == st.GetDirection(hv) &&
                        st.GetLane(rv) == r.targetLane &&
                        (r.targetLane == st.GetLane(hv) + 1 || r.targetLane + 1 == st.GetLane(hv));
        const RoadGeometry& road = st.GetRoad();
        double x = road.X(st.GetDirection(hv), st.GetPosition(hv));
        for (const CoordinationRecord& a : m_controller->GetActive())
        {
            if (a.id == r.id)
            {
                continue;
            }
            uint32_t other = st.IndexOf(a.hv);
            double xo = road.X(st.GetDirection(other), st.GetPosition(other));
            m_minSeparation = std::min(m_minSeparation, std::abs(road.Signed(x, xo)));
        }
        m_rvTwice |= m_rvs.count(r.rv) > 0;
        m_rvs.insert(r.rv);
    }

    void Ended(const CoordinationRecord& r)
    {
        m_rvs.erase(r.rv);
        ++m_ended;
    }

    void DoRun() override
    {
        uint64_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(1);
        HighwayTrafficHelper helper;
        helper.SetTrafficAttribute("Density", DoubleValue(25.0));
        m_traffic = helper.Create(0);
        RngSeedManager::SetRun(oldRun);
        m_controller = CreateObject<CoordinationController>();
        m_controller->SetAttribute("Predictor", StringValue("intent"));
        m_controller->Install(m_traffic);
        m_controller->TraceConnectWithoutContext(
            "CoordinationStarted",
            MakeCallback(&CoordinationLongRunTestCase::Started, this));
        m_controller->TraceConnectWithoutContext(
            "CoordinationEnded",
            MakeCallback(&CoordinationLongRunTestCase::Ended, this));
        m_traffic->Start();
        Simulator::Stop(Seconds(300.0));
        Simulator::Run();
        Simulator::Destroy();
        NS_TEST_ASSERT_MSG_GT(m_started, 20u, "coordinations happened");
        NS_TEST_ASSERT_MSG_GT(m_ended, 10u, "and ended");
        NS_TEST_ASSERT_MSG_EQ(m_rvAdjacent, true, "every RV in the adjacent target lane");
        NS_TEST_ASSERT_MSG_GT(m_minSeparation, 500.0 - 1e-9, "500 m between active HVs");
        NS_TEST_ASSERT_MSG_EQ(m_rvTwice, false, "an RV named while still in a coordination");
        m_controller = nullptr;
        m_traffic = nullptr;
    }

    Ptr<HighwayTraffic> m_traffic;            //!< traffic
    Ptr<CoordinationController> m_controller; //!< controller
    uint32_t m_started = 0;                   //!< started
    uint32_t m_ended = 0;                     //!< ended
    bool m_rvAdjacent = true;                 //!< property 1
    double m_minSeparation = INFINITY;        //!< property 2
    bool m_rvTwice = false;                   //!< property 3
    std::set<uint32_t> m_rvs;                 //!< RVs of active coordinations
};

/**
 * \ingroup intent-sharing-tests
 * \brief Coordination suite.
 */
class CoordinationTestSuite : public TestSuite
{
  public:
    CoordinationTestSuite()
        : TestSuite("intent-sharing-coordination", UNIT)
    {
        AddTestCase(new CoordinationOutcomeTestCase, TestCase::QUICK);
        AddTestCase(new CoordinationExclusionTestCase, TestCase::QUICK);
        AddTestCase(new CoordinationLongRunTestCase, TestCase::QUICK);
    }
};

static CoordinationTestSuite g_coordinationTestSuite; //!< Static variable for registration
