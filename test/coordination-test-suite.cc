/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "coordination-scenario.h"

#include "ns3/boolean.h"
#include "ns3/coordination-controller.h"
#include "ns3/double.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/mscm-helper.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/test.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

using namespace ns3;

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
            CoordinationScenario w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1040.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 990.0, 30.0, 33.3);
            w.Build();
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            if (w.started.size() < 1)
            {
                return;
            }
            const CoordinationRecord s = w.started.at(0);
            NS_TEST_ASSERT_MSG_EQ(s.hv, hv, "HV");
            NS_TEST_ASSERT_MSG_EQ(s.rv, rv, "RV");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, true, "the RV yields");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetDirectedLane(hv), 1, "the HV is directed");
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (w.ended.size() < 1)
            {
                return;
            }
            const CoordinationRecord r = w.ended.at(0);
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::SUCCESSFUL, "successful");
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::LANE_CHANGED, "lane changed");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetLane(hv), 1u, "the HV is in the target lane");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.actualTime,
                                      w.State().GetLastLaneChange(hv),
                                      1e-9,
                                      "the time the traffic changed the HV's lane");
            NS_TEST_ASSERT_MSG_EQ((r.actualTime > r.triggerTime && r.actualTime <= r.timeoutTime),
                                  true,
                                  "actual time within the execution");
            NS_TEST_ASSERT_MSG_EQ(r.requests,
                                  1u,
                                  "one Request (the ideal channel answers at once)");
            NS_TEST_ASSERT_MSG_GT(r.confirmations, 0u, "Confirmations during the execution");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, false, "profile released");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetDirectedLane(hv), -1, "HV released");
            NS_TEST_ASSERT_MSG_EQ(w.App(rv)->GetAgent().IsBusy(), false, "RV free again");
            const MscmStatistics& st = w.controller->GetMessageStatistics();
            NS_TEST_ASSERT_MSG_EQ(st.types[MscmMessage::REQUEST].sent, 1u, "counted");
            NS_TEST_ASSERT_MSG_EQ(st.types[MscmMessage::RESERVATION].sent,
                                  r.confirmations,
                                  "counted as the record says");
        }
        // Timeout: an RV that cannot yield (frozen) stays alongside; the HV never gets a gap.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1035.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 995.0, 24.0, 24.0);
            w.Build();
            w.State().SetFrozen(rv, true);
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
            NS_TEST_ASSERT_MSG_EQ(w.State().GetLane(hv), 0u, "HV still in its lane");
        }
        // The maneuver stops being beneficial: the slow leader leaves the HV's lane.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            uint32_t slow = w.Add(0, 1040.0, 24.0, 24.0);
            w.Add(1, 990.0, 30.0, 33.3);
            w.Build();
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            if (w.started.size() < 1)
            {
                return;
            }
            w.State().MoveToLane(slow, 2);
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
            NS_TEST_ASSERT_MSG_EQ(w.State().GetLane(hv), 0u, "HV stays");
        }
        // The HV changes lanes elsewhere.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(1, 1000.0, 30.0, 33.3);
            w.Add(1, 1040.0, 24.0, 24.0);
            w.Add(2, 990.0, 30.0, 33.3);
            w.Add(0, 1002.0, 30.0, 30.0); // keeps the HV from moving right by itself
            w.Build();
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            if (w.started.size() < 1)
            {
                return;
            }
            w.State().MoveToLane(hv, 0);
            // The HV's application sees the change after the next traffic step.
            w.RunFor(0.1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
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
 * \brief The pre-filter only skips work: on a fixed scene the coordinations are the same with
 * it and without it.
 */
class CoordinationPrefilterTestCase : public TestCase
{
  public:
    CoordinationPrefilterTestCase()
        : TestCase("pre-filter on and off: identical coordinations on a fixed scene")
    {
    }

  private:
    /// \param prefilter the Prefilter attribute \param checks output: predictions made
    /// \return the ended coordinations after 20 s
    std::vector<CoordinationRecord> Run(bool prefilter, uint64_t& predictions)
    {
        CoordinationScenario w;
        w.controller->SetAttribute("Prefilter", BooleanValue(prefilter));
        w.controller->SetAttribute("Separation", DoubleValue(0.0));
        for (double x : {1000.0, 2000.0, 3000.0})
        {
            w.Add(0, x, 30.0, 33.3);
            w.Add(0, x + 40.0, 24.0, 24.0);
            w.Add(1, x - 10.0, 30.0, 33.3);
            w.Add(1, x + 200.0, 28.0, 30.0);
            w.Add(2, x - 60.0, 33.0, 36.0);
        }
        w.Build();
        w.RunFor(20.0);
        predictions = w.controller->GetCounters().predictions;
        return w.ended;
    }

    void DoRun() override
    {
        uint64_t with = 0;
        uint64_t without = 0;
        const std::vector<CoordinationRecord> a = Run(true, with);
        const std::vector<CoordinationRecord> b = Run(false, without);
        NS_TEST_ASSERT_MSG_GT(a.size(), 2u, "coordinations happened");
        NS_TEST_ASSERT_MSG_LT(with, without, "the pre-filter skipped predictions");
        NS_TEST_ASSERT_MSG_EQ(a.size(), b.size(), "as many coordinations");
        for (size_t k = 0; k < a.size() && k < b.size(); ++k)
        {
            NS_TEST_ASSERT_MSG_EQ(a[k].hv, b[k].hv, "HV of " << k);
            NS_TEST_ASSERT_MSG_EQ(a[k].rv, b[k].rv, "RV of " << k);
            NS_TEST_ASSERT_MSG_EQ(a[k].outcome, b[k].outcome, "outcome of " << k);
            NS_TEST_ASSERT_MSG_EQ_TOL(a[k].triggerTime, b[k].triggerTime, 1e-9, "trigger " << k);
            NS_TEST_ASSERT_MSG_EQ_TOL(a[k].intendedTime, b[k].intendedTime, 1e-9, "intended");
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
            CoordinationScenario w;
            w.controller->SetAttribute("Directions", StringValue("both"));
            w.controller->SetAttribute("Separation", DoubleValue(0.0));
            w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1040.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 990.0, 30.0, 33.3);
            w.Add(2, 1000.0, 30.0, 33.3);
            w.Add(2, 1065.0, 16.0, 16.0); // below vCrit: B may pass it on the right
            w.Build();
            // A frozen RV keeps its speed: B's situation stays the same once A has the RV.
            w.State().SetFrozen(rv, true);
            uint32_t busy = 0;
            for (int k = 0; k < 100; ++k)
            {
                w.RunFor(0.1);
                std::set<uint32_t> rvs;
                for (const CoordinationRecord& a : w.mscm.GetFleet()->GetActive())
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
        // Two identical situations 300 m apart: only the first starts, whether the simulator
        // knows (oracle) or the second HV heard the first one's messages (heard); with the
        // separation off, both start.
        for (const char* mode : {"oracle", "heard", "off"})
        {
            CoordinationScenario w;
            if (std::string(mode) == "off")
            {
                w.controller->SetAttribute("Separation", DoubleValue(0.0));
            }
            else
            {
                w.mscm.SetPerceptionAttribute("SeparationMode", StringValue(mode));
            }
            // The second slow leader is farther ahead: that HV would trigger later, after it
            // could hear the first coordination's messages.
            for (double x : {1000.0, 1300.0})
            {
                w.Add(0, x, 30.0, 33.3);
                w.Add(0, x + (x < 1200.0 ? 40.0 : 55.0), 24.0, 24.0);
                w.Add(1, x - 10.0, 30.0, 33.3);
            }
            w.Build();
            w.RunUntilStarted(2, 30);
            const bool off = std::string(mode) == "off";
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), (off ? 2u : 1u), "separation " << mode);
            if (off && w.started.size() == 2)
            {
                NS_TEST_ASSERT_MSG_GT(w.started[1].triggerTime,
                                      w.started[0].triggerTime + 0.05,
                                      "the second situation triggers later");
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
    /// \param seconds simulated time
    explicit CoordinationLongRunTestCase(double seconds)
        : TestCase("run of " + std::to_string(static_cast<int>(seconds)) +
                   " s at density 25 (intent): RV adjacent, 500 m separation"),
          m_seconds(seconds)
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
        for (const CoordinationRecord& a : m_fleet->GetActive())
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
        // The separation metric below must see violations when the rule is off.
        Run(0.0);
        NS_TEST_ASSERT_MSG_LT(m_minSeparation, 500.0, "without the rule HVs come closer");
        Run(500.0);
        NS_TEST_ASSERT_MSG_GT(m_started, 20u, "coordinations happened");
        NS_TEST_ASSERT_MSG_GT(m_ended, 10u, "and ended");
        NS_TEST_ASSERT_MSG_EQ(m_rvAdjacent, true, "every RV in the adjacent target lane");
        NS_TEST_ASSERT_MSG_GT(m_minSeparation, 500.0 - 1e-9, "500 m between active HVs");
        NS_TEST_ASSERT_MSG_EQ(m_rvTwice, false, "an RV named while still in a coordination");
    }

    /// \param separation the Separation attribute
    void Run(double separation)
    {
        m_started = 0;
        m_ended = 0;
        m_rvAdjacent = true;
        m_minSeparation = INFINITY;
        m_rvTwice = false;
        m_rvs.clear();
        uint64_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(1);
        HighwayTrafficHelper helper;
        helper.SetTrafficAttribute("Density", DoubleValue(25.0));
        m_traffic = helper.Create(0);
        RngSeedManager::SetRun(oldRun);
        NodeContainer nodes = helper.Install(m_traffic);
        m_controller = CreateObject<CoordinationController>();
        m_controller->SetAttribute("Predictor", StringValue("intent"));
        m_controller->SetAttribute("Separation", DoubleValue(separation));
        m_controller->Install(m_traffic);
        MscmHelper mscm;
        mscm.SetApplicationAttribute("SendIntents", StringValue("false"));
        // The metric below is the oracle rule's guarantee (heard mode only knows what it heard).
        mscm.SetPerceptionAttribute("SeparationMode", StringValue("oracle"));
        mscm.AssignStreams(mscm.Install(m_controller, nodes), 0);
        m_fleet = mscm.GetFleet();
        m_controller->TraceConnectWithoutContext(
            "CoordinationStarted",
            MakeCallback(&CoordinationLongRunTestCase::Started, this));
        m_controller->TraceConnectWithoutContext(
            "CoordinationEnded",
            MakeCallback(&CoordinationLongRunTestCase::Ended, this));
        m_traffic->Start();
        Simulator::Stop(Seconds(m_seconds));
        Simulator::Run();
        Simulator::Destroy();
        m_controller = nullptr;
        m_fleet = nullptr;
        m_traffic = nullptr;
    }

    double m_seconds;                         //!< simulated time
    Ptr<HighwayTraffic> m_traffic;            //!< traffic
    Ptr<CoordinationController> m_controller; //!< controller
    Ptr<MscmFleet> m_fleet;                   //!< the equipped vehicles
    uint32_t m_started = 0;                   //!< started
    uint32_t m_ended = 0;                     //!< ended
    bool m_rvAdjacent = true;                 //!< property 1
    double m_minSeparation = INFINITY;        //!< property 2
    bool m_rvTwice = false;                   //!< property 3
    std::set<uint32_t> m_rvs;                 //!< RVs of active coordinations
};

/**
 * \ingroup intent-sharing-tests
 * \brief The MSCM service of a vehicle: an obstacle has none; a service that stops leaves
 * its vehicle free; timers shorter than the traffic step are refused, not silently slowed.
 */
class CoordinationServiceTestCase : public TestCase
{
  public:
    CoordinationServiceTestCase()
        : TestCase("the obstacle does not communicate; a stopped service releases its vehicle; "
                   "intervals shorter than the traffic step are refused or honoured")
    {
    }

  private:
    /// Rx trace sink: the senders heard.
    void Rx(uint32_t, const MscmMessage& m, uint32_t)
    {
        ++m_heardFrom[m.source];
    }

    void DoRun() override
    {
        // The obstacle (vehicle 1 here, between two cars) has no application: it sends no
        // Intents and answers nothing; every other vehicle keeps its identifier.
        for (const char* channel : {"ideal", "wave"})
        {
            m_heardFrom.clear();
            CoordinationScenario w;
            w.Add(0, 1000.0, 30.0, 33.3);
            const uint32_t obstacle = w.Add(0, 1200.0, 0.0, 0.0, 0, 2);
            w.Add(1, 1150.0, 30.0, 33.3);
            w.Add(1, 1300.0, 30.0, 33.3);
            w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
            w.Build(channel);
            NS_TEST_ASSERT_MSG_EQ(w.nodes.Get(obstacle)->GetNApplications(),
                                  0u,
                                  channel << ": no application on the obstacle");
            NS_TEST_ASSERT_MSG_EQ(w.apps.GetN(), 3u, channel << ": the three cars'");
            for (uint32_t k = 0; k < w.nodes.GetN(); ++k)
            {
                if (k != obstacle)
                {
                    NS_TEST_ASSERT_MSG_EQ(w.App(k)->GetVehicleId(), k, "identifiers kept");
                    w.App(k)->TraceConnectWithoutContext(
                        "Rx",
                        MakeCallback(&CoordinationServiceTestCase::Rx, this));
                }
            }
            w.RunFor(3.0);
            NS_TEST_ASSERT_MSG_EQ(m_heardFrom.count(obstacle), 0u, channel << ": obstacle silent");
            NS_TEST_ASSERT_MSG_EQ(m_heardFrom.size(), 3u, channel << ": the cars heard");
            for (uint32_t k = 0; k < w.nodes.GetN(); ++k)
            {
                if (k != obstacle)
                {
                    NS_TEST_ASSERT_MSG_EQ((w.App(k)->GetIntentStore().Find(obstacle) == nullptr),
                                          true,
                                          channel << ": no Intent of the obstacle at vehicle "
                                                  << k);
                }
            }
        }
        // A service that stops during a coordination leaves its vehicle as it found it: the
        // RV's imposed profile and the HV's directed lane are released.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1035.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 995.0, 24.0, 24.0);
            w.Build();
            w.State().SetFrozen(rv, true);
            w.App(rv)->SetStopTime(Seconds(2.0));
            w.App(hv)->SetStopTime(Seconds(2.0));
            w.RunUntilStarted(1);
            NS_TEST_ASSERT_MSG_EQ(w.started.size(), 1u, "triggered");
            NS_TEST_ASSERT_MSG_LT(Simulator::Now().GetSeconds(), 1.9, "before the stop");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, true, "the RV yields");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetDirectedLane(hv), 1, "the HV is directed");
            w.RunFor(2.05 - Simulator::Now().GetSeconds());
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, false, "RV profile released");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetDirectedLane(hv), -1, "HV lane released");
            NS_TEST_ASSERT_MSG_EQ(w.App(rv)->GetAgent().IsBusy(), false, "RV free");
            NS_TEST_ASSERT_MSG_EQ(w.App(hv)->GetAgent().IsBusy(), false, "HV free");
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "the HV's coordination ended");
            if (!w.ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(w.ended[0].reason, CoordinationRecord::STOPPED, "stopped");
            }
            NS_TEST_ASSERT_MSG_EQ(w.mscm.GetFleet()->GetActive().empty(), true, "none active");
        }
        // RequestInterval 50 ms with a 100 ms traffic step: refused, or 20 Requests in the
        // 1 s negotiation of an RV that hears nothing.
        {
            CoordinationScenario w;
            w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1040.0, 24.0, 24.0);
            w.Add(1, 990.0, 30.0, 33.3);
            w.mscm.SetApplicationAttribute("RequestInterval", TimeValue(MilliSeconds(50)));
            w.mscm.SetIdealChannelAttribute("LossProbability", DoubleValue(1.0));
            const std::string error = w.mscm.CheckConfiguration(w.traffic->GetTimeStep());
            if (error.empty())
            {
                w.Build();
                w.RunUntilEnded(1);
                NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
                if (!w.ended.empty())
                {
                    NS_TEST_ASSERT_MSG_EQ(w.ended[0].reason, CoordinationRecord::NO_RESPONSE, "");
                    NS_TEST_ASSERT_MSG_EQ(w.ended[0].requests, 20u, "one Request per 50 ms");
                }
            }
            else
            {
                NS_TEST_ASSERT_MSG_NE(error.find("ns3::MscmApplication::RequestInterval"),
                                      std::string::npos,
                                      "names the attribute: " << error);
            }
        }
        for (const char* name : {"ConfirmationInterval", "IntentInterval", "PlanCheckInterval"})
        {
            MscmHelper mscm;
            mscm.SetApplicationAttribute(name, TimeValue(MilliSeconds(50)));
            const std::string error = mscm.CheckConfiguration(MilliSeconds(100));
            NS_TEST_ASSERT_MSG_NE(error.find(std::string("ns3::MscmApplication::") + name),
                                  std::string::npos,
                                  name << " refused: " << error);
        }
        MscmHelper plain;
        NS_TEST_ASSERT_MSG_EQ(plain.CheckConfiguration(MilliSeconds(100)), "", "defaults pass");
        Ptr<CoordinationController> c = CreateObject<CoordinationController>();
        c->SetAttribute("CheckInterval", TimeValue(MilliSeconds(150)));
        NS_TEST_ASSERT_MSG_NE(c->CheckConfiguration(MilliSeconds(100))
                                  .find("ns3::CoordinationController::CheckInterval"),
                              std::string::npos,
                              "CheckInterval 150 ms on a 100 ms step refused");
        c->SetAttribute("CheckInterval", TimeValue(MilliSeconds(200)));
        NS_TEST_ASSERT_MSG_EQ(c->CheckConfiguration(MilliSeconds(100)), "", "200 ms is fine");
    }

    std::map<uint32_t, uint32_t> m_heardFrom; //!< messages heard per sender
};

