/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_CODEC_H
#define INTENT_SHARING_MSCM_CODEC_H

#include "mscm-message.h"

#include <cstdint>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The byte layout of an MSCM: SAE J3186 fields in J2735 units, on the road's own
 * coordinates (direction, lane, position along the road) instead of latitude and longitude.
 *
 * Every value is quantized to its J2735/J3186 unit and clamped to its range when encoded
 * (the manual's "MSCM messages" section has the table). Decoding is strict and canonical:
 * a byte string is accepted only if it is exactly one complete message that the encoder
 * could have written, so any accepted input re-encodes to the same bytes; anything else
 * is rejected with a reason. The decoder never reads outside [data, data + size) and
 * allocates at most MscmMessage::MAX_DESTINATIONS identifiers and MscmMessage::MAX_POINTS
 * points, whatever the counts in the input say. Plain C++ (no ns-3), so that a libFuzzer
 * target can drive it; MscmHeader puts it into packets.
 */
class MscmCodec
{
  public:
    /// Why a byte string was rejected.
    enum Error : uint8_t
    {
        OK = 0,                    //!< accepted
        TRUNCATED = 1,             //!< the input ends inside the message
        TRAILING_BYTES = 2,        //!< bytes left after one complete message
        BAD_VERSION = 3,           //!< not this layout's version byte
        BAD_TYPE = 4,              //!< mSCMType outside 0..7
        RESERVED_BITS = 5,         //!< a reserved bit (or a flag without its field) is set
        BAD_FIELD = 6,             //!< a value outside its range, or an "unavailable" code
        TOO_MANY_DESTINATIONS = 7, //!< more than MscmMessage::MAX_DESTINATIONS destinations
        TOO_MANY_POINTS = 8,       //!< more than MscmMessage::MAX_POINTS trajectory points
        MISSING_FIELD = 9,         //!< a field the message type requires is absent
        ERROR_COUNT = 10,          //!< number of values
    };

    /// Bits of the presence word (byte offset 2); the other bits are reserved (zero).
    enum Presence : uint16_t
    {
        HAS_DESTINATIONS = 1 << 0,    //!< destinationIDs
        HAS_MANEUVER = 1 << 1,        //!< maneuverID and the sub-maneuver
        HAS_MIN_SPEED = 1 << 2,       //!< sub-maneuver minSpeed (only with HAS_MANEUVER)
        HAS_MAX_SPEED = 1 << 3,       //!< sub-maneuver maxSpeed (only with HAS_MANEUVER)
        HAS_RESPONSE = 1 << 4,        //!< responseFlag
        ACCEPTED = 1 << 5,            //!< the responseFlag's value (only with HAS_RESPONSE)
        HAS_REASON = 1 << 6,          //!< reasonCode
        HAS_STATUS = 1 << 7,          //!< maneuverExecutionStatus
        HAS_TRAJECTORY = 1 << 8,      //!< the planned trajectory
        PRESENCE_MASK = (1 << 9) - 1, //!< the defined bits
    };

    static constexpr uint8_t VERSION = 1;           //!< first byte of every MSCM
    static constexpr uint32_t BASE_SIZE = 24;       //!< size of the mandatory part [bytes]
    static constexpr uint32_t DESTINATION_SIZE = 4; //!< bytes per destination
    static constexpr uint32_t MANEUVER_SIZE = 21;   //!< maneuverID + sub-maneuver [bytes]
    static constexpr uint32_t POINT_SIZE = 8;       //!< bytes per trajectory point
    /// The largest message: every optional field, 32 destinations and 64 points.
    static constexpr uint32_t MAX_SERIALIZED_SIZE =
        BASE_SIZE + 1 + DESTINATION_SIZE * MscmMessage::MAX_DESTINATIONS + MANEUVER_SIZE + 2 + 2 +
        1 + 1 + 1 + POINT_SIZE * MscmMessage::MAX_POINTS;

    // Units and ranges (J2735 where it defines them).
    static constexpr double TIME_UNIT = 0.001;                //!< timestamps, start/end time [s]
    static constexpr double POINT_TIME_UNIT = 0.01;           //!< trajectory time offsets [s]
    static constexpr double POSITION_UNIT = 0.01;             //!< positions and offsets [m]
    static constexpr double SPEED_UNIT = 0.02;                //!< J2735 Speed [m/s]
    static constexpr double ACCELERATION_UNIT = 0.01;         //!< J2735 Acceleration [m/s^2]
    static constexpr double LENGTH_UNIT = 0.01;               //!< J2735 VehicleLength [m]
    static constexpr uint16_t SPEED_MAX = 8190;               //!< 163.8 m/s "or greater"
    static constexpr uint16_t SPEED_UNAVAILABLE = 8191;       //!< J2735: unavailable
    static constexpr int16_t ACCELERATION_MAX = 2000;         //!< 20 m/s^2 "or greater"
    static constexpr int16_t ACCELERATION_UNAVAILABLE = 2001; //!< J2735: unavailable
    static constexpr uint16_t LENGTH_MAX = 4095;              //!< 40.95 m (12 bits)
    static constexpr int32_t POSITION_OFFSET_MAX = (1 << 23) - 1; //!< int24 [cm]
    static constexpr uint8_t DIRECTION_MAX = 1;                   //!< two directions

    /**
     * \brief The fields a message type requires (the decoder rejects a message without them).
     * \param type the mSCMType
     * \return a mask of Presence bits
     */
    static uint16_t RequiredFields(MscmMessage::Type type);

    /**
     * \brief Size of the encoding.
     * \param m a message (destinations beyond MAX_DESTINATIONS and points beyond MAX_POINTS
     *        are not encoded)
     * \return its size [bytes], at most MAX_SERIALIZED_SIZE
     */
    static uint32_t GetSerializedSize(const MscmMessage& m);

    /**
     * \brief Writes the message, quantized to its units and clamped to its ranges.
     * \param m the message
     * \param out room for exactly GetSerializedSize(m) bytes
     */
    static void Serialize(const MscmMessage& m, uint8_t* out);

    /**
     * \brief Serialize into a new byte vector.
     * \param m the message
     * \return its GetSerializedSize(m) bytes
     */
    static std::vector<uint8_t> Encode(const MscmMessage& m);

    /**
     * \brief Decodes one complete message that occupies all \p size bytes.
     * \param data the bytes (may be null if \p size is 0)
     * \param size their number
     * \param out the message (reset to a default message when rejected)
     * \param why where to store the reason (OK when accepted), if not null
     * \return true if accepted
     */
    static bool Deserialize(const uint8_t* data,
                            uint32_t size,
                            MscmMessage& out,
                            Error* why = nullptr);

    /**
     * \brief Decodes one complete message at the start of \p data; bytes after it are not
     * looked at (for ns3::Header::Deserialize(Buffer::Iterator), which does not know where
     * the header ends).
     * \param data the bytes (may be null if \p size is 0)
     * \param size their number
     * \param out the message (reset to a default message when rejected)
     * \param why where to store the reason (OK when accepted), if not null
     * \return the size of the message [bytes], 0 if rejected
     */
    static uint32_t DeserializePrefix(const uint8_t* data,
                                      uint32_t size,
                                      MscmMessage& out,
                                      Error* why = nullptr);

    /**
     * \brief Whether a receiver will accept what Serialize writes for \p m: the type's
     * required fields are present and the speeds and accelerations are finite (the encoder
     * writes J2735's "unavailable" code for NaN, which this module's decoder rejects).
     * \param m a message about to be sent
     * \param why where to store the reason the receiver would give, if not null
     * \return true if its encoding decodes
     */
    static bool IsEncodable(const MscmMessage& m, Error* why = nullptr);

    /**
     * \param e an error
     * \return its name ("ok", "truncated", ...)
     */
    static const char* ErrorName(Error e);
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_CODEC_H */
