/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-codec.h"

#include <algorithm>
#include <cmath>

namespace ns3
{

namespace
{

/**
 * \brief Rounds \p x * \p scale to the nearest integer in [lo, hi]; NaN gives \p nanCode.
 *
 * The clamp comes before the conversion so that no out-of-range double is ever cast.
 */
int64_t
Quantize(double x, double scale, int64_t lo, int64_t hi, int64_t nanCode)
{
    if (std::isnan(x))
    {
        return nanCode;
    }
    double y = x * scale;
    if (y <= static_cast<double>(lo))
    {
        return lo;
    }
    if (y >= static_cast<double>(hi))
    {
        return hi;
    }
    return std::clamp<int64_t>(std::llround(y), lo, hi);
}

/// Milliseconds of the simulation clock, [0, 2^32 - 1] (start and end times of a maneuver).
uint32_t
QuantizeTime(double t)
{
    return static_cast<uint32_t>(Quantize(t, 1.0 / MscmCodec::TIME_UNIT, 0, UINT32_MAX, 0));
}

/**
 * \brief A message's timestamp in milliseconds, rounded down: a receiver never sees a time
 * after the sending (rounding to nearest would put a message sent 0.6 ms after a millisecond
 * 0.4 ms into its future, and one that arrives within 0.4 ms would look stale).
 *
 * A time on the millisecond grid whose double is a hair below it (0.3 s is 0.29999...)
 * stays that millisecond: the floor allows 1e-6 unit (1 ns) above.
 * \param t the time [s]
 * \return milliseconds in [0, 2^32 - 1]; NaN gives 0
 */
uint32_t
FloorTime(double t)
{
    if (std::isnan(t))
    {
        return 0;
    }
    const double y = t * (1.0 / MscmCodec::TIME_UNIT);
    if (y <= 0.0)
    {
        return 0;
    }
    if (y >= static_cast<double>(UINT32_MAX))
    {
        return UINT32_MAX;
    }
    return static_cast<uint32_t>(std::floor(y + 1e-6));
}

uint16_t
QuantizeSpeed(double v)
{
    return static_cast<uint16_t>(Quantize(v,
                                          1.0 / MscmCodec::SPEED_UNIT,
                                          0,
                                          MscmCodec::SPEED_MAX,
                                          MscmCodec::SPEED_UNAVAILABLE));
}

/// Big-endian writer over a buffer the caller sized with GetSerializedSize.
class Writer
{
  public:
    explicit Writer(uint8_t* out)
        : m_p(out)
    {
    }

    void U8(uint8_t v)
    {
        *m_p++ = v;
    }

    void U16(uint16_t v)
    {
        U8(static_cast<uint8_t>(v >> 8));
        U8(static_cast<uint8_t>(v));
    }

    void U24(uint32_t v)
    {
        U8(static_cast<uint8_t>(v >> 16));
        U16(static_cast<uint16_t>(v));
    }

    void U32(uint32_t v)
    {
        U16(static_cast<uint16_t>(v >> 16));
        U16(static_cast<uint16_t>(v));
    }

  private:
    uint8_t* m_p;
};

/// Big-endian reader that checks every read against the end of the input.
class Reader
{
  public:
    Reader(const uint8_t* data, uint32_t size)
        : m_data(data),
          m_size(size)
    {
    }

    /// \param n bytes \return true if n more bytes are there
    bool Has(uint32_t n) const
    {
        return n <= m_size - m_pos;
    }

    uint32_t Position() const
    {
        return m_pos;
    }

    // The callers check Has() first; these never run past m_size.
    uint8_t U8()
    {
        return m_data[m_pos++];
    }

    uint16_t U16()
    {
        uint16_t hi = U8();
        return static_cast<uint16_t>((hi << 8) | U8());
    }

    uint32_t U24()
    {
        uint32_t hi = U8();
        return (hi << 16) | U16();
    }

    uint32_t U32()
    {
        uint32_t hi = U16();
        return (hi << 16) | U16();
    }

