#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "simulation.hpp"

namespace tp::sim {

// The fields of summary.json whose values are measured wall-clock times: they differ from run
// to run; every other field is the same for the same config and seed, bit for bit.
const std::vector<std::string>& measuredSummaryFields();

// summary.json of one trial (docs/simulation.md lists the fields).
nlohmann::json runSummary(const RunResult& r, const std::string& commit);

// The driven trajectory, one row per control cycle.
void writeTrajectoryCsv(const RunResult& r, const std::filesystem::path& file);

}  // namespace tp::sim
