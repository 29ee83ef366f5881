/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "outcome-database.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sqlite3.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace ns3
{

namespace
{

/// The tables; documented in the manual ("Outputs: the outcome database").
const char* const g_schema = R"SQL(
CREATE TABLE IF NOT EXISTS runs (
    run_id TEXT PRIMARY KEY,
    config_id TEXT NOT NULL,
    scenario TEXT NOT NULL,
    density REAL NOT NULL,
    predictor TEXT NOT NULL,
    channel TEXT NOT NULL,
    radio TEXT,
    propagation TEXT,
    shadowing_db REAL,
    shadowing_distance_m REAL,
    d_pred REAL NOT NULL,
    benefit TEXT NOT NULL,
    directions TEXT NOT NULL,
    seed INTEGER NOT NULL,
    run INTEGER NOT NULL,
    duration_s REAL NOT NULL,
    warmup_s REAL NOT NULL,
    length_m REAL NOT NULL,
    vehicles INTEGER NOT NULL,
    vehicle_hours REAL NOT NULL,
    penetration REAL NOT NULL,
    truck_penetration REAL NOT NULL,
    equipped INTEGER NOT NULL,
    lane_changes INTEGER,
    lane_changes_per_veh_h REAL,
    coordinations_active_at_end INTEGER,
    trigger_checks INTEGER,
    predictions INTEGER,
    triggers INTEGER,
    checks_separated INTEGER,
    triggers_blocked INTEGER,
    events INTEGER,
    overlaps INTEGER,
    ns3_version TEXT NOT NULL,
    module_version TEXT NOT NULL,
    parameters TEXT NOT NULL,
    command_line TEXT NOT NULL,
    started_at TEXT NOT NULL,
    wall_s REAL,
    status TEXT NOT NULL CHECK (status IN ('running', 'complete', 'failed')),
    error TEXT
);
CREATE TABLE IF NOT EXISTS coordinations (
    run_id TEXT NOT NULL,
    coordination_id INTEGER NOT NULL,
    hv INTEGER NOT NULL,
    rv INTEGER NOT NULL,
    direction INTEGER NOT NULL,
    from_lane INTEGER NOT NULL,
    target_lane INTEGER NOT NULL,
    trigger_time_s REAL NOT NULL,
    trigger_x_m REAL NOT NULL,
    intended_lc_time_s REAL NOT NULL,
    completion_time_s REAL NOT NULL,
    timeout_time_s REAL NOT NULL,
    actual_lc_time_s REAL,
    end_time_s REAL,
    outcome TEXT NOT NULL
        CHECK (outcome IN ('success', 'negotiation_failed', 'execution_failed', 'in_progress')),
    reason TEXT NOT NULL,
    requests_sent INTEGER NOT NULL,
    responses_received INTEGER NOT NULL,
    confirmations_sent INTEGER NOT NULL,
    response_time_s REAL,
    PRIMARY KEY (run_id, coordination_id)
);
CREATE TABLE IF NOT EXISTS messages (
    run_id TEXT NOT NULL,
    phase TEXT NOT NULL CHECK (phase IN ('measured', 'warmup')),
    type TEXT NOT NULL,
    sent INTEGER NOT NULL,
    received INTEGER NOT NULL,
    bytes_sent INTEGER NOT NULL,
    bytes_received INTEGER NOT NULL,
    malformed INTEGER,
    PRIMARY KEY (run_id, phase, type)
);
CREATE TABLE IF NOT EXISTS message_ignored (
    run_id TEXT NOT NULL,
    phase TEXT NOT NULL CHECK (phase IN ('measured', 'warmup')),
    reason TEXT NOT NULL,
    count INTEGER NOT NULL,
    PRIMARY KEY (run_id, phase, reason)
);
CREATE TABLE IF NOT EXISTS intent_delivery (
    run_id TEXT NOT NULL,
    phase TEXT NOT NULL CHECK (phase IN ('measured', 'warmup')),
    bin INTEGER NOT NULL,
    from_m REAL NOT NULL,
    to_m REAL NOT NULL,
    in_range INTEGER NOT NULL,
    delivered INTEGER NOT NULL,
    PRIMARY KEY (run_id, phase, bin)
);
CREATE TABLE IF NOT EXISTS lanes (
    run_id TEXT NOT NULL,
    direction INTEGER NOT NULL,
    lane INTEGER NOT NULL,
    vehicle_hours REAL NOT NULL,
    mean_speed_kmh REAL NOT NULL,
    flow_veh_h REAL NOT NULL,
    lane_changes_out INTEGER NOT NULL,
    lane_changes_in INTEGER NOT NULL,
    lane_changes_per_veh_h REAL,
    PRIMARY KEY (run_id, direction, lane)
);
CREATE TABLE IF NOT EXISTS latency (
    run_id TEXT NOT NULL,
    phase TEXT NOT NULL CHECK (phase IN ('measured', 'warmup')),
    metric TEXT NOT NULL,
    lower REAL,
    upper REAL,
    count INTEGER NOT NULL,
    value REAL
);
CREATE INDEX IF NOT EXISTS latency_run ON latency (run_id, metric);
CREATE TABLE IF NOT EXISTS vehicles (
    run_id TEXT NOT NULL,
    vehicle INTEGER NOT NULL,
    class TEXT NOT NULL CHECK (class IN ('car', 'truck', 'obstacle')),
    equipped INTEGER NOT NULL,
    desired_speed_kmh REAL NOT NULL,
    PRIMARY KEY (run_id, vehicle)
);
CREATE TABLE IF NOT EXISTS fleet (
    run_id TEXT NOT NULL,
    class TEXT NOT NULL CHECK (class IN ('car', 'truck')),
    equipped INTEGER NOT NULL,
    vehicles INTEGER NOT NULL,
    vehicle_hours REAL NOT NULL,
    mean_speed_kmh REAL,
    lane_changes INTEGER NOT NULL,
    lane_changes_per_veh_h REAL,
    PRIMARY KEY (run_id, class, equipped)
);
CREATE TABLE IF NOT EXISTS channel_metrics (
    run_id TEXT NOT NULL,
    radio TEXT NOT NULL,
    metric TEXT NOT NULL,
    lower REAL,
    upper REAL,
    count INTEGER NOT NULL,
    value REAL
);
CREATE INDEX IF NOT EXISTS channel_metrics_run ON channel_metrics (run_id, metric);
CREATE TABLE IF NOT EXISTS shadow_checks (
    run_id TEXT NOT NULL PRIMARY KEY,
    predictor TEXT NOT NULL,
    both_fired INTEGER NOT NULL,
    run_only INTEGER NOT NULL,
    shadow_only INTEGER NOT NULL,
    neither INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS shadow_decisions (
    run_id TEXT NOT NULL,
    coordination_id INTEGER NOT NULL,
    agreement TEXT NOT NULL
        CHECK (agreement IN ('same', 'earlier', 'later', 'other', 'not-fired')),
    intended_lc_time_s REAL,
    PRIMARY KEY (run_id, coordination_id)
);
)SQL";

/// Every table holding rows of a run (all keyed by run_id).
const char* const g_tables[] = {"coordinations",
                                "messages",
                                "message_ignored",
                                "intent_delivery",
                                "lanes",
                                "latency",
                                "vehicles",
                                "fleet",
                                "channel_metrics",
                                "shadow_checks",
                                "shadow_decisions",
                                "runs"};

/// How long a connection waits for another's lock before SQLITE_BUSY [ms]: runs sharing one
/// database wait for each other's transactions (a run's last one writes all its rows).
constexpr int BUSY_TIMEOUT_MS = 600000;

/// \return the schema version of an open database, or -1 with \p error set
int
ReadVersion(sqlite3* db, std::string& error, bool& hasRuns, bool& hasOtherTables)
{
    hasRuns = false;
    hasOtherTables = false;
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db,
                           "SELECT name FROM sqlite_master WHERE type = 'table'",
                           -1,
                           &st,
                           nullptr) != SQLITE_OK)
    {
        error = sqlite3_errmsg(db);
        return -1;
    }
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW)
    {
        const char* name = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
        bool ours = false;
        for (const char* t : g_tables)
        {
            ours = ours || std::strcmp(name, t) == 0;
        }
        hasRuns = hasRuns || std::strcmp(name, "runs") == 0;
        hasOtherTables = hasOtherTables || !ours;
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
    {
        error = sqlite3_errmsg(db);
        return -1;
    }
    if (sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &st, nullptr) != SQLITE_OK)
    {
        error = sqlite3_errmsg(db);
        return -1;
    }
    int version = -1;
    if (sqlite3_step(st) == SQLITE_ROW)
    {
        version = sqlite3_column_int(st, 0);
    }
    sqlite3_finalize(st);
    return version;
}

