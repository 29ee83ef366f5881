/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ABSTRACT_CHANNEL_METRICS_PROBE_H
#define INTENT_SHARING_ABSTRACT_CHANNEL_METRICS_PROBE_H

#include "ns3/net-device-container.h"
#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/packet.h"

#include <cstdint>
#include <unordered_map>

namespace ns3
{

class AbstractWifiChannel;
class ChannelMetrics;

/**
 * \ingroup intent-sharing
 * \brief Feeds ChannelMetrics from the link abstraction's own traces, as
 * StackChannelMetricsProbe does from the ns-3 stack's: the channel's Outcome trace gives every
 * frame's fate at every station within its OutcomeRange (the same causes: received, below
 * sensitivity, receiver busy, propagation, collision), its Busy trace the stations' busy periods,
 * the devices' PhyTxBegin the access delay (queued to first bit) and which frames are Intents
 * (the MSCM type byte of the payload).
 */
class AbstractChannelMetricsProbe : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    AbstractChannelMetricsProbe();
    ~AbstractChannelMetricsProbe() override;

    /**
     * \brief Connects to the channel and its devices.
     * \param metrics the accumulator
     * \param devices the AbstractWifiNetDevices
     * \param channel their channel
     */
    void Attach(Ptr<ChannelMetrics> metrics,
                const NetDeviceContainer& devices,
                Ptr<AbstractWifiChannel> channel);

    /// \brief Reports the busy periods not reported yet (call after Simulator::Run).
    void Finish();

  protected:
    void DoDispose() override;

  private:
    /// What is known of a frame on the air.
    struct Frame
    {
        Time start;    //!< its first bit
        bool isIntent; //!< carries an Intent
    };

    /**
     * \brief A device put a frame on the air.
     * \param node the node id
     * \param packet the payload
     * \param queued when it was queued
     * \param duration its duration
     */
    void TxBegin(uint32_t node, Ptr<const Packet> packet, Time queued, Time duration);

    /**
     * \brief The channel's Outcome trace.
     * \param sender sender node id
     * \param receiver receiver node id
     * \param packet the payload
     * \param distance distance [m]
     * \param outcome AbstractWifiChannel::Outcome
     * \param rxPowerW receive power [W]
     */
    void Outcome(uint32_t sender,
                 uint32_t receiver,
                 Ptr<const Packet> packet,
                 double distance,
                 uint8_t outcome,
                 double rxPowerW);

    /**
     * \brief The channel's Busy trace.
     * \param node node id
     * \param start start
     * \param end end
     */
    void Busy(uint32_t node, Time start, Time end);

    Ptr<ChannelMetrics> m_metrics;                //!< the accumulator
    Ptr<AbstractWifiChannel> m_channel;           //!< the channel
    uint16_t m_protocol;                          //!< EtherType of MSCM frames (0: any)
    std::unordered_map<uint64_t, Frame> m_frames; //!< frames by packet uid
    Time m_pruned;                                //!< last pruning of m_frames
};

} // namespace ns3

#endif /* INTENT_SHARING_ABSTRACT_CHANNEL_METRICS_PROBE_H */
