#include "shard_merge.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "expect_input_error.hpp"
#include "synthetic_rows.hpp"
#include "test_support.hpp"

namespace tp::bench {
namespace {

// The synthetic bench's rows split as `tplan bench --shard I/N` would.
Results shard(int index, int count) {
  Results r;
  r.meta = test::syntheticMeta();
  r.meta.shard = {index, count};
  r.dir = "shard" + std::to_string(index);
  for (const TrialRow& row : test::syntheticRows())
    if (r.meta.shard.contains(row.trial)) r.rows.push_back(row);
  return r;
}

TEST(MergeShards, MissingShardIsNamed) {
  test::expectInputError(
      [] {
        mergeShards({shard(0, 3), shard(2, 3)});
      },
      {"missing shard 1/3", "have 2 of 3"});
  test::expectInputError([] { mergeShards({shard(1, 3)}); }, {"missing shards 0/3, 2/3"});
}

TEST(MergeShards, ShardGivenTwiceIsNamed) {
  test::expectInputError(
      [] {
        mergeShards({shard(0, 2), shard(1, 2), shard(0, 2)});
      },
      {"shard 0/2 is given twice", "shard0"});
}

TEST(MergeShards, DifferentConfigsCommitsOrSplitsAreRejected) {
  Results other = shard(1, 2);
  other.meta.config_hash = "ffffffffffffffff";
  test::expectInputError(
      [&] {
        mergeShards({shard(0, 2), other});
      },
      {"config hash ffffffffffffffff", "different bench configs"});
  other = shard(1, 2);
  other.meta.commit = "def";
  test::expectInputError([&] { mergeShards({shard(0, 2), other}); }, {"commit def"});
  test::expectInputError([&] { mergeShards({shard(0, 2), shard(1, 3)}); }, {"one N"});
}

TEST(MergeShards, IncompleteOrForeignTrialsAreRejected) {
  Results s0 = shard(0, 2);
  s0.rows.pop_back();
  test::expectInputError(
      [&] {
        mergeShards({s0, shard(1, 2)});
      },
      {"holds 2 trials, its share is 3"});
  s0 = shard(0, 2);
  s0.rows[1].trial = 3;
  test::expectInputError(
      [&] {
        mergeShards({s0, shard(1, 2)});
      },
      {"holds trial 3, which belongs to shard 1/2"});
}

// Written to disk, the merge of the shards equals the unsharded results, file for file.
TEST(MergeShards, MergedEqualsUnsharded) {
  test::TempDir dir;
  const Results whole = shard(0, 1);
  std::filesystem::create_directories(dir / "whole");
  writeResults(dir / "whole", whole.meta, whole.run, whole.rows);
  const Results merged = mergeShards({shard(2, 3), shard(0, 3), shard(1, 3)});
  EXPECT_EQ(merged.meta.shard.count, 1);
  ASSERT_EQ(merged.rows.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(merged.rows[k].trial, k);
  std::filesystem::create_directories(dir / "merged");
  writeResults(dir / "merged", merged.meta, merged.run, merged.rows);
  EXPECT_THAT(compareResults(dir / "whole", dir / "merged"), ::testing::IsEmpty());
  const Results back = readResults(dir / "merged");
  EXPECT_EQ(back.run.merged_from.size(), 3u);
  EXPECT_EQ(back.rows.size(), 6u);
  EXPECT_EQ(back.rows[3].failure_reason, "why planner_failed");
  // A real difference is found.
  Results changed = whole;
  changed.rows[2].outcome = "attitude";
  std::filesystem::create_directories(dir / "changed");
  writeResults(dir / "changed", changed.meta, changed.run, changed.rows);
  EXPECT_FALSE(compareResults(dir / "whole", dir / "changed").empty());
}

TEST(ReadResults, NotAResultsDirectoryIsAClearError) {
  test::TempDir dir;
  test::expectInputError([&] { readResults(dir.path()); }, {"summary.json", "cannot open"});
  dir.write("summary.json", "{\"format\": \"other\"}");
  test::expectInputError([&] { readResults(dir.path()); }, {"not a bench summary"});
}

}  // namespace
}  // namespace tp::bench