/// \return an empty string if \p version and the tables make an outcome database (or an
/// empty one), else why not
std::string
CheckVersion(int version, bool hasRuns, bool hasOtherTables)
{
    if (version == 0 && !hasRuns && !hasOtherTables)
    {
        return ""; // empty: the tables get created
    }
    if (version != OutcomeDatabase::SCHEMA_VERSION || !hasRuns)
    {
        return "not an intent-sharing outcome database of schema version " +
               std::to_string(OutcomeDatabase::SCHEMA_VERSION) + " (user_version " +
               std::to_string(version) + (hasRuns ? "" : ", no runs table") + ")";
    }
    return "";
}

/// \return the directory part of a path ("." if none)
std::string
DirectoryOf(const std::string& path)
{
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos)
    {
        return ".";
    }
    return slash == 0 ? "/" : path.substr(0, slash);
}

} // namespace

/// A prepared statement that finalizes itself; errors throw with SQLite's message.
class OutcomeDatabase::Statement
{
  public:
    Statement(sqlite3* db, const char* sql)
        : m_db(db)
    {
        if (sqlite3_prepare_v2(db, sql, -1, &m_st, nullptr) != SQLITE_OK)
        {
            throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(db));
        }
    }

    ~Statement()
    {
        sqlite3_finalize(m_st);
    }

    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& Bind(int i, const std::string& v)
    {
        return Check(sqlite3_bind_text(m_st, i, v.c_str(), -1, SQLITE_TRANSIENT));
    }

    Statement& Bind(int i, const char* v)
    {
        return Check(sqlite3_bind_text(m_st, i, v, -1, SQLITE_TRANSIENT));
    }

    /// A NaN is stored as NULL (no value).
    Statement& Bind(int i, double v)
    {
        return Check(std::isnan(v) ? sqlite3_bind_null(m_st, i) : sqlite3_bind_double(m_st, i, v));
    }

    Statement& Bind(int i, uint64_t v)
    {
        return Check(sqlite3_bind_int64(m_st, i, static_cast<sqlite3_int64>(v)));
    }

    Statement& Bind(int i, uint32_t v)
    {
        return Check(sqlite3_bind_int64(m_st, i, v));
    }

    /// An empty text is stored as NULL (no value).
    Statement& BindTextOrNull(int i, const std::string& v)
    {
        return v.empty() ? BindNull(i) : Bind(i, v);
    }

    Statement& BindNull(int i)
    {
        return Check(sqlite3_bind_null(m_st, i));
    }

    /// \brief Runs the statement to its end and resets it for new bindings.
    void Run()
    {
        const int rc = sqlite3_step(m_st);
        if (rc != SQLITE_DONE && rc != SQLITE_ROW)
        {
            throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(m_db));
        }
        sqlite3_reset(m_st);
        sqlite3_clear_bindings(m_st);
    }

  private:
    Statement& Check(int rc)
    {
        if (rc != SQLITE_OK)
        {
            throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(m_db));
        }
        return *this;
    }

    sqlite3* m_db;                //!< the connection
    sqlite3_stmt* m_st = nullptr; //!< the statement
};

