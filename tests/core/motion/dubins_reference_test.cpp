// DubinsSolver against OMPL's DubinsStateSpace (run in forked children: Debian's OMPL 1.5.2
// asserts) and against an independent world-frame solver.
#include <gtest/gtest.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <iostream>

#include "independent_dubins.hpp"
#include "motion_test_pairs.hpp"
#include "ompl_oracle.hpp"
#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/primitive_sampler.hpp"

namespace tp {
namespace {

namespace ob = ompl::base;

void setState(ob::State* s, const Pose2& p) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  se2->setXY(p.x, p.y);
  se2->setYaw(p.yaw);
}

// OMPL's shortest path: length in m, word index (OMPL's order is DubinsWord's), and the three
// normalised segment lengths.
test::OracleAnswer omplDubins(const ob::DubinsStateSpace& space, const test::StatePair& p,
                              double r) {
  ob::State* a = space.allocState();
  ob::State* b = space.allocState();
  setState(a, p.from);
  setState(b, p.to);
  const auto path = space.dubins(a, b);
  space.freeState(a);
  space.freeState(b);
  const double word = double((path.type_ - &ob::DubinsStateSpace::dubinsPathType[0][0]) / 3);
  return {r * path.length(), word, path.length_[0], path.length_[1], path.length_[2]};
}

// How far OMPL's own path ends from the goal: it snaps arcs within 5e-7 of a full turn to 0.
double omplDubinsEndError(const test::OracleAnswer& a, const test::StatePair& p, double r) {
  const DubinsSolver solver(r);
  const DubinsPath path{DubinsWord(int(a[1])), {a[2], a[3], a[4]}};
  const Pose2 end = primitiveEnd(solver.toPrimitive(p.from, path));
  return std::hypot(end.x - p.to.x, end.y - p.to.y) + std::abs(wrapAngle(end.yaw - p.to.yaw));
}

struct DubinsTally {
  std::size_t pairs = 0, aborted = 0, ompl_inexact = 0, shorter_than_ompl = 0, failures = 0;
};

// Everything a Dubins answer must satisfy on its own: it ends on the goal, never curves more
// than 1/R, is as long as distance() says, and no word of the independent solver is shorter.
void checkDubinsAnswer(const DubinsSolver& solver, const test::StatePair& p, DubinsTally& tally,
                       test::Strictness strictness = test::Strictness::equal) {
  const double r = solver.turningRadius();
  const Primitive prim = solver.primitive(p.from, p.to);
  const Path samples = samplePrimitive(prim, 0.05 * r);
  const Pose2& end = samples.back().pose;
  const double miss = std::hypot(end.x - p.to.x, end.y - p.to.y);
  const double yaw_miss = std::abs(wrapAngle(end.yaw - p.to.yaw));
  double max_curvature = 0.0;
  for (const auto& s : samples) max_curvature = std::max(max_curvature, std::abs(s.curvature));
  const double length = prim.length();
  const double brute = test::independentDubinsLength(p.from, p.to, r);
  const bool as_brute = strictness == test::Strictness::equal
                            ? test::relativeGap(length, brute, r) <= 1e-9
                            : length <= brute + test::kTangencySlack * std::max(r, brute);
  const bool ok = miss <= 1e-9 && yaw_miss <= 1e-9 && max_curvature <= 1.0 / r + 1e-9 &&
                  test::relativeGap(length, solver.distance(p.from, p.to), r) <= 1e-12 &&
                  as_brute && std::isfinite(length);
  if (!ok && tally.failures++ < 10)
    ADD_FAILURE() << "r " << r << " from (" << p.from.x << ", " << p.from.y << ", " << p.from.yaw
                  << ") to (" << p.to.x << ", " << p.to.y << ", " << p.to.yaw << "): " << prim.word
                  << " length " << length << " (independent " << brute << "), misses by " << miss
                  << " m / " << yaw_miss << " rad, max curvature " << max_curvature;
}

void compareDubinsWithOmpl(const std::vector<test::StatePair>& pairs, double r, DubinsTally& tally,
                           test::Strictness strictness = test::Strictness::equal) {
  const DubinsSolver solver(r);
  const ob::DubinsStateSpace space(r);
  const auto answers = test::askInChildren(
      pairs.size(), [&](std::size_t i) { return omplDubins(space, pairs[i], r); });
  tally.pairs += pairs.size();
  tally.aborted += answers.aborted.size();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    checkDubinsAnswer(solver, pairs[i], tally, strictness);  // includes the independent solver
    if (!answers.answered[i]) continue;
    const double ours = solver.distance(pairs[i].from, pairs[i].to);
    const double theirs = answers.values[i][0];
    if (test::relativeGap(ours, theirs, r) <= 1e-9) continue;
    if (strictness == test::Strictness::no_longer &&
        ours < theirs + test::kTangencySlack * std::max(r, theirs)) {
      tally.shorter_than_ompl += ours < theirs;  // ours ends on the goal (checked above)
      continue;
    }
    if (omplDubinsEndError(answers.values[i], pairs[i], r) > 1e-9) {
      ++tally.ompl_inexact;  // ours is exact and passed the independent check above
      continue;
    }
    if (tally.failures++ < 10)
      ADD_FAILURE() << "r " << r << " pair " << i << ": ours " << ours << " m, OMPL "
                    << answers.values[i][0] << " m";
  }
}

