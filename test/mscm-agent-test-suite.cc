/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/mscm-agent.h"
#include "ns3/mscm-codec.h"
#include "ns3/test.h"

#include <cmath>
#include <map>
#include <vector>

using namespace ns3;

namespace
{

/**
 * A small world of agents driven event by event: what each agent sends is delivered to the
 * others at once (unless the test drops it), and what each does to its vehicle is recorded.
 */
struct Bench
{
    /// The actions of one vehicle.
    struct Vehicle : public MscmAgent::Actions
    {
        Bench* bench = nullptr;                         //!< the bench
        uint32_t id = 0;                                //!< vehicle identifier
        MscmAgent::Self self;                           //!< its state
        bool profile = false;                           //!< RV profile imposed
        AccelerationProfile imposed;                    //!< the last profile imposed
        int32_t directed = -1;                          //!< directed lane
        bool beneficial = true;                         //!< what IsStillBeneficial answers
        std::vector<MscmMessage> sent;                  //!< messages sent
        std::vector<CoordinationRecord> ended;          //!< outcomes
        std::map<MscmStatistics::Ignored, int> ignored; //!< ignored messages by reason

        void Send(const MscmMessage& m) override
        {
            sent.push_back(m);
            bench->Broadcast(id, m);
        }

        void ImposeProfile(const AccelerationProfile& p) override
        {
            profile = true;
            imposed = p;
        }

        void ReleaseProfile() override
        {
            profile = false;
        }

        void SetDirectedLane(int32_t lane) override
        {
            directed = lane;
        }

        bool IsStillBeneficial(uint32_t) override
        {
            return beneficial;
        }

        void StateChanged(MscmAgent::Role, MscmAgent::State, MscmAgent::State, uint32_t) override
        {
        }

        void Ended(const CoordinationRecord& r) override
        {
            ended.push_back(r);
        }

        void Ignored(const MscmMessage&, MscmStatistics::Ignored why) override
        {
            ++ignored[why];
        }

        /// \param type a type \return how many of that type this vehicle sent
        size_t Count(MscmMessage::Type type) const
        {
            size_t n = 0;
            for (const MscmMessage& m : sent)
            {
                n += m.type == type;
            }
            return n;
        }
    };

    RoadGeometry road{5000.0, 3, 3.5, 2, true, 3.0};
    MscmAgent::Config config;
    std::vector<Vehicle> vehicles;
    std::vector<MscmAgent> agents;
    double now = 10.0;
    std::vector<bool> deaf;                              //!< per vehicle: receives nothing
    std::vector<bool> mute;                              //!< per vehicle: what it sends is lost
    bool delivering = false;                             //!< re-entrancy guard
    std::vector<std::pair<uint32_t, MscmMessage>> queue; //!< pending deliveries

    /// \param positions each vehicle's position (direction 0), lanes: HV lane 0, others lane 1
    explicit Bench(const std::vector<double>& positions)
    {
        vehicles.resize(positions.size());
        deaf.assign(positions.size(), false);
        mute.assign(positions.size(), false);
        agents.reserve(positions.size());
        for (uint32_t k = 0; k < positions.size(); ++k)
        {
            vehicles[k].bench = this;
            vehicles[k].id = k;
            vehicles[k].self.state.lane = k == 0 ? 0 : 1;
            vehicles[k].self.state.position = positions[k];
            vehicles[k].self.state.speed = 30.0;
            agents.emplace_back(k, road, config, vehicles[k]);
        }
    }

    /// Delivers to everybody else, after the sender's current action (no re-entrance).
    void Broadcast(uint32_t from, const MscmMessage& m)
    {
        if (mute[from])
        {
            return;
        }
        queue.emplace_back(from, m);
        if (delivering)
        {
            return;
        }
        delivering = true;
        for (size_t q = 0; q < queue.size(); ++q)
        {
            const auto [src, msg] = queue[q];
            for (uint32_t k = 0; k < agents.size(); ++k)
            {
                if (k != src && !deaf[k])
                {
                    agents[k].Receive(msg, vehicles[k].self, now);
                }
            }
        }
        queue.clear();
        delivering = false;
    }

