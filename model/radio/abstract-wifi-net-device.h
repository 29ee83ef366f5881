/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ABSTRACT_WIFI_NET_DEVICE_H
#define INTENT_SHARING_ABSTRACT_WIFI_NET_DEVICE_H

#include "dcf-backoff.h"

#include "ns3/event-id.h"
#include "ns3/mac48-address.h"
#include "ns3/net-device.h"
#include "ns3/traced-callback.h"

#include <deque>

namespace ns3
{

class AbstractWifiChannel;
class Node;
class UniformRandomVariable;

/**
 * \ingroup intent-sharing
 * \brief The 802.11p device of the link abstraction: the OCB MAC's queue and DCF channel access
 * (per station, as ns-3's Txop + ChannelAccessManager), with the PHY's receptions decided by the
 * AbstractWifiChannel.
 *
 * To an application it is a NetDevice like WifiNetDevice: Send to the broadcast address, frames
 * delivered through the node's protocol handlers. A frame queued while the medium is idle and
 * no backoff is pending goes after a DIFS; otherwise a backoff of U[0, CW] slots is drawn, counted
 * on idle slots after DIFS (EIFS after a failed reception), frozen while the medium is busy; after
 * every transmission a new backoff is drawn (post-backoff). The medium's busy periods come from
 * the channel, which knows them ahead of time, so a deferred access costs one event, rescheduled
 * when the channel reports a change.
 */
class AbstractWifiNetDevice : public NetDevice
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    AbstractWifiNetDevice();
    ~AbstractWifiNetDevice() override;

    /**
     * \brief Connects the device to the channel (and adds it there).
     * \param channel the channel
     */
    void SetChannel(Ptr<AbstractWifiChannel> channel);

    /**
     * \brief Fixes the random stream of the backoff draws.
     * \param stream the stream
     * \return the number of streams used (1)
     */
    int64_t AssignStreams(int64_t stream);

    // NetDevice
    void SetIfIndex(const uint32_t index) override;
    uint32_t GetIfIndex() const override;
    Ptr<Channel> GetChannel() const override;
    void SetAddress(Address address) override;
    Address GetAddress() const override;
    bool SetMtu(const uint16_t mtu) override;
    uint16_t GetMtu() const override;
    bool IsLinkUp() const override;
    void AddLinkChangeCallback(Callback<void> callback) override;
    bool IsBroadcast() const override;
    Address GetBroadcast() const override;
    bool IsMulticast() const override;
    Address GetMulticast(Ipv4Address multicastGroup) const override;
    Address GetMulticast(Ipv6Address addr) const override;
    bool IsBridge() const override;
    bool IsPointToPoint() const override;
    bool Send(Ptr<Packet> packet, const Address& dest, uint16_t protocolNumber) override;
    bool SendFrom(Ptr<Packet> packet,
                  const Address& source,
                  const Address& dest,
                  uint16_t protocolNumber) override;
    Ptr<Node> GetNode() const override;
    void SetNode(Ptr<Node> node) override;
    bool NeedsArp() const override;
    void SetReceiveCallback(NetDevice::ReceiveCallback cb) override;
    void SetPromiscReceiveCallback(PromiscReceiveCallback cb) override;
    bool SupportsSendFrom() const override;

    /// \brief The channel: this station's busy periods or last reception changed.
    void NotifyMediumChanged();

    /// \brief The channel: this station's transmission ended.
    void NotifyTxEnd();

    /**
     * \brief The channel is about to forget busy periods that ended before a time: consume the
     * backoff slots they leave up to then.
     * \param before the time
     */
    void SettleBackoff(Time before);

    /**
     * \brief The channel: a frame was received intact.
     * \param packet the payload
     * \param protocol its protocol number
     * \param from the sender's address
     */
    void Receive(Ptr<const Packet> packet, uint16_t protocol, Mac48Address from);

    /// \return frames waiting in the MAC queue
    uint32_t GetQueueLength() const;

    /**
     * TracedCallback signature of PhyTxBegin.
     * \param packet the payload
     * \param queued when it was queued
     * \param duration the frame's duration
     */
    typedef void (*PhyTxBeginTracedCallback)(Ptr<const Packet> packet, Time queued, Time duration);

    /// \return this device's index on its channel
    uint32_t GetStationIndex() const
    {
        return m_station;
    }

  protected:
    void DoDispose() override;
    void DoInitialize() override;

  private:
    /// A frame in the MAC queue.
    struct Item
    {
        Ptr<Packet> packet; //!< the payload
        uint16_t protocol;  //!< its protocol number
        Time enqueued;      //!< when it was queued
    };

    /**
     * \brief Drops the queued frames whose MAC lifetime has expired (WifiMacQueue's MaxDelay).
     * \param now the current time
     */
    void DropExpired(Time now);

    /// \brief Asks for the medium (Txop::RequestAccess): schedules the access at the backoff end.
    void RequestAccess();

    /// \brief (Re)schedules the access event at the backoff's end.
    void ScheduleAccess();

    /**
     * \brief The backoff expired: transmits the head of the queue.
     * \param token the access it was scheduled for (stale unless m_accessToken)
     */
    void AccessGranted(uint64_t token);

    /// \brief Draws a new backoff of U[0, CW] slots from now (Txop::GenerateBackoff).
    void GenerateBackoff();

    Ptr<AbstractWifiChannel> m_channel;       //!< the channel
    Ptr<Node> m_node;                         //!< the node
    uint32_t m_station;                       //!< index on the channel
    uint32_t m_ifIndex;                       //!< interface index
    Mac48Address m_address;                   //!< MAC address
    uint16_t m_mtu;                           //!< MTU
    NetDevice::ReceiveCallback m_rxCallback;  //!< to the node
    PromiscReceiveCallback m_promiscCallback; //!< to the node, promiscuous
    Ptr<UniformRandomVariable> m_random;      //!< backoff draws
    std::deque<Item> m_queue;                 //!< MAC queue
    DcfBackoff m_backoff;                     //!< channel access
    bool m_requested;                         //!< access requested
    bool m_transmitting;                      //!< a frame of ours is on the air
    bool m_accessPending;                     //!< an access event is scheduled
    uint64_t m_accessToken;                   //!< the scheduled access event's token
    Time m_accessAt;                          //!< when the access event fires

    TracedCallback<Ptr<const Packet>> m_macTxTrace;     //!< queued for transmission
    TracedCallback<Ptr<const Packet>> m_macTxDropTrace; //!< dropped by the queue
    TracedCallback<Ptr<const Packet>> m_macRxTrace;     //!< received intact
    /// first bit on the air: packet, time queued, duration
    TracedCallback<Ptr<const Packet>, Time, Time> m_phyTxBeginTrace;
};

} // namespace ns3

#endif /* INTENT_SHARING_ABSTRACT_WIFI_NET_DEVICE_H */
