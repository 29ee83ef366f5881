/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_TRAFFIC_H
#define INTENT_SHARING_HIGHWAY_TRAFFIC_H

#include "road-geometry.h"
#include "traffic-state.h"
#include "traffic-stepper.h"
#include "vehicle-params.h"

#include "ns3/event-id.h"
#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/random-variable-stream.h"
#include "ns3/traced-callback.h"
#include "ns3/vector.h"

#include <string>
#include <vector>

namespace ns3
{

class HighwayMobilityModel;

/**
 * \ingroup intent-sharing
 * \brief The highway traffic as an ns-3 object: owns the traffic core, populates the road,
 * steps it on the simulator clock and reports what happens.
 *
 * Every tunable is an attribute: road, time step, the IDM and MOBIL parameters of cars and
 * trucks, density, truck share, the obstacle. Vehicles are numbered 0..N-1 (the obstacle, if
 * any, last). A controller imposes acceleration profiles or directs lane changes through
 * ImposeProfile() and SetDirectedLane().
 */
class HighwayTraffic : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    HighwayTraffic();
    ~HighwayTraffic() override;

    /**
     * TracedCallback signature for lane changes.
     * \param [in] id vehicle identifier
     * \param [in] direction direction of travel
     * \param [in] fromLane lane before
     * \param [in] toLane lane after
     * \param [in] directed true if the change was directed by a controller
     */
    typedef void (*LaneChangeTracedCallback)(uint32_t id,
                                             uint32_t direction,
                                             uint32_t fromLane,
                                             uint32_t toLane,
                                             bool directed);

    /**
     * TracedCallback signature for the end of a traffic step.
     * \param [in] traffic the traffic
     */
    typedef void (*StepTracedCallback)(Ptr<const HighwayTraffic> traffic);

    /**
     * \brief Places the vehicles (density, truck share, desired speeds, lanes, obstacle) with
     * this object's random variables. Aborts (NS_ABORT_MSG) with the message of
     * TryPopulate() on impossible values.
     */
    void Populate();

    /**
     * \brief Places hand-made vehicles instead of populating the road (tests, small
     * scenarios): the road and the vehicle classes come from the attributes, identifiers are
     * the positions in the list, type 0 is a car, 1 a truck, 2 the obstacle class.
     * \param vehicles the vehicles
     */
    void Place(const std::vector<TrafficState::VehicleInit>& vehicles);

    /**
     * \return the time on the traffic state's clock now (between two steps too) [s]
     */
    double GetStateTime() const;

    /**
     * \brief The checked alternative to Populate(), for programs that report bad input.
     * \return an empty string on success; else what is wrong (the attribute and the allowed
     * range), and the traffic is left as it was
     */
    std::string TryPopulate();

    /**
     * \brief Assigns fixed random variable streams.
     * \param stream first stream index
     * \return the number of streams used
     */
    int64_t AssignStreams(int64_t stream);

    /// \brief Starts stepping on the simulator clock (first step one time step from now).
    void Start();

    /// \brief Stops stepping.
    void Stop();

    /// \return the number of vehicles (obstacle included)
    uint32_t GetNVehicles() const;

    /// \return the identifier of the obstacle, or TrafficState::NONE
    uint32_t GetObstacleId() const
    {
        return m_obstacleId;
    }

    /// \return the traffic state (identifiers equal indices in it)
    const TrafficState& GetState() const
    {
        return m_state;
    }

    /// \return the stepper
    const TrafficStepper& GetStepper() const
    {
        return m_stepper;
    }

    /**
     * \brief The state itself, for a controller that imposes profiles and directs lane
     * changes in state time (CoordinationController). Others use the const accessor.
     * \return the traffic state
     */
    TrafficState& GetControlState()
    {
        return m_state;
    }

    /**
     * \brief Sets what "beneficial" means for directed lane changes (it must match the
     * trigger's definition).
     * \param benefit the definition
     */
    void SetDirectedBenefit(MobilModel::Benefit benefit);