void reportDubins(const char* what, const DubinsTally& t) {
  std::cout << "[ dubins   ] " << what << ": " << t.pairs << " pairs, OMPL aborted on " << t.aborted
            << " (checked against the independent solver instead), OMPL inexact on "
            << t.ompl_inexact << " (its path misses the goal by more than 1e-9), ours shorter on "
            << t.shorter_than_ompl << ", failures " << t.failures << "\n";
  ::testing::Test::RecordProperty(std::string(what) + "_ompl_aborted", int(t.aborted));
}

TEST(DubinsSolverReference, HundredThousandRandomPairsMatchOmplAndAnIndependentSolver) {
  DubinsTally tally;
  unsigned seed = 1;
  for (double r : test::kRadii)
    compareDubinsWithOmpl(test::randomPairs(test::kPairsPerRadius, r, seed++), r, tally);
  reportDubins("random", tally);
  EXPECT_EQ(tally.pairs, 100000u);
  EXPECT_EQ(tally.failures, 0u);
}

TEST(DubinsSolverReference, TangentAlignedAndDegeneratePairsGiveFiniteCorrectAnswers) {
  DubinsTally tally;
  for (double r : test::kRadii)
    compareDubinsWithOmpl(test::specialPairs(r, 7), r, tally, test::Strictness::no_longer);
  reportDubins("special", tally);
  EXPECT_EQ(tally.failures, 0u);
}

TEST(DubinsSolverReference, IssuePairAnswersWhereverOmplDoes) {
  const test::StatePair p{{51.7337, 69.9635, -1.00543}, {84.6670, 22.6961, 2.98928}};
  const DubinsSolver solver(1.5);
  DubinsTally tally;
  checkDubinsAnswer(solver, p, tally);
  EXPECT_EQ(tally.failures, 0u);
}

TEST(DubinsSolver, KnownAnswers) {
  const DubinsSolver s(2.0);
  const Pose2 a{1.0, 2.0, 0.3};
  EXPECT_DOUBLE_EQ(s.distance(a, a), 0.0);
  const Pose2 ahead{a.x + 5.0 * std::cos(0.3), a.y + 5.0 * std::sin(0.3), 0.3};
  EXPECT_NEAR(s.distance(a, ahead), 5.0, 1e-12);
  // A quarter turn left on the circle: exactly pi/2 * R, word L (the straights are empty).
  const Pose2 quarter{0.0, 0.0, 0.0}, on_circle{2.0, 2.0, M_PI / 2};
  const DubinsPath q = s.shortestPath(quarter, on_circle);
  EXPECT_NEAR(s.distance(quarter, on_circle), M_PI, 1e-12);
  EXPECT_NEAR(q.lengths[0] + q.lengths[2], M_PI / 2, 1e-12);
  EXPECT_NEAR(q.lengths[1], 0.0, 1e-12);
  // A goal just behind, same heading, needs a loop: longer than 2 pi R - tiny.
  const Pose2 behind{-1e-3, 0.0, 0.0};
  EXPECT_GT(s.distance(quarter, behind), 2.0 * M_PI * 2.0 - 0.01);
  EXPECT_THROW(DubinsSolver(0.0), InputError);
  EXPECT_THROW(DubinsSolver(-1.0), InputError);
  EXPECT_THROW(DubinsSolver(NAN), InputError);
}

// Mirroring the world swaps L and R; driving a path backwards with the heading turned round
// is a forward path from the flipped goal to the flipped start with the word reversed and L, R
// swapped. Both keep the length.
TEST(DubinsSolver, SymmetricCases) {
  const DubinsSolver s(1.5);
  auto swapLR = [](std::string w) {
    for (char& c : w) c = c == 'L' ? 'R' : c == 'R' ? 'L' : c;
    return w;
  };
  std::size_t same_word = 0;
  const auto pairs = test::randomPairs(3000, 1.5, 99);
  for (const auto& p : pairs) {
    const Pose2 ma{p.from.x, -p.from.y, -p.from.yaw}, mb{p.to.x, -p.to.y, -p.to.yaw};
    const Primitive orig = s.primitive(p.from, p.to);
    const Primitive mirrored = s.primitive(ma, mb);
    EXPECT_NEAR(mirrored.length(), orig.length(), 1e-9 * std::max(1.0, orig.length()));
    const Pose2 fa{p.from.x, p.from.y, p.from.yaw + M_PI}, fb{p.to.x, p.to.y, p.to.yaw + M_PI};
    const Primitive back = s.primitive(fb, fa);
    EXPECT_NEAR(back.length(), orig.length(), 1e-9 * std::max(1.0, orig.length()));
    std::string reversed(orig.word.rbegin(), orig.word.rend());
    same_word += mirrored.word == swapLR(orig.word) && back.word == swapLR(reversed);
  }
  // Words agree except where two words tie in length.
  EXPECT_GT(same_word, pairs.size() * 99 / 100);
}

}  // namespace
}  // namespace tp