    /// Vehicle 0 starts a coordination with RV `rv` (intended in 1 s, completion = intended).
    void Start(uint32_t rv, uint32_t id = 7)
    {
        CoordinationRecord r;
        r.id = id;
        r.hv = 0;
        r.rv = rv;
        r.fromLane = 0;
        r.targetLane = 1;
        r.triggerTime = now;
        r.intendedTime = now + 1.0;
        r.completionTime = now + 1.0;
        agents[0].Start(r, vehicles[0].self, now);
    }

    /// One traffic step of 0.1 s: every agent ticks.
    void Step()
    {
        now = std::round((now + 0.1) * 10.0) / 10.0;
        for (uint32_t k = 0; k < agents.size(); ++k)
        {
            agents[k].Tick(vehicles[k].self, now);
        }
    }

    /// Steps until vehicle 0 has an outcome (at most n steps).
    void RunUntilEnded(int n = 100)
    {
        for (int k = 0; k < n && vehicles[0].ended.empty(); ++k)
        {
            Step();
        }
    }
};

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Negotiation: Requests every 100 ms for 1 s, acceptance, refusals, forged Responses.
 */
class MscmNegotiationTestCase : public TestCase
{
  public:
    MscmNegotiationTestCase()
        : TestCase("negotiation: Request cadence, timeout, acceptance, busy RV, forged Response")
    {
    }

  private:
    void DoRun() override
    {
        // An RV that hears nothing: about 10 Requests, unsuccessful after exactly 1 s.
        {
            Bench b({1000.0, 990.0});
            b.deaf[1] = true;
            b.Start(1);
            b.RunUntilEnded();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "ended");
            if (b.vehicles[0].ended.empty())
            {
                return;
            }
            const CoordinationRecord& r = b.vehicles[0].ended[0];
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::UNSUCCESSFUL_NEGOTIATION, "");
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::NO_RESPONSE, "no response");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.endTime, 11.0, 1e-9, "after 1 s");
            NS_TEST_ASSERT_MSG_EQ(r.requests, 10u, "one Request per 100 ms");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].Count(MscmMessage::REQUEST), 10u, "sent");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].Count(MscmMessage::HV_CANCELLATION),
                                  1u,
                                  "the HV cancels");
            NS_TEST_ASSERT_MSG_EQ(b.agents[0].IsBusy(), false, "free again");
        }
        // Acceptance: the RV yields from its acceptance on, the HV executes.
        {
            Bench b({1000.0, 990.0});
            b.Start(1);
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].profile, true, "the RV yields at once");
            NS_TEST_ASSERT_MSG_EQ_TOL(b.vehicles[1].imposed.start, 10.0, 1e-12, "from now");
            NS_TEST_ASSERT_MSG_EQ_TOL(b.vehicles[1].imposed.switchTime, 11.0, 1e-12, "1 s");
            NS_TEST_ASSERT_MSG_EQ_TOL(b.vehicles[1].imposed.first, -2.0, 1e-12, "-2 m/s^2");
            NS_TEST_ASSERT_MSG_EQ_TOL(b.vehicles[1].imposed.end, 14.0, 1e-12, "until timeout");
            NS_TEST_ASSERT_MSG_EQ(b.agents[0].GetHostState(), MscmAgent::EXECUTION, "HV");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].directed, 1, "HV directed to lane 1");
            NS_TEST_ASSERT_MSG_EQ(b.agents[1].GetRemoteState(), MscmAgent::EXECUTION, "RV");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].Count(MscmMessage::RESPONSE), 1u, "Response");
        }
        // A busy RV refuses.
        {
            Bench b({1000.0, 990.0, 1200.0});
            // Vehicle 1 is already the RV of vehicle 2's coordination.
            MscmMessage req;
            req.type = MscmMessage::REQUEST;
            req.timestamp = b.now;
            req.source = 2;
            req.destinations = {1};
            req.hasManeuver = true;
            req.maneuverId = 3;
            req.maneuver.executant = 2;
            req.maneuver.affected = 1;
            req.maneuver.endTime = b.now + 5.0;
            b.agents[1].Receive(req, b.vehicles[1].self, b.now);
            NS_TEST_ASSERT_MSG_EQ(b.agents[1].GetRemoteManeuver(), 3u, "RV of maneuver 3");
            b.Start(1);
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "refused at once");
            if (b.vehicles[0].ended.empty())
            {
                return;
            }
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended[0].reason, CoordinationRecord::RV_BUSY, "");
            NS_TEST_ASSERT_MSG_EQ(b.agents[1].GetRemoteManeuver(), 3u, "still yields for 3");
        }
        // A forged Response from a third vehicle never completes the negotiation.
        {
            Bench b({1000.0, 990.0, 995.0});
            b.deaf[1] = true;
            b.Start(1);
            MscmMessage forged;
            forged.type = MscmMessage::RESPONSE;
            forged.timestamp = b.now;
            forged.source = 2;
            forged.destinations = {0};
            forged.hasManeuver = true;
            forged.maneuverId = 7;
            forged.hasResponse = true;
            forged.accepted = true;
            b.agents[0].Receive(forged, b.vehicles[0].self, b.now);
            NS_TEST_ASSERT_MSG_EQ(b.agents[0].GetHostState(), MscmAgent::NEGOTIATION, "ignored");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ignored[MscmStatistics::WRONG_SENDER], 1, "");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].directed, -1, "not directed");
            b.RunUntilEnded();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "ended");
            if (!b.vehicles[0].ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended[0].reason,
                                      CoordinationRecord::NO_RESPONSE,
                                      "timed out");
            }
        }
        // A lost Response: the HV keeps asking, the RV answers again and keeps yielding once.
        {
            Bench b({1000.0, 990.0});
            b.deaf[0] = true;
            b.Start(1);
            b.Step();
            b.Step();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].Count(MscmMessage::RESPONSE), 3u, "re-answers");
            b.deaf[0] = false;
            b.Step();
            NS_TEST_ASSERT_MSG_EQ(b.agents[0].GetHostState(), MscmAgent::EXECUTION, "agreed");
            NS_TEST_ASSERT_MSG_EQ_TOL(b.vehicles[1].imposed.start, 10.0, 1e-12, "first accept");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Execution: success, timeout, a changed maneuver, Confirmations that stop.
 */
