/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "coordination-scenario.h"

#include "ns3/boolean.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/ideal-mscm-transport.h"
#include "ns3/mscm-codec.h"
#include "ns3/net-device-mscm-transport.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/test.h"
#include "ns3/vehicle-perception.h"

#include <cmath>
#include <tuple>
#include <vector>

/**
 * \file
 * \ingroup intent-sharing-tests
 * What a vehicle knows (VehiclePerception) and how its messages travel (MscmTransport): the
 * default configuration never reads another vehicle's desired speed, decision phase or
 * imposed profile; the trigger's pre-filter is a pure speed-up; every transport quantises
 * through the codec; the application runs unchanged on either transport.
 */

using namespace ns3;

namespace
{

/**
 * \brief A scene around an ego (vehicle 0) whose neighbours' hidden state is poisoned or not.
 * \param w the scenario (filled and built)
 * \param poison true: other desired speeds, lane phases and an imposed profile on the RV
 */
void
PoisonableScene(CoordinationScenario& w, bool poison)
{
    w.Add(0, 1000.0, 30.0, 33.3);                              // ego, behind a slow leader
    w.Add(0, 1035.0, 24.0, poison ? 40.0 : 24.0);              // its leader
    uint32_t rv = w.Add(1, 995.0, 27.0, poison ? 20.0 : 27.0); // V_adj
    w.Add(1, 960.0, 27.0, poison ? 45.0 : 27.0);               // V_adj's follower
    w.Add(2, 1100.0, 33.0, poison ? 25.0 : 33.0);
    if (poison)
    {
        for (uint32_t k = 1; k < w.vehicles.size(); ++k)
        {
            w.vehicles[k].lanePhase = 3;
        }
    }
    w.Build("ideal");
    if (poison)
    {
        AccelerationProfile p;
        p.active = true;
        p.start = 0.0;
        p.switchTime = 1.0;
        p.end = 100.0;
        p.first = -2.0;
        w.State().ImposeProfile(rv, p);
    }
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief The default perception of a world whose other vehicles have other desired speeds,
 * decision phases and an imposed profile is the same view, and gives the same trigger
 * decision and "still beneficial" evaluation.
 */
class PoisonedWorldTestCase : public TestCase
{
  public:
    PoisonedWorldTestCase()
        : TestCase("default perception: poisoned desired speeds, phases, profile change nothing")
    {
    }

  private:
    void DoRun() override
    {
        CoordinationScenario clean;
        PoisonableScene(clean, false);
        CoordinationScenario poisoned;
        PoisonableScene(poisoned, true);
        Ptr<VehiclePerception> a = clean.App(0)->GetPerception();
        Ptr<VehiclePerception> b = poisoned.App(0)->GetPerception();
        const TrafficState& va = a->GetSensedView();
        const TrafficState& vb = b->GetSensedView();
        NS_TEST_ASSERT_MSG_EQ(va.GetN(), 5u, "every vehicle sensed");
        NS_TEST_ASSERT_MSG_EQ(vb.GetN(), va.GetN(), "same vehicles");
        for (uint32_t k = 0; k < va.GetN() && k < vb.GetN(); ++k)
        {
            NS_TEST_ASSERT_MSG_EQ(vb.GetId(k), va.GetId(k), "station id");
            NS_TEST_ASSERT_MSG_EQ(vb.GetPosition(k), va.GetPosition(k), "position");
            NS_TEST_ASSERT_MSG_EQ(vb.GetSpeed(k), va.GetSpeed(k), "speed");
            NS_TEST_ASSERT_MSG_EQ(vb.GetDesiredSpeed(k), va.GetDesiredSpeed(k), "desired speed");
            NS_TEST_ASSERT_MSG_EQ(vb.GetLanePhase(k), va.GetLanePhase(k), "lane phase");
            NS_TEST_ASSERT_MSG_EQ(vb.GetProfile(k).active, false, "no profile is sensed");
        }
        // The decisions taken on it: the trigger (baseline) and the HV's MOBIL check.
        auto decide = [](CoordinationScenario& w, Ptr<VehiclePerception> p) {
            TriggerCheck& check = w.controller->GetTriggerCheck();
            TrajectoryPredictor& predictor = w.mscm.GetFleet()->GetPredictorFor(*p);
            const LaneChangeTrigger::Decision d = check.Check(p->GetSensedView(),
                                                              p->GetSelfIndex(),
                                                              w.traffic->GetStepper(),
                                                              predictor,
                                                              p->GetInputFor(predictor),
                                                              p->GetNeighbourModel());
            const MobilModel::Evaluation e = MobilModel::Evaluate(p->GetSensedView(),
                                                                  w.traffic->GetStepper(),
                                                                  p->GetSelfIndex(),
                                                                  1);
            return std::make_tuple(d.fire, d.reason, d.rv, d.intendedTime, e.incentive, e.safe);
        };
        const auto da = decide(clean, a);
        const auto db = decide(poisoned, b);
        NS_TEST_ASSERT_MSG_EQ(std::get<0>(db), std::get<0>(da), "fire");
        NS_TEST_ASSERT_MSG_EQ(std::get<1>(db), std::get<1>(da), "reason");
        NS_TEST_ASSERT_MSG_EQ(std::get<2>(db), std::get<2>(da), "RV");
        NS_TEST_ASSERT_MSG_EQ(std::get<3>(db), std::get<3>(da), "intended time");
        NS_TEST_ASSERT_MSG_EQ(std::get<4>(db), std::get<4>(da), "MOBIL incentive");
        NS_TEST_ASSERT_MSG_EQ(std::get<5>(db), std::get<5>(da), "MOBIL safety");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief SensorRange bounds the view: a vehicle beyond it is not sensed, so it cannot be
 * picked as an RV.
 */
class SensorRangeTestCase : public TestCase
{
  public:
    SensorRangeTestCase()
        : TestCase("SensorRange: vehicles beyond it are not in the view")
    {
    }

  private:
    void DoRun() override
    {
        CoordinationScenario w;
        w.Add(0, 1000.0, 30.0, 33.3);
        w.Add(0, 1250.0, 30.0, 33.3); // 250 m ahead
        w.Add(1, 1400.0, 30.0, 33.3); // 400 m ahead
        w.mscm.SetPerceptionAttribute("SensorRange", DoubleValue(300.0));
        w.Build("ideal");
        const TrafficState& v = w.App(0)->GetPerception()->GetSensedView();
        NS_TEST_ASSERT_MSG_EQ(v.GetN(), 2u, "the ego and the vehicle 250 m ahead");
        NS_TEST_ASSERT_MSG_EQ(v.IndexOf(2), TrafficState::NONE, "400 m: not sensed");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The ideal transport encodes too: a received Intent carries the codec's 1 cm
 * position and 0.02 m/s speed, and its size is the encoded size.
 */
class IdealCodecTestCase : public TestCase
{
  public:
    IdealCodecTestCase()
        : TestCase("ideal transport: messages quantised by the codec")
    {
    }

  private:
    void DoRun() override
    {
        CoordinationScenario w;
        w.Add(0, 1000.0037, 30.013, 30.013);
        w.Add(1, 1050.0, 30.0, 30.0);
        w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
        w.Build("ideal");
        w.App(1)->TraceConnectWithoutContext("Rx",
                                             MakeCallback(&IdealCodecTestCase::Received, this));
        w.App(0)->TraceConnectWithoutContext("Tx", MakeCallback(&IdealCodecTestCase::Sent, this));
        w.RunFor(1.2);
        NS_TEST_ASSERT_MSG_GT(m_received.size(), 0u, "Intents arrived");
        NS_TEST_ASSERT_MSG_EQ(m_received.size(), m_sent.size(), "lossless");
        for (size_t k = 0; k < m_received.size() && k < m_sent.size(); ++k)
        {
            const MscmMessage& s = m_sent[k];
            const MscmMessage& r = m_received[k];
            const double sq =
                std::round(s.state.position / MscmCodec::POSITION_UNIT) * MscmCodec::POSITION_UNIT;
            NS_TEST_ASSERT_MSG_EQ_TOL(r.state.position, sq, 1e-9, "position on the 1 cm grid");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.state.speed,
                                      std::round(s.state.speed / MscmCodec::SPEED_UNIT) *
                                          MscmCodec::SPEED_UNIT,
                                      1e-9,
                                      "speed on the 0.02 m/s grid");
            NS_TEST_ASSERT_MSG_GT(std::abs(r.state.position - s.state.position),
                                  1e-6,
                                  "and not the sender's exact position");
            NS_TEST_ASSERT_MSG_EQ(m_bytes[k], MscmCodec::GetSerializedSize(s), "encoded size");
        }
    }

    /// Tx sink of the sender.
    void Sent(uint32_t, const MscmMessage& m, uint32_t)
    {
        m_sent.push_back(m);
    }

    /// Rx sink of the receiver.
    void Received(uint32_t, const MscmMessage& m, uint32_t bytes)
    {
        m_received.push_back(m);
        m_bytes.push_back(bytes);
    }

    std::vector<MscmMessage> m_sent;     //!< sent
    std::vector<MscmMessage> m_received; //!< received
    std::vector<uint32_t> m_bytes;       //!< their sizes
};

/**
 * \ingroup intent-sharing-tests
 * \brief One application on either transport: the helper picks the transport, the
 * application (the same type, the same attributes) runs a coordination to success on both.
 */
class TransportSwapTestCase : public TestCase
{
  public:
    TransportSwapTestCase()
        : TestCase("the same application over the ideal and the 802.11p transport")
    {
    }

  private:
    void DoRun() override
    {
        std::vector<CoordinationRecord::Outcome> outcomes;
        for (const std::string channel : {"ideal", "wave"})
        {
            CoordinationScenario w;
            w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1035.0, 24.0, 24.0);
            w.Add(1, 995.0, 24.0, 24.0);
            w.Build(channel);
            const TypeId expected = channel == "ideal" ? IdealMscmTransport::GetTypeId()
                                                       : NetDeviceMscmTransport::GetTypeId();
            NS_TEST_ASSERT_MSG_EQ(w.App(0)->GetTransport()->GetInstanceTypeId(), expected, channel);
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, channel << ": one coordination");
            if (!w.ended.empty())
            {
                outcomes.push_back(w.ended[0].outcome);
                NS_TEST_ASSERT_MSG_EQ(w.ended[0].rv, 2u, channel << ": with V_adj");
            }
        }
        NS_TEST_ASSERT_MSG_EQ(outcomes.size(), 2u, "ended on both");
        NS_TEST_ASSERT_MSG_EQ(outcomes[0], outcomes[1], "the same outcome on both transports");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The perception and transport seams.
 */
class PerceptionTestSuite : public TestSuite
{
  public:
    PerceptionTestSuite()
        : TestSuite("intent-sharing-perception", UNIT)
    {
        AddTestCase(new PoisonedWorldTestCase, TestCase::QUICK);
        AddTestCase(new SensorRangeTestCase, TestCase::QUICK);
        AddTestCase(new IdealCodecTestCase, TestCase::QUICK);
        AddTestCase(new TransportSwapTestCase, TestCase::QUICK);
    }
};

/// The suite's instance.
static PerceptionTestSuite g_perceptionTestSuite;
