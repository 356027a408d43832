#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "build_info.hpp"
#include "commands.hpp"
#include "output_directory.hpp"
#include "pose_option.hpp"
#include "run_figures.hpp"
#include "run_summary.hpp"
#include "run_view_data.hpp"
#include "simulation.hpp"

namespace tp::cli {

namespace {

void checkRunnable(const PipelineConfig& c) {
  if (!c.global_planner || !c.local_repairer || !c.primitives)
    throw InputError(c.file.string() +
                     ": tplan run drives the hybrid pipeline and needs primitives:, "
                     "global_planner: and local_repairer: sections (see configs/default.yaml); "
                     "`tplan costmap` shows a map on its own");
}

// A line per progress report: on a terminal it rewrites itself, in a log it is one line each.
sim::ProgressFn progressPrinter(double straight_m) {
  const bool tty = isatty(STDERR_FILENO);
  return [tty, straight_m](double t, double to_goal, int repairs) {
    std::fprintf(stderr, "%st = %6.1f s  %5.1f m to go (%3.0f%%)  %d repairs%s", tty ? "\r" : "", t,
                 to_goal, 100.0 * (1.0 - to_goal / std::max(straight_m, 1e-9)), repairs,
                 tty ? "" : "\n");
  };
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "Drive the config's vehicle through its simulated world with the hybrid pipeline");
  struct Options {
    std::string config, out, start, goal, record;
    std::optional<std::uint64_t> seed;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("CONFIG", o->config, "Pipeline config (YAML)")->required();
  cmd->add_option("--out", o->out,
                  "Write summary.json, trajectory.csv and the figures (PNG) into this directory");
  cmd->add_option("--seed", o->seed, "Override the config's seed (world, prior, sensors)");
  cmd->add_option("--start", o->start, "Start state X,Y,YAW (m, m, rad); default: the config's");
  cmd->add_option("--goal", o->goal, "Goal state X,Y,YAW (m, m, rad); default: the config's");
  cmd->add_option("--record", o->record,
                  "Log the sensor data (LiDAR clouds as PCD, poses, soil labels, manifest.json) "
                  "into this directory, for a host to replay; it must not exist or be empty");
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    PipelineConfig config = loadConfig(o->config, registry);
    if (o->seed) config.seed = *o->seed;
    checkRunnable(config);
    const Query q = resolveQuery(config, o->start, o->goal);
    const sim::Simulation sim(config, registry);
    const double straight = (q.goal.position() - q.start.position()).norm();
    const bool progress = !o->quiet && sim.settings().simulation.progress_every_s > 0;
    sim::RunOptions options;
    if (progress) options.progress = progressPrinter(straight);
    options.record_dir = o->record;
    options.record_meta = {{"config", config.file.string()},
                           {"seed", config.seed},
                           {"commit", build::kGitCommit},
                           {"start", {q.start.x, q.start.y, q.start.yaw}},
                           {"goal", {q.goal.x, q.goal.y, q.goal.yaw}}};
    const sim::RunResult r = sim.run(q.start, q.goal, config.seed, options);
    if (progress && isatty(STDERR_FILENO)) std::fputc('\n', stderr);
    const nlohmann::json summary = sim::runSummary(r, build::kGitCommit);
    if (!o->out.empty()) {
      hosts::OutputDirectory out(o->out);
      out.write("summary.json", summary.dump(2) + "\n");
      sim::writeTrajectoryCsv(r, out.path("trajectory.csv"));
      sim::writeRunFigures(sim, r, out.staging());
      viewer::writeRunViewData(sim, r, config.vehicle, out.staging());
      out.commit();
    }
    std::cout << summary.dump(2) << "\n";
    return int(r.outcome == sim::Outcome::success ? kOk : kJobFailed);
  };
}

}  // namespace tp::cli
