/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/coordination-controller.h"
#include "ns3/double.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/mscm-helper.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/test.h"

#include <cmath>
#include <string>
#include <vector>

using namespace ns3;

namespace
{

/// A populated highway (RngRun 1, 25 veh/km/lane, ideal channel) run for a while, with every
/// coordination as it started.
struct ShadowRun
{
    Ptr<HighwayTraffic> traffic;             //!< the traffic
    Ptr<CoordinationController> controller;  //!< the controller
    std::vector<CoordinationRecord> started; //!< coordinations at their start

    /**
     * \param predictor the run's predictor
     * \param shadow the shadow predictor (none: no shadow)
     * \param seconds simulated time
     */
    ShadowRun(const std::string& predictor, const std::string& shadow, double seconds)
    {
        const uint64_t oldRun = RngSeedManager::GetRun();
        RngSeedManager::SetRun(1);
        HighwayTrafficHelper helper;
        helper.SetTrafficAttribute("Density", DoubleValue(25.0));
        helper.SetTrafficAttribute("RoadLength", DoubleValue(1500.0));
        traffic = helper.Create(0);
        NodeContainer nodes = helper.Install(traffic);
        controller = CreateObject<CoordinationController>();
        controller->SetAttribute("Predictor", StringValue(predictor));
        controller->SetAttribute("ShadowPredictor", StringValue(shadow));
        controller->Install(traffic);
        MscmHelper mscm;
        ApplicationContainer apps = mscm.Install(controller, nodes);
        mscm.AssignStreams(apps, 1000);
        RngSeedManager::SetRun(oldRun);
        controller->TraceConnectWithoutContext(
            "CoordinationStarted",
            Callback<void, const CoordinationRecord&>(
                [this](const CoordinationRecord& r) { started.push_back(r); }));
        traffic->Start();
        Simulator::Stop(Seconds(seconds));
        Simulator::Run();
        Simulator::Destroy();
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief A shadow predictor is a diagnostic: the run with one (even intent-v2x, which turns
 * the Intents on over the ideal channel) starts and ends the same coordinations, at the same
 * times, with the same outcomes, as the run without.
 */
class ShadowChangesNothingTestCase : public TestCase
{
  public:
    ShadowChangesNothingTestCase()
        : TestCase("shadow predictor: the run's coordinations are those of the run without it")
    {
    }

  private:
    void DoRun() override
    {
        ShadowRun plain("baseline", "none", 40.0);
        NS_TEST_ASSERT_MSG_GT(plain.started.size(), 5u, "a run with coordinations");
        for (const CoordinationRecord& r : plain.started)
        {
            NS_TEST_ASSERT_MSG_EQ(r.shadow, CoordinationRecord::NO_SHADOW, "no shadow");
        }
        for (const char* shadow : {"intent", "intent-v2x"})
        {
            ShadowRun s("baseline", shadow, 40.0);
            NS_TEST_ASSERT_MSG_EQ(s.started.size(), plain.started.size(), shadow);
            for (size_t k = 0; k < s.started.size() && k < plain.started.size(); ++k)
            {
                NS_TEST_ASSERT_MSG_EQ(s.started[k].hv, plain.started[k].hv, shadow << " " << k);
                NS_TEST_ASSERT_MSG_EQ(s.started[k].triggerTime,
                                      plain.started[k].triggerTime,
                                      shadow << " " << k);
                NS_TEST_ASSERT_MSG_EQ(s.started[k].intendedTime,
                                      plain.started[k].intendedTime,
                                      shadow << " " << k);
            }
            const auto& a = s.controller->GetRecords();
            const auto& b = plain.controller->GetRecords();
            NS_TEST_ASSERT_MSG_EQ(a.size(), b.size(), shadow << ": ended");
            for (size_t k = 0; k < a.size() && k < b.size(); ++k)
            {
                NS_TEST_ASSERT_MSG_EQ(a[k].outcome, b[k].outcome, shadow << " " << k);
                NS_TEST_ASSERT_MSG_EQ(a[k].endTime, b[k].endTime, shadow << " " << k);
            }
            NS_TEST_ASSERT_MSG_EQ(s.controller->GetCounters().triggers,
                                  plain.controller->GetCounters().triggers,
                                  shadow << ": the run's counters are its own");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The shadow's counters and records agree with each other, and with the run's: a
 * shadow of the run's own kind fires exactly when the run does, with the same lane, RV and
 * time; a different one (intent on a baseline run) disagrees both ways, each coordination
 * classified by its shadow intended time.
 */
class ShadowAgreementTestCase : public TestCase
{
  public:
    ShadowAgreementTestCase()
        : TestCase("shadow predictor: its own kind agrees on every check; another is counted "
                   "and classified")
    {
    }

  private:
    void DoRun() override
    {
        {
            ShadowRun s("baseline", "baseline", 40.0);
            const CoordinationController::ShadowCounters& c = s.controller->GetShadowCounters();
            NS_TEST_ASSERT_MSG_GT(s.started.size(), 5u, "coordinations");
            NS_TEST_ASSERT_MSG_EQ(c.runOnly, 0, "the same predictor fires alike");
            NS_TEST_ASSERT_MSG_EQ(c.shadowOnly, 0, "the same predictor fires alike");
            NS_TEST_ASSERT_MSG_EQ(c.both, s.started.size(), "one count per start");
            NS_TEST_ASSERT_MSG_GT(c.neither, 10 * c.both, "most checks fire nothing");
            for (const CoordinationRecord& r : s.started)
            {
                NS_TEST_ASSERT_MSG_EQ(r.shadow, CoordinationRecord::SHADOW_SAME, r.id);
                NS_TEST_ASSERT_MSG_EQ(r.shadowIntendedTime, r.intendedTime, r.id);
            }
        }
        {
            ShadowRun s("baseline", "intent", 40.0);
            const CoordinationController::ShadowCounters& c = s.controller->GetShadowCounters();
            NS_TEST_ASSERT_MSG_EQ(c.both + c.runOnly, s.started.size(), "one count per start");
            NS_TEST_ASSERT_MSG_GT(c.runOnly, 0u, "the baseline fires where intent does not");
            NS_TEST_ASSERT_MSG_GT(c.shadowOnly, 0u, "intent fires where the baseline does not");
            uint64_t notFired = 0;
            uint32_t earlier = 0;
            uint32_t later = 0;
            for (const CoordinationRecord& r : s.started)
            {
                const double dt = r.shadowIntendedTime - r.intendedTime;
                switch (r.shadow)
                {
                case CoordinationRecord::SHADOW_NOT_FIRED:
                    ++notFired;
                    NS_TEST_ASSERT_MSG_EQ(std::isnan(r.shadowIntendedTime), true, r.id);
                    break;
                case CoordinationRecord::SHADOW_SAME:
                    NS_TEST_ASSERT_MSG_LT(std::abs(dt), 0.05, r.id);
                    break;
                case CoordinationRecord::SHADOW_EARLIER:
                    ++earlier;
                    NS_TEST_ASSERT_MSG_LT(dt, -0.05, r.id);
                    break;
                case CoordinationRecord::SHADOW_LATER:
                    ++later;
                    NS_TEST_ASSERT_MSG_GT(dt, 0.05, r.id);
                    break;
                case CoordinationRecord::SHADOW_OTHER:
                    NS_TEST_ASSERT_MSG_EQ(std::isnan(r.shadowIntendedTime), false, r.id);
                    break;
                default:
                    NS_TEST_ASSERT_MSG_EQ(true, false, "coordination " << r.id << " unclassified");
                }
            }
            NS_TEST_ASSERT_MSG_EQ(notFired, c.runOnly, "not-fired records are the run-only checks");
            NS_TEST_ASSERT_MSG_GT(earlier + later, 0u, "the two disagree on some times");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The shadow predictor (CoordinationController::ShadowPredictor).
 */
class ShadowPredictorTestSuite : public TestSuite
{
  public:
    ShadowPredictorTestSuite()
        : TestSuite("intent-sharing-shadow-predictor", UNIT)
    {
        AddTestCase(new ShadowChangesNothingTestCase, TestCase::QUICK);
        AddTestCase(new ShadowAgreementTestCase, TestCase::QUICK);
    }
};

static ShadowPredictorTestSuite g_shadowPredictorTestSuite; //!< Static variable for registration

} // namespace
