// ReedsSheppSolver against OMPL's ReedsSheppStateSpace (in forked children: Debian's OMPL
// 1.5.2 asserts), against Dubins paths (each a Reeds-Shepp path too), and, where OMPL aborts,
// against OMPL on a pair moved by 1e-7 m (the distance is continuous).
#include <gtest/gtest.h>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <iostream>

#include "independent_dubins.hpp"
#include "motion_test_pairs.hpp"
#include "ompl_oracle.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;

// OMPL's answer: length in m, the index of its word in reedsSheppPathType, the five
// normalised segment lengths.
test::OracleAnswer omplReedsShepp(const ob::ReedsSheppStateSpace& space, const test::StatePair& p) {
  ob::State* a = space.allocState();
  ob::State* b = space.allocState();
  auto set = [](ob::State* s, const Pose2& q) {
    s->as<ob::SE2StateSpace::StateType>()->setXY(q.x, q.y);
    s->as<ob::SE2StateSpace::StateType>()->setYaw(q.yaw);
  };
  set(a, p.from);
  set(b, p.to);
  const double d = space.distance(a, b);
  const auto path = space.reedsShepp(a, b);
  space.freeState(a);
  space.freeState(b);
  const double word =
      double((path.type_ - &ob::ReedsSheppStateSpace::reedsSheppPathType[0][0]) / 5);
  return {
      d, word, path.length_[0], path.length_[1], path.length_[2], path.length_[3], path.length_[4]};
}

// How far OMPL's own path ends from the goal.
double omplReedsSheppEndError(const test::OracleAnswer& a, const test::StatePair& p, double r) {
  Pose2 q = p.from;
  const auto* types = ob::ReedsSheppStateSpace::reedsSheppPathType[int(a[1])];
  for (int i = 0; i < 5; ++i) {
    const double kappa = types[i] == ob::ReedsSheppStateSpace::RS_LEFT    ? 1.0 / r
                         : types[i] == ob::ReedsSheppStateSpace::RS_RIGHT ? -1.0 / r
                                                                          : 0.0;
    if (types[i] != ob::ReedsSheppStateSpace::RS_NOP) q = advanceAlongArc(q, kappa, a[2 + i] * r);
  }
  return std::hypot(q.x - p.to.x, q.y - p.to.y) + std::abs(wrapAngle(q.yaw - p.to.yaw));
}

Pose2 flipped(const Pose2& p) { return {p.x, p.y, p.yaw + M_PI}; }

struct ReedsSheppTally {
  std::size_t pairs = 0, aborted = 0, aborted_checked_by_neighbour = 0, ompl_inexact = 0,
              shorter_than_ompl = 0, failures = 0;
};

// What a Reeds-Shepp answer must satisfy on its own: it ends on the goal, curves at most 1/R,
// has the length distance() says, and is no longer than the forward Dubins path or the
// all-reverse one (both are Reeds-Shepp paths).
void checkReedsSheppAnswer(const ReedsSheppSolver& solver, const test::StatePair& p,
                           ReedsSheppTally& tally, test::Strictness strictness) {
  const double r = solver.turningRadius();
  const Primitive prim = solver.primitive(p.from, p.to);
  const Path samples = samplePrimitive(prim, 0.05 * r);
  const Pose2& end = samples.back().pose;
  const double miss = std::hypot(end.x - p.to.x, end.y - p.to.y);
  const double yaw_miss = std::abs(wrapAngle(end.yaw - p.to.yaw));
  double max_curvature = 0.0;
  for (const auto& s : samples) max_curvature = std::max(max_curvature, std::abs(s.curvature));
  const double length = prim.length();
  const double forward = DubinsSolver(r).distance(p.from, p.to);
  const double backward = test::independentDubinsLength(flipped(p.from), flipped(p.to), r);
  const double slack =
      (strictness == test::Strictness::equal ? 1e-9 : test::kTangencySlack) * std::max(r, length);
  const bool ok = miss <= 1e-9 && yaw_miss <= 1e-9 && max_curvature <= 1.0 / r + 1e-9 &&
                  test::relativeGap(length, solver.distance(p.from, p.to), r) <= 1e-12 &&
                  length <= forward + slack && length <= backward + slack && std::isfinite(length);
  if (!ok && tally.failures++ < 10)
    ADD_FAILURE() << "r " << r << " from (" << p.from.x << ", " << p.from.y << ", " << p.from.yaw
                  << ") to (" << p.to.x << ", " << p.to.y << ", " << p.to.yaw << "): " << prim.word
                  << " length " << length << " (Dubins " << forward << ", reverse Dubins "
                  << backward << "), misses by " << miss << " m / " << yaw_miss
                  << " rad, max curvature " << max_curvature;
}

