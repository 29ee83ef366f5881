/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-intent-results.h"

#include "ns3/core-module.h"
#include "ns3/intent-sharing-module.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace ns3
{

namespace
{

/// \param c a vehicle class \return its name in the database (car, truck, obstacle)
const char*
VehicleClassName(VehicleParams::Class c)
{
    switch (c)
    {
    case VehicleParams::CAR:
        return "car";
    case VehicleParams::TRUCK:
        return "truck";
    case VehicleParams::OBSTACLE:
        return "obstacle";
    }
    return "unknown";
}

/// \return the current UTC time in ISO 8601 with microseconds
std::string
UtcNow()
{
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const auto us =
        std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count() %
        1000000;
    std::tm tm;
    gmtime_r(&t, &tm);
    char buffer[40];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%S", &tm);
    std::ostringstream os;
    os << buffer << "." << std::setw(6) << std::setfill('0') << us << "Z";
    return os.str();
}

} // namespace

HighwayIntentResults::HighwayIntentResults(const HighwayIntentParameters& p,
                                           HighwayIntentScenario& scenario)
    : m_p(p),
      m_scenario(scenario)
{
}

bool
HighwayIntentResults::Begin(int argc, char* argv[])
{
    const TrafficState& st = m_scenario.GetTraffic()->GetState();
    for (uint32_t i = 0; i < st.GetN(); ++i)
    {
        m_cars += st.GetParams(i).vehicleClass == VehicleParams::CAR;
        m_trucks += st.GetParams(i).vehicleClass == VehicleParams::TRUCK;
    }
    m_vehicleHours = (m_cars + m_trucks) * m_p.duration / 3600.0;

    const RunParameters& parameters = m_scenario.GetRunParameters();
    m_run.runId = parameters.GetRunId();
    m_run.configId = parameters.GetConfigId();
    m_run.scenario = m_p.scenario;
    m_run.density = m_p.density;
    m_run.predictor = m_p.predictor;
    m_run.channel = m_p.channel;
    if (m_p.channel == "wave")
    {
        // The ideal channel has no radio: NULL in the database.
        m_run.radio = m_p.radio;
        m_run.propagation = m_p.propagation;
        m_run.shadowingDb = m_p.shadowing;
        m_run.shadowingDistance = m_p.shadowingDistance;
    }
    m_run.dPred = m_p.dPred;
    m_run.benefit = m_p.benefit;
    m_run.directions = m_p.directions;
    m_run.seed = RngSeedManager::GetSeed();
    m_run.run = RngSeedManager::GetRun();
    m_run.duration = m_p.duration;
    m_run.warmup = m_p.warmup;
    m_run.length = m_p.length;
    m_run.vehicles = m_cars + m_trucks;
    m_run.vehicleHours = m_vehicleHours;
    m_run.penetration = m_p.penetration;
    m_run.truckPenetration = m_p.truckPenetration;
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        m_run.equipped +=
            !st.GetParams(st.IndexOf(id)).IsObstacle() && m_scenario.GetMscm().IsEquipped(id);
    }
    m_run.ns3Version = RunParameters::GetNs3Version();
    m_run.moduleVersion = RunParameters::GetModuleVersion();
    m_run.parameters = parameters.ToJson();
    m_run.startedAt = UtcNow();
    for (int i = 0; i < argc; ++i)
    {
        m_run.commandLine += (i ? " " : "") + std::string(argv[i]);
    }

    if (!m_p.db.empty())
    {
        try
        {
            m_db = std::make_unique<OutcomeDatabase>(m_p.db);
            m_db->BeginRun(m_run);
        }
        catch (const std::runtime_error& e)
        {
            std::cerr << "highway-intent: --db=" << m_p.db << ": " << e.what() << std::endl;
            return false;
        }
    }
    return true;
}

void
HighwayIntentResults::Fail(const std::string& error)
{
    std::cerr << "highway-intent: the run failed at " << Simulator::Now().GetSeconds()
              << " s: " << error << std::endl;
    if (m_db)
    {
        m_db->FailRun(m_run.runId, error, m_scenario.GetProgress().Elapsed());
    }
}