    /// \return the road
    const RoadGeometry& GetRoad() const
    {
        return m_state.GetRoad();
    }

    /// \return the time step
    Time GetTimeStep() const;

    /**
     * \param a a vehicle identifier
     * \param b another
     * \return their distance now (minimum image along the road, lateral offset of their
     * lanes) [m]
     */
    double GetDistance(uint32_t a, uint32_t b) const;

    /// A vehicle's place on the road's plane: its x along the road, its lane's y [m].
    struct PlanePoint
    {
        double x; //!< along the road [m]
        double y; //!< lateral, the lane's centre [m]
    };

    /**
     * \param id a vehicle identifier
     * \return where it is now on the road's plane
     */
    PlanePoint GetPlanePoint(uint32_t id) const;

    /**
     * \param a a point of GetPlanePoint (e.g. a sender's, taken once for many receivers)
     * \param b a vehicle identifier
     * \return GetDistance of a's vehicle and b, to the bit
     */
    double GetDistance(const PlanePoint& a, uint32_t b) const;

    /**
     * \param id vehicle identifier
     * \return its Cartesian position now (between steps: moved on at its speed)
     */
    Vector GetPosition(uint32_t id) const;

    /**
     * \param id vehicle identifier
     * \return its Cartesian velocity now
     */
    Vector GetVelocity(uint32_t id) const;

    /**
     * \brief Imposes an acceleration profile on a vehicle (times on the simulator clock).
     * \param id vehicle identifier
     * \param profile the profile
     */
    void ImposeProfile(uint32_t id, const AccelerationProfile& profile);

    /**
     * \param id vehicle identifier
     */
    void ReleaseProfile(uint32_t id);

    /**
     * \brief Directs a vehicle to change to a lane as soon as that is safe and beneficial.
     * \param id vehicle identifier
     * \param lane target lane, or -1 to release
     */
    void SetDirectedLane(uint32_t id, int32_t lane);

    /**
     * \brief Registers the mobility model of a vehicle (for course-change notifications).
     * \param id vehicle identifier
     * \param model the model
     */
    void SetMobilityModel(uint32_t id, Ptr<HighwayMobilityModel> model);

    /// \return the total number of lane changes so far
    uint64_t GetLaneChangeCount() const
    {
        return m_laneChanges;
    }

    /// \return seam crossings per global lane since the last ResetCounters()
    const std::vector<uint64_t>& GetCrossings() const
    {
        return m_stepper.GetCrossings();
    }

    /// \brief Sets the lane-change and seam-crossing counters to zero (end of a warm-up).
    void ResetCounters();

    /**
     * \brief The run-time safety invariant: overlapping pairs of vehicles of a lane seen by
     * the steps since the population (not reset by ResetCounters). A debug build
     * (NS3_ASSERT_ENABLE) stops at the first; 0 in a valid run.
     * \return the count (TrafficStepper::GetOverlapCount)
     */
    uint64_t GetOverlapCount() const
    {
        return m_stepper.GetOverlapCount();
    }

    /// \return a sentence naming the first overlap and when it happened (or "no overlap")
    std::string DescribeFirstOverlap() const;

    /**
     * \param id vehicle identifier
     * \return the vehicle's class parameters
     */
    const VehicleParams& GetParams(uint32_t id) const
    {
        return m_state.GetParams(id);
    }

  protected:
    void DoDispose() override;

  private:
    /// \brief One traffic step, then the next is scheduled.
    void DoStep();

    /// \return the type table built from the attributes
    std::vector<VehicleParams> BuildTypes() const;

    /// \return the stepper settings built from the attributes
    TrafficStepper::Config BuildConfig() const;

    TrafficState m_state;                  //!< the traffic core state
    TrafficStepper m_stepper;              //!< the driving model
    EventId m_event;                       //!< next step
    Time m_origin;                         //!< simulator time of state time 0
    mutable Time m_elapsedAt;              //!< simulator time at which m_elapsed was computed
    mutable double m_elapsed;              //!< (m_elapsedAt - m_origin) in seconds
    uint32_t m_obstacleId;                 //!< obstacle identifier or NONE
    uint64_t m_laneChanges;                //!< lane changes since the last reset
    MobilModel::Benefit m_directedBenefit; //!< benefit of directed lane changes
    std::vector<Ptr<HighwayMobilityModel>> m_models; //!< mobility models by identifier
    Ptr<UniformRandomVariable> m_uniform;            //!< population randomness

