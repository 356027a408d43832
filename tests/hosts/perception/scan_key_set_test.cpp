#include "scan_key_set.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

namespace tp::perception {
namespace {

using Triple = std::tuple<int, int, int>;

Triple tripleOf(const octomap::OcTreeKey& k) { return {k[0], k[1], k[2]}; }

octomap::OcTreeKey keyAt(int x, int y, int z) {
  return octomap::OcTreeKey(octomap::key_type(x), octomap::key_type(y), octomap::key_type(z));
}

// Random keys, a third of them outside the announced box, against std::set over the same
// inserts: membership, the answer of every insert and the first-insertion order.
void expectSameAsASet(ScanKeySet& set, const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto draw = [&](int a, int b) { return a + int(rng() % std::uint64_t(b - a + 1)); };
  set.reset(lo, hi);
  std::set<Triple> reference;
  std::vector<Triple> order;
  for (int i = 0; i < 20000; ++i) {
    const bool outside = i % 3 == 0;
    const octomap::OcTreeKey k =
        outside ? keyAt(draw(0, 65535), draw(0, 65535), draw(0, 30))
                : keyAt(draw(lo[0], hi[0]), draw(lo[1], hi[1]), draw(lo[2], hi[2]));
    const bool fresh = reference.insert(tripleOf(k)).second;
    if (fresh) order.push_back(tripleOf(k));
    ASSERT_EQ(set.insert(k), fresh) << i;
  }
  ASSERT_EQ(set.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(tripleOf(set.keys()[i]), order[i]);
  for (int i = 0; i < 2000; ++i) {
    const octomap::OcTreeKey k = keyAt(draw(lo[0], hi[0]), draw(lo[1], hi[1]), draw(lo[2], hi[2]));
    EXPECT_EQ(set.contains(k), reference.count(tripleOf(k)) == 1);
  }
}

TEST(ScanKeySet, AnswersAsASetInsideAndOutsideItsBox) {
  ScanKeySet set;
  expectSameAsASet(set, keyAt(32700, 32700, 32760), keyAt(32760, 32740, 32775), 1);
  EXPECT_EQ(set.windowVoxels(), 61u * 41u * 16u);
}

TEST(ScanKeySet, ResetForgetsTheLastScanWhateverItsBox) {
  ScanKeySet set;
  set.reset(keyAt(10, 10, 10), keyAt(20, 20, 20));
  EXPECT_TRUE(set.insert(keyAt(15, 15, 15)));
  EXPECT_TRUE(set.insert(keyAt(99, 15, 15)));  // outside the box
  EXPECT_FALSE(set.insert(keyAt(15, 15, 15)));
  set.reset(keyAt(12, 12, 12), keyAt(30, 30, 30));  // another box: the stamps are stale
  EXPECT_TRUE(set.empty());
  EXPECT_FALSE(set.contains(keyAt(15, 15, 15)));
  EXPECT_FALSE(set.contains(keyAt(99, 15, 15)));
  EXPECT_TRUE(set.insert(keyAt(15, 15, 15)));
  expectSameAsASet(set, keyAt(0, 0, 0), keyAt(40, 40, 40), 2);
  expectSameAsASet(set, keyAt(5, 5, 5), keyAt(45, 25, 15), 3);
}

TEST(ScanKeySet, AHugeBoxIsCutToTheCapAndStillAnswersForAllOfIt) {
  ScanKeySet set;
  expectSameAsASet(set, keyAt(0, 0, 0), keyAt(65535, 65535, 30), 4);
  EXPECT_LE(set.windowVoxels(), ScanKeySet::kMaxWindowVoxels);
  EXPECT_GT(set.windowVoxels(), ScanKeySet::kMaxWindowVoxels / 8);
}

}  // namespace
}  // namespace tp::perception
