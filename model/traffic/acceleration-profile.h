/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ACCELERATION_PROFILE_H
#define INTENT_SHARING_ACCELERATION_PROFILE_H

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief A piecewise-constant acceleration a controller imposes on a vehicle for a while.
 *
 * From start to switchTime the vehicle accelerates at first, then at second until end (the
 * coordination profile of an RV: -2 m/s^2 for 1 s, then 0, i.e. constant speed). A stepper
 * applies a phase at the steps whose time t satisfies boundary <= t < next boundary, times
 * within TIME_TOLERANCE counting as equal: a 1 s phase is exactly 10 steps of 0.1 s wherever
 * it starts, on the step grid or between two steps. The vehicle
 * still brakes harder if its own car-following model demands it (it never drives into its
 * leader) and it does not change lanes while the profile is active.
 */
struct AccelerationProfile
{
    /**
     * Phase boundaries closer than this to a step time count as on it [s]. Step times are
     * k dt and a start time comes from another clock (the simulator's, or a sum such as
     * start + 1 s), so both can be an ulp off the grid; without the tolerance the 1 s phase
     * lasted 9 or 11 steps of 0.1 s for some start times instead of 10.
     */
    static constexpr double TIME_TOLERANCE = 1e-9;

    bool active = false;     //!< whether the profile applies
    double start = 0.0;      //!< start time [s]
    double switchTime = 0.0; //!< end of the first phase [s]
    double end = 0.0;        //!< release time [s]
    double first = 0.0;      //!< acceleration of the first phase [m/s^2]
    double second = 0.0;     //!< acceleration of the second phase [m/s^2]

    /**
     * \param t time [s]
     * \return the imposed acceleration at t (only meaningful while IsActiveAt(t))
     */
    double At(double t) const
    {
        return t < switchTime - TIME_TOLERANCE ? first : second;
    }

    /**
     * \param t time [s]
     * \return true if the profile applies at t
     */
    bool IsActiveAt(double t) const
    {
        return active && t >= start - TIME_TOLERANCE && t < end - TIME_TOLERANCE;
    }

    /**
     * \param t time [s]
     * \return true if the profile is over at t (released at the end of that step)
     */
    bool HasEndedAt(double t) const
    {
        return t >= end - TIME_TOLERANCE;
    }

    /**
     * \brief The RV profile of the study: decelerate, then hold the speed.
     * \param start start time [s]
     * \param decel acceleration of the first phase (negative) [m/s^2]
     * \param decelDuration duration of the first phase [s]
     * \param end release time [s]
     * \return the profile
     */
    static AccelerationProfile DecelerateThenHold(double start,
                                                  double decel,
                                                  double decelDuration,
                                                  double end)
    {
        AccelerationProfile p;
        p.active = true;
        p.start = start;
        p.switchTime = start + decelDuration;
        p.end = end;
        p.first = decel;
        p.second = 0.0;
        return p;
    }
};

} // namespace ns3

#endif /* INTENT_SHARING_ACCELERATION_PROFILE_H */
