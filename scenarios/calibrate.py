#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Calibration of the choices the study leaves unstated, on its published no-obstacle figures
(Tables I and II, report.PUBLISHED): a search with Optuna (Debian's python3-optuna 3.1, TPE
sampler with a fixed seed, median pruner across seeds), every trial a campaign directory of
scenarios/campaign.py, the study in an SQLite file, so the same command resumes it.

  scenarios/calibrate.py DIR [--budget N] [--seeds K] [--length M] [--duration S] [--warmup S]
                         [--set NAME=VALUE ...] [--jobs J] [--binary B | --no-build]
  scenarios/calibrate.py DIR --dry-run        the runs of the first trial; nothing written
  scenarios/calibrate.py DIR --slurm [--slurm-workers W] [--slurm-arg ARGS] [--dry-run]
  scenarios/calibrate.py DIR --status         every trial so far, the best one, the values near it
  scenarios/calibrate.py DIR --export NAME    the best trial as scenarios/profiles/NAME.profile
  scenarios/calibrate.py DIR --record FILE    the study, every trial, as a JSON record
  scenarios/calibrate.py DIR --restore FILE   a new study from a record, to resume it
  scenarios/calibrate.py --score DB ...      the objective of outcome databases

What is searched (every option exists in highway-intent; the first trial is the defaults, the
study's text as the manual reads it; the other trials are TPE's). Per parameter: its options,
range and step, default, and on the second line why that range:

  politeness    --ns3::HighwayTraffic::CarPoliteness, TruckPoliteness 0-1, step 0.05             0.2
      MOBIL's p from egoistic (0) to fully altruistic (1); the text gives none
  threshold     --ns3::HighwayTraffic::CarChangeThreshold, Truck...   0-0.3, step 0.02           0.1
      MOBIL's a_th [m/s^2], which own-gain's "beneficial" compares with: 0.1-0.2 typical, widened
  decision      --ns3::HighwayTraffic::LaneChangeInterval             0.1s-2s, step 0.1s         1s
      a MOBIL decision every traffic step up to every 2 s: the text states no decision clock
  check         --ns3::CoordinationController::CheckInterval          0.1s-1s, step 0.1s         0.1s
      the text's periodic check, every step up to once a second (whole steps: others are refused)
  separation    --ns3::CoordinationController::Separation             300-1000, step 20          500
      the text's 500 m [m], measured how it does not say (which vehicles, both carriageways)
  lcDuration    --ns3::CoordinationController::LaneChangeDuration     0s-4s, step 0.1s           0s
      completion estimate after the intended time: the model's instant change up to a real one's
  directions    --directions                                          overtaking / both          overtaking
      whether rightward changes (keep-right returns) may trigger is unstated
  benefit       --benefit                                             own-gain / full-incentive  own-gain
      "beneficial for itself": the ego's own gain or MOBIL's full incentive (no option between)
  dPred         --dPred                                               400-600, step 10           500
      the window lengths [m] the study examines
  intentPolicy  --intentPolicy                                        tracking / periodic        tracking
      when Intents are sent is unstated: the tracking rule or a fixed rate
  intentRate    --intentRate (periodic only)                          1-10, step 1               -
      CAM-like fixed rates [Hz], up to the 10 Hz traffic step rate

Every trial's options reach all four cells; dPred is read by intent-v2x only, and the Intent
policy reaches the baseline too, since over 802.11p every vehicle sends Intents (the same
channel load for both predictors). --set NAME=VALUE gives every run an option (default:
channel=wave radio=abstract, the link abstraction of 802.11p, over which the published study
shared intents; giving --set replaces that default); a --set option of a searched parameter
pins it (it is no longer searched), e.g. --set directions=both.

The objective, over the four cells no-obstacle x {15, 25} veh/km/lane x {baseline, intent-v2x}
(intent-v2x against the published intent sharing), each cell pooled over the trial's seeds by
report.summarize (successful and unsuccessful coordinations over vehicle-hours, % successful
from the counts):

  sum over cells of ((% successful - published) / 10)^2
                  + ln(successful per veh-h / published)^2 + ln(unsuccessful per veh-h / published)^2

so 10 points of % successful weigh as much as a factor e in a rate. A count of 0 counts as half
a coordination (the logarithm needs a rate above 0), in the rates and the percentage alike.

Trials and seeds: a trial runs RngRun 1 in all four cells, reports the objective over the seeds
so far, runs RngRun 2, ..., up to --seeds; the median pruner stops it between seeds when its
objective is worse than the median of the earlier trials' at the same seed (from the sixth
trial on). Each trial is DIR/trials/trial-<hash of its options>/, a campaign directory
(campaign.py status/list work on it; each run in runs/<name>/ with its database and logs);
DIR/study.db is the Optuna storage (sqlite:///DIR/study.db), DIR/calibration.json the study's
settings. Rerunning the command continues up to --budget ended trials (complete, pruned or
failed): a complete run is never run again, a trial interrupted (Ctrl-C, SIGTERM, a killed
worker or array task) is run again with the same values, reusing its complete runs. The sampler
is seeded per trial with --sampler-seed plus the trial's number (not counting the re-runs of
interrupted trials), so parallel workers draw apart and a resumed study proposes what an
uninterrupted one would. Other settings in an existing DIR are refused.

Scale: by default a trial's runs are short (2 km, 60 s measured after a 30 s warm-up, three
seeds) and the fit is at that reduced scale, not the study's 5 km and 600 s; the summary and the
exported profile say so. --length 5000 --duration 600 --warmup 120 fits at the study's scale.

Starting from another fit: --start-from DIR2 [--start-top K] queues, in a new study, DIR2's K
best complete trials (default 5; lowest objective first, duplicates of the defaults or of each
other skipped) right after the defaults, before TPE's own, e.g. a study-scale fit started from
a reduced-scale one; TPE then learns from their study-scale objectives. DIR2 must search every
parameter this study searches. Nothing is queued when DIR already holds trials. --start-from
PROFILE (a .profile file, or NAME of scenarios/profiles/NAME.profile) queues that profile's
values instead, one trial: an exported fit whose directory is gone or was made elsewhere; it must
give every searched parameter, inside its range (its other options, the fit's --set, are not
used). The new study's random trials are drawn from --sampler-seed as any study's:
started from a fit with the same seed, it draws that fit's random trials again (give another).

SLURM: --slurm writes DIR/slurm/calibrate-<time>.sbatch, an array of --slurm-workers tasks
that each run trials against the same storage until the budget is reached (Optuna's workers
share one RDB storage; on a cluster DIR must be on a file system with working locks, or give
--storage with a database server), and submits it; with --dry-run it prints the script only,
with --wait it waits for the array, printing the trials' progress, then the summary.

Exporting: --export NAME writes the best complete trial's options, one per line, each with a
comment saying where it came from, to scenarios/profiles/NAME.profile (a NAME with a '/' or
ending in .profile is a path); highway-intent --profile=NAME reads it, options given on its
command line override the profile's.

Near the best: the summary ends with the values each searched parameter takes among the
complete trials within a factor (--near, default 2) of the best objective, and for a number the
share of its range they span (a first look at what the fit pins down and what it does not).

