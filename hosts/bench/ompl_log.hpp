#pragma once

#include <ostream>
#include <vector>

#include "bench_meta.hpp"
#include "trial_row.hpp"

namespace tp::bench {

// The results as an OMPL benchmark log (ompl::tools::Benchmark::saveResultsToStream, OMPL 1.5:
// version line, experiment properties, host, date, setup and CPU blocks, seed, limits, the
// `status` enum, then per planner its common properties, the typed run properties and one line
// per run, `; `-separated), which ompl_benchmark_statistics.py loads into the SQLite database
// Planner Arena reads. A planner is a row of the bench (planner@variant in a sweep); a run is a
// trial. Run properties: `time REAL` (planning CPU, s), `solved BOOLEAN` (reached the goal),
// `solution length REAL` (driven, m), `status ENUM` (the outcome), and the bench's own (path
// and oracle cost, cost ratio, feasible, repairs, re-seeds, tick p99, map, pair, ...). There is
// no `solution clearance`: the simulator does not measure it. Unknown values are empty.
void writeOmplLog(std::ostream& out, const BenchMeta& meta, const RunInfo& run,
                  const std::vector<TrialRow>& rows);

// The `status` enum's values in order (index = the ENUM value written).
const std::vector<std::string>& omplStatusValues();

}  // namespace tp::bench
