#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp::sim {

// Bekker pressure-sinkage parameters, SI: k_c [N m^-(n+1)], k_phi [N m^-(n+2)], n [1].
struct BekkerParams {
  double k_c = 0.0;
  double k_phi = 0.0;
  double n = 1.0;
};

struct SoilTableEntry {
  BekkerParams nominal;
  std::string source;
  SourceMark where;  // the entry's key in the file
};

// Label name -> nominal parameters.
using SoilTable = std::map<std::string, SoilTableEntry>;

// Reads a soil table in the soil_bekker plugin's format (configs/soils/paper.yaml):
//   force_unit: kN            # N (default) or kN, which is multiplied by 10^3 on load
//   soils:
//     sand: {k_c: 2.0e3, k_phi: 5.0e5, n: 1.2, source: "paper Table I"}
// with its own reader, so that the judge shares no code with the planner's plugin. Every problem
// of the file is reported at once as FILE:LINE:COLUMN lines in one InputError: unknown keys,
// missing or non-numeric values, k_c < 0, k_phi < 0, n outside (0, 2).
SoilTable readSoilTable(const std::filesystem::path& file);

}  // namespace tp::sim
