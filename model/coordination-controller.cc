/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "coordination-controller.h"

#include "constant-acceleration-predictor.h"
#include "constant-speed-predictor.h"
#include "intent-predictor.h"

#include "ns3/abort.h"
#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/enum.h"
#include "ns3/log.h"
#include "ns3/uinteger.h"

#include <sstream>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("CoordinationController");

NS_OBJECT_ENSURE_REGISTERED(CoordinationController);

TypeId
CoordinationController::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::CoordinationController")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<CoordinationController>()
            .AddAttribute(
                "Predictor",
                "Where the trajectories the trigger uses come from",
                EnumValue(BASELINE),
                MakeEnumAccessor(&CoordinationController::m_predictor),
                MakeEnumChecker(BASELINE, "baseline", BASELINE_CA, "baseline-ca", INTENT, "intent"))
            .AddAttribute("DPred",
                          "Intent predictor: window length ahead of the ego [m]",
                          DoubleValue(500.0),
                          MakeDoubleAccessor(&CoordinationController::m_dPred),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("WindowBehind",
                          "Intent predictor: vehicles kept behind the ego in each lane",
                          UintegerValue(2),
                          MakeUintegerAccessor(&CoordinationController::m_behind),
                          MakeUintegerChecker<uint32_t>())
            .AddAttribute("HistorySamples",
                          "baseline-ca: speed samples (one per traffic step) of the "
                          "least-squares acceleration estimate",
                          UintegerValue(10),
                          MakeUintegerAccessor(&CoordinationController::m_historySamples),
                          MakeUintegerChecker<uint32_t>(2))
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
            .AddAttribute("TimeoutMargin",
                          "Execution timeout after the estimated completion time",
                          TimeValue(Seconds(3.0)),
                          MakeTimeAccessor(&CoordinationController::m_timeoutMargin),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("NegotiationTimeout",
                          "No Response within this time: unsuccessful negotiation",
                          TimeValue(Seconds(1.0)),
                          MakeTimeAccessor(&CoordinationController::m_negotiationTimeout),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("Prefilter",
                          "Skip, before predicting, vehicles that cannot trigger",
                          BooleanValue(true),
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
    m_manager.reset();
    Object::DoDispose();
}

bool
CoordinationController::ParsePredictor(const std::string& name, Predictor& predictor)
{
    if (name == "baseline")
    {
        predictor = BASELINE;
    }
    else if (name == "baseline-ca")
    {
        predictor = BASELINE_CA;
    }
    else if (name == "intent")
    {
        predictor = INTENT;
    }
    else
    {
        return false;
    }
    return true;
}

std::string
CoordinationController::CheckConfiguration() const
{
    // CoordinationManager refuses a horizon shorter than the trigger window (same tolerance).
    if (m_horizon.GetSeconds() + 1e-9 < m_window.GetSeconds())
    {
        std::ostringstream os;
        os << "ns3::CoordinationController::Horizon (" << m_horizon.As(Time::S)
           << ") must be at least ns3::CoordinationController::TriggerWindow ("
           << m_window.As(Time::S) << "): allowed range [" << m_window.As(Time::S) << ", +inf)";
        return os.str();
    }
    return "";
}

void
CoordinationController::Install(Ptr<HighwayTraffic> traffic)
{
    NS_LOG_FUNCTION(this << traffic);
    NS_ABORT_MSG_IF(m_manager, "CoordinationController::Install called twice");
    m_traffic = traffic;
    traffic->SetDirectedBenefit(m_benefit);
    const double dt = traffic->GetTimeStep().GetSeconds();
    std::unique_ptr<TrajectoryPredictor> predictor;
    switch (m_predictor)
    {
    case BASELINE:
        predictor = std::make_unique<ConstantSpeedPredictor>(dt);
        break;
    case BASELINE_CA:
        predictor = std::make_unique<ConstantAccelerationPredictor>(m_historySamples, dt);
        break;
    case INTENT:
        predictor = std::make_unique<IntentPredictor>(traffic->GetStepper(), m_dPred, m_behind);
        break;
    }
    LaneChangeTrigger::Config tc;
    tc.benefit = m_benefit;
    tc.overtakingOnly = m_directions == OVERTAKING;
    tc.window = m_window.GetSeconds();
    tc.rvDeceleration = m_rvDeceleration;
    tc.rvDecelerationDuration = m_rvDecelerationDuration.GetSeconds();
    tc.laneChangeDuration = m_laneChangeDuration.GetSeconds();
    CoordinationManager::Config mc;
    mc.checkInterval = m_checkInterval.GetSeconds();
    mc.horizon = m_horizon.GetSeconds();
    mc.separation = m_separation;
    mc.timeoutMargin = m_timeoutMargin.GetSeconds();
    mc.negotiationTimeout = m_negotiationTimeout.GetSeconds();
    mc.prefilter = m_prefilter;
    mc.prefilterRange = m_prefilterRange;
    mc.prefilterMargin = m_prefilterMargin;
    m_manager = std::make_unique<CoordinationManager>(std::move(predictor), tc, mc);
    traffic->TraceConnectWithoutContext("Step",
                                        MakeCallback(&CoordinationController::OnStep, this));
}

void
CoordinationController::OnStep(Ptr<const HighwayTraffic> traffic)
{
    m_manager->AfterStep(m_traffic->GetControlState(), m_traffic->GetStepper());
    for (const CoordinationRecord& r : m_manager->GetStarted())
    {
        NS_LOG_INFO("t=" << r.triggerTime << " coordination " << r.id << " HV " << r.hv << " RV "
                         << r.rv << " lane " << r.fromLane << " -> " << r.targetLane << " intended "
                         << r.intendedTime);
        m_startedTrace(r);
    }
    for (const CoordinationRecord& r : m_manager->GetEnded())
    {
        NS_LOG_INFO("t=" << r.endTime << " coordination " << r.id << " "
                         << CoordinationRecord::OutcomeName(r.outcome) << " ("
                         << CoordinationRecord::ReasonName(r.reason) << ")");
        m_records.push_back(r);
        m_endedTrace(r);
    }
}

const std::vector<CoordinationRecord>&
CoordinationController::GetActive() const
{
    return m_manager->GetActive();
}

const CoordinationManager::Counters&
CoordinationController::GetCounters() const
{
    return m_manager->GetCounters();
}

std::string
CoordinationController::GetPredictorName() const
{
    return m_manager ? m_manager->GetPredictor().GetName() : "";
}

} // namespace ns3
