/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-intent-scenario.h"

#include "ns3/core-module.h"
#include "ns3/intent-sharing-module.h"
#include "ns3/outcome-database.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-remote-station-manager.h"

#include <algorithm>
#include <ctime>
#include <iomanip>
#include <iostream>

namespace ns3
{

void
HighwayIntentScenario::LaneStats::Sample(Ptr<const HighwayTraffic> traffic)
{
    if (!measuring)
    {
        return;
    }
    const TrafficState& st = traffic->GetState();
    for (uint32_t i = 0; i < st.GetN(); ++i)
    {
        if (st.GetParams(i).IsObstacle())
        {
            continue;
        }
        speedSum[st.GetGlobalLane(i)] += st.GetSpeed(i);
        ++samples[st.GetGlobalLane(i)];
    }
}

void
HighwayIntentScenario::LaneStats::LaneChanged(uint32_t id,
                                              uint32_t direction,
                                              uint32_t from,
                                              uint32_t to,
                                              bool directed)
{
    if (measuring)
    {
        ++changesOut[direction * lanesPerDirection + from];
        ++changesIn[direction * lanesPerDirection + to];
    }
}

double
HighwayIntentScenario::Progress::Elapsed() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double
HighwayIntentScenario::Progress::Cpu()
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

void
HighwayIntentScenario::Progress::MarkWarmupEnd()
{
    warmupWall = Elapsed();
    warmupCpu = Cpu();
}

void
HighwayIntentScenario::Progress::Started(const CoordinationRecord& r)
{
    if (r.triggerTime + 1e-9 >= warmup)
    {
        ++coordinations;
    }
}

void
HighwayIntentScenario::Progress::Step(Ptr<const HighwayTraffic>)
{
    if (quiet || ++steps % 10 != 0)
    {
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(5))
    {
        return;
    }
    last = now;
    const double t = Simulator::Now().GetSeconds();
    const double wall = Elapsed();
    const double speed = wall > 0.0 ? t / wall : 0.0;
    std::cerr << std::fixed << std::setprecision(1) << "highway-intent: " << t << " of " << end
              << " s simulated" << (t < warmup ? " (warm-up)" : "") << ", " << speed << " s/s, "
              << coordinations << " coordinations, about "
              << (speed > 0.0 ? (end - t) / speed : 0.0) << " s left" << std::endl;
    std::cerr.unsetf(std::ios::floatfield);
}

HighwayIntentScenario::HighwayIntentScenario(const HighwayIntentParameters& p,
                                             std::chrono::steady_clock::time_point wallStart)
    : m_p(p)
{
    m_progress.start = wallStart;
}

bool
HighwayIntentScenario::Build()
{
    if (!CreateController() || !CreateTraffic())
    {
        return false;
    }
    RecordParameters();
    InstallVehicles();
    RecordRadio();
    InstallChannelMetrics();
    InstallStatistics();
    return true;
}

bool
HighwayIntentScenario::CreateController()
{
    if (m_p.intentPolicy == "periodic")
    {
        // Every vehicle's application (a --ns3::MscmApplication:: default given as well is
        // overridden by these options).
        Config::SetDefault("ns3::MscmApplication::IntentPolicy", StringValue("periodic"));
        Config::SetDefault("ns3::MscmApplication::IntentPeriod",
                           TimeValue(Seconds(1.0 / m_p.intentRate)));
    }
    m_controller = CreateObject<CoordinationController>();
    m_controller->SetAttribute("Predictor", StringValue(m_p.predictor));
    m_controller->SetAttribute("DPred", DoubleValue(m_p.dPred));
    m_controller->SetAttribute("Benefit", StringValue(m_p.benefit));
    m_controller->SetAttribute("Directions", StringValue(m_p.directions));
    std::string error = m_controller->CheckConfiguration();
    if (error.empty())
    {
        error = HighwayIntentParameters::CheckMemory(m_p);
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return false;
    }
    return true;
}

bool
HighwayIntentScenario::CreateTraffic()
{
    m_trafficHelper.SetTrafficAttribute("Density", DoubleValue(m_p.density));
    m_trafficHelper.SetTrafficAttribute("RoadLength", DoubleValue(m_p.length));
    m_trafficHelper.SetTrafficAttribute("TruckShare", DoubleValue(m_p.truckShare));
    m_trafficHelper.SetTrafficAttribute("Obstacle", BooleanValue(m_p.scenario == "obstacle"));
    m_trafficHelper.SetTrafficAttribute("ObstaclePosition", DoubleValue(m_p.length / 2));
    m_traffic = m_trafficHelper.CreateOrReport("highway-intent");
    if (!m_traffic)
    {
        return false;
    }
    {
        // Trucks keep to the lanes up to TruckHighestLane: a larger share cannot be placed.
        UintegerValue highest;
        UintegerValue lanes;
        m_traffic->GetAttribute("TruckHighestLane", highest);
        m_traffic->GetAttribute("LanesPerDirection", lanes);
        const auto truckLanes = std::min<uint64_t>(highest.Get() + 1, lanes.Get());
        const double maxShare = static_cast<double>(truckLanes) / lanes.Get();
        if (m_p.truckShare > maxShare + 1e-12)
        {
            std::cerr << "highway-intent: --truckShare=" << m_p.truckShare << " does not fit: "
                      << "trucks may use " << truckLanes << " of the " << lanes.Get()
                      << " lanes (ns3::HighwayTraffic::TruckHighestLane=" << highest.Get()
                      << "), so the share is at most " << maxShare << std::endl;
            return false;
        }
    }
    // Timers and checks run after traffic steps: periods shorter than a step are refused.
    const Time step = m_traffic->GetTimeStep();
    if (m_p.intentPolicy == "periodic" && 1.0 / m_p.intentRate < step.GetSeconds() - 1e-12)
    {
        std::cerr << "highway-intent: --intentRate=" << RunParameters::FormatDouble(m_p.intentRate)
                  << ": above the traffic's step rate ("
                  << RunParameters::FormatDouble(1.0 / step.GetSeconds())
                  << " Hz), after whose steps the Intent timer runs" << std::endl;
        return false;
    }
    std::string error = m_controller->CheckConfiguration(step);
    if (error.empty())
    {
        error = MscmHelper().CheckConfiguration(step);
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return false;
    }
    if (!m_p.db.empty())
    {
        error = OutcomeDatabase::CheckPath(m_p.db);
        if (!error.empty())
        {
            std::cerr << "highway-intent: --db=" << m_p.db << ": " << error << std::endl;
            return false;
        }
    }
    return true;
}

void
HighwayIntentScenario::RecordParameters()
{
    m_p.Record(m_parameters);
    m_parameters.AddGlobalValues();
    m_parameters.AddObject(m_traffic);
    m_parameters.AddObject(m_controller);
}

void
HighwayIntentScenario::InstallVehicles()
{
    m_vehicles = m_trafficHelper.Install(m_traffic);
    m_controller->Install(m_traffic);
    m_mscm.SetChannel(m_p.channel);
    m_mscm.SetPenetration(m_p.penetration, m_p.truckPenetration);
    HighwayWifiHelper& radio = m_mscm.GetRadio();
    radio.SetChannelKind(m_p.radio);
    radio.SetTxPower(m_p.txPower);
    radio.SetDataRate(m_p.dataRate);
    radio.SetRxSensitivity(m_p.rxSensitivity);
    radio.SetInterferenceFloor(m_p.floor);
    radio.SetPropagation(m_p.propagation);
    radio.SetShadowing(m_p.shadowing);
    radio.SetShadowingDecorrelation(m_p.shadowingDistance);
    if (!m_p.pcap.empty())
    {
        m_mscm.EnablePcap(m_p.pcap);
    }
    m_apps = m_mscm.Install(m_controller, m_vehicles);
    m_mscm.AssignStreams(m_apps, 1000);
    // The attributes every vehicle's objects have (also when no vehicle is equipped).
    for (const Ptr<Object>& object : m_mscm.CreateTemplates())
    {
        m_parameters.AddObject(object);
    }
    if (m_mscm.GetIdealChannel())
    {
        m_parameters.AddObject(m_mscm.GetIdealChannel());
    }
}

void
HighwayIntentScenario::RecordRadio()
{
    // The radio as built (the options and any --ns3:: defaults of its classes); the link
    // abstraction's numbers come from its reference stack (also with no equipped vehicle).
    Ptr<WifiNetDevice> device = m_mscm.GetDevices().GetN() > 0
                                    ? DynamicCast<WifiNetDevice>(m_mscm.GetDevices().Get(0))
                                    : nullptr;
    if (!device && m_p.channel == "wave")
    {
        device = m_mscm.GetRadio().GetReferenceDevice();
    }
    if (device)
    {
        m_parameters.AddObject(device->GetPhy(),
                               {"TxPowerStart",
                                "TxPowerEnd",
                                "TxPowerLevels",
                                "TxGain",
                                "RxGain",
                                "RxSensitivity",
                                "CcaSensitivity",
                                "CcaEdThreshold",
                                "RxNoiseFigure"});
        m_parameters.AddObject(m_mscm.GetRadio().GetChannel());
        // The rate of every frame, as the station manager was built.
        m_parameters.AddObject(device->GetRemoteStationManager(),
                               {"DataMode", "ControlMode", "NonUnicastMode"});
    }
    if (m_p.channel == "wave")
    {
        // The propagation as built, whatever the radio: path loss, shadowing, fading.
        Ptr<PeriodicPropagationLossModel> loss = m_mscm.GetRadio().GetPropagationLoss();
        m_parameters.AddObject(loss->GetDeterministic());
        for (Ptr<PropagationLossModel> part = loss->GetFading(); part; part = part->GetNext())
        {
            m_parameters.AddObject(part);
        }
    }
}

void
HighwayIntentScenario::InstallChannelMetrics()
{
    // Channel metrics of the radio over the measured part (after the warm-up), the same for
    // every radio: the ns-3 stack (highway, stock) is measured from its own traces by the probe;
    // the link abstraction from its own Outcome and Busy traces, with the same causes.
    if (m_p.channel != "wave" || !m_p.channelMetrics || m_mscm.GetDevices().GetN() == 0 ||
        m_apps.GetN() == 0)
    {
        return;
    }
    m_channelMetrics = CreateObject<ChannelMetrics>();
    m_channelMetrics->SetWindow(Seconds(m_p.warmup), Seconds(m_p.warmup + m_p.duration));
    m_channelMetrics->SetNodeCount(m_vehicles.GetN());
    if (!m_mscm.GetEquipped().empty())
    {
        // Mixed fleet: the busy ratio of the nodes with a radio only.
        std::vector<uint32_t> stations;
        for (uint32_t k = 0; k < m_mscm.GetDevices().GetN(); ++k)
        {
            stations.push_back(m_mscm.GetDevices().Get(k)->GetNode()->GetId());
        }
        m_channelMetrics->SetStations(stations);
    }
    if (Ptr<AbstractWifiChannel> abstract =
            DynamicCast<AbstractWifiChannel>(m_mscm.GetRadio().GetChannel()))
    {
        m_abstractProbe = CreateObject<AbstractChannelMetricsProbe>();
        m_abstractProbe->Attach(m_channelMetrics, m_mscm.GetDevices(), abstract);
    }
    else
    {
        m_channelProbe = CreateObject<StackChannelMetricsProbe>();
        UintegerValue protocol;
        DynamicCast<MscmApplication>(m_apps.Get(0))
            ->GetTransport()
            ->GetAttribute("Protocol", protocol);
        m_channelProbe->SetAttribute("Protocol", protocol);
        m_channelProbe->Attach(m_channelMetrics,
                               m_mscm.GetDevices(),
                               m_mscm.GetRadio().GetPropagationLoss());
    }
}

void
HighwayIntentScenario::InstallStatistics()
{
    const RoadGeometry& road = m_traffic->GetRoad();
    m_stats.speedSum.assign(road.GetTotalLanes(), 0.0);
    m_stats.samples.assign(road.GetTotalLanes(), 0);
    m_stats.changesOut.assign(road.GetTotalLanes(), 0);
    m_stats.changesIn.assign(road.GetTotalLanes(), 0);
    m_stats.lanesPerDirection = road.GetLanesPerDirection();
    m_traffic->TraceConnectWithoutContext("Step", MakeCallback(&LaneStats::Sample, &m_stats));
    m_traffic->TraceConnectWithoutContext("LaneChange",
                                          MakeCallback(&LaneStats::LaneChanged, &m_stats));
    // Mixed fleets: the same figures per class and equipment.
    m_fleet = std::make_unique<FleetStatistics>(m_traffic->GetState(), m_mscm.GetEquipped());
    m_traffic->TraceConnectWithoutContext(
        "Step",
        Callback<void, Ptr<const HighwayTraffic>>([this](Ptr<const HighwayTraffic> t) {
            if (m_stats.measuring)
            {
                m_fleet->Sample(t->GetState());
            }
        }));
    m_traffic->TraceConnectWithoutContext(
        "LaneChange",
        Callback<void, uint32_t, uint32_t, uint32_t, uint32_t, bool>(
            [this](uint32_t id, uint32_t, uint32_t, uint32_t, bool) {
                if (m_stats.measuring)
                {
                    m_fleet->CountLaneChange(id);
                }
            }));
    m_progress.last = std::chrono::steady_clock::now();
    m_progress.end = m_p.warmup + m_p.duration;
    m_progress.warmup = m_p.warmup;
    m_progress.quiet = m_p.quiet;
    m_traffic->TraceConnectWithoutContext("Step", MakeCallback(&Progress::Step, &m_progress));
    m_controller->TraceConnectWithoutContext("CoordinationStarted",
                                             MakeCallback(&Progress::Started, &m_progress));
    // The measured part starts: its counters from zero, the warm-up's messages kept apart.
    Simulator::Schedule(Seconds(m_p.warmup), [this]() {
        m_traffic->ResetCounters();
        m_warmupMessages = m_controller->GetMessageStatistics();
        m_controller->ResetMessageStatistics();
        m_stats.measuring = true;
        m_progress.MarkWarmupEnd();
    });
}

void
HighwayIntentScenario::Run()
{
    m_traffic->Start();
    Simulator::Stop(Seconds(m_p.warmup + m_p.duration));
    Simulator::Run();
}

void
HighwayIntentScenario::FinishChannelMetrics()
{
    if (m_channelProbe)
    {
        m_channelProbe->Finish();
    }
    if (m_abstractProbe)
    {
        m_abstractProbe->Finish();
    }
}

} // namespace ns3