class MscmExecutionTestCase : public TestCase
{
  public:
    MscmExecutionTestCase()
        : TestCase("execution: Confirmations, success, timeout, changed maneuver, silent HV")
    {
    }

  private:
    void DoRun() override
    {
        // Success: the HV changes at 10.8 s; the RV is told and releases.
        {
            Bench b({1000.0, 990.0});
            b.Start(1);
            for (int k = 0; k < 8; ++k)
            {
                b.Step();
            }
            b.vehicles[0].self.state.lane = 1;
            b.vehicles[0].self.lastLaneChange = b.now;
            b.Step();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "ended");
            if (b.vehicles[0].ended.empty())
            {
                return;
            }
            const CoordinationRecord& r = b.vehicles[0].ended[0];
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::SUCCESSFUL, "successful");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.actualTime, 10.8, 1e-9, "the lane change time");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.endTime, 10.9, 1e-9, "noticed at the next step");
            // Confirmations: at acceptance (10.0) and at 10.1 ... 10.8.
            NS_TEST_ASSERT_MSG_EQ(r.confirmations, 9u, "one Confirmation per 100 ms");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].profile, false, "the RV releases");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].directed, -1, "the HV is released");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].Count(MscmMessage::EXECUTION_STATUS), 1u, "");
        }
        // Timeout at the completion estimate + 3 s, with an HV cancellation.
        {
            Bench b({1000.0, 990.0});
            b.Start(1);
            b.RunUntilEnded();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "ended");
            if (b.vehicles[0].ended.empty())
            {
                return;
            }
            const CoordinationRecord& r = b.vehicles[0].ended[0];
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::TIMEOUT, "timeout");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.endTime, 14.0, 1e-9, "completion + 3 s");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].Count(MscmMessage::HV_CANCELLATION), 1u, "");
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].profile, false, "the RV releases");
        }
        // The HV changes its maneuver (another lane).
        {
            Bench b({1000.0, 990.0});
            b.Start(1);
            b.Step();
            b.vehicles[0].self.state.lane = 2;
            b.Step();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "ended");
            if (!b.vehicles[0].ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended[0].reason,
                                      CoordinationRecord::CHANGED_LANES_ELSEWHERE,
                                      "");
            }
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].profile, false, "the RV is told");
        }
        // No longer beneficial from the intended time on.
        {
            Bench b({1000.0, 990.0});
            b.Start(1);
            b.vehicles[0].beneficial = false;
            b.RunUntilEnded();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended.size(), 1u, "ended");
            if (!b.vehicles[0].ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ended[0].reason,
                                      CoordinationRecord::NOT_BENEFICIAL,
                                      "");
                NS_TEST_ASSERT_MSG_EQ_TOL(b.vehicles[0].ended[0].endTime,
                                          11.0,
                                          1e-9,
                                          "checked from the intended time");
            }
        }
        // Confirmations stop arriving: the RV releases after RvConfirmationTimeout, not before.
        {
            Bench b({1000.0, 990.0});
            b.Start(1);
            b.mute[0] = true;
            for (int k = 0; k < 5; ++k)
            {
                b.Step();
            }
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].profile, true, "still yielding at 0.5 s");
            b.Step();
            NS_TEST_ASSERT_MSG_EQ(b.vehicles[1].profile, false, "released after 0.5 s");
            NS_TEST_ASSERT_MSG_EQ(b.agents[1].IsBusy(), false, "RV free again");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief What is not acted upon is counted; the heard separation mode.
 */
