#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
#
# Checks the Wireshark dissector utils/wireshark/mscm.lua for real: installs Debian's tshark
# when missing, runs a short wave run of highway-intent with --pcap, decodes every frame the
# vehicles transmitted with `tshark -X lua_script:utils/wireshark/mscm.lua` and compares the
# decoded fields with the run's own database (messages sent and bytes per type, the sender of
# each pcap, trajectory sizes and spacing from IntentHorizon / IntentPointInterval); then
# decodes a crafted capture of malformed MSCMs (truncations, bad counts, bad values, trailing
# bytes, seeded random mutations) and checks the expert info and verdict of each.
#
# Usage: utils/check-dissector.sh [default|optimized|PROGRAM]
#   the highway-intent to run: a managed build's profile (default: default, i.e.
#   build/ns-3.37-default/build/contrib/intent-sharing/examples/ns3.37-highway-intent-default)
#   or the path of a highway-intent program.
# KEEP=1 keeps the work directory (captures, database, tshark output).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ARG=${1:-default}
log() { echo "[check-dissector] $*" >&2; }
die() {
    echo "[check-dissector] error: $*" >&2
    exit 1
}

case "$ARG" in
default | optimized)
    BIN="$ROOT/build/ns-3.37-$ARG/build/contrib/intent-sharing/examples/ns3.37-highway-intent-$ARG"
    ;;
*) BIN=$ARG ;;
esac
[ -x "$BIN" ] || die "no highway-intent program at $BIN (build first: ./ns3 build, or pass its path)"
LUA="$ROOT/utils/wireshark/mscm.lua"
[ -f "$LUA" ] || die "no dissector at $LUA"

# tshark and mergecap from Debian; wireshark-common asks whether non-root users may capture:
# answered (no) before the installation so that it runs unattended.
if ! command -v tshark >/dev/null; then
    [ "$(id -u)" = 0 ] || die "tshark missing and not root: apt-get install tshark first"
    log "installing tshark"
    echo "wireshark-common wireshark-common/install-setuid boolean false" | debconf-set-selections
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends tshark >/dev/null
fi
command -v python3 >/dev/null || die "python3 missing"
CXX=${CXX:-c++}
command -v "$CXX" >/dev/null || die "no C++ compiler ($CXX) for the codec's own verdicts"
command -v tshark >/dev/null || die "tshark still missing after the installation"
log "$(tshark --version 2>/dev/null | head -1)"
loaded=$(tshark -G protocols -X "lua_script:$LUA" 2>&1) || die "tshark -G protocols failed: $loaded"
grep -q "^MSCM (SAE J3186.*	mscm$" <<<"$loaded" ||
    die "the dissector does not load: $(grep -i lua <<<"$loaded" | head -3)"

WORK=$(mktemp -d /tmp/intent-sharing-dissector.XXXXXX)
cleanup() {
    if [ "${KEEP:-0}" = 1 ]; then
        log "kept $WORK"
    else
        rm -rf "$WORK"
    fi
}
trap cleanup EXIT
mkdir -p "$WORK/cap"

# The codec's own verdict on a byte string (MscmCodec::Deserialize), to compare with the
# dissector's on every crafted frame: plain C++, built in a second.
"$CXX" -std=c++17 -O1 -o "$WORK/mscm-verdict" "$ROOT/utils/wireshark/mscm-verdict.cc" \
    "$ROOT/model/messages/mscm-codec.cc" "$ROOT/model/messages/mscm-message.cc" ||
    die "could not build utils/wireshark/mscm-verdict.cc"

# A short wave run: 150 vehicles on 1 km, 2 s warm-up + 5 s (about 1800 frames sent).
log "running $(basename "$BIN") (wave, 1 km, 7 s) with --pcap"
(cd "$WORK" && "$BIN" --channel=wave --radio=highway --length=1000 --duration=5 --warmup=2 \
    --predictor=intent-v2x --pcap=cap/mscm --db=run.db --quiet >run.log 2>&1) ||
    die "highway-intent failed: $(tail -5 "$WORK/run.log")"

