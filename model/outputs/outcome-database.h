/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_OUTCOME_DATABASE_H
#define INTENT_SHARING_OUTCOME_DATABASE_H

#include "ns3/coordination-record.h"
#include "ns3/mscm-statistics.h"
#include "ns3/shadow-counters.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

struct sqlite3;

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The outcomes of runs in an SQLite database (runs, coordinations, messages, lanes):
 * what campaigns merge and reports read.
 *
 * A run is written in two transactions so that a database never holds half a run: BeginRun
 * replaces whatever the database holds under the run's identifier by one `runs` row with
 * status `running`; CompleteRun writes every other row and sets `complete` in one
 * transaction, FailRun sets `failed`. A run killed in between stays `running`, which readers
 * ignore. The run identifier is a hash of the run's canonical parameters, so rerunning the
 * same configuration, seed and run replaces its rows instead of adding a second copy.
 * Plain C++ on the sqlite3 C API: the program gathers the values from its ns-3 objects.
 */
class OutcomeDatabase
{
  public:
    /// Version of the schema (SQLite's user_version); a database of another version is refused.
    static constexpr int SCHEMA_VERSION = 7;

    /// What the `runs` table says about a run.
    struct Run
    {
        std::string runId;             //!< hash of the parameters (outputs and console excluded)
        std::string configId;          //!< the same without RngSeed and RngRun (seeds pooled)
        std::string scenario;          //!< no-obstacle | obstacle
        double density = 0.0;          //!< vehicles per km per lane
        std::string predictor;         //!< baseline | baseline-ca | intent | intent-v2x
        std::string channel;           //!< ideal | wave
        double dPred = 0.0;            //!< intent window ahead [m]
        std::string benefit;           //!< own-gain | full-incentive
        std::string directions;        //!< overtaking | both
        uint64_t seed = 0;             //!< RngSeed
        uint64_t run = 0;              //!< RngRun
        double duration = 0.0;         //!< measured time after the warm-up [s]
        double warmup = 0.0;           //!< warm-up [s]
        double length = 0.0;           //!< road length [m]
        uint32_t vehicles = 0;         //!< vehicles, obstacle excluded
        double penetration = 1.0;      //!< equipped share of the cars (and of all, by default)
        double truckPenetration = 1.0; //!< equipped share of the trucks
        uint32_t equipped = 0;         //!< vehicles equipped with the MSCM service
        double vehicleHours = 0.0;     //!< vehicles times the measured duration [h]
        std::string ns3Version;        //!< e.g. 3.37
        std::string moduleVersion;     //!< intent-sharing version
        std::string parameters;        //!< every attribute and option, as JSON
        std::string startedAt;         //!< UTC, ISO 8601
        std::string commandLine;       //!< the program's arguments, for the record

        // The 802.11p radio (NULL in the database on the ideal channel: empty text, NaN).
        std::string radio;              //!< highway | stock
        std::string propagation;        //!< two-ray | winner-b1
        double shadowingDb = NAN;       //!< shadowing standard deviation [dB] (0: none)
        double shadowingDistance = NAN; //!< shadowing decorrelation distance [m] (0: per frame)
    };

    /// One row of the `lanes` table: traffic figures of one lane after the warm-up.
    struct Lane
    {
        uint32_t direction = 0;      //!< direction of travel
        uint32_t lane = 0;           //!< lane within the direction (0 is the rightmost)
        double vehicleHours = 0.0;   //!< time vehicles spent in the lane [h]
        double meanSpeed = 0.0;      //!< space-mean speed [km/h]
        double flow = 0.0;           //!< vehicles crossing the seam per hour [veh/h]
        uint64_t laneChangesOut = 0; //!< lane changes leaving the lane
        uint64_t laneChangesIn = 0;  //!< lane changes entering the lane
    };

    /// One row of the `vehicles` table: who is who in a run.
    struct Vehicle
    {
        uint32_t id = 0;           //!< vehicle identifier (the HV and RV of `coordinations`)
        std::string className;     //!< car | truck | obstacle
        bool equipped = false;     //!< carries the MSCM service
        double desiredSpeed = 0.0; //!< its driver's desired speed [km/h]
    };

    /**
     * One row of the `fleet` table: traffic figures of the vehicles of one class that are
     * (or are not) equipped, after the warm-up.
     */
    struct Fleet
    {
        std::string className;     //!< car | truck
        bool equipped = false;     //!< with the MSCM service
        uint32_t vehicles = 0;     //!< vehicles in the group
        double vehicleHours = 0.0; //!< their time on the road [h]
        double meanSpeed = 0.0;    //!< their mean speed [km/h]
        uint64_t laneChanges = 0;  //!< their lane changes
    };

    /**
     * One row of the channel_metrics table (ChannelMetrics::GetRows): a metric of the radio,
     * for a distance bin or band [lower, upper) in metres, a CBR histogram bin [lower, upper)
     * of the busy ratio, or the whole run (lower and upper NaN, written as NULL).
     */
    struct ChannelMetric
    {
        std::string metric; //!< e.g. "pdr", "collision", "cbr_mean", "irt_p95"
        double lower = 0.0; //!< lower edge of the bin or band (NaN: none)
        double upper = 0.0; //!< upper edge of the bin or band (NaN: none)
        uint64_t count = 0; //!< the samples behind the value
        double value = 0.0; //!< the value (ratio, or seconds for delays and times)
    };

