/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "ns3/coordination-controller.h"
#include "ns3/double.h"
#include "ns3/nstime.h"
#include "ns3/outcome-database.h"
#include "ns3/rng-seed-manager.h"
#include "ns3/run-parameters.h"
#include "ns3/test.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sqlite3.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

using namespace ns3;

namespace
{

/// Read access to a database file for the assertions (its own connection).
class Reader
{
  public:
    explicit Reader(const std::string& path)
    {
        sqlite3_open_v2(path.c_str(), &m_db, SQLITE_OPEN_READONLY, nullptr);
    }

    ~Reader()
    {
        sqlite3_close(m_db);
    }

    /// \return the first column of the first row as text ("<null>", "<none>" if no row,
    /// "<error: ...>" on an error)
    std::string Text(const std::string& sql) const
    {
        sqlite3_stmt* st = nullptr;
        if (sqlite3_prepare_v2(m_db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
        {
            return std::string("<error: ") + sqlite3_errmsg(m_db) + ">";
        }
        std::string out = "<none>";
        if (sqlite3_step(st) == SQLITE_ROW)
        {
            const unsigned char* t = sqlite3_column_text(st, 0);
            out = t ? reinterpret_cast<const char*>(t) : "<null>";
        }
        sqlite3_finalize(st);
        return out;
    }

    /// \return the first column of the first row as a number (NaN if none)
    double Number(const std::string& sql) const
    {
        const std::string t = Text(sql);
        return t.empty() || t[0] == '<' ? NAN : std::stod(t);
    }

    /// \return the column names of a table
    std::set<std::string> Columns(const std::string& table) const
    {
        std::set<std::string> out;
        sqlite3_stmt* st = nullptr;
        if (sqlite3_prepare_v2(m_db,
                               ("PRAGMA table_info(" + table + ")").c_str(),
                               -1,
                               &st,
                               nullptr) != SQLITE_OK)
        {
            return out;
        }
        while (sqlite3_step(st) == SQLITE_ROW)
        {
            out.insert(reinterpret_cast<const char*>(sqlite3_column_text(st, 1)));
        }
        sqlite3_finalize(st);
        return out;
    }

  private:
    sqlite3* m_db = nullptr; //!< connection
};

/// \return the bytes of a file ("" if it does not exist)
std::string
Contents(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A run of the study's shape.
OutcomeDatabase::Run
MakeRun(const std::string& id, uint64_t rngRun)
{
    OutcomeDatabase::Run r;
    r.runId = id;
    r.configId = "c0nf";
    r.scenario = "obstacle";
    r.density = 15.0;
    r.predictor = "intent";
    r.channel = "ideal";
    r.dPred = 500.0;
    r.benefit = "own-gain";
    r.directions = "overtaking";
    r.seed = 1;
    r.run = rngRun;
    r.duration = 600.0;
    r.warmup = 120.0;
    r.length = 5000.0;
    r.vehicles = 450;
    r.vehicleHours = 75.0;
    r.penetration = 0.5;
    r.truckPenetration = 0.25;
    r.equipped = 210;
    r.ns3Version = "3.37";
    r.moduleVersion = "0.1";
    r.parameters = "{}";
    r.startedAt = "2026-01-01T00:00:00.000000Z";
    r.commandLine = "highway-intent";
    return r;
}

/// Results with three coordinations (one of each outcome), messages and one lane.
OutcomeDatabase::Results
MakeResults()
{
    OutcomeDatabase::Results res;
    CoordinationRecord ok;
    ok.id = 7;
    ok.hv = 12;
    ok.rv = 40;
    ok.direction = 1;
    ok.fromLane = 0;
    ok.targetLane = 1;
    ok.triggerTime = 130.1;
    ok.triggerPosition = 2480.5;
    ok.intendedTime = 132.0;
    ok.completionTime = 132.0;
    ok.timeoutTime = 135.0;
    ok.actualTime = 132.4;
    ok.endTime = 132.4;
    ok.outcome = CoordinationRecord::SUCCESSFUL;
    ok.reason = CoordinationRecord::LANE_CHANGED;
    ok.requests = 1;
    ok.responses = 1;
    ok.confirmations = 3;
    CoordinationRecord neg = ok;
    neg.id = 8;
    neg.actualTime = NAN;
    neg.outcome = CoordinationRecord::UNSUCCESSFUL_NEGOTIATION;
    neg.reason = CoordinationRecord::RV_BUSY;
    CoordinationRecord exec = ok;
    exec.id = 9;
    exec.actualTime = NAN;
    exec.outcome = CoordinationRecord::UNSUCCESSFUL_EXECUTION;
    exec.reason = CoordinationRecord::TIMEOUT;
    res.coordinations = {ok, neg, exec};
    res.activeAtEnd = 2;
    res.messages.types[MscmMessage::REQUEST].sent = 5;
    res.messages.types[MscmMessage::REQUEST].bytesSent = 400;
    res.messages.types[MscmMessage::INTENT].sent = 100;
    res.messages.types[MscmMessage::INTENT].received = 900;
    res.messages.malformed = 3;
    res.messages.ignored[MscmStatistics::STALE] = 4;
    res.messages.intentsInRange = {10, 20};
    res.messages.intentsDelivered = {9, 15};
    res.messages.intentLatency.Add(0.004);
    res.messages.intentLatency.Add(0.006);
    res.messages.AddIntentAge(0.25);
    res.messages.AddIntentAge(0.35);
    res.messages.AddIntentAge(5.0);
    OutcomeDatabase::Lane lane;
    lane.direction = 1;
    lane.lane = 2;
    lane.vehicleHours = 20.0;
    lane.meanSpeed = 110.0;
    lane.flow = 1500.0;
    lane.laneChangesOut = 30;
    lane.laneChangesIn = 25;
    res.lanes = {lane};
    OutcomeDatabase::Vehicle v;
    v.id = 4;
    v.className = "truck";
    v.equipped = true;
    v.desiredSpeed = 80.0;
    res.vehicles = {v};
    OutcomeDatabase::Fleet f;
    f.className = "car";
    f.equipped = false;
    f.vehicles = 40;
    f.vehicleHours = 8.0;
    f.meanSpeed = 100.0;
    f.laneChanges = 12;
    res.fleet = {f};
    res.laneChanges = 150;
    res.checks = 1000;
    res.predictions = 100;
    res.triggers = 5;
    res.separated = 800;
    res.blocked = 40;
    res.wallSeconds = 12.5;
    res.radio = "highway";
    res.channelMetrics = {{"pdr", 100.0, 125.0, 9, 0.9}, {"cbr_mean", NAN, NAN, 10, 0.25}};
    return res;
}

/**
 * \ingroup intent-sharing-tests
 * \brief The schema: tables and columns the reports rely on, version, and a complete run's
 * rows with their values.
 */
class OutcomeDatabaseSchemaTestCase : public TestCase
{
  public:
    OutcomeDatabaseSchemaTestCase()
        : TestCase("schema, and a complete run's rows")
    {
    }

  private:
    void DoRun() override
    {
        const std::string path = CreateTempDirFilename("schema.db");
        {
            OutcomeDatabase db(path);
            db.BeginRun(MakeRun("r1", 1));
            db.CompleteRun(MakeRun("r1", 1), MakeResults());
            OutcomeDatabase::Run wave = MakeRun("r2", 2);
            wave.channel = "wave";
            wave.radio = "highway";
            wave.propagation = "winner-b1";
            wave.shadowingDb = 3.0;
            wave.shadowingDistance = 25.0;
            db.BeginRun(wave);
        }
        Reader r(path);
        NS_TEST_ASSERT_MSG_EQ(r.Text("PRAGMA user_version"),
                              std::to_string(OutcomeDatabase::SCHEMA_VERSION),
                              "schema version");
        // The radio of a run, as columns; none for the ideal channel.
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT radio || ' ' || propagation || ' ' || shadowing_db || ' ' || "
                   "shadowing_distance_m FROM runs WHERE run_id = 'r2'"),
            "highway winner-b1 3.0 25.0",
            "radio, propagation and shadowing of a wave run");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT count(*) FROM runs WHERE run_id = 'r1' AND radio IS NULL AND "
                   "propagation IS NULL AND shadowing_db IS NULL AND shadowing_distance_m IS NULL"),
            "1",
            "no radio on the ideal channel");
        const std::map<std::string, std::vector<std::string>> required = {
            {"runs",
             {"run_id",
              "scenario",
              "density",
              "predictor",
              "channel",
              "radio",
              "propagation",
              "shadowing_db",
              "shadowing_distance_m",
              "d_pred",
              "seed",
              "run",
              "duration_s",
              "warmup_s",
              "vehicles",
              "vehicle_hours",
              "ns3_version",
              "module_version",
              "parameters",
              "started_at",
              "wall_s",
              "status",
              "config_id",
              "penetration",
              "truck_penetration",
              "equipped"}},
            {"coordinations",
             {"run_id",
              "coordination_id",
              "hv",
              "rv",
              "direction",
              "target_lane",
              "trigger_time_s",
              "trigger_x_m",
              "intended_lc_time_s",
              "actual_lc_time_s",
              "outcome",
              "reason",
              "requests_sent",
              "responses_received",
              "confirmations_sent",
              "response_time_s"}},
            {"messages",
             {"run_id", "phase", "type", "sent", "received", "bytes_sent", "malformed"}},
            {"message_ignored", {"run_id", "phase", "reason", "count"}},
            {"intent_delivery", {"run_id", "phase", "bin", "in_range", "delivered"}},
            {"channel_metrics", {"run_id", "radio", "metric", "lower", "upper", "count", "value"}},
            {"vehicles", {"run_id", "vehicle", "class", "equipped", "desired_speed_kmh"}},
            {"latency", {"run_id", "phase", "metric", "lower", "upper", "count", "value"}},
            {"fleet",
             {"run_id",
              "class",
              "equipped",
              "vehicles",
              "vehicle_hours",
              "mean_speed_kmh",
              "lane_changes",
              "lane_changes_per_veh_h"}},
            {"lanes",
             {"run_id",
              "direction",
              "lane",
              "mean_speed_kmh",
              "flow_veh_h",
              "lane_changes_per_veh_h"}},
        };
        for (const auto& [table, columns] : required)
        {
            std::set<std::string> have = r.Columns(table);
            for (const std::string& c : columns)
            {
                NS_TEST_EXPECT_MSG_EQ(have.count(c), 1, table << "." << c << " missing");
            }
        }
        NS_TEST_ASSERT_MSG_EQ(r.Text("SELECT status FROM runs WHERE run_id = 'r1'"),
                              "complete",
                              "status");
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM coordinations"), 3, "rows");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT group_concat(outcome || '/' || reason, ' ') FROM (SELECT * FROM "
                   "coordinations ORDER BY coordination_id)"),
            "success/lane-changed negotiation_failed/rv-busy execution_failed/timeout",
            "outcomes and reasons");
        NS_TEST_EXPECT_MSG_EQ_TOL(
            r.Number("SELECT intended_lc_time_s - actual_lc_time_s FROM coordinations WHERE "
                     "coordination_id = 7"),
            -0.4,
            1e-9,
            "intended minus actual");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT actual_lc_time_s FROM coordinations WHERE coordination_id = 9"),
            "<null>",
            "no lane change: NULL");
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT trigger_x_m FROM coordinations WHERE "
                                       "coordination_id = 7"),
                              2480.5,
                              "trigger position");
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM messages WHERE phase = 'measured'"),
                              MscmMessage::TYPE_COUNT + 1,
                              "one row per type and 'all'");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT sent || ' ' || received || ' ' || bytes_sent || ' ' || malformed "
                   "FROM messages WHERE type = 'all'"),
            "105 900 400 3",
            "totals");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT sent FROM messages WHERE type = 'request'"),
                              "5",
                              "requests");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT count FROM message_ignored WHERE reason = 'stale'"),
                              "4",
                              "ignored");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT from_m || '-' || to_m || ':' || delivered || '/' || in_range FROM "
                   "intent_delivery WHERE bin = 1"),
            "100.0-200.0:15/20",
            "delivery bin");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT radio || ' ' || lower || '-' || upper || ':' || count || ' ' || value "
                   "FROM channel_metrics WHERE metric = 'pdr'"),
            "highway 100.0-125.0:9 0.9",
            "a channel metric of a distance bin");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT coalesce(lower, 'none') || ' ' || count || ' ' || "
                                     "value FROM channel_metrics WHERE metric = 'cbr_mean'"),
                              "none 10 0.25",
                              "a run-wide channel metric: no bin (NULL)");
        NS_TEST_EXPECT_MSG_EQ_TOL(r.Number("SELECT lane_changes_per_veh_h FROM lanes"),
                                  1.5,
                                  1e-12,
                                  "30 changes out of the lane in 20 vehicle-hours");
        NS_TEST_EXPECT_MSG_EQ_TOL(r.Number("SELECT value FROM latency WHERE phase = 'measured' "
                                           "AND metric = 'intent_latency_mean'"),
                                  0.005,
                                  1e-12,
                                  "mean Intent latency");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT group_concat(lower || ':' || count, ' ') FROM "
                                     "latency WHERE phase = 'measured' AND metric = "
                                     "'intent_age_hist' AND count > 0"),
                              "0.2:1 0.3:1 2.0:1",
                              "Intent ages in 0.1 s bins, the last one open");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT count || ' ' || coalesce(value, 'null') FROM latency "
                                     "WHERE phase = 'measured' AND metric = "
                                     "'request_response_p95'"),
                              "0 null",
                              "no Response: no value");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT penetration || ' ' || truck_penetration || ' ' || "
                                     "equipped FROM runs"),
                              "0.5 0.25 210",
                              "the fleet's equipment");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT vehicle || ' ' || class || ' ' || equipped || ' ' || "
                                     "desired_speed_kmh FROM vehicles"),
                              "4 truck 1 80.0",
                              "a vehicle");
        NS_TEST_EXPECT_MSG_EQ_TOL(r.Number("SELECT lane_changes_per_veh_h FROM fleet WHERE class "
                                           "= 'car' AND equipped = 0"),
                                  1.5,
                                  1e-12,
                                  "12 lane changes of the unequipped cars in 8 vehicle-hours");
        NS_TEST_EXPECT_MSG_EQ_TOL(r.Number("SELECT lane_changes_per_veh_h FROM runs"),
                                  2.0,
                                  1e-12,
                                  "150 lane changes in 75 vehicle-hours");
        NS_TEST_EXPECT_MSG_EQ(
            r.Text("SELECT coordinations_active_at_end || ' ' || trigger_checks || ' ' || "
                   "checks_separated || ' ' || triggers_blocked || ' ' || wall_s FROM runs"),
            "2 1000 800 40 12.5",
            "run figures");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Statuses: a begun run stays `running` until completed, even across connections;
 * rerunning replaces its rows; FailRun sets `failed`.
 */
