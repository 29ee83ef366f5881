/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_HIGHWAY_INTENT_PROFILE_H
#define INTENT_SHARING_HIGHWAY_INTENT_PROFILE_H

#include <string>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief A named set of highway-intent options (a profile file, such as the one
 * scenarios/calibrate.py exports) expanded into the command line.
 *
 * `--profile=NAME` reads `scenarios/profiles/NAME.profile` of the module's source tree (found
 * from the program's own location); a value with a '/' or ending in ".profile" is a path.
 * Each line holds one option `--NAME=VALUE` (a program option or `--ns3::Type::Attribute`);
 * a '#' at the start of a line or after a blank starts a comment, blank lines are skipped.
 * The profile's options go right after the program name, before the user's own, so that an
 * option given on the command line overrides the profile's (CommandLine keeps the last
 * value). The `--profile` argument itself stays, so the program records which profile a run
 * used.
 */
class HighwayIntentProfile
{
  public:
    /**
     * \brief Expands the `--profile=NAME` argument, if any, into the profile's options.
     * \param argc argument count, replaced by the expanded one
     * \param argv arguments, replaced by the expanded ones (owned by this object)
     * \return false, with GetError() saying why, for a missing or unreadable profile, a
     * malformed line, a profile given twice or without a name
     */
    bool Expand(int& argc, char**& argv);

    /// \return what Expand found wrong (empty if nothing)
    std::string GetError() const;

    /**
     * \param name the value of `--profile`
     * \return the file it names: the value itself if it holds a '/' or ends in ".profile",
     * else NAME.profile in the profile directory (empty if there is none)
     */
    static std::string Resolve(const std::string& name);

    /**
     * \return the directory of named profiles, `scenarios/profiles` of the module's source
     * tree: the first parent of the program's own directory that holds it (a clone with its
     * managed build tree) or holds `contrib/intent-sharing/scenarios/profiles` (the module in
     * an ns-3 tree); empty if none does
     */
    static std::string FindProfileDirectory();

    /**
     * \brief Reads a profile file.
     * \param path the file
     * \param options output: its options in file order
     * \return an empty string if the file was read and every line is well formed, else what
     * is wrong ("FILE:LINE: ..." for a malformed line)
     */
    static std::string Read(const std::string& path, std::vector<std::string>& options);

  private:
    std::vector<std::string> m_args; //!< the expanded arguments
    std::vector<char*> m_argv;       //!< pointers into m_args, null-terminated
    std::string m_error;             //!< what Expand found wrong
};

} // namespace ns3

#endif /* INTENT_SHARING_HIGHWAY_INTENT_PROFILE_H */
