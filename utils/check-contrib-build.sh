#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Checks that the module also works the ordinary ns-3 way: a fresh ns-3.37 tree (from the
# cached, verified tarball) with this repository copied in as contrib/intent-sharing, configured
# with ns-3's own ./ns3, built, one suite run by ns-3's test.py and the example by ./ns3 run.
# Run after utils/bootstrap.sh (it reuses its download cache and ccache).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
CACHE=${INTENT_SHARING_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/intent-sharing}
TARBALL=${INTENT_SHARING_NS3_SOURCE:-$CACHE/ns3_3.37.orig.tar.bz2}
TREE="$ROOT/build/contrib-check/ns-3.37"
[ -f "$TARBALL" ] || { echo "check-contrib-build: no ns-3.37 tarball at $TARBALL" >&2; exit 1; }

rm -rf "$ROOT/build/contrib-check"
mkdir -p "$TREE"
tar -xjf "$TARBALL" -C "$TREE" --strip-components=2 ns-allinone-3.37/ns-3.37
# Relative stub headers, as in the managed tree, only so that ccache serves this build too.
bash "$ROOT/utils/bootstrap.sh" patch-stubs "$TREE"
mkdir -p "$TREE/contrib/intent-sharing"
# The committed module, as a user's clone would have it.
git -C "$ROOT" archive HEAD | tar -x -C "$TREE/contrib/intent-sharing"

# Same flags as the managed tree, so that ccache serves this build too.
export CCACHE_BASEDIR="$TREE" CCACHE_NOHASHDIR=1 CCACHE_IGNOREOPTIONS='-DPROJECT_SOURCE_PATH=*'
cd "$TREE"
./ns3 configure -G Ninja --build-profile=default --enable-examples --enable-tests \
    --disable-python-bindings --disable-gtk --disable-werror --disable-precompiled-headers \
    --enable-modules="wave;stats;intent-sharing" \
    --filter-module-examples-and-tests=intent-sharing >"$TREE/configure.log" 2>&1 ||
    { tail -20 "$TREE/configure.log"; exit 1; }
cmake --build cmake-cache -j "$(nproc)" >"$TREE/build.log" 2>&1 || { tail -30 "$TREE/build.log"; exit 1; }
out=$(./test.py --no-build --nocolor --suite=intent-sharing-traffic 2>&1) || true
echo "$out" | grep -E "PASS|FAIL|CRASH"
if echo "$out" | grep -qE "^(\[[0-9/]+\] )?(FAIL|CRASH)" || ! echo "$out" | grep -q "PASS"; then
    echo "check-contrib-build: failed" >&2
    exit 1
fi
./ns3 run "highway-intent --length=3000 --duration=10 --warmup=0" 2>&1 | tail -3
echo "check-contrib-build: the module builds and tests as contrib/intent-sharing of ns-3.37"
