#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"
#include "tp/cost/edge_evaluator.hpp"
#include "tp/cost/gauss_legendre.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

Vehicle smallCar() {
  Vehicle v;
  v.footprint_length_m = 0.4;
  v.footprint_width_m = 0.3;
  v.wheelbase_m = 0.3;
  v.track_m = 0.25;
  v.pitch_limit_rad = 0.5;
  v.roll_limit_rad = 0.4;
  return v;
}

// A random primitive of 1-3 constant-curvature segments (|kappa| <= 2), forward or reverse.
Primitive randomPrimitive(std::mt19937_64& rng, Pose2 start) {
  std::uniform_real_distribution<double> len(0.2, 1.5), kappa(-2.0, 2.0), coin(0.0, 1.0);
  Primitive p;
  p.start = start;
  const int n = 1 + int(coin(rng) * 3);
  for (int i = 0; i < n; ++i) {
    const double k = coin(rng) < 0.3 ? 0.0 : kappa(rng);
    p.segments.push_back({k > 0   ? 'L'
                          : k < 0 ? 'R'
                                  : 'S',
                          k, len(rng) * (coin(rng) < 0.2 ? -1 : 1)});
  }
  return p;
}

class EdgeEvaluatorTest : public ::testing::Test {
 protected:
  EdgeEvaluatorTest() : map_(GridGeometry({-10, -10}, 0.1, 200, 200)) {
    registry_.addDirectory(test::pluginDir());
    registry_.addDirectory(test::fixturePluginDir("layers"));
    map_.addFloatLayer(layers::kElevation, 0.0f);
  }

  std::shared_ptr<CostTerm> plugin(const std::string& type, ParamValues params = {}) {
    auto t = registry_.create<CostTerm>(type);
    PluginContext c;
    c.params = ParamValues::defaultsOf(registry_.find(PluginKind::cost_term, type)->params);
    for (const auto& [k, v] : params.all()) c.params.set(k, v);
    c.vehicle = smallCar();
    t->configure(c);
    return t;
  }

  // c_fix = 1 + elevation (the fixture term), weighted lambda in J.
  void useFixtureCost(double lambda) {
    ParamValues p;
    p.set("reads", std::vector<std::string>{layers::kElevation});
    p.set("writes", std::vector<std::string>{"c_fix"});
    p.set("cost", std::string("c_fix"));
    terms_.push_back({"fix", lambda, 0.0, plugin("fixture_layers", p)});
  }

  // Every kind of term at once: a raster term (slope), a pose term (attitude, unknown ground not
  // lethal) and the fixture's raster term on the elevation.
  void useEveryTermKind() {
    terms_.push_back({"slope", 2.0, 1.5, plugin("slope")});
    terms_.push_back({"attitude", 3.0, 0.0, plugin("attitude", [] {
                        ParamValues p;
                        p.set("unknown_is_lethal", false);
                        return p;
                      }())});
    useFixtureCost(0.7);
  }

  // Smooth relief, slopes up to ~0.25: J varies along an edge and most edges are admissible.
  void smoothRelief() {
    FloatLayer& z = map_.floatLayer(layers::kElevation);
    for (int iy = 0; iy < z.ny(); ++iy)
      for (int ix = 0; ix < z.nx(); ++ix)
        z(ix, iy) = float(0.3 * std::sin(0.09 * ix) * std::cos(0.07 * iy));
  }

  const EdgeEvaluator& evaluator() {
    model_ = CostModel(terms_, map_, FusionParams{1e9, 0.0});
    model_.updateAll(map_);
    evaluator_.emplace(map_, model_, smallCar());
    return *evaluator_;
  }

  PluginRegistry registry_;
  TerrainMap map_;
  std::vector<CostTermInstance> terms_;
  CostModel model_;
  std::optional<EdgeEvaluator> evaluator_;
};

TEST_F(EdgeEvaluatorTest, OnFlatCostFreeGroundJIsTheLength) {
  terms_.push_back({"slope", 1.0, 1.5, plugin("slope")});
  terms_.push_back({"attitude", 1.0, 0.0, plugin("attitude")});
  const auto& e = evaluator();
  std::mt19937_64 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Primitive p = randomPrimitive(rng, {0.0, 0.0, 0.3 * i});
    const auto r = e.evaluate(p);
    ASSERT_TRUE(r.admissible) << r.reason;
    EXPECT_NEAR(r.cost, p.length(), 1e-12 * p.length());
  }
}