void
HighwayIntentResults::Collect()
{
    Ptr<HighwayTraffic> traffic = m_scenario.GetTraffic();
    Ptr<CoordinationController> coordination = m_scenario.GetController();
    const MscmHelper& mscm = m_scenario.GetMscm();
    for (const CoordinationRecord& r : coordination->GetRecords())
    {
        if (r.triggerTime + 1e-9 < m_p.warmup)
        {
            continue;
        }
        m_results.coordinations.push_back(r);
        m_reasons[std::string(CoordinationRecord::OutcomeName(r.outcome)) + "/" +
                  CoordinationRecord::ReasonName(r.reason)]++;
        if (r.outcome == CoordinationRecord::SUCCESSFUL)
        {
            ++m_ok;
            m_offsets.push_back(r.intendedTime - r.actualTime);
        }
        else if (r.outcome == CoordinationRecord::UNSUCCESSFUL_NEGOTIATION)
        {
            ++m_failedNegotiation;
        }
        else
        {
            ++m_failedExecution;
        }
    }
    std::sort(m_offsets.begin(), m_offsets.end());
    for (const CoordinationRecord& r : mscm.GetFleet()->GetActive())
    {
        if (r.triggerTime + 1e-9 >= m_p.warmup)
        {
            m_results.coordinations.push_back(r);
            ++m_results.activeAtEnd;
        }
    }
    const RoadGeometry& road = traffic->GetRoad();
    const HighwayIntentScenario::LaneStats& stats = m_scenario.GetLaneStats();
    for (uint32_t gl = 0; gl < road.GetTotalLanes(); ++gl)
    {
        OutcomeDatabase::Lane lane;
        lane.direction = gl / road.GetLanesPerDirection();
        lane.lane = gl % road.GetLanesPerDirection();
        lane.vehicleHours = stats.samples[gl] * traffic->GetTimeStep().GetSeconds() / 3600.0;
        lane.meanSpeed = stats.samples[gl] ? stats.speedSum[gl] / stats.samples[gl] * 3.6 : 0.0;
        lane.flow = traffic->GetCrossings()[gl] / m_p.duration * 3600.0;
        lane.laneChangesOut = stats.changesOut[gl];
        lane.laneChangesIn = stats.changesIn[gl];
        m_results.lanes.push_back(lane);
    }
    const TrafficState& st = traffic->GetState();
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        const VehicleParams& vp = st.GetParams(st.IndexOf(id));
        OutcomeDatabase::Vehicle v;
        v.id = id;
        v.className = VehicleClassName(vp.vehicleClass);
        v.equipped = !vp.IsObstacle() && mscm.IsEquipped(id);
        v.desiredSpeed = vp.IsObstacle() ? 0.0 : st.GetDesiredSpeed(st.IndexOf(id)) * 3.6;
        m_results.vehicles.push_back(v);
    }
    for (const FleetStatistics::Group& g : m_scenario.GetFleet().GetGroups())
    {
        OutcomeDatabase::Fleet f;
        f.className = VehicleClassName(g.vehicleClass);
        f.equipped = g.equipped;
        f.vehicles = g.vehicles;
        f.vehicleHours = g.VehicleHours(traffic->GetTimeStep().GetSeconds());
        f.meanSpeed = g.MeanSpeed() * 3.6;
        f.laneChanges = g.laneChanges;
        m_results.fleet.push_back(f);
    }
    m_results.messages = coordination->GetMessageStatistics();
    m_results.warmupMessages = m_scenario.GetWarmupMessages();
    m_results.laneChanges = traffic->GetLaneChangeCount();
    m_results.checks = coordination->GetCounters().checks;
    m_results.predictions = coordination->GetCounters().predictions;
    m_results.triggers = coordination->GetCounters().triggers;
    m_results.separated = coordination->GetCounters().separated;
    m_results.blocked = coordination->GetCountBlocked()
                            ? static_cast<int64_t>(coordination->GetCounters().blocked)
                            : -1;
    if (coordination->GetShadowPredictor() != CoordinationController::NONE)
    {
        m_results.shadow.predictor =
            CoordinationController::PredictorName(coordination->GetShadowPredictor());
        m_results.shadow.counts = coordination->GetShadowCounters();
    }
    m_results.simulatedEvents = Simulator::GetEventCount();
    m_results.overlaps = traffic->GetOverlapCount();
    m_results.wallSeconds = m_scenario.GetProgress().Elapsed();
    m_scenario.FinishChannelMetrics();
    if (m_scenario.GetChannelMetrics())
    {
        m_results.radio = m_p.radio;
        m_results.channelMetrics = m_scenario.GetChannelMetrics()->GetRows();
    }
}

bool
HighwayIntentResults::Complete()
{
    Collect();
    if (m_db)
    {
        try
        {
            m_db->CompleteRun(m_run, m_results);
        }
        catch (const std::runtime_error& e)
        {
            // CompleteRun has set the run `failed` with this error (if the database lets it).
            std::cerr << "highway-intent: --db=" << m_p.db << ": " << e.what()
                      << " (the run is marked failed)" << std::endl;
            return false;
        }
    }
    return true;
}

