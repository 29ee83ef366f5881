/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_CHANNEL_METRICS_H
#define INTENT_SHARING_CHANNEL_METRICS_H

#include "log-histogram.h"
#include "outcome-database.h"

#include "ns3/nstime.h"
#include "ns3/object.h"

#include <array>
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Channel metrics measured the same way for every radio: packet delivery ratio and loss
 * causes by distance, channel busy ratio per vehicle, inter-reception time of Intents per
 * sender-receiver pair, MAC access delay.
 *
 * Plain accumulators: a radio (or its probe, StackChannelMetricsProbe for the ns-3 stack)
 * reports what happened through the Notify methods, with explicit times, so that a test can
 * drive it without a simulator. Node ids are ns-3 node ids.
 *
 * Window (SetWindow): only frames sent (first bit on the air) in [start, end) count, for the
 * outcomes, the inter-reception times and the access delay; busy time is clipped to it.
 *
 * Outcomes: one NotifyOutcome per potential receiver of a frame, i.e. every other node within
 * MaxDistance of the sender when it starts sending, binned by that distance in BinWidth bins.
 * The causes are defined the same for every radio:
 * - RECEIVED: delivered to the MAC intact;
 * - BELOW_SENSITIVITY: the signal never reached the receiver's PHY (below RxSensitivity);
 * - RECEIVER_BUSY: dropped because the receiver was transmitting or was already locked on
 *   (decoding) another frame;
 * - COLLISION: failed otherwise (preamble not detected, header or payload error) while the
 *   summed power of the other signals overlapping it at the receiver exceeded the receiver's
 *   noise power (thermal noise on its channel width times the noise figure) at some time
 *   during the frame (the SINR would have been more than 3 dB better without them);
 * - PROPAGATION: failed otherwise, without such interference.
 *
 * Channel busy ratio: NotifyBusy intervals (TX, RX or CCA busy), merged per node, clipped to
 * the window, divided by the window's length; one value per node 0 .. GetNodeCount() - 1
 * (nodes that were never busy count with 0).
 *
 * Inter-reception time: for each (sender, receiver) pair, the time between the send times of
 * successive RECEIVED Intents (all frames with IrtOfAllFrames), counted when the later one is in
 * the window, in the distance band of the later one. Send times rather than reception times:
 * they differ by the propagation delay and frame duration only, < 1 ms. The first reception of
 * a pair gives no sample, nor does the time after the last one.
 *
 * Access delay: first bit on the air minus the time the frame was handed to the MAC queue
 * (NotifyEnqueue), for frames sent in the window. Per node the queue is taken as FIFO: at
 * NotifyTxStart, frames of that node enqueued before the one sent and not sent were dropped.
 *
 * Percentiles of the inter-reception time and the access delay come from a LogHistogram
 * (relative resolution HistogramResolution; nearest rank, error <= half the resolution); the
 * busy ratio percentiles are exact (nearest rank over the per-node values).
 */
class ChannelMetrics : public Object
{
  public:
    /// What became of a frame at one potential receiver (see the class documentation).
    enum class RxOutcome
    {
        RECEIVED,
        BELOW_SENSITIVITY,
        RECEIVER_BUSY,
        PROPAGATION,
        COLLISION
    };

    /// Number of RxOutcome values.
    static constexpr std::size_t OUTCOME_COUNT = 5;

    /**
     * \param outcome an outcome
     * \return its name in the database: received, below_sensitivity, receiver_busy,
     * propagation, collision
     */
    static const char* OutcomeName(RxOutcome outcome);

    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    ChannelMetrics();
    ~ChannelMetrics() override;

    /**
     * \brief Only frames sent in [start, end) count; busy time is clipped to it.
     * \param start start of the measured part
     * \param end its end
     */
    void SetWindow(Time start, Time end);

    /// \param n the nodes 0 .. n-1 whose busy ratio is reported (at least those notified)
    void SetNodeCount(uint32_t n);

    /**
     * \brief Mixed fleets: the busy ratio is reported over these nodes only (the ones with a
     * radio), not over 0 .. n-1.
     * \param nodes node identifiers (empty: 0 .. n-1, as SetNodeCount and the notifications
     * say)
     */
    void SetStations(const std::vector<uint32_t>& nodes);

    /// \return the nodes the busy ratio is reported over (SetStations, else GetNodeCount)
    uint32_t GetStationCount() const;

    /**
     * \brief A frame was handed to the MAC queue.
     * \param node the sending node
     * \param frameId the frame
     * \param t the time
     */
    void NotifyEnqueue(uint32_t node, uint64_t frameId, Time t);

    /**
     * \brief A frame's first bit went on the air.
     * \param node the sender
     * \param frameId the frame
     * \param isIntent whether it carries an MSCM Intent
     * \param t the time (access delay = t - enqueue)
     * \param duration its duration on the air
     */
    void NotifyTxStart(uint32_t node, uint64_t frameId, bool isIntent, Time t, Time duration);

    /**
     * \brief What became of a frame at one potential receiver: one call per node within
     * MaxDistance of the sender at send time.
     * \param sender the sender
     * \param receiver the receiver
     * \param frameId the frame
     * \param isIntent whether it carries an MSCM Intent
     * \param distance sender-receiver distance at send time [m]
     * \param outcome the outcome
     * \param t the frame's send time (its first bit on the air at the sender)
     */
    void NotifyOutcome(uint32_t sender,
                       uint32_t receiver,
                       uint64_t frameId,
                       bool isIntent,
                       double distance,
                       RxOutcome outcome,
                       Time t);

    /**
     * \brief An interval in which the node's medium was busy (TX, RX or CCA busy).
     * \param node the node
     * \param start start of the interval
     * \param end its end
     */
    void NotifyBusy(uint32_t node, Time start, Time end);

