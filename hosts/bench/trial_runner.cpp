#include "trial_runner.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "run_figures.hpp"
#include "run_summary.hpp"
#include "run_view_data.hpp"
#include "simulation.hpp"
#include "tp/io/atomic_file.hpp"

namespace tp::bench {

TrialSpec trialFor(const BenchConfig& b, const TrialKey& key, const PluginRegistry& registry,
                   const std::optional<PosePair>& poses) {
  TrialSpec t;
  t.map = drawMaps(b.maps).at(std::size_t(key.map));
  t.pair = key.pair;
  t.row = std::size_t(b.findRow(key.row) - b.rows.data());
  t.index = trialIndex(b, key);
  t.run_seed = runSeed(t.map, key.pair);
  t.poses = poses ? *poses : drawAdmissiblePairs(b, t.map, registry).at(std::size_t(key.pair));
  return t;
}

TrialRow runTrial(const BenchConfig& b, const TrialSpec& t, const PluginRegistry& registry,
                  const std::string& commit, const std::filesystem::path& run_dir, RunFiles files) {
  const RowSpec& row = b.rows.at(t.row);
  PipelineConfig config = trialConfig(row.config, b.maps, t.map);
  config.start = t.poses.start;
  config.goal = t.poses.goal;
  // Progress lines are the parent's business.
  config.host_sections.at("simulation").set("progress_every_s", 0.0);
  const sim::Simulation sim(config, registry);
  const sim::RunResult r = sim.run(t.poses.start, t.poses.goal, t.run_seed);
  if (!run_dir.empty()) {
    writeFileAtomically(run_dir / "summary.json", sim::runSummary(r, commit).dump(2) + "\n");
    sim::writeTrajectoryCsv(r, run_dir / "trajectory.csv");
    if (files == RunFiles::with_views) {
      sim::writeRunFigures(sim, r, run_dir);
      viewer::writeRunViewData(sim, r, config.vehicle, run_dir);
    }
  }
  return rowFromRun(t, row.name, r);
}

std::string posesText(const PosePair& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", p.start.x, p.start.y,
                p.start.yaw, p.goal.x, p.goal.y, p.goal.yaw);
  return buf;
}

PosePair parsePoses(const std::string& text) {
  double v[6];
  std::istringstream in(text);
  char comma = 0;
  for (int i = 0; i < 6; ++i)
    if (!(in >> v[i]) || (i < 5 && !(in >> comma && comma == ','))) {
      throw InputError("--poses '" + text + "': expected six numbers x,y,yaw,x,y,yaw");
    }
  return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
}

}  // namespace tp::bench
