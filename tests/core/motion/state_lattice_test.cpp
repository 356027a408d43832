#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "tp/diagnostics.hpp"
#include "tp/motion/heading_set.hpp"
#include "tp/motion/lattice_generator.hpp"
#include "tp/motion/primitive_sampler.hpp"

namespace tp {
namespace {

TEST(HeadingSet, GridAlignedHeadingsPointAtLatticeCells) {
  const HeadingSet h16 = HeadingSet::gridAligned(16);
  ASSERT_EQ(h16.size(), 16);
  EXPECT_DOUBLE_EQ(h16.angle(0), 0.0);
  EXPECT_NEAR(h16.angle(1), std::atan2(1.0, 2.0), 1e-15);  // Smac's 0.4636 rad
  EXPECT_NEAR(h16.angle(4), M_PI / 2, 1e-15);
  for (int i = 0; i < 16; ++i) {
    ASSERT_TRUE(h16.direction(i).has_value()) << i;
    const auto [dx, dy] = *h16.direction(i);
    EXPECT_NEAR(wrapAngle(std::atan2(double(dy), double(dx)) - h16.angle(i)), 0.0, 1e-12);
    EXPECT_EQ(h16.opposite(h16.opposite(i)), i);
  }
  EXPECT_EQ(HeadingSet::gridAligned(32).size(), 32);
  EXPECT_EQ(h16.nearest(-0.1), 0);
  EXPECT_EQ(h16.nearest(2 * M_PI - 0.1), 0);
  EXPECT_THROW(HeadingSet::gridAligned(12), InputError);
  EXPECT_THROW(HeadingSet::fromAngles({0.0, 1.0, 0.5, 2.0}), InputError);
}

struct Case {
  int bins;
  double resolution, radius;
};

// Every primitive ends exactly on a lattice state and never turns tighter than R_min, from
// tiny to huge radii relative to the grid.
TEST(StateLattice, PrimitivesEndOnTheLatticeAndRespectTheRadius) {
  for (const Case c : {Case{16, 0.5, 0.5}, Case{16, 0.5, 3.06}, Case{32, 0.5, 3.06},
                       Case{32, 0.05, 10.0}, Case{16, 0.1, 50.0}, Case{8, 0.5, 1.0}}) {
    for (bool reverse : {false, true}) {
      const StateLattice lattice =
          generateLattice({c.resolution, c.bins, c.bins >= 16 ? 2 : 1}, c.radius, reverse);
      ASSERT_FALSE(lattice.primitives().empty());
      std::size_t reversed = 0;
      for (const auto& p : lattice.primitives()) {
        const Pose2 end = primitiveEnd(p.motion);
        EXPECT_NEAR(end.x, p.dx * c.resolution, 1e-9);
        EXPECT_NEAR(end.y, p.dy * c.resolution, 1e-9);
        EXPECT_NEAR(wrapAngle(end.yaw - lattice.headings().angle(p.end_heading)), 0.0, 1e-9);
        for (const auto& s : samplePrimitive(p.motion, 0.05))
          EXPECT_LE(std::abs(s.curvature), 1.0 / c.radius + 1e-9);
        reversed += p.reverse();
      }
      // One straight and two turns either way per heading, doubled by the reverse twins.
      const std::size_t per_heading = c.bins >= 16 ? 5 : 3;
      EXPECT_EQ(lattice.primitives().size(), per_heading * c.bins * (reverse ? 2 : 1));
      EXPECT_EQ(reversed, reverse ? per_heading * c.bins : 0u);
    }
  }
}

TEST(StateLattice, StraightPrimitivesAreStraight) {
  const StateLattice lattice = generateLattice({0.5, 32, 2}, 3.0, false);
  for (const auto& p : lattice.primitives())
    if (p.start_heading == p.end_heading) {
      ASSERT_EQ(p.motion.segments.size(), 1u);
      EXPECT_EQ(p.motion.segments[0].type, 'S');
    }
}

TEST(StateLattice, SuccessorsAndPredecessorsAreInverse) {
  for (bool reverse : {false, true}) {
    const StateLattice lattice = generateLattice({0.5, 16, 2}, 2.0, reverse);
    std::vector<LatticeTransition> next, prev;
    for (int h = 0; h < 16; ++h) {
      const LatticeState s{3, -7, h};
      lattice.successors(s, next);
      EXPECT_EQ(next.size(), lattice.departing(h).size());
      for (const auto& t : next) {
        lattice.predecessors(t.state, prev);
        int found = 0;
        for (const auto& back : prev) found += back.state == s && back.primitive == t.primitive;
        EXPECT_EQ(found, 1);
      }
      lattice.predecessors(s, prev);
      for (const auto& t : prev) {
        lattice.successors(t.state, next);
        int found = 0;
        for (const auto& fwd : next) found += fwd.state == s && fwd.primitive == t.primitive;
        EXPECT_EQ(found, 1);
      }
    }
  }
}

TEST(StateLattice, WorldMotionStartsAtTheStateAndEndsAtItsSuccessor) {
  const StateLattice lattice = generateLattice({0.5, 16, 2}, 1.0, true);
  const LatticeState s{-4, 9, 5};
  for (const auto& t : lattice.successors(s)) {
    const Primitive m = lattice.motion(s, *t.primitive);
    const Pose2 a = lattice.pose(s), b = lattice.pose(t.state), end = primitiveEnd(m);
    EXPECT_NEAR(m.start.x, a.x, 1e-12);
    EXPECT_NEAR(end.x, b.x, 1e-9);
    EXPECT_NEAR(end.y, b.y, 1e-9);
    EXPECT_NEAR(wrapAngle(end.yaw - b.yaw), 0.0, 1e-9);
  }
  const LatticeState back = lattice.nearestState(lattice.pose(s));
  EXPECT_EQ(back, s);
}

double millisecondsToGenerate(const LatticeSpec& spec, double radius, bool reverse) {
  const auto t0 = std::chrono::steady_clock::now();
  const StateLattice lattice = generateLattice(spec, radius, reverse);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Nav2 users report lattice generators that run for hours at large radii; this one's work
// does not grow with the radius.
TEST(StateLattice, GenerationIsFastForAnyRadius) {
  EXPECT_LT(millisecondsToGenerate({0.5, 32, 2}, 3.06, true), 50.0);
  EXPECT_LT(millisecondsToGenerate({0.05, 32, 4}, 50.0, true), 500.0);
  EXPECT_LT(millisecondsToGenerate({0.01, 64, 8}, 100.0, true), 1000.0);
}

TEST(StateLattice, RejectsWhatCannotWork) {
  EXPECT_THROW(generateLattice({0.5, 16, 8}, 1.0, false), InputError);  // 8 bins > 120 degrees
  EXPECT_THROW(generateLattice({0.5, 20, 2}, 1.0, false), InputError);  // not a multiple of 8
  LatticePrimitive bad;
  bad.start_heading = bad.end_heading = 0;
  bad.dx = 1;
  bad.motion.start = {0, 0, 0};
  bad.motion.segments = {{'S', 0.0, 0.49}};  // 1 cm short of the lattice point
  EXPECT_THROW(StateLattice(0.5, HeadingSet::gridAligned(16), 1.0, false, {bad}), InputError);
  bad.motion.segments = {{'L', 2.0, 0.5}};  // radius 0.5 m < R_min 1 m
  EXPECT_THROW(StateLattice(0.5, HeadingSet::gridAligned(16), 1.0, false, {bad}), InputError);
  bad.motion.segments = {{'S', 0.0, -0.5}};
  bad.motion.start.yaw = M_PI;
  bad.start_heading = bad.end_heading = 8;
  EXPECT_NO_THROW(StateLattice(0.5, HeadingSet::gridAligned(16), 1.0, true, {bad}));
  EXPECT_THROW(StateLattice(0.5, HeadingSet::gridAligned(16), 1.0, false, {bad}), InputError);
}

}  // namespace
}  // namespace tp
