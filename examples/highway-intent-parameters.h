/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_INTENT_PARAMETERS_H
#define INTENT_SHARING_HIGHWAY_INTENT_PARAMETERS_H

#include "ns3/command-line.h"
#include "ns3/run-parameters.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Every parameter of a highway-intent run, filled from the command line and checked
 * before anything runs: the program's options (AddTo, Check, Record) and the checks of the
 * ns-3 attributes given on the command line and of the memory the run needs.
 */
class HighwayIntentParameters
{
  public:
    std::string scenario = "no-obstacle";  //!< no-obstacle | obstacle
    double density = 25.0;                 //!< vehicles per km per lane
    double duration = 300.0;               //!< measured time after the warm-up [s]
    double warmup = 120.0;                 //!< warm-up [s]
    double length = 5000.0;                //!< road length [m]
    double truckShare = 0.2;               //!< share of trucks
    double penetration = 1.0;              //!< share of vehicles with the MSCM service
    double truckPenetration = 1.0;         //!< share of trucks with it (default: penetration)
    std::string predictor = "baseline";    //!< baseline | baseline-ca | intent | intent-v2x
    double dPred = 500.0;                  //!< intent window ahead [m]
    std::string benefit = "own-gain";      //!< own-gain | full-incentive
    std::string directions = "overtaking"; //!< overtaking | both
    std::string intentPolicy = "tracking"; //!< tracking | periodic (Intent generation)
    double intentRate = 10.0;              //!< periodic policy: Intents per second [Hz]
    std::string channel = "ideal";         //!< ideal | wave
    std::string radio = "highway";         //!< highway | stock | abstract (802.11p)
    double txPower = 23.0;                 //!< 802.11p transmit power [dBm]
    double dataRate = 6.0;                 //!< 802.11p data rate on 10 MHz [Mb/s]
    double rxSensitivity = -101.0;         //!< RxSensitivity, ns-3's 20 MHz definition [dBm]
    double floor = -1000.0;                //!< highway channel's interference floor [dBm]
    std::string propagation = "two-ray";   //!< two-ray | winner-b1 (802.11p path loss)
    double shadowing = 0.0;                //!< log-normal shadowing deviation [dB], 0: none
    double shadowingDistance = 0.0;        //!< shadowing decorrelation [m], 0: per frame
    std::string pcap;                      //!< pcap file prefix (empty: none)
    std::string db = "outcomes.db";        //!< outcome database (empty: none)
    bool quiet = false;                    //!< no progress on stderr
    bool channelMetrics = true;            //!< channel metrics of the radio (wave)
    std::string profile;                   //!< --profile (expanded by HighwayIntentProfile)

    /// \brief Registers every option, all taken as text (CommandLine would read "25x" as 25
    /// and "my file.db" as "my"); Check parses and validates them.
    /// \param cmd the command line
    void AddTo(CommandLine& cmd);

    /// \return an empty string if every option is valid, else what is wrong
    std::string Check();

    /// \brief Records every option. \param rp the run's parameters
    void Record(RunParameters& rp) const;

    /**
     * \brief Checks number, time and enum values of attributes and global values on the
     * command line, before CommandLine parses them (see the definition).
     * \param argc argument count
     * \param argv arguments
     * \return an empty string if every such value is well formed, else what is wrong
     */
    static std::string CheckAttributeValues(int argc, char* argv[]);

    /**
     * \brief Refuses a road the machine cannot hold (see the definition).
     * \param p the run's parameters (checked)
     * \return an empty string if the estimate fits into MemAvailable, else the figures
     */
    static std::string CheckMemory(const HighwayIntentParameters& p);

  private:
    /// An option's text as given.
    struct Text
    {
        bool given = false; //!< on the command line
        std::string text;   //!< its value
    };

    /**
     * \brief A boolean option as given: nothing, "true" or "1" set it, "false" or "0" clear it.
     * \param t the option's text
     * \param flag set or cleared (unchanged if the option was not given)
     * \return false if the text is none of those
     */
    static bool ParseFlag(const Text& t, bool& flag);

    /// \brief CommandLine callback: keeps the text. \param t where \param v the text
    /// \return true (checked later, with a clear message)
    static bool Store(Text* t, std::string v);

    /// \brief CommandLine callback: the text as given. \param t where \param v the text
    /// \return true
    static bool StoreString(std::string* t, std::string v);

    /// \brief Registers a text option.
    void AddText(CommandLine& cmd,
                 const std::string& name,
                 const std::string& help,
                 std::string& v);

    /// \brief Registers a number option taken as text.
    void AddNumber(CommandLine& cmd, const std::string& name, const std::string& help, double& v);

    std::map<std::string, Text> m_text;                     //!< option texts (stable nodes)
    std::vector<std::pair<std::string, double*>> m_numbers; //!< number options
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_INTENT_PARAMETERS_H */
