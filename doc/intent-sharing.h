// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 The intent-sharing authors (see AUTHORS)

/**
 * \defgroup intent-sharing Intent sharing
 *
 * Coordinated lane changes on a periodic highway with intent sharing: vehicles broadcast their
 * planned trajectories in SAE J3186 MSCM messages over IEEE 802.11p (or an ideal channel), and
 * the study compares their coordinations with those of vehicles that predict their neighbours
 * from their current speed. The model's folders are its layers: traffic (IDM + MOBIL),
 * prediction, coordination (trigger, J3186 agent, application, perception), messages (codec,
 * transports), radio (propagation, the highway channel, the link abstraction) and outputs
 * (outcome database, channel metrics). The manual is doc/intent-sharing.rst.
 */

/**
 * \ingroup tests
 * \defgroup intent-sharing-tests Intent sharing module tests
 */