  private:
    const uint8_t* m_data;
    uint32_t m_size;
    uint32_t m_pos = 0;
};

uint16_t
PresenceOf(const MscmMessage& m)
{
    uint16_t p = 0;
    if (!m.destinations.empty())
    {
        p |= MscmCodec::HAS_DESTINATIONS;
    }
    if (m.hasManeuver)
    {
        p |= MscmCodec::HAS_MANEUVER;
        if (m.maneuver.hasMinSpeed)
        {
            p |= MscmCodec::HAS_MIN_SPEED;
        }
        if (m.maneuver.hasMaxSpeed)
        {
            p |= MscmCodec::HAS_MAX_SPEED;
        }
    }
    if (m.hasResponse)
    {
        p |= MscmCodec::HAS_RESPONSE;
        if (m.accepted)
        {
            p |= MscmCodec::ACCEPTED;
        }
    }
    if (m.hasReason)
    {
        p |= MscmCodec::HAS_REASON;
    }
    if (m.hasStatus)
    {
        p |= MscmCodec::HAS_STATUS;
    }
    if (!m.trajectory.empty())
    {
        p |= MscmCodec::HAS_TRAJECTORY;
    }
    return p;
}

uint32_t
DestinationCount(const MscmMessage& m)
{
    return static_cast<uint32_t>(
        std::min<size_t>(m.destinations.size(), MscmMessage::MAX_DESTINATIONS));
}

uint32_t
PointCount(const MscmMessage& m)
{
    return static_cast<uint32_t>(std::min<size_t>(m.trajectory.size(), MscmMessage::MAX_POINTS));
}

/// Decodes a J2735 Speed that must be available.
bool
DecodeSpeed(uint16_t raw, double& v, MscmCodec::Error& e)
{
    if (raw > MscmCodec::SPEED_UNAVAILABLE)
    {
        e = MscmCodec::RESERVED_BITS; // the three bits above the 13-bit Speed
        return false;
    }
    if (raw == MscmCodec::SPEED_UNAVAILABLE)
    {
        e = MscmCodec::BAD_FIELD;
        return false;
    }
    v = raw * MscmCodec::SPEED_UNIT;
    return true;
}

/// The body of DeserializePrefix; \return bytes consumed, 0 with \p e set on rejection.
uint32_t
Decode(const uint8_t* data, uint32_t size, MscmMessage& m, MscmCodec::Error& e)
{
    Reader r(data, size);
    e = MscmCodec::TRUNCATED;
    if (!r.Has(1))
    {
        return 0;
    }
    if (r.U8() != MscmCodec::VERSION)
    {
        e = MscmCodec::BAD_VERSION;
        return 0;
    }
    if (!r.Has(1))
    {
        return 0;
    }
    uint8_t type = r.U8();
    if (type >= MscmMessage::TYPE_COUNT)
    {
        e = MscmCodec::BAD_TYPE;
        return 0;
    }
    m.type = static_cast<MscmMessage::Type>(type);
    if (!r.Has(2))
    {
        return 0;
    }
    uint16_t p = r.U16();
    bool maneuver = p & MscmCodec::HAS_MANEUVER;
    if ((p & ~MscmCodec::PRESENCE_MASK) ||
        (!maneuver && (p & (MscmCodec::HAS_MIN_SPEED | MscmCodec::HAS_MAX_SPEED))) ||
        (!(p & MscmCodec::HAS_RESPONSE) && (p & MscmCodec::ACCEPTED)))
    {
        e = MscmCodec::RESERVED_BITS;
        return 0;
    }
    uint16_t required = MscmCodec::RequiredFields(m.type);
    if ((p & required) != required)
    {
        e = MscmCodec::MISSING_FIELD;
        return 0;
    }

    if (!r.Has(MscmCodec::BASE_SIZE - r.Position()))
    {
        return 0;
    }
    uint32_t timestampMs = r.U32();
    m.timestamp = timestampMs * MscmCodec::TIME_UNIT;
    m.source = r.U32();
    m.state.direction = r.U8();
    if (m.state.direction > MscmCodec::DIRECTION_MAX)
    {
        e = MscmCodec::BAD_FIELD;
        return 0;
    }
    m.state.lane = r.U8();
    uint32_t positionCm = r.U32();
    m.state.position = positionCm * MscmCodec::POSITION_UNIT;
    if (!DecodeSpeed(r.U16(), m.state.speed, e))
    {
        return 0;
    }
    auto acceleration = static_cast<int16_t>(r.U16());
    if (acceleration < -MscmCodec::ACCELERATION_MAX || acceleration > MscmCodec::ACCELERATION_MAX)
    {
        e = MscmCodec::BAD_FIELD; // beyond the range, or 2001 (unavailable)
        return 0;
    }
    m.state.acceleration = acceleration * MscmCodec::ACCELERATION_UNIT;
    uint16_t length = r.U16();
    if (length > MscmCodec::LENGTH_MAX)
    {
        e = MscmCodec::RESERVED_BITS; // the four bits above the 12-bit VehicleLength
        return 0;
    }
    m.state.length = length * MscmCodec::LENGTH_UNIT;

    if (p & MscmCodec::HAS_DESTINATIONS)
    {
        if (!r.Has(1))
        {
            return 0;
        }
        uint8_t n = r.U8();
        if (n == 0)
        {
            e = MscmCodec::BAD_FIELD; // SIZE(1..32): absence is the presence bit's job
            return 0;
        }
        if (n > MscmMessage::MAX_DESTINATIONS)
        {
            e = MscmCodec::TOO_MANY_DESTINATIONS;
            return 0;
        }
        if (!r.Has(n * MscmCodec::DESTINATION_SIZE))
        {
            return 0;
        }
        m.destinations.resize(n);
        for (uint32_t& d : m.destinations)
        {
            d = r.U32();
        }
    }

    if (maneuver)
    {
        uint32_t need = MscmCodec::MANEUVER_SIZE + (p & MscmCodec::HAS_MIN_SPEED ? 2 : 0) +
                        (p & MscmCodec::HAS_MAX_SPEED ? 2 : 0);
        if (!r.Has(need))
        {
            return 0;
        }
        m.hasManeuver = true;
        m.maneuverId = r.U32();
        m.maneuver.executant = r.U32();
        m.maneuver.affected = r.U32();
        m.maneuver.targetLane = r.U8();
        m.maneuver.startTime = r.U32() * MscmCodec::TIME_UNIT;
        m.maneuver.endTime = r.U32() * MscmCodec::TIME_UNIT;
        if (p & MscmCodec::HAS_MIN_SPEED)
        {
            m.maneuver.hasMinSpeed = true;
            if (!DecodeSpeed(r.U16(), m.maneuver.minSpeed, e))
            {
                return 0;
            }
        }
        if (p & MscmCodec::HAS_MAX_SPEED)
        {
            m.maneuver.hasMaxSpeed = true;
            if (!DecodeSpeed(r.U16(), m.maneuver.maxSpeed, e))
            {
                return 0;
            }
        }
    }

    if (p & MscmCodec::HAS_RESPONSE)
    {
        m.hasResponse = true;
        m.accepted = p & MscmCodec::ACCEPTED;
    }

    if (p & MscmCodec::HAS_REASON)
    {
        if (!r.Has(1))
        {
            return 0;
        }
        uint8_t reason = r.U8();
        if (reason >= MscmMessage::REASON_COUNT)
        {
            e = MscmCodec::BAD_FIELD;
            return 0;
        }
        m.hasReason = true;
        m.reason = static_cast<MscmMessage::ReasonCode>(reason);
    }

    if (p & MscmCodec::HAS_STATUS)
    {
        if (!r.Has(1))
        {
            return 0;
        }
        uint8_t status = r.U8();
        if (status >= MscmMessage::STATUS_COUNT)
        {
            e = MscmCodec::BAD_FIELD;
            return 0;
        }
        m.hasStatus = true;
        m.status = static_cast<MscmMessage::ExecutionStatus>(status);
    }

    if (p & MscmCodec::HAS_TRAJECTORY)
    {
        if (!r.Has(1))
        {
            return 0;
        }
        uint8_t n = r.U8();
        if (n == 0)
        {
            e = MscmCodec::BAD_FIELD;
            return 0;
        }
        if (n > MscmMessage::MAX_POINTS)
        {
            e = MscmCodec::TOO_MANY_POINTS;
            return 0;
        }
        if (!r.Has(n * MscmCodec::POINT_SIZE))
        {
            return 0;
        }
        m.trajectory.resize(n);
        for (MscmTrajectoryPoint& q : m.trajectory)
        {
            auto dt = static_cast<int16_t>(r.U16());
            uint32_t ds = r.U24();
            // int24 two's complement, sign-extended without shifting a negative value.
            int32_t offset =
                (ds & 0x800000) ? static_cast<int32_t>(ds) - (1 << 24) : static_cast<int32_t>(ds);
            // Integers first, so that re-encoding recovers them exactly.
            q.t = (static_cast<int64_t>(timestampMs) + 10 * static_cast<int64_t>(dt)) *
                  MscmCodec::TIME_UNIT;
            q.s = (static_cast<int64_t>(positionCm) + offset) * MscmCodec::POSITION_UNIT;
            q.lane = r.U8();
            if (!DecodeSpeed(r.U16(), q.v, e))
            {
                return 0;
            }
        }
    }
    e = MscmCodec::OK;
    return r.Position();
}

} // namespace

uint16_t
MscmCodec::RequiredFields(MscmMessage::Type type)
{
    switch (type)
    {
    case MscmMessage::INTENT:
        return HAS_TRAJECTORY;
    case MscmMessage::REQUEST:
    case MscmMessage::RV_CANCELLATION_REQUEST:
        return HAS_DESTINATIONS | HAS_MANEUVER;
    case MscmMessage::RESPONSE:
        return HAS_DESTINATIONS | HAS_MANEUVER | HAS_RESPONSE;
    case MscmMessage::RESERVATION:
    case MscmMessage::HV_CANCELLATION:
    case MscmMessage::EMERGENCY_RESERVATION:
        return HAS_MANEUVER;
    case MscmMessage::EXECUTION_STATUS:
        return HAS_MANEUVER | HAS_STATUS;
    case MscmMessage::TYPE_COUNT:
        break;
    }
    return 0;
}

uint32_t
MscmCodec::GetSerializedSize(const MscmMessage& m)
{
    uint32_t size = BASE_SIZE;
    if (!m.destinations.empty())
    {
        size += 1 + DESTINATION_SIZE * DestinationCount(m);
    }
    if (m.hasManeuver)
    {
        size += MANEUVER_SIZE + (m.maneuver.hasMinSpeed ? 2 : 0) + (m.maneuver.hasMaxSpeed ? 2 : 0);
    }
    size += m.hasReason ? 1 : 0;
    size += m.hasStatus ? 1 : 0;
    if (!m.trajectory.empty())
    {
        size += 1 + POINT_SIZE * PointCount(m);
    }
    return size;
}

void
MscmCodec::Serialize(const MscmMessage& m, uint8_t* out)
{
    Writer w(out);
    w.U8(VERSION);
    // An out-of-range type cannot be clamped meaningfully; it is written as is and rejected
    // by the receiver (BAD_TYPE), which the tests show.
    w.U8(static_cast<uint8_t>(m.type));
    w.U16(PresenceOf(m));
    uint32_t timestampMs = FloorTime(m.timestamp);
    w.U32(timestampMs);
    w.U32(m.source);
    w.U8(std::min(m.state.direction, DIRECTION_MAX));
    w.U8(m.state.lane);
    auto positionCm =
        static_cast<uint32_t>(Quantize(m.state.position, 1.0 / POSITION_UNIT, 0, UINT32_MAX, 0));
    w.U32(positionCm);
    w.U16(QuantizeSpeed(m.state.speed));
    w.U16(static_cast<uint16_t>(static_cast<int16_t>(Quantize(m.state.acceleration,
                                                              1.0 / ACCELERATION_UNIT,
                                                              -ACCELERATION_MAX,
                                                              ACCELERATION_MAX,
                                                              ACCELERATION_UNAVAILABLE))));
    w.U16(static_cast<uint16_t>(Quantize(m.state.length, 1.0 / LENGTH_UNIT, 0, LENGTH_MAX, 0)));

    if (!m.destinations.empty())
    {
        uint32_t n = DestinationCount(m);
        w.U8(static_cast<uint8_t>(n));
        for (uint32_t i = 0; i < n; ++i)
        {
            w.U32(m.destinations[i]);
        }
    }
    if (m.hasManeuver)
    {
        w.U32(m.maneuverId);
        w.U32(m.maneuver.executant);
        w.U32(m.maneuver.affected);
        w.U8(m.maneuver.targetLane);
        w.U32(QuantizeTime(m.maneuver.startTime));
        w.U32(QuantizeTime(m.maneuver.endTime));
        if (m.maneuver.hasMinSpeed)
        {
            w.U16(QuantizeSpeed(m.maneuver.minSpeed));
        }
        if (m.maneuver.hasMaxSpeed)
        {
            w.U16(QuantizeSpeed(m.maneuver.maxSpeed));
        }
    }
    if (m.hasReason)
    {
        w.U8(static_cast<uint8_t>(m.reason));
    }
    if (m.hasStatus)
    {
        w.U8(static_cast<uint8_t>(m.status));
    }
    if (!m.trajectory.empty())
    {
        uint32_t n = PointCount(m);
        w.U8(static_cast<uint8_t>(n));
        for (uint32_t i = 0; i < n; ++i)
        {
            const MscmTrajectoryPoint& q = m.trajectory[i];
            // Offsets from the quantized timestamp and position, so that the decoded point
            // is within one unit of the original whatever the quantization of the base.
            double dtUnits = (q.t / TIME_UNIT - timestampMs) * (TIME_UNIT / POINT_TIME_UNIT);
            w.U16(static_cast<uint16_t>(
                static_cast<int16_t>(Quantize(dtUnits, 1.0, INT16_MIN, INT16_MAX, 0))));
            double dsUnits = q.s / POSITION_UNIT - positionCm;
            auto ds = static_cast<int32_t>(
                Quantize(dsUnits, 1.0, -POSITION_OFFSET_MAX - 1, POSITION_OFFSET_MAX, 0));
            w.U24(static_cast<uint32_t>(ds) & 0xFFFFFF);
            w.U8(q.lane);
            w.U16(QuantizeSpeed(q.v));
        }
    }
}

std::vector<uint8_t>
MscmCodec::Encode(const MscmMessage& m)
{
    std::vector<uint8_t> bytes(GetSerializedSize(m));
    Serialize(m, bytes.data());
    return bytes;
}

uint32_t
MscmCodec::DeserializePrefix(const uint8_t* data, uint32_t size, MscmMessage& out, Error* why)
{
    out = MscmMessage();
    Error e = OK;
    uint32_t consumed = Decode(data, size, out, e);
    if (e != OK)
    {
        out = MscmMessage();
        consumed = 0;
    }
    if (why)
    {
        *why = e;
    }
    return consumed;
}

bool
MscmCodec::Deserialize(const uint8_t* data, uint32_t size, MscmMessage& out, Error* why)
{
    Error e = OK;
    uint32_t consumed = DeserializePrefix(data, size, out, &e);
    if (e == OK && consumed != size)
    {
        e = TRAILING_BYTES;
        out = MscmMessage();
    }
    if (why)
    {
        *why = e;
    }
    return e == OK;
}

bool
MscmCodec::IsEncodable(const MscmMessage& m, Error* why)
{
    std::vector<uint8_t> bytes = Encode(m);
    MscmMessage decoded;
    return Deserialize(bytes.data(), static_cast<uint32_t>(bytes.size()), decoded, why);
}

const char*
MscmCodec::ErrorName(Error e)
{
    switch (e)
    {
    case OK:
        return "ok";
    case TRUNCATED:
        return "truncated";
    case TRAILING_BYTES:
        return "trailing-bytes";
    case BAD_VERSION:
        return "bad-version";
    case BAD_TYPE:
        return "bad-type";
    case RESERVED_BITS:
        return "reserved-bits";
    case BAD_FIELD:
        return "bad-field";
    case TOO_MANY_DESTINATIONS:
        return "too-many-destinations";
    case TOO_MANY_POINTS:
        return "too-many-points";
    case MISSING_FIELD:
        return "missing-field";
    case ERROR_COUNT:
        break;
    }
    return "unknown";
}

} // namespace ns3
