#pragma once

// Typed reads of single YAML values for the small file formats of map I/O (legends, map_server
// YAML). Each reports a bad value at its file:line:column into `diags` and returns nullopt, so
// that a file's problems are all listed at once. Private to tp_core.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tp/config/yaml_source.hpp"
#include "tp/diagnostics.hpp"

namespace tp::yaml_fields {

std::optional<double> number(const YamlEntry& e, Diagnostics& diags);
std::optional<std::int64_t> integer(const YamlEntry& e, Diagnostics& diags);
std::optional<std::string> string(const YamlEntry& e, Diagnostics& diags);
// A sequence of numbers; `size` (when non-zero) is the required length.
std::optional<std::vector<double>> numberList(const YamlEntry& e, std::size_t size,
                                              Diagnostics& diags);

// Reports every entry whose key is not in `known`, naming the known keys.
void reportUnknownKeys(const std::vector<YamlEntry>& entries, const std::vector<std::string>& known,
                       const std::string& what, Diagnostics& diags);

// The entry with `key`, or nullptr (and, when `required`, a diagnostic at `where`).
const YamlEntry* find(const std::vector<YamlEntry>& entries, const std::string& key, bool required,
                      const SourceMark& where, const std::string& what, Diagnostics& diags);

}  // namespace tp::yaml_fields
