// tplan bench-merge: the shards of a bench (tplan bench --shard I/N) put back together, or two
// results directories compared (the CI's check that the merge equals the unsharded run).
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "output_directory.hpp"
#include "results_io.hpp"
#include "shard_merge.hpp"

namespace tp::cli {

namespace {

namespace fs = std::filesystem;

// Every shard's runs/<trial>/ into the merged runs/.
void copyRuns(const std::vector<bench::Results>& shards, const fs::path& to) {
  for (const bench::Results& s : shards) {
    const fs::path runs = s.dir / "runs";
    if (!fs::is_directory(runs)) continue;
    fs::create_directories(to / "runs");
    for (const auto& e : fs::directory_iterator(runs))
      fs::copy(e.path(), to / "runs" / e.path().filename(), fs::copy_options::recursive);
  }
}

int compare(const std::vector<std::string>& dirs) {
  if (dirs.size() != 2) throw InputError("bench-merge --compare takes two results directories");
  for (const auto& d : dirs) bench::readResults(d);  // both must be bench results
  const auto diffs = bench::compareResults(dirs[0], dirs[1]);
  constexpr std::size_t kShown = 20;
  for (std::size_t i = 0; i < std::min(diffs.size(), kShown); ++i) std::cout << diffs[i] << "\n";
  if (diffs.size() > kShown) std::cout << "... and " << diffs.size() - kShown << " more\n";
  if (diffs.empty())
    std::cout << dirs[0] << " and " << dirs[1]
              << " agree (trials.csv, trials.jsonl, summary.json; measured times, machine and "
                 "date left out)\n";
  return int(diffs.empty() ? kOk : kJobFailed);
}

}  // namespace

Action addBenchMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench-merge",
      "Merge the shards of a bench (tplan bench --shard I/N) into one results directory, the "
      "same as the unsharded run's; or --compare two results directories");
  struct Options {
    std::vector<std::string> dirs;
    std::string out;
    bool compare = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("DIR", o->dirs, "Shard results directories (every shard 0/N ... N-1/N once)")
      ->required();
  cmd->add_option("--out", o->out, "Merged results directory (replaced once complete)");
  cmd->add_flag("--compare", o->compare,
                "Compare two results directories instead, leaving out measured times, machine "
                "and date; exit 0 when they agree, 1 (listing the differences) when not");
  return [o] {
    if (o->compare) return compare(o->dirs);
    if (o->out.empty()) throw InputError("bench-merge: give the merged directory with --out");
    std::vector<bench::Results> shards;
    for (const std::string& d : o->dirs) shards.push_back(bench::readResults(d));
    const bench::Results merged = bench::mergeShards(shards);
    hosts::OutputDirectory out(o->out);
    bench::writeResults(out.staging(), merged.meta, merged.run, merged.rows);
    copyRuns(shards, out.staging());
    out.commit();
    std::cout << "merged " << shards.size() << " shards, " << merged.rows.size() << " trials, into "
              << o->out << "\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
