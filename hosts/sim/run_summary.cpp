#include "run_summary.hpp"

#include <cstdio>
#include <fstream>

#include "sample_stats.hpp"
#include "tick_profile_json.hpp"
#include "tp/io/atomic_file.hpp"

namespace tp::sim {

using nlohmann::json;

const std::vector<std::string>& measuredSummaryFields() {
  static const std::vector<std::string> f{"planning_cpu_ms", "wall_time_s", "tick_ms",
                                          "real_time_factor"};
  return f;
}

namespace {

json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json pose(const Pose2& p) { return json::array({p.x, p.y, p.yaw}); }

}  // namespace

json runSummary(const RunResult& r, const std::string& commit) {
  json where = nullptr;
  if (r.failure)
    where = {
        {"x", r.failure->where.x()}, {"y", r.failure->where.y()}, {"detail", r.failure->detail}};
  else if (!r.reason.empty())
    where = {{"detail", r.reason}};
  const double per_100m = r.path_length_m > 0 ? 100.0 * r.repairs / r.path_length_m : 0.0;
  return {{"outcome", toString(r.outcome)},
          {"failure_where", where},
          {"path_length_m", r.path_length_m},
          {"path_cost", optionalNumber(r.path_cost)},
          {"planning_cpu_ms", r.planning_cpu_ms},
          {"sim_time_s", r.sim_time_s},
          {"wall_time_s", r.wall_time_s},
          {"real_time_factor", r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0},
          {"repairs", r.repairs},
          {"reseeds", r.reseeds},
          {"repairs_per_100m", per_100m},
          {"repair_failures", r.repair_failures},
          {"tick_ms", hosts::tickProfileJson(r.tick_ms)},
          {"oracle_cost", optionalNumber(r.oracle_cost)},
          {"feasible", r.oracle_run ? json(r.feasible) : json(nullptr)},
          {"start", pose(r.start)},
          {"goal", pose(r.goal)},
          {"seed", r.seed},
          {"commit", commit}};
}

// Written whole to a temporary name and renamed; a failed write (a full disk) throws.
void writeTrajectoryCsv(const RunResult& r, const std::filesystem::path& file) {
  std::string out =
      "t_s,x_m,y_m,yaw_rad,speed_mps,curvature_1pm,z_m,pitch_rad,roll_rad,cross_track_m\n";
  char line[256];
  for (const TrajectorySample& s : r.trajectory) {
    // %.17g: the CSV holds the doubles exactly, so two runs can be compared byte for byte.
    std::snprintf(line, sizeof line,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.t, s.pose.x,
                  s.pose.y, s.pose.yaw, s.speed_mps, s.curvature, s.z, s.pitch, s.roll,
                  s.cross_track_m);
    out += line;
  }
  writeFileAtomically(file, out);
}

}  // namespace tp::sim