python3 - "$WORK" "$LUA" <<'PY'
import json
import math
import random
import sqlite3
import struct
import subprocess
import sys
from collections import Counter, defaultdict

work, lua = sys.argv[1], sys.argv[2]
ETHERTYPE = 0x88B5
SNAP = bytes([0xAA, 0xAA, 0x03, 0, 0, 0])
TYPES = ["intent", "request", "response", "confirmation", "hv-cancellation",
         "rv-cancellation-request", "emergency-reservation", "execution-status"]
failures = []


def fail(msg):
    failures.append(msg)
    print("[check-dissector] MISMATCH: " + msg, file=sys.stderr)


def die(msg):
    print("[check-dissector] error: " + msg, file=sys.stderr)
    sys.exit(1)


def read_pcap(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, _, _, _, _, _, linktype = struct.unpack_from("<IHHiIII", data, 0)
    if magic != 0xA1B2C3D4 or linktype != 127:
        die(f"{path}: not a little-endian radiotap pcap (magic {magic:#x}, linktype {linktype})")
    off, out = 24, []
    while off + 16 <= len(data):
        sec, usec, incl, orig = struct.unpack_from("<IIII", data, off)
        out.append((sec, usec, data[off + 16:off + 16 + incl]))
        off += 16 + incl
    return out


def write_pcap(path, records):
    with open(path, "wb") as f:
        f.write(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, 127))
        for sec, usec, frame in records:
            f.write(struct.pack("<IIII", sec, usec, len(frame), len(frame)))
            f.write(frame)


def split(frame):
    """(is_tx, transmitter MAC, MSCM payload or None) of a radiotap 802.11 frame.

    ns-3's WifiPhyHelper writes a transmitted frame (PcapSniffTxEvent) without the dBm
    antenna signal and noise fields (radiotap present bits 5 and 6), a received one
    (PcapSniffRxEvent) with them; the FCS (flags bit 0x10) ends every frame."""
    rt_len, present = struct.unpack_from("<HI", frame, 2)
    is_tx = not (present & (1 << 5))
    fcs = 0
    if present & (1 << 1):  # Flags, after TSFT (8 bytes, aligned) when present
        flags_off = 8 + (8 if present & 1 else 0)
        fcs = 4 if frame[flags_off] & 0x10 else 0
    wlan = frame[rt_len:len(frame) - fcs]
    if len(wlan) < 32 or (wlan[0] & 0x0C) != 0x08:  # data frames only
        return is_tx, None, None
    ta = wlan[10:16]
    if wlan[24:30] != SNAP or struct.unpack_from(">H", wlan, 30)[0] != ETHERTYPE:
        return is_tx, ta, None
    return is_tx, ta, wlan[32:]


def tshark(pcap, fields, extra=()):
    cmd = ["tshark", "-X", "lua_script:" + lua, "-r", pcap, "-T", "fields",
           "-E", "separator=\t", "-E", "occurrence=a", "-E", "aggregator=,"]
    cmd += list(extra)
    # A Lua error in the dissector is an expert info of its own ("Lua Error: ...").
    for f in list(fields) + ["_ws.expert.message"]:
        cmd += ["-e", f]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        die(f"tshark failed ({p.returncode}): {p.stderr.strip()}")
    if "Lua" in p.stderr or "Dissector bug" in p.stderr:
        die("tshark reports a dissector error: " + p.stderr.strip()[:300])
    rows = [dict(zip(list(fields) + ["_ws.expert.message"], line.split("\t")))
            for line in p.stdout.splitlines()]
    for i, r in enumerate(rows):
        if "Lua Error" in r.get("_ws.expert.message", ""):
            die(f"{pcap}, frame {i + 1}: {r['_ws.expert.message'][:300]}")
    return rows


def codec_verdicts(payloads):
    p = subprocess.run([f"{work}/mscm-verdict"], input="".join(b.hex() + "\n" for b in payloads),
                       capture_output=True, text=True)
    if p.returncode != 0:
        die(f"mscm-verdict failed: {p.stderr.strip()}")
    out = p.stdout.split()
    if len(out) != len(payloads):
        die(f"mscm-verdict gave {len(out)} verdicts for {len(payloads)} inputs")
    return out


