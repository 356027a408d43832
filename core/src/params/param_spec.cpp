#include "tp/params/param_spec.hpp"

#include <sstream>

namespace tp {
namespace {

std::string formatNumber(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

template <class T>
std::string joinList(const std::vector<T>& items, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) s += sep;
    if constexpr (std::is_same_v<T, double>)
      s += formatNumber(items[i]);
    else
      s += items[i];
  }
  return s;
}

}  // namespace

const char* toString(ParamType t) {
  switch (t) {
    case ParamType::boolean:
      return "bool";
    case ParamType::integer:
      return "int";
    case ParamType::number:
      return "number";
    case ParamType::string:
      return "string";
    case ParamType::number_list:
      return "number_list";
    case ParamType::string_list:
      return "string_list";
    case ParamType::string_map:
      return "string_map";
  }
  return "?";
}

std::string formatParamValue(const ParamValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return formatNumber(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& l) const {
      return "[" + joinList(l, ", ") + "]";
    }
    std::string operator()(const std::vector<std::string>& l) const {
      return "[" + joinList(l, ", ") + "]";
    }
    std::string operator()(const StringMap& m) const {
      std::string s;
      for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k + ": " + v;
      return "{" + s + "}";
    }
  };
  return std::visit(Visitor{}, v);
}

std::string ParamSpec::allowedRange() const {
  std::string r;
  if (!choices.empty()) return "one of: " + joinList(choices, ", ");
  if (min || max) {
    r = std::string(min ? "[" + formatNumber(*min) : "(-inf") + ", " +
        (max ? formatNumber(*max) + "]" : "inf)");
  }
  if (list_size) r = "list of " + std::to_string(*list_size) + (r.empty() ? "" : " in " + r);
  if (!unit.empty() && unit != "1" && !r.empty()) r += " " + unit;
  return r;
}

ParamSpec numberParam(std::string name, std::optional<double> def, std::string unit,
                      std::optional<double> min, std::optional<double> max, std::string doc) {
  ParamSpec s{std::move(name), ParamType::number, {}, std::move(unit), min, max, {}, {},
              std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

ParamSpec integerParam(std::string name, std::optional<std::int64_t> def, std::optional<double> min,
                       std::optional<double> max, std::string doc) {
  ParamSpec s{std::move(name), ParamType::integer, {}, "1", min, max, {}, {}, std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

ParamSpec boolParam(std::string name, std::optional<bool> def, std::string doc) {
  ParamSpec s{std::move(name), ParamType::boolean, {}, "", {}, {}, {}, {}, std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

ParamSpec stringParam(std::string name, std::optional<std::string> def, std::string doc,
                      std::vector<std::string> choices) {
  ParamSpec s{std::move(name), ParamType::string, {}, "", {}, {}, std::move(choices), {},
              std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

ParamSpec numberListParam(std::string name, std::optional<std::vector<double>> def,
                          std::string unit, std::optional<std::size_t> size,
                          std::optional<double> min, std::optional<double> max, std::string doc) {
  ParamSpec s{std::move(name), ParamType::number_list, {}, std::move(unit), min, max, {}, size,
              std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

ParamSpec stringListParam(std::string name, std::optional<std::vector<std::string>> def,
                          std::string doc) {
  ParamSpec s{std::move(name), ParamType::string_list, {}, "", {}, {}, {}, {}, std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

ParamSpec stringMapParam(std::string name, std::optional<StringMap> def, std::string doc) {
  ParamSpec s{std::move(name), ParamType::string_map, {}, "", {}, {}, {}, {}, std::move(doc)};
  if (def) s.default_value = *def;
  return s;
}

}  // namespace tp
