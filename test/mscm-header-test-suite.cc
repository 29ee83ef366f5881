/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-codec-checks.h"

#include "ns3/mscm-codec.h"
#include "ns3/mscm-header.h"
#include "ns3/packet.h"
#include "ns3/test.h"

#include <random>
#include <sstream>

/**
 * \file
 * \ingroup intent-sharing-tests
 * The MSCM byte layout (MscmCodec) and its ns-3 header (MscmHeader): round trips, sizes,
 * rejection of malformed input, fuzzing, and packets.
 */

using namespace ns3;

namespace
{

/// \return the failures as one message
std::string
Join(const MscmCodecChecks::Failures& f)
{
    std::ostringstream os;
    for (const std::string& s : f)
    {
        os << "\n  " << s;
    }
    return os.str();
}

/// \return a packet holding exactly \p bytes
Ptr<Packet>
PacketOf(const std::vector<uint8_t>& bytes)
{
    return Create<Packet>(bytes.data(), static_cast<uint32_t>(bytes.size()));
}

/// \return the bytes of \p p
std::vector<uint8_t>
BytesOf(Ptr<const Packet> p)
{
    std::vector<uint8_t> b(p->GetSize());
    p->CopyData(b.data(), static_cast<uint32_t>(b.size()));
    return b;
}

} // namespace

/**
 * \ingroup intent-sharing-tests
 * \brief Runs one of the plain-C++ codec checks (shared with the sanitizer driver).
 */
class MscmCodecCheckTestCase : public TestCase
{
  public:
    /// A check.
    using Check = MscmCodecChecks::Failures (*)();

    /**
     * \param name what it checks
     * \param check the check
     */
    MscmCodecCheckTestCase(const std::string& name, Check check)
        : TestCase(name),
          m_check(check)
    {
    }

  private:
    void DoRun() override
    {
        MscmCodecChecks::Failures f = m_check();
        NS_TEST_ASSERT_MSG_EQ(f.size(), 0, Join(f));
    }

    Check m_check; //!< the check
};

/**
 * \ingroup intent-sharing-tests
 * \brief Seeded fuzzing of the codec: random bytes, mutated encodings and random messages.
 */
class MscmCodecFuzzTestCase : public TestCase
{
  public:
    /**
     * \param seed the generator's seed
     * \param inputs how many inputs
     */
    MscmCodecFuzzTestCase(uint32_t seed, uint32_t inputs)
        : TestCase("fuzz: " + std::to_string(inputs) + " inputs (seed " + std::to_string(seed) +
                   ") never crash; every accepted input re-encodes identically"),
          m_seed(seed),
          m_inputs(inputs)
    {
    }

  private:
    void DoRun() override
    {
        MscmCodecChecks::FuzzCounts counts;
        MscmCodecChecks::Failures f = MscmCodecChecks::Fuzz(m_seed, m_inputs, &counts);
        NS_TEST_ASSERT_MSG_EQ(f.size(), 0, Join(f));
        NS_TEST_ASSERT_MSG_EQ(counts.inputs, m_inputs, "inputs decoded");
        // Enough of the inputs are valid that the acceptance path is exercised too.
        NS_TEST_ASSERT_MSG_GT(counts.accepted, m_inputs / 10, "too few inputs accepted");
        // Same seed, same verdicts.
        MscmCodecChecks::FuzzCounts again;
        MscmCodecChecks::Fuzz(m_seed, 2000, &again);
        MscmCodecChecks::FuzzCounts first;
        MscmCodecChecks::Fuzz(m_seed, 2000, &first);
        NS_TEST_ASSERT_MSG_EQ((again.errors == first.errors), true, "fuzzing not deterministic");
    }

    uint32_t m_seed;   //!< seed
    uint32_t m_inputs; //!< number of inputs
};

/**
 * \ingroup intent-sharing-tests
 * \brief Every message type through MscmHeader and a Packet: the packet's bytes are the
 * codec's, and both Decode and RemoveHeader give the message back.
 */
class MscmHeaderPacketTestCase : public TestCase
{
  public:
    MscmHeaderPacketTestCase()
        : TestCase("every type through MscmHeader and a Packet, byte for byte")
    {
    }