def ints(s):
    return [int(x) for x in s.split(",")] if s else []


# --- The run's database --------------------------------------------------------------------
db = sqlite3.connect(f"{work}/run.db")
run_id, params = db.execute("SELECT run_id, parameters FROM runs").fetchone()
sent = Counter()
sent_bytes = Counter()
for t, n, b in db.execute("SELECT type, SUM(sent), SUM(bytes_sent) FROM messages "
                          "WHERE run_id = ? AND type != 'all' GROUP BY type", (run_id,)):
    sent[t], sent_bytes[t] = n, b
app = json.loads(params).get("ns3::MscmApplication", {})


def seconds(s):
    s = s.strip().lstrip("+")
    for unit, scale in (("min", 60.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9), ("s", 1.0)):
        if s.endswith(unit):
            return float(s[:-len(unit)]) * scale
    return float(s)


try:
    horizon, interval = seconds(app["IntentHorizon"]), seconds(app["IntentPointInterval"])
except KeyError:
    die("the run's parameters lack ns3::MscmApplication IntentHorizon / IntentPointInterval")
points = min(int(math.floor(horizon / interval + 1e-9)) + 1, 64)
step10ms = round(interval / 0.01)
print(f"[check-dissector] run {run_id}: sent {dict(sent)}; Intent trajectory "
      f"{horizon:g} s / {interval:g} s -> {points} points", file=sys.stderr)

# --- The frames each vehicle transmitted ---------------------------------------------------
import glob
import re

tx_records, origin, payloads = [], [], []
rx_mscm = {}
files = sorted(glob.glob(f"{work}/cap/mscm-*-0.pcap"),
               key=lambda p: int(re.search(r"mscm-(\d+)-0", p).group(1)))
if not files:
    die("the run wrote no pcap")
own_mac = {}
for path in files:
    node = int(re.search(r"mscm-(\d+)-0", path).group(1))
    rx_mscm[node] = 0
    for sec, usec, frame in read_pcap(path):
        is_tx, ta, payload = split(frame)
        if is_tx:
            if ta is not None:
                if own_mac.setdefault(node, ta) != ta:
                    die(f"vehicle {node}'s pcap has transmissions from two MACs")
            if payload is not None:
                tx_records.append((sec, usec, frame))
                origin.append(node)
                payloads.append(payload)
        elif payload is not None:
            rx_mscm[node] += 1
if len(set(own_mac.values())) != len(own_mac):
    die("two vehicles' pcaps transmit from the same MAC")
write_pcap(f"{work}/tx.pcap", tx_records)
if set(codec_verdicts(payloads)) != {"ok"}:
    die("the codec rejects frames the run transmitted")
print(f"[check-dissector] {len(files)} pcaps: {len(tx_records)} MSCM frames transmitted, "
      f"{sum(rx_mscm.values())} received", file=sys.stderr)

F = ["frame.number", "frame.time_epoch", "wlan.ta", "mscm.version", "mscm.type", "mscm.source",
     "mscm.error", "mscm.decoded_size", "mscm.timestamp.ms", "mscm.direction", "mscm.lane",
     "mscm.position.cm", "mscm.speed.raw", "mscm.vehicle_length.cm", "mscm.destinations.count",
     "mscm.destination", "mscm.maneuver.id", "mscm.maneuver.executant",
     "mscm.maneuver.affected", "mscm.response.accepted", "mscm.trajectory.count",
     "mscm.point.dt.raw", "mscm.point.ds.raw", "mscm.point.lane", "mscm.point.speed.raw",
     "_ws.expert", "mscm.timestamp", "mscm.position", "mscm.speed", "mscm.vehicle_length",
     "mscm.point.time", "mscm.point.position", "mscm.point.speed", "mscm.acceleration",
     "mscm.acceleration.raw", "mscm.maneuver.start_time", "mscm.maneuver.start_time.ms",
     "mscm.maneuver.end_time", "mscm.maneuver.end_time.ms", "mscm.maneuver.min_speed",
     "mscm.maneuver.min_speed.raw", "mscm.maneuver.max_speed", "mscm.maneuver.max_speed.raw"]