    /// Everything CompleteRun writes besides the run's identity.
    struct Results
    {
        /// Coordinations triggered after the warm-up: those that ended, and those still in
        /// progress at the end (written with outcome `in_progress`).
        std::vector<CoordinationRecord> coordinations;
        uint32_t activeAtEnd = 0;      //!< coordinations triggered after the warm-up, still active
        MscmStatistics messages;       //!< message counters of the measured part
        MscmStatistics warmupMessages; //!< message counters of the warm-up (if any)
        std::vector<Lane> lanes;       //!< per-lane traffic
        std::vector<Vehicle> vehicles; //!< every vehicle (obstacles too)
        std::vector<Fleet> fleet;      //!< per class and equipment
        uint64_t laneChanges = 0;      //!< lane changes after the warm-up
        uint64_t checks = 0;           //!< trigger checks (whole run)
        uint64_t predictions = 0;      //!< predictions (whole run)
        uint64_t triggers = 0;         //!< triggers (whole run)
        uint64_t separated = 0;        //!< checks the separation rule skipped (whole run)
        int64_t blocked = -1;          //!< of those, would have fired (-1: not measured)
        double wallSeconds = 0.0;      //!< wall-clock time of the run [s]
        uint64_t simulatedEvents = 0;  //!< ns-3 events executed
        uint64_t overlaps = 0;         //!< vehicle overlaps counted (0 in a valid run)
        std::string radio;             //!< radio of the channel metrics (highway, stock, ...)
        std::vector<ChannelMetric> channelMetrics; //!< channel metrics (empty: none measured)

        /// The shadow predictor's agreement with the run's trigger (whole run).
        struct Shadow
        {
            std::string predictor; //!< its name (empty: no shadow, nothing written)
            ShadowCounters counts; //!< checks by which of the two triggers fired
        };

        Shadow shadow; //!< the shadow predictor's figures
    };

    /**
     * \brief Checks, without changing anything there, that a database can be written at
     * \p path: an existing file must be a database of this schema (or empty) that can be
     * opened for writing, a new one must go into an existing writable directory.
     * \param path the database file
     * \return an empty string if it can, else why not (without the path)
     */
    static std::string CheckPath(const std::string& path);

    /**
     * \brief Opens (or creates) the database and its tables.
     * \param path the database file
     * \throw std::runtime_error if it cannot be opened or has another schema version
     */
    explicit OutcomeDatabase(const std::string& path);
    ~OutcomeDatabase();

    OutcomeDatabase(const OutcomeDatabase&) = delete;
    OutcomeDatabase& operator=(const OutcomeDatabase&) = delete;

    /**
     * \brief Replaces every row of run.runId by one `runs` row with status `running`.
     * \param run the run
     * \throw std::runtime_error on an SQLite error (nothing written then)
     */
    void BeginRun(const Run& run);

    /**
     * \brief Writes the run's coordinations, messages (measured part, and the warm-up's
     * labelled `warmup` if run.warmup > 0) and lanes, its figures and status `complete`, in
     * one transaction.
     * \param run the run (as given to BeginRun)
     * \param results its results
     * \throw std::runtime_error on an SQLite error: nothing of the results is written then,
     * and the run is set `failed` with the error
     */
    void CompleteRun(const Run& run, const Results& results);

    /**
     * \brief Sets status `failed` and the error message of a begun run.
     * \param runId the run
     * \param error what went wrong
     * \param wallSeconds wall-clock time until the failure [s]
     */
    void FailRun(const std::string& runId, const std::string& error, double wallSeconds);

    /// \return the database file
    const std::string& GetPath() const
    {
        return m_path;
    }

    /**
     * \param text any text
     * \return its 64-bit FNV-1a hash as 16 lower-case hexadecimal digits (run identifiers)
     */
    static std::string Hash(const std::string& text);

    /**
     * \param outcome a coordination outcome
     * \return its name in the `coordinations` table: success, negotiation_failed,
     * execution_failed, or in_progress for a coordination still active (negotiating or
     * executing)
     */
    static const char* OutcomeColumn(CoordinationRecord::Outcome outcome);

  private:
    class Statement;

    /// \brief Runs SQL without results. \param sql the statements
    void Exec(const std::string& sql);
    /// \brief Deletes every row of a run in every table. \param runId the run
    void DeleteRun(const std::string& runId);
    /**
     * \brief Writes the rows of the messages, message_ignored and intent_delivery tables.
     * \param runId the run
     * \param phase measured or warmup
     * \param messages the counters of that phase
     */
    void WriteMessages(const std::string& runId, const char* phase, const MscmStatistics& messages);

    sqlite3* m_db = nullptr; //!< the connection
    std::string m_path;      //!< the file
};

} // namespace ns3

#endif /* INTENT_SHARING_OUTCOME_DATABASE_H */
