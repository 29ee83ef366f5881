/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-codec-checks.h"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace ns3
{

namespace
{

/// Collects failures with a readable message.
class Collector
{
  public:
    explicit Collector(MscmCodecChecks::Failures& f)
        : m_f(f)
    {
    }

    /// Records \p what unless \p ok.
    void Expect(bool ok, const std::string& what)
    {
        if (!ok)
        {
            Add(what);
        }
    }

    /// Records a mismatch of a decoder verdict.
    void ExpectError(MscmCodec::Error got, MscmCodec::Error want, const std::string& what)
    {
        if (got != want)
        {
            Add(what + ": got " + MscmCodec::ErrorName(got) + ", want " +
                MscmCodec::ErrorName(want));
        }
    }

    /// Records \p what unless |got - want| <= tol.
    void Near(double got, double want, double tol, const std::string& what)
    {
        if (!(std::fabs(got - want) <= tol))
        {
            std::ostringstream os;
            os << what << ": got " << got << ", want " << want << " +- " << tol;
            Add(os.str());
        }
    }

  private:
    /// Keeps the first failures only: a broken codec fails thousands of fuzz inputs.
    void Add(const std::string& what)
    {
        if (m_f.size() < 20)
        {
            m_f.push_back(what);
        }
    }

    MscmCodecChecks::Failures& m_f;
};

/// Decodes \p bytes, \return the verdict.
MscmCodec::Error
Verdict(const std::vector<uint8_t>& bytes)
{
    MscmMessage m;
    MscmCodec::Error e = MscmCodec::OK;
    MscmCodec::Deserialize(bytes.data(), static_cast<uint32_t>(bytes.size()), m, &e);
    return e;
}

std::string
Name(MscmMessage::Type t)
{
    return MscmMessage::TypeName(t);
}

/// Every sample the checks use, each type once plus the refusal and the largest message.
std::vector<MscmMessage>
AllSamples()
{
    std::vector<MscmMessage> all;
    for (uint8_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
    {
        all.push_back(MscmCodecChecks::Sample(static_cast<MscmMessage::Type>(t)));
    }
    all.push_back(MscmCodecChecks::SampleRefusal());
    all.push_back(MscmCodecChecks::Largest());
    return all;
}

// Byte offsets of the fixed part (the manual's layout table).
constexpr uint32_t OFFSET_VERSION = 0;
constexpr uint32_t OFFSET_TYPE = 1;
constexpr uint32_t OFFSET_PRESENCE = 2;
constexpr uint32_t OFFSET_DIRECTION = 12;
constexpr uint32_t OFFSET_SPEED = 18;
constexpr uint32_t OFFSET_ACCELERATION = 20;
constexpr uint32_t OFFSET_LENGTH = 22;
constexpr uint32_t OFFSET_OPTIONAL = 24;

void
Put16(std::vector<uint8_t>& b, uint32_t at, uint16_t v)
{
    b[at] = static_cast<uint8_t>(v >> 8);
    b[at + 1] = static_cast<uint8_t>(v);
}

/// Compares the fields of a decoded message with the original, within quantization.
void
CompareWithin(Collector& c, const MscmMessage& got, const MscmMessage& want, const std::string& n)
{
    const double time = MscmCodec::TIME_UNIT / 2 + 1e-9;
    const double pointTime = MscmCodec::POINT_TIME_UNIT / 2 + 1e-9;
    const double position = MscmCodec::POSITION_UNIT / 2 + 1e-9;
    const double speed = MscmCodec::SPEED_UNIT / 2 + 1e-9;
    const double acceleration = MscmCodec::ACCELERATION_UNIT / 2 + 1e-9;
    c.Expect(got.type == want.type, n + ": type");
    c.Expect(got.source == want.source, n + ": source");
    // Rounded down: at or before the sending, within one unit.
    c.Expect(got.timestamp <= want.timestamp + 1e-9 &&
                 got.timestamp > want.timestamp - MscmCodec::TIME_UNIT - 1e-9,
             n + ": timestamp");
    c.Expect(got.state.direction == want.state.direction, n + ": direction");
    c.Expect(got.state.lane == want.state.lane, n + ": lane");
    c.Near(got.state.position, want.state.position, position, n + ": position");
    c.Near(got.state.speed, want.state.speed, speed, n + ": speed");
    c.Near(got.state.acceleration, want.state.acceleration, acceleration, n + ": acceleration");
    c.Near(got.state.length, want.state.length, position, n + ": length");
    c.Expect(got.destinations == want.destinations, n + ": destinations");
    c.Expect(got.hasManeuver == want.hasManeuver, n + ": hasManeuver");
    if (got.hasManeuver && want.hasManeuver)
    {
        const MscmSubManeuver& g = got.maneuver;
        const MscmSubManeuver& w = want.maneuver;
        c.Expect(got.maneuverId == want.maneuverId, n + ": maneuverId");
        c.Expect(g.executant == w.executant, n + ": executant");
        c.Expect(g.affected == w.affected, n + ": affected");
        c.Expect(g.targetLane == w.targetLane, n + ": targetLane");
        c.Near(g.startTime, w.startTime, time, n + ": startTime");
        c.Near(g.endTime, w.endTime, time, n + ": endTime");
        c.Expect(g.hasMinSpeed == w.hasMinSpeed, n + ": hasMinSpeed");
        c.Expect(g.hasMaxSpeed == w.hasMaxSpeed, n + ": hasMaxSpeed");
        if (g.hasMinSpeed && w.hasMinSpeed)
        {
            c.Near(g.minSpeed, w.minSpeed, speed, n + ": minSpeed");
        }
        if (g.hasMaxSpeed && w.hasMaxSpeed)
        {
            c.Near(g.maxSpeed, w.maxSpeed, speed, n + ": maxSpeed");
        }
    }
    c.Expect(got.hasResponse == want.hasResponse, n + ": hasResponse");
    c.Expect(!want.hasResponse || got.accepted == want.accepted, n + ": accepted");
    c.Expect(got.hasReason == want.hasReason, n + ": hasReason");
    c.Expect(!want.hasReason || got.reason == want.reason, n + ": reason");
    c.Expect(got.hasStatus == want.hasStatus, n + ": hasStatus");
    c.Expect(!want.hasStatus || got.status == want.status, n + ": status");
    c.Expect(got.trajectory.size() == want.trajectory.size(), n + ": trajectory size");
    for (size_t k = 0; k < got.trajectory.size() && k < want.trajectory.size(); ++k)
    {
        const MscmTrajectoryPoint& g = got.trajectory[k];
        const MscmTrajectoryPoint& w = want.trajectory[k];
        std::string p = n + ": point " + std::to_string(k);
        c.Near(g.t, w.t, pointTime, p + " t");
        c.Near(g.s, w.s, position, p + " s");
        c.Expect(g.lane == w.lane, p + " lane");
        c.Near(g.v, w.v, speed, p + " v");
    }
}

/// Raw 32-bit draws of the standard's mt19937: identical on every platform and library
/// (the std distributions are not).
class Draw
{
  public:
    explicit Draw(uint32_t seed)
        : m_rng(seed)
    {
    }

    /// \return an integer in [0, n)
    uint32_t Below(uint32_t n)
    {
        return static_cast<uint32_t>(m_rng() % n);
    }

    /// \return a double in [lo, hi)
    double Real(double lo, double hi)
    {
        return lo + (hi - lo) * (m_rng() / 4294967296.0);
    }

    uint8_t Byte()
    {
        return static_cast<uint8_t>(m_rng());
    }

    uint32_t Word()
    {
        return static_cast<uint32_t>(m_rng());
    }

  private:
    std::mt19937 m_rng;
};

/// A message with random fields, some beyond their ranges, any set of optional fields.
MscmMessage
RandomMessage(Draw& d)
{
    MscmMessage m;
    m.type = static_cast<MscmMessage::Type>(d.Below(MscmMessage::TYPE_COUNT));
    m.timestamp = d.Real(-10.0, 5e6);
    m.source = d.Word();
    m.state.direction = static_cast<uint8_t>(d.Below(3));
    m.state.lane = d.Byte();
    m.state.position = d.Real(-100.0, 2e5);
    m.state.speed = d.Real(-5.0, 200.0);
    m.state.acceleration = d.Real(-25.0, 25.0);
    m.state.length = d.Real(-1.0, 45.0);
    uint32_t nd = d.Below(4) == 0 ? d.Below(40) : d.Below(3);
    for (uint32_t i = 0; i < nd; ++i)
    {
        m.destinations.push_back(d.Word());
    }
    m.hasManeuver = d.Below(2);
    m.maneuverId = d.Word();
    m.maneuver.executant = d.Word();
    m.maneuver.affected = d.Word();
    m.maneuver.targetLane = d.Byte();
    m.maneuver.startTime = d.Real(-10.0, 5e6);
    m.maneuver.endTime = d.Real(-10.0, 5e6);
    m.maneuver.hasMinSpeed = d.Below(2);
    m.maneuver.minSpeed = d.Real(-5.0, 200.0);
    m.maneuver.hasMaxSpeed = d.Below(2);
    m.maneuver.maxSpeed = d.Real(-5.0, 200.0);
    m.hasResponse = d.Below(2);
    m.accepted = d.Below(2);
    m.hasReason = d.Below(2);
    m.reason = static_cast<MscmMessage::ReasonCode>(d.Below(MscmMessage::REASON_COUNT));
    m.hasStatus = d.Below(2);
    m.status = static_cast<MscmMessage::ExecutionStatus>(d.Below(MscmMessage::STATUS_COUNT));
    uint32_t np = d.Below(4) == 0 ? d.Below(80) : d.Below(12);
    double t = m.timestamp + d.Real(-1.0, 1.0);
    double s = m.state.position + d.Real(-50.0, 50.0);
    for (uint32_t k = 0; k < np; ++k)
    {
        t += d.Real(0.0, 2.0);
        s += d.Real(0.0, 80.0);
        m.trajectory.push_back({t, s, static_cast<uint8_t>(d.Below(6)), d.Real(-1.0, 170.0)});
    }
    return m;
}

} // namespace

MscmMessage
MscmCodecChecks::Sample(MscmMessage::Type type)
{
    const uint32_t hv = 17;
    const uint32_t rv = 42;
    MscmMessage m;
    m.type = type;
    m.timestamp = 123.4567;
    m.source = hv;
    m.state.direction = 1;
    m.state.lane = 1;
    m.state.position = 4987.654;
    m.state.speed = 33.337;
    m.state.acceleration = -0.424;
    m.state.length = 4.5;
    m.maneuverId = 0x0A0B0C0D;
    m.maneuver.executant = hv;
    m.maneuver.affected = rv;
    m.maneuver.targetLane = 2;
    m.maneuver.startTime = 125.8;
    m.maneuver.endTime = 131.25;
    switch (type)
    {
    case MscmMessage::INTENT:
        // 5 s at 0.5 s, crossing the seam of a 5 km road (positions are not wrapped) and
        // changing lane after 2 s.
        for (uint32_t k = 0; k <= 10; ++k)
        {
            double dt = 0.5 * k;
            m.trajectory.push_back({m.timestamp + dt,
                                    m.state.position + 33.337 * dt - 0.1 * dt * dt,
                                    static_cast<uint8_t>(k < 4 ? 1 : 2),
                                    33.337 - 0.2 * dt});
        }
        break;
    case MscmMessage::REQUEST:
        m.destinations = {rv};
        m.hasManeuver = true;
        m.maneuver.hasMinSpeed = true;
        m.maneuver.minSpeed = 27.5;
        m.maneuver.hasMaxSpeed = true;
        m.maneuver.maxSpeed = 31.03;
        break;
    case MscmMessage::RESPONSE:
        m.source = rv;
        m.destinations = {hv};
        m.hasManeuver = true;
        m.hasResponse = true;
        m.accepted = true;
        break;
    case MscmMessage::RESERVATION:
        m.destinations = {rv};
        m.hasManeuver = true;
        break;
    case MscmMessage::HV_CANCELLATION:
        m.destinations = {rv};
        m.hasManeuver = true;
        m.hasReason = true;
        m.reason = MscmMessage::UNABLE_TO_CONFORM;
        break;
    case MscmMessage::RV_CANCELLATION_REQUEST:
        m.source = rv;
        m.destinations = {hv};
        m.hasManeuver = true;
        m.hasReason = true;
        m.reason = MscmMessage::UNWANTED;
        break;
    case MscmMessage::EMERGENCY_RESERVATION:
        m.destinations = {rv, rv + 1};
        m.hasManeuver = true;
        m.maneuver.hasMinSpeed = true;
        m.maneuver.minSpeed = 0.0;
        m.maneuver.hasMaxSpeed = true;
        m.maneuver.maxSpeed = 25.0;
        break;
    case MscmMessage::EXECUTION_STATUS:
        m.destinations = {rv};
        m.hasManeuver = true;
        m.hasStatus = true;
        m.status = MscmMessage::IN_PROGRESS;
        break;
    case MscmMessage::TYPE_COUNT:
        break;
    }
    return m;
}

MscmMessage
MscmCodecChecks::SampleRefusal()
{
    MscmMessage m = Sample(MscmMessage::RESPONSE);
    m.accepted = false;
    m.hasReason = true;
    m.reason = MscmMessage::UNABLE_TO_CONFORM;
    return m;
}

MscmMessage
MscmCodecChecks::Largest()
{
    MscmMessage m = Sample(MscmMessage::REQUEST);
    m.destinations.clear();
    for (uint32_t i = 0; i < MscmMessage::MAX_DESTINATIONS; ++i)
    {
        m.destinations.push_back(1000 + i);
    }
    m.hasResponse = true;
    m.accepted = true;
    m.hasReason = true;
    m.reason = MscmMessage::SESSION_ID_CONFLICTED;
    m.hasStatus = true;
    m.status = MscmMessage::TERMINATED;
    for (uint32_t k = 0; k < MscmMessage::MAX_POINTS; ++k)
    {
        double dt = 0.1 * k;
        m.trajectory.push_back(
            {m.timestamp + dt, m.state.position + 40.0 * dt, static_cast<uint8_t>(k % 3), 40.0});
    }
    return m;
}

uint32_t
MscmCodecChecks::DocumentedSize(MscmMessage::Type type)
{
    switch (type)
    {
    case MscmMessage::INTENT:
        return 113; // 24 + 1 + 11 x 8
    case MscmMessage::REQUEST:
        return 54; // 24 + 5 + 21 + 2 + 2
    case MscmMessage::RESPONSE:
        return 50; // 24 + 5 + 21
    case MscmMessage::RESERVATION:
        return 50; // 24 + 5 + 21
    case MscmMessage::HV_CANCELLATION:
        return 51; // 24 + 5 + 21 + 1
    case MscmMessage::RV_CANCELLATION_REQUEST:
        return 51; // 24 + 5 + 21 + 1
    case MscmMessage::EMERGENCY_RESERVATION:
        return 58; // 24 + 9 + 21 + 2 + 2
    case MscmMessage::EXECUTION_STATUS:
        return 51; // 24 + 5 + 21 + 1
    case MscmMessage::TYPE_COUNT:
        break;
    }
    return 0;
}

MscmCodecChecks::Failures
MscmCodecChecks::RoundTrip()
{
    Failures f;
    Collector c(f);
    for (const MscmMessage& m : AllSamples())
    {
        std::string n = Name(m.type);
        std::vector<uint8_t> bytes = MscmCodec::Encode(m);
        c.Expect(bytes.size() == MscmCodec::GetSerializedSize(m), n + ": size");
        MscmMessage decoded;
        MscmCodec::Error e = MscmCodec::OK;
        bool ok =
            MscmCodec::Deserialize(bytes.data(), static_cast<uint32_t>(bytes.size()), decoded, &e);
        c.ExpectError(e, MscmCodec::OK, n + ": decode");
        c.Expect(ok, n + ": Deserialize returned false");
        if (!ok)
        {
            continue;
        }
        c.Expect(MscmCodec::Encode(decoded) == bytes, n + ": re-encoding differs");
        CompareWithin(c, decoded, m, n);
        MscmMessage prefix;
        uint32_t used =
            MscmCodec::DeserializePrefix(bytes.data(), static_cast<uint32_t>(bytes.size()), prefix);
        c.Expect(used == bytes.size(), n + ": DeserializePrefix size");
        c.Expect(MscmCodec::IsEncodable(m), n + ": IsEncodable");
    }
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::Sizes()
{
    Failures f;
    Collector c(f);
    for (uint8_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
    {
        auto type = static_cast<MscmMessage::Type>(t);
        uint32_t size = static_cast<uint32_t>(MscmCodec::Encode(Sample(type)).size());
        c.Expect(size == DocumentedSize(type),
                 Name(type) + ": " + std::to_string(size) + " bytes, documented " +
                     std::to_string(DocumentedSize(type)));
    }
    c.Expect(MscmCodec::Encode(SampleRefusal()).size() == 51, "refusal: not 51 bytes");
    c.Expect(MscmCodec::Encode(Largest()).size() == 693, "largest: not 693 bytes");
    c.Expect(MscmCodec::MAX_SERIALIZED_SIZE == 693, "MAX_SERIALIZED_SIZE is not 693");
    MscmMessage bare = Sample(MscmMessage::RESERVATION);
    bare.destinations.clear();
    c.Expect(MscmCodec::Encode(bare).size() == 45, "confirmation without destinations: not 45");
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::Truncation()
{
    Failures f;
    Collector c(f);
    for (const MscmMessage& m : AllSamples())
    {
        std::vector<uint8_t> bytes = MscmCodec::Encode(m);
        for (uint32_t n = 0; n < bytes.size(); ++n)
        {
            // A copy of exactly n bytes, so that AddressSanitizer sees any read past it.
            std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);
            MscmMessage out;
            MscmCodec::Error e = MscmCodec::OK;
            bool ok = MscmCodec::Deserialize(prefix.data(), n, out, &e);
            c.Expect(!ok, Name(m.type) + ": prefix of " + std::to_string(n) + " accepted");
            c.ExpectError(e,
                          MscmCodec::TRUNCATED,
                          Name(m.type) + ": prefix of " + std::to_string(n));
            c.Expect(MscmCodec::DeserializePrefix(prefix.data(), n, out) == 0,
                     Name(m.type) + ": DeserializePrefix of a prefix");
        }
    }
    MscmMessage out;
    MscmCodec::Error e = MscmCodec::OK;
    c.Expect(!MscmCodec::Deserialize(nullptr, 0, out, &e), "empty input accepted");
    c.ExpectError(e, MscmCodec::TRUNCATED, "empty input");
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::TrailingBytes()
{
    Failures f;
    Collector c(f);
    for (const MscmMessage& m : AllSamples())
    {
        std::vector<uint8_t> bytes = MscmCodec::Encode(m);
        const uint32_t size = static_cast<uint32_t>(bytes.size());
        for (uint32_t extra : {1u, 2u, 7u, 700u})
        {
            std::vector<uint8_t> longer = bytes;
            longer.resize(size + extra, static_cast<uint8_t>(extra));
            c.ExpectError(Verdict(longer),
                          MscmCodec::TRAILING_BYTES,
                          Name(m.type) + ": " + std::to_string(extra) + " trailing bytes");
            MscmMessage out;
            uint32_t used = MscmCodec::DeserializePrefix(longer.data(),
                                                         static_cast<uint32_t>(longer.size()),
                                                         out);
            c.Expect(used == size, Name(m.type) + ": DeserializePrefix with trailing bytes");
        }
        // Two messages back to back are not one message.
        std::vector<uint8_t> two = bytes;
        two.insert(two.end(), bytes.begin(), bytes.end());
        c.ExpectError(Verdict(two), MscmCodec::TRAILING_BYTES, Name(m.type) + ": two messages");
    }
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::OversizedCounts()
{
    Failures f;
    Collector c(f);
    const std::vector<uint8_t> request = MscmCodec::Encode(Sample(MscmMessage::REQUEST));
    for (uint8_t n : {33, 64, 255})
    {
        std::vector<uint8_t> b = request;
        b[OFFSET_OPTIONAL] = n;
        c.ExpectError(Verdict(b),
                      MscmCodec::TOO_MANY_DESTINATIONS,
                      "destination count " + std::to_string(n));
        // Even when the bytes for them are there.
        b.resize(b.size() + 4 * n, 0);
        c.ExpectError(Verdict(b),
                      MscmCodec::TOO_MANY_DESTINATIONS,
                      "destination count " + std::to_string(n) + " with their bytes");
    }
    {
        std::vector<uint8_t> b = request;
        b[OFFSET_OPTIONAL] = 0;
        c.ExpectError(Verdict(b), MscmCodec::BAD_FIELD, "destination count 0");
        b[OFFSET_OPTIONAL] = 2; // one more than present: the maneuver is short
        c.ExpectError(Verdict(b), MscmCodec::TRUNCATED, "destination count 2 of 1");
    }
    const std::vector<uint8_t> intent = MscmCodec::Encode(Sample(MscmMessage::INTENT));
    for (uint8_t n : {65, 128, 255})
    {
        std::vector<uint8_t> b = intent;
        b[OFFSET_OPTIONAL] = n;
        c.ExpectError(Verdict(b), MscmCodec::TOO_MANY_POINTS, "point count " + std::to_string(n));
        b.resize(OFFSET_OPTIONAL + 1 + 8 * n, 0);
        c.ExpectError(Verdict(b),
                      MscmCodec::TOO_MANY_POINTS,
                      "point count " + std::to_string(n) + " with their bytes");
    }
    {
        std::vector<uint8_t> b = intent;
        b[OFFSET_OPTIONAL] = 0;
        c.ExpectError(Verdict(b), MscmCodec::BAD_FIELD, "point count 0");
        b[OFFSET_OPTIONAL] = 12;
        c.ExpectError(Verdict(b), MscmCodec::TRUNCATED, "point count 12 of 11");
        b[OFFSET_OPTIONAL] = 10;
        c.ExpectError(Verdict(b), MscmCodec::TRAILING_BYTES, "point count 10 of 11");
    }
    // The encoder sends at most the limits, and what it sends decodes.
    MscmMessage big = Largest();
    for (uint32_t i = 0; i < 10; ++i)
    {
        big.destinations.push_back(5000 + i);
        big.trajectory.push_back(big.trajectory.back());
    }
    std::vector<uint8_t> b = MscmCodec::Encode(big);
    MscmMessage out;
    c.Expect(MscmCodec::Deserialize(b.data(), static_cast<uint32_t>(b.size()), out),
             "over-long message not decodable");
    c.Expect(out.destinations.size() == MscmMessage::MAX_DESTINATIONS, "destinations not cut");
    c.Expect(out.trajectory.size() == MscmMessage::MAX_POINTS, "points not cut");
    c.Expect(b.size() == MscmCodec::MAX_SERIALIZED_SIZE, "over-long message size");
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::InvalidValues()
{
    Failures f;
    Collector c(f);
    const std::vector<uint8_t> request = MscmCodec::Encode(Sample(MscmMessage::REQUEST));
    const std::vector<uint8_t> intent = MscmCodec::Encode(Sample(MscmMessage::INTENT));
    const std::vector<uint8_t> response = MscmCodec::Encode(Sample(MscmMessage::RESPONSE));
    const std::vector<uint8_t> status = MscmCodec::Encode(Sample(MscmMessage::EXECUTION_STATUS));
    const std::vector<uint8_t> cancel = MscmCodec::Encode(Sample(MscmMessage::HV_CANCELLATION));
    auto with = [](std::vector<uint8_t> b, uint32_t at, uint8_t v) {
        b[at] = v;
        return b;
    };
    auto with16 = [](std::vector<uint8_t> b, uint32_t at, uint16_t v) {
        Put16(b, at, v);
        return b;
    };
    for (uint8_t v : {0, 2, 42, 255})
    {
        c.ExpectError(Verdict(with(request, OFFSET_VERSION, v)),
                      MscmCodec::BAD_VERSION,
                      "version " + std::to_string(v));
    }
    for (uint32_t t = MscmMessage::TYPE_COUNT; t < 256; ++t)
    {
        c.ExpectError(Verdict(with(request, OFFSET_TYPE, static_cast<uint8_t>(t))),
                      MscmCodec::BAD_TYPE,
                      "type " + std::to_string(t));
    }
    const uint16_t presence =
        static_cast<uint16_t>((request[OFFSET_PRESENCE] << 8) | request[OFFSET_PRESENCE + 1]);
    for (uint32_t bit = 9; bit < 16; ++bit)
    {
        c.ExpectError(Verdict(with16(request, OFFSET_PRESENCE, presence | (1u << bit))),
                      MscmCodec::RESERVED_BITS,
                      "presence bit " + std::to_string(bit));
    }
    // Flags whose field is absent: a value without its presence bit.
    const uint16_t intentPresence = MscmCodec::HAS_TRAJECTORY;
    c.ExpectError(Verdict(with16(intent, OFFSET_PRESENCE, intentPresence | MscmCodec::ACCEPTED)),
                  MscmCodec::RESERVED_BITS,
                  "accepted without responseFlag");
    c.ExpectError(
        Verdict(with16(intent, OFFSET_PRESENCE, intentPresence | MscmCodec::HAS_MIN_SPEED)),
        MscmCodec::RESERVED_BITS,
        "minSpeed without maneuver");
    c.ExpectError(
        Verdict(with16(intent, OFFSET_PRESENCE, intentPresence | MscmCodec::HAS_MAX_SPEED)),
        MscmCodec::RESERVED_BITS,
        "maxSpeed without maneuver");
    for (uint8_t v : {2, 3, 255})
    {
        c.ExpectError(Verdict(with(request, OFFSET_DIRECTION, v)),
                      MscmCodec::BAD_FIELD,
                      "direction " + std::to_string(v));
    }
    c.ExpectError(Verdict(with16(request, OFFSET_SPEED, MscmCodec::SPEED_UNAVAILABLE)),
                  MscmCodec::BAD_FIELD,
                  "speed unavailable");
    for (uint16_t v : {8192, 0x8000, 0xFFFF})
    {
        c.ExpectError(Verdict(with16(request, OFFSET_SPEED, v)),
                      MscmCodec::RESERVED_BITS,
                      "speed " + std::to_string(v));
    }
    for (int16_t v : {2001, -2001, 32767, -32768})
    {
        c.ExpectError(Verdict(with16(request, OFFSET_ACCELERATION, static_cast<uint16_t>(v))),
                      MscmCodec::BAD_FIELD,
                      "acceleration " + std::to_string(v));
    }
    for (uint16_t v : {4096, 0xF000, 0xFFFF})
    {
        c.ExpectError(Verdict(with16(request, OFFSET_LENGTH, v)),
                      MscmCodec::RESERVED_BITS,
                      "length " + std::to_string(v));
    }
    // minSpeed and maxSpeed are the Request's last four bytes.
    const uint32_t minAt = static_cast<uint32_t>(request.size()) - 4;
    c.ExpectError(Verdict(with16(request, minAt, MscmCodec::SPEED_UNAVAILABLE)),
                  MscmCodec::BAD_FIELD,
                  "minSpeed unavailable");
    c.ExpectError(Verdict(with16(request, minAt + 2, 0xE000)),
                  MscmCodec::RESERVED_BITS,
                  "maxSpeed reserved bits");
    // reasonCode and the execution status are the last byte of their samples.
    for (uint32_t v = MscmMessage::REASON_COUNT; v < 256; v += 31)
    {
        c.ExpectError(
            Verdict(
                with(cancel, static_cast<uint32_t>(cancel.size()) - 1, static_cast<uint8_t>(v))),
            MscmCodec::BAD_FIELD,
            "reason " + std::to_string(v));
    }
    for (uint32_t v = MscmMessage::STATUS_COUNT; v < 256; v += 25)
    {
        c.ExpectError(
            Verdict(
                with(status, static_cast<uint32_t>(status.size()) - 1, static_cast<uint8_t>(v))),
            MscmCodec::BAD_FIELD,
            "status " + std::to_string(v));
    }
    // The first point's speed (bytes 6-7 of the point after the count at 24).
    const uint32_t pointSpeedAt = OFFSET_OPTIONAL + 1 + 6;
    c.ExpectError(Verdict(with16(intent, pointSpeedAt, MscmCodec::SPEED_UNAVAILABLE)),
                  MscmCodec::BAD_FIELD,
                  "point speed unavailable");
    c.ExpectError(Verdict(with16(intent, pointSpeedAt, 0x2000)),
                  MscmCodec::RESERVED_BITS,
                  "point speed reserved bits");
    // Every value of the fields without invalid values decodes.
    for (uint32_t v = 0; v < 256; ++v)
    {
        std::vector<uint8_t> b = with(response, OFFSET_DIRECTION + 1, static_cast<uint8_t>(v));
        if (Verdict(b) != MscmCodec::OK)
        {
            c.Expect(false, "lane " + std::to_string(v) + " rejected");
            break;
        }
    }
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::MissingFields()
{
    Failures f;
    Collector c(f);
    for (uint8_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
    {
        auto type = static_cast<MscmMessage::Type>(t);
        uint16_t required = MscmCodec::RequiredFields(type);
        c.Expect(required != 0, Name(type) + ": no required field");
        for (uint16_t bit : {MscmCodec::HAS_DESTINATIONS,
                             MscmCodec::HAS_MANEUVER,
                             MscmCodec::HAS_RESPONSE,
                             MscmCodec::HAS_STATUS,
                             MscmCodec::HAS_TRAJECTORY})
        {
            if (!(required & bit))
            {
                continue;
            }
            MscmMessage m = Sample(type);
            switch (bit)
            {
            case MscmCodec::HAS_DESTINATIONS:
                m.destinations.clear();
                break;
            case MscmCodec::HAS_MANEUVER:
                m.hasManeuver = false;
                break;
            case MscmCodec::HAS_RESPONSE:
                m.hasResponse = false;
                break;
            case MscmCodec::HAS_STATUS:
                m.hasStatus = false;
                break;
            default:
                m.trajectory.clear();
                break;
            }
            std::string n = Name(type) + " without field " + std::to_string(bit);
            c.ExpectError(Verdict(MscmCodec::Encode(m)), MscmCodec::MISSING_FIELD, n);
            MscmCodec::Error e = MscmCodec::OK;
            c.Expect(!MscmCodec::IsEncodable(m, &e) && e == MscmCodec::MISSING_FIELD,
                     n + ": IsEncodable");
        }
    }
    // The fixed requirements of the protocol.
    c.Expect(MscmCodec::RequiredFields(MscmMessage::INTENT) == MscmCodec::HAS_TRAJECTORY,
             "an Intent requires its trajectory only");
    c.Expect(MscmCodec::RequiredFields(MscmMessage::RESPONSE) ==
                 (MscmCodec::HAS_DESTINATIONS | MscmCodec::HAS_MANEUVER | MscmCodec::HAS_RESPONSE),
             "a Response requires destinations, maneuver and responseFlag");
    return f;
}

MscmCodecChecks::Failures
MscmCodecChecks::Clamping()
{
    Failures f;
    Collector c(f);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    MscmMessage m = Sample(MscmMessage::REQUEST);
    m.timestamp = -3.0;
    m.state.direction = 7;
    m.state.position = -12.0;
    m.state.speed = 500.0;
    m.state.acceleration = 31.0;
    m.state.length = 99.0;
    m.maneuver.startTime = 1e12;
    m.maneuver.endTime = inf;
    m.maneuver.minSpeed = -4.0;
    m.maneuver.maxSpeed = 163.81;
    MscmMessage out;
    std::vector<uint8_t> b = MscmCodec::Encode(m);
    c.Expect(MscmCodec::Deserialize(b.data(), static_cast<uint32_t>(b.size()), out),
             "clamped message not decodable");
    c.Near(out.timestamp, 0.0, 0.0, "timestamp -3 s");
    c.Expect(out.state.direction == 1, "direction 7");
    c.Near(out.state.position, 0.0, 0.0, "position -12 m");
    c.Near(out.state.speed, 163.8, 1e-9, "speed 500 m/s");
    c.Near(out.state.acceleration, 20.0, 1e-9, "acceleration 31 m/s^2");
    c.Near(out.state.length, 40.95, 1e-9, "length 99 m");
    c.Near(out.maneuver.startTime, 4294967.295, 1e-6, "start time 1e12 s");
    c.Near(out.maneuver.endTime, 4294967.295, 1e-6, "end time +inf");
    c.Near(out.maneuver.minSpeed, 0.0, 0.0, "minSpeed -4 m/s");
    c.Near(out.maneuver.maxSpeed, 163.8, 1e-9, "maxSpeed 163.81 m/s");
    m.state.acceleration = -inf;
    m.state.position = 1e300;
    b = MscmCodec::Encode(m);
    c.Expect(MscmCodec::Deserialize(b.data(), static_cast<uint32_t>(b.size()), out),
             "clamped message (2) not decodable");
    c.Near(out.state.acceleration, -20.0, 1e-9, "acceleration -inf");
    c.Near(out.state.position, 42949672.95, 1e-6, "position 1e300 m");

    // Trajectory offsets beyond int16 (10 ms) and int24 (1 cm) clamp; the others stay exact.
    MscmMessage i = Sample(MscmMessage::INTENT);
    i.trajectory[1].t = i.timestamp + 400.0;
    i.trajectory[2].t = i.timestamp - 400.0;
    i.trajectory[3].s = i.state.position + 90000.0;
    i.trajectory[4].s = i.state.position - 90000.0;
    i.trajectory[5].v = -1.0;
    b = MscmCodec::Encode(i);
    c.Expect(MscmCodec::Deserialize(b.data(), static_cast<uint32_t>(b.size()), out),
             "clamped Intent not decodable");
    if (out.trajectory.size() == i.trajectory.size())
    {
        double t0 = out.timestamp;
        double s0 = out.state.position;
        c.Near(out.trajectory[1].t - t0, 327.67, 1e-6, "point time +400 s");
        c.Near(out.trajectory[2].t - t0, -327.68, 1e-6, "point time -400 s");
        c.Near(out.trajectory[3].s - s0, 83886.07, 1e-6, "point offset +90 km");
        c.Near(out.trajectory[4].s - s0, -83886.08, 1e-6, "point offset -90 km");
        c.Near(out.trajectory[5].v, 0.0, 0.0, "point speed -1 m/s");
        c.Near(out.trajectory[6].t, i.trajectory[6].t, 0.005 + 1e-9, "point 6 time");
    }

    // NaN speeds and accelerations are sent as J2735's "unavailable", which the decoder
    // refuses: IsEncodable tells the sender beforehand.
    for (int which = 0; which < 4; ++which)
    {
        MscmMessage n = Sample(which == 3 ? MscmMessage::INTENT : MscmMessage::REQUEST);
        switch (which)
        {
        case 0:
            n.state.speed = nan;
            break;
        case 1:
            n.state.acceleration = nan;
            break;
        case 2:
            n.maneuver.maxSpeed = nan;
            break;
        default:
            n.trajectory.back().v = nan;
            break;
        }
        MscmCodec::Error e = MscmCodec::OK;
        c.Expect(!MscmCodec::IsEncodable(n, &e) && e == MscmCodec::BAD_FIELD,
                 "NaN case " + std::to_string(which) + " IsEncodable");
        c.ExpectError(Verdict(MscmCodec::Encode(n)),
                      MscmCodec::BAD_FIELD,
                      "NaN case " + std::to_string(which));
    }
    // Other NaNs become zero (a time or a position has no "unavailable" code).
    MscmMessage z = Sample(MscmMessage::RESERVATION);
    z.timestamp = nan;
    z.state.position = nan;
    z.state.length = nan;
    b = MscmCodec::Encode(z);
    c.Expect(MscmCodec::Deserialize(b.data(), static_cast<uint32_t>(b.size()), out),
             "NaN time/position not decodable");
    c.Near(out.timestamp + out.state.position + out.state.length, 0.0, 0.0, "NaN to zero");
    return f;
}

bool
MscmCodecChecks::CheckCanonical(const uint8_t* data, uint32_t size, MscmCodec::Error* why)
{
    MscmMessage m;
    MscmCodec::Error e = MscmCodec::OK;
    bool ok = MscmCodec::Deserialize(data, size, m, &e);
    if (why)
    {
        *why = e;
    }
    if (!ok)
    {
        return true;
    }
    if (MscmCodec::GetSerializedSize(m) != size)
    {
        return false;
    }
    std::vector<uint8_t> again = MscmCodec::Encode(m);
    for (uint32_t i = 0; i < size; ++i)
    {
        if (again[i] != data[i])
        {
            return false;
        }
    }
    return true;
}

MscmCodecChecks::Failures
MscmCodecChecks::Fuzz(uint32_t seed, uint32_t inputs, FuzzCounts* counts)
{
    Failures f;
    Collector c(f);
    FuzzCounts local;
    Draw d(seed);
    const std::vector<MscmMessage> samples = AllSamples();
    std::vector<uint8_t> input;
    input.reserve(2 * MscmCodec::MAX_SERIALIZED_SIZE);
    for (uint32_t i = 0; i < inputs; ++i)
    {
        input.clear();
        uint32_t mode = d.Below(4);
        if (mode == 0)
        {
            // Random bytes, mostly behind a valid version and type so that the decoder
            // gets past the first check.
            uint32_t n = d.Below(MscmCodec::MAX_SERIALIZED_SIZE + 16);
            for (uint32_t k = 0; k < n; ++k)
            {
                input.push_back(d.Byte());
            }
            if (n >= 2 && d.Below(4) != 0)
            {
                input[0] = MscmCodec::VERSION;
                input[1] = static_cast<uint8_t>(d.Below(MscmMessage::TYPE_COUNT));
            }
        }
        else if (mode == 3)
        {
            // A random message, encoded: it must decode unless the encoder wrote a field the
            // decoder refuses (IsEncodable says which); then its bytes mutated once.
            MscmMessage m = RandomMessage(d);
            input = MscmCodec::Encode(m);
            MscmCodec::Error e = MscmCodec::OK;
            MscmMessage out;
            bool ok =
                MscmCodec::Deserialize(input.data(), static_cast<uint32_t>(input.size()), out, &e);
            uint16_t required = MscmCodec::RequiredFields(m.type);
            uint16_t present = (m.destinations.empty() ? 0 : MscmCodec::HAS_DESTINATIONS) |
                               (m.hasManeuver ? MscmCodec::HAS_MANEUVER : 0) |
                               (m.hasResponse ? MscmCodec::HAS_RESPONSE : 0) |
                               (m.hasStatus ? MscmCodec::HAS_STATUS : 0) |
                               (m.trajectory.empty() ? 0 : MscmCodec::HAS_TRAJECTORY);
            bool expected = (present & required) == required;
            c.Expect(ok == expected,
                     "random message " + std::to_string(i) + ": " + MscmCodec::ErrorName(e));
            if (d.Below(2) && !input.empty())
            {
                input[d.Below(static_cast<uint32_t>(input.size()))] ^=
                    static_cast<uint8_t>(1u << d.Below(8));
            }
        }
        else
        {
            // A valid encoding, mutated: flipped bits, random bytes, cut or extended.
            input = MscmCodec::Encode(samples[d.Below(static_cast<uint32_t>(samples.size()))]);
            uint32_t edits = 1 + d.Below(4);
            for (uint32_t k = 0; k < edits && !input.empty(); ++k)
            {
                uint32_t at = d.Below(static_cast<uint32_t>(input.size()));
                switch (d.Below(6))
                {
                case 0:
                case 1:
                    input[at] ^= static_cast<uint8_t>(1u << d.Below(8));
                    break;
                case 2:
                    input[at] = d.Byte();
                    break;
                case 3:
                    input.resize(at);
                    break;
                case 4:
                    input.insert(input.begin() + at, d.Byte());
                    break;
                default:
                    input.erase(input.begin() + at);
                    break;
                }
            }
        }
        // An exact-size copy, so that a read past the end is a heap overflow under ASan.
        std::vector<uint8_t> exact(input);
        MscmCodec::Error e = MscmCodec::OK;
        bool canonical = CheckCanonical(exact.data(), static_cast<uint32_t>(exact.size()), &e);
        ++local.inputs;
        ++local.errors[e];
        if (e == MscmCodec::OK)
        {
            ++local.accepted;
        }
        if (!canonical)
        {
            c.Expect(false, "input " + std::to_string(i) + " accepted but not canonical");
        }
    }
    // The fuzzing reached every verdict (else it tests less than it claims).
    if (inputs >= 10000)
    {
        for (uint32_t e = 0; e < MscmCodec::ERROR_COUNT; ++e)
        {
            c.Expect(local.errors[e] > 0,
                     std::string("no input gave ") +
                         MscmCodec::ErrorName(static_cast<MscmCodec::Error>(e)));
        }
    }
    if (counts)
    {
        *counts = local;
    }
    return f;
}

} // namespace ns3
