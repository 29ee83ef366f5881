#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Reading and merging highway-intent outcome databases (the schema is in the manual, section
"Outputs: the outcome database"). Standard library only.

  scenarios/outcomes.py merge OUT.db IN.db [IN.db ...]   merge runs into OUT.db
  scenarios/outcomes.py summary DB.db                    runs per status, rows per table
  scenarios/outcomes.py same A.db B.db                   do they hold the same results?

`same` compares two databases run by run (by run_id, which the parameters determine): every
column of `runs` but where and when the run was made (CIRCUMSTANCES) and every row of every
other table, bit for bit. It exits 0 if they hold the same runs with the same results, else 1
and says where they first differ (a check of determinism, or of a build against another).

Merging copies every run of every input with all its rows. A run already in OUT.db (same
run_id) is replaced, except that a complete run is never replaced by one that is not.
"""

import argparse
import os
import sqlite3
import sys

# Tables that hold rows of a run, keyed by run_id ("runs" last when deleting, first when copying).
RUN_TABLES = ["runs", "coordinations", "messages", "message_ignored", "intent_delivery", "lanes",
              "latency", "vehicles", "fleet",
              "channel_metrics", "shadow_checks", "shadow_decisions"]
STATUSES = ("running", "complete", "failed")
# Columns of `runs` that say where and when a run was made, not what it gave (`parameters`
# holds the database's path and the program's; the run_id stands for the rest).
CIRCUMSTANCES = ("parameters", "command_line", "started_at", "wall_s")


class OutcomeError(Exception):
    """A database that cannot be read or merged."""


def connect(path, readonly=True):
    """Opens an existing database (read-only by default) and checks that it is ours."""
    if not os.path.isfile(path):
        raise OutcomeError("%s: no such database" % path)
    uri = "file:%s?mode=%s" % (os.path.abspath(path), "ro" if readonly else "rw")
    try:
        con = sqlite3.connect(uri, uri=True, timeout=600)
        version = con.execute("PRAGMA user_version").fetchone()[0]
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as e:
        raise OutcomeError("%s: %s" % (path, e))
    if "runs" not in tables or version == 0:
        con.close()
        raise OutcomeError("%s: not an intent-sharing outcome database" % path)
    con.row_factory = sqlite3.Row
    return con


def schema_version(con, schema="main"):
    return con.execute("PRAGMA %s.user_version" % schema).fetchone()[0]


def columns(con, table, schema="main"):
    return [r[1] for r in con.execute("PRAGMA %s.table_info(%s)" % (schema, table))]


def run_status(path):
    """Status of the single run a per-run database holds: (status, run row or None).

    'missing' if the file does not exist or holds no run."""
    if not os.path.isfile(path):
        return "missing", None
    try:
        con = connect(path)
    except OutcomeError:
        return "missing", None
    try:
        rows = con.execute("SELECT * FROM runs ORDER BY started_at DESC").fetchall()
    finally:
        con.close()
    if not rows:
        return "missing", None
    return rows[0]["status"], rows[0]


def _create_like(target, source_path):
    """Creates target with the tables (and version) of a source database."""
    src = connect(source_path)
    try:
        sql = [r[0] for r in src.execute(
            "SELECT sql FROM sqlite_master WHERE sql IS NOT NULL AND name NOT LIKE 'sqlite_%' "
            "ORDER BY CASE type WHEN 'table' THEN 0 ELSE 1 END, name")]
        version = schema_version(src)
    finally:
        src.close()
    con = sqlite3.connect(target, timeout=600)
    try:
        with con:
            for s in sql:
                con.execute(s)
            con.execute("PRAGMA user_version = %d" % version)
    finally:
        con.close()


def merge(target, sources, progress=None):
    """Merges the runs of the source databases into target (created if missing).

    Returns (runs copied, runs skipped). Each source is merged in one transaction."""
    sources = list(sources)
    if not sources:
        raise OutcomeError("nothing to merge")
    if not os.path.exists(target):
        _create_like(target, sources[0])
    con = connect(target, readonly=False)
    con.isolation_level = None  # explicit transactions
    copied = skipped = 0
    try:
        version = schema_version(con)
        for i, path in enumerate(sources):
            check = connect(path)  # validates before attaching
            check.close()
            con.execute("ATTACH DATABASE ? AS src", ("file:%s?mode=ro" % os.path.abspath(path),))
            try:
                if schema_version(con, "src") != version:
                    raise OutcomeError("%s: schema version %d, %s has %d" % (
                        path, schema_version(con, "src"), target, version))
                # Tables of the schema (channel_metrics is new in version 4). A table that
                # was added within a version (the shadow tables) may be missing on either
                # side: the source's is created here, a missing one has no rows to copy.
                for t in RUN_TABLES:
                    if columns(con, t, "src") and not columns(con, t):
                        sql = con.execute("SELECT sql FROM src.sqlite_master WHERE type = "
                                          "'table' AND name = ?", (t,)).fetchone()[0]
                        con.execute(sql)
                tables = [t for t in RUN_TABLES if columns(con, t, "src")]
                # A rerun replaces every row of the run, also in tables the source lacks.
                delete_from = [t for t in reversed(RUN_TABLES) if columns(con, t)]
                for t in tables:
                    if columns(con, t, "src") != columns(con, t):
                        raise OutcomeError("%s: table %s differs from %s's" % (path, t, target))
                con.execute("BEGIN IMMEDIATE")
                try:
                    for run_id, status in con.execute(
                            "SELECT run_id, status FROM src.runs").fetchall():
                        have = con.execute("SELECT status FROM runs WHERE run_id = ?",
                                           (run_id,)).fetchone()
                        if have and have[0] == "complete" and status != "complete":
                            skipped += 1
                            continue
                        for t in delete_from:
                            con.execute("DELETE FROM %s WHERE run_id = ?" % t, (run_id,))
                        for t in tables:
                            cols = ", ".join(columns(con, t))
                            con.execute("INSERT INTO %s (%s) SELECT %s FROM src.%s WHERE run_id = ?"
                                        % (t, cols, cols, t), (run_id,))
                        copied += 1
                    con.execute("COMMIT")
                except BaseException:
                    con.execute("ROLLBACK")
                    raise
            finally:
                con.execute("DETACH DATABASE src")
            if progress:
                progress(i + 1, len(sources))
    finally:
        con.close()
    return copied, skipped


def summary(path):
    """Runs per status and rows per table of a database."""
    con = connect(path)
    try:
        out = {"runs": {s: 0 for s in STATUSES}}
        for status, n in con.execute("SELECT status, count(*) FROM runs GROUP BY status"):
            out["runs"][status] = n
        for t in RUN_TABLES[1:]:
            if columns(con, t):
                out[t] = con.execute("SELECT count(*) FROM %s" % t).fetchone()[0]
        return out
    finally:
        con.close()


def _run_tables(con):
    """The tables with a run_id column: name -> its columns."""
    names = [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table' "
                                       "ORDER BY name")]
    tables = {t: columns(con, t) for t in names}
    return {t: cols for t, cols in tables.items() if "run_id" in cols}


def _rows(con, table, cols, run_id):
    listed = ", ".join('"%s"' % c for c in cols)
    return [tuple(r) for r in con.execute('SELECT %s FROM "%s" WHERE run_id = ? ORDER BY %s'
                                          % (listed, table, listed), (run_id,))]


def differences(path_a, path_b, limit=10):
    """Where two databases' results differ: a list of sentences (empty if they hold the same
    runs with the same results; at most `limit`)."""
    a = connect(path_a)
    b = connect(path_b)
    out = []
    try:
        ta = _run_tables(a)
        tb = _run_tables(b)
        runs_a = {r[0] for r in a.execute("SELECT run_id FROM runs")}
        runs_b = {r[0] for r in b.execute("SELECT run_id FROM runs")}
        for run_id in sorted(runs_a - runs_b):
            out.append("run %s only in %s" % (run_id, path_a))
        for run_id in sorted(runs_b - runs_a):
            out.append("run %s only in %s" % (run_id, path_b))
        for table in sorted(set(ta) | set(tb)):
            cols_a = [c for c in ta.get(table, []) if not (table == "runs" and c in CIRCUMSTANCES)]
            cols_b = [c for c in tb.get(table, []) if not (table == "runs" and c in CIRCUMSTANCES)]
            if cols_a != cols_b and cols_a and cols_b:
                out.append("table %s: other columns (%s / %s)"
                           % (table, ", ".join(cols_a), ", ".join(cols_b)))
                continue
            for run_id in sorted(runs_a & runs_b):
                ra = _rows(a, table, cols_a, run_id) if cols_a else []
                rb = _rows(b, table, cols_b, run_id) if cols_b else []
                if ra == rb:
                    continue
                if len(ra) != len(rb):
                    out.append("run %s, table %s: %d rows against %d"
                               % (run_id, table, len(ra), len(rb)))
                    continue
                k = next(k for k in range(len(ra)) if ra[k] != rb[k])
                cols = cols_a or cols_b
                which = [c for c, x, y in zip(cols, ra[k], rb[k]) if x != y]
                out.append("run %s, table %s: row %d of %d differs in %s (%r / %r)"
                           % (run_id, table, k + 1, len(ra), ", ".join(which),
                              ra[k][cols.index(which[0])], rb[k][cols.index(which[0])]))
        return out[:limit]
    finally:
        a.close()
        b.close()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    m = sub.add_parser("merge", help="merge databases")
    m.add_argument("out")
    m.add_argument("inputs", nargs="+")
    s = sub.add_parser("summary", help="runs per status and rows per table")
    s.add_argument("db")
    c = sub.add_parser("same", help="do two databases hold the same results?")
    c.add_argument("a")
    c.add_argument("b")
    args = p.parse_args(argv)
    try:
        if args.command == "merge":
            copied, skipped = merge(args.out, args.inputs)
            print("merged %d runs into %s (%d incomplete runs not copied over complete ones)"
                  % (copied, args.out, skipped))
        elif args.command == "same":
            found = differences(args.a, args.b)
            if found:
                print("outcomes: %s and %s differ:" % (args.a, args.b), file=sys.stderr)
                for line in found:
                    print("  " + line, file=sys.stderr)
                return 1
            print("same: %s and %s hold the same runs with the same results"
                  % (args.a, args.b))
        else:
            s = summary(args.db)
            print("runs: " + ", ".join("%d %s" % (n, k) for k, n in s["runs"].items()))
            print(", ".join("%s %d rows" % (t, s[t]) for t in RUN_TABLES[1:] if t in s))
    except OutcomeError as e:
        print("outcomes: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
