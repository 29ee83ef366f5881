/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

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

using namespace ns3;

namespace
{

/// Outcome counts of one run.
struct Outcomes
{
    uint32_t successful = 0;  //!< successful coordinations
    uint32_t negotiation = 0; //!< unsuccessful negotiations
    uint32_t noResponse = 0;  //!< of which for lack of a Response
    uint32_t execution = 0;   //!< unsuccessful executions
    uint64_t intentsSent = 0; //!< Intents sent
    uint64_t intentsRecv = 0; //!< Intents received

    /// \return the share of unsuccessful coordinations
    double Failed() const
    {
        const uint32_t n = successful + negotiation + execution;
        return n ? double(negotiation + execution) / n : 0.0;
    }
};

/**
 * One run on a short road: the given predictor and channel, the counts of the coordinations
 * triggered after the warm-up.
 * \param predictor predictor name
 * \param channel ideal or wave
 * \param loss ideal channel: probability that an Intent is lost
 * \param length road length [m]
 * \param warmup warm-up [s]
 * \param duration measured time [s]
 * \return the counts
 */
Outcomes
RunRoad(const std::string& predictor,
        const std::string& channel,
        double loss,
        double length,
        double warmup,
        double duration)
{
    const uint64_t oldRun = RngSeedManager::GetRun();
    RngSeedManager::SetRun(1);
    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(25.0));
    helper.SetTrafficAttribute("RoadLength", DoubleValue(length));
    Ptr<HighwayTraffic> traffic = helper.Create(0);
    NodeContainer nodes = helper.Install(traffic);
    Ptr<CoordinationController> c = CreateObject<CoordinationController>();
    c->SetAttribute("Predictor", StringValue(predictor));
    c->Install(traffic);
    MscmHelper mscm;
    mscm.SetChannel(channel);
    mscm.SetIdealChannelAttribute("LossProbability", DoubleValue(loss));
    mscm.SetIdealChannelAttribute("LossIntentsOnly", BooleanValue(true));
    mscm.AssignStreams(mscm.Install(c, nodes), 10);
    traffic->Start();
    Simulator::Stop(Seconds(warmup + duration));
    Simulator::Run();
    Outcomes o;
    for (const CoordinationRecord& r : c->GetRecords())
    {
        if (r.triggerTime < warmup)
        {
            continue;
        }
        o.successful += r.outcome == CoordinationRecord::SUCCESSFUL;
        o.negotiation += r.outcome == CoordinationRecord::UNSUCCESSFUL_NEGOTIATION;
        o.noResponse += r.outcome == CoordinationRecord::UNSUCCESSFUL_NEGOTIATION &&
                        r.reason == CoordinationRecord::NO_RESPONSE;
        o.execution += r.outcome == CoordinationRecord::UNSUCCESSFUL_EXECUTION;
    }
    o.intentsSent = c->GetMessageStatistics().types[MscmMessage::INTENT].sent;
    o.intentsRecv = c->GetMessageStatistics().types[MscmMessage::INTENT].received;
    Simulator::Destroy();
    RngSeedManager::SetRun(oldRun);
    return o;
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief The same road on the ideal channel and on 802.11p; intent-v2x between intent and the
 * baseline depending on what arrives.
 */
class ChannelComparisonTestCase : public TestCase
{
  public:
    /**
     * \param length road length of the predictor comparison [m]
     * \param duration its measured time [s]
     * \param waveLength road length of the 802.11p comparison [m]
     * \param waveDuration its measured time [s]
     */
    ChannelComparisonTestCase(double length,
                              double duration,
                              double waveLength,
                              double waveDuration)
        : TestCase("density 25: wave vs ideal (" + std::to_string(int(waveLength)) + " m, " +
                   std::to_string(int(waveDuration)) + " s); intent-v2x lossless near intent, " +
                   "Intents lost near baseline (" + std::to_string(int(length)) + " m, " +
                   std::to_string(int(duration)) + " s)"),
          m_length(length),
          m_duration(duration),
          m_waveLength(waveLength),
          m_waveDuration(waveDuration)
    {
    }

