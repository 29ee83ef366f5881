/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_IDEAL_MSCM_CHANNEL_H
#define INTENT_SHARING_IDEAL_MSCM_CHANNEL_H

#include "mscm-message.h"

#include "ns3/highway-traffic.h"
#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/packet.h"
#include "ns3/random-variable-stream.h"

#include <vector>

namespace ns3
{

class IdealMscmTransport;

/**
 * \ingroup intent-sharing
 * \brief The ideal channel: every message reaches every vehicle within Range, without loss,
 * after Delay (zero by default: in the same instant, after the sender's current event).
 * LossProbability (0 by default) drops each delivery independently, for studies of loss
 * without a radio.
 *
 * The reference the 802.11p radio is compared with, and the fast path for studies of
 * prediction alone. It carries the encoded packets of IdealMscmTransport (so messages are
 * quantised as on the radio); distances are minimum-image distances on the periodic road.
 */
class IdealMscmChannel : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    IdealMscmChannel();
    ~IdealMscmChannel() override;

    /**
     * \param stream first random stream (for LossProbability)
     * \return the number of streams used
     */
    int64_t AssignStreams(int64_t stream);

    /// \param traffic the traffic (positions of the vehicles)
    void SetTraffic(Ptr<const HighwayTraffic> traffic);

    /// \param transport a vehicle's transport that receives from now on
    void Attach(Ptr<IdealMscmTransport> transport);

    /// \param transport a vehicle's transport that stops receiving
    void Detach(Ptr<IdealMscmTransport> transport);

    /**
     * \brief Broadcasts an encoded message.
     * \param sender the sender's vehicle identifier
     * \param packet the MSCM payload
     * \param type the message type (LossIntentsOnly)
     */
    void Send(uint32_t sender, Ptr<const Packet> packet, MscmMessage::Type type);

  protected:
    void DoDispose() override;

  private:
    /// \brief Delivers to every attached vehicle in range.
    void Deliver(uint32_t sender, Ptr<const Packet> packet, MscmMessage::Type type);

    Ptr<const HighwayTraffic> m_traffic;              //!< positions
    std::vector<Ptr<IdealMscmTransport>> m_receivers; //!< receivers, by vehicle identifier
    double m_range;                                   //!< reach [m]
    Time m_delay;                                     //!< delivery delay
    double m_loss;                                    //!< loss probability per delivery
    bool m_lossIntentsOnly;                           //!< the loss applies to Intents only
    Ptr<UniformRandomVariable> m_random;              //!< losses
};

} // namespace ns3

#endif /* INTENT_SHARING_IDEAL_MSCM_CHANNEL_H */