Records: --record FILE writes the study's settings and every trial (state, values, objective
after each seed, attributes) to a JSON file, run nothing; --restore FILE creates, in a new
DIR, the study the record holds, trial for trial (a trial that was running is failed and queued
again, as for a gone worker), runs nothing, and the usual command resumes it there: TPE sees the
same history and proposes what the recorded study would have. A record keeps a fit whose
directory may not outlive its machine (the trials' runs are not in it, only their results).
--restore takes --storage, --binary, --build-profile and --no-build, not the settings, which are
the record's.
"""

import argparse
import fcntl
import hashlib
import json
import math
import os
import re
import shlex
import signal
import socket
import sys
import time
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import campaign  # noqa: E402
import outcomes  # noqa: E402
import report  # noqa: E402

try:
    import optuna
except ImportError:  # main() says what to install or runs Debian's python3
    optuna = None

PROFILES = os.path.join(ROOT, "scenarios", "profiles")
STUDY_NAME = "calibration"
HT = "ns3::HighwayTraffic::"
CC = "ns3::CoordinationController::"

# The four cells: (density, predictor), and the published predictor each one is compared with.
CELLS = [(15.0, "baseline"), (15.0, "intent-v2x"), (25.0, "baseline"), (25.0, "intent-v2x")]
PUBLISHED_AS = {"baseline": "baseline", "intent-v2x": "intent"}

DEFAULTS = {"seeds": 3, "length": 2000.0, "duration": 60.0, "warmup": 30.0,
            "set": ["channel=wave", "radio=abstract"], "sampler_seed": 1, "start_from": None,
            "start_top": 5}
STALE_AFTER = 120.0  # s: a running trial without a live owner is taken as interrupted after this


class CalibrationError(Exception):
    """A calibration that cannot go on as asked."""


class Interrupted(Exception):
    """Ctrl-C or SIGTERM while a trial ran."""


class Param:
    """A searched parameter: its highway-intent options and its range.

    kind "float": low..high in steps of step (unit: appended to the value, e.g. "s"); kind
    "choice": one of choices. when: a function of the other values (dict) telling whether the
    parameter applies."""

    def __init__(self, name, options, kind, default, low=None, high=None, step=None,
                 choices=None, unit="", when=None, why=""):
        self.name, self.options, self.kind, self.default = name, options, kind, default
        self.low, self.high, self.step, self.choices = low, high, step, choices
        self.unit, self.when, self.why = unit, when, why

    def format(self, value):
        """The value as highway-intent reads it: a float rounded to the step's decimals."""
        if self.kind == "choice":
            return str(value)
        decimals = max(0, -int(math.floor(math.log10(self.step) + 1e-9)))
        text = "%.*f" % (decimals, value)
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        if text == "-0":
            text = "0"
        return text + self.unit

    def suggest(self, trial):
        if self.kind == "choice":
            return trial.suggest_categorical(self.name, self.choices)
        return trial.suggest_float(self.name, self.low, self.high, step=self.step)

    def describe(self):
        """Its range as the docstring's table gives it: "0-1, step 0.05" or "a / b"."""
        if self.kind == "choice":
            return " / ".join(self.choices)
        return "%s-%s, step %s" % (self.format(self.low), self.format(self.high),
                                   self.format(self.step))


SPACE = [
    Param("politeness", [HT + "CarPoliteness", HT + "TruckPoliteness"], "float", 0.2, 0.0, 1.0,
          0.05, why="MOBIL's p from egoistic (0) to fully altruistic (1); the text gives none"),
    Param("threshold", [HT + "CarChangeThreshold", HT + "TruckChangeThreshold"], "float", 0.1,
          0.0, 0.3, 0.02, why="MOBIL's a_th [m/s^2], which own-gain's \"beneficial\" compares "
          "with: 0.1-0.2 typical, widened"),
    Param("decision", [HT + "LaneChangeInterval"], "float", 1.0, 0.1, 2.0, 0.1, unit="s",
          why="a MOBIL decision every traffic step up to every 2 s: the text states no decision "
          "clock"),
    Param("check", [CC + "CheckInterval"], "float", 0.1, 0.1, 1.0, 0.1, unit="s",
          why="the text's periodic check, every step up to once a second (whole steps: others "
          "are refused)"),
    Param("separation", [CC + "Separation"], "float", 500.0, 300.0, 1000.0, 20.0,
          why="the text's 500 m [m], measured how it does not say (which vehicles, both "
          "carriageways)"),
    Param("lcDuration", [CC + "LaneChangeDuration"], "float", 0.0, 0.0, 4.0, 0.1, unit="s",
          why="completion estimate after the intended time: the model's instant change up to a "
          "real one's"),
    Param("directions", ["directions"], "choice", "overtaking", choices=["overtaking", "both"],
          why="whether rightward changes (keep-right returns) may trigger is unstated"),
    Param("benefit", ["benefit"], "choice", "own-gain", choices=["own-gain", "full-incentive"],
          why="\"beneficial for itself\": the ego's own gain or MOBIL's full incentive (no "
          "option between)"),
    Param("dPred", ["dPred"], "float", 500.0, 400.0, 600.0, 10.0,
          why="the window lengths [m] the study examines"),
    Param("intentPolicy", ["intentPolicy"], "choice", "tracking",
          choices=["tracking", "periodic"],
          why="when Intents are sent is unstated: the tracking rule or a fixed rate"),
    Param("intentRate", ["intentRate"], "float", None, 1.0, 10.0, 1.0,
          when=lambda v: v.get("intentPolicy") == "periodic",
          why="CAM-like fixed rates [Hz], up to the 10 Hz traffic step rate"),
]


# ---------------------------------------------------------------------------------------------
# The study's settings


def option_name(text):
    """NAME of "NAME=VALUE" or "--NAME=VALUE"."""
    return text.lstrip("-").split("=", 1)[0]


def searched(cfg):
    """The parameters the study searches: SPACE without those pinned by a --set option."""
    pinned = {option_name(s) for s in cfg["set"]}
    return [p for p in SPACE if not any(o in pinned for o in p.options)]


def pinned_values(cfg):
    """{option: value} of the --set options."""
    return {option_name(s): s.split("=", 1)[1] for s in cfg["set"]}


def trial_options(cfg, values):
    """The options (--NAME=VALUE, in SPACE order) of a trial's searched values."""
    context = dict(pinned_values(cfg))
    context.update(values)
    out = []
    for p in searched(cfg):
        if p.when and not p.when(context):
            continue
        if p.name not in values:
            raise CalibrationError("trial values lack %s" % p.name)
        out += ["--%s=%s" % (o, p.format(values[p.name])) for o in p.options]
    return out


def searched_values(cfg, pick):
    """{name: pick(param)} of the searched parameters that apply (a parameter's `when` sees the
    pinned values and those picked before it)."""
    context = pinned_values(cfg)
    values = {}
    for p in searched(cfg):
        context.update(values)
        if p.when and not p.when(context):
            continue
        values[p.name] = pick(p)
    return values


def default_values(cfg):
    """The defaults of the searched parameters (the first trial)."""
    return searched_values(cfg, lambda p: p.default)


def suggest(cfg, trial):
    """Draws (or, for an enqueued trial, reads) the searched values."""
    return searched_values(cfg, lambda p: p.suggest(trial))


def scale_options(cfg):
    return ["length=%g" % cfg["length"], "duration=%g" % cfg["duration"],
            "warmup=%g" % cfg["warmup"]]


def trial_grid(cfg, options):
    """The campaign grid of a trial: the four cells x the seeds, every run with the scale, the
    --set options and the trial's options."""
    return {"scenarios": ["no-obstacle"],
            "densities": sorted({"%g" % d for d, _ in CELLS}, key=float),
            "predictors": sorted({p for _, p in CELLS}, key=list(PUBLISHED_AS).index),
            "runs": list(range(1, cfg["seeds"] + 1)),
            "set": scale_options(cfg) + list(cfg["set"]) + [o.lstrip("-") for o in options],
            "axes": []}


def trial_name(cfg, options):
    """The trial's directory name: a hash of everything its runs are given but the seed, so
    that a trial run again with the same values reuses its runs."""
    text = "\0".join(scale_options(cfg) + list(cfg["set"]) + list(options))
    return "trial-" + hashlib.sha1(text.encode()).hexdigest()[:10]


# ---------------------------------------------------------------------------------------------
# The objective


def cell_figures(db):
    """{(density, predictor): figures} of the no-obstacle configurations of an outcome
    database, each pooled over its complete runs by report.summarize: runs, vehicle_hours,
    successful, unsuccessful, successful_per_veh_h, unsuccessful_per_veh_h,
    percent_successful."""
    con = outcomes.connect(db)
    try:
        rows = report.summarize(report.load_groups(con))
    finally:
        con.close()
    cells = {}
    keys = ("runs", "vehicle_hours", "successful", "unsuccessful", "successful_per_veh_h",
            "unsuccessful_per_veh_h", "percent_successful")
    for r in rows:
        if r["scenario"] != "no-obstacle":
            continue
        key = (float(r["density"]), r["predictor"])
        if key in cells:
            raise CalibrationError("%s: two configurations of density %g, %s" % (
                db, key[0], key[1]))
        cells[key] = {k: r[k] for k in keys}
    return cells


def objective(cells):
    """(value, {"15 baseline": {"terms": (% term, successful term, unsuccessful term),
    "percent", "ok", "bad" (ours: % successful, successful and unsuccessful per veh-h),
    "runs"}, ...}) of cell figures (see cell_figures) against report.PUBLISHED; a count of 0
    counts as 0.5."""
    total = 0.0
    terms = {}
    for density, predictor in CELLS:
        c = cells.get((density, predictor))
        if c is None:
            raise CalibrationError("no complete no-obstacle run of density %g, %s" % (
                density, predictor))
        pub_ok, pub_bad, pub_pct = report.PUBLISHED[(density, PUBLISHED_AS[predictor])]
        vh = c["vehicle_hours"]
        if not vh > 0:
            raise CalibrationError("density %g, %s: no vehicle-hours" % (density, predictor))
        if c["successful"] > 0 and c["unsuccessful"] > 0:
            ok, bad, pct = (c["successful_per_veh_h"], c["unsuccessful_per_veh_h"],
                            c["percent_successful"])
        else:
            n_ok, n_bad = c["successful"] or 0.5, c["unsuccessful"] or 0.5
            ok, bad, pct = n_ok / vh, n_bad / vh, 100.0 * n_ok / (n_ok + n_bad)
        t = (((pct - pub_pct) / 10.0) ** 2, math.log(ok / pub_ok) ** 2,
             math.log(bad / pub_bad) ** 2)
        terms["%g %s" % (density, predictor)] = {"terms": t, "percent": pct, "ok": ok,
                                                 "bad": bad, "runs": c["runs"]}
        total += sum(t)
    return total, terms


# ---------------------------------------------------------------------------------------------
# The study


def require_optuna():
    if optuna is None:
        raise CalibrationError("needs Optuna: apt-get install python3-optuna (utils/bootstrap.sh "
                               "installs it; it belongs to /usr/bin/python3)")


def write_whole(path, text):
    """Writes text to path through a temporary file moved into place: a reader sees the old
    file or the new one, never part of it."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def quiet_optuna():
    """Optuna's own messages down to warnings, its experimental-feature warnings off."""
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)


