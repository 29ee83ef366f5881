#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Tests of scenarios/calibrate.py: the objective on hand-made databases, resuming a study with a
stand-in program, the search finding a known minimum, the profile export and the SLURM script;
and, where the default build exists, highway-intent reading profiles. Run by the root ./test.py;
alone: /usr/bin/python3 -m unittest scenarios.test_calibrate
"""

import glob
import io
import json
import math
import os
import shlex
import socket
import sqlite3
import stat
import subprocess
import sys
import tempfile
import textwrap
import unittest
from contextlib import redirect_stderr, redirect_stdout

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import calibrate  # noqa: E402
import campaign  # noqa: E402
import report  # noqa: E402
import test_scenarios  # noqa: E402


def cell_run(run_id, density, predictor, rng, vh, ok, bad, options=None):
    """A complete run of one cell for test_scenarios.make_db: ok successful and bad
    unsuccessful (execution failed) coordinations over vh vehicle-hours."""
    return dict(run_id=run_id, config="%g-%s" % (density, predictor), scenario="no-obstacle",
                density=float(density), predictor=predictor, run=rng, vh=vh, status="complete",
                success=[0.0] * ok, negotiation=0, execution=bad, options=options or {})


class Objective(unittest.TestCase):
    def test_hand_worked(self):
        """Cells at the published rates give only the percentage terms; the 25 veh/km/lane
        intent-v2x cell is pooled over two seeds and off by a factor 2 in both rates."""
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "outcomes.db")
            runs = [
                # 41 / 31 over 10 veh-h: 4.1 and 3.1 per veh-h, 56.94 % (published 57.3).
                cell_run("a", 15, "baseline", 1, 10.0, 41, 31),
                # 44 / 7 over 10: 4.4 and 0.7, 86.27 % (85.2).
                cell_run("b", 15, "intent-v2x", 1, 10.0, 44, 7),
                # 51 / 52 over 10: 5.1 and 5.2, 49.51 % (41.0).
                cell_run("c", 25, "baseline", 1, 10.0, 51, 52),
                # seeds 1 and 2, 10 + 30 veh-h, 124 + 372 successful, 32 + 96 unsuccessful:
                # 12.4 and 3.2 per veh-h (2 x 6.2, 2 x 1.6), 79.49 % (79.1).
                cell_run("d1", 25, "intent-v2x", 1, 10.0, 124, 32),
                cell_run("d2", 25, "intent-v2x", 2, 30.0, 372, 96),
            ]
            test_scenarios.make_db(db, runs)
            cells = calibrate.cell_figures(db)
            self.assertEqual(sorted(cells), sorted(calibrate.CELLS))
            d = cells[(25.0, "intent-v2x")]
            self.assertEqual((d["runs"], d["successful"], d["unsuccessful"]), (2, 496, 128))
            self.assertAlmostEqual(d["successful_per_veh_h"], 12.4)
            value, terms = calibrate.objective(cells)
            # --score prints it, with the pooled cells against the published ones.
            rc, out, err = quiet(calibrate.main, ["--score", db])
            self.assertEqual(rc, 0, err)
            self.assertIn("outcomes.db: objective %.4f" % value, out)
            self.assertIn("| 25 intent-v2x | 2 | 79.5 (79.1) | 12.40 (6.2) | 3.20 (1.6) |", out)
            # Each database its own: here the published rates in the last cell.
            other = os.path.join(tmp, "other.db")
            test_scenarios.make_db(other, runs[:3] + [
                cell_run("d3", 25, "intent-v2x", 1, 10.0, 62, 16)])
            rc, out, err = quiet(calibrate.main, ["--score", db, other])
            self.assertEqual(rc, 0, err)
            self.assertIn("outcomes.db: objective %.4f" % value, out)
            self.assertIn("other.db: objective %.4f" % (value - 2 * math.log(2) ** 2), out)
            self.assertIn("| 25 intent-v2x | 1 | 79.5 (79.1) | 6.20 (6.2) | 1.60 (1.6) |", out)
            # Without a cell: refused, naming the database and the cell.
            three = os.path.join(tmp, "three.db")
            test_scenarios.make_db(three, runs[:2] + runs[3:])
            rc, out, err = quiet(calibrate.main, ["--score", three])
            self.assertEqual((rc, out), (2, ""))
            self.assertIn("three.db: no complete no-obstacle run of density 25, baseline", err)
        pct = {"15 baseline": (41 / 72, 57.3), "15 intent-v2x": (44 / 51, 85.2),
               "25 baseline": (51 / 103, 41.0), "25 intent-v2x": (496 / 624, 79.1)}
        expected = sum((100 * share - pub) ** 2 / 100 for share, pub in pct.values())
        expected += 2 * math.log(2) ** 2
        self.assertAlmostEqual(value, expected, places=9)
        # ((56.944 - 57.3) / 10)^2 = 0.0012642, by hand.
        self.assertAlmostEqual(terms["15 baseline"]["terms"][0], 0.0012642, places=6)
        self.assertAlmostEqual(terms["15 baseline"]["terms"][1], 0.0, places=12)
        self.assertAlmostEqual(terms["25 intent-v2x"]["terms"][1], math.log(2) ** 2, places=12)
        # ((49.515 - 41.0) / 10)^2 = 0.72498.
        self.assertAlmostEqual(terms["25 baseline"]["terms"][0], 0.72498, places=5)

    def test_zero_counts_and_missing_cell(self):
        """A count of 0 counts as half a coordination; a cell without runs is an error."""
        cells = {k: {"runs": 1, "vehicle_hours": 10.0, "successful": 10, "unsuccessful": 10,
                     "successful_per_veh_h": 1.0, "unsuccessful_per_veh_h": 1.0,
                     "percent_successful": 50.0} for k in calibrate.CELLS}
        cells[(15.0, "intent-v2x")].update(unsuccessful=0, unsuccessful_per_veh_h=0.0,
                                           percent_successful=100.0)
        _, terms = calibrate.objective(cells)
        t = terms["15 intent-v2x"]
        self.assertAlmostEqual(t["bad"], 0.05)
        self.assertAlmostEqual(t["percent"], 100 * 10 / 10.5)
        self.assertAlmostEqual(t["terms"][2], math.log(0.05 / 0.7) ** 2)
        del cells[(25.0, "baseline")]
        with self.assertRaises(calibrate.CalibrationError):
            calibrate.objective(cells)

    def test_published_figures_are_the_report_s(self):
        """The target is report.PUBLISHED, intent-v2x standing for the published intent
        sharing."""
        cells = {}
        for density, predictor in calibrate.CELLS:
            ok, bad, pct = report.PUBLISHED[(density, calibrate.PUBLISHED_AS[predictor])]
            cells[(density, predictor)] = {
                "runs": 1, "vehicle_hours": 1.0, "successful": 1, "unsuccessful": 1,
                "successful_per_veh_h": ok, "unsuccessful_per_veh_h": bad,
                "percent_successful": pct}
        self.assertEqual(calibrate.objective(cells)[0], 0.0)


class SearchSpace(unittest.TestCase):
    def test_table_and_options(self):
        """Every parameter's range and reason stand in the docstring's table and in the
        manual; the defaults give the options of scenarios/profiles/study-text.profile."""
        with open(os.path.join(ROOT, "doc", "intent-sharing.rst")) as f:
            manual = f.read()
        for p in calibrate.SPACE:
            self.assertIn(p.describe(), calibrate.__doc__, p.name)
            self.assertIn(p.why, calibrate.__doc__, p.name)
            self.assertTrue("``%s``" % p.name in manual, "%s: not in the manual" % p.name)
            self.assertTrue(p.describe() in manual, "%s: its range is not in the manual" % p.name)
        cfg = dict(calibrate.DEFAULTS, set=[])
        options = calibrate.trial_options(cfg, calibrate.default_values(cfg))
        self.assertEqual(calibrate.read_profile(os.path.join(calibrate.PROFILES,
                                                             "study-text.profile")), options)
        self.assertIn("--ns3::CoordinationController::CheckInterval=0.1s", options)
        self.assertFalse(any(o.startswith("--intentRate") for o in options))

    def test_pinning_and_rate(self):
        """--set of a searched option pins it; the rate belongs to the periodic policy."""
        cfg = dict(calibrate.DEFAULTS, set=["directions=both", "intentPolicy=periodic"])
        names = [p.name for p in calibrate.searched(cfg)]
        self.assertNotIn("directions", names)
        values = calibrate.default_values(cfg)
        self.assertNotIn("directions", values)
        self.assertIn("intentRate", values)
        with self.assertRaises(calibrate.CalibrationError):
            calibrate.check_settings(dict(calibrate.DEFAULTS,
                                          set=["ns3::HighwayTraffic::CarPoliteness=0"]))


# Stands in for highway-intent: writes one complete run whose figures follow its options, and
# appends its command line to a log.
FAKE_PROGRAM = textwrap.dedent("""\
    #!/usr/bin/env python3
    import hashlib, json, os, sys
    sys.path.insert(0, {here!r})
    import test_scenarios
    opts = dict(a[2:].split("=", 1) for a in sys.argv[1:])
    with open({log!r}, "a") as f:
        f.write(json.dumps(sys.argv[1:]) + "\\n")
    p = float(opts["ns3::HighwayTraffic::CarPoliteness"])
    ok = int(round(40 + 20 * p + float(opts["density"]) + int(opts["RngRun"])))
    run = dict(run_id=hashlib.sha1(" ".join(sys.argv[1:]).encode()).hexdigest(),
               config=opts["predictor"] + opts["density"], scenario=opts["scenario"],
               density=float(opts["density"]), predictor=opts["predictor"],
               run=int(opts["RngRun"]), vh=10.0, status="complete", success=[0.0] * ok,
               negotiation=0, execution=30,
               options={{k: v for k, v in opts.items() if k not in ("scenario", "density",
                                                                   "predictor", "RngRun")}})
    test_scenarios.make_db(opts["db"], [run])