class MscmIgnoredAndHeardTestCase : public TestCase
{
  public:
    MscmIgnoredAndHeardTestCase()
        : TestCase("stale, out-of-order, foreign and unknown messages; heard coordinations")
    {
    }

  private:
    void DoRun() override
    {
        Bench b({100.0, 90.0, 4800.0, 1000.0});
        b.Start(1);
        // Vehicle 2 overheard the Request and the Response: a coordination 300 m away, across
        // the seam of the periodic road.
        NS_TEST_ASSERT_MSG_GT(b.vehicles[2].ignored[MscmStatistics::NOT_FOR_US], 0, "foreign");
        NS_TEST_ASSERT_MSG_EQ(b.agents[2].HeardActiveNear(4800.0, b.now), true, "300 m away");
        NS_TEST_ASSERT_MSG_EQ(b.agents[3].HeardActiveNear(1000.0, b.now), false, "900 m away");
        NS_TEST_ASSERT_MSG_EQ(b.agents[3].HeardActiveNear(599.0, b.now), true, "499 m away");
        // Confirmations keep it alive; the completion ends it for the listeners.
        b.Step();
        b.Step();
        NS_TEST_ASSERT_MSG_EQ(b.agents[2].HeardActiveNear(4800.0, b.now), true, "still active");
        b.vehicles[0].self.state.lane = 1;
        b.vehicles[0].self.lastLaneChange = b.now;
        b.Step();
        NS_TEST_ASSERT_MSG_EQ(b.agents[2].HeardActiveNear(4800.0, b.now), false, "completed");

        // A coordination heard of once is forgotten after HeardLifetime.
        Bench c({1000.0, 990.0, 1300.0});
        c.mute[1] = true;
        c.Start(1);
        c.mute[0] = true;
        for (int k = 0; k < 9; ++k)
        {
            c.Step();
        }
        NS_TEST_ASSERT_MSG_EQ(c.agents[2].HeardActiveNear(1300.0, c.now), true, "0.9 s");
        c.Step();
        NS_TEST_ASSERT_MSG_EQ(c.agents[2].HeardActiveNear(1300.0, c.now), false, "1 s: gone");

        // Stale and out-of-order messages.
        Bench d({1000.0, 990.0});
        MscmMessage m;
        m.type = MscmMessage::RESERVATION;
        m.source = 0;
        m.destinations = {1};
        m.hasManeuver = true;
        m.maneuverId = 9;
        m.timestamp = d.now - 1.5;
        d.agents[1].Receive(m, d.vehicles[1].self, d.now);
        NS_TEST_ASSERT_MSG_EQ(d.vehicles[1].ignored[MscmStatistics::STALE], 1, "stale");
        m.timestamp = d.now - 0.2;
        d.agents[1].Receive(m, d.vehicles[1].self, d.now);
        NS_TEST_ASSERT_MSG_EQ(d.vehicles[1].ignored[MscmStatistics::UNKNOWN_MANEUVER],
                              1,
                              "a maneuver it takes no part in");
        m.timestamp = d.now - 0.3;
        d.agents[1].Receive(m, d.vehicles[1].self, d.now);
        NS_TEST_ASSERT_MSG_EQ(d.vehicles[1].ignored[MscmStatistics::OUT_OF_ORDER], 1, "older");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Timestamps through the codec: a message sent between two traffic steps and encoded
 * never carries a time after its sending, so that a receiver a fraction of a millisecond
 * later does not take it for a message from the future.
 */
class MscmTimestampTestCase : public TestCase
{
  public:
    MscmTimestampTestCase()
        : TestCase("off-grid send times through the codec: never after the sending, so an "
                   "early arrival is not stale")
    {
    }

  private:
    void DoRun() override
    {
        // The codec: a timestamp is encoded at or before the sending, within one unit.
        for (int k = 0; k < 1000; ++k)
        {
            MscmMessage m;
            m.type = MscmMessage::RESPONSE;
            m.timestamp = 10.0 + k * 0.0001237 + 1e-7;
            m.source = 1;
            m.destinations = {0};
            m.hasManeuver = true;
            m.hasResponse = true;
            std::vector<uint8_t> bytes = MscmCodec::Encode(m);
            MscmMessage out;
            NS_TEST_ASSERT_MSG_EQ(MscmCodec::Deserialize(bytes.data(), bytes.size(), out),
                                  true,
                                  "decodes");
            NS_TEST_ASSERT_MSG_LT_OR_EQ(out.timestamp,
                                        m.timestamp + 1e-9,
                                        "not after the sending at " << m.timestamp);
            NS_TEST_ASSERT_MSG_GT(out.timestamp,
                                  m.timestamp - MscmCodec::TIME_UNIT - 1e-9,
                                  "within one unit at " << m.timestamp);
        }
        // On-grid times stay exact.
        for (double t : {0.1, 0.3, 10.7, 123.4})
        {
            MscmMessage m;
            m.type = MscmMessage::INTENT;
            m.timestamp = t;
            m.trajectory = {{t, 0.0, 0, 0.0}};
            std::vector<uint8_t> bytes = MscmCodec::Encode(m);
            MscmMessage out;
            MscmCodec::Deserialize(bytes.data(), bytes.size(), out);
            NS_TEST_ASSERT_MSG_EQ_TOL(out.timestamp, t, 1e-9, "on the grid: " << t);
        }
        // The protocol: the RV answers a Request the instant it arrives (between two steps,
        // at 10.0006 s); its Response reaches the HV 0.2 ms later, through the codec.
        Bench b({1000.0, 990.0});
        b.deaf[1] = true;
        b.Start(1);
        MscmMessage r;
        r.type = MscmMessage::RESPONSE;
        r.timestamp = 10.0006;
        r.source = 1;
        r.destinations = {0};
        r.hasManeuver = true;
        r.maneuverId = 7;
        r.maneuver = b.vehicles[0].sent.at(0).maneuver;
        r.hasResponse = true;
        r.accepted = true;
        std::vector<uint8_t> bytes = MscmCodec::Encode(r);
        MscmMessage decoded;
        NS_TEST_ASSERT_MSG_EQ(MscmCodec::Deserialize(bytes.data(), bytes.size(), decoded),
                              true,
                              "decodes");
        b.agents[0].Receive(decoded, b.vehicles[0].self, 10.0008);
        NS_TEST_ASSERT_MSG_EQ(b.vehicles[0].ignored[MscmStatistics::STALE], 0, "not stale");
        NS_TEST_ASSERT_MSG_EQ(b.agents[0].GetHostState(), MscmAgent::EXECUTION, "agreed");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The J3186 protocol logic of one vehicle, event by event.
 */
class MscmAgentTestSuite : public TestSuite
{
  public:
    MscmAgentTestSuite()
        : TestSuite("intent-sharing-mscm-agent", UNIT)
    {
        AddTestCase(new MscmNegotiationTestCase, TestCase::QUICK);
        AddTestCase(new MscmExecutionTestCase, TestCase::QUICK);
        AddTestCase(new MscmIgnoredAndHeardTestCase, TestCase::QUICK);
        AddTestCase(new MscmTimestampTestCase, TestCase::QUICK);
    }
};

static MscmAgentTestSuite g_mscmAgentTestSuite; //!< the suite