rows = tshark(f"{work}/tx.pcap", F)
if len(rows) != len(tx_records):
    die(f"tshark printed {len(rows)} rows for {len(tx_records)} frames")
decoded = Counter()
decoded_bytes = Counter()
by_vehicle = defaultdict(Counter)
for r, node, payload in zip(rows, origin, payloads):
    n = r["frame.number"]
    if r["mscm.type"] == "":
        fail(f"tx frame {n} (vehicle {node}): not dissected as MSCM")
        continue
    t = int(r["mscm.type"])
    name = TYPES[t] if t < len(TYPES) else f"type {t}"
    decoded[name] += 1
    by_vehicle[node][name] += 1
    decoded_bytes[name] += int(r["mscm.decoded_size"])
    where = f"tx frame {n} (vehicle {node}, {name})"
    if r["mscm.error"] != "ok" or r["_ws.expert"]:
        fail(f"{where}: verdict {r['mscm.error']!r}, expert {r['_ws.expert']!r}")
    if int(r["mscm.decoded_size"]) != len(payload):
        fail(f"{where}: decoded {r['mscm.decoded_size']} of the payload's {len(payload)} bytes")
    if int(r["mscm.source"]) != node:
        fail(f"{where}: sourceID {r['mscm.source']}, not the pcap's vehicle {node}")
    ts = int(r["mscm.timestamp.ms"]) / 1000
    age = float(r["frame.time_epoch"]) - ts
    if not (-1e-6 <= age < 0.5):
        fail(f"{where}: mSCMTimestamp {ts:.3f} s, sent at {float(r['frame.time_epoch']):.6f} s")
    if int(r["mscm.direction"]) > 1 or int(r["mscm.lane"]) > 2:
        fail(f"{where}: direction {r['mscm.direction']} lane {r['mscm.lane']} off the road")
    if not (0 < int(r["mscm.vehicle_length.cm"]) <= 2500):
        fail(f"{where}: vehicle length {r['mscm.vehicle_length.cm']} cm")
    if int(r["mscm.speed.raw"]) * 0.02 > 60:
        fail(f"{where}: speed {int(r['mscm.speed.raw']) * 0.02:.2f} m/s")
    si = [(r["mscm.timestamp"], int(r["mscm.timestamp.ms"]) * 0.001),
          (r["mscm.position"], int(r["mscm.position.cm"]) * 0.01),
          (r["mscm.speed"], int(r["mscm.speed.raw"]) * 0.02),
          (r["mscm.vehicle_length"], int(r["mscm.vehicle_length.cm"]) * 0.01),
          (r["mscm.acceleration"], int(r["mscm.acceleration.raw"]) * 0.01)]
    for field, unit in (("mscm.maneuver.start_time", 0.001), ("mscm.maneuver.end_time", 0.001),
                        ("mscm.maneuver.min_speed", 0.02), ("mscm.maneuver.max_speed", 0.02)):
        raw = r[field + (".ms" if unit == 0.001 else ".raw")]
        if raw or r[field]:
            si.append((r[field] or "nan", int(raw or 0) * unit))
    if any(abs(float(v) - want) > 1e-6 for v, want in si):
        fail(f"{where}: SI values {[v for v, _ in si]}, expected {[w for _, w in si]}")
    if name == "intent":
        dt, ds = ints(r["mscm.point.dt.raw"]), ints(r["mscm.point.ds.raw"])
        lanes, speeds = ints(r["mscm.point.lane"]), ints(r["mscm.point.speed.raw"])
        ts_ms, pos_cm = int(r["mscm.timestamp.ms"]), int(r["mscm.position.cm"])
        si = list(zip(r["mscm.point.time"].split(","), [(ts_ms + 10 * d) * 0.001 for d in dt]))
        si += zip(r["mscm.point.position"].split(","), [(pos_cm + d) * 0.01 for d in ds])
        si += zip(r["mscm.point.speed"].split(","), [v * 0.02 for v in speeds])
        if any(abs(float(v) - want) > 1e-6 for v, want in si):
            fail(f"{where}: trajectory SI values {si}")
        if int(r["mscm.trajectory.count"]) != points or len(dt) != points:
            fail(f"{where}: {r['mscm.trajectory.count']} points ({len(dt)} decoded), "
                 f"the codec wrote {points}")
        elif dt != [j * step10ms for j in range(points)]:
            fail(f"{where}: point time offsets {dt} [10 ms], not every {interval:g} s")
        elif ds[0] != 0 or speeds[0] != int(r["mscm.speed.raw"]) or lanes[0] != int(r["mscm.lane"]):
            fail(f"{where}: first point (ds {ds[0]} cm, lane {lanes[0]}, speed {speeds[0]}) "
                 "is not the sender's state")
        elif any(b < a for a, b in zip(ds, ds[1:])):
            fail(f"{where}: trajectory positions go backwards: {ds}")
    elif name in ("request", "response"):
        dst = ints(r["mscm.destination"])
        if int(r["mscm.destinations.count"] or 0) != 1 or len(dst) != 1:
            fail(f"{where}: destinations {r['mscm.destination']!r}, expected one")
        elif name == "request" and (int(r["mscm.maneuver.executant"]) != node
                                    or int(r["mscm.maneuver.affected"]) != dst[0]):
            fail(f"{where}: executant {r['mscm.maneuver.executant']} affected "
                 f"{r['mscm.maneuver.affected']}, expected {node} (HV) and {dst[0]} (RV)")
        elif name == "response" and (int(r["mscm.maneuver.affected"]) != node
                                     or int(r["mscm.maneuver.executant"]) != dst[0]):
            fail(f"{where}: executant {r['mscm.maneuver.executant']} affected "
                 f"{r['mscm.maneuver.affected']}, expected {dst[0]} (HV) and {node} (RV)")
        if name == "response" and r["mscm.response.accepted"] == "":
            fail(f"{where}: no responseFlag")
