/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-traffic-helper.h"

#include "ns3/abort.h"
#include "ns3/highway-mobility-model.h"
#include "ns3/log.h"

#include <iostream>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("HighwayTrafficHelper");

HighwayTrafficHelper::HighwayTrafficHelper()
{
    m_factory.SetTypeId(HighwayTraffic::GetTypeId());
}

void
HighwayTrafficHelper::SetTrafficAttribute(const std::string& name, const AttributeValue& value)
{
    m_factory.Set(name, value);
}

Ptr<HighwayTraffic>
HighwayTrafficHelper::Create() const
{
    Ptr<HighwayTraffic> traffic = m_factory.Create<HighwayTraffic>();
    traffic->Populate();
    return traffic;
}

Ptr<HighwayTraffic>
HighwayTrafficHelper::Create(int64_t stream) const
{
    Ptr<HighwayTraffic> traffic = m_factory.Create<HighwayTraffic>();
    traffic->AssignStreams(stream);
    traffic->Populate();
    return traffic;
}

Ptr<HighwayTraffic>
HighwayTrafficHelper::CreateOrReport(const std::string& program, int64_t stream) const
{
    Ptr<HighwayTraffic> traffic = m_factory.Create<HighwayTraffic>();
    if (stream >= 0)
    {
        traffic->AssignStreams(stream);
    }
    const std::string error = traffic->TryPopulate();
    if (!error.empty())
    {
        std::cerr << program << ": " << error << std::endl;
        return nullptr;
    }
    return traffic;
}

NodeContainer
HighwayTrafficHelper::Install(Ptr<HighwayTraffic> traffic) const
{
    NodeContainer nodes;
    nodes.Create(traffic->GetNVehicles());
    Install(traffic, nodes);
    return nodes;
}

void
HighwayTrafficHelper::Install(Ptr<HighwayTraffic> traffic, NodeContainer nodes) const
{
    NS_ABORT_MSG_IF(nodes.GetN() != traffic->GetNVehicles(),
                    "HighwayTrafficHelper::Install: " << nodes.GetN() << " nodes for "
                                                      << traffic->GetNVehicles() << " vehicles");
    for (uint32_t id = 0; id < nodes.GetN(); ++id)
    {
        Ptr<HighwayMobilityModel> m = CreateObject<HighwayMobilityModel>();
        m->SetVehicle(traffic, id);
        nodes.Get(id)->AggregateObject(m);
        traffic->SetMobilityModel(id, m);
    }
}

} // namespace ns3