void
HighwayIntentResults::PrintSummary(std::ostream& os) const
{
    PrintTraffic(os);
    PrintSettings(os);
    PrintCoordinations(os);
    PrintCounters(os);
    os << std::flush;
}

void
HighwayIntentResults::PrintTraffic(std::ostream& os) const
{
    Ptr<HighwayTraffic> traffic = m_scenario.GetTraffic();
    const uint32_t vehicles = m_cars + m_trucks;
    os << "highway-intent: scenario " << m_p.scenario << ", density " << m_p.density
       << " veh/km/lane, road " << m_p.length << " m, RngRun " << m_run.run << "\n"
       << "vehicles: " << vehicles << " (" << m_cars << " cars, " << m_trucks << " trucks)"
       << (traffic->GetObstacleId() != TrafficState::NONE ? " + obstacle" : "") << ", warm-up "
       << m_p.warmup << " s, measured " << m_p.duration << " s\n"
       << "direction lane  mean speed [km/h]  flow [veh/h]\n";
    os << std::fixed << std::setprecision(1);
    for (const OutcomeDatabase::Lane& lane : m_results.lanes)
    {
        os << std::setw(9) << lane.direction << std::setw(5) << lane.lane << std::setw(19)
           << lane.meanSpeed << std::setw(14) << lane.flow << "\n";
    }
    if (!m_scenario.GetMscm().GetEquipped().empty())
    {
        os << "equipped: " << m_run.equipped << " of " << vehicles << " vehicles ("
           << 100.0 * m_run.equipped / std::max(1U, vehicles) << " %; penetration "
           << RunParameters::FormatDouble(m_p.penetration) << ", trucks "
           << RunParameters::FormatDouble(m_p.truckPenetration) << ")\n"
           << "class  equipped  vehicles  mean speed [km/h]  lane changes/veh-h\n";
        for (const OutcomeDatabase::Fleet& f : m_results.fleet)
        {
            os << std::setw(5) << f.className << std::setw(10) << (f.equipped ? "yes" : "no")
               << std::setw(10) << f.vehicles << std::setw(19) << f.meanSpeed << std::setw(20)
               << (f.vehicleHours > 0 ? f.laneChanges / f.vehicleHours : 0) << "\n";
        }
    }
    os << "lane changes per vehicle-hour: " << m_results.laneChanges / m_vehicleHours << "\n"
       << "overlaps (vehicle pairs of a lane, over every step since the start; must be 0): "
       << traffic->GetOverlapCount() << "\n";
}

void
HighwayIntentResults::PrintSettings(std::ostream& os) const
{
    os << "predictor " << m_scenario.GetMscm().GetFleet()->GetPredictorName() << ", benefit "
       << m_p.benefit << ", directions " << m_p.directions << ", dPred " << m_p.dPred
       << " m, channel " << m_p.channel << "\n";
    if (m_p.channel != "wave")
    {
        return;
    }
    os << "radio: " << m_p.radio << " channel, " << m_p.dataRate << " Mb/s, tx " << m_p.txPower
       << " dBm, RxSensitivity " << m_p.rxSensitivity
       << " dBm (20 MHz definition), interference floor "
       << (m_p.floor == -1000.0 ? std::string("none")
                                : RunParameters::FormatDouble(m_p.floor) + " dBm")
       << "\n"
       << "propagation: " << m_p.propagation << ", shadowing "
       << (m_p.shadowing == 0.0
               ? std::string("none")
               : RunParameters::FormatDouble(m_p.shadowing) + " dB " +
                     (m_p.shadowingDistance == 0.0
                          ? std::string("independent per frame")
                          : "per link, decorrelation " +
                                RunParameters::FormatDouble(m_p.shadowingDistance) + " m"))
       << "\n";
    if (m_scenario.GetChannelMetrics())
    {
        m_scenario.GetChannelMetrics()->PrintSummary(os, m_p.radio);
    }
}

