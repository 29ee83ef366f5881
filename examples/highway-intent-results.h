/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_INTENT_RESULTS_H
#define INTENT_SHARING_HIGHWAY_INTENT_RESULTS_H

#include "highway-intent-parameters.h"
#include "highway-intent-scenario.h"

#include "ns3/outcome-database.h"

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief What a highway-intent run leaves: its rows in the outcome database (--db) and the
 * one-screen summary on stdout.
 *
 * A run is written in the database's two steps: Begin writes the run's identity with status
 * `running` before the simulation starts, then Complete every outcome with `complete`, or
 * Fail the error with `failed`. The outcomes are those of the coordinations triggered after
 * the warm-up (those still in progress at the end are written as such and counted in no
 * rate), and the traffic, message and channel figures of the measured part.
 */
class HighwayIntentResults
{
  public:
    /**
     * \param p the run's parameters (must outlive this)
     * \param scenario the built run (must outlive this)
     */
    HighwayIntentResults(const HighwayIntentParameters& p, HighwayIntentScenario& scenario);

    /**
     * \brief The run's identity, and its `running` row in the database (before the run).
     * \param argc argument count
     * \param argv arguments (the command line, for the record)
     * \return false if the database cannot be written (the reason is on stderr)
     */
    bool Begin(int argc, char* argv[]);

    /**
     * \brief The failed-run path: reports the error and marks the run `failed`.
     * \param error what the run failed with
     */
    void Fail(const std::string& error);

    /**
     * \brief Collects the outcomes (after the run) and writes them with status `complete`.
     * \return false if the database refused them (the reason is on stderr; the run is then
     * marked failed)
     */
    bool Complete();

    /// \brief Prints the one-screen summary (after Complete). \param os the stream
    void PrintSummary(std::ostream& os) const;

  private:
    /// \brief The results of the coordinations, lanes, vehicles, fleet groups and counters.
    void Collect();
    /// \brief Summary: scenario, vehicles, lanes, equipped fleet, lane changes.
    void PrintTraffic(std::ostream& os) const;
    /// \brief Summary: predictor, radio and propagation, channel metrics.
    void PrintSettings(std::ostream& os) const;
    /// \brief Summary: what the predictor and the trigger may know, coordination outcomes.
    void PrintCoordinations(std::ostream& os) const;
    /// \brief Summary: messages, checks and the run's cost.
    void PrintCounters(std::ostream& os) const;

    const HighwayIntentParameters& m_p;        //!< the parameters
    HighwayIntentScenario& m_scenario;         //!< the run
    OutcomeDatabase::Run m_run;                //!< the run's identity
    std::unique_ptr<OutcomeDatabase> m_db;     //!< the database (null: --db empty)
    OutcomeDatabase::Results m_results;        //!< everything Complete writes
    uint32_t m_cars = 0;                       //!< cars
    uint32_t m_trucks = 0;                     //!< trucks
    double m_vehicleHours = 0.0;               //!< vehicles times the measured duration [h]
    uint32_t m_ok = 0;                         //!< successful coordinations
    uint32_t m_failedNegotiation = 0;          //!< unsuccessful negotiations
    uint32_t m_failedExecution = 0;            //!< unsuccessful executions
    std::vector<double> m_offsets;             //!< intended - actual lane-change times, sorted
    std::map<std::string, uint32_t> m_reasons; //!< ended coordinations by outcome/reason
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_INTENT_RESULTS_H */
