#include "ompl_planner.hpp"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "path_check.hpp"
#include "planner_tree.hpp"
#include "termination.hpp"
#include "tp/ompl/ompl_log.hpp"
#include "tp/ompl/ompl_seed.hpp"
#include "tp/plan/plan_endpoints.hpp"
#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace bridge = ompl_bridge;

namespace {

constexpr const char* kPlannerParams = "planner_params";

// OMPL's progress properties ("iterations INTEGER", "best cost REAL") as stats "ompl_iterations",
// "ompl_best_cost"; values that are not numbers are left out.
void addProgressStats(const ob::Planner& planner, std::map<std::string, double>& stats) {
  for (const auto& [key, read] : planner.getPlannerProgressProperties()) {
    std::string name = "ompl_" + key.substr(0, key.rfind(' '));
    for (char& ch : name)
      if (ch == ' ') ch = '_';
    const std::string text = read();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() && *end == '\0') stats[name] = v;
  }
}

}  // namespace

ParamSchema OmplPlanner::schema() {
  return {
      stringParam("planner", "RRTstar", "OMPL geometric planner, by class name",
                  bridge::knownPlannerNames()),
      stringParam("objective", "terrain_cost",
                  "what is optimised: J(e) from the edge evaluator, or the steering length",
                  {"terrain_cost", "path_length"}),
      stringParam("validity", "terrain",
                  "terrain: the edge evaluator's admissibility; obstacles_only: collisions only, "
                  "soil, slope and attitude ignored (geometric baseline)",
                  {"terrain", "obstacles_only"}),
      stringMapParam(kPlannerParams, StringMap{},
                     "passed to the OMPL planner's ParamSet; an unknown key or a bad value is an "
                     "error that lists the planner's parameters"),
      boolParam("allow_asymmetric", false,
                "run a planner whose OMPL specs assume symmetric motions on a forward-only "
                "primitive set (Dubins)"),
      integerParam("max_iterations", 0, 0, 1e12,
                   "iteration budget (polls of the termination condition, one per planner "
                   "iteration for RRT*, RRTXstatic, BIT*); 0 = only the request's budget"),
      stringParam("nearest_neighbors", "kd_tree",
                  "kd_tree: k-d tree on (x, y) re-ranked by the exact steering distance, where "
                  "the planner accepts one; ompl_default: OMPL's choice",
                  {"kd_tree", "ompl_default"}),
  };
}

void OmplPlanner::configure(const PlannerContext& c) {
  if (!c.map || !c.primitives || !c.evaluator)
    throw InputError("ompl_planner needs a map, a primitive set and the edge evaluator");
  // Before any OMPL object exists (the checks below make some): every OMPL RNG's seed derives
  // from this generator.
  bridge::seedOmpl(c.seed);
  // OMPL logs its progress at INFO level on stdout, where it would mix with a host's output
  // (tplan --json); warnings and errors still go to stderr.
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  context_ = c;
  planner_name_ = c.params.string("planner");
  objective_ = c.params.string("objective") == "path_length" ? bridge::ObjectiveKind::path_length
                                                             : bridge::ObjectiveKind::terrain_cost;
  planner_params_ = c.params.stringMap(kPlannerParams);
  kd_tree_ = c.params.string("nearest_neighbors") == "kd_tree";
  max_iterations_ = std::uint64_t(c.params.integer("max_iterations"));
  obstacles_.reset();
  if (c.params.string("validity") == "obstacles_only") {
    if (objective_ == bridge::ObjectiveKind::terrain_cost)
      throw InputError(
          "ompl_planner: objective 'terrain_cost' with validity 'obstacles_only' would price the "
          "lethal terrain it lets through at +inf; a geometric baseline uses objective: "
          "path_length");
    obstacles_ = std::make_unique<ObstacleEvaluator>(*c.map, c.vehicle);
  }
  // Make the planner once now, so that a bad name, parameter or space is a configuration error
  // rather than a failure of the first query.
  const GridGeometry& g = c.map->geometry();
  const Eigen::Vector2d centre = g.origin() + 0.5 * g.size();
  const Pose2 p{centre.x(), centre.y(), 0.0};
  // Its warnings are about this stand-in query (a start in an obstacle) or said better below.
  const bridge::ScopedOmplLogLevel quiet(ompl::msg::LOG_ERROR);
  const bridge::TerrainProblem problem = bridge::makeTerrainProblem(problemSpec(false), p, p);
  const bridge::MadePlanner made = makePlanner(problem);
  const std::string asymmetric = bridge::asymmetryProblem(*made.planner);
  // Allowed: OMPL's setup() would warn about the asymmetric space on every query.
  quiet_setup_ = !asymmetric.empty();
  if (!asymmetric.empty() && !c.params.boolean("allow_asymmetric"))
    throw InputError("ompl_planner: " + asymmetric +
                     ". Set allow_asymmetric: true to run it anyway (every returned path is "
                     "re-checked; an invalid one is reported as no_path), or steer with a set "
                     "that reverses (reeds_shepp)");
}

