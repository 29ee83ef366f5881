#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Fuzzes the MSCM codec (model/messages/mscm-codec.cc) with libFuzzer, AddressSanitizer and UBSan,
# without ns-3. Steps: install clang and the libFuzzer runtime from Debian if missing; build
# build/fuzz/mscm-codec-fuzzer (-fsanitize=fuzzer,address,undefined) and
# build/fuzz/mscm-codec-driver (-fsanitize=address,undefined); run the driver's selftest (the
# ns-3 suite's codec cases and 200k seeded fuzz inputs); seed the corpus with a valid message
# of every type; run the fuzzer for a bounded time. Exits non-zero on any failure or crash
# (the crashing input is kept in build/fuzz/artifacts/).
#
# Usage: utils/fuzz.sh [SECONDS]      fuzz for SECONDS (default: $MSCM_FUZZ_SECONDS or 60)
#        utils/fuzz.sh selftest       build and run the sanitizer selftest only
#        utils/fuzz.sh FILE...        run the target on saved inputs (e.g. a crash artifact)
#
# Environment:
#   MSCM_FUZZ_SECONDS   fuzzing time [s] (default 60)
#   MSCM_FUZZ_SEED      libFuzzer's -seed (default 1)
#   MSCM_FUZZ_INPUTS    inputs of the selftest's seeded fuzzing (default 200000)
#   INTENT_SHARING_NO_APT=1  never call apt-get (clang and libclang-rt must be there)
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
OUT="$ROOT/build/fuzz"
SECONDS_TO_FUZZ=${MSCM_FUZZ_SECONDS:-60}
SEED=${MSCM_FUZZ_SEED:-1}
INPUTS=${MSCM_FUZZ_INPUTS:-200000}
MODE=fuzz
case "${1:-}" in
"") ;;
selftest) MODE=selftest ;;
-h | --help)
    sed -n '3,22p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
*)
    if [[ "$1" =~ ^[0-9]+$ ]]; then
        SECONDS_TO_FUZZ=$1
    else
        MODE=files
    fi
    ;;
esac
[[ "$SECONDS_TO_FUZZ" =~ ^[0-9]+$ ]] || {
    echo "fuzz: MSCM_FUZZ_SECONDS must be a whole number of seconds, not '$SECONDS_TO_FUZZ'" >&2
    exit 2
}

log() { echo "[fuzz] $*" >&2; }
die() {
    echo "[fuzz] error: $*" >&2
    exit 1
}

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
        die "need root to run: $*"
    fi
}

# The first clang++ that links a libFuzzer target.
find_clang() {
    local probe="$OUT/probe"
    mkdir -p "$OUT"
    printf '%s\n' '#include <cstddef>' '#include <cstdint>' \
        'extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }' \
        >"$probe.cc"
    for cxx in clang++-14 clang++ clang++-15 clang++-16; do
        command -v "$cxx" >/dev/null || continue
        if "$cxx" -fsanitize=fuzzer,address,undefined "$probe.cc" -o "$probe" 2>/dev/null; then
            rm -f "$probe" "$probe.cc"
            echo "$cxx"
            return 0
        fi
    done
    rm -f "$probe" "$probe.cc"
    return 1
}

CXX=$(find_clang) || {
    [ "${INTENT_SHARING_NO_APT:-0}" = 1 ] &&
        die "no clang++ with the libFuzzer runtime (apt-get install clang-14 libclang-rt-14-dev)"
    # Debian 12: clang-14 is the compiler, libclang-rt-14-dev holds libclang_rt.fuzzer.
    log "installing clang-14 libclang-rt-14-dev"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        clang-14 libclang-rt-14-dev >/dev/null
    CXX=$(find_clang) || die "clang-14 installed but cannot link -fsanitize=fuzzer"
}
log "compiler: $CXX ($("$CXX" --version | head -1))"

SOURCES=("$ROOT/fuzz/mscm-codec-fuzzer.cc" "$ROOT/model/messages/mscm-codec.cc"
    "$ROOT/model/messages/mscm-message.cc" "$ROOT/test/mscm-codec-checks.cc")
FLAGS=(-std=c++17 -g -O1 -Wall -Wextra -Werror -fno-omit-frame-pointer -fno-sanitize-recover=all)
mkdir -p "$OUT/corpus" "$OUT/seeds" "$OUT/artifacts"

log "building build/fuzz/mscm-codec-driver (address,undefined)"
"$CXX" "${FLAGS[@]}" -fsanitize=address,undefined -DMSCM_FUZZ_DRIVER "${SOURCES[@]}" \
    -o "$OUT/mscm-codec-driver"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

if [ "$MODE" = files ]; then
    exec "$OUT/mscm-codec-driver" "$@"
fi

log "selftest under AddressSanitizer + UBSan ($INPUTS seeded fuzz inputs)"
"$OUT/mscm-codec-driver" selftest "$INPUTS" || die "selftest failed"
[ "$MODE" = selftest ] && exit 0

log "building build/fuzz/mscm-codec-fuzzer (fuzzer,address,undefined)"
"$CXX" "${FLAGS[@]}" -fsanitize=fuzzer,address,undefined "${SOURCES[@]}" \
    -o "$OUT/mscm-codec-fuzzer"
"$OUT/mscm-codec-driver" seeds "$OUT/seeds" >/dev/null

log "replaying the seeds and the kept corpus"
"$OUT/mscm-codec-fuzzer" -runs=0 "$OUT/corpus" "$OUT/seeds" 2>"$OUT/replay.log" ||
    { tail -30 "$OUT/replay.log" >&2; die "a saved input fails (log: build/fuzz/replay.log)"; }

log "fuzzing for $SECONDS_TO_FUZZ s (seed $SEED; corpus build/fuzz/corpus)"
status=0
# One process (the machines are shared); inputs up to twice the largest MSCM.
"$OUT/mscm-codec-fuzzer" -max_total_time="$SECONDS_TO_FUZZ" -seed="$SEED" -max_len=1400 \
    -print_final_stats=1 -artifact_prefix="$OUT/artifacts/" "$OUT/corpus" "$OUT/seeds" \
    2>"$OUT/fuzz.log" || status=$?
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' \
    "$OUT/fuzz.log" >&2 || true
grep -E '^#[0-9]+ +DONE' "$OUT/fuzz.log" | tail -1 >&2 || true
if [ $status != 0 ]; then
    grep -E -A25 'ERROR|==[0-9]+==|runtime error|re-encodes' "$OUT/fuzz.log" | head -60 >&2
    die "the fuzzer failed (exit $status; log build/fuzz/fuzz.log; input in build/fuzz/artifacts/)"
fi
log "no crash, no non-canonical input"
