#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace tp {

enum class ParamType { boolean, integer, number, string, number_list, string_list, string_map };

const char* toString(ParamType t);

// A parameter value. Integers are kept apart from numbers so that "iterations: 2.5" is an error.
// A string map holds a mapping of scalars as their YAML text, for parameters that a plugin
// passes through to a library which checks them itself (an OMPL planner's ParamSet).
using StringMap = std::map<std::string, std::string>;
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                std::vector<std::string>, StringMap>;

// One declared parameter: what a plugin (or a core section) accepts, with its unit and range.
// Modelled on OMPL's ParamSet, plus the unit and doc that a user needs to write the YAML.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::number;
  std::optional<ParamValue> default_value;  // empty: the key is required
  std::string unit;                         // SI unit, "1" for dimensionless, "" for none
  std::optional<double> min;                // inclusive; for lists, per element
  std::optional<double> max;                // inclusive; for lists, per element
  std::vector<std::string> choices;         // allowed values of a string parameter
  std::optional<std::size_t> list_size;     // exact length of a list
  std::string doc;                          // one line

  bool required() const { return !default_value.has_value(); }
  // "[0, 1] m" style description of what is allowed.
  std::string allowedRange() const;
};

std::string formatParamValue(const ParamValue& v);

// Builder helpers that keep plugin schema declarations one line each.
ParamSpec numberParam(std::string name, std::optional<double> def, std::string unit,
                      std::optional<double> min, std::optional<double> max, std::string doc);
ParamSpec integerParam(std::string name, std::optional<std::int64_t> def, std::optional<double> min,
                       std::optional<double> max, std::string doc);
ParamSpec boolParam(std::string name, std::optional<bool> def, std::string doc);
ParamSpec stringParam(std::string name, std::optional<std::string> def, std::string doc,
                      std::vector<std::string> choices = {});
ParamSpec numberListParam(std::string name, std::optional<std::vector<double>> def,
                          std::string unit, std::optional<std::size_t> size,
                          std::optional<double> min, std::optional<double> max, std::string doc);
ParamSpec stringListParam(std::string name, std::optional<std::vector<std::string>> def,
                          std::string doc);
ParamSpec stringMapParam(std::string name, std::optional<StringMap> def, std::string doc);

}  // namespace tp
