#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "trial_row.hpp"

namespace tp::bench {

// The plots of summary.md, into `dir`: success.png (success % per planner, the paper's beside
// it), cpu.png (planning CPU per trial, mean ± SD, the paper's beside it) and cost_ratio.png
// (the distribution of path cost / oracle cost per planner: box plot and empirical CDF).
void writeBenchPlots(const std::filesystem::path& dir, const nlohmann::json& summary,
                     const std::vector<TrialRow>& rows);

}  // namespace tp::bench
