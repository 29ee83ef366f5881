/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ABSTRACT_WIFI_CHANNEL_H
#define INTENT_SHARING_ABSTRACT_WIFI_CHANNEL_H

#include "abstract-wifi-parameters.h"
#include "medium-busy-intervals.h"
#include "periodic-road-index.h"

#include "ns3/channel.h"
#include "ns3/mac48-address.h"
#include "ns3/nstime.h"
#include "ns3/packet.h"
#include "ns3/propagation-loss-model.h"
#include "ns3/simple-ref-count.h"
#include "ns3/traced-callback.h"
#include "ns3/vector.h"

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace ns3
{

class AbstractWifiNetDevice;
class MobilityModel;
class PeriodicPropagationDelayModel;
class PeriodicPropagationLossModel;
class UniformRandomVariable;

/**
 * \ingroup intent-sharing
 * \brief The medium of the 802.11p link abstraction: decides every reception of every frame from
 * the physics ns-3's YANS PHY applies, with one simulator event per transmission (its end) instead
 * of one per receiver.
 *
 * When a station starts a transmission, the channel finds the stations it can reach through a
 * spatial index of the periodic road and, for each, computes the receive power with the same
 * PeriodicPropagationLossModel as the ns-3 radios (signals below RxSensitivity are not heard) and
 * the arrival time with the same delay model. At each station it then applies, lazily (when the
 * next signal reaches that station, when the station transmits, or when the frame ends), the
 * rules of ns-3.37's PhyEntity and InterferenceHelper (AbstractWifiParameters holds the values,
 * read from a configured ns-3 stack):
 *  - half duplex: a frame reaching a station that transmits is lost (receiver busy); a station
 *    that starts to transmit aborts its reception;
 *  - preamble detection (ThresholdPreambleDetectionModel): a signal reaching a station that is
 *    not locked to a frame opens a detection window; at its end, if it is the strongest signal
 *    that opened one, it is detected when its RSSI >= MinimumRssi and its SNR, with every other
 *    signal on the air at that instant as interference, >= Threshold; the station then locks to
 *    it and every other frame reaching it before the frame ends is lost (receiver busy: no frame
 *    capture, as ns-3 without a FrameCaptureModel);
 *  - the L-SIG and then the payload succeed with the probability the configured ErrorRateModel
 *    gives, with the SINR piecewise constant over each (every overlapping signal above
 *    RxSensitivity counts, whatever its power), as InterferenceHelper computes it; noise is the
 *    thermal noise at the channel width times the noise figure;
 *  - the medium is busy for a station's channel access while the summed power of the signals
 *    there is at or above the CCA threshold of an 802.11 signal of that width (OfdmPhy's scaled
 *    CCA sensitivity), from the end of the detection window on (ns-3 raises CCA busy when the
 *    window closes), and while the station transmits.
 *
 * Signals weaker than the eager threshold (EagerMargin below the lower of the preamble
 * detection and CCA thresholds) are evaluated only when they matter: as interference for a frame
 * or a detection they overlap at a station, for the outcome record, and for the medium where the
 * signals already on the air there, with those still to be evaluated counted at the eager
 * threshold, may reach the CCA threshold with it (ns-3 sums the energy of every signal above
 * RxSensitivity whenever one arrives, so a weak signal can tip a signal just below the CCA
 * threshold: AddTippable). A weak signal alone can neither be detected nor hold the medium busy;
 * what the abstraction leaves out is a medium held busy by weak signals alone, which takes at
 * least four of them overlapping (default 6 dB: each below a quarter of the CCA threshold).
 *
 * Every frame's fate at every station within OutcomeRange is reported through the Outcome trace
 * (received, below sensitivity, receiver busy, propagation, collision: see Outcome), every
 * station's busy periods through the Busy trace.
 */
class AbstractWifiChannel : public Channel
{
  public:
    /**
     * \brief Two-ray ground's received power in watts, in one expression: ns-3's
     * TwoRayGroundPropagationLossModel (Friis to the crossover distance, then d^-4) for a
     * transmitter and a receiver on the road, without its dBm round trip (a logarithm, then a
     * power of ten, per signal). Agrees with DbmToW of the model's dBm to 1e-12 (relative).
     */
    struct TwoRayWatts
    {
        double lambda = 0.0;       //!< wavelength [m] (the model's C / Frequency)
        double systemLoss = 1.0;   //!< the model's SystemLoss
        double minDistance = 0.0;  //!< the model's MinDistance [m]
        double heightAboveZ = 0.0; //!< the model's HeightAboveZ [m]
        double scaleW = 0.0;       //!< DbmToW(TxPower + RxGain) [W]

        /**
         * \param model the two-ray model (its attributes are read)
         * \param txPowerDbm the transmit power [dBm]
         * \param rxGainDb the receive gain [dB]
         * \return the model's parameters
         */
        static TwoRayWatts From(Ptr<const TwoRayGroundPropagationLossModel> model,
                                double txPowerDbm,
                                double rxGainDb);

        /**
         * \param distance as PeriodicPropagationLossModel::GetDeterministicRxPower's [m]
         * \param txZ the transmitter's height [m]
         * \param rxZ the receiver's height [m]
         * \return the received power after the receive gain [W]
         */
        double operator()(double distance, double txZ, double rxZ) const;
    };

    /// The fate of a frame at one station (what the channel metrics count).
    enum Outcome : uint8_t
    {
        RECEIVED = 0,          //!< delivered intact
        BELOW_SENSITIVITY = 1, //!< the signal did not reach the station's PHY
        RECEIVER_BUSY = 2,     //!< the station was transmitting or locked to another frame
        PROPAGATION = 3,       //!< lost without interference above the noise
        COLLISION = 4          //!< lost with interference above the noise during the frame
    };

    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    AbstractWifiChannel();
    ~AbstractWifiChannel() override;

    std::size_t GetNDevices() const override;
    Ptr<NetDevice> GetDevice(std::size_t i) const override;

    /// \param parameters the radio's parameters (from a configured ns-3 stack)
    void SetParameters(const AbstractWifiParameters& parameters);

    /// \return the radio's parameters
    const AbstractWifiParameters& GetParameters() const;

    /// \param loss the propagation loss (the same object the ns-3 radios would use)
    void SetPropagationLossModel(Ptr<PeriodicPropagationLossModel> loss);

    /// \param delay the propagation delay
    void SetPropagationDelayModel(Ptr<PeriodicPropagationDelayModel> delay);

    /**
     * \brief Adds a device.
     * \param device the device
     * \return its station index
     */
    uint32_t Add(Ptr<AbstractWifiNetDevice> device);

    /**
     * \brief A station starts to transmit a frame (its backoff expired).
     * \param station the station index
     * \param packet the payload
     * \param protocol its protocol number
     * \param duration the frame's duration on the air
     */
    void Transmit(uint32_t station, Ptr<const Packet> packet, uint16_t protocol, Time duration);

    /**
     * \param station a station index
     * \return its busy periods, as known now (the future ones included)
     */
    const MediumBusyIntervals& GetBusy(uint32_t station) const;

    /**
     * \param station a station index
     * \return its last reception (end and result), which sets EIFS
     */
    DcfBackoff::LastRx GetLastRx(uint32_t station) const;

    /**
     * \brief Reports every station's busy periods not reported yet through the Busy trace
     * (call at the end of a run, before reading channel metrics).
     */
    void FlushBusy();

    /**
     * \brief Assigns fixed random streams (reception draws and the loss model's).
     * \param stream first stream index
     * \return the number of streams used
     */
    int64_t AssignStreams(int64_t stream);

    /// \return transmissions so far
    uint64_t GetTransmissions() const;

    /// \return (transmission, station) pairs whose power was computed
    uint64_t GetEvaluations() const;

    /// \return frames delivered intact
    uint64_t GetReceptions() const;

    /**
     * \brief The bits of a chunk as ns-3's InterferenceHelper counts them:
     * static_cast<uint64_t>(rate * duration.GetSeconds()), in integers where that is exact.
     * \param rate the data rate [b/s]
     * \param duration the chunk's duration
     * \return the bits
     */
    static uint64_t Bits(uint64_t rate, Time duration);

    /**
     * TracedCallback signature of the Outcome trace.
     * \param sender the sender's node id
     * \param receiver the receiver's node id
     * \param packet the frame's payload
     * \param distance the horizontal distance on the periodic road at the start [m]
     * \param outcome an Outcome
     * \param rxPowerW the receive power after RxGain [W] (0 if not computed; in watts, as
     * WifiPhy's PhyRxBegin: no logarithm per reception for sinks that do not read it)
     */
    typedef void (*OutcomeTracedCallback)(uint32_t sender,
                                          uint32_t receiver,
                                          Ptr<const Packet> packet,
                                          double distance,
                                          uint8_t outcome,
                                          double rxPowerW);

    /**
     * TracedCallback signature of the Busy trace.
     * \param node the station's node id
     * \param start start of a busy period
     * \param end its end
     */
    typedef void (*BusyTracedCallback)(uint32_t node, Time start, Time end);

  protected:
    void DoDispose() override;

  private:
    /// What happened, or happens, to a frame at one station.
    enum Fate : uint8_t
    {
        FATE_PENDING,    //!< in (or past, unresolved) its preamble detection window
        FATE_LOCKED,     //!< detected: the station is receiving it
        FATE_BUSY,       //!< lost: the station was transmitting or locked to another frame
        FATE_UNDETECTED, //!< too weak to be detected at all
        FATE_FAILED,     //!< lost: detection, L-SIG or payload failed
        FATE_RECEIVED,   //!< delivered intact
        FATE_BELOW       //!< below RxSensitivity (kept only for the outcome record)
    };

    /// A frame at one station.
    struct Reception
    {
        uint32_t station; //!< the receiving station
        Fate fate;        //!< its fate there
        double powerW;    //!< receive power after RxGain [W]
        Time arrival;     //!< first bit at the station
        double distance;  //!< horizontal distance at the start [m]
    };

    /// What the channel knows of one transmission at one station (Transmission::slots).
    struct Slot
    {
        uint64_t serial; //!< the transmission's serial if the slot is valid for it
        int64_t entry;   //!< the station's entry in rx, or SLOT_LAZY
        double powerW;   //!< SLOT_LAZY: the power computed for PowerAt [W]
        Time arrival;    //!< SLOT_LAZY with a power above 0: when the signal reaches the station
    };

    /// Slot::entry of a station without an entry whose power is known (Slot::powerW).
    static constexpr int64_t SLOT_LAZY = -2;

    /// One transmission and its signal at every station it reaches.
    struct Transmission : public SimpleRefCount<Transmission>
    {
        uint64_t serial;           //!< order of transmissions
        uint32_t sender;           //!< sending station
        Vector position;           //!< sender's position at the start
        Time start;                //!< first bit at the sender
        Time duration;             //!< on the air
        Ptr<const Packet> packet;  //!< the payload
        uint16_t protocol;         //!< its protocol number
        std::vector<Reception> rx; //!< by station, ascending
        double x = 0.0;            //!< the sender's x on the road at the start (wrapped) [m]
        /// By station index: its entry in rx, or the power of a weak signal computed later
        /// (valid where the slot's serial is this transmission's: buffers are reused unfilled)
        std::vector<Slot> slots;
        bool overlapped = false; //!< another transmission overlaps it in time and space
        bool ended = false;      //!< its end was processed
        /// The transmissions that overlap it in time and space (those `overlapped` was set
        /// for), by start: what CollectInterference visits instead of every recent one. Cleared
        /// when it leaves the recent list (which breaks the cycles of these pointers).
        std::vector<Ptr<Transmission>> overlaps;
    };

    /// A frame in a station's preamble detection.
    struct Pending
    {
        Ptr<Transmission> tx; //!< the transmission
        uint32_t entry;       //!< the station's entry in tx->rx
    };

    /// What the channel keeps of each station.
    struct Station
    {
        Ptr<AbstractWifiNetDevice> device; //!< its device
        Ptr<MobilityModel> mobility;       //!< its mobility
        uint32_t node = 0;                 //!< its node id
        Mac48Address address;              //!< its MAC address
        Time txStart = Time(-1);           //!< start of its last transmission
        Time txEnd;                        //!< end of its last transmission
        std::vector<Pending> pending;      //!< open detections, by arrival
        Ptr<Transmission> lock;            //!< the frame it is locked to, or null
        uint32_t lockEntry = 0;            //!< the station's entry in lock->rx
        int8_t header = -1;                //!< L-SIG of the locked frame: -1 unknown, 0/1
        MediumBusyIntervals busy;          //!< busy periods for channel access
        DcfBackoff::LastRx lastRx;         //!< last reception (EIFS)
        bool changed = false;              //!< scratch: busy or last reception changed
    };

    /// A piece of interference at a station: [start, end) with a power.
    struct Piece
    {
        Time start;    //!< start
        Time end;      //!< end
        double powerW; //!< power [W]
    };

    /// \brief Processes the end of a transmission: every station's fate of it.
    void EndTransmission(Ptr<Transmission> tx);

    /**
     * \brief A frame reaches a station.
     * \param tx the transmission
     * \param entry the station's entry in tx->rx
     */
    void Arrive(const Ptr<Transmission>& tx, uint32_t entry);

    /**
     * \brief Decides the detection windows of a station that closed at or before a time.
     * \param st the station
     * \param upTo the time
     */
    void ResolvePending(Station& st, Time upTo);

    /**
     * \brief Decides the L-SIG of the frame a station is locked to.
     * \param st the station
     */
    void ResolveHeader(Station& st);

    /**
     * \brief Decides the payload of the frame a station is locked to, delivers it if intact and
     * unlocks the station.
     * \param st the station
     */
    void FinishLock(Station& st);

    /**
     * \brief Adds to m_candidates (kept ascending) the stations beyond a new transmission's
     * reach where its signal, though weaker than the eager threshold, may tip the medium busy:
     * those where the overlapping transmissions' signals with an entry there, plus the eager
     * threshold for each overlapping one without and for the new one, reach the CCA threshold.
     * \param tx the new transmission (m_candidates: the stations within its reach)
     */
    void AddTippable(const Transmission& tx);

    /**
     * \brief The station starts to transmit: its detections and reception are lost.
     * \param st the station
     * \param now the time
     * \param duration the transmission's duration
     */
    void StartOwnTransmission(Station& st, Time now, Time duration);

    /**
     * \brief The power of a transmission at a station (computed and remembered if it was below
     * the eager threshold), 0 if below RxSensitivity.
     * \param tx the transmission
     * \param station the station
     * \param entry the station's entry in tx.rx (FindEntry), or -1
     * \param arrival set, where the power is above 0, to when the signal reaches the station
     * (computed with the power, from the station's position then, and remembered with it)
     * \return the power after RxGain [W]
     */
    double PowerAt(Transmission& tx, uint32_t station, int64_t entry, Time& arrival);

    /**
     * \param tx a transmission
     * \param station a station
     * \return true if the station is beyond the reach of any signal of the transmission above
     * RxSensitivity (by its position at the last index refresh, with the index margin)
     */
    bool OutOfReach(const Transmission& tx, uint32_t station) const;

    /**
     * \param tx a transmission
     * \param station a station
     * \return its entry in tx.rx, or -1
     */
    static int64_t FindEntry(const Transmission& tx, uint32_t station);

    /**
     * \brief Collects the other signals overlapping [from, to) at a station.
     * \param tx the frame of interest (excluded)
     * \param station the station
     * \param from start
     * \param to end
     * \param[out] pieces the signals (clipped to [from, to))
     */
    void CollectInterference(const Transmission& tx,
                             uint32_t station,
                             Time from,
                             Time to,
                             std::vector<Piece>& pieces);

    /**
     * \brief The success probability of a section of a frame under piecewise interference.
     * \param signalW the frame's power [W]
     * \param from section start
     * \param to section end
     * \param pieces the interference
     * \param mode the section's mode
     * \param header whether it is the L-SIG (else the payload)
     * \return the probability
     */
    double SuccessRate(double signalW,
                       Time from,
                       Time to,
                       const std::vector<Piece>& pieces,
                       WifiMode mode,
                       bool header) const;

    /**
     * \brief The success rate of one chunk of constant SINR (ErrorRateModel::GetChunkSuccessRate),
     * without the call where the model gives exactly 1 (at and above the SNR it first does).
     * \param mode the mode
     * \param snr the SINR (linear)
     * \param nbits the chunk's bits
     * \param header L-SIG (else payload)
     * \return the probability
     */
    double ChunkSuccessRate(WifiMode mode, double snr, uint64_t nbits, bool header) const;

    /**
     * \brief The receive power of a transmission at a station.
     * \param sender the sender
     * \param senderPosition its position
     * \param st the station
     * \param position its position
     * \param distance their distance on the periodic road [m]
     * \return the power after RxGain [dBm]
     */
    double RxPowerDbm(const Station& sender,
                      const Vector& senderPosition,
                      const Station& st,
                      const Vector& position,
                      double distance) const;

    /**
     * \brief RxPowerDbm in watts (deterministic two-ray ground: TwoRayWatts, unless
     * TwoRayInWatts is false), and whether it is below RxSensitivity.
     * \param sender the transmitting station
     * \param senderPosition its position
     * \param st the receiving station
     * \param position its position
     * \param distance the distance RxPowerDbm takes [m]
     * \param below set to true if the power is below RxSensitivity
     * \return the power [W]
     */
    double RxPowerW(const Station& sender,
                    const Vector& senderPosition,
                    const Station& st,
                    const Vector& position,
                    double distance,
                    bool& below) const;

    /**
     * \param pieces interference pieces
     * \param at a time
     * \return their summed power at that time [W]
     */
    static double PowerOfPieces(const std::vector<Piece>& pieces, Time at);

    /**
     * \brief Adds busy time to a station, reporting old busy periods.
     * \param st the station
     * \param start start
     * \param end end
     */
    void AddBusy(Station& st, Time start, Time end);

    /// \brief Rebuilds the spatial index if a station may have moved beyond its margin.
    void RefreshIfStale();

    /// \brief Drops the transmissions no frame can still overlap.
    void Prune();

    AbstractWifiParameters m_p;                  //!< radio parameters
    Ptr<PeriodicPropagationLossModel> m_loss;    //!< loss
    Ptr<PeriodicPropagationDelayModel> m_delay;  //!< delay
    Ptr<UniformRandomVariable> m_random;         //!< reception draws
    std::vector<Station> m_stations;             //!< stations by index
    std::deque<Ptr<Transmission>> m_recent;      //!< transmissions that may overlap
    std::vector<std::vector<Slot>> m_slotPool;   //!< slot buffers of pruned transmissions
    uint64_t m_serial;                           //!< next transmission serial
    PeriodicRoadIndex m_index;                   //!< stations by x at refresh
    std::vector<uint32_t> m_candidates;          //!< scratch
    std::vector<uint64_t> m_mark;                //!< scratch of AddTippable: serial + 1 per station
    std::vector<double> m_tipW;                  //!< scratch of AddTippable: power per station [W]
    std::vector<uint32_t> m_tipEntries;          //!< scratch of AddTippable: entries per station
    std::vector<uint32_t> m_tipped;              //!< scratch of AddTippable: stations touched
    std::vector<Piece> m_pieces;                 //!< scratch
    mutable std::vector<Time> m_cuts;            //!< scratch of SuccessRate
    mutable std::array<uint64_t, 2> m_rates{};   //!< payload and L-SIG data rates [b/s]
    mutable std::array<WifiMode, 2> m_rateModes; //!< the modes m_rates were asked of
    mutable std::array<bool, 2> m_rateKnown{};   //!< m_rates[k] is m_rateModes[k]'s
    /// per header flag, by bits: lowest SNR at which the error model gives exactly 1 (NaN:
    /// not yet searched)
    mutable std::array<std::vector<double>, 2> m_certain;
    std::vector<uint32_t> m_changed; //!< scratch: stations to notify
    Time m_refreshed;                //!< last index refresh
    bool m_stale;                    //!< index must be rebuilt
    double m_bucketWidth;            //!< bucket width [m]
    double m_margin;                 //!< index margin [m]
    double m_maxSpeed;               //!< speed bound [m/s]
    double m_eagerMarginDb;          //!< eager threshold below min(PD, CCA)
    double m_fadingMargin;           //!< extra reach with random loss [dB]
    double m_outcomeRange;           //!< outcomes reported up to [m]
    double m_maxZ;                   //!< highest z at refresh [m]
    double m_eagerRange;             //!< cached eager reach [m]
    bool m_fadingIsPerFrame;         //!< the random part is shadowing drawn anew per signal
    bool m_twoRayInWatts;            //!< attribute TwoRayInWatts
    bool m_useTwoRayWatts;           //!< the loss is two-ray ground alone and TwoRayInWatts
    TwoRayWatts m_twoRay;            //!< its parameters
    double m_sensitivityW;           //!< RxSensitivity [W]
    double m_sensitivityRange;       //!< cached reach above sensitivity [m]
    double m_eagerW;                 //!< the eager threshold [W]
    Time m_maxDelay;                 //!< delay across the sensitivity range
    Time m_busyHorizon;              //!< busy periods kept this long
    uint64_t m_transmissions;        //!< counter
    uint64_t m_evaluations;          //!< counter
    uint64_t m_receptions;           //!< counter
    TracedCallback<uint32_t, uint32_t, Ptr<const Packet>, double, uint8_t, double>
        m_outcomeTrace;                               //!< Outcome
    TracedCallback<uint32_t, Time, Time> m_busyTrace; //!< Busy
};

} // namespace ns3

#endif /* INTENT_SHARING_ABSTRACT_WIFI_CHANNEL_H */
