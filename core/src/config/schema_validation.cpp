#include "tp/config/schema_validation.hpp"

#include <algorithm>
#include <cmath>

namespace tp {

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

const char* describeNode(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing";
  return "a scalar";
}

std::string expected(const ParamSpec& spec, const std::string& section, const YAML::Node& got,
                     const char* what) {
  return section + "." + spec.name + ": expected " + what + ", got " +
         (got.IsScalar() ? "'" + got.Scalar() + "'" : std::string(describeNode(got)));
}

template <class T>
std::optional<T> scalarAs(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

bool checkRange(double v, const ParamSpec& spec, const std::string& section,
                const SourceMark& where, Diagnostics& diags) {
  const bool bad = !std::isfinite(v) || (spec.min && v < *spec.min) || (spec.max && v > *spec.max);
  if (bad) {
    const std::string range = spec.allowedRange();
    diags.error(where, section + "." + spec.name + ": " + formatParamValue(v) +
                           (spec.unit.empty() || spec.unit == "1" ? "" : " " + spec.unit) +
                           " is out of range" +
                           (range.empty() ? " (must be finite)" : "; allowed " + range));
  }
  return !bad;
}

std::optional<ParamValue> convertNumber(const YamlNode& value, const ParamSpec& spec,
                                        const std::string& section, Diagnostics& diags) {
  const auto v = scalarAs<double>(value.node);
  if (!v) {
    diags.error(value.mark(), expected(spec, section, value.node, "a number"));
    return std::nullopt;
  }
  if (!checkRange(*v, spec, section, value.mark(), diags)) return std::nullopt;
  return *v;
}

std::optional<ParamValue> convertInteger(const YamlNode& value, const ParamSpec& spec,
                                         const std::string& section, Diagnostics& diags) {
  const auto v = scalarAs<std::int64_t>(value.node);
  if (!v) {
    diags.error(value.mark(), expected(spec, section, value.node, "an integer"));
    return std::nullopt;
  }
  if (!checkRange(double(*v), spec, section, value.mark(), diags)) return std::nullopt;
  return *v;
}

std::optional<ParamValue> convertString(const YamlNode& value, const ParamSpec& spec,
                                        const std::string& section, Diagnostics& diags) {
  const auto v = scalarAs<std::string>(value.node);
  if (!v) {
    diags.error(value.mark(), expected(spec, section, value.node, "a string"));
    return std::nullopt;
  }
  if (!spec.choices.empty() &&
      std::find(spec.choices.begin(), spec.choices.end(), *v) == spec.choices.end()) {
    std::string msg =
        section + "." + spec.name + ": '" + *v + "' is not allowed; " + spec.allowedRange();
    const std::string near = closestMatch(*v, spec.choices);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    diags.error(value.mark(), msg);
    return std::nullopt;
  }
  return *v;
}

template <class T>
std::optional<ParamValue> convertList(const YamlNode& value, const ParamSpec& spec,
                                      const std::string& section, Diagnostics& diags) {
  constexpr bool numeric = std::is_same_v<T, double>;
  const char* what = numeric ? "a list of numbers" : "a list of strings";
  if (!value.node.IsSequence()) {
    diags.error(value.mark(), expected(spec, section, value.node, what));
    return std::nullopt;
  }
  if (spec.list_size && value.node.size() != *spec.list_size) {
    diags.error(value.mark(), section + "." + spec.name + ": expected " +
                                  std::to_string(*spec.list_size) + " elements, got " +
                                  std::to_string(value.node.size()));
    return std::nullopt;
  }
  std::vector<T> out;
  bool ok = true;
  for (const auto& item : value.node) {
    const YamlNode element{item, value.file};
    const auto v = scalarAs<T>(item);
    if (!v) {
      diags.error(element.mark(), expected(spec, section, item, what));
      ok = false;
      continue;
    }
    if constexpr (numeric) ok = checkRange(*v, spec, section, element.mark(), diags) && ok;
    out.push_back(*v);
  }
  if (!ok) return std::nullopt;
  return out;
}

// A mapping of scalars, kept as their text: the consumer (e.g. an OMPL ParamSet) parses them.
std::optional<ParamValue> convertStringMap(const YamlNode& value, const ParamSpec& spec,
                                           const std::string& section, Diagnostics& diags) {
  if (!value.node.IsMap()) {
    diags.error(value.mark(), expected(spec, section, value.node, "a mapping of key: value"));
    return std::nullopt;
  }
  StringMap out;
  bool ok = true;
  for (const auto& kv : value.node) {
    const YamlNode key{kv.first, value.file}, item{kv.second, value.file};
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    const std::string what = section + "." + spec.name + "." + k;
    if (!kv.first.IsScalar() || !kv.second.IsScalar()) {
      diags.error(item.mark(), what + ": expected a scalar value, got " + describeNode(kv.second));
      ok = false;
    } else if (!out.emplace(k, kv.second.Scalar()).second) {
      diags.error(key.mark(), what + ": duplicate key");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::optional<ParamValue> convertParam(const YamlNode& value, const ParamSpec& spec,
                                       const std::string& section, Diagnostics& diags) {
  switch (spec.type) {
    case ParamType::boolean: {
      const auto v = scalarAs<bool>(value.node);
      if (!v) diags.error(value.mark(), expected(spec, section, value.node, "true or false"));
      return v ? std::optional<ParamValue>(*v) : std::nullopt;
    }
    case ParamType::integer:
      return convertInteger(value, spec, section, diags);
    case ParamType::number:
      return convertNumber(value, spec, section, diags);
    case ParamType::string:
      return convertString(value, spec, section, diags);
    case ParamType::number_list:
      return convertList<double>(value, spec, section, diags);
    case ParamType::string_list:
      return convertList<std::string>(value, spec, section, diags);
    case ParamType::string_map:
      return convertStringMap(value, spec, section, diags);
  }
  return std::nullopt;
}

ParamValues validateSection(const std::vector<YamlEntry>& entries, const ParamSchema& schema,
                            const SourceMark& section_mark, const std::string& section,
                            Diagnostics& diags, const std::set<std::string>& reserved) {
  ParamValues values = ParamValues::defaultsOf(schema);
  std::set<std::string> seen;
  for (const auto& e : entries) {
    if (reserved.count(e.key)) continue;
    const ParamSpec* spec = schema.find(e.key);
    if (!spec) {
      std::vector<std::string> known = schema.names();
      known.insert(known.end(), reserved.begin(), reserved.end());
      std::string msg = section + ": unknown key '" + e.key + "'";
      const std::string near = closestMatch(e.key, known);
      msg += near.empty() ? "" : "; did you mean '" + near + "'?";
      diags.error(e.key_mark, msg);
      continue;
    }
    seen.insert(e.key);
    if (auto v = convertParam(e.value, *spec, section, diags))
      values.set(e.key, *v, e.value.mark());
  }
  for (const auto& spec : schema.specs())
    if (spec.required() && !seen.count(spec.name))
      diags.error(section_mark,
                  section + ": missing required key '" + spec.name + "' (" + toString(spec.type) +
                      (spec.unit.empty() || spec.unit == "1" ? "" : ", " + spec.unit) + ": " +
                      spec.doc + ")");
  return values;
}

}  // namespace tp
