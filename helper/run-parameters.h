/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_RUN_PARAMETERS_H
#define INTENT_SHARING_RUN_PARAMETERS_H

#include "ns3/object.h"

#include <map>
#include <set>
#include <string>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief Every parameter of a run as canonical JSON, and the run identifiers derived from it.
 *
 * Sections: "options" (the program's own options), "global" (every ns-3 GlobalValue: RngSeed,
 * RngRun, SchedulerType, ...) and one per object type added ("ns3::HighwayTraffic", ...) with
 * every attribute its TypeId and its parents define. Keys are sorted and every value is a JSON
 * string in one canonical form (doubles in their shortest round-trip form, times as an integer
 * of the largest exact unit), so equal configurations give equal text. The run identifier is
 * the hash of that text without the options that only choose where outputs go; the
 * configuration identifier leaves out RngSeed and RngRun too (it is shared by the seeds of one
 * configuration).
 */
class RunParameters
{
  public:
    /**
     * \brief Records a program option.
     * \param name the option's name (without "--")
     * \param value its value, in canonical form (see FormatDouble)
     * \param identifiesRun false for options that change no result (output paths, console)
     */
    void AddOption(const std::string& name, const std::string& value, bool identifiesRun = true);

    /**
     * \brief Records every readable attribute of an object (its TypeId and parents), under
     * the object's type name; containers of objects and pointers are left out.
     * \param object the object
     * \param only if not empty, these attributes only (some getters of ns-3.37's wifi PHY
     * assert on a 10 MHz channel)
     */
    void AddObject(Ptr<const Object> object, const std::set<std::string>& only = {});

    /// \brief Records every GlobalValue.
    void AddGlobalValues();

    /// \return the canonical JSON of everything recorded
    std::string ToJson() const;

    /// \return the run identifier: hash of the JSON without the non-identifying options
    std::string GetRunId() const;

    /// \return the configuration identifier: as the run identifier, without RngSeed, RngRun
    std::string GetConfigId() const;

    /// \return the module's version (runs.module_version)
    static std::string GetModuleVersion();

    /// \return the ns-3 version the module was built with (runs.ns3_version)
    static std::string GetNs3Version();

    /**
     * \param value a number
     * \return its shortest decimal form that reads back to the same double ("25", "0.2")
     */
    static std::string FormatDouble(double value);

    /**
     * \param value a JSON string's content
     * \return it quoted and escaped
     */
    static std::string Quote(const std::string& value);

  private:
    /// \param skip entries ("section\nname") left out \return the JSON
    std::string Serialize(const std::set<std::string>& skip) const;

    std::map<std::string, std::map<std::string, std::string>> m_sections; //!< section, name, value
    std::set<std::string> m_notIdentifying; //!< "options\nname" of non-identifying options
};

} // namespace ns3

#endif /* INTENT_SHARING_RUN_PARAMETERS_H */