class Study:
    def __init__(self, directory, storage=None):
        self.dir = os.path.abspath(directory)
        self.config_path = os.path.join(self.dir, "calibration.json")
        self.trials_dir = os.path.join(self.dir, "trials")
        self.cfg = None
        self.storage_url = storage

    def exists(self):
        return os.path.isfile(self.config_path)

    def load(self):
        if not self.exists():
            raise CalibrationError("%s is not a calibration directory (no calibration.json)"
                                   % self.dir)
        with open(self.config_path) as f:
            self.cfg = json.load(f)
        if self.storage_url is None:
            self.storage_url = self.cfg["storage"]
        return self

    def save(self):
        os.makedirs(self.trials_dir, exist_ok=True)
        write_whole(self.config_path, json.dumps(self.cfg, indent=1))

    def configure(self, given):
        """Settles the settings: the directory's, which must agree with those given, or the
        defaults updated with those given."""
        if self.exists():
            given_storage = self.storage_url
            self.storage_url = None
            self.load()
            if given_storage and given_storage != self.storage_url:
                raise CalibrationError("%s keeps its study in %s, not %s" % (
                    self.dir, self.storage_url, given_storage))
            for k, v in given.items():
                if self.cfg.get(k) != v:
                    raise CalibrationError(
                        "%s holds a study with %s=%s (calibration.json), not %s: use another "
                        "directory" % (self.dir, k, json.dumps(self.cfg.get(k)), json.dumps(v)))
        else:
            self.cfg = dict(DEFAULTS)
            self.cfg.update(given)
            other = self.cfg.get("start_from")
            if other and not os.path.isfile(other) and not Study(other).exists():
                raise CalibrationError("--start-from %s: not a calibration directory (no "
                                       "calibration.json) nor a profile file" % other)
            if other and os.path.abspath(other) == self.dir:
                raise CalibrationError("--start-from %s: the study's own directory" % other)
            self.cfg["storage"] = self.storage_url or "sqlite:///%s" % os.path.join(
                self.dir, "study.db")
            self.storage_url = self.cfg["storage"]
            if other and os.path.isfile(other):
                profile_values(self.cfg, other)  # a profile that cannot start: nothing written
        check_settings(self.cfg)
        return self

    def optuna_study(self, create=True):
        require_optuna()
        quiet_optuna()
        if create:
            study = optuna.create_study(study_name=STUDY_NAME, storage=self.storage(),
                                        direction="minimize", load_if_exists=True,
                                        sampler=self.sampler(0), pruner=self.pruner())
            if not study.get_trials(deepcopy=False):
                # Then, if asked, another study's best trials (a fit at a larger scale started
                # from one at a smaller), before TPE's own; read first, so that a study that
                # cannot start leaves no trial behind.
                start = start_values(self.cfg)
                # The first trial: the defaults, the study's text as the manual reads it.
                study.enqueue_trial(default_values(self.cfg), user_attrs={"defaults": True})
                for values, origin in start:
                    study.enqueue_trial(values, user_attrs={"start_from": origin})
            return study
        try:
            return optuna.load_study(study_name=STUDY_NAME, storage=self.storage(),
                                     sampler=self.sampler(0), pruner=self.pruner())
        except KeyError:
            raise CalibrationError("%s holds no study yet" % self.dir)

    def storage(self):
        """The RDB storage; SQLite waits up to a minute for a lock, as parallel workers take
        turns writing."""
        kwargs = {"connect_args": {"timeout": 60}} if self.storage_url.startswith(
            "sqlite:") else None
        return optuna.storages.RDBStorage(self.storage_url, engine_kwargs=kwargs)

    def sampler(self, index):
        return optuna.samplers.TPESampler(seed=self.cfg["sampler_seed"] + index,
                                          n_startup_trials=10, constant_liar=True)

    @staticmethod
    def pruner():
        return optuna.pruners.MedianPruner(n_startup_trials=5, n_warmup_steps=0)

    def trial_dir(self, name):
        return os.path.join(self.trials_dir, name)


