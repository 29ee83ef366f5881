/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_WIFI_CHANNEL_H
#define INTENT_SHARING_HIGHWAY_WIFI_CHANNEL_H

#include "periodic-road-index.h"

#include "ns3/channel.h"
#include "ns3/nstime.h"
#include "ns3/simple-ref-count.h"
#include "ns3/traced-callback.h"
#include "ns3/wifi-tx-vector.h"

#include <cstdint>
#include <vector>

namespace ns3
{

class HighwayWifiPhy;
class MobilityModel;
class PeriodicPropagationDelayModel;
class PeriodicPropagationLossModel;
class PropagationDelayModel;
class WifiPpdu;

/**
 * \ingroup intent-sharing
 * \brief A YANS-style wifi channel for the periodic road whose cost per transmission does not
 * grow with the number of PHYs on the road.
 *
 * A transmission reaches only the PHYs it can physically affect. Candidates come from a spatial
 * index: buckets of BucketWidth metres along x over the period L, filled with every PHY's x
 * position and refreshed lazily, at a transmission, when a PHY may have moved more than
 * IndexMargin since the last refresh (at MaxSpeed) or when a mobility model reported a course
 * change. A transmission looks at the buckets within the range where the deterministic part of
 * the loss (PeriodicPropagationLossModel::GetRange) stays at or above the lowest threshold of any
 * receiver, plus IndexMargin; no receiver above its threshold can lie outside.
 *
 * For each candidate, in the order the PHYs were added (the order YansWifiChannel visits them),
 * it does what YansWifiChannel::Send and YansWifiChannel::Receive do: delay, receive power,
 * the receiver's sensitivity test (RxSensitivity scaled to the signal's width, after RxGain),
 * and a reception event with the receiver's node as context. Signals that fail the test are not
 * scheduled at all (stock schedules an event that returns at once). With a deterministic loss
 * the receptions are therefore identical to YansWifiChannel's: same frames, same PHYs, same
 * times, same random draws. InterferenceFloor additionally drops signals below a power that is
 * not worth tracking as interference; InterferenceOnlyThreshold hands signals the receiver
 * cannot detect to its interference tracking without the preamble detection machinery (an
 * approximation, off by default); FadingMargin widens the candidate range when the loss has
 * a random part (a fade up more than the margin above the deterministic power is then missed).
 *
 * LazyInterference (on by default) keeps the interference-only path exact for less work: a
 * signal on that path that overlaps, at its receiver, no other signal the receiver keeps, and
 * that alone is below the receiver's CCA sensitivity (scaled to the signal's width as ns-3's
 * OfdmPhy does: -85 dBm on 10 MHz), is not scheduled at all, because there it changes nothing
 * (it cannot be detected, cannot hold the medium busy, and no frame's SINR includes it). The
 * channel remembers it while it is on the air, and when a later transmission reaches that receiver
 * during it, delivers it first, from that moment, with its remaining duration: every frame and
 * every CCA decision then sees the same signals, added in the same order, as without the deferral.
 */
class HighwayWifiChannel : public Channel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    HighwayWifiChannel();
    ~HighwayWifiChannel() override;

    std::size_t GetNDevices() const override;
    Ptr<NetDevice> GetDevice(std::size_t i) const override;

    /**
     * \brief Adds a PHY to the channel.
     * \param phy the PHY
     */
    void Add(Ptr<HighwayWifiPhy> phy);

    /**
     * \param loss the propagation loss (periodic: the index needs its deterministic range)
     */
    void SetPropagationLossModel(Ptr<PeriodicPropagationLossModel> loss);

    /// \param delay the propagation delay model
    void SetPropagationDelayModel(Ptr<PropagationDelayModel> delay);

    /// \return the propagation loss model
    Ptr<PeriodicPropagationLossModel> GetPropagationLossModel() const;

    /**
     * \brief Sends a PPDU to every PHY it can affect.
     * \param sender the transmitting PHY
     * \param ppdu the PPDU
     * \param txPowerDbm the transmit power after the transmit gain [dBm]
     */
    void Send(Ptr<HighwayWifiPhy> sender, Ptr<const WifiPpdu> ppdu, double txPowerDbm);

