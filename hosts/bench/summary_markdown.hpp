#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tp::bench {

// summary.md from summary.json: the paper's Table II laid out with our numbers and the
// paper's side by side, the per-tick module breakdown beside the paper's Table III, the sweep's
// table (when the config has one), the failures by outcome and the plots.
std::string summaryMarkdown(const nlohmann::json& summary);

// The paper's Table III (tab:runtime_breakdown, "Runtime per 100 Hz control tick, mean of 2000
// ticks"), ms: the modules as the paper names them.
struct PaperTickModule {
  const char* paper_name;
  double ms;
};
const std::vector<PaperTickModule>& paperTableIII();

}  // namespace tp::bench
