#include "config_hash.hpp"

#include <cstdint>
#include <cstdio>

#include "exact_number.hpp"

namespace tp::bench {

using hosts::exactNumber;

namespace {

std::string valueText(const ParamValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return exactNumber(d); }
    std::string operator()(const std::string& s) const { return "'" + s + "'"; }
    std::string operator()(const std::vector<double>& l) const {
      std::string s;
      for (double d : l) s += (s.empty() ? "" : ",") + exactNumber(d);
      return "[" + s + "]";
    }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string s;
      for (const auto& x : l) s += (s.empty() ? "'" : ",'") + x + "'";
      return "[" + s + "]";
    }
    std::string operator()(const StringMap& m) const {
      std::string s;
      for (const auto& [k, x] : m) s += (s.empty() ? "" : ",") + k + ":'" + x + "'";
      return "{" + s + "}";
    }
  };
  return std::visit(Visitor{}, v);
}

std::string slotText(const PluginSlot& s, const std::string& prefix) {
  std::string t = prefix + ".type=" + s.type + "\n" + prefix + ".name=" + s.name + "\n";
  if (s.kind == PluginKind::cost_term) {
    t += prefix + ".weight=" + exactNumber(s.weight) + "\n";
    if (s.fuse_weight) t += prefix + ".fuse_weight=" + exactNumber(*s.fuse_weight) + "\n";
  }
  return t + canonicalText(s.params, prefix);
}

std::string poseText(const std::optional<Pose2>& p) {
  return p ? exactNumber(p->x) + "," + exactNumber(p->y) + "," + exactNumber(p->yaw) : "none";
}

}  // namespace

std::string canonicalText(const ParamValues& values, const std::string& prefix) {
  std::string t;
  for (const auto& [k, v] : values.all()) t += prefix + "." + k + "=" + valueText(v) + "\n";
  return t;
}

std::string canonicalText(const PipelineConfig& c) {
  std::string t = "seed=" + std::to_string(c.seed) + "\nstart=" + poseText(c.start) +
                  "\ngoal=" + poseText(c.goal) + "\nmap.type=" + c.map.type + "\n";
  t += canonicalText(c.vehicle_params, "vehicle") + canonicalText(c.map.params, "map") +
       canonicalText(c.cost_model, "cost_model") + canonicalText(c.hybrid, "hybrid");
  for (std::size_t i = 0; i < c.cost_terms.size(); ++i)
    t += slotText(c.cost_terms[i], "cost_terms[" + std::to_string(i) + "]");
  if (c.primitives) t += slotText(*c.primitives, "primitives");
  if (c.global_planner) t += slotText(*c.global_planner, "global_planner");
  if (c.local_repairer) t += slotText(*c.local_repairer, "local_repairer");
  for (const auto& [name, values] : c.host_sections) t += canonicalText(values, name);
  return t;
}

std::string fnv1aHex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace tp::bench
