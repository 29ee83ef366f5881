/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-helper.h"

#include "ns3/abort.h"
#include "ns3/ideal-mscm-transport.h"
#include "ns3/mscm-application.h"
#include "ns3/net-device-mscm-transport.h"
#include "ns3/packet-socket-helper.h"
#include "ns3/random-variable-stream.h"

namespace ns3
{

MscmHelper::MscmHelper()
{
    m_appFactory.SetTypeId(MscmApplication::GetTypeId());
    m_idealFactory.SetTypeId(IdealMscmChannel::GetTypeId());
    m_deviceTransportFactory.SetTypeId(NetDeviceMscmTransport::GetTypeId());
    m_perceptionFactory.SetTypeId(VehiclePerception::GetTypeId());
}

void
MscmHelper::SetPerceptionAttribute(const std::string& name, const AttributeValue& value)
{
    m_perceptionFactory.Set(name, value);
}

void
MscmHelper::SetDeviceTransportAttribute(const std::string& name, const AttributeValue& value)
{
    m_deviceTransportFactory.Set(name, value);
}

bool
MscmHelper::SetChannel(const std::string& channel)
{
    if (channel != "ideal" && channel != "wave")
    {
        return false;
    }
    m_wave = channel == "wave";
    return true;
}

void
MscmHelper::SetApplicationAttribute(const std::string& name, const AttributeValue& value)
{
    m_appFactory.Set(name, value);
}

void
MscmHelper::SetIdealChannelAttribute(const std::string& name, const AttributeValue& value)
{
    m_idealFactory.Set(name, value);
}

void
MscmHelper::SetPenetration(double carShare, double truckShare)
{
    NS_ABORT_MSG_UNLESS(carShare >= 0.0 && carShare <= 1.0 && truckShare >= 0.0 &&
                            truckShare <= 1.0,
                        "MscmHelper::SetPenetration: shares " << carShare << ", " << truckShare
                                                              << " outside [0, 1]");
    m_carShare = carShare;
    m_truckShare = truckShare;
}

std::vector<Ptr<Object>>
MscmHelper::CreateTemplates() const
{
    Ptr<Object> transport;
    if (m_wave)
    {
        transport = m_deviceTransportFactory.Create<NetDeviceMscmTransport>();
    }
    else
    {
        transport = CreateObject<IdealMscmTransport>();
    }
    return {m_appFactory.Create<MscmApplication>(),
            transport,
            m_perceptionFactory.Create<VehiclePerception>()};
}

std::string
MscmHelper::CheckConfiguration(Time step) const
{
    return m_appFactory.Create<MscmApplication>()->CheckConfiguration(step);
}

void
MscmHelper::EnablePcap(const std::string& prefix, const std::vector<uint32_t>& vehicles)
{
    m_pcapPrefix = prefix;
    m_pcapVehicles = vehicles;
}

void
MscmHelper::InstallRadio(Ptr<CoordinationController> controller, NodeContainer vehicles)
{
    m_radio.SetRoadLength(controller->GetTraffic()->GetRoad().GetLength());
    // Equipped vehicles and obstacles (whose devices never transmit) have a radio.
    const TrafficState& st = controller->GetTraffic()->GetState();
    NodeContainer radios;
    for (uint32_t id = 0; id < vehicles.GetN(); ++id)
    {
        if (IsEquipped(id) || st.GetParams(st.IndexOf(id)).IsObstacle())
        {
            radios.Add(vehicles.Get(id));
        }
    }
    m_devices = m_radio.Install(radios);
    m_deviceOf.assign(vehicles.GetN(), nullptr);
    for (uint32_t k = 0, id = 0; id < vehicles.GetN(); ++id)
    {
        if (k < radios.GetN() && radios.Get(k) == vehicles.Get(id))
        {
            m_deviceOf[id] = m_devices.Get(k++);
        }
    }
    PacketSocketHelper sockets;
    sockets.Install(radios);
    if (m_pcapPrefix.empty())
    {
        return;
    }
    if (m_pcapVehicles.empty())
    {
        m_radio.EnablePcap(m_pcapPrefix, m_devices);
    }
    for (uint32_t v : m_pcapVehicles)
    {
        NS_ABORT_MSG_IF(!GetDevice(v), "MscmHelper: no radio on vehicle " << v << " for pcap");
        m_radio.EnablePcap(m_pcapPrefix, NetDeviceContainer(GetDevice(v)));
    }
}

const std::vector<uint8_t>&
MscmHelper::GetEquipped() const
{
    static const std::vector<uint8_t> all;
    return m_fleet ? m_fleet->GetEquipped() : all;
}

std::vector<uint8_t>
MscmHelper::DrawEquipped(const TrafficState& st) const
{
    std::vector<uint8_t> equipped;
    if (m_carShare >= 1.0 && m_truckShare >= 1.0)
    {
        return equipped; // every vehicle: nothing drawn
    }
    Ptr<UniformRandomVariable> u = CreateObject<UniformRandomVariable>();
    u->SetStream(m_equipmentStream);
    equipped.assign(st.GetN(), 0);
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        const VehicleParams& p = st.GetParams(st.IndexOf(id));
        if (p.IsObstacle())
        {
            continue;
        }
        const double share = p.vehicleClass == VehicleParams::TRUCK ? m_truckShare : m_carShare;
        equipped[id] = u->GetValue() < share ? 1 : 0;
    }
    return equipped;
}

