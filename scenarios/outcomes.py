#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Reading and merging highway-intent outcome databases (the schema is in the manual, section
"Outputs: the outcome database"). Standard library only.

  scenarios/outcomes.py merge OUT.db IN.db [IN.db ...]   merge runs into OUT.db
  scenarios/outcomes.py summary DB.db                    runs per status, rows per table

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


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    m = sub.add_parser("merge", help="merge databases")
    m.add_argument("out")
    m.add_argument("inputs", nargs="+")
    s = sub.add_parser("summary", help="runs per status and rows per table")
    s.add_argument("db")
    args = p.parse_args(argv)
    try:
        if args.command == "merge":
            copied, skipped = merge(args.out, args.inputs)
            print("merged %d runs into %s (%d incomplete runs not copied over complete ones)"
                  % (copied, args.out, skipped))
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
