/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "periodic-image-mobility-model.h"

#include "ns3/log.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("PeriodicImageMobilityModel");

NS_OBJECT_ENSURE_REGISTERED(PeriodicImageMobilityModel);

TypeId
PeriodicImageMobilityModel::GetTypeId()
{
    static TypeId tid = TypeId("ns3::PeriodicImageMobilityModel")
                            .SetParent<ConstantPositionMobilityModel>()
                            .SetGroupName("IntentSharing")
                            .AddConstructor<PeriodicImageMobilityModel>();
    return tid;
}

PeriodicImageMobilityModel::PeriodicImageMobilityModel()
{
    NS_LOG_FUNCTION(this);
}

PeriodicImageMobilityModel::~PeriodicImageMobilityModel()
{
    NS_LOG_FUNCTION(this);
}

void
PeriodicImageMobilityModel::DoDispose()
{
    m_source = nullptr;
    ConstantPositionMobilityModel::DoDispose();
}

void
PeriodicImageMobilityModel::SetSource(Ptr<MobilityModel> source)
{
    m_source = source;
}

Ptr<MobilityModel>
PeriodicImageMobilityModel::GetSource() const
{
    return m_source;
}

Ptr<MobilityModel>
PeriodicImageMobilityModel::SourceOf(Ptr<MobilityModel> model)
{
    Ptr<PeriodicImageMobilityModel> image = DynamicCast<PeriodicImageMobilityModel>(model);
    return image && image->m_source ? image->m_source : model;
}

} // namespace ns3
