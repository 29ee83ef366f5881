/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_INTENT_V2X_PREDICTOR_H
#define INTENT_SHARING_INTENT_V2X_PREDICTOR_H

#include "intent-store.h"
#include "trajectory-predictor.h"

#include "ns3/mscm-message.h"
#include "ns3/traffic-state.h"
#include "ns3/traffic-stepper.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Over-the-air intent sharing ("intent-v2x"): the ego's forecast, and its own planned
 * trajectory, from what the ego knows: itself, its sensors' view of its immediate neighbours
 * and the Intents it received.
 *
 * A window TrafficState holds the ego (its full state: parameters, lane-change phase, imposed
 * profile, directed lane), the vehicles of TrajectoryPredictor::NearestNeighbours (position,
 * speed, lane, class; the class's default parameters) and every vehicle of the ego's direction
 * whose fresh Intent (at most maxIntentAge old) it holds and that lies up to dPred ahead (and
 * the first beyond, per lane) or among the `behind` nearest behind in its lane. The traffic's
 * own TrafficStepper then drives the ego; heard vehicles are put where their Intents say after
 * every step, sensed-but-unheard ones keep their speed and lane (the baseline's assumption).
 * The ego's trajectory is its plan (Plan), what its Intents carry: plans built from the plans
 * it received. Allocation-free after the first calls.
 */
class IntentV2xPredictor : public TrajectoryPredictor
{
  public:
    /// Settings.
    struct Config
    {
        double dPred = 500.0;      //!< window ahead of the ego [m]
        uint32_t behind = 2;       //!< heard vehicles kept behind the ego in each lane
        double maxIntentAge = 1.5; //!< an older Intent is ignored [s]
        /// Sensed neighbours farther than this are not seen [m] (in a run: the ego's
        /// VehiclePerception SensorRange)
        double sensorRange = std::numeric_limits<double>::infinity();
        /// A vehicle both sensed and heard: its Intent's trajectory, shifted so that it starts
        /// at the sensed position and speed (true), or the Intent alone (false).
        bool anchorToSensors = true;
    };

    /**
     * \brief Default settings.
     * \param stepper the traffic's stepper: its settings are read at every prediction, so it
     * must outlive the predictor
     */
    explicit IntentV2xPredictor(const TrafficStepper& stepper);

    /**
     * \param stepper the traffic's stepper (must outlive the predictor)
     * \param config settings (std::invalid_argument if out of range)
     */
    IntentV2xPredictor(const TrafficStepper& stepper, const Config& config);

    const char* GetName() const override
    {
        return "intent-v2x";
    }

    bool ReadsWorld() const override
    {
        return true;
    }

    /// \return the settings
    const Config& GetConfig() const
    {
        return m_config;
    }

    /// \param config settings (std::invalid_argument if out of range)
    void SetConfig(const Config& config);

    /**
     * \brief The Intents the next Predict or Plan may use: the ego's own store.
     * \param store the ego's received Intents (nullptr: none); must stay valid until then
     */
    void SetStore(const IntentStore* store)
    {
        m_store = store;
    }

    /// \return the store in use
    const IntentStore* GetStore() const
    {
        return m_store;
    }

    void Predict(const TrafficState& world,
                 uint32_t ego,
                 double horizon,
                 PredictedScene& scene) override;

    /**
     * \brief Intent age at use: after every Predict (not Plan), called once per Intent the
     * forecast followed with its age, the state's time minus the Intent's timestamp.
     * \param observer the callback (empty: none)
     */
    void SetAgeObserver(std::function<void(double)> observer)
    {
        m_ageObserver = std::move(observer);
    }

    /**
     * \brief The ego's planned trajectory (what its Intents carry), from the same computation
     * as Predict.
     * \param world the traffic state now (only the ego and its sensed neighbours are read)
     * \param ego the ego's index in world
     * \param horizon how far ahead [s]
     * \param pointInterval time between points [s] (> 0)
     * \param out the points at now, now + pointInterval, ... up to now + horizon (cleared
     * first): times on the state's clock, positions unwrapped (continuous across the seam,
     * the first in [0, L))
     * \param ahead the plan's approximation: at most this many vehicles of the window kept
     * ahead of the ego in each lane, the nearest (0: the whole window, as Predict)
     */
    void Plan(const TrafficState& world,
              uint32_t ego,
              double horizon,
              double pointInterval,
              std::vector<MscmTrajectoryPoint>& out,
              uint32_t ahead = 0);

    /**
     * \brief Samples the ego's trajectory of a scene as Intent points (Plan without a new
     * prediction, when the scene of the trigger check is at hand).
     * \param scene a scene with the ego
     * \param horizon how far ahead [s]
     * \param pointInterval time between points [s] (> 0)
     * \param out the points (cleared first)
     */
    static void SampleEgo(const PredictedScene& scene,
                          double horizon,
                          double pointInterval,
                          std::vector<MscmTrajectoryPoint>& out);

    /// \return the number of vehicles in the last window (ego included)
    uint32_t GetLastWindowSize() const
    {
        return m_window.GetN();
    }

    /// \return how many vehicles of the last window followed an Intent
    uint32_t GetLastHeard() const
    {
        return m_lastHeard;
    }

    /// \return how many vehicles of the last window were sensed but not heard
    uint32_t GetLastSensedOnly() const
    {
        return m_lastSensedOnly;
    }

  private:
    /// A vehicle the ego knows of, as it knows it now.
    struct Candidate
    {
        uint32_t id;                  //!< vehicle identifier
        uint32_t type;                //!< class (type index)
        uint32_t lane;                //!< lane within the direction
        double s;                     //!< position on the road [m]
        double v;                     //!< speed [m/s]
        double a;                     //!< acceleration [m/s^2]
        double d;                     //!< signed distance ahead of the ego [m]
        bool sensed;                  //!< seen by the ego's sensors
        bool keep;                    //!< selected for the window
        const ReceivedIntent* intent; //!< its Intent, or nullptr
        double ds;                    //!< sensed minus the Intent's position now [m]
        double dv;                    //!< sensed minus the Intent's speed now [m/s]
    };

    /// \brief Gathers and selects the candidates of one ego.
    void Select(const TrafficState& world, uint32_t ego);

    /**
     * \brief Keeps, of the selected candidates ahead of the ego, the `ahead` nearest in each
     * lane (distance, then identifier).
     * \param ahead how many per lane (> 0)
     * \param lanes lanes per direction
     */
    void KeepNearestAhead(uint32_t ahead, uint32_t lanes);

    /// \brief Sorts m_order (candidates all ahead of the ego, or all behind it) by lane and
    /// distance, nearest first, and sets m_rank to each one's rank in its lane.
    void RankNearestPerLane();

    /**
     * \brief Predict(), recording every window vehicle or the ego alone.
     * \param world the traffic state now
     * \param ego the ego's index in world
     * \param horizon how far ahead [s]
     * \param scene the scene to fill
     * \param egoOnly record the ego's trajectory only (Plan)
     * \param ahead as Plan's (0: the whole window)
     */
    void Forecast(const TrafficState& world,
                  uint32_t ego,
                  double horizon,
                  PredictedScene& scene,
                  bool egoOnly,
                  uint32_t ahead = 0);

    /// Where a heard vehicle's Intent puts it at one step (anchoring offsets applied).
    struct Snap
    {
        double s;      //!< position, unwrapped [m]
        double v;      //!< speed [m/s]
        double a;      //!< acceleration [m/s^2]
        uint32_t lane; //!< the Intent's lane
    };

    /**
     * \brief Where every heard vehicle's Intent puts it after each step of the forecast,
     * computed before the stepping.
     * \param step0 the window's step count at the start
     * \param steps the steps of the forecast
     */
    void Tabulate(uint64_t step0, uint32_t steps);

    /**
     * \brief Where a heard vehicle's Intent puts it at a time.
     * \param in its Intent
     * \param i its window index
     * \param t the time [s]
     * \param out the result
     */
    void SnapOne(const ReceivedIntent* in, uint32_t i, double t, Snap& out) const;

    /**
     * \brief Puts the heard vehicles where their Intents say at the window's time (positions,
     * speeds, accelerations; lane order restored) and notes their lanes.
     * \param k the steps taken since the start of the forecast, minus one (Tabulate's row)
     */
    void SnapKinematics(uint32_t k);

    /**
     * \brief Moves heard vehicles to the lanes noted by the last SnapKinematics(), in order.
     * \param heard their window indices (m_heardBelow or m_heardAbove)
     */
    void SnapLanes(const std::vector<uint32_t>& heard);

    const TrafficStepper* m_source;              //!< the traffic's stepper
    TrafficStepper m_stepper;                    //!< same model, own scratch space
    Config m_config;                             //!< settings
    const IntentStore* m_store = nullptr;        //!< the ego's received Intents
    TrafficState m_window;                       //!< the forecast world
    std::vector<Candidate> m_candidates;         //!< scratch: known vehicles
    std::vector<uint32_t> m_order;               //!< scratch: candidate indices
    std::vector<uint32_t> m_rank;                //!< scratch: rank in its lane of each m_order
    std::vector<uint32_t> m_sensed;              //!< scratch: sensed neighbours (world indices)
    std::vector<uint32_t> m_edge;                //!< scratch: per lane, first heard beyond dPred
    std::vector<uint32_t> m_egoOnly;             //!< scratch: {ego}
    std::vector<const ReceivedIntent*> m_follow; //!< per window vehicle: its Intent or nullptr
    std::vector<uint32_t> m_heard;               //!< window indices of the heard vehicles
    std::vector<double> m_futureTime;            //!< Tabulate: the window's time at each step
    std::vector<Snap> m_future;                  //!< Tabulate: [step][heard vehicle]
    uint32_t m_laneBase = 0;                     //!< global index of the ego direction's lane 0
    std::vector<double> m_offsetS;      //!< per window vehicle: position anchoring offset [m]
    std::vector<double> m_offsetV;      //!< per window vehicle: speed anchoring offset [m/s]
    double m_t0 = 0.0;                  //!< time of the prediction [s]
    std::vector<uint32_t> m_snapLane;   //!< per window vehicle: its Intent's lane now
    std::vector<uint8_t> m_placed;      //!< per window vehicle: 1 if heard (put in place each step)
    std::vector<uint32_t> m_heardBelow; //!< m_heard with identifiers below the ego's, in order
    std::vector<uint32_t> m_heardAbove; //!< m_heard with identifiers above the ego's, in order
    PredictedScene m_planScene;         //!< scratch scene of Plan
    uint32_t m_lastHeard = 0;           //!< heard vehicles in the last window
    uint32_t m_lastSensedOnly = 0;      //!< sensed-only vehicles in the last window
    std::function<void(double)> m_ageObserver; //!< Intent ages at use (empty: none)
};

} // namespace ns3

#endif /* INTENT_SHARING_INTENT_V2X_PREDICTOR_H */
