/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_NO_VEHICLE_H
#define INTENT_SHARING_NO_VEHICLE_H

#include <cstdint>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The one "no vehicle" value of the module: an index or identifier that names no
 * vehicle (no leader, no follower, not in a scene).
 *
 * Every class that returns "no vehicle" (TrafficState::NONE, MobilModel::Evaluation,
 * PredictedScene::Find, the trigger) uses this constant, so a comparison with one of them
 * holds for all.
 */
constexpr uint32_t NO_VEHICLE = 0xffffffffu;

} // namespace ns3

#endif /* INTENT_SHARING_NO_VEHICLE_H */
