-- SPDX-License-Identifier: GPL-2.0-only
-- Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
--
-- Wireshark dissector for the MSCM frames of the ns-3 module intent-sharing (SAE J3186
-- Maneuver Sharing and Coordination Messages in the byte layout of
-- model/messages/mscm-codec.cc; doc/intent-sharing.rst, "MSCM messages", has the table).
--
-- The frames are 802.11 data frames with an LLC/SNAP header whose EtherType is the
-- NetDeviceMscmTransport "Protocol" attribute (0x88b5 by default; the preference
-- mscm.ethertype changes it). Every field is shown in its unit (SI values, with the integer
-- as encoded and its unit below each). Whatever the codec's decoder would reject is flagged
-- as expert info (group Malformed) with the codec's reason, and the generated field
-- mscm.error holds the codec's name of the first problem met ("ok" when the decoder accepts
-- the message), in the decoder's order of checks.
--
-- Use:   tshark -X lua_script:utils/wireshark/mscm.lua -r mscm-0-0.pcap -Y mscm
--        tshark -X lua_script:utils/wireshark/mscm.lua -o mscm.ethertype:0x88b6 -r ...
-- Install for Wireshark: copy this file into the personal Lua plugin folder
--        mkdir -p ~/.local/lib/wireshark/plugins && cp utils/wireshark/mscm.lua "$_"
-- (Help > About Wireshark > Folders shows the folder of your version).

local VERSION = 1
local BASE_SIZE = 24
local MANEUVER_SIZE = 21
local POINT_SIZE = 8
local MAX_DESTINATIONS = 32
local MAX_POINTS = 64
local SPEED_MAX = 8190
local SPEED_UNAVAILABLE = 8191
local ACCELERATION_MAX = 2000
local LENGTH_MAX = 4095
local DIRECTION_MAX = 1
local DEFAULT_ETHERTYPE = 0x88b5

-- Presence word (MscmCodec::Presence).
local HAS_DESTINATIONS = 0x0001
local HAS_MANEUVER = 0x0002
local HAS_MIN_SPEED = 0x0004
local HAS_MAX_SPEED = 0x0008
local HAS_RESPONSE = 0x0010
local ACCEPTED = 0x0020
local HAS_REASON = 0x0040
local HAS_STATUS = 0x0080
local HAS_TRAJECTORY = 0x0100
local PRESENCE_MASK = 0x01ff

