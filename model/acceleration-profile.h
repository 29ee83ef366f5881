/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#ifndef INTENT_SHARING_ACCELERATION_PROFILE_H
#define INTENT_SHARING_ACCELERATION_PROFILE_H

namespace ns3
{

/**
 * \brief A piecewise-constant acceleration a controller imposes on a vehicle for a while.
 *
 * From start to switchTime the vehicle accelerates at first, then at second until end (the
 * coordination profile of an RV: -2 m/s^2 for 1 s, then 0, i.e. constant speed). The vehicle
 * still brakes harder if its own car-following model demands it (it never drives into its
 * leader) and it does not change lanes while the profile is active.
 */
struct AccelerationProfile
{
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
        return t < switchTime ? first : second;
    }

    /**
     * \param t time [s]
     * \return true if the profile applies at t
     */
    bool IsActiveAt(double t) const
    {
        return active && t >= start && t < end;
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
