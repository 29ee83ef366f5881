/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing-tests
 * libFuzzer target of the MSCM codec: decode; if accepted, re-encode and abort unless the
 * bytes are the input's. Plain C++ (no ns-3): utils/fuzz.sh builds it with
 * -fsanitize=fuzzer,address,undefined from this file, model/messages/mscm-codec.cc,
 * model/messages/mscm-message.cc and test/mscm-codec-checks.cc.
 *
 * Built with -DMSCM_FUZZ_DRIVER instead (and -fsanitize=address,undefined), the same file is
 * a driver with its own main():
 *   mscm-codec-driver selftest [INPUTS]  the ns-3 suite's codec cases and INPUTS fuzz inputs
 *   mscm-codec-driver seeds DIR          writes a valid message of every type into DIR
 *   mscm-codec-driver FILE...            runs the target on each file (a corpus, a crash)
 */

#include "../test/mscm-codec-checks.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int
LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size > UINT32_MAX)
    {
        return 0;
    }
    if (!ns3::MscmCodecChecks::CheckCanonical(data, static_cast<uint32_t>(size)))
    {
        std::fprintf(stderr,
                     "MSCM codec: an accepted input of %zu bytes re-encodes differently\n",
                     size);
        std::abort();
    }
    return 0;
}

#ifdef MSCM_FUZZ_DRIVER

namespace
{

using ns3::MscmCodec;
using ns3::MscmCodecChecks;
using ns3::MscmMessage;

/// Runs every codec check; \return the number of failing checks
int
SelfTest(uint32_t inputs)
{
    struct Named
    {
        const char* name;
        MscmCodecChecks::Failures (*check)();
    };

    const Named checks[] = {
        {"round-trip", &MscmCodecChecks::RoundTrip},
        {"sizes", &MscmCodecChecks::Sizes},
        {"truncation", &MscmCodecChecks::Truncation},
        {"trailing-bytes", &MscmCodecChecks::TrailingBytes},
        {"oversized-counts", &MscmCodecChecks::OversizedCounts},
        {"invalid-values", &MscmCodecChecks::InvalidValues},
        {"missing-fields", &MscmCodecChecks::MissingFields},
        {"clamping", &MscmCodecChecks::Clamping},
    };
    int failed = 0;
    for (const Named& c : checks)
    {
        MscmCodecChecks::Failures f = c.check();
        std::cout << (f.empty() ? "PASS " : "FAIL ") << c.name << "\n";
        for (const std::string& s : f)
        {
            std::cout << "  " << s << "\n";
        }
        failed += f.empty() ? 0 : 1;
    }
    MscmCodecChecks::FuzzCounts counts;
    MscmCodecChecks::Failures f = MscmCodecChecks::Fuzz(1, inputs, &counts);
    std::cout << (f.empty() ? "PASS " : "FAIL ") << "fuzz: " << counts.inputs << " inputs, "
              << counts.accepted << " accepted;";
    for (uint32_t e = 1; e < MscmCodec::ERROR_COUNT; ++e)
    {
        std::cout << " " << MscmCodec::ErrorName(static_cast<MscmCodec::Error>(e)) << " "
                  << counts.errors[e];
    }
    std::cout << "\n";
    for (const std::string& s : f)
    {
        std::cout << "  " << s << "\n";
    }
    failed += f.empty() ? 0 : 1;
    std::cout << (failed ? "selftest FAILED" : "selftest passed") << "\n";
    return failed;
}

/// Writes the seed corpus; \return 0 on success
int
WriteSeeds(const std::string& dir)
{
    std::vector<std::pair<std::string, MscmMessage>> seeds;
    for (uint8_t t = 0; t < MscmMessage::TYPE_COUNT; ++t)
    {
        auto type = static_cast<MscmMessage::Type>(t);
        seeds.emplace_back(MscmMessage::TypeName(type), MscmCodecChecks::Sample(type));
    }
    seeds.emplace_back("refusal", MscmCodecChecks::SampleRefusal());
    seeds.emplace_back("largest", MscmCodecChecks::Largest());
    for (const auto& [name, m] : seeds)
    {
        std::vector<uint8_t> bytes = MscmCodec::Encode(m);
        std::string path = dir + "/" + name + ".mscm";
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
        if (!out)
        {
            std::cerr << "mscm-codec-driver: cannot write " << path << "\n";
            return 1;
        }
    }
    std::cout << "wrote " << seeds.size() << " seeds into " << dir << "\n";
    return 0;
}

} // namespace

int
main(int argc, char** argv)
{
    if (argc >= 2 && std::strcmp(argv[1], "selftest") == 0)
    {
        uint32_t inputs =
            argc >= 3 ? static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10)) : 200000;
        return SelfTest(inputs) == 0 ? 0 : 1;
    }
    if (argc == 3 && std::strcmp(argv[1], "seeds") == 0)
    {
        return WriteSeeds(argv[2]);
    }
    if (argc < 2 || argv[1][0] == '-')
    {
        std::cerr << "usage: " << argv[0] << " selftest [INPUTS] | seeds DIR | FILE...\n";
        return 2;
    }
    for (int i = 1; i < argc; ++i)
    {
        std::ifstream in(argv[i], std::ios::binary);
        if (!in)
        {
            std::cerr << "mscm-codec-driver: cannot read " << argv[i] << "\n";
            return 1;
        }
        std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    }
    std::cout << "ran " << argc - 1 << " inputs\n";
    return 0;
}

#endif
