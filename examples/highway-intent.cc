/*
 * SPDX-License-Identifier: GPL-2.0-only
 */

/**
 * \file
 * \ingroup intent-sharing
 * The study's scenario: a periodic six-lane highway with IDM + MOBIL traffic of cars and
 * trucks, with or without an obstacle, where every vehicle checks every 100 ms whether to
 * start a coordinated lane change, with the chosen predictor. Writes the run's outcomes to an
 * SQLite database (--db, default outcomes.db) and prints, for the time after the warm-up:
 * vehicles, mean speed and flow per lane, lane changes per vehicle-hour, successful and
 * unsuccessful coordinations per vehicle-hour and in percent, and quantiles of intended minus
 * actual lane-change time. Progress goes to stderr (off with --quiet).
 *
 *   ./ns3 run highway-intent --density=25 --predictor=intent --duration=300
 */

#include "ns3/core-module.h"
#include "ns3/highway-traffic-helper.h"
#include "ns3/intent-sharing-module.h"
#include "ns3/mscm-helper.h"
#include "ns3/outcome-database.h"
#include "ns3/run-parameters.h"
#include "ns3/stack-channel-metrics-probe.h"
#include "ns3/wifi-net-device.h"
#include "ns3/wifi-remote-station-manager.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace ns3;

NS_LOG_COMPONENT_DEFINE("HighwayIntent");

namespace
{

/**
 * \param text a number as written on the command line
 * \param value output
 * \return true if the whole text is one finite number (strtod would take "25x" as 25)
 */
bool
ParseNumber(const std::string& text, double& value)
{
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
    {
        return false;
    }
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

/**
 * \param prefix a pcap file prefix (files prefix-<node>-<device>.pcap)
 * \return an empty string if files can be created there, else why not
 */
std::string
CheckPcapPrefix(const std::string& prefix)
{
    const size_t slash = prefix.rfind('/');
    const std::string dir =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : prefix.substr(0, slash));
    struct stat sb;
    if (stat(dir.c_str(), &sb) != 0 || !S_ISDIR(sb.st_mode))
    {
        return "directory " + dir + " does not exist";
    }
    // Try for real (access() says yes to root on read-only file systems), leaving nothing.
    const std::string probe = prefix + ".probe-" + std::to_string(getpid());
    const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
    {
        return "cannot create files in " + dir + " (" + std::strerror(errno) + ")";
    }
    close(fd);
    unlink(probe.c_str());
    return "";
}

/// Every parameter of a run, filled from the command line and checked before anything runs.
struct Parameters
{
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

    /// \brief Registers every option, all taken as text (CommandLine would read "25x" as 25
    /// and "my file.db" as "my"); Check parses and validates them.
    /// \param cmd the command line
    void AddTo(CommandLine& cmd)
    {
        AddText(cmd, "scenario", "no-obstacle or obstacle", scenario);
        AddNumber(cmd, "density", "vehicles per km per lane", density);
        AddNumber(cmd, "duration", "measured time after the warm-up [s]", duration);
        AddNumber(cmd, "warmup", "warm-up before measuring [s]", warmup);
        AddNumber(cmd, "length", "road length [m] (the obstacle is at half of it)", length);
        AddNumber(cmd, "truckShare", "share of trucks", truckShare);
        AddText(cmd,
                "intentPolicy",
                "when Intents are sent: tracking (when the vehicle or its plan departs from "
                "the last Intent, at least every IntentInterval) or periodic (--intentRate)",
                intentPolicy);
        AddNumber(cmd,
                  "intentRate",
                  "Intents per second of the periodic policy [Hz], above 0 and at most the "
                  "traffic's step rate (needs --intentPolicy=periodic)",
                  intentRate);
        AddNumber(cmd,
                  "penetration",
                  "share of the vehicles equipped with the MSCM service, within [0, 1]; the "
                  "others send nothing and are neither HV nor RV",
                  penetration);
        AddNumber(cmd,
                  "truckPenetration",
                  "share of the trucks equipped, within [0, 1] (default: --penetration, which "
                  "then sets the cars' share only)",
                  truckPenetration);
        AddText(cmd, "predictor", "baseline, baseline-ca, intent or intent-v2x", predictor);
        AddNumber(cmd, "dPred", "intent predictor window ahead of the ego [m]", dPred);
        AddText(cmd, "benefit", "own-gain or full-incentive", benefit);
        AddText(cmd, "directions", "overtaking or both", directions);
        AddText(cmd, "channel", "ideal (instant, lossless) or wave (IEEE 802.11p)", channel);
        AddText(cmd,
                "radio",
                "802.11p radio: highway (ns-3's PHY and MAC on the module's scalable "
                "channel), stock (ns-3's YansWifiChannel, for comparison) or abstract "
                "(the link abstraction: the same physics without per-receiver events); "
                "needs --channel=wave",
                radio);
        AddNumber(cmd, "txPower", "802.11p transmit power [dBm] (needs wave)", txPower);
        AddNumber(cmd,
                  "dataRate",
                  "802.11p data rate of every frame on 10 MHz: " +
                      HighwayWifiHelper::GetDataRateList() + " [Mb/s] (needs wave)",
                  dataRate);
        AddNumber(cmd,
                  "rxSensitivity",
                  "802.11p receivers ignore weaker signals entirely, as ns-3 defines "
                  "RxSensitivity: for 20 MHz, so 3 dB lower on the 10 MHz channel [dBm] "
                  "(needs wave)",
                  rxSensitivity);
        AddNumber(cmd,
                  "floor",
                  "interference floor of the highway channel: weaker signals are not "
                  "delivered, not even as interference [dBm]; -1000: none (needs wave and "
                  "--radio=highway)",
                  floor);
        AddText(cmd,
                "propagation",
                "802.11p path loss: two-ray (ns-3's two-ray ground) or winner-b1 (WINNER+ B1 "
                "line of sight as 3GPP TR 36.885 uses it on highways); needs --channel=wave",
                propagation);
        AddNumber(cmd,
                  "shadowing",
                  "standard deviation of log-normal shadowing [dB] within [0, 20]; 0: none "
                  "(TR 36.885: 3; needs wave)",
                  shadowing);
        AddNumber(cmd,
                  "shadowingDistance",
                  "shadowing decorrelation distance [m] within [0, 1000]: 0 draws anew for "
                  "every frame and receiver, > 0 keeps one value per link that decorrelates "
                  "as the pair's distance changes (TR 36.885, freeway: 25; needs --shadowing)",
                  shadowingDistance);
        AddText(cmd, "pcap", "pcap file prefix of the radio (empty: none; needs wave)", pcap);
        AddText(cmd, "db", "outcome database (SQLite; --db= writes none)", db);
        cmd.AddValue("quiet",
                     "no progress on stderr",
                     MakeBoundCallback(&Parameters::Store, &m_text["quiet"]),
                     "false");
        cmd.AddValue("channelMetrics",
                     "measure the radio's channel metrics (PDR and losses by distance, busy "
                     "ratio, inter-reception time, access delay; --channel=wave): true or false",
                     MakeBoundCallback(&Parameters::Store, &m_text["channelMetrics"]),
                     "true");
    }