void OmplPlanner::onMapUpdate(const std::vector<CellRegion>& changed) {
  if (obstacles_) obstacles_->update(*context_.map, changed);
}

const EdgeEvaluator& OmplPlanner::validity() const {
  return obstacles_ ? obstacles_->evaluator() : *context_.evaluator;
}

bridge::TerrainProblemSpec OmplPlanner::problemSpec(bool stop_at_first_solution) const {
  return {context_.map,       context_.primitives, &validity(),
          context_.evaluator, objective_,          stop_at_first_solution};
}

bridge::MadePlanner OmplPlanner::makePlanner(const bridge::TerrainProblem& problem) const {
  return bridge::makePlanner(planner_name_, problem.pdef, planner_params_,
                             context_.instance_name + "." + kPlannerParams, kd_tree_);
}

std::string OmplPlanner::plannerLabel(const ob::Planner& planner) const {
  // BIT* renames itself (kBITstar in its default k-nearest mode): say both.
  const std::string& used = planner.getName();
  return "OMPL " + used + (used == planner_name_ ? "" : " (configured as '" + planner_name_ + "')");
}

std::optional<PlanStatus> OmplPlanner::checkEndpoints(const PlanRequest& r) const {
  return checkPlanEndpoints(validity(), r.start, r.goal);
}

// One plan() call. Members are built in order: the problem, then the planner on it.
struct OmplPlanner::Run {
  Run(const OmplPlanner& self, const PlanRequest& request, const PlanBudget& started)
      : budget(started),
        problem(bridge::makeTerrainProblem(self.problemSpec(request.stop_at_first_solution),
                                           request.start, request.goal)),
        made(self.makePlanner(problem)),
        termination(budget, self.max_iterations_ ? self.max_iterations_
                                                 : std::numeric_limits<std::uint64_t>::max()) {}

  PlanBudget budget;
  bridge::TerrainProblem problem;
  bridge::MadePlanner made;
  PlanTermination termination;
  ob::PlannerStatus status;
  double first_solution_s = NAN;
  double first_solution_cost = NAN;
  double best_reported = INFINITY;
  std::size_t improvements = 0;
};

