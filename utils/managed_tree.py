# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
"""Shared helpers of the root ./ns3 and ./test.py: where the managed ns-3.37 tree is and how to
bring it up to date (utils/bootstrap.sh does the work)."""

import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NS3_VERSION = "3.37"
PROFILES = ("default", "optimized")


def pop_profile(argv):
    """Removes our own leading options (--optimized, --profile=X) from argv; returns the profile.

    The environment variable INTENT_SHARING_PROFILE gives the default (else "default")."""
    profile = os.environ.get("INTENT_SHARING_PROFILE", "default")
    rest = []
    for i, a in enumerate(argv):
        if a == "--optimized":
            profile = "optimized"
        elif a.startswith("--profile="):
            profile = a.split("=", 1)[1]
        else:
            rest = argv[i:]
            break
    if profile not in PROFILES:
        sys.exit("intent-sharing: unknown profile '%s' (use one of %s)" % (profile, ", ".join(PROFILES)))
    return profile, rest


def tree(profile):
    return os.path.join(ROOT, "build", "ns-%s-%s" % (NS3_VERSION, profile))


def bootstrap(profile):
    """Installs, fetches, configures and builds what is missing or out of date."""
    rc = subprocess.call(["bash", os.path.join(ROOT, "utils", "bootstrap.sh"), profile])
    if rc != 0:
        sys.exit(rc)
    return tree(profile)
