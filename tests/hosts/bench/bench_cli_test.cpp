// `tplan bench` and `tplan bench-merge` end to end, on a bench of 4 small trials.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench_test_configs.hpp"
#include "results_io.hpp"
#include "synthetic_rows.hpp"
#include "test_support.hpp"
#include "trial_row.hpp"
#include "view_directory.hpp"

namespace tp::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

std::string readText(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<json> jsonl(const fs::path& f) {
  std::vector<json> out;
  std::istringstream in(readText(f));
  for (std::string l; std::getline(in, l);) out.push_back(json::parse(l));
  return out;
}

json withoutMeasured(json row) {
  for (const std::string& f : measuredRowFields()) row.erase(f);
  return row;
}

// The whole path of a benchmark on 4 trials, in one test because each step needs the runs
// before it (ctest runs every test in a process of its own): the unsharded run (--jobs 2) and
// its 2 shards under GNU parallel, merged and compared (scripts/bench-smoke-sharded.sh, the CI
// check; run step by step when GNU parallel is missing), the result files, and a trial rerun
// from its row.
TEST(BenchCli, ShardsMergeToTheUnshardedRunAndATrialReproducesItsRow) {
  test::TempDir dir;
  const std::string config = dir.write("tiny.yaml", test::tinyBench()).string();
  const fs::path work = dir / "work";
  if (test::runCommand("command -v parallel").exit_code == 0) {
    const auto r =
        test::runCommand("bash " + test::sourceDir() + "/scripts/bench-smoke-sharded.sh " +
                         std::string(TP_TPLAN) + " " + config + " " + work.string());
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("agree"));
  } else {
    fs::create_directories(work);
    auto run = [&](const std::string& args) {
      const auto r = test::runCommand(test::tplan(args));
      EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
      return r;
    };
    run("bench " + config + " --out " + (work / "unsharded").string() + " --jobs 2 --quiet");
    for (const char* i : {"0", "1"})
      run("bench " + config + " --shard " + i + "/2 --out " + (work / "shard").string() + i +
          " --quiet");
    run("bench-merge " + (work / "shard1").string() + " " + (work / "shard0").string() + " --out " +
        (work / "merged").string());
    EXPECT_THAT(run("bench-merge --compare " + (work / "unsharded").string() + " " +
                    (work / "merged").string())
                    .out,
                HasSubstr("agree"));
  }
  const fs::path full = work / "unsharded";
  EXPECT_EQ(jsonl(work / "shard0" / "trials.jsonl").size(), 2u);
  EXPECT_TRUE(fs::exists(work / "merged" / "runs" / "0-1-hybrid" / "trajectory.csv"));
  // A shard alone is not the whole run.
  EXPECT_EQ(test::runCommand(test::tplan("bench-merge --compare " + full.string() + " " +
                                         (work / "shard0").string()))
                .exit_code,
            1);

  // The result files.
  for (const char* f : {"trials.csv", "trials.jsonl", "summary.json", "summary.md", "ompl.log",
                        "success.png", "cpu.png", "cost_ratio.png"})
    EXPECT_TRUE(fs::exists(full / f)) << f;
  const json s = json::parse(readText(full / "summary.json"));
  EXPECT_EQ(s["total_trials"], 4);
  EXPECT_EQ(s["trials"], 4);
  EXPECT_FALSE(s["commit"].get<std::string>().empty());
  EXPECT_EQ(s["shard"]["count"], 1);
  EXPECT_TRUE(s["run"]["machine"].contains("hostname"));
  ASSERT_EQ(s["planners"].size(), 2u);
  for (const json& p : s["planners"]) {
    for (const char* k : {"name", "trials", "success_pct", "success_feasible_pct", "path_length_m",
                          "cpu_ms", "repair_ms", "cost_ratio", "failures"})
      EXPECT_TRUE(p.contains(k)) << k;
    EXPECT_TRUE(p["cpu_ms"].contains("sd"));
    EXPECT_TRUE(p["repair_ms"].contains("p99"));
    EXPECT_TRUE(p["cost_ratio"].contains("p95"));
    EXPECT_EQ(p["trials"], 2);
  }
  const std::string csv = readText(full / "trials.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_THAT(csv, HasSubstr("trial,map,map_seed,obstacle_density,pair,planner"));
  for (const char* id : {"0-0-hybrid", "0-1-rrt_star_geom"}) {
    EXPECT_TRUE(fs::exists(full / "runs" / id / "summary.json")) << id;
    EXPECT_TRUE(fs::exists(full / "runs" / id / "trajectory.csv")) << id;
    EXPECT_FALSE(fs::exists(full / "runs" / id / "row.json")) << id;
  }
  const std::string md = readText(full / "summary.md");
  EXPECT_THAT(md, HasSubstr("| Hybrid | 2 |"));
  EXPECT_THAT(md, HasSubstr("## Table III"));

  // The last trial, rerun from its row on its own: the same row and the same trajectory.
  const auto rows = jsonl(full / "trials.jsonl");
  ASSERT_EQ(rows.size(), 4u);
  const json& row = rows[3];
  const std::string key = std::to_string(row["map"].get<int>()) + ":" +
                          std::to_string(row["pair"].get<int>()) + ":" +
                          row["planner"].get<std::string>();
  EXPECT_EQ(key, "0:1:rrt_star_geom");
  const auto r = test::runCommand(
      test::tplan("bench " + config + " --trial " + key + " --out " + (dir / "one").string()));
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  const json again = json::parse(readText(dir / "one" / "row.json"));
  EXPECT_EQ(withoutMeasured(again), withoutMeasured(row));
  EXPECT_EQ(readText(dir / "one" / "trajectory.csv"),
            readText(full / "runs" / "0-1-rrt_star_geom" / "trajectory.csv"));
  EXPECT_EQ(json::parse(r.out)["trial"], 3);
  // A rerun keeps what `tplan run --out` keeps, so that `tplan view` shows why it went as it did.
  EXPECT_TRUE(fs::exists(dir / "one" / "plans.png"));
  const viewer::ViewListing listing = viewer::listViewDirectory(dir / "one");
  EXPECT_EQ(listing.kind, viewer::ViewKind::run);
  EXPECT_THAT(listing.files, testing::Contains("view/manifest.json"));
  EXPECT_THAT(listing.files, testing::Contains("view/paths.json"));
}

TEST(BenchCliAlone, ATrialPastItsWallClockLimitIsATimeoutAndTheRunGoesOn) {
  test::TempDir dir;
  const auto config = dir.write("t.yaml", test::tinyBench("", 1, 1, 0.01));
  const auto r = test::runCommand(test::tplan("bench " + config.string() + " --out " +
                                              (dir / "out").string() + " --jobs 2 --quiet"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = jsonl(dir / "out" / "trials.jsonl");
  ASSERT_EQ(rows.size(), 2u);
  for (const json& row : rows) {
    EXPECT_EQ(row["outcome"], "timeout");
    EXPECT_THAT(row["failure_reason"].get<std::string>(), HasSubstr("wall-clock limit"));
  }
  const json s = json::parse(readText(dir / "out" / "summary.json"));
  EXPECT_EQ(s["planners"][0]["failures"]["timeout"], 1);
  EXPECT_EQ(s["planners"][0]["success_pct"], 0.0);
}

TEST(BenchCliAlone, BadBenchYamlIsOneErrorWithPositionAndNoOutput) {
  test::TempDir dir;
  std::string text = test::tinyBench();
  text.replace(text.find("margin_m: 2"), 11, "margn_m: 2");
  const auto config = dir.write("bad.yaml", text);
  const auto r = test::runCommand(
      test::tplan("bench " + config.string() + " --out " + (dir / "out").string() + " --quiet"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:17:3: pairs: unknown key 'margn_m'; did you mean "
                               "'margin_m'?"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto shard = test::runCommand(test::tplan(
      "bench " + dir.write("ok.yaml", test::tinyBench()).string() + " --shard 2/2 --quiet"));
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_THAT(shard.err, HasSubstr("--shard 2/2"));
}

// A worker started for a config that has changed since (edited during the run) refuses.
TEST(BenchCliAlone, AWorkerRefusesAConfigThatChangedSinceTheRunStarted) {
  test::TempDir dir;
  const auto config = dir.write("t.yaml", test::tinyBench());
  const auto r = test::runCommand(test::tplan(
      "bench " + config.string() + " --trial 0:0:hybrid --config-hash 0123456789abcdef"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("changed since the run started"));
  EXPECT_THAT(r.err, HasSubstr("the run's 0123456789abcdef"));
}

// bench-merge on shard directories of the synthetic bench: a missing or doubled shard is one
// clear error (exit 2) and nothing is written.
TEST(BenchCliAlone, MergeRejectsAMissingOrDoubledShardAndWritesNothing) {
  test::TempDir dir;
  for (int i = 0; i < 3; ++i) {
    BenchMeta meta = test::syntheticMeta();
    meta.shard = {i, 3};
    std::vector<TrialRow> rows;
    for (const TrialRow& r : test::syntheticRows())
      if (meta.shard.contains(r.trial)) rows.push_back(r);
    fs::create_directories(dir / ("s" + std::to_string(i)));
    writeResults(dir / ("s" + std::to_string(i)), meta, {}, rows);
  }
  const std::string s0 = (dir / "s0").string(), s1 = (dir / "s1").string(),
                    s2 = (dir / "s2").string(), out = (dir / "out").string();
  auto r = test::runCommand(test::tplan("bench-merge " + s0 + " " + s2 + " --out " + out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing shard 1/3"));
  r = test::runCommand(
      test::tplan("bench-merge " + s0 + " " + s1 + " " + s1 + " " + s2 + " --out " + out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("shard 1/3 is given twice"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  r = test::runCommand(test::tplan("bench-merge " + s2 + " " + s0 + " " + s1 + " --out " + out));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(jsonl(dir / "out" / "trials.jsonl").size(), 6u);
  r = test::runCommand(test::tplan("bench-merge " + (dir / "nothing").string() + " --out " + out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("summary.json: cannot open the file"));
}

}  // namespace
}  // namespace tp::bench