    /// \return an empty string if every option is valid, else what is wrong
    std::string Check()
    {
        for (const auto& [name, target] : m_numbers)
        {
            const Text& t = m_text[name];
            if (t.given && !ParseNumber(t.text, *target))
            {
                return "--" + name + "=" + t.text + ": not a number";
            }
        }
        const Text& q = m_text["quiet"];
        if (q.given)
        {
            if (q.text.empty() || q.text == "true" || q.text == "1")
            {
                quiet = true;
            }
            else if (q.text == "false" || q.text == "0")
            {
                quiet = false;
            }
            else
            {
                return "--quiet=" + q.text + ": use --quiet, --quiet=true or --quiet=false";
            }
        }
        const Text& cm = m_text["channelMetrics"];
        if (cm.given)
        {
            if (cm.text.empty() || cm.text == "true" || cm.text == "1")
            {
                channelMetrics = true;
            }
            else if (cm.text == "false" || cm.text == "0")
            {
                channelMetrics = false;
            }
            else
            {
                return "--channelMetrics=" + cm.text + ": use true or false";
            }
        }
        if (scenario != "no-obstacle" && scenario != "obstacle")
        {
            return "unknown --scenario=" + scenario + " (use no-obstacle or obstacle)";
        }
        if (!(density > 0.0))
        {
            return "--density must be > 0 vehicles/km/lane";
        }
        if (!(duration > 0.0))
        {
            return "--duration must be > 0 s";
        }
        if (!(warmup >= 0.0))
        {
            return "--warmup must be >= 0 s";
        }
        if (!(length > 0.0))
        {
            return "--length must be > 0 m";
        }
        if (!(truckShare >= 0.0 && truckShare <= 1.0))
        {
            return "--truckShare must be within [0, 1]";
        }
        if (!(penetration >= 0.0 && penetration <= 1.0))
        {
            return "--penetration=" + m_text["penetration"].text +
                   ": the equipped share must be within [0, 1]";
        }
        if (!m_text["truckPenetration"].given)
        {
            truckPenetration = penetration;
        }
        if (!(truckPenetration >= 0.0 && truckPenetration <= 1.0))
        {
            return "--truckPenetration=" + m_text["truckPenetration"].text +
                   ": the equipped share must be within [0, 1]";
        }
        CoordinationController::Predictor pr;
        if (!CoordinationController::ParsePredictor(predictor, pr))
        {
            return "unknown --predictor=" + predictor +
                   " (use baseline, baseline-ca, intent or intent-v2x)";
        }
        if (!(dPred > 0.0 && dPred < length))
        {
            return "--dPred must be within (0, " + RunParameters::FormatDouble(length) +
                   ") m: more than zero and less than the road (--length)";
        }
        if (benefit != "own-gain" && benefit != "full-incentive")
        {
            return "unknown --benefit=" + benefit + " (use own-gain or full-incentive)";
        }
        if (directions != "overtaking" && directions != "both")
        {
            return "unknown --directions=" + directions + " (use overtaking or both)";
        }
        if (intentPolicy != "tracking" && intentPolicy != "periodic")
        {
            return "unknown --intentPolicy=" + intentPolicy + " (use tracking or periodic)";
        }
        if (m_text["intentRate"].given && intentPolicy != "periodic")
        {
            return "--intentRate=" + m_text["intentRate"].text +
                   ": the rate of the periodic policy (needs --intentPolicy=periodic)";
        }
        if (!(intentRate > 0.0) || std::isinf(intentRate))
        {
            return "--intentRate=" + m_text["intentRate"].text + ": must be above 0 Hz";
        }
        if (channel != "ideal" && channel != "wave")
        {
            return "unknown --channel=" + channel + " (use ideal or wave)";
        }
        if (!HighwayWifiHelper::IsChannelKind(radio))
        {
            return "unknown --radio=" + radio + " (use highway, stock or abstract)";
        }
        if (radio != "highway" && channel != "wave")
        {
            return "--radio=" + radio +
                   ": only the 802.11p channel has a radio (needs "
                   "--channel=wave)";
        }
        const bool radioGiven = m_text["txPower"].given || m_text["rxSensitivity"].given ||
                                m_text["floor"].given || m_text["dataRate"].given;
        if (radioGiven && channel != "wave")
        {
            return "--txPower, --rxSensitivity, --floor and --dataRate set the 802.11p radio "
                   "(needs --channel=wave)";
        }
        if (!HighwayWifiHelper::IsDataRate(dataRate))
        {
            return "--dataRate=" + m_text["dataRate"].text +
                   ": not an 802.11p rate on 10 MHz (use " + HighwayWifiHelper::GetDataRateList() +
                   " Mb/s)";
        }
        if (!HighwayWifiHelper::IsPropagation(propagation))
        {
            return "unknown --propagation=" + propagation + " (use two-ray or winner-b1)";
        }
        const bool propagationGiven = propagation != "two-ray" || m_text["shadowing"].given ||
                                      m_text["shadowingDistance"].given;
        if (propagationGiven && channel != "wave")
        {
            return "--propagation, --shadowing and --shadowingDistance set the 802.11p "
                   "propagation (needs --channel=wave)";
        }
        if (!(shadowing >= 0.0 && shadowing <= 20.0))
        {
            return "--shadowing must be within [0, 20] dB (0: none)";
        }
        if (!(shadowingDistance >= 0.0 && shadowingDistance <= 1000.0))
        {
            return "--shadowingDistance must be within [0, 1000] m (0: independent per frame)";
        }
        if (shadowingDistance > 0.0 && shadowing == 0.0)
        {
            return "--shadowingDistance=" + m_text["shadowingDistance"].text +
                   ": correlates shadowing, which is off (needs --shadowing > 0)";
        }
        if (!(txPower >= -20.0 && txPower <= 40.0))
        {
            return "--txPower must be within [-20, 40] dBm";
        }
        if (!(rxSensitivity >= -130.0 && rxSensitivity <= -30.0))
        {
            return "--rxSensitivity must be within [-130, -30] dBm";
        }
        if (!(floor == -1000.0 || (floor >= -130.0 && floor <= -30.0)))
        {
            return "--floor must be -1000 (none) or within [-130, -30] dBm";
        }
        if (floor != -1000.0 && radio == "abstract")
        {
            return "--floor=" + m_text["floor"].text +
                   ": the link abstraction has no interference floor (every signal above "
                   "RxSensitivity interferes; use --rxSensitivity)";
        }
        if (floor != -1000.0 && radio != "highway")
        {
            return "--floor=" + m_text["floor"].text +
                   ": stock YansWifiChannel has no interference floor (use --radio=highway, "
                   "or --rxSensitivity, which both channels apply)";
        }
        if (!pcap.empty() && channel != "wave")
        {
            return "--pcap=" + pcap +
                   ": the ideal channel sends no packets to capture (needs "
                   "--channel=wave)";
        }
        if (!pcap.empty() && radio == "abstract")
        {
            return "--pcap=" + pcap +
                   ": the link abstraction writes no capture (use --radio=highway)";
        }
        if (!pcap.empty())
        {
            const std::string why = CheckPcapPrefix(pcap);
            if (!why.empty())
            {
                return "--pcap=" + pcap + ": " + why;
            }
        }
        return "";
    }