for t in TYPES:
    if decoded[t] != sent[t]:
        fail(f"{t}: {decoded[t]} frames transmitted in the pcaps, {sent[t]} sent in the database")
    if decoded_bytes[t] != sent_bytes[t]:
        fail(f"{t}: {decoded_bytes[t]} bytes decoded, {sent_bytes[t]} bytes_sent in the database")
for t in ("intent", "request", "response"):
    if decoded[t] == 0:
        fail(f"the run transmitted no {t}: the check needs a run that does")
silent = [v for v in rx_mscm if by_vehicle[v]["intent"] == 0]
if silent:
    fail(f"vehicles {silent[:10]} transmitted no Intent")
print(f"[check-dissector] transmitted and decoded: {dict(decoded)}", file=sys.stderr)

# Every received frame of one vehicle's capture decodes as well.
rows = tshark(files[0], ["mscm.type", "mscm.source", "mscm.error", "radiotap.dbm_antsignal"],
              ["-Y", "mscm && radiotap.dbm_antsignal"])
node0 = int(re.search(r"mscm-(\d+)-0", files[0]).group(1))
if len(rows) != rx_mscm[node0]:
    fail(f"vehicle {node0}: {len(rows)} received MSCM frames dissected, {rx_mscm[node0]} in its pcap")
bad = [r for r in rows if r["mscm.error"] != "ok" or int(r["mscm.source"]) == node0]
if bad:
    fail(f"vehicle {node0}: {len(bad)} received frames malformed or from itself: {bad[:3]}")

# --- Malformed frames ----------------------------------------------------------------------
intent = next(p for r, p in zip(tx_records, payloads) if p[1] == 0)
request = next(p for r, p in zip(tx_records, payloads) if p[1] == 1)


def frame(payload, ethertype=ETHERTYPE):
    radiotap = struct.pack("<BBHI", 0, 0, 8, 0)  # no fields: no FCS flag
    wlan = (struct.pack("<HH", 0x0008, 0) + b"\xff" * 6 + b"\x00\x00\x00\x00\x00\x07"
            + b"\xff" * 6 + b"\x00\x00")
    return radiotap + wlan + SNAP + struct.pack(">H", ethertype) + payload


