#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""The study's tables and plots from a (merged) outcome database.

  scenarios/report.py [LABEL=]DB [[LABEL=]DB ...] [--out DIR] [--no-plots] [--compare NAME ...]

Needs Debian's python3-numpy and python3-scipy, and python3-matplotlib for the plots
(utils/bootstrap.sh installs them; from another python3 the script runs itself again with
/usr/bin/python3, which has them).

Only complete runs count. Runs are grouped by configuration (runs.config_id: every parameter
but RngSeed and RngRun, and the columns runs.radio, propagation, shadowing_db,
shadowing_distance_m and penetration, where the database has them), i.e. the seeds of one
configuration are pooled; a label (variant) names what tells groups apart, those columns
included. For each group: successful and unsuccessful coordinations per vehicle-hour (pooled:
all coordinations over all vehicle-hours) and their percentages of all coordinations that
ended (pooled from the counts, not averaged percentages; coordinations still in progress at
the end of a run, outcome in_progress, are shown by their count and left out of every rate
and percentage), each with a 95 % confidence interval across seeds (ratio estimator: for a
pooled ratio R = sum(y) / sum(x) over n runs, SE = sqrt(sum((y_i - R x_i)^2) / (n (n - 1))) /
mean(x), half-width t(0.975, n - 1) SE with scipy's Student t; none with a single run); the
split of the unsuccessful ones into negotiation and execution failures; the 10th, 50th and
90th percentiles of intended minus actual lane-change time (numpy's "inverted_cdf": the value
of rank ceil(q n), as the database's percentiles). The study's published no-obstacle figures
(Tables I and II; the manual quotes them) stand beside ours.

Writes DIR/study-table.md (also printed) and DIR/study-table.csv; where the database has
channel metrics (table channel_metrics), also the packet delivery ratio by distance per
configuration and radio, pooled over its runs (received over potential receptions): printed
in 100 m steps, DIR/channel-pdr.csv in the recorded 25 m bins with the loss causes and the
interval; DIR/channel-cbr.csv and DIR/intent-age.csv: the busy ratio and Intent age
histograms (rows cbr_hist, intent_age_hist), pooled shares per bin with their intervals.

Where the runs record the separation rule (runs.checks_separated, schema 7), a second table
says what it held back, per configuration: the share of trigger checks it skipped, of those
the share that would have fired (runs.triggers_blocked, with CountBlocked; else -), how long
the coordinations that ended lasted from trigger to end, successful and unsuccessful (mean
seconds; in heard separation mode a coordination keeps its zone for up to HeardLifetime more),
and how many were in progress at once on the road (mean over the measured period: the sum of
their durations, cut at its end, over its length).

--compare NAME (e.g. radio, when a campaign ran with --axis radio=abstract,highway) adds a table
of the configurations that differ in NAME alone, cell by cell: the first value (in ascending
order) against each other one, % successful and successful and unsuccessful coordinations per
vehicle-hour with their intervals, and whether the two intervals overlap (|difference| <= the
sum of the half-widths), with a count of the figures that do; then the same pairs run by run
(paired by seed and RngRun): the mean difference of the ended, successful and unsuccessful
coordinations, the triggers and the share of checks separated, with its 95 % interval (t), and
the relative differences of the counts pooled over every cell. A NAME that tells no
configurations apart is refused.

Several databases (e.g. one campaign run with two builds) are reported together as if one,
except that a configuration of each stays its own: the parameter database tells them apart,
labelled LABEL where an argument is LABEL=DB, else by the fewest trailing components of the
paths that differ (air10/outcomes.db, airfix/outcomes.db). --compare database sets every other
database against the first given, cell by cell and run by run. The same database twice, or two
with one label, is refused.

Plots, PNG and PDF, one figure per file, 3.5 in wide (a paper column), 95 % intervals as
error bars:
  successful-percent-<scenario>, successful-per-veh-h-<scenario>  against the swept axis
      (the parameter beyond scenario, density and predictor with the most values, e.g.
      penetration, dataRate, dPred; else density), one line per predictor and density
  lane-change-offset-<scenario>-d<density>  distribution of intended minus actual lane-change
      time of the successful coordinations, per predictor
  channel-pdr        packet delivery ratio by distance
  channel-cbr        channel busy ratio distribution (share of vehicles per bin)
  intent-age         Intent age at use (probability density), where the rows exist
"""

import argparse
import collections
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import outcomes  # noqa: E402

try:
    import numpy as np
    from scipy import stats
except ImportError:  # main() runs Debian's python3 instead or says what to install
    np = stats = None

# Published reference figures, no-obstacle scenario: (density, predictor) ->
# (successful /veh/h, unsuccessful /veh/h, % successful).
PUBLISHED = {
    (15.0, "baseline"): (4.1, 3.1, 57.3),
    (15.0, "intent"): (4.4, 0.7, 85.2),
    (25.0, "baseline"): (5.1, 5.2, 41.0),
    (25.0, "intent"): (6.2, 1.6, 79.1),
}

def require_libraries():
    """Raises ImportError with what to install when numpy or scipy is missing."""
    if np is None or stats is None:
        raise ImportError("scenarios/report.py needs numpy and scipy: apt-get install "
                          "python3-numpy python3-scipy (utils/bootstrap.sh installs them; they "
                          "belong to /usr/bin/python3)")


def t975(df):
    """Student's t quantile 0.975 (two-sided 95 %) for df degrees of freedom (scipy)."""
    require_libraries()
    if df < 1:
        raise ValueError("df must be >= 1")
    return float(stats.t.ppf(0.975, df))


def pooled_ratio(ys, xs):
    """Pooled ratio R = sum(ys)/sum(xs) over n runs and the half-width of its 95 % CI across
    the runs, the ratio estimator: SE = sqrt(sum((y_i - R x_i)^2) / (n (n - 1))) / mean(x),
    half-width t(0.975, n - 1) SE (None with fewer than two runs). (None, None) if sum(xs)
    is 0."""
    require_libraries()
    y = np.asarray(ys, dtype=float)
    x = np.asarray(xs, dtype=float)
    n = len(x)
    if n == 0 or x.sum() == 0.0:
        return None, None
    r = y.sum() / x.sum()
    if n < 2:
        return float(r), None
    se = math.sqrt(np.sum((y - r * x) ** 2) / (n * (n - 1))) / x.mean()
    return float(r), t975(n - 1) * se


def percentile(values, q):
    """The q-quantile (0..1) of values, None if there are none: numpy's "inverted_cdf" method,
    the nearest rank max(1, ceil(q n)) of the sorted values, as the database's percentiles
    (channel_metrics cbr_p*, irt_p*, access_delay_p*) are defined. A value of the sample,
    never an interpolation between two."""
    require_libraries()
    if len(values) == 0:
        return None
    return float(np.percentile(np.asarray(values, dtype=float), 100.0 * q,
                               method="inverted_cdf"))


# The order of the predictors in tables and legends.
PREDICTOR_ORDER = {"baseline": 0, "baseline-ca": 1, "intent": 2, "intent-v2x": 3}

# The radio of a run as columns of `runs` (schema 3 on; NULL on the ideal channel), with the
# program option each one is recorded as in the parameters.
RADIO_COLUMNS = [("radio", "radio"), ("propagation", "propagation"),
                 ("shadowing_db", "shadowing"), ("shadowing_distance_m", "shadowingDistance")]
# Further columns of `runs` that tell configurations apart: the equipped share of the vehicles.
RUN_COLUMNS = RADIO_COLUMNS + [("penetration", "penetration")]


def radio_of(run):
    """The columns of RUN_COLUMNS of a run row as {option name: value} (None where NULL). A
    database of an older schema lacks some of them: the parameters' options stand in for
    those (None where the option was not recorded either)."""
    have = run.keys()
    options = None
    out = {}
    for column, option in RUN_COLUMNS:
        if column in have:
            value = run[column]
            out[option] = "%g" % value if isinstance(value, float) else value
        else:
            if options is None:
                options = json.loads(run["parameters"]).get("options", {})
            out[option] = options.get(option)
    return out


def load_groups(con):
    """Complete runs grouped by configuration and radio, with per-run counts and the
    offsets."""
    runs = con.execute(
        "SELECT r.*, "
        " (SELECT count(*) FROM coordinations c WHERE c.run_id = r.run_id"
        "  AND c.outcome = 'success') AS n_success,"
        " (SELECT count(*) FROM coordinations c WHERE c.run_id = r.run_id"
        "  AND c.outcome = 'negotiation_failed') AS n_negotiation,"
        " (SELECT count(*) FROM coordinations c WHERE c.run_id = r.run_id"
        "  AND c.outcome = 'execution_failed') AS n_execution,"
        " (SELECT count(*) FROM coordinations c WHERE c.run_id = r.run_id"
        "  AND c.outcome = 'in_progress') AS n_in_progress"
        " FROM runs r WHERE r.status = 'complete'"
        " ORDER BY r.scenario, r.density, r.predictor, r.config_id, r.seed, r.run").fetchall()
    groups = {}
    zones = records_separation(con)
    shadows = bool(outcomes.columns(con, "shadow_checks"))
    for r in runs:
        key = (r["config_id"],) + tuple(sorted(radio_of(r).items(), key=lambda kv: kv[0]))
        g = groups.setdefault(key, {"runs": [], "offsets": [], "config_id": r["config_id"]})
        g["runs"].append(r)
    channel = load_run_channel(con)
    for g in groups.values():
        ids = [r["run_id"] for r in g["runs"]]
        g["channel"] = {i: channel[i] for i in ids if i in channel}
        q = ("SELECT intended_lc_time_s - actual_lc_time_s FROM coordinations WHERE outcome = "
             "'success' AND actual_lc_time_s IS NOT NULL AND run_id IN (%s)"
             % ",".join("?" * len(ids)))
        g["offsets"] = sorted(v[0] for v in con.execute(q, ids))
        g["zones"] = load_zone_times(con, g["runs"]) if zones else None
        g["shadow"] = load_shadow(con, g["runs"]) if shadows else None
    return groups


# The distance band of the paired delivery ratio [m]: where the two radios' delivery ratios
# are neither ~1 nor ~0 (two-ray: the decoding range is ~630 m).
PDR_BAND = (300.0, 600.0)


def load_run_channel(con):
    """Per run: {run_id: (delivery ratio in PDR_BAND pooled over its bins, mean channel busy
    ratio)}, either None where the run has no such rows; {} without the table."""
    if not outcomes.columns(con, "channel_metrics"):
        return {}
    out = {}
    for run_id, received, potential in con.execute(
            "SELECT p.run_id, sum(q.count), sum(p.count) FROM channel_metrics p JOIN "
            "channel_metrics q ON q.run_id = p.run_id AND q.lower = p.lower AND "
            "q.metric = 'pdr' WHERE p.metric = 'potential' AND p.lower >= ? AND p.upper <= ? "
            "GROUP BY p.run_id", PDR_BAND):
        out[run_id] = (received / potential if potential else None, None)
    for run_id, cbr in con.execute(
            "SELECT run_id, value FROM channel_metrics WHERE metric = 'cbr_mean'"):
        out[run_id] = (out.get(run_id, (None, None))[0], cbr)
    return out


def load_shadow(con, runs):
    """The shadow predictor's agreement in these runs, or None unless every run has one (the
    same): {"predictor", "both", "run_only", "shadow_only", "neither" (checks, whole runs),
    "by": {agreement: (ended coordinations, successful ones)} (after the warm-up)}."""
    ids = [r["run_id"] for r in runs]
    marks = ",".join("?" * len(ids))
    checks = con.execute("SELECT predictor, sum(both_fired), sum(run_only), sum(shadow_only), "
                         "sum(neither), count(*) FROM shadow_checks WHERE run_id IN (%s) "
                         "GROUP BY predictor" % marks, ids).fetchall()
    if len(checks) != 1 or checks[0][5] != len(ids):
        return None
    predictor, both, run_only, shadow_only, neither, _ = checks[0]
    by = {a: (0, 0) for a in SHADOW_AGREEMENTS}
    for agreement, n, ok in con.execute(
            "SELECT s.agreement, count(*), sum(c.outcome = 'success') FROM shadow_decisions s "
            "JOIN coordinations c ON c.run_id = s.run_id AND c.coordination_id = "
            "s.coordination_id WHERE s.run_id IN (%s) AND c.outcome != 'in_progress' "
            "GROUP BY s.agreement" % marks, ids):
        by[agreement] = (n, ok)
    return {"predictor": predictor, "both": both, "run_only": run_only,
            "shadow_only": shadow_only, "neither": neither, "by": by}


# The shadow's decisions on the check that started a coordination (shadow_decisions).
SHADOW_AGREEMENTS = ["same", "earlier", "later", "other", "not-fired"]


def shadow_field(agreement, figure):
    """The row field of one agreement's figure, e.g. shadow_not_fired_coordinations."""
    return "shadow_%s_%s" % (agreement.replace("-", "_"), figure)


SHADOW_FIELDS = (["shadow_predictor", "shadow_run_only_share", "shadow_only_share"]
                 + [shadow_field(a, k) for a in SHADOW_AGREEMENTS
                    for k in ("coordinations", "percent_successful")])


def shadow_figures(s):
    """The shadow table's figures of one group (None where not recorded)."""
    out = dict.fromkeys(SHADOW_FIELDS)
    if s is None:
        return out
    out["shadow_predictor"] = s["predictor"]
    fired = s["both"] + s["run_only"]
    if fired:
        out["shadow_run_only_share"] = s["run_only"] / fired
    if s["both"] + s["shadow_only"]:
        out["shadow_only_share"] = s["shadow_only"] / (s["both"] + s["shadow_only"])
    for a in SHADOW_AGREEMENTS:
        n, ok = s["by"][a]
        out[shadow_field(a, "coordinations")] = n
        out[shadow_field(a, "percent_successful")] = 100.0 * ok / n if n else None
    return out


def shadow_markdown(rows):
    out = ["### shadow predictor", "",
           "| scenario | density | predictor | variant | shadow | run's triggers the shadow "
           "does not fire | shadow's triggers the run does not fire | "
           + " | ".join("%s: coordinations (%% successful)" % a for a in SHADOW_AGREEMENTS)
           + " |",
           "|" + "---|" * (7 + len(SHADOW_AGREEMENTS))]
    for r in rows:
        if r["shadow_predictor"] is None:
            continue
        cells = [r["scenario"], "%g" % r["density"], r["predictor"], r["variant"] or "-",
                 r["shadow_predictor"],
                 "-" if r["shadow_run_only_share"] is None else
                 fmt(100 * r["shadow_run_only_share"]) + " %",
                 "-" if r["shadow_only_share"] is None else
                 fmt(100 * r["shadow_only_share"]) + " %"]
        for a in SHADOW_AGREEMENTS:
            n = r[shadow_field(a, "coordinations")]
            pct = r[shadow_field(a, "percent_successful")]
            cells.append("%d" % n + ("" if pct is None else " (%s %%)" % fmt(pct)))
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("The shadow's trigger on the very checks the run's trigger made (whole runs); "
               "coordinations after the warm-up that ended, by what the shadow decided on the "
               "check that started them: the same lane, RV and intended time, an earlier or a "
               "later intended time, another lane or RV, or no trigger.")
    return "\n".join(out) + "\n"


def records_separation(con):
    """Whether the database has the columns of the separation table (schema 7)."""
    return ({"trigger_checks", "checks_separated", "triggers_blocked", "warmup_s",
             "duration_s"} <= set(outcomes.columns(con, "runs"))
            and {"trigger_time_s", "end_time_s"} <= set(outcomes.columns(con, "coordinations")))


def load_zone_times(con, runs):
    """What the separation rule did in these runs, or None if a run does not record it:
    {"checks", "skipped", "blocked" (None unless every run counted it), "successful" and
    "unsuccessful": (count, summed duration [s]), "busy": coordinations in progress, summed
    over the measured seconds, "measured": measured seconds}."""
    if any(r["checks_separated"] is None or r["trigger_checks"] is None for r in runs):
        return None
    z = {"checks": sum(r["trigger_checks"] for r in runs),
         "skipped": sum(r["checks_separated"] for r in runs),
         "blocked": (None if any(r["triggers_blocked"] is None for r in runs)
                     else sum(r["triggers_blocked"] for r in runs)),
         "successful": (0, 0.0), "unsuccessful": (0, 0.0), "busy": 0.0,
         "measured": sum(r["duration_s"] for r in runs)}
    for r in runs:
        end = r["warmup_s"] + r["duration_s"]
        for success, n, total, busy in con.execute(
                "SELECT outcome = 'success', count(*), sum(end_time_s - trigger_time_s), "
                "sum(min(coalesce(end_time_s, ?), ?) - trigger_time_s) FROM coordinations "
                "WHERE run_id = ? GROUP BY outcome = 'success', outcome = 'in_progress'",
                (end, end, r["run_id"])):
            z["busy"] += busy or 0.0
            if total is None:  # in progress: no end, only in the busy time
                continue
            key = "successful" if success else "unsuccessful"
            z[key] = (z[key][0] + n, z[key][1] + total)
    return z


# Options whose default is another option's value: {option: the option it follows}.
FOLLOWS = {"truckPenetration": "penetration"}


def varying(groups):
    """The parameters (besides scenario, density, predictor) whose values differ between
    groups, and every group's values: (names, {group: {name: value}}). An attribute that
    varies in step with a program option (DPred with dPred, Obstacle with scenario) is left to
    the option; a radio option is absent from a group that has no radio (ideal channel)."""
    flat = {}
    radio_options = [option for _, option in RADIO_COLUMNS]
    run_options = [option for _, option in RUN_COLUMNS]
    for cid, g in groups.items():
        params = json.loads(g["runs"][0]["parameters"])
        values = {}
        for section, entries in params.items():
            for k, v in entries.items():
                if section == "global" and k in ("RngRun", "RngSeed"):
                    continue
                if section == "options" and k in ["db", "quiet", "pcap",
                                                  "channelMetrics"] + run_options:
                    continue
                values[k if section == "options" else "%s::%s" % (section, k)] = v
        # The radio (and penetration) from its columns: absent (not "-") where the run has
        # none (ideal channel).
        values.update({k: v for k, v in radio_of(g["runs"][0]).items() if v is not None})
        if "database" in g:
            # Several databases reported together: each one's label (see database_labels).
            values["database"] = g["database"]
        flat[cid] = values
    keys = set()
    for v in flat.values():
        keys |= set(v)

    def varies(k):
        seen = {v.get(k) for v in flat.values()}
        if k in radio_options or "::" in k:
            # No radio is told apart by the channel option; an attribute a run did not record
            # belongs to an object that run does not have (no vehicle equipped, no radio).
            seen.discard(None)
        return len(seen) > 1

    varying_keys = sorted(k for k in keys if varies(k))
    options = [k for k in varying_keys if "::" not in k]

    def same_axis(a, b):
        pairs = {(v.get(a), v.get(b)) for v in flat.values()}
        return len(pairs) == len({x for x, _ in pairs}) == len({y for _, y in pairs})

    # An option that defaults to another one (--truckPenetration to --penetration) and moves
    # in step with it is left to it.
    options = [k for k in options
               if not (k in FOLLOWS and FOLLOWS[k] in options and same_axis(FOLLOWS[k], k))]
    shown = [k for k in options if k not in ("scenario", "density", "predictor")]
    shown += [k for k in varying_keys if "::" in k and not any(same_axis(o, k) for o in options)]
    return shown, {cid: {k: flat[cid][k] for k in shown if k in flat[cid]} for cid in groups}


def distinguishing(groups):
    """For each group, the parameters (besides scenario, density, predictor) whose values
    differ between groups: {group: "name=value, ..."} (see varying)."""
    shown, values = varying(groups)
    radio_options = [option for _, option in RADIO_COLUMNS]
    return {cid: ", ".join("%s=%s" % (k, v.get(k, "-")) for k in shown
                           if not (k in radio_options and k not in v))
            for cid, v in values.items()}


def summarize(groups):
    """One row of figures per group (dicts), ordered by scenario, density, predictor."""
    labels = distinguishing(groups)
    _, axes = varying(groups)
    rows = []
    for cid, g in groups.items():
        runs = g["runs"]
        first = runs[0]
        vh = [r["vehicle_hours"] for r in runs]
        ok = [r["n_success"] for r in runs]
        neg = [r["n_negotiation"] for r in runs]
        exe = [r["n_execution"] for r in runs]
        active = [r["n_in_progress"] for r in runs]
        bad = [a + b for a, b in zip(neg, exe)]
        total = [a + b for a, b in zip(ok, bad)]
        ok_rate, ok_ci = pooled_ratio(ok, vh)
        bad_rate, bad_ci = pooled_ratio(bad, vh)
        pct, pct_ci = pooled_ratio(ok, total)
        offsets = g["offsets"]
        per_run = {}
        for r, n_ok, n_total in zip(runs, ok, total):
            keys = r.keys()
            checks = r["trigger_checks"] if "trigger_checks" in keys else None
            separated = r["checks_separated"] if "checks_separated" in keys else None
            pdr, cbr = g.get("channel", {}).get(r["run_id"], (None, None))
            per_run[(r["seed"], r["run"])] = {
                "ended": n_total, "successful": n_ok, "unsuccessful": n_total - n_ok,
                "triggers": r["triggers"] if "triggers" in keys else None,
                "separated": (separated / checks if checks and separated is not None
                              else None),
                "busy": cbr, "pdr_band": pdr}
        row = {
            "scenario": first["scenario"], "density": first["density"],
            "predictor": first["predictor"], "variant": labels[cid], "config_id": g["config_id"],
            "group": cid, "axes": axes[cid],
            "order": {"database": g["database_index"]} if "database" in g else {},
            "runs": len(runs), "vehicle_hours": sum(vh), "coordinations": sum(total),
            "successful": sum(ok), "unsuccessful": sum(bad),
            "negotiation_failed": sum(neg), "execution_failed": sum(exe),
            "in_progress": sum(active),
            "successful_per_veh_h": ok_rate, "successful_per_veh_h_ci": ok_ci,
            "unsuccessful_per_veh_h": bad_rate, "unsuccessful_per_veh_h_ci": bad_ci,
            "negotiation_failed_per_veh_h": pooled_ratio(neg, vh)[0],
            "execution_failed_per_veh_h": pooled_ratio(exe, vh)[0],
            "percent_successful": None if pct is None else 100.0 * pct,
            "percent_successful_ci": None if pct_ci is None else 100.0 * pct_ci,
            "percent_unsuccessful": None if pct is None else 100.0 * (1.0 - pct),
            "offset_p10": percentile(offsets, 0.1), "offset_p50": percentile(offsets, 0.5),
            "offset_p90": percentile(offsets, 0.9),
            "seeds": " ".join(str(r["run"]) for r in runs),
            **zone_figures(g.get("zones")),
            **shadow_figures(g.get("shadow")),
            "module_versions": " ".join(sorted({r["module_version"] for r in runs})),
            "per_run": per_run,
        }
        pub = PUBLISHED.get((float(first["density"]), first["predictor"]))
        if first["scenario"] == "no-obstacle" and pub and not row["variant"]:
            row["published_successful_per_veh_h"] = pub[0]
            row["published_unsuccessful_per_veh_h"] = pub[1]
            row["published_percent_successful"] = pub[2]
        rows.append(row)
    rows.sort(key=lambda r: (r["scenario"] != "no-obstacle", r["scenario"], r["density"],
                             PREDICTOR_ORDER.get(r["predictor"], 9), r["predictor"], r["variant"]))
    return rows


def zone_figures(z):
    """The separation table's figures of one group (None where not recorded)."""
    out = dict.fromkeys(ZONE_FIELDS)
    if z is None:
        return out
    if z["checks"]:
        out["checks_skipped_share"] = z["skipped"] / z["checks"]
    if z["blocked"] is not None and z["skipped"]:
        out["skipped_would_fire_share"] = z["blocked"] / z["skipped"]
    for key in ("successful", "unsuccessful"):
        n, total = z[key]
        if n:
            out["duration_%s_s" % key] = total / n
    if z["measured"]:
        out["in_progress_mean"] = z["busy"] / z["measured"]
    return out


ZONE_FIELDS = ["checks_skipped_share", "skipped_would_fire_share", "duration_successful_s",
               "duration_unsuccessful_s", "in_progress_mean"]


def zones_markdown(rows):
    out = ["### separation rule", "",
           "| scenario | density | predictor | variant | checks skipped | of those, would fire "
           "| duration successful [s] | duration unsuccessful [s] | in progress at once |",
           "|" + "---|" * 9]
    for r in rows:
        if r["checks_skipped_share"] is None:
            continue
        out.append("| " + " | ".join([
            r["scenario"], "%g" % r["density"], r["predictor"], r["variant"] or "-",
            fmt(100 * r["checks_skipped_share"]) + " %",
            "-" if r["skipped_would_fire_share"] is None else
            fmt(100 * r["skipped_would_fire_share"]) + " %",
            fmt(r["duration_successful_s"], digits=2), fmt(r["duration_unsuccessful_s"], digits=2),
            fmt(r["in_progress_mean"], digits=2)]) + " |")
    out.append("")
    out.append("Shares of the runs' trigger checks (whole runs, warm-up included); durations from "
               "trigger to end of the coordinations that ended; in progress: mean number at once "
               "over the measured period.")
    return "\n".join(out) + "\n"


COMPARED = [("percent_successful", "% successful"),
            ("successful_per_veh_h", "successful /veh/h"),
            ("unsuccessful_per_veh_h", "unsuccessful /veh/h")]


def numeric_key(text):
    """Sort key: numbers by value first, then other text."""
    value = number(text)
    return (0, value, "") if value is not None else (1, 0.0, str(text))


def compare(rows, name):
    """Configurations that differ in the parameter `name` alone, side by side: for each cell
    (scenario, density, predictor and the values of every other varying parameter) each value
    of name against the first (in ascending order), and for each figure of COMPARED whether
    the two 95 % intervals overlap (|difference| <= the sum of the half-widths; "-" where a
    side has no interval, one run). Returns a list of dicts (cell, reference, value, and per
    figure: a, a_ci, b, b_ci, overlap True/False/None)."""
    names = set()
    for r in rows:
        names |= set(r["axes"])
    if name not in names:
        raise outcomes.OutcomeError(
            "--compare %s: it does not tell the configurations apart (those that vary: %s)" % (
                name, ", ".join(sorted(names)) or "none"))
    cells = {}
    for r in rows:
        if name not in r["axes"]:
            continue
        other = tuple(sorted((k, v) for k, v in r["axes"].items() if k != name))
        cells.setdefault((r["scenario"], r["density"], r["predictor"], other), []).append(r)
    out = []
    for (scenario, density, predictor, other), group in cells.items():
        # The databases in the order given (the first is the reference), other values
        # ascending.
        group.sort(key=lambda r: (r["order"].get(name, 0), numeric_key(r["axes"][name])))
        ref = group[0]
        for r in group[1:]:
            c = {"scenario": scenario, "density": density, "predictor": predictor,
                 "other": ", ".join("%s=%s" % kv for kv in other),
                 "reference": ref["axes"][name], "value": r["axes"][name],
                 "runs": (ref["runs"], r["runs"]), "value_order": r["order"].get(name, 0)}
            c["paired"] = paired_differences(ref, r)
            for key, _ in COMPARED:
                a, b = ref[key], r[key]
                a_ci, b_ci = ref[key + "_ci"], r[key + "_ci"]
                overlap = None
                if None not in (a, b, a_ci, b_ci):
                    overlap = bool(abs(a - b) <= a_ci + b_ci)
                c[key] = {"a": a, "a_ci": a_ci, "b": b, "b_ci": b_ci, "overlap": overlap}
            out.append(c)
    out.sort(key=lambda c: (c["scenario"] != "no-obstacle", c["scenario"], c["density"],
                            PREDICTOR_ORDER.get(c["predictor"], 9), c["predictor"], c["other"],
                            c["value_order"], numeric_key(c["value"])))
    return out


# Figures of single runs compared between two configurations run by run (paired by seed and
# RngRun): counts after the warm-up, and the share of trigger checks the separation rule skipped.
PAIRED = [("ended", "ended coordinations", True),
          ("successful", "successful", True),
          ("unsuccessful", "unsuccessful", True),
          ("triggers", "triggers (whole run)", True),
          ("separated", "share of checks separated", False),
          ("busy", "channel busy ratio", False),
          ("pdr_band", "delivery ratio %g-%g m" % PDR_BAND, False)]


def mean_interval(values):
    """(mean, half-width of its 95 % interval by Student's t, t statistic) of values; the last
    two None with fewer than two values or no spread."""
    n = len(values)
    if n == 0:
        return None, None, None
    m = sum(values) / n
    if n < 2:
        return m, None, None
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    if sd == 0.0:
        return m, None, None
    se = sd / math.sqrt(n)
    return m, t975(n - 1) * se, m / se


def paired_differences(ref, row):
    """The runs of two configurations paired by (seed, RngRun), for each figure of PAIRED:
    the differences row - ref, their mean with its 95 % interval and t, how many are
    positive, and for counts the relative differences row / ref - 1 (pairs whose ref count
    is 0 left out). A run without its pair, or without the figure, is left out."""
    keys = sorted(set(ref["per_run"]) & set(row["per_run"]))
    out = {"pairs": len(keys), "pdr_at_load": pdr_at_equal_load(ref, row)}
    for key, _, count in PAIRED:
        both = [(ref["per_run"][k][key], row["per_run"][k][key]) for k in keys]
        both = [(a, b) for a, b in both if a is not None and b is not None]
        diffs = [b - a for a, b in both]
        mean, ci, t = mean_interval(diffs)
        out[key] = {"n": len(diffs), "mean": mean, "ci": ci, "t": t,
                    "positive": sum(1 for d in diffs if d > 0),
                    "relative": [b / a - 1.0 for a, b in both if a] if count else []}
    return out


def pdr_at_equal_load(ref, row):
    """The delivery ratio in PDR_BAND of row's runs against ref's at an equal channel busy
    ratio: least squares over every run of both with the busy ratio as covariate,
    pdr = b0 + d [run of row] + b1 busy; (d, half-width of its 95 % interval, runs), or None
    with fewer than four runs with both figures (or no spread in the busy ratio)."""
    points = [(0.0, f["busy"], f["pdr_band"]) for f in ref["per_run"].values()]
    points += [(1.0, f["busy"], f["pdr_band"]) for f in row["per_run"].values()]
    points = [p for p in points if p[1] is not None and p[2] is not None]
    if len(points) < 4 or len({p[0] for p in points}) < 2:
        return None
    x = np.array([[1.0, which, busy] for which, busy, _ in points])
    y = np.array([pdr for _, _, pdr in points])
    try:
        xtx = np.linalg.inv(x.T @ x)
    except np.linalg.LinAlgError:
        return None
    beta = xtx @ x.T @ y
    dof = len(points) - 3
    s2 = float(np.sum((y - x @ beta) ** 2)) / dof
    return float(beta[1]), t975(dof) * math.sqrt(s2 * xtx[1, 1]), len(points)


def paired_markdown(pairs, name):
    """The paired table of --compare: per cell, the mean difference of each PAIRED figure
    (value minus reference) with its interval and the pairs where it is positive; then, per
    pair of values, the relative differences of the counts pooled over every cell."""
    head = ["scenario", "density", "predictor", "other", name, "pairs"]
    head += [label for _, label, _ in PAIRED]
    head.append("delivery ratio %g-%g m at equal busy ratio" % PDR_BAND)
    out = ["#### %s compared run by run" % name, "", "| " + " | ".join(head) + " |",
           "|" + "---|" * len(head)]
    pooled = {}
    for c in pairs:
        d = c["paired"]
        cells = [c["scenario"], "%g" % c["density"], c["predictor"], c["other"] or "-",
                 "%s - %s" % (c["value"], c["reference"]), "%d" % d["pairs"]]
        for key, _, count in PAIRED:
            f = d[key]
            if f["mean"] is None:
                cells.append("-")
                continue
            text = ("%+.1f" if count else "%+.4f") % f["mean"]
            if f["ci"] is not None:
                text += (" ± %.1f" if count else " ± %.4f") % f["ci"]
            cells.append("%s (%d of %d +)" % (text, f["positive"], f["n"]))
            pooled.setdefault((c["reference"], c["value"], key), []).extend(f["relative"])
        adjusted = d["pdr_at_load"]
        cells.append("-" if adjusted is None else "%+.4f ± %.4f (%d runs)" % adjusted)
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "Value minus reference, run by run (paired by seed and RngRun): the mean "
            "difference ± the half-width of its 95 % interval, and in how many pairs it is "
            "positive. Counts are after the warm-up, triggers over the whole run; the busy "
            "ratio is the mean over the vehicles, the delivery ratio pooled over the band's "
            "bins. At equal busy ratio: the difference of the delivery ratio by least squares "
            "over every run of both with the busy ratio as covariate (the delivery ratio "
            "falls with the load, and runs of one seed need not load the channel alike)."]
    for (a, b, key), rel in sorted(pooled.items()):
        mean, ci, t = mean_interval(rel)
        if mean is None:
            continue
        label = next(lab for k, lab, _ in PAIRED if k == key)
        out.append("- %s, %s against %s, pooled over %d pairs of every cell: %+.1f %%%s%s" % (
            label, b, a, len(rel), 100.0 * mean,
            "" if ci is None else " ± %.1f %%" % (100.0 * ci),
            "" if t is None else " (t = %.2f)" % t))
    return "\n".join(out) + "\n"


def compare_markdown(pairs, name):
    head = ["scenario", "density", "predictor", "other", name]
    for _, label in COMPARED:
        head += [label, "overlap"]
    out = ["### %s compared" % name, "", "| " + " | ".join(head) + " |",
           "|" + "---|" * len(head)]
    judged = apart = 0
    for c in pairs:
        cells = [c["scenario"], "%g" % c["density"], c["predictor"], c["other"] or "-",
                 "%s / %s" % (c["reference"], c["value"])]
        for key, _ in COMPARED:
            f = c[key]
            digits = 1 if key == "percent_successful" else 2
            cells.append("%s / %s" % (fmt(f["a"], f["a_ci"], digits), fmt(f["b"], f["b_ci"],
                                                                           digits)))
            cells.append("-" if f["overlap"] is None else ("yes" if f["overlap"] else "**no**"))
            judged += f["overlap"] is not None
            apart += f["overlap"] is False
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "Each cell's configurations that differ in %s alone, the first value against each "
            "other (± the half-width of the 95 %% interval across runs); overlap: the two "
            "intervals overlap. %d of %d figures overlap." % (name, judged - apart, judged)]
    return "\n".join(out) + "\n\n" + paired_markdown(pairs, name)


