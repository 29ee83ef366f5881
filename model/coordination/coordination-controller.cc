/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "coordination-controller.h"

#include "ns3/abort.h"
#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/enum.h"
#include "ns3/log.h"
#include "ns3/uinteger.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("CoordinationController");

NS_OBJECT_ENSURE_REGISTERED(CoordinationController);

namespace
{

/// Every predictor a run can use, in the attributes' order.
const CoordinationController::Predictor g_predictors[] = {CoordinationController::BASELINE,
                                                          CoordinationController::BASELINE_CA,
                                                          CoordinationController::INTENT,
                                                          CoordinationController::INTENT_V2X};

/**
 * \param first the attribute's default, listed first
 * \return the checker of a predictor attribute: \p first, then every predictor of
 * g_predictors, each by its PredictorName
 */
Ptr<const AttributeChecker>
MakePredictorChecker(CoordinationController::Predictor first)
{
    Ptr<EnumChecker> checker = Create<EnumChecker>();
    checker->AddDefault(first, CoordinationController::PredictorName(first));
    for (CoordinationController::Predictor p : g_predictors)
    {
        if (p != first)
        {
            checker->Add(p, CoordinationController::PredictorName(p));
        }
    }
    return checker;
}

} // namespace

TypeId
CoordinationController::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::CoordinationController")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<CoordinationController>()
            .AddAttribute("Predictor",
                          "Where the trajectories the trigger uses come from",
                          EnumValue(BASELINE),
                          MakeEnumAccessor(&CoordinationController::m_predictor),
                          MakePredictorChecker(BASELINE))
            .AddAttribute("ShadowPredictor",
                          "A diagnostic: a second predictor evaluated on every trigger check "
                          "the run's predictor evaluates, with its own trigger check; it "
                          "changes nothing in the run, and each coordination records whether "
                          "and when the shadow's trigger fired too (none: no shadow; intent "
                          "reads the simulator's window, an oracle for intent-v2x)",
                          EnumValue(NONE),
                          MakeEnumAccessor(&CoordinationController::m_shadow),
                          MakePredictorChecker(NONE))
            .AddAttribute("DPred",
                          "intent and intent-v2x: window length ahead of the ego [m]",
                          DoubleValue(500.0),
                          MakeDoubleAccessor(&CoordinationController::m_dPred),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("WindowBehind",
                          "intent and intent-v2x: vehicles kept behind the ego in each lane "
                          "(the study's 'vehicles immediately behind': 1; 2 was the earlier "
                          "default)",
                          UintegerValue(1),
                          MakeUintegerAccessor(&CoordinationController::m_behind),
                          MakeUintegerChecker<uint32_t>())
            .AddAttribute("HistorySamples",
                          "baseline-ca: speed samples (one per traffic step) of the "
                          "least-squares acceleration estimate",
                          UintegerValue(10),
                          MakeUintegerAccessor(&CoordinationController::m_historySamples),
                          MakeUintegerChecker<uint32_t>(2))
            .AddAttribute("MaxIntentAge",
                          "intent-v2x: an Intent older than this is not used (the vehicle is "
                          "then predicted as by the baseline)",
                          TimeValue(MilliSeconds(1500)),
                          MakeTimeAccessor(&CoordinationController::m_maxIntentAge),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("CheckInterval",
                          "Time between two trigger checks of a vehicle",
                          TimeValue(MilliSeconds(100)),
                          MakeTimeAccessor(&CoordinationController::m_checkInterval),
                          MakeTimeChecker(MilliSeconds(1)))
            .AddAttribute("Horizon",
                          "Prediction horizon (at least the trigger window)",
                          TimeValue(Seconds(6.0)),
                          MakeTimeAccessor(&CoordinationController::m_horizon),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("TriggerWindow",
                          "Look-ahead of both trigger conditions",
                          TimeValue(Seconds(5.0)),
                          MakeTimeAccessor(&CoordinationController::m_window),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("TriggerPersistence",
                          "Not the study's rule (0 s: the first step at which the change is "
                          "safe and beneficial with the RV's profile): that step fires only if "
                          "the change stays safe and beneficial at every step for this long "
                          "after it (within the Horizon)",
                          TimeValue(Seconds(0)),
                          MakeTimeAccessor(&CoordinationController::m_persistence),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("Benefit",
                          "What 'beneficial' means for the trigger and the HV's lane change",
                          EnumValue(MobilModel::OWN_GAIN),
                          MakeEnumAccessor(&CoordinationController::m_benefit),
                          MakeEnumChecker(MobilModel::OWN_GAIN,
                                          "own-gain",
                                          MobilModel::FULL_INCENTIVE,
                                          "full-incentive"))
            .AddAttribute("Directions",
                          "Which lane changes may trigger a coordination",
                          EnumValue(OVERTAKING),
                          MakeEnumAccessor(&CoordinationController::m_directions),
                          MakeEnumChecker(OVERTAKING, "overtaking", BOTH, "both"))
            .AddAttribute("RvDeceleration",
                          "Acceleration of the RV profile's first phase [m/s^2]",
                          DoubleValue(-2.0),
                          MakeDoubleAccessor(&CoordinationController::m_rvDeceleration),
                          MakeDoubleChecker<double>(-10.0, 0.0))
            .AddAttribute("RvDecelerationDuration",
                          "Length of the RV profile's first phase",
                          TimeValue(Seconds(1.0)),
                          MakeTimeAccessor(&CoordinationController::m_rvDecelerationDuration),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("LaneChangeDuration",
                          "Estimated completion minus intended lane-change time (lane "
                          "changes of the traffic model are instantaneous)",
                          TimeValue(Seconds(0)),
                          MakeTimeAccessor(&CoordinationController::m_laneChangeDuration),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("Separation",
                          "No coordination starts this close to the HV of an active one [m]",
                          DoubleValue(500.0),
                          MakeDoubleAccessor(&CoordinationController::m_separation),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("CountBlocked",
                          "Measure the separation rule: a check it skips is evaluated too, its "
                          "result only counted (would it have fired?), at the cost of a check "
                          "per skipped one; the run's outcomes are the same either way",
                          BooleanValue(false),
                          MakeBooleanAccessor(&CoordinationController::m_countBlocked),
                          MakeBooleanChecker())
            .AddAttribute("Prefilter",
                          "Skip, before predicting, vehicles whose lane change is not nearly "
                          "beneficial now (a heuristic: it also skips checks whose prediction "
                          "would trigger, so it changes results; off by default)",
                          BooleanValue(false),
                          MakeBooleanAccessor(&CoordinationController::m_prefilter),
                          MakeBooleanChecker())
            .AddAttribute("PrefilterRange",
                          "Pre-filter: the target-lane follower is at most this far behind [m]",
                          DoubleValue(150.0),
                          MakeDoubleAccessor(&CoordinationController::m_prefilterRange),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("PrefilterMargin",
                          "Pre-filter: the ego's gain may be this far below the threshold now, "
                          "unless it closes in on a slower leader [m/s^2]",
                          DoubleValue(0.3),
                          MakeDoubleAccessor(&CoordinationController::m_prefilterMargin),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("DeliveryBinWidth",
                          "Intent delivery ratio by distance: width of a distance bin [m]",
                          DoubleValue(100.0),
                          MakeDoubleAccessor(&CoordinationController::m_distanceBin),
                          MakeDoubleChecker<double>(1.0))
            .AddAttribute("DeliveryBins",
                          "Intent delivery ratio by distance: number of bins (0: not counted)",
                          UintegerValue(10),
                          MakeUintegerAccessor(&CoordinationController::m_distanceBins),
                          MakeUintegerChecker<uint32_t>(0, 1000))
            .AddAttribute("Neighbours",
                          "Baselines: the vehicles they know (study: the ego, its leader and "
                          "follower in its lane and in each adjacent lane; extended: also the "
                          "follower of each adjacent-lane follower)",
                          EnumValue(TrajectoryPredictor::STUDY),
                          MakeEnumAccessor(&CoordinationController::m_neighbours),
                          MakeEnumChecker(TrajectoryPredictor::STUDY,
                                          "study",
                                          TrajectoryPredictor::EXTENDED,
                                          "extended"))
            .AddAttribute("WindowEdge",
                          "Intent predictor: how the edge vehicle beyond DPred moves (braking: "
                          "constant speed unless it must brake harder than comfortably; "
                          "constant-speed: never brakes)",
                          EnumValue(IntentPredictor::EDGE_BRAKING),
                          MakeEnumAccessor(&CoordinationController::m_windowEdge),
                          MakeEnumChecker(IntentPredictor::EDGE_BRAKING,
                                          "braking",
                                          IntentPredictor::EDGE_CONSTANT_SPEED,
                                          "constant-speed"))
            .AddAttribute("WindowRear",
                          "Intent predictor: how the rearmost window member of each lane moves "
                          "(model: the driving model, empty road behind it; constant-speed: "
                          "an edge vehicle like the one beyond DPred)",
                          EnumValue(IntentPredictor::REAR_MODEL),
                          MakeEnumAccessor(&CoordinationController::m_windowRear),
                          MakeEnumChecker(IntentPredictor::REAR_MODEL,
                                          "model",
                                          IntentPredictor::REAR_CONSTANT_SPEED,
                                          "constant-speed"))
            .AddTraceSource("CoordinationStarted",
                            "The trigger fired: a coordination starts negotiating",
                            MakeTraceSourceAccessor(&CoordinationController::m_startedTrace),
                            "ns3::CoordinationController::RecordTracedCallback")
            .AddTraceSource("CoordinationEnded",
                            "A coordination ended (outcome and reason in the record)",
                            MakeTraceSourceAccessor(&CoordinationController::m_endedTrace),
                            "ns3::CoordinationController::RecordTracedCallback");
    return tid;
}

CoordinationController::CoordinationController()
{
    NS_LOG_FUNCTION(this);
}

CoordinationController::~CoordinationController()
{
    NS_LOG_FUNCTION(this);
}

void
CoordinationController::DoDispose()
{
    m_traffic = nullptr;
    m_check.reset();
    m_shadowCheck.reset();
    Object::DoDispose();
}

bool
CoordinationController::ParsePredictor(const std::string& name, Predictor& predictor)
{
    for (Predictor p : g_predictors)
    {
        if (name == PredictorName(p))
        {
            predictor = p;
            return true;
        }
    }
    return false;
}

const char*
CoordinationController::PredictorName(Predictor predictor)
{
    switch (predictor)
    {
    case BASELINE:
        return "baseline";
    case BASELINE_CA:
        return "baseline-ca";
    case INTENT:
        return "intent";
    case INTENT_V2X:
        return "intent-v2x";
    case NONE:
        return "none";
    }
    return "unknown";
}

LaneChangeTrigger::Config
CoordinationController::GetTriggerConfig() const
{
    LaneChangeTrigger::Config tc;
    tc.benefit = m_benefit;
    tc.overtakingOnly = m_directions == OVERTAKING;
    tc.window = m_window.GetSeconds();
    tc.rvDeceleration = m_rvDeceleration;
    tc.rvDecelerationDuration = m_rvDecelerationDuration.GetSeconds();
    tc.laneChangeDuration = m_laneChangeDuration.GetSeconds();
    tc.persistence = m_persistence.GetSeconds();
    return tc;
}

std::string
CoordinationController::CheckConfiguration() const
{
    TriggerCheck::Config mc;
    mc.checkInterval = m_checkInterval.GetSeconds();
    mc.horizon = m_horizon.GetSeconds();
    return TriggerCheck::Validate(GetTriggerConfig(), mc);
}

std::string
CoordinationController::CheckConfiguration(Time step) const
{
    std::string error = CheckConfiguration();
    if (!error.empty())
    {
        return error;
    }
    // The checks run after traffic steps, every round(CheckInterval / step) of them.
    const double ratio = m_checkInterval.GetSeconds() / step.GetSeconds();
    if (step.IsStrictlyPositive() &&
        (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9))
    {
        std::ostringstream os;
        os << "ns3::CoordinationController::CheckInterval=" << m_checkInterval.As(Time::MS)
           << " is not a whole multiple of the traffic step (" << step.As(Time::MS)
           << "), after which the checks run: allowed " << step.As(Time::MS) << ", "
           << (2 * step).As(Time::MS) << ", ...";
        return os.str();
    }
    return "";
}

void
CoordinationController::Install(Ptr<HighwayTraffic> traffic)
{
    NS_LOG_FUNCTION(this << traffic);
    NS_ABORT_MSG_IF(m_check, "CoordinationController::Install called twice");
    const std::string error = CheckConfiguration(traffic->GetTimeStep());
    NS_ABORT_MSG_IF(!error.empty(), "CoordinationController: " << error);
    m_traffic = traffic;
    traffic->SetDirectedBenefit(m_benefit);
    TriggerCheck::Config mc;
    mc.checkInterval = m_checkInterval.GetSeconds();
    mc.horizon = m_horizon.GetSeconds();
    mc.prefilter = m_prefilter;
    mc.prefilterRange = m_prefilterRange;
    mc.prefilterMargin = m_prefilterMargin;
    m_check = std::make_unique<TriggerCheck>(GetTriggerConfig(), mc);
    if (m_shadow != NONE)
    {
        m_shadowCheck =
            std::make_unique<TriggerCheck>(m_check->GetTrigger().GetConfig(), m_check->GetConfig());
    }
    m_shadowCounters = ShadowCounters();
    ResetMessageStatistics();
}

PredictorSet::Config
CoordinationController::GetPredictorConfig() const
{
    NS_ABORT_MSG_IF(!m_traffic, "CoordinationController::GetPredictorConfig before Install");
    PredictorSet::Config pc;
    pc.kind = static_cast<PredictorSet::Kind>(m_predictor);
    pc.timeStep = m_traffic->GetTimeStep().GetSeconds();
    pc.neighbours = m_neighbours;
    pc.historySamples = m_historySamples;
    pc.dPred = m_dPred;
    pc.behind = m_behind;
    pc.edge = m_windowEdge;
    pc.rear = m_windowRear;
    pc.maxIntentAge = m_maxIntentAge.GetSeconds();
    return pc;
}

PredictorSet::Config
CoordinationController::GetShadowPredictorConfig() const
{
    NS_ABORT_MSG_IF(m_shadow == NONE, "CoordinationController: no ShadowPredictor");
    PredictorSet::Config pc = GetPredictorConfig();
    pc.kind = static_cast<PredictorSet::Kind>(m_shadow);
    return pc;
}

void
CoordinationController::ResetMessageStatistics()
{
    m_stats = MscmStatistics();
    m_stats.distanceBin = m_distanceBin;
    m_stats.intentsInRange.assign(m_distanceBins, 0);
    m_stats.intentsDelivered.assign(m_distanceBins, 0);
}

void
CoordinationController::NotifyStarted(const CoordinationRecord& r)
{
    NS_LOG_INFO("t=" << r.triggerTime << " coordination " << r.id << " HV " << r.hv << " RV "
                     << r.rv << " lane " << r.fromLane << " -> " << r.targetLane << " intended "
                     << r.intendedTime);
    m_startedTrace(r);
}

void
CoordinationController::NotifyEnded(const CoordinationRecord& r)
{
    NS_LOG_INFO("t=" << r.endTime << " coordination " << r.id << " "
                     << CoordinationRecord::OutcomeName(r.outcome) << " ("
                     << CoordinationRecord::ReasonName(r.reason) << ")");
    if (!std::isnan(r.responseTime))
    {
        m_stats.responseLatency.Add(r.responseTime - r.triggerTime);
    }
    m_records.push_back(r);
    m_endedTrace(r);
}

const TriggerCheck::Counters&
CoordinationController::GetCounters() const
{
    static const TriggerCheck::Counters none;
    return m_check ? m_check->GetCounters() : none;
}

double
CoordinationController::Distance(uint32_t a, uint32_t b) const
{
    return m_traffic->GetDistance(a, b);
}

} // namespace ns3
