/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_STACK_CHANNEL_METRICS_PROBE_H
#define INTENT_SHARING_STACK_CHANNEL_METRICS_PROBE_H

#include "channel-metrics.h"

#include "ns3/net-device-container.h"
#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/periodic-road-index.h"
#include "ns3/vector.h"
#include "ns3/wifi-phy-common.h"
#include "ns3/wifi-phy-state.h"
#include "ns3/wifi-ppdu.h"
#include "ns3/wifi-psdu.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace ns3
{

class HighwayWifiPhy;
class MobilityModel;
class Packet;
class PeriodicPropagationLossModel;
class PropagationLossModel;
class WifiPhy;
class WifiTxVector;

/**
 * \ingroup intent-sharing
 * \brief Measures ChannelMetrics on the ns-3 802.11p stack (the highway and the stock radio)
 * from the stack's own traces, so that both are measured as a link abstraction reports itself.
 *
 * - Access delay: WifiMac "MacTx" (handed to the MAC) and WifiPhy "PhyTxPsduBegin" (first bit
 *   on the air; the duration from WifiPhy::CalculateTxDuration, as WifiPhy::Send computes it).
 *   Frames are identified by the packet uid of their MPDU (the same in every trace); an Intent
 *   is an MSCM frame (LLC/SNAP EtherType Protocol) whose mSCMType byte says Intent.
 * - Potential receivers: every other node within ChannelMetrics' MaxDistance of the sender at
 *   PhyTxPsduBegin, distance to the minimum image on the periodic road
 *   (PeriodicPropagationLossModel::MinimumImage), found through a PeriodicRoadIndex that is
 *   refreshed when a node may have moved IndexMargin (at MaxSpeed).
 * - Which signals reached which PHY, at what power (BELOW_SENSITIVITY, and the interference
 *   behind the collision / propagation split): the HighwayWifiChannel "Signal" trace for the
 *   highway radio; for the stock YansWifiChannel, which has no such trace, a pass-through
 *   PropagationLossModel appended to the loss chain records the power YansWifiChannel::Send
 *   computes for every PHY (fading included; the power is returned unchanged and no random
 *   number is drawn), and YansWifiChannel::Receive's sensitivity test is applied to it. The
 *   arrival time is the send time plus the minimum-image distance over the speed of light.
 * - Outcomes per potential receiver: WifiMac "MacRx" (RECEIVED: for these broadcast data
 *   frames exactly the frames of WifiPhyStateHelper "RxOk", without the packet copy RxOk builds
 *   for its sinks); WifiPhy "PhyRxDrop" with TXING, RXING, BUSY_DECODING_PREAMBLE,
 * PREAMBLE_DETECTION_PACKET_SWITCH, RECEPTION_ABORTED_BY_TX, FRAME_CAPTURE_PACKET_SWITCH (and
 * SLEEPING, POWERED_OFF, CHANNEL_SWITCHING) as RECEIVER_BUSY; any other drop reason and
 * WifiPhyStateHelper "RxError" (payload error) as a failure, COLLISION if the other signals at the
 * receiver summed above its noise power at some time during the frame, else PROPAGATION; no signal
 * at the PHY as BELOW_SENSITIVITY. A signal that reached the PHY without any of these traces went
 * the highway channel's interference-only path (below InterferenceOnlyThreshold, where the stock
 *   PHY could never detect it): it is RECEIVER_BUSY if the receiver was transmitting or locked
 *   on a frame (from the frame's arrival to its end: "PhyRxPayloadBegin" minus the preamble and
 *   header, or an L_SIG_FAILURE drop minus the header; from one preamble detection window, 4 us,
 *   earlier, as the stronger frame wins a detection window) when it arrived, as
 * StartReceivePreamble would drop it, else a failure as above.
 * - Busy time: WifiPhyStateHelper "State" intervals in CCA_BUSY, RX or TX.
 *
 * A frame's outcomes are reported once it has ended at every potential receiver (at the next
 * transmission, or at Finish); frames still on the air at Finish are not reported. The noise
 * power is 1.3803e-23 * 290 K * the PHY's channel width * NoiseFigure (ns-3's
 * InterferenceHelper arithmetic).
 */
class StackChannelMetricsProbe : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    StackChannelMetricsProbe();
    ~StackChannelMetricsProbe() override;

    /**
     * \brief Connects to the traces of the devices (all on one HighwayWifiChannel or one
     * YansWifiChannel) and reports to the metrics.
     * \param metrics the metrics (their window and bins as configured)
     * \param devices WifiNetDevices, one per node
     * \param loss the channel's propagation loss (its road length; stock: the recorder is
     * appended to it)
     */
    void Attach(Ptr<ChannelMetrics> metrics,
                const NetDeviceContainer& devices,
                Ptr<PeriodicPropagationLossModel> loss);

    /// \brief Reports the frames that have ended (call after Simulator::Run, before reading
    /// the metrics).
    void Finish();

    /// \return the metrics
    Ptr<ChannelMetrics> GetMetrics() const;

    /// \return true if attached to a HighwayWifiChannel, false for YansWifiChannel
    bool IsHighway() const;

    /**
     * \brief Records one receive power as YansWifiChannel::Send computed it (the loss
     * recorder calls this).
     * \param sender the sender's mobility
     * \param receiver the receiver's mobility
     * \param rxPowerDbm the receive power before RxGain [dBm]
     */
    void RecordStockPower(Ptr<MobilityModel> sender,
                          Ptr<MobilityModel> receiver,
                          double rxPowerDbm);

  protected:
    void DoDispose() override;

  private:
    /// A time interval [start, end) in ns.
    struct Interval
    {
        int64_t start = 0; //!< start [ns]
        int64_t end = 0;   //!< end [ns]
    };

    /// A signal overlapping a frame at its receiver (scratch of Interfered).
    struct Overlap
    {
        int64_t arrival; //!< first bit [ns]
        int64_t end;     //!< last bit [ns]
        double powerW;   //!< receive power after RxGain [W]
    };

    /// What the probe knows of a node.
    struct Node
    {
        uint32_t id = 0;                //!< ns-3 node id
        Ptr<WifiPhy> phy;               //!< its PHY
        Ptr<MobilityModel> mobility;    //!< its mobility
        double rxGainDb = 0.0;          //!< RxGain [dB]
        double rxSensitivityDbm = 0.0;  //!< RxSensitivity [dBm]
        double noiseW = 0.0;            //!< noise power [W]
        std::array<Interval, 8> tx{};   //!< recent transmissions (ring)
        std::array<Interval, 8> lock{}; //!< recent frames locked on (ring)
        uint8_t txNext = 0;             //!< next slot of tx
        uint8_t lockNext = 0;           //!< next slot of lock
    };

    /// What became of a frame at a potential receiver so far.
    enum State : uint8_t
    {
        NONE = 0, //!< no signal at the PHY
        SIGNAL,   //!< a signal reached the PHY, no outcome trace yet
        RECEIVED, //!< RxOk
        BUSY,     //!< dropped for a busy receiver
        FAILED    //!< failed otherwise
    };

    /// A potential receiver of a frame.
    struct Pending
    {
        uint32_t k;      //!< node index
        State state;     //!< what happened so far
        double distance; //!< at send time [m]
        int64_t arrival; //!< first bit at the receiver [ns]
    };

    /// A frame on the air.
    struct Frame
    {
        uint64_t uid = 0;               //!< packet uid
        uint32_t sender = 0;            //!< node index
        bool isIntent = false;          //!< carries an Intent
        int64_t start = 0;              //!< first bit at the sender [ns]
        int64_t duration = 0;           //!< duration [ns]
        Vector position;                //!< sender position at send time
        std::vector<Pending> receivers; //!< potential receivers, by k ascending
        /// Every signal it brought to a PHY: (node index, power after RxGain [W]), by k
        std::vector<std::pair<uint32_t, double>> signals;
        bool sorted = true;     //!< signals came in ascending k
        std::size_t cursor = 0; //!< AddSignal's position in receivers
    };

    void MacTx(uint32_t k, Ptr<const Packet> packet);
    void TxBegin(uint32_t k, WifiConstPsduMap psdus, WifiTxVector txVector, double txPowerW);
    void RxPayloadBegin(uint32_t k, WifiTxVector txVector, Time payload);
    /// \brief Node k was locked on a frame during [start, end) [ns].
    void AddLock(uint32_t k, int64_t start, int64_t end);
    void RxDrop(uint32_t k, Ptr<const Packet> packet, WifiPhyRxfailureReason reason);
    void RxOk(uint32_t k, Ptr<const Packet> packet);
    void RxError(uint32_t k, Ptr<const Packet> packet);
    void StateChange(uint32_t k, Time start, Time duration, WifiPhyState state);
    void HighwaySignal(Ptr<const HighwayWifiPhy> phy, Ptr<const WifiPpdu> ppdu, double rxPowerDbm);

    /// \brief Marks the outcome of a frame at receiver k (the first one wins).
    void SetState(uint32_t k, uint64_t uid, State state);

    /**
     * \brief A signal of the frame being sent reached node k.
     * \param k the receiver
     * \param powerW receive power after RxGain [W]
     */
    void AddSignal(uint32_t k, double powerW);

    /**
     * \param phy a receiving PHY, or null
     * \param mobility its mobility, or null
     * \return its node index (UINT32_MAX if none)
     */
    uint32_t IndexOf(const WifiPhy* phy, const MobilityModel* mobility);

    /// \return the pool index of the active frame uid, or -1
    int64_t FindFrame(uint64_t uid) const;

    /// \return the potential receiver k of frame f, or null
    Pending* FindReceiver(uint32_t f, uint32_t k);

    /// \return the minimum-image distance between a position and node k's position now
    double DistanceTo(const Vector& from, const Ptr<MobilityModel>& mobility) const;

    /// \brief Reports and frees the frames that ended before now (all if all).
    void FinalizeEnded(int64_t now, bool all);

    /// \brief Reports the outcomes of frame f.
    void Report(uint32_t f);

    /// \return true if the signals of other frames at node k summed above its noise during
    /// [a, a + d) (frame f arriving at a)
    bool Interfered(uint32_t k, uint32_t f, int64_t a, int64_t d);

    /// \return true if node k was transmitting or locked on a frame at t
    bool WasBusy(uint32_t k, int64_t t) const;

    /// \brief Rebuilds the bucket index if a node may have moved IndexMargin since.
    void RefreshIndex(int64_t now);

    Ptr<ChannelMetrics> m_metrics;            //!< the metrics
    Ptr<PeriodicPropagationLossModel> m_loss; //!< the loss (road length, recorder)
    Ptr<PropagationLossModel> m_recorder;     //!< stock: the loss recorder
    bool m_highway;                           //!< HighwayWifiChannel (else stock)
    double m_length;                          //!< road period [m]
    double m_maxDistance;                     //!< potential receivers closer than this [m]
    double m_margin;                          //!< index margin [m]
    double m_maxSpeed;                        //!< speed bound [m/s]
    double m_noiseFigure;                     //!< noise figure [dB] (NaN: WifiPhy's default)
    uint16_t m_protocol;                      //!< MSCM EtherType (0: any)
    int64_t m_headerNs;        //!< preamble and PHY header of the last frame sent [ns]
    bool m_lockTracking;       //!< track locks (highway channel with interference-only signals)
    int64_t m_detectionNs;     //!< preamble detection window [ns]
    std::vector<Node> m_nodes; //!< by device order
    std::vector<uint32_t> m_kOfNode; //!< node id -> index (or UINT32_MAX)
    std::unordered_map<const MobilityModel*, uint32_t> m_kOfMobility; //!< mobility -> index
    std::vector<Frame> m_frames;                                      //!< frame pool
    std::vector<uint32_t> m_active;     //!< pool indices of frames on the air
    std::vector<uint32_t> m_free;       //!< free pool indices
    int64_t m_current;                  //!< pool index of the frame being sent
    const WifiPsdu* m_currentPsdu;      //!< the PSDU of the frame being sent
    uint32_t m_scan;                    //!< IndexOf: where to search on
    std::vector<uint32_t> m_recent;     //!< reported frames kept as interference
    double m_lastWidthDb;               //!< stock: width scaling of the sensitivity
    PeriodicRoadIndex m_index;          //!< node indices by x (at refresh)
    std::vector<uint32_t> m_candidates; //!< scratch
    std::vector<Overlap> m_overlap;     //!< scratch
    int64_t m_refreshed;                //!< last index refresh [ns] (-1: never)
    double m_bucketWidth;               //!< bucket width [m]
};

} // namespace ns3

#endif /* INTENT_SHARING_STACK_CHANNEL_METRICS_PROBE_H */
