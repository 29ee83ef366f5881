/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_INTENT_SCENARIO_H
#define INTENT_SHARING_HIGHWAY_INTENT_SCENARIO_H

#include "highway-intent-parameters.h"

#include "ns3/abstract-channel-metrics-probe.h"
#include "ns3/application-container.h"
#include "ns3/channel-metrics.h"
#include "ns3/coordination-controller.h"
#include "ns3/fleet-statistics.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/highway-traffic.h"
#include "ns3/mscm-helper.h"
#include "ns3/mscm-statistics.h"
#include "ns3/node-container.h"
#include "ns3/run-parameters.h"
#include "ns3/stack-channel-metrics-probe.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief The highway-intent run as built from its parameters: the traffic, the coordination
 * controller, the MSCM service with its radio or ideal channel, the channel metrics, the
 * traffic figures per lane and per fleet group, and the run's identity (RunParameters).
 *
 * Build() first refuses what can only be checked on the built objects (a truck share the
 * lanes cannot take, periods shorter than the traffic step, an unusable --db), then installs
 * everything in a fixed order (objects that draw random numbers take their streams in the
 * order they are created, so the order is part of the results). Run() runs the warm-up and
 * the measured part; HighwayIntentResults reads the outcomes from here.
 */
class HighwayIntentScenario
{
  public:
    /// Traffic figures per lane after the warm-up.
    struct LaneStats
    {
        std::vector<double> speedSum;     //!< sum of speeds per global lane
        std::vector<uint64_t> samples;    //!< vehicle samples per global lane
        std::vector<uint64_t> changesOut; //!< lane changes leaving each global lane
        std::vector<uint64_t> changesIn;  //!< lane changes entering each global lane
        uint32_t lanesPerDirection = 0;   //!< lanes of a direction
        bool measuring = false;           //!< after the warm-up

        /// \param traffic the traffic, at the end of a step
        void Sample(Ptr<const HighwayTraffic> traffic);

        /// \brief LaneChange trace sink.
        void LaneChanged(uint32_t id,
                         uint32_t direction,
                         uint32_t from,
                         uint32_t to,
                         bool directed);
    };

    /// Progress on stderr: simulated time, speed, coordinations so far and time left.
    struct Progress
    {
        std::chrono::steady_clock::time_point start; //!< wall clock at the start
        std::chrono::steady_clock::time_point last;  //!< last line printed
        double end = 0.0;                            //!< simulated end [s]
        double warmup = 0.0;                         //!< end of the warm-up [s]
        uint64_t coordinations = 0;                  //!< triggered after the warm-up
        uint64_t steps = 0;                          //!< traffic steps so far
        bool quiet = false;                          //!< print nothing

        double warmupWall = 0.0; //!< wall-clock seconds at the warm-up's end
        double warmupCpu = 0.0;  //!< CPU seconds at the warm-up's end

        /// \return wall-clock seconds since the start
        double Elapsed() const;

        /// \return CPU seconds of this process so far
        static double Cpu();

        /// \brief Keeps the clocks at the end of the warm-up (the measured part's cost).
        void MarkWarmupEnd();

        /// \brief CoordinationStarted trace sink.
        void Started(const CoordinationRecord& r);

        /// \brief Step trace sink: a line every few wall-clock seconds.
        void Step(Ptr<const HighwayTraffic>);
    };

    /**
     * \param p the run's parameters (checked; must outlive the scenario)
     * \param wallStart the program's start (the run's wall-clock time counts from there)
     */
    HighwayIntentScenario(const HighwayIntentParameters& p,
                          std::chrono::steady_clock::time_point wallStart);

    HighwayIntentScenario(const HighwayIntentScenario&) = delete;
    HighwayIntentScenario& operator=(const HighwayIntentScenario&) = delete;

    /**
     * \brief Checks what needs the built objects, then builds the run (before Run).
     * \return false if something is refused (the reason is on stderr; nothing was written)
     */
    bool Build();

    /**
     * \brief Runs the warm-up and the measured part.
     * \throw std::exception what a model throws (the run failed)
     */
    void Run();

    /// \brief Ends the channel metrics' measurement (after Run).
    void FinishChannelMetrics();

    /// \return the run's identity: every option, global value and attribute
    const RunParameters& GetRunParameters() const
    {
        return m_parameters;
    }

    /// \return the traffic
    Ptr<HighwayTraffic> GetTraffic() const
    {
        return m_traffic;
    }

    /// \return the coordination controller
    Ptr<CoordinationController> GetController() const
    {
        return m_controller;
    }

    /// \return the MSCM set-up (which vehicles are equipped)
    const MscmHelper& GetMscm() const
    {
        return m_mscm;
    }

    /// \return the vehicles' applications
    const ApplicationContainer& GetApplications() const
    {
        return m_apps;
    }

    /// \return the channel metrics (null: none measured)
    Ptr<ChannelMetrics> GetChannelMetrics() const
    {
        return m_channelMetrics;
    }

    /// \return the traffic figures per lane
    const LaneStats& GetLaneStats() const
    {
        return m_stats;
    }

    /// \return the traffic figures per class and equipment
    const FleetStatistics& GetFleet() const
    {
        return *m_fleet;
    }

    /// \return the progress report (the run's clocks)
    const Progress& GetProgress() const
    {
        return m_progress;
    }

    /// \return the message counters of the warm-up
    const MscmStatistics& GetWarmupMessages() const
    {
        return m_warmupMessages;
    }

  private:
    /// \return false if the controller's settings or the memory needed are refused
    bool CreateController();
    /// \return false if the traffic cannot be built or the settings do not fit it
    bool CreateTraffic();
    /// \brief Records the run's identity (options, global values, traffic, controller).
    void RecordParameters();
    /// \brief The nodes, the controller on the traffic, the MSCM service and its record.
    void InstallVehicles();
    /// \brief Records the radio and the propagation as built.
    void RecordRadio();
    /// \brief The channel metrics and the probe that feeds them (802.11p).
    void InstallChannelMetrics();
    /// \brief The traffic figures, the progress report and the end of the warm-up.
    void InstallStatistics();

    const HighwayIntentParameters& m_p;               //!< the parameters
    HighwayTrafficHelper m_trafficHelper;             //!< the traffic's set-up
    Ptr<HighwayTraffic> m_traffic;                    //!< the traffic
    Ptr<CoordinationController> m_controller;         //!< the coordination controller
    RunParameters m_parameters;                       //!< the run's identity
    NodeContainer m_vehicles;                         //!< one node per vehicle
    MscmHelper m_mscm;                                //!< the MSCM service
    ApplicationContainer m_apps;                      //!< the vehicles' applications
    Ptr<ChannelMetrics> m_channelMetrics;             //!< channel metrics (null: none)
    Ptr<StackChannelMetricsProbe> m_channelProbe;     //!< ns-3 stack's probe
    Ptr<AbstractChannelMetricsProbe> m_abstractProbe; //!< link abstraction's probe
    LaneStats m_stats;                                //!< figures per lane
    std::unique_ptr<FleetStatistics> m_fleet;         //!< figures per class and equipment
    Progress m_progress;                              //!< progress and clocks
    MscmStatistics m_warmupMessages;                  //!< the warm-up's message counters
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_INTENT_SCENARIO_H */
