/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-application.h"

#include "ns3/abort.h"
#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/enum.h"
#include "ns3/intent-v2x-predictor.h"
#include "ns3/log.h"
#include "ns3/mobil-model.h"
#include "ns3/mscm-codec.h"
#include "ns3/mscm-transport.h"
#include "ns3/pointer.h"
#include "ns3/received-intent.h"
#include "ns3/simulator.h"
#include "ns3/uinteger.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("MscmApplication");

NS_OBJECT_ENSURE_REGISTERED(MscmApplication);

namespace
{

/**
 * \brief A periodic timer run after the traffic steps: whether it is due now and, if so, its
 * next due time, one or more whole periods after this one (so that the due times keep their
 * own grid and the average period is exact even when the steps do not divide it).
 * \param due the due time [s], advanced when due
 * \param period the period [s] (> 0)
 * \param now current time [s]
 * \return true if it was due
 */
bool
TakeDue(double& due, double period, double now)
{
    if (now + 1e-9 < due)
    {
        return false;
    }
    due += period * std::max(1.0, std::ceil((now + 1e-9 - due) / period));
    return true;
}

} // namespace

TypeId
MscmApplication::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::MscmApplication")
            .SetParent<Application>()
            .SetGroupName("IntentSharing")
            .AddConstructor<MscmApplication>()
            .AddAttribute("RequestInterval",
                          "HV: time between two Requests during the negotiation",
                          TimeValue(MilliSeconds(100)),
                          MakeTimeAccessor(&MscmApplication::m_requestInterval),
                          MakeTimeChecker(MilliSeconds(1)))
            .AddAttribute("NegotiationTimeout",
                          "HV: no Response within this time: unsuccessful negotiation",
                          TimeValue(Seconds(1.0)),
                          MakeTimeAccessor(&MscmApplication::m_negotiationTimeout),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("ConfirmationInterval",
                          "HV: time between two Confirmations (maneuverReservation) during "
                          "the execution",
                          TimeValue(MilliSeconds(100)),
                          MakeTimeAccessor(&MscmApplication::m_confirmationInterval),
                          MakeTimeChecker(MilliSeconds(1)))
            .AddAttribute("TimeoutMargin",
                          "HV: the execution times out this long after its initial estimate "
                          "of the completion time",
                          TimeValue(Seconds(3.0)),
                          MakeTimeAccessor(&MscmApplication::m_timeoutMargin),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("RvConfirmationTimeout",
                          "RV: stops yielding when no message of its HV arrived for this long "
                          "(five Confirmation periods by default)",
                          TimeValue(MilliSeconds(500)),
                          MakeTimeAccessor(&MscmApplication::m_rvConfirmationTimeout),
                          MakeTimeChecker(MilliSeconds(1)))
            .AddAttribute("MaxMessageAge",
                          "Protocol messages older than this (by their timestamp) are stale "
                          "and ignored",
                          TimeValue(Seconds(1.0)),
                          MakeTimeAccessor(&MscmApplication::m_maxMessageAge),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("HeardLifetime",
                          "Heard separation mode: a coordination heard of counts as active "
                          "for this long after its last message",
                          TimeValue(Seconds(1.0)),
                          MakeTimeAccessor(&MscmApplication::m_heardLifetime),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("SendIntents",
                          "Whether the vehicle broadcasts Intents (its planned trajectory): "
                          "auto (over 802.11p always, so that every predictor loads the "
                          "channel alike; on the ideal channel, which has no load, only when "
                          "the predictor or the ShadowPredictor is intent-v2x, the one that "
                          "reads them), true or false",
                          EnumValue(INTENTS_AUTO),
                          MakeEnumAccessor(&MscmApplication::m_intentSending),
                          MakeEnumChecker(INTENTS_AUTO,
                                          "auto",
                                          INTENTS_ALWAYS,
                                          "true",
                                          INTENTS_NEVER,
                                          "false"))
            .AddAttribute("IntentInterval",
                          "Tracking trajectories: an Intent at least this often",
                          TimeValue(Seconds(1.0)),
                          MakeTimeAccessor(&MscmApplication::m_intentInterval),
                          MakeTimeChecker(MilliSeconds(1)))
            .AddAttribute("IntentPolicy",
                          "When Intents are sent: tracking (when the vehicle or its plan "
                          "departs from its last Intent, and at least every IntentInterval) or "
                          "periodic (every IntentPeriod)",
                          EnumValue(INTENT_TRACKING),
                          MakeEnumAccessor(&MscmApplication::m_intentPolicy),
                          MakeEnumChecker(INTENT_TRACKING, "tracking", INTENT_PERIODIC, "periodic"))
            .AddAttribute("IntentPeriod",
                          "Periodic policy: time between two Intents (kept on average: each "
                          "is sent at the first traffic step at or after its due time)",
                          TimeValue(MilliSeconds(100)),
                          MakeTimeAccessor(&MscmApplication::m_intentPeriod),
                          MakeTimeChecker(MilliSeconds(1)))
            .AddAttribute("IntentPositionThreshold",
                          "Tracking trajectories: a new Intent when the vehicle is this far "
                          "from where its last Intent placed it [m] (CAM-style 4 m)",
                          DoubleValue(4.0),
                          MakeDoubleAccessor(&MscmApplication::m_intentPosition),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("IntentSpeedThreshold",
                          "Tracking trajectories: a new Intent when the speed differs this "
                          "much from the last Intent's [m/s] (CAM-style 0.5 m/s)",
                          DoubleValue(0.5),
                          MakeDoubleAccessor(&MscmApplication::m_intentSpeed),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("PlanCheckInterval",
                          "Tracking trajectories: how often the vehicle recomputes its plan and "
                          "compares it, over the horizon, with its last Intent (0: compare only "
                          "its current position and speed with the last Intent, every step)",
                          TimeValue(MilliSeconds(200)),
                          MakeTimeAccessor(&MscmApplication::m_planCheckInterval),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("PlanAhead",
                          "The plan's window (an approximation of the forecast, for speed): "
                          "at most this many known vehicles ahead of the ego in each lane, the "
                          "nearest (0: the whole prediction window, as the trigger's forecast; "
                          "with 4, plans measured identical to the whole window's)",
                          UintegerValue(4),
                          MakeUintegerAccessor(&MscmApplication::m_planAhead),
                          MakeUintegerChecker<uint32_t>())
            .AddAttribute("IntentPointInterval",
                          "Time between two points of the trajectory an Intent carries",
                          TimeValue(MilliSeconds(500)),
                          MakeTimeAccessor(&MscmApplication::m_intentPointInterval),
                          MakeTimeChecker(MilliSeconds(100)))
            .AddAttribute("IntentHorizon",
                          "Length of the planned trajectory an Intent carries",
                          TimeValue(Seconds(6.0)),
                          MakeTimeAccessor(&MscmApplication::m_intentHorizon),
                          MakeTimeChecker(Seconds(0)))
            .AddTraceSource("Tx",
                            "A message was sent",
                            MakeTraceSourceAccessor(&MscmApplication::m_txTrace),
                            "ns3::MscmApplication::MessageTracedCallback")
            .AddTraceSource("Rx",
                            "A message was received and decoded",
                            MakeTraceSourceAccessor(&MscmApplication::m_rxTrace),
                            "ns3::MscmApplication::MessageTracedCallback")
            .AddTraceSource("Drop",
                            "A malformed packet was dropped",
                            MakeTraceSourceAccessor(&MscmApplication::m_dropTrace),
                            "ns3::MscmApplication::DropTracedCallback")
            .AddTraceSource("Ignored",
                            "A message was not acted upon (not for us, unknown maneuver, "
                            "stale, out of order, wrong sender)",
                            MakeTraceSourceAccessor(&MscmApplication::m_ignoredTrace),
                            "ns3::MscmApplication::DropTracedCallback")
            .AddTraceSource("StateChanged",
                            "The HV or RV state machine changed state",
                            MakeTraceSourceAccessor(&MscmApplication::m_stateTrace),
                            "ns3::MscmApplication::StateTracedCallback")
            .AddTraceSource("CoordinationEnded",
                            "A coordination this vehicle led as HV ended",
                            MakeTraceSourceAccessor(&MscmApplication::m_endedTrace),
                            "ns3::CoordinationController::RecordTracedCallback");
    return tid;
}

MscmApplication::MscmApplication()
    : m_random(CreateObject<UniformRandomVariable>())
{
    NS_LOG_FUNCTION(this);
}

int64_t
MscmApplication::AssignStreams(int64_t stream)
{
    m_random->SetStream(stream);
    return 1 + (m_transport ? m_transport->AssignStreams(stream + 1) : 0);
}

MscmApplication::~MscmApplication()
{
    NS_LOG_FUNCTION(this);
}

void
MscmApplication::DoDispose()
{
    m_controller = nullptr;
    m_fleet = nullptr;
    m_traffic = nullptr;
    m_transport = nullptr;
    m_perception = nullptr;
    m_agent.reset();
    m_lastIntent = nullptr;
    Application::DoDispose();
}

std::string
MscmApplication::CheckConfiguration(Time step) const
{
    // The timers run after every traffic step: a period shorter than the step would be
    // stretched to the step without a word.
    const std::pair<const char*, Time> periods[] = {
        {"RequestInterval", m_requestInterval},
        {"ConfirmationInterval", m_confirmationInterval},
        {"IntentInterval", m_intentInterval},
        {"IntentPeriod", m_intentPeriod},
        {"PlanCheckInterval", m_planCheckInterval},
    };
    for (const auto& [name, period] : periods)
    {
        if (std::string(name) == "PlanCheckInterval" && period.IsZero())
        {
            continue; // 0: no plan comparison
        }
        if (period < step)
        {
            std::ostringstream os;
            os << "ns3::MscmApplication::" << name << "=" << period.As(Time::MS)
               << " is shorter than the traffic step (" << step.As(Time::MS)
               << "), after which the timers run: allowed range [" << step.As(Time::MS) << ", +inf)"
               << (std::string(name) == "PlanCheckInterval" ? " or 0" : "");
            return os.str();
        }
    }
    return "";
}

void
MscmApplication::Setup(Ptr<CoordinationController> controller,
                       Ptr<MscmFleet> fleet,
                       uint32_t vehicle,
                       Ptr<MscmTransport> transport,
                       Ptr<VehiclePerception> perception)
{
    NS_LOG_FUNCTION(this << vehicle);
    m_controller = controller;
    m_traffic = controller->GetTraffic();
    NS_ABORT_MSG_IF(!m_traffic,
                    "MscmApplication::Setup: install the controller on a traffic first");
    NS_ABORT_MSG_IF(!fleet || fleet->GetController() != controller,
                    "MscmApplication::Setup: install the fleet on this controller first");
    m_fleet = fleet;
    m_vehicle = vehicle;
    NS_ABORT_MSG_IF(!transport, "MscmApplication::Setup: no transport");
    m_transport = transport;
    m_perception = perception ? perception : CreateObject<VehiclePerception>();
    m_perception->Setup(m_traffic, vehicle);
    m_perception->SetActiveHosts(&fleet->GetActiveHosts());
    m_perception->SetEquipped(fleet->GetEquipped().empty() ? nullptr : &fleet->GetEquipped());
    const std::string error = CheckConfiguration(m_traffic->GetTimeStep());
    NS_ABORT_MSG_IF(!error.empty(), "MscmApplication: " << error);
    const LaneChangeTrigger::Config& tc = controller->GetTriggerCheck().GetTrigger().GetConfig();
    MscmAgent::Config c;
    c.requestInterval = m_requestInterval.GetSeconds();
    c.negotiationTimeout = m_negotiationTimeout.GetSeconds();
    c.confirmationInterval = m_confirmationInterval.GetSeconds();
    c.timeoutMargin = m_timeoutMargin.GetSeconds();
    c.rvConfirmationTimeout = m_rvConfirmationTimeout.GetSeconds();
    c.maxMessageAge = m_maxMessageAge.GetSeconds();
    c.rvDeceleration = tc.rvDeceleration;
    c.rvDecelerationDuration = tc.rvDecelerationDuration;
    c.separation = controller->GetSeparation();
    c.heardLifetime = m_heardLifetime.GetSeconds();
    MscmAgent::Actions& actions = *this;
    m_agent = std::make_unique<MscmAgent>(vehicle, m_traffic->GetRoad(), c, actions);
    m_perception->SetAgent(m_agent.get());
    fleet->AddApplication(vehicle, this);
}

void
MscmApplication::StartApplication()
{
    NS_LOG_FUNCTION(this);
    NS_ABORT_MSG_IF(!m_agent, "MscmApplication started without Setup()");
    m_running = true;
    // Vehicles do not all start their Intent cycle on the same step.
    if (m_intentPolicy == INTENT_PERIODIC)
    {
        m_nextIntentTime = Now() + m_random->GetValue(0.0, m_intentPeriod.GetSeconds());
        m_lastIntentTime = Now();
    }
    else
    {
        m_lastIntentTime = Now() - m_random->GetValue(0.0, m_intentInterval.GetSeconds());
    }
    m_nextPlanCheck = Now() + m_random->GetValue(0.0, m_planCheckInterval.GetSeconds());
    m_lastIntent = nullptr;
    m_sendIntents = m_intentSending == INTENTS_ALWAYS ||
                    (m_intentSending == INTENTS_AUTO &&
                     (m_transport->IsLoadedByMessages() ||
                      m_controller->GetPredictor() == CoordinationController::INTENT_V2X ||
                      m_controller->GetShadowPredictor() == CoordinationController::INTENT_V2X));
    m_transport->SetReceiveCallback(MakeCallback(&MscmApplication::Receive, this));
    m_transport->Start();
}

void
MscmApplication::StopApplication()
{
    NS_LOG_FUNCTION(this);
    // Leave the vehicle as the service found it: no imposed profile, no directed lane.
    if (m_running && m_agent)
    {
        m_agent->Stop(GetSelf(), Now());
    }
    m_running = false;
    m_transport->Stop();
}

double
MscmApplication::Now() const
{
    return m_traffic->GetStateTime();
}

MscmAgent::Self
MscmApplication::GetSelf() const
{
    const TrafficState& w = m_traffic->GetState();
    const uint32_t i = m_vehicle;
    MscmAgent::Self self;
    self.state.direction = static_cast<uint8_t>(w.GetDirection(i));
    self.state.lane = static_cast<uint8_t>(w.GetLane(i));
    self.state.position = w.GetPosition(i);
    self.state.speed = w.GetSpeed(i);
    self.state.acceleration = w.GetAcceleration(i);
    self.state.length = w.GetLength(i);
    self.lastLaneChange = w.GetLastLaneChange(i);
    return self;
}

void
MscmApplication::Tick()
{
    if (!m_running)
    {
        return;
    }
    m_agent->Tick(GetSelf(), Now());
}

void
MscmApplication::CheckTrigger()
{
    if (!m_running || m_agent->IsBusy())
    {
        return;
    }
    const TrafficState& w = m_traffic->GetState();
    const uint32_t i = m_vehicle;
    if (!TriggerCheck::IsEligible(w, i))
    {
        return;
    }
    TriggerCheck& check = m_controller->GetTriggerCheck();
    const double now = Now();
    // A check the separation rule skips is evaluated only to be counted, where asked (would it
    // have fired?); it changes nothing else.
    const bool separated = m_perception->IsCoordinationNear(m_controller->GetSeparation(), now);
    if (separated)
    {
        check.CountSkipped();
        if (!m_controller->GetCountBlocked())
        {
            return;
        }
    }
    m_fleet->SetCounterfactual(separated);
    check.SetCounterfactual(separated);
    const LaneChangeTrigger::Decision& d =
        CheckWith(check, m_fleet->GetPredictorFor(*m_perception));
    check.SetCounterfactual(false);
    m_fleet->SetCounterfactual(false);
    if (separated)
    {
        return;
    }
    CoordinationRecord::ShadowAgreement agreement = CoordinationRecord::NO_SHADOW;
    double shadowIntended = NAN;
    if (TriggerCheck* shadow = m_controller->GetShadowCheck())
    {
        agreement = CheckShadow(*shadow, d, shadowIntended);
    }
    if (!d.fire)
    {
        return;
    }
    CoordinationRecord r;
    r.id = m_agent->NewManeuverId();
    r.hv = m_vehicle;
    r.rv = d.rv;
    r.direction = w.GetDirection(i);
    r.fromLane = w.GetLane(i);
    r.targetLane = d.targetLane;
    r.triggerTime = now;
    r.triggerPosition = w.GetPosition(i);
    r.intendedTime = d.intendedTime;
    r.completionTime = d.completionTime;
    r.shadow = agreement;
    r.shadowIntendedTime = shadowIntended;
    m_agent->Start(r, GetSelf(), now);
    m_fleet->NotifyStarted(m_agent->GetHostRecord());
    m_controller->NotifyStarted(m_agent->GetHostRecord());
}

const LaneChangeTrigger::Decision&
MscmApplication::CheckWith(TriggerCheck& check, TrajectoryPredictor& predictor)
{
    // What this vehicle knows: its sensed view, and what the predictor may read of it.
    return check.Check(m_perception->GetSensedView(),
                       m_perception->GetSelfIndex(),
                       m_traffic->GetStepper(),
                       predictor,
                       m_perception->GetInputFor(predictor),
                       m_perception->GetNeighbourModel(),
                       m_perception->GetEquipped());
}

CoordinationRecord::ShadowAgreement
MscmApplication::CheckShadow(TriggerCheck& shadow,
                             const LaneChangeTrigger::Decision& run,
                             double& intendedTime)
{
    // The same check on the shadow's own predictor and trigger check: nothing of the run's
    // state changes (its own scratch scene, counters and predictor instances).
    const LaneChangeTrigger::Decision& s =
        CheckWith(shadow, *m_fleet->GetShadowPredictorFor(*m_perception));
    CoordinationController::ShadowCounters& c = m_controller->GetShadowCounters();
    c.both += run.fire && s.fire;
    c.runOnly += run.fire && !s.fire;
    c.shadowOnly += !run.fire && s.fire;
    c.neither += !run.fire && !s.fire;
    intendedTime = s.fire ? s.intendedTime : NAN;
    if (!s.fire)
    {
        return CoordinationRecord::SHADOW_NOT_FIRED;
    }
    if (s.targetLane != run.targetLane || s.rv != run.rv)
    {
        return CoordinationRecord::SHADOW_OTHER;
    }
    // Intended times are on the traffic's step grid: half a step tells them apart.
    const double half = 0.5 * m_traffic->GetTimeStep().GetSeconds();
    if (s.intendedTime < run.intendedTime - half)
    {
        return CoordinationRecord::SHADOW_EARLIER;
    }
    if (s.intendedTime > run.intendedTime + half)
    {
        return CoordinationRecord::SHADOW_LATER;
    }
    return CoordinationRecord::SHADOW_SAME;
}

void
MscmApplication::TrackIntent()
{
    if (!m_running || !m_sendIntents)
    {
        return;
    }
    const double now = Now();
    if (m_intentPolicy == INTENT_PERIODIC)
    {
        // Due times keep their grid, so the average rate is exactly 1 / IntentPeriod.
        if (TakeDue(m_nextIntentTime, m_intentPeriod.GetSeconds(), now))
        {
            ComputePlan();
            SendIntent();
        }
        return;
    }
    if (now - m_lastIntentTime + 1e-9 >= m_intentInterval.GetSeconds() || !m_lastIntent)
    {
        if (now - m_lastIntentTime + 1e-9 >= m_intentInterval.GetSeconds())
        {
            ComputePlan();
            SendIntent();
        }
        return;
    }
    // Where the vehicle is against where its last Intent placed it (cheap, every step).
    const TrafficState& w = m_traffic->GetState();
    double s;
    double v;
    uint32_t lane;
    m_lastIntent->At(now, s, v, lane);
    const double ds = w.GetRoad().Signed(w.GetRoad().Wrap(s), w.GetPosition(m_vehicle));
    if (std::abs(ds) > m_intentPosition || std::abs(v - w.GetSpeed(m_vehicle)) > m_intentSpeed ||
        lane != w.GetLane(m_vehicle))
    {
        ComputePlan();
        SendIntent();
        return;
    }
    // What it now plans against what it announced, over the whole horizon.
    if (m_planCheckInterval.IsStrictlyPositive() &&
        TakeDue(m_nextPlanCheck, m_planCheckInterval.GetSeconds(), now))
    {
        ComputePlan();
        double maxDs;
        double maxDv;
        const bool otherLane = m_lastIntent->Compare(m_plan, w.GetRoad(), maxDs, maxDv);
        if (otherLane || maxDs > m_intentPosition || maxDv > m_intentSpeed)
        {
            SendIntent();
        }
    }
}

void
MscmApplication::ComputePlan()
{
    // Once per plan is often enough to forget what nobody may use any more.
    m_perception->GetIntents().Expire(Now(), m_controller->GetMaxIntentAge());
    IntentV2xPredictor& planner = m_fleet->GetPlannerFor(*m_perception);
    planner.Plan(m_traffic->GetState(),
                 m_vehicle,
                 m_intentHorizon.GetSeconds(),
                 m_intentPointInterval.GetSeconds(),
                 m_plan,
                 m_planAhead);
}

void
MscmApplication::SendIntent()
{
    MscmMessage m;
    m.type = MscmMessage::INTENT;
    m.timestamp = Now();
    m.source = m_vehicle;
    m.state = GetSelf().state;
    m.trajectory = m_plan;
    m_lastIntentTime = m.timestamp;
    ++m_intentsSent;
    Send(m);
}

void
MscmApplication::Send(const MscmMessage& m)
{
    const uint32_t bytes = MscmCodec::GetSerializedSize(m);
    MscmStatistics& stats = m_controller->GetStatistics();
    ++stats.types[m.type].sent;
    stats.types[m.type].bytesSent += bytes;
    m_txTrace(m_vehicle, m, bytes);
    NS_LOG_LOGIC("t=" << m.timestamp << " vehicle " << m_vehicle << " sends "
                      << MscmMessage::TypeName(m.type) << " (" << bytes << " B)");
    if (m.type == MscmMessage::INTENT)
    {
        m_fleet->CountIntentAudience(m_vehicle);
        m_lastIntent = ReceivedIntent::Create(m,
                                              m_traffic->GetRoad(),
                                              m_traffic->GetState().GetTypes(),
                                              m_traffic->GetStepper().GetConfig().timeStep);
    }
    m_transport->Send(m);
}

void
MscmApplication::Receive(const MscmDecoder::Decoded& d)
{
    if (!d.message)
    {
        ++m_controller->GetStatistics().malformed;
        m_dropTrace(m_vehicle, "malformed");
        NS_LOG_LOGIC("vehicle " << m_vehicle << " drops a malformed packet of " << d.bytes << " B");
        return;
    }
    if (!m_running)
    {
        return;
    }
    const MscmMessage& m = *d.message;
    if (m.source == m_vehicle)
    {
        return;
    }
    MscmStatistics& stats = m_controller->GetStatistics();
    ++stats.types[m.type].received;
    stats.types[m.type].bytesReceived += d.bytes;
    m_rxTrace(m_vehicle, m, d.bytes);
    if (m.type == MscmMessage::INTENT)
    {
        stats.intentLatency.Add(Now() - m.timestamp);
        if (!stats.intentsDelivered.empty())
        {
            auto bin = static_cast<size_t>(m_controller->Distance(m.source, m_vehicle) /
                                           stats.distanceBin);
            if (bin < stats.intentsDelivered.size())
            {
                ++stats.intentsDelivered[bin];
            }
        }
        if (d.intent && !m_perception->GetIntents().Add(d.intent, Now()))
        {
            Ignored(m, MscmStatistics::OUT_OF_ORDER);
        }
        return;
    }
    m_agent->Receive(m, GetSelf(), Now());
}

void
MscmApplication::ImposeProfile(const AccelerationProfile& profile)
{
    m_traffic->GetControlState().ImposeProfile(m_vehicle, profile);
}

void
MscmApplication::ReleaseProfile()
{
    m_traffic->GetControlState().ReleaseProfile(m_vehicle);
}

void
MscmApplication::SetDirectedLane(int32_t lane)
{
    m_traffic->GetControlState().SetDirectedLane(m_vehicle, lane);
}

bool
MscmApplication::IsStillBeneficial(uint32_t lane)
{
    // On what the HV senses now: its neighbours with their class's driving model.
    const TrafficState& view = m_perception->GetSensedView();
    MobilModel::Evaluation e =
        MobilModel::Evaluate(view, m_traffic->GetStepper(), m_perception->GetSelfIndex(), lane);
    return e.allowed &&
           e.IsBeneficial(m_controller->GetTriggerCheck().GetTrigger().GetConfig().benefit);
}

void
MscmApplication::StateChanged(MscmAgent::Role role,
                              MscmAgent::State from,
                              MscmAgent::State to,
                              uint32_t maneuverId)
{
    NS_LOG_INFO("t=" << Now() << " vehicle " << m_vehicle
                     << (role == MscmAgent::HOST ? " HV " : " RV ") << int(from) << " -> "
                     << int(to) << " maneuver " << maneuverId);
    m_stateTrace(m_vehicle, role, from, to, maneuverId);
}

void
MscmApplication::Ended(const CoordinationRecord& record)
{
    m_endedTrace(record);
    m_fleet->NotifyEnded(record);
    m_controller->NotifyEnded(record);
}

void
MscmApplication::Ignored(const MscmMessage& m, MscmStatistics::Ignored why)
{
    ++m_controller->GetStatistics().ignored[why];
    m_ignoredTrace(m_vehicle, MscmStatistics::IgnoredName(why));
}

} // namespace ns3
