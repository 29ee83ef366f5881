#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Checks that highway-intent (and radio-benchmark, for its radio options) refuses bad input with a message and exit status 1 (not an abort,
# not a silent default) before anything is simulated or written, leaving an existing database
# byte for byte unchanged.
#
# Usage: utils/check-bad-input.sh [default|optimized]   (a built tree: ./test.py first)
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PROFILE=${1:-default}
EXAMPLES="$ROOT/build/ns-3.37-$PROFILE/build/contrib/intent-sharing/examples"
BIN="$EXAMPLES/ns3.37-highway-intent-$PROFILE"
BENCH="$EXAMPLES/ns3.37-radio-benchmark-$PROFILE"
for b in "$BIN" "$BENCH"; do
    [ -x "$b" ] || { echo "check-bad-input: no $b (build first)" >&2; exit 1; }
done
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"

# A database with one complete run, to be left alone.
"$BIN" --length=1000 --duration=2 --warmup=0 --quiet >/dev/null
before=$(sha256sum outcomes.db)
echo "not a database" >notes.db
# A profile with a malformed second line (two options on one line).
printf -- '--dPred=450\n--dPred=450 --density=15\n' >malformed.profile

bad=0
while IFS='|' read -r args expect; do
    [ -n "$args" ] || continue
    # shellcheck disable=SC2086
    if out=$("$BIN" --length=1000 --duration=2 --warmup=0 $args 2>&1 >/dev/null); then
        rc=0
    else
        rc=$?
    fi
    if [ "$rc" != 1 ] || ! grep -q -- "$expect" <<<"$out"; then
        echo "check-bad-input: $args: exit $rc, message: $(head -1 <<<"$out")" >&2
        bad=1
    fi
done <<'EOF'
--density=25x|--density=25x: not a number
--duration=inf|not a number
--warmup=-1|--warmup must be >= 0
--truckShare=0.9|--truckShare=0.9 does not fit
--dPred=2000|--dPred must be within (0, 1000)
--scenario=somewhere|unknown --scenario
--channel=radio|unknown --channel=radio
--pcap=trace|needs --channel=wave
--radio=yans --channel=wave|unknown --radio=yans
--radio=stock|only the 802.11p channel has a radio
--floor=-95|needs --channel=wave
--floor=-95 --channel=wave --radio=stock|has no interference floor
--radio=abstract|only the 802.11p channel has a radio
--floor=-95 --channel=wave --radio=abstract|the link abstraction has no interference floor
--pcap=trace --channel=wave --radio=abstract|the link abstraction writes no capture
--floor=-20 --channel=wave|--floor must be -1000 (none) or within
--rxSensitivity=-200 --channel=wave|--rxSensitivity must be within
--propagation=okumura --channel=wave|unknown --propagation=okumura
--propagation=winner-b1|needs --channel=wave
--shadowing=3|needs --channel=wave
--shadowing=-1 --channel=wave|--shadowing must be within \[0, 20\] dB
--shadowing=25 --channel=wave|--shadowing must be within \[0, 20\] dB
--shadowing=3dB --channel=wave|--shadowing=3dB: not a number
--shadowingDistance=25 --channel=wave|needs --shadowing > 0
--shadowingDistance=-5 --shadowing=3 --channel=wave|--shadowingDistance must be within
--txPower=23dBm --channel=wave|--txPower=23dBm: not a number
--dataRate=5 --channel=wave|--dataRate=5: not an 802.11p rate on 10 MHz
--dataRate=12|needs --channel=wave
--dataRate=12Mbps --channel=wave|--dataRate=12Mbps: not a number
--penetration=1.5|--penetration=1.5: the equipped share must be within \[0, 1\]
--penetration=-0.1|--penetration=-0.1: the equipped share must be within \[0, 1\]
--penetration=half|--penetration=half: not a number
--truckPenetration=2|--truckPenetration=2: the equipped share must be within \[0, 1\]
--intentPolicy=burst|unknown --intentPolicy=burst (use tracking or periodic)
--intentRate=5|--intentRate=5: the rate of the periodic policy (needs --intentPolicy=periodic)
--intentPolicy=periodic --intentRate=0|--intentRate=0: must be above 0 Hz
--intentPolicy=periodic --intentRate=20|--intentRate=20: above the traffic.s step rate (10 Hz)
--quiet=maybe|--quiet=maybe
--channelMetrics=maybe --channel=wave|--channelMetrics=maybe: use true or false
--RngRun=3x|--RngRun=3x: not a non-negative integer
--ns3::HighwayTraffic::CarTimeGap=1.2x|CarTimeGap=1.2x: not a number
--ns3::CoordinationController::Horizon=1s|must be at least ns3::CoordinationController::TriggerWindow
--ns3::CoordinationController::Horizon=1sx|not a time
--ns3::CoordinationController::Predictor=oracle|not one of baseline|baseline-ca|intent
--density=200|does not fit
--db=/nonexistent-directory/x.db|does not exist
--db=notes.db|not a database
--pcap=/nonexistent-directory/x --channel=wave|--pcap=/nonexistent-directory/x: directory /nonexistent-directory does not exist
--length=1e9|memory
--ns3::HighwayTraffic::CarTimeGap=-1|--ns3::HighwayTraffic::CarTimeGap=-1: out of range
--ns3::MscmApplication::RequestInterval=50ms|shorter than the traffic step
--ns3::CoordinationController::CheckInterval=150ms|whole multiple of the traffic step
--profile=no-such-profile|no-such-profile.profile: no such profile
--profile=/nonexistent-directory/x.profile|/nonexistent-directory/x.profile: no such profile
--profile=malformed.profile|malformed.profile:2: .--dPred=450 --density=15. is not one option
--profile=|--profile needs a name
--profile=malformed.profile --profile=study-text|--profile given twice
EOF
# radio-benchmark writes no database: exit status 1 and the message, before it simulates.
while IFS='|' read -r args expect; do
    [ -n "$args" ] || continue
    # shellcheck disable=SC2086
    if out=$("$BENCH" --length=1000 --seconds=1 --channel=highway $args 2>&1 >/dev/null); then
        rc=0
    else
        rc=$?
    fi
    if [ "$rc" != 1 ] || ! grep -q -- "$expect" <<<"$out"; then
        echo "check-bad-input: radio-benchmark $args: exit $rc, message: $(head -1 <<<"$out")" >&2
        bad=1
    fi
done <<'EOF'
--propagation=free-space|unknown --propagation=free-space
--shadowing=-2|--shadowing must be within \[0, 20\] dB
--shadowing=21|--shadowing must be within \[0, 20\] dB
--shadowingDistance=30|needs --shadowing > 0
--shadowing=3 --shadowingDistance=-1|--shadowingDistance must be within
EOF
[ "$(sha256sum outcomes.db)" = "$before" ] || { echo "check-bad-input: outcomes.db changed" >&2; bad=1; }
[ "$(cat notes.db)" = "not a database" ] || { echo "check-bad-input: notes.db changed" >&2; bad=1; }
[ $bad = 0 ] || exit 1
echo "check-bad-input: every bad input refused with exit 1, databases unchanged"
