/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "periodic-propagation-loss-model.h"

#include "periodic-image-mobility-model.h"

#include "ns3/constant-position-mobility-model.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/pointer.h"
#include "ns3/string.h"

#include <cmath>

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("PeriodicPropagationLossModel");

NS_OBJECT_ENSURE_REGISTERED(PeriodicPropagationLossModel);

TypeId
PeriodicPropagationLossModel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::PeriodicPropagationLossModel")
            .SetParent<PropagationLossModel>()
            .SetGroupName("IntentSharing")
            .AddConstructor<PeriodicPropagationLossModel>()
            .AddAttribute("RoadLength",
                          "Period L of the road along x [m]",
                          DoubleValue(5000.0),
                          MakeDoubleAccessor(&PeriodicPropagationLossModel::m_length),
                          MakeDoubleChecker<double>(1.0))
            .AddAttribute("Deterministic",
                          "The deterministic part of the loss, evaluated on the minimum image "
                          "(default: two-ray ground at 5.9 GHz, antennas 1.5 m above the node)",
                          StringValue("ns3::TwoRayGroundPropagationLossModel[Frequency=5.9e9|"
                                      "HeightAboveZ=1.5]"),
                          MakePointerAccessor(&PeriodicPropagationLossModel::m_deterministic),
                          MakePointerChecker<PropagationLossModel>())
            .AddAttribute("Fading",
                          "An optional random part applied after the deterministic one, on the "
                          "minimum image (e.g. ns3::NakagamiPropagationLossModel)",
                          PointerValue(),
                          MakePointerAccessor(&PeriodicPropagationLossModel::m_fading),
                          MakePointerChecker<PropagationLossModel>());
    return tid;
}

PeriodicPropagationLossModel::PeriodicPropagationLossModel()
    : m_length(5000.0),
      m_image(CreateObject<PeriodicImageMobilityModel>()),
      m_queryTx(CreateObject<ConstantPositionMobilityModel>()),
      m_queryRx(CreateObject<ConstantPositionMobilityModel>())
{
    NS_LOG_FUNCTION(this);
}

PeriodicPropagationLossModel::~PeriodicPropagationLossModel()
{
    NS_LOG_FUNCTION(this);
}

void
PeriodicPropagationLossModel::DoDispose()
{
    m_deterministic = nullptr;
    m_fading = nullptr;
    m_image = nullptr;
    m_queryTx = nullptr;
    m_queryRx = nullptr;
    PropagationLossModel::DoDispose();
}

double
PeriodicPropagationLossModel::GetRoadLength() const
{
    return m_length;
}

Ptr<PropagationLossModel>
PeriodicPropagationLossModel::GetDeterministic() const
{
    return m_deterministic;
}

Ptr<PropagationLossModel>
PeriodicPropagationLossModel::GetFading() const
{
    return m_fading;
}

Vector
PeriodicPropagationLossModel::MinimumImage(const Vector& from, const Vector& to, double period)
{
    double dx = to.x - from.x;
    if (std::abs(dx) <= 0.5 * period)
    {
        return to;
    }
    dx -= period * std::round(dx / period);
    return Vector(from.x + dx, to.y, to.z);
}

double
PeriodicPropagationLossModel::DoCalcRxPower(double txPowerDbm,
                                            Ptr<MobilityModel> a,
                                            Ptr<MobilityModel> b) const
{
    NS_ABORT_MSG_IF(!m_deterministic,
                    "PeriodicPropagationLossModel: the Deterministic attribute is null");
    Vector pa = a->GetPosition();
    Vector pb = b->GetPosition();
    Ptr<MobilityModel> rx = b;
    // Only a pair farther apart than L/2 goes through the image, so that any other pair gets
    // exactly the inner models' own arithmetic.
    if (std::abs(pb.x - pa.x) > 0.5 * m_length)
    {
        m_image->SetPosition(MinimumImage(pa, pb, m_length));
        m_image->SetSource(b);
        rx = m_image;
    }
    double power = m_deterministic->CalcRxPower(txPowerDbm, a, rx);
    if (m_fading)
    {
        power = m_fading->CalcRxPower(power, a, rx);
    }
    return power;
}

double
PeriodicPropagationLossModel::GetDeterministicRxPower(double txPowerDbm,
                                                      double distance,
                                                      double txZ,
                                                      double rxZ) const
{
    NS_ABORT_MSG_IF(!m_deterministic,
                    "PeriodicPropagationLossModel: the Deterministic attribute is null");
    m_queryTx->SetPosition(Vector(0.0, 0.0, txZ));
    m_queryRx->SetPosition(Vector(distance, 0.0, rxZ));
    return m_deterministic->CalcRxPower(txPowerDbm, m_queryTx, m_queryRx);
}

double
PeriodicPropagationLossModel::GetRange(double txPowerDbm,
                                       double thresholdDbm,
                                       double txZ,
                                       double rxZ) const
{
    double hi = 0.5 * m_length;
    if (GetDeterministicRxPower(txPowerDbm, hi, txZ, rxZ) >= thresholdDbm)
    {
        return hi;
    }
    double lo = 0.0;
    // Invariant: power(hi) < threshold. 60 halvings of L/2 leave an interval far below a
    // micrometre; hi is returned, so the bound stays on the safe side.
    for (int i = 0; i < 60; ++i)
    {
        double mid = 0.5 * (lo + hi);
        if (GetDeterministicRxPower(txPowerDbm, mid, txZ, rxZ) >= thresholdDbm)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return hi;
}

int64_t
PeriodicPropagationLossModel::DoAssignStreams(int64_t stream)
{
    int64_t used = 0;
    if (m_deterministic)
    {
        used += m_deterministic->AssignStreams(stream);
    }
    if (m_fading)
    {
        used += m_fading->AssignStreams(stream + used);
    }
    return used;
}

} // namespace ns3