    /// \brief Records every option. \param rp the run's parameters
    void Record(RunParameters& rp) const
    {
        rp.AddOption("scenario", scenario);
        for (const auto& [name, target] : m_numbers)
        {
            rp.AddOption(name, RunParameters::FormatDouble(*target));
        }
        rp.AddOption("predictor", predictor);
        rp.AddOption("benefit", benefit);
        rp.AddOption("directions", directions);
        rp.AddOption("intentPolicy", intentPolicy);
        rp.AddOption("channel", channel);
        rp.AddOption("radio", radio);
        rp.AddOption("propagation", propagation);
        // Where outputs go and what the console shows change no result.
        rp.AddOption("pcap", pcap, false);
        rp.AddOption("db", db, false);
        rp.AddOption("quiet", quiet ? "true" : "false", false);
        rp.AddOption("channelMetrics", channelMetrics ? "true" : "false", false);
    }

  private:
    /// An option's text as given.
    struct Text
    {
        bool given = false; //!< on the command line
        std::string text;   //!< its value
    };

    /// \brief CommandLine callback: keeps the text. \param t where \param v the text
    /// \return true (checked later, with a clear message)
    static bool Store(Text* t, std::string v)
    {
        t->given = true;
        t->text = v;
        return true;
    }

    /// \brief CommandLine callback: the text as given. \param t where \param v the text
    /// \return true
    static bool StoreString(std::string* t, std::string v)
    {
        *t = v;
        return true;
    }

    /// \brief Registers a text option.
    void AddText(CommandLine& cmd, const std::string& name, const std::string& help, std::string& v)
    {
        cmd.AddValue(name, help, MakeBoundCallback(&Parameters::StoreString, &v), v);
    }

    /// \brief Registers a number option taken as text.
    void AddNumber(CommandLine& cmd, const std::string& name, const std::string& help, double& v)
    {
        m_numbers.emplace_back(name, &v);
        cmd.AddValue(name,
                     help,
                     MakeBoundCallback(&Parameters::Store, &m_text[name]),
                     RunParameters::FormatDouble(v));
    }

    std::map<std::string, Text> m_text;                     //!< option texts (stable nodes)
    std::vector<std::pair<std::string, double*>> m_numbers; //!< number options
};

/**
 * \param checker a number or time checker
 * \return its range as an interval, e.g. "[0, +inf)" (from the "type lo:hi" of
 * GetUnderlyingTypeInformation; the type's own extremes shown as infinite)
 */
std::string
RangeOf(Ptr<const AttributeChecker> checker)
{
    const std::string info = checker->GetUnderlyingTypeInformation();
    const size_t space = info.rfind(' ');
    const size_t colon = info.find(':', space == std::string::npos ? 0 : space);
    if (space == std::string::npos || colon == std::string::npos)
    {
        return info;
    }
    const bool time = checker->GetValueTypeName() == "ns3::TimeValue";
    auto bound = [time](const std::string& b, bool& infinite) {
        const double x = std::strtod(b.c_str(), nullptr);
        infinite = std::abs(x) >= 9e18; // int64, uint64, Time and double extremes
        if (infinite)
        {
            return std::string(x < 0 ? "-inf" : "+inf");
        }
        if (!time)
        {
            return b;
        }
        std::ostringstream os;
        const Time t(b);
        os << (Abs(t) < Seconds(1) && !t.IsZero() ? t.As(Time::MS) : t.As(Time::S));
        return os.str();
    };
    bool loInf;
    bool hiInf;
    const std::string lo = bound(info.substr(space + 1, colon - space - 1), loInf);
    const std::string hi = bound(info.substr(colon + 1), hiInf);
    return (loInf ? "(" : "[") + lo + ", " + hi + (hiInf ? ")" : "]");
}

/**
 * \brief Checks number, time and enum values of attributes and global values on the command
 * line, before CommandLine parses them: ns-3 aborts (exit 134) on "--RngRun=3x",
 * "--ns3::HighwayTraffic::CarTimeGap=1.2x", a time it cannot read or an unknown enum name,
 * and prints "Invalid command-line argument" and the whole help for a value out of range.
 * \param argc argument count
 * \param argv arguments
 * \return an empty string if every such value is well formed, else what is wrong
 */
std::string
CheckAttributeValues(int argc, char* argv[])
{
    static const std::regex time(
        "[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?(s|ms|us|ns|ps|fs|min|h|d|y)?");
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const size_t start = arg.find_first_not_of('-');
        const size_t eq = arg.find('=');
        if (arg.rfind("-", 0) != 0 || start == std::string::npos || eq == std::string::npos)
        {
            continue;
        }
        const std::string name = arg.substr(start, eq - start);
        const std::string value = arg.substr(eq + 1);
        Ptr<const AttributeChecker> checker;
        const size_t colons = name.rfind("::");
        if (colons != std::string::npos)
        {
            TypeId tid;
            TypeId::AttributeInformation info;
            if (TypeId::LookupByNameFailSafe(name.substr(0, colons), &tid) &&
                tid.LookupAttributeByName(name.substr(colons + 2), &info))
            {
                checker = info.checker;
            }
        }
        else
        {
            for (auto g = GlobalValue::Begin(); g != GlobalValue::End(); ++g)
            {
                if ((*g)->GetName() == name)
                {
                    checker = (*g)->GetChecker();
                }
            }
        }
        if (!checker)
        {
            continue; // a program option, or unknown: CommandLine reports it
        }
        const std::string type = checker->GetValueTypeName();
        double number;
        std::string expected;
        if (type == "ns3::DoubleValue" && !ParseNumber(value, number))
        {
            expected = "a number";
        }
        else if (type == "ns3::UintegerValue" || type == "ns3::IntegerValue")
        {
            // Digits only, after a sign for signed attributes.
            const size_t first = type == "ns3::IntegerValue" && value.rfind("-", 0) == 0 ? 1 : 0;
            if (value.size() <= first ||
                value.find_first_not_of("0123456789", first) != std::string::npos)
            {
                expected = type == "ns3::IntegerValue" ? "an integer" : "a non-negative integer";
            }
        }
        else if (type == "ns3::TimeValue" && !std::regex_match(value, time))
        {
            expected = "a time (a number and a unit: s, ms, us, ns, min, h, ...)";
        }
        else if (type == "ns3::EnumValue")
        {
            // The names, separated by '|' (ns-3 asserts on an unknown one).
            const std::string names = "|" + checker->GetUnderlyingTypeInformation() + "|";
            if (value.find('|') != std::string::npos ||
                names.find("|" + value + "|") == std::string::npos)
            {
                expected = "one of " + checker->GetUnderlyingTypeInformation();
            }
        }
        if (!expected.empty())
        {
            return "--" + name + "=" + value + ": not " + expected;
        }
        // A well-formed value out of the checker's range: CommandLine would print "Invalid
        // command-line argument" and the whole help.
        Ptr<AttributeValue> v = checker->Create();
        if (v->DeserializeFromString(value, checker) && !checker->Check(*v))
        {
            return "--" + name + "=" + value + ": out of range: allowed " + RangeOf(checker);
        }
    }
    return "";
}

