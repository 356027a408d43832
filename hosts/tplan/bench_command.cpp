// tplan bench: the closed-loop benchmark of issue 8 (docs/benchmarking.md). The parent draws
// the maps and the start-goal pairs and runs every trial in a worker process of its own; a
// worker is this same command with --trial (and the hidden --poses and --worker-out).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench_config.hpp"
#include "bench_run.hpp"
#include "build_info.hpp"
#include "commands.hpp"
#include "output_directory.hpp"
#include "summary_markdown.hpp"
#include "trial_runner.hpp"

namespace tp::cli {

namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::string config, out, shard = "0/1", trial, worker_out, poses, config_hash;
  int jobs = 1;
  bool quiet = false;
};

// A worker's row appears whole or not at all: the parent reads it once the worker has exited.
void writeRowAtomically(const fs::path& dir, const nlohmann::json& row) {
  const fs::path tmp = dir / "row.json.partial";
  std::ofstream(tmp) << row.dump(2) << "\n";
  fs::rename(tmp, dir / "row.json");
}

int runOneTrial(const bench::BenchConfig& b, const PluginRegistry& registry,
                const BenchOptions& o) {
  const bench::TrialKey key = bench::parseTrialKey(o.trial, b);
  std::optional<bench::PosePair> poses;
  if (!o.poses.empty()) poses = bench::parsePoses(o.poses);
  const bench::TrialSpec t = bench::trialFor(b, key, registry, poses);
  if (!o.worker_out.empty()) {
    const bench::TrialRow row = bench::runTrial(b, t, registry, build::kGitCommit, o.worker_out);
    writeRowAtomically(o.worker_out, bench::toJson(row));
    return kOk;
  }
  bench::TrialRow row;
  if (!o.out.empty()) {
    hosts::OutputDirectory out(o.out);
    row = bench::runTrial(b, t, registry, build::kGitCommit, out.staging(),
                          bench::RunFiles::with_views);
    std::ofstream(out.path("row.json")) << bench::toJson(row).dump(2) << "\n";
    out.commit();
  } else {
    row = bench::runTrial(b, t, registry, build::kGitCommit);
  }
  std::cout << bench::toJson(row).dump(2) << "\n";
  return row.success() ? kOk : kJobFailed;
}

std::string defaultOut(const bench::BenchConfig& b, const bench::Shard& s) {
  std::string d = "bench-results/" + b.name;
  if (s.count > 1) d += "-shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count);
  return d;
}

}  // namespace

Action addBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Closed-loop benchmark: every planner of a bench config on the same generated maps and "
      "start-goal pairs, each trial in a worker process (docs/benchmarking.md)");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("CONFIG", o->config, "Bench config (YAML), e.g. configs/bench/smoke.yaml")
      ->required();
  cmd->add_option("--out", o->out,
                  "Results directory (trials.csv, summary.json, summary.md, ompl.log, plots, "
                  "runs/); default bench-results/NAME; replaced only once the run is complete");
  cmd->add_option("--shard", o->shard,
                  "Run the deterministic slice I/N: the trials k with k mod N = I (merge the "
                  "shards with `tplan bench-merge`)");
  cmd->add_option("--jobs", o->jobs, "Worker processes at once")->check(CLI::Range(1, 1024));
  cmd->add_option("--trial", o->trial,
                  "Rerun one trial, MAP:PAIR:PLANNER as trials.csv names it, in this process; "
                  "prints its row (with --out: row.json, summary.json, trajectory.csv, the figures "
                  "and the viewer's data there: `tplan view DIR`)");
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  // The parent's interface to its workers, not for users.
  cmd->add_option("--worker-out", o->worker_out)->group("");
  cmd->add_option("--poses", o->poses)->group("");
  cmd->add_option("--config-hash", o->config_hash)->group("");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    const bench::BenchConfig b = bench::loadBenchConfig(o->config, registry);
    if (!o->config_hash.empty() && o->config_hash != b.hash)
      throw InputError(o->config +
                       ": the bench config (or a config it names) changed since the "
                       "run started: hash " +
                       b.hash + ", the run's " + o->config_hash);
    if (!o->trial.empty()) return runOneTrial(b, registry, *o);
    if (!o->worker_out.empty() || !o->poses.empty() || !o->config_hash.empty())
      throw InputError("--worker-out, --poses and --config-hash belong to --trial");
    bench::BenchRunOptions run;
    run.config = o->config;
    run.shard = bench::parseShard(o->shard);
    run.out = o->out.empty() ? defaultOut(b, run.shard) : o->out;
    run.jobs = o->jobs;
    run.tplan = fs::read_symlink("/proc/self/exe");
    run.commit = build::kGitCommit;
    run.quiet = o->quiet;
    const nlohmann::json summary = bench::runBench(b, registry, run);
    std::cout << bench::summaryMarkdown(summary) << "\nresults: " << run.out.string() << "\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
