/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_CODEC_CHECKS_H
#define INTENT_SHARING_MSCM_CODEC_CHECKS_H

#include "../model/messages/mscm-codec.h"
#include "../model/messages/mscm-message.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing-tests
 * \brief The MSCM codec's test cases in plain C++, each returning its failures.
 *
 * The ns-3 suite `intent-sharing-mscm-header` runs them, and so does the sanitizer driver
 * (fuzz/mscm-codec-fuzzer.cc, `selftest` mode) built with AddressSanitizer and UBSan without
 * ns-3: one set of cases, two harnesses.
 */
class MscmCodecChecks
{
  public:
    /// What a check found wrong (empty: it passed).
    using Failures = std::vector<std::string>;

    /// Counts of a fuzz run.
    struct FuzzCounts
    {
        uint64_t inputs = 0;                                   //!< inputs decoded
        uint64_t accepted = 0;                                 //!< of those, accepted
        std::array<uint64_t, MscmCodec::ERROR_COUNT> errors{}; //!< by result
    };

    /**
     * \brief A typical message of a type, as the protocol sends it.
     * \param type the type
     * \return the message
     */
    static MscmMessage Sample(MscmMessage::Type type);

    /// \return a refusing Response (with a reason code)
    static MscmMessage SampleRefusal();

    /// \return the largest message: every optional field, 32 destinations, 64 points
    static MscmMessage Largest();

    /**
     * \param type a type
     * \return the size of Sample(type) as the manual documents it [bytes]
     */
    static uint32_t DocumentedSize(MscmMessage::Type type);

    /// \return failures of: every sample round-trips byte for byte and within quantization
    static Failures RoundTrip();
    /// \return failures of: encoded sizes equal the documented byte counts
    static Failures Sizes();
    /// \return failures of: every proper prefix is rejected as TRUNCATED
    static Failures Truncation();
    /// \return failures of: bytes after a message are rejected as TRAILING_BYTES
    static Failures TrailingBytes();
    /// \return failures of: destination and point counts beyond the limits are rejected
    static Failures OversizedCounts();
    /// \return failures of: wrong version, type, reserved bits and enum values are rejected
    static Failures InvalidValues();
    /// \return failures of: each type's required fields are enforced
    static Failures MissingFields();
    /// \return failures of: out-of-range values are clamped to their J2735 ranges
    static Failures Clamping();

    /**
     * \brief Deterministic fuzzing: random bytes, mutations of valid encodings and random
     * messages; no input may crash, and every accepted input must re-encode identically.
     * \param seed the generator's seed
     * \param inputs how many inputs
     * \param counts where to store what happened, if not null
     * \return failures (also: some inputs accepted, every rejection reason seen)
     */
    static Failures Fuzz(uint32_t seed, uint32_t inputs, FuzzCounts* counts = nullptr);

    /**
     * \brief The decode-then-re-encode property on one input (the libFuzzer target's body).
     * \param data the bytes
     * \param size their number
     * \param why where to store the decoder's verdict, if not null
     * \return false if the input was accepted but re-encodes to different bytes
     */
    static bool CheckCanonical(const uint8_t* data, uint32_t size, MscmCodec::Error* why = nullptr);
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_CODEC_CHECKS_H */