void compareReedsSheppWithOmpl(const std::vector<test::StatePair>& pairs, double r,
                               ReedsSheppTally& tally,
                               test::Strictness strictness = test::Strictness::equal) {
  const ReedsSheppSolver solver(r);
  const ob::ReedsSheppStateSpace space(r);
  const auto answers = test::askInChildren(
      pairs.size(), [&](std::size_t i) { return omplReedsShepp(space, pairs[i]); });
  tally.pairs += pairs.size();
  tally.aborted += answers.aborted.size();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    checkReedsSheppAnswer(solver, pairs[i], tally, strictness);
    if (!answers.answered[i]) continue;
    const double ours = solver.distance(pairs[i].from, pairs[i].to);
    const double theirs = answers.values[i][0];
    if (test::relativeGap(ours, theirs, r) <= 1e-9) continue;
    if (strictness == test::Strictness::no_longer &&
        ours < theirs + test::kTangencySlack * std::max(r, theirs)) {
      tally.shorter_than_ompl += ours < theirs;  // ours ends on the goal (checked above)
      continue;
    }
    if (omplReedsSheppEndError(answers.values[i], pairs[i], r) > 1e-9) {
      ++tally.ompl_inexact;
      continue;
    }
    if (tally.failures++ < 10)
      ADD_FAILURE() << "r " << r << " pair " << i << ": ours " << ours << " m, OMPL " << theirs
                    << " m";
  }
  // Where OMPL died, ask it about a neighbouring pair instead.
  std::vector<test::StatePair> nudged;
  for (std::size_t i : answers.aborted) {
    test::StatePair p = pairs[i];
    p.to.x += 1e-7;
    nudged.push_back(p);
  }
  const auto near = test::askInChildren(
      nudged.size(), [&](std::size_t i) { return omplReedsShepp(space, nudged[i]); });
  for (std::size_t k = 0; k < nudged.size(); ++k) {
    if (!near.answered[k]) continue;
    const std::size_t i = answers.aborted[k];
    ++tally.aborted_checked_by_neighbour;
    const double ours = solver.distance(pairs[i].from, pairs[i].to);
    EXPECT_LE(test::relativeGap(ours, near.values[k][0], r), 1e-5) << "pair " << i;
  }
}

void reportReedsShepp(const char* what, const ReedsSheppTally& t) {
  std::cout << "[ reeds_shepp ] " << what << ": " << t.pairs << " pairs, OMPL aborted on "
            << t.aborted << " (" << t.aborted_checked_by_neighbour
            << " of them checked against OMPL on a pair 1e-7 m away), OMPL inexact on "
            << t.ompl_inexact << ", ours shorter on " << t.shorter_than_ompl << ", failures "
            << t.failures << "\n";
  ::testing::Test::RecordProperty(std::string(what) + "_ompl_aborted", int(t.aborted));
}

TEST(ReedsSheppSolverReference, HundredThousandRandomPairsMatchOmpl) {
  ReedsSheppTally tally;
  unsigned seed = 11;
  for (double r : test::kRadii)
    compareReedsSheppWithOmpl(test::randomPairs(test::kPairsPerRadius, r, seed++), r, tally);
  reportReedsShepp("random", tally);
  EXPECT_EQ(tally.pairs, 100000u);
  EXPECT_EQ(tally.failures, 0u);
}

TEST(ReedsSheppSolverReference, TangentAlignedAndDegeneratePairsGiveFiniteCorrectAnswers) {
  ReedsSheppTally tally;
  for (double r : test::kRadii)
    compareReedsSheppWithOmpl(test::specialPairs(r, 17), r, tally, test::Strictness::no_longer);
  reportReedsShepp("special", tally);
  EXPECT_EQ(tally.failures, 0u);
}

TEST(ReedsSheppSolver, KnownAnswersAndWords) {
  const ReedsSheppSolver s(2.0);
  const Pose2 a{1.0, 2.0, 0.3};
  EXPECT_DOUBLE_EQ(s.distance(a, a), 0.0);
  const double c = std::cos(0.3), sn = std::sin(0.3);
  EXPECT_NEAR(s.distance(a, {a.x + 5 * c, a.y + 5 * sn, 0.3}), 5.0, 1e-12);
  // Straight behind is a straight in reverse: the one case Dubins needs a loop for.
  const Primitive back = s.primitive(a, {a.x - 1e-3 * c, a.y - 1e-3 * sn, 0.3});
  EXPECT_NEAR(back.length(), 1e-3, 1e-12);
  bool reverse_straight = false;
  for (const auto& seg : back.segments) reverse_straight |= seg.type == 'S' && seg.length < 0;
  EXPECT_TRUE(reverse_straight) << back.word;
  EXPECT_THROW(ReedsSheppSolver(0.0), InputError);
}

TEST(ReedsSheppSolver, DistanceIsSymmetric) {
  const ReedsSheppSolver s(1.5);
  for (const auto& p : test::randomPairs(3000, 1.5, 5))
    EXPECT_NEAR(s.distance(p.from, p.to), s.distance(p.to, p.from),
                1e-9 * std::max(1.0, s.distance(p.from, p.to)));
}

}  // namespace
}  // namespace tp
