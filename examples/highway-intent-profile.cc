/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "highway-intent-profile.h"

#include <climits>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sys/stat.h>

namespace ns3
{

namespace
{

/// \param path a path \return whether it is a directory
bool
IsDirectory(const std::string& path)
{
    struct stat sb;
    return stat(path.c_str(), &sb) == 0 && S_ISDIR(sb.st_mode);
}

/**
 * \param arg a command-line argument
 * \param value output: the text after "profile="
 * \param hasValue output: whether there is a '='
 * \return whether arg is `--profile=...` or `-profile=...` (or `--profile` alone)
 */
bool
IsProfileArgument(const std::string& arg, std::string& value, bool& hasValue)
{
    const size_t start = arg.find_first_not_of('-');
    if (start == 0 || start > 2 || start == std::string::npos)
    {
        return false;
    }
    const std::string rest = arg.substr(start);
    if (rest == "profile")
    {
        hasValue = false;
        return true;
    }
    if (rest.rfind("profile=", 0) != 0)
    {
        return false;
    }
    hasValue = true;
    value = rest.substr(8);
    return true;
}

} // namespace

bool
HighwayIntentProfile::Expand(int& argc, char**& argv)
{
    std::string name;
    int given = 0;
    for (int i = 1; i < argc; ++i)
    {
        std::string value;
        bool hasValue = false;
        if (!IsProfileArgument(argv[i], value, hasValue))
        {
            continue;
        }
        if (!hasValue || value.empty())
        {
            m_error = "--profile needs a name or a file: --profile=NAME (scenarios/profiles/"
                      "NAME.profile) or --profile=PATH";
            return false;
        }
        if (++given > 1)
        {
            m_error = "--profile given twice (" + name + ", " + value + "): give one profile";
            return false;
        }
        name = value;
    }
    if (given == 0)
    {
        return true;
    }
    const std::string path = Resolve(name);
    if (path.empty())
    {
        m_error = "--profile=" + name +
                  ": no profile directory (scenarios/profiles of the module's source tree "
                  "was not found from the program's location); give a path instead";
        return false;
    }
    std::vector<std::string> options;
    const std::string error = Read(path, options);
    if (!error.empty())
    {
        m_error = "--profile=" + name + ": " + error;
        return false;
    }
    m_args.clear();
    m_args.emplace_back(argv[0]);
    m_args.insert(m_args.end(), options.begin(), options.end());
    for (int i = 1; i < argc; ++i)
    {
        m_args.emplace_back(argv[i]);
    }
    m_argv.clear();
    for (std::string& a : m_args)
    {
        m_argv.push_back(&a[0]);
    }
    m_argv.push_back(nullptr);
    argc = static_cast<int>(m_args.size());
    argv = m_argv.data();
    return true;
}

std::string
HighwayIntentProfile::GetError() const
{
    return m_error;
}

std::string
HighwayIntentProfile::Resolve(const std::string& name)
{
    const std::string suffix = ".profile";
    const bool isPath = name.find('/') != std::string::npos ||
                        (name.size() >= suffix.size() &&
                         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0);
    if (isPath)
    {
        return name;
    }
    const std::string dir = FindProfileDirectory();
    return dir.empty() ? "" : dir + "/" + name + suffix;
}

std::string
HighwayIntentProfile::FindProfileDirectory()
{
    char buffer[PATH_MAX];
    if (!realpath("/proc/self/exe", buffer))
    {
        return "";
    }
    std::string dir = buffer;
    while (true)
    {
        const size_t slash = dir.rfind('/');
        if (slash == std::string::npos)
        {
            return "";
        }
        dir = dir.substr(0, slash);
        const std::string base = dir.empty() ? "" : dir;
        for (const std::string& candidate :
             {base + "/scenarios/profiles", base + "/contrib/intent-sharing/scenarios/profiles"})
        {
            if (IsDirectory(candidate))
            {
                return candidate;
            }
        }
        if (dir.empty())
        {
            return "";
        }
    }
}

std::string
HighwayIntentProfile::Read(const std::string& path, std::vector<std::string>& options)
{
    if (IsDirectory(path))
    {
        return path + ": a directory, not a profile file";
    }
    std::ifstream in(path);
    if (!in)
    {
        return path + ": no such profile (or it cannot be read)";
    }
    // One option per line, its value without blanks (a line is one argument).
    static const std::regex option("--[A-Za-z][A-Za-z0-9_]*(::[A-Za-z][A-Za-z0-9_]*)*=[^\\s]+");
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
    {
        // A comment starts with '#' at the start of the line or after a blank.
        for (size_t hash = line.find('#'); hash != std::string::npos;
             hash = line.find('#', hash + 1))
        {
            if (hash == 0 || line[hash - 1] == ' ' || line[hash - 1] == '\t')
            {
                line.erase(hash);
                break;
            }
        }
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos)
        {
            continue;
        }
        const size_t last = line.find_last_not_of(" \t\r");
        const std::string text = line.substr(first, last - first + 1);
        const std::string where = path + ":" + std::to_string(number) + ": ";
        if (!std::regex_match(text, option))
        {
            return where + "'" + text +
                   "' is not one option --NAME=VALUE (one per line, '#' starts a comment)";
        }
        if (text.rfind("--profile=", 0) == 0)
        {
            return where + "a profile cannot name another profile";
        }
        options.push_back(text);
    }
    if (in.bad())
    {
        return path + ": read error";
    }
    return "";
}

} // namespace ns3