/**
 * \ingroup intent-sharing-tests
 * \brief CountBlocked measures the separation rule without changing the run: the checks it
 * skips are evaluated and counted (some would have fired), and the coordinations, counters and
 * Intent ages are those of the run without the measurement.
 */
class CoordinationCountBlockedTestCase : public TestCase
{
  public:
    CoordinationCountBlockedTestCase()
        : TestCase("coordination: CountBlocked counts the checks the separation rule blocks, "
                   "and the run is the same without it")
    {
    }

  private:
    /// What a run gives.
    struct Outcome
    {
        std::string records;             //!< every ended coordination, printed
        TriggerCheck::Counters counters; //!< the check counters
        uint64_t ages = 0;               //!< Intent ages recorded
    };

    /**
     * \param countBlocked the attribute
     * \return the run's outcome
     */
    static Outcome Run(bool countBlocked)
    {
        uint64_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(2);
        HighwayTrafficHelper helper;
        helper.SetTrafficAttribute("Density", DoubleValue(25.0));
        helper.SetTrafficAttribute("RoadLength", DoubleValue(2000.0));
        Ptr<HighwayTraffic> traffic = helper.Create(0);
        NodeContainer nodes = helper.Install(traffic);
        Ptr<CoordinationController> controller = CreateObject<CoordinationController>();
        controller->SetAttribute("Predictor", StringValue("intent-v2x"));
        controller->SetAttribute("CountBlocked", BooleanValue(countBlocked));
        controller->Install(traffic);
        MscmHelper mscm;
        mscm.AssignStreams(mscm.Install(controller, nodes), 0);
        RngSeedManager::SetRun(oldRun);
        std::ostringstream records;
        controller->TraceConnectWithoutContext(
            "CoordinationEnded",
            Callback<void, const CoordinationRecord&>([&records](const CoordinationRecord& r) {
                records << r.id << ' ' << r.hv << ' ' << r.rv << ' ' << r.triggerTime << ' '
                        << r.endTime << ' ' << CoordinationRecord::OutcomeName(r.outcome) << '\n';
            }));
        traffic->Start();
        Simulator::Stop(Seconds(20.0));
        Simulator::Run();
        Outcome o;
        o.records = records.str();
        o.counters = controller->GetCounters();
        o.ages = controller->GetMessageStatistics().intentAge.GetCount();
        Simulator::Destroy();
        return o;
    }

