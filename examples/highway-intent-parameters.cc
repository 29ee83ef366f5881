/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-intent-parameters.h"

#include "ns3/coordination-controller.h"
#include "ns3/core-module.h"
#include "ns3/highway-traffic.h"
#include "ns3/highway-wifi-helper.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace ns3
{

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

} // namespace

void
HighwayIntentParameters::AddTo(CommandLine& cmd)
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
    AddText(cmd,
            "profile",
            "a profile of options (scenarios/profiles/NAME.profile, or a file), read "
            "before the other options, which override it",
            profile);
    cmd.AddValue("quiet",
                 "no progress on stderr",
                 MakeBoundCallback(&HighwayIntentParameters::Store, &m_text["quiet"]),
                 "false");
    cmd.AddValue("channelMetrics",
                 "measure the radio's channel metrics (PDR and losses by distance, busy "
                 "ratio, inter-reception time, access delay; --channel=wave): true or false",
                 MakeBoundCallback(&HighwayIntentParameters::Store, &m_text["channelMetrics"]),
                 "true");
}

bool
HighwayIntentParameters::ParseFlag(const Text& t, bool& flag)
{
    if (!t.given)
    {
        return true;
    }
    if (t.text.empty() || t.text == "true" || t.text == "1")
    {
        flag = true;
        return true;
    }
    if (t.text == "false" || t.text == "0")
    {
        flag = false;
        return true;
    }
    return false;
}

std::string
HighwayIntentParameters::Check()
{
    for (const auto& [name, target] : m_numbers)
    {
        const Text& t = m_text[name];
        if (t.given && !ParseNumber(t.text, *target))
        {
            return "--" + name + "=" + t.text + ": not a number";
        }
    }
    if (!ParseFlag(m_text["quiet"], quiet))
    {
        return "--quiet=" + m_text["quiet"].text + ": use --quiet, --quiet=true or --quiet=false";
    }
    if (!ParseFlag(m_text["channelMetrics"], channelMetrics))
    {
        return "--channelMetrics=" + m_text["channelMetrics"].text + ": use true or false";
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
        return "--dataRate=" + m_text["dataRate"].text + ": not an 802.11p rate on 10 MHz (use " +
               HighwayWifiHelper::GetDataRateList() + " Mb/s)";
    }
    if (!HighwayWifiHelper::IsPropagation(propagation))
    {
        return "unknown --propagation=" + propagation + " (use two-ray or winner-b1)";
    }
    const bool propagationGiven =
        propagation != "two-ray" || m_text["shadowing"].given || m_text["shadowingDistance"].given;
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
        return "--pcap=" + pcap + ": the link abstraction writes no capture (use --radio=highway)";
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

void
HighwayIntentParameters::Record(RunParameters& rp) const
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
    if (!profile.empty())
    {
        // Where the options came from: they are recorded themselves.
        rp.AddOption("profile", profile, false);
    }
}

bool
HighwayIntentParameters::Store(Text* t, std::string v)
{
    t->given = true;
    t->text = v;
    return true;
}

bool
HighwayIntentParameters::StoreString(std::string* t, std::string v)
{
    *t = v;
    return true;
}

void
HighwayIntentParameters::AddText(CommandLine& cmd,
                                 const std::string& name,
                                 const std::string& help,
                                 std::string& v)
{
    cmd.AddValue(name, help, MakeBoundCallback(&HighwayIntentParameters::StoreString, &v), v);
}

void
HighwayIntentParameters::AddNumber(CommandLine& cmd,
                                   const std::string& name,
                                   const std::string& help,
                                   double& v)
{
    m_numbers.emplace_back(name, &v);
    cmd.AddValue(name,
                 help,
                 MakeBoundCallback(&HighwayIntentParameters::Store, &m_text[name]),
                 RunParameters::FormatDouble(v));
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
HighwayIntentParameters::CheckAttributeValues(int argc, char* argv[])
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
HighwayIntentParameters::CheckMemory(const HighwayIntentParameters& p)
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

} // namespace ns3