ApplicationContainer
MscmHelper::Install(Ptr<CoordinationController> controller, NodeContainer vehicles)
{
    NS_ABORT_MSG_IF(!controller->GetTraffic(),
                    "MscmHelper::Install: install the controller on the traffic first");
    NS_ABORT_MSG_IF(vehicles.GetN() != controller->GetTraffic()->GetNVehicles(),
                    "MscmHelper::Install: " << vehicles.GetN() << " nodes for "
                                            << controller->GetTraffic()->GetNVehicles()
                                            << " vehicles");
    m_devices = NetDeviceContainer();
    m_deviceOf.clear();
    m_ideal = nullptr;
    Ptr<HighwayTraffic> traffic = controller->GetTraffic();
    m_fleet = CreateObject<MscmFleet>();
    m_fleet->Install(controller);
    m_fleet->SetEquipped(DrawEquipped(traffic->GetState()));
    m_decoder = CreateObject<MscmDecoder>();
    m_decoder->SetRoad(traffic->GetRoad(),
                       traffic->GetState().GetTypes(),
                       traffic->GetTimeStep().GetSeconds());
    if (m_wave)
    {
        InstallRadio(controller, vehicles);
    }
    else
    {
        m_ideal = m_idealFactory.Create<IdealMscmChannel>();
        m_ideal->SetTraffic(traffic);
    }
    ApplicationContainer apps;
    const TrafficState& st = traffic->GetState();
    for (uint32_t id = 0; id < vehicles.GetN(); ++id)
    {
        // An obstacle is a stopped object, not a vehicle with an MSCM service: no
        // application, so no Intents and no answers (its node keeps its radio device, which
        // never transmits, so that devices and nodes stay indexed by vehicle identifier).
        if (st.GetParams(st.IndexOf(id)).IsObstacle() || !IsEquipped(id))
        {
            continue;
        }
        Ptr<MscmApplication> app = m_appFactory.Create<MscmApplication>();
        vehicles.Get(id)->AddApplication(app);
        app->Setup(controller,
                   m_fleet,
                   id,
                   CreateTransport(id),
                   m_perceptionFactory.Create<VehiclePerception>());
        apps.Add(app);
    }
    return apps;
}

Ptr<MscmTransport>
MscmHelper::CreateTransport(uint32_t id)
{
    Ptr<MscmTransport> transport;
    if (m_ideal)
    {
        Ptr<IdealMscmTransport> ideal = CreateObject<IdealMscmTransport>();
        ideal->SetChannel(m_ideal);
        transport = ideal;
    }
    else
    {
        Ptr<NetDeviceMscmTransport> device =
            m_deviceTransportFactory.Create<NetDeviceMscmTransport>();
        device->SetDevice(m_deviceOf[id]);
        m_decoder->RegisterStation(id, m_deviceOf[id]->GetAddress());
        transport = device;
    }
    transport->Setup(id, m_decoder);
    return transport;
}

int64_t
MscmHelper::AssignStreams(ApplicationContainer apps, int64_t stream)
{
    int64_t used = 0;
    for (uint32_t k = 0; k < apps.GetN(); ++k)
    {
        Ptr<MscmApplication> app = DynamicCast<MscmApplication>(apps.Get(k));
        if (app)
        {
            used += app->AssignStreams(stream + used);
        }
    }
    if (m_ideal)
    {
        used += m_ideal->AssignStreams(stream + used);
    }
    if (m_wave && m_devices.GetN() > 0)
    {
        used += m_radio.AssignStreams(m_devices, stream + used);
    }
    return used;
}

} // namespace ns3
