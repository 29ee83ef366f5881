/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-agent.h"

#include "ns3/abort.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

namespace
{
constexpr double EPS = 1e-9; //!< tolerance of time comparisons [s]

/**
 * Periodic messages are sent from Tick, which runs on the traffic's step grid, while the
 * schedule may start between two steps (a Response arrives when it arrives): a message is due
 * from half an interval before its time, so that the cadence stays one per interval.
 * \param next the scheduled time [s]
 * \param interval the period [s]
 * \param now current time [s]
 * \return true if due
 */
bool
IsDue(double next, double interval, double now)
{
    return now + 0.5 * interval + EPS >= next;
}
} // namespace

MscmAgent::MscmAgent(uint32_t id, const RoadGeometry& road, const Config& config, Actions& actions)
    : m_id(id),
      m_road(road),
      m_config(config),
      m_actions(&actions)
{
}

void
MscmAgent::SetState(Role role, State to, uint32_t maneuverId)
{
    State& s = role == HOST ? m_hvState : m_rvState;
    if (s == to)
    {
        return;
    }
    State from = s;
    s = to;
    m_actions->StateChanged(role, from, to, maneuverId);
}

void
MscmAgent::Send(MscmMessage& m, const Self& self, double now)
{
    m.timestamp = now;
    m.source = m_id;
    m.state = self.state;
    m_actions->Send(m);
}

void
MscmAgent::SendToRv(MscmMessage::Type type, const Self& self, double now)
{
    MscmMessage m;
    m.type = type;
    m.destinations.push_back(m_record.rv);
    m.hasManeuver = true;
    m.maneuverId = m_record.id;
    m.maneuver.executant = m_id;
    m.maneuver.affected = m_record.rv;
    m.maneuver.targetLane = static_cast<uint8_t>(m_record.targetLane);
    m.maneuver.startTime = m_record.intendedTime;
    m.maneuver.endTime = m_record.timeoutTime;
    if (type == MscmMessage::HV_CANCELLATION)
    {
        m.hasReason = true;
        m.reason = MscmMessage::UNABLE_TO_CONFORM;
    }
    if (type == MscmMessage::EXECUTION_STATUS)
    {
        m.hasStatus = true;
        m.status = MscmMessage::COMPLETED;
    }
    Send(m, self, now);
}

uint32_t
MscmAgent::NewManeuverId()
{
    NS_ABORT_MSG_IF(m_id >= 65536 || m_started >= 65536,
                    "MscmAgent: maneuver identifiers of vehicle " << m_id << " exhausted");
    return m_id * 65536 + m_started++;
}

void
MscmAgent::Start(const CoordinationRecord& record, const Self& self, double now)
{
    if (IsBusy())
    {
        return; // the caller checks IsBusy(); a busy vehicle never starts a second one
    }
    m_record = record;
    m_record.timeoutTime = record.completionTime + m_config.timeoutMargin;
    m_record.outcome = CoordinationRecord::NEGOTIATING;
    m_record.reason = CoordinationRecord::NONE;
    m_record.requests = 0;
    m_record.responses = 0;
    m_record.confirmations = 0;
    SetState(HOST, NEGOTIATION, m_record.id);
    // Book-keeping before sending: a channel may deliver the answer within Send.
    ++m_record.requests;
    m_nextHvMessage = now + m_config.requestInterval;
    SendToRv(MscmMessage::REQUEST, self, now);
}

void
MscmAgent::EndHost(CoordinationRecord::Outcome outcome,
                   CoordinationRecord::Reason reason,
                   const Self& self,
                   double now,
                   bool cancel)
{
    if (m_hvState == EXECUTION)
    {
        m_actions->SetDirectedLane(-1);
    }
    m_record.outcome = outcome;
    m_record.reason = reason;
    m_record.endTime = now;
    SetState(HOST, AWARENESS, m_record.id);
    // The last word to the RV, once our own state is final.
    if (cancel)
    {
        SendToRv(MscmMessage::HV_CANCELLATION, self, now);
    }
    else if (outcome == CoordinationRecord::SUCCESSFUL)
    {
        SendToRv(MscmMessage::EXECUTION_STATUS, self, now);
    }
    m_actions->Ended(m_record);
}

void
MscmAgent::ReleaseRemote()
{
    if (m_rvState == AWARENESS)
    {
        return;
    }
    m_actions->ReleaseProfile();
    SetState(REMOTE, AWARENESS, m_rvManeuver);
}

void
MscmAgent::Stop(const Self& self, double now)
{
    ReleaseRemote();
    if (m_hvState != AWARENESS)
    {
        EndHost(m_hvState == NEGOTIATION ? CoordinationRecord::UNSUCCESSFUL_NEGOTIATION
                                         : CoordinationRecord::UNSUCCESSFUL_EXECUTION,
                CoordinationRecord::STOPPED,
                self,
                now,
                false);
    }
}