std::string
OutcomeDatabase::CheckPath(const std::string& path)
{
    if (path.empty())
    {
        return "empty database path";
    }
    const std::string dir = DirectoryOf(path);
    struct stat sb;
    if (stat(dir.c_str(), &sb) != 0 || !S_ISDIR(sb.st_mode))
    {
        return "directory " + dir + " does not exist";
    }
    // Writing needs the file and, for SQLite's rollback journal, its directory: try both
    // for real (access() says yes to root on read-only file systems), changing nothing.
    const std::string probe = path + ".probe-" + std::to_string(getpid());
    int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
    {
        return "cannot create files in " + dir + " (" + std::strerror(errno) + ")";
    }
    close(fd);
    unlink(probe.c_str());
    if (stat(path.c_str(), &sb) != 0)
    {
        return ""; // a new database
    }
    if (!S_ISREG(sb.st_mode))
    {
        return "not a regular file";
    }
    fd = open(path.c_str(), O_WRONLY);
    if (fd < 0)
    {
        return std::string("cannot write the file (") + std::strerror(errno) + ")";
    }
    close(fd);
    if (sb.st_size == 0)
    {
        return "";
    }
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
    {
        std::string e = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        return e;
    }
    // Another run may be writing the database: wait for it as the writing connection does
    // (without this the check read "database is locked" and refused the run).
    sqlite3_busy_timeout(db, BUSY_TIMEOUT_MS);
    std::string error;
    bool hasRuns;
    bool hasOther;
    const int version = ReadVersion(db, error, hasRuns, hasOther);
    sqlite3_close(db);
    if (version < 0)
    {
        return error;
    }
    return CheckVersion(version, hasRuns, hasOther);
}

