/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "coordination-scenario.h"

#include "ns3/boolean.h"
#include "ns3/config.h"
#include "ns3/double.h"
#include "ns3/error-model.h"
#include "ns3/log-histogram.h"
#include "ns3/mscm-codec.h"
#include "ns3/packet-socket-address.h"
#include "ns3/packet-socket-factory.h"
#include "ns3/pointer.h"
#include "ns3/socket.h"
#include "ns3/test.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-phy.h"

#include <algorithm>
#include <cmath>
#include <map>

using namespace ns3;

namespace
{

/// The reference situation: an HV in lane 0 behind a slower car, an RV in lane 1 alongside.
/// \param w the scenario \param x the HV's position \return {HV, RV}
std::pair<uint32_t, uint32_t>
Reference(CoordinationScenario& w, double x = 1000.0)
{
    uint32_t hv = w.Add(0, x, 30.0, 33.3);
    w.Add(0, x + 40.0, 24.0, 24.0);
    uint32_t rv = w.Add(1, x - 10.0, 30.0, 33.3);
    return {hv, rv};
}

/// \param w the scenario \param id a vehicle \return its PHY
Ptr<WifiPhy>
Phy(CoordinationScenario& w, uint32_t id)
{
    return DynamicCast<WifiNetDevice>(w.mscm.GetDevices().Get(id))->GetPhy();
}

/// Makes a vehicle's radio receive nothing.
void
Deafen(CoordinationScenario& w, uint32_t id)
{
    Ptr<RateErrorModel> em = CreateObject<RateErrorModel>();
    em->SetUnit(RateErrorModel::ERROR_UNIT_PACKET);
    em->SetRate(1.0);
    Phy(w, id)->SetPostReceptionErrorModel(em);
}

/**
 * \brief Vehicle 0's driver brakes again and again, each time unforeseeably: -3 m/s^2 for
 * 0.3 s every 0.6 s from 3 s to 9.5 s.
 * \param traffic the traffic
 */
void
BrakeAgainAndAgain(Ptr<HighwayTraffic> traffic)
{
    for (double t = 3.0; t < 9.5; t += 0.6)
    {
        Simulator::Schedule(Seconds(t), [traffic, t]() {
            traffic->GetControlState().ImposeProfile(
                0,
                AccelerationProfile::DecelerateThenHold(t, -3.0, 0.3, t + 0.6));
        });
    }
}

/// Counts messages by sender and type through the applications' Tx trace.
struct TxLog
{
    std::map<std::pair<uint32_t, uint8_t>, uint32_t> count; //!< (sender, type) -> messages
    std::vector<double> intentTimes;                        //!< Intents of vehicle 0

    void Tx(uint32_t id, const MscmMessage& m, uint32_t)
    {
        ++count[{id, m.type}];
        if (id == 0 && m.type == MscmMessage::INTENT)
        {
            intentTimes.push_back(m.timestamp);
        }
    }

    void Connect(CoordinationScenario& w)
    {
        for (uint32_t k = 0; k < w.apps.GetN(); ++k)
        {
            w.App(k)->TraceConnectWithoutContext("Tx", MakeCallback(&TxLog::Tx, this));
        }
    }
};

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Coordinations over real 802.11p devices.
 */
class MscmOverWaveTestCase : public TestCase
{
  public:
    MscmOverWaveTestCase()
        : TestCase("802.11p: success, RV out of range, busy RV, timeout, changed maneuver")
    {
    }

