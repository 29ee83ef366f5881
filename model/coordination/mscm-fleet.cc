/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-fleet.h"

#include "mscm-application.h"
#include "vehicle-perception.h"

#include "ns3/abort.h"
#include "ns3/intent-v2x-predictor.h"
#include "ns3/log.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("MscmFleet");

NS_OBJECT_ENSURE_REGISTERED(MscmFleet);

TypeId
MscmFleet::GetTypeId()
{
    static TypeId tid = TypeId("ns3::MscmFleet")
                            .SetParent<Object>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<MscmFleet>();
    return tid;
}

MscmFleet::MscmFleet()
{
    NS_LOG_FUNCTION(this);
}

MscmFleet::~MscmFleet()
{
    NS_LOG_FUNCTION(this);
}

void
MscmFleet::DoDispose()
{
    // A fleet nobody holds any more (no application, its helper gone) leaves the steps.
    if (m_traffic)
    {
        m_traffic->TraceDisconnectWithoutContext("Step", MakeCallback(&MscmFleet::OnStep, this));
    }
    m_controller = nullptr;
    m_traffic = nullptr;
    m_apps.clear();
    m_predictors.reset();
    m_shadow.reset();
    Object::DoDispose();
}

void
MscmFleet::Install(Ptr<CoordinationController> controller)
{
    NS_LOG_FUNCTION(this << controller);
    NS_ABORT_MSG_IF(m_traffic, "MscmFleet::Install called twice");
    NS_ABORT_MSG_IF(!controller->GetTraffic(),
                    "MscmFleet::Install: install the controller on the traffic first");
    m_controller = controller;
    m_traffic = controller->GetTraffic();
    m_predictors =
        std::make_unique<PredictorSet>(m_traffic->GetStepper(), controller->GetPredictorConfig());
    m_predictors->SetAgeObserver([this](double age) {
        if (!m_counterfactual)
        {
            m_controller->GetStatistics().AddIntentAge(age);
        }
    });
    if (controller->GetShadowPredictor() != CoordinationController::NONE)
    {
        m_shadow = std::make_unique<PredictorSet>(m_traffic->GetStepper(),
                                                  controller->GetShadowPredictorConfig());
    }
    m_apps.assign(m_traffic->GetNVehicles(), nullptr);
    m_traffic->TraceConnectWithoutContext("Step", MakeCallback(&MscmFleet::OnStep, this));
}

void
MscmFleet::AddApplication(uint32_t id, Ptr<MscmApplication> app)
{
    NS_ABORT_MSG_IF(!m_traffic, "MscmFleet::AddApplication before Install");
    NS_ABORT_MSG_IF(id >= m_apps.size(), "MscmFleet: no vehicle " << id);
    m_apps[id] = app;
}

Ptr<MscmApplication>
MscmFleet::GetApplication(uint32_t id) const
{
    return id < m_apps.size() ? m_apps[id] : nullptr;
}

void
MscmFleet::SetEquipped(const std::vector<uint8_t>& equipped)
{
    NS_ABORT_MSG_IF(!m_traffic, "MscmFleet::SetEquipped before Install");
    NS_ABORT_MSG_IF(!equipped.empty() && equipped.size() != m_traffic->GetNVehicles(),
                    "MscmFleet::SetEquipped: " << equipped.size() << " flags for "
                                               << m_traffic->GetNVehicles() << " vehicles");
    m_equipped = equipped;
    m_predictors->SetEquipped(m_equipped.empty() ? nullptr : &m_equipped);
    if (m_shadow)
    {
        m_shadow->SetEquipped(m_equipped.empty() ? nullptr : &m_equipped);
    }
}

IntentV2xPredictor&
MscmFleet::GetPlannerFor(const VehiclePerception& perception)
{
    return m_predictors->PlannerFor(perception.GetIntents(), perception.GetSensorRange());
}

TrajectoryPredictor&
MscmFleet::GetPredictorFor(const VehiclePerception& perception)
{
    return m_predictors->For(perception.GetIntents(), perception.GetSensorRange());
}

TrajectoryPredictor*
MscmFleet::GetShadowPredictorFor(const VehiclePerception& perception)
{
    return m_shadow ? &m_shadow->For(perception.GetIntents(), perception.GetSensorRange())
                    : nullptr;
}

std::string
MscmFleet::GetPredictorName() const
{
    return m_predictors ? m_predictors->GetName() : "";
}

