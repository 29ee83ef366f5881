/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_KINEMATIC_HISTORY_H
#define INTENT_SHARING_KINEMATIC_HISTORY_H

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The recent speeds of every vehicle, as a sensor or a CAM receiver would have them,
 * and least-squares acceleration estimates from them.
 *
 * Speeds are recorded at a fixed period into a ring buffer per vehicle; the acceleration of a
 * vehicle is the slope of the least-squares line through its last samples (Eigen). A
 * vehicle's estimate needs at least two samples.
 */
class KinematicHistory
{
  public:
    /**
     * \param vehicles number of vehicles (identifiers 0..vehicles-1)
     * \param samples samples kept per vehicle (>= 2)
     * \param period time between samples [s]
     */
    void Reset(uint32_t vehicles, uint32_t samples, double period);

    /**
     * \brief Records the speeds of all vehicles at one sample time.
     * \param speeds speeds indexed by vehicle identifier [m/s]
     */
    void Record(const std::vector<double>& speeds);

    /**
     * \brief Records one speed sample of one vehicle (call Advance() after the last vehicle).
     * \param id vehicle identifier
     * \param speed speed [m/s]
     */
    void Set(uint32_t id, double speed);

    /// \brief Ends a sample time.
    void Advance();

    /**
     * \param id vehicle identifier
     * \return the estimated acceleration [m/s^2] (0 until two samples exist)
     */
    double EstimateAcceleration(uint32_t id) const;

    /// \return samples recorded so far (saturates at the buffer size)
    uint32_t GetSamples() const
    {
        return m_filled;
    }

  private:
    uint32_t m_vehicles = 0;    //!< vehicles
    uint32_t m_capacity = 10;   //!< samples per vehicle
    double m_period = 0.1;      //!< sample period [s]
    uint32_t m_head = 0;        //!< next slot
    uint32_t m_filled = 0;      //!< valid samples
    std::vector<double> m_data; //!< [slot * vehicles + id]
};

} // namespace ns3

#endif /* INTENT_SHARING_KINEMATIC_HISTORY_H */
