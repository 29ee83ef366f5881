/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_NET_DEVICE_MSCM_TRANSPORT_H
#define INTENT_SHARING_NET_DEVICE_MSCM_TRANSPORT_H

#include "mscm-transport.h"

#include "ns3/address.h"
#include "ns3/net-device.h"
#include "ns3/nstime.h"
#include "ns3/random-variable-stream.h"
#include "ns3/traced-callback.h"

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief MSCM messages over a vehicle's 802.11p NetDevice (the ns-3 stack, the highway or
 * stock channel, or the link abstraction: all are NetDevices), broadcast.
 *
 * Frames of the MSCM protocol number come straight to a protocol handler (what a packet
 * socket bound to the protocol would hand up, without its copy, tags and queue) and leave
 * through the same device to the broadcast address (the LLC/SNAP encapsulation of
 * WifiNetDevice::Send, as a packet socket would send them), after a random jitter that keeps
 * the vehicle's own messages in the order it created them.
 */
class NetDeviceMscmTransport : public MscmTransport
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    NetDeviceMscmTransport();
    ~NetDeviceMscmTransport() override;

    /**
     * TracedCallback signature for messages whose claimed sender did not transmit them.
     * \param [in] id the receiving vehicle's identifier
     * \param [in] message the message (its source is the identifier it claims)
     * \param [in] transmitter the MAC address of the device that transmitted it
     */
    typedef void (*ImpersonatedTracedCallback)(uint32_t id,
                                               const MscmMessage& message,
                                               const Address& transmitter);

    /// \param device the vehicle's 802.11p device (before Start)
    void SetDevice(Ptr<NetDevice> device);

    /// \return the device
    Ptr<NetDevice> GetDevice() const
    {
        return m_device;
    }

    void Start() override;
    void Stop() override;
    bool IsLoadedByMessages() const override;
    int64_t AssignStreams(int64_t stream) override;

  protected:
    void DoDispose() override;
    void DoSend(Ptr<Packet> packet, const MscmMessage& m) override;

  private:
    /**
     * \brief Protocol handler of MSCM frames.
     * \param device the receiving device
     * \param packet the frame's payload
     * \param protocol the protocol number
     * \param from the sender's address
     * \param to the destination address
     * \param type the packet type
     */
    void ReceiveFrame(Ptr<NetDevice> device,
                      Ptr<const Packet> packet,
                      uint16_t protocol,
                      const Address& from,
                      const Address& to,
                      NetDevice::PacketType type);

    /// \brief Hands a packet to the device, to the broadcast address (after the jitter).
    void Transmit(Ptr<Packet> packet);

    Ptr<NetDevice> m_device;             //!< the 802.11p device
    bool m_running = false;              //!< between Start and Stop
    Ptr<UniformRandomVariable> m_random; //!< jitter
    Time m_lastDeparture;                //!< when the last message leaves
    Time m_maxJitter;                    //!< transmit jitter
    uint16_t m_protocol;                 //!< protocol number

    TracedCallback<uint32_t, const MscmMessage&, const Address&>
        m_impersonatedTrace; //!< a frame claiming a sender that did not transmit it
};

} // namespace ns3

#endif /* INTENT_SHARING_NET_DEVICE_MSCM_TRANSPORT_H */
