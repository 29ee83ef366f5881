/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_FLEET_H
#define INTENT_SHARING_MSCM_FLEET_H

#include "coordination-controller.h"
#include "coordination-record.h"

#include "ns3/highway-traffic.h"
#include "ns3/object.h"
#include "ns3/predictor-set.h"
#include "ns3/ptr.h"
#include "ns3/trajectory-predictor.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ns3
{

class IntentV2xPredictor;
class MscmApplication;
class VehiclePerception;

/**
 * \ingroup intent-sharing
 * \brief The equipped vehicles of a run, as one: their applications by vehicle identifier,
 * which vehicles are equipped, the step-synchronous schedule of their timers, trigger checks
 * and Intents, the run's PredictorSet they use in turn, and the HVs of the coordinations in
 * progress (the simulator's view that the `oracle` separation mode reads).
 *
 * After every traffic step the fleet lets each vehicle, in identifier order, (1) run its
 * timers and execution checks, (2) every CheckInterval of the controller its trigger check,
 * (3) its Intent generation. Phase 1 runs for all vehicles before phase 2, so every
 * coordination that ends at a step has ended before anyone checks the separation at that
 * step. MscmHelper::Install creates it; the applications keep it (and the helper); disposed,
 * it leaves the traffic's steps.
 */
class MscmFleet : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    MscmFleet();
    ~MscmFleet() override;

    /**
     * \brief Binds the fleet to the run (the controller already installed on its traffic),
     * builds the predictors from the controller's settings and joins the traffic's steps.
     * \param controller the run's controller
     */
    void Install(Ptr<CoordinationController> controller);

    /// \return the run's controller
    Ptr<CoordinationController> GetController() const
    {
        return m_controller;
    }

    /**
     * \brief Registers the application of vehicle `id` (MscmApplication::Setup does this).
     * \param id vehicle identifier
     * \param app its application
     */
    void AddApplication(uint32_t id, Ptr<MscmApplication> app);

    /**
     * \param id vehicle identifier
     * \return its application, or null (a vehicle without one: the obstacle, unequipped)
     */
    Ptr<MscmApplication> GetApplication(uint32_t id) const;

    /**
     * \brief Which vehicles carry the MSCM service (MscmHelper sets it at Install, from its
     * penetration rate). Unequipped vehicles send nothing and are neither HV nor RV; the
     * `intent` predictor moves them as its window's edge (it has no plan of theirs).
     * \param equipped by vehicle identifier, 1 if equipped (empty: every vehicle)
     */
    void SetEquipped(const std::vector<uint8_t>& equipped);

    /// \return by vehicle identifier, 1 if equipped (empty: every vehicle)
    const std::vector<uint8_t>& GetEquipped() const
    {
        return m_equipped;
    }

    /**
     * \param perception the ego's perception (its Intents, its sensor range)
     * \return the predictor the ego uses, set up with what the ego knows
     */
    TrajectoryPredictor& GetPredictorFor(const VehiclePerception& perception);

    /**
     * \param perception the ego's perception (its Intents, its sensor range)
     * \return the controller's shadow predictor, set up with what the ego knows (null
     * without a shadow); its own instances, so that it changes nothing the run computes
     */
    TrajectoryPredictor* GetShadowPredictorFor(const VehiclePerception& perception);

    /**
     * \param perception the vehicle's perception (its Intents, its sensor range)
     * \return the intent-v2x planner the vehicle computes its own planned trajectory with
     */
    IntentV2xPredictor& GetPlannerFor(const VehiclePerception& perception);

    /// \return the name of the predictor of the trigger checks
    std::string GetPredictorName() const;

    /**
     * \brief Marks the predictions that follow as counterfactual (a check the separation rule
     * skipped, evaluated only to be counted): they record no Intent age.
     * \param on true while such a check runs
     */
    void SetCounterfactual(bool on)
    {
        m_counterfactual = on;
    }

    /// \param r a coordination that starts (its HV sent the first Request)
    void NotifyStarted(const CoordinationRecord& r);

    /// \param r a coordination that ended
    void NotifyEnded(const CoordinationRecord& r);

    /// \return the coordinations in progress, as their HVs hold them now, in order of start
    std::vector<CoordinationRecord> GetActive() const;

    /// \return the HVs of the coordinations in progress (what an oracle separation reads)
    const std::vector<uint32_t>& GetActiveHosts() const
    {
        return m_activeHosts;
    }

    /**
     * \brief Counts, for the controller's Intent delivery by distance, the vehicles with an
     * application around a sender.
     * \param sender the sender's identifier
     */
    void CountIntentAudience(uint32_t sender);

  protected:
    void DoDispose() override;

  private:
    /// \brief After every traffic step.
    void OnStep(Ptr<const HighwayTraffic> traffic);

    Ptr<CoordinationController> m_controller;        //!< the run's records and counters
    Ptr<HighwayTraffic> m_traffic;                   //!< the traffic
    std::unique_ptr<PredictorSet> m_predictors;      //!< the run's predictors
    std::unique_ptr<PredictorSet> m_shadow;          //!< the shadow predictor's (or null)
    std::vector<Ptr<MscmApplication>> m_apps;        //!< by vehicle identifier
    std::vector<uint8_t> m_equipped;                 //!< by identifier (empty: all)
    std::vector<uint32_t> m_activeHosts;             //!< HVs of coordinations in progress
    std::vector<CoordinationRecord> m_activeRecords; //!< their records at the start
    bool m_counterfactual = false;                   //!< SetCounterfactual
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_FLEET_H */