-- MscmMessage::Type, named as MscmMessage::TypeName (and the database's messages table).
local type_names = {
    [0] = "intent",
    [1] = "request",
    [2] = "response",
    [3] = "confirmation",
    [4] = "hv-cancellation",
    [5] = "rv-cancellation-request",
    [6] = "emergency-reservation",
    [7] = "execution-status",
}
local type_vs = {
    [0] = "intent (maneuverIntent)",
    [1] = "request (maneuverRequest)",
    [2] = "response (maneuverResponse)",
    [3] = "confirmation (maneuverReservation)",
    [4] = "hv-cancellation (hVManeuverCancellation)",
    [5] = "rv-cancellation-request (rVManeuverCancellationRequest)",
    [6] = "emergency-reservation (emergencyManeuverReservation)",
    [7] = "execution-status (maneuverExecutionStatus)",
}
local TYPE_COUNT = 8

-- MscmCodec::RequiredFields.
local required = {
    [0] = HAS_TRAJECTORY,
    [1] = HAS_DESTINATIONS + HAS_MANEUVER,
    [2] = HAS_DESTINATIONS + HAS_MANEUVER + HAS_RESPONSE,
    [3] = HAS_MANEUVER,
    [4] = HAS_MANEUVER,
    [5] = HAS_DESTINATIONS + HAS_MANEUVER,
    [6] = HAS_MANEUVER,
    [7] = HAS_MANEUVER + HAS_STATUS,
}
local presence_names = {
    [HAS_DESTINATIONS] = "destinations",
    [HAS_MANEUVER] = "maneuver",
    [HAS_RESPONSE] = "responseFlag",
    [HAS_STATUS] = "executionStatus",
    [HAS_TRAJECTORY] = "trajectory",
}

local reason_vs = {
    [0] = "unknown",
    [1] = "unableToConform",
    [2] = "unwanted",
    [3] = "unableToUnderstand",
    [4] = "erroneousBehaviorDetected",
    [5] = "misbehaviorAttackDetected",
    [6] = "rVManeuverCancellationRequestIssued",
    [7] = "sessionIDConflicted",
}
local REASON_COUNT = 8
local status_vs = {[0] = "started", [1] = "inProgress", [2] = "completed", [3] = "terminated"}
local STATUS_COUNT = 4
local direction_vs = {[0] = "direction 0", [1] = "direction 1"}

local mscm = Proto("mscm", "MSCM (SAE J3186 Maneuver Sharing and Coordination Message, intent-sharing layout)")

local F = {
    version = ProtoField.uint8("mscm.version", "Version", base.DEC),
    type = ProtoField.uint8("mscm.type", "mSCMType", base.DEC, type_vs),
    presence = ProtoField.uint16("mscm.presence", "Presence word", base.HEX),
    p_dest = ProtoField.bool("mscm.presence.destinations", "destinationIDs present", 16, nil, HAS_DESTINATIONS),
    p_man = ProtoField.bool("mscm.presence.maneuver", "maneuverID and sub-maneuver present", 16, nil, HAS_MANEUVER),
    p_min = ProtoField.bool("mscm.presence.min_speed", "minSpeed present", 16, nil, HAS_MIN_SPEED),
    p_max = ProtoField.bool("mscm.presence.max_speed", "maxSpeed present", 16, nil, HAS_MAX_SPEED),
    p_resp = ProtoField.bool("mscm.presence.response", "responseFlag present", 16, nil, HAS_RESPONSE),
    p_acc = ProtoField.bool("mscm.presence.accepted", "responseFlag value (accepted)", 16, nil, ACCEPTED),
    p_reason = ProtoField.bool("mscm.presence.reason", "reasonCode present", 16, nil, HAS_REASON),
    p_status = ProtoField.bool("mscm.presence.status", "maneuverExecutionStatus present", 16, nil, HAS_STATUS),
    p_traj = ProtoField.bool("mscm.presence.trajectory", "Planned trajectory present", 16, nil, HAS_TRAJECTORY),
    p_res = ProtoField.uint16("mscm.presence.reserved", "Reserved (zero)", base.HEX, nil, 0xfe00),
    timestamp = ProtoField.double("mscm.timestamp", "mSCMTimestamp [s]", "simulation clock [s]"),
    timestamp_ms = ProtoField.uint32("mscm.timestamp.ms", "mSCMTimestamp, as encoded [ms]", base.DEC),
    source = ProtoField.uint32("mscm.source", "sourceID (TemporaryID, the sending vehicle)", base.DEC),
    direction = ProtoField.uint8("mscm.direction", "Direction of travel", base.DEC, direction_vs),
    lane = ProtoField.uint8("mscm.lane", "Lane (within the direction, 0 rightmost)", base.DEC),
    position = ProtoField.double("mscm.position", "Position along the direction [m]", "front bumper [m]"),
    position_cm = ProtoField.uint32("mscm.position.cm", "Position, as encoded [cm]", base.DEC),
    speed = ProtoField.double("mscm.speed", "Speed [m/s]"),
    speed_raw = ProtoField.uint16("mscm.speed.raw", "Speed, as encoded [0.02 m/s]", base.DEC),
    accel = ProtoField.double("mscm.acceleration", "Longitudinal acceleration [m/s^2]"),
    accel_raw = ProtoField.int16("mscm.acceleration.raw", "Acceleration, as encoded [0.01 m/s^2]", base.DEC),
    vlength = ProtoField.double("mscm.vehicle_length", "Vehicle length [m]"),
    vlength_cm = ProtoField.uint16("mscm.vehicle_length.cm", "Vehicle length, as encoded [cm]", base.DEC),
    dest_count = ProtoField.uint8("mscm.destinations.count", "destinationIDs count", base.DEC),
    dest = ProtoField.uint32("mscm.destination", "destinationID (TemporaryID)", base.DEC),
    man_id = ProtoField.uint32("mscm.maneuver.id", "maneuverID", base.DEC),
    executant = ProtoField.uint32("mscm.maneuver.executant", "executantVehID (the HV)", base.DEC),
    affected = ProtoField.uint32("mscm.maneuver.affected", "Affected vehicle (the RV)", base.DEC),
    target_lane = ProtoField.uint8("mscm.maneuver.target_lane", "targetRoadResource: target lane (within the direction)", base.DEC),
    start_time = ProtoField.double("mscm.maneuver.start_time", "startTime [s]"),
    start_ms = ProtoField.uint32("mscm.maneuver.start_time.ms", "startTime, as encoded [ms]", base.DEC),
    end_time = ProtoField.double("mscm.maneuver.end_time", "endTime [s]"),
    end_ms = ProtoField.uint32("mscm.maneuver.end_time.ms", "endTime, as encoded [ms]", base.DEC),
    min_speed = ProtoField.double("mscm.maneuver.min_speed", "minSpeed [m/s]"),
    min_raw = ProtoField.uint16("mscm.maneuver.min_speed.raw", "minSpeed, as encoded [0.02 m/s]", base.DEC),
    max_speed = ProtoField.double("mscm.maneuver.max_speed", "maxSpeed [m/s]"),
    max_raw = ProtoField.uint16("mscm.maneuver.max_speed.raw", "maxSpeed, as encoded [0.02 m/s]", base.DEC),
    accepted = ProtoField.bool("mscm.response.accepted", "responseFlag (accepted)"),
    reason = ProtoField.uint8("mscm.reason", "reasonCode", base.DEC, reason_vs),
    status = ProtoField.uint8("mscm.status", "maneuverExecutionStatus", base.DEC, status_vs),
    point_count = ProtoField.uint8("mscm.trajectory.count", "Trajectory points", base.DEC),
    maneuver = ProtoField.none("mscm.maneuver", "Maneuver (maneuverID and sub-maneuver)"),
    trajectory = ProtoField.none("mscm.trajectory", "Planned trajectory"),
    point = ProtoField.none("mscm.point", "Trajectory point"),
    pt_index = ProtoField.uint8("mscm.point.index", "Index", base.DEC),
    pt_dt = ProtoField.double("mscm.point.dt", "Time offset from the timestamp [s]"),
    pt_dt_raw = ProtoField.int16("mscm.point.dt.raw", "Time offset, as encoded [10 ms]", base.DEC),
    pt_time = ProtoField.double("mscm.point.time", "Time (simulation clock) [s]"),
    pt_ds = ProtoField.double("mscm.point.ds", "Position offset from the position [m]"),
    pt_ds_raw = ProtoField.int24("mscm.point.ds.raw", "Position offset, as encoded [cm]", base.DEC),
    pt_pos = ProtoField.double("mscm.point.position", "Position along the direction [m]"),
    pt_lane = ProtoField.uint8("mscm.point.lane", "Lane (within the direction)", base.DEC),
    pt_speed = ProtoField.double("mscm.point.speed", "Speed [m/s]"),
    pt_speed_raw = ProtoField.uint16("mscm.point.speed.raw", "Speed, as encoded [0.02 m/s]", base.DEC),
    size = ProtoField.uint32("mscm.decoded_size", "Bytes decoded", base.DEC),
    error = ProtoField.string("mscm.error", "Decoder verdict (MscmCodec::ErrorName of the first problem)"),
    undecoded = ProtoField.bytes("mscm.undecoded", "Not decoded"),
}
mscm.fields = {}
for _, f in pairs(F) do
    table.insert(mscm.fields, f)
end

-- One expert field per MscmCodec::Error.
local E = {
    ["truncated"] = ProtoExpert.new("mscm.malformed.truncated", "MSCM truncated",
        expert.group.MALFORMED, expert.severity.ERROR),
    ["trailing-bytes"] = ProtoExpert.new("mscm.malformed.trailing_bytes", "MSCM trailing bytes",
        expert.group.MALFORMED, expert.severity.ERROR),
    ["bad-version"] = ProtoExpert.new("mscm.malformed.bad_version", "MSCM bad version",
        expert.group.MALFORMED, expert.severity.ERROR),
    ["bad-type"] = ProtoExpert.new("mscm.malformed.bad_type", "MSCM unknown mSCMType",
        expert.group.MALFORMED, expert.severity.ERROR),
    ["reserved-bits"] = ProtoExpert.new("mscm.malformed.reserved_bits", "MSCM reserved bits set",
        expert.group.MALFORMED, expert.severity.ERROR),
    ["bad-field"] = ProtoExpert.new("mscm.malformed.bad_field", "MSCM value out of range",
        expert.group.MALFORMED, expert.severity.ERROR),
    ["too-many-destinations"] = ProtoExpert.new("mscm.malformed.too_many_destinations",
        "MSCM too many destinations", expert.group.MALFORMED, expert.severity.ERROR),
    ["too-many-points"] = ProtoExpert.new("mscm.malformed.too_many_points",
        "MSCM too many trajectory points", expert.group.MALFORMED, expert.severity.ERROR),
    ["missing-field"] = ProtoExpert.new("mscm.malformed.missing_field",
        "MSCM field required by the type missing", expert.group.MALFORMED, expert.severity.ERROR),
}
mscm.experts = {}
for _, e in pairs(E) do
    table.insert(mscm.experts, e)
end

mscm.prefs.ethertype = Pref.string("EtherType", string.format("0x%04x", DEFAULT_ETHERTYPE),
    "EtherType of MSCM frames in their LLC/SNAP header (NetDeviceMscmTransport Protocol "
        .. "attribute), decimal or 0x-hexadecimal")

local ethertypes = DissectorTable.get("ethertype")
local registered = nil

local function register_ethertype()
    local value = tonumber(mscm.prefs.ethertype)
    if value == nil or value < 0 or value > 0xffff or value ~= math.floor(value) then
        report_failure("MSCM: the EtherType preference '" .. tostring(mscm.prefs.ethertype)
            .. "' is not a number in 0..0xffff; keeping "
            .. string.format("0x%04x", registered or DEFAULT_ETHERTYPE))
        value = registered or DEFAULT_ETHERTYPE
    end
    if registered ~= value then
        if registered ~= nil then
            ethertypes:remove(registered, mscm)
        end
        ethertypes:add(value, mscm)
        registered = value
    end
end

function mscm.prefs_changed()
    register_ethertype()
end

local function fmt_ms(ms)
    return string.format("%.3f s", ms / 1000)
end

function mscm.dissector(tvb, pinfo, root)
    local len = tvb:len()
    pinfo.cols.protocol = "MSCM"
    local tree = root:add(mscm, tvb(), "MSCM")
    local first = nil -- the first problem met, in the decoder's order
    local off = 0

    -- Flags a problem (expert info on item, or on the tree) and remembers the first.
    local function flag(code, item, text)
        first = first or code
        ;(item or tree):add_proto_expert_info(E[code], text)
    end
    -- True if n more bytes are there; otherwise flags the truncation.
    local function need(n, what)
        if off + n <= len then
            return true
        end
        local item = tree
        if off < len then
            item = tree:add(F.undecoded, tvb(off))
        end
        flag("truncated", item, string.format("truncated: %s needs %d bytes at offset %d, %d left",
            what, n, off, len - off))
        return false
    end
    local function rest()
        if off < len then
            tree:add(F.undecoded, tvb(off))
        end
    end
    local function speed(field, rawfield, label, r)
        local raw = r:uint()
        local item = tree:add(field, r, raw * 0.02)
        item:set_text(string.format("%s: %.2f m/s (%d x 0.02 m/s)", label, raw * 0.02, raw))
        item:add(rawfield, r)
        if raw > SPEED_UNAVAILABLE then
            flag("reserved-bits", item, string.format("%s %d: bits 13-15 reserved", label, raw))
        elseif raw == SPEED_UNAVAILABLE then
            flag("bad-field", item, label .. " 8191 (unavailable) refused")
        end
        return raw
    end
    local function finish(summary)
        tree:add(F.size, off):set_generated()
        local verdict = first or "ok"
        tree:add(F.error, verdict):set_generated()
        tree:append_text(", " .. summary)
        if first then
            tree:append_text(" [malformed: " .. verdict .. "]")
            pinfo.cols.info = summary .. " [malformed: " .. verdict .. "]"
        else
            pinfo.cols.info = summary
        end
        return len
    end

    -- Fixed part.
    if not need(1, "version") then
        return finish("empty")
    end
    local version = tvb(0, 1):uint()
    local vitem = tree:add(F.version, tvb(0, 1))
    off = 1
    if version ~= VERSION then
        flag("bad-version", vitem, string.format("version %d, not %d: layout unknown", version, VERSION))
        rest()
        off = len
        return finish("version " .. version)
    end
    if not need(1, "mSCMType") then
        return finish("truncated")
    end
    local mtype = tvb(1, 1):uint()
    local titem = tree:add(F.type, tvb(1, 1))
    local tname = type_names[mtype] or ("type " .. mtype)
    if mtype >= TYPE_COUNT then
        flag("bad-type", titem, string.format("mSCMType %d: unknown (0..7)", mtype))
    end
    off = 2
    if not need(2, "presence word") then
        return finish(tname)
    end
    local p = tvb(2, 2):uint()
    local pitem = tree:add(F.presence, tvb(2, 2))
    for _, f in ipairs({F.p_dest, F.p_man, F.p_min, F.p_max, F.p_resp, F.p_acc, F.p_reason,
        F.p_status, F.p_traj, F.p_res}) do
        pitem:add(f, tvb(2, 2))
    end
    off = 4
    local has_man = bit32.band(p, HAS_MANEUVER) ~= 0
    if bit32.band(p, bit32.bnot(PRESENCE_MASK)) ~= 0 then
        flag("reserved-bits", pitem, string.format("presence 0x%04x: reserved bits 9-15 set", p))
    elseif not has_man and bit32.band(p, HAS_MIN_SPEED + HAS_MAX_SPEED) ~= 0 then
        flag("reserved-bits", pitem, "minSpeed/maxSpeed flag without the maneuver")
    elseif bit32.band(p, HAS_RESPONSE) == 0 and bit32.band(p, ACCEPTED) ~= 0 then
        flag("reserved-bits", pitem, "accepted flag without the responseFlag")
    end
    local req = required[mtype]
    if req and bit32.band(p, req) ~= req then
        local missing = {}
        for bitv, name in pairs(presence_names) do
            if bit32.band(req, bitv) ~= 0 and bit32.band(p, bitv) == 0 then
                table.insert(missing, name)
            end
        end
        table.sort(missing)
        flag("missing-field", pitem, tname .. " without " .. table.concat(missing, ", "))
    end
    if not need(BASE_SIZE - 4, "the fixed part") then
        return finish(tname)
    end
    local ts_ms = tvb(4, 4):uint()
    local item = tree:add(F.timestamp, tvb(4, 4), ts_ms / 1000)
    item:set_text("mSCMTimestamp: " .. fmt_ms(ts_ms) .. " (" .. ts_ms .. " ms)")
    item:add(F.timestamp_ms, tvb(4, 4))
    local source = tvb(8, 4):uint()
    tree:add(F.source, tvb(8, 4))
    local direction = tvb(12, 1):uint()
    item = tree:add(F.direction, tvb(12, 1))
    if direction > DIRECTION_MAX then
        flag("bad-field", item, string.format("direction %d: 0 or 1", direction))
    end
    local lane = tvb(13, 1):uint()
    tree:add(F.lane, tvb(13, 1))
    local pos_cm = tvb(14, 4):uint()
    item = tree:add(F.position, tvb(14, 4), pos_cm / 100)
    item:set_text(string.format("Position: %.2f m (%d cm)", pos_cm / 100, pos_cm))
    item:add(F.position_cm, tvb(14, 4))
    local v_raw = speed(F.speed, F.speed_raw, "Speed", tvb(18, 2))
    local a_raw = tvb(20, 2):int()
    item = tree:add(F.accel, tvb(20, 2), a_raw / 100)
    item:set_text(string.format("Acceleration: %.2f m/s^2 (%d x 0.01 m/s^2)", a_raw / 100, a_raw))
    item:add(F.accel_raw, tvb(20, 2))
    if a_raw < -ACCELERATION_MAX or a_raw > ACCELERATION_MAX then
        flag("bad-field", item, string.format("acceleration %d: -2000..2000 (2001 unavailable)", a_raw))
    end
    local l_cm = tvb(22, 2):uint()
    item = tree:add(F.vlength, tvb(22, 2), l_cm / 100)
    item:set_text(string.format("Vehicle length: %.2f m (%d cm)", l_cm / 100, l_cm))
    item:add(F.vlength_cm, tvb(22, 2))
    if l_cm > LENGTH_MAX then
        flag("reserved-bits", item, string.format("length %d: bits 12-15 reserved", l_cm))
    end
    off = BASE_SIZE
    local summary = string.format("%s src %d t %s dir %d lane %d x %.2f m v %.2f m/s", tname,
        source, fmt_ms(ts_ms), direction, lane, pos_cm / 100, v_raw * 0.02)

    -- Optional parts, in the codec's order; a count that cannot be trusted ends the dissection.
    if bit32.band(p, HAS_DESTINATIONS) ~= 0 then
        if not need(1, "destination count") then
            return finish(summary)
        end
        local n = tvb(off, 1):uint()
        item = tree:add(F.dest_count, tvb(off, 1))
        off = off + 1
        if n == 0 then
            flag("bad-field", item, "destination count 0 (absence is the presence bit's job)")
            rest()
            return finish(summary)
        elseif n > MAX_DESTINATIONS then
            flag("too-many-destinations", item, string.format("%d destinations, at most %d", n, MAX_DESTINATIONS))
            rest()
            return finish(summary)
        end
        if not need(4 * n, n .. " destinations") then
            return finish(summary)
        end
        local ids = {}
        for i = 1, n do
            tree:add(F.dest, tvb(off, 4))
            table.insert(ids, tostring(tvb(off, 4):uint()))
            off = off + 4
        end
        summary = summary .. " dst " .. table.concat(ids, ",")
    end

    if has_man then
        local size = MANEUVER_SIZE + (bit32.band(p, HAS_MIN_SPEED) ~= 0 and 2 or 0)
            + (bit32.band(p, HAS_MAX_SPEED) ~= 0 and 2 or 0)
        if not need(size, "the maneuver") then
            return finish(summary)
        end
        local sub = tree:add(F.maneuver, tvb(off, size))
        local id = tvb(off, 4):uint()
        sub:add(F.man_id, tvb(off, 4))
        sub:add(F.executant, tvb(off + 4, 4))
        sub:add(F.affected, tvb(off + 8, 4))
        local target = tvb(off + 12, 1):uint()
        sub:add(F.target_lane, tvb(off + 12, 1))
        local s_ms = tvb(off + 13, 4):uint()
        item = sub:add(F.start_time, tvb(off + 13, 4), s_ms / 1000)
        item:set_text("startTime: " .. fmt_ms(s_ms) .. " (" .. s_ms .. " ms)")
        item:add(F.start_ms, tvb(off + 13, 4))
        local e_ms = tvb(off + 17, 4):uint()
        item = sub:add(F.end_time, tvb(off + 17, 4), e_ms / 1000)
        item:set_text("endTime: " .. fmt_ms(e_ms) .. " (" .. e_ms .. " ms)")
        item:add(F.end_ms, tvb(off + 17, 4))
        off = off + MANEUVER_SIZE
        local saved = tree
        tree = sub
        if bit32.band(p, HAS_MIN_SPEED) ~= 0 then
            speed(F.min_speed, F.min_raw, "minSpeed", tvb(off, 2))
            off = off + 2
        end
        if bit32.band(p, HAS_MAX_SPEED) ~= 0 then
            speed(F.max_speed, F.max_raw, "maxSpeed", tvb(off, 2))
            off = off + 2
        end
        tree = saved
        summary = summary .. string.format(" maneuver %d target lane %d", id, target)
    end

    if bit32.band(p, HAS_RESPONSE) ~= 0 then
        local acc = bit32.band(p, ACCEPTED) ~= 0
        tree:add(F.accepted, tvb(2, 2), acc):set_generated()
        summary = summary .. (acc and " accepted" or " refused")
    end

    if bit32.band(p, HAS_REASON) ~= 0 then
        if not need(1, "reasonCode") then
            return finish(summary)
        end
        local reason = tvb(off, 1):uint()
        item = tree:add(F.reason, tvb(off, 1))
        if reason >= REASON_COUNT then
            flag("bad-field", item, string.format("reasonCode %d: 0..7", reason))
        end
        summary = summary .. " reason " .. (reason_vs[reason] or tostring(reason))
        off = off + 1
    end

    if bit32.band(p, HAS_STATUS) ~= 0 then
        if not need(1, "maneuverExecutionStatus") then
            return finish(summary)
        end
        local status = tvb(off, 1):uint()
        item = tree:add(F.status, tvb(off, 1))
        if status >= STATUS_COUNT then
            flag("bad-field", item, string.format("maneuverExecutionStatus %d: 0..3", status))
        end
        summary = summary .. " status " .. (status_vs[status] or tostring(status))
        off = off + 1
    end

    if bit32.band(p, HAS_TRAJECTORY) ~= 0 then
        if not need(1, "trajectory point count") then
            return finish(summary)
        end
        local n = tvb(off, 1):uint()
        item = tree:add(F.point_count, tvb(off, 1))
        off = off + 1
        if n == 0 then
            flag("bad-field", item, "trajectory point count 0")
            rest()
            return finish(summary)
        elseif n > MAX_POINTS then
            flag("too-many-points", item, string.format("%d trajectory points, at most %d", n, MAX_POINTS))
            rest()
            return finish(summary)
        end
        local fit = math.min(n, math.floor((len - off) / POINT_SIZE))
        if fit < n then
            flag("truncated", item, string.format(
                "count %d needs %d bytes of points, %d left: %d complete points", n,
                n * POINT_SIZE, len - off, fit))
        end
        local traj = tree:add(F.trajectory, tvb(off, fit * POINT_SIZE))
        traj:append_text(": " .. n .. " points")
        for i = 1, fit do
            local r = tvb(off, POINT_SIZE)
            local dt = r(0, 2):int()
            local ds = r(2, 3):int()
            local plane = r(5, 1):uint()
            local pv = r(6, 2):uint()
            local pt = traj:add(F.point, r)
            pt:set_text(string.format("Point %d: t %s, x %.2f m, lane %d, v %.2f m/s", i - 1,
                fmt_ms(ts_ms + 10 * dt), (pos_cm + ds) / 100, plane, pv * 0.02))
            pt:add(F.pt_index, i - 1):set_generated()
            local it = pt:add(F.pt_dt, r(0, 2), dt / 100)
            it:set_text(string.format("Time offset: %.2f s (%d x 10 ms)", dt / 100, dt))
            it:add(F.pt_dt_raw, r(0, 2))
            pt:add(F.pt_time, r(0, 2), (ts_ms + 10 * dt) / 1000):set_generated()
            it = pt:add(F.pt_ds, r(2, 3), ds / 100)
            it:set_text(string.format("Position offset: %.2f m (%d cm)", ds / 100, ds))
            it:add(F.pt_ds_raw, r(2, 3))
            pt:add(F.pt_pos, r(2, 3), (pos_cm + ds) / 100):set_generated()
            pt:add(F.pt_lane, r(5, 1))
            local saved = tree
            tree = pt
            speed(F.pt_speed, F.pt_speed_raw, "Speed", r(6, 2))
            tree = saved
            off = off + POINT_SIZE
        end
        summary = summary .. ", " .. n .. " points"
        if fit < n then
            rest()
            off = len
            return finish(summary)
        end
    end

    if off < len then
        item = tree:add(F.undecoded, tvb(off))
        flag("trailing-bytes", item, string.format("%d bytes after the message's %d", len - off, off))
    end
    return finish(summary)
end

register_ethertype()
