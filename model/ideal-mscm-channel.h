/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

#ifndef INTENT_SHARING_IDEAL_MSCM_CHANNEL_H
#define INTENT_SHARING_IDEAL_MSCM_CHANNEL_H

#include "coordination-controller.h"

#include "ns3/nstime.h"
#include "ns3/object.h"
#include "ns3/random-variable-stream.h"

#include <vector>

namespace ns3
{

class MscmApplication;

/**
 * \ingroup intent-sharing
 * \brief The ideal channel: every message reaches every vehicle within Range, without loss,
 * after Delay (zero by default: in the same instant, after the sender's current event).
 * LossProbability (0 by default) drops each delivery independently, for studies of loss
 * without a radio.
 *
 * The reference the 802.11p radio is compared with, and the fast path for studies of
 * prediction alone: messages are shared as decoded objects, never serialized. Distances are
 * minimum-image distances on the periodic road.
 */
class IdealMscmChannel : public Object
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    IdealMscmChannel();
    ~IdealMscmChannel() override;

    /**
     * \param stream first random stream (for LossProbability)
     * \return the number of streams used
     */
    int64_t AssignStreams(int64_t stream);

    /// \param controller the run's controller (positions of the vehicles)
    void SetController(Ptr<CoordinationController> controller);

    /// \param app an application that receives from now on
    void Attach(Ptr<MscmApplication> app);

    /// \param app an application that stops receiving
    void Detach(Ptr<MscmApplication> app);

    /**
     * \brief Broadcasts a message.
     * \param sender the sender's vehicle identifier
     * \param d the shared message
     */
    void Send(uint32_t sender, const CoordinationController::Decoded& d);

  protected:
    void DoDispose() override;

  private:
    /// \brief Delivers to every attached vehicle in range.
    void Deliver(uint32_t sender, CoordinationController::Decoded d);

    Ptr<CoordinationController> m_controller; //!< positions
    std::vector<Ptr<MscmApplication>> m_apps; //!< receivers, by vehicle identifier
    double m_range;                           //!< reach [m]
    Time m_delay;                             //!< delivery delay
    double m_loss;                            //!< loss probability per delivery
    bool m_lossIntentsOnly;                   //!< the loss applies to Intents only
    Ptr<UniformRandomVariable> m_random;      //!< losses
};

} // namespace ns3

#endif /* INTENT_SHARING_IDEAL_MSCM_CHANNEL_H */