    /// \return the number of distance bins (ceil(MaxDistance / BinWidth))
    uint32_t GetBinCount() const;

    /// \return the distance bin width [m]
    double GetBinWidth() const;

    /// \return the maximum distance of a potential receiver [m]
    double GetMaxDistance() const;

    /**
     * \param bin a distance bin
     * \return the potential receptions in it
     */
    uint64_t GetPotential(uint32_t bin) const;

    /**
     * \param bin a distance bin
     * \param outcome an outcome
     * \return the potential receptions in it with that outcome
     */
    uint64_t GetCount(uint32_t bin, RxOutcome outcome) const;

    /**
     * \param bin a distance bin
     * \return the packet delivery ratio in it (NaN without potential receptions)
     */
    double GetPdr(uint32_t bin) const;

    /**
     * \param distance a distance [m]
     * \return the PDR of the bin holding it (NaN if none)
     */
    double GetPdrAt(double distance) const;

    /// \return frames sent in the window (Intents and the rest)
    uint64_t GetFramesSent() const;

    /// \return Intents sent in the window
    uint64_t GetIntentsSent() const;

    /// \return the number of nodes with a busy ratio
    uint32_t GetNodeCount() const;

    /**
     * \param node a node
     * \return its busy time in the window over the window's length
     */
    double GetBusyRatio(uint32_t node) const;

    /// \return the mean busy ratio over the nodes
    double GetBusyRatioMean() const;

    /**
     * \param q quantile in [0, 1]
     * \return the nearest-rank percentile of the per-node busy ratios
     */
    double GetBusyRatioPercentile(double q) const;

    /// \return the busy ratio histogram: nodes per bin [k / n, (k + 1) / n), n = CbrBins
    /// (a ratio of 1 in the last bin)
    std::vector<uint64_t> GetBusyRatioHistogram() const;

    /// \return the distance bands of the inter-reception time: [edge k, edge k+1) [m]
    const std::vector<double>& GetIrtBandEdges() const;

    /**
     * \param band a band
     * \return its inter-reception times
     */
    const LogHistogram& GetIrt(uint32_t band) const;

    /// \return the access delays
    const LogHistogram& GetAccessDelay() const;

    /// \return every metric as rows of the channel_metrics table (see the manual)
    std::vector<OutcomeDatabase::ChannelMetric> GetRows() const;

    /**
     * \brief Prints the summary block: PDR at 100, 300, 500 m, busy ratio, access delay,
     * inter-reception time p95 per band, losses by cause.
     * \param os the stream
     * \param radio the radio's name
     */
    void PrintSummary(std::ostream& os, const std::string& radio) const;

  private:
    /// \return the busy ratio of every reported node (SetStations), in node order
    std::vector<double> ReportedBusyRatios() const;

    /// \return the window length [s] (0 if not set)
    double WindowSeconds() const;

    /// \return true if a frame sent at t counts
    bool InWindow(Time t) const;

    /// \brief Sizes the accumulators from the attributes (on first use).
    void Prepare();

    /// \param node grows the per-node vectors to hold node
    void GrowNodes(uint32_t node);

    /**
     * \brief The last reception time of a pair, inserted with a value if the pair is new.
     * \param sender the sender
     * \param receiver the receiver (< 2^32 - 1)
     * \param now the value a new pair gets [ns]
     * \param inserted set to true if the pair was new
     * \return its slot's value
     */
    int64_t& LastReception(uint32_t sender, uint32_t receiver, int64_t now, bool& inserted);

    /// One sender's receivers and their last reception times [ns]: open addressing with linear
    /// probing, at most half full (the receivers of one frame, reported one after the other,
    /// find their times in one small table instead of one cache miss each in a table of all
    /// pairs; no allocation per new pair).
    struct ReceiverTable
    {
        std::vector<std::pair<uint32_t, int64_t>> slots; //!< (receiver + 1, time); 0: empty
        uint32_t n = 0;                                  //!< receivers held
    };

    double m_binWidth;                 //!< distance bin [m]
    double m_maxDistance;              //!< largest distance of a potential receiver [m]
    std::string m_irtBands;            //!< band edges as text
    uint32_t m_cbrBins;                //!< busy ratio histogram bins
    double m_resolution;               //!< relative resolution of the histograms
    bool m_irtOfAllFrames;             //!< inter-reception time of every frame, not only Intents
    bool m_prepared;                   //!< accumulators sized
    Time m_start;                      //!< window start
    Time m_end;                        //!< window end
    uint32_t m_nodes;                  //!< nodes with a busy ratio
    std::vector<uint32_t> m_stations;  //!< nodes reported (empty: 0 .. m_nodes-1)
    std::vector<uint64_t> m_potential; //!< per bin
    std::vector<std::array<uint64_t, OUTCOME_COUNT>> m_outcomes;   //!< per bin and outcome
    std::vector<int64_t> m_busy;                                   //!< per node: busy [ns]
    std::vector<int64_t> m_busyUntil;                              //!< per node: merged end [ns]
    std::vector<std::deque<std::pair<uint64_t, int64_t>>> m_queue; //!< per node: enqueued
    std::vector<ReceiverTable> m_lastReception; //!< by sender: last send time per receiver
    std::vector<double> m_bandEdges;            //!< IRT band edges [m]
    std::vector<LogHistogram> m_irt;            //!< per band
    LogHistogram m_accessDelay;                 //!< access delays [s]
    uint64_t m_framesSent;                      //!< frames sent in the window
    uint64_t m_intentsSent;                     //!< Intents sent in the window
};

} // namespace ns3

#endif /* INTENT_SHARING_CHANNEL_METRICS_H */