""")


def quiet(function, *args, **kw):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        rc = function(*args, **kw)
    return rc, out.getvalue(), err.getvalue()


class Resume(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.log = os.path.join(self.tmp.name, "invocations.log")
        self.program = os.path.join(self.tmp.name, "fake-highway-intent")
        with open(self.program, "w") as f:
            f.write(FAKE_PROGRAM.format(here=HERE, log=self.log))
        os.chmod(self.program, os.stat(self.program).st_mode | stat.S_IEXEC)
        self.dir = os.path.join(self.tmp.name, "cal")
        self.argv = [self.dir, "--binary", self.program, "--seeds", "2", "--length", "1000",
                     "--duration", "10", "--warmup", "5"]

    def tearDown(self):
        self.tmp.cleanup()

    def invocations(self):
        if not os.path.exists(self.log):
            return []
        with open(self.log) as f:
            return [json.loads(line) for line in f]

    def test_finished_trial_not_rerun(self):
        rc, out, err = quiet(calibrate.main, self.argv + ["--budget", "1"])
        self.assertEqual(rc, 0, err)
        runs = self.invocations()
        self.assertEqual(len(runs), 8, "four cells x two seeds")
        self.assertIn("--ns3::HighwayTraffic::CarPoliteness=0.2", runs[0], "the defaults first")
        self.assertIn("--channel=wave", runs[0])
        self.assertIn("--radio=abstract", runs[0])
        self.assertIn("| 0 | complete |", out)
        self.assertIn("reduced scale", out)
        # The same command again: the budget is reached, nothing runs.
        rc, out, err = quiet(calibrate.main, self.argv + ["--budget", "1"])
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(self.invocations()), 8)
        # A larger budget: one more trial, its own eight runs.
        rc, out, err = quiet(calibrate.main, self.argv + ["--budget", "2"])
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(self.invocations()), 16)
        self.assertEqual(len(glob.glob(os.path.join(self.dir, "trials", "trial-*"))), 2)
        # Other settings in the same directory are refused.
        rc, _, err = quiet(calibrate.main, [self.dir, "--seeds", "3"])
        self.assertEqual(rc, 2)
        self.assertIn("seeds=2", err)

    def test_interrupted_trial_resumes_its_runs(self):
        calls = []

        def interrupting(c, todo, jobs):
            calls.append([n for n, _ in todo])
            if len(calls) == 2:
                return 130  # Ctrl-C during RngRun 2
            return campaign.run_local(c, todo, jobs)

        rc, _, err = quiet(calibrate.main, self.argv + ["--budget", "1"], runner=interrupting)
        self.assertEqual(rc, 130, err)
        self.assertIn("queued again", err)
        self.assertEqual(len(self.invocations()), 4, "RngRun 1 of the four cells")
        # The trial's campaign counts its complete runs, not those it was not asked to run.
        self.assertIn("campaign: 8 runs, 0 complete, 4 to run", err)
        rc, out, err = quiet(calibrate.main, self.argv + ["--budget", "1"])
        self.assertEqual(rc, 0, err)
        self.assertIn("campaign: 8 runs, 4 complete, 4 to run", err)
        again = self.invocations()[4:]
        self.assertEqual(len(again), 4, "only RngRun 2 runs again")
        self.assertTrue(all("--RngRun=2" in a for a in again))
        self.assertIn("| 0 | fail (interrupted) |", out)
        self.assertIn("| 1 | complete |", out)
        self.assertEqual(len(glob.glob(os.path.join(self.dir, "trials", "trial-*"))), 1)

    def test_export_round_trip(self):
        rc, _, err = quiet(calibrate.main, self.argv + ["--budget", "2"])
        self.assertEqual(rc, 0, err)
        path = os.path.join(self.tmp.name, "fitted.profile")
        rc, _, err = quiet(calibrate.main, [self.dir, "--export", path])
        self.assertEqual(rc, 0, err)
        st = calibrate.Study(self.dir).load()
        best = st.optuna_study(create=False).best_trial
        with open(path) as f:
            lines = [x for x in f.read().splitlines() if x and not x.startswith("#")]
        options = calibrate.trial_options(st.cfg, best.params)
        self.assertEqual(calibrate.read_profile(path),
                         options + ["--channel=wave", "--radio=abstract"])
        self.assertEqual(len(lines), len(options) + 2)
        for line in lines[:len(options)]:
            self.assertIn("  # trial %d, objective %.4f, study %s, " % (
                best.number, best.value, st.dir), line)
        with open(path) as f:
            self.assertIn("reduced scale: 1 km road, 10 s measured after a 5 s warm-up",
                          f.read())
        # The values read back are the trial's, so a run with the profile is the trial's run.
        trial_dir = st.trial_dir(best.user_attrs["dir"])
        with open(os.path.join(trial_dir, "campaign.json")) as f:
            grid = json.load(f)["grid"]
        self.assertTrue(set(o[2:] for o in calibrate.read_profile(path)) <= set(grid["set"]))
        bad = os.path.join(self.tmp.name, "bad.profile")
        with open(bad, "w") as f:
            f.write("--dPred=500\n--dPred 500\n")
        with self.assertRaises(calibrate.CalibrationError) as e:
            calibrate.read_profile(bad)
        self.assertIn("bad.profile:2:", str(e.exception))

    def test_dry_run_writes_nothing(self):
        rc, out, err = quiet(calibrate.main, self.argv + ["--dry-run"])
        self.assertEqual(rc, 0, err)
        lines = out.splitlines()
        self.assertEqual(len(lines), 8)
        self.assertIn("--scenario=no-obstacle --density=25 --predictor=intent-v2x", out)
        self.assertIn("--length=1000 --duration=10 --warmup=5", lines[0])
        self.assertIn("--RngRun=2 --db=outcomes.db", out)
        self.assertFalse(os.path.exists(self.dir))
        self.assertEqual(self.invocations(), [])


class Reproducible(unittest.TestCase):
    def test_resumed_study_draws_the_same(self):
        """A study interrupted in its second trial and resumed ends with the trials of an
        uninterrupted one (the sampler is seeded by the trial's index)."""

        def values(d):
            study = calibrate.Study(d).load().optuna_study(create=False)
            return [t.params for t in study.trials
                    if t.state == calibrate.optuna.trial.TrialState.COMPLETE]

        with tempfile.TemporaryDirectory() as tmp:
            program = stand_in(tmp)
            argv = ["--binary", program, "--budget", "4", "--seeds", "2"]
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            rc, _, err = quiet(calibrate.main, [a] + argv, runner=stub_runner)
            self.assertEqual(rc, 0, err)
            calls = []

            def interrupting(c, todo, jobs):
                calls.append(1)
                return 130 if len(calls) == 4 else stub_runner(c, todo, jobs)

            rc, _, err = quiet(calibrate.main, [b] + argv, runner=interrupting)
            self.assertEqual(rc, 130, err)
            rc, _, err = quiet(calibrate.main, [b] + argv, runner=stub_runner)
            self.assertEqual(rc, 0, err)
            self.assertEqual(len(values(a)), 4)
            self.assertEqual(values(b), values(a))
            self.assertEqual(len(calibrate.Study(b).load().optuna_study(create=False).trials), 5)


class Record(unittest.TestCase):
    def recorded(self, tmp, budget, seeds):
        """(program, argv, path): a study of budget trials in tmp/a, recorded in tmp/a.json."""
        program = stand_in(tmp)
        argv = ["--binary", program, "--seeds", str(seeds)]
        a = os.path.join(tmp, "a")
        rc, _, err = quiet(calibrate.main, [a, "--budget", str(budget)] + argv,
                           runner=stub_runner)
        self.assertEqual(rc, 0, err)
        path = os.path.join(tmp, "a.json")
        rc, _, err = quiet(calibrate.main, [a, "--record", path])
        self.assertEqual(rc, 0, err)
        self.assertIn("(%d trials)" % budget, err)
        return program, argv, path

    def test_restored_study_goes_on_as_the_recorded(self):
        """A study recorded half-way and restored in another directory holds the same trials and
        goes on to draw what the recorded one draws (past TPE's ten random trials, with pruned
        trials among them)."""
        states = calibrate.optuna.trial.TrialState

        def trials(d):
            study = calibrate.Study(d).load().optuna_study(create=False)
            return [(t.number, t.state, t.params, t.value, t.intermediate_values,
                     t.user_attrs) for t in study.trials]

        with tempfile.TemporaryDirectory() as tmp:
            program, argv, path = self.recorded(tmp, 8, 2)
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            rc, _, err = quiet(calibrate.main, [b, "--restore", path, "--binary", program])
            self.assertEqual(rc, 0, err)
            self.assertIn("restored 8 recorded trials", err)
            self.assertEqual(trials(b), trials(a))
            self.assertEqual(calibrate.Study(b).load().cfg["seeds"], 2)
            for d in (a, b):
                rc, _, err = quiet(calibrate.main, [d, "--budget", "14"] + argv,
                                   runner=stub_runner)
                self.assertEqual(rc, 0, err)
            self.assertEqual(trials(b), trials(a))
            self.assertIn(states.PRUNED, [t[1] for t in trials(a)])
            self.assertEqual(len(trials(a)), 14)
            # Nothing restored over a study, nor from what is not a record; the settings are
            # the record's.
            rc, _, err = quiet(calibrate.main, [b, "--restore", path, "--binary", program])
            self.assertEqual(rc, 2)
            self.assertIn("holds a study already", err)
            c = os.path.join(tmp, "c")
            with open(os.path.join(tmp, "not.json"), "w") as f:
                f.write('{"trials": []}')
            rc, _, err = quiet(calibrate.main, [c, "--restore", os.path.join(tmp, "not.json"),
                                                "--binary", program])
            self.assertEqual(rc, 2)
            self.assertIn("not a calibration record", err)
            self.assertFalse(os.path.exists(c))
            with self.assertRaises(SystemExit):
                quiet(calibrate.main, [c, "--restore", path, "--seeds", "3"])

    def test_running_trial_queued_again(self):
        """A trial running when the study was recorded is failed and queued again with its
        values, and runs when the restored study resumes."""
        with tempfile.TemporaryDirectory() as tmp:
            program, argv, path = self.recorded(tmp, 3, 1)
            b = os.path.join(tmp, "b")
            with open(path) as f:
                data = json.load(f)
            last = data["trials"][-1]
            last.update(state="RUNNING", value=None)
            with open(path, "w") as f:
                json.dump(data, f)
            rc, _, err = quiet(calibrate.main, [b, "--restore", path, "--binary", program])
            self.assertEqual(rc, 0, err)
            self.assertIn("(1 running when recorded: queued again)", err)
            rc, _, err = quiet(calibrate.main, [b, "--budget", "3"] + argv, runner=stub_runner)
            self.assertEqual(rc, 0, err)
            study = calibrate.Study(b).load().optuna_study(create=False)
            self.assertEqual(len(study.trials), 4)
            self.assertEqual(study.trials[2].state, calibrate.optuna.trial.TrialState.FAIL)
            self.assertEqual(study.trials[3].user_attrs.get("retry_of"), 2)
            self.assertEqual(study.trials[3].params, last["params"])
            self.assertAlmostEqual(study.trials[3].value, last["intermediate_values"]["0"])


class NearBest(unittest.TestCase):
    def test_values_near_the_best(self):
        """The summary's values near the best: only the complete trials within the factor, each
        parameter's values among them and the share of its range they span."""
        cfg = dict(calibrate.DEFAULTS)
        calibrate.optuna.logging.set_verbosity(calibrate.optuna.logging.WARNING)
        study = calibrate.optuna.create_study()
        d = calibrate.default_values(cfg)
        trials = [(dict(d), 10.0),
                  (dict(d, politeness=0.1, dPred=400.0, intentPolicy="periodic",
                        intentRate=5.0), 4.0),
                  (dict(d, politeness=0.3, dPred=600.0), 8.0),
                  (dict(d, politeness=1.0, dPred=450.0), 8.1)]
        for values, _ in trials:
            study.enqueue_trial(values)
        study.optimize(lambda t: (calibrate.suggest(cfg, t), trials[t.number][1])[1],
                       n_trials=len(trials))
        study.enqueue_trial(dict(d, politeness=0.0))
        failed = study.ask()  # a failed trial is not among them
        calibrate.suggest(cfg, failed)
        study.tell(failed, state=calibrate.optuna.trial.TrialState.FAIL)
        lines = calibrate.near_best(cfg, study.trials, 2.0)
        self.assertIn("the 2 complete trials of 4 within a factor 2 of its objective (4.0000 to "
                      "8.0000)", lines[0])
        rows = {x.split(" | ")[0][2:]: x.split(" | ")[1:3] for x in lines[4:-1]}
        self.assertEqual(rows["politeness"], ["0.1 to 0.3", "20 %"])
        self.assertEqual(rows["dPred"], ["400 to 600", "100 %"])
        self.assertEqual(rows["separation"], ["500", "0 %"])
        self.assertEqual(rows["intentPolicy"], ["tracking 1, periodic 1", "-"])
        self.assertEqual(rows["intentRate"], ["5 (1 of 2)", "0 %"])
        self.assertEqual(len(rows), len(calibrate.searched(cfg)))
        self.assertIn("the 4 complete trials of 4", calibrate.near_best(cfg, study.trials,
                                                                        3.0)[0])


class StaleTrial(unittest.TestCase):
    def test_gone_worker_trial_queued_again(self):
        """A trial left running by a worker that is gone (killed, time limit) fails and runs
        again with its values."""
        with tempfile.TemporaryDirectory() as tmp:
            program = stand_in(tmp)
            d = os.path.join(tmp, "cal")
            argv = [d, "--binary", program, "--seeds", "1"]
            rc, _, err = quiet(calibrate.main, argv + ["--budget", "1"], runner=stub_runner)
            self.assertEqual(rc, 0, err)
            st = calibrate.Study(d).load()
            study = st.optuna_study(create=False)
            orphan = study.ask()
            values = calibrate.suggest(st.cfg, orphan)
            name = calibrate.trial_name(st.cfg, calibrate.trial_options(st.cfg, values))
            orphan.set_user_attr("dir", name)
            os.makedirs(st.trial_dir(name))
            with open(os.path.join(st.trial_dir(name), "owner"), "w") as f:
                f.write("pid %s %d\n" % (socket.gethostname(), dead_pid()))
            saved = calibrate.STALE_AFTER
            calibrate.STALE_AFTER = 0.0
            try:
                rc, _, err = quiet(calibrate.main, argv + ["--budget", "2"], runner=stub_runner)
            finally:
                calibrate.STALE_AFTER = saved
            self.assertEqual(rc, 0, err)
            self.assertIn("trial 1: its worker is gone; queued again", err)
            trials = st.optuna_study(create=False).trials
            states = [t.state.name for t in trials]
            self.assertEqual(states, ["COMPLETE", "FAIL", "COMPLETE"])
            self.assertEqual(trials[2].user_attrs["retry_of"], 1)
            self.assertEqual(trials[2].params, values)


def dead_pid():
    """A process identifier that no process has (a child that has been reaped)."""
    proc = subprocess.Popen(["true"])
    proc.wait()
    return proc.pid


class Slurm(unittest.TestCase):
    def test_script_well_formed(self):
        with tempfile.TemporaryDirectory() as tmp:
            d = os.path.join(tmp, "cal")
            program = os.path.join(tmp, "prog")
            with open(program, "w") as f:
                f.write("#!/bin/sh\n")
            os.chmod(program, 0o755)
            rc, script, err = quiet(calibrate.main, [
                d, "--slurm", "--dry-run", "--binary", program, "--budget", "40",
                "--slurm-workers", "3", "--slurm-throttle", "2",
                "--slurm-arg=--partition=short --time=4:00:00"])
            self.assertEqual(rc, 0, err)
            self.assertFalse(os.path.exists(d), "a dry run writes nothing")
            lines = script.splitlines()
            self.assertEqual(lines[0], "#!/bin/bash")
            sbatch = [x for x in lines if x.startswith("#SBATCH ")]
            self.assertEqual(sbatch, [
                "#SBATCH --job-name=intent-sharing-calibrate", "#SBATCH --array=0-2%2",
                "#SBATCH --output=%s" % os.path.join(d, "slurm", "%A_%a.out"),
                "#SBATCH --partition=short", "#SBATCH --time=4:00:00"])
            # No command before the last #SBATCH line (sbatch stops reading them there).
            last = max(i for i, x in enumerate(lines) if x.startswith("#SBATCH "))
            self.assertTrue(all(x.startswith("#") for x in lines[:last + 1]))
            path = os.path.join(tmp, "job.sbatch")
            with open(path, "w") as f:
                f.write(script)
            self.assertEqual(subprocess.call(["bash", "-n", path]), 0)
            execs = [x for x in lines if x.startswith("exec ")]
            self.assertEqual(len(execs), 1)
            cmd = shlex.split(execs[0])[1:]
            self.assertEqual(cmd[:3], [sys.executable, os.path.join(HERE, "calibrate.py"), d])
            self.assertEqual(cmd[3:], ["--worker", "--budget", "40", "--jobs", "1"])


def stub_runner(c, todo, jobs):
    """Stands in for campaign.run_local: writes each run's database, its rates the published
    ones at politeness 0.7 and separation 700 m (the other parameters change nothing)."""
    for name, args in todo:
        o = dict(a[2:].split("=", 1) for a in args)
        p = float(o["ns3::HighwayTraffic::CarPoliteness"])
        s = float(o["ns3::CoordinationController::Separation"])
        density = float(o["density"])
        pub_ok, pub_bad, _ = report.PUBLISHED[(density, calibrate.PUBLISHED_AS[o["predictor"]])]
        factor = math.exp(3 * (p - 0.7) + (s - 700) / 200)
        vh = 100.0
        d = c.run_dir(name)
        os.makedirs(d, exist_ok=True)
        test_scenarios.make_db(os.path.join(d, "outcomes.db"), [cell_run(
            name, density, o["predictor"], int(o["RngRun"]), vh,
            int(round(pub_ok * vh * factor)), int(round(pub_bad * vh / factor)))])
    return 0


def stand_in(tmp):
    """A program that is never run (the stub runner writes the databases)."""
    program = os.path.join(tmp, "prog")
    with open(program, "w") as f:
        f.write("#!/bin/sh\nexit 1\n")
    os.chmod(program, 0o755)
    return program


class KnownMinimum(unittest.TestCase):
    def test_finds_it(self):
        """The search gets near the stand-in's minimum (stub_runner)."""
        runner = stub_runner

        with tempfile.TemporaryDirectory() as tmp:
            program = stand_in(tmp)
            d = os.path.join(tmp, "cal")
            rc, out, err = quiet(calibrate.main, [d, "--binary", program, "--budget", "30",
                                                  "--seeds", "1"], runner=runner)
            self.assertEqual(rc, 0, err)
            study = calibrate.Study(d).load().optuna_study(create=False)
            best = study.best_trial
            defaults = study.trials[0]
            self.assertTrue(defaults.user_attrs.get("defaults"))
            self.assertLess(best.value, defaults.value / 4)
            self.assertLess(abs(best.params["politeness"] - 0.7), 0.2, best.params)
            self.assertLess(abs(best.params["separation"] - 700), 120, best.params)


class StartFrom(unittest.TestCase):
    def first_fit(self, tmp, budget):
        """(program, a, b, study): a stand-in program, a fit of `budget` one-seed trials in
        tmp/a and the path tmp/b for a study started from it."""
        program = stand_in(tmp)
        a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
        rc, _, err = quiet(calibrate.main, [a, "--binary", program, "--budget", str(budget),
                                            "--seeds", "1"], runner=stub_runner)
        self.assertEqual(rc, 0, err)
        return program, a, b, calibrate.Study(a).load().optuna_study(create=False)

    def test_best_trials_queued_first(self):
        """A study started from another runs the other's best trials, best first, right after
        the defaults, then TPE's; resumed, it queues nothing again; a directory that holds no
        calibration is refused before anything is written."""
        with tempfile.TemporaryDirectory() as tmp:
            program, a, b, first = self.first_fit(tmp, 12)
            complete = [t for t in first.trials
                        if t.state == calibrate.optuna.trial.TrialState.COMPLETE]
            best = sorted(complete, key=lambda t: (t.value, t.number))
            best = [t for t in best if not t.user_attrs.get("defaults")][:3]
            argv = [b, "--binary", program, "--seeds", "1", "--length", "5000", "--duration",
                    "600", "--warmup", "120", "--start-from", a, "--start-top", "3"]
            rc, out, err = quiet(calibrate.main, argv + ["--budget", "5"], runner=stub_runner)
            self.assertEqual(rc, 0, err)
            self.assertIn("the fit is at the study's scale", out)
            self.assertIn("Started from the 3 best trials of %s" % a, out)
            second = calibrate.Study(b).load().optuna_study(create=False)
            trials = second.trials
            self.assertTrue(trials[0].user_attrs.get("defaults"))
            self.assertEqual([t.params for t in trials[1:4]], [t.params for t in best])
            self.assertIn("%s trial %d" % (a, best[0].number), trials[1].user_attrs["start_from"])
            self.assertNotIn("start_from", trials[4].user_attrs)
            # The same runs at the larger scale: the stand-in's figures do not depend on it.
            self.assertAlmostEqual(trials[1].value, best[0].value, places=9)
            rc, _, err = quiet(calibrate.main, argv + ["--budget", "6"], runner=stub_runner)
            self.assertEqual(rc, 0, err)
            again = calibrate.Study(b).load().optuna_study(create=False).trials
            self.assertEqual(len(again), 6)
            self.assertEqual(sum(1 for t in again if "start_from" in t.user_attrs), 3)
            c = os.path.join(tmp, "c")
            rc, _, err = quiet(calibrate.main, [c, "--binary", program, "--start-from",
                                                os.path.join(tmp, "nothing")],
                               runner=stub_runner)
            self.assertEqual(rc, 2)
            self.assertIn("not a calibration directory", err)
            self.assertFalse(os.path.exists(os.path.join(c, "calibration.json")))
            rc, _, err = quiet(calibrate.main, [b, "--start-from", c], runner=stub_runner)
            self.assertEqual(rc, 2)
            self.assertIn("start_from", err)
            with self.assertRaises(SystemExit), redirect_stderr(io.StringIO()):
                calibrate.main([c, "--start-top", "2"], runner=stub_runner)

    def test_profile_queued(self):
        """--start-from PROFILE queues the profile's values as the trial after the defaults (an
        exported fit whose directory is gone); a profile without a searched parameter, with two
        values for one, or with one outside the range is refused before anything is written;
        a NAME finds scenarios/profiles/NAME.profile."""
        with tempfile.TemporaryDirectory() as tmp:
            program, a, b, first = self.first_fit(tmp, 8)
            profile = os.path.join(tmp, "fit.profile")
            rc, _, err = quiet(calibrate.main, [a, "--export", profile], runner=stub_runner)
            self.assertEqual(rc, 0, err)
            argv = [b, "--binary", program, "--seeds", "1", "--start-from", profile]
            rc, _, err = quiet(calibrate.main, argv + ["--budget", "3"], runner=stub_runner)
            self.assertEqual(rc, 0, err)
            trials = calibrate.Study(b).load().optuna_study(create=False).trials
            self.assertTrue(trials[0].user_attrs.get("defaults"))
            self.assertEqual(trials[1].params, first.best_trial.params)
            self.assertNotEqual(trials[1].params, trials[0].params)
            self.assertEqual(trials[1].user_attrs["start_from"], "profile " + profile)
            self.assertAlmostEqual(trials[1].value, first.best_trial.value, places=9)
            self.assertNotIn("start_from", trials[2].user_attrs)
            lines = open(profile).read().splitlines()
            car = calibrate.HT + "CarPoliteness"
            broken = {
                "no --ns3::CoordinationController::Separation=VALUE":
                    [x for x in lines if "Separation=" not in x],
                "differ": [x.replace(car + "=", car + "=0.9 #") if car in x else x
                           for x in lines],
                "outside this study's dPred": [
                    "--dPred=700" if x.startswith("--dPred=") else x for x in lines],
                "outside this study's politeness": [
                    x.replace("Politeness=", "Politeness=0.333 #") for x in lines],
            }
            for i, (message, text) in enumerate(sorted(broken.items())):
                bad = os.path.join(tmp, "bad%d.profile" % i)
                with open(bad, "w") as f:
                    f.write("\n".join(text) + "\n")
                c = os.path.join(tmp, "c%d" % i)
                rc, _, err = quiet(calibrate.main, [c, "--binary", program, "--start-from",
                                                    bad], runner=stub_runner)
                self.assertEqual(rc, 2, message)
                self.assertIn(message, err)
                self.assertFalse(os.path.exists(c), message)
        self.assertEqual(calibrate.start_from_path("calibrated"),
                         os.path.join(calibrate.PROFILES, "calibrated.profile"))


def default_binary():
    return os.path.join(ROOT, "build", "ns-3.37-default", "build", "contrib", "intent-sharing",
                        "examples", "ns3.37-highway-intent-default")


@unittest.skipUnless(os.access(default_binary(), os.X_OK), "no default build of highway-intent")
class ProfileProgram(unittest.TestCase):
    """highway-intent --profile: the profile's values reach the run's parameters, options on
    the command line override them, a missing or malformed profile is refused."""

    def run_program(self, tmp, *args):
        db = os.path.join(tmp, "outcomes.db")
        cmd = [default_binary(), "--length=1000", "--duration=1", "--warmup=0", "--quiet",
               "--db=" + db] + list(args)
        out = subprocess.run(cmd, cwd=tmp, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True)
        return out.returncode, out.stderr

    def last_run(self, tmp):
        con = sqlite3.connect(os.path.join(tmp, "outcomes.db"))
        try:
            config, params, cmd = con.execute(
                "SELECT config_id, parameters, command_line FROM runs ORDER BY rowid DESC "
                "LIMIT 1").fetchone()
        finally:
            con.close()
        return config, json.loads(params), cmd

    def test_values_reach_parameters(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "p.profile")
            with open(path, "w") as f:
                f.write("# a test profile\n\n--ns3::HighwayTraffic::CarPoliteness=0.35  # x\n"
                        "--ns3::CoordinationController::Separation=640\n"
                        "   --directions=both\t# rightward too\n--dPred=450\n")
            rc, err = self.run_program(tmp, "--profile=" + path, "--dPred=520")
            self.assertEqual(rc, 0, err)
            _, params, cmd = self.last_run(tmp)
            self.assertEqual(params["ns3::HighwayTraffic"]["CarPoliteness"], "0.35")
            self.assertEqual(params["ns3::CoordinationController"]["Separation"], "640")
            self.assertEqual(params["options"]["directions"], "both")
            self.assertEqual(params["options"]["dPred"], "520", "the command line overrides")
            self.assertEqual(params["options"]["profile"], path)
            self.assertIn("--ns3::HighwayTraffic::CarPoliteness=0.35", cmd)

    def test_study_text_is_the_defaults(self):
        """By name from scenarios/profiles, and the same configuration as no profile."""
        with tempfile.TemporaryDirectory() as tmp:
            rc, err = self.run_program(tmp)
            self.assertEqual(rc, 0, err)
            plain, _, _ = self.last_run(tmp)
            rc, err = self.run_program(tmp, "--profile=study-text")
            self.assertEqual(rc, 0, err)
            config, params, _ = self.last_run(tmp)
            self.assertEqual(params["options"]["profile"], "study-text")
            self.assertEqual(config, plain)

    def test_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "bad.profile")
            with open(bad, "w") as f:
                f.write("--dPred=450\n--dPred 450\n")
            cases = [("--profile=" + bad, "bad.profile:2: '--dPred 450' is not one option"),
                     ("--profile=no-such-profile", "no-such-profile.profile: no such profile"),
                     ("--profile=", "--profile needs a name")]
            for arg, message in cases:
                rc, err = self.run_program(tmp, arg)
                self.assertEqual(rc, 1, arg)
                self.assertIn(message, err, arg)
            self.assertFalse(os.path.exists(os.path.join(tmp, "outcomes.db")))


if __name__ == "__main__":
    unittest.main()