def check_settings(cfg):
    if cfg["seeds"] < 1:
        raise CalibrationError("--seeds must be >= 1")
    if not (cfg["length"] > 0 and cfg["duration"] > 0 and cfg["warmup"] >= 0):
        raise CalibrationError("--length and --duration must be > 0, --warmup >= 0")
    for s in cfg["set"]:
        name, _ = campaign.parse_assignment(s, "--set")
        if name in ("length", "duration", "warmup", "RngRun"):
            raise CalibrationError("--set %s: use --%s" % (s, "seeds" if name == "RngRun"
                                                             else name))
        if name in ("scenario", "density", "predictor"):
            raise CalibrationError("--set %s: the four cells set it" % s)
    for p in searched(cfg):
        if p.name == "dPred" and not p.high < cfg["length"]:
            raise CalibrationError("--length %g: dPred's range (up to %s m) needs a longer road"
                                   % (cfg["length"], p.format(p.high)))
    pinned = {option_name(s) for s in cfg["set"]}
    for p in SPACE:
        some = [o for o in p.options if o in pinned]
        if some and len(some) != len(p.options):
            raise CalibrationError("--set %s pins %s: give all of %s" % (
                some[0], p.name, ", ".join(p.options)))
    campaign.expand(trial_grid(cfg, trial_options(cfg, default_values(cfg))))