TEST_F(EdgeEvaluatorTest, JIsNeverBelowTheLength) {
  std::mt19937_64 rng(4);
  smoothRelief();
  useEveryTermKind();
  const auto& e = evaluator();
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const auto r = e.evaluate(randomPrimitive(rng, {0.0, 0.0, 0.1 * i}));
    checked += r.admissible;
    if (r.admissible) {
      EXPECT_GE(r.cost, r.length * (1 - 1e-12));
      EXPECT_GT(r.cost, r.length);  // the relief costs something on every edge
    }
  }
  EXPECT_GT(checked, 150);  // the property was checked on many edges, not vacuously
}

// An independent reference for a cell-wise constant field: walk the primitive in small steps
// and bisect each change of cell to 1e-13, then add up the constant pieces.
double denseReference(const EdgeEvaluator& e, const Primitive& p, const FloatLayer& c,
                      double lambda) {
  const GridGeometry& g = e.map().geometry();
  double total = 0.0;
  Pose2 start = p.start;
  for (const auto& seg : p.segments) {
    const double len = std::abs(seg.length), sign = seg.length < 0 ? -1 : 1;
    auto cellAt = [&](double t) {
      return g.cellAtUnchecked(advanceAlongArc(start, seg.curvature, sign * t).position());
    };
    double a = 0.0;
    const double step = 1e-3;
    while (a < len) {
      double b = std::min(len, a + step);
      const CellIndex ca = cellAt(std::nextafter(a, len));
      if (cellAt(b) != ca) {
        double lo = a, hi = b;
        while (hi - lo > 1e-13) (cellAt(0.5 * (lo + hi)) == ca ? lo : hi) = 0.5 * (lo + hi);
        b = hi;
      }
      total += (b - a) * (1.0 + lambda * c[ca]);
      a = b;
    }
    start = advanceAlongArc(start, seg.curvature, seg.length);
  }
  return total;
}

TEST_F(EdgeEvaluatorTest, KinkedRasterFieldMatchesADenseReference) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> h(0.0, 2.0);
  for (float& v : map_.floatLayer(layers::kElevation).data()) v = float(h(rng));
  useFixtureCost(1.3);
  const auto& e = evaluator();
  for (int i = 0; i < 100; ++i) {
    const Primitive p = randomPrimitive(rng, {0.013 * i, -0.007 * i, 0.37 * i});
    const auto r = e.evaluate(p);
    ASSERT_TRUE(r.admissible);
    EXPECT_NEAR(r.cost, denseReference(e, p, map_.floatLayer("c_fix"), 1.3), 1e-6);
  }
}

TEST_F(EdgeEvaluatorTest, PoseTermIntegralConvergesToTheDenseIntegral) {
  auto& h = map_.floatLayer(layers::kElevation);
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 200; ++ix) h(ix, iy) = float(0.16 * std::sin(0.08 * ix) * (0.02 * iy));
  auto attitude = plugin("attitude");
  terms_.push_back({"attitude", 1.0, 0.0, attitude});
  const auto& e = evaluator();
  Primitive p{{-3.0, 2.0, 0.4}, "LS", {{'L', 0.8, 1.2}, {'S', 0.0, 1.5}}};
  double dense = 0.0;  // composite midpoint, 2e5 points
  Pose2 start = p.start;
  for (const auto& seg : p.segments) {
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
      const Pose2 q = advanceAlongArc(start, seg.curvature, seg.length * (i + 0.5) / n);
      dense += std::abs(seg.length) / n * (1.0 + attitude->evaluatePose(map_, q).cost);
    }
    start = advanceAlongArc(start, seg.curvature, seg.length);
  }
  const auto r = e.evaluate(p);
  ASSERT_TRUE(r.admissible) << r.reason;
  EXPECT_GT(dense, p.length() + 1e-3);  // the term is active on this terrain
  EXPECT_NEAR(r.cost, dense, 1e-4 * dense);
}

TEST_F(EdgeEvaluatorTest, ReportsWhyAnEdgeIsInadmissible) {
  auto& occupancy = map_.addFloatLayer(layers::kOccupancy, 0.0f);
  occupancy(110, 100) = 1.0f;  // a post at x = 1.05, y = 0.05
  terms_.push_back({"slope", 1.0, 1.5, plugin("slope")});
  const auto& e = evaluator();
  const auto blocked = e.evaluate({{0.0, 0.05, 0.0}, "S", {{'S', 0.0, 2.0}}});
  EXPECT_FALSE(blocked.admissible);
  EXPECT_EQ(blocked.check, "collision");
  EXPECT_TRUE(std::isinf(blocked.cost));
  EXPECT_NEAR(blocked.at_s, 0.85, 0.1);  // the body's front reaches the post
  const auto beside = e.evaluate({{0.0, 0.6, 0.0}, "S", {{'S', 0.0, 2.0}}});
  EXPECT_TRUE(beside.admissible) << beside.reason;
  const auto off = e.evaluate({{9.0, 0.0, 0.0}, "S", {{'S', 0.0, 2.0}}});
  EXPECT_FALSE(off.admissible);
  EXPECT_EQ(off.check, "map");
}

