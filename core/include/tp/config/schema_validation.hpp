#pragma once

#include <set>
#include <string>
#include <vector>

#include "tp/config/yaml_source.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp {

// Checks the entries of one section against a schema and returns the values (defaults filled).
// Reports, all at once: unknown keys (with "did you mean" when one is close), wrong types, values
// out of range (with the unit), values not among the choices, and missing required keys.
// Keys in `reserved` belong to the caller (e.g. `type`, `weight`) and are skipped.
ParamValues validateSection(const std::vector<YamlEntry>& entries, const ParamSchema& schema,
                            const SourceMark& section_mark, const std::string& section,
                            Diagnostics& diags, const std::set<std::string>& reserved = {});

// Converts one YAML value to the spec's type and checks its range; nullopt after reporting.
std::optional<ParamValue> convertParam(const YamlNode& value, const ParamSpec& spec,
                                       const std::string& section, Diagnostics& diags);

// The closest candidate within a small edit distance, or "" when none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tp
