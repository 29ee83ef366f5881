/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_MESSAGE_H
#define INTENT_SHARING_MSCM_MESSAGE_H

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief One point of a planned trajectory carried by an Intent.
 */
struct MscmTrajectoryPoint
{
    double t = 0.0;   //!< time (simulation clock) [s]
    double s = 0.0;   //!< position of the front bumper along the direction of travel [m]
    uint8_t lane = 0; //!< lane within the direction (0 is the rightmost)
    double v = 0.0;   //!< speed [m/s]
};

/**
 * \ingroup intent-sharing
 * \brief The sender's current state (J3186 hVPos / currentStateData, on the road's own
 * coordinates: direction, lane and position along the direction instead of latitude and
 * longitude).
 */
struct MscmVehicleState
{
    uint8_t direction = 0;     //!< direction of travel
    uint8_t lane = 0;          //!< lane within the direction (0 is the rightmost)
    double position = 0.0;     //!< front bumper along the direction of travel [m]
    double speed = 0.0;        //!< [m/s]
    double acceleration = 0.0; //!< longitudinal acceleration [m/s^2]
    double length = 0.0;       //!< vehicle length [m]
};

/**
 * \ingroup intent-sharing
 * \brief The sub-maneuver of an MSCM (SAE J3186 SubManeuver), as this module uses it.
 *
 * For a Request: the executant is the HV, the affected vehicle the RV, the target lane the
 * HV's target lane, start the intended lane-change time, end the execution timeout;
 * minSpeed/maxSpeed bound what the RV is asked to drive during the maneuver.
 */
struct MscmSubManeuver
{
    uint32_t executant = 0;   //!< executantVehID (TemporaryID)
    uint32_t affected = 0;    //!< affectedVehIDs: the RV (one of the destinations)
    uint8_t targetLane = 0;   //!< targetRoadResource: lane within the direction
    double startTime = 0.0;   //!< startTime (simulation clock) [s]
    double endTime = 0.0;     //!< endTime (simulation clock) [s]
    bool hasMinSpeed = false; //!< minSpeed present
    double minSpeed = 0.0;    //!< minSpeed [m/s]
    bool hasMaxSpeed = false; //!< maxSpeed present
    double maxSpeed = 0.0;    //!< maxSpeed [m/s]
};

/**
 * \ingroup intent-sharing
 * \brief A Maneuver Sharing and Coordination Message (SAE J3186 MSCM, J2735 message 42),
 * decoded. Plain data in SI units; MscmCodec gives its byte layout.
 */
struct MscmMessage
{
    /// MSCMType.
    enum Type : uint8_t
    {
        INTENT = 0,                  //!< maneuverIntent
        REQUEST = 1,                 //!< maneuverRequest
        RESPONSE = 2,                //!< maneuverResponse
        RESERVATION = 3,             //!< maneuverReservation (the HV's Confirmation)
        HV_CANCELLATION = 4,         //!< hVManeuverCancellation
        RV_CANCELLATION_REQUEST = 5, //!< rVManeuverCancellationRequest
        EMERGENCY_RESERVATION = 6,   //!< emergencyManeuverReservation
        EXECUTION_STATUS = 7,        //!< maneuverExecutionStatus
        TYPE_COUNT = 8,              //!< number of types
    };

    /// ReasonCode.
    enum ReasonCode : uint8_t
    {
        UNKNOWN = 0,                     //!< unknown
        UNABLE_TO_CONFORM = 1,           //!< unableToConform (e.g. the RV is busy)
        UNWANTED = 2,                    //!< unwanted
        UNABLE_TO_UNDERSTAND = 3,        //!< unableToUnderstand
        ERRONEOUS_BEHAVIOR_DETECTED = 4, //!< erroneousBehaviorDetected
        MISBEHAVIOR_ATTACK_DETECTED = 5, //!< misbehaviorAttackDetected
        RV_CANCELLATION_ISSUED = 6,      //!< rVManeuverCancellationRequestIssued
        SESSION_ID_CONFLICTED = 7,       //!< sessionIDConflicted
        REASON_COUNT = 8,                //!< number of reason codes
    };

    /// ManeuverExecutionStatus.
    enum ExecutionStatus : uint8_t
    {
        STARTED = 0,     //!< started
        IN_PROGRESS = 1, //!< inProgress
        COMPLETED = 2,   //!< completed
        TERMINATED = 3,  //!< terminated
        STATUS_COUNT = 4 //!< number of statuses
    };

    static constexpr uint32_t MAX_DESTINATIONS = 32; //!< J3186 destinationIDs SIZE(1..32)
    static constexpr uint32_t MAX_POINTS = 64;       //!< trajectory points accepted

    double timestamp = 0.0;                      //!< mSCMTimestamp (simulation clock) [s]
    Type type = INTENT;                          //!< mSCMType
    uint32_t source = 0;                         //!< sourceID (TemporaryID)
    MscmVehicleState state;                      //!< the sender's current state (hVPos)
    std::vector<uint32_t> destinations;          //!< destinationIDs (empty: absent)
    bool hasManeuver = false;                    //!< maneuverID and maneuver present
    uint32_t maneuverId = 0;                     //!< maneuverID
    MscmSubManeuver maneuver;                    //!< the (single) sub-maneuver
    bool hasResponse = false;                    //!< responseFlag present
    bool accepted = false;                       //!< responseFlag
    bool hasReason = false;                      //!< reasonCode present
    ReasonCode reason = UNKNOWN;                 //!< reasonCode
    bool hasStatus = false;                      //!< maneuverExecutionStatus present
    ExecutionStatus status = STARTED;            //!< maneuverExecutionStatus
    std::vector<MscmTrajectoryPoint> trajectory; //!< Intent: the planned trajectory

    /// \param id a vehicle identifier \return true if it is among the destinations
    bool IsFor(uint32_t id) const
    {
        for (uint32_t d : destinations)
        {
            if (d == id)
            {
                return true;
            }
        }
        return false;
    }

    /// \param t a type \return its name ("intent", "request", ...)
    static const char* TypeName(Type t);
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_MESSAGE_H */
