#include <gtest/gtest.h>

#include <ompl/util/RandomNumbers.h>

#include "tp/ompl/ompl_seed.hpp"

namespace tp {
namespace {

std::vector<double> draws() {
  ompl::RNG rng;  // seeded from OMPL's seed generator
  std::vector<double> v;
  for (int i = 0; i < 5; ++i) v.push_back(rng.uniform01());
  return v;
}

// Re-seeding makes the RNGs created afterwards repeat, however many existed before.
TEST(OmplSeed, RngsMadeAfterSeedingRepeat) {
  ompl_bridge::seedOmpl(42);
  const auto a = draws();
  draws();  // more RNGs in between
  ompl_bridge::seedOmpl(42);
  EXPECT_EQ(draws(), a);
  ompl_bridge::seedOmpl(43);
  EXPECT_NE(draws(), a);
}

TEST(OmplSeed, NeverZero) {
  for (std::uint64_t s : {0ull, 1ull, 2ull, 0xffffffffull, 0x100000000ull})
    EXPECT_NE(ompl_bridge::omplSeedFor(s), 0u);
  EXPECT_NE(ompl_bridge::omplSeedFor(1), ompl_bridge::omplSeedFor(2));
}

}  // namespace
}  // namespace tp