// An arc whose apex grazes the last row of cells where the body still fits the map: 1e-13 m
// either side is rounding (the soak's re-seed was admitted by the planner and refused by the
// pipeline's re-check of the same motion rebuilt from samples), and gets one answer; a
// micrometre over is over.
TEST_F(EdgeEvaluatorTest, AnArcGrazingACellBoundaryGetsOneAnswerWhateverTheRounding) {
  terms_.push_back({"slope", 1.0, 1.5, plugin("slope")});
  const auto& e = evaluator();
  const auto straight = [&](double y) {
    return e.evaluate({{0.0, y, 0.0}, "S", {{'S', 0.0, 1.0}}});
  };
  double top = NAN;  // the cell boundary above which the footprint leaves the map
  for (int k = 150; k < 200 && std::isnan(top); ++k)
    if (!straight(-10.0 + 0.1 * k + 1e-6).admissible) top = -10.0 + 0.1 * k;
  ASSERT_FALSE(std::isnan(top));
  ASSERT_TRUE(straight(top - 1e-6).admissible);
  ASSERT_EQ(straight(top + 1e-6).check, "map");
  // Right turn (R = 0.5 m) from heading 0.5 rad to -0.5 rad: the apex is 0.5 (1 - cos 0.5)
  // above the start.
  const auto arc = [&](double apex_over) {
    const double y0 = top + apex_over - 0.5 * (1.0 - std::cos(0.5));
    return e.evaluate({{0.0, y0, 0.5}, "R", {{'R', -2.0, 0.5}}});
  };
  for (const double d : {-1e-6, -1e-13, -1e-15, 0.0, 1e-15, 1e-14, 1e-13}) {
    const EdgeEvaluation r = arc(d);
    EXPECT_TRUE(r.admissible) << "apex " << d << " m over: " << r.reason;
    EXPECT_NEAR(r.cost, 0.5, 1e-9) << d;  // flat ground: J is the length, graze or not
  }
  EXPECT_EQ(arc(1e-6).check, "map");
}

// The clearance grows the body the planner checks: an edge whose body passes 5 cm beside a
// post is admissible without it and collides with 10 cm of clearance.
TEST_F(EdgeEvaluatorTest, ClearanceGrowsTheCheckedBody) {
  auto& occupancy = map_.addFloatLayer(layers::kOccupancy, 0.0f);
  occupancy(110, 100) = 1.0f;          // the cell [1.0, 1.1) x [0.0, 0.1)
  const double y = 0.1 + 0.15 + 0.05;  // the body's half width is 0.15 m
  const Primitive beside{{0.0, y, 0.0}, "S", {{'S', 0.0, 2.0}}};
  EXPECT_TRUE(evaluator().evaluate(beside).admissible);
  model_ = CostModel(terms_, map_, FusionParams{1e9, 0.0});
  model_.updateAll(map_);
  const EdgeEvaluator grown(map_, model_, smallCar(), EdgeEvaluatorParams{2, 0.1});
  EXPECT_DOUBLE_EQ(grown.bodyWidth(), 0.5);
  EXPECT_DOUBLE_EQ(grown.bodyLength(), 0.6);
  const EdgeEvaluation e = grown.evaluate(beside);
  EXPECT_FALSE(e.admissible);
  EXPECT_EQ(e.check, "collision") << e.reason;
  EXPECT_TRUE(grown.evaluate({{0.0, y + 0.1, 0.0}, "S", {{'S', 0.0, 2.0}}}).admissible);
}

TEST_F(EdgeEvaluatorTest, LethalTerrainAndSteepGroundAreRejected) {
  auto& h = map_.floatLayer(layers::kElevation);
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 150; ix < 200; ++ix) h(ix, iy) = float(0.7 * (ix - 150) * 0.1);  // 35 deg
  terms_.push_back({"slope", 1.0, 1.5, plugin("slope")});
  terms_.push_back({"attitude", 1.0, 0.0, plugin("attitude")});
  const auto& e = evaluator();
  const auto up = e.evaluate({{4.0, 0.0, 0.0}, "S", {{'S', 0.0, 3.0}}});
  EXPECT_FALSE(up.admissible);
  EXPECT_TRUE(up.check == "lethal" || up.check == "attitude") << up.check;
  ASSERT_TRUE(up.cell.has_value() || up.check == "attitude");
}

