/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#include "run-parameters.h"

#include "ns3/double.h"
#include "ns3/global-value.h"
#include "ns3/nstime.h"
#include "ns3/object-ptr-container.h"
#include "ns3/outcome-database.h"
#include "ns3/pointer.h"

#include <charconv>
#include <cstdio>

namespace ns3
{

std::string
RunParameters::GetModuleVersion()
{
    return INTENT_SHARING_VERSION;
}

std::string
RunParameters::GetNs3Version()
{
    return INTENT_SHARING_NS3_VERSION;
}

std::string
RunParameters::FormatDouble(double value)
{
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::string
RunParameters::Quote(const std::string& value)
{
    std::string out = "\"";
    for (unsigned char c : value)
    {
        switch (c)
        {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (c < 0x20)
            {
                char u[8];
                std::snprintf(u, sizeof(u), "\\u%04x", c);
                out += u;
            }
            else
            {
                out += static_cast<char>(c);
            }
        }
    }
    return out + "\"";
}

namespace
{

/// \return the canonical text of an attribute value, or false if it has none worth keeping
bool
Canonical(const AttributeValue& value, Ptr<const AttributeChecker> checker, std::string& out)
{
    if (const auto* d = dynamic_cast<const DoubleValue*>(&value))
    {
        // DoubleValue's own serialization keeps six digits only.
        out = RunParameters::FormatDouble(d->Get());
        return true;
    }
    if (const auto* t = dynamic_cast<const TimeValue*>(&value))
    {
        // Exact and readable: the largest unit that divides the time.
        const int64_t ns = t->Get().GetNanoSeconds();
        const std::pair<int64_t, const char*> units[] = {{1000000000, "s"},
                                                         {1000000, "ms"},
                                                         {1000, "us"}};
        for (const auto& [size, name] : units)
        {
            if (ns % size == 0)
            {
                out = std::to_string(ns / size) + name;
                return true;
            }
        }
        out = std::to_string(ns) + "ns";
        return true;
    }
    if (dynamic_cast<const PointerValue*>(&value) ||
        dynamic_cast<const ObjectPtrContainerValue*>(&value))
    {
        return false; // objects, not settings
    }
    out = value.SerializeToString(checker);
    return true;
}

} // namespace

void
RunParameters::AddOption(const std::string& name, const std::string& value, bool identifiesRun)
{
    m_sections["options"][name] = value;
    if (!identifiesRun)
    {
        m_notIdentifying.insert("options\n" + name);
    }
}

void
RunParameters::AddObject(Ptr<const Object> object, const std::set<std::string>& only)
{
    auto& section = m_sections[object->GetInstanceTypeId().GetName()];
    for (TypeId tid = object->GetInstanceTypeId();; tid = tid.GetParent())
    {
        for (uint32_t i = 0; i < tid.GetAttributeN(); ++i)
        {
            const TypeId::AttributeInformation info = tid.GetAttribute(i);
            if (!(info.flags & TypeId::ATTR_GET) || !info.accessor->HasGetter() ||
                info.supportLevel == TypeId::OBSOLETE || (!only.empty() && !only.count(info.name)))
            {
                continue;
            }
            Ptr<AttributeValue> value = info.checker->Create();
            std::string text;
            if (info.accessor->Get(PeekPointer(object), *value) &&
                Canonical(*value, info.checker, text))
            {
                section.emplace(info.name, text); // a child's attribute shadows its parent's
            }
        }
        if (tid == tid.GetParent())
        {
            break;
        }
    }
}

void
RunParameters::AddGlobalValues()
{
    auto& section = m_sections["global"];
    for (auto i = GlobalValue::Begin(); i != GlobalValue::End(); ++i)
    {
        Ptr<AttributeValue> value = (*i)->GetChecker()->Create();
        (*i)->GetValue(*value);
        std::string text;
        if (Canonical(*value, (*i)->GetChecker(), text))
        {
            section[(*i)->GetName()] = text;
        }
    }
}

std::string
RunParameters::Serialize(const std::set<std::string>& skip) const
{
    std::string out = "{";
    bool firstSection = true;
    for (const auto& [section, entries] : m_sections)
    {
        out += (firstSection ? "" : ",") + Quote(section) + ":{";
        firstSection = false;
        bool first = true;
        for (const auto& [name, value] : entries)
        {
            if (skip.count(section + "\n" + name))
            {
                continue;
            }
            out += (first ? "" : ",") + Quote(name) + ":" + Quote(value);
            first = false;
        }
        out += "}";
    }
    return out + "}";
}

std::string
RunParameters::ToJson() const
{
    return Serialize({});
}

std::string
RunParameters::GetRunId() const
{
    return OutcomeDatabase::Hash(Serialize(m_notIdentifying));
}

std::string
RunParameters::GetConfigId() const
{
    std::set<std::string> skip = m_notIdentifying;
    skip.insert("global\nRngSeed");
    skip.insert("global\nRngRun");
    return OutcomeDatabase::Hash(Serialize(skip));
}

} // namespace ns3
