/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#include "ideal-mscm-channel.h"

#include "mscm-application.h"

#include "ns3/boolean.h"
#include "ns3/double.h"
#include "ns3/log.h"
#include "ns3/simulator.h"

namespace ns3
{

NS_LOG_COMPONENT_DEFINE("IdealMscmChannel");

NS_OBJECT_ENSURE_REGISTERED(IdealMscmChannel);

TypeId
IdealMscmChannel::GetTypeId()
{
    static TypeId tid =
        TypeId("ns3::IdealMscmChannel")
            .SetParent<Object>()
            .SetGroupName("IntentSharing")
            .AddConstructor<IdealMscmChannel>()
            .AddAttribute("Range",
                          "Every vehicle within this distance of the sender receives [m]",
                          DoubleValue(1000.0),
                          MakeDoubleAccessor(&IdealMscmChannel::m_range),
                          MakeDoubleChecker<double>(0.0))
            .AddAttribute("Delay",
                          "Time from sending to reception",
                          TimeValue(Seconds(0)),
                          MakeTimeAccessor(&IdealMscmChannel::m_delay),
                          MakeTimeChecker(Seconds(0)))
            .AddAttribute("LossProbability",
                          "Probability that a delivery is lost (independently per receiver)",
                          DoubleValue(0.0),
                          MakeDoubleAccessor(&IdealMscmChannel::m_loss),
                          MakeDoubleChecker<double>(0.0, 1.0))
            .AddAttribute("LossIntentsOnly",
                          "Apply LossProbability to Intents only (protocol messages arrive): "
                          "for studies of what lost Intents do to the predictions",
                          BooleanValue(false),
                          MakeBooleanAccessor(&IdealMscmChannel::m_lossIntentsOnly),
                          MakeBooleanChecker());
    return tid;
}

IdealMscmChannel::IdealMscmChannel()
    : m_random(CreateObject<UniformRandomVariable>())
{
    NS_LOG_FUNCTION(this);
}

IdealMscmChannel::~IdealMscmChannel()
{
    NS_LOG_FUNCTION(this);
}

void
IdealMscmChannel::DoDispose()
{
    m_controller = nullptr;
    m_apps.clear();
    Object::DoDispose();
}

int64_t
IdealMscmChannel::AssignStreams(int64_t stream)
{
    m_random->SetStream(stream);
    return 1;
}

void
IdealMscmChannel::SetController(Ptr<CoordinationController> controller)
{
    m_controller = controller;
}

void
IdealMscmChannel::Attach(Ptr<MscmApplication> app)
{
    const uint32_t id = app->GetVehicleId();
    if (m_apps.size() <= id)
    {
        m_apps.resize(id + 1);
    }
    m_apps[id] = app;
}

void
IdealMscmChannel::Detach(Ptr<MscmApplication> app)
{
    const uint32_t id = app->GetVehicleId();
    if (id < m_apps.size())
    {
        m_apps[id] = nullptr;
    }
}

void
IdealMscmChannel::Send(uint32_t sender, const CoordinationController::Decoded& d)
{
    // Delivered after the sender's current event: an agent never re-enters itself.
    Simulator::Schedule(m_delay, &IdealMscmChannel::Deliver, this, sender, d);
}

void
IdealMscmChannel::Deliver(uint32_t sender, CoordinationController::Decoded d)
{
    const bool lossy =
        m_loss > 0.0 && (!m_lossIntentsOnly || d.message->type == MscmMessage::INTENT);
    for (uint32_t id = 0; id < m_apps.size(); ++id)
    {
        if (id != sender && m_apps[id] && m_controller->Distance(sender, id) <= m_range &&
            (!lossy || m_random->GetValue() >= m_loss))
        {
            m_apps[id]->Deliver(d);
        }
    }
}

} // namespace ns3