def fmt(value, ci=None, digits=1):
    if value is None:
        return "-"
    text = "%.*f" % (digits, value)
    if ci is not None:
        text += " ± %.*f" % (digits, ci)
    return text


def markdown(rows, ignored):
    out = []
    for scenario in sorted({r["scenario"] for r in rows}, key=lambda s: (s != "no-obstacle", s)):
        out.append("### %s" % scenario)
        out.append("")
        pub = scenario == "no-obstacle"
        head = ["density", "predictor", "variant", "runs", "coordinations", "in progress",
                "successful /veh/h", "unsuccessful /veh/h (negotiation, execution)",
                "% successful", "% unsuccessful", "intended - actual p10 / p50 / p90 [s]"]
        if pub:
            head += ["published successful /veh/h", "published unsuccessful /veh/h",
                     "published % successful"]
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for r in rows:
            if r["scenario"] != scenario:
                continue
            # round(..) + 0.0 turns -0.0 into 0.0.
            offs = "-" if r["offset_p50"] is None else " / ".join(
                "%+.1f" % (round(r[k], 1) + 0.0) for k in ("offset_p10", "offset_p50",
                                                            "offset_p90"))
            cells = ["%g" % r["density"], r["predictor"], r["variant"] or "-", str(r["runs"]),
                     str(r["coordinations"]), str(r["in_progress"]),
                     fmt(r["successful_per_veh_h"], r["successful_per_veh_h_ci"]),
                     "%s (%s, %s)" % (fmt(r["unsuccessful_per_veh_h"],
                                          r["unsuccessful_per_veh_h_ci"]),
                                      fmt(r["negotiation_failed_per_veh_h"]),
                                      fmt(r["execution_failed_per_veh_h"])),
                     fmt(r["percent_successful"], r["percent_successful_ci"]),
                     fmt(r["percent_unsuccessful"], r["percent_successful_ci"]), offs]
            if pub:
                cells += [fmt(r.get("published_successful_per_veh_h")),
                          fmt(r.get("published_unsuccessful_per_veh_h")),
                          fmt(r.get("published_percent_successful"))]
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
    out.append("Pooled over the runs (seeds) of each configuration; ± is the half-width of the "
               "95 % confidence interval across runs (none with one run). Coordinations "
               "counts those that ended; in progress counts those still in progress at the end "
               "of the runs (censored: in no rate or percentage). Complete runs only"
               + (" (%d runs not complete ignored)." % ignored if ignored else "."))
    return "\n".join(out) + "\n"


