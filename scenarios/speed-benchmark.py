#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Speed benchmarks of the full study run over 802.11p, on one core each.

  scenarios/speed-benchmark.py rtf       # 1. real-time factor, 5 km, d25, per predictor, per
                                         #    radio (--radios: abstract highway stock, and
                                         #    ideal: no radio, the bound of any radio)
  scenarios/speed-benchmark.py scale     # 2. the same on 20 km (3000 vehicles) and 5 km, per
                                         #    radio, the 20 km / 5 km cost ratio, peak memory
  scenarios/speed-benchmark.py profile   # 3. where a full run's CPU time goes (perf record)

Every figure comes from highway-intent's own "cost:" line: the CPU and wall time of the part
after the warm-up, and the real-time factor (simulated seconds per second; at least 1 means as
fast as real time). Runs are one at a time (--jobs 2 runs two side by side) and write no
database. The optimized build is used (built first unless --no-build).

Short runs are cheap but need not be typical: at 25 veh/km/lane the ns-3 stack's cost per
simulated second grows over a run's first minutes (2.3 CPU s in 5 s after a 5 s warm-up, 5.4
after 120 s, 2026-12-24), the abstraction's by about a tenth. For the study's scale use
--warmup 120, or the costs a campaign's runs report (scenarios/campaign.py cost DIR).
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scenarios"))
import campaign  # noqa: E402  (find_binary, build)

COST = campaign.COST_LINE
VEHICLES = re.compile(r"^vehicles: ([0-9]+)", re.M)
DURATION = re.compile(r"^vehicles: .*, measured ([0-9.e+]+) s", re.M)

# Where a sample's function belongs (first match wins), for the breakdown of benchmark 3.
CATEGORIES = [
    ("traffic", r"TrafficStepper|TrafficState|IdmModel|MobilModel|HighwayTraffic|"
                r"HighwayMobilityModel|RoadGeometry|Eigen::"),
    ("prediction and trigger", r"Predictor|PredictedScene|TriggerCheck|LaneChangeTrigger|"
                               r"Trajectory|IntentStore|ReceivedIntent|PlanIntent|Plan\b"),
    ("protocol", r"Mscm|CoordinationController|IdealMscmChannel|CoordinationRecord"),
    ("radio", r"Wifi|Yans|Ocb|Wave|Interference|Propagation|ErrorRate|Nist|Preamble|Ppdu|Psdu|"
              r"DcfBackoff|MediumBusyIntervals|Shadowing|"
              r"Mpdu|PhyEntity|OfdmPhy|Mac|Txop|ChannelAccess|Frame|PacketSocket|NetDevice|"
              r"Spectrum"),
    ("ns-3 core (events, packets, tags, memory)", r"."),
]


def run(binary, options):
    """Runs highway-intent, returns its figures."""
    cmd = [binary] + options + ["--db=", "--quiet"]
    with tempfile.TemporaryFile("w+") as o, tempfile.TemporaryFile("w+") as e:
        proc = subprocess.Popen(cmd, stdout=o, stderr=e, text=True)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        o.seek(0)
        e.seek(0)
        out = subprocess.CompletedProcess(cmd, proc.returncode, o.read(), e.read())
    if out.returncode != 0:
        sys.exit("speed-benchmark: %s failed (%d): %s" % (" ".join(cmd), out.returncode,
                                                           out.stderr.strip()[-400:]))
    m = COST.search(out.stdout)
    d = DURATION.search(out.stdout)
    if not m or not d:
        sys.exit("speed-benchmark: no cost or vehicles line in the output of %s" % " ".join(cmd))
    mwall, mcpu = float(m.group(3)), float(m.group(4))
    duration = float(d.group(1))
    # The factors from the times (two decimals) rather than as printed (two decimals too).
    return {"cmd": cmd, "cpu": mcpu, "wall": mwall,
            "rtf_cpu": duration / mcpu if mcpu > 0 else 0.0,
            "rtf_wall": duration / mwall if mwall > 0 else 0.0,
            "vehicles": int(VEHICLES.search(out.stdout).group(1)),
            "max_rss_mb": usage.ru_maxrss / 1024.0}