    // Road and model settings (attributes).
    double m_length;            //!< road length [m]
    uint32_t m_lanes;           //!< lanes per direction
    uint32_t m_directions;      //!< directions
    double m_laneWidth;         //!< lane width [m]
    double m_medianWidth;       //!< median width [m]
    Time m_timeStep;            //!< dt
    Time m_laneChangeInterval;  //!< MOBIL decision interval
    bool m_keepRight;           //!< keep-right rule
    double m_criticalSpeed;     //!< vCrit [m/s]
    double m_mandatoryDistance; //!< obstacle look-ahead [m]
    double m_mandatoryBias;     //!< obstacle merge incentive [m/s^2]
    double m_mandatorySafe;     //!< b_safe of mandatory merges [m/s^2]
    // Population (attributes).
    double m_density;             //!< vehicles per km per lane
    double m_truckShare;          //!< share of trucks
    double m_speedSpread;         //!< relative spread of the desired speed
    bool m_obstacle;              //!< obstacle scenario
    double m_obstaclePosition;    //!< obstacle position [m]
    uint32_t m_obstacleDirection; //!< obstacle direction
    uint32_t m_obstacleLane;      //!< obstacle lane
    double m_obstacleLength;      //!< obstacle length [m]

    double m_carV0;          //!< car mean desired speed [m/s]
    double m_carT;           //!< car time gap [s]
    double m_carA;           //!< car maximum acceleration [m/s^2]
    double m_carB;           //!< car comfortable deceleration [m/s^2]
    double m_carS0;          //!< car minimum gap [m]
    double m_carLength;      //!< car length [m]
    double m_carP;           //!< car politeness
    double m_carThreshold;   //!< car changing threshold [m/s^2]
    double m_carBias;        //!< car keep-right bias [m/s^2]
    double m_carBSafe;       //!< car safe deceleration [m/s^2]
    uint32_t m_carHighest;   //!< car highest lane allowed
    double m_truckV0;        //!< truck mean desired speed [m/s]
    double m_truckT;         //!< truck time gap [s]
    double m_truckA;         //!< truck maximum acceleration [m/s^2]
    double m_truckB;         //!< truck comfortable deceleration [m/s^2]
    double m_truckS0;        //!< truck minimum gap [m]
    double m_truckLength;    //!< truck length [m]
    double m_truckP;         //!< truck politeness
    double m_truckThreshold; //!< truck changing threshold [m/s^2]
    double m_truckBias;      //!< truck keep-right bias [m/s^2]
    double m_truckBSafe;     //!< truck safe deceleration [m/s^2]
    uint32_t m_truckHighest; //!< truck highest lane allowed

    /// IDM and MOBIL parameters of one class (the defaults of the attributes).
    struct ClassDefaults
    {
        double v0;        //!< mean desired speed [m/s]
        double T;         //!< time gap [s]
        double a;         //!< maximum acceleration [m/s^2]
        double b;         //!< comfortable deceleration [m/s^2]
        double s0;        //!< minimum gap [m]
        double length;    //!< length [m]
        double p;         //!< politeness
        double threshold; //!< changing threshold [m/s^2]
        double bias;      //!< keep-right bias [m/s^2]
        double bSafe;     //!< safe deceleration [m/s^2]
        uint32_t highest; //!< highest lane allowed
    };

    TrafficState::VehicleInit m_pendingObstacle; //!< obstacle awaiting its identifier

    TracedCallback<uint32_t, uint32_t, uint32_t, uint32_t, bool> m_laneChangeTrace; //!< trace
    TracedCallback<Ptr<const HighwayTraffic>> m_stepTrace;                          //!< trace
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_TRAFFIC_H */