  private:
    void DoRun() override
    {
        // Success over the radio: the messages cross the channel, the RV yields, the HV merges.
        {
            CoordinationScenario w;
            auto [hv, rv] = Reference(w);
            w.Build("wave");
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (w.ended.empty())
            {
                return;
            }
            const CoordinationRecord& r = w.ended[0];
            NS_TEST_ASSERT_MSG_EQ(r.hv, hv, "HV");
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::SUCCESSFUL, "successful");
            NS_TEST_ASSERT_MSG_GT(r.responses, 0u, "the Response crossed the channel");
            NS_TEST_ASSERT_MSG_GT(r.agreedTime, r.triggerTime, "after a channel delay");
            NS_TEST_ASSERT_MSG_LT(r.agreedTime, r.triggerTime + 0.05, "within milliseconds");
            NS_TEST_ASSERT_MSG_EQ(r.responseTime, r.agreedTime, "the first Response accepted");
            const LogHistogram& rr = w.controller->GetMessageStatistics().responseLatency;
            NS_TEST_ASSERT_MSG_EQ(rr.GetCount(), 1u, "one Request->Response latency");
            NS_TEST_ASSERT_MSG_EQ_TOL(rr.GetMean(),
                                      r.responseTime - r.triggerTime,
                                      1e-3 * (r.responseTime - r.triggerTime),
                                      "its latency");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetLane(hv), 1u, "merged");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, false, "RV released");
            const MscmStatistics& st = w.controller->GetMessageStatistics();
            NS_TEST_ASSERT_MSG_GT(st.types[MscmMessage::RESPONSE].received, 0u, "received");
            NS_TEST_ASSERT_MSG_GT(st.types[MscmMessage::INTENT].received, 0u, "Intents too");
            NS_TEST_ASSERT_MSG_EQ(st.malformed, 0u, "nothing malformed");
        }
        // An RV out of range: about 10 Requests, unsuccessful negotiation after 1 s.
        {
            CoordinationScenario w;
            auto [hv, rv] = Reference(w);
            w.Build("wave");
            Deafen(w, rv);
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (w.ended.empty())
            {
                return;
            }
            const CoordinationRecord& r = w.ended[0];
            NS_TEST_ASSERT_MSG_EQ(r.outcome, CoordinationRecord::UNSUCCESSFUL_NEGOTIATION, "");
            NS_TEST_ASSERT_MSG_EQ(r.reason, CoordinationRecord::NO_RESPONSE, "no response");
            NS_TEST_ASSERT_MSG_EQ_TOL(r.endTime - r.triggerTime, 1.0, 1e-9, "after 1 s");
            NS_TEST_ASSERT_MSG_EQ(r.requests, 10u, "10 Requests");
            NS_TEST_ASSERT_MSG_EQ(std::isnan(r.responseTime), true, "no Response: no latency");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, false, "the RV never yielded");
        }
        // A busy RV: two HVs on both sides want the same RV.
        {
            CoordinationScenario w;
            w.controller->SetAttribute("Directions", StringValue("both"));
            w.controller->SetAttribute("Separation", DoubleValue(0.0));
            w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1040.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 990.0, 30.0, 33.3);
            w.Add(2, 1000.0, 30.0, 33.3);
            w.Add(2, 1065.0, 16.0, 16.0);
            w.Build("wave");
            w.State().SetFrozen(rv, true);
            w.RunFor(10.0);
            uint32_t busy = 0;
            for (const CoordinationRecord& r : w.ended)
            {
                busy += r.reason == CoordinationRecord::RV_BUSY;
            }
            NS_TEST_ASSERT_MSG_GT(busy, 0u, "the second HV was refused over the air");
        }
        // A timeout: a frozen RV cannot yield.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1035.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 995.0, 24.0, 24.0);
            w.Build("wave");
            w.State().SetFrozen(rv, true);
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (!w.ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(w.ended[0].reason, CoordinationRecord::TIMEOUT, "timeout");
                NS_TEST_ASSERT_MSG_GT(w.ended[0].confirmations, 30u, "Confirmations throughout");
            }
            NS_TEST_ASSERT_MSG_EQ(w.State().GetLane(hv), 0u, "no lane change");
        }
        // The HV changes its maneuver: the RV hears the cancellation and stops yielding.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(1, 1000.0, 30.0, 33.3);
            w.Add(1, 1040.0, 24.0, 24.0);
            uint32_t rv = w.Add(2, 990.0, 30.0, 33.3);
            w.Add(0, 1002.0, 30.0, 30.0);
            w.Build("wave");
            w.RunUntilStarted(1);
            w.RunFor(0.2);
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, true, "RV yields");
            w.State().MoveToLane(hv, 0);
            w.RunFor(0.15);
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (!w.ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(w.ended[0].reason,
                                      CoordinationRecord::CHANGED_LANES_ELSEWHERE,
                                      "");
            }
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, false, "cancellation heard");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Losses, forgeries and silence over 802.11p.
 */
class MscmAdversityTestCase : public TestCase
{
  public:
    MscmAdversityTestCase()
        : TestCase("802.11p: lossy channel, forged Response, RV whose Confirmations stop")
    {
    }

