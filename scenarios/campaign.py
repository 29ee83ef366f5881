#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Campaigns of highway-intent runs: a grid of options x seeds, run locally on N workers or as a
SLURM job array, resumable, each run in its own directory writing its own outcome database, then
merged into one database for scenarios/report.py.

  scenarios/campaign.py run DIR [grid] [--jobs N]          run (or resume) on this machine
  scenarios/campaign.py run DIR [grid] --slurm [--wait]    submit an array and a merge job
  scenarios/campaign.py status DIR                         complete/running/failed/missing
  scenarios/campaign.py merge DIR                          DIR/outcomes.db from the runs
  scenarios/campaign.py list DIR                           every run and its command line
  scenarios/campaign.py cost DIR [--compare NAME]          CPU time per configuration (and the
                                                           ratio between NAME's values)

The grid (default: the study's) is stored in DIR/campaign.json by the first `run`; later calls
on DIR reuse it (a different grid needs another directory, or --new-grid):

  --scenarios no-obstacle obstacle  --densities 15 25  --predictors baseline intent
  --runs 1 2 3 4 5 (RngRun values; or --seeds N for 1..N)
  --set NAME=VALUE        an option for every run: duration=600, length=3000,
                          ns3::CoordinationController::Horizon=6s, ...
  --axis NAME=V1,V2,...   one more axis (any option of the program or attribute):
                          penetration=0,0.25,0.5,0.75,1, dataRate=6,12,18,
                          intentPolicy=tracking,periodic, intentRate=2,5,10,
                          dPred=400,500,600, channel=ideal,wave,
                          ns3::HighwayTraffic::CarTimeGap=1.0,1.5, ...
  --dry-run               print every run of the grid and its command line; nothing is
                          built, run or written

A rerun skips complete runs and redoes failed, interrupted and missing ones. Runs call the built
program directly (build/ns-3.37-<profile>/...; the campaign builds it first unless --no-build,
and --binary overrides), with --db=outcomes.db in DIR/runs/<name>/, which also holds the
command line (args.json), stdout.log and stderr.log.
"""

import argparse
import concurrent.futures
import fcntl
import glob
import hashlib
import json
import os
import re
import shlex
import signal
import socket
import statistics
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import outcomes  # noqa: E402

PROGRAM = "highway-intent"
DEFAULT_GRID = {
    "scenarios": ["no-obstacle", "obstacle"],
    "densities": ["15", "25"],
    "predictors": ["baseline", "intent"],
    "runs": [1, 2, 3, 4, 5],
    "set": [],
    "axes": [],
}


class CampaignError(Exception):
    """A campaign that cannot be run as asked."""


# ---------------------------------------------------------------------------------------------
# The grid


def parse_assignment(text, what):
    if "=" not in text or text.startswith("="):
        raise CampaignError("%s %r: use NAME=VALUE" % (what, text))
    name, value = text.split("=", 1)
    return name.lstrip("-"), value


def expand(grid):
    """Every run of the grid, in a fixed order: a list of (name, [program arguments])."""
    axes = [("scenario", list(grid["scenarios"])), ("density", list(grid["densities"])),
            ("predictor", list(grid["predictors"]))]
    for a in grid["axes"]:
        name, values = parse_assignment(a, "--axis")
        values = [v for v in values.split(",") if v != ""]
        if not values:
            raise CampaignError("--axis %s has no values" % a)
        axes.append((name, values))
    axes.append(("RngRun", [str(r) for r in grid["runs"]]))
    fixed = [parse_assignment(s, "--set") for s in grid["set"]]
    names = [n for n, _ in axes]
    for n, _ in fixed:
        if n in names:
            raise CampaignError("%s is both an axis and a --set option" % n)
        if n in ("db", "quiet"):
            raise CampaignError("--set %s: the campaign sets it for every run" % n)
    runs = [[]]
    for name, values in axes:
        if len(set(values)) != len(values):
            raise CampaignError("%s lists a value twice" % name)
        runs = [r + [(name, v)] for r in runs for v in values]
    out = []
    for r in runs:
        args = ["--%s=%s" % (n, v) for n, v in fixed + r] + ["--db=outcomes.db"]
        label = "_".join(slug(n, v) for n, v in r)
        # The hash tells runs apart whose labels collide after slugging.
        digest = hashlib.sha1("\0".join(args).encode()).hexdigest()[:8]
        out.append(("%s_%s" % (label, digest), args))
    return out


def slug(name, value):
    short = {"scenario": "", "density": "d", "predictor": "", "RngRun": "r"}
    head = short.get(name, name.split("::")[-1] + "-")
    text = head + value
    return "".join(c if c.isalnum() or c in "-." else "-" for c in text)


# ---------------------------------------------------------------------------------------------
# The program


def tree_dir(profile, root=None):
    """The managed ns-3 tree of a build profile (utils/bootstrap.sh makes it)."""
    return os.path.join(root or ROOT, "build", "ns-3.37-%s" % profile)


def find_binary(profile):
    tree = tree_dir(profile)
    pattern = os.path.join(tree, "build", "contrib", "intent-sharing", "examples",
                           "ns3.37-%s-%s" % (PROGRAM, profile))
    hits = glob.glob(pattern)
    if not hits:
        raise CampaignError("no %s in %s: build it (./ns3 --profile=%s build) or give --binary"
                            % (PROGRAM, tree, profile))
    return hits[0]


def build_flavour(profile, root=None):
    """How the module of a managed tree is compiled, from its CMake cache: 'ordinary', or
    'profile-guided and link-time optimised (utils/pgo-build.sh)' and the like."""
    cache = os.path.join(tree_dir(profile, root), "cmake-cache", "CMakeCache.txt")
    values = {}
    try:
        with open(cache) as f:
            for line in f:
                m = re.match(r"(INTENT_SHARING_(?:PGO|LTO)):[A-Z]+=(.*)$", line.strip())
                if m:
                    values[m.group(1)] = m.group(2)
    except OSError:
        return "unknown (no %s)" % cache
    pgo = values.get("INTENT_SHARING_PGO", "")
    lto = values.get("INTENT_SHARING_LTO", "OFF").upper() in ("ON", "1", "TRUE", "YES")
    parts = []
    if pgo == "use":
        parts.append("profile-guided")
    elif pgo == "generate":
        parts.append("instrumented for profiling (slow)")
    if lto:
        parts.append("link-time")
    if not parts:
        return "ordinary"
    return " and ".join(parts) + " optimised (utils/pgo-build.sh)"


def build(profile):
    print("campaign: building the %s profile (./ns3 --profile=%s build)" % (profile, profile),
          file=sys.stderr)
    rc = subprocess.call([os.path.join(ROOT, "ns3"), "--profile=" + profile, "build"])
    if rc != 0:
        raise CampaignError("the build failed")


# ---------------------------------------------------------------------------------------------
# Run directories


class Campaign:
    def __init__(self, directory):
        self.dir = os.path.abspath(directory)
        self.runs_dir = os.path.join(self.dir, "runs")
        self.config_path = os.path.join(self.dir, "campaign.json")
        self.grid = None
        self.binary = None
        self.binary_given = False
        self.profile = "optimized"

    def load(self):
        if not os.path.isfile(self.config_path):
            raise CampaignError("%s is not a campaign directory (no campaign.json)" % self.dir)
        with open(self.config_path) as f:
            data = json.load(f)
        self.grid = data["grid"]
        self.binary = data.get("binary")
        self.binary_given = data.get("binary_given", False)
        self.profile = data.get("profile", "optimized")
        return self

    def save(self):
        os.makedirs(self.runs_dir, exist_ok=True)
        tmp = self.config_path + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"grid": self.grid, "binary": self.binary,
                       "binary_given": self.binary_given, "profile": self.profile}, f, indent=1)
        os.replace(tmp, self.config_path)

    def runs(self):
        return expand(self.grid)

    def run_dir(self, name):
        return os.path.join(self.runs_dir, name)

    def status(self, name):
        """complete, failed, running, interrupted or missing."""
        d = self.run_dir(name)
        st, _ = outcomes.run_status(os.path.join(d, "outcomes.db"))
        if st == "running":
            return "running" if self._alive(d) else "interrupted"
        if st == "missing" and os.path.isfile(os.path.join(d, "exit-code")):
            with open(os.path.join(d, "exit-code")) as f:
                if f.read().strip() not in ("", "0"):
                    return "failed"
        if st == "missing" and self._alive(d):
            return "running"
        return st

    def _alive(self, d):
        """Whether the process that runs d still exists (local) or its SLURM job does."""
        try:
            with open(os.path.join(d, "owner")) as f:
                kind, host, ident = f.read().split()
        except (OSError, ValueError):
            return False
        if kind == "pid":
            if host != socket.gethostname():
                return True  # another machine's: cannot tell, assume it runs
            try:
                os.kill(int(ident), 0)
                return True
            except (OSError, ValueError):
                return False
        if kind == "slurm":
            return slurm_job_queued(ident, timeout=30)
        return False

    def counts(self):
        c = {"complete": 0, "running": 0, "interrupted": 0, "failed": 0, "missing": 0}
        for name, _ in self.runs():
            c[self.status(name)] += 1
        return c

    def pending(self):
        return [(n, a) for n, a in self.runs() if self.status(n) in ("failed", "interrupted",
                                                                     "missing")]


def execute(campaign, name, args, owner=None):
    """Runs one program in its directory (replacing any earlier attempt); returns its exit code.

    owner: what status() checks while the database says `running` (None: the program's pid)."""
    d = campaign.run_dir(name)
    os.makedirs(d, exist_ok=True)
    for f in ("outcomes.db", "outcomes.db-journal", "stdout.log", "stderr.log", "exit-code"):
        try:
            os.remove(os.path.join(d, f))
        except FileNotFoundError:
            pass
    cmd = [campaign.binary] + args
    with open(os.path.join(d, "args.json"), "w") as f:
        json.dump(cmd, f)
    with open(os.path.join(d, "stdout.log"), "w") as out, \
            open(os.path.join(d, "stderr.log"), "w") as err:
        proc = subprocess.Popen(cmd, cwd=d, stdout=out, stderr=err, start_new_session=True)
        # Who runs it: the program itself locally, the array job on SLURM.
        with open(os.path.join(d, "owner"), "w") as f:
            f.write(owner if owner else "pid %s %d\n" % (socket.gethostname(), proc.pid))
        with _LOCK:
            _CHILDREN.add(proc)
        try:
            rc = proc.wait()
        finally:
            with _LOCK:
                _CHILDREN.discard(proc)
    with open(os.path.join(d, "exit-code"), "w") as f:
        f.write("%d\n" % rc)
    return rc


_LOCK = threading.Lock()
_CHILDREN = set()


def terminate_children():
    """SIGTERM to the process group of every run still going."""
    with _LOCK:
        for p in list(_CHILDREN):
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except OSError:
                pass


def stop_children(signum, frame):
    terminate_children()
    raise KeyboardInterrupt


def slurm_job_queued(job, timeout=60):
    """True while SLURM job (or array) `job` is in the queue, and when squeue cannot answer
    (absent, or no answer within `timeout` s): then the caller trusts what it has."""
    try:
        out = subprocess.run(["squeue", "-h", "-j", job, "-o", "%T"], timeout=timeout,
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             universal_newlines=True)
    except (OSError, subprocess.TimeoutExpired):
        return True
    return out.returncode == 0 and out.stdout.strip() != ""


def lock(campaign):
    """One campaign process per directory at a time."""
    os.makedirs(campaign.dir, exist_ok=True)
    f = open(os.path.join(campaign.dir, ".lock"), "w")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise CampaignError("another campaign process works in %s" % campaign.dir)
    return f


# ---------------------------------------------------------------------------------------------
# Commands


def fmt_time(seconds):
    seconds = int(round(seconds))
    if seconds < 120:
        return "%d s" % seconds
    if seconds < 7200:
        return "%d min %02d s" % (seconds // 60, seconds % 60)
    return "%d h %02d min" % (seconds // 3600, seconds % 3600 // 60)


def run_local(campaign, todo, jobs):
    total = len(campaign.runs())
    # Counted, not inferred from todo: a caller may run part of the pending runs (calibrate.py
    # runs a trial seed by seed).
    done0 = campaign.counts()["complete"]
    print("campaign: %d runs, %d complete, %d to run on %d workers" % (
        total, done0, len(todo), jobs), file=sys.stderr)
    if not todo:
        return 0
    start = time.time()
    owner = None  # the program's own pid
    failed = []
    finished = 0
    old = signal.signal(signal.SIGTERM, stop_children)
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
    try:
        futures = {pool.submit(execute, campaign, n, a, owner): n for n, a in todo}
        for fut in concurrent.futures.as_completed(futures):
            name = futures[fut]
            rc = fut.result()
            finished += 1
            status = campaign.status(name)
            if status != "complete":
                failed.append(name)
            elapsed = time.time() - start
            left = elapsed / finished * (len(todo) - finished)
            print("campaign: [%d/%d] %s %s (exit %d); %d failed so far, %s elapsed, about %s "
                  "left" % (finished, len(todo), status, name, rc, len(failed),
                            fmt_time(elapsed), fmt_time(left)), file=sys.stderr)
    except KeyboardInterrupt:
        pool.shutdown(wait=False, cancel_futures=True)
        terminate_children()
        print("campaign: interrupted; run the same command again to resume", file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, old)
    pool.shutdown()
    print("campaign: %d of %d runs complete in %s" % (
        campaign.counts()["complete"], total, fmt_time(time.time() - start)), file=sys.stderr)
    for name in failed:
        print("campaign: failed: %s (see %s)" % (
            name, os.path.join(campaign.run_dir(name), "stderr.log")), file=sys.stderr)
    return 1 if failed else 0


def submit_slurm(campaign, todo, args):
    if not todo:
        print("campaign: every run is complete; merging", file=sys.stderr)
    slurm_dir = os.path.join(campaign.dir, "slurm")
    os.makedirs(slurm_dir, exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    script = os.path.abspath(__file__)
    extra = []
    for a in args.slurm_arg:
        extra += shlex.split(a)
    jobs = []
    chunk = args.slurm_max_array
    for part, first in enumerate(range(0, len(todo), chunk)):
        names = [n for n, _ in todo[first:first + chunk]]
        tasks = os.path.join(slurm_dir, "tasks-%s-%d.txt" % (stamp, part))
        with open(tasks, "w") as f:
            f.write("\n".join(names) + "\n")
        for n in names:
            # Until the task starts, the run is pending in this job (not missing).
            with open(os.path.join(_mkdir(campaign.run_dir(n)), "owner"), "w") as f:
                f.write("slurm %s pending\n" % socket.gethostname())
        array = "0-%d" % (len(names) - 1)
        if args.slurm_throttle:
            array += "%%%d" % args.slurm_throttle
        cmd = ["sbatch", "--parsable", "--job-name=intent-sharing", "--array=" + array,
               "--output=" + os.path.join(slurm_dir, "%A_%a.out")] + extra + [
            "--wrap", "exec %s %s task %s %s \"$SLURM_ARRAY_TASK_ID\"" % (
                shlex.quote(sys.executable), shlex.quote(script), shlex.quote(campaign.dir),
                shlex.quote(tasks))]
        job = sbatch(cmd)
        jobs.append(job)
        for n in names:
            with open(os.path.join(campaign.run_dir(n), "owner"), "w") as f:
                f.write("slurm %s %s\n" % (socket.gethostname(), job))
        print("campaign: submitted %d runs as array job %s" % (len(names), job), file=sys.stderr)
    cmd = ["sbatch", "--parsable", "--job-name=intent-sharing-merge",
           "--output=" + os.path.join(slurm_dir, "merge-%j.out")] + extra
    if jobs:
        cmd.append("--dependency=afterany:" + ":".join(jobs))
    cmd += ["--wrap", "exec %s %s merge %s" % (shlex.quote(sys.executable), shlex.quote(script),
                                               shlex.quote(campaign.dir))]
    job = sbatch(cmd)
    print("campaign: merge job %s (after %s) writes %s" % (
        job, ", ".join(jobs) or "nothing", os.path.join(campaign.dir, "outcomes.db")),
        file=sys.stderr)
    if args.wait:
        wait_slurm(campaign, job)
        counts = campaign.counts()
        print("campaign: " + ", ".join("%d %s" % (v, k) for k, v in counts.items()),
              file=sys.stderr)
        merged = os.path.join(campaign.dir, "outcomes.db")
        if not os.path.isfile(merged):
            print("campaign: the merge job wrote no %s (see %s)" % (
                merged, os.path.join(slurm_dir, "merge-%s.out" % job)), file=sys.stderr)
            return 1
        return 0 if counts["complete"] == len(campaign.runs()) else 1
    print("campaign: follow it with: %s status %s" % (script, campaign.dir), file=sys.stderr)
    return 0


def wait_slurm(campaign, merge_job):
    """Waits for the merge job (which waits for the arrays), printing progress."""
    last = None
    start = time.time()
    while True:
        queued = slurm_job_queued(merge_job)
        counts = campaign.counts()
        text = ", ".join("%d %s" % (v, k) for k, v in counts.items())
        if text != last:
            print("campaign: %s after %s" % (text, fmt_time(time.time() - start)),
                  file=sys.stderr)
            last = text
        if not queued:
            return
        time.sleep(1)


def _mkdir(d):
    os.makedirs(d, exist_ok=True)
    return d


def sbatch(cmd):
    try:
        out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True)
    except OSError as e:
        raise CampaignError("sbatch: %s (is SLURM installed?)" % e)
    if out.returncode != 0:
        raise CampaignError("sbatch failed: %s" % out.stderr.strip())
    return out.stdout.strip().split(";")[0]


def cmd_run(args):
    campaign = Campaign(args.dir)
    given = {k: getattr(args, k) for k in DEFAULT_GRID if getattr(args, k) is not None}
    if args.seeds is not None:
        if args.seeds < 1:
            raise CampaignError("--seeds must be >= 1")
        if "runs" in given:
            raise CampaignError("give --runs or --seeds, not both")
        given["runs"] = list(range(1, args.seeds + 1))
    if os.path.isfile(campaign.config_path):
        campaign.load()
        grid = dict(campaign.grid)
        grid.update(given)
        if given and grid != campaign.grid and not args.new_grid:
            raise CampaignError("%s holds another grid (campaign.json); use a new directory, "
                                "or --new-grid to replace it (complete runs of the same "
                                "options are kept)" % campaign.dir)
        campaign.grid = grid
    else:
        campaign.grid = dict(DEFAULT_GRID)
        campaign.grid.update(given)
    if any(r < 0 for r in campaign.grid["runs"]):
        raise CampaignError("RngRun values must be >= 0")
    runs = expand(campaign.grid)  # validates the grid before anything is written
    if args.dry_run:
        program = args.binary or campaign.binary or PROGRAM
        for name, a in runs:
            print("%s: %s" % (name, " ".join(shlex.quote(x) for x in [program] + a)))
        print("campaign: %d runs (dry run: nothing built, run or written)" % len(runs),
              file=sys.stderr)
        return 0
    guard = lock(campaign)
    try:
        # An explicit program is kept for resuming; else the profile's build (built first).
        if args.binary:
            campaign.binary = os.path.abspath(args.binary)
            campaign.binary_given = True
        elif not campaign.binary_given:
            if args.profile:
                campaign.profile = args.profile
            if not args.no_build:
                build(campaign.profile)
            campaign.binary = find_binary(campaign.profile)
        if not os.access(campaign.binary, os.X_OK):
            raise CampaignError("%s is not an executable" % campaign.binary)
        campaign.save()
        todo = campaign.pending()
        if args.slurm:
            return submit_slurm(campaign, todo, args)
        rc = run_local(campaign, todo, args.jobs)
        if rc == 0 and not args.no_merge:
            rc = cmd_merge(argparse.Namespace(dir=campaign.dir, out=None))
        return rc
    finally:
        guard.close()


def cmd_task(args):
    """One SLURM array task: the run on line TASK of the task file."""
    campaign = Campaign(args.dir).load()
    with open(args.tasks) as f:
        names = [line.strip() for line in f if line.strip()]
    if not 0 <= args.index < len(names):
        raise CampaignError("task %d: the task file has %d runs" % (args.index, len(names)))
    name = names[args.index]
    runs = dict(campaign.runs())
    if name not in runs:
        raise CampaignError("run %s is not in the campaign's grid" % name)
    if campaign.status(name) == "complete":
        print("campaign: %s is complete already" % name)
        return 0
    # This task alone (JOB_TASK), so that a task killed while others run counts as interrupted.
    owner = "slurm %s %s_%s" % (socket.gethostname(), os.environ.get("SLURM_ARRAY_JOB_ID", "?"),
                                os.environ.get("SLURM_ARRAY_TASK_ID", "?"))
    rc = execute(campaign, name, runs[name], owner)
    print("campaign: %s: exit %d, %s" % (name, rc, campaign.status(name)))
    return rc


def cmd_status(args):
    campaign = Campaign(args.dir).load()
    counts = {}
    rows = []
    for name, _ in campaign.runs():
        s = campaign.status(name)
        counts[s] = counts.get(s, 0) + 1
        rows.append((s, name))
    total = len(rows)
    if args.verbose:
        for s, name in rows:
            print("%-11s %s" % (s, name))
    order = ["complete", "running", "interrupted", "failed", "missing"]
    print("%d runs: " % total + ", ".join("%d %s" % (counts.get(k, 0), k) for k in order))
    merged = os.path.join(campaign.dir, "outcomes.db")
    if os.path.isfile(merged):
        s = outcomes.summary(merged)
        print("merged %s: %d complete runs, %d coordinations" % (
            merged, s["runs"]["complete"], s["coordinations"]))
    for s, name in rows:
        if s == "failed" and not args.verbose:
            print("failed: %s (%s)" % (name, os.path.join(campaign.run_dir(name), "stderr.log")))
    return 0 if counts.get("complete", 0) == total else 3


# highway-intent's cost line: wall and CPU [s] of the run, of the part after the warm-up, and
# the real-time factors of that part (wall, CPU).
COST_LINE = re.compile(r"^cost: wall ([0-9.]+) s, CPU ([0-9.]+) s; after the warm-up wall "
                       r"([0-9.]+) s, CPU ([0-9.]+) s, real-time factor ([0-9.]+) \(wall\), "
                       r"([0-9.]+) \(CPU\)", re.M)


def run_cost(campaign, name):
    """What a complete run cost, from its stdout.log's cost line and its database: dict with
    cpu (whole run), cpu_warmup, cpu_measured [s], warmup and duration [simulated s]; None if
    the run is not complete or printed no cost line (--quiet prints it too)."""
    d = campaign.run_dir(name)
    st, row = outcomes.run_status(os.path.join(d, "outcomes.db"))
    if st != "complete":
        return None
    try:
        with open(os.path.join(d, "stdout.log"), errors="replace") as f:
            m = COST_LINE.search(f.read())
    except OSError:
        return None
    if not m:
        return None
    cpu, measured = float(m.group(2)), float(m.group(4))
    return {"cpu": cpu, "cpu_warmup": cpu - measured, "cpu_measured": measured,
            "warmup": float(row["warmup_s"]), "duration": float(row["duration_s"])}


def cost_groups(campaign):
    """The complete runs' costs by configuration: {options without RngRun (a tuple of
    NAME=VALUE, as the runs give them): {RngRun: cost}}."""
    groups = {}
    for name, a in campaign.runs():
        c = run_cost(campaign, name)
        if c is None:
            continue
        opts = [x for x in a if not x.startswith("--db=")]
        rng = [x for x in opts if x.startswith("--RngRun=")]
        key = tuple(x for x in opts if not x.startswith("--RngRun="))
        groups.setdefault(key, {})[rng[0].split("=", 1)[1] if rng else "-"] = c
    return groups


def cmd_cost(args):
    campaign = Campaign(args.dir).load()
    groups = cost_groups(campaign)
    if not groups:
        raise CampaignError("no complete run with a cost line in %s" % campaign.dir)
    varying = set()
    keys = list(groups)
    for k in keys:
        for opt in k:
            if any(opt not in other for other in keys):
                varying.add(opt)

    def label(k):
        return " ".join(opt[2:] for opt in k if opt in varying) or "(every run)"

    def rng(values, fmt):
        return (fmt + " (" + fmt + "-" + fmt + ")") % (statistics.median(values), min(values),
                                                        max(values))

    print("CPU time of the complete runs, per configuration: median (range) over its runs;"
          " CPU s per simulated s in the warm-up and after it")
    print("%-56s %4s %24s %22s %22s" % ("configuration", "runs", "CPU s a run", "warm-up",
                                        "after the warm-up"))
    total = 0.0
    for k in sorted(keys, key=label):
        cs = list(groups[k].values())
        total += sum(c["cpu"] for c in cs)
        warm = [c["cpu_warmup"] / c["warmup"] for c in cs if c["warmup"] > 0]
        meas = [c["cpu_measured"] / c["duration"] for c in cs if c["duration"] > 0]
        print("%-56s %4d %24s %22s %22s" % (
            label(k), len(cs), rng([c["cpu"] for c in cs], "%.0f"),
            rng(warm, "%.3f") if warm else "-", rng(meas, "%.3f") if meas else "-"))
    print("all: %d runs, %.2f CPU hours" % (sum(len(g) for g in groups.values()), total / 3600.0))
    if args.compare:
        prefix = "--" + args.compare + "="
        cells = {}
        for k, g in groups.items():
            value = [opt[len(prefix):] for opt in k if opt.startswith(prefix)]
            if not value:
                continue
            rest = tuple(opt for opt in k if not opt.startswith(prefix))
            cells.setdefault(rest, {})[value[0]] = g
        print("\nCPU after the warm-up, %s against %s, run by run (paired by RngRun): median "
              "(range) of the ratio" % (args.compare, "the first value"))
        compared = 0
        for rest in sorted(cells, key=label):
            values = sorted(cells[rest])
            for v in values[1:]:
                a, b = cells[rest][values[0]], cells[rest][v]
                ratios = [b[r]["cpu_measured"] / a[r]["cpu_measured"] for r in sorted(a)
                          if r in b and a[r]["cpu_measured"] > 0]
                if ratios:
                    compared += 1
                    cell = label(rest)
                    print("%-56s %s / %s: %s over %d pairs" % (
                        "-" if cell == "(every run)" else cell, v, values[0],
                        rng(ratios, "%.2f"), len(ratios)))
        if not compared:
            raise CampaignError("--compare %s: no configurations differ in it alone with runs "
                                "of the same RngRun" % args.compare)
    return 0


def cmd_merge(args):
    campaign = Campaign(args.dir).load()
    out = os.path.abspath(args.out or os.path.join(campaign.dir, "outcomes.db"))
    dbs = []
    for name, _ in campaign.runs():
        if campaign.status(name) == "complete":
            dbs.append(os.path.join(campaign.run_dir(name), "outcomes.db"))
    if not dbs:
        raise CampaignError("no complete run to merge in %s" % campaign.dir)
    # Built aside and renamed: a reader never sees half a merge.
    tmp = out + ".merging"
    for f in (tmp, tmp + "-journal"):
        if os.path.exists(f):
            os.remove(f)
    copied, _ = outcomes.merge(tmp, dbs)
    os.replace(tmp, out)
    total = len(campaign.runs())
    print("campaign: merged %d of %d runs into %s" % (copied, total, out), file=sys.stderr)
    return 0


def cmd_list(args):
    campaign = Campaign(args.dir).load()
    for name, a in campaign.runs():
        print("%s: %s" % (name, " ".join(shlex.quote(x) for x in [campaign.binary or PROGRAM] + a)))
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="run or resume a campaign (locally or on SLURM)")
    r.add_argument("dir")
    r.add_argument("--scenarios", nargs="+", choices=["no-obstacle", "obstacle"])
    r.add_argument("--densities", nargs="+")
    r.add_argument("--predictors", nargs="+")
    r.add_argument("--runs", nargs="+", type=int, help="RngRun values")
    r.add_argument("--seeds", type=int, help="RngRun 1..N")
    r.add_argument("--set", action="append", metavar="NAME=VALUE", help="an option of every run")
    r.add_argument("--axis", action="append", dest="axes", metavar="NAME=V1,V2",
                   help="one more axis of the grid")
    r.add_argument("--new-grid", action="store_true", help="replace the directory's grid")
    r.add_argument("--dry-run", action="store_true",
                   help="print the runs and their command lines, write nothing")
    r.add_argument("--jobs", "-j", type=int, default=os.cpu_count(),
                   help="parallel runs (default: all %d cores)" % os.cpu_count())
    r.add_argument("--profile", choices=["optimized", "default"],
                   help="the build to run (default: optimized, or the campaign's)")
    r.add_argument("--binary", help="the highway-intent program (default: the profile's build)")
    r.add_argument("--no-build", action="store_true", help="do not build first")
    r.add_argument("--no-merge", action="store_true", help="do not merge at the end")
    r.add_argument("--slurm", action="store_true", help="submit a SLURM job array instead")
    r.add_argument("--wait", action="store_true",
                   help="with --slurm: wait until merged, showing progress")
    r.add_argument("--slurm-arg", action="append", default=[],
                   help="sbatch options, e.g. --slurm-arg='--partition=short --time=2:00:00'")
    r.add_argument("--slurm-throttle", type=int, default=0,
                   help="at most this many tasks at once (0: no limit)")
    r.add_argument("--slurm-max-array", type=int, default=1000,
                   help="tasks per array job (the cluster's MaxArraySize - 1)")

    t = sub.add_parser("task", help="(internal) one SLURM array task")
    t.add_argument("dir")
    t.add_argument("tasks")
    t.add_argument("index", type=int)

    s = sub.add_parser("status", help="how many runs are complete, running, failed, missing")
    s.add_argument("dir")
    s.add_argument("-v", "--verbose", action="store_true", help="every run")

    m = sub.add_parser("merge", help="merge the complete runs into DIR/outcomes.db")
    m.add_argument("dir")
    m.add_argument("--out", help="merged database (default DIR/outcomes.db)")

    li = sub.add_parser("list", help="every run and its command line")
    li.add_argument("dir")

    co = sub.add_parser("cost", help="the CPU time of the complete runs, per configuration")
    co.add_argument("dir")
    co.add_argument("--compare", metavar="NAME",
                    help="the ratio of the CPU after the warm-up between the values of option "
                         "NAME, run by run (e.g. radio)")

    args = p.parse_args(argv)
    if args.command == "run":
        if args.jobs < 1:
            p.error("--jobs must be >= 1")
        if args.slurm_max_array < 1 or args.slurm_throttle < 0:
            p.error("--slurm-max-array must be >= 1 and --slurm-throttle >= 0")
        if args.wait and not args.slurm:
            p.error("--wait goes with --slurm")
    commands = {"run": cmd_run, "task": cmd_task, "status": cmd_status, "merge": cmd_merge,
                "list": cmd_list, "cost": cmd_cost}
    try:
        return commands[args.command](args)
    except (CampaignError, outcomes.OutcomeError) as e:
        print("campaign: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
