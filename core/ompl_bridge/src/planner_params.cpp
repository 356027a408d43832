#include "tp/ompl/planner_params.hpp"

#include <ompl/base/GenericParam.h>

#include <charconv>
#include <cmath>
#include <optional>

#include "tp/config/schema_validation.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ompl_bridge {

namespace ob = ompl::base;

namespace {

enum class Kind { boolean, integer, unsigned_integer, real, text, unknown };

// OMPL's GenericParam does not expose its type; the SpecificParam<T> behind it does.
Kind kindOf(const ob::GenericParam& p) {
  auto is = [&p]<class T>(T*) { return dynamic_cast<const ob::SpecificParam<T>*>(&p) != nullptr; };
  if (is((bool*)nullptr)) return Kind::boolean;
  if (is((int*)nullptr) || is((long*)nullptr) || is((long long*)nullptr)) return Kind::integer;
  if (is((unsigned int*)nullptr) || is((unsigned long*)nullptr) || is((unsigned long long*)nullptr))
    return Kind::unsigned_integer;
  if (is((double*)nullptr) || is((float*)nullptr) || is((long double*)nullptr)) return Kind::real;
  if (is((std::string*)nullptr)) return Kind::text;
  return Kind::unknown;
}

const char* kindName(Kind k) {
  switch (k) {
    case Kind::boolean:
      return "bool";
    case Kind::integer:
      return "int";
    case Kind::unsigned_integer:
      return "unsigned int";
    case Kind::real:
      return "number";
    case Kind::text:
      return "string";
    case Kind::unknown:
      break;
  }
  return "value";
}

template <class T>
bool parsesWhole(const std::string& s, T& out) {
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end;
}

// The text OMPL's parser reads as intended, or nullopt when the value does not fit the type.
std::optional<std::string> normalised(Kind kind, const std::string& v) {
  switch (kind) {
    case Kind::boolean:
      if (v == "true" || v == "True" || v == "TRUE" || v == "1") return "1";
      if (v == "false" || v == "False" || v == "FALSE" || v == "0") return "0";
      return std::nullopt;
    case Kind::integer: {
      long long i;
      return parsesWhole(v, i) ? std::optional(v) : std::nullopt;
    }
    case Kind::unsigned_integer: {
      unsigned long long u;
      return parsesWhole(v, u) ? std::optional(v) : std::nullopt;
    }
    case Kind::real: {
      double d;
      return parsesWhole(v, d) && std::isfinite(d) ? std::optional(v) : std::nullopt;
    }
    case Kind::text:
    case Kind::unknown:
      return v;
  }
  return std::nullopt;
}

}  // namespace

std::string describePlannerParams(const ob::Planner& planner) {
  std::string s;
  for (const auto& [name, p] : planner.params().getParams()) {
    s += (s.empty() ? "" : ", ") + name + " (" + kindName(kindOf(*p));
    if (!p->getRangeSuggestion().empty()) s += ", " + p->getRangeSuggestion();
    s += ")";
  }
  return s.empty() ? "none" : s;
}

void applyPlannerParams(ob::Planner& planner, const std::map<std::string, std::string>& values,
                        const std::string& where) {
  ob::ParamSet& params = planner.params();
  std::vector<std::string> names;
  params.getParamNames(names);
  const std::string list =
      "; " + planner.getName() + "'s parameters: " + describePlannerParams(planner);
  for (const auto& [key, value] : values) {
    if (!params.hasParam(key)) {
      std::string msg =
          where + "." + key + ": " + planner.getName() + " has no parameter '" + key + "'";
      const std::string near = closestMatch(key, names);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      throw InputError(msg + list);
    }
    const ob::GenericParam& p = *params.getParam(key);
    const Kind kind = kindOf(p);
    const auto text = normalised(kind, value);
    if (!text || !params.setParam(key, *text))
      throw InputError(where + "." + key + ": '" + value + "' is not a valid " + kindName(kind) +
                       " for " + planner.getName() + "'s parameter '" + key + "'" + list);
  }
}

}  // namespace tp::ompl_bridge
