/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "idm-model.h"

namespace ns3
{

double
IdmModel::EquilibriumGap(double v, double v0, double T, double s0, double delta)
{
    double r = 1.0 - std::pow(v / v0, delta);
    return r > 0.0 ? (s0 + v * T) / std::sqrt(r) : INFINITY;
}

double
IdmModel::EquilibriumSpeed(double gap, double v0, double T, double s0, double delta)
{
    if (gap <= s0)
    {
        return 0.0;
    }
    // s_e(v) is increasing in v: bisection to machine precision.
    double lo = 0.0;
    double hi = v0;
    for (int k = 0; k < 80; ++k)
    {
        double mid = 0.5 * (lo + hi);
        if (EquilibriumGap(mid, v0, T, s0, delta) < gap)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return lo;
}

} // namespace ns3