    void DoRun() override
    {
        const Outcome plain = Run(false);
        const Outcome measured = Run(true);
        NS_TEST_ASSERT_MSG_GT(plain.records.size(), 100u, "coordinations ended");
        NS_TEST_ASSERT_MSG_EQ(measured.records, plain.records, "the same coordinations");
        NS_TEST_ASSERT_MSG_EQ(measured.counters.checks, plain.counters.checks, "checks");
        NS_TEST_ASSERT_MSG_EQ(measured.counters.predictions,
                              plain.counters.predictions,
                              "predictions");
        NS_TEST_ASSERT_MSG_EQ(measured.counters.triggers, plain.counters.triggers, "triggers");
        NS_TEST_ASSERT_MSG_EQ(measured.ages, plain.ages, "Intent ages (none counterfactual)");
        NS_TEST_ASSERT_MSG_GT(plain.counters.separated, 100u, "checks the rule skipped");
        NS_TEST_ASSERT_MSG_EQ(measured.counters.separated, plain.counters.separated, "skipped");
        NS_TEST_ASSERT_MSG_EQ(plain.counters.blocked, 0u, "not measured");
        NS_TEST_ASSERT_MSG_GT(measured.counters.blocked, 0u, "some skipped checks would fire");
        NS_TEST_ASSERT_MSG_LT(measured.counters.blocked,
                              measured.counters.separated,
                              "not every skipped check would fire");
    }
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
        AddTestCase(new CoordinationPrefilterTestCase, TestCase::QUICK);
        AddTestCase(new CoordinationServiceTestCase, TestCase::QUICK);
        AddTestCase(new CoordinationCountBlockedTestCase, TestCase::QUICK);
        AddTestCase(new CoordinationLongRunTestCase(60.0), TestCase::QUICK);
        AddTestCase(new CoordinationLongRunTestCase(600.0), TestCase::EXTENSIVE);
    }
};

static CoordinationTestSuite g_coordinationTestSuite; //!< Static variable for registration