CSV_FIELDS = ["scenario", "density", "predictor", "variant", "config_id", "runs", "seeds",
              "vehicle_hours", "coordinations", "in_progress", "successful", "unsuccessful",
              "negotiation_failed", "execution_failed", "successful_per_veh_h",
              "successful_per_veh_h_ci", "unsuccessful_per_veh_h", "unsuccessful_per_veh_h_ci",
              "negotiation_failed_per_veh_h", "execution_failed_per_veh_h", "percent_successful",
              "percent_successful_ci", "percent_unsuccessful", "offset_p10", "offset_p50",
              "offset_p90", "published_successful_per_veh_h", "published_unsuccessful_per_veh_h",
              "published_percent_successful", "module_versions"] + ZONE_FIELDS + SHADOW_FIELDS


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in CSV_FIELDS})


# ---------------------------------------------------------------------------------------------
# Channel metrics


CHANNEL_CAUSES = ["received", "below_sensitivity", "receiver_busy", "propagation", "collision"]
# Histograms (rows per bin [lower, upper), count: samples in the bin): of channel_metrics, and
# of the latency table (phase 'measured'; every channel, the ideal one as radio 'ideal').
HISTOGRAMS = ["cbr_hist", "intent_age_hist"]
LATENCY_HISTOGRAMS = ["intent_age_hist"]