class OutcomeDatabaseStatusTestCase : public TestCase
{
  public:
    OutcomeDatabaseStatusTestCase()
        : TestCase("running until complete, rerun replaces, failed")
    {
    }

  private:
    void DoRun() override
    {
        const std::string path = CreateTempDirFilename("status.db");
        {
            OutcomeDatabase db(path);
            db.BeginRun(MakeRun("r1", 1));
            db.CompleteRun(MakeRun("r1", 1), MakeResults());
            db.BeginRun(MakeRun("r2", 2));
            // r2 is never completed (a killed run): the connection closes here.
        }
        {
            Reader r(path);
            NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT status FROM runs WHERE run_id = 'r2'"),
                                  "running",
                                  "a run never completed stays running");
            NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM coordinations WHERE run_id = "
                                           "'r2'"),
                                  0,
                                  "and has no rows besides its runs row");
        }
        {
            // The same run again: its rows are replaced, not duplicated; other runs stay.
            OutcomeDatabase db(path);
            OutcomeDatabase::Run again = MakeRun("r1", 1);
            again.startedAt = "2026-01-02T00:00:00.000000Z";
            db.BeginRun(again);
            Reader mid(path);
            NS_TEST_EXPECT_MSG_EQ(mid.Number("SELECT count(*) FROM coordinations WHERE run_id "
                                             "= 'r1'"),
                                  0,
                                  "a rerun starts from no rows");
            NS_TEST_EXPECT_MSG_EQ(mid.Text("SELECT status FROM runs WHERE run_id = 'r1'"),
                                  "running",
                                  "a rerun is running");
            db.CompleteRun(again, MakeResults());
            db.FailRun("r2", "simulated failure", 3.0);
        }
        Reader r(path);
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM runs"), 2, "two runs");
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM coordinations WHERE run_id = 'r1'"),
                              3,
                              "replaced, not duplicated");
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM messages WHERE run_id = 'r1'"),
                              2 * (MscmMessage::TYPE_COUNT + 1),
                              "messages replaced (measured and warm-up)");
        NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM channel_metrics WHERE run_id = 'r1'"),
                              2,
                              "channel metrics replaced");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT started_at FROM runs WHERE run_id = 'r1'"),
                              "2026-01-02T00:00:00.000000Z",
                              "the rerun's row");
        NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT status || ': ' || error FROM runs WHERE run_id = "
                                     "'r2'"),
                              "failed: simulated failure",
                              "failed run");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief CheckPath refuses what cannot be written or is not an outcome database, without
 * changing the file; it accepts a new path and an existing outcome database.
 */