  private:
    void DoRun() override
    {
        const double warmup = 20.0;
        const Outcomes intentIdeal = RunRoad("intent", "ideal", 0.0, m_length, warmup, m_duration);
        const Outcomes baseline = RunRoad("baseline", "ideal", 0.0, m_length, warmup, m_duration);
        const Outcomes v2x = RunRoad("intent-v2x", "ideal", 0.0, m_length, warmup, m_duration);
        const Outcomes v2xLossy =
            RunRoad("intent-v2x", "ideal", 0.97, m_length, warmup, m_duration);
        const Outcomes shortIdeal =
            RunRoad("intent", "ideal", 0.0, m_waveLength, warmup, m_waveDuration);
        const Outcomes shortWave =
            RunRoad("intent", "wave", 0.0, m_waveLength, warmup, m_waveDuration);
        std::ostringstream os;
        for (const auto& [name, o] :
             {std::make_pair("intent/ideal", intentIdeal),
              std::make_pair("baseline/ideal", baseline),
              std::make_pair("intent-v2x/ideal", v2x),
              std::make_pair("intent-v2x/ideal 97% of Intents lost", v2xLossy),
              std::make_pair("short intent/ideal", shortIdeal),
              std::make_pair("short intent/wave", shortWave)})
        {
            os << name << ": " << o.successful << " ok, " << o.negotiation << " neg ("
               << o.noResponse << " without Response), " << o.execution << " exec, failed "
               << o.Failed() << "; ";
        }
        const std::string all = os.str();
        // The radio loses little at these distances: the execution outcomes stay comparable.
        NS_TEST_ASSERT_MSG_GT(shortWave.successful, 0.7 * shortIdeal.successful, all);
        NS_TEST_ASSERT_MSG_LT(shortWave.successful, 1.3 * shortIdeal.successful + 2, all);
        // A lossless channel loses no Request or Response: a negotiation can end only by the
        // RV's refusal (it takes part in another coordination, which the heard separation rule
        // and checks without the pre-filter allow), never for lack of a Response.
        NS_TEST_ASSERT_MSG_EQ(shortIdeal.noResponse, 0u, "no Response lost on ideal: " << all);
        NS_TEST_ASSERT_MSG_EQ(v2x.noResponse, 0u, "no Response lost on ideal: " << all);
        NS_TEST_ASSERT_MSG_GT(shortWave.intentsRecv, 0u, "Intents crossed the radio");
        // The comparison the study is about, and where intent-v2x falls.
        NS_TEST_ASSERT_MSG_LT(intentIdeal.Failed(), baseline.Failed() - 0.1, all);
        // Lossless intent-v2x, its Intents quantised by the codec as on the radio (1 cm,
        // 0.02 m/s), fails clearly less than the baseline and not less than intent (measured:
        // 0.20 against 0.05 and 0.33; before the ideal channel encoded, it was nearer intent).
        NS_TEST_ASSERT_MSG_LT(v2x.Failed(), baseline.Failed() - 0.1, all);
        NS_TEST_ASSERT_MSG_GT(v2x.Failed(), intentIdeal.Failed() - 0.02, all);
        NS_TEST_ASSERT_MSG_LT(std::abs(v2xLossy.Failed() - baseline.Failed()),
                              std::abs(v2xLossy.Failed() - intentIdeal.Failed()),
                              "intent-v2x with heavy loss is nearer the baseline: " << all);
        NS_TEST_ASSERT_MSG_LT(v2xLossy.intentsRecv, v2x.intentsRecv / 10, "the loss applied");
    }

    double m_length;       //!< road length of the predictor comparison [m]
    double m_duration;     //!< its measured time [s]
    double m_waveLength;   //!< road length of the 802.11p comparison [m]
    double m_waveDuration; //!< its measured time [s]
};

/**
 * \ingroup intent-sharing-tests
 * \brief Channels and predictors compared on whole roads.
 */
class ChannelComparisonTestSuite : public TestSuite
{
  public:
    ChannelComparisonTestSuite()
        : TestSuite("intent-sharing-channels", SYSTEM)
    {
        AddTestCase(new ChannelComparisonTestCase(2000.0, 120.0, 1000.0, 60.0), TestCase::QUICK);
        AddTestCase(new ChannelComparisonTestCase(5000.0, 600.0, 5000.0, 300.0),
                    TestCase::EXTENSIVE);
    }
};

static ChannelComparisonTestSuite g_channelComparisonTestSuite; //!< the suite