def load_channel(con, groups, rows):
    """Channel metrics per configuration and radio, [] without the table: dicts with the
    row's scenario, density, predictor, variant, radio, runs (with metrics of the radio),
    bins (pooled: [(lower, upper, potential, {cause: count})]), pdr_runs ([(lower, upper,
    [received per run], [potential per run])]) and hists ({metric: [(lower, upper, [count per
    run])]} over the runs with rows of the metric, for the HISTOGRAMS present)."""
    tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    if "channel_metrics" not in tables and "latency" not in tables:
        return []
    by_cid = {r["group"]: r for r in rows}
    metrics = ["potential", "pdr"] + CHANNEL_CAUSES[1:] + HISTOGRAMS
    out = []
    for cid, g in groups.items():
        ids = [r["run_id"] for r in g["runs"]]
        marks = ",".join("?" * len(ids))
        # (run_id, radio, metric, lower, upper, count) of both tables; the latency table's
        # open last bin (upper NULL) is drawn one bin wide.
        cells = []
        if "channel_metrics" in tables:
            cells += con.execute(
                "SELECT run_id, radio, metric, lower, upper, count FROM channel_metrics WHERE "
                "lower IS NOT NULL AND metric IN (%s) AND run_id IN (%s)"
                % (",".join("'%s'" % m for m in metrics), marks), ids).fetchall()
        if "latency" in tables:
            # The run's radio (its channel metrics' radio, where the run has them), or ideal.
            radio_of_run = {r["run_id"]: radio_of(r).get("radio") or "ideal" for r in g["runs"]}
            radio_of_run.update({c[0]: c[1] for c in cells})
            for run_id, metric, lower, upper, count in con.execute(
                    "SELECT run_id, metric, lower, coalesce(upper, 2 * lower - "
                    "(SELECT max(b.lower) FROM latency b WHERE b.run_id = l.run_id AND "
                    "b.phase = l.phase AND b.metric = l.metric AND b.lower < l.lower)), count "
                    "FROM latency l WHERE phase = 'measured' AND lower IS NOT NULL AND "
                    "metric IN (%s) AND run_id IN (%s)"
                    % (",".join("'%s'" % m for m in LATENCY_HISTOGRAMS), marks), ids):
                cells.append((run_id, radio_of_run[run_id], metric, lower, upper, count))
        radios = sorted({c[1] for c in cells})
        for radio in radios:
            runs = sorted({c[0] for c in cells if c[1] == radio})
            # {metric: {(lower, upper): {run_id: count}}}
            found = {}
            for run_id, _, metric, lower, upper, count in (c for c in cells if c[1] == radio):
                cell = found.setdefault(metric, {}).setdefault((lower, upper), {})
                cell[run_id] = cell.get(run_id, 0) + count

            def per_run(metric, edges, among):
                return [found.get(metric, {}).get(edges, {}).get(x, 0) for x in among]

            edges = sorted(set(found.get("potential", {})) | set(found.get("pdr", {})))
            pdr_runs = [(lo, hi, per_run("pdr", (lo, hi), runs),
                         per_run("potential", (lo, hi), runs)) for lo, hi in edges]
            bins = [(lo, hi, sum(per_run("potential", (lo, hi), runs)),
                     {c: sum(per_run("pdr" if c == "received" else c, (lo, hi), runs))
                      for c in CHANNEL_CAUSES})
                    for lo, hi in edges]
            hists = {}
            for metric in HISTOGRAMS:
                if metric not in found:
                    continue
                among = sorted({x for cell in found[metric].values() for x in cell})
                hists[metric] = [(lo, hi, per_run(metric, (lo, hi), among))
                                 for lo, hi in sorted(found[metric])]
            r = by_cid[cid]
            out.append({"scenario": r["scenario"], "density": r["density"],
                        "predictor": r["predictor"], "variant": r["variant"],
                        "axes": r["axes"], "radio": radio, "runs": len(runs), "bins": bins,
                        "pdr_runs": pdr_runs, "hists": hists})
    return out