  private:
    /// Vehicle 3 forges an acceptance for every Request it overhears.
    void Forge(uint32_t id, const MscmMessage& m, uint32_t)
    {
        if (id != 3 || m.type != MscmMessage::REQUEST || !m_forger)
        {
            return;
        }
        MscmMessage r;
        r.type = MscmMessage::RESPONSE;
        r.timestamp = m.timestamp;
        r.source = m_impersonate ? m.destinations.at(0) : 3;
        r.destinations = {m.source};
        r.hasManeuver = true;
        r.maneuverId = m.maneuverId;
        r.maneuver = m.maneuver;
        r.hasResponse = true;
        r.accepted = true;
        std::vector<uint8_t> bytes = MscmCodec::Encode(r);
        m_forger->Send(Create<Packet>(bytes.data(), bytes.size()));
        ++m_forged;
    }

    void DoRun() override
    {
        // A lossy channel (40 % of frames lost at every receiver): the HV asks again and
        // again, every coordination ends with a recorded outcome, and once none is active the
        // RV does not yield any more.
        {
            uint32_t repeated = 0;
            uint32_t successful = 0;
            for (int64_t stream = 0; stream < 5; ++stream)
            {
                CoordinationScenario w;
                auto [hv, rv] = Reference(w);
                w.Build("wave");
                for (uint32_t k = 0; k < w.apps.GetN(); ++k)
                {
                    Ptr<RateErrorModel> em = CreateObject<RateErrorModel>();
                    em->SetUnit(RateErrorModel::ERROR_UNIT_PACKET);
                    em->SetRate(0.4);
                    em->AssignStreams(100 + 10 * stream + k);
                    Phy(w, k)->SetPostReceptionErrorModel(em);
                }
                w.RunFor(15.0);
                NS_TEST_ASSERT_MSG_EQ(w.mscm.GetFleet()->GetActive().empty(), true, "all ended");
                NS_TEST_ASSERT_MSG_EQ(w.started.size(), w.ended.size(), "every outcome recorded");
                for (const CoordinationRecord& r : w.ended)
                {
                    repeated += r.requests > 1;
                    successful += r.outcome == CoordinationRecord::SUCCESSFUL;
                }
                NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active,
                                      false,
                                      "RV released (stream " << stream << ")");
                NS_TEST_ASSERT_MSG_EQ(w.App(rv)->GetAgent().IsBusy(), false, "RV free");
            }
            NS_TEST_ASSERT_MSG_GT(successful, 2u, "coordinations still succeed");
            NS_TEST_ASSERT_MSG_GT(repeated, 0u, "losses made the HV ask again");
        }
        // A forged Response from a third vehicle: the real RV is deaf, a neighbour accepts in
        // its place; the HV must not execute.
        {
            CoordinationScenario w;
            auto [hv, rv] = Reference(w);
            w.Add(2, 1005.0, 30.0, 30.0); // vehicle 3, the forger
            w.Build("wave");
            Deafen(w, rv);
            Ptr<Node> node = w.nodes.Get(3);
            Ptr<NetDevice> dev = node->GetDevice(0);
            m_forger = Socket::CreateSocket(node, PacketSocketFactory::GetTypeId());
            PacketSocketAddress to;
            to.SetSingleDevice(dev->GetIfIndex());
            to.SetPhysicalAddress(dev->GetBroadcast());
            to.SetProtocol(0x88b5);
            m_forger->Bind();
            m_forger->Connect(to);
            w.App(3)->TraceConnectWithoutContext("Rx",
                                                 MakeCallback(&MscmAdversityTestCase::Forge, this));
            uint64_t wrongBefore = 0;
            w.RunUntilEnded(1);
            NS_TEST_ASSERT_MSG_GT(m_forged, 0u, "forgeries sent");
            NS_TEST_ASSERT_MSG_EQ(w.ended.size(), 1u, "ended");
            if (!w.ended.empty())
            {
                NS_TEST_ASSERT_MSG_EQ(w.ended[0].reason,
                                      CoordinationRecord::NO_RESPONSE,
                                      "the forged acceptance did not count");
                NS_TEST_ASSERT_MSG_EQ(std::isnan(w.ended[0].agreedTime), true, "never agreed");
            }
            NS_TEST_ASSERT_MSG_GT(
                w.controller->GetMessageStatistics().ignored[MscmStatistics::WRONG_SENDER],
                wrongBefore,
                "counted as wrong sender");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetDirectedLane(hv), -1, "never directed");
            m_forger->Close();
            m_forger = nullptr;
        }
        // The same forger, now claiming the RV's identifier (nothing authenticates it: J3186
        // relies on IEEE 1609.2 signatures, which the module does not model): the HV takes
        // the forgery for the RV's acceptance and executes; the HV's Impersonated trace,
        // which knows the true transmitter, counts it.
        {
            CoordinationScenario w;
            auto [hv, rv] = Reference(w);
            w.Add(2, 1005.0, 30.0, 30.0); // vehicle 3, the forger
            w.Build("wave");
            Deafen(w, rv);
            Ptr<Node> node = w.nodes.Get(3);
            Ptr<NetDevice> dev = node->GetDevice(0);
            m_forger = Socket::CreateSocket(node, PacketSocketFactory::GetTypeId());
            PacketSocketAddress to;
            to.SetSingleDevice(dev->GetIfIndex());
            to.SetPhysicalAddress(dev->GetBroadcast());
            to.SetProtocol(0x88b5);
            m_forger->Bind();
            m_forger->Connect(to);
            m_forged = 0;
            m_impersonate = true;
            w.App(3)->TraceConnectWithoutContext("Rx",
                                                 MakeCallback(&MscmAdversityTestCase::Forge, this));
            w.App(hv)->GetTransport()->TraceConnectWithoutContext(
                "Impersonated",
                MakeCallback(&MscmAdversityTestCase::Impersonated, this));
            w.RunUntilStarted(1);
            w.RunFor(0.2);
            NS_TEST_ASSERT_MSG_GT(m_forged, 0u, "forgeries sent");
            NS_TEST_ASSERT_MSG_EQ(w.App(hv)->GetAgent().GetHostState(),
                                  MscmAgent::EXECUTION,
                                  "the forged acceptance is taken for the RV's");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetDirectedLane(hv), 1, "the HV is directed");
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, false, "the RV knows nothing");
            NS_TEST_ASSERT_MSG_GT(m_impersonated, 0u, "counted by the Impersonated trace");
            NS_TEST_ASSERT_MSG_EQ(m_impersonatedClaim, rv, "claiming the RV's identifier");
            m_forger->Close();
            m_forger = nullptr;
            m_impersonate = false;
        }
        // Confirmations stop: the HV's radio falls silent after the agreement; the RV releases
        // its profile on its own, about RvConfirmationTimeout after the HV's last message.
        {
            CoordinationScenario w;
            uint32_t hv = w.Add(0, 1000.0, 30.0, 33.3);
            w.Add(0, 1035.0, 24.0, 24.0);
            uint32_t rv = w.Add(1, 995.0, 24.0, 24.0);
            w.Build("wave");
            w.State().SetFrozen(rv, true);
            w.RunUntilStarted(1);
            w.RunFor(0.3);
            NS_TEST_ASSERT_MSG_EQ(w.State().GetProfile(rv).active, true, "RV yields");
            Phy(w, hv)->SetTxPowerStart(-100.0);
            Phy(w, hv)->SetTxPowerEnd(-100.0);
            const double silent = Simulator::Now().GetSeconds();
            double released = NAN;
            for (int k = 0; k < 20 && std::isnan(released); ++k)
            {
                w.RunFor(0.1);
                if (!w.State().GetProfile(rv).active)
                {
                    released = Simulator::Now().GetSeconds();
                }
            }
            NS_TEST_ASSERT_MSG_EQ(std::isnan(released), false, "the RV released");
            NS_TEST_ASSERT_MSG_GT(released - silent, 0.45, "not before the timeout");
            NS_TEST_ASSERT_MSG_LT(released - silent, 0.75, "soon after it");
            NS_TEST_ASSERT_MSG_EQ(w.App(hv)->GetAgent().GetHostState(),
                                  MscmAgent::EXECUTION,
                                  "the HV does not know");
        }
    }

    /// Impersonated trace sink of the HV.
    void Impersonated(uint32_t, const MscmMessage& m, const Address&)
    {
        ++m_impersonated;
        m_impersonatedClaim = m.source;
    }

    Ptr<Socket> m_forger;                //!< the forging vehicle's socket
    uint32_t m_forged = 0;               //!< forged Responses sent
    bool m_impersonate = false;          //!< forge with the RV's identifier
    uint32_t m_impersonated = 0;         //!< impersonations the HV's trace counted
    uint32_t m_impersonatedClaim = 9999; //!< the identifier they claimed
};

