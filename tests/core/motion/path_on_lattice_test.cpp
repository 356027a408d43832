#include <gtest/gtest.h>

#include "tp/motion/lattice_generator.hpp"
#include "tp/motion/path_on_lattice.hpp"

namespace tp {
namespace {

// A straight path along +x sampled every 0.1 m: lattice states (0.5 m grid, heading 0) fall on
// every fifth sample.
Path straight() {
  Path p;
  for (int i = 0; i <= 40; ++i) p.push_back({{0.1 * i, 0.0, 0.0}, 0.1 * i, 0.0, false});
  return p;
}

TEST(PathOnLattice, FindsTheFirstLatticeStateFarEnoughAheadAndTheNearestSample) {
  const StateLattice lattice = generateLattice({0.5, 16, 2}, 1.0, false);
  const Path p = straight();
  EXPECT_TRUE(onLatticeState(lattice, p[5].pose));
  EXPECT_FALSE(onLatticeState(lattice, p[6].pose));
  EXPECT_EQ(firstLatticeSample(lattice, p, 1, 0.5), 10u);  // s >= 0.6 m: 0.5 m is too close
  EXPECT_EQ(firstLatticeSample(lattice, p, 36, 0.5), p.size());
  EXPECT_EQ(nearestSample(p, {1.23, 0.4, 0.0}), 12u);
  EXPECT_EQ(nearestSample(p, {3.9, 0.0, 0.0}, 2, 1.05), 12u);  // no further than 1.05 m past 2
  EXPECT_TRUE(posesMeet({1, 2, 3}, {1 + 1e-7, 2, 3 + 2 * M_PI}));
  EXPECT_FALSE(posesMeet({1, 2, 3}, {1, 2, 3.01}));
}

}  // namespace
}  // namespace tp
