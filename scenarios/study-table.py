#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Runs the study's grid on this machine and prints its table (the published Table of
SYSTEM.md, section 6): {no-obstacle, obstacle} x {15, 25 veh/km/lane} x predictors x runs.

  scenarios/study-table.py --duration 600 --runs 1 2 --predictors baseline intent

Each cell runs `./ns3 --optimized run highway-intent ...` with --RngRun and parses the figures it
prints. Sequential and local; campaign scripts for SLURM build on the same program.
"""

import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIGURES = {
    "ok": re.compile(r"^successful per vehicle-hour: ([0-9.]+)", re.M),
    "failed": re.compile(r"^unsuccessful per vehicle-hour: ([0-9.]+)", re.M),
    "percent": re.compile(r"^successful: ([0-9.]+) %", re.M),
    "count": re.compile(r"^coordinations: ([0-9]+)", re.M),
}


def run(args, scenario, density, predictor, rng):
    cmd = [os.path.join(ROOT, "ns3"), "--profile=" + args.profile, "run", "highway-intent",
           "--scenario=" + scenario, "--density=%g" % density, "--predictor=" + predictor,
           "--duration=%g" % args.duration, "--warmup=%g" % args.warmup, "--RngRun=%d" % rng,
           "--benefit=" + args.benefit, "--directions=" + args.directions]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True)
    if out.returncode != 0:
        sys.exit("study-table: %s failed:\n%s" % (" ".join(cmd), out.stdout[-2000:]))
    values = {}
    for key, pattern in FIGURES.items():
        m = pattern.search(out.stdout)
        if not m:
            sys.exit("study-table: no '%s' figure in the output of %s" % (key, " ".join(cmd)))
        values[key] = float(m.group(1))
    return values


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenarios", nargs="+", default=["no-obstacle", "obstacle"])
    p.add_argument("--densities", nargs="+", type=float, default=[15, 25])
    p.add_argument("--predictors", nargs="+", default=["baseline", "intent"])
    p.add_argument("--runs", nargs="+", type=int, default=[1])
    p.add_argument("--duration", type=float, default=600)
    p.add_argument("--warmup", type=float, default=120)
    p.add_argument("--benefit", default="own-gain")
    p.add_argument("--directions", default="overtaking")
    p.add_argument("--profile", default="optimized", choices=["default", "optimized"])
    args = p.parse_args()
    if args.duration <= 0 or args.warmup < 0:
        sys.exit("study-table: --duration must be > 0 and --warmup >= 0")
    print("| scenario | density | predictor | runs | coordinations | successful /veh/h "
          "| unsuccessful /veh/h | % successful |")
    print("|---|---|---|---|---|---|---|---|")
    for scenario in args.scenarios:
        for density in args.densities:
            for predictor in args.predictors:
                cells = [run(args, scenario, density, predictor, r) for r in args.runs]
                mean = {k: sum(c[k] for c in cells) / len(cells) for k in FIGURES}
                print("| %s | %g | %s | %d | %d | %.1f | %.1f | %.1f |" % (
                    scenario, density, predictor, len(cells), sum(c["count"] for c in cells),
                    mean["ok"], mean["failed"], mean["percent"]))
                sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