def options(args, length, predictor, radio):
    """The run's options; radio "ideal" is the ideal channel, no radio at all, with every
    vehicle sending its Intents as over 802.11p (SendIntents=true; over the air "auto" sends
    them whatever the predictor): the same run's cost without a radio, which bounds what any
    radio can reach."""
    channel = (["--channel=ideal", "--ns3::MscmApplication::SendIntents=true"] if radio == "ideal"
               else ["--channel=wave", "--radio=" + radio])
    return ["--length=%g" % length, "--density=%g" % args.density] + channel + [
        "--predictor=" + predictor, "--warmup=%g" % args.warmup,
        "--duration=%g" % args.duration, "--RngRun=%d" % args.run] + args.extra


def run_all(binary, configs, jobs):
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(lambda o: run(binary, o), configs))


def show_command(r):
    print("    " + " ".join(r["cmd"][1:]))


def cmd_rtf(args, binary):
    radios = args.radios
    configs = [options(args, args.length, p, radio) for p in args.predictors for radio in radios]
    results = run_all(binary, configs, args.jobs)
    print("1. real-time factor after a %g s warm-up, %g s measured, %g m road, density %g "
          "(simulated s per CPU s; wall in brackets)" % (args.warmup, args.duration,
                                                        args.length, args.density))
    print("%-12s %9s" % ("predictor", "vehicles") + "".join("%22s" % r for r in radios) +
          "".join("%16s" % ("%s/%s" % (r, radios[0])) for r in radios[1:]))
    n = len(radios)
    for i, p in enumerate(args.predictors):
        row = results[n * i:n * (i + 1)]
        print("%-12s %9d" % (p, row[0]["vehicles"]) +
              "".join("%12.4f (%7.4f)" % (r["rtf_cpu"], r["rtf_wall"]) for r in row) +
              "".join("%16.1f" % (r["cpu"] / row[0]["cpu"]) for r in row[1:]))
    print("(last columns: CPU time of the radio against %s's: how many times faster %s is)"
          % (radios[0], radios[0]))
    print("commands (program: %s):" % binary)
    for r in results:
        show_command(r)


def cmd_scale(args, binary):
    small, large = args.length, args.large
    radios = args.radios
    configs = [options(args, length, args.predictor, radio)
               for length in (small, large) for radio in radios]
    r = run_all(binary, configs, args.jobs)
    n = len(radios)
    print("2. %s, density %g, %g s warm-up, %g s measured: CPU s per simulated s [peak memory MB]"
          % (args.predictor, args.density, args.warmup, args.duration))
    print("%-10s %9s" % ("road [m]", "vehicles") + "".join("%22s" % x for x in radios))
    for k, length in enumerate((small, large)):
        row = r[n * k:n * (k + 1)]
        print("%-10g %9d" % (length, row[0]["vehicles"]) +
              "".join("%12.3f [%6.0f]" % (x["cpu"] / args.duration, x["max_rss_mb"]) for x in row))
    print("cost ratio %g m / %g m: " % (large, small) +
          ", ".join("%s %.2f" % (radios[j], r[n + j]["cpu"] / r[j]["cpu"]) for j in range(n)))
    print("commands (program: %s):" % binary)
    for x in r:
        show_command(x)


def classify(symbol):
    """The part a function belongs to, by its qualified name (not its argument types)."""
    function = symbol.split("(")[0]
    for name, pattern in CATEGORIES:
        if re.search(pattern, function):
            return name
    return CATEGORIES[-1][0]


