#pragma once

#include <filesystem>

#include "simulation.hpp"

namespace tp::sim {

// The pictures of one closed-loop run, into `dir`: the true world's elevation and soil
// (world_elevation.png, world_soil.png: the paper's Fig. 8), the seed and every repair over the
// final belief's cost with the driven trajectory (plans.png: Figs. 7, 9, 11), and the prior's
// elevation beside the mapped one (prior_elevation.png, mapped_elevation.png: Fig. 10).
void writeRunFigures(const Simulation& sim, const RunResult& r, const std::filesystem::path& dir);

}  // namespace tp::sim
