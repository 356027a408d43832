// tplan plan: one query of the config's global planner on its static map.
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "output_directory.hpp"
#include "plan_figure.hpp"
#include "pose_option.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp::cli {

namespace {

using json = nlohmann::ordered_json;

json poseJson(const Pose2& p) { return json::array({p.x, p.y, p.yaw}); }

struct Timed {
  PlanResult result;
  double planning_ms = 0.0;
  std::vector<std::pair<double, double>> improvements;  // (ms since start, cost)
};

Timed runQuery(GlobalPlanner& planner, const Query& q, double time_limit_s, bool record_tree,
               bool first_solution) {
  Timed t;
  PlanRequest request;
  request.start = q.start;
  request.goal = q.goal;
  request.budget = PlanBudget(time_limit_s);
  request.record_tree = record_tree;
  request.stop_at_first_solution = first_solution;
  request.on_improvement = [&](double s, double cost) {
    t.improvements.push_back({1e3 * s, cost});
  };
  const auto begin = std::chrono::steady_clock::now();
  t.result = planner.plan(request);
  t.planning_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  return t;
}

json planJson(const PipelineConfig& config, const Query& q, const Timed& t) {
  const PlanResult& r = t.result;
  json improvements = json::array();
  for (const auto& [ms, cost] : t.improvements) improvements.push_back({ms, cost});
  json poses = json::array();
  for (const PathSample& s : r.path) poses.push_back(poseJson(s.pose));
  json stats = json::object();
  for (const auto& [k, v] : r.stats) stats[k] = v;
  return {{"outcome", toString(r.status.outcome)},
          {"message", r.status.message},
          {"planner", config.global_planner->name},
          {"primitives", config.primitives ? config.primitives->type : ""},
          {"seed", config.seed},
          {"start", poseJson(q.start)},
          {"goal", poseJson(q.goal)},
          {"length_m", r.status.ok() ? json(r.length_m) : json(nullptr)},
          {"cost", r.status.ok() ? json(r.cost) : json(nullptr)},
          {"planning_ms", t.planning_ms},
          {"improvements", improvements},
          {"stats", stats},
          {"poses", poses}};
}

// One line on stdout; a failure's reason goes to stderr (see the action).
void printPlan(const json& j) {
  std::cout << std::setprecision(6) << j["planner"].get<std::string>() << ": "
            << j["outcome"].get<std::string>();
  if (j["outcome"] == "success")
    std::cout << ", length " << j["length_m"].get<double>() << " m, cost J "
              << j["cost"].get<double>() << ", " << j["poses"].size() << " poses";
  std::cout << ", " << j["planning_ms"].get<double>() << " ms\n";
}

std::string caption(const json& j) {
  std::ostringstream c;
  c << std::setprecision(4) << j["outcome"].get<std::string>();
  if (j["outcome"] == "success")
    c << ": " << j["length_m"].get<double>() << " m, J = " << j["cost"].get<double>();
  c << ", " << j["planning_ms"].get<double>() << " ms";
  return c.str();
}

void writeOutputs(const std::string& dir, const AssembledPipeline& p, const Query& q,
                  const Timed& t, const json& j) {
  hosts::OutputDirectory out(dir);
  std::ofstream(out.path("plan.json")) << j.dump(2) << "\n";
  hosts::PlanFigure figure;
  figure.title =
      j["planner"].get<std::string>() + " from " + j["start"].dump() + " to " + j["goal"].dump();
  figure.caption = caption(j);
  figure.start = q.start;
  figure.goal = q.goal;
  figure.tree = t.result.tree;
  figure.path = t.result.path;
  hosts::writePlanFigure(*p.map, figure, out.path("plan.png"));
  out.commit();
}

}  // namespace

Action addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "Plan one query with the config's global planner on its static map");
  struct Options {
    std::string config, start, goal, out;
    bool json = false, first = false;
    double time_limit_s = 30.0;
    std::optional<std::uint64_t> seed;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("CONFIG", o->config, "Pipeline config (YAML) with a global_planner: section")
      ->required();
  cmd->add_option("--start", o->start, "Start state X,Y,YAW (m, m, rad); default: the config's");
  cmd->add_option("--goal", o->goal, "Goal state X,Y,YAW (m, m, rad); default: the config's");
  cmd->add_option("--time-limit", o->time_limit_s,
                  "Wall-time budget in s (the planner's max_iterations, if set, stops it first)")
      ->check(CLI::Range(1e-3, 3600.0));
  cmd->add_option("--seed", o->seed, "Override the config's seed");
  cmd->add_flag("--first-solution", o->first, "Stop at the first solution (anytime planners)");
  cmd->add_flag("--json", o->json,
                "Print one JSON object: outcome, length_m, cost, planning_ms, poses [x, y, yaw]");
  cmd->add_option("--out", o->out, "Write plan.json and plan.png (map, tree, path) here");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    PipelineConfig config = loadConfig(o->config, registry);
    if (o->seed) config.seed = *o->seed;
    if (!config.global_planner)
      throw InputError(o->config +
                       ": no global_planner: section; tplan plan needs one (e.g. "
                       "global_planner: {type: vd_rrt_star})");
    const Query q = resolveQuery(config, o->start, o->goal);
    AssembledPipeline p = assemblePipeline(config, registry);
    const Timed t = runQuery(*p.global_planner, q, o->time_limit_s, !o->out.empty(), o->first);
    const json j = planJson(config, q, t);
    if (!o->out.empty()) writeOutputs(o->out, p, q, t, j);
    if (o->json)
      std::cout << j.dump(2) << "\n";
    else
      printPlan(j);
    if (!t.result.status.ok()) {
      std::cerr << toString(t.result.status.outcome) << ": " << t.result.status.message << "\n";
      return int(kJobFailed);
    }
    return int(kOk);
  };
}

}  // namespace tp::cli
