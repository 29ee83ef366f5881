/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MOBIL_MODEL_H
#define INTENT_SHARING_MOBIL_MODEL_H

#include "no-vehicle.h"

#include <cstdint>

namespace ns3
{

class TrafficState;
class TrafficStepper;

/**
 * \ingroup intent-sharing
 * \brief MOBIL lane-change decisions (Kesting, Treiber, Helbing 2007), asymmetric keep-right
 * variant, evaluated on a TrafficState with the stepper's own acceleration rule.
 *
 * Towards the left (overtaking): ~a_c - a_c + p (~a_n - a_n) > a_th + a_bias.
 * Towards the right: ~a_c - a_c + p (~a_o - a_o) > a_th - a_bias.
 * Safety: the new follower's and the changer's own new accelerations stay >= -b_safe and no
 * gap becomes negative. c is the changer, n its new follower, o its old follower; a tilde
 * marks the value after the change. The changer's accelerations include the keep-right rule.
 */
class MobilModel
{
  public:
    /// What "beneficial" means for a directed lane change or a trigger.
    enum Benefit : uint8_t
    {
        OWN_GAIN = 0,       //!< own gain exceeds a_th + a_bias (left) or a_th - a_bias (right)
        FULL_INCENTIVE = 1, //!< MOBIL's full incentive (politeness, keep-right bias) is met
    };

    /// The evaluation of one possible lane change.
    struct Evaluation
    {
        bool allowed = false;            //!< the lane exists and the vehicle may use it
        bool safe = false;               //!< MOBIL safety criterion and positive gaps
        bool frontSafe = false;          //!< the new leader and the changer are safe
        bool rearSafe = false;           //!< the new follower is safe
        double ownGain = 0.0;            //!< ~a_c - a_c [m/s^2]
        double ownThreshold = 0.0;       //!< a_th + a_bias (leftward) or a_th - a_bias (rightward)
        double incentive = 0.0;          //!< MOBIL incentive minus its threshold (> 0: change)
        double newOwnAcc = 0.0;          //!< ~a_c [m/s^2]
        double newFollowerAcc = 0.0;     //!< ~a_n [m/s^2] (0 if no new follower)
        uint32_t newLeader = NO_VEHICLE; //!< index of the new leader, or NO_VEHICLE
        uint32_t newFollower = NO_VEHICLE; //!< index of the new follower, or NO_VEHICLE

        /**
         * \param benefit the definition of "beneficial"
         * \return true if the change is beneficial in that sense
         */
        bool IsBeneficial(Benefit benefit) const
        {
            return benefit == OWN_GAIN ? ownGain > ownThreshold : incentive > 0.0;
        }
    };

    /**
     * \brief Evaluates a change of vehicle i to the adjacent lane `lane` of its direction.
     * \param state the traffic state
     * \param stepper the stepper whose acceleration rule and settings apply
     * \param i vehicle index
     * \param lane target lane within the direction (must differ from the current by one)
     * \return the evaluation
     */
    static Evaluation Evaluate(const TrafficState& state,
                               const TrafficStepper& stepper,
                               uint32_t i,
                               uint32_t lane);
};

} // namespace ns3

#endif /* INTENT_SHARING_MOBIL_MODEL_H */
