#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Sensitivity of the headline figures to the choices the study leaves unstated.

For each variant (a set of highway-intent options on top of the defaults), each density and
each predictor it applies to, runs highway-intent (optimized build) for every --runs RngRun, one
run at a time, and prints per cell: coordinations, successful and unsuccessful per vehicle-hour
and the percentage successful, each as the mean over the runs with a 95 % confidence interval
(Student t over the runs), plus the overlaps the runs reported.

  scenarios/sensitivity.py --runs 1 2 3 --duration 300 --variants default neighbours-extended

--list prints the variants. Results are also appended, one line per run, to --log (TSV), so an
interrupted study keeps what it measured and --resume skips the runs already there; --report
prints the table from the log alone and runs nothing (each cell over the runs the log has).
"""

import argparse
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CC = "--ns3::CoordinationController::"
HT = "--ns3::HighwayTraffic::"

# name -> (options, predictors it applies to, what it shows)
VARIANTS = {
    "default": ([], ["baseline", "intent"], "the defaults (the study's text)"),
    "old-behaviour": ([CC + "Neighbours=extended", "--ns3::VehiclePerception::NeighbourModel=true-values",
                       CC + "WindowBehind=2", CC + "WindowEdge=constant-speed"],
                      ["baseline", "intent"], "the information sets before the study's knowledge rules"),
    "neighbours-extended": ([CC + "Neighbours=extended"], ["baseline"],
                            "baseline knows the followers' followers too"),
    "model-true-values": (["--ns3::VehiclePerception::NeighbourModel=true-values"], ["baseline", "intent"],
                          "the trigger reads true desired speeds"),
    "behind-2": ([CC + "WindowBehind=2"], ["intent"], "two vehicles behind per lane"),
    "behind-0": ([CC + "WindowBehind=0"], ["intent"], "no vehicle behind"),
    "rear-constant-speed": ([CC + "WindowRear=constant-speed"], ["intent"],
                            "the rearmost members are edge vehicles"),
    "edge-constant-speed": ([CC + "WindowEdge=constant-speed"], ["intent"],
                            "the edge vehicle never brakes"),
    "dpred-200": (["--dPred=200"], ["intent"], "dPred 200 m"),
    "dpred-400": (["--dPred=400"], ["intent"], "dPred 400 m"),
    "dpred-600": (["--dPred=600"], ["intent"], "dPred 600 m"),
    "full-incentive": (["--benefit=full-incentive"], ["baseline", "intent"],
                       "beneficial = MOBIL's full incentive"),
    "both-directions": (["--directions=both"], ["baseline", "intent"],
                        "rightward changes trigger too"),
    "full-incentive-both": (["--benefit=full-incentive", "--directions=both"],
                            ["baseline", "intent"],
                            "MOBIL's full incentive, both directions (keep-right returns)"),
    "check-1s": ([CC + "CheckInterval=1s"], ["baseline", "intent"], "a check every 1 s"),
    "lc-duration-3s": ([CC + "LaneChangeDuration=3s"], ["baseline", "intent"],
                       "completion estimate 3 s after the intended time"),
    "separation-1000": ([CC + "Separation=1000"], ["baseline", "intent"], "1000 m separation"),
    "politeness-0": ([HT + "CarPoliteness=0", HT + "TruckPoliteness=0"], ["baseline", "intent"],
                     "MOBIL politeness 0"),
    "politeness-0.5": ([HT + "CarPoliteness=0.5", HT + "TruckPoliteness=0.5"],
                       ["baseline", "intent"], "MOBIL politeness 0.5"),
    "threshold-0.2": ([HT + "CarChangeThreshold=0.2", HT + "TruckChangeThreshold=0.2"],
                      ["baseline", "intent"], "MOBIL threshold 0.2 m/s^2"),
    "bias-0.2": ([HT + "CarKeepRightBias=0.2", HT + "TruckKeepRightBias=0.2"],
                 ["baseline", "intent"], "MOBIL keep-right bias 0.2 m/s^2"),
    "decision-every-step": ([HT + "LaneChangeInterval=100ms"], ["baseline", "intent"],
                            "a MOBIL decision every step (0.1 s) instead of every 1 s"),
    "prefilter-off": ([CC + "Prefilter=false"], ["baseline", "intent"], "no pre-filter"),
}

PATTERNS = {
    "vehicles": re.compile(r"^vehicles: ([0-9]+)", re.M),
    "count": re.compile(r"^coordinations: ([0-9]+)", re.M),
    "percent": re.compile(r"^successful: ([0-9.]+) %", re.M),
    "ok": re.compile(r"^successful per vehicle-hour: ([0-9.eE+-]+)", re.M),
    "failed": re.compile(r"^unsuccessful per vehicle-hour: ([0-9.eE+-]+)", re.M),
    "overlaps": re.compile(r"^overlaps .*: ([0-9]+)", re.M),
}

# two-sided 95 % Student t quantiles by degrees of freedom
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
       9: 2.262, 10: 2.228}


def program(profile):
    path = os.path.join(ROOT, "build", "ns-3.37-" + profile, "build", "contrib", "intent-sharing",
                        "examples", "ns3.37-highway-intent-" + profile)
    if not os.path.exists(path):
        sys.exit("sensitivity: %s not found; build it first (./ns3 --%s build)" % (path, profile))
    return path


def run_one(exe, args, options, scenario, density, predictor, rng):
    cmd = [exe, "--scenario=" + scenario, "--density=%g" % density,
           "--predictor=" + predictor, "--duration=%g" % args.duration,
           "--warmup=%g" % args.warmup, "--RngRun=%d" % rng] + options
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, cwd="/tmp")
    if out.returncode != 0:
        sys.exit("sensitivity: %s failed:\n%s" % (" ".join(cmd), out.stdout[-2000:]))
    values = {}
    for key, pattern in PATTERNS.items():
        m = pattern.search(out.stdout)
        if not m:
            sys.exit("sensitivity: no '%s' in the output of %s" % (key, " ".join(cmd)))
        values[key] = float(m.group(1))
    return values


def interval(xs):
    n = len(xs)
    mean = sum(xs) / n
    if n < 2:
        return mean, float("nan")
    sd = math.sqrt(sum((x - mean) ** 2 for x in xs) / (n - 1))
    return mean, T95.get(n - 1, 1.96) * sd / math.sqrt(n)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--variants", nargs="+", default=["default"])
    p.add_argument("--densities", nargs="+", type=float, default=[15, 25])
    p.add_argument("--predictors", nargs="+", default=["baseline", "intent"])
    p.add_argument("--scenario", default="no-obstacle", choices=["no-obstacle", "obstacle"])
    p.add_argument("--runs", nargs="+", type=int, default=[1, 2, 3])
    p.add_argument("--duration", type=float, default=300)
    p.add_argument("--warmup", type=float, default=120)
    p.add_argument("--profile", default="optimized", choices=["default", "optimized"])
    p.add_argument("--log", default="sensitivity.tsv")
    p.add_argument("--resume", action="store_true")
    p.add_argument("--report", action="store_true",
                   help="print the table from --log alone, running nothing (a cell shows the "
                        "runs the log has; cells without any are left out)")
    p.add_argument("--list", action="store_true")
    args = p.parse_args()
    if args.list:
        for name, (options, predictors, text) in VARIANTS.items():
            print("%-20s %-18s %s: %s" % (name, ",".join(predictors), text, " ".join(options)))
        return 0
    unknown = [v for v in args.variants if v not in VARIANTS]
    if unknown:
        sys.exit("sensitivity: unknown variant(s) %s (see --list)" % ", ".join(unknown))
    if args.duration <= 0 or args.warmup < 0 or not args.runs:
        sys.exit("sensitivity: --duration must be > 0, --warmup >= 0, and give --runs")
    if args.report and not os.path.exists(args.log):
        sys.exit("sensitivity: --report: no log %s" % args.log)
    exe = None if args.report else program(args.profile)
    done = {}
    if (args.resume or args.report) and os.path.exists(args.log):
        with open(args.log) as f:
            for line in f:
                c = line.rstrip("\n").split("\t")
                if len(c) == 13 and c[0] != "variant":
                    key = (c[0], c[1], float(c[2]), c[3], int(c[4]), float(c[5]), float(c[6]))
                    done[key] = dict(zip(["count", "ok", "failed", "percent", "overlaps",
                                          "vehicles"], map(float, c[7:13])))
    new_log = not os.path.exists(args.log)
    log = open(os.devnull if args.report else args.log, "a")
    if new_log and not args.report:
        log.write("variant\tscenario\tdensity\tpredictor\trun\tduration\twarmup\tcoordinations"
                  "\tok_per_vh\tfailed_per_vh\tpercent\toverlaps\tvehicles\n")
    print("| variant | density | predictor | runs | coordinations | successful /veh/h "
          "| unsuccessful /veh/h | % successful | overlaps |")
    print("|---|---|---|---|---|---|---|---|---|")
    for variant in args.variants:
        options, applies, _ = VARIANTS[variant]
        for density in args.densities:
            for predictor in args.predictors:
                if predictor not in applies:
                    continue
                cells = []
                for rng in args.runs:
                    key = (variant, args.scenario, density, predictor, rng, args.duration,
                           args.warmup)
                    if key in done:
                        cells.append(done[key])
                        continue
                    if args.report:
                        continue
                    v = run_one(exe, args, options, args.scenario, density, predictor, rng)
                    cells.append(v)
                    log.write("%s\t%s\t%g\t%s\t%d\t%g\t%g\t%d\t%.4f\t%.4f\t%.2f\t%d\t%d\n" % (
                        variant, args.scenario, density, predictor, rng, args.duration,
                        args.warmup, v["count"], v["ok"], v["failed"], v["percent"],
                        v["overlaps"], v["vehicles"]))
                    log.flush()
                if not cells:
                    continue
                ok = interval([c["ok"] for c in cells])
                failed = interval([c["failed"] for c in cells])
                percent = interval([c["percent"] for c in cells])
                print("| %s | %g | %s | %d | %d | %.1f ± %.1f | %.1f ± %.1f | %.1f ± %.1f | %d |" % (
                    variant, density, predictor, len(cells), sum(c["count"] for c in cells),
                    ok[0], ok[1], failed[0], failed[1], percent[0], percent[1],
                    sum(c["overlaps"] for c in cells)))
                sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