OutcomeDatabase::OutcomeDatabase(const std::string& path)
    : m_path(path)
{
    if (sqlite3_open_v2(path.c_str(), &m_db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK)
    {
        std::string e = m_db ? sqlite3_errmsg(m_db) : "out of memory";
        sqlite3_close(m_db);
        throw std::runtime_error(path + ": " + e);
    }
    // Several runs may share one database: wait for each other's transactions.
    sqlite3_busy_timeout(m_db, BUSY_TIMEOUT_MS);
    try
    {
        Exec("BEGIN IMMEDIATE");
        std::string error;
        bool hasRuns;
        bool hasOther;
        const int version = ReadVersion(m_db, error, hasRuns, hasOther);
        if (version < 0)
        {
            throw std::runtime_error(path + ": " + error);
        }
        error = CheckVersion(version, hasRuns, hasOther);
        if (!error.empty())
        {
            throw std::runtime_error(path + ": " + error);
        }
        if (version == 0)
        {
            Exec(g_schema);
            Exec("PRAGMA user_version = " + std::to_string(SCHEMA_VERSION));
        }
        Exec("COMMIT");
    }
    catch (const std::runtime_error&)
    {
        sqlite3_exec(m_db, "ROLLBACK", nullptr, nullptr, nullptr);
        sqlite3_close(m_db);
        m_db = nullptr;
        throw;
    }
}

OutcomeDatabase::~OutcomeDatabase()
{
    sqlite3_close(m_db);
}

void
OutcomeDatabase::Exec(const std::string& sql)
{
    char* message = nullptr;
    if (sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK)
    {
        std::string e = message ? message : sqlite3_errmsg(m_db);
        sqlite3_free(message);
        throw std::runtime_error(m_path + ": SQLite: " + e);
    }
}

void
OutcomeDatabase::DeleteRun(const std::string& runId)
{
    for (const char* t : g_tables)
    {
        Statement(m_db, (std::string("DELETE FROM ") + t + " WHERE run_id = ?").c_str())
            .Bind(1, runId)
            .Run();
    }
}

void
OutcomeDatabase::BeginRun(const Run& run)
{
    Exec("BEGIN IMMEDIATE");
    try
    {
        DeleteRun(run.runId);
        Statement st(m_db,
                     "INSERT INTO runs (run_id, config_id, scenario, density, predictor, channel, "
                     "d_pred, benefit, directions, seed, run, duration_s, warmup_s, length_m, "
                     "vehicles, vehicle_hours, ns3_version, module_version, parameters, "
                     "command_line, started_at, radio, propagation, shadowing_db, "
                     "shadowing_distance_m, penetration, truck_penetration, equipped, status) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                     "?, ?, ?, ?, ?, ?, 'running')");
        st.Bind(1, run.runId)
            .Bind(2, run.configId)
            .Bind(3, run.scenario)
            .Bind(4, run.density)
            .Bind(5, run.predictor)
            .Bind(6, run.channel)
            .Bind(7, run.dPred)
            .Bind(8, run.benefit)
            .Bind(9, run.directions)
            .Bind(10, run.seed)
            .Bind(11, run.run)
            .Bind(12, run.duration)
            .Bind(13, run.warmup)
            .Bind(14, run.length)
            .Bind(15, run.vehicles)
            .Bind(16, run.vehicleHours)
            .Bind(17, run.ns3Version)
            .Bind(18, run.moduleVersion)
            .Bind(19, run.parameters)
            .Bind(20, run.commandLine)
            .Bind(21, run.startedAt)
            .BindTextOrNull(22, run.radio)
            .BindTextOrNull(23, run.propagation)
            .Bind(24, run.shadowingDb)
            .Bind(25, run.shadowingDistance)
            .Bind(26, run.penetration)
            .Bind(27, run.truckPenetration)
            .Bind(28, run.equipped)
            .Run();
        Exec("COMMIT");
    }
    catch (const std::runtime_error&)
    {
        sqlite3_exec(m_db, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

const char*
OutcomeDatabase::OutcomeColumn(CoordinationRecord::Outcome outcome)
{
    switch (outcome)
    {
    case CoordinationRecord::SUCCESSFUL:
        return "success";
    case CoordinationRecord::UNSUCCESSFUL_NEGOTIATION:
        return "negotiation_failed";
    case CoordinationRecord::UNSUCCESSFUL_EXECUTION:
        return "execution_failed";
    case CoordinationRecord::NEGOTIATING:
    case CoordinationRecord::EXECUTING:
        return "in_progress";
    }
    return "unknown";
}

void
OutcomeDatabase::WriteMessages(const std::string& runId,
                               const char* phase,
                               const MscmStatistics& messages)
{
    Statement m(m_db,
                "INSERT INTO messages (run_id, phase, type, sent, received, bytes_sent, "
                "bytes_received, malformed) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    MscmStatistics::PerType all;
    for (uint32_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
    {
        const MscmStatistics::PerType& p = messages.types[t];
        all.sent += p.sent;
        all.received += p.received;
        all.bytesSent += p.bytesSent;
        all.bytesReceived += p.bytesReceived;
        // Undecodable packets have no type: malformed is counted on the "all" row only.
        m.Bind(1, runId)
            .Bind(2, phase)
            .Bind(3, MscmMessage::TypeName(static_cast<MscmMessage::Type>(t)))
            .Bind(4, p.sent)
            .Bind(5, p.received)
            .Bind(6, p.bytesSent)
            .Bind(7, p.bytesReceived)
            .BindNull(8)
            .Run();
    }
    m.Bind(1, runId)
        .Bind(2, phase)
        .Bind(3, "all")
        .Bind(4, all.sent)
        .Bind(5, all.received)
        .Bind(6, all.bytesSent)
        .Bind(7, all.bytesReceived)
        .Bind(8, messages.malformed)
        .Run();

    Statement ig(m_db,
                 "INSERT INTO message_ignored (run_id, phase, reason, count) VALUES (?, ?, ?, ?)");
    for (uint32_t k = 0; k < MscmStatistics::IGNORED_COUNT; ++k)
    {
        ig.Bind(1, runId)
            .Bind(2, phase)
            .Bind(3, MscmStatistics::IgnoredName(static_cast<MscmStatistics::Ignored>(k)))
            .Bind(4, messages.ignored[k])
            .Run();
    }

    Statement lat(m_db,
                  "INSERT INTO latency (run_id, phase, metric, lower, upper, count, value) "
                  "VALUES (?, ?, ?, ?, ?, ?, ?)");
    for (const auto& [name, h] :
         {std::pair<std::string, const LogHistogram*>{"intent_latency", &messages.intentLatency},
          {"request_response", &messages.responseLatency},
          {"intent_age", &messages.intentAge}})
    {
        const uint64_t n = h->GetCount();
        for (const auto& [suffix, q] : {std::pair<const char*, double>{"_mean", -1.0},
                                        {"_p50", 0.5},
                                        {"_p95", 0.95},
                                        {"_p99", 0.99}})
        {
            lat.Bind(1, runId)
                .Bind(2, phase)
                .Bind(3, name + suffix)
                .Bind(4, NAN)
                .Bind(5, NAN)
                .Bind(6, n)
                .Bind(7,
                      n == 0    ? NAN
                      : q < 0.0 ? h->GetMean()
                                : h->GetPercentile(q))
                .Run();
        }
    }
    uint64_t ages = 0;
    for (uint64_t c : messages.intentAgeBins)
    {
        ages += c;
    }
    for (size_t b = 0; b < messages.intentAgeBins.size(); ++b)
    {
        const bool last = b + 1 == messages.intentAgeBins.size();
        lat.Bind(1, runId)
            .Bind(2, phase)
            .Bind(3, "intent_age_hist")
            .Bind(4, b * MscmStatistics::AGE_BIN)
            .Bind(5, last ? NAN : (b + 1) * MscmStatistics::AGE_BIN)
            .Bind(6, messages.intentAgeBins[b])
            .Bind(7, ages ? static_cast<double>(messages.intentAgeBins[b]) / ages : NAN)
            .Run();
    }

    Statement d(m_db,
                "INSERT INTO intent_delivery (run_id, phase, bin, from_m, to_m, in_range, "
                "delivered) VALUES (?, ?, ?, ?, ?, ?, ?)");
    const size_t bins = std::max(messages.intentsInRange.size(), messages.intentsDelivered.size());
    for (size_t b = 0; b < bins; ++b)
    {
        const uint64_t inRange =
            b < messages.intentsInRange.size() ? messages.intentsInRange[b] : 0;
        const uint64_t delivered =
            b < messages.intentsDelivered.size() ? messages.intentsDelivered[b] : 0;
        d.Bind(1, runId)
            .Bind(2, phase)
            .Bind(3, static_cast<uint64_t>(b))
            .Bind(4, b * messages.distanceBin)
            .Bind(5, (b + 1) * messages.distanceBin)
            .Bind(6, inRange)
            .Bind(7, delivered)
            .Run();
    }
}

void
OutcomeDatabase::CompleteRun(const Run& run, const Results& r)
{
    Exec("BEGIN IMMEDIATE");
    try
    {
        Statement c(m_db,
                    "INSERT INTO coordinations (run_id, coordination_id, hv, rv, direction, "
                    "from_lane, target_lane, trigger_time_s, trigger_x_m, intended_lc_time_s, "
                    "completion_time_s, timeout_time_s, actual_lc_time_s, end_time_s, outcome, "
                    "reason, requests_sent, responses_received, confirmations_sent, "
                    "response_time_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                    "?, ?, ?)");
        for (const CoordinationRecord& k : r.coordinations)
        {
            c.Bind(1, run.runId)
                .Bind(2, k.id)
                .Bind(3, k.hv)
                .Bind(4, k.rv)
                .Bind(5, k.direction)
                .Bind(6, k.fromLane)
                .Bind(7, k.targetLane)
                .Bind(8, k.triggerTime)
                .Bind(9, k.triggerPosition)
                .Bind(10, k.intendedTime)
                .Bind(11, k.completionTime)
                .Bind(12, k.timeoutTime)
                .Bind(13, k.actualTime)
                .Bind(14, k.endTime)
                .Bind(15, OutcomeColumn(k.outcome))
                // Still in progress: where it stood (negotiating, executing) for a reason.
                .Bind(16,
                      k.IsEnded() ? CoordinationRecord::ReasonName(k.reason)
                                  : CoordinationRecord::OutcomeName(k.outcome))
                .Bind(17, k.requests)
                .Bind(18, k.responses)
                .Bind(19, k.confirmations)
                .Bind(20, k.responseTime)
                .Run();
        }

        WriteMessages(run.runId, "measured", r.messages);
        if (run.warmup > 0.0)
        {
            WriteMessages(run.runId, "warmup", r.warmupMessages);
        }

        Statement l(m_db,
                    "INSERT INTO lanes (run_id, direction, lane, vehicle_hours, mean_speed_kmh, "
                    "flow_veh_h, lane_changes_out, lane_changes_in, lane_changes_per_veh_h) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
        for (const Lane& k : r.lanes)
        {
            l.Bind(1, run.runId)
                .Bind(2, k.direction)
                .Bind(3, k.lane)
                .Bind(4, k.vehicleHours)
                .Bind(5, k.meanSpeed)
                .Bind(6, k.flow)
                .Bind(7, k.laneChangesOut)
                .Bind(8, k.laneChangesIn)
                .Bind(9, k.vehicleHours > 0.0 ? k.laneChangesOut / k.vehicleHours : NAN)
                .Run();
        }

        Statement v(m_db,
                    "INSERT INTO vehicles (run_id, vehicle, class, equipped, desired_speed_kmh) "
                    "VALUES (?, ?, ?, ?, ?)");
        for (const Vehicle& k : r.vehicles)
        {
            v.Bind(1, run.runId)
                .Bind(2, k.id)
                .Bind(3, k.className)
                .Bind(4, static_cast<uint32_t>(k.equipped ? 1 : 0))
                .Bind(5, k.desiredSpeed)
                .Run();
        }

        Statement f(m_db,
                    "INSERT INTO fleet (run_id, class, equipped, vehicles, vehicle_hours, "
                    "mean_speed_kmh, lane_changes, lane_changes_per_veh_h) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
        for (const Fleet& k : r.fleet)
        {
            f.Bind(1, run.runId)
                .Bind(2, k.className)
                .Bind(3, static_cast<uint32_t>(k.equipped ? 1 : 0))
                .Bind(4, k.vehicles)
                .Bind(5, k.vehicleHours)
                .Bind(6, k.vehicleHours > 0.0 ? k.meanSpeed : NAN)
                .Bind(7, k.laneChanges)
                .Bind(8, k.vehicleHours > 0.0 ? k.laneChanges / k.vehicleHours : NAN)
                .Run();
        }

        Statement cm(m_db,
                     "INSERT INTO channel_metrics (run_id, radio, metric, lower, upper, count, "
                     "value) VALUES (?, ?, ?, ?, ?, ?, ?)");
        for (const ChannelMetric& k : r.channelMetrics)
        {
            // NaN edges (run-wide metrics) and values are stored as NULL.
            cm.Bind(1, run.runId)
                .Bind(2, r.radio)
                .Bind(3, k.metric)
                .Bind(4, k.lower)
                .Bind(5, k.upper)
                .Bind(6, k.count)
                .Bind(7, k.value)
                .Run();
        }

        if (!r.shadow.predictor.empty())
        {
            Statement sc(m_db,
                         "INSERT INTO shadow_checks (run_id, predictor, both_fired, run_only, "
                         "shadow_only, neither) VALUES (?, ?, ?, ?, ?, ?)");
            sc.Bind(1, run.runId)
                .Bind(2, r.shadow.predictor)
                .Bind(3, r.shadow.counts.both)
                .Bind(4, r.shadow.counts.runOnly)
                .Bind(5, r.shadow.counts.shadowOnly)
                .Bind(6, r.shadow.counts.neither)
                .Run();
            Statement sd(m_db,
                         "INSERT INTO shadow_decisions (run_id, coordination_id, agreement, "
                         "intended_lc_time_s) VALUES (?, ?, ?, ?)");
            for (const CoordinationRecord& k : r.coordinations)
            {
                if (k.shadow != CoordinationRecord::NO_SHADOW)
                {
                    sd.Bind(1, run.runId)
                        .Bind(2, k.id)
                        .Bind(3, CoordinationRecord::ShadowAgreementName(k.shadow))
                        .Bind(4, k.shadowIntendedTime)
                        .Run();
                }
            }
        }

        Statement u(m_db,
                    "UPDATE runs SET lane_changes = ?, lane_changes_per_veh_h = ?, "
                    "coordinations_active_at_end = ?, trigger_checks = ?, predictions = ?, "
                    "triggers = ?, checks_separated = ?, triggers_blocked = ?, events = ?, "
                    "overlaps = ?, wall_s = ?, status = 'complete', error = NULL "
                    "WHERE run_id = ? AND status = 'running' AND started_at = ?");
        u.Bind(1, r.laneChanges)
            .Bind(2, run.vehicleHours > 0.0 ? r.laneChanges / run.vehicleHours : NAN)
            .Bind(3, r.activeAtEnd)
            .Bind(4, r.checks)
            .Bind(5, r.predictions)
            .Bind(6, r.triggers)
            .Bind(7, r.separated);
        if (r.blocked >= 0)
        {
            u.Bind(8, static_cast<uint64_t>(r.blocked));
        }
        else
        {
            u.BindNull(8);
        }
        u.Bind(9, r.simulatedEvents)
            .Bind(10, r.overlaps)
            .Bind(11, r.wallSeconds)
            .Bind(12, run.runId)
            .Bind(13, run.startedAt)
            .Run();
        if (sqlite3_changes(m_db) != 1)
        {
            // Someone replaced the run meanwhile (the same run started twice): keep theirs.
            throw std::runtime_error(m_path + ": run " + run.runId +
                                     " is no longer running in the database (started again?)");
        }
        Exec("COMMIT");
    }
    catch (const std::runtime_error& e)
    {
        sqlite3_exec(m_db, "ROLLBACK", nullptr, nullptr, nullptr);
        // The run must not stay `running`: it failed, with this error (unless another
        // process replaced it meanwhile: then the row is theirs, started at another time).
        try
        {
            Statement(m_db,
                      "UPDATE runs SET status = 'failed', error = ?, wall_s = ? WHERE run_id = "
                      "? AND status = 'running' AND started_at = ?")
                .Bind(1, std::string("writing the results: ") + e.what())
                .Bind(2, r.wallSeconds)
                .Bind(3, run.runId)
                .Bind(4, run.startedAt)
                .Run();
        }
        catch (const std::runtime_error&)
        {
            // The database refuses even that: the caller reports the first error.
        }
        throw;
    }
}

void
OutcomeDatabase::FailRun(const std::string& runId, const std::string& error, double wallSeconds)
{
    Statement(m_db,
              "UPDATE runs SET status = 'failed', error = ?, wall_s = ? WHERE run_id = ? AND "
              "status = 'running'")
        .Bind(1, error)
        .Bind(2, wallSeconds)
        .Bind(3, runId)
        .Run();
}

std::string
OutcomeDatabase::Hash(const std::string& text)
{
    uint64_t h = 14695981039346656037ULL;
    for (unsigned char c : text)
    {
        h ^= c;
        h *= 1099511628211ULL;
    }
    char out[17];
    std::snprintf(out, sizeof(out), "%016llx", static_cast<unsigned long long>(h));
    return out;
}

} // namespace ns3
