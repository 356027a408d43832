#include <filesystem>
#include <iostream>

#include "build_info.hpp"
#include "commands.hpp"
#include "output_directory.hpp"
#include "replay.hpp"
#include "replay_manifest.hpp"
#include "replay_output.hpp"
#include "ros_params.hpp"
#include "sim_settings.hpp"
#ifdef TP_WITH_ROS
#include "rosbag_log.hpp"
#endif

namespace tp::cli {

namespace {

// A directory is a native log (`tplan run --record`); a YAML file is a manifest; a .bag file a
// ROS 1 bag of the config's ros: topics.
rgator::ReplayLog readLog(const std::filesystem::path& log, const PipelineConfig& config) {
  if (std::filesystem::is_directory(log)) return rgator::readNativeLog(log);
  const std::string ext = log.extension().string();
  if (ext == ".yaml" || ext == ".yml") return rgator::readManifestLog(log);
  if (ext == ".bag") {
#ifdef TP_WITH_ROS
    return ros1::readRosbag(log, rgator::RosParams::fromParams(config.hostSection("ros")));
#else
    (void)config;
    throw InputError(log.string() +
                     ": this tplan was built without ROS 1 (cmake -DTP_WITH_ROS=ON with the ROS "
                     "packages of scripts/debian-packages.txt) and cannot read bags");
#endif
  }
  throw InputError(log.string() +
                   ": not a log: give a log directory (tplan run --record), a YAML manifest "
                   "or a ROS 1 bag (.bag) (hosts/rgator/README.md)");
}

void checkReplayable(const PipelineConfig& c) {
  if (!c.global_planner || !c.local_repairer || !c.primitives)
    throw InputError(c.file.string() +
                     ": tplan replay drives the hybrid pipeline and needs primitives:, "
                     "global_planner: and local_repairer: sections (see configs/rgator/)");
}

}  // namespace

Action addReplayCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay", "Run the config's pipeline on logged sensor data (a recorded run or a manifest)");
  struct Options {
    std::string log, config, out;
    bool realtime = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("LOG", o->log,
                  "A log directory written by `tplan run --record`, or a YAML manifest of clouds "
                  "(PCD), poses (CSV) and label rasters")
      ->required();
  cmd->add_option("--config", o->config, "Pipeline config (YAML), with an optional replay: section")
      ->required();
  cmd->add_option("--out", o->out,
                  "Write summary.json, plans.json, ticks.csv and the figures (PNG) into this "
                  "directory");
  cmd->add_flag("--realtime", o->realtime,
                "Pace the ticks to wall time (default: as fast as can be)");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    const PipelineConfig config = loadConfig(o->config, registry);
    checkReplayable(config);
    rgator::ReplayLog log = readLog(o->log, config);
    std::optional<hosts::OutputDirectory> out;
    if (!o->out.empty()) out.emplace(o->out);  // refuses a bad --out before the work
    rgator::Replay replay(config, registry, log);
    const rgator::ReplayResult r = replay.run({o->realtime});
    for (const rgator::ReplayEvent& e : r.events)
      std::cerr << "t = " << e.t << " s: " << e.kind << ": " << e.detail << "\n";
    const nlohmann::json summary = rgator::replaySummary(r, log, build::kGitCommit);
    if (out) {
      rgator::writeReplayOutputs(r, log, build::kGitCommit, out->staging());
      out->commit();
    }
    std::cout << summary.dump(2) << "\n";
    return int(r.outcome == "completed" ? kOk : kJobFailed);
  };
}

}  // namespace tp::cli
