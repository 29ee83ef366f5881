#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Tests of the campaign, merge and report scripts on small hand-made databases (no simulator).
Run by the root ./test.py; alone: python3 -m unittest discover -s scenarios -p 'test_*.py' -v
"""

import csv
import io
import json
import math
import os
import sqlite3
import stat
import subprocess
import sys
import tempfile
import textwrap
import unittest
from contextlib import redirect_stderr, redirect_stdout

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import campaign  # noqa: E402
import outcomes  # noqa: E402
import report  # noqa: E402

# The tables as highway-intent creates them, reduced to the columns these scripts read (the
# full schema is in the manual and in model/outputs/outcome-database.cc).
SCHEMA = """
CREATE TABLE runs (run_id TEXT PRIMARY KEY, config_id TEXT, scenario TEXT, density REAL,
    predictor TEXT, seed INTEGER, run INTEGER, vehicle_hours REAL, module_version TEXT,
    parameters TEXT, started_at TEXT, status TEXT, radio TEXT, propagation TEXT,
    shadowing_db REAL, shadowing_distance_m REAL);
CREATE TABLE coordinations (run_id TEXT, coordination_id INTEGER, outcome TEXT, reason TEXT,
    intended_lc_time_s REAL, actual_lc_time_s REAL, PRIMARY KEY (run_id, coordination_id));
CREATE TABLE messages (run_id TEXT, type TEXT, sent INTEGER);
CREATE TABLE message_ignored (run_id TEXT, reason TEXT, count INTEGER);
CREATE TABLE intent_delivery (run_id TEXT, bin INTEGER, in_range INTEGER, delivered INTEGER);
CREATE TABLE lanes (run_id TEXT, direction INTEGER, lane INTEGER, mean_speed_kmh REAL);
PRAGMA user_version = 1;
"""
# The radio columns (schema 3); an older database has none.
RADIO = ("radio", "propagation", "shadowing_db", "shadowing_distance_m")


def make_db(path, runs, radio_columns=True, penetration_column=False):
    """runs: list of dicts with run_id, config, scenario, density, predictor, run, vh, status,
    success (list of intended - actual offsets), negotiation, execution (counts), and
    optionally radio, propagation, shadowing_db, shadowing_distance_m (NULL if absent; without
    radio_columns the runs table has no such columns, as before schema 3) and penetration
    (the column only with penetration_column; absent before it was added)."""
    con = sqlite3.connect(path)
    schema = SCHEMA
    if not radio_columns:
        schema = schema.replace(", radio TEXT, propagation TEXT,\n    shadowing_db REAL, "
                                "shadowing_distance_m REAL", "")
        assert "radio" not in schema
    if penetration_column:
        schema += "ALTER TABLE runs ADD COLUMN penetration REAL;\n"
    con.executescript(schema)
    with con:
        for r in runs:
            params = {"options": {"scenario": r["scenario"], "density": "%g" % r["density"],
                                  "predictor": r["predictor"]},
                      "global": {"RngRun": str(r["run"])}}
            params["options"].update(r.get("options", {}))
            params.update(r.get("sections", {}))
            con.execute("INSERT INTO runs (run_id, config_id, scenario, density, predictor, seed, "
                        "run, vehicle_hours, module_version, parameters, started_at, status) "
                        "VALUES (?, ?, ?, ?, ?, 1, ?, ?, '0.1', ?, ?, ?)",
                        (r["run_id"], r["config"], r["scenario"], r["density"], r["predictor"],
                         r["run"], r["vh"], json.dumps(params), r.get("started", "t0"),
                         r["status"]))
            if radio_columns:
                con.execute("UPDATE runs SET radio = ?, propagation = ?, shadowing_db = ?, "
                            "shadowing_distance_m = ? WHERE run_id = ?",
                            tuple(r.get(c) for c in RADIO) + (r["run_id"],))
            if penetration_column:
                con.execute("UPDATE runs SET penetration = ? WHERE run_id = ?",
                            (r.get("penetration", 1.0), r["run_id"]))
            k = 0
            for off in r["success"]:
                con.execute("INSERT INTO coordinations VALUES (?, ?, 'success', 'lane-changed', "
                            "?, ?)", (r["run_id"], k, 100.0 + off, 100.0))
                k += 1
            for outcome, n in (("negotiation_failed", r["negotiation"]),
                               ("execution_failed", r["execution"]),
                               ("in_progress", r.get("in_progress", 0))):
                for _ in range(n):
                    con.execute("INSERT INTO coordinations VALUES (?, ?, ?, 'timeout', 100, "
                                "NULL)", (r["run_id"], k, outcome))
                    k += 1
            con.execute("INSERT INTO messages VALUES (?, 'all', 0)", (r["run_id"],))
    con.close()


def study_runs():
    """Config A (no-obstacle, 15, baseline): 3 complete runs of 10, 10, 20 vehicle-hours with
    40/50/70 successful, 0/2/0 negotiation and 30/20/50 execution failures, plus a running
    and a failed run that must not count. Config B (no-obstacle, 15, intent): 2 runs of 10
    vehicle-hours, 44 and 46 successful, 6 and 8 execution failures. Config C (obstacle, 25,
    intent): one run."""
    a = dict(config="A", scenario="no-obstacle", density=15.0, predictor="baseline")
    b = dict(config="B", scenario="no-obstacle", density=15.0, predictor="intent")
    c = dict(config="C", scenario="obstacle", density=25.0, predictor="intent")
    # Offsets of config A: 0.0 x 100, 0.5 x 40, 1.0 x 20 over its 160 successes.
    offsets_a = [0.0] * 100 + [0.5] * 40 + [1.0] * 20
    return [
        dict(a, run_id="a1", run=1, vh=10.0, status="complete", success=offsets_a[:40],
             negotiation=0, execution=30),
        dict(a, run_id="a2", run=2, vh=10.0, status="complete", success=offsets_a[40:90],
             negotiation=2, execution=20),
        dict(a, run_id="a3", run=3, vh=20.0, status="complete", success=offsets_a[90:],
             negotiation=0, execution=50),
        dict(a, run_id="a4", run=4, vh=10.0, status="running", success=[0.0] * 99,
             negotiation=0, execution=0),
        dict(a, run_id="a5", run=5, vh=10.0, status="failed", success=[],
             negotiation=0, execution=99),
        dict(b, run_id="b1", run=1, vh=10.0, status="complete", success=[0.0] * 44,
             negotiation=0, execution=6),
        dict(b, run_id="b2", run=2, vh=10.0, status="complete", success=[0.0] * 46,
             negotiation=0, execution=8),
        dict(c, run_id="c1", run=1, vh=5.0, status="complete", success=[0.0] * 10,
             negotiation=1, execution=4),
    ]


class ReportNumbers(unittest.TestCase):
    """The study table's numbers, computed by hand from study_runs()."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.db = os.path.join(cls.tmp.name, "outcomes.db")
        make_db(cls.db, study_runs())
        cls.rows, cls.text, cls.files = report.report(cls.db, os.path.join(cls.tmp.name, "r"),
                                                      plots=False)
        cls.by = {r["config_id"]: r for r in cls.rows}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_pooled_rates(self):
        a = self.by["A"]
        self.assertEqual(a["runs"], 3)  # running and failed runs ignored
        self.assertEqual(a["coordinations"], 262)
        self.assertAlmostEqual(a["vehicle_hours"], 40.0)
        self.assertAlmostEqual(a["successful_per_veh_h"], 160 / 40)
        self.assertAlmostEqual(a["unsuccessful_per_veh_h"], 102 / 40)
        self.assertAlmostEqual(a["negotiation_failed_per_veh_h"], 2 / 40)
        self.assertAlmostEqual(a["execution_failed_per_veh_h"], 100 / 40)

    def test_percentages_pooled_from_counts(self):
        a = self.by["A"]
        # 160 of 262, not the mean of 40/70, 50/72 and 70/120 (59.3 %).
        self.assertAlmostEqual(a["percent_successful"], 100 * 160 / 262)
        self.assertAlmostEqual(a["percent_unsuccessful"], 100 * 102 / 262)

    def test_confidence_intervals(self):
        a = self.by["A"]
        # R = 4, residuals 0, +10, -10: s^2 = 100, SE = sqrt(100 / 3) / (40 / 3) = 0.4330,
        # t(0.975, 2) = 4.30265.
        self.assertAlmostEqual(a["successful_per_veh_h_ci"], 4.30265 * 0.43301270, places=4)
        b = self.by["B"]
        # Equal vehicle-hours: the t interval of the per-run rates 4.4 and 4.6 (t(0.975, 1) =
        # 12.7062).
        self.assertAlmostEqual(b["successful_per_veh_h"], 4.5)
        self.assertAlmostEqual(b["successful_per_veh_h_ci"], 12.7062 * 0.1, places=4)
        self.assertAlmostEqual(b["unsuccessful_per_veh_h"], 0.7)
        self.assertAlmostEqual(b["unsuccessful_per_veh_h_ci"], 12.7062 * 0.1, places=4)
        self.assertIsNone(self.by["C"]["successful_per_veh_h_ci"], "one run: no interval")

    def test_offsets_and_published(self):
        a = self.by["A"]
        self.assertEqual((a["offset_p10"], a["offset_p50"], a["offset_p90"]), (0.0, 0.0, 1.0))
        self.assertEqual(a["published_percent_successful"], 57.3)
        self.assertEqual(self.by["B"]["published_successful_per_veh_h"], 4.4)
        self.assertNotIn("published_percent_successful", self.by["C"], "obstacle: none")

    def test_markdown_and_csv(self):
        self.assertIn("| 15 | baseline | - | 3 | 262 | 0 | 4.0 ± 1.9 | 2.5 ± ", self.text)
        self.assertIn("| 61.1 ± 14.9 | 38.9 ± 14.9 |", self.text)
        self.assertIn("57.3 |", self.text)
        self.assertIn("### obstacle", self.text)
        self.assertIn("2 runs not complete ignored", self.text)
        self.assertNotIn("separation rule", self.text, "no such columns: no such table")
        with open(self.files[1]) as f:
            rows = {r["config_id"]: r for r in csv.DictReader(f)}
        self.assertAlmostEqual(float(rows["A"]["percent_successful"]), 100 * 160 / 262)
        self.assertEqual(rows["C"]["successful_per_veh_h_ci"], "")

    def test_t_quantiles(self):
        # Student's t table (two-sided 95 %), to its three decimals.
        for df, t in ((1, 12.706), (2, 4.303), (4, 2.776), (10, 2.228), (30, 2.042),
                      (120, 1.980)):
            self.assertAlmostEqual(report.t975(df), t, places=3)
        self.assertTrue(2.021 > report.t975(50) > 2.000)
        self.assertAlmostEqual(report.t975(10 ** 9), 1.960, places=3)
        with self.assertRaises(ValueError):
            report.t975(0)