def start_values(cfg):
    """[(values, origin)] of the --start-top best complete trials (lowest objective first, the
    lower trial number on a tie) of the study in cfg["start_from"], as this study's searched
    values; trials whose values are the defaults' or an earlier one's are skipped. [] when no
    study is named."""
    other_dir = cfg.get("start_from")
    if not other_dir:
        return []
    if os.path.isfile(other_dir):
        return [(profile_values(cfg, other_dir), "profile %s" % other_dir)]
    other = Study(other_dir)
    if not other.exists():
        raise CalibrationError("--start-from %s: not a calibration directory (no "
                               "calibration.json)" % other_dir)
    other.load()
    complete = other.optuna_study(create=False).get_trials(
        deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    if not complete:
        raise CalibrationError("--start-from %s: no complete trial" % other_dir)
    seen = [default_values(cfg)]
    out = []
    for t in sorted(complete, key=lambda t: (t.value, t.number)):
        if len(out) >= cfg["start_top"]:
            break

        def pick(p, t=t):
            if p.name not in t.params:
                raise CalibrationError(
                    "--start-from %s: its trials do not search %s (pinned there?), which this "
                    "study searches" % (other_dir, p.name))
            return t.params[p.name]

        values = searched_values(cfg, pick)
        if values in seen:
            continue
        seen.append(values)
        out.append((values, "%s trial %d, objective %.4f (%s)" % (
            other.dir, t.number, t.value, scale_text(other.cfg))))
    return out


def profile_values(cfg, path):
    """This study's searched values read from a profile file (an exported fit: --start-from
    PROFILE, where the fit's directory is gone or was made elsewhere). Every searched parameter
    that applies must be there, with the same value on each of its options, inside its range and
    on its step; the profile's other options (the fit's --set) are not used."""
    given = {}
    for o in read_profile(path):
        name, value = o[2:].split("=", 1)
        given[name] = value

    def pick(p):
        texts = [given.get(o) for o in p.options]
        if any(t is None for t in texts):
            raise CalibrationError("--start-from %s: no --%s=VALUE, which this study searches"
                                   % (path, p.options[texts.index(None)]))
        if len(set(texts)) > 1:
            raise CalibrationError("--start-from %s: %s differ (%s): one value for %s" % (
                path, " and ".join(p.options), " and ".join(texts), p.name))
        text = texts[0]
        if p.kind == "choice":
            if text not in p.choices:
                raise CalibrationError("--start-from %s: %s=%s, not one of %s" % (
                    path, p.options[0], text, " / ".join(p.choices)))
            return text
        number = text[:-len(p.unit)] if p.unit and text.endswith(p.unit) else text
        try:
            value = float(number)
        except ValueError:
            raise CalibrationError("--start-from %s: %s=%s is not a number%s" % (
                path, p.options[0], text, " of " + p.unit if p.unit else ""))
        steps = (value - p.low) / p.step
        if not (p.low - 1e-9 <= value <= p.high + 1e-9) or abs(steps - round(steps)) > 1e-6:
            raise CalibrationError("--start-from %s: %s=%s is outside this study's %s (%s)" % (
                path, p.options[0], text, p.name, p.describe()))
        # The value Optuna's grid holds (low + k * step), so the trial is the profile's.
        grid = p.format(p.low + round(steps) * p.step)
        return float(grid[:len(grid) - len(p.unit)])

    return searched_values(cfg, pick)


def ended(trial, retried):
    """Whether a trial counts against the budget: complete, pruned, or failed other than by an
    interruption (an interrupted trial is queued again: its number is in retried)."""
    states = optuna.trial.TrialState
    if trial.state in (states.COMPLETE, states.PRUNED):
        return True
    return trial.state == states.FAIL and trial.number not in retried


def retried_numbers(trials):
    """The trials queued again (interrupted): the retry_of of every trial."""
    return {t.user_attrs["retry_of"] for t in trials if "retry_of" in t.user_attrs}


def owner_text():
    if os.environ.get("SLURM_ARRAY_JOB_ID"):
        return "slurm %s %s_%s\n" % (socket.gethostname(), os.environ["SLURM_ARRAY_JOB_ID"],
                                     os.environ.get("SLURM_ARRAY_TASK_ID", "?"))
    if os.environ.get("SLURM_JOB_ID"):
        return "slurm %s %s\n" % (socket.gethostname(), os.environ["SLURM_JOB_ID"])
    return "pid %s %d\n" % (socket.gethostname(), os.getpid())


def recover_stale(st, study, log):
    """Running trials whose worker is gone (killed, time limit) fail and are queued again with
    the same values."""
    states = optuna.trial.TrialState
    now = time.time()
    for t in study.get_trials(deepcopy=False, states=(states.RUNNING,)):
        start = t.datetime_start.timestamp() if t.datetime_start else now
        if now - start < STALE_AFTER:
            continue
        name = t.user_attrs.get("dir")
        if name:
            d = st.trial_dir(name)
            if campaign.Campaign(d)._alive(d):
                continue
        try:
            study.tell(t.number, state=states.FAIL)
        except (RuntimeError, ValueError):
            continue  # its worker ended it meanwhile
        study.enqueue_trial(t.params, user_attrs={"retry_of": t.number})
        log("calibrate: trial %d: its worker is gone; queued again" % t.number)


def lock_dir(d):
    """Waits until no other worker uses the trial directory d."""
    os.makedirs(d, exist_ok=True)
    # campaign.py's lock file: `campaign.py run` on the trial waits for it too.
    f = open(os.path.join(d, ".lock"), "w")
    fcntl.flock(f, fcntl.LOCK_EX)
    return f


def merge_seeds(c, seeds):
    """DIR/outcomes.db of a trial from its complete runs of RngRun 1..seeds."""
    dbs = [os.path.join(c.run_dir(n), "outcomes.db") for n, a in c.runs()
           if int(dict(x[2:].split("=", 1) for x in a)["RngRun"]) <= seeds
           and c.status(n) == "complete"]
    out = os.path.join(c.dir, "outcomes.db")
    tmp = out + ".merging"
    for f in (tmp, tmp + "-journal"):
        if os.path.exists(f):
            os.remove(f)
    outcomes.merge(tmp, dbs)
    os.replace(tmp, out)
    return out


def evaluate(st, trial, values, jobs, runner, log):
    """Runs a trial seed by seed (reusing complete runs), reporting the objective after each;
    returns (value, terms). Raises optuna.TrialPruned, Interrupted or CalibrationError."""
    cfg = st.cfg
    options = trial_options(cfg, values)
    name = trial_name(cfg, options)
    d = st.trial_dir(name)
    trial.set_user_attr("dir", name)
    guard = lock_dir(d)
    try:
        with open(os.path.join(d, "owner"), "w") as f:
            f.write(owner_text())
        c = campaign.Campaign(d)
        grid = trial_grid(cfg, options)
        if os.path.isfile(c.config_path):
            c.load()
            if c.grid != grid:
                raise CalibrationError("%s holds another grid" % d)
        c.grid = grid
        c.binary = cfg["binary"]
        c.binary_given = True
        c.save()
        value = terms = None
        for seed in range(1, cfg["seeds"] + 1):
            todo = [(n, a) for n, a in c.pending() if "--RngRun=%d" % seed in a]
            if todo:
                rc = runner(c, todo, jobs)
                if rc == 130:
                    raise Interrupted()
                bad = [n for n, a in todo if c.status(n) != "complete"]
                if bad:
                    raise CalibrationError("run %s did not complete (see %s)" % (
                        bad[0], os.path.join(c.run_dir(bad[0]), "stderr.log")))
            value, terms = objective(cell_figures(merge_seeds(c, seed)))
            trial.report(value, seed - 1)
            log("calibrate: trial %d, RngRun 1-%d: objective %.4f (%s)" % (
                trial.number, seed, value, ", ".join(
                    "%s %.1f %% %.1f/%.1f" % (k, v["percent"], v["ok"], v["bad"])
                    for k, v in terms.items())))
            if seed < cfg["seeds"] and trial.should_prune():
                trial.set_user_attr("terms", terms)
                trial.set_user_attr("seeds", seed)
                raise optuna.TrialPruned()
        trial.set_user_attr("terms", terms)
        trial.set_user_attr("seeds", cfg["seeds"])
        return value, terms
    finally:
        guard.close()


def work(st, budget, jobs, runner, log, max_failures=3):
    """Runs trials until the study has budget ended trials; returns an exit code."""
    study = st.optuna_study()
    old = signal.signal(signal.SIGTERM, campaign.stop_children)
    try:
        return _work(st, study, budget, jobs, runner, log, max_failures)
    finally:
        signal.signal(signal.SIGTERM, old)


def _work(st, study, budget, jobs, runner, log, max_failures):
    states = optuna.trial.TrialState
    failures = 0
    while True:
        recover_stale(st, study, log)
        trials = study.get_trials(deepcopy=False)
        retried = retried_numbers(trials)
        done = sum(1 for t in trials if ended(t, retried))
        running = sum(1 for t in trials if t.state == states.RUNNING)
        if done + running >= budget:
            log("calibrate: %d trials ended (budget %d)%s" % (
                done, budget, ", %d running elsewhere" % running if running else ""))
            return 0
        trial = study.ask()
        # TPE draws when the values are suggested, with a sampler seeded by the trial's index
        # (its number without the re-runs before it): unique among parallel workers, and what
        # an uninterrupted study would draw.
        reruns = sum(1 for t in study.get_trials(deepcopy=False)
                     if "retry_of" in t.user_attrs and t.number < trial.number)
        study.sampler = st.sampler(trial.number - reruns)
        values = suggest(st.cfg, trial)
        what = "the defaults" if trial.user_attrs.get("defaults") else (
            "again, as trial %d" % trial.user_attrs["retry_of"]
            if "retry_of" in trial.user_attrs else
            "from " + trial.user_attrs["start_from"] if "start_from" in trial.user_attrs
            else "TPE")
        log("calibrate: trial %d (%s): %s" % (trial.number, what,
                                               " ".join(trial_options(st.cfg, values))))
        try:
            value, _ = evaluate(st, trial, values, jobs, runner, log)
        except optuna.TrialPruned:
            study.tell(trial, state=states.PRUNED)
            log("calibrate: trial %d pruned" % trial.number)
            failures = 0
            continue
        except (Interrupted, KeyboardInterrupt):
            trial.set_user_attr("interrupted", True)
            study.tell(trial, state=states.FAIL)
            study.enqueue_trial(trial.params, user_attrs={"retry_of": trial.number})
            log("calibrate: interrupted; trial %d is queued again: run the same command to "
                "resume" % trial.number)
            return 130
        except (CalibrationError, outcomes.OutcomeError) as e:
            trial.set_user_attr("error", str(e))
            study.tell(trial, state=states.FAIL)
            log("calibrate: trial %d failed: %s" % (trial.number, e))
            failures += 1
            if failures >= max_failures:
                log("calibrate: %d trials failed in a row; stopping" % failures)
                return 1
            continue
        study.tell(trial, value)
        failures = 0
        log("calibrate: trial %d complete: objective %.4f (best so far: trial %d, %.4f)" % (
            trial.number, value, study.best_trial.number, study.best_value))


# ---------------------------------------------------------------------------------------------
# Output


def at_study_scale(cfg):
    """Whether the trials run at the study's scale (5 km, 600 s after a 120 s warm-up)."""
    return (cfg["length"], cfg["duration"], cfg["warmup"]) == (5000.0, 600.0, 120.0)


def scale_words(cfg):
    return "the study's scale" if at_study_scale(cfg) else "reduced scale"


def scale_text(cfg):
    return ("%g km road, %g s measured after a %g s warm-up, RngRun 1-%d, no obstacle" % (
        cfg["length"] / 1000.0, cfg["duration"], cfg["warmup"], cfg["seeds"])
        + (", " + " ".join("--" + s for s in cfg["set"]) if cfg["set"] else ""))


def summary(st, near=2.0):
    """The trials table, the best trial's cells against the published ones and the values near
    the best (near_best, within a factor near) (Markdown)."""
    study = st.optuna_study(create=False)
    states = optuna.trial.TrialState
    names = [p.name for p in searched(st.cfg)]
    out = ["Calibration in %s (%s; the fit is at %s)" % (st.dir, scale_text(st.cfg),
                                                          scale_words(st.cfg)), ""]
    if st.cfg.get("start_from"):
        out += [("Started from the profile %s (after the defaults)." % st.cfg["start_from"])
                if st.cfg["start_from"].endswith(".profile")
                or os.path.isfile(st.cfg["start_from"]) else
                "Started from the %d best trials of %s (after the defaults)." % (
                    st.cfg["start_top"], st.cfg["start_from"]), ""]
    out += ["| trial | state | objective | seeds | " + " | ".join(names) + " |",
            "|" + "---|" * (4 + len(names))]
    for t in study.get_trials(deepcopy=False):
        value = t.value if t.value is not None else (
            t.intermediate_values[max(t.intermediate_values)] if t.intermediate_values
            else None)
        out.append("| %d | %s | %s | %s | %s |" % (
            t.number, t.state.name.lower() + (" (interrupted)" if t.user_attrs.get(
                "interrupted") else ""), "-" if value is None else "%.4f" % value,
            t.user_attrs.get("seeds", "-"),
            " | ".join(format_value(n, t.params.get(n)) for n in names)))
    complete = study.get_trials(deepcopy=False, states=(states.COMPLETE,))
    out.append("")
    if not complete:
        out.append("No complete trial yet.")
        return "\n".join(out) + "\n"
    best = study.best_trial
    out += ["Best: trial %d, objective %.4f (%s)" % (best.number, best.value,
                                                     best.user_attrs.get("dir")), ""]
    out += cells_table(best.user_attrs.get("terms", {}))
    out += [""] + near_best(st.cfg, study.get_trials(deepcopy=False), near)
    return "\n".join(out)


def cells_table(terms):
    """Markdown lines: the cells of objective()'s terms against the published figures."""
    out = ["| cell | runs | % successful (published) | successful /veh/h (published) | "
           "unsuccessful /veh/h (published) | terms |", "|---|---|---|---|---|---|"]
    for key, v in terms.items():
        density, predictor = key.split(" ")
        pub_ok, pub_bad, pub_pct = report.PUBLISHED[(float(density), PUBLISHED_AS[predictor])]
        out.append("| %s | %d | %.1f (%.1f) | %.2f (%.1f) | %.2f (%.1f) | %s |" % (
            key, v["runs"], v["percent"], pub_pct, v["ok"], pub_ok, v["bad"], pub_bad,
            " + ".join("%.3f" % x for x in v["terms"])))
    return out


def score(dbs):
    """The objective of outcome databases (e.g. a campaign's merged database, a profile run at
    the study's scale), their no-obstacle runs pooled per cell: Markdown text."""
    out = []
    for db in dbs:
        try:
            value, terms = objective(cell_figures(db))
        except CalibrationError as e:  # an OutcomeError names the database already
            raise CalibrationError("--score %s: %s" % (db, e))
        out += ["%s: objective %.4f" % (db, value), ""] + cells_table(terms) + [""]
    return "\n".join(out)


def near_best(cfg, trials, factor):
    """Markdown lines: the values each searched parameter takes among the complete trials whose
    objective is within factor of the best's, beside its searched range; for a number, how much
    of the range they span. A parameter whose near-best values span most of its range is one the
    fit does not pin down; one they share, the fit is sensitive to (within the trials run)."""
    complete = [t for t in trials if t.state == optuna.trial.TrialState.COMPLETE]
    if not complete:
        return []
    best = min(t.value for t in complete)
    near = [t for t in complete if t.value <= best * factor]
    out = ["Near the best: the %d complete trial%s of %d within a factor %g of its objective "
           "(%.4f to %.4f):" % (len(near), "" if len(near) == 1 else "s", len(complete), factor,
                                best, best * factor), "",
           "| parameter | among them | span of the range | searched |", "|---|---|---|---|"]
    for p in searched(cfg):
        values = [t.params[p.name] for t in near if p.name in t.params]
        where = "" if len(values) == len(near) else " (%d of %d)" % (len(values), len(near))
        if not values:
            out.append("| %s | - | - | %s |" % (p.name, p.describe()))
        elif p.kind == "choice":
            out.append("| %s | %s%s | - | %s |" % (p.name, ", ".join(
                "%s %d" % (c, values.count(c)) for c in p.choices if c in values), where,
                p.describe()))
        else:
            lo, hi = min(values), max(values)
            text = p.format(lo) if lo == hi else "%s to %s" % (p.format(lo), p.format(hi))
            out.append("| %s | %s%s | %.0f %% | %s |" % (
                p.name, text, where, 100.0 * (hi - lo) / (p.high - p.low), p.describe()))
    return out + [""]


def format_value(name, value):
    if value is None:
        return "-"
    return next(p for p in SPACE if p.name == name).format(value)


def profile_path(name):
    """The file of a profile: NAME.profile in scenarios/profiles, or NAME itself if it holds a
    '/' or ends in .profile (as highway-intent resolves --profile)."""
    if "/" in name or name.endswith(".profile"):
        return os.path.abspath(name)
    if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]*", name):
        raise CalibrationError("profile name %r: letters, digits, '.', '_', '-' only" % name)
    return os.path.join(PROFILES, name + ".profile")


