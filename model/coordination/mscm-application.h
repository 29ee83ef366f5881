/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_APPLICATION_H
#define INTENT_SHARING_MSCM_APPLICATION_H

#include "coordination-controller.h"
#include "mscm-agent.h"
#include "mscm-fleet.h"
#include "vehicle-perception.h"

#include "ns3/application.h"
#include "ns3/intent-store.h"
#include "ns3/mscm-message.h"
#include "ns3/mscm-transport.h"
#include "ns3/nstime.h"
#include "ns3/ptr.h"
#include "ns3/random-variable-stream.h"
#include "ns3/traced-callback.h"

#include <memory>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The J3186 Maneuver Sharing and Coordination service of one vehicle.
 *
 * Runs the vehicle's MscmAgent (HV and RV state machines), its periodic trigger check on its
 * own knowledge, and its Intents by the tracking-trajectories rule: an Intent carrying the
 * vehicle's planned trajectory is sent when the vehicle's actual position or speed deviates
 * from the last Intent sent by more than IntentPositionThreshold or IntentSpeedThreshold, or
 * when IntentInterval has passed. Messages travel through the vehicle's MscmTransport
 * (the ideal channel or an 802.11p device: the application does not know which). Received
 * Intents go to the vehicle's IntentStore (what intent-v2x predicts from); protocol messages
 * to the agent.
 */