class ReportSeparation(unittest.TestCase):
    """The separation table from runs that record the rule (schema 7 columns)."""

    SCHEMA = """
    CREATE TABLE runs (run_id TEXT PRIMARY KEY, config_id TEXT, scenario TEXT, density REAL,
        predictor TEXT, seed INTEGER, run INTEGER, vehicle_hours REAL, module_version TEXT,
        parameters TEXT, started_at TEXT, status TEXT, warmup_s REAL, duration_s REAL,
        trigger_checks INTEGER, checks_separated INTEGER, triggers_blocked INTEGER);
    CREATE TABLE coordinations (run_id TEXT, coordination_id INTEGER, outcome TEXT,
        reason TEXT, intended_lc_time_s REAL, actual_lc_time_s REAL, trigger_time_s REAL,
        end_time_s REAL, PRIMARY KEY (run_id, coordination_id));
    PRAGMA user_version = 7;
    """

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.db = os.path.join(self.tmp.name, "outcomes.db")
        con = sqlite3.connect(self.db)
        con.executescript(self.SCHEMA)
        runs = [("z1", "Z", 1, 1000, 800, 40), ("z2", "Z", 2, 1000, 600, 20),
                ("y1", "Y", 1, 500, 100, None)]
        for run_id, cid, run, checks, skipped, blocked in runs:
            params = {"options": {"scenario": "no-obstacle", "density": "15",
                                  "predictor": "baseline", "x": cid},
                      "global": {"RngRun": str(run)}}
            con.execute("INSERT INTO runs VALUES (?, ?, 'no-obstacle', 15, 'baseline', 1, ?, "
                        "10, '0.1', ?, 't0', 'complete', 100, 100, ?, ?, ?)",
                        (run_id, cid, run, json.dumps(params), checks, skipped, blocked))
        # (run, outcome, trigger, end): z1 two successes of 1 and 2 s, a failure of 5 s and
        # one in progress from 190 s (10 s to the end of the measured period); z2 a failure
        # of 1 s; y1 a success of 4 s.
        coords = [("z1", "success", 110, 111), ("z1", "success", 150, 152),
                  ("z1", "execution_failed", 120, 125), ("z1", "in_progress", 190, None),
                  ("z2", "negotiation_failed", 130, 131), ("y1", "success", 100, 104)]
        for k, (run_id, outcome, t0, t1) in enumerate(coords):
            con.execute("INSERT INTO coordinations VALUES (?, ?, ?, 'r', NULL, NULL, ?, ?)",
                        (run_id, k, outcome, t0, t1))
        con.commit()
        con.close()
        self.rows, self.text, _ = report.report(self.db, os.path.join(self.tmp.name, "r"),
                                                plots=False)
        self.by = {r["config_id"]: r for r in self.rows}

    def tearDown(self):
        self.tmp.cleanup()

    def test_figures(self):
        z = self.by["Z"]
        self.assertAlmostEqual(z["checks_skipped_share"], 1400 / 2000)
        self.assertAlmostEqual(z["skipped_would_fire_share"], 60 / 1400)
        self.assertAlmostEqual(z["duration_successful_s"], 1.5)
        self.assertAlmostEqual(z["duration_unsuccessful_s"], 3.0)  # both kinds of failure
        # 1 + 2 + 5 + 10 (censored at 200 s) + 1 coordination-seconds over 200 s.
        self.assertAlmostEqual(z["in_progress_mean"], 19 / 200)

    def test_not_counted_and_table(self):
        y = self.by["Y"]
        self.assertIsNone(y["skipped_would_fire_share"], "triggers_blocked NULL: not counted")
        self.assertIsNone(y["duration_unsuccessful_s"])
        self.assertAlmostEqual(y["in_progress_mean"], 0.04)
        self.assertIn("### separation rule", self.text)
        self.assertIn("| 70.0 % | 4.3 % | 1.50 | 3.00 | 0.10 |", self.text)
        self.assertIn("| 20.0 % | - | 4.00 | - | 0.04 |", self.text)


SHADOW_SCHEMA = """
CREATE TABLE shadow_checks (run_id TEXT PRIMARY KEY, predictor TEXT, both_fired INTEGER,
    run_only INTEGER, shadow_only INTEGER, neither INTEGER);
CREATE TABLE shadow_decisions (run_id TEXT, coordination_id INTEGER, agreement TEXT,
    intended_lc_time_s REAL, PRIMARY KEY (run_id, coordination_id));
"""


def add_shadow(path, run_id, counts, agreements):
    """Adds shadow tables (if missing) and a run's rows: counts (both, run_only, shadow_only,
    neither), agreements by coordination_id."""
    con = sqlite3.connect(path)
    with con:
        if not outcomes.columns(con, "shadow_checks"):
            con.executescript(SHADOW_SCHEMA)
        con.execute("INSERT INTO shadow_checks VALUES (?, 'intent', ?, ?, ?, ?)",
                    (run_id,) + tuple(counts))
        for cid, a in agreements.items():
            con.execute("INSERT INTO shadow_decisions VALUES (?, ?, ?, NULL)", (run_id, cid, a))
    con.close()


class ReportShadow(unittest.TestCase):
    """The shadow predictor's table: pooled check counts, and the success of the
    coordinations by the shadow's decision, over the runs of a group; none where a run has
    no shadow."""

    def test_table(self):
        runs = [dict(run_id="a1", config="A", scenario="no-obstacle", density=15.0,
                     predictor="intent-v2x", run=1, vh=10.0, status="complete",
                     success=[0.0, 0.0, 0.0], negotiation=0, execution=2, in_progress=1),
                dict(run_id="a2", config="A", scenario="no-obstacle", density=15.0,
                     predictor="intent-v2x", run=2, vh=10.0, status="complete",
                     success=[0.0], negotiation=1, execution=0),
                dict(run_id="b1", config="B", scenario="no-obstacle", density=15.0,
                     predictor="baseline", run=1, vh=10.0, status="complete",
                     success=[0.0], negotiation=0, execution=0)]
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            make_db(db, runs)
            # a1: ids 0-2 successful, 3-4 failed, 5 in progress; a2: 0 successful, 1 failed.
            add_shadow(db, "a1", (4, 2, 3, 100), {0: "same", 1: "same", 2: "later",
                                                  3: "not-fired", 4: "later", 5: "not-fired"})
            add_shadow(db, "a2", (1, 1, 0, 50), {0: "same", 1: "not-fired"})
            rows, text, _ = report.report(db, os.path.join(tmp, "r"), plots=False)
        by = {r["config_id"]: r for r in rows}
        a = by["A"]
        self.assertEqual(a["shadow_predictor"], "intent")
        self.assertAlmostEqual(a["shadow_run_only_share"], 3 / 8)
        self.assertAlmostEqual(a["shadow_only_share"], 3 / 8)
        self.assertEqual(a["shadow_same_coordinations"], 3)
        self.assertAlmostEqual(a["shadow_same_percent_successful"], 100.0)
        self.assertEqual(a["shadow_later_coordinations"], 2)
        self.assertAlmostEqual(a["shadow_later_percent_successful"], 50.0)
        # The one in progress is left out.
        self.assertEqual(a["shadow_not_fired_coordinations"], 2)
        self.assertAlmostEqual(a["shadow_not_fired_percent_successful"], 0.0)
        self.assertIsNone(a["shadow_earlier_percent_successful"])
        self.assertIsNone(by["B"]["shadow_predictor"], "a run without a shadow")
        self.assertIn("### shadow predictor", text)
        self.assertEqual(text.count("| intent |"), 1, "one row, group A")
        table = text[text.index("### shadow predictor"):].split("\n\n")[1].splitlines()
        self.assertEqual(len(table), 3, "header, rule, one row")
        self.assertEqual(len({line.count("|") for line in table}), 1, "as many cells in each")


class SensitivityReport(unittest.TestCase):
    """sensitivity.py --report: the table from the log alone, running nothing."""

    def test_report_from_log(self):
        with tempfile.TemporaryDirectory() as tmp:
            log = os.path.join(tmp, "s.tsv")
            with open(log, "w") as f:
                f.write("variant\tscenario\tdensity\tpredictor\trun\tduration\twarmup\t"
                        "coordinations\tok_per_vh\tfailed_per_vh\tpercent\toverlaps\tvehicles\n")
                for run, ok, pct in ((1, 10.0, 60.0), (2, 12.0, 62.0), (3, 14.0, 64.0)):
                    f.write("default\tno-obstacle\t15\tbaseline\t%d\t200\t120\t100\t%.4f\t"
                            "5.0000\t%.2f\t0\t450\n" % (run, ok, pct))
                # Another duration: not this study's run.
                f.write("default\tno-obstacle\t15\tintent\t1\t300\t120\t9\t1\t1\t50\t0\t450\n")
            out = subprocess.run(
                [sys.executable, os.path.join(HERE, "sensitivity.py"), "--report", "--log", log,
                 "--duration", "200", "--densities", "15", "--variants", "default"],
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                cwd=tmp)
            self.assertEqual(out.returncode, 0, out.stdout)
            # mean 12, sd 2: t(0.975, 2) 4.303 x 2 / sqrt(3) = 4.97
            self.assertIn("| default | 15 | baseline | 3 | 300 | 12.0 ± 5.0 | 5.0 ± 0.0 "
                          "| 62.0 ± 5.0 | 0 |", out.stdout)
            self.assertNotIn("intent", out.stdout, "no run of this duration: no row")
            with open(log) as f:
                self.assertEqual(len(f.readlines()), 5, "the log is left as it was")
            missing = subprocess.run(
                [sys.executable, os.path.join(HERE, "sensitivity.py"), "--report", "--log",
                 os.path.join(tmp, "none.tsv")], stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT, universal_newlines=True, cwd=tmp)
            self.assertNotEqual(missing.returncode, 0)
            self.assertIn("no log", missing.stdout)


class Statistics(unittest.TestCase):
    """The pooled ratio estimator and the percentiles, by hand on tiny samples."""

    def test_pooled_ratio_by_hand(self):
        # y = 3, 5, 4 over x = 1, 2, 1: R = 12 / 4 = 3; residuals y - R x = 0, -1, +1, their
        # squares add up to 2; SE = sqrt(2 / (3 * 2)) / (4 / 3) = 0.57735 * 0.75 = 0.43301;
        # t(0.975, 2) = 4.30265 (table): half-width 1.86313.
        r, ci = report.pooled_ratio([3, 5, 4], [1, 2, 1])
        self.assertEqual(r, 3.0)
        self.assertAlmostEqual(ci, 4.30265 * 0.4330127, places=4)
        self.assertAlmostEqual(ci, 1.86313, places=4)
        # Not the mean of the per-run ratios (3, 2.5, 4: 3.1667).
        self.assertEqual(report.pooled_ratio([2, 6], [1, 3])[0], 2.0)
        # Equal x: the t interval of the per-run ratios 1 and 3 (mean 2, s = sqrt(2),
        # SE = 1, t(0.975, 1) = 12.706).
        r, ci = report.pooled_ratio([1, 3], [1, 1])
        self.assertEqual(r, 2.0)
        self.assertAlmostEqual(ci, 12.706, places=3)
        self.assertEqual(report.pooled_ratio([5], [2]), (2.5, None), "one run: no interval")
        self.assertEqual(report.pooled_ratio([0, 0], [0, 0]), (None, None))
        self.assertEqual(report.pooled_ratio([], []), (None, None))

    def test_percentile_nearest_rank(self):
        # The value of rank max(1, ceil(q n)), as channel_metrics' percentiles: of 1, 2, 3, 4
        # the median is 2 (rank 2), not 2.5 (interpolated) nor 3 (rank round(q (n - 1)) + 1).
        values = [4.0, 1.0, 3.0, 2.0]
        self.assertEqual(report.percentile(values, 0.5), 2.0)
        self.assertEqual(report.percentile(values, 0.25), 1.0)   # rank 1
        self.assertEqual(report.percentile(values, 0.26), 2.0)   # rank ceil(1.04) = 2
        self.assertEqual(report.percentile(values, 0.9), 4.0)    # rank ceil(3.6) = 4
        self.assertEqual(report.percentile(values, 0.0), 1.0)
        self.assertEqual(report.percentile(values, 1.0), 4.0)
        # 10 values 1..10: p10 rank 1, p90 rank 9.
        ten = list(range(10, 0, -1))
        self.assertEqual((report.percentile(ten, 0.1), report.percentile(ten, 0.9)), (1.0, 9.0))
        self.assertIsNone(report.percentile([], 0.5))


