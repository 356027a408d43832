#include "trial_row.hpp"

#include <cmath>
#include <numeric>
#include <set>

#include "exact_number.hpp"
#include "sample_stats.hpp"

namespace tp::bench {

using hosts::exactNumber;

using nlohmann::json;

std::optional<double> TrialRow::costRatio() const {
  if (!success() || !path_cost || !oracle_cost || !(*oracle_cost > 0)) return std::nullopt;
  return *path_cost / *oracle_cost;
}

const std::vector<std::string>& measuredRowFields() {
  static const std::vector<std::string> f{"planning_cpu_ms", "tick_p99_ms", "wall_time_s",
                                          "repair_ms", "tick_sum_ms"};
  return f;
}

namespace {

json optional(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::optional<double> optionalNumber(const json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}

json pose(const Pose2& p) { return json::array({p.x, p.y, p.yaw}); }

Pose2 poseFrom(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

TrialRow identity(const TrialSpec& t, const std::string& planner) {
  TrialRow r;
  r.trial = t.index;
  r.map = t.map.index;
  r.map_seed = t.map.seed;
  r.obstacle_density = t.map.obstacle_density;
  r.pair = t.pair;
  r.planner = planner;
  r.run_seed = t.run_seed;
  r.start = t.poses.start;
  r.goal = t.poses.goal;
  return r;
}

}  // namespace

json toJson(const TrialRow& r) {
  return {{"trial", r.trial},
          {"map", r.map},
          {"map_seed", r.map_seed},
          {"obstacle_density", r.obstacle_density},
          {"pair", r.pair},
          {"planner", r.planner},
          {"run_seed", r.run_seed},
          {"start", pose(r.start)},
          {"goal", pose(r.goal)},
          {"outcome", r.outcome},
          {"failure_reason", r.failure_reason},
          {"path_length_m", r.path_length_m},
          {"path_cost", optional(r.path_cost)},
          {"planning_cpu_ms", r.planning_cpu_ms},
          {"repairs", r.repairs},
          {"reseeds", r.reseeds},
          {"tick_p99_ms", r.tick_p99_ms},
          {"oracle_cost", optional(r.oracle_cost)},
          {"feasible", r.feasible ? json(*r.feasible) : json(nullptr)},
          {"sim_time_s", r.sim_time_s},
          {"wall_time_s", r.wall_time_s},
          {"ticks", r.ticks},
          {"repair_ms", r.repair_ms},
          {"tick_sum_ms", r.tick_sum_ms}};
}

TrialRow rowFromJson(const json& j) {
  TrialRow r;
  r.trial = j.at("trial").get<std::size_t>();
  r.map = j.at("map").get<int>();
  r.map_seed = j.at("map_seed").get<std::uint64_t>();
  r.obstacle_density = j.at("obstacle_density").get<double>();
  r.pair = j.at("pair").get<int>();
  r.planner = j.at("planner").get<std::string>();
  r.run_seed = j.at("run_seed").get<std::uint64_t>();
  r.start = poseFrom(j.at("start"));
  r.goal = poseFrom(j.at("goal"));
  r.outcome = j.at("outcome").get<std::string>();
  r.failure_reason = j.at("failure_reason").get<std::string>();
  r.path_length_m = j.at("path_length_m").get<double>();
  r.path_cost = optionalNumber(j.at("path_cost"));
  r.planning_cpu_ms = j.at("planning_cpu_ms").get<double>();
  r.repairs = j.at("repairs").get<int>();
  r.reseeds = j.at("reseeds").get<int>();
  r.tick_p99_ms = j.at("tick_p99_ms").get<double>();
  r.oracle_cost = optionalNumber(j.at("oracle_cost"));
  if (!j.at("feasible").is_null()) r.feasible = j.at("feasible").get<bool>();
  r.sim_time_s = j.at("sim_time_s").get<double>();
  r.wall_time_s = j.at("wall_time_s").get<double>();
  r.ticks = j.at("ticks").get<std::size_t>();
  r.repair_ms = j.at("repair_ms").get<std::vector<double>>();
  r.tick_sum_ms = j.at("tick_sum_ms").get<std::map<std::string, double>>();
  return r;
}

TrialRow rowFromRun(const TrialSpec& t, const std::string& planner, const sim::RunResult& res) {
  TrialRow r = identity(t, planner);
  r.outcome = sim::toString(res.outcome);
  r.failure_reason = res.failure ? res.failure->detail : res.reason;
  r.path_length_m = res.path_length_m;
  r.path_cost = res.path_cost;
  r.planning_cpu_ms = res.planning_cpu_ms;
  r.repairs = res.repairs;
  r.reseeds = res.reseeds;
  if (auto it = res.tick_ms.find("total"); it != res.tick_ms.end()) {
    r.tick_p99_ms = hosts::sampleStats(it->second).p99;
    r.ticks = it->second.size();
  }
  r.oracle_cost = res.oracle_cost;
  if (res.oracle_run) r.feasible = res.feasible;
  r.sim_time_s = res.sim_time_s;
  r.wall_time_s = res.wall_time_s;
  if (auto it = res.tick_ms.find("repair"); it != res.tick_ms.end()) r.repair_ms = it->second;
  // Table III is per control tick while driving: the seed's tick, the first of every series it
  // records, is left out (its time is in planning_cpu_ms).
  static const std::set<std::string> kSeedTick{"total", "lidar", "mapping", "seed", "prime"};
  for (const auto& [module, v] : res.tick_ms) {
    const auto from = v.begin() + (kSeedTick.count(module) && !v.empty() ? 1 : 0);
    r.tick_sum_ms[module] = std::accumulate(from, v.end(), 0.0);
  }
  return r;
}

TrialRow failedRow(const TrialSpec& t, const std::string& planner, const std::string& outcome,
                   const std::string& reason) {
  TrialRow r = identity(t, planner);
  r.outcome = outcome;
  r.failure_reason = reason;
  return r;
}

namespace {

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

}  // namespace

std::string csvHeader() {
  return "trial,map,map_seed,obstacle_density,pair,planner,run_seed,start_x,start_y,start_yaw,"
         "goal_x,goal_y,goal_yaw,outcome,failure_reason,path_length_m,path_cost,planning_cpu_ms,"
         "repairs,reseeds,tick_p99_ms,oracle_cost,feasible,cost_ratio,sim_time_s,wall_time_s\n";
}

std::string csvLine(const TrialRow& r) {
  const std::string feasible = r.feasible ? (*r.feasible ? "true" : "false") : "";
  return std::to_string(r.trial) + "," + std::to_string(r.map) + "," + std::to_string(r.map_seed) +
         "," + exactNumber(r.obstacle_density) + "," + std::to_string(r.pair) + "," +
         quoted(r.planner) + "," + std::to_string(r.run_seed) + "," + exactNumber(r.start.x) + "," +
         exactNumber(r.start.y) + "," + exactNumber(r.start.yaw) + "," + exactNumber(r.goal.x) +
         "," + exactNumber(r.goal.y) + "," + exactNumber(r.goal.yaw) + "," + r.outcome + "," +
         quoted(r.failure_reason) + "," + exactNumber(r.path_length_m) + "," +
         exactNumber(r.path_cost) + "," + exactNumber(r.planning_cpu_ms) + "," +
         std::to_string(r.repairs) + "," + std::to_string(r.reseeds) + "," +
         exactNumber(r.tick_p99_ms) + "," + exactNumber(r.oracle_cost) + "," + feasible + "," +
         exactNumber(r.costRatio()) + "," + exactNumber(r.sim_time_s) + "," +
         exactNumber(r.wall_time_s) + "\n";
}

}  // namespace tp::bench