void
MscmFleet::OnStep(Ptr<const HighwayTraffic> traffic)
{
    const TrafficState& world = m_traffic->GetState();
    m_predictors->Observe(world);
    if (m_shadow)
    {
        m_shadow->Observe(world);
    }
    // Every vehicle in identifier order: timers and execution checks first (so that every
    // coordination that ended at this step has ended before anyone checks the separation),
    // then the trigger checks, then the Intents.
    for (const Ptr<MscmApplication>& app : m_apps)
    {
        if (app)
        {
            app->Tick();
        }
    }
    if (m_controller->GetTriggerCheck().IsDue(world, m_traffic->GetStepper()))
    {
        for (const Ptr<MscmApplication>& app : m_apps)
        {
            if (app)
            {
                app->CheckTrigger();
            }
        }
    }
    for (const Ptr<MscmApplication>& app : m_apps)
    {
        if (app)
        {
            app->TrackIntent();
        }
    }
}

void
MscmFleet::NotifyStarted(const CoordinationRecord& r)
{
    m_activeHosts.push_back(r.hv);
    m_activeRecords.push_back(r);
}

void
MscmFleet::NotifyEnded(const CoordinationRecord& r)
{
    for (size_t k = 0; k < m_activeRecords.size(); ++k)
    {
        if (m_activeRecords[k].id == r.id)
        {
            m_activeRecords.erase(m_activeRecords.begin() + k);
            m_activeHosts.erase(m_activeHosts.begin() + k);
            break;
        }
    }
}

std::vector<CoordinationRecord>
MscmFleet::GetActive() const
{
    std::vector<CoordinationRecord> out;
    for (const CoordinationRecord& r : m_activeRecords)
    {
        const Ptr<MscmApplication>& app = r.hv < m_apps.size() ? m_apps[r.hv] : nullptr;
        out.push_back(app ? app->GetAgent().GetHostRecord() : r);
    }
    return out;
}

void
MscmFleet::CountIntentAudience(uint32_t sender)
{
    MscmStatistics& stats = m_controller->GetStatistics();
    const uint32_t bins = stats.intentsInRange.size();
    if (bins == 0)
    {
        return;
    }
    const TrafficState& w = m_traffic->GetState();
    const RoadGeometry& road = w.GetRoad();
    const uint32_t i = w.IndexOf(sender);
    const double xi = road.X(w.GetDirection(i), w.GetPosition(i));
    const double yi = road.Y(w.GetDirection(i), w.GetLane(i));
    const double range = bins * stats.distanceBin;
    const double length = road.GetLength();
    auto count = [&](uint32_t j) {
        if (j == i || j >= m_apps.size() || !m_apps[j])
        {
            return;
        }
        double dx = road.Signed(xi, road.X(w.GetDirection(j), w.GetPosition(j)));
        if (std::abs(dx) >= range)
        {
            return;
        }
        double dy = yi - road.Y(w.GetDirection(j), w.GetLane(j));
        auto bin = static_cast<uint32_t>(std::sqrt(dx * dx + dy * dy) / stats.distanceBin);
        if (bin < bins)
        {
            ++stats.intentsInRange[bin];
        }
    };
    // Each lane's vehicles are sorted by position: only those within the range (plus a margin
    // for rounding; the test above is the exact one) are visited, O(range) instead of O(N).
    const double reach = range + 1.0;
    if (2.0 * reach >= length)
    {
        for (uint32_t j = 0; j < w.GetN(); ++j)
        {
            count(j);
        }
        return;
    }
    for (uint32_t gl = 0; gl < road.GetTotalLanes(); ++gl)
    {
        const std::vector<uint32_t>& lane = w.GetLaneVehicles(gl);
        if (lane.empty())
        {
            continue;
        }
        // The position in this lane's direction that is at the sender's x.
        const double centre = w.GetDirection(lane.front()) == 0 ? xi : length - xi;
        double lo = centre - reach;
        double hi = centre + reach;
        auto visit = [&](double from, double to) {
            auto first =
                std::lower_bound(lane.begin(), lane.end(), from, [&w](uint32_t j, double x) {
                    return w.GetPosition(j) < x;
                });
            for (auto it = first; it != lane.end() && w.GetPosition(*it) < to; ++it)
            {
                count(*it);
            }
        };
        if (!road.IsPeriodic())
        {
            visit(std::max(lo, 0.0), std::min(hi, length) + 1e-9);
        }
        else if (lo < 0.0)
        {
            visit(lo + length, length + 1.0);
            visit(-1.0, hi);
        }
        else if (hi > length)
        {
            visit(lo, length + 1.0);
            visit(-1.0, hi - length);
        }
        else
        {
            visit(lo, hi);
        }
    }
}

} // namespace ns3
