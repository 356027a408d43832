#include "lattice_state_index.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

namespace tp::dstar {
namespace {

TEST(LatticeStateIndex, GivesBackEveryAssignedIdAndNoneElsewhereAgainstAnOrderedMap) {
  // A rectangle that is no whole number of tiles, starting at negative positions.
  const int ix0 = -37, iy0 = 5, nx = 53, ny = 21, headings = 16;
  LatticeStateIndex index(ix0, iy0, nx, ny, headings);
  std::map<std::tuple<int, int, int>, LatticeStateIndex::Id> reference;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> x(ix0 - 3, ix0 + nx + 2), y(iy0 - 3, iy0 + ny + 2),
      h(-1, headings);
  for (int i = 0; i < 20000; ++i) {
    const LatticeState s{x(rng), y(rng), h(rng)};
    const bool inside = s.ix >= ix0 && s.ix < ix0 + nx && s.iy >= iy0 && s.iy < iy0 + ny &&
                        s.heading >= 0 && s.heading < headings;
    ASSERT_EQ(index.covers(s), inside) << s.ix << ", " << s.iy << ", " << s.heading;
    const auto key = std::make_tuple(s.ix, s.iy, s.heading);
    const auto it = reference.find(key);
    ASSERT_EQ(index.find(s), it == reference.end() ? LatticeStateIndex::kNone : it->second);
    if (inside && i % 2 == 0 && it == reference.end()) {
      LatticeStateIndex::Id& id = index.slot(s);
      ASSERT_EQ(id, LatticeStateIndex::kNone);
      id = LatticeStateIndex::Id(reference.size());
      reference[key] = id;
    }
  }
  EXPECT_GT(reference.size(), 3000u);
  for (const auto& [key, id] : reference) {
    const auto [ix, iy, heading] = key;
    EXPECT_EQ(index.find({ix, iy, heading}), id);
  }
}

}  // namespace
}  // namespace tp::dstar
