/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_VEHICLE_PERCEPTION_H
#define INTENT_SHARING_VEHICLE_PERCEPTION_H

#include "lane-change-trigger.h"

#include "ns3/highway-traffic.h"
#include "ns3/intent-store.h"
#include "ns3/object.h"
#include "ns3/ptr.h"
#include "ns3/traffic-state.h"
#include "ns3/trajectory-predictor.h"

#include <cstdint>
#include <vector>

namespace ns3
{

class MscmAgent;

/**
 * \ingroup intent-sharing
 * \brief Everything one vehicle may know of the others, and the only way its decisions (the
 * trigger's pre-filter and predictor input, the HV's "still beneficial" check, the
 * separation rule) see them.
 *
 * - Its sensors' view (GetSensedView): a TrafficState holding the vehicle itself (its full
 *   knowledge of itself) and, within SensorRange along the road in its direction, the
 *   nearest vehicle ahead and the two nearest behind in every lane, and stopped obstacles:
 *   position, speed, lane and class (length), each with its station identifier, as CAM/BSM
 *   awareness fused with the sensor track gives them (so the RV a trigger picks is a station
 *   the HV has identified, not a simulator index). Not their desired speed (the class
 *   default, unless NeighbourModel=true-values), decision phase, imposed profile or plan.
 * - The Intents it received (GetIntents).
 * - The coordinations it heard of (IsCoordinationNear, SeparationMode=heard), or every active
 *   one (SeparationMode=oracle, the simulator's view).
 * The oracle reads (SeparationMode=oracle, NeighbourModel=true-values, the `intent`
 * predictor's simulator window through GetWorld) are named options of this object only.
 */
class VehiclePerception : public Object
{
  public:
    /// What a vehicle knows of other coordinations for the separation rule.
    enum SeparationMode
    {
        ORACLE = 0, //!< every active coordination (the simulator's view)
        HEARD = 1,  //!< only those it heard of over the air
    };

    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    VehiclePerception();
    ~VehiclePerception() override;

    /**
     * \brief Binds the perception to its vehicle.
     * \param traffic the traffic (the world the sensors look at)
     * \param vehicle the vehicle identifier
     */
    void Setup(Ptr<const HighwayTraffic> traffic, uint32_t vehicle);

    /// \param agent the vehicle's protocol logic (its memory of coordinations heard of)
    void SetAgent(const MscmAgent* agent);

    /// \param hosts the HVs of the active coordinations (oracle separation; must outlive this)
    void SetActiveHosts(const std::vector<uint32_t>* hosts);

    /// \return the sensor range [m]
    double GetSensorRange() const
    {
        return m_sensorRange;
    }

    /// \return what the vehicle assumes of its neighbours' driving model
    LaneChangeTrigger::NeighbourModel GetNeighbourModel() const
    {
        return m_neighbourModel;
    }

    /**
     * \brief Which vehicles have the MSCM service: those whose messages carry a station
     * identifier (CAM/BSM awareness, Intents), as the sensed view's identifiers do.
     * \param equipped by vehicle identifier, 1 if equipped; null: every vehicle (the pointee
     * must outlive the perception's use)
     */
    void SetEquipped(const std::vector<uint8_t>* equipped)
    {
        m_equipped = equipped;
    }

    /// \return by vehicle identifier, 1 if equipped; null: every vehicle
    const std::vector<uint8_t>* GetEquipped() const
    {
        return m_equipped;
    }

    /// \return the separation mode
    SeparationMode GetSeparationMode() const
    {
        return m_separationMode;
    }

    /**
     * \return the sensors' view now (rebuilt once per traffic step); the vehicle's index in it
     * is GetSelfIndex()
     */
    const TrafficState& GetSensedView();

    /// \return the vehicle's index in GetSensedView()
    uint32_t GetSelfIndex();

    /**
     * \brief The simulator's world, for the `intent` predictor's window only (an oracle
     * option, named as such).
     * \return the traffic state
     */
    const TrafficState& GetWorld() const;

    /**
     * \param predictor a predictor
     * \return what it predicts from: the world if it reads the world itself
     * (TrajectoryPredictor::ReadsWorld), else the sensors' view
     */
    const TrafficState& GetInputFor(const TrajectoryPredictor& predictor);

    /// \return the Intents the vehicle received
    IntentStore& GetIntents()
    {
        return m_intents;
    }

    /// \return the Intents the vehicle received
    const IntentStore& GetIntents() const
    {
        return m_intents;
    }

    /**
     * \brief The separation rule's knowledge: a coordination within \p separation of the
     * vehicle, as SeparationMode says.
     * \param separation the distance [m]
     * \param now current time [s]
     * \return true if one is known to be that near
     */
    bool IsCoordinationNear(double separation, double now) const;

  protected:
    void DoDispose() override;

  private:
    /// \brief Builds the sensors' view of the current step.
    void Sense();

    Ptr<const HighwayTraffic> m_traffic;                //!< the world
    uint32_t m_vehicle = 0;                             //!< vehicle identifier
    const MscmAgent* m_agent = nullptr;                 //!< coordinations heard of
    const std::vector<uint32_t>* m_hosts = nullptr;     //!< active HVs (oracle)
    const std::vector<uint8_t>* m_equipped = nullptr;   //!< equipped by identifier (null: all)
    IntentStore m_intents;                              //!< Intents received
    TrafficState m_view;                                //!< sensors' view
    uint32_t m_self = 0;                                //!< the vehicle's index in m_view
    uint64_t m_viewStep = UINT64_MAX;                   //!< the step m_view shows
    double m_viewTime = -1.0;                           //!< the time m_view shows [s]
    std::vector<uint32_t> m_members;                    //!< scratch: world indices in the view
    double m_sensorRange;                               //!< sensor range [m]
    LaneChangeTrigger::NeighbourModel m_neighbourModel; //!< neighbours' driving model
    SeparationMode m_separationMode;                    //!< separation rule's knowledge
};

} // namespace ns3

#endif /* INTENT_SHARING_VEHICLE_PERCEPTION_H */
