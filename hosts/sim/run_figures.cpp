#include "run_figures.hpp"

#include <cstdio>

#include "layer_preview.hpp"
#include "plan_figure.hpp"

namespace tp::sim {

namespace {

Path drivenPath(const RunResult& r) {
  Path p;
  p.reserve(r.trajectory.size() / 10 + 1);
  for (std::size_t i = 0; i < r.trajectory.size(); i += 10) p.push_back({r.trajectory[i].pose});
  if (!r.trajectory.empty()) p.push_back({r.trajectory.back().pose});
  return p;
}

std::string caption(const RunResult& r) {
  char text[256];
  std::snprintf(text, sizeof text, "%s after %.1f m and %.1f s; %d repairs, %d re-seeds",
                toString(r.outcome), r.path_length_m, r.sim_time_s, r.repairs, r.reseeds);
  return text;
}

}  // namespace

void writeRunFigures(const Simulation& sim, const RunResult& r, const std::filesystem::path& dir) {
  const TerrainMap& truth = sim.world().map();
  hosts::writeFloatPreview(truth, layers::kElevation, dir / "world_elevation.png");
  hosts::writeLabelPreview(truth, layers::kSoilLabel, dir / "world_soil.png");
  hosts::writeFloatPreview(sim.prior(), layers::kElevation, dir / "prior_elevation.png");
  if (!r.belief) return;
  hosts::writeFloatPreview(*r.belief, layers::kElevation, dir / "mapped_elevation.png");
  hosts::PlanFigure f;
  f.title = "Closed loop: the seed, every repair and the driven path";
  f.caption = caption(r);
  f.start = r.start;
  f.goal = r.goal;
  if (!r.plans.empty()) f.path = r.plans.back().path;
  for (std::size_t i = 0; i + 1 < r.plans.size(); ++i) f.superseded.push_back(r.plans[i].path);
  f.driven = drivenPath(r);
  hosts::writePlanFigure(*r.belief, f, dir / "plans.png");
}

}  // namespace tp::sim