// evaluate(p, limit) is evaluate(p) for every edge cheaper than the limit, bit for bit, and an
// over_limit rejection for every edge that costs more, at limits on both sides of J.
// The driven trail's check: lethal terrain and a lethal attitude pass, an obstacle and the
// map's edge do not, and J is the length.
TEST_F(EdgeEvaluatorTest, TheObstaclesOnlyCheckIgnoresTheTerrainAndKeepsObstaclesAndTheEdge) {
  auto& h = map_.floatLayer(layers::kElevation);
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 150; ix < 200; ++ix) h(ix, iy) = float(0.7 * (ix - 150) * 0.1);  // 35 deg
  auto& occupancy = map_.addFloatLayer(layers::kOccupancy, 0.0f);
  occupancy(110, 100) = 1.0f;  // a post at x = 1.05, y = 0.05
  terms_.push_back({"slope", 1.0, 1.5, plugin("slope")});
  terms_.push_back({"attitude", 1.0, 0.0, plugin("attitude")});
  const auto& e = evaluator();
  const Primitive up{{4.0, 3.0, 0.0}, "S", {{'S', 0.0, 3.0}}};
  ASSERT_FALSE(e.evaluate(up).admissible);
  const EdgeEvaluation trail = e.evaluateObstaclesOnly(up);
  EXPECT_TRUE(trail.admissible) << trail.reason;
  EXPECT_DOUBLE_EQ(trail.cost, 3.0);
  const EdgeEvaluation post = e.evaluateObstaclesOnly({{0.0, 0.05, 0.0}, "S", {{'S', 0.0, 2.0}}});
  EXPECT_FALSE(post.admissible);
  EXPECT_EQ(post.check, "collision");
  EXPECT_EQ(e.evaluateObstaclesOnly({{9.0, 3.0, 0.0}, "S", {{'S', 0.0, 2.0}}}).check, "map");
}

TEST_F(EdgeEvaluatorTest, ACostLimitChangesNothingBelowItAndStopsAboveIt) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> f(0.0, 1.0);
  smoothRelief();
  useEveryTermKind();
  const auto& e = evaluator();
  int priced = 0, stopped = 0;
  for (int i = 0; i < 400; ++i) {
    const Primitive p = randomPrimitive(rng, {0.0, 0.0, 0.1 * i});
    const EdgeEvaluation full = e.evaluate(p);
    if (!full.admissible) continue;
    // Above J: the same evaluation.
    const EdgeEvaluation above = e.evaluate(p, full.cost * (1.0 + 1e-9));
    ASSERT_TRUE(above.admissible);
    EXPECT_EQ(above.cost, full.cost);
    EXPECT_FALSE(above.over_limit);
    ++priced;
    // Below J (and below the length too, now and then): stopped, never priced wrongly.
    const double limit = f(rng) < 0.2 ? 0.5 * full.length : full.cost * (1.0 - 1e-6 - 0.3 * f(rng));
    const EdgeEvaluation below = e.evaluate(p, limit);
    ASSERT_FALSE(below.admissible);
    EXPECT_TRUE(below.over_limit);
    EXPECT_EQ(below.check, "cost_limit");
    EXPECT_EQ(below.cost, INFINITY);
    EXPECT_LE(below.at_s, full.length + 1e-12);
    stopped += below.at_s < full.length - 1e-9;  // it stopped before the end: the point of it
  }
  EXPECT_GT(priced, 150);
  EXPECT_GT(stopped, priced / 4);
}

// An edge that is not admissible is not made admissible by a limit.
TEST_F(EdgeEvaluatorTest, ACostLimitNeverAdmitsAnInadmissibleEdge) {
  map_.addFloatLayer(layers::kOccupancy, 0.0f);
  terms_.push_back({"slope", 1.0, 1.5, plugin("slope")});
  const auto& e = evaluator();
  const Primitive off{{9.5, 0.0, 0.0}, "S", {{'S', 0.0, 2.0}}, 0.0};  // leaves the map
  EXPECT_FALSE(e.evaluate(off).admissible);
  EXPECT_FALSE(e.evaluate(off, 1e9).admissible);
  EXPECT_FALSE(e.evaluate(off, 1e9).over_limit);
}

TEST(GaussLegendre, ExactOnPolynomialsOfDegree2mMinus1) {
  for (int m = 1; m <= 8; ++m) {
    const auto [x, w] = gaussLegendre(m);
    for (int k = 0; k <= 2 * m - 1; ++k) {
      double q = 0.0;
      for (int i = 0; i < m; ++i) q += w[i] * std::pow(x[i], k);
      EXPECT_NEAR(q, k % 2 ? 0.0 : 2.0 / (k + 1), 1e-13) << "m=" << m << " k=" << k;
    }
    // ... and not beyond: x^(2m) is integrated with an error.
    double q = 0.0;
    for (int i = 0; i < m; ++i) q += w[i] * std::pow(x[i], 2 * m);
    EXPECT_GT(std::abs(q - 2.0 / (2 * m + 1)), 1e-6);
  }
}

}  // namespace
}  // namespace tp