/**
 * \ingroup intent-sharing-tests
 * \brief Intents by the tracking-trajectories rule; the radio across the seam.
 */
class MscmIntentTestCase : public TestCase
{
  public:
    MscmIntentTestCase()
        : TestCase("tracking trajectories: one Intent per second at constant speed, more when "
                   "braking; the periodic policy at its rate; Intent latency; 20 m across the "
                   "seam is 20 m")
    {
    }

  private:
    /// Received signal power per (receiver, sender) from the PHY's monitor trace.
    void Sniff(std::string context,
               Ptr<const Packet>,
               uint16_t,
               WifiTxVector,
               MpduInfo,
               SignalNoiseDbm signal,
               uint16_t)
    {
        const auto node = std::stoul(context.substr(10, context.find('/', 10) - 10));
        m_signal[node] = signal.signal;
    }

    void DoRun() override
    {
        // A lone car at its desired speed on a free road: exactly one Intent per second.
        {
            CoordinationScenario w;
            w.Add(1, 1000.0, 30.0, 30.0);
            w.Add(1, 3000.0, 30.0, 30.0);
            w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
            w.Build("ideal");
            TxLog log;
            log.Connect(w);
            w.RunFor(20.05);
            NS_TEST_ASSERT_MSG_EQ(log.intentTimes.size(), 20u, "one per second");
            for (size_t k = 1; k < log.intentTimes.size(); ++k)
            {
                NS_TEST_ASSERT_MSG_EQ_TOL(log.intentTimes[k] - log.intentTimes[k - 1],
                                          1.0,
                                          1e-9,
                                          "exactly 1 s apart");
            }
        }
        // A car whose driver brakes again and again, each time unforeseeably (-3 m/s^2 for
        // 0.3 s every 0.6 s from 3 s on): an Intent after each braking, more than 1 per second.
        {
            CoordinationScenario w;
            w.Add(1, 1100.0, 30.0, 30.0);
            w.Add(1, 1000.0, 30.0, 30.0);
            w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
            w.Build("ideal");
            TxLog log;
            log.Connect(w);
            BrakeAgainAndAgain(w.traffic);
            w.RunFor(10.05);
            size_t braking = 0;
            for (double t : log.intentTimes)
            {
                braking += t > 3.0 && t < 9.5;
            }
            NS_TEST_ASSERT_MSG_GT(braking, 9u, "more than one Intent per second while braking");
        }
        // The periodic policy: its rate exactly on average, braking or not, also off the
        // step grid (3 Hz: every 333 ms, sent at the first step at or after each due time).
        for (double rate : {3.0, 10.0})
        {
            CoordinationScenario w;
            w.Add(1, 1100.0, 30.0, 30.0);
            w.Add(1, 1000.0, 30.0, 30.0);
            w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
            w.mscm.SetApplicationAttribute("IntentPolicy", StringValue("periodic"));
            w.mscm.SetApplicationAttribute("IntentPeriod", TimeValue(Seconds(1.0 / rate)));
            w.Build("ideal");
            TxLog log;
            log.Connect(w);
            BrakeAgainAndAgain(w.traffic);
            w.RunFor(30.05);
            // The braking vehicle, 30 s: 30 x rate, give or take the first period's phase.
            NS_TEST_ASSERT_MSG_EQ_TOL(static_cast<double>(log.intentTimes.size()),
                                      30.0 * rate,
                                      1.0,
                                      "periodic at " << rate << " Hz");
            double longest = 0.0;
            for (size_t k = 1; k < log.intentTimes.size(); ++k)
            {
                longest = std::max(longest, log.intentTimes[k] - log.intentTimes[k - 1]);
            }
            NS_TEST_ASSERT_MSG_LT(longest, 1.0 / rate + 0.1, "no gap beyond a period and a step");
        }
        // End-to-end latency over 802.11p: the transmit jitter (up to 10 ms) and the airtime,
        // at the 1 ms resolution of the timestamps; on the ideal channel below 1 ms.
        for (const char* channel : {"ideal", "wave"})
        {
            CoordinationScenario w;
            w.Add(1, 1100.0, 30.0, 30.0);
            w.Add(1, 1000.0, 30.0, 30.0);
            w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
            w.mscm.SetApplicationAttribute("IntentPolicy", StringValue("periodic"));
            w.Build(channel);
            w.RunFor(10.05);
            const LogHistogram& lat = w.controller->GetMessageStatistics().intentLatency;
            NS_TEST_ASSERT_MSG_GT(lat.GetCount(), 150u, channel << ": Intents received");
            if (std::string(channel) == "ideal")
            {
                NS_TEST_ASSERT_MSG_LT(lat.GetPercentile(1.0), 1e-3, "ideal: within 1 ms");
            }
            else
            {
                NS_TEST_ASSERT_MSG_GT(lat.GetMean(), 2e-3, "wave: the jitter's mean, 5 ms");
                NS_TEST_ASSERT_MSG_LT(lat.GetMean(), 8e-3, "wave: the jitter's mean, 5 ms");
                NS_TEST_ASSERT_MSG_LT(lat.GetPercentile(1.0),
                                      12e-3,
                                      "wave: at most 10 ms + airtime");
            }
        }
        // The seam: a pair 20 m apart across x = L receives at the power of a pair 20 m apart
        // in the middle of the road.
        {
            CoordinationScenario w(5000.0, 1);
            // Stopped cars (obstacles do not communicate), frozen where they are.
            w.Add(1, 4990.0, 0.0, 30.0); // 0 and 1: across the seam
            w.Add(1, 10.0, 0.0, 30.0);
            w.Add(1, 2490.0, 0.0, 30.0); // 2 and 3: in the middle
            w.Add(1, 2510.0, 0.0, 30.0);
            w.Build("wave");
            for (uint32_t k = 0; k < 4; ++k)
            {
                w.State().SetFrozen(k, true);
            }
            Config::Connect("/NodeList/*/DeviceList/*/$ns3::WifiNetDevice/Phy/MonitorSnifferRx",
                            MakeCallback(&MscmIntentTestCase::Sniff, this));
            w.RunFor(2.05);
            NS_TEST_ASSERT_MSG_EQ(m_signal.size(), 4u, "every vehicle heard");
            NS_TEST_ASSERT_MSG_EQ_TOL(m_signal[1], m_signal[3], 1e-9, "same power at 20 m");
            NS_TEST_ASSERT_MSG_EQ_TOL(m_signal[0], m_signal[2], 1e-9, "both ways");
            NS_TEST_ASSERT_MSG_GT(m_signal[1], -70.0, "a strong signal, not 4980 m away");
        }
    }

