/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-mobility-model.h"

#include "highway-traffic.h"

#include "ns3/log.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayMobilityModel");

NS_OBJECT_ENSURE_REGISTERED(HighwayMobilityModel);

TypeId
HighwayMobilityModel::GetTypeId()
{
    static TypeId tid = TypeId("ns3::HighwayMobilityModel")
                            .SetParent<MobilityModel>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<HighwayMobilityModel>();
    return tid;
}

HighwayMobilityModel::HighwayMobilityModel()
    : m_id(0)
{
    NS_LOG_FUNCTION(this);
}

HighwayMobilityModel::~HighwayMobilityModel()
{
    NS_LOG_FUNCTION(this);
}

void
HighwayMobilityModel::DoDispose()
{
    m_traffic = nullptr;
    MobilityModel::DoDispose();
}

void
HighwayMobilityModel::SetVehicle(Ptr<HighwayTraffic> traffic, uint32_t id)
{
    NS_LOG_FUNCTION(this << traffic << id);
    NS_ABORT_MSG_IF(id >= traffic->GetNVehicles(), "no vehicle " << id << " in the traffic");
    m_traffic = traffic;
    m_id = id;
}

uint32_t
HighwayMobilityModel::GetVehicleId() const
{
    return m_id;
}

Ptr<HighwayTraffic>
HighwayMobilityModel::GetTraffic() const
{
    return m_traffic;
}

void
HighwayMobilityModel::NotifyLaneChange()
{
    NotifyCourseChange();
}

Vector
HighwayMobilityModel::DoGetPosition() const
{
    NS_ABORT_MSG_IF(!m_traffic, "HighwayMobilityModel is not bound to a vehicle");
    return m_traffic->GetPosition(m_id);
}

void
HighwayMobilityModel::DoSetPosition(const Vector& position)
{
    NS_ABORT_MSG("HighwayMobilityModel: positions come from the traffic model and cannot be set");
}

Vector
HighwayMobilityModel::DoGetVelocity() const
{
    NS_ABORT_MSG_IF(!m_traffic, "HighwayMobilityModel is not bound to a vehicle");
    return m_traffic->GetVelocity(m_id);
}

} // namespace ns3
