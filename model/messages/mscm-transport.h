/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_TRANSPORT_H
#define INTENT_SHARING_MSCM_TRANSPORT_H

#include "mscm-decoder.h"
#include "mscm-message.h"

#include "ns3/callback.h"
#include "ns3/object.h"
#include "ns3/packet.h"
#include "ns3/ptr.h"

#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief How one vehicle's MSCM messages leave and arrive: the seam between the MSCM service
 * (MscmApplication) and what carries its messages (the ideal channel, an 802.11p NetDevice).
 *
 * Send() encodes every message with MscmCodec into a packet and hands it to the subclass;
 * the subclass hands every packet it receives to Receive(), which decodes it through the
 * run's MscmDecoder and passes the result up, a malformed packet as a null message. So every
 * transport quantises alike and differs from another only in delivery (range, losses,
 * delays). The application never asks which transport it holds.
 */
class MscmTransport : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    MscmTransport();
    ~MscmTransport() override;

    /// What the transport hands up: every reception, malformed ones with a null message.
    typedef Callback<void, const MscmDecoder::Decoded&> ReceiveCallback;

    /**
     * \brief Binds the transport to its vehicle (before Start).
     * \param vehicle the vehicle identifier
     * \param decoder the run's shared decoder
     */
    void Setup(uint32_t vehicle, Ptr<MscmDecoder> decoder);

    /// \param callback where receptions go
    void SetReceiveCallback(ReceiveCallback callback);

    /// \return the vehicle identifier
    uint32_t GetVehicleId() const
    {
        return m_vehicle;
    }

    /// \brief Starts sending and receiving.
    virtual void Start() = 0;

    /// \brief Stops sending and receiving (messages still queued are not sent).
    virtual void Stop() = 0;

    /**
     * \brief Whether Intents cost this transport something (airtime): then every vehicle
     * sends them whatever its predictor, so that predictors are compared on equal load.
     * \return true if messages load a shared medium
     */
    virtual bool IsLoadedByMessages() const = 0;

    /**
     * \brief Assigns fixed random streams.
     * \param stream first stream index
     * \return the number of streams used
     */
    virtual int64_t AssignStreams(int64_t stream);

    /**
     * \brief Encodes and sends a message (broadcast).
     * \param m the message
     * \return its encoded size [bytes]
     */
    uint32_t Send(const MscmMessage& m);

  protected:
    void DoDispose() override;

    /**
     * \brief Sends an encoded message.
     * \param packet the MSCM payload
     * \param m the message it encodes (for delivery rules that depend on the type)
     */
    virtual void DoSend(Ptr<Packet> packet, const MscmMessage& m) = 0;

    /**
     * \brief Decodes a received packet and hands it up (subclasses call it).
     * \param packet the MSCM payload
     */
    void Receive(Ptr<const Packet> packet);

    /// \return the run's decoder
    Ptr<MscmDecoder> GetDecoder() const
    {
        return m_decoder;
    }

  private:
    uint32_t m_vehicle = 0;        //!< vehicle identifier
    Ptr<MscmDecoder> m_decoder;    //!< the run's decoder
    ReceiveCallback m_receive;     //!< where receptions go
    std::vector<uint8_t> m_buffer; //!< scratch encoding
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_TRANSPORT_H */