    /**
     * \brief Assigns fixed random streams to the loss model.
     * \param stream first stream index
     * \return the number of streams used
     */
    int64_t AssignStreams(int64_t stream);

    /// \return transmissions sent so far
    uint64_t GetTransmissions() const;

    /// \return (transmission, candidate PHY) pairs whose loss was evaluated so far
    uint64_t GetCandidates() const;

    /// \return signals that passed the receivers' tests so far (scheduled, or deferred by
    /// LazyInterference)
    uint64_t GetSignals() const;

    /// \return signals on the interference-only path so far, deferred ones included
    /// (included in GetSignals())
    uint64_t GetInterferenceOnlySignals() const;

    /// \return interference-only signals deferred so far (included in the two above)
    uint64_t GetDeferredSignals() const;

    /// \return deferred signals delivered later, when another signal overlapped them
    uint64_t GetCaughtUpSignals() const;

    /// \return index refreshes so far
    uint64_t GetRefreshes() const;

  protected:
    void DoDispose() override;

  private:
    /**
     * \brief What every reception of one transmission shares, computed once at the sender
     * (the stock channel has each receiver ask the PPDU again).
     */
    struct Transmission : public SimpleRefCount<Transmission>
    {
        Ptr<const WifiPpdu> ppdu; //!< the PPDU
        WifiTxVector txVector;    //!< its TXVECTOR (interference-only path)
        Time duration;            //!< its duration on the air
    };

    /**
     * \brief Starts the reception of a signal at a PHY (what YansWifiChannel::Receive does once
     * its sensitivity test has passed).
     * \param phy the receiving PHY
     * \param tx the transmission
     * \param rxPowerDbm the receive power before the receive gain [dBm]
     */
    static void Receive(Ptr<HighwayWifiPhy> phy, Ptr<Transmission> tx, double rxPowerDbm);

    /**
     * \brief Hands a signal the receiver cannot detect to its interference tracking only.
     * \param phy the receiving PHY
     * \param tx the transmission
     * \param rxPowerDbm the receive power before the receive gain [dBm]
     * \param duration what is left of the signal at the receiver
     */
    static void ReceiveInterference(Ptr<HighwayWifiPhy> phy,
                                    Ptr<Transmission> tx,
                                    double rxPowerDbm,
                                    Time duration);

    /// A flag a scheduled delivery checks (ScheduleWithContext returns no EventId).
    struct Revocable : public SimpleRefCount<Revocable>
    {
        bool revoked = false; //!< the delivery must not happen
    };

    /**
     * \brief ReceiveInterference unless revoked.
     * \param phy the receiving PHY
     * \param tx the transmission
     * \param rxPowerDbm the receive power before the receive gain [dBm]
     * \param duration what is left of the signal at the receiver
     * \param token revokes the delivery
     */
    static void ReceiveCaughtUp(Ptr<HighwayWifiPhy> phy,
                                Ptr<Transmission> tx,
                                double rxPowerDbm,
                                Time duration,
                                Ptr<Revocable> token);

    /// A signal of a transmission still on the air at one receiver.
    struct Presence
    {
        uint32_t phy;            //!< the receiver's index
        Time arrival;            //!< its first bit at the receiver
        Time end;                //!< its last bit at the receiver
        double rxPowerDbm;       //!< receive power before RxGain [dBm]
        bool deferred;           //!< not delivered (yet): lazy interference
        Time from;               //!< caught up: delivered from this time on
        Ptr<Revocable> delivery; //!< caught up: revokes the delivery event
    };

    /// A transmission that may still be on the air somewhere.
    struct OnAir
    {
        Ptr<Transmission> tx;        //!< the transmission
        Time lastEnd;                //!< its last bit at its farthest receiver
        std::vector<Presence> where; //!< its signals, by receiver index ascending
    };