def export(st, name, now=None):
    """Writes the best complete trial as a profile; returns its path."""
    study = st.optuna_study(create=False)
    complete = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    if not complete:
        raise CalibrationError("%s has no complete trial to export" % st.dir)
    best = study.best_trial
    date = now or time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    origin = "trial %d, objective %.4f, study %s, %s" % (best.number, best.value, st.dir, date)
    path = profile_path(name)
    title = os.path.basename(path)[:-len(".profile")] if path.endswith(".profile") else name
    lines = ["# highway-intent profile %s: the best trial of scenarios/calibrate.py" % title,
             "# Fitted to the published no-obstacle Tables I-II at %s: %s." % (
                 scale_words(st.cfg), scale_text(st.cfg)),
             "# Objective %.4f: sum over the four cells of ((%% successful - published) / 10)^2"
             " + ln(successful /veh/h ratio)^2 + ln(unsuccessful /veh/h ratio)^2." % best.value,
             "# Options given on the command line override these.", ""]
    for o in trial_options(st.cfg, best.params):
        lines.append("%s  # %s" % (o, origin))
    for s in st.cfg["set"]:
        lines.append("--%s  # every calibration run's setting (--set), not fitted; study %s" % (
            s, st.dir))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    write_whole(path, "\n".join(lines) + "\n")
    return path


RECORD_FORMAT = "intent-sharing calibration record 1"
RECORD_SKIPPED = ("storage", "binary")  # the machine's, not the study's


def record(st, path):
    """Writes the study (its settings and every trial) to path as JSON; returns the number of
    trials."""
    study = st.optuna_study(create=False)
    trials = []
    for t in study.get_trials(deepcopy=False):
        trials.append({
            "number": t.number, "state": t.state.name, "value": t.value, "params": t.params,
            "distributions": {k: json.loads(optuna.distributions.distribution_to_json(d))
                              for k, d in t.distributions.items()},
            "intermediate_values": {str(k): v for k, v in sorted(
                t.intermediate_values.items())},
            "user_attrs": t.user_attrs, "system_attrs": t.system_attrs})
    data = {"format": RECORD_FORMAT, "study": st.dir,
            "settings": {k: v for k, v in st.cfg.items() if k not in RECORD_SKIPPED},
            "trials": trials}
    write_whole(path, json.dumps(data, indent=1, sort_keys=True) + "\n")
    return len(trials)