bool
MscmAgent::CheckFresh(const MscmMessage& m, double now)
{
    if (m.timestamp < now - m_config.maxMessageAge - EPS || m.timestamp > now + EPS)
    {
        m_actions->Ignored(m, MscmStatistics::STALE);
        return false;
    }
    for (auto& [sender, last] : m_lastTimestamp)
    {
        if (sender == m.source)
        {
            if (m.timestamp < last - EPS)
            {
                m_actions->Ignored(m, MscmStatistics::OUT_OF_ORDER);
                return false;
            }
            last = m.timestamp;
            return true;
        }
    }
    m_lastTimestamp.emplace_back(m.source, m.timestamp);
    return true;
}

void
MscmAgent::Overheard(const MscmMessage& m, double now)
{
    if (!m.hasManeuver)
    {
        return;
    }
    const bool over = m.type == MscmMessage::HV_CANCELLATION ||
                      m.type == MscmMessage::EXECUTION_STATUS ||
                      (m.type == MscmMessage::RESPONSE && m.hasResponse && !m.accepted);
    auto it = std::find_if(m_heard.begin(), m_heard.end(), [&](const Heard& h) {
        return h.maneuverId == m.maneuverId;
    });
    if (over)
    {
        if (it != m_heard.end())
        {
            m_heard.erase(it);
        }
        return;
    }
    const double x = m_road.X(m.state.direction, m_road.Wrap(m.state.position));
    if (it == m_heard.end())
    {
        m_heard.push_back({m.maneuverId, x, now + m_config.heardLifetime});
    }
    else
    {
        it->x = x;
        it->expires = now + m_config.heardLifetime;
    }
}

bool
MscmAgent::HeardActiveNear(double x, double now) const
{
    for (const Heard& h : m_heard)
    {
        if (h.expires > now + EPS && std::abs(m_road.Signed(x, h.x)) < m_config.separation)
        {
            return true;
        }
    }
    return false;
}

void
MscmAgent::Receive(const MscmMessage& m, const Self& self, double now)
{
    if (m.type == MscmMessage::INTENT || m.source == m_id)
    {
        return; // Intents are the predictor's business; never our own
    }
    if (!CheckFresh(m, now))
    {
        return;
    }
    Overheard(m, now);
    if (!m.IsFor(m_id))
    {
        m_actions->Ignored(m, MscmStatistics::NOT_FOR_US);
        return;
    }
    switch (m.type)
    {
    case MscmMessage::REQUEST:
        OnRequest(m, self, now);
        return;
    case MscmMessage::RESPONSE:
        OnResponse(m, self, now);
        return;
    case MscmMessage::RESERVATION:
    case MscmMessage::HV_CANCELLATION:
    case MscmMessage::EXECUTION_STATUS:
        if (m_rvState == AWARENESS || !m.hasManeuver || m.maneuverId != m_rvManeuver)
        {
            m_actions->Ignored(m, MscmStatistics::UNKNOWN_MANEUVER);
            return;
        }
        if (m.source != m_rvHost)
        {
            m_actions->Ignored(m, MscmStatistics::WRONG_SENDER);
            return;
        }
        m_rvLastHeard = now;
        if (m.type != MscmMessage::RESERVATION)
        {
            ReleaseRemote();
        }
        return;
    default:
        // Emergency reservations and RV cancellation requests are not part of this study's
        // protocol: counted, not acted upon.
        m_actions->Ignored(m, MscmStatistics::UNKNOWN_MANEUVER);
        return;
    }
}

void
MscmAgent::OnRequest(const MscmMessage& m, const Self& self, double now)
{
    if (!m.hasManeuver || m.maneuver.executant != m.source)
    {
        m_actions->Ignored(m, MscmStatistics::WRONG_SENDER);
        return;
    }
    MscmMessage r;
    r.type = MscmMessage::RESPONSE;
    r.destinations.push_back(m.source);
    r.hasManeuver = true;
    r.maneuverId = m.maneuverId;
    r.maneuver = m.maneuver;
    r.hasResponse = true;
    const bool same =
        m_rvState == EXECUTION && m_rvManeuver == m.maneuverId && m_rvHost == m.source;
    if (same)
    {
        // A repeated Request: our Response was lost. Answer again, keep yielding.
        m_rvLastHeard = now;
        r.accepted = true;
        Send(r, self, now);
        return;
    }
    if (IsBusy())
    {
        r.accepted = false;
        r.hasReason = true;
        r.reason = MscmMessage::UNABLE_TO_CONFORM;
        Send(r, self, now);
        return;
    }
    m_rvManeuver = m.maneuverId;
    m_rvHost = m.source;
    m_rvEnd = m.maneuver.endTime;
    m_rvLastHeard = now;
    SetState(REMOTE, EXECUTION, m_rvManeuver);
    m_actions->ImposeProfile(
        AccelerationProfile::DecelerateThenHold(now,
                                                m_config.rvDeceleration,
                                                m_config.rvDecelerationDuration,
                                                m_rvEnd));
    r.accepted = true;
    Send(r, self, now);
}

