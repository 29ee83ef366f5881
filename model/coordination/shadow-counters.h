/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_SHADOW_COUNTERS_H
#define INTENT_SHARING_SHADOW_COUNTERS_H

#include <cstdint>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief How often the run's trigger and the shadow predictor's fired on the same checks
 * (CoordinationController::ShadowPredictor; written to the shadow_checks table).
 */
struct ShadowCounters
{
    uint64_t both = 0;       //!< both fired
    uint64_t runOnly = 0;    //!< only the run's predictor fired
    uint64_t shadowOnly = 0; //!< only the shadow fired
    uint64_t neither = 0;    //!< neither fired (the pre-filter's rejections included)
};

} // namespace ns3

#endif /* INTENT_SHARING_SHADOW_COUNTERS_H */