def read_record(path):
    """The record in path: (settings, [FrozenTrial to add, in order], how many of the recorded
    trials were running). Checked whole before anything is written."""
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        raise CalibrationError("--restore %s: %s" % (path, e))
    if not isinstance(data, dict) or data.get("format") != RECORD_FORMAT:
        raise CalibrationError("--restore %s: not a calibration record (%s)" % (
            path, RECORD_FORMAT))
    cfg = dict(DEFAULTS)
    cfg.update(data["settings"])
    names = {p.name for p in searched(cfg)}
    states = optuna.trial.TrialState
    out = []
    running = 0
    for i, t in enumerate(data["trials"]):
        where = "--restore %s: trial %s" % (path, t.get("number"))
        try:
            if t["number"] != i:
                raise CalibrationError("%s: trials must be numbered 0, 1, ... in order" % where)
            state = states[t["state"]]
            if set(t["params"]) - names:
                raise CalibrationError("%s searches %s, which this study does not" % (
                    where, ", ".join(sorted(set(t["params"]) - names))))
            common = dict(params=t["params"], distributions={
                k: optuna.distributions.json_to_distribution(json.dumps(d))
                for k, d in t["distributions"].items()},
                intermediate_values={int(k): v for k, v in t["intermediate_values"].items()},
                user_attrs=t["user_attrs"], system_attrs=t["system_attrs"])
            if state == states.RUNNING:
                running += 1
                # Its worker is gone with the machine: failed and queued again, as
                # recover_stale does.
                out.append(optuna.trial.create_trial(state=states.FAIL, **common))
                out.append(optuna.trial.create_trial(
                    state=states.WAITING, system_attrs={"fixed_params": t["params"]},
                    user_attrs={"retry_of": t["number"]}))
            elif state == states.WAITING:
                out.append(optuna.trial.create_trial(
                    state=states.WAITING, user_attrs=t["user_attrs"],
                    system_attrs=t["system_attrs"]))
            else:
                out.append(optuna.trial.create_trial(state=state, value=t["value"], **common))
        except CalibrationError:
            raise
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise CalibrationError("%s: malformed (%s: %s)" % (where, type(e).__name__, e))
    check_settings(cfg)
    return cfg, out, running


def restore(st, path, args):
    """Creates in st.dir, which holds no study, the study recorded in path; returns (trials
    recorded, how many of them were running and are queued again). The storage is written
    whole or not at all (the default SQLite file is built aside and moved into place)."""
    require_optuna()
    if st.exists():
        raise CalibrationError("--restore: %s holds a study already: restore into a new "
                               "directory" % st.dir)
    cfg, trials, running = read_record(path)
    st.cfg = cfg
    default_db = os.path.join(st.dir, "study.db")
    building = None if st.storage_url else default_db + ".restoring"
    cfg["storage"] = st.storage_url or "sqlite:///%s" % default_db
    resolve_binary(st, args)
    os.makedirs(st.dir, exist_ok=True)
    if building:
        if os.path.exists(building):
            os.remove(building)
        st.storage_url = "sqlite:///%s" % building
    quiet_optuna()
    storage = st.storage()
    if any(s.study_name == STUDY_NAME for s in optuna.get_all_study_summaries(storage)):
        raise CalibrationError("--restore: %s holds a study already" % st.storage_url)
    study = optuna.create_study(study_name=STUDY_NAME, storage=storage, direction="minimize")
    study.add_trials(trials)
    if building:
        storage.engine.dispose()
        os.replace(building, default_db)
    st.storage_url = cfg["storage"]
    st.save()
    return len(trials) - running, running


def read_profile(path):
    """The options of a profile file, as highway-intent reads them (one --NAME=VALUE per
    line; '#' at the start or after a blank starts a comment)."""
    option = re.compile(r"--[A-Za-z][A-Za-z0-9_]*(::[A-Za-z][A-Za-z0-9_]*)*=\S+")
    out = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = re.sub(r"(^|[ \t])#.*", "", line.rstrip("\n")).strip(" \t\r")
            if not line:
                continue
            if not option.fullmatch(line):
                raise CalibrationError("%s:%d: %r is not one option --NAME=VALUE" % (
                    path, number, line))
            out.append(line)
    return out


# ---------------------------------------------------------------------------------------------
# SLURM


def slurm_script(st, args):
    """The sbatch script of an array of workers."""
    array = "0-%d" % (args.slurm_workers - 1)
    if args.slurm_throttle:
        array += "%%%d" % args.slurm_throttle
    slurm_dir = os.path.join(st.dir, "slurm")
    lines = ["#!/bin/bash",
             "#SBATCH --job-name=intent-sharing-calibrate",
             "#SBATCH --array=" + array,
             "#SBATCH --output=" + os.path.join(slurm_dir, "%A_%a.out")]
    for a in args.slurm_arg:
        lines += ["#SBATCH " + x for x in shlex.split(a)]
    cmd = [sys.executable, os.path.abspath(__file__), st.dir, "--worker", "--budget",
           str(args.budget), "--jobs", str(args.jobs)]
    lines += ["# Each task runs trials against the study's storage until the budget is reached.",
              "set -eu", "exec " + " ".join(shlex.quote(x) for x in cmd), ""]
    return "\n".join(lines)


def submit_slurm(st, args, log):
    script = slurm_script(st, args)
    if args.dry_run:
        sys.stdout.write(script)
        log("calibrate: the sbatch script of %d workers (dry run: nothing submitted or "
            "written)" % args.slurm_workers)
        return 0
    slurm_dir = os.path.join(st.dir, "slurm")
    os.makedirs(slurm_dir, exist_ok=True)
    path = os.path.join(slurm_dir, "calibrate-%s.sbatch" % time.strftime("%Y%m%d-%H%M%S"))
    with open(path, "w") as f:
        f.write(script)
    job = campaign.sbatch(["sbatch", "--parsable", path])
    log("calibrate: submitted %d workers as array job %s (%s); follow it with: %s %s --status"
        % (args.slurm_workers, job, path, os.path.abspath(__file__), st.dir))
    if not args.wait:
        return 0
    return wait_slurm(st, job, args.budget, log, args.near)


def trial_counts(study):
    counts = {}
    for t in study.get_trials(deepcopy=False):
        counts[t.state.name.lower()] = counts.get(t.state.name.lower(), 0) + 1
    return counts


def wait_slurm(st, job, budget, log, near=2.0):
    """Waits until the array job has left the queue, printing the trials' states; 0 if the
    budget was reached."""
    study = st.optuna_study(create=False)
    start = time.time()
    last = None
    while True:
        queued = campaign.slurm_job_queued(job)
        text = ", ".join("%d %s" % (n, k) for k, n in sorted(trial_counts(study).items()))
        if text != last:
            log("calibrate: trials: %s after %s" % (text, campaign.fmt_time(time.time() - start)))
            last = text
        if not queued:
            break
        time.sleep(2)
    trials = study.get_trials(deepcopy=False)
    retried = retried_numbers(trials)
    done = sum(1 for t in trials if ended(t, retried))
    sys.stdout.write(summary(st, near))
    return 0 if done >= budget else 1


# ---------------------------------------------------------------------------------------------
# Command line


def given_settings(args):
    given = {}
    for k in ("seeds", "length", "duration", "warmup", "sampler_seed", "start_top"):
        v = getattr(args, k)
        if v is not None:
            given[k] = v
    if args.start_from is not None:
        given["start_from"] = start_from_path(args.start_from)
        given.setdefault("start_top", DEFAULTS["start_top"])
    if args.set is not None:
        given["set"] = [s.lstrip("-") for s in args.set]
    for k in ("length", "duration", "warmup"):
        if k in given:
            given[k] = float(given[k])
    return given


def start_from_path(text):
    """--start-from: a calibration directory, else a profile (a file, or NAME of
    scenarios/profiles/NAME.profile) when one exists, else the path as given (refused later as
    neither)."""
    path = os.path.abspath(text)
    if os.path.exists(path):
        return path
    try:
        profile = profile_path(text)
    except CalibrationError:
        return path
    return profile if os.path.isfile(profile) else path


