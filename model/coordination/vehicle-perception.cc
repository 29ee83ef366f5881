/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "vehicle-perception.h"

#include "mscm-agent.h"

#include "ns3/abort.h"
#include "ns3/double.h"
#include "ns3/enum.h"
#include "ns3/log.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("VehiclePerception");

NS_OBJECT_ENSURE_REGISTERED(VehiclePerception);

TypeId
VehiclePerception::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::VehiclePerception")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<VehiclePerception>()
            .AddAttribute("SensorRange",
                          "Vehicles farther than this along the road are not sensed (radar, "
                          "camera and CAM/BSM awareness fused) [m]; also the sensed view of "
                          "intent-v2x. 300 m: a long-range radar's reach and well inside an "
                          "802.11p CAM's",
                          DoubleValue(300.0),
                          MakeDoubleAccessor(&VehiclePerception::m_sensorRange),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("NeighbourModel",
                          "The driving model the vehicle assumes for its neighbours "
                          "(class-defaults: the class mean desired speed, as a sensor cannot "
                          "read a driver's; true-values: each vehicle's own, an oracle)",
                          EnumValue(LaneChangeTrigger::CLASS_DEFAULTS),
                          MakeEnumAccessor(&VehiclePerception::m_neighbourModel),
                          MakeEnumChecker(LaneChangeTrigger::CLASS_DEFAULTS,
                                          "class-defaults",
                                          LaneChangeTrigger::TRUE_VALUES,
                                          "true-values"))
            .AddAttribute("SeparationMode",
                          "What the vehicle knows of other coordinations for the separation "
                          "rule: heard (those whose messages it received) or oracle (every "
                          "active one, the simulator's view)",
                          EnumValue(HEARD),
                          MakeEnumAccessor(&VehiclePerception::m_separationMode),
                          MakeEnumChecker(HEARD, "heard", ORACLE, "oracle"));
    return tid;
}

VehiclePerception::VehiclePerception()
{
    NS_LOG_FUNCTION(this);
}

VehiclePerception::~VehiclePerception()
{
    NS_LOG_FUNCTION(this);
}

void
VehiclePerception::DoDispose()
{
    m_traffic = nullptr;
    m_agent = nullptr;
    m_hosts = nullptr;
    m_equipped = nullptr;
    Object::DoDispose();
}

void
VehiclePerception::Setup(Ptr<const HighwayTraffic> traffic, uint32_t vehicle)
{
    m_traffic = traffic;
    m_vehicle = vehicle;
    m_viewStep = UINT64_MAX;
}

void
VehiclePerception::SetAgent(const MscmAgent* agent)
{
    m_agent = agent;
}

void
VehiclePerception::SetActiveHosts(const std::vector<uint32_t>* hosts)
{
    m_hosts = hosts;
}

const TrafficState&
VehiclePerception::GetWorld() const
{
    return m_traffic->GetState();
}

const TrafficState&
VehiclePerception::GetInputFor(const TrajectoryPredictor& predictor)
{
    return predictor.ReadsWorld() ? GetWorld() : GetSensedView();
}

const TrafficState&
VehiclePerception::GetSensedView()
{
    const TrafficState& w = m_traffic->GetState();
    if (w.GetStep() != m_viewStep || w.GetTime() != m_viewTime)
    {
        Sense();
    }
    return m_view;
}

uint32_t
VehiclePerception::GetSelfIndex()
{
    GetSensedView();
    return m_self;
}

void
VehiclePerception::Sense()
{
    const TrafficState& w = m_traffic->GetState();
    const RoadGeometry& road = w.GetRoad();
    const uint32_t i = w.IndexOf(m_vehicle);
    const uint32_t direction = w.GetDirection(i);
    const double s = w.GetPosition(i);
    m_members.clear();
    m_members.push_back(i);
    auto sense = [&](uint32_t j) {
        if (j != TrafficState::NONE && j != i &&
            std::abs(road.Signed(s, w.GetPosition(j))) <= m_sensorRange &&
            std::find(m_members.begin(), m_members.end(), j) == m_members.end())
        {
            m_members.push_back(j);
            return true;
        }
        return false;
    };
    // What MOBIL reads of the ego's neighbourhood (leaders, followers, keep-right leaders,
    // the new follower's follower): the nearest ahead and the two nearest behind per lane.
    for (uint32_t lane = 0; lane < road.GetLanesPerDirection(); ++lane)
    {
        const uint32_t gl = road.GlobalLane(direction, lane);
        sense(w.LeaderAt(gl, s, i));
        const uint32_t f = w.FollowerAt(gl, s, i);
        if (sense(f))
        {
            sense(w.Follower(f));
        }
    }
    const uint32_t obstacle = m_traffic->GetObstacleId();
    if (obstacle != TrafficState::NONE)
    {
        const uint32_t o = w.IndexOf(obstacle);
        if (w.GetDirection(o) == direction)
        {
            sense(o);
        }
    }
    // Identifiers ascending (TrafficState::IndexOf's fast path).
    std::sort(m_members.begin(), m_members.end(), [&w](uint32_t a, uint32_t b) {
        return w.GetId(a) < w.GetId(b);
    });
    m_view.Reset(road);
    m_view.SetTypes(w.GetTypes());
    m_view.SetClock(w.GetTime(), w.GetStep());
    for (uint32_t j : m_members)
    {
        TrafficState::VehicleInit init;
        init.id = w.GetId(j);
        init.type = w.GetType(j);
        init.desiredSpeed = j == i || m_neighbourModel == LaneChangeTrigger::TRUE_VALUES
                                ? w.GetDesiredSpeed(j)
                                : w.GetParams(j).desiredSpeed;
        init.direction = direction;
        init.lane = w.GetLane(j);
        init.position = w.GetPosition(j);
        init.speed = w.GetSpeed(j);
        init.lanePhase = j == i ? w.GetLanePhase(i) : 0;
        m_view.Add(init);
    }
    m_view.SortLanes();
    m_self = m_view.IndexOf(m_vehicle);
    m_viewStep = w.GetStep();
    m_viewTime = w.GetTime();
}

bool
VehiclePerception::IsCoordinationNear(double separation, double now) const
{
    const TrafficState& w = m_traffic->GetState();
    const RoadGeometry& road = w.GetRoad();
    const uint32_t i = w.IndexOf(m_vehicle);
    const double xi = road.X(w.GetDirection(i), w.GetPosition(i));
    if (m_separationMode == HEARD)
    {
        return m_agent && m_agent->HeardActiveNear(xi, now);
    }
    NS_ABORT_MSG_IF(!m_hosts, "VehiclePerception: oracle separation without the active list");
    for (uint32_t hvId : *m_hosts)
    {
        const uint32_t hv = w.IndexOf(hvId);
        if (std::abs(road.Signed(xi, road.X(w.GetDirection(hv), w.GetPosition(hv)))) < separation)
        {
            return true;
        }
    }
    return false;
}

} // namespace ns3