def cmd_profile(args, binary):
    if not shutil.which("perf"):
        sys.exit("speed-benchmark: perf is missing (Debian: apt-get install linux-perf)")
    opts = options(args, args.length, args.predictor, args.radios[0]) + ["--db=", "--quiet"]
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "perf.data")
        rec = ["perf", "record", "-e", "cpu-clock", "-F", str(args.frequency), "-o", data, "--",
               binary] + opts
        out = subprocess.run(rec, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if out.returncode != 0:
            sys.exit("speed-benchmark: perf record failed: %s" % out.stderr.strip()[-400:])
        rep = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "sym",
                              "--stdio", "-F", "overhead,sym", "--percent-limit", "0"],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    shares = {name: 0.0 for name, _ in CATEGORIES}
    top = {name: [] for name, _ in CATEGORIES}
    for line in rep.stdout.splitlines():
        m = re.match(r"^\s*([0-9.]+)%\s+\[[.kA-Za-z]\]\s+(.*)$", line)
        if not m:
            continue
        share, symbol = float(m.group(1)), m.group(2).strip()
        name = classify(symbol)
        shares[name] += share
        top[name].append((share, symbol))
    cost = COST.search(out.stdout)
    print("3. where the CPU time of a full run goes (%s, %g m, density %g, %g s warm-up + %g s; "
          "self time per function, whole run)" % (args.predictor, args.length, args.density,
                                                  args.warmup, args.duration))
    if cost:
        print("   run: CPU %s s in all, real-time factor after the warm-up %s (CPU)" % (
            cost.group(2), cost.group(6)))
    for name, _ in CATEGORIES:
        print("%6.1f %%  %s" % (shares[name], name))
        for share, symbol in sorted(top[name], reverse=True)[:args.top]:
            print("           %5.1f %%  %s" % (share, symbol[:110]))
    own = sum(shares[n] for n in ("traffic", "prediction and trigger", "protocol"))
    print("module's own code (traffic, prediction, protocol): %.1f %%" % own)
    print("command: perf record -e cpu-clock -F %d -- %s" % (
        args.frequency, " ".join([os.path.basename(binary)] + opts)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("benchmark", choices=["rtf", "scale", "profile"])
    ap.add_argument("--density", type=float, default=25.0)
    ap.add_argument("--length", type=float, default=5000.0, help="road [m] (default 5000)")
    ap.add_argument("--large", type=float, default=20000.0, help="scale: the long road [m]")
    ap.add_argument("--warmup", type=float, default=5.0, help="warm-up [s] (not timed)")
    ap.add_argument("--duration", type=float, default=5.0, help="timed part [s]")
    ap.add_argument("--run", type=int, default=1, help="RngRun")
    ap.add_argument("--predictors", nargs="+", default=["baseline", "intent", "intent-v2x"])
    ap.add_argument("--predictor", default="intent", help="scale, profile: the predictor")
    ap.add_argument("--radios", nargs="+", default=["abstract", "highway"],
                    choices=["abstract", "highway", "stock", "ideal"],
                    help="the 802.11p radios, the first is the one the others are compared "
                         "with (profile: the first only); ideal: the ideal channel, no radio, "
                         "the cost of everything but the radio")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (default 1)")
    ap.add_argument("--frequency", type=int, default=499, help="profile: samples per s")
    ap.add_argument("--top", type=int, default=4, help="profile: functions shown per part")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--binary", help="the highway-intent program (default: optimized build)")
    ap.add_argument("--set", dest="extra", action="append", default=[],
                    help="one more highway-intent option, e.g. "
                         "--set=--ns3::HighwayWifiChannel::IndexMargin=3")
    args = ap.parse_args(argv)
    try:
        if args.binary:
            binary = os.path.abspath(args.binary)
        else:
            if not args.no_build:
                campaign.build("optimized")
            binary = campaign.find_binary("optimized")
            print("build: optimized, module %s" % campaign.build_flavour("optimized"))
    except campaign.CampaignError as e:
        sys.exit("speed-benchmark: %s" % e)
    {"rtf": cmd_rtf, "scale": cmd_scale, "profile": cmd_profile}[args.benchmark](args, binary)


if __name__ == "__main__":
    main()
