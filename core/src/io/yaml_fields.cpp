#include "yaml_fields.hpp"

#include <algorithm>
#include <cmath>

namespace tp::yaml_fields {

namespace {

template <class T>
std::optional<T> scalar(const YamlEntry& e, const char* expected, Diagnostics& diags) {
  const YAML::Node& n = e.value.node;
  if (n.IsScalar()) {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
    }
  }
  diags.error(e.value.mark(), "'" + e.key + "' must be " + expected);
  return std::nullopt;
}

}  // namespace

std::optional<double> number(const YamlEntry& e, Diagnostics& diags) {
  std::optional<double> v = scalar<double>(e, "a number", diags);
  if (v && !std::isfinite(*v)) {
    diags.error(e.value.mark(), "'" + e.key + "' must be a finite number");
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> integer(const YamlEntry& e, Diagnostics& diags) {
  return scalar<std::int64_t>(e, "an integer", diags);
}

std::optional<std::string> string(const YamlEntry& e, Diagnostics& diags) {
  return scalar<std::string>(e, "a string", diags);
}

std::optional<std::vector<double>> numberList(const YamlEntry& e, std::size_t size,
                                              Diagnostics& diags) {
  const YAML::Node& n = e.value.node;
  const std::string expected =
      size ? "a list of " + std::to_string(size) + " numbers" : std::string("a list of numbers");
  if (!n.IsSequence() || (size && n.size() != size)) {
    diags.error(e.value.mark(), "'" + e.key + "' must be " + expected);
    return std::nullopt;
  }
  std::vector<double> out;
  for (const YAML::Node& item : n) {
    YamlEntry one{e.key, e.key_mark, YamlNode{item, e.value.file}};
    std::optional<double> v = number(one, diags);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

void reportUnknownKeys(const std::vector<YamlEntry>& entries, const std::vector<std::string>& known,
                       const std::string& what, Diagnostics& diags) {
  for (const YamlEntry& e : entries)
    if (std::find(known.begin(), known.end(), e.key) == known.end())
      diags.error(e.key_mark, "unknown key '" + e.key + "' in " + what +
                                  " (known: " + joinedNames(known) + ")");
}

const YamlEntry* find(const std::vector<YamlEntry>& entries, const std::string& key, bool required,
                      const SourceMark& where, const std::string& what, Diagnostics& diags) {
  for (const YamlEntry& e : entries)
    if (e.key == key) return &e;
  if (required) diags.error(where, what + " is missing the required key '" + key + "'");
  return nullptr;
}

}  // namespace tp::yaml_fields
