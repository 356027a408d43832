#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "tp/config/pipeline_config.hpp"

namespace tp::cli {

// Exit codes of every subcommand (README): the job succeeded, ran and failed, or got bad input.
enum ExitCode { kOk = 0, kJobFailed = 1, kBadInput = 2 };

// Every subcommand reads configs through this: core's sections plus the simulator's (world:,
// lidar:, ...), so that one config file serves `run`, `plan`, `costmap` and the rest.
PipelineConfig loadConfig(const std::string& file, PluginRegistry& registry);

// Each subcommand registers its options and returns the action to run once parsing succeeded.
using Action = std::function<int()>;

Action addPluginsCommand(CLI::App& app);
Action addValidateCommand(CLI::App& app);
Action addRunCommand(CLI::App& app);
Action addReplayCommand(CLI::App& app);
Action addSteerCommand(CLI::App& app);
Action addPrimitivesCommand(CLI::App& app);
Action addCostmapCommand(CLI::App& app);
Action addPlanCommand(CLI::App& app);
Action addBenchRepairCommand(CLI::App& app);
Action addViewCommand(CLI::App& app);
Action addExportHtmlCommand(CLI::App& app);
Action addBenchCommand(CLI::App& app);
Action addBenchMergeCommand(CLI::App& app);
#ifdef TP_WITH_ROS
Action addRosCommand(CLI::App& app);
Action addExportBagCommand(CLI::App& app);
#endif

}  // namespace tp::cli
