/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

/**
 * \file
 * \ingroup intent-sharing
 * The MSCM decoder's verdict on byte strings, for utils/check-dissector.sh, which compares it
 * with the Wireshark dissector's mscm.error: reads one message per line in hexadecimal on
 * standard input and prints MscmCodec::ErrorName of MscmCodec::Deserialize for each. Plain
 * C++ (no ns-3): built from this file, model/messages/mscm-codec.cc and
 * model/messages/mscm-message.cc.
 */

#include "../../model/messages/mscm-codec.h"

#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

int
main()
{
    std::string line;
    while (std::getline(std::cin, line))
    {
        if (line.size() % 2 != 0)
        {
            std::cerr << "mscm-verdict: odd number of hex digits\n";
            return 1;
        }
        std::vector<uint8_t> bytes;
        for (size_t i = 0; i < line.size(); i += 2)
        {
            bytes.push_back(static_cast<uint8_t>(std::stoul(line.substr(i, 2), nullptr, 16)));
        }
        ns3::MscmMessage m;
        ns3::MscmCodec::Error why = ns3::MscmCodec::OK;
        ns3::MscmCodec::Deserialize(bytes.data(), static_cast<uint32_t>(bytes.size()), m, &why);
        std::cout << ns3::MscmCodec::ErrorName(why) << "\n";
    }
    return 0;
}