class ReportInProgress(unittest.TestCase):
    """Coordinations still active at the end of a run are rows with outcome in_progress:
    shown with their count, left out of the coordinations and of % successful."""

    def test_in_progress_shown_not_counted(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            base = dict(scenario="no-obstacle", density=15.0, predictor="intent", vh=10.0,
                        status="complete", negotiation=1, execution=1, config="X")
            make_db(db, [dict(base, run_id="x1", run=1, success=[0.0] * 6, in_progress=3),
                         dict(base, run_id="x2", run=2, success=[0.0] * 8, in_progress=1)])
            rows, text, files = report.report(db, tmp, plots=False)
            r = rows[0]
            self.assertEqual(r["coordinations"], 18)  # 14 successful + 4 failed, not 22
            self.assertEqual(r["in_progress"], 4)
            self.assertAlmostEqual(r["percent_successful"], 100 * 14 / 18)
            self.assertAlmostEqual(r["unsuccessful_per_veh_h"], 4 / 20)
            self.assertIn("in progress at the end", text)
            self.assertIn("| 18 | 4 |", text)
            with open(files[1]) as f:
                self.assertEqual(next(csv.DictReader(f))["in_progress"], "4")


def built_highway_intent():
    """The built highway-intent of the managed tree (default profile first), or None."""
    for profile in ("default", "optimized"):
        path = os.path.join(HERE, "..", "build", "ns-3.37-" + profile, "build", "contrib",
                            "intent-sharing", "examples", "ns3.37-highway-intent-" + profile)
        if os.path.exists(path):
            return path
    return None


HIGHWAY_INTENT = built_highway_intent()


@unittest.skipUnless(HIGHWAY_INTENT, "highway-intent not built")
class MeasuredMessages(unittest.TestCase):
    """The messages table counts the measured part (phase measured) and the warm-up apart
    (phase warmup): a run with 2 s of warm-up and 3 s measured adds up, type by type, to the
    same run measured for 5 s without warm-up (the warm-up changes no draw)."""

    def run_program(self, tmp, warmup, duration):
        db = os.path.join(tmp, "w%g.db" % warmup)
        subprocess.run([HIGHWAY_INTENT, "--length=1500", "--density=16", "--warmup=%g" % warmup,
                        "--duration=%g" % duration, "--quiet", "--db=" + db,
                        "--ns3::MscmApplication::SendIntents=true"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        con = sqlite3.connect(db)
        try:
            rows = con.execute("SELECT phase, type, sent, received, bytes_sent FROM messages")
            out = {}
            for phase, kind, sent, received, sent_bytes in rows:
                out[(phase, kind)] = (sent, received, sent_bytes)
            return out
        finally:
            con.close()

    def test_merge_knows_every_table(self):
        """Every table of the program's database that holds rows of a run (a run_id column)
        is one the merge copies (outcomes.RUN_TABLES), and a merge keeps all its rows."""
        with tempfile.TemporaryDirectory() as tmp:
            self.run_program(tmp, 1, 2)
            db = os.path.join(tmp, "w1.db")
            con = sqlite3.connect(db)
            try:
                tables = [r[0] for r in con.execute(
                    "SELECT name FROM sqlite_master WHERE type = 'table'")]
                keyed = sorted(t for t in tables if "run_id" in
                               [c[1] for c in con.execute("PRAGMA table_info(%s)" % t)])
                counts = {t: con.execute("SELECT count(*) FROM %s" % t).fetchone()[0]
                          for t in keyed}
            finally:
                con.close()
            self.assertEqual(sorted(set(keyed) - set(outcomes.RUN_TABLES)), [],
                             "tables the merge would drop")
            out = os.path.join(tmp, "merged.db")
            outcomes.merge(out, [db])
            con = sqlite3.connect(out)
            try:
                for t in keyed:
                    self.assertEqual(con.execute("SELECT count(*) FROM %s" % t).fetchone()[0],
                                     counts[t], t)
            finally:
                con.close()

    def test_phases_add_up(self):
        with tempfile.TemporaryDirectory() as tmp:
            split = self.run_program(tmp, 2, 3)
            whole = self.run_program(tmp, 0, 5)
        self.assertNotIn(("warmup", "all"), whole, "no warm-up, no warm-up rows")
        measured = split[("measured", "all")]
        warmup = split[("warmup", "all")]
        self.assertGreater(warmup[0], 0, "messages in the warm-up")
        self.assertGreater(measured[0], 0, "messages after it")
        for kind in {k for _, k in whole}:
            total = tuple(a + b for a, b in zip(split[("measured", kind)],
                                                split[("warmup", kind)]))
            self.assertEqual(total, whole[("measured", kind)], kind)


class ReportVariants(unittest.TestCase):
    def test_extra_axis_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            base = dict(scenario="no-obstacle", density=15.0, predictor="intent", run=1, vh=1.0,
                        status="complete", success=[0.0], negotiation=0, execution=0)
            make_db(db, [dict(base, run_id="x", config="X", options={"dPred": "400"}),
                         dict(base, run_id="y", config="Y", options={"dPred": "600"})])
            rows, text, _ = report.report(db, tmp, plots=False)
            self.assertEqual(sorted(r["variant"] for r in rows), ["dPred=400", "dPred=600"])
            self.assertNotIn("published_percent_successful", rows[0], "not the study's setting")

    def test_attributes_a_run_lacks_are_no_variant(self):
        """A run with no equipped vehicle records no application attributes: they do not
        make a variant of it; an attribute whose recorded values differ does."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            base = dict(scenario="no-obstacle", density=15.0, predictor="intent", run=1, vh=1.0,
                        status="complete", success=[0.0], negotiation=0, execution=0)
            app = {"ns3::MscmApplication": {"RequestInterval": "100ms"}}
            make_db(db, [dict(base, run_id="p", config="P", options={"penetration": "0"}),
                         dict(base, run_id="q", config="Q", options={"penetration": "1"},
                              sections=app),
                         dict(base, run_id="r", config="R", options={"penetration": "1"},
                              sections={"ns3::MscmApplication": {"RequestInterval": "200ms"}})])
            rows, _, _ = report.report(db, tmp, plots=False)
            self.assertEqual(sorted(r["variant"] for r in rows),
                             ["penetration=0, ns3::MscmApplication::RequestInterval=-",
                              "penetration=1, ns3::MscmApplication::RequestInterval=100ms",
                              "penetration=1, ns3::MscmApplication::RequestInterval=200ms"])
            db = os.path.join(tmp, "o2.db")
            # (--truckPenetration follows --penetration: not a variant of its own)
            make_db(db, [dict(base, run_id="s", config="S",
                              options={"penetration": "0", "truckPenetration": "0"}),
                         dict(base, run_id="t", config="T",
                              options={"penetration": "0.5", "truckPenetration": "0.5"},
                              sections=app),
                         dict(base, run_id="u", config="U",
                              options={"penetration": "1", "truckPenetration": "1"},
                              sections=app)])
            rows, _, _ = report.report(db, tmp, plots=False)
            self.assertEqual(sorted(r["variant"] for r in rows),
                             ["penetration=0", "penetration=0.5", "penetration=1"])

    def test_radio_columns_named_and_kept_apart(self):
        """Runs that differ in radio, propagation or shadowing are separate groups, labelled
        from the runs columns; the ideal channel (NULL radio) by its channel alone."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            base = dict(scenario="no-obstacle", density=15.0, predictor="intent", run=1, vh=1.0,
                        status="complete", success=[0.0], negotiation=0, execution=0)
            wave = dict(base, options={"channel": "wave"})
            make_db(db, [
                dict(base, run_id="i", config="I", options={"channel": "ideal",
                                                            "radio": "highway"}),
                dict(wave, run_id="w1", config="W1", radio="highway", propagation="two-ray",
                     shadowing_db=0.0, shadowing_distance_m=0.0),
                dict(wave, run_id="w2", config="W2", radio="highway", propagation="winner-b1",
                     shadowing_db=3.0, shadowing_distance_m=0.0),
                dict(wave, run_id="w3", config="W3", radio="stock", propagation="winner-b1",
                     shadowing_db=3.0, shadowing_distance_m=25.0),
                # The same configuration identifier with another propagation: kept apart.
                dict(wave, run_id="w4", config="W1", run=2, radio="highway",
                     propagation="winner-b1", shadowing_db=0.0, shadowing_distance_m=0.0),
            ])
            rows, text, _ = report.report(db, tmp, plots=False)
            labels = sorted(r["variant"] for r in rows)
            self.assertEqual(labels, [
                "channel=ideal",
                "channel=wave, propagation=two-ray, radio=highway, shadowing=0, "
                "shadowingDistance=0",
                "channel=wave, propagation=winner-b1, radio=highway, shadowing=0, "
                "shadowingDistance=0",
                "channel=wave, propagation=winner-b1, radio=highway, shadowing=3, "
                "shadowingDistance=0",
                "channel=wave, propagation=winner-b1, radio=stock, shadowing=3, "
                "shadowingDistance=25",
            ])
            self.assertEqual([r["runs"] for r in rows], [1] * 5, "nothing pooled")
            self.assertEqual(sorted(r["config_id"] for r in rows), ["I", "W1", "W1", "W2", "W3"])
            self.assertIn("radio=stock, shadowing=3, shadowingDistance=25 |", text)

    def test_compare_radios(self):
        """--compare radio pairs the configurations that differ in the radio alone, cell by
        cell: equal figures overlap, far apart ones do not; a configuration that also differs
        in another parameter pairs only with its own kind; a name that varies nowhere is
        refused."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            runs = []
            for radio, ok in (("highway", [40, 44, 42]), ("abstract", [41, 43, 42])):
                for k, n in enumerate(ok):
                    runs.append(dict(scenario="no-obstacle", density=15.0, predictor="baseline",
                                     run=k + 1, vh=10.0, status="complete", success=[0.0] * n,
                                     negotiation=0, execution=20, run_id="b%s%d" % (radio, k),
                                     config="B", options={"channel": "wave"}, radio=radio))
                    # intent: the abstraction's runs fail three times as often.
                    runs.append(dict(scenario="no-obstacle", density=15.0, predictor="intent",
                                     run=k + 1, vh=10.0, status="complete", success=[0.0] * 50,
                                     negotiation=0, execution=(5 if radio == "highway" else 15)
                                     + k, run_id="i%s%d" % (radio, k), config="I",
                                     options={"channel": "wave"}, radio=radio))
            # Another dPred: its own cell, with one radio only (nothing to pair).
            runs.append(dict(scenario="no-obstacle", density=15.0, predictor="intent", run=1,
                             vh=10.0, status="complete", success=[0.0] * 50, negotiation=0,
                             execution=5, run_id="d", config="D",
                             options={"channel": "wave", "dPred": "300"}, radio="highway"))
            make_db(db, runs)
            rows, _, _ = report.report(db, tmp, plots=False)
            pairs = report.compare(rows, "radio")
            self.assertEqual([(c["predictor"], c["reference"], c["value"]) for c in pairs],
                             [("baseline", "abstract", "highway"),
                              ("intent", "abstract", "highway")])
            base, intent = pairs
            self.assertEqual(base["runs"], (3, 3))
            self.assertAlmostEqual(base["successful_per_veh_h"]["a"], 4.2)
            self.assertAlmostEqual(base["successful_per_veh_h"]["b"], 4.2)
            self.assertTrue(base["successful_per_veh_h"]["overlap"])
            self.assertTrue(base["percent_successful"]["overlap"])
            # 1.6 against 0.6 unsuccessful per veh-h, each +-0.25: apart.
            self.assertAlmostEqual(intent["unsuccessful_per_veh_h"]["a"], 1.6)
            self.assertAlmostEqual(intent["unsuccessful_per_veh_h"]["b"], 0.6)
            self.assertFalse(intent["unsuccessful_per_veh_h"]["overlap"])
            self.assertFalse(intent["percent_successful"]["overlap"])
            self.assertTrue(intent["successful_per_veh_h"]["overlap"], "equal rates")
            _, text, _ = report.report(db, tmp, plots=False, compare_names=["radio"])
            self.assertIn("### radio compared", text)
            self.assertIn("4 of 6 figures overlap", text)
            self.assertIn("| **no** |", text)
            with self.assertRaises(report.outcomes.OutcomeError) as e:
                report.compare(rows, "shadowing")
            self.assertIn("does not tell the configurations apart", str(e.exception))

    def test_compare_run_by_run(self):
        """--compare pairs the two configurations' runs by seed and RngRun: mean differences
        with their t interval, the positive pairs, relative differences pooled over the
        cells; a run without its pair, and a figure a run lacks, are left out."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            runs = []
            # baseline, RngRun 1-3 on both radios and a fourth on the stack alone; ended
            # coordinations (successes + 20 failures) highway - abstract: -1, +1, 0.
            for radio, ok in (("highway", [40, 44, 42, 90]), ("abstract", [41, 43, 42])):
                for k, n in enumerate(ok):
                    runs.append(dict(scenario="no-obstacle", density=15.0, predictor="baseline",
                                     run=k + 1, vh=10.0, status="complete", success=[0.0] * n,
                                     negotiation=0, execution=20, run_id="b%s%d" % (radio, k),
                                     config="B", options={"channel": "wave"}, radio=radio))
            # intent: 10 fewer failures on the stack in every pair (no spread: no interval).
            for radio, extra in (("highway", 5), ("abstract", 15)):
                for k in range(3):
                    runs.append(dict(scenario="no-obstacle", density=15.0, predictor="intent",
                                     run=k + 1, vh=10.0, status="complete", success=[0.0] * 50,
                                     negotiation=0, execution=extra + k,
                                     run_id="i%s%d" % (radio, k), config="I",
                                     options={"channel": "wave"}, radio=radio))
            make_db(db, runs)
            con = sqlite3.connect(db)
            with con:
                for c in ("triggers", "trigger_checks", "checks_separated"):
                    con.execute("ALTER TABLE runs ADD COLUMN %s INTEGER" % c)
                # baseline triggers 100 / 110 / 120 on the abstraction, 110 / 121 / 120 on the
                # stack; 900 of 1000 checks separated, 910 on the stack's first run.
                for run_id, trig, sep in (("babstract0", 100, 900), ("babstract1", 110, 900),
                                          ("babstract2", 120, 900), ("bhighway0", 110, 910),
                                          ("bhighway1", 121, 900), ("bhighway2", 120, 900)):
                    con.execute("UPDATE runs SET triggers = ?, trigger_checks = 1000, "
                                "checks_separated = ? WHERE run_id = ?", (trig, sep, run_id))
                # Channel metrics of the baseline's runs: busy ratio b, delivery ratio
                # 0.7 - 5 b + 0.01 on the stack in the two bins of 300-600 m (1000 potential
                # receptions each), 1.0 in the bin at 0 m (outside the band).
                con.execute("CREATE TABLE channel_metrics (run_id TEXT, radio TEXT, metric TEXT, "
                            "lower REAL, upper REAL, count INTEGER, value REAL)")
                for run_id, busy in (("babstract0", 0.05), ("babstract1", 0.06),
                                     ("babstract2", 0.07), ("bhighway0", 0.04),
                                     ("bhighway1", 0.05), ("bhighway2", 0.06),
                                     ("bhighway3", 0.08)):
                    radio = run_id[1:-1]
                    pdr = 0.7 - 5.0 * busy + (0.01 if radio == "highway" else 0.0)
                    con.execute("INSERT INTO channel_metrics VALUES (?, ?, 'cbr_mean', NULL, "
                                "NULL, 1, ?)", (run_id, radio, busy))
                    for lower, ratio in ((0.0, 1.0), (300.0, pdr), (500.0, pdr)):
                        con.execute("INSERT INTO channel_metrics VALUES (?, ?, 'potential', ?, "
                                    "?, 1000, NULL)", (run_id, radio, lower, lower + 25.0))
                        con.execute("INSERT INTO channel_metrics VALUES (?, ?, 'pdr', ?, ?, ?, "
                                    "?)", (run_id, radio, lower, lower + 25.0,
                                           round(1000 * ratio), ratio))
            con.close()
            rows, _, _ = report.report(db, tmp, plots=False)
            base, intent = report.compare(rows, "radio")
            self.assertEqual(base["runs"], (3, 4))
            # busy -0.01 in each pair, so the raw delivery ratio is +0.06; at equal busy ratio
            # the stack's +0.01 remains (an exact fit: no interval)
            self.assertAlmostEqual(base["paired"]["busy"]["mean"], -0.01)
            self.assertAlmostEqual(base["paired"]["pdr_band"]["mean"], 0.06, places=6)
            d, ci, n = base["paired"]["pdr_at_load"]
            self.assertAlmostEqual(d, 0.01, places=6)
            self.assertAlmostEqual(ci, 0.0, places=6)
            self.assertEqual(n, 7, "every run of both, the unpaired one too")
            self.assertIsNone(intent["paired"]["pdr_at_load"], "no channel metrics")
            d = base["paired"]
            self.assertEqual(d["pairs"], 3, "RngRun 4 has no pair")
            self.assertEqual((d["ended"]["n"], d["ended"]["mean"], d["ended"]["positive"]),
                             (3, 0.0, 1))
            # sd 1 over three pairs: t(0.975, 2) / sqrt(3)
            self.assertAlmostEqual(d["ended"]["ci"], 4.302653 / math.sqrt(3), places=5)
            self.assertAlmostEqual(d["triggers"]["mean"], 7.0)
            self.assertEqual(d["triggers"]["positive"], 2)
            self.assertAlmostEqual(sum(d["triggers"]["relative"]), 0.2)
            self.assertAlmostEqual(d["separated"]["mean"], 0.01 / 3)
            self.assertEqual(d["separated"]["relative"], [], "a share has no relative difference")
            e = intent["paired"]["ended"]
            self.assertEqual((e["mean"], e["ci"], e["t"], e["positive"]), (-10.0, None, None, 0))
            self.assertEqual(intent["paired"]["triggers"]["n"], 0, "no triggers recorded")
            _, text, _ = report.report(db, tmp, plots=False, compare_names=["radio"])
            self.assertIn("#### radio compared run by run", text)
            self.assertIn("| highway - abstract | 3 | +0.0 ± 2.5 (1 of 3 +) |", text)
            self.assertIn("| +0.0600 (3 of 3 +) | +0.0100 ± 0.0000 (7 runs) |", text)
            self.assertIn("| -10.0 (0 of 3 +) |", text)
            rel = [60 / 61 - 1, 64 / 63 - 1, 0.0, 55 / 65 - 1, 56 / 66 - 1, 57 / 67 - 1]
            mean = sum(rel) / 6
            self.assertIn("ended coordinations, highway against abstract, pooled over 6 pairs "
                          "of every cell: %+.1f %%" % (100 * mean), text)
            self.assertIn("triggers (whole run), highway against abstract, pooled over 3 pairs",
                          text)

    def test_radio_of_an_older_database(self):
        """Before schema 3 the radio is read from the recorded options."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            base = dict(scenario="no-obstacle", density=15.0, predictor="intent", run=1, vh=1.0,
                        status="complete", success=[0.0], negotiation=0, execution=0)
            make_db(db, [dict(base, run_id="h", config="H",
                              options={"channel": "wave", "radio": "highway"}),
                         dict(base, run_id="s", config="S",
                              options={"channel": "wave", "radio": "stock"})],
                    radio_columns=False)
            rows, _, _ = report.report(db, tmp, plots=False)
            self.assertEqual(sorted(r["variant"] for r in rows), ["radio=highway", "radio=stock"])

    def test_penetration_kept_apart(self):
        """Runs that differ in the runs column penetration are separate groups, named by it,
        even under one configuration identifier; a database without the column names the
        recorded option."""
        base = dict(scenario="no-obstacle", density=15.0, predictor="intent-v2x", run=1,
                    vh=1.0, status="complete", success=[0.0], negotiation=0, execution=0)
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            make_db(db, [dict(base, run_id="p", config="P", penetration=0.5),
                         dict(base, run_id="q", config="P", penetration=1.0),
                         dict(base, run_id="q2", config="P", run=2, penetration=1.0)],
                    penetration_column=True)
            rows, text, _ = report.report(db, tmp, plots=False)
            self.assertEqual(sorted((r["variant"], r["runs"]) for r in rows),
                             [("penetration=0.5", 1), ("penetration=1", 2)])
            self.assertIn("| penetration=0.5 |", text)
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            make_db(db, [dict(base, run_id="p", config="P", options={"penetration": "0.25"}),
                         dict(base, run_id="q", config="Q", options={"penetration": "1"})],
                    radio_columns=False)
            rows, _, _ = report.report(db, tmp, plots=False)
            self.assertEqual(sorted(r["variant"] for r in rows),
                             ["penetration=0.25", "penetration=1"])

    def test_plots_written(self):
        """As a user runs it (the script finds Debian's packages itself)."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            make_db(db, study_runs())
            proc = subprocess.run([sys.executable, os.path.join(HERE, "report.py"), db, "--out",
                                   tmp], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  universal_newlines=True)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertIn("| 15 | baseline |", proc.stdout)
            for name in ("lane-change-offset-no-obstacle-d15", "lane-change-offset-obstacle-d25",
                         "successful-percent-obstacle", "successful-per-veh-h-no-obstacle"):
                for ext in ("png", "pdf"):
                    path = os.path.join(tmp, "%s.%s" % (name, ext))
                    self.assertGreater(os.path.getsize(path), 1000, path)


class ReportDatabases(unittest.TestCase):
    """Several databases reported together: one campaign run with two builds (the same
    configuration and run identifiers in both) stays two configurations, compared against the
    first database given."""

    @staticmethod
    def campaign(path, failures, pdr):
        """baseline, RngRun 1-3, 40 successful each, `failures[k]` execution failures; the
        delivery ratio `pdr` at 300-600 m (channel metrics under the same run identifiers)."""
        make_db(path, [dict(scenario="no-obstacle", density=15.0, predictor="baseline",
                            run=k + 1, vh=10.0, status="complete", success=[0.0] * 40,
                            negotiation=0, execution=n, run_id="b%d" % k, config="B",
                            options={"channel": "wave"}, radio="abstract")
                       for k, n in enumerate(failures)])
        for k in range(len(failures)):
            add_channel(path, "b%d" % k, "abstract", {300.0: (1000, round(1000 * pdr), 0)})

    def test_two_builds_compared(self):
        with tempfile.TemporaryDirectory() as tmp:
            old, new = os.path.join(tmp, "old.db"), os.path.join(tmp, "new.db")
            self.campaign(old, [20, 22, 24], 0.8)
            self.campaign(new, [18, 21, 21], 0.6)
            # "pre" is given first, though "fix" comes first in ascending order.
            rows, text, _ = report.report(["pre=" + old, "fix=" + new], tmp, plots=False,
                                          compare_names=["database"])
            self.assertEqual(sorted((r["variant"], r["runs"]) for r in rows),
                             [("database=fix", 3), ("database=pre", 3)], "not pooled")
            (c,) = report.compare(rows, "database")
            self.assertEqual((c["reference"], c["value"]), ("pre", "fix"))
            d = c["paired"]
            self.assertEqual(d["pairs"], 3)
            self.assertAlmostEqual(d["unsuccessful"]["mean"], -2.0)
            self.assertEqual(d["unsuccessful"]["positive"], 0)
            self.assertAlmostEqual(d["successful"]["mean"], 0.0)
            self.assertAlmostEqual(sum(d["unsuccessful"]["relative"]), -2 / 20 - 1 / 22 - 3 / 24)
            self.assertIn("| fix - pre | 3 |", text)
            # Each database's channel metrics, though the run identifiers are the same.
            with open(os.path.join(tmp, "channel-pdr.csv")) as f:
                pdr = {r["variant"]: (r["runs"], float(r["pdr"])) for r in csv.DictReader(f)}
            self.assertEqual(pdr, {"database=pre": ("3", 0.8), "database=fix": ("3", 0.6)})
            # The plots' categories in the order given too.
            (plot,) = [p for p in report.plot_sweeps(rows, tmp)
                       if p.name == "successful-percent-no-obstacle"]
            ticks = [t.get_text() for t in plot.figure.axes[0].get_xticklabels()]
            self.assertEqual(ticks, ["pre", "fix"])

    def test_labels(self):
        """Without LABEL=, the fewest trailing path components that differ; the same database
        twice, two with one label, one without a complete run: refused, with the reason."""
        with tempfile.TemporaryDirectory() as tmp:
            for d in ("a", "b"):
                os.mkdir(os.path.join(tmp, d))
                self.campaign(os.path.join(tmp, d, "outcomes.db"), [20, 22, 24], 0.8)
            a, b = (os.path.join(tmp, d, "outcomes.db") for d in ("a", "b"))
            self.assertEqual(report.database_labels([a, b]),
                             [("a/outcomes.db", a), ("b/outcomes.db", b)])
            self.assertEqual(report.database_labels([a, "x=" + b]), [("outcomes.db", a), ("x", b)])
            rows, _, _ = report.report([b, a], tmp, plots=False)
            (c,) = report.compare(rows, "database")
            self.assertEqual((c["reference"], c["value"]), ("b/outcomes.db", "a/outcomes.db"))
            self.assertEqual(c["paired"]["ended"]["mean"], 0.0)
            for args, message in (
                    ([a, os.path.join(tmp, "b", "..", "a", "outcomes.db")], "given twice"),
                    (["x=" + a, "x=" + b], "two databases labelled x"),
                    ([a, os.path.join(tmp, "none.db")], "no such database")):
                err = io.StringIO()
                with redirect_stderr(err), redirect_stdout(io.StringIO()):
                    self.assertEqual(report.main(args + ["--no-plots", "--out", tmp]), 1)
                self.assertIn(message, err.getvalue())
            running = os.path.join(tmp, "running.db")
            make_db(running, [dict(scenario="no-obstacle", density=15.0, predictor="baseline",
                                   run=1, vh=1.0, status="running", success=[], negotiation=0,
                                   execution=0, run_id="r", config="B")])
            with self.assertRaises(report.outcomes.OutcomeError) as e:
                report.report([a, running], tmp, plots=False)
            self.assertIn("running.db: no complete run", str(e.exception))


CHANNEL_SCHEMA = """
CREATE TABLE channel_metrics (run_id TEXT NOT NULL, radio TEXT NOT NULL, metric TEXT NOT NULL,
    lower REAL, upper REAL, count INTEGER NOT NULL, value REAL);
"""


def add_channel(path, run_id, radio, bins):
    """Adds channel_metrics rows as ChannelMetrics::GetRows writes them. bins: {lower:
    (potential, received, collision)} for 25 m bins; plus a run-wide row and a CBR one."""
    con = sqlite3.connect(path)
    with con:
        if not con.execute("SELECT name FROM sqlite_master WHERE name = 'channel_metrics'").fetchone():
            con.executescript(CHANNEL_SCHEMA)
        ins = "INSERT INTO channel_metrics VALUES (?, ?, ?, ?, ?, ?, ?)"
        con.execute(ins, (run_id, radio, "cbr_mean", None, None, 10, 0.3))
        for lo, (n, k, c) in bins.items():
            con.execute(ins, (run_id, radio, "potential", lo, lo + 25, n, n))
            con.execute(ins, (run_id, radio, "pdr", lo, lo + 25, k, k / n if n else None))
            con.execute(ins, (run_id, radio, "collision", lo, lo + 25, c, c / n if n else None))
            con.execute(ins, (run_id, radio, "irt_p95", lo, lo + 25, 5, 0.5))  # not a bin metric
    con.close()


class ReportChannel(unittest.TestCase):
    """The PDR-by-distance table from channel_metrics: pooled from the counts per radio."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.db = os.path.join(self.tmp.name, "o.db")
        base = dict(scenario="no-obstacle", density=25.0, predictor="intent", vh=1.0,
                    status="complete", success=[0.0], negotiation=0, execution=0)
        hw = {"radio": "highway"}
        make_db(self.db, [dict(base, run_id="h1", config="H", run=1, options=hw),
                          dict(base, run_id="h2", config="H", run=2, options=hw),
                          dict(base, run_id="s1", config="S", run=1,
                               options={"radio": "stock"})])
        # Highway, two runs: 0-25 m 9/10 and 21/30 (pooled 30/40, not the mean 0.8);
        # 75-100 m 10/10 and nothing: band 0-100 pooled 40/50. 100-125 m 1/4.
        add_channel(self.db, "h1", "highway", {0.0: (10, 9, 1), 75.0: (10, 10, 0),
                                                100.0: (4, 1, 3)})
        add_channel(self.db, "h2", "highway", {0.0: (30, 21, 2), 75.0: (0, 0, 0)})
        add_channel(self.db, "s1", "stock", {0.0: (8, 2, 6)})

    def tearDown(self):
        self.tmp.cleanup()

    def test_pooled_pdr_by_radio(self):
        rows, text, files = report.report(self.db, self.tmp.name, plots=False)
        self.assertIn("### packet delivery ratio by distance", text)
        # A database of this test's schema has no radio columns: the radio of the metrics labels
        # the columns.
        self.assertIn("no-obstacle 25 intent, highway", text)
        self.assertIn("no-obstacle 25 intent, stock", text)
        self.assertIn("| 0-100 | 0.800 | 0.250 |", text)  # 40/50 and 2/8
        self.assertIn("| 100-200 | 0.250 | - |", text)
        path = os.path.join(self.tmp.name, "channel-pdr.csv")
        self.assertIn(path, files)
        with open(path) as f:
            got = [r for r in csv.DictReader(f)]
        first = [r for r in got if r["radio"] == "highway" and r["from_m"] == "0.0"][0]
        self.assertEqual((first["potential"], first["runs"]), ("40", "2"))
        self.assertAlmostEqual(float(first["pdr"]), 0.75)
        self.assertAlmostEqual(float(first["collision"]), 3 / 40)
        self.assertEqual(first["below_sensitivity"], "0.0")

    def test_without_table_no_channel_section(self):
        db = os.path.join(self.tmp.name, "plain.db")
        make_db(db, study_runs())
        _, text, files = report.report(db, self.tmp.name, plots=False)
        self.assertNotIn("packet delivery ratio", text)
        self.assertFalse(any(f.endswith("channel-pdr.csv") for f in files))

    def test_merge_copies_channel_rows(self):
        out = os.path.join(self.tmp.name, "merged.db")
        outcomes.merge(out, [self.db])
        con = sqlite3.connect(out)
        n = con.execute("SELECT count(*) FROM channel_metrics WHERE run_id = 'h1'").fetchone()[0]
        con.close()
        self.assertEqual(n, 1 + 3 * 4)
        self.assertEqual(outcomes.summary(out)["channel_metrics"], 13 + 9 + 5)


def add_hist(path, run_id, radio, metric, bins):
    """Adds histogram rows of channel_metrics: bins [(lower, upper, count)]."""
    con = sqlite3.connect(path)
    with con:
        total = sum(b[2] for b in bins)
        for lo, hi, n in bins:
            con.execute("INSERT INTO channel_metrics VALUES (?, ?, ?, ?, ?, ?, ?)",
                        (run_id, radio, metric, lo, hi, n, n / total if total else None))
    con.close()


def add_latency_hist(path, run_id, metric, bins):
    """Adds histogram rows of the latency table (phase 'measured'): bins [(lower, upper,
    count)], upper None for an open last bin."""
    con = sqlite3.connect(path)
    with con:
        con.execute("CREATE TABLE IF NOT EXISTS latency (run_id TEXT NOT NULL, phase TEXT NOT "
                    "NULL, metric TEXT NOT NULL, lower REAL, upper REAL, count INTEGER NOT "
                    "NULL, value REAL)")
        total = sum(b[2] for b in bins)
        for lo, hi, n in bins:
            con.execute("INSERT INTO latency VALUES (?, 'measured', ?, ?, ?, ?, ?)",
                        (run_id, metric, lo, hi, n, n / total if total else None))
    con.close()


def sweep_runs():
    """A penetration sweep: no-obstacle, densities 15 and 25, baseline and intent-v2x,
    penetration 0, 0.5 and 1, two runs each of 10 vehicle-hours. Penetration 0 has no
    coordination; else run 1 has 6 + P (P = 10 x penetration, + 2 for intent-v2x)
    successful and 4 unsuccessful, run 2 one successful less."""
    runs = []
    for density in (15.0, 25.0):
        for predictor in ("baseline", "intent-v2x"):
            for pen in (0.0, 0.5, 1.0):
                for k in (1, 2):
                    ok = 0 if pen == 0 else 6 + int(10 * pen) + (2 if predictor != "baseline"
                                                                else 0) - (k - 1)
                    runs.append(dict(
                        run_id="%s-%g-%g-%d" % (predictor, density, pen, k),
                        config="%s-%g-%g" % (predictor, density, pen), scenario="no-obstacle",
                        density=density, predictor=predictor, run=k, vh=10.0,
                        status="complete", success=[0.1 * (i % 3) for i in range(ok)],
                        negotiation=0, execution=0 if pen == 0 else 4, penetration=pen,
                        options={"penetration": "%g" % pen, "channel": "wave"}))
    return runs


def legend_series(ax):
    """{label: (xs, ys, half-widths or None)} of the labelled series of an axes: error-bar
    lines, plain lines, histograms."""
    out = {}
    handles, labels = ax.get_legend_handles_labels()
    for h, label in zip(handles, labels):
        if hasattr(h, "lines"):  # ErrorbarContainer: (data line, caps, bar collections)
            line, _, bars = h.lines
            ci = None
            if bars:
                ci = [(seg[1][1] - seg[0][1]) / 2 for seg in bars[0].get_segments()]
            out[label] = (list(line.get_xdata()), list(line.get_ydata()), ci)
        elif hasattr(h, "get_xdata"):
            out[label] = (list(h.get_xdata()), list(h.get_ydata()), None)
        else:  # a histogram's polygon
            xy = h.get_xy()
            out[label] = (list(xy[:, 0]), list(xy[:, 1]), None)
    return out


class ReportPlots(unittest.TestCase):
    """The figures' content from a hand-made penetration sweep with channel metrics: series,
    points, intervals, axis labels and legends, one column wide, PNG and PDF."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.db = os.path.join(cls.tmp.name, "o.db")
        make_db(cls.db, sweep_runs(), penetration_column=True)
        for r in sweep_runs():
            if r["predictor"] != "intent-v2x":
                continue
            pen, k = r["penetration"], r["run"]
            # Nothing sent at penetration 0: no potential reception.
            if k == 1:
                bins = {0.0: (10, 9, 1), 25.0: (8, 4, 4)}
            else:
                bins = {0.0: (30, 21, 2), 25.0: (0, 0, 0)}
            add_channel(cls.db, r["run_id"], "highway",
                        bins if pen > 0 else {0.0: (0, 0, 0), 25.0: (0, 0, 0)})
            # Busy ratio per 0.05: run 1 (8 vehicles) 6 / 2 / 0 / 0, run 2 (4) 1 / 3 / 0 / 0.
            add_hist(cls.db, r["run_id"], "highway", "cbr_hist",
                     [(0.0, 0.05, 6 if k == 1 else 1), (0.05, 0.1, 2 if k == 1 else 3),
                      (0.1, 0.15, 0), (0.15, 0.2, 0)])
            # Intent ages at use (unequal bins), at 25 veh/km/lane with Intents only.
            if r["density"] == 25.0 and pen > 0:
                add_latency_hist(cls.db, r["run_id"], "intent_age_hist",
                                 [(0.0, 0.1, 6 if k == 1 else 2), (0.1, 0.2, 3 if k == 1 else 1),
                                  (0.2, 0.5, 1)])
        con = outcomes.connect(cls.db)
        try:
            groups = report.load_groups(con)
            cls.rows = report.summarize(groups)
            channel = report.load_channel(con, groups, cls.rows)
        finally:
            con.close()
        cls.out = os.path.join(cls.tmp.name, "r")
        os.makedirs(cls.out)
        cls.plots = {p.name: p for p in report.make_plots(groups, cls.rows, channel, cls.out)}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def axes(self, name):
        fig = self.plots[name].figure
        self.assertAlmostEqual(fig.get_size_inches()[0], 3.5, msg="one paper column wide")
        return fig.axes[0]

    def legend(self, name):
        legend = self.plots[name].figure.axes[1].get_legend()
        self.assertIsNotNone(legend, name + ": no legend")
        return [t.get_text() for t in legend.get_texts()]

    def test_files_png_and_pdf(self):
        self.assertEqual(sorted(self.plots), sorted([
            "successful-percent-no-obstacle", "successful-per-veh-h-no-obstacle",
            "lane-change-offset-no-obstacle-d15", "lane-change-offset-no-obstacle-d25",
            "channel-pdr", "channel-cbr", "intent-age"]))
        for p in self.plots.values():
            self.assertEqual([os.path.basename(f) for f in p.files],
                             [p.name + ".png", p.name + ".pdf"])
            with open(p.files[0], "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", p.files[0])
            with open(p.files[1], "rb") as f:
                self.assertEqual(f.read(5), b"%PDF-", p.files[1])
        _, _, files = report.report(self.db, self.out)
        for p in self.plots.values():
            for f in p.files:
                self.assertIn(f, files)
        self.assertIn(os.path.join(self.out, "intent-age.csv"), files)

    def test_sweep_against_penetration(self):
        by = {(r["predictor"], r["density"], r["axes"]["penetration"]): r for r in self.rows}
        lines = ["baseline, 15 veh/km/lane", "baseline, 25 veh/km/lane",
                 "intent-v2x, 15 veh/km/lane", "intent-v2x, 25 veh/km/lane"]
        ax = self.axes("successful-percent-no-obstacle")
        self.assertEqual(ax.get_xlabel(), "penetration (equipped vehicles) [%]")
        self.assertEqual(ax.get_ylabel(), "successful coordinations [%]")
        self.assertEqual(self.legend("successful-percent-no-obstacle"), lines)
        got = legend_series(ax)
        self.assertEqual(sorted(got), lines)
        for label, (xs, ys, ci) in got.items():
            # Penetration 0: no coordination ended, no percentage; the axis shows it still.
            self.assertEqual(xs, [50.0, 100.0], label)
        self.assertEqual(ax.get_xlim(), (-5.0, 105.0))
        xs, ys, ci = got["intent-v2x, 25 veh/km/lane"]
        # Penetration 1: 18 + 17 successful of 18 + 17 + 8 = 81.4 %.
        self.assertAlmostEqual(ys[1], 100 * 35 / 43)
        self.assertAlmostEqual(ci[1], by[("intent-v2x", 25.0, "1")]["percent_successful_ci"])
        ax = self.axes("successful-per-veh-h-no-obstacle")
        self.assertIn("[1/(veh h)]", ax.get_ylabel())
        got = legend_series(ax)
        self.assertEqual(sorted(got), lines)
        xs, ys, ci = got["baseline, 15 veh/km/lane"]
        self.assertEqual(xs, [0.0, 50.0, 100.0])
        # 0; 11 + 10 over 20 veh h; 16 + 15 over 20.
        for y, want in zip(ys, [0.0, 21 / 20, 31 / 20]):
            self.assertAlmostEqual(y, want)
        # Runs of 16 and 15 over 10 veh h each: the t interval of 1.6 and 1.5.
        self.assertAlmostEqual(ci[2], 12.7062 * 0.05, places=4)

    def test_offsets_per_density(self):
        ax = self.axes("lane-change-offset-no-obstacle-d25")
        self.assertEqual(ax.get_xlabel(), "intended - actual lane-change time [s]")
        self.assertEqual(ax.get_ylabel(), "probability density [1/s]")
        labels = sorted(legend_series(ax))
        self.assertEqual(labels, ["baseline (penetration=0.5), 21 lane changes",
                                  "baseline (penetration=1), 31 lane changes",
                                  "intent-v2x (penetration=0.5), 25 lane changes",
                                  "intent-v2x (penetration=1), 35 lane changes"])

    def test_pdr_by_distance(self):
        ax = self.axes("channel-pdr")
        self.assertEqual(ax.get_xlabel(), "sender-receiver distance at send time [m]")
        self.assertEqual(ax.get_ylabel(), "packet delivery ratio [-]")
        # Penetration 0 sent nothing: no line; the parts common to all lines in the title.
        self.assertEqual(ax.get_title(), "no-obstacle, intent-v2x, highway")
        got = legend_series(ax)
        self.assertEqual(sorted(got), ["15 veh/km/lane, penetration=0.5",
                                       "15 veh/km/lane, penetration=1",
                                       "25 veh/km/lane, penetration=0.5",
                                       "25 veh/km/lane, penetration=1"])
        xs, ys, ci = got["15 veh/km/lane, penetration=1"]
        self.assertEqual(xs, [12.5, 37.5])
        # 0-25 m: 9/10 and 21/30, pooled 30/40; residuals +1.5 and -1.5: SE = sqrt(4.5 / 2)
        # / 20 = 0.075, half-width 12.7062 x 0.075. 25-50 m: 4/8 (one run with receptions).
        self.assertAlmostEqual(ys[0], 0.75)
        self.assertAlmostEqual(ci[0], 12.7062 * 0.075, places=4)
        self.assertAlmostEqual(ys[1], 0.5)

    def test_busy_ratio_distribution(self):
        ax = self.axes("channel-cbr")
        self.assertEqual(ax.get_xlabel(), "channel busy ratio [%]")
        self.assertEqual(ax.get_ylabel(), "vehicles per bin [%]")
        got = legend_series(ax)
        self.assertEqual(len(got), 6, "every intent-v2x configuration, penetration 0 too")
        xs, ys, _ = got["15 veh/km/lane, penetration=1, 2 runs"]
        # Steps over the 4 bins (5 edges, the last height repeated): (6 + 1) / 12 in the
        # first, (2 + 3) / 12 in the second.
        self.assertEqual(xs, [0.0, 5.0, 10.0, 15.0, 20.0])
        for y, want in zip(ys, [700 / 12, 500 / 12, 0.0, 0.0, 0.0]):
            self.assertAlmostEqual(y, want)
        # Its interval in the first bin: R = 7/12, residuals 6 - 8 R = +4/3 and 1 - 4 R = -4/3,
        # SE = sqrt((32/9) / 2) / 6 = 2/9, half-width 12.7062 x 2/9 (x 100 %).
        bars = ax.containers
        self.assertEqual(len(bars), 6)
        first = bars[list(got).index("15 veh/km/lane, penetration=1, 2 runs")].lines[2][0]
        seg = first.get_segments()[0]
        self.assertAlmostEqual((seg[1][1] - seg[0][1]) / 2, 100 * 12.7062 * 2 / 9, places=2)

    def test_intent_age(self):
        ax = self.axes("intent-age")
        self.assertEqual(ax.get_xlabel(), "Intent age at use [s]")
        self.assertEqual(ax.get_ylabel(), "probability density [1/s]")
        self.assertEqual(ax.get_title(), "no-obstacle, 25 veh/km/lane, intent-v2x, highway")
        got = legend_series(ax)
        self.assertEqual(sorted(got), ["penetration=0.5, 2 runs", "penetration=1, 2 runs"])
        xs, ys, _ = got["penetration=1, 2 runs"]
        # Ages 6 / 3 / 1 and 2 / 1 / 1 in 0-0.1, 0.1-0.2, 0.2-0.5 s: shares 8/14, 4/14, 2/14
        # over widths 0.1, 0.1, 0.3 s.
        self.assertEqual(xs, [0.0, 0.1, 0.2, 0.5])
        for y, want in zip(ys, [8 / 14 / 0.1, 4 / 14 / 0.1, 2 / 14 / 0.3, 2 / 14 / 0.3]):
            self.assertAlmostEqual(y, want)

    def test_without_intent_age_rows(self):
        """No intent_age_hist rows: no Intent age figure, the others as before; no
        channel_metrics at all: no channel figure."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            make_db(db, sweep_runs()[:4])
            add_channel(db, sweep_runs()[2]["run_id"], "highway", {0.0: (10, 9, 1)})
            _, _, files = report.report(db, tmp)
            names = sorted(os.path.basename(f) for f in files)
            self.assertIn("channel-pdr.png", names)
            self.assertFalse([n for n in names if n.startswith("intent-age")], names)
            self.assertFalse([n for n in names if n.startswith("channel-cbr")], names)
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            make_db(db, sweep_runs()[:4])
            _, _, files = report.report(db, tmp)
            self.assertFalse([f for f in files if "channel" in f or "intent-age" in f], files)
            self.assertIn(os.path.join(tmp, "successful-percent-no-obstacle.pdf"), files)

    def test_one_run_histogram(self):
        """A configuration of one run has no interval: the histogram is drawn without one
        (matplotlib refuses error bars that are all NaN), on the ideal channel too, and the
        open last bin of the latency table (upper NULL) is drawn one bin wide."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "o.db")
            run = sweep_runs()[0]
            make_db(db, [run])
            add_latency_hist(db, run["run_id"], "intent_age_hist",
                             [(0.0, 0.1, 3), (0.1, 0.2, 5), (0.2, None, 2)])
            _, _, files = report.report(db, tmp)
            self.assertIn(os.path.join(tmp, "intent-age.png"), files)
            with open(os.path.join(tmp, "intent-age.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([(r["radio"], r["lower"], r["upper"], r["count"]) for r in rows],
                             [("ideal", "0.0", "0.1", "3"), ("ideal", "0.1", "0.2", "5"),
                              ("ideal", "0.2", "0.30000000000000004", "2")])


class Merge(unittest.TestCase):
    def test_merge_replaces_and_keeps_complete(self):
        runs = study_runs()
        with tempfile.TemporaryDirectory() as tmp:
            one, two, out = (os.path.join(tmp, n) for n in ("1.db", "2.db", "out.db"))
            make_db(one, [r for r in runs if r["config"] == "A"])
            # The same run a1 again, not complete: must not replace the complete one; b1 new.
            rerun = dict(runs[0], status="running", started="t1", success=[])
            make_db(two, [rerun] + [r for r in runs if r["run_id"] == "b1"])
            copied, skipped = outcomes.merge(out, [one, two])
            self.assertEqual((copied, skipped), (6, 1))
            copied, skipped = outcomes.merge(out, [one])  # again: replaced, not duplicated
            self.assertEqual((copied, skipped), (5, 0))
            s = outcomes.summary(out)
            self.assertEqual(s["runs"], {"running": 1, "complete": 4, "failed": 1})
            con = sqlite3.connect(out)
            n = con.execute("SELECT count(*) FROM coordinations WHERE run_id = 'a1'").fetchone()
            con.close()
            self.assertEqual(n[0], 70)

    def test_merge_tables_added_within_a_version(self):
        # A run with the shadow tables and runs without them merge either way round; a run
        # merged again without them loses its old shadow rows.
        runs = study_runs()
        with tempfile.TemporaryDirectory() as tmp:
            old, new, out1, out2 = (os.path.join(tmp, n) for n in ("o.db", "n.db", "1.db", "2.db"))
            make_db(old, [r for r in runs if r["config"] == "A"])
            make_db(new, [r for r in runs if r["run_id"] == "b1"])
            add_shadow(new, "b1", (1, 0, 0, 5), {0: "same"})
            for out, order in ((out1, [old, new]), (out2, [new, old])):
                outcomes.merge(out, order)
                con = sqlite3.connect(out)
                self.assertEqual(con.execute("SELECT count(*) FROM shadow_decisions").fetchone(),
                                 (1,))
                self.assertEqual(con.execute("SELECT count(*) FROM runs").fetchone(), (6,))
                con.close()
            again = os.path.join(tmp, "again.db")
            make_db(again, [r for r in runs if r["run_id"] == "b1"])
            outcomes.merge(out1, [again])
            con = sqlite3.connect(out1)
            self.assertEqual(con.execute("SELECT count(*) FROM shadow_checks").fetchone(), (0,))
            con.close()

    def test_refuses_foreign_database(self):
        with tempfile.TemporaryDirectory() as tmp:
            other = os.path.join(tmp, "other.db")
            con = sqlite3.connect(other)
            con.execute("CREATE TABLE t (x)")
            con.close()
            with open(other, "rb") as f:
                before = f.read()
            with self.assertRaises(outcomes.OutcomeError):
                outcomes.merge(other, [other])
            with open(other, "rb") as f:
                self.assertEqual(f.read(), before)


class Same(unittest.TestCase):
    """outcomes.py same: the same results whatever the circumstances; any other row is seen."""

    def test_same_and_differences(self):
        runs = [r for r in study_runs() if r["config"] in ("A", "B")]
        with tempfile.TemporaryDirectory() as tmp:
            a, b = os.path.join(tmp, "a.db"), os.path.join(tmp, "b.db")
            make_db(a, runs)
            # Made elsewhere and later: other parameters text, start time and wall time.
            make_db(b, [dict(r, started="t9", options={"db": "elsewhere.db"}) for r in runs])
            con = sqlite3.connect(b)
            con.executescript("ALTER TABLE runs ADD COLUMN wall_s REAL; UPDATE runs SET wall_s = 3")
            con.close()
            con = sqlite3.connect(a)
            con.executescript("ALTER TABLE runs ADD COLUMN wall_s REAL; UPDATE runs SET wall_s = 1")
            con.close()
            self.assertEqual(outcomes.differences(a, b), [])
            with redirect_stdout(io.StringIO()):
                self.assertEqual(outcomes.main(["same", a, b]), 0)

            con = sqlite3.connect(b)
            with con:
                con.execute("UPDATE coordinations SET actual_lc_time_s = 100.000000001 "
                            "WHERE run_id = 'a2' AND coordination_id = 3")
                con.execute("DELETE FROM messages WHERE run_id = 'b1'")
                con.execute("UPDATE runs SET vehicle_hours = 10.5 WHERE run_id = 'a3'")
            con.close()
            found = outcomes.differences(a, b)
            self.assertEqual(len(found), 3, found)
            self.assertIn("run a2, table coordinations: row 4 of 72 differs in actual_lc_time_s",
                          found[0])
            self.assertIn("run b1, table messages: 1 rows against 0", found[1])
            self.assertIn("run a3, table runs: row 1 of 1 differs in vehicle_hours", found[2])
            with redirect_stderr(io.StringIO()) as err:
                self.assertEqual(outcomes.main(["same", a, b]), 1)
            self.assertIn("actual_lc_time_s", err.getvalue())

            c = os.path.join(tmp, "c.db")
            make_db(c, runs[:-1])
            self.assertEqual(outcomes.differences(a, c), ["run b2 only in %s" % a])


class BuildFlavour(unittest.TestCase):
    """What speed-benchmark.py says of the build comes from the tree's CMake cache."""

    def test_flavours(self):
        with tempfile.TemporaryDirectory() as tmp:
            cache_dir = os.path.join(tmp, "build", "ns-3.37-optimized", "cmake-cache")
            self.assertTrue(campaign.build_flavour("optimized", tmp).startswith("unknown"))
            os.makedirs(cache_dir)
            for pgo, lto, want in (("", "OFF", "ordinary"),
                                   ("use", "ON", "profile-guided and link-time optimised"),
                                   ("use", "OFF", "profile-guided optimised"),
                                   ("", "ON", "link-time optimised"),
                                   ("generate", "OFF", "instrumented for profiling (slow)")):
                with open(os.path.join(cache_dir, "CMakeCache.txt"), "w") as f:
                    f.write("CMAKE_BUILD_TYPE:STRING=release\n"
                            "INTENT_SHARING_PGO:STRING=%s\n"
                            "INTENT_SHARING_PGO_DIR:PATH=/x\n"
                            "INTENT_SHARING_LTO:BOOL=%s\n" % (pgo, lto))
                got = campaign.build_flavour("optimized", tmp)
                self.assertTrue(got.startswith(want), (pgo, lto, got))



class SlurmQueue(unittest.TestCase):
    """Whether a SLURM job is still queued, from a stand-in squeue on the PATH."""

    def check(self, script, want):
        with tempfile.TemporaryDirectory() as tmp:
            if script is not None:
                path = os.path.join(tmp, "squeue")
                with open(path, "w") as f:
                    f.write("#!/bin/sh\n" + script)
                os.chmod(path, 0o755)
            old = os.environ["PATH"]
            os.environ["PATH"] = tmp  # only the stand-in (or nothing) to find
            try:
                self.assertEqual(campaign.slurm_job_queued("42", timeout=5), want, script)
            finally:
                os.environ["PATH"] = old

    def test_states(self):
        self.check('[ "$3" = 42 ] && echo RUNNING\n', True)
        self.check('[ "$3" = 42 ] && echo PENDING\necho PENDING\n', True)
        self.check("exit 0\n", False)  # left the queue: nothing listed
        self.check("echo RUNNING; exit 1\n", False)  # squeue's error: job unknown
        self.check(None, True)  # no squeue here: trust what the caller has


FAKE_PROGRAM = textwrap.dedent("""\
    #!/usr/bin/env python3
    # Stands in for highway-intent: writes one complete run; while the marker file exists,
    # RngRun 2 fails (exit 1) and RngRun 3 is killed after writing its `running` row.
    import json, os, signal, sqlite3, sys
    sys.path.insert(0, {here!r})
    import test_scenarios
    opts = dict(a[2:].split("=", 1) for a in sys.argv[1:])
    broken = os.path.exists({marker!r})
    if broken and opts["RngRun"] == "2":
        sys.exit(1)
    run = dict(run_id="r" + "-".join(sorted(opts.values())), config=opts["predictor"],
               scenario=opts["scenario"], density=float(opts["density"]),
               predictor=opts["predictor"], run=int(opts["RngRun"]), vh=1.0,
               status="complete", success=[0.0], negotiation=0, execution=1,
               options={{k: v for k, v in opts.items() if k not in ("scenario", "density",
                                                                   "predictor", "RngRun")}})
    if broken and opts["RngRun"] == "3":
        test_scenarios.make_db(opts["db"], [dict(run, status="running")])
        os.kill(os.getpid(), signal.SIGKILL)
    test_scenarios.make_db(opts["db"], [run])
""")


class LocalCampaign(unittest.TestCase):
    def test_grid(self):
        runs = campaign.expand(campaign.DEFAULT_GRID)
        self.assertEqual(len(runs), 2 * 2 * 2 * 5)
        self.assertEqual(len({n for n, _ in runs}), len(runs))
        name, args = runs[0]
        self.assertTrue(name.startswith("no-obstacle_d15_baseline_r1_"))
        self.assertIn("--db=outcomes.db", args)
        grid = dict(campaign.DEFAULT_GRID, axes=["dPred=400,600"], set=["duration=5"])
        runs = campaign.expand(grid)
        self.assertEqual(len(runs), 80)
        self.assertIn("--duration=5", runs[0][1])
        self.assertIn("--dPred=400", runs[0][1])
        with self.assertRaises(campaign.CampaignError):
            campaign.expand(dict(grid, set=["dPred=500"]))

    def test_study_axes(self):
        """The axes of a mixed-fleet study are axes like any other: every combination once,
        each option passed to the program as given."""
        axes = ["penetration=0,0.25,0.5,0.75,1", "dataRate=6,12,18",
                "intentPolicy=tracking,periodic", "intentRate=2,10"]
        grid = dict(campaign.DEFAULT_GRID, scenarios=["no-obstacle"], densities=["15", "25"],
                    predictors=["baseline", "intent-v2x"], runs=[1, 2], axes=axes)
        runs = campaign.expand(grid)
        self.assertEqual(len(runs), 2 * 2 * 5 * 3 * 2 * 2 * 2)
        self.assertEqual(len({n for n, _ in runs}), len(runs))
        combos = set()
        for _, args in runs:
            opts = dict(a[2:].split("=", 1) for a in args)
            combos.add(tuple(opts[k] for k in ("density", "predictor", "penetration",
                                                "dataRate", "intentPolicy", "intentRate",
                                                "RngRun")))
        self.assertEqual(len(combos), len(runs))
        self.assertEqual({c[2] for c in combos}, {"0", "0.25", "0.5", "0.75", "1"})
        self.assertEqual({c[4] for c in combos}, {"tracking", "periodic"})
        name, args = runs[0]
        self.assertTrue(name.startswith("no-obstacle_d15_baseline_penetration-0_dataRate-6_"
                                        "intentPolicy-tracking_intentRate-2_r1_"), name)
        self.assertEqual(args[3:7], ["--penetration=0", "--dataRate=6",
                                     "--intentPolicy=tracking", "--intentRate=2"])
        with tempfile.TemporaryDirectory() as tmp:
            d = os.path.join(tmp, "c")
            out, err = io.StringIO(), io.StringIO()
            with redirect_stdout(out), redirect_stderr(err):
                rc = campaign.main(["run", d, "--dry-run", "--scenarios", "no-obstacle",
                                    "--densities", "15", "25", "--predictors", "baseline",
                                    "intent-v2x", "--runs", "1", "2"]
                                   + [x for a in axes for x in ("--axis", a)])
            self.assertEqual(rc, 0)
            lines = out.getvalue().splitlines()
            self.assertEqual(len(lines), len(runs))
            self.assertIn("highway-intent --scenario=no-obstacle --density=25 "
                          "--predictor=intent-v2x --penetration=0.75 --dataRate=18 "
                          "--intentPolicy=periodic --intentRate=10 --RngRun=2 --db=outcomes.db",
                          out.getvalue())
            self.assertIn("%d runs (dry run" % len(runs), err.getvalue())
            self.assertFalse(os.path.exists(d), "a dry run writes nothing")

    def test_resume_status_merge(self):
        with tempfile.TemporaryDirectory() as tmp:
            marker = os.path.join(tmp, "fail-run-2")
            open(marker, "w").close()
            program = os.path.join(tmp, "fake-highway-intent")
            with open(program, "w") as f:
                f.write(FAKE_PROGRAM.format(here=HERE, marker=marker))
            os.chmod(program, os.stat(program).st_mode | stat.S_IEXEC)
            d = os.path.join(tmp, "c")
            argv = ["run", d, "--binary", program, "--scenarios", "no-obstacle",
                    "--densities", "15", "--predictors", "baseline", "intent", "--runs", "1",
                    "2", "3", "--jobs", "2"]
            err = io.StringIO()
            with redirect_stderr(err):
                rc = campaign.main(argv)
            self.assertEqual(rc, 1, "four runs fail")
            self.assertIn("[6/6]", err.getvalue())
            out = io.StringIO()
            with redirect_stdout(out):
                self.assertEqual(campaign.main(["status", d]), 3)
            self.assertIn("6 runs: 2 complete, 0 running, 2 interrupted, 2 failed, 0 missing",
                          out.getvalue())
            os.remove(marker)
            err = io.StringIO()
            with redirect_stderr(err):
                rc = campaign.main(["run", d])  # resumes: only the failed and killed runs
            self.assertEqual(rc, 0)
            self.assertIn("6 runs, 2 complete, 4 to run", err.getvalue())
            self.assertEqual(outcomes.summary(os.path.join(d, "outcomes.db"))["runs"]["complete"],
                             6)
            with redirect_stderr(io.StringIO()):
                self.assertEqual(campaign.main(["run", d, "--densities", "25"]), 2,
                                 "another grid in the same directory is refused")


    def test_cost(self):
        """campaign.py cost: the CPU per configuration from the runs' cost lines and their
        databases (warm-up and measured durations), and the ratio between an option's values
        paired by RngRun; a run without a cost line is left out; an option that tells no
        configurations apart is refused."""
        fake = textwrap.dedent("""\
            #!/usr/bin/env python3
            # Stands in for highway-intent: one complete run; the stack costs 8 times the
            # abstraction after the warm-up, RngRun r times 1; RngRun 3 prints no cost line.
            import os, sqlite3, sys
            sys.path.insert(0, {here!r})
            import test_scenarios
            opts = dict(a[2:].split("=", 1) for a in sys.argv[1:])
            run = dict(run_id="r" + "-".join(sorted(opts.values())), config=opts["radio"],
                       scenario=opts["scenario"], density=float(opts["density"]),
                       predictor=opts["predictor"], run=int(opts["RngRun"]), vh=1.0,
                       status="complete", success=[0.0], negotiation=0, execution=1,
                       options={{"radio": opts["radio"]}}, radio=opts["radio"])
            test_scenarios.make_db(opts["db"], [run])
            con = sqlite3.connect(opts["db"])
            with con:
                con.execute("ALTER TABLE runs ADD COLUMN warmup_s REAL")
                con.execute("ALTER TABLE runs ADD COLUMN duration_s REAL")
                con.execute("UPDATE runs SET warmup_s = ?, duration_s = ?",
                            (float(opts["warmup"]), float(opts["duration"])))
            con.close()
            k = 8.0 if opts["radio"] == "highway" else 1.0
            measured = k * float(opts["duration"]) * int(opts["RngRun"])
            warm = 0.5 * k * float(opts["warmup"])
            if opts["RngRun"] != "3":
                print("cost: wall 1.0 s, CPU %.2f s; after the warm-up wall 0.5 s, CPU %.2f s, "
                      "real-time factor 2.00 (wall), 2.00 (CPU)" % (warm + measured, measured))
        """)
        with tempfile.TemporaryDirectory() as tmp:
            program = os.path.join(tmp, "fake-highway-intent")
            with open(program, "w") as f:
                f.write(fake.format(here=HERE))
            os.chmod(program, os.stat(program).st_mode | stat.S_IEXEC)
            d = os.path.join(tmp, "c")
            with redirect_stderr(io.StringIO()):
                rc = campaign.main(["run", d, "--binary", program, "--scenarios", "no-obstacle",
                                    "--densities", "15", "--predictors", "baseline", "--runs",
                                    "1", "2", "3", "--set", "duration=100", "--set", "warmup=20",
                                    "--axis", "radio=abstract,highway", "--jobs", "2"])
            self.assertEqual(rc, 0)
            out = io.StringIO()
            with redirect_stdout(out):
                self.assertEqual(campaign.main(["cost", d, "--compare", "radio"]), 0)
            text = out.getvalue()
            lines = {line.split()[0]: line for line in text.splitlines() if "radio=" in line}
            # abstraction: 110 and 210 CPU s, warm-up 0.5 CPU s/s, then 1 and 2 (median 1.5)
            self.assertRegex(lines["radio=abstract"],
                             r" 2 +160 \(110-210\) +0\.500 \(0\.500-0\.500\) +"
                             r"1\.500 \(1\.000-2\.000\)$")
            self.assertRegex(lines["radio=highway"], r" 2 +1280 \(880-1680\) +4\.000 ")
            self.assertIn("all: 4 runs, %.2f CPU hours" % ((110 + 210 + 880 + 1680) / 3600.0),
                          text)
            self.assertIn("highway / abstract: 8.00 (8.00-8.00) over 2 pairs", text)
            err = io.StringIO()
            with redirect_stdout(io.StringIO()), redirect_stderr(err):
                self.assertEqual(campaign.main(["cost", d, "--compare", "warmup"]), 2)
            self.assertIn("no configurations differ in it alone", err.getvalue())


def load_speed_benchmark():
    import importlib.util
    spec = importlib.util.spec_from_file_location("speed_benchmark",
                                                  os.path.join(HERE, "speed-benchmark.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class SpeedBenchmark(unittest.TestCase):
    def test_cost_line_and_failure(self):
        sb = load_speed_benchmark()
        with tempfile.TemporaryDirectory() as tmp:
            program = os.path.join(tmp, "fake")
            with open(program, "w") as f:
                f.write(textwrap.dedent("""\
                    #!/bin/sh
                    case "$*" in *--radio=stock*) echo "the stock run fails" >&2; exit 3;; esac
                    echo "vehicles: 750 (600 cars, 150 trucks), warm-up 5 s, measured 5 s"
                    echo "cost: wall 90.50 s, CPU 80.25 s; after the warm-up wall 45.00 s, CPU 40.00 s, real-time factor 0.11 (wall), 0.12 (CPU)"
                    """))
            os.chmod(program, os.stat(program).st_mode | stat.S_IEXEC)
            r = sb.run(program, ["--radio=highway"])
            self.assertEqual((r["vehicles"], r["cpu"], r["wall"], r["rtf_cpu"]),
                             (750, 40.0, 45.0, 0.125))
            self.assertIn("--db=", r["cmd"])
            self.assertGreater(r["max_rss_mb"], 0.0)
            with self.assertRaises(SystemExit) as e:
                sb.run(program, ["--radio=stock"])
            self.assertIn("the stock run fails", str(e.exception.code))

    def test_ideal_reference_has_no_radio(self):
        """--radios ideal runs the ideal channel with the Intents sent as over the air: no
        --radio, the rest of the run the same."""
        sb = load_speed_benchmark()
        args = sb.argparse.Namespace(density=25.0, warmup=5.0, duration=10.0, run=1, extra=[])
        wave = sb.options(args, 5000.0, "intent-v2x", "abstract")
        ideal = sb.options(args, 5000.0, "intent-v2x", "ideal")
        self.assertIn("--channel=wave", wave)
        self.assertIn("--radio=abstract", wave)
        self.assertIn("--channel=ideal", ideal)
        self.assertFalse(any(o.startswith("--radio") for o in ideal), ideal)
        self.assertIn("--ns3::MscmApplication::SendIntents=true", ideal, "Intents as on air")
        self.assertEqual([o for o in wave if not o.startswith(("--channel", "--radio"))],
                         [o for o in ideal if o not in ("--channel=ideal",
                                                        "--ns3::MscmApplication::SendIntents=true")])

    def test_breakdown_categories(self):
        sb = load_speed_benchmark()
        expect = {
            "ns3::TrafficStepper::Step(ns3::TrafficState&)": "traffic",
            "ns3::MobilModel::Evaluate": "traffic",
            "ns3::IntentV2xPredictor::Plan(ns3::TrafficState const&, unsigned int)": "prediction and trigger",
            "ns3::TriggerCheck::Check": "prediction and trigger",
            "ns3::MscmApplication::HandleRead(ns3::Ptr<ns3::Socket>)": "protocol",
            "ns3::MscmCodec::Deserialize": "protocol",
            "ns3::HighwayWifiChannel::Send": "radio",
            "ns3::InterferenceHelper::Add": "radio",
            "ns3::YansWifiPhy::StartTx": "radio",
            "ns3::AbstractWifiChannel::Transmit": "radio",
            "ns3::DcfBackoff::GetEnd": "radio",
            "ns3::DefaultSimulatorImpl::ProcessOneEvent": "ns-3 core (events, packets, tags, memory)",
            "malloc": "ns-3 core (events, packets, tags, memory)",
        }
        for symbol, category in expect.items():
            self.assertEqual(sb.classify(symbol), category, symbol)


if __name__ == "__main__":
    unittest.main()
