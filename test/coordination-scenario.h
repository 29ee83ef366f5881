/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_TEST_COORDINATION_SCENARIO_H
#define INTENT_SHARING_TEST_COORDINATION_SCENARIO_H

#include "ns3/coordination-controller.h"
#include "ns3/double.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/highway-traffic.h"
#include "ns3/mscm-application.h"
#include "ns3/mscm-helper.h"
#include "ns3/simulator.h"
#include "ns3/string.h"
#include "ns3/uinteger.h"

#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing-tests
 * \brief A hand-built highway for coordination tests: vehicles placed one by one, the run's
 * controller, one MscmApplication per vehicle on the ideal channel or on 802.11p, and the
 * records of every coordination that started and ended. Destroys the simulator when done.
 */
class CoordinationScenario
{
  public:
    /**
     * \param length road length [m]
     * \param directions directions of travel
     */
    explicit CoordinationScenario(double length = 5000.0, uint32_t directions = 1)
    {
        traffic = CreateObject<HighwayTraffic>();
        traffic->SetAttribute("RoadLength", DoubleValue(length));
        traffic->SetAttribute("Directions", UintegerValue(directions));
        controller = CreateObject<CoordinationController>();
    }

    ~CoordinationScenario()
    {
        Simulator::Destroy();
    }

    /**
     * \brief Adds a vehicle (identifiers in the order of the calls).
     * \param lane lane within the direction
     * \param s position [m]
     * \param v speed [m/s]
     * \param v0 desired speed [m/s]
     * \param direction direction of travel
     * \param type 0 car, 1 truck, 2 obstacle
     * \return its identifier
     */
    uint32_t Add(uint32_t lane,
                 double s,
                 double v,
                 double v0,
                 uint32_t direction = 0,
                 uint32_t type = 0)
    {
        TrafficState::VehicleInit init;
        init.id = static_cast<uint32_t>(vehicles.size());
        init.type = type;
        init.lane = lane;
        init.direction = direction;
        init.position = s;
        init.speed = v;
        init.desiredSpeed = v0;
        // MOBIL decisions at steps 5, 15, ...: out of phase with the first steps of a test.
        init.lanePhase = 5;
        vehicles.push_back(init);
        return init.id;
    }

    /**
     * \brief Places the vehicles, installs the controller and the applications, starts.
     * \param channel "ideal" or "wave"
     */
    void Build(const std::string& channel = "ideal")
    {
        traffic->Place(vehicles);
        HighwayTrafficHelper helper;
        nodes = helper.Install(traffic);
        controller->Install(traffic);
        mscm.SetChannel(channel);
        apps = mscm.Install(controller, nodes);
        mscm.AssignStreams(apps, 1000);
        controller->TraceConnectWithoutContext(
            "CoordinationStarted",
            MakeCallback(&CoordinationScenario::OnStarted, this));
        controller->TraceConnectWithoutContext("CoordinationEnded",
                                               MakeCallback(&CoordinationScenario::OnEnded, this));
        traffic->Start();
    }

    /// \param id vehicle identifier \return its application (null for a vehicle without one,
    /// an obstacle)
    Ptr<MscmApplication> App(uint32_t id) const
    {
        Ptr<Node> node = nodes.Get(id);
        return node->GetNApplications() > 0 ? DynamicCast<MscmApplication>(node->GetApplication(0))
                                            : nullptr;
    }

    /// \param seconds simulated time to run on from now
    void RunFor(double seconds)
    {
        Simulator::Stop(Seconds(seconds));
        Simulator::Run();
    }

    /**
     * \brief Lets the messages of the last step arrive (the ideal channel delivers after the
     * current event, the radio after the transmit jitter and the airtime), without another
     * traffic step.
     */
    void Settle()
    {
        RunFor(0.02);
    }

    /// \brief Runs one traffic step at a time until n coordinations started (at most maxSteps),
    /// then lets the messages of that step arrive.
    void RunUntilStarted(size_t n, int maxSteps = 100)
    {
        for (int k = 0; k < maxSteps && started.size() < n; ++k)
        {
            RunFor(0.1);
        }
        Settle();
    }

    /// \brief Runs one traffic step at a time until n coordinations ended (at most maxSteps),
    /// then lets the messages of that step arrive.
    void RunUntilEnded(size_t n, int maxSteps = 200)
    {
        for (int k = 0; k < maxSteps && ended.size() < n; ++k)
        {
            RunFor(0.1);
        }
        Settle();
    }

    /// \return the traffic state
    TrafficState& State()
    {
        return traffic->GetControlState();
    }

    Ptr<HighwayTraffic> traffic;                     //!< the traffic
    Ptr<CoordinationController> controller;          //!< the run's controller
    MscmHelper mscm;                                 //!< the MSCM set-up
    NodeContainer nodes;                             //!< one node per vehicle
    ApplicationContainer apps;                       //!< one application per vehicle
    std::vector<TrafficState::VehicleInit> vehicles; //!< the vehicles placed
    std::vector<CoordinationRecord> started;         //!< coordinations started
    std::vector<CoordinationRecord> ended;           //!< coordinations ended

  private:
    /// \param r a coordination that started
    void OnStarted(const CoordinationRecord& r)
    {
        started.push_back(r);
    }

    /// \param r a coordination that ended
    void OnEnded(const CoordinationRecord& r)
    {
        ended.push_back(r);
    }
};

} // namespace ns3

#endif /* INTENT_SHARING_TEST_COORDINATION_SCENARIO_H */
