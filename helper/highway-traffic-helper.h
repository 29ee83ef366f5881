/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_TRAFFIC_HELPER_H
#define INTENT_SHARING_HIGHWAY_TRAFFIC_HELPER_H

#include "ns3/highway-traffic.h"
#include "ns3/node-container.h"
#include "ns3/object-factory.h"

#include <string>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Builds the highway traffic and puts each vehicle on a node.
 *
 * \code
 *   HighwayTrafficHelper helper;
 *   helper.SetTrafficAttribute("Density", DoubleValue(25.0));
 *   Ptr<HighwayTraffic> traffic = helper.Create();
 *   NodeContainer vehicles = helper.Install(traffic);
 *   traffic->Start();
 * \endcode
 */
class HighwayTrafficHelper
{
  public:
    HighwayTrafficHelper();

    /**
     * \param name attribute name of ns3::HighwayTraffic
     * \param value its value
     */
    void SetTrafficAttribute(const std::string& name, const AttributeValue& value);

    /**
     * \brief Creates the traffic and populates the road (aborts on impossible values with a
     * message that says which; programs use CreateOrReport).
     * \return the traffic
     */
    Ptr<HighwayTraffic> Create() const;

    /**
     * \brief As Create(), with the population drawn from a fixed random stream (two
     * traffics created in one program then give the same road for the same run number).
     * \param stream the stream index
     * \return the traffic
     */
    Ptr<HighwayTraffic> Create(int64_t stream) const;

    /**
     * \brief For programs: as Create(), but impossible values are reported on stderr as
     * "<program>: <what is wrong>" and a null pointer is returned (exit non-zero then).
     * \param program the program's name
     * \param stream a fixed random stream for the population, or -1 for the automatic one
     * \return the traffic, or nullptr
     */
    Ptr<HighwayTraffic> CreateOrReport(const std::string& program, int64_t stream = -1) const;

    /**
     * \brief Creates one node per vehicle (identifier i on node i of the container) with a
     * HighwayMobilityModel aggregated.
     * \param traffic the traffic
     * \return the nodes
     */
    NodeContainer Install(Ptr<HighwayTraffic> traffic) const;

    /**
     * \brief Puts the vehicles on existing nodes (as many nodes as vehicles).
     * \param traffic the traffic
     * \param nodes the nodes
     */
    void Install(Ptr<HighwayTraffic> traffic, NodeContainer nodes) const;

  private:
    ObjectFactory m_factory; //!< HighwayTraffic factory
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_TRAFFIC_HELPER_H */
