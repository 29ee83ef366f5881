/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_COORDINATION_RECORD_H
#define INTENT_SHARING_COORDINATION_RECORD_H

#include <cmath>
#include <cstdint>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Everything a run records about one coordination (HV and RV, timing, outcome).
 */
struct CoordinationRecord
{
    /// Where the coordination stands, or how it ended.
    enum Outcome : uint8_t
    {
        NEGOTIATING = 0,              //!< Request sent, no Response yet
        EXECUTING = 1,                //!< agreed: the RV yields, the HV waits for its gap
        SUCCESSFUL = 2,               //!< the HV completed the intended lane change
        UNSUCCESSFUL_NEGOTIATION = 3, //!< no agreement
        UNSUCCESSFUL_EXECUTION = 4,   //!< agreed, but the lane change did not happen
    };

    /// Why it ended.
    enum Reason : uint8_t
    {
        NONE = 0,                    //!< still active
        LANE_CHANGED = 1,            //!< success
        TIMEOUT = 2,                 //!< completion estimate + margin passed
        NOT_BENEFICIAL = 3,          //!< the HV's lane change stopped being beneficial
        CHANGED_LANES_ELSEWHERE = 4, //!< the HV changed to another lane
        RV_BUSY = 5,                 //!< the RV takes part in another coordination
        NO_RESPONSE = 6,             //!< no Response within the negotiation timeout
        STOPPED = 7,                 //!< the HV's MSCM service stopped (StopApplication)
    };

    /// What the shadow predictor's trigger decided on the check that started it.
    enum ShadowAgreement : uint8_t
    {
        NO_SHADOW = 0,        //!< no shadow predictor in the run
        SHADOW_SAME = 1,      //!< fired: same target lane, same RV, same intended time
        SHADOW_EARLIER = 2,   //!< fired on the same lane and RV, intended earlier
        SHADOW_LATER = 3,     //!< fired on the same lane and RV, intended later
        SHADOW_OTHER = 4,     //!< fired with another target lane or RV
        SHADOW_NOT_FIRED = 5, //!< did not fire
    };

    uint32_t id = 0;                    //!< coordination number in the run
    uint32_t hv = 0;                    //!< host vehicle identifier
    uint32_t rv = 0;                    //!< remote vehicle identifier
    uint32_t direction = 0;             //!< direction of travel
    uint32_t fromLane = 0;              //!< HV lane at the trigger
    uint32_t targetLane = 0;            //!< target lane
    double triggerTime = 0.0;           //!< [s]
    double triggerPosition = 0.0;       //!< HV position along its direction at the trigger [m]
    double intendedTime = 0.0;          //!< intended lane-change time [s]
    double completionTime = 0.0;        //!< estimated maneuver completion [s]
    double timeoutTime = 0.0;           //!< execution timeout [s]
    double agreedTime = NAN;            //!< the HV received the RV's acceptance [s] (NaN if never)
    double responseTime = NAN;          //!< the HV received the RV's first Response [s] (NaN: none)
    double actualTime = NAN;            //!< actual lane-change time [s] (NaN if none)
    double endTime = NAN;               //!< end of the coordination [s]
    Outcome outcome = NEGOTIATING;      //!< state or outcome
    Reason reason = NONE;               //!< why it ended
    uint32_t requests = 0;              //!< Request messages sent
    uint32_t responses = 0;             //!< Response messages the HV received from its RV
    uint32_t confirmations = 0;         //!< Confirmation messages sent
    ShadowAgreement shadow = NO_SHADOW; //!< the shadow predictor's decision on the same check
    double shadowIntendedTime = NAN;    //!< its intended lane-change time [s] (NaN: none)

    /// \return true once ended
    bool IsEnded() const
    {
        return outcome >= SUCCESSFUL;
    }

    /// \param a agreement \return its name
    static const char* ShadowAgreementName(ShadowAgreement a)
    {
        switch (a)
        {
        case NO_SHADOW:
            return "none";
        case SHADOW_SAME:
            return "same";
        case SHADOW_EARLIER:
            return "earlier";
        case SHADOW_LATER:
            return "later";
        case SHADOW_OTHER:
            return "other";
        case SHADOW_NOT_FIRED:
            return "not-fired";
        }
        return "unknown";
    }

    /// \param o outcome \return its name
    static const char* OutcomeName(Outcome o)
    {
        switch (o)
        {
        case NEGOTIATING:
            return "negotiating";
        case EXECUTING:
            return "executing";
        case SUCCESSFUL:
            return "successful";
        case UNSUCCESSFUL_NEGOTIATION:
            return "unsuccessful-negotiation";
        case UNSUCCESSFUL_EXECUTION:
            return "unsuccessful-execution";
        }
        return "unknown";
    }

    /// \param r reason \return its name
    static const char* ReasonName(Reason r)
    {
        switch (r)
        {
        case NONE:
            return "none";
        case LANE_CHANGED:
            return "lane-changed";
        case TIMEOUT:
            return "timeout";
        case NOT_BENEFICIAL:
            return "not-beneficial";
        case CHANGED_LANES_ELSEWHERE:
            return "changed-lanes-elsewhere";
        case RV_BUSY:
            return "rv-busy";
        case NO_RESPONSE:
            return "no-response";
        case STOPPED:
            return "stopped";
        }
        return "unknown";
    }
};

} // namespace ns3

#endif /* INTENT_SHARING_COORDINATION_RECORD_H */
