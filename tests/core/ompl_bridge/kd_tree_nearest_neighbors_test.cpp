#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>

#include <algorithm>
#include <random>

#include "solver_primitive_set.hpp"
#include "tp/ompl/kd_tree_nearest_neighbors.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;
using ompl_bridge::KdTreeNearestNeighbors;
using ompl_bridge::PrimitiveStateSpace;

// States of the space: uniform over a 40 m square, and a cluster within 1 m of the origin of
// the queries at random headings — where the Euclidean bound is loosest (a state 0.3 m to the
// side costs a Dubins loop of several metres).
class Fixture {
 public:
  explicit Fixture(std::shared_ptr<const PrimitiveSet> set, unsigned seed = 11)
      : space_(test::boundedSpace(std::move(set), 40.0)), rng_(seed) {}
  ~Fixture() {
    for (ob::State* s : states_) space_->freeState(s);
  }

  ob::State* make(double x, double y, double yaw) {
    ob::State* s = space_->allocState();
    PrimitiveStateSpace::setPose(s, {x, y, yaw});
    states_.push_back(s);
    return s;
  }
  ob::State* uniform() { return make(u(0, 40), u(0, 40), u(-M_PI, M_PI)); }
  ob::State* near(double cx, double cy) {
    return make(cx + u(-1, 1), cy + u(-1, 1), u(-M_PI, M_PI));
  }
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  std::function<double(ob::State* const&, ob::State* const&)> distance() const {
    return [space = space_](ob::State* const& a, ob::State* const& b) {
      return space->distance(a, b);
    };
  }

 private:
  std::shared_ptr<PrimitiveStateSpace> space_;
  std::mt19937 rng_;
  std::vector<ob::State*> states_;
};

using Nn = ompl::NearestNeighbors<ob::State*>;

void expectSameAnswers(const Nn& ours, const Nn& linear, ob::State* q,
                       const std::function<double(ob::State* const&, ob::State* const&)>& d) {
  std::vector<ob::State*> a, b;
  EXPECT_EQ(ours.nearest(q), linear.nearest(q));
  for (std::size_t k : {1u, 2u, 7u, 30u, 150u}) {
    ours.nearestK(q, k, a);
    linear.nearestK(q, k, b);
    ASSERT_EQ(a.size(), b.size()) << "k = " << k;
    // Same elements in the same (distance) order; random states have no ties.
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_EQ(a[i], b[i]) << "k = " << k << ", rank " << i << ": " << d(a[i], q) << " vs "
                            << d(b[i], q);
  }
  for (double r : {0.4, 1.5, 4.0, 12.0}) {
    ours.nearestR(q, r, a);
    linear.nearestR(q, r, b);
    ASSERT_EQ(a.size(), b.size()) << "r = " << r;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "r = " << r;
  }
}

template <class Set>
void compareWithLinearScan() {
  Fixture f(std::make_shared<Set>(1.5));
  KdTreeNearestNeighbors<ob::State*> ours;
  ompl::NearestNeighborsLinear<ob::State*> linear;
  ours.setDistanceFunction(f.distance());
  linear.setDistanceFunction(f.distance());
  std::vector<ob::State*> stored;
  for (int i = 0; i < 1500; ++i) stored.push_back(f.uniform());
  for (int i = 0; i < 300; ++i) stored.push_back(f.near(20, 20));
  for (ob::State* s : stored) ours.add(s), linear.add(s);
  ASSERT_EQ(ours.size(), linear.size());
  for (int i = 0; i < 60; ++i) expectSameAnswers(ours, linear, f.uniform(), f.distance());
  for (int i = 0; i < 40; ++i) expectSameAnswers(ours, linear, f.near(20, 20), f.distance());
  // Removal (tree pruning) — enough of it to trigger the k-d tree's compaction.
  for (std::size_t i = 0; i < stored.size(); i += 3) {
    EXPECT_TRUE(ours.remove(stored[i]));
    EXPECT_TRUE(linear.remove(stored[i]));
  }
  for (std::size_t i = 1; i < stored.size(); i += 3)
    ours.remove(stored[i]), linear.remove(stored[i]);
  EXPECT_FALSE(ours.remove(stored[0]));
  ASSERT_EQ(ours.size(), linear.size());
  for (int i = 0; i < 40; ++i) expectSameAnswers(ours, linear, f.uniform(), f.distance());
  for (int i = 0; i < 30; ++i) expectSameAnswers(ours, linear, f.near(20, 20), f.distance());
  std::vector<ob::State*> a, b;
  ours.list(a);
  linear.list(b);
  EXPECT_EQ(a, b);  // insertion order kept
}

TEST(KdTreeNearestNeighbors, MatchesALinearScanOnDubins) {
  compareWithLinearScan<test::DubinsPrimitiveSet>();
}

TEST(KdTreeNearestNeighbors, MatchesALinearScanOnReedsShepp) {
  compareWithLinearScan<test::ReedsSheppPrimitiveSet>();
}

// A planner's motions, which hold their state (as RRT*'s do), work the same way.
TEST(KdTreeNearestNeighbors, TakesElementsThatHoldAState) {
  struct Motion {
    ob::State* state;
  };
  Fixture f(std::make_shared<test::DubinsPrimitiveSet>(1.0));
  std::vector<Motion> motions(400);
  for (auto& m : motions) m.state = f.uniform();
  KdTreeNearestNeighbors<Motion*> ours;
  ompl::NearestNeighborsLinear<Motion*> linear;
  auto d = [df = f.distance()](Motion* const& a, Motion* const& b) {
    return df(a->state, b->state);
  };
  ours.setDistanceFunction(d);
  linear.setDistanceFunction(d);
  for (auto& m : motions) ours.add(&m), linear.add(&m);
  Motion q{f.uniform()};
  std::vector<Motion*> a, b;
  ours.nearestK(&q, 12, a);
  linear.nearestK(&q, 12, b);
  EXPECT_EQ(a, b);
  ours.nearestR(&q, 5.0, a);
  linear.nearestR(&q, 5.0, b);
  EXPECT_EQ(a, b);
  ours.clear();
  EXPECT_EQ(ours.size(), 0u);
  ours.nearestK(&q, 3, a);
  EXPECT_TRUE(a.empty());
}

// The pruning is only exact for distances at least the Euclidean one; a distance below it is
// reported instead of silently giving wrong neighbours.
TEST(KdTreeNearestNeighbors, RefusesADistanceBelowTheEuclideanBound) {
  Fixture f(std::make_shared<test::DubinsPrimitiveSet>(1.0));
  KdTreeNearestNeighbors<ob::State*> ours;
  ours.setDistanceFunction([](ob::State* const& a, ob::State* const& b) {
    const Pose2 p = PrimitiveStateSpace::pose(a), q = PrimitiveStateSpace::pose(b);
    return 0.5 * std::hypot(p.x - q.x, p.y - q.y);
  });
  for (int i = 0; i < 50; ++i) ours.add(f.uniform());
  std::vector<ob::State*> out;
  EXPECT_THROW(ours.nearestK(f.uniform(), 5, out), std::logic_error);
}

}  // namespace
}  // namespace tp