  private:
    void DoRun() override
    {
        for (uint8_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
        {
            auto type = static_cast<MscmMessage::Type>(t);
            std::string n = MscmMessage::TypeName(type);
            MscmMessage m = MscmCodecChecks::Sample(type);
            std::vector<uint8_t> bytes = MscmCodec::Encode(m);
            Ptr<Packet> p = Create<Packet>();
            p->AddHeader(MscmHeader(m));
            NS_TEST_ASSERT_MSG_EQ(p->GetSize(), MscmCodecChecks::DocumentedSize(type), n);
            NS_TEST_ASSERT_MSG_EQ((BytesOf(p) == bytes), true, n + ": packet bytes");

            MscmMessage decoded;
            MscmCodec::Error e = MscmCodec::BAD_FIELD;
            NS_TEST_ASSERT_MSG_EQ(MscmHeader::Decode(p, decoded, &e), true, n + ": Decode");
            NS_TEST_ASSERT_MSG_EQ(e, MscmCodec::OK, n + ": Decode verdict");
            NS_TEST_ASSERT_MSG_EQ((MscmCodec::Encode(decoded) == bytes), true, n + ": re-encoded");
            NS_TEST_ASSERT_MSG_EQ(decoded.source, m.source, n + ": source");
            NS_TEST_ASSERT_MSG_EQ(decoded.trajectory.size(), m.trajectory.size(), n + ": points");

            MscmHeader peeked;
            NS_TEST_ASSERT_MSG_EQ(p->PeekHeader(peeked), bytes.size(), n + ": PeekHeader");
            NS_TEST_ASSERT_MSG_EQ(peeked.IsValid(), true, n + ": peeked valid");
            MscmHeader h;
            NS_TEST_ASSERT_MSG_EQ(p->RemoveHeader(h, p->GetSize()),
                                  bytes.size(),
                                  n + ": RemoveHeader(h, size)");
            NS_TEST_ASSERT_MSG_EQ(p->GetSize(), 0, n + ": header removed");
            NS_TEST_ASSERT_MSG_EQ((MscmCodec::Encode(h.GetMessage()) == bytes), true, n);
            NS_TEST_ASSERT_MSG_EQ(h.GetSerializedSize(), bytes.size(), n + ": header size");

            std::ostringstream os;
            h.Print(os);
            NS_TEST_ASSERT_MSG_EQ(os.str().find(std::string("MSCM ") + n), 0, n + ": Print");
        }
        NS_TEST_ASSERT_MSG_EQ(MscmHeader::GetTypeId().GetGroupName(), "IntentSharing", "group");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief Malformed packets are rejected with their reason; neither Decode nor the Header
 * interface (PeekHeader, RemoveHeader) reads past the packet or asserts.
 */
class MscmHeaderMalformedTestCase : public TestCase
{
  public:
    MscmHeaderMalformedTestCase()
        : TestCase("malformed packets: rejected with a reason, never read past their end")
    {
    }

  private:
    void DoRun() override
    {
        const MscmMessage intent = MscmCodecChecks::Sample(MscmMessage::INTENT);
        const std::vector<uint8_t> bytes = MscmCodec::Encode(intent);

        // Every truncation, through Decode and through the Header interface (whose
        // Buffer::Iterator asserts on a read past the end in this debug build).
        for (uint32_t n = 0; n < bytes.size(); ++n)
        {
            std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);
            Ptr<Packet> p = PacketOf(prefix);
            MscmMessage out;
            MscmCodec::Error e = MscmCodec::OK;
            NS_TEST_ASSERT_MSG_EQ(MscmHeader::Decode(p, out, &e), false, "prefix accepted");
            NS_TEST_ASSERT_MSG_EQ(e, MscmCodec::TRUNCATED, "prefix " << n);
            MscmHeader h;
            NS_TEST_ASSERT_MSG_EQ(p->RemoveHeader(h), 0, "RemoveHeader of a prefix " << n);
            NS_TEST_ASSERT_MSG_EQ(h.IsValid(), false, "prefix header valid");
            NS_TEST_ASSERT_MSG_EQ(h.GetError(), MscmCodec::TRUNCATED, "prefix header error");
            NS_TEST_ASSERT_MSG_EQ(p->GetSize(), n, "bytes removed from a malformed packet");
            NS_TEST_ASSERT_MSG_EQ(p->PeekHeader(h, n), 0, "PeekHeader(h, size) of a prefix");
            std::ostringstream os;
            h.Print(os);
            NS_TEST_ASSERT_MSG_EQ(os.str(), "MSCM malformed (truncated)", "Print of a prefix");
        }

        // A message followed by a payload: one Header (RemoveHeader) but not one MSCM packet
        // (Decode, and RemoveHeader with the packet's size).
        Ptr<Packet> p = Create<Packet>(10);
        p->AddHeader(MscmHeader(intent));
        MscmMessage out;
        MscmCodec::Error e = MscmCodec::OK;
        NS_TEST_ASSERT_MSG_EQ(MscmHeader::Decode(p, out, &e), false, "payload accepted");
        NS_TEST_ASSERT_MSG_EQ(e, MscmCodec::TRAILING_BYTES, "payload verdict");
        MscmHeader h;
        NS_TEST_ASSERT_MSG_EQ(p->PeekHeader(h, p->GetSize()), 0, "PeekHeader(h, size)");
        NS_TEST_ASSERT_MSG_EQ(h.GetError(), MscmCodec::TRAILING_BYTES, "exact-size verdict");
        NS_TEST_ASSERT_MSG_EQ(p->RemoveHeader(h), bytes.size(), "RemoveHeader before payload");
        NS_TEST_ASSERT_MSG_EQ(h.IsValid(), true, "header before payload");
        NS_TEST_ASSERT_MSG_EQ(p->GetSize(), 10, "payload left");

        // Longer than any MSCM.
        std::vector<uint8_t> huge = bytes;
        huge.resize(5000, 0xA5);
        NS_TEST_ASSERT_MSG_EQ(MscmHeader::Decode(PacketOf(huge), out, &e), false, "huge");
        NS_TEST_ASSERT_MSG_EQ(e, MscmCodec::TRAILING_BYTES, "huge verdict");
        std::vector<uint8_t> junk(5000, 0xFF);
        NS_TEST_ASSERT_MSG_EQ(MscmHeader::Decode(PacketOf(junk), out, &e), false, "junk");
        NS_TEST_ASSERT_MSG_EQ(e, MscmCodec::BAD_VERSION, "junk verdict");

        // Random packets (seeded): Decode and RemoveHeader agree, and what they accept
        // re-encodes to the packet's bytes.
        std::mt19937 rng(7);
        uint32_t accepted = 0;
        for (uint32_t i = 0; i < 20000; ++i)
        {
            std::vector<uint8_t> b = bytes;
            uint32_t cut = rng() % (b.size() + 1);
            b.resize(cut);
            for (uint8_t& x : b)
            {
                if (rng() % 40 == 0)
                {
                    x = static_cast<uint8_t>(rng());
                }
            }
            Ptr<Packet> q = PacketOf(b);
            bool ok = MscmHeader::Decode(q, out, &e);
            MscmHeader g;
            uint32_t used = q->RemoveHeader(g, q->GetSize());
            NS_TEST_ASSERT_MSG_EQ(ok, g.IsValid(), "Decode and RemoveHeader disagree");
            NS_TEST_ASSERT_MSG_EQ(e, g.GetError(), "Decode and RemoveHeader verdicts");
            if (ok)
            {
                ++accepted;
                NS_TEST_ASSERT_MSG_EQ(used, b.size(), "accepted size");
                NS_TEST_ASSERT_MSG_EQ((MscmCodec::Encode(out) == b), true, "not canonical");
            }
        }
        NS_TEST_ASSERT_MSG_GT(accepted, 100, "random packets: too few accepted");
    }
};

/**
 * \ingroup intent-sharing-tests
 * \brief The MSCM header suite.
 */
class MscmHeaderTestSuite : public TestSuite
{
  public:
    MscmHeaderTestSuite()
        : TestSuite("intent-sharing-mscm-header", UNIT)
    {
        AddTestCase(new MscmCodecCheckTestCase(
                        "every type round-trips byte for byte, values within quantization",
                        &MscmCodecChecks::RoundTrip),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase("sizes are the documented byte counts",
                                               &MscmCodecChecks::Sizes),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase("every truncation is rejected",
                                               &MscmCodecChecks::Truncation),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase("trailing bytes are rejected",
                                               &MscmCodecChecks::TrailingBytes),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase("oversized counts are rejected",
                                               &MscmCodecChecks::OversizedCounts),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase(
                        "bad version, type, reserved bits and enum values are rejected",
                        &MscmCodecChecks::InvalidValues),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase("each type's required fields are enforced",
                                               &MscmCodecChecks::MissingFields),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecCheckTestCase("values are clamped to their J2735 ranges",
                                               &MscmCodecChecks::Clamping),
                    TestCase::QUICK);
        AddTestCase(new MscmCodecFuzzTestCase(1, 200000), TestCase::QUICK);
        AddTestCase(new MscmCodecFuzzTestCase(2, 2000000), TestCase::EXTENSIVE);
        AddTestCase(new MscmHeaderPacketTestCase, TestCase::QUICK);
        AddTestCase(new MscmHeaderMalformedTestCase, TestCase::QUICK);
    }
};

/// The suite's instance.
static MscmHeaderTestSuite g_mscmHeaderTestSuite;