void
HighwayIntentResults::PrintCoordinations(std::ostream& os) const
{
    // What the predictor and the trigger may know (CoordinationController and
    // VehiclePerception attributes).
    std::string knowledge;
    Ptr<Object> perception;
    if (m_scenario.GetApplications().GetN() > 0)
    {
        perception =
            DynamicCast<MscmApplication>(m_scenario.GetApplications().Get(0))->GetPerception();
    }
    for (const char* name : {"Neighbours",
                             "NeighbourModel",
                             "SeparationMode",
                             "SensorRange",
                             "WindowBehind",
                             "WindowEdge",
                             "WindowRear"})
    {
        const bool perceived = std::string(name) == "NeighbourModel" ||
                               std::string(name) == "SeparationMode" ||
                               std::string(name) == "SensorRange";
        if (perceived && !perception)
        {
            continue;
        }
        StringValue value;
        (perceived ? perception : Ptr<Object>(m_scenario.GetController()))
            ->GetAttribute(name, value);
        knowledge += std::string(knowledge.empty() ? "" : ", ") + name + " " + value.Get();
    }
    const uint32_t total = m_ok + m_failedNegotiation + m_failedExecution;
    const uint32_t failed = m_failedNegotiation + m_failedExecution;
    os << "knowledge: " << knowledge << "\n"
       << "coordinations: " << total << " (" << m_results.activeAtEnd
       << " still in progress at the end, recorded as in_progress, not counted)\n"
       << "successful per vehicle-hour: " << m_ok / m_vehicleHours << "\n"
       << "unsuccessful per vehicle-hour: " << failed / m_vehicleHours << " (negotiation "
       << m_failedNegotiation / m_vehicleHours << ", execution "
       << m_failedExecution / m_vehicleHours << ")\n"
       << "successful: " << (total ? 100.0 * m_ok / total : 0.0) << " %\n";
    for (const auto& [name, count] : m_reasons)
    {
        os << "  " << name << ": " << count << "\n";
    }
    if (!m_offsets.empty())
    {
        os << std::setprecision(2) << "intended - actual lane-change time [s]:";
        for (double q : {0.1, 0.25, 0.5, 0.75, 0.9})
        {
            // Nearest rank max(1, ceil(q n)), as the database's and the report's percentiles.
            const auto rank = std::max<size_t>(
                1,
                static_cast<size_t>(std::ceil(q * static_cast<double>(m_offsets.size()) - 1e-9)));
            const size_t k = std::min(m_offsets.size(), rank) - 1;
            os << " p" << static_cast<int>(q * 100) << " " << m_offsets[k];
        }
        os << "\n";
    }
}

void
HighwayIntentResults::PrintCounters(std::ostream& os) const
{
    os << "after the warm-up (the warm-up's counters: phase 'warmup' in the database):\n";
    m_scenario.GetController()->GetMessageStatistics().Print(os);
    os << "since the start: trigger checks " << m_results.checks << ", predictions "
       << m_results.predictions << ", triggers " << m_results.triggers
       << "; skipped by the separation rule " << m_results.separated;
    if (m_results.blocked >= 0)
    {
        os << ", of which would have fired " << m_results.blocked;
    }
    os << "\n";
    if (!m_results.shadow.predictor.empty())
    {
        const ShadowCounters& sh = m_results.shadow.counts;
        os << "shadow " << m_results.shadow.predictor
           << " on the same checks (since the start): both fired " << sh.both << ", only the run's "
           << sh.runOnly << ", only the shadow's " << sh.shadowOnly << ", neither " << sh.neither
           << "\n";
        os << "coordinations after the warm-up by the shadow's decision (ended, % successful):";
        for (auto a : {CoordinationRecord::SHADOW_SAME,
                       CoordinationRecord::SHADOW_EARLIER,
                       CoordinationRecord::SHADOW_LATER,
                       CoordinationRecord::SHADOW_OTHER,
                       CoordinationRecord::SHADOW_NOT_FIRED})
        {
            uint32_t n = 0;
            uint32_t ok = 0;
            for (const CoordinationRecord& r : m_results.coordinations)
            {
                if (r.shadow == a && r.IsEnded())
                {
                    ++n;
                    ok += r.outcome == CoordinationRecord::SUCCESSFUL;
                }
            }
            os << " " << CoordinationRecord::ShadowAgreementName(a) << " " << n;
            if (n > 0)
            {
                os << std::fixed << std::setprecision(1) << " (" << 100.0 * ok / n << " %)"
                   << std::defaultfloat;
            }
        }
        os << "\n";
    }
    // The measured part's cost: simulated seconds per wall-clock (CPU) second.
    const HighwayIntentScenario::Progress& progress = m_scenario.GetProgress();
    const double cpuTotal = HighwayIntentScenario::Progress::Cpu();
    const double wall = m_results.wallSeconds - progress.warmupWall;
    const double cpu = cpuTotal - progress.warmupCpu;
    os << std::setprecision(2) << "cost: wall " << m_results.wallSeconds << " s, CPU " << cpuTotal
       << " s; after the warm-up wall " << wall << " s, CPU " << cpu << " s, real-time factor "
       << (wall > 0.0 ? m_p.duration / wall : 0.0) << " (wall), "
       << (cpu > 0.0 ? m_p.duration / cpu : 0.0) << " (CPU)\n";
    if (m_db)
    {
        os << "outcomes: " << m_p.db << " (run " << m_run.runId << ", wall " << std::setprecision(1)
           << m_results.wallSeconds << " s)\n";
    }
}

} // namespace ns3
