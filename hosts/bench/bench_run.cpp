#include "bench_run.hpp"

#include <fstream>

#include "bench_meta.hpp"
#include "output_directory.hpp"
#include "progress_report.hpp"
#include "results_io.hpp"
#include "trial_runner.hpp"
#include "worker_pool.hpp"

namespace tp::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::vector<PosePair>> drawAllPairs(const BenchConfig& b,
                                                const std::vector<MapDraw>& maps,
                                                const PluginRegistry& registry, bool quiet) {
  std::vector<std::vector<PosePair>> pairs;
  for (const MapDraw& m : maps) {
    if (!quiet)
      std::fprintf(stderr, "placing the start-goal pairs on map %d/%zu (seed %llu)\n", m.index + 1,
                   maps.size(), static_cast<unsigned long long>(m.seed));
    pairs.push_back(drawAdmissiblePairs(b, m, registry));
  }
  return pairs;
}

WorkerJob workerJob(const BenchConfig& b, const TrialSpec& t, const BenchRunOptions& o,
                    const fs::path& dir) {
  WorkerJob job;
  job.argv = {o.tplan.string(),   "bench",        fs::absolute(o.config).string(),
              "--trial",          t.key(b),       "--poses",
              posesText(t.poses), "--worker-out", dir.string(),
              "--config-hash",    b.hash};
  job.time_limit_s = b.trial.time_limit_s;
  job.stderr_file = dir / "worker.stderr";
  return job;
}

// What stays in runs/<trial>/ (output.runs), once the row is read.
void tidy(const fs::path& dir, const TrialRow& row, const std::string& policy) {
  std::error_code ec;
  fs::remove(dir / "row.json", ec);
  if (fs::exists(dir / "worker.stderr") && fs::file_size(dir / "worker.stderr", ec) == 0)
    fs::remove(dir / "worker.stderr", ec);
  if (policy == "none" || (policy == "failures" && row.success())) fs::remove_all(dir, ec);
}

}  // namespace

TrialRow workerRow(const std::string& planner, const TrialSpec& t, const WorkerExit& e,
                   const fs::path& dir) {
  if (e.kind == WorkerExit::Kind::timed_out)
    return failedRow(t, planner, "timeout", "worker " + e.detail);
  const fs::path row = dir / "row.json";
  if (e.kind == WorkerExit::Kind::exited && e.code == 0 && fs::exists(row)) {
    std::ifstream in(row);
    try {
      return rowFromJson(json::parse(in));
    } catch (const json::exception& ex) {
      return failedRow(t, planner, "crash",
                       "worker wrote a broken row.json: " + std::string(ex.what()));
    }
  }
  std::string reason = "worker " + e.detail;
  if (e.kind == WorkerExit::Kind::exited && e.code == 0) reason += " without a result";
  const std::string why = lastLine(dir / "worker.stderr");
  return failedRow(t, planner, "crash", why.empty() ? reason : reason + ": " + why);
}

json runBench(const BenchConfig& b, const PluginRegistry& registry, const BenchRunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  RunInfo run;
  run.config_file = o.config.string();
  run.date = isoDateUtc();
  run.jobs = o.jobs;
  run.machine = machineInfo();
  const BenchMeta meta = BenchMeta::of(b, o.commit, o.shard);
  const auto pairs = drawAllPairs(b, meta.maps, registry, o.quiet);
  const std::vector<TrialSpec> trials = shardOf(trialList(b, meta.maps, pairs), o.shard);

  hosts::OutputDirectory out(o.out);
  std::vector<WorkerJob> jobs;
  std::vector<fs::path> dirs;
  for (const TrialSpec& t : trials) {
    dirs.push_back(out.staging() / "runs" / t.id(b));
    fs::create_directories(dirs.back());
    jobs.push_back(workerJob(b, t, o, dirs.back()));
  }
  ProgressReport progress(trials.size(), o.jobs, o.quiet);
  std::vector<TrialRow> rows;
  runWorkers(
      jobs, o.jobs,
      [&](std::size_t i, const WorkerExit& e) {
        rows.push_back(workerRow(b.rows[trials[i].row].name, trials[i], e, dirs[i]));
        tidy(dirs[i], rows.back(), b.output.runs);
        progress.finished(trials[i].key(b), rows.back().outcome);
      },
      [&](std::size_t) { progress.started(); });
  progress.close();
  std::error_code ec;
  if (fs::is_empty(out.staging() / "runs", ec)) fs::remove(out.staging() / "runs", ec);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const json summary = writeResults(out.staging(), meta, run, rows);
  out.commit();
  return summary;
}

}  // namespace tp::bench