def put(b, off, fmt, v):
    b = bytearray(b)
    struct.pack_into(fmt, b, off, v)
    return bytes(b)


n_pts = intent[24]
cases = [("valid intent", intent, "ok"), ("valid request", request, "ok")]
cases += [(f"intent cut to {k} bytes", intent[:k], "truncated") for k in range(1, len(intent))]
cases += [(f"request cut to {k} bytes", request[:k], "truncated") for k in range(1, len(request))]
cases += [
    ("intent + 1 trailing byte", intent + b"\x00", "trailing-bytes"),
    ("version 2", put(intent, 0, ">B", 2), "bad-version"),
    ("type 8", put(intent, 1, ">B", 8), "bad-type"),
    ("type 255", put(intent, 1, ">B", 255), "bad-type"),
    ("presence bit 9 (reserved)", put(intent, 2, ">H", 0x0300), "reserved-bits"),
    ("minSpeed flag without maneuver", put(intent, 2, ">H", 0x0104), "reserved-bits"),
    ("intent without trajectory bit", put(intent, 2, ">H", 0x0000), "missing-field"),
    ("request without maneuver bit", put(request, 2, ">H", 0x0001), "missing-field"),
    ("direction 2", put(intent, 12, ">B", 2), "bad-field"),
    ("speed 8191 (unavailable)", put(intent, 18, ">H", 8191), "bad-field"),
    ("speed 8192 (reserved bits)", put(intent, 18, ">H", 8192), "reserved-bits"),
    ("acceleration 2001 (unavailable)", put(intent, 20, ">h", 2001), "bad-field"),
    ("acceleration -2001", put(intent, 20, ">h", -2001), "bad-field"),
    ("length 4096 (reserved bits)", put(intent, 22, ">H", 4096), "reserved-bits"),
    ("point count 0", put(intent, 24, ">B", 0), "bad-field"),
    (f"point count {n_pts + 1} > payload", put(intent, 24, ">B", n_pts + 1), "truncated"),
    ("point count 200 > 64", put(intent, 24, ">B", 200), "too-many-points"),
    ("point speed 8191", put(intent, 25 + 6, ">H", 8191), "bad-field"),
    ("destination count 0", put(request, 24, ">B", 0), "bad-field"),
    ("destination count 33", put(request, 24, ">B", 33), "too-many-destinations"),
    ("destination count 5 > payload", put(request, 24, ">B", 5), "truncated"),
    ("request cut inside the maneuver", request[:40], "truncated"),
]
samples = list({p[1]: p for p in reversed(payloads)}.values())  # one of each type sent
def optional_offsets(b):
    """Offsets of the reasonCode and maneuverExecutionStatus bytes (None if absent)."""
    p, off = struct.unpack_from(">H", b, 2)[0], 24
    if p & 0x0001:
        off += 1 + 4 * b[off]
    if p & 0x0002:
        off += 21 + (2 if p & 0x0004 else 0) + (2 if p & 0x0008 else 0)
    reason = off if p & 0x0040 else None
    off += 1 if p & 0x0040 else 0
    return reason, (off if p & 0x0080 else None)


for b in samples:
    reason, status = optional_offsets(b)
    if reason is not None:
        cases.append((f"{TYPES[b[1]]} with reasonCode 8", put(b, reason, ">B", 8), "bad-field"))
    if status is not None:
        cases.append((f"{TYPES[b[1]]} with status 4", put(b, status, ">B", 4), "bad-field"))
if not any(optional_offsets(b)[0] is not None for b in samples):
    fail("no transmitted message carries a reasonCode: the check needs one")