def channel_label(c):
    return "%s %g %s%s, %s" % (c["scenario"], c["density"], c["predictor"],
                               " (%s)" % c["variant"] if c["variant"] else "", c["radio"])


def channel_pdr(c, lower, upper):
    """Pooled PDR of the bins of c within [lower, upper), None without potential receptions."""
    n = sum(p for lo, _, p, _ in c["bins"] if lower <= lo < upper)
    k = sum(x["received"] for lo, _, _, x in c["bins"] if lower <= lo < upper)
    return k / n if n else None


def pdr_by_bin(c):
    """[(lower, upper, PDR, half-width of its 95 % CI across runs or None)] of the bins with
    potential receptions (pooled ratio of received over potential receptions)."""
    out = []
    for lo, hi, received, potential in c["pdr_runs"]:
        pdr, ci = pooled_ratio(received, potential)
        if pdr is not None:
            out.append((lo, hi, pdr, ci))
    return out


def hist_shares(bins):
    """[(lower, upper, share, CI half-width or None)] of a histogram [(lower, upper, [count
    per run])]: per bin the pooled share of all samples (ratio estimator across the runs, the
    samples of each run as its x). [] without samples."""
    if not bins:
        return []
    totals = [sum(b[2][i] for b in bins) for i in range(len(bins[0][2]))]
    if sum(totals) == 0:
        return []
    out = []
    for lo, hi, counts in bins:
        share, ci = pooled_ratio(counts, totals)
        out.append((lo, hi, share, ci))
    return out


