#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

std::shared_ptr<PrimitiveSet> makeReedsShepp(PluginRegistry& registry, double radius) {
  registry.addDirectory(test::pluginDir());
  auto set = registry.create<PrimitiveSet>("reeds_shepp");
  PluginContext c;
  c.params =
      ParamValues::defaultsOf(registry.find(PluginKind::primitive_set, "reeds_shepp")->params);
  c.params.set("turning_radius_m", radius);
  set->configure(c);
  return set;
}

TEST(ReedsSheppPlugin, SteersForwardAndInReverse) {
  PluginRegistry registry;
  auto set = makeReedsShepp(registry, 1.2);
  EXPECT_TRUE(set->allowsReverse());
  EXPECT_DOUBLE_EQ(set->turningRadius(), 1.2);
  const Pose2 a{0, 0, 0}, behind{-2.0, 0.0, 0.0};
  const auto p = set->steer(a, behind);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length(), 2.0, 1e-12);
  EXPECT_EQ(p->word, ReedsSheppSolver(1.2).primitive(a, behind).word);
  const Pose2 end = primitiveEnd(*p);
  EXPECT_NEAR(end.x, -2.0, 1e-12);
  // Never longer than the forward-only answer.
  EXPECT_LE(set->distance(a, {1, 1, 3}), DubinsSolver(1.2).distance(a, {1, 1, 3}) + 1e-12);
}

TEST(ReedsSheppPlugin, LatticeHasReverseTwins) {
  PluginRegistry registry;
  auto set = makeReedsShepp(registry, 1.0);
  const StateLattice& lattice = set->lattice();
  EXPECT_TRUE(lattice.allowsReverse());
  std::size_t reverse = 0;
  for (const auto& p : lattice.primitives()) reverse += p.reverse();
  EXPECT_EQ(reverse * 2, lattice.primitives().size());
  // From every heading the vehicle can back up straight.
  for (int h = 0; h < lattice.headings().size(); ++h) {
    bool straight_back = false;
    for (const auto* p : lattice.departing(h))
      straight_back |= p->reverse() && p->end_heading == h && p->motion.segments.size() == 1;
    EXPECT_TRUE(straight_back) << h;
  }
}

}  // namespace
}  // namespace tp
