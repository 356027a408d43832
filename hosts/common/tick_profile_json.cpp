#include "tick_profile_json.hpp"

#include "sample_stats.hpp"

namespace tp::hosts {

nlohmann::json sampleStatsJson(const std::vector<double>& v) {
  const SampleStats s = sampleStats(v);
  return {{"p50", s.p50}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}};
}

nlohmann::json tickProfileJson(const std::map<std::string, std::vector<double>>& tick_ms) {
  nlohmann::json modules = nlohmann::json::object();
  for (const auto& [name, v] : tick_ms)
    if (name != "total") modules[name] = sampleStatsJson(v);
  nlohmann::json t =
      tick_ms.count("total") ? sampleStatsJson(tick_ms.at("total")) : sampleStatsJson({});
  t["modules"] = modules;
  return t;
}

}  // namespace tp::hosts