    /**
     * \brief Lazy interference at one receiver: delivers what is deferred there and overlaps
     * [arrival, end), and tells whether anything on the air overlaps it.
     * \param phy the receiver's index
     * \param arrival the new signal's first bit at the receiver
     * \param end its last bit
     * \return true if another signal the receiver keeps overlaps it
     */
    bool CatchUp(uint32_t phy, Time arrival, Time end);

    /**
     * \brief Lazy interference: drops the transmissions no longer on the air anywhere and
     * rewinds the per-transmission cursors of CatchUp.
     * \param now the current time
     */
    void ForgetEnded(Time now);

    /**
     * \brief Lazy interference: the per-PHY power at which a lone signal of this width holds
     * the medium busy, recomputed when the width or the PHYs change.
     * \param txWidth the transmission's channel width [MHz]
     */
    void UpdateLoneCca(uint16_t txWidth);

    /// \brief Rebuilds the buckets from the mobility models if they may be stale.
    void RefreshIfStale();

    /// \brief Rebuilds the buckets from the mobility models.
    void Refresh();

    /// \brief Marks the index stale (a course change).
    void NotifyCourseChange(Ptr<const MobilityModel> mobility);

    std::vector<Ptr<HighwayWifiPhy>> m_phys;            //!< PHYs, in the order they were added
    std::vector<Ptr<MobilityModel>> m_mobility;         //!< their mobility models (at refresh)
    std::vector<uint32_t> m_context;                    //!< their node ids (reception context)
    std::vector<double> m_loneCcaW;                     //!< per PHY: a lone signal this strong [W]
                                                        //!< sets CCA busy (lazy interference)
    uint16_t m_loneCcaWidth;                            //!< transmission width of m_loneCcaW
    PeriodicRoadIndex m_index;                          //!< PHY indices by x (at refresh)
    std::vector<uint32_t> m_candidates;                 //!< scratch: candidates of one transmission
    Ptr<PeriodicPropagationLossModel> m_loss;           //!< propagation loss
    Ptr<PropagationDelayModel> m_delay;                 //!< propagation delay
    Ptr<PeriodicPropagationDelayModel> m_periodicDelay; //!< m_delay if periodic, else null
    double m_bucketWidth;                               //!< bucket width [m]
    double m_margin;                                    //!< index margin [m]
    double m_maxSpeed;                                  //!< speed bound [m/s]
    double m_floor;                                     //!< interference floor [dBm]
    double m_interferenceOnly;                          //!< interference-only threshold [dBm]
    double m_fadingMargin;                              //!< fading margin [dB]
    bool m_lazy;                                        //!< lazy interference
    std::vector<OnAir> m_onAir;                         //!< transmissions possibly on the air
    std::vector<std::size_t> m_cursor;                  //!< scratch: per m_onAir, into where
    std::vector<std::vector<Presence>> m_spare;         //!< storage of finished transmissions
    bool m_stale;                                       //!< index must be rebuilt
    Time m_refreshed;                                   //!< time of the last refresh
    double m_minThresholdDbm;                           //!< min over PHYs of RxSensitivity - RxGain
    double m_maxRxGain;                                 //!< max over PHYs of RxGain [dB]
    double m_maxZ;                                      //!< highest node z at refresh [m]
    double m_rangeTxPower;                              //!< cache key: transmit power [dBm]
    double m_rangeThreshold;                            //!< cache key: threshold [dBm]
    double m_range;                                     //!< cached range [m]
    uint64_t m_transmissions;                           //!< transmissions sent
    uint64_t m_candidatePairs;                          //!< candidate pairs evaluated
    uint64_t m_signals;                                 //!< signals scheduled
    uint64_t m_interferenceSignals;                     //!< of which as interference only
    uint64_t m_deferredSignals;                         //!< of which deferred
    uint64_t m_caughtUpSignals;                         //!< deferred, delivered later
    uint64_t m_refreshes;                               //!< index refreshes

    /// Fired for every signal scheduled: receiving PHY, PPDU, receive power before RxGain [dBm]
    TracedCallback<Ptr<const HighwayWifiPhy>, Ptr<const WifiPpdu>, double> m_signalTrace;
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_WIFI_CHANNEL_H */
