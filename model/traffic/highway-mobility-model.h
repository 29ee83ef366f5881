/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_MOBILITY_MODEL_H
#define INTENT_SHARING_HIGHWAY_MOBILITY_MODEL_H

#include "ns3/mobility-model.h"
#include "ns3/ptr.h"

namespace ns3
{

class HighwayTraffic;

/**
 * \ingroup intent-sharing
 * \brief The mobility of one highway vehicle, read from the traffic state.
 *
 * Position and velocity (not zero: the vehicle's speed along its heading) come from the
 * HighwayTraffic; a lane change fires the CourseChange trace. The position cannot be set: the
 * traffic model owns it.
 */
class HighwayMobilityModel : public MobilityModel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    HighwayMobilityModel();
    ~HighwayMobilityModel() override;

    /**
     * \brief Binds the model to a vehicle.
     * \param traffic the traffic
     * \param id the vehicle identifier
     */
    void SetVehicle(Ptr<HighwayTraffic> traffic, uint32_t id);

    /// \return the vehicle identifier
    uint32_t GetVehicleId() const;

    /// \return the traffic
    Ptr<HighwayTraffic> GetTraffic() const;

    /// \brief Called by the traffic when the vehicle changed lanes.
    void NotifyLaneChange();

  protected:
    void DoDispose() override;

  private:
    Vector DoGetPosition() const override;
    void DoSetPosition(const Vector& position) override;
    Vector DoGetVelocity() const override;

    Ptr<HighwayTraffic> m_traffic; //!< the traffic
    uint32_t m_id;                 //!< vehicle identifier
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_MOBILITY_MODEL_H */
