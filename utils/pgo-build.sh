#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Builds the optimized tree's intent-sharing module with profile-guided and link-time
# optimisation (campaigns and benchmarks then run the faster build, with the same results):
#
#   utils/pgo-build.sh          instrumented build, training runs, final build, check
#   utils/pgo-build.sh --off    back to the ordinary optimized build
#
# 1. configures build/ns-3.37-optimized with INTENT_SHARING_PGO=generate (the module's
#    CMakeLists.txt) and builds highway-intent instrumented;
# 2. runs the training runs below (short runs of what campaigns run: every radio, the three
#    predictors, both scenarios), which write the profiles;
# 3. configures INTENT_SHARING_PGO=use and INTENT_SHARING_LTO=ON and builds the tree;
# 4. runs the training runs again with the final build and checks with
#    `scenarios/outcomes.py same` that every run gave the same results as the instrumented
#    build, bit for bit. If one did not, it goes back to the ordinary build and fails.
#
# Only the module's own code is compiled differently; ns-3's libraries are as before. A source
# changed after this keeps the ordinary optimisation of its changed functions (the build warns
# of the stale profile): run this again after changing the code whose speed matters.
# The tree is made first if missing (utils/bootstrap.sh optimized). INTENT_SHARING_JOBS: build
# jobs (default: all cores).

set -eu

ROOT=$(cd "$(dirname "$0")/.." && pwd)
TREE="$ROOT/build/ns-3.37-optimized"
CACHE="$TREE/cmake-cache"
PROFILES="$CACHE/intent-sharing-pgo"
PROGRAM="$TREE/build/contrib/intent-sharing/examples/ns3.37-highway-intent-optimized"
JOBS=${INTENT_SHARING_JOBS:-$(nproc)}
# ns-3's ./ns3 sets CLICOLOR=1, and ns-3's CMake then compiles everything with
# -fdiagnostics-color=always; configuring (or letting ninja reconfigure) without it would change
# every target's flags and rebuild all of ns-3 twice. The same here as for utils/bootstrap.sh.
export CLICOLOR=1

log() { echo "pgo-build: $*" >&2; }
die() {
    log "$*"
    exit 1
}

[ $# -le 1 ] || die "usage: utils/pgo-build.sh [--off]"
OFF=0
case "${1:-}" in
"") ;;
--off) OFF=1 ;;
*) die "unknown option '$1' (usage: utils/pgo-build.sh [--off])" ;;
esac

if [ ! -f "$CACHE/build.ninja" ]; then
    log "no optimized tree yet: utils/bootstrap.sh optimized"
    "$ROOT/utils/bootstrap.sh" optimized || die "the optimized tree could not be built"
fi

configure() { # PGO LTO
    cmake -DINTENT_SHARING_PGO="$1" -DINTENT_SHARING_LTO="$2" \
        -DINTENT_SHARING_PGO_DIR="$PROFILES" "$CACHE" >"$TREE/pgo-configure.log" 2>&1 ||
        {
            tail -20 "$TREE/pgo-configure.log" >&2
            die "configure failed (INTENT_SHARING_PGO=$1, INTENT_SHARING_LTO=$2)"
        }
}

build() { # [target]
    cmake --build "$CACHE" -j "$JOBS" ${1:+--target "$1"} >"$TREE/pgo-build.log" 2>&1 ||
        {
            tail -30 "$TREE/pgo-build.log" >&2
            die "build failed (full log: $TREE/pgo-build.log)"
        }
}

ordinary() {
    log "configuring the ordinary optimized build and building it"
    configure "" OFF
    build
}

if [ "$OFF" = 1 ]; then
    ordinary
    log "done: build/ns-3.37-optimized is the ordinary optimized build"
    exit 0
fi

# The training runs: what campaigns and benchmarks spend their time on, a few simulated
# seconds each (about a minute in all instrumented).
training() {
    cat <<'EOF'
--channel=wave --radio=abstract --predictor=intent-v2x --density=25 --warmup=20 --duration=20
--channel=wave --radio=abstract --predictor=baseline --density=15 --scenario=obstacle --warmup=20 --duration=20
--channel=wave --radio=abstract --predictor=intent --density=15 --propagation=winner-b1 --shadowing=3 --warmup=10 --duration=10
--channel=ideal --predictor=intent --density=25 --scenario=obstacle --warmup=20 --duration=20
--channel=wave --radio=highway --predictor=intent-v2x --density=15 --warmup=5 --duration=10
EOF
}

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

train() { # tag
    k=0
    training | while read -r options; do
        k=$((k + 1))
        # shellcheck disable=SC2086 # the options are words
        (cd "$WORK" && "$PROGRAM" $options --db="$WORK/$1-$k.db" >"$WORK/$1-$k.log" 2>&1) ||
            {
                tail -5 "$WORK/$1-$k.log" >&2
                die "training run failed: highway-intent $options"
            }
        log "$1: highway-intent $options"
    done
}

log "1. instrumented build (INTENT_SHARING_PGO=generate)"
configure generate OFF
rm -rf "$PROFILES"
build highway-intent
log "2. training runs"
train generate
[ -n "$(ls "$PROFILES" 2>/dev/null)" ] || die "the training runs wrote no profile into $PROFILES"
log "3. final build (INTENT_SHARING_PGO=use, INTENT_SHARING_LTO=ON)"
configure use ON
build
log "4. the training runs again, checked against the instrumented build's results"
train final
k=0
n=$(training | wc -l)
while [ "$k" -lt "$n" ]; do
    k=$((k + 1))
    python3 "$ROOT/scenarios/outcomes.py" same "$WORK/generate-$k.db" "$WORK/final-$k.db" >/dev/null ||
        {
            log "training run $k gave other results with the final build: back to the ordinary one"
            ordinary
            die "profile-guided build refused (results differ); the ordinary build is in place"
        }
done
log "done: build/ns-3.37-optimized has the module with profile-guided and link-time"
log "optimisation; the $n training runs gave the same results as the instrumented build"
