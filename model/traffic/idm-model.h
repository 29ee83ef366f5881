/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_IDM_MODEL_H
#define INTENT_SHARING_IDM_MODEL_H

#include <cmath>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000) in closed form.
 *
 * dv/dt = a [1 - (v/v0)^delta - (s_star/s)^2] with the desired gap
 * s_star = s0 + max(0, v T + v dv / (2 sqrt(a b))), dv = v - v_leader the approach rate and
 * s the bumper-to-bumper gap. Plain C++; the traffic stepper evaluates the same expression
 * over whole arrays.
 */
class IdmModel
{
  public:
    /**
     * \brief Desired dynamic gap s_star.
     * \param v own speed [m/s]
     * \param dv approach rate v - v_leader [m/s]
     * \param T time gap [s]
     * \param a maximum acceleration [m/s^2]
     * \param b comfortable deceleration [m/s^2]
     * \param s0 minimum gap [m]
     * \return s_star [m]
     */
    static double DesiredGap(double v, double dv, double T, double a, double b, double s0)
    {
        double dyn = v * T + v * dv / (2.0 * std::sqrt(a * b));
        return s0 + (dyn > 0.0 ? dyn : 0.0);
    }

    /**
     * \brief Free-road term a [1 - (v/v0)^delta].
     * \param v own speed [m/s]
     * \param v0 desired speed [m/s]
     * \param a maximum acceleration [m/s^2]
     * \param delta acceleration exponent
     * \return the acceleration on a free road [m/s^2]
     */
    static double FreeAcceleration(double v, double v0, double a, double delta)
    {
        double r = v / v0;
        double p = delta == 4.0 ? (r * r) * (r * r) : std::pow(r, delta);
        return a * (1.0 - p);
    }

    /**
     * \brief IDM acceleration behind a leader.
     * \param v own speed [m/s]
     * \param gap bumper-to-bumper gap to the leader [m] (> 0)
     * \param dv approach rate v - v_leader [m/s]
     * \param v0 desired speed [m/s]
     * \param T time gap [s]
     * \param a maximum acceleration [m/s^2]
     * \param b comfortable deceleration [m/s^2]
     * \param s0 minimum gap [m]
     * \param delta acceleration exponent
     * \return dv/dt [m/s^2]
     */
    static double Acceleration(double v,
                               double gap,
                               double dv,
                               double v0,
                               double T,
                               double a,
                               double b,
                               double s0,
                               double delta = 4.0)
    {
        double ratio = DesiredGap(v, dv, T, a, b, s0) / (gap > 1e-3 ? gap : 1e-3);
        return FreeAcceleration(v, v0, a, delta) - a * ratio * ratio;
    }

    /**
     * \brief Steady-state gap s_e(v) = (s0 + v T) / sqrt(1 - (v/v0)^delta).
     * \param v speed [m/s], 0 <= v < v0
     * \param v0 desired speed [m/s]
     * \param T time gap [s]
     * \param s0 minimum gap [m]
     * \param delta acceleration exponent
     * \return the equilibrium gap [m]
     */
    static double EquilibriumGap(double v, double v0, double T, double s0, double delta = 4.0);

    /**
     * \brief Inverse of EquilibriumGap: the speed at which a gap is in equilibrium.
     * \param gap bumper-to-bumper gap [m]
     * \param v0 desired speed [m/s]
     * \param T time gap [s]
     * \param s0 minimum gap [m]
     * \param delta acceleration exponent
     * \return v_e(gap) in [0, v0) [m/s]
     */
    static double EquilibriumSpeed(double gap, double v0, double T, double s0, double delta = 4.0);
};

} // namespace ns3

#endif /* INTENT_SHARING_IDM_MODEL_H */
