#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "bekker_sinkage.hpp"
#include "tp/diagnostics.hpp"

namespace tp::soil {

struct SoilEntry {
  BekkerSoil params;  // SI (N, m)
  std::string source;
  SourceMark where;
};

// A soil lookup table (data, not code): label name -> Bekker parameters. Format:
//   force_unit: kN            # N (default) or kN: Wong's tables print kN/m^(n+1), kN/m^(n+2)
//   soils:
//     dry_sand: {k_c: 0.99, k_phi: 1528.43, n: 1.1, source: "Wong 2008, Table 2.3"}
// Every problem of the file is reported at once with FILE:LINE:COLUMN. `tyre_width` is used to
// check k_c + b k_phi > 0.
std::map<std::string, SoilEntry> loadSoilTable(const std::filesystem::path& file,
                                               double tyre_width);

}  // namespace tp::soil
