/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "mscm-message.h"

namespace ns3
{

const char*
MscmMessage::TypeName(Type t)
{
    switch (t)
    {
    case INTENT:
        return "intent";
    case REQUEST:
        return "request";
    case RESPONSE:
        return "response";
    case RESERVATION:
        return "confirmation";
    case HV_CANCELLATION:
        return "hv-cancellation";
    case RV_CANCELLATION_REQUEST:
        return "rv-cancellation-request";
    case EMERGENCY_RESERVATION:
        return "emergency-reservation";
    case EXECUTION_STATUS:
        return "execution-status";
    case TYPE_COUNT:
        break;
    }
    return "unknown";
}

} // namespace ns3