PlanResult OmplPlanner::plan(const PlanRequest& request) {
  if (auto bad = checkEndpoints(request)) {
    PlanResult r;
    r.status = *bad;
    return r;
  }
  PlanBudget budget = request.budget;
  budget.start();
  // Fresh OMPL objects from a re-seeded generator: each call is reproducible on its own.
  bridge::seedOmpl(context_.seed);
  std::unique_ptr<Run> made;
  {
    const bridge::ScopedOmplLogLevel quiet(quiet_setup_ ? ompl::msg::LOG_ERROR
                                                        : ompl::msg::LOG_DEBUG);
    made = std::make_unique<Run>(*this, request, budget);
  }
  Run& run = *made;
  // Anytime: OMPL reports each better solution (in the objective's units) where the planner
  // supports it (specs().canReportIntermediateSolutions); only strict improvements are passed on.
  run.problem.pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
        if (!(cost.value() < run.best_reported)) return;
        run.best_reported = cost.value();
        const double t = run.budget.elapsedSeconds();
        if (std::isnan(run.first_solution_s))
          run.first_solution_s = t, run.first_solution_cost = cost.value();
        ++run.improvements;
        if (request.stop_at_first_solution) run.termination.stopOnFirstSolution();
        if (request.on_improvement) request.on_improvement(t, cost.value());
      });
  run.status = run.made.planner->solve(run.termination.condition());
  return finish(run, request);
}

PlanResult OmplPlanner::finish(Run& run, const PlanRequest& request) const {
  PlanResult r;
  const ob::Planner& planner = *run.made.planner;
  const std::string label = plannerLabel(planner);
  addProgressStats(planner, r.stats);
  r.stats["termination_polls"] = double(run.termination.polls());
  r.stats["iterations"] = r.stats.count("ompl_iterations") ? r.stats["ompl_iterations"]
                                                           : double(run.termination.polls());
  r.stats["improvements"] = double(run.improvements);
  r.stats["kd_tree_nn"] = run.made.kd_tree_nn ? 1.0 : 0.0;
  r.stats["edge_evaluations"] =
      double(run.problem.validity->evaluations() +
             (run.problem.cost != run.problem.validity ? run.problem.cost->evaluations() : 0));
  r.stats["planner:" + planner.getName()] = 1.0;  // the name OMPL uses (kBITstar)
  if (request.record_tree) r.tree = plannerTree(planner, *run.problem.space);
  const auto& pdef = *run.problem.pdef;
  if (!pdef.hasExactSolution()) {
    const std::string why = label + ": " + run.status.asString();
    r.status =
        run.termination.cancelled() ? PlanStatus{PlanOutcome::cancelled, why + ", cancelled"}
        : run.termination.outOfTime()
            ? PlanStatus{PlanOutcome::timed_out, why + ", no path found within " +
                                                     std::to_string(run.budget.seconds()) + " s"}
            : PlanStatus{PlanOutcome::no_path, why + ", no path found " + run.termination.spent()};
    return r;
  }
  const auto& solution = *pdef.getSolutionPath()->as<og::PathGeometric>();
  CheckedPath checked = checkPath(solution, {run.problem.space.get(), &validity(),
                                             context_.evaluator, request.start, request.goal});
  if (!checked.valid) {
    const std::string asymmetric = bridge::asymmetryProblem(planner);
    r.status = {
        PlanOutcome::no_path,
        label + " returned a path that fails the re-check, so it is not used: " + checked.problem +
            (asymmetric.empty() ? "" : " (allow_asymmetric is set: " + asymmetric + ")")};
    return r;
  }
  r.status = {PlanOutcome::success, label};
  r.stats["first_solution_s"] =
      std::isnan(run.first_solution_s) ? run.budget.elapsedSeconds() : run.first_solution_s;
  if (!std::isnan(run.first_solution_cost))
    r.stats["first_solution_cost"] = run.first_solution_cost;
  r.stats["objective_cost"] = solution.cost(pdef.getOptimizationObjective()).value();
  r.stats["path_states"] = double(solution.getStateCount());
  r.stats["terrain_admissible"] = checked.terrain_admissible ? 1.0 : 0.0;
  r.cost = checked.terrain_cost;  // always the terrain J, whatever the objective
  r.length_m = checked.length_m;
  r.path = std::move(checked.path);
  return r;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::GlobalPlanner, tp::plugins::OmplPlanner, "ompl_planner", "0.1.0",
          "any OMPL geometric planner (RRT*, RRTXstatic, BIT*, PRM*, ...) on the terrain cost")