class MscmApplication : public Application, private MscmAgent::Actions
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    MscmApplication();
    ~MscmApplication() override;

    /// Whether the vehicle broadcasts Intents (attribute SendIntents).
    enum IntentSending
    {
        INTENTS_AUTO,   //!< on a loaded medium always; else only if the predictor reads them
        INTENTS_ALWAYS, //!< always
        INTENTS_NEVER   //!< never
    };

    /// When the vehicle sends an Intent (attribute IntentPolicy).
    enum IntentPolicy
    {
        /// Tracking trajectories: when the vehicle leaves what its last Intent announced (or
        /// its plan does), and at least every IntentInterval.
        INTENT_TRACKING,
        /// Every IntentPeriod, whatever the vehicle does (the classic fixed-rate rule).
        INTENT_PERIODIC
    };

    /// \return whether this vehicle broadcasts Intents (valid once started)
    bool IsSendingIntents() const
    {
        return m_sendIntents;
    }

    /**
     * TracedCallback signature for messages.
     * \param [in] id the vehicle's identifier
     * \param [in] message the message
     * \param [in] bytes its encoded size
     */
    typedef void (*MessageTracedCallback)(uint32_t id, const MscmMessage& message, uint32_t bytes);

    /**
     * TracedCallback signature for dropped packets and ignored messages.
     * \param [in] id the vehicle's identifier
     * \param [in] reason why
     */
    typedef void (*DropTracedCallback)(uint32_t id, const std::string& reason);

    /**
     * TracedCallback signature for state changes.
     * \param [in] id the vehicle's identifier
     * \param [in] role 0 HV side, 1 RV side
     * \param [in] from previous state (0 awareness, 1 negotiation, 2 execution)
     * \param [in] to new state
     * \param [in] maneuver the maneuver id
     */
    typedef void (*StateTracedCallback)(uint32_t id,
                                        uint8_t role,
                                        uint8_t from,
                                        uint8_t to,
                                        uint32_t maneuver);

    /**
     * \brief Checks the attributes against the traffic's time step: the timers run after
     * every traffic step, so a period shorter than the step cannot be kept.
     * \param step the traffic's time step
     * \return an empty string if consistent, else the attribute, its value and its range
     */
    std::string CheckConfiguration(Time step) const;

    /**
     * \brief Binds the application to its vehicle (before it starts).
     * \param controller the run's controller (traffic, trigger check, records, counters)
     * \param fleet the equipped vehicles (their schedule, the predictors), installed on the
     * controller; the application registers with it
     * \param vehicle the vehicle identifier
     * \param transport the vehicle's transport (set up for this vehicle)
     * \param perception the vehicle's perception (null: one with default attributes)
     */
    void Setup(Ptr<CoordinationController> controller,
               Ptr<MscmFleet> fleet,
               uint32_t vehicle,
               Ptr<MscmTransport> transport,
               Ptr<VehiclePerception> perception = nullptr);

    /**
     * \brief Assigns fixed random streams (the start of the Intent cycle; the transport's).
     * \param stream the stream index
     * \return the number of streams used
     */
    int64_t AssignStreams(int64_t stream);

    /// \return the vehicle identifier
    uint32_t GetVehicleId() const
    {
        return m_vehicle;
    }

    /// \return the transport
    Ptr<MscmTransport> GetTransport() const
    {
        return m_transport;
    }

    /// \return the protocol logic
    const MscmAgent& GetAgent() const
    {
        return *m_agent;
    }

    /// \return the Intents received
    const IntentStore& GetIntentStore() const
    {
        return m_perception->GetIntents();
    }

    /// \return what the vehicle knows of the others
    Ptr<VehiclePerception> GetPerception() const
    {
        return m_perception;
    }

    /// \return Intents sent by this vehicle
    uint64_t GetIntentsSent() const
    {
        return m_intentsSent;
    }

    // Called by the fleet after every traffic step, in vehicle order.

    /// \brief Timers and execution checks.
    void Tick();
    /// \brief The periodic trigger check (the fleet calls it every CheckInterval).
    void CheckTrigger();
    /// \brief The tracking-trajectories rule.
    void TrackIntent();

  protected:
    void DoDispose() override;

  private:
    /**
     * \brief One trigger check of this vehicle on what it knows.
     * \param check the trigger check (the run's or the shadow's)
     * \param predictor its predictor, set up for this vehicle
     * \return the decision (valid until the check's next one)
     */
    const LaneChangeTrigger::Decision& CheckWith(TriggerCheck& check,
                                                 TrajectoryPredictor& predictor);

    /**
     * \brief The shadow predictor's trigger on the check the run's trigger just made
     * (counted in the controller's ShadowCounters).
     * \param shadow the shadow's trigger check
     * \param run the run's decision on this check
     * \param intendedTime the shadow's intended lane-change time (NaN if it did not fire)
     * \return how the shadow's decision compares with the run's
     */
    CoordinationRecord::ShadowAgreement CheckShadow(TriggerCheck& shadow,
                                                    const LaneChangeTrigger::Decision& run,
                                                    double& intendedTime);

    void StartApplication() override;
    void StopApplication() override;

    // MscmAgent::Actions
    void Send(const MscmMessage& m) override;
    void ImposeProfile(const AccelerationProfile& profile) override;
    void ReleaseProfile() override;
    void SetDirectedLane(int32_t lane) override;
    bool IsStillBeneficial(uint32_t lane) override;
    void StateChanged(MscmAgent::Role role,
                      MscmAgent::State from,
                      MscmAgent::State to,
                      uint32_t maneuverId) override;
    void Ended(const CoordinationRecord& record) override;
    void Ignored(const MscmMessage& m, MscmStatistics::Ignored why) override;

    /// \return what the vehicle knows of itself now
    MscmAgent::Self GetSelf() const;
    /// \return the current time on the traffic's clock [s]
    double Now() const;
    /**
     * \brief What the transport received (a null message: malformed, dropped and counted).
     * \param d the shared decoded transmission
     */
    void Receive(const MscmDecoder::Decoded& d);
    /// \brief Computes the vehicle's planned trajectory into m_plan.
    void ComputePlan();
    /// \brief Sends an Intent carrying m_plan.
    void SendIntent();

    Ptr<CoordinationController> m_controller; //!< the run
    Ptr<MscmFleet> m_fleet;                   //!< the equipped vehicles
    Ptr<HighwayTraffic> m_traffic;            //!< the traffic
    Ptr<MscmTransport> m_transport;           //!< how messages leave and arrive
    uint32_t m_vehicle = 0;                   //!< vehicle identifier
    std::unique_ptr<MscmAgent> m_agent;       //!< protocol logic
    Ptr<VehiclePerception> m_perception;      //!< what it knows of the others
    Ptr<const ReceivedIntent> m_lastIntent;   //!< the last Intent sent
    double m_lastIntentTime = -1e30;          //!< when it was sent [s]
    uint64_t m_intentsSent = 0;               //!< Intents sent
    std::vector<MscmTrajectoryPoint> m_plan;  //!< scratch planned trajectory
    bool m_running = false;                   //!< between start and stop
    Ptr<UniformRandomVariable> m_random;      //!< Intent phase

    // Attributes.
    Time m_requestInterval;        //!< Request period
    Time m_negotiationTimeout;     //!< negotiation timeout
    Time m_confirmationInterval;   //!< Confirmation period
    Time m_timeoutMargin;          //!< execution timeout after the completion estimate
    Time m_rvConfirmationTimeout;  //!< RV releases after this silence
    Time m_maxMessageAge;          //!< older messages are stale
    Time m_heardLifetime;          //!< heard-mode memory of a coordination
    IntentSending m_intentSending; //!< SendIntents: auto, true or false
    bool m_sendIntents = false;    //!< whether the vehicle sends Intents (from m_intentSending)
    Time m_intentInterval;         //!< Intent at least this often
    IntentPolicy m_intentPolicy;   //!< tracking or periodic
    Time m_intentPeriod;           //!< periodic: time between two Intents
    double m_nextIntentTime = 0.0; //!< periodic: the next Intent is due [s]
    double m_intentPosition;       //!< tracking threshold on position [m]
    double m_intentSpeed;          //!< tracking threshold on speed [m/s]
    Time m_planCheckInterval;      //!< plan-versus-Intent comparison period
    uint32_t m_planAhead;          //!< plan window: vehicles kept ahead per lane (0: all)
    double m_nextPlanCheck = 0.0;  //!< next comparison [s]
    Time m_intentPointInterval;    //!< time between trajectory points
    Time m_intentHorizon;          //!< length of the planned trajectory

    TracedCallback<uint32_t, const MscmMessage&, uint32_t> m_txTrace;           //!< sent
    TracedCallback<uint32_t, const MscmMessage&, uint32_t> m_rxTrace;           //!< received
    TracedCallback<uint32_t, const std::string&> m_dropTrace;                   //!< malformed
    TracedCallback<uint32_t, const std::string&> m_ignoredTrace;                //!< not acted upon
    TracedCallback<uint32_t, uint8_t, uint8_t, uint8_t, uint32_t> m_stateTrace; //!< states
    TracedCallback<const CoordinationRecord&> m_endedTrace; //!< this vehicle's outcomes
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_APPLICATION_H */