# A point before the timestamp and behind the position: dt -5 (-50 ms), ds -300 cm.
backwards = put(put(intent, 25 + 8, ">h", -5), 25 + 8 + 2, ">I", (-300 & 0xFFFFFF) << 8 | intent[25 + 8 + 5])
cases.append(("intent with a point behind", backwards, "ok"))
# Seeded random mutations of those: bytes set, bits flipped (the presence word's often), cut
# or extended; the codec decides what they are.
rng = random.Random(16)
for k in range(2000):
    original = rng.choice(samples)
    b = bytearray(original)
    for _ in range(rng.randint(1, 3)):
        kind = rng.randrange(4)
        if kind == 0:
            b[rng.randrange(len(b))] = rng.randrange(256)
        elif kind == 1:
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
        elif kind == 2 and len(b) > 3:
            b[rng.choice([2, 3])] ^= 1 << rng.randrange(8)
        elif len(b) > 1:
            b = b[:rng.randrange(1, len(b))] if rng.random() < 0.7 else b + bytes([rng.randrange(256)])
    cases.append((f"random mutation {k} of a transmitted {TYPES[original[1]]}", bytes(b), None))
write_pcap(f"{work}/malformed.pcap", [(0, i, frame(p)) for i, (_, p, _) in enumerate(cases)])
rows = tshark(f"{work}/malformed.pcap", ["frame.number", "mscm.error", "_ws.expert.group",
                                           "_ws.expert.severity", "mscm.point.time",
                                           "mscm.point.position"])
if len(rows) != len(cases):
    die(f"tshark printed {len(rows)} rows for {len(cases)} crafted frames")
MALFORMED = str(0x07000000)  # PI_MALFORMED
ERROR = str(0x00800000)  # PI_ERROR
r = rows[[c[0] for c in cases].index("intent with a point behind")]
ts, x = struct.unpack_from(">I", intent, 4)[0] * 0.001, struct.unpack_from(">I", intent, 14)[0] * 0.01
got = (float(r["mscm.point.time"].split(",")[1]), float(r["mscm.point.position"].split(",")[1]))
if abs(got[0] - (ts - 0.05)) > 1e-6 or abs(got[1] - (x - 3.0)) > 1e-6:
    fail(f"a point 50 ms before the timestamp and 3 m behind: decoded at {got}, "
         f"expected ({ts - 0.05:.3f}, {x - 3.0:.2f})")
codec = codec_verdicts([p for _, p, _ in cases])
seen = Counter()
for (what, payload, want), r, truth in zip(cases, rows, codec):
    got = r["mscm.error"]
    seen[got] += 1
    if want is not None and truth != want:
        die(f"crafted '{what}': the codec says {truth!r}, the check expected {want!r}")
    want = truth  # the dissector's verdict is the codec's, first problem first
    groups, sev = r["_ws.expert.group"].split(","), r["_ws.expert.severity"].split(",")
    if got == "":
        fail(f"crafted '{what}': not dissected (no mscm.error)")
    elif want is not None and got != want:
        fail(f"crafted '{what}': verdict {got!r}, expected {want!r}")
    elif got == "ok" and r["_ws.expert.group"]:
        fail(f"crafted '{what}': accepted but with expert info {r['_ws.expert.group']}")
    elif got != "ok" and (MALFORMED not in groups or ERROR not in sev):
        fail(f"crafted '{what}': {got} without a Malformed/Error expert info "
             f"(groups {r['_ws.expert.group']!r}, severities {r['_ws.expert.severity']!r})")
print(f"[check-dissector] {len(cases)} crafted frames, verdicts as MscmCodec's: {dict(seen)}",
      file=sys.stderr)

# The EtherType preference moves the dissector.
moved = f"{work}/moved.pcap"
write_pcap(moved, [(0, 0, frame(intent, 0x88B6)), (0, 1, frame(intent))])
rows = tshark(moved, ["mscm.error"], ["-o", "mscm.ethertype:0x88b6"])
if [r["mscm.error"] for r in rows] != ["ok", ""]:
    fail(f"with -o mscm.ethertype:0x88b6: verdicts {[r['mscm.error'] for r in rows]}, "
         "expected the 0x88b6 frame decoded and the 0x88b5 one not")

if failures:
    print(f"[check-dissector] FAILED: {len(failures)} mismatches", file=sys.stderr)
    sys.exit(1)
print("[check-dissector] ok", file=sys.stderr)
PY