    std::map<uint32_t, double> m_signal; //!< last signal [dBm] per receiving node
};

/**
 * \ingroup intent-sharing-tests
 * \brief SendIntents=auto: over 802.11p every predictor's vehicles load the channel with
 * Intents; on the ideal channel only intent-v2x, the predictor that reads them, pays for them.
 */
class MscmIntentSendingTestCase : public TestCase
{
  public:
    MscmIntentSendingTestCase()
        : TestCase("SendIntents: auto sends over 802.11p and for intent-v2x, true and false force")
    {
    }

  private:
    void DoRun() override
    {
        struct Case
        {
            const char* channel;   //!< ideal or wave
            const char* predictor; //!< the controller's predictor
            const char* mode;      //!< SendIntents
            bool sends;            //!< expected
        };

        for (const Case& c : {Case{"ideal", "baseline", "auto", false},
                              Case{"ideal", "intent", "auto", false},
                              Case{"ideal", "intent-v2x", "auto", true},
                              Case{"wave", "baseline", "auto", true},
                              Case{"ideal", "baseline", "true", true},
                              Case{"wave", "intent-v2x", "false", false}})
        {
            CoordinationScenario w(2000.0, 1);
            w.Add(1, 1000.0, 30.0, 30.0);
            w.Add(1, 1100.0, 30.0, 30.0);
            w.controller->SetAttribute("Predictor", StringValue(c.predictor));
            w.mscm.SetApplicationAttribute("SendIntents", StringValue(c.mode));
            w.Build(c.channel);
            TxLog log;
            log.Connect(w);
            w.RunFor(2.05);
            const std::string what =
                std::string(c.channel) + "/" + c.predictor + "/SendIntents=" + c.mode;
            NS_TEST_ASSERT_MSG_EQ(w.App(0)->IsSendingIntents(), c.sends, what);
            NS_TEST_ASSERT_MSG_EQ(log.intentTimes.empty(), (!c.sends), what << ": Intents sent");
            const MscmStatistics& st = w.controller->GetMessageStatistics();
            NS_TEST_ASSERT_MSG_EQ((st.types[MscmMessage::INTENT].received > 0),
                                  c.sends,
                                  what << ": Intents received");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief One vehicle's messages leave in the order they were created, as a MAC queue keeps
 * them, on every channel: what a receiver gets from a sender is a subsequence of what the
 * sender sent, in the same order (an HV's cancellation and its next Request to the same RV
 * must not swap).
 */
class MscmSenderOrderTestCase : public TestCase
{
  public:
    MscmSenderOrderTestCase()
        : TestCase("a sender's messages arrive in the order they were sent (ideal, 802.11p)")
    {
    }

  private:
    /// Tx trace sink: what each vehicle sent, encoded.
    void Tx(uint32_t id, const MscmMessage& m, uint32_t)
    {
        m_sent[id].push_back(MscmCodec::Encode(m));
        const double t = m.timestamp;
        m_sameStep += !m_lastTx[id].empty() && std::abs(m_lastTx[id].back() - t) < 1e-9;
        m_lastTx[id].push_back(t);
    }

    /// Rx trace sink: what each vehicle received, by sender, encoded.
    void Rx(uint32_t id, const MscmMessage& m, uint32_t)
    {
        m_received[{id, m.source}].push_back(MscmCodec::Encode(m));
    }

    void DoRun() override
    {
        for (const char* channel : {"ideal", "wave"})
        {
            m_sent.clear();
            m_received.clear();
            m_lastTx.clear();
            m_sameStep = 0;
            CoordinationScenario w;
            Reference(w);
            w.Add(2, 1005.0, 30.0, 30.0);
            w.mscm.SetApplicationAttribute("SendIntents", StringValue("true"));
            w.Build(channel);
            for (uint32_t k = 0; k < w.apps.GetN(); ++k)
            {
                w.App(k)->TraceConnectWithoutContext(
                    "Tx",
                    MakeCallback(&MscmSenderOrderTestCase::Tx, this));
                w.App(k)->TraceConnectWithoutContext(
                    "Rx",
                    MakeCallback(&MscmSenderOrderTestCase::Rx, this));
            }
            w.RunFor(8.0);
            NS_TEST_ASSERT_MSG_GT(w.started.size(), 0u, channel << ": coordinations");
            NS_TEST_ASSERT_MSG_GT(m_sameStep, 5u, channel << ": messages sent in one step");
            uint32_t pairs = 0;
            for (const auto& [key, got] : m_received)
            {
                const std::vector<std::vector<uint8_t>>& sent = m_sent[key.second];
                size_t next = 0;
                bool inOrder = true;
                for (const std::vector<uint8_t>& g : got)
                {
                    while (next < sent.size() && sent[next] != g)
                    {
                        ++next;
                    }
                    if (next == sent.size())
                    {
                        inOrder = false;
                        break;
                    }
                    ++next;
                }
                NS_TEST_ASSERT_MSG_EQ(inOrder,
                                      true,
                                      channel << ": vehicle " << key.first << " got vehicle "
                                              << key.second << "'s messages out of order");
                ++pairs;
            }
            NS_TEST_ASSERT_MSG_GT(pairs, 5u, channel << ": pairs of vehicles that heard");
        }
    }

    std::map<uint32_t, std::vector<std::vector<uint8_t>>> m_sent; //!< per sender
    std::map<std::pair<uint32_t, uint32_t>, std::vector<std::vector<uint8_t>>>
        m_received;                                   //!< per (receiver, sender)
    std::map<uint32_t, std::vector<double>> m_lastTx; //!< send times per sender
    uint32_t m_sameStep = 0; //!< messages sent in the same instant as the sender's previous
};

/**
 * \ingroup intent-sharing-tests
 * \brief The MSCM protocol with real 802.11p devices.
 */
class MscmProtocolTestSuite : public TestSuite
{
  public:
    MscmProtocolTestSuite()
        : TestSuite("intent-sharing-mscm-protocol", UNIT)
    {
        AddTestCase(new MscmOverWaveTestCase, TestCase::QUICK);
        AddTestCase(new MscmAdversityTestCase, TestCase::QUICK);
        AddTestCase(new MscmIntentTestCase, TestCase::QUICK);
        AddTestCase(new MscmIntentSendingTestCase, TestCase::QUICK);
        AddTestCase(new MscmSenderOrderTestCase, TestCase::QUICK);
    }
};

static MscmProtocolTestSuite g_mscmProtocolTestSuite; //!< the suite
