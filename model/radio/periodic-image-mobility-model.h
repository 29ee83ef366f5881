/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_PERIODIC_IMAGE_MOBILITY_MODEL_H
#define INTENT_SHARING_PERIODIC_IMAGE_MOBILITY_MODEL_H

#include "ns3/constant-position-mobility-model.h"

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The position of a node's minimum image on the periodic road, which remembers whose
 * image it is.
 *
 * PeriodicPropagationLossModel hands its inner models a receiver shifted by a multiple of the
 * period; a model that keeps state per link (LogNormalShadowingLossModel with a decorrelation
 * distance) asks SourceOf() for the node's own mobility model, so a pair is the same link on
 * both sides of the seam.
 */
class PeriodicImageMobilityModel : public ConstantPositionMobilityModel
{
  public:
    /**
     * \brief Get the type ID.
     * \return the object TypeId
     */
    static TypeId GetTypeId();

    PeriodicImageMobilityModel();
    ~PeriodicImageMobilityModel() override;

    /// \param source the mobility model of the node this is the image of
    void SetSource(Ptr<MobilityModel> source);

    /// \return the mobility model of the node this is the image of (null if none)
    Ptr<MobilityModel> GetSource() const;

    /**
     * \param model a mobility model
     * \return the source of \p model if it is an image with a source, else \p model
     */
    static Ptr<MobilityModel> SourceOf(Ptr<MobilityModel> model);

  protected:
    void DoDispose() override;

  private:
    Ptr<MobilityModel> m_source; //!< whose image this is
};

} // namespace ns3

#endif /* INTENT_SHARING_PERIODIC_IMAGE_MOBILITY_MODEL_H */