void
MscmAgent::OnResponse(const MscmMessage& m, const Self& self, double now)
{
    if (m_hvState == AWARENESS || !m.hasManeuver || m.maneuverId != m_record.id)
    {
        m_actions->Ignored(m, MscmStatistics::UNKNOWN_MANEUVER);
        return;
    }
    if (m.source != m_record.rv || !m.hasResponse)
    {
        m_actions->Ignored(m, MscmStatistics::WRONG_SENDER);
        return;
    }
    ++m_record.responses;
    if (m_hvState != NEGOTIATION)
    {
        return; // a duplicate of the Response we acted on
    }
    m_record.responseTime = now;
    if (!m.accepted)
    {
        EndHost(CoordinationRecord::UNSUCCESSFUL_NEGOTIATION,
                CoordinationRecord::RV_BUSY,
                self,
                now,
                false);
        return;
    }
    m_record.outcome = CoordinationRecord::EXECUTING;
    m_record.agreedTime = now;
    SetState(HOST, EXECUTION, m_record.id);
    m_actions->SetDirectedLane(static_cast<int32_t>(m_record.targetLane));
    ++m_record.confirmations;
    m_nextHvMessage = now + m_config.confirmationInterval;
    SendToRv(MscmMessage::RESERVATION, self, now);
}

void
MscmAgent::Tick(const Self& self, double now)
{
    // RV side: the profile's end, or the HV fell silent.
    if (m_rvState == EXECUTION &&
        (now + EPS >= m_rvEnd || now - m_rvLastHeard > m_config.rvConfirmationTimeout + EPS))
    {
        ReleaseRemote();
    }
    // Forget what is too old to matter.
    if (!m_heard.empty())
    {
        m_heard.erase(std::remove_if(m_heard.begin(),
                                     m_heard.end(),
                                     [now](const Heard& h) { return h.expires <= now + EPS; }),
                      m_heard.end());
    }
    if (!m_lastTimestamp.empty())
    {
        const double oldest = now - m_config.maxMessageAge;
        m_lastTimestamp.erase(std::remove_if(m_lastTimestamp.begin(),
                                             m_lastTimestamp.end(),
                                             [oldest](const std::pair<uint32_t, double>& p) {
                                                 return p.second < oldest - EPS;
                                             }),
                              m_lastTimestamp.end());
    }

    if (m_hvState == NEGOTIATION)
    {
        if (now + EPS >= m_record.triggerTime + m_config.negotiationTimeout)
        {
            EndHost(CoordinationRecord::UNSUCCESSFUL_NEGOTIATION,
                    CoordinationRecord::NO_RESPONSE,
                    self,
                    now,
                    true);
            return;
        }
        if (IsDue(m_nextHvMessage, m_config.requestInterval, now))
        {
            ++m_record.requests;
            m_nextHvMessage += m_config.requestInterval;
            SendToRv(MscmMessage::REQUEST, self, now);
        }
        return;
    }
    if (m_hvState != EXECUTION)
    {
        return;
    }
    const uint32_t lane = self.state.lane;
    if (lane == m_record.targetLane)
    {
        m_record.actualTime = self.lastLaneChange;
        EndHost(CoordinationRecord::SUCCESSFUL, CoordinationRecord::LANE_CHANGED, self, now, false);
        return;
    }
    if (lane != m_record.fromLane)
    {
        EndHost(CoordinationRecord::UNSUCCESSFUL_EXECUTION,
                CoordinationRecord::CHANGED_LANES_ELSEWHERE,
                self,
                now,
                true);
        return;
    }
    if (now + EPS >= m_record.timeoutTime)
    {
        EndHost(CoordinationRecord::UNSUCCESSFUL_EXECUTION,
                CoordinationRecord::TIMEOUT,
                self,
                now,
                true);
        return;
    }
    if (now + EPS >= m_record.intendedTime && !m_actions->IsStillBeneficial(m_record.targetLane))
    {
        EndHost(CoordinationRecord::UNSUCCESSFUL_EXECUTION,
                CoordinationRecord::NOT_BENEFICIAL,
                self,
                now,
                true);
        return;
    }
    if (IsDue(m_nextHvMessage, m_config.confirmationInterval, now))
    {
        ++m_record.confirmations;
        m_nextHvMessage += m_config.confirmationInterval;
        SendToRv(MscmMessage::RESERVATION, self, now);
    }
}

} // namespace ns3
