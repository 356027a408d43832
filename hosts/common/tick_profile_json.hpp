#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tp::hosts {

// {p50, p99, max, mean} of a sample (all null when it is empty).
nlohmann::json sampleStatsJson(const std::vector<double>& v);

// A run's per-tick times as its summary.json shows them: {p50, p99, max, mean} of "total" and,
// under "modules", of every other module. Shared by `tplan run` and `tplan replay`.
nlohmann::json tickProfileJson(const std::map<std::string, std::vector<double>>& tick_ms);

}  // namespace tp::hosts
