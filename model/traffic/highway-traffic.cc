/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-traffic.h"

#include "highway-mobility-model.h"
#include "idm-model.h"

#include "ns3/abort.h"
#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/pointer.h"
#include "ns3/simulator.h"
#include "ns3/uinteger.h"

#include <cmath>
#include <sstream>
#include <string>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayTraffic");

NS_OBJECT_ENSURE_REGISTERED(HighwayTraffic);

/// Adds the IDM and MOBIL attributes of one vehicle class.
#define INTENT_SHARING_CLASS_ATTRIBUTES(tid, prefix, member, d)                                    \
    tid.AddAttribute(prefix "DesiredSpeed",                                                        \
                     "Mean desired speed v0 of the class [m/s]",                                   \
                     DoubleValue(d.v0),                                                            \
                     MakeDoubleAccessor(&HighwayTraffic::m_##member##V0),                          \
                     MakeDoubleChecker<double>(0.1))                                               \
        .AddAttribute(prefix "TimeGap",                                                            \
                      "IDM desired time gap T [s]",                                                \
                      DoubleValue(d.T),                                                            \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##T),                          \
                      MakeDoubleChecker<double>(0.0))                                              \
        .AddAttribute(prefix "MaxAcceleration",                                                    \
                      "IDM maximum acceleration a [m/s^2]",                                        \
                      DoubleValue(d.a),                                                            \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##A),                          \
                      MakeDoubleChecker<double>(0.01))                                             \
        .AddAttribute(prefix "ComfortableDeceleration",                                            \
                      "IDM comfortable deceleration b [m/s^2]",                                    \
                      DoubleValue(d.b),                                                            \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##B),                          \
                      MakeDoubleChecker<double>(0.01))                                             \
        .AddAttribute(prefix "MinimumGap",                                                         \
                      "IDM minimum gap s0 [m]",                                                    \
                      DoubleValue(d.s0),                                                           \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##S0),                         \
                      MakeDoubleChecker<double>(0.0))                                              \
        .AddAttribute(prefix "Length",                                                             \
                      "Vehicle length [m]",                                                        \
                      DoubleValue(d.length),                                                       \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##Length),                     \
                      MakeDoubleChecker<double>(0.1))                                              \
        .AddAttribute(prefix "Politeness",                                                         \
                      "MOBIL politeness factor p",                                                 \
                      DoubleValue(d.p),                                                            \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##P),                          \
                      MakeDoubleChecker<double>(0.0))                                              \
        .AddAttribute(prefix "ChangeThreshold",                                                    \
                      "MOBIL changing threshold a_th [m/s^2]",                                     \
                      DoubleValue(d.threshold),                                                    \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##Threshold),                  \
                      MakeDoubleChecker<double>(0.0))                                              \
        .AddAttribute(prefix "KeepRightBias",                                                      \
                      "MOBIL keep-right bias a_bias [m/s^2]",                                      \
                      DoubleValue(d.bias),                                                         \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##Bias),                       \
                      MakeDoubleChecker<double>(0.0))                                              \
        .AddAttribute(prefix "SafeDeceleration",                                                   \
                      "MOBIL safe deceleration b_safe [m/s^2]",                                    \
                      DoubleValue(d.bSafe),                                                        \
                      MakeDoubleAccessor(&HighwayTraffic::m_##member##BSafe),                      \
                      MakeDoubleChecker<double>(0.1))                                              \
        .AddAttribute(prefix "HighestLane",                                                        \
                      "Highest lane index the class may use (0 is the rightmost lane)",            \
                      UintegerValue(d.highest),                                                    \
                      MakeUintegerAccessor(&HighwayTraffic::m_##member##Highest),                  \
                      MakeUintegerChecker<uint32_t>())

TypeId
HighwayTraffic::GetTypeId()
{
    // Defaults and their sources: doc/intent-sharing.rst, "Parameters".
    const ClassDefaults car{120.0 / 3.6, 1.5, 1.0, 1.5, 2.0, 5.0, 0.2, 0.1, 0.3, 4.0, 1000};
    const ClassDefaults truck{80.0 / 3.6, 1.7, 0.4, 1.5, 2.0, 12.0, 0.2, 0.1, 0.3, 4.0, 1};
    static TypeId tid = [&car, &truck]() {
        TypeId t =
            TypeId("ns3::HighwayTraffic")
                .SetParent<Object>()
                .SetGroupName("IntentSharing")
                .AddConstructor<HighwayTraffic>()
                .AddAttribute("RoadLength",
                              "Length L of the periodic highway [m]",
                              DoubleValue(5000.0),
                              MakeDoubleAccessor(&HighwayTraffic::m_length),
                              MakeDoubleChecker<double>(1.0))
                .AddAttribute("LanesPerDirection",
                              "Lanes in each direction",
                              UintegerValue(3),
                              MakeUintegerAccessor(&HighwayTraffic::m_lanes),
                              MakeUintegerChecker<uint32_t>(1, 8))
                .AddAttribute("Directions",
                              "Directions of travel (1 or 2)",
                              UintegerValue(2),
                              MakeUintegerAccessor(&HighwayTraffic::m_directions),
                              MakeUintegerChecker<uint32_t>(1, 2))
                .AddAttribute("LaneWidth",
                              "Lane width [m]",
                              DoubleValue(3.5),
                              MakeDoubleAccessor(&HighwayTraffic::m_laneWidth),
                              MakeDoubleChecker<double>(0.1))
                .AddAttribute("MedianWidth",
                              "Width of the median between the carriageways [m]",
                              DoubleValue(3.0),
                              MakeDoubleAccessor(&HighwayTraffic::m_medianWidth),
                              MakeDoubleChecker<double>(0.0))
                .AddAttribute("TimeStep",
                              "Time step of the traffic update",
                              TimeValue(MilliSeconds(100)),
                              MakeTimeAccessor(&HighwayTraffic::m_timeStep),
                              MakeTimeChecker(MilliSeconds(1)))
                .AddAttribute("LaneChangeInterval",
                              "Time between two MOBIL decisions of a vehicle",
                              TimeValue(Seconds(1.0)),
                              MakeTimeAccessor(&HighwayTraffic::m_laneChangeInterval),
                              MakeTimeChecker(MilliSeconds(1)))
                .AddAttribute("KeepRightRule",
                              "Forbid passing on the right above CriticalSpeed (European rule)",
                              BooleanValue(true),
                              MakeBooleanAccessor(&HighwayTraffic::m_keepRight),
                              MakeBooleanChecker())
                .AddAttribute("CriticalSpeed",
                              "Speed above which passing on the right is forbidden [m/s]",
                              DoubleValue(60.0 / 3.6),
                              MakeDoubleAccessor(&HighwayTraffic::m_criticalSpeed),
                              MakeDoubleChecker<double>(0.0))
                .AddAttribute(
                    "MandatoryDistance",
                    "Distance to an obstacle ahead within which vehicles must merge out of "
                    "its lane and none may merge in [m]",
                    DoubleValue(300.0),
                    MakeDoubleAccessor(&HighwayTraffic::m_mandatoryDistance),
                    MakeDoubleChecker<double>(0.0))
                .AddAttribute(
                    "MandatoryBias",
                    "Extra MOBIL incentive to leave a lane blocked by an obstacle [m/s^2]",
                    DoubleValue(2.0),
                    MakeDoubleAccessor(&HighwayTraffic::m_mandatoryBias),
                    MakeDoubleChecker<double>(0.0))
                .AddAttribute("MandatorySafeDeceleration",
                              "b_safe accepted by a merge out of a lane blocked by an obstacle "
                              "[m/s^2]",
                              DoubleValue(8.0),
                              MakeDoubleAccessor(&HighwayTraffic::m_mandatorySafe),
                              MakeDoubleChecker<double>(0.1))
                .AddAttribute("Density",
                              "Vehicles per km and lane at population",
                              DoubleValue(25.0),
                              MakeDoubleAccessor(&HighwayTraffic::m_density),
                              MakeDoubleChecker<double>())
                .AddAttribute("TruckShare",
                              "Share of trucks among the vehicles",
                              DoubleValue(0.2),
                              MakeDoubleAccessor(&HighwayTraffic::m_truckShare),
                              MakeDoubleChecker<double>(0.0, 1.0))
                .AddAttribute(
                    "DesiredSpeedSpread",
                    "Desired speeds are uniform within +/- this fraction of the class mean",
                    DoubleValue(0.2),
                    MakeDoubleAccessor(&HighwayTraffic::m_speedSpread),
                    MakeDoubleChecker<double>(0.0, 0.99))
                .AddAttribute("Obstacle",
                              "Place one stationary obstacle (the obstacle scenario)",
                              BooleanValue(false),
                              MakeBooleanAccessor(&HighwayTraffic::m_obstacle),
                              MakeBooleanChecker())
                .AddAttribute("ObstaclePosition",
                              "Position of the obstacle's front along its direction [m]",
                              DoubleValue(2500.0),
                              MakeDoubleAccessor(&HighwayTraffic::m_obstaclePosition),
                              MakeDoubleChecker<double>(0.0))
                .AddAttribute("ObstacleDirection",
                              "Direction of the obstacle",
                              UintegerValue(0),
                              MakeUintegerAccessor(&HighwayTraffic::m_obstacleDirection),
                              MakeUintegerChecker<uint32_t>(0, 1))
                .AddAttribute("ObstacleLane",
                              "Lane of the obstacle (0 is the rightmost)",
                              UintegerValue(0),
                              MakeUintegerAccessor(&HighwayTraffic::m_obstacleLane),
                              MakeUintegerChecker<uint32_t>())
                .AddAttribute("ObstacleLength",
                              "Length of the obstacle [m]",
                              DoubleValue(5.0),
                              MakeDoubleAccessor(&HighwayTraffic::m_obstacleLength),
                              MakeDoubleChecker<double>(0.1))
                .AddTraceSource("LaneChange",
                                "A vehicle changed lanes",
                                MakeTraceSourceAccessor(&HighwayTraffic::m_laneChangeTrace),
                                "ns3::HighwayTraffic::LaneChangeTracedCallback")
                .AddTraceSource("Step",
                                "A traffic step ended (lane changes included)",
                                MakeTraceSourceAccessor(&HighwayTraffic::m_stepTrace),
                                "ns3::HighwayTraffic::StepTracedCallback");
        INTENT_SHARING_CLASS_ATTRIBUTES(t, "Car", car, car);
        INTENT_SHARING_CLASS_ATTRIBUTES(t, "Truck", truck, truck);
        return t;
    }();
    return tid;
}

HighwayTraffic::HighwayTraffic()
    : m_elapsedAt(Time::Min()),
      m_elapsed(0.0),
      m_obstacleId(TrafficState::NONE),
      m_laneChanges(0),
      m_directedBenefit(MobilModel::OWN_GAIN)
{
    NS_LOG_FUNCTION(this);
    m_uniform = CreateObject<UniformRandomVariable>();
}

HighwayTraffic::~HighwayTraffic()
{
    NS_LOG_FUNCTION(this);
}

void
HighwayTraffic::DoDispose()
{
    NS_LOG_FUNCTION(this);
    m_event.Cancel();
    m_models.clear();
    m_uniform = nullptr;
    Object::DoDispose();
}

int64_t
HighwayTraffic::AssignStreams(int64_t stream)
{
    m_uniform->SetStream(stream);
    return 1;
}

std::vector<VehicleParams>
HighwayTraffic::BuildTypes() const
{
    VehicleParams car;
    car.vehicleClass = VehicleParams::CAR;
    car.length = m_carLength;
    car.desiredSpeed = m_carV0;
    car.timeGap = m_carT;
    car.maxAcceleration = m_carA;
    car.comfortableDeceleration = m_carB;
    car.minimumGap = m_carS0;
    car.politeness = m_carP;
    car.changeThreshold = m_carThreshold;
    car.keepRightBias = m_carBias;
    car.safeDeceleration = m_carBSafe;
    car.highestLane = m_carHighest;
    VehicleParams truck;
    truck.vehicleClass = VehicleParams::TRUCK;
    truck.length = m_truckLength;
    truck.desiredSpeed = m_truckV0;
    truck.timeGap = m_truckT;
    truck.maxAcceleration = m_truckA;
    truck.comfortableDeceleration = m_truckB;
    truck.minimumGap = m_truckS0;
    truck.politeness = m_truckP;
    truck.changeThreshold = m_truckThreshold;
    truck.keepRightBias = m_truckBias;
    truck.safeDeceleration = m_truckBSafe;
    truck.highestLane = m_truckHighest;
    VehicleParams obstacle = car;
    obstacle.vehicleClass = VehicleParams::OBSTACLE;
    obstacle.length = m_obstacleLength;
    obstacle.desiredSpeed = 1.0; // never used: obstacles do not move
    obstacle.highestLane = 0;
    return {car, truck, obstacle};
}

TrafficStepper::Config
HighwayTraffic::BuildConfig() const
{
    TrafficStepper::Config c;
    c.timeStep = m_timeStep.GetSeconds();
    c.laneChangeInterval = m_laneChangeInterval.GetSeconds();
    c.keepRightRule = m_keepRight;
    c.criticalSpeed = m_criticalSpeed;
    c.mandatoryDistance = m_mandatoryDistance;
    c.mandatoryBias = m_mandatoryBias;
    c.mandatorySafeDeceleration = m_mandatorySafe;
    c.directedBenefit = m_directedBenefit;
    return c;
}

void
HighwayTraffic::Populate()
{
    const std::string error = TryPopulate();
    NS_ABORT_MSG_IF(!error.empty(), "HighwayTraffic: " << error);
}

std::string
HighwayTraffic::TryPopulate()
{
    NS_LOG_FUNCTION(this);
    auto num = [](double x) {
        std::ostringstream o;
        o << x;
        return o.str();
    };
    // Everything is checked before anything changes: a refused population leaves the traffic
    // as it was.
    std::string error =
        RoadGeometry::Check(m_length, m_lanes, m_laneWidth, m_directions, m_medianWidth);
    if (error.empty())
    {
        error = TrafficStepper::Check(BuildConfig());
    }
    if (!error.empty())
    {
        return error;
    }
    std::vector<VehicleParams> types = BuildTypes();
    if (!(m_density > 0.0))
    {
        return "density must be > 0 vehicles/km/lane (got " + num(m_density) + ")";
    }
    const double spacing = 1000.0 / m_density;
    const double needed =
        std::max(types[0].length + types[0].minimumGap,
                 m_truckShare > 0.0 ? types[1].length + types[1].minimumGap : 0.0);
    if (spacing < needed)
    {
        return "density " + num(m_density) + " vehicles/km/lane does not fit: " + num(spacing) +
               " m per vehicle, at least " + num(needed) +
               " m needed (length plus minimum gap); the maximum is " +
               num(std::floor(1000.0 / needed * 10.0) / 10.0);
    }
    const auto perLane = static_cast<uint32_t>(std::lround(m_density * m_length / 1000.0));
    if (perLane == 0)
    {
        return "density too low for a single vehicle per lane";
    }
    const uint32_t truckLanes = std::min(m_truckHighest + 1, m_lanes);
    // Trucks only use the lanes up to HighestLane: concentrate the share there.
    const double truckProb = std::min(1.0, m_truckShare * m_lanes / truckLanes);
    if (m_obstacle &&
        (m_obstacleLane >= m_lanes || m_obstacleDirection >= m_directions || m_lanes < 2))
    {
        return "the obstacle must be in an existing lane of a road with at least two lanes per "
               "direction";
    }
    RoadGeometry road(m_length, m_lanes, m_laneWidth, m_directions, true, m_medianWidth);
    m_stepper.SetConfig(BuildConfig());
    m_stepper.ResetOverlapCount();
    m_state.Reset(road);
    m_state.SetTypes(types);
    m_obstacleId = TrafficState::NONE;
    m_laneChanges = 0;
    m_stepper.ResetCrossings();
    const double laneSpacing = m_length / perLane;
    const uint32_t decisionSteps = m_stepper.GetDecisionSteps();

    struct Pending
    {
        TrafficState::VehicleInit init;
        double gapAhead;
    };

    uint32_t id = 0;
    for (uint32_t d = 0; d < m_directions; ++d)
    {
        for (uint32_t l = 0; l < m_lanes; ++l)
        {
            std::vector<Pending> lane;
            double offset = m_uniform->GetValue(0.0, laneSpacing);
            bool obstacleLane = m_obstacle && d == m_obstacleDirection && l == m_obstacleLane;
            for (uint32_t k = 0; k < perLane; ++k)
            {
                Pending p;
                double s = road.Wrap(offset + k * laneSpacing);
                bool truck = l < truckLanes && m_uniform->GetValue() < truckProb;
                uint32_t type = truck ? 1 : 0;
                double spread = m_uniform->GetValue(1.0 - m_speedSpread, 1.0 + m_speedSpread);
                p.init.type = type;
                p.init.desiredSpeed = types[type].desiredSpeed * spread;
                p.init.direction = d;
                p.init.lane = l;
                p.init.position = s;
                p.init.lanePhase =
                    static_cast<uint32_t>(m_uniform->GetInteger(0, decisionSteps - 1));
                if (obstacleLane)
                {
                    // Keep the obstacle's place free: no vehicle overlapping it or its gap.
                    double rear = m_obstaclePosition - m_obstacleLength - types[type].minimumGap;
                    double front = m_obstaclePosition + types[type].length + types[type].minimumGap;
                    double rel = road.Signed(m_obstaclePosition, s);
                    if (rel > rear - m_obstaclePosition && rel < front - m_obstaclePosition)
                    {
                        continue;
                    }
                }
                lane.push_back(p);
            }
            if (obstacleLane)
            {
                Pending o;
                o.init.type = 2;
                o.init.desiredSpeed = 1.0;
                o.init.direction = d;
                o.init.lane = l;
                o.init.position = road.Wrap(m_obstaclePosition);
                lane.push_back(o);
            }
            std::sort(lane.begin(), lane.end(), [](const Pending& a, const Pending& b) {
                return a.init.position < b.init.position;
            });
            // Start each vehicle at the IDM equilibrium speed of its gap: no pile-up at t = 0.
            for (size_t k = 0; k < lane.size(); ++k)
            {
                const Pending& ahead = lane[(k + 1) % lane.size()];
                Pending& p = lane[k];
                double gap = road.Ahead(p.init.position, ahead.init.position) -
                             types[ahead.init.type].length;
                if (lane.size() == 1)
                {
                    gap = m_length - types[p.init.type].length;
                }
                const VehicleParams& vp = types[p.init.type];
                p.init.speed = vp.IsObstacle() ? 0.0
                                               : IdmModel::EquilibriumSpeed(gap,
                                                                            p.init.desiredSpeed,
                                                                            vp.timeGap,
                                                                            vp.minimumGap,
                                                                            vp.exponent);
            }
            for (auto& p : lane)
            {
                if (p.init.type == 2)
                {
                    continue; // the obstacle gets the last identifier
                }
                p.init.id = id++;
                m_state.Add(p.init);
            }
            if (obstacleLane)
            {
                for (auto& p : lane)
                {
                    if (p.init.type == 2)
                    {
                        // Added after all others so that identifiers stay ascending.
                        m_pendingObstacle = p.init;
                    }
                }
            }
        }
    }
    if (m_obstacle)
    {
        m_pendingObstacle.id = id;
        m_obstacleId = m_state.Add(m_pendingObstacle);
    }
    m_state.SortLanes();
    m_models.assign(m_state.GetN(), nullptr);
    NS_LOG_INFO("populated " << m_state.GetN() << " vehicles");
    return "";
}

std::string
HighwayTraffic::DescribeFirstOverlap() const
{
    uint64_t step = 0;
    uint32_t rear = 0;
    uint32_t front = 0;
    if (!m_stepper.GetFirstOverlap(step, rear, front))
    {
        return "no overlap";
    }
    std::ostringstream o;
    o << "vehicles " << rear << " (rear) and " << front << " overlap after step " << step
      << " (t = " << step * m_timeStep.GetSeconds() << " s); " << m_stepper.GetOverlapCount()
      << " overlapping pairs so far";
    return o.str();
}

void
HighwayTraffic::Place(const std::vector<TrafficState::VehicleInit>& vehicles)
{
    NS_LOG_FUNCTION(this << vehicles.size());
    RoadGeometry road(m_length, m_lanes, m_laneWidth, m_directions, true, m_medianWidth);
    m_stepper.SetConfig(BuildConfig());
    m_state.Reset(road);
    m_state.SetTypes(BuildTypes());
    m_obstacleId = TrafficState::NONE;
    m_laneChanges = 0;
    m_stepper.ResetCrossings();
    for (uint32_t k = 0; k < vehicles.size(); ++k)
    {
        TrafficState::VehicleInit init = vehicles[k];
        NS_ABORT_MSG_IF(init.type > 2, "HighwayTraffic::Place: type " << init.type);
        init.id = k;
        m_state.Add(init);
        if (init.type == 2)
        {
            m_obstacleId = k;
        }
    }
    m_state.SortLanes();
    m_models.assign(m_state.GetN(), nullptr);
}

double
HighwayTraffic::GetStateTime() const
{
    // Every receiver of a frame asks at one instant (through GetPosition): the Time-to-seconds
    // conversion (a 128-bit division) once per instant, the same value.
    const Time now = Simulator::Now();
    if (now != m_elapsedAt)
    {
        m_elapsed = (now - m_origin).GetSeconds();
        m_elapsedAt = now;
    }
    return m_elapsed;
}

uint32_t
HighwayTraffic::GetNVehicles() const
{
    return m_state.GetN();
}

Time
HighwayTraffic::GetTimeStep() const
{
    return m_timeStep;
}

void
HighwayTraffic::Start()
{
    NS_LOG_FUNCTION(this);
    m_origin = Simulator::Now() - Seconds(m_state.GetTime());
    m_elapsedAt = Time::Min(); // m_origin moved
    m_event.Cancel();
    m_event = Simulator::Schedule(m_timeStep, &HighwayTraffic::DoStep, this);
}

void
HighwayTraffic::Stop()
{
    m_event.Cancel();
}

void
HighwayTraffic::ResetCounters()
{
    m_laneChanges = 0;
    m_stepper.ResetCrossings();
}

void
HighwayTraffic::DoStep()
{
    m_stepper.Step(m_state);
    // A debug build stops at the first overlap; an optimized one counts them (reported).
    NS_ASSERT_MSG(m_stepper.GetOverlapCount() == 0, DescribeFirstOverlap());
    for (const auto& c : m_stepper.GetLaneChanges())
    {
        ++m_laneChanges;
        uint32_t id = m_state.GetId(c.index);
        NS_LOG_LOGIC("t=" << m_state.GetTime() << " vehicle " << id << " lane " << c.fromLane
                          << " -> " << c.toLane);
        m_laneChangeTrace(id, m_state.GetDirection(c.index), c.fromLane, c.toLane, c.directed);
        if (id < m_models.size() && m_models[id])
        {
            m_models[id]->NotifyLaneChange();
        }
    }
    m_stepTrace(this);
    m_event = Simulator::Schedule(m_timeStep, &HighwayTraffic::DoStep, this);
}

Vector
HighwayTraffic::GetPosition(uint32_t id) const
{
    const RoadGeometry& road = m_state.GetRoad();
    double tau = GetStateTime() - m_state.GetTime();
    double s = road.Wrap(m_state.GetPosition(id) + m_state.GetSpeed(id) * std::max(tau, 0.0));
    uint32_t d = m_state.GetDirection(id);
    return Vector(road.X(d, s), road.Y(d, m_state.GetLane(id)), 0.0);
}

Vector
HighwayTraffic::GetVelocity(uint32_t id) const
{
    return Vector(m_state.GetRoad().Heading(m_state.GetDirection(id)) * m_state.GetSpeed(id),
                  0.0,
                  0.0);
}

void
HighwayTraffic::ImposeProfile(uint32_t id, const AccelerationProfile& profile)
{
    NS_LOG_FUNCTION(this << id);
    AccelerationProfile p = profile;
    double origin = m_origin.GetSeconds();
    p.start -= origin;
    p.switchTime -= origin;
    p.end -= origin;
    m_state.ImposeProfile(id, p);
}

void
HighwayTraffic::ReleaseProfile(uint32_t id)
{
    NS_LOG_FUNCTION(this << id);
    m_state.ReleaseProfile(id);
}

void
HighwayTraffic::SetDirectedLane(uint32_t id, int32_t lane)
{
    NS_LOG_FUNCTION(this << id << lane);
    m_state.SetDirectedLane(id, lane);
}

void
HighwayTraffic::SetDirectedBenefit(MobilModel::Benefit benefit)
{
    m_directedBenefit = benefit;
    TrafficStepper::Config c = m_stepper.GetConfig();
    c.directedBenefit = benefit;
    m_stepper.SetConfig(c);
}

void
HighwayTraffic::SetMobilityModel(uint32_t id, Ptr<HighwayMobilityModel> model)
{
    NS_ASSERT(id < m_models.size());
    m_models[id] = model;
}

double
HighwayTraffic::GetDistance(uint32_t a, uint32_t b) const
{
    return GetDistance(GetPlanePoint(a), b);
}

HighwayTraffic::PlanePoint
HighwayTraffic::GetPlanePoint(uint32_t id) const
{
    const TrafficState& w = m_state;
    const RoadGeometry& road = w.GetRoad();
    const uint32_t i = w.IndexOf(id);
    return {road.X(w.GetDirection(i), w.GetPosition(i)), road.Y(w.GetDirection(i), w.GetLane(i))};
}

double
HighwayTraffic::GetDistance(const PlanePoint& a, uint32_t b) const
{
    const PlanePoint p = GetPlanePoint(b);
    const double dx = m_state.GetRoad().Signed(a.x, p.x);
    const double dy = a.y - p.y;
    return std::sqrt(dx * dx + dy * dy);
}

} // namespace ns3
