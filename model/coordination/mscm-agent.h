/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_AGENT_H
#define INTENT_SHARING_MSCM_AGENT_H

#include "coordination-record.h"

#include "ns3/acceleration-profile.h"
#include "ns3/mscm-message.h"
#include "ns3/mscm-statistics.h"
#include "ns3/road-geometry.h"

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The SAE J3186 maneuver-coordination logic of one vehicle: its Host-Vehicle (HV) and
 * Remote-Vehicle (RV) state machines, driven by events.
 *
 * Inputs are events: the trigger fired (Start), a message was received (Receive), time passed
 * (Tick, after every traffic step). Outputs are actions through the Actions interface: send a
 * message, impose or release the RV profile on its own vehicle, direct or release its own lane
 * change, report state changes and the outcome. The agent decides only from what its vehicle
 * knows: its own state (Self), and the messages it received. No simulator inside, so tests
 * drive it event by event; MscmApplication is its ns-3 face.
 *
 * HV: awareness -> negotiation (a Request to the RV every RequestInterval until a Response, at
 * most NegotiationTimeout) -> execution (a Confirmation, J3186's maneuverReservation, every
 * ConfirmationInterval until the lane change is done or the execution timeout, the trigger's
 * completion estimate + TimeoutMargin) -> awareness. An HV that aborts sends an HV
 * cancellation; one that completes sends an execution status "completed".
 * RV: accepts a Request unless it takes part in a coordination already; from its acceptance it
 * decelerates then holds its speed (the agreed profile) until the maneuver's end time, a
 * cancellation, a completion, or RvConfirmationTimeout without any message of the HV.
 */
class MscmAgent
{
  public:
    /// Protocol state of one role.
    enum State : uint8_t
    {
        AWARENESS = 0,   //!< no coordination
        NEGOTIATION = 1, //!< HV: Requests sent, waiting for the Response
        EXECUTION = 2,   //!< HV: executing; RV: yielding
    };

    /// The role a state belongs to.
    enum Role : uint8_t
    {
        HOST = 0,   //!< the HV side
        REMOTE = 1, //!< the RV side
    };

    /// Settings (the attributes of MscmApplication).
    struct Config
    {
        double requestInterval = 0.1;        //!< time between two Requests [s]
        double negotiationTimeout = 1.0;     //!< no Response within this: unsuccessful [s]
        double confirmationInterval = 0.1;   //!< time between two Confirmations [s]
        double timeoutMargin = 3.0;          //!< execution timeout after the estimate [s]
        double rvConfirmationTimeout = 0.5;  //!< RV releases after this silence of the HV [s]
        double maxMessageAge = 1.0;          //!< older messages are stale [s]
        double rvDeceleration = -2.0;        //!< RV profile, first phase [m/s^2]
        double rvDecelerationDuration = 1.0; //!< RV profile, first phase [s]
        double separation = 500.0;           //!< heard mode: no trigger this close [m]
        double heardLifetime = 1.0;          //!< heard mode: a coordination heard of lasts [s]
    };

    /// What the vehicle knows of itself (its own sensors and odometry).
    struct Self
    {
        MscmVehicleState state;        //!< direction, lane, position, speed, ...
        double lastLaneChange = -1e30; //!< time of its last lane change [s]
    };

    /// What the agent does to the world (implemented by its ns-3 face, or by a test).
    class Actions
    {
      public:
        virtual ~Actions() = default;
        /// \param m a message to broadcast (timestamp, source and state already filled)
        virtual void Send(const MscmMessage& m) = 0;
        /// \param profile the RV profile to impose on the own vehicle (state clock)
        virtual void ImposeProfile(const AccelerationProfile& profile) = 0;
        /// \brief Releases the RV profile of the own vehicle.
        virtual void ReleaseProfile() = 0;
        /// \param lane directed target lane of the own vehicle, or -1 to release
        virtual void SetDirectedLane(int32_t lane) = 0;
        /// \return true if the own lane change to `lane` is allowed, safe-or-not and beneficial
        /// now (the HV checks from the intended time on that it still wants it)
        /// \param lane target lane
        virtual bool IsStillBeneficial(uint32_t lane) = 0;
        /**
         * \param role HV or RV side
         * \param from previous state
         * \param to new state
         * \param maneuverId the coordination
         */
        virtual void StateChanged(Role role, State from, State to, uint32_t maneuverId) = 0;
        /// \param record an HV coordination that ended (outcome and reason filled)
        virtual void Ended(const CoordinationRecord& record) = 0;
        /**
         * \param m a message that was not acted upon
         * \param why the reason
         */
        virtual void Ignored(const MscmMessage& m, MscmStatistics::Ignored why) = 0;
    };

    /**
     * \param id the vehicle's identifier (its J2735 TemporaryID)
     * \param road the road (for the heard-mode separation distance)
     * \param config settings
     * \param actions the vehicle's actions (must outlive the agent)
     */
    MscmAgent(uint32_t id, const RoadGeometry& road, const Config& config, Actions& actions);

    /// \return the vehicle identifier
    uint32_t GetId() const
    {
        return m_id;
    }

    /// \return the settings
    const Config& GetConfig() const
    {
        return m_config;
    }