/**
 * \brief Refuses a road the machine cannot hold: the memory a run needs, estimated from the
 * vehicles it will populate, against what the machine has available.
 *
 * The figures are peak resident memory of real runs (`/usr/bin/time -v`, optimized build, 25
 * veh/km/lane, 5 km and 10 km, 750 and 1500 vehicles, no warm-up; 30 s ideal, 10 s ideal
 * with intent-v2x, 3 s over 802.11p): the difference of the two divided by the difference of
 * their vehicles, and the 5 km run's rest (manual, "Usage").
 * \param p the run's parameters (checked)
 * \return an empty string if the estimate fits into MemAvailable (or /proc/meminfo cannot
 * be read), else the figures
 */
std::string
CheckMemory(const Parameters& p)
{
    // Measured bytes per vehicle (802.11p: devices, MAC queues, Intent stores; ideal with
    // intent-v2x: Intent stores; ideal otherwise: the traffic and the application) and the
    // fixed part (ns-3, the module, the program): 5 km and 10 km at 25 veh/km/lane.
    const double kib = 1024.0;
    const double perVehicle = p.channel == "wave"           ? 132.1 * kib
                              : p.predictor == "intent-v2x" ? 20.0 * kib
                                                            : 2.9 * kib;
    const double fixed = 24.8 * kib * kib;
    Ptr<HighwayTraffic> defaults = CreateObject<HighwayTraffic>();
    UintegerValue lanes;
    UintegerValue directions;
    defaults->GetAttribute("LanesPerDirection", lanes);
    defaults->GetAttribute("Directions", directions);
    const double vehicles = std::round(p.density * p.length / 1000.0) *
                            static_cast<double>(lanes.Get() * directions.Get());
    const double need = fixed + perVehicle * vehicles;
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double availableKb = -1.0;
    while (meminfo >> key)
    {
        double value;
        std::string unit;
        if (!(meminfo >> value >> unit))
        {
            break;
        }
        if (key == "MemAvailable:")
        {
            availableKb = value;
            break;
        }
    }
    if (availableKb < 0.0 || need <= availableKb * 1024.0)
    {
        return "";
    }
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << "--length=" << RunParameters::FormatDouble(p.length)
       << " and --density=" << RunParameters::FormatDouble(p.density) << ": "
       << static_cast<uint64_t>(vehicles) << " vehicles need about " << need / 1e9
       << " GB of memory (measured: " << perVehicle / 1e3 << " kB per vehicle on the "
       << (p.channel == "wave" ? "802.11p" : "ideal") << " channel"
       << (p.channel != "wave" && p.predictor == "intent-v2x" ? " with intent-v2x" : "")
       << "), more than the " << availableKb * 1024.0 / 1e9
       << " GB this machine has available (MemAvailable)";
    return os.str();
}

/// \param c a vehicle class \return its name in the database (car, truck, obstacle)
const char*
VehicleClassName(VehicleParams::Class c)
{
    switch (c)
    {
    case VehicleParams::CAR:
        return "car";
    case VehicleParams::TRUCK:
        return "truck";
    case VehicleParams::OBSTACLE:
        return "obstacle";
    }
    return "unknown";
}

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
    void Sample(Ptr<const HighwayTraffic> traffic)
    {
        if (!measuring)
        {
            return;
        }
        const TrafficState& st = traffic->GetState();
        for (uint32_t i = 0; i < st.GetN(); ++i)
        {
            if (st.GetParams(i).IsObstacle())
            {
                continue;
            }
            speedSum[st.GetGlobalLane(i)] += st.GetSpeed(i);
            ++samples[st.GetGlobalLane(i)];
        }
    }

    /// \brief LaneChange trace sink.
    void LaneChanged(uint32_t id, uint32_t direction, uint32_t from, uint32_t to, bool directed)
    {
        if (measuring)
        {
            ++changesOut[direction * lanesPerDirection + from];
            ++changesIn[direction * lanesPerDirection + to];
        }
    }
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
    double Elapsed() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    /// \return CPU seconds of this process so far
    static double Cpu()
    {
        return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
    }

    /// \brief Keeps the clocks at the end of the warm-up (the measured part's cost).
    void MarkWarmupEnd()
    {
        warmupWall = Elapsed();
        warmupCpu = Cpu();
    }

    /// \brief CoordinationStarted trace sink.
    void Started(const CoordinationRecord& r)
    {
        if (r.triggerTime + 1e-9 >= warmup)
        {
            ++coordinations;
        }
    }

    /// \brief Step trace sink: a line every few wall-clock seconds.
    void Step(Ptr<const HighwayTraffic>)
    {
        if (quiet || ++steps % 10 != 0)
        {
            return;
        }
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::seconds(5))
        {
            return;
        }
        last = now;
        const double t = Simulator::Now().GetSeconds();
        const double wall = Elapsed();
        const double speed = wall > 0.0 ? t / wall : 0.0;
        std::cerr << std::fixed << std::setprecision(1) << "highway-intent: " << t << " of " << end
                  << " s simulated" << (t < warmup ? " (warm-up)" : "") << ", " << speed << " s/s, "
                  << coordinations << " coordinations, about "
                  << (speed > 0.0 ? (end - t) / speed : 0.0) << " s left" << std::endl;
        std::cerr.unsetf(std::ios::floatfield);
    }
};