def channel_markdown(channel, step=100.0):
    """PDR by distance in `step` bands, one column per configuration and radio."""
    channel = [c for c in channel if c["bins"]]
    top = max(hi for c in channel for _, hi, _, _ in c["bins"])
    out = ["### packet delivery ratio by distance (channel metrics)", "",
           "| distance [m] | " + " | ".join(channel_label(c) for c in channel) + " |",
           "|---|" + "---|" * len(channel)]
    lo = 0.0
    while lo < top - 1e-9:
        cells = [fmt(channel_pdr(c, lo, lo + step), digits=3) for c in channel]
        out.append("| %g-%g | %s |" % (lo, lo + step, " | ".join(cells)))
        lo += step
    out.append("")
    out.append("Received over potential receptions (every other vehicle within the distance "
               "at send time), pooled over the runs of each configuration.")
    return "\n".join(out) + "\n"


def write_channel_csv(channel, path):
    fields = ["scenario", "density", "predictor", "variant", "radio", "runs", "from_m", "to_m",
              "potential", "pdr"] + CHANNEL_CAUSES[1:] + ["pdr_ci"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(fields)
        for c in channel:
            ci = {(lo, hi): x for lo, hi, _, x in pdr_by_bin(c)}
            for lo, hi, n, x in c["bins"]:
                w.writerow([c["scenario"], c["density"], c["predictor"], c["variant"], c["radio"],
                            c["runs"], lo, hi, n, "" if not n else x["received"] / n]
                           + ["" if not n else x[k] / n for k in CHANNEL_CAUSES[1:]]
                           + ["" if ci.get((lo, hi)) is None else ci[(lo, hi)]])


def write_hist_csv(channel, metric, path):
    """One histogram metric of every configuration and radio: the pooled share per bin."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "density", "predictor", "variant", "radio", "runs", "lower",
                    "upper", "count", "share", "share_ci"])
        for c in channel:
            bins = c["hists"].get(metric, [])
            shares = hist_shares(bins) or [(lo, hi, None, None) for lo, hi, _ in bins]
            for (lo, hi, counts), (_, _, share, ci) in zip(bins, shares):
                w.writerow([c["scenario"], c["density"], c["predictor"], c["variant"],
                            c["radio"], len(counts), lo, hi, sum(counts),
                            "" if share is None else share, "" if ci is None else ci])


# ---------------------------------------------------------------------------------------------
# Plots: one figure per file, 3.5 in wide (a paper column), PNG and PDF


Plot = collections.namedtuple("Plot", "name files figure")

COLUMN_WIDTH_IN = 3.5
STYLE = {"font.size": 8, "axes.labelsize": 8, "axes.titlesize": 8, "legend.fontsize": 6.5,
         "xtick.labelsize": 7, "ytick.labelsize": 7, "lines.linewidth": 1.0,
         "lines.markersize": 3.5, "errorbar.capsize": 2.0, "axes.grid": True, "grid.alpha": 0.3,
         "pdf.fonttype": 42, "ps.fonttype": 42}
MARKERS = ["o", "s", "^", "v", "D", "P", "X", "<", ">"]

# The axes a campaign sweeps: option -> (axis label with its unit, scale of the values; None:
# the values are categories).
AXES = {
    "density": ("density [veh/km/lane]", 1.0),
    "penetration": ("penetration (equipped vehicles) [%]", 100.0),
    "dataRate": ("802.11p data rate [Mb/s]", 1.0),
    "intentRate": ("Intent rate [Hz]", 1.0),
    "intentPolicy": ("Intent policy", None),
    "dPred": ("intent window ahead (dPred) [m]", 1.0),
    "truckShare": ("truck share [%]", 100.0),
    "txPower": ("transmit power [dBm]", 1.0),
    "rxSensitivity": ("receiver sensitivity [dBm]", 1.0),
    "floor": ("interference floor [dBm]", 1.0),
    "shadowing": ("shadowing deviation [dB]", 1.0),
    "shadowingDistance": ("shadowing decorrelation distance [m]", 1.0),
    "length": ("road length [m]", 1.0),
    "duration": ("measured time [s]", 1.0),
    "warmup": ("warm-up [s]", 1.0),
}
# % successful and successful coordinations per vehicle-hour against the swept axis.
SWEEPS = [("successful-percent", "percent_successful", "successful coordinations [%]"),
          ("successful-per-veh-h", "successful_per_veh_h",
           "successful coordinations\nper vehicle-hour [1/(veh h)]")]


def pyplot():
    """matplotlib's pyplot on the file-only Agg backend (ImportError if not installed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def figure(plt, labels):
    """A figure one column wide: the plot on top, the legend of `labels` below it (two
    columns of short labels, one of long ones)."""
    entries = max(1, len(labels))
    columns = 2 if entries > 1 and max(len(t) for t in labels) <= 30 else 1
    rows = math.ceil(entries / columns)
    legend_in = 0.12 * rows + 0.08
    fig, (ax, lax) = plt.subplots(2, 1, figsize=(COLUMN_WIDTH_IN, 2.3 + legend_in),
                                  height_ratios=[2.3, legend_in], layout="constrained")
    lax.axis("off")
    return fig, ax, lax, columns


def finish(fig, ax, lax, columns, out_dir, name):
    """The legend below the plot; writes name.png and name.pdf; returns the Plot."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        lax.legend(handles, labels, loc="upper center", ncol=columns, frameon=False,
                   borderaxespad=0.0, handlelength=2.2)
    files = []
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, "%s.%s" % (name, ext))
        fig.savefig(path, dpi=300)
        files.append(path)
    return Plot(name, files, fig)


def compact_labels(parts):
    """Labels of the lines of one figure from their parts (lists of equal length): the parts
    that differ between lines, and the parts common to all of them (for the title)."""
    if not parts:
        return [], []
    same = [all(p[i] == parts[0][i] for p in parts) for i in range(len(parts[0]))]
    common = [t for t, s in zip(parts[0], same) if s and t]
    if all(same):
        return [", ".join(common)] * len(parts), common
    return [", ".join(t for t, s in zip(p, same) if not s and t) for p in parts], common


def channel_parts(c):
    return ([c["scenario"], "%g veh/km/lane" % c["density"], c["predictor"]]
            + ["%s=%s" % (k, v) for k, v in sorted(c["axes"].items())] + [c["radio"]])


def errorbars(ax, xs, points, label, marker, **kw):
    """points: [(y, half-width or None)] at xs; a missing half-width draws no bar."""
    ys = [p[0] for p in points]
    err = [float("nan") if p[1] is None else p[1] for p in points]
    if all(p[1] is None for p in points):
        err = None  # (matplotlib 3.6 fails on intervals that are all NaN)
    return ax.errorbar(xs, ys, yerr=err, marker=marker, label=label, elinewidth=0.7,
                       capthick=0.7, **kw)


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def sweep_axis(rows):
    """The swept axis of the rows of one scenario: (name, label, scale or None for
    categories, other varying names). The parameter beyond density with the most values (the
    order of AXES breaks ties), else density."""
    names = sorted({k for r in rows for k in r["axes"]})
    counts = {k: len({r["axes"].get(k) for r in rows}) for k in names}
    names = [k for k in names if counts[k] > 1]
    if not names:
        return "density", AXES["density"][0], 1.0, []
    order = list(AXES)
    names.sort(key=lambda k: (-counts[k], order.index(k) if k in order else len(order), k))
    x = names[0]
    label, scale = AXES.get(x, (x, 1.0))
    if scale is not None and any(number(r["axes"].get(x)) is None for r in rows):
        scale = None  # not all numbers: categories
    return x, label, scale, names[1:]


def plot_sweeps(rows, out_dir):
    """Per scenario, % successful and successful coordinations per vehicle-hour against the
    swept axis, one line per predictor and density (and value of any other varying
    parameter), with 95 % intervals."""
    plt = pyplot()
    plots = []
    for scenario in sorted({r["scenario"] for r in rows}):
        srows = [r for r in rows if r["scenario"] == scenario]
        x, xlabel, scale, others = sweep_axis(srows)

        def xvalue(r):
            return r["density"] if x == "density" else r["axes"].get(x, "-")

        def line_key(r):
            key = (PREDICTOR_ORDER.get(r["predictor"], 9), r["predictor"])
            if x != "density":
                key += (r["density"],)
            return key + tuple(str(r["axes"].get(k, "-")) for k in others)

        def line_label(r):
            parts = [r["predictor"]]
            if x != "density":
                parts.append("%g veh/km/lane" % r["density"])
            parts += ["%s=%s" % (k, r["axes"].get(k, "-")) for k in others]
            return ", ".join(parts)

        categories = None
        if scale is None:
            # Databases in the order given, other categories sorted.
            categories = [str(v) for _, v in sorted(
                {(r["order"].get(x, 0), str(xvalue(r))) for r in srows})]
        lines = {}
        for r in srows:
            lines.setdefault(line_key(r), []).append(r)
        for name, field, ylabel in SWEEPS:
            # The lines with points (a figure may have none: no coordination ended).
            drawn = []
            for key in sorted(lines):
                pts = [r for r in lines[key] if r[field] is not None]
                if pts:
                    drawn.append((line_label(lines[key][0]), pts))
            fig, ax, lax, columns = figure(plt, [label for label, _ in drawn])
            for i, (label, pts) in enumerate(drawn):
                if categories is None:
                    pts.sort(key=lambda r: float(xvalue(r)))
                    xs = [float(xvalue(r)) * scale for r in pts]
                else:
                    # Categories: points only, the lines side by side around each category.
                    shift = 0.1 * (i - (len(drawn) - 1) / 2.0) if len(drawn) > 1 else 0.0
                    pts.sort(key=lambda r: categories.index(str(xvalue(r))))
                    xs = [categories.index(str(xvalue(r))) + shift for r in pts]
                errorbars(ax, xs, [(r[field], r[field + "_ci"]) for r in pts], label,
                          MARKERS[i % len(MARKERS)],
                          linestyle="-" if categories is None else "none")
            # The whole swept range, also where a value has no point (no coordination ended).
            xs_all = sorted({float(xvalue(r)) * scale for r in srows}) \
                if categories is None else []
            if len(xs_all) == 1:
                ax.set_xticks(xs_all)  # one value: its tick alone
            elif xs_all:
                margin = 0.05 * (xs_all[-1] - xs_all[0])
                ax.set_xlim(xs_all[0] - margin, xs_all[-1] + margin)
            if categories is not None:
                ax.set_xticks(range(len(categories)))
                ax.set_xticklabels(categories)
                ax.set_xlim(-0.5, len(categories) - 0.5)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.set_ylim(bottom=0)
            if field == "percent_successful":
                ax.set_ylim(0, 100)
            ax.set_title(scenario)
            plots.append(finish(fig, ax, lax, columns, out_dir, "%s-%s" % (name, scenario)))
            plt.close(fig)
    return plots


def plot_offsets(groups, rows, out_dir):
    """Per scenario and density, the distribution of intended minus actual lane-change time of
    the successful coordinations, one line per predictor (and variant)."""
    plt = pyplot()
    by_cid = {r["group"]: r for r in rows}
    plots = []
    cells = sorted({(r["scenario"], r["density"]) for r in rows})
    for scenario, density in cells:
        lines = [(by_cid[c], g["offsets"]) for c, g in groups.items()
                 if by_cid[c]["scenario"] == scenario and by_cid[c]["density"] == density]
        lines.sort(key=lambda rc: (PREDICTOR_ORDER.get(rc[0]["predictor"], 9),
                                   rc[0]["predictor"], rc[0]["variant"]))
        lines = [(r, offs) for r, offs in lines if offs]
        labels = ["%s%s, %d lane changes" % (r["predictor"], " (%s)" % r["variant"]
                                             if r["variant"] else "", len(offs))
                  for r, offs in lines]
        fig, ax, lax, columns = figure(plt, labels)
        values = [v for _, offs in lines for v in offs]
        if values:
            lo = math.floor(min(values) * 10 - 0.5) / 10 - 0.05
            hi = math.ceil(max(values) * 10 + 0.5) / 10 + 0.05
            # Offsets are multiples of the 0.1 s traffic step: one bin per step.
            bins = [lo + 0.1 * k for k in range(int(round((hi - lo) / 0.1)) + 1)]
        for (r, offs), label in zip(lines, labels):
            ax.hist(offs, bins=bins, density=True, histtype="step", linewidth=1.0, label=label)
        # Log scale: intent's single peak and the baseline's long tails on one axis.
        if values:
            ax.set_yscale("log")
        ax.set_title("%s, %g veh/km/lane" % (scenario, density))
        ax.set_xlabel("intended - actual lane-change time [s]")
        ax.set_ylabel("probability density [1/s]")
        plots.append(finish(fig, ax, lax, columns, out_dir,
                            "lane-change-offset-%s-d%g" % (scenario, density)))
        plt.close(fig)
    return plots


def plot_channel(channel, out_dir):
    """Packet delivery ratio by distance, the channel busy ratio distribution and, where the
    database has its rows, the Intent age at use: one figure each over every configuration
    and radio that has the metric, with 95 % intervals across runs."""
    plt = pyplot()
    plots = []
    with_pdr = [c for c in channel if pdr_by_bin(c)]
    if with_pdr:
        labels, common = compact_labels([channel_parts(c) for c in with_pdr])
        fig, ax, lax, columns = figure(plt, labels)
        for i, (c, label) in enumerate(zip(with_pdr, labels)):
            pts = pdr_by_bin(c)
            errorbars(ax, [(lo + hi) / 2 for lo, hi, _, _ in pts], [p[2:] for p in pts],
                      label, MARKERS[i % len(MARKERS)], markersize=2.0)
        ax.set_title(", ".join(common))
        ax.set_xlabel("sender-receiver distance at send time [m]")
        ax.set_ylabel("packet delivery ratio [-]")
        ax.set_ylim(0, 1.02)
        ax.set_xlim(left=0)
        plots.append(finish(fig, ax, lax, columns, out_dir, "channel-pdr"))
        plt.close(fig)
    # (metric, file, x label, scale of the bin edges, y label, y per bin)
    for metric, name, xlabel, xscale, ylabel, density in [
            ("cbr_hist", "channel-cbr", "channel busy ratio [%]", 100.0,
             "vehicles per bin [%]", False),
            ("intent_age_hist", "intent-age", "Intent age at use [s]", 1.0,
             "probability density [1/s]", True)]:
        have = [(c, hist_shares(c["hists"].get(metric, []))) for c in channel]
        have = [(c, h) for c, h in have if h]
        if not have:
            continue
        labels, common = compact_labels([channel_parts(c) for c, _ in have])
        labels = ["%s, %d runs" % (t, len(c["hists"][metric][0][2]))
                  for t, (c, _) in zip(labels, have)]
        fig, ax, lax, columns = figure(plt, labels)
        ax.set_title(", ".join(common))
        top = 0.0
        for i, ((c, h), label) in enumerate(zip(have, labels)):
            # Shares per bin in %, or a probability density (share / bin width); a gap
            # between two bins is a bin without samples.
            steps = []
            for lo, hi, share, ci in h:
                if steps and lo > steps[-1][1] + 1e-12:
                    steps.append((steps[-1][1], lo, 0.0, None))
                k = 1.0 / (hi - lo) if density else 100.0
                steps.append((lo, hi, share * k, None if ci is None else ci * k))
            edges = [lo * xscale for lo, _, _, _ in steps] + [steps[-1][1] * xscale]
            heights = [y for _, _, y, _ in steps]
            line, = ax.plot(edges, heights + heights[-1:], drawstyle="steps-post", label=label,
                            linewidth=1.0)
            errors = [float("nan") if e is None else e for _, _, _, e in steps]
            if all(e is None for _, _, _, e in steps):
                # One run: no interval (matplotlib refuses an all-NaN yerr), bars of length 0.
                errors = [0.0] * len(steps)
            ax.errorbar([(lo + hi) / 2 * xscale for lo, hi, _, _ in steps], heights,
                        yerr=errors, fmt="none", ecolor=line.get_color(), elinewidth=0.7,
                        capthick=0.7)
            top = max([top] + [hi * xscale for lo, hi, y, _ in steps if y > 0])
            width = (steps[-1][1] - steps[-1][0]) * xscale
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        # Up to one bin beyond the last bin with samples.
        ax.set_xlim(0, top + width if top > 0 else None)
        ax.set_ylim(bottom=0)
        plots.append(finish(fig, ax, lax, columns, out_dir, name))
        plt.close(fig)
    return plots


def make_plots(groups, rows, channel, out_dir):
    """Every figure of the report (a list of Plot: name, files written, the figure)."""
    import matplotlib
    with matplotlib.rc_context(STYLE):
        return (plot_sweeps(rows, out_dir) + plot_offsets(groups, rows, out_dir)
                + plot_channel(channel, out_dir))


def database_labels(args):
    """The databases of the command line, [(label, path)]: an argument LABEL=PATH names its
    database (unless it is itself an existing file), another one is labelled by the fewest
    trailing components of the paths that tell every such database apart (air10/outcomes.db
    and airfix/outcomes.db). A database given twice, or two with one label, is refused."""
    named = []
    for arg in args:
        label, sep, path = arg.partition("=")
        if sep and label and path and not os.path.isfile(arg):
            named.append((label, path))
        else:
            named.append((None, arg))
    real = [os.path.realpath(path) for _, path in named]
    for k, path in enumerate(real):
        if path in real[:k]:
            raise outcomes.OutcomeError("%s: the same database given twice" % named[k][1])
    parts = [os.path.normpath(os.path.abspath(path)).split(os.sep) for _, path in named]
    unnamed = [p for (label, _), p in zip(named, parts) if label is None]
    depth = 1
    while unnamed and depth < max(len(p) for p in unnamed) and len(
            {tuple(p[-depth:]) for p in unnamed}) < len(unnamed):
        depth += 1
    out = [(label or "/".join(p[-depth:]), path) for (label, path), p in zip(named, parts)]
    labels = [label for label, _ in out]
    for label in labels:
        if labels.count(label) > 1:
            raise outcomes.OutcomeError("two databases labelled %s" % label)
    return out


def report(db, out_dir=None, plots=True, compare_names=()):
    """Writes the tables (and plots); returns (rows, markdown text, files written).
    db: a database's path, or a list of them (see database_labels: with more than one, each
    one's runs are their own configurations, told apart by the parameter database).
    out_dir: default report/ beside the (first) database.
    compare_names: parameters whose values to set side by side (see compare)."""
    require_libraries()
    dbs = database_labels([db] if isinstance(db, str) else db)
    out_dir = out_dir or os.path.join(os.path.dirname(os.path.abspath(dbs[0][1])), "report")
    # Each database's connection and its groups' keys; open until its channel metrics are read.
    groups, opened, keys_of, ignored = {}, [], [], 0
    try:
        for index, (label, path) in enumerate(dbs):
            con = outcomes.connect(path)
            opened.append(con)
            found = load_groups(con)
            ignored += con.execute(
                "SELECT count(*) FROM runs WHERE status != 'complete'").fetchone()[0]
            if not found:
                raise outcomes.OutcomeError("%s: no complete run" % path)
            if len(dbs) > 1:
                # The same configuration (and run identifiers) in two databases stays two.
                found = {(label,) + key: dict(g, database=label, database_index=index)
                         for key, g in found.items()}
            groups.update(found)
            keys_of.append(list(found))
        rows = summarize(groups)
        channel = []
        for con, keys in zip(opened, keys_of):
            channel += load_channel(con, {k: groups[k] for k in keys}, rows)
    finally:
        for con in opened:
            con.close()
    channel.sort(key=lambda c: (c["scenario"], c["density"], c["predictor"], c["variant"],
                                c["radio"]))
    text = markdown(rows, ignored)
    for name in compare_names:
        text += "\n" + compare_markdown(compare(rows, name), name)
    if any(r["checks_skipped_share"] is not None for r in rows):
        text += "\n" + zones_markdown(rows)
    if any(r["shadow_predictor"] is not None for r in rows):
        text += "\n" + shadow_markdown(rows)
    if any(c["bins"] for c in channel):
        text += "\n" + channel_markdown(channel)
    os.makedirs(out_dir, exist_ok=True)
    files = [os.path.join(out_dir, "study-table.md"), os.path.join(out_dir, "study-table.csv")]
    with open(files[0], "w") as f:
        f.write(text)
    write_csv(rows, files[1])
    if any(c["bins"] for c in channel):
        files.append(os.path.join(out_dir, "channel-pdr.csv"))
        write_channel_csv(channel, files[-1])
    for metric, name in (("cbr_hist", "channel-cbr.csv"), ("intent_age_hist", "intent-age.csv")):
        if any(metric in c["hists"] for c in channel):
            files.append(os.path.join(out_dir, name))
            write_hist_csv(channel, metric, files[-1])
    if plots:
        for p in make_plots(groups, rows, channel, out_dir):
            files += p.files
    return rows, text, files


def missing_packages(plots=True):
    """The Debian packages this interpreter lacks for the report (matplotlib for plots)."""
    missing = []
    for module, package in (("numpy", "python3-numpy"), ("scipy", "python3-scipy"),
                            ("matplotlib", "python3-matplotlib")):
        if module == "matplotlib" and not plots:
            continue
        try:
            __import__(module)
        except ImportError:
            missing.append(package)
    return missing


def debian_python():
    """Debian's /usr/bin/python3 if this is another interpreter (pyenv, a virtual
    environment) and it exists, else None."""
    debian = "/usr/bin/python3"
    if os.path.realpath(sys.executable) != os.path.realpath(debian) and os.path.exists(debian):
        return debian
    return None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("db", nargs="+", metavar="[LABEL=]DB",
                   help="outcome database (e.g. a campaign's merged outcomes.db); several are "
                   "reported side by side, told apart as the parameter database (--compare "
                   "database sets them against the first)")
    p.add_argument("--out", help="output directory (default: beside the database, report/)")
    p.add_argument("--no-plots", action="store_true",
                   help="tables and CSV only (no matplotlib needed)")
    p.add_argument("--compare", action="append", default=[], metavar="NAME",
                   help="set the configurations that differ in NAME alone side by side (e.g. "
                   "radio), with whether their intervals overlap; may be repeated")
    args = p.parse_args(argv)
    missing = missing_packages(not args.no_plots)
    if missing:
        # Debian's packages belong to /usr/bin/python3; another python3 first in PATH (pyenv,
        # a virtual environment) does not see them.
        debian = debian_python()
        if debian and not os.environ.get("INTENT_SHARING_REPORT_REEXEC"):
            os.environ["INTENT_SHARING_REPORT_REEXEC"] = "1"
            os.execv(debian, [debian, os.path.abspath(__file__)] + (argv or sys.argv[1:]))
        print("report: needs %s: apt-get install %s (utils/bootstrap.sh installs them)%s"
              % (", ".join(missing), " ".join(missing),
                 "" if missing != ["python3-matplotlib"] else "; --no-plots writes the tables "
                 "without matplotlib"), file=sys.stderr)
        return 1
    try:
        _, text, files = report(args.db, args.out, not args.no_plots, args.compare)
    except outcomes.OutcomeError as e:
        print("report: %s" % e, file=sys.stderr)
        return 1
    sys.stdout.write(text)
    print("report: wrote " + ", ".join(files), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