class OutcomeDatabasePathTestCase : public TestCase
{
  public:
    OutcomeDatabasePathTestCase()
        : TestCase("paths refused up front, files left unchanged")
    {
    }

  private:
    void DoRun() override
    {
        NS_TEST_EXPECT_MSG_NE(OutcomeDatabase::CheckPath("/nonexistent-dir/x.db"),
                              "",
                              "missing directory");
        NS_TEST_EXPECT_MSG_NE(OutcomeDatabase::CheckPath("/proc/intent-sharing.db"),
                              "",
                              "directory where no file can be created");
        const std::string dir = CreateTempDirFilename("");
        NS_TEST_EXPECT_MSG_NE(OutcomeDatabase::CheckPath(dir), "", "a directory");

        const std::string fresh = CreateTempDirFilename("fresh.db");
        NS_TEST_EXPECT_MSG_EQ(OutcomeDatabase::CheckPath(fresh), "", "a new file");
        struct stat sb;
        NS_TEST_EXPECT_MSG_NE(stat(fresh.c_str(), &sb), 0, "CheckPath creates nothing");

        const std::string text = CreateTempDirFilename("notes.db");
        {
            std::ofstream out(text);
            out << "not a database, but somebody's notes\n";
        }
        const std::string before = Contents(text);
        NS_TEST_EXPECT_MSG_NE(OutcomeDatabase::CheckPath(text), "", "a text file");
        NS_TEST_EXPECT_MSG_EQ((Contents(text) == before), true, "text file unchanged");

        const std::string other = CreateTempDirFilename("other.db");
        {
            sqlite3* db = nullptr;
            sqlite3_open(other.c_str(), &db);
            sqlite3_exec(db,
                         "CREATE TABLE t (x); PRAGMA user_version = 7",
                         nullptr,
                         nullptr,
                         nullptr);
            sqlite3_close(db);
        }
        const std::string otherBefore = Contents(other);
        NS_TEST_EXPECT_MSG_NE(OutcomeDatabase::CheckPath(other), "", "another database");
        bool threw = false;
        try
        {
            OutcomeDatabase db(other);
        }
        catch (const std::runtime_error&)
        {
            threw = true;
        }
        NS_TEST_EXPECT_MSG_EQ(threw, true, "opening another database throws");
        NS_TEST_EXPECT_MSG_EQ((Contents(other) == otherBefore), true, "other database unchanged");

        // A database of a previous schema (6: no separation counters) is refused, not migrated.
        const std::string older = CreateTempDirFilename("older.db");
        {
            sqlite3* db = nullptr;
            sqlite3_open(older.c_str(), &db);
            sqlite3_exec(db,
                         "CREATE TABLE runs (run_id TEXT PRIMARY KEY); PRAGMA user_version = 6",
                         nullptr,
                         nullptr,
                         nullptr);
            sqlite3_close(db);
        }
        const std::string olderBefore = Contents(older);
        NS_TEST_EXPECT_MSG_NE(
            OutcomeDatabase::CheckPath(older).find("schema version 7"),
            std::string::npos,
            "schema 6 refused by CheckPath: " << OutcomeDatabase::CheckPath(older));
        threw = false;
        try
        {
            OutcomeDatabase db(older);
        }
        catch (const std::runtime_error&)
        {
            threw = true;
        }
        NS_TEST_EXPECT_MSG_EQ(threw, true, "opening a schema 2 database throws");
        NS_TEST_EXPECT_MSG_EQ((Contents(older) == olderBefore),
                              true,
                              "schema 2 database unchanged");

        const std::string ours = CreateTempDirFilename("ours.db");
        {
            OutcomeDatabase db(ours);
            db.BeginRun(MakeRun("r1", 1));
        }
        NS_TEST_EXPECT_MSG_EQ(OutcomeDatabase::CheckPath(ours), "", "an outcome database");

        // Another run writing the database (a lock held for 300 ms): the check waits for it,
        // as the writing connection does, instead of refusing the run as "database is
        // locked" (which failed concurrent example runs sharing one database).
        sqlite3* writer = nullptr;
        NS_TEST_ASSERT_MSG_EQ(sqlite3_open(ours.c_str(), &writer), SQLITE_OK, "second connection");
        NS_TEST_ASSERT_MSG_EQ(
            sqlite3_exec(writer, "BEGIN EXCLUSIVE; DELETE FROM lanes", nullptr, nullptr, nullptr),
            SQLITE_OK,
            "an exclusive lock");
        std::thread release([writer]() {
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            sqlite3_exec(writer, "ROLLBACK", nullptr, nullptr, nullptr);
        });
        const auto start = std::chrono::steady_clock::now();
        const std::string locked = OutcomeDatabase::CheckPath(ours);
        const double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        release.join();
        sqlite3_close(writer);
        NS_TEST_EXPECT_MSG_EQ(locked, "", "a database another run is writing is accepted");
        NS_TEST_EXPECT_MSG_GT(waited, 0.2, "after waiting for the lock");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Run identifiers: FNV-1a values, canonical numbers, and which entries identify a run.
 */
class RunParametersTestCase : public TestCase
{
  public:
    RunParametersTestCase()
        : TestCase("canonical parameters and run identifiers")
    {
    }

  private:
    void DoRun() override
    {
        // Published FNV-1a 64-bit test vectors.
        NS_TEST_EXPECT_MSG_EQ(OutcomeDatabase::Hash(""), "cbf29ce484222325", "FNV-1a of ''");
        NS_TEST_EXPECT_MSG_EQ(OutcomeDatabase::Hash("a"), "af63dc4c8601ec8c", "FNV-1a of 'a'");
        NS_TEST_EXPECT_MSG_EQ(RunParameters::FormatDouble(25.0), "25", "integer");
        NS_TEST_EXPECT_MSG_EQ(RunParameters::FormatDouble(0.2), "0.2", "shortest form");
        NS_TEST_EXPECT_MSG_EQ(RunParameters::FormatDouble(1.2000000000000002),
                              "1.2000000000000002",
                              "every digit that matters");
        NS_TEST_EXPECT_MSG_EQ(RunParameters::Quote("a\"b\\c\n"), "\"a\\\"b\\\\c\\n\"", "JSON");

        auto make = [](const std::string& db, const std::string& density) {
            RunParameters p;
            p.AddOption("density", density);
            p.AddOption("db", db, false);
            p.AddObject(CreateObject<CoordinationController>());
            return p;
        };
        RunParameters a = make("a.db", "25");
        RunParameters b = make("b.db", "25");
        RunParameters c = make("a.db", "15");
        NS_TEST_EXPECT_MSG_EQ(a.GetRunId(), b.GetRunId(), "the database path does not count");
        NS_TEST_EXPECT_MSG_NE(a.GetRunId(), c.GetRunId(), "the density does");
        NS_TEST_EXPECT_MSG_NE(a.ToJson(), b.ToJson(), "but both are recorded");
        const std::string json = a.ToJson();
        NS_TEST_EXPECT_MSG_NE(json.find("\"ns3::CoordinationController\":{"),
                              std::string::npos,
                              "object section");
        NS_TEST_EXPECT_MSG_NE(json.find("\"Horizon\":\"6s\""), std::string::npos, "time");
        NS_TEST_EXPECT_MSG_NE(json.find("\"RvDeceleration\":\"-2\""), std::string::npos, "double");
        NS_TEST_EXPECT_MSG_LT(json.find("\"Benefit\""), json.find("\"Horizon\""), "sorted keys");

        // Two seeds of one configuration: different runs, one configuration.
        const uint64_t run = RngSeedManager::GetRun();
        RunParameters s1 = make("a.db", "25");
        RunParameters s4 = make("a.db", "15");
        RngSeedManager::SetRun(1);
        s1.AddGlobalValues();
        s4.AddGlobalValues();
        RunParameters s2 = make("a.db", "25");
        RngSeedManager::SetRun(2);
        s2.AddGlobalValues();
        RunParameters s3 = make("a.db", "25");
        s3.AddGlobalValues();
        RngSeedManager::SetRun(run);
        NS_TEST_EXPECT_MSG_NE(s1.GetRunId(), s2.GetRunId(), "RngRun identifies the run");
        NS_TEST_EXPECT_MSG_EQ(s2.GetRunId(), s3.GetRunId(), "same everything, same run");
        NS_TEST_EXPECT_MSG_EQ(s1.GetConfigId(), s2.GetConfigId(), "seeds share a configuration");
        NS_TEST_EXPECT_MSG_NE(s1.GetConfigId(), s4.GetConfigId(), "densities do not");
        NS_TEST_EXPECT_MSG_NE(s2.ToJson().find("\"RngRun\":\"2\""), std::string::npos, "RngRun");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief What the rows mean: Responses the HV received, coordinations still active at the end
 * as `in_progress` rows, message counters of the measured part and of the warm-up labelled
 * apart, and a run whose results cannot be written ends `failed` with its error.
 */
class OutcomeDatabaseRecordsTestCase : public TestCase
{
  public:
    OutcomeDatabaseRecordsTestCase()
        : TestCase("responses received, in-progress rows, measured and warm-up messages, a "
                   "failed write ends failed")
    {
    }

  private:
    void DoRun() override
    {
        const std::string path = CreateTempDirFilename("records.db");
        OutcomeDatabase::Results res = MakeResults();
        // Two coordinations still active at the end: one negotiating, one executing.
        CoordinationRecord negotiating = res.coordinations.at(0);
        negotiating.id = 20;
        negotiating.actualTime = NAN;
        negotiating.endTime = NAN;
        negotiating.outcome = CoordinationRecord::NEGOTIATING;
        negotiating.reason = CoordinationRecord::NONE;
        negotiating.responses = 0;
        CoordinationRecord executing = negotiating;
        executing.id = 21;
        executing.outcome = CoordinationRecord::EXECUTING;
        executing.responses = 2;
        res.coordinations.push_back(negotiating);
        res.coordinations.push_back(executing);
        res.warmupMessages.types[MscmMessage::INTENT].sent = 40;
        res.warmupMessages.ignored[MscmStatistics::STALE] = 6;
        res.warmupMessages.intentsInRange = {1, 2};
        res.warmupMessages.intentsDelivered = {1, 1};
        bool written = true;
        try
        {
            OutcomeDatabase db(path);
            db.BeginRun(MakeRun("r1", 1));
            db.CompleteRun(MakeRun("r1", 1), res);
        }
        catch (const std::runtime_error& e)
        {
            written = false;
            NS_TEST_EXPECT_MSG_EQ(written, true, "written: " << e.what());
        }
        {
            Reader r(path);
            NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT responses_received FROM coordinations WHERE "
                                           "coordination_id = 21"),
                                  2,
                                  "the Responses the HV received");
            NS_TEST_EXPECT_MSG_EQ(
                r.Text("SELECT group_concat(outcome || '/' || reason || '/' || "
                       "coalesce(end_time_s, 'open'), ' ') FROM (SELECT * FROM coordinations "
                       "WHERE coordination_id >= 20 ORDER BY coordination_id)"),
                "in_progress/negotiating/open in_progress/executing/open",
                "active at the end: in_progress rows, where they stood");
            NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT sent FROM messages WHERE phase = 'measured' AND "
                                         "type = 'intent'"),
                                  "100",
                                  "measured part");
            NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT sent FROM messages WHERE phase = 'warmup' AND "
                                         "type = 'intent'"),
                                  "40",
                                  "warm-up, labelled");
            NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT count FROM message_ignored WHERE phase = "
                                         "'warmup' AND reason = 'stale'"),
                                  "6",
                                  "warm-up ignored");
            NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT delivered FROM intent_delivery WHERE phase = "
                                         "'measured' AND bin = 1"),
                                  "15",
                                  "measured delivery");
        }
        // Without a warm-up, no warm-up rows.
        {
            OutcomeDatabase db(path);
            OutcomeDatabase::Run run = MakeRun("r0", 3);
            run.warmup = 0.0;
            db.BeginRun(run);
            db.CompleteRun(run, MakeResults());
            Reader r(path);
            NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM messages WHERE run_id = 'r0' "
                                           "AND phase = 'warmup'"),
                                  0,
                                  "no warm-up, no warm-up rows");
        }
        // A write that fails (two coordinations with one identifier) leaves no partial rows
        // and ends the run `failed` with SQLite's error, not `running`.
        {
            OutcomeDatabase::Results bad = MakeResults();
            bad.coordinations.push_back(bad.coordinations.at(0));
            bool threw = false;
            OutcomeDatabase db(path);
            db.BeginRun(MakeRun("r2", 2));
            try
            {
                db.CompleteRun(MakeRun("r2", 2), bad);
            }
            catch (const std::runtime_error&)
            {
                threw = true;
            }
            NS_TEST_EXPECT_MSG_EQ(threw, true, "the caller learns of the failure");
            Reader r(path);
            NS_TEST_EXPECT_MSG_EQ(r.Text("SELECT status FROM runs WHERE run_id = 'r2'"),
                                  "failed",
                                  "failed, not running");
            NS_TEST_EXPECT_MSG_NE(r.Text("SELECT error FROM runs WHERE run_id = 'r2'")
                                      .find("UNIQUE constraint failed"),
                                  std::string::npos,
                                  "with its error");
            NS_TEST_EXPECT_MSG_EQ(r.Number("SELECT count(*) FROM coordinations WHERE run_id = "
                                           "'r2'"),
                                  0,
                                  "no partial rows");
        }
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The outcome database and the run parameters.
 */
class OutcomeDatabaseTestSuite : public TestSuite
{
  public:
    OutcomeDatabaseTestSuite()
        : TestSuite("intent-sharing-outcome-database", UNIT)
    {
        AddTestCase(new OutcomeDatabaseSchemaTestCase, TestCase::QUICK);
        AddTestCase(new OutcomeDatabaseStatusTestCase, TestCase::QUICK);
        AddTestCase(new OutcomeDatabaseRecordsTestCase, TestCase::QUICK);
        AddTestCase(new OutcomeDatabasePathTestCase, TestCase::QUICK);
        AddTestCase(new RunParametersTestCase, TestCase::QUICK);
    }
};

} // namespace

static OutcomeDatabaseTestSuite g_outcomeDatabaseTestSuite; //!< Static variable for registration
