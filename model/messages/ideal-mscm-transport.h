/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_IDEAL_MSCM_TRANSPORT_H
#define INTENT_SHARING_IDEAL_MSCM_TRANSPORT_H

#include "mscm-transport.h"

namespace ns3
{

class IdealMscmChannel;

/**
 * \ingroup intent-sharing
 * \brief One vehicle's access to an IdealMscmChannel: encoded messages are broadcast on it,
 * and what it delivers is decoded as on any transport.
 */
class IdealMscmTransport : public MscmTransport
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    IdealMscmTransport();
    ~IdealMscmTransport() override;

    /// \param channel the channel to use (before Start)
    void SetChannel(Ptr<IdealMscmChannel> channel);

    void Start() override;
    void Stop() override;
    bool IsLoadedByMessages() const override;

    /**
     * \brief A packet the channel delivers to this vehicle.
     * \param packet the MSCM payload
     */
    void Deliver(Ptr<const Packet> packet);

  protected:
    void DoDispose() override;
    void DoSend(Ptr<Packet> packet, const MscmMessage& m) override;

  private:
    Ptr<IdealMscmChannel> m_channel; //!< the channel
    bool m_running = false;          //!< between Start and Stop
};

} // namespace ns3

#endif /* INTENT_SHARING_IDEAL_MSCM_TRANSPORT_H */
