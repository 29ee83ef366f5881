#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""./test.py at the root of the intent-sharing clone: builds the managed ns-3.37 tree when needed
(the "default" profile: optimized -O2 code with asserts and logs on) and runs ns-3's test.py
over this module's test suites only (--suite=intent-sharing-*: the tree also builds a few of
ns-3's own suites, which are not run) and the example runs listed in test/examples-to-run.py,
then the Python tests of the campaign and report scripts (scenarios/test_*.py) unless a suite
or an example is selected (in /usr/bin/python3 when the python3 running this script, a pyenv or
a virtual environment, lacks Debian's numpy, scipy, matplotlib and optuna).

Any option is passed to ns-3's test.py (for example --suite=intent-sharing-road, -v,
--fullness=EXTENSIVE). Exits non-zero on any failure and ends with "N passed, M failed".
"""

import os
import re
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "utils"))
import managed_tree  # noqa: E402

RESULT = re.compile(r"^(?:\[\d+/\d+\] )?(PASS|FAIL|CRASH|SKIP|VALGR|IGNORE)\b[^:]*: (TestSuite|Example) (\S+)")
# Only this module's suites and examples count (the tree may hold a few suites of others).
OURS = re.compile(r"^(intent-sharing|contrib/intent-sharing/)")


SELECTING = ("--suite", "-s", "--example", "-e", "--constrain", "-c", "--pyexample", "-u")


def selects(argv):
    """Whether the arguments pick particular ns-3 suites or examples."""
    return any(a.split("=", 1)[0] in SELECTING for a in argv)


class _Result(unittest.TextTestResult):
    """Prints one ns-3-style line per Python test."""

    def _line(self, status, test):
        self.stream.write("%s: Python scenarios %s\n" % (status, test.id()))
        self.stream.flush()

    def addSuccess(self, test):
        unittest.TestResult.addSuccess(self, test)
        self._line("PASS", test)

    def addFailure(self, test, err):
        unittest.TestResult.addFailure(self, test, err)
        self._line("FAIL", test)

    def addError(self, test, err):
        unittest.TestResult.addError(self, test, err)
        self._line("CRASH", test)

    def addSkip(self, test, reason):
        unittest.TestResult.addSkip(self, test, reason)
        self._line("SKIP", test)


# The report's and the calibration's libraries, Debian's python3-numpy, python3-scipy,
# python3-matplotlib and python3-optuna (set up by utils/bootstrap.sh), belong to
# /usr/bin/python3; another python3 first in PATH (pyenv, a virtual environment) does not see
# them.
LIBRARIES = "import numpy, scipy, matplotlib, optuna"
DEBIAN_PYTHON = "/usr/bin/python3"
ONLY_PYTHON_TESTS = "INTENT_SHARING_PYTHON_TESTS_ONLY"


def scenarios_python():
    """The interpreter for the Python tests: this one if it has the report's libraries, else
    Debian's if that has them, else this one (the tests then say what is missing)."""
    for python in (sys.executable, DEBIAN_PYTHON):
        if os.path.exists(python) and subprocess.call(
                [python, "-c", LIBRARIES], stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL) == 0:
            return python
    return sys.executable


def run_python_tests():
    """Runs scenarios/test_*.py in this interpreter; returns (passed, failed, skipped)."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios")
    suite = unittest.defaultTestLoader.discover(here, pattern="test_*.py", top_level_dir=here)
    runner = unittest.TextTestRunner(stream=sys.stdout, resultclass=_Result, verbosity=0)
    result = runner.run(suite)
    failed = len(result.failures) + len(result.errors)
    skipped = len(result.skipped)
    return result.testsRun - failed - skipped, failed, skipped


def python_tests():
    """Runs scenarios/test_*.py (in Debian's python3 where this one lacks the libraries);
    returns (passed, failed, skipped)."""
    python = scenarios_python()
    if os.path.realpath(python) == os.path.realpath(sys.executable):
        return run_python_tests()
    print("intent-sharing: the Python tests run in %s (it has numpy, scipy, matplotlib and "
          "optuna)" % python, flush=True)
    proc = subprocess.Popen([python, os.path.abspath(__file__)], stdout=subprocess.PIPE,
                            universal_newlines=True,
                            env=dict(os.environ, **{ONLY_PYTHON_TESTS: "1"}))
    counts = None
    for line in proc.stdout:
        if line.startswith(ONLY_PYTHON_TESTS + ": "):
            counts = tuple(int(x) for x in line.split(":", 1)[1].split())
        else:
            sys.stdout.write(line)
            sys.stdout.flush()
    if proc.wait() != 0 or counts is None:
        return 0, 1, 0  # the runner itself failed: count it
    return counts


def main():
    if os.environ.get(ONLY_PYTHON_TESTS) == "1":
        # python_tests() of another interpreter asks for the Python tests alone.
        print("%s: %d %d %d" % ((ONLY_PYTHON_TESTS,) + run_python_tests()))
        return 0
    profile, argv = managed_tree.pop_profile(sys.argv[1:])
    if argv[:1] in (["-h"], ["--help"]):
        print(__doc__)
    tree = managed_tree.bootstrap(profile)
    listing = any(a in ("-l", "--list", "-k", "--kinds") or a.startswith("-h") for a in argv)
    if selects(argv) or listing:
        runs = [argv]
    else:
        # ns-3's test.py alone runs every suite of the tree, a few of ns-3's own among them:
        # only this module's suites (by their name), then the examples (all of them ours).
        runs = [argv + ["--suite=intent-sharing-*"], argv + ["--constrain=example"]]
    passed = failed = skipped = 0
    for run_argv in runs:
        cmd = [sys.executable, os.path.join(tree, "test.py"), "--no-build", "--nocolor",
               "--jobs=%d" % os.cpu_count()] + run_argv
        proc = subprocess.Popen(cmd, cwd=tree, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                universal_newlines=True)
        run_passed = run_failed = 0
        for line in proc.stdout:
            sys.stdout.write(line)
            sys.stdout.flush()
            m = RESULT.match(line)
            if not m or not OURS.match(m.group(3)):
                continue
            status = m.group(1)
            if status == "PASS":
                run_passed += 1
            elif status in ("SKIP", "IGNORE"):
                skipped += 1
            else:
                run_failed += 1
        rc = proc.wait()
        if listing:
            return rc
        if rc != 0 and run_passed + run_failed == 0:
            run_failed = 1  # ns-3's test.py failed before running anything: count it
        passed += run_passed
        failed += run_failed
    if not selects(argv):
        p, f, s = python_tests()
        passed, failed, skipped = passed + p, failed + f, skipped + s
    print("%d passed, %d failed%s" % (passed, failed, ", %d skipped" % skipped if skipped else ""))
    if passed + failed == 0:
        print("intent-sharing: no test ran", file=sys.stderr)
        return 1
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