    /**
     * \brief A J3186 maneuver identifier for the HV's next coordination, chosen by the HV
     * itself (no run-wide counter: a vehicle knows only its own): its station identifier
     * times 65536 plus the number of coordinations it started before, so that identifiers of
     * different HVs never meet.
     * \return the identifier
     */
    uint32_t NewManeuverId();

    /**
     * \brief The trigger fired: the vehicle becomes the HV of a new coordination and sends
     * its first Request at once.
     * \param record the coordination as the trigger defined it (id = maneuver id, hv, rv,
     * direction, lanes, trigger, intended and completion times; the timeout is set here)
     * \param self own state
     * \param now current time (state clock) [s]
     */
    void Start(const CoordinationRecord& record, const Self& self, double now);

    /**
     * \brief A message was received.
     * \param m the message
     * \param self own state
     * \param now current time [s]
     */
    void Receive(const MscmMessage& m, const Self& self, double now);

    /**
     * \brief Time passed (called after every traffic step): periodic messages, timers and
     * the execution checks.
     * \param self own state
     * \param now current time [s]
     */
    void Tick(const Self& self, double now);

    /**
     * \brief The vehicle's MSCM service stops: it leaves both roles without a message. The
     * RV releases its profile (its HV's Confirmations go unanswered, as with a lost RV); the
     * HV releases its directed lane and ends its coordination as unsuccessful (negotiation or
     * execution, by its state) with reason STOPPED (its RV releases after
     * RvConfirmationTimeout).
     * \param self own state
     * \param now current time [s]
     */
    void Stop(const Self& self, double now);

    /// \return true if the vehicle takes part in a coordination (as HV or RV)
    bool IsBusy() const
    {
        return m_hvState != AWARENESS || m_rvState != AWARENESS;
    }

    /// \return the HV-side state
    State GetHostState() const
    {
        return m_hvState;
    }

    /// \return the RV-side state
    State GetRemoteState() const
    {
        return m_rvState;
    }

    /// \return the HV's coordination (meaningful while GetHostState() != AWARENESS)
    const CoordinationRecord& GetHostRecord() const
    {
        return m_record;
    }

    /// \return the maneuver the vehicle yields for as RV (while GetRemoteState() != AWARENESS)
    uint32_t GetRemoteManeuver() const
    {
        return m_rvManeuver;
    }

    /**
     * \brief Heard-mode separation: whether a coordination this vehicle heard of over the air
     * is active within the separation distance.
     * \param x the vehicle's Cartesian x [m]
     * \param now current time [s]
     * \return true if blocked
     */
    bool HeardActiveNear(double x, double now) const;

    /// \return the number of coordinations heard of and not yet expired (diagnostics)
    size_t GetHeardCount() const
    {
        return m_heard.size();
    }

  private:
    /// A coordination heard of over the air.
    struct Heard
    {
        uint32_t maneuverId; //!< its maneuver
        double x;            //!< Cartesian x of the vehicle last heard in it [m]
        double expires;      //!< forgotten after [s]
    };

    /// \brief Fills the common fields and sends.
    void Send(MscmMessage& m, const Self& self, double now);
    /// \brief Sends a message of the HV's coordination of type `type` to the RV.
    void SendToRv(MscmMessage::Type type, const Self& self, double now);
    /// \brief Ends the HV coordination.
    void EndHost(CoordinationRecord::Outcome outcome,
                 CoordinationRecord::Reason reason,
                 const Self& self,
                 double now,
                 bool cancel);
    /// \brief Leaves the RV role.
    void ReleaseRemote();
    /// \brief Handles a Request addressed to this vehicle.
    void OnRequest(const MscmMessage& m, const Self& self, double now);
    /// \brief Handles a Response addressed to this vehicle.
    void OnResponse(const MscmMessage& m, const Self& self, double now);
    /// \brief Notes a coordination heard of (heard-mode separation).
    void Overheard(const MscmMessage& m, double now);
    /// \return false (and reports) if m is stale or out of order
    bool CheckFresh(const MscmMessage& m, double now);
    /// \brief Sets a state and reports the change.
    void SetState(Role role, State to, uint32_t maneuverId);

    uint32_t m_id;          //!< own identifier
    RoadGeometry m_road;    //!< the road
    Config m_config;        //!< settings
    Actions* m_actions;     //!< what the agent does
    uint32_t m_started = 0; //!< coordinations started as HV (NewManeuverId)

    State m_hvState = AWARENESS;  //!< HV side
    CoordinationRecord m_record;  //!< the HV's coordination
    double m_nextHvMessage = 0.0; //!< next Request or Confirmation [s]
    State m_rvState = AWARENESS;  //!< RV side
    uint32_t m_rvManeuver = 0;    //!< maneuver yielded for
    uint32_t m_rvHost = 0;        //!< its HV
    double m_rvEnd = 0.0;         //!< end of the agreed profile [s]
    double m_rvLastHeard = 0.0;   //!< last message of the HV [s]

    std::vector<Heard> m_heard;                               //!< heard coordinations
    std::vector<std::pair<uint32_t, double>> m_lastTimestamp; //!< per sender, latest seen
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_AGENT_H */