/// \return the current UTC time in ISO 8601 with microseconds
std::string
UtcNow()
{
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const auto us =
        std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count() %
        1000000;
    std::tm tm;
    gmtime_r(&t, &tm);
    char buffer[40];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%S", &tm);
    std::ostringstream os;
    os << buffer << "." << std::setw(6) << std::setfill('0') << us << "Z";
    return os.str();
}

} // namespace

int
main(int argc, char* argv[])
{
    const auto wallStart = std::chrono::steady_clock::now();
    Parameters p;
    CommandLine cmd(__FILE__);
    p.AddTo(cmd);
    // 1. Everything is checked before anything runs or is written.
    std::string error = CheckAttributeValues(argc, argv);
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }
    cmd.Parse(argc, argv);
    error = p.Check();
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }
    if (p.intentPolicy == "periodic")
    {
        // Every vehicle's application (a --ns3::MscmApplication:: default given as well is
        // overridden by these options).
        Config::SetDefault("ns3::MscmApplication::IntentPolicy", StringValue("periodic"));
        Config::SetDefault("ns3::MscmApplication::IntentPeriod",
                           TimeValue(Seconds(1.0 / p.intentRate)));
    }

    Ptr<CoordinationController> coordination = CreateObject<CoordinationController>();
    coordination->SetAttribute("Predictor", StringValue(p.predictor));
    coordination->SetAttribute("DPred", DoubleValue(p.dPred));
    coordination->SetAttribute("Benefit", StringValue(p.benefit));
    coordination->SetAttribute("Directions", StringValue(p.directions));
    error = coordination->CheckConfiguration();
    if (error.empty())
    {
        error = CheckMemory(p);
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }

    HighwayTrafficHelper helper;
    helper.SetTrafficAttribute("Density", DoubleValue(p.density));
    helper.SetTrafficAttribute("RoadLength", DoubleValue(p.length));
    helper.SetTrafficAttribute("TruckShare", DoubleValue(p.truckShare));
    helper.SetTrafficAttribute("Obstacle", BooleanValue(p.scenario == "obstacle"));
    helper.SetTrafficAttribute("ObstaclePosition", DoubleValue(p.length / 2));
    Ptr<HighwayTraffic> traffic = helper.CreateOrReport("highway-intent");
    if (!traffic)
    {
        return 1;
    }
    {
        // Trucks keep to the lanes up to TruckHighestLane: a larger share cannot be placed.
        UintegerValue highest;
        UintegerValue lanes;
        traffic->GetAttribute("TruckHighestLane", highest);
        traffic->GetAttribute("LanesPerDirection", lanes);
        const auto truckLanes = std::min<uint64_t>(highest.Get() + 1, lanes.Get());
        const double maxShare = static_cast<double>(truckLanes) / lanes.Get();
        if (p.truckShare > maxShare + 1e-12)
        {
            std::cerr << "highway-intent: --truckShare=" << p.truckShare << " does not fit: "
                      << "trucks may use " << truckLanes << " of the " << lanes.Get()
                      << " lanes (ns3::HighwayTraffic::TruckHighestLane=" << highest.Get()
                      << "), so the share is at most " << maxShare << std::endl;
            return 1;
        }
    }
    // Timers and checks run after traffic steps: periods shorter than a step are refused.
    if (p.intentPolicy == "periodic" &&
        1.0 / p.intentRate < traffic->GetTimeStep().GetSeconds() - 1e-12)
    {
        std::cerr << "highway-intent: --intentRate=" << RunParameters::FormatDouble(p.intentRate)
                  << ": above the traffic's step rate ("
                  << RunParameters::FormatDouble(1.0 / traffic->GetTimeStep().GetSeconds())
                  << " Hz), after whose steps the Intent timer runs" << std::endl;
        return 1;
    }
    error = coordination->CheckConfiguration(traffic->GetTimeStep());
    if (error.empty())
    {
        error = MscmHelper().CheckConfiguration(traffic->GetTimeStep());
    }
    if (!error.empty())
    {
        std::cerr << "highway-intent: " << error << std::endl;
        return 1;
    }
    if (!p.db.empty())
    {
        error = OutcomeDatabase::CheckPath(p.db);
        if (!error.empty())
        {
            std::cerr << "highway-intent: --db=" << p.db << ": " << error << std::endl;
            return 1;
        }
    }

    // 2. The run's identity: every option, global value and attribute.
    RunParameters parameters;
    p.Record(parameters);
    parameters.AddGlobalValues();
    parameters.AddObject(traffic);
    parameters.AddObject(coordination);

    NodeContainer vehicles = helper.Install(traffic);
    coordination->Install(traffic);
    MscmHelper mscm;
    mscm.SetChannel(p.channel);
    mscm.SetPenetration(p.penetration, p.truckPenetration);
    mscm.GetRadio().SetChannelKind(p.radio);
    mscm.GetRadio().SetTxPower(p.txPower);
    mscm.GetRadio().SetDataRate(p.dataRate);
    mscm.GetRadio().SetRxSensitivity(p.rxSensitivity);
    mscm.GetRadio().SetInterferenceFloor(p.floor);
    mscm.GetRadio().SetPropagation(p.propagation);
    mscm.GetRadio().SetShadowing(p.shadowing);
    mscm.GetRadio().SetShadowingDecorrelation(p.shadowingDistance);
    if (!p.pcap.empty())
    {
        mscm.EnablePcap(p.pcap);
    }
    ApplicationContainer apps = mscm.Install(coordination, vehicles);
    mscm.AssignStreams(apps, 1000);
    // The attributes every vehicle's objects have (also when no vehicle is equipped).
    for (const Ptr<Object>& object : mscm.CreateTemplates())
    {
        parameters.AddObject(object);
    }
    if (mscm.GetIdealChannel())
    {
        parameters.AddObject(mscm.GetIdealChannel());
    }
    // The radio as built (the options above and any --ns3:: defaults of its classes); the
    // link abstraction's numbers come from its reference stack (also with no equipped vehicle).
    Ptr<WifiNetDevice> device = mscm.GetDevices().GetN() > 0
                                    ? DynamicCast<WifiNetDevice>(mscm.GetDevices().Get(0))
                                    : nullptr;
    if (!device && p.channel == "wave")
    {
        device = mscm.GetRadio().GetReferenceDevice();
    }
    if (device)
    {
        parameters.AddObject(device->GetPhy(),
                             {"TxPowerStart",
                              "TxPowerEnd",
                              "TxPowerLevels",
                              "TxGain",
                              "RxGain",
                              "RxSensitivity",
                              "CcaSensitivity",
                              "CcaEdThreshold",
                              "RxNoiseFigure"});
        parameters.AddObject(mscm.GetRadio().GetChannel());
        // The rate of every frame, as the station manager was built.
        parameters.AddObject(device->GetRemoteStationManager(),
                             {"DataMode", "ControlMode", "NonUnicastMode"});
    }

    if (p.channel == "wave")
    {
        // The propagation as built, whatever the radio: path loss, shadowing, fading.
        Ptr<PeriodicPropagationLossModel> loss = mscm.GetRadio().GetPropagationLoss();
        parameters.AddObject(loss->GetDeterministic());
        for (Ptr<PropagationLossModel> part = loss->GetFading(); part; part = part->GetNext())
        {
            parameters.AddObject(part);
        }
    }

    // Channel metrics of the radio over the measured part (after the warm-up), the same for
    // every radio: the ns-3 stack (highway, stock) is measured from its own traces by the probe;
    // the link abstraction from its own Outcome and Busy traces, with the same causes.
    Ptr<ChannelMetrics> channelMetrics;
    Ptr<StackChannelMetricsProbe> channelProbe;
    Ptr<AbstractChannelMetricsProbe> abstractProbe;
    if (p.channel == "wave" && p.channelMetrics && mscm.GetDevices().GetN() > 0 && apps.GetN() > 0)
    {
        channelMetrics = CreateObject<ChannelMetrics>();
        channelMetrics->SetWindow(Seconds(p.warmup), Seconds(p.warmup + p.duration));
        channelMetrics->SetNodeCount(vehicles.GetN());
        if (!mscm.GetEquipped().empty())
        {
            // Mixed fleet: the busy ratio of the nodes with a radio only.
            std::vector<uint32_t> stations;
            for (uint32_t k = 0; k < mscm.GetDevices().GetN(); ++k)
            {
                stations.push_back(mscm.GetDevices().Get(k)->GetNode()->GetId());
            }
            channelMetrics->SetStations(stations);
        }
        if (Ptr<AbstractWifiChannel> abstract =
                DynamicCast<AbstractWifiChannel>(mscm.GetRadio().GetChannel()))
        {
            abstractProbe = CreateObject<AbstractChannelMetricsProbe>();
            abstractProbe->Attach(channelMetrics, mscm.GetDevices(), abstract);
        }
        else
        {
            channelProbe = CreateObject<StackChannelMetricsProbe>();
            UintegerValue protocol;
            DynamicCast<MscmApplication>(apps.Get(0))
                ->GetTransport()
                ->GetAttribute("Protocol", protocol);
            channelProbe->SetAttribute("Protocol", protocol);
            channelProbe->Attach(channelMetrics,
                                 mscm.GetDevices(),
                                 mscm.GetRadio().GetPropagationLoss());
        }
    }

    const RoadGeometry& road = traffic->GetRoad();
    LaneStats stats;
    stats.speedSum.assign(road.GetTotalLanes(), 0.0);
    stats.samples.assign(road.GetTotalLanes(), 0);
    stats.changesOut.assign(road.GetTotalLanes(), 0);
    stats.changesIn.assign(road.GetTotalLanes(), 0);
    stats.lanesPerDirection = road.GetLanesPerDirection();
    traffic->TraceConnectWithoutContext("Step", MakeCallback(&LaneStats::Sample, &stats));
    traffic->TraceConnectWithoutContext("LaneChange",
                                        MakeCallback(&LaneStats::LaneChanged, &stats));
    // Mixed fleets: the same figures per class and equipment.
    FleetStatistics fleet(traffic->GetState(), mscm.GetEquipped());
    traffic->TraceConnectWithoutContext(
        "Step",
        Callback<void, Ptr<const HighwayTraffic>>([&stats, &fleet](Ptr<const HighwayTraffic> t) {
            if (stats.measuring)
            {
                fleet.Sample(t->GetState());
            }
        }));
    traffic->TraceConnectWithoutContext(
        "LaneChange",
        Callback<void, uint32_t, uint32_t, uint32_t, uint32_t, bool>(
            [&stats, &fleet](uint32_t id, uint32_t, uint32_t, uint32_t, bool) {
                if (stats.measuring)
                {
                    fleet.CountLaneChange(id);
                }
            }));
    Progress progress;
    progress.start = wallStart;
    progress.last = std::chrono::steady_clock::now();
    progress.end = p.warmup + p.duration;
    progress.warmup = p.warmup;
    progress.quiet = p.quiet;
    traffic->TraceConnectWithoutContext("Step", MakeCallback(&Progress::Step, &progress));
    coordination->TraceConnectWithoutContext("CoordinationStarted",
                                             MakeCallback(&Progress::Started, &progress));
    // The measured part starts: its counters from zero, the warm-up's messages kept apart.
    MscmStatistics warmupMessages;
    Simulator::Schedule(Seconds(p.warmup),
                        [&stats, &progress, &warmupMessages, traffic, coordination]() {
                            traffic->ResetCounters();
                            warmupMessages = coordination->GetMessageStatistics();
                            coordination->ResetMessageStatistics();
                            stats.measuring = true;
                            progress.MarkWarmupEnd();
                        });

    const TrafficState& st = traffic->GetState();
    uint32_t cars = 0;
    uint32_t trucks = 0;
    for (uint32_t i = 0; i < st.GetN(); ++i)
    {
        cars += st.GetParams(i).vehicleClass == VehicleParams::CAR;
        trucks += st.GetParams(i).vehicleClass == VehicleParams::TRUCK;
    }
    const double vehicleHours = (cars + trucks) * p.duration / 3600.0;

    OutcomeDatabase::Run run;
    run.runId = parameters.GetRunId();
    run.configId = parameters.GetConfigId();
    run.scenario = p.scenario;
    run.density = p.density;
    run.predictor = p.predictor;
    run.channel = p.channel;
    if (p.channel == "wave")
    {
        // The ideal channel has no radio: NULL in the database.
        run.radio = p.radio;
        run.propagation = p.propagation;
        run.shadowingDb = p.shadowing;
        run.shadowingDistance = p.shadowingDistance;
    }
    run.dPred = p.dPred;
    run.benefit = p.benefit;
    run.directions = p.directions;
    run.seed = RngSeedManager::GetSeed();
    run.run = RngSeedManager::GetRun();
    run.duration = p.duration;
    run.warmup = p.warmup;
    run.length = p.length;
    run.vehicles = cars + trucks;
    run.vehicleHours = vehicleHours;
    run.penetration = p.penetration;
    run.truckPenetration = p.truckPenetration;
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        run.equipped += !st.GetParams(st.IndexOf(id)).IsObstacle() && mscm.IsEquipped(id);
    }
    run.ns3Version = RunParameters::GetNs3Version();
    run.moduleVersion = RunParameters::GetModuleVersion();
    run.parameters = parameters.ToJson();
    run.startedAt = UtcNow();
    for (int i = 0; i < argc; ++i)
    {
        run.commandLine += (i ? " " : "") + std::string(argv[i]);
    }

    // 3. A `running` row first; everything else with `complete` at the end.
    std::unique_ptr<OutcomeDatabase> db;
    if (!p.db.empty())
    {
        try
        {
            db = std::make_unique<OutcomeDatabase>(p.db);
            db->BeginRun(run);
        }
        catch (const std::runtime_error& e)
        {
            std::cerr << "highway-intent: --db=" << p.db << ": " << e.what() << std::endl;
            return 1;
        }
    }
    try
    {
        traffic->Start();
        Simulator::Stop(Seconds(p.warmup + p.duration));
        Simulator::Run();
    }
    catch (const std::exception& e)
    {
        std::cerr << "highway-intent: the run failed at " << Simulator::Now().GetSeconds()
                  << " s: " << e.what() << std::endl;
        if (db)
        {
            db->FailRun(run.runId, e.what(), progress.Elapsed());
        }
        return 1;
    }

    // 4. Outcomes: coordinations triggered after the warm-up (those still in progress at the
    // end are written as such, and counted in no rate).
    OutcomeDatabase::Results results;
    uint32_t ok = 0;
    uint32_t failedNegotiation = 0;
    uint32_t failedExecution = 0;
    std::vector<double> offsets;
    std::map<std::string, uint32_t> reasons;
    for (const CoordinationRecord& r : coordination->GetRecords())
    {
        if (r.triggerTime + 1e-9 < p.warmup)
        {
            continue;
        }
        results.coordinations.push_back(r);
        reasons[std::string(CoordinationRecord::OutcomeName(r.outcome)) + "/" +
                CoordinationRecord::ReasonName(r.reason)]++;
        if (r.outcome == CoordinationRecord::SUCCESSFUL)
        {
            ++ok;
            offsets.push_back(r.intendedTime - r.actualTime);
        }
        else if (r.outcome == CoordinationRecord::UNSUCCESSFUL_NEGOTIATION)
        {
            ++failedNegotiation;
        }
        else
        {
            ++failedExecution;
        }
    }
    for (const CoordinationRecord& r : coordination->GetActive())
    {
        if (r.triggerTime + 1e-9 >= p.warmup)
        {
            results.coordinations.push_back(r);
            ++results.activeAtEnd;
        }
    }
    for (uint32_t gl = 0; gl < road.GetTotalLanes(); ++gl)
    {
        OutcomeDatabase::Lane lane;
        lane.direction = gl / road.GetLanesPerDirection();
        lane.lane = gl % road.GetLanesPerDirection();
        lane.vehicleHours = stats.samples[gl] * traffic->GetTimeStep().GetSeconds() / 3600.0;
        lane.meanSpeed = stats.samples[gl] ? stats.speedSum[gl] / stats.samples[gl] * 3.6 : 0.0;
        lane.flow = traffic->GetCrossings()[gl] / p.duration * 3600.0;
        lane.laneChangesOut = stats.changesOut[gl];
        lane.laneChangesIn = stats.changesIn[gl];
        results.lanes.push_back(lane);
    }
    for (uint32_t id = 0; id < st.GetN(); ++id)
    {
        const VehicleParams& vp = st.GetParams(st.IndexOf(id));
        OutcomeDatabase::Vehicle v;
        v.id = id;
        v.className = VehicleClassName(vp.vehicleClass);
        v.equipped = !vp.IsObstacle() && mscm.IsEquipped(id);
        v.desiredSpeed = vp.IsObstacle() ? 0.0 : st.GetDesiredSpeed(st.IndexOf(id)) * 3.6;
        results.vehicles.push_back(v);
    }
    for (const FleetStatistics::Group& g : fleet.GetGroups())
    {
        OutcomeDatabase::Fleet f;
        f.className = VehicleClassName(g.vehicleClass);
        f.equipped = g.equipped;
        f.vehicles = g.vehicles;
        f.vehicleHours = g.VehicleHours(traffic->GetTimeStep().GetSeconds());
        f.meanSpeed = g.MeanSpeed() * 3.6;
        f.laneChanges = g.laneChanges;
        results.fleet.push_back(f);
    }
    results.messages = coordination->GetMessageStatistics();
    results.warmupMessages = warmupMessages;
    results.laneChanges = traffic->GetLaneChangeCount();
    results.checks = coordination->GetCounters().checks;
    results.predictions = coordination->GetCounters().predictions;
    results.triggers = coordination->GetCounters().triggers;
    results.simulatedEvents = Simulator::GetEventCount();
    results.overlaps = traffic->GetOverlapCount();
    results.wallSeconds = progress.Elapsed();
    if (channelProbe)
    {
        channelProbe->Finish();
    }
    if (abstractProbe)
    {
        abstractProbe->Finish();
    }
    if (channelMetrics)
    {
        results.radio = p.radio;
        results.channelMetrics = channelMetrics->GetRows();
    }
    if (db)
    {
        try
        {
            db->CompleteRun(run, results);
        }
        catch (const std::runtime_error& e)
        {
            // CompleteRun has set the run `failed` with this error (if the database lets it).
            std::cerr << "highway-intent: --db=" << p.db << ": " << e.what()
                      << " (the run is marked failed)" << std::endl;
            return 1;
        }
    }

    // 5. The one-screen summary.
    std::cout << "highway-intent: scenario " << p.scenario << ", density " << p.density
              << " veh/km/lane, road " << p.length << " m, RngRun " << run.run << "\n"
              << "vehicles: " << cars + trucks << " (" << cars << " cars, " << trucks << " trucks)"
              << (traffic->GetObstacleId() != TrafficState::NONE ? " + obstacle" : "")
              << ", warm-up " << p.warmup << " s, measured " << p.duration << " s\n"
              << "direction lane  mean speed [km/h]  flow [veh/h]\n";
    std::cout << std::fixed << std::setprecision(1);
    for (const OutcomeDatabase::Lane& lane : results.lanes)
    {
        std::cout << std::setw(9) << lane.direction << std::setw(5) << lane.lane << std::setw(19)
                  << lane.meanSpeed << std::setw(14) << lane.flow << "\n";
    }
    if (!mscm.GetEquipped().empty())
    {
        std::cout << "equipped: " << run.equipped << " of " << cars + trucks << " vehicles ("
                  << 100.0 * run.equipped / std::max(1U, cars + trucks) << " %; penetration "
                  << RunParameters::FormatDouble(p.penetration) << ", trucks "
                  << RunParameters::FormatDouble(p.truckPenetration) << ")\n"
                  << "class  equipped  vehicles  mean speed [km/h]  lane changes/veh-h\n";
        for (const OutcomeDatabase::Fleet& f : results.fleet)
        {
            std::cout << std::setw(5) << f.className << std::setw(10) << (f.equipped ? "yes" : "no")
                      << std::setw(10) << f.vehicles << std::setw(19) << f.meanSpeed
                      << std::setw(20) << (f.vehicleHours > 0 ? f.laneChanges / f.vehicleHours : 0)
                      << "\n";
        }
    }
    std::cout << "lane changes per vehicle-hour: " << results.laneChanges / vehicleHours << "\n"
              << "overlaps (vehicle pairs of a lane, over every step since the start; must be 0): "
              << traffic->GetOverlapCount() << "\n";
    const uint32_t total = ok + failedNegotiation + failedExecution;
    const uint32_t failed = failedNegotiation + failedExecution;
    // What the predictor and the trigger may know (CoordinationController and
    // VehiclePerception attributes).
    std::string knowledge;
    Ptr<Object> perception;
    if (apps.GetN() > 0)
    {
        perception = DynamicCast<MscmApplication>(apps.Get(0))->GetPerception();
    }
    for (const char* name : {"Neighbours",
                             "NeighbourModel",
                             "SeparationMode",
                             "SensorRange",
                             "WindowBehind",
                             "WindowEdge",
                             "WindowRear"})
    {
        const bool perceived = std::string(name) == "NeighbourModel" ||
                               std::string(name) == "SeparationMode" ||
                               std::string(name) == "SensorRange";
        if (perceived && !perception)
        {
            continue;
        }
        StringValue value;
        (perceived ? perception : Ptr<Object>(coordination))->GetAttribute(name, value);
        knowledge += std::string(knowledge.empty() ? "" : ", ") + name + " " + value.Get();
    }
    std::cout << "predictor " << coordination->GetPredictorName() << ", benefit " << p.benefit
              << ", directions " << p.directions << ", dPred " << p.dPred << " m, channel "
              << p.channel << "\n";
    if (p.channel == "wave")
    {
        std::cout << "radio: " << p.radio << " channel, " << p.dataRate << " Mb/s, tx " << p.txPower
                  << " dBm, RxSensitivity " << p.rxSensitivity
                  << " dBm (20 MHz definition), interference floor "
                  << (p.floor == -1000.0 ? std::string("none")
                                         : RunParameters::FormatDouble(p.floor) + " dBm")
                  << "\n"
                  << "propagation: " << p.propagation << ", shadowing "
                  << (p.shadowing == 0.0
                          ? std::string("none")
                          : RunParameters::FormatDouble(p.shadowing) + " dB " +
                                (p.shadowingDistance == 0.0
                                     ? std::string("independent per frame")
                                     : "per link, decorrelation " +
                                           RunParameters::FormatDouble(p.shadowingDistance) + " m"))
                  << "\n";
        if (channelMetrics)
        {
            channelMetrics->PrintSummary(std::cout, p.radio);
        }
    }
    std::cout << "knowledge: " << knowledge << "\n"
              << "coordinations: " << total << " (" << results.activeAtEnd
              << " still in progress at the end, recorded as in_progress, not counted)\n"
              << "successful per vehicle-hour: " << ok / vehicleHours << "\n"
              << "unsuccessful per vehicle-hour: " << failed / vehicleHours << " (negotiation "
              << failedNegotiation / vehicleHours << ", execution "
              << failedExecution / vehicleHours << ")\n"
              << "successful: " << (total ? 100.0 * ok / total : 0.0) << " %\n";
    for (const auto& [name, count] : reasons)
    {
        std::cout << "  " << name << ": " << count << "\n";
    }
    std::sort(offsets.begin(), offsets.end());
    if (!offsets.empty())
    {
        std::cout << std::setprecision(2) << "intended - actual lane-change time [s]:";
        for (double q : {0.1, 0.25, 0.5, 0.75, 0.9})
        {
            size_t k = std::min(offsets.size() - 1,
                                static_cast<size_t>(std::floor(q * (offsets.size() - 1) + 0.5)));
            std::cout << " p" << static_cast<int>(q * 100) << " " << offsets[k];
        }
        std::cout << "\n";
    }
    std::cout << "after the warm-up (the warm-up's counters: phase 'warmup' in the database):\n";
    coordination->GetMessageStatistics().Print(std::cout);
    std::cout << "since the start: trigger checks " << results.checks << ", predictions "
              << results.predictions << ", triggers " << results.triggers << "\n";
    {
        // The measured part's cost: simulated seconds per wall-clock (CPU) second.
        const double cpuTotal = Progress::Cpu();
        const double wall = results.wallSeconds - progress.warmupWall;
        const double cpu = cpuTotal - progress.warmupCpu;
        std::cout << std::setprecision(2) << "cost: wall " << results.wallSeconds << " s, CPU "
                  << cpuTotal << " s; after the warm-up wall " << wall << " s, CPU " << cpu
                  << " s, real-time factor " << (wall > 0.0 ? p.duration / wall : 0.0)
                  << " (wall), " << (cpu > 0.0 ? p.duration / cpu : 0.0) << " (CPU)\n";
    }
    if (db)
    {
        std::cout << "outcomes: " << p.db << " (run " << run.runId << ", wall "
                  << std::setprecision(1) << results.wallSeconds << " s)\n";
    }
    std::cout << std::flush;
    Simulator::Destroy();
    return 0;
}
