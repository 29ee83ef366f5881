/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_MSCM_HEADER_H
#define INTENT_SHARING_MSCM_HEADER_H

#include "mscm-codec.h"
#include "mscm-message.h"

#include "ns3/header.h"
#include "ns3/ptr.h"

namespace ns3
{

class Packet;

/**
 * \ingroup intent-sharing
 * \brief An MSCM as an ns-3 packet header, in MscmCodec's byte layout.
 *
 * Receivers decode untrusted bytes with Decode(), which copies the packet and runs the
 * codec, so a malformed packet is rejected with a reason (to be counted) and never read past
 * its end. Deserialize() is safe too: it reads at most the bytes the buffer holds and returns
 * 0 when it rejects them (then IsValid() is false and GetError() says why), so RemoveHeader()
 * on a malformed packet removes nothing instead of asserting.
 */
class MscmHeader : public Header
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    MscmHeader();

    /// \param message the message to carry
    explicit MscmHeader(const MscmMessage& message);

    /// \param message the message to carry
    void SetMessage(const MscmMessage& message);

    /// \return the message carried (a default message after a rejected Deserialize)
    const MscmMessage& GetMessage() const;

    /// \return true unless the last Deserialize rejected its input
    bool IsValid() const;

    /// \return why the last Deserialize rejected its input (MscmCodec::OK otherwise)
    MscmCodec::Error GetError() const;

    /**
     * \brief Decodes a packet that holds exactly one MSCM, without trusting its bytes.
     * \param packet the received packet
     * \param out the message (a default message when rejected)
     * \param why where to store the reason (MscmCodec::OK when accepted), if not null
     * \return true if accepted
     */
    static bool Decode(Ptr<const Packet> packet, MscmMessage& out, MscmCodec::Error* why = nullptr);

    TypeId GetInstanceTypeId() const override;
    void Print(std::ostream& os) const override;
    uint32_t GetSerializedSize() const override;
    void Serialize(Buffer::Iterator start) const override;
    /**
     * \brief Decodes the MSCM at the start of the buffer (bytes after it are left alone).
     * \param start where it begins
     * \return its size, 0 if rejected
     */
    uint32_t Deserialize(Buffer::Iterator start) override;
    /**
     * \brief Decodes an MSCM that occupies exactly [start, end).
     * \param start where it begins
     * \param end where it ends
     * \return its size, 0 if rejected
     */
    uint32_t Deserialize(Buffer::Iterator start, Buffer::Iterator end) override;

  private:
    /// Copies up to \p size bytes from \p start and decodes them.
    uint32_t DeserializeBytes(Buffer::Iterator start, uint32_t size, bool exact);

    MscmMessage m_message;                    //!< the message
    MscmCodec::Error m_error = MscmCodec::OK; //!< result of the last Deserialize
};

} // namespace ns3

#endif /* INTENT_SHARING_MSCM_HEADER_H */
