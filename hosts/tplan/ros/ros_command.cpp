// `tplan ros` and `tplan export-bag`: built only with the ROS 1 component (cmake/Ros1.cmake).
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>

#include "build_info.hpp"
#include "commands.hpp"
#include "output_directory.hpp"
#include "replay_output.hpp"
#include "ros_host.hpp"
#include "rosbag_log.hpp"

namespace tp::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void onSignal(int) { g_stop = true; }

}  // namespace

Action addRosCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "ros", "Run the config's pipeline as a ROS 1 node on live clouds, odometry and goals");
  struct Options {
    std::string config, out, name = "tplan";
    double idle_exit_s = 0;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--config", o->config, "Pipeline config (YAML) with a ros: section")->required();
  cmd->add_option("--out", o->out,
                  "On shutdown, write the run's summary.json, plans.json, ticks.csv and figures "
                  "into this directory");
  cmd->add_option("--name", o->name, "ROS node name")->capture_default_str();
  cmd->add_option("--idle-exit", o->idle_exit_s,
                  "Stop after this many seconds without a message (0: run until SIGINT/SIGTERM), "
                  "e.g. at the end of a played bag")
      ->check(CLI::Range(0.0, 1e6));
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    const PipelineConfig config = loadConfig(o->config, registry);
    if (!config.global_planner || !config.local_repairer || !config.primitives)
      throw InputError(config.file.string() +
                       ": tplan ros drives the hybrid pipeline and needs primitives:, "
                       "global_planner: and local_repairer: sections (see configs/rgator/)");
    std::optional<hosts::OutputDirectory> out;
    if (!o->out.empty()) out.emplace(o->out);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::string outcome;
    const bool ran = ros1::runRosNode(
        config, registry, o->name, g_stop, o->idle_exit_s,
        [&](const rgator::ReplayResult& r, const rgator::ReplayLog& log) {
          if (out) {
            rgator::writeReplayOutputs(r, log, build::kGitCommit, out->staging());
            out->commit();
          }
          std::cout << rgator::replaySummary(r, log, build::kGitCommit).dump(2) << "\n";
          outcome = r.outcome;
        });
    if (!ran) {
      std::cerr << "tplan ros: stopped before a goal and a pose arrived: nothing planned\n";
      return int(kOk);
    }
    return int(outcome == "completed" ? kOk : kJobFailed);
  };
}

Action addExportBagCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export-bag", "Write a recorded run (tplan run --record) as a ROS 1 bag of the ros: topics");
  struct Options {
    std::string log, bag, config;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("LOG", o->log, "A log directory written by `tplan run --record`")->required();
  cmd->add_option("BAG", o->bag, "The bag to write (must not exist)")->required();
  cmd->add_option("--config", o->config, "A config whose ros: section names the topics");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    rgator::RosParams params;
    if (!o->config.empty())
      params = rgator::RosParams::fromParams(loadConfig(o->config, registry).hostSection("ros"));
    if (std::filesystem::exists(o->bag))
      throw InputError(o->bag + ": exists; tplan export-bag does not overwrite");
    ros1::writeBagFromLog(o->log, o->bag, params);
    std::cout << o->bag << "\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
