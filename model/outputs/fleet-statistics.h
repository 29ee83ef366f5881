/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_FLEET_STATISTICS_H
#define INTENT_SHARING_FLEET_STATISTICS_H

#include "ns3/traffic-state.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Traffic figures of a mixed fleet, per vehicle class (car, truck) and equipment (with
 * or without the MSCM service): vehicles, time on the road, mean speed and lane changes, over
 * the steps sampled (e.g. after the warm-up). Obstacles are left out. Plain C++.
 */
class FleetStatistics
{
  public:
    /// The figures of one group.
    struct Group
    {
        VehicleParams::Class vehicleClass = VehicleParams::CAR; //!< car or truck
        bool equipped = false;                                  //!< with the MSCM service
        uint32_t vehicles = 0;                                  //!< vehicles in the group
        uint64_t samples = 0;                                   //!< vehicle-steps sampled
        double speedSum = 0.0;                                  //!< sum of their speeds [m/s]
        uint64_t laneChanges = 0;                               //!< lane changes counted

        /// \param timeStep the traffic's step [s] \return vehicle-hours sampled [h]
        double VehicleHours(double timeStep) const
        {
            return samples * timeStep / 3600.0;
        }

        /// \return mean speed over the samples [m/s] (0 without samples)
        double MeanSpeed() const
        {
            return samples ? speedSum / samples : 0.0;
        }
    };

    /**
     * \param state the traffic (its vehicles' classes)
     * \param equipped by vehicle identifier, 1 if equipped (empty: every vehicle)
     */
    FleetStatistics(const TrafficState& state, const std::vector<uint8_t>& equipped);

    /// \param state the traffic at the end of a step: one sample per vehicle
    void Sample(const TrafficState& state);

    /// \param id identifier of a vehicle that changed lanes
    void CountLaneChange(uint32_t id);

    /// \return the groups with at least one vehicle: cars then trucks, unequipped first
    std::vector<Group> GetGroups() const;

  private:
    /// \param c class \param equipped equipment \return group index
    static uint32_t IndexOf(VehicleParams::Class c, bool equipped)
    {
        return (c == VehicleParams::TRUCK ? 2 : 0) + (equipped ? 1 : 0);
    }

    std::array<Group, 4> m_groups;        //!< car/truck x unequipped/equipped
    std::vector<uint8_t> m_groupOf;       //!< by identifier: group index, or NONE (obstacle)
    static constexpr uint8_t NONE = 0xff; //!< no group
};

} // namespace ns3

#endif /* INTENT_SHARING_FLEET_STATISTICS_H */
