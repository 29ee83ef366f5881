/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#ifndef INTENT_SHARING_COORDINATION_TRANSPORT_H
#define INTENT_SHARING_COORDINATION_TRANSPORT_H

#include "coordination-record.h"

namespace ns3
{

class CoordinationManager;

/**
 * \brief How the HV's Request reaches the RV and the RV's Response comes back.
 *
 * The coordination logic (CoordinationManager) only sees events: it hands a Request to the
 * transport, and the transport calls CoordinationManager::OnResponse when (and if) the
 * Response arrives. The ideal transport answers at once; the MSCM-over-802.11p transport
 * answers when the messages have crossed the channel.
 */
class CoordinationTransport
{
  public:
    virtual ~CoordinationTransport() = default;

    /**
     * \brief The HV of a new coordination asks its RV.
     * \param manager the coordination logic to answer to
     * \param record the coordination
     */
    virtual void Request(CoordinationManager& manager, const CoordinationRecord& record) = 0;

    /**
     * \brief A coordination ended (the transport stops its messages for it).
     * \param record the coordination
     */
    virtual void Ended(const CoordinationRecord& record)
    {
    }
};

/**
 * \brief A lossless channel without delay: the RV answers immediately, accepting unless it
 * takes part in another coordination.
 */
class IdealCoordinationTransport : public CoordinationTransport
{
  public:
    void Request(CoordinationManager& manager, const CoordinationRecord& record) override;
};

} // namespace ns3

#endif /* INTENT_SHARING_COORDINATION_TRANSPORT_H */
