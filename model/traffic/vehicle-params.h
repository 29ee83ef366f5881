/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_VEHICLE_PARAMS_H
#define INTENT_SHARING_VEHICLE_PARAMS_H

#include <cstdint>
#include <limits>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Driver and vehicle parameters of one vehicle class: IDM, MOBIL and geometry.
 *
 * The desired speed given here is the class mean; each vehicle draws its own around it.
 */
struct VehicleParams
{
    /// Vehicle class.
    enum Class : uint8_t
    {
        CAR = 0,      //!< passenger car
        TRUCK = 1,    //!< truck (restricted to the lanes up to HighestLane)
        OBSTACLE = 2, //!< stationary obstacle: never moves, never changes lane
    };

    Class vehicleClass = CAR; //!< class
    double length = 5.0;      //!< vehicle length [m]
    // IDM (Treiber, Hennecke, Helbing 2000)
    double desiredSpeed = 120.0 / 3.6;    //!< v0, class mean [m/s]
    double timeGap = 1.5;                 //!< T [s]
    double maxAcceleration = 1.0;         //!< a [m/s^2]
    double comfortableDeceleration = 1.5; //!< b [m/s^2]
    double minimumGap = 2.0;              //!< s0 [m]
    double exponent = 4.0;                //!< delta
    // MOBIL (Kesting, Treiber, Helbing 2007), asymmetric keep-right variant
    double politeness = 0.2;                                     //!< p
    double changeThreshold = 0.1;                                //!< Delta a_th [m/s^2]
    double keepRightBias = 0.3;                                  //!< Delta a_bias [m/s^2]
    double safeDeceleration = 4.0;                               //!< b_safe [m/s^2]
    uint32_t highestLane = std::numeric_limits<uint32_t>::max(); //!< highest lane index allowed

    /// \return true for the stationary obstacle class
    bool IsObstacle() const
    {
        return vehicleClass == OBSTACLE;
    }
};

} // namespace ns3

#endif /* INTENT_SHARING_VEHICLE_PARAMS_H */
