/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_DECODER_H
#define INTENT_SHARING_MSCM_DECODER_H

#include "mscm-message.h"

#include "ns3/address.h"
#include "ns3/object.h"
#include "ns3/packet.h"
#include "ns3/received-intent.h"
#include "ns3/road-geometry.h"
#include "ns3/vehicle-params.h"

#include <array>
#include <memory>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief What the MSCM transports of a run share: one decoding per transmission and the
 * simulator's map of station identifiers to transmitters.
 *
 * Every transport hands the packets it receives here. Copies of one broadcast share the
 * packet's uid, so a transmission heard by a hundred vehicles is decoded once (MscmHeader's
 * untrusting decoder) and its Intent's trajectory built once (ReceivedIntent); a malformed
 * packet gives a null message. The station map (RegisterStation) is the simulator's truth,
 * read only to trace frames whose claimed source did not transmit them, never to decide.
 */
class MscmDecoder : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    MscmDecoder();
    ~MscmDecoder() override;

    /// A decoded transmission, shared by every vehicle that received it.
    struct Decoded
    {
        std::shared_ptr<const MscmMessage> message; //!< the message (null: malformed)
        Ptr<const ReceivedIntent> intent;           //!< for an Intent: its trajectory
        uint32_t bytes = 0;                         //!< payload size
    };

    /**
     * \brief The road and the vehicle classes Intents are interpreted on.
     * \param road the road (copied)
     * \param types the vehicle type table (copied)
     * \param gridStep the traffic's time step [s] (ReceivedIntent's sampling grid)
     */
    void SetRoad(const RoadGeometry& road,
                 const std::vector<VehicleParams>& types,
                 double gridStep);

    /**
     * \brief Decodes a received packet once per transmission and shares the result.
     * \param packet the received packet (the MSCM payload)
     * \return the decoded message, or a null message if malformed
     */
    const Decoded& Decode(Ptr<const Packet> packet);

    /**
     * \param id a vehicle identifier
     * \param address the address its transport transmits from
     */
    void RegisterStation(uint32_t id, const Address& address);

    /**
     * \param id a claimed vehicle identifier
     * \param transmitter the address a frame came from
     * \return true if that vehicle's transport transmits from that address
     */
    bool IsStation(uint32_t id, const Address& transmitter) const;

  protected:
    void DoDispose() override;

  private:
    RoadGeometry m_road;                                  //!< the road
    std::vector<VehicleParams> m_types;                   //!< vehicle classes
    double m_gridStep = 0.0;                              //!< Intent sampling grid [s]
    std::array<std::pair<uint64_t, Decoded>, 64> m_cache; //!< recent decodings by packet uid
    size_t m_cacheNext = 0;                               //!< next cache slot
    std::vector<Address> m_stations;                      //!< transmitter by vehicle identifier
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_DECODER_H */