def resolve_binary(st, args):
    """The program: --binary, else the build profile's (built first unless --no-build); kept
    in calibration.json for resuming."""
    if args.binary:
        st.cfg["binary"] = os.path.abspath(args.binary)
    elif not st.cfg.get("binary"):
        if not args.no_build:
            campaign.build(args.build_profile)
        st.cfg["binary"] = campaign.find_binary(args.build_profile)
    if not os.access(st.cfg["binary"], os.X_OK):
        raise CalibrationError("%s is not an executable" % st.cfg["binary"])


def dry_run(st, args):
    values = default_values(st.cfg)
    options = trial_options(st.cfg, values)
    program = args.binary or st.cfg.get("binary") or campaign.PROGRAM
    runs = campaign.expand(trial_grid(st.cfg, options))
    name = trial_name(st.cfg, options)
    for n, a in runs:
        print("%s/%s: %s" % (name, n, " ".join(shlex.quote(x) for x in [program] + a)))
    print("calibrate: trial 0 (the defaults), %d runs; later trials are TPE's (dry run: nothing "
          "built, run or written)" % len(runs), file=sys.stderr)
    return 0


def main(argv=None, runner=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("dir", nargs="?", help="the calibration directory")
    p.add_argument("--budget", type=int, default=30, help="trials to end in all (default 30)")
    p.add_argument("--seeds", type=int, help="RngRun 1..K per trial (default %d)" %
                   DEFAULTS["seeds"])
    p.add_argument("--length", type=float, help="road [m] (default %g)" % DEFAULTS["length"])
    p.add_argument("--duration", type=float, help="measured time [s] (default %g)" %
                   DEFAULTS["duration"])
    p.add_argument("--warmup", type=float, help="warm-up [s] (default %g)" % DEFAULTS["warmup"])
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="an option of every run (default: channel=wave radio=abstract); pins a "
                   "searched parameter")
    p.add_argument("--sampler-seed", type=int, dest="sampler_seed",
                   help="TPE's seed (default %d)" % DEFAULTS["sampler_seed"])
    p.add_argument("--start-from", dest="start_from", metavar="DIR|PROFILE",
                   help="a new study's trials after the defaults: the best of the calibration "
                   "in DIR (e.g. a fit at reduced scale, to start one at the study's scale), "
                   "or the values of an exported profile (a file or a name)")
    p.add_argument("--start-top", dest="start_top", type=int, metavar="K",
                   help="with --start-from: its K best complete trials (default %d)" %
                   DEFAULTS["start_top"])
    p.add_argument("--storage", help="Optuna storage URL (default sqlite:///DIR/study.db)")
    p.add_argument("--jobs", "-j", type=int, default=1,
                   help="parallel runs within a trial (default 1)")
    p.add_argument("--build-profile", choices=["optimized", "default"], default="optimized",
                   help="the build whose highway-intent runs (default optimized)")
    p.add_argument("--binary", help="the highway-intent program (default: the build's)")
    p.add_argument("--no-build", action="store_true", help="do not build first")
    p.add_argument("--dry-run", action="store_true",
                   help="print the runs of the first trial (with --slurm: the sbatch script)")
    p.add_argument("--status", action="store_true", help="print the trials, run nothing")
    p.add_argument("--near", type=float, default=2.0, metavar="FACTOR",
                   help="the summary's values near the best: the complete trials within this "
                   "factor of its objective (default 2)")
    p.add_argument("--score", nargs="+", metavar="DB",
                   help="the objective of outcome databases (no DIR), run nothing")
    p.add_argument("--export", metavar="NAME",
                   help="write the best trial as scenarios/profiles/NAME.profile, run nothing")
    p.add_argument("--record", metavar="FILE",
                   help="write the study, every trial, to FILE (JSON), run nothing")
    p.add_argument("--restore", metavar="FILE",
                   help="create in the new DIR the study recorded in FILE, run nothing; the "
                   "usual command then resumes it")
    p.add_argument("--slurm", action="store_true", help="submit an array of workers")
    p.add_argument("--slurm-workers", type=int, default=4, help="array tasks (default 4)")
    p.add_argument("--wait", action="store_true",
                   help="with --slurm: wait for the array, showing the trials' progress")
    p.add_argument("--slurm-arg", action="append", default=[],
                   help="sbatch options, e.g. --slurm-arg='--partition=short --time=4:00:00'")
    p.add_argument("--slurm-throttle", type=int, default=0,
                   help="at most this many tasks at once (0: no limit)")
    p.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.budget < 0 or args.jobs < 1 or args.slurm_workers < 1 or args.slurm_throttle < 0:
        p.error("--budget must be >= 0, --jobs and --slurm-workers >= 1, --slurm-throttle >= 0")
    if (args.dir is None) == (args.score is None):
        p.error("give DIR, or --score DB ... without DIR")
    if not args.near >= 1:
        p.error("--near must be >= 1")
    if args.wait and not args.slurm:
        p.error("--wait goes with --slurm")
    if args.start_top is not None and (args.start_top < 1 or args.start_from is None):
        p.error("--start-top K goes with --start-from, K >= 1")
    if args.restore and (args.slurm or args.status or args.export or args.record or any(
            getattr(args, k) is not None for k in ("seeds", "length", "duration", "warmup",
                                                   "set", "sampler_seed", "start_from"))):
        p.error("--restore takes the record's settings: give it only --storage, --binary, "
                "--build-profile or --no-build")

    def log(text):
        print(text, file=sys.stderr)
        sys.stderr.flush()

    try:
        if args.score:
            sys.stdout.write(score(args.score))
            return 0
        st = Study(args.dir, args.storage)
        if args.restore:
            recorded, again = restore(st, args.restore, args)
            log("calibrate: restored %d recorded trials from %s into %s%s; resume with: %s %s "
                "--budget N" % (recorded, args.restore, st.dir,
                                " (%d running when recorded: queued again)" % again
                                if again else "",
                                os.path.abspath(__file__), st.dir))
            return 0
        if args.status or args.export or args.record:
            st.load()
            if args.export:
                log("calibrate: wrote %s" % export(st, args.export))
            elif args.record:
                log("calibrate: wrote %s (%d trials)" % (args.record, record(st, args.record)))
            else:
                sys.stdout.write(summary(st, args.near))
            return 0
        st.configure(given_settings(args))
        if args.dry_run and not args.slurm:
            return dry_run(st, args)
        require_optuna()
        if not args.worker:
            resolve_binary(st, args)
        if args.slurm:
            if not args.dry_run:
                st.save()
                st.optuna_study()  # created (with the defaults queued) before the workers
            return submit_slurm(st, args, log)
        if not args.worker:
            st.save()
        rc = work(st, args.budget, args.jobs, runner or campaign.run_local, log)
        if rc != 130:
            sys.stdout.write(summary(st, args.near))
        return rc
    except (CalibrationError, campaign.CampaignError, outcomes.OutcomeError) as e:
        print("calibrate: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    if optuna is None and sys.executable != "/usr/bin/python3" and os.path.exists(
            "/usr/bin/python3") and not os.environ.get("INTENT_SHARING_CALIBRATE_REEXEC"):
        # Debian's packages belong to /usr/bin/python3 (not to a pyenv or a virtualenv).
        os.environ["INTENT_SHARING_CALIBRATE_REEXEC"] = "1"
        os.execv("/usr/bin/python3", ["/usr/bin/python3", os.path.abspath(__file__)]
                 + sys.argv[1:])
    sys.exit(main())
