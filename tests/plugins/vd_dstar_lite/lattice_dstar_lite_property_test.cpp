#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "lattice_dstar_lite.hpp"
#include "tp/motion/lattice_generator.hpp"
#include "tp/search/lattice_oracle.hpp"

namespace tp::dstar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Integer edge costs on a real state lattice: ceil(10 length) (decimetres, so >= the heuristic
// 10 x Euclidean) plus the weight of the lattice position the edge ends on; a weight of +inf is
// an obstacle. Every g and rhs is then an exact integer and the optimised D* Lite's
// rhs == c_old + g test cannot be fooled by rounding.
struct IntegerCosts {
  std::map<std::pair<int, int>, double> weight;  // absent = 0

  double operator()(const LatticeState& s, const LatticePrimitive& p) const {
    auto it = weight.find({s.ix + p.dx, s.iy + p.dy});
    const double w = it == weight.end() ? 0.0 : it->second;
    return std::ceil(10.0 * p.length() - 1e-9) + w;
  }
};

bool keyAtMost(const search::DStarKey& a, const search::DStarKey& b) {
  const double tol = 1e-9 * (1.0 + std::abs(b.k1));
  if (a.k1 < b.k1 - tol) return true;
  if (a.k1 > b.k1 + tol) return false;
  return a.k2 <= b.k2;
}

void checkInvariants(LatticeDStarLite& d, const IntegerCosts& cost, const std::string& where) {
  auto& g = d.graph();
  auto& e = d.engine();
  std::size_t inconsistent = 0;
  const std::size_t n = g.vertexCount();
  for (std::uint32_t v = 0; v < n; ++v) {
    double expect = e.isGoal(v) ? e.terminal(v) : kInf;
    if (!e.isGoal(v))
      for (const LatticeTransition& t : g.lattice().successors(g.state(v)))
        if (auto s = g.find(t.state))
          expect = std::min(expect, cost(g.state(v), *t.primitive) + e.g(*s));
    ASSERT_EQ(e.rhs(v), expect) << where << ": rhs";
    const bool bad = e.g(v) != e.rhs(v);
    inconsistent += bad;
    ASSERT_EQ(e.inQueue(v), bad) << where << ": queue membership";
    if (bad) {
      ASSERT_TRUE(keyAtMost(e.storedKey(v), e.calculateKey(v))) << where << ": key";
    }
    // A vertex with a finite g has told every predecessor in the window: they all exist.
    if (e.g(v) < kInf) {
      for (const LatticeTransition& t : g.lattice().predecessors(g.state(v))) {
        if (g.contains(t.state)) {
          ASSERT_TRUE(g.find(t.state).has_value()) << where;
        }
      }
    }
  }
  ASSERT_EQ(e.queueSize(), inconsistent) << where;
}

void checkRoute(LatticeDStarLite& d, const IntegerCosts& cost,
                const std::map<std::tuple<int, int, int>, double>& goals, double expect,
                const std::string& where) {
  const LatticeRoute r = d.route();
  if (!(expect < kInf)) {
    ASSERT_TRUE(r.states.empty()) << where;
    return;
  }
  ASSERT_FALSE(r.states.empty()) << where;
  double sum = 0.0;
  for (std::size_t i = 0; i < r.primitives.size(); ++i) {
    const LatticePrimitive& p = *r.primitives[i];
    const LatticeState& a = r.states[i];
    ASSERT_EQ(p.start_heading, a.heading) << where;
    ASSERT_EQ((LatticeState{a.ix + p.dx, a.iy + p.dy, p.end_heading}), r.states[i + 1]) << where;
    sum += cost(a, p);
  }
  const LatticeState& last = r.states.back();
  auto it = goals.find({last.ix, last.iy, last.heading});
  ASSERT_NE(it, goals.end()) << where << ": the route does not end on a goal";
  EXPECT_EQ(sum + it->second, expect) << where;
}

// Every edge whose cost depends on position (ix, iy): those that end there.
std::vector<std::pair<LatticeState, const LatticePrimitive*>> edgesInto(const StateLattice& l,
                                                                        int ix, int iy) {
  std::vector<std::pair<LatticeState, const LatticePrimitive*>> out;
  for (int h = 0; h < l.headings().size(); ++h)
    for (const LatticeTransition& t : l.predecessors({ix, iy, h}))
      out.push_back({t.state, t.primitive});
  return out;
}

TEST(LatticeDStarLiteProperty, MatchesTheOracleOnRandomLatticesAfterChangesAndMoves) {
  std::mt19937 rng(2002);
  int checked = 0, reachable = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const bool reverse = trial % 3 == 0;
    const int bins = trial % 2 ? 8 : 16;
    const StateLattice lattice =
        generateLattice({1.0, bins, 1 + trial % 2}, trial % 4 == 0 ? 1.0 : 2.0, reverse);
    const double radius = std::uniform_real_distribution<double>(2.0, 4.5)(rng);
    const SearchWindow window{0.0, 0.0, radius};
    const int reach = int(radius);
    std::uniform_int_distribution<int> coord(-reach, reach), heading(0, bins - 1);
    auto randomState = [&] {
      for (;;) {
        LatticeState s{coord(rng), coord(rng), heading(rng)};
        if (window.contains(s.ix, s.iy)) return s;
      }
    };
    IntegerCosts cost;
    for (int k = 0; k < 6; ++k) cost.weight[{coord(rng), coord(rng)}] = rng() % 3 ? kInf : 7.0;
    LatticeDStarLite d(lattice, std::cref(cost), window, randomState(), 10.0);
    std::map<std::tuple<int, int, int>, double> goals;
    auto setGoal = [&](const LatticeState& s, double t) {
      if (t < kInf)
        goals[{s.ix, s.iy, s.heading}] = t;
      else
        goals.erase({s.ix, s.iy, s.heading});
      ASSERT_TRUE(d.setGoal(s, t));
    };
    for (int k = 0; k < 3; ++k) setGoal(randomState(), double(rng() % 30));
    for (int batch = 0; batch < 5; ++batch) {
      const std::string where =
          "trial " + std::to_string(trial) + " batch " + std::to_string(batch);
      d.compute();
      std::vector<search::LatticeGoal> oracle_goals;
      for (const auto& [s, t] : goals)
        oracle_goals.push_back({{std::get<0>(s), std::get<1>(s), std::get<2>(s)}, t});
      const LatticeState start = d.graph().state(d.engine().start());
      const auto oracle = search::latticeDijkstra(
          lattice, std::cref(cost), start, oracle_goals,
          [&](const LatticeState& s) { return window.contains(s.ix, s.iy); });
      ASSERT_EQ(d.cost(), oracle.cost) << where;
      checkInvariants(d, cost, where);
      checkRoute(d, cost, goals, oracle.cost, where);
      ++checked;
      reachable += oracle.found();
      // Move: one step along the route (a vehicle) or anywhere in the window.
      const LatticeRoute r = d.route();
      ASSERT_TRUE(d.moveStart(r.states.size() > 1 && rng() % 2 ? r.states[1] : randomState()));
      // Changes: new obstacles, cleared ones, cost rises and falls, goals moving.
      for (int c = 0; c < 3; ++c) {
        const int ix = coord(rng), iy = coord(rng);
        const int kind = rng() % 5;
        if (kind == 4) {
          setGoal(randomState(), rng() % 4 ? double(rng() % 30) : kInf);
          continue;
        }
        double& w = cost.weight[{ix, iy}];
        w = kind == 0 ? kInf : kind == 1 ? 0.0 : kind == 2 ? w + 5.0 : std::max(0.0, w - 3.0);
        if (std::isnan(w)) w = kInf;
        d.onEdgesChanged(edgesInto(lattice, ix, iy));
      }
    }
  }
  EXPECT_GT(reachable, checked / 4);
  EXPECT_LT(reachable, checked);
}

}  // namespace
}  // namespace tp::dstar
