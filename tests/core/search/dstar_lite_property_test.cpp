#include <gtest/gtest.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <random>

#include "tp/search/dstar_lite.hpp"

namespace tp::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A random directed graph with integer positions, integer edge costs >= the Chebyshev distance
// (so the integer Chebyshev heuristic is consistent and every key, g and rhs is an exact integer
// in a double: the checks below compare with ==). With `lazy`, the walks hand the engine edges
// priced on demand, with the Chebyshev distance as their lower bound, and count the pricings.
struct RandomGraph {
  struct Edge {
    std::uint32_t from, to;
    double cost;
  };
  class PricedOnDemand {
   public:
    PricedOnDemand(double lower, double cost, std::size_t& priced)
        : lower_(lower), cost_(cost), priced_(&priced) {}
    double lowerBound() const { return lower_; }
    double value() const { return ++*priced_, cost_; }

   private:
    double lower_, cost_;
    std::size_t* priced_;
  };
  std::vector<std::array<int, 2>> pos;
  std::vector<Edge> edges;
  std::vector<std::vector<std::size_t>> out, in;  // edge indices
  bool lazy = false;
  std::size_t reads = 0, priced = 0;  // edges handed to the engine, and of those priced (lazy)

  std::size_t vertexCount() const { return pos.size(); }
  template <class F>
  void forEachSuccessor(std::uint32_t u, F&& f) {
    for (std::size_t e : out[u]) hand(edges[e].to, edges[e], f);
  }
  template <class F>
  void forEachPredecessor(std::uint32_t v, F&& f) {
    for (std::size_t e : in[v]) hand(edges[e].from, edges[e], f);
  }
  template <class F>
  void hand(std::uint32_t other, const Edge& e, F& f) {
    ++reads;
    if (lazy)
      f(other, PricedOnDemand(chebyshev(e.from, e.to), e.cost, priced));
    else
      f(other, e.cost);
  }
  // The exact costs of the edges leaving u, for the checks (not counted).
  template <class F>
  void forEachOutEdge(std::uint32_t u, F&& f) const {
    for (std::size_t e : out[u]) f(edges[e].to, edges[e].cost);
  }
  double heuristic(std::uint32_t a, std::uint32_t b) const { return chebyshev(a, b); }
  double chebyshev(std::uint32_t a, std::uint32_t b) const {
    return std::max(std::abs(pos[a][0] - pos[b][0]), std::abs(pos[a][1] - pos[b][1]));
  }
};

RandomGraph makeGraph(std::mt19937& rng) {
  RandomGraph g;
  const int n = std::uniform_int_distribution<int>(2, 30)(rng);
  std::uniform_int_distribution<int> coord(0, 9), extra(0, 4), degree(0, 4), vertex(0, n - 1);
  for (int i = 0; i < n; ++i) g.pos.push_back({coord(rng), coord(rng)});
  g.out.resize(n), g.in.resize(n);
  for (int u = 0; u < n; ++u)
    for (int k = degree(rng); k > 0; --k) {
      const int v = vertex(rng);
      if (v == u) continue;  // no self-loops
      g.out[u].push_back(g.edges.size());
      g.in[v].push_back(g.edges.size());
      g.edges.push_back({std::uint32_t(u), std::uint32_t(v), g.chebyshev(u, v) + extra(rng)});
    }
  return g;
}

// The oracle: Boost.Graph Dijkstra from the start over the explicit graph plus a sink reached
// from every goal by its terminal cost; goals absorb (no edges leave them).
double oracleCost(const RandomGraph& g, std::uint32_t start, const std::vector<double>& terminal) {
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                  boost::property<boost::edge_weight_t, double>>;
  const std::size_t n = g.vertexCount();
  G bg(n + 1);
  for (const auto& e : g.edges)
    if (e.cost < kInf && !(terminal[e.from] < kInf)) boost::add_edge(e.from, e.to, e.cost, bg);
  for (std::size_t v = 0; v < n; ++v)
    if (terminal[v] < kInf) boost::add_edge(v, n, terminal[v], bg);
  std::vector<double> dist(n + 1);
  boost::dijkstra_shortest_paths(bg, start, boost::distance_map(dist.data()).distance_inf(kInf));
  return dist[n];
}

using Engine = DStarLite<RandomGraph>;

// The invariants of D* Lite after ComputeShortestPath (Koenig & Likhachev 2002).
void checkInvariants(Engine& d, RandomGraph& g, const std::vector<double>& terminal,
                     const std::string& where) {
  std::size_t inconsistent = 0;
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
    double expect = terminal[v];
    if (!(terminal[v] < kInf)) {
      expect = kInf;
      g.forEachOutEdge(v,
                       [&](std::uint32_t s, double c) { expect = std::min(expect, c + d.g(s)); });
    }
    ASSERT_EQ(d.rhs(v), expect) << where << ": rhs of vertex " << v;
    const bool bad = d.g(v) != d.rhs(v);
    inconsistent += bad;
    ASSERT_EQ(d.inQueue(v), bad) << where << ": queue membership of vertex " << v;
    if (bad) {
      const DStarKey stored = d.storedKey(v), now = d.calculateKey(v);
      ASSERT_TRUE(stored <= now) << where << ": stored key [" << stored.k1 << ", " << stored.k2
                                 << "] above the recomputed [" << now.k1 << ", " << now.k2
                                 << "] for vertex " << v;
    }
  }
  ASSERT_EQ(d.queueSize(), inconsistent) << where;
}

// The path read off by cheapest successors must be a real path of the reported cost.
void checkPath(Engine& d, RandomGraph& g, const std::vector<double>& terminal, double cost,
               const std::string& where) {
  const std::vector<std::uint32_t> path = d.extractPath();
  if (!(cost < kInf)) {
    ASSERT_TRUE(path.empty()) << where;
    return;
  }
  ASSERT_FALSE(path.empty()) << where;
  ASSERT_EQ(path.front(), d.start());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    double best = kInf;
    g.forEachOutEdge(path[i], [&](std::uint32_t s, double c) {
      if (s == path[i + 1]) best = std::min(best, c);
    });
    ASSERT_LT(best, kInf) << where << ": step " << i << " is not an edge";
    ASSERT_FALSE(terminal[path[i]] < kInf) << where << ": the path runs through a goal";
    sum += best;
  }
  ASSERT_LT(terminal[path.back()], kInf) << where << ": the path does not end on a goal";
  EXPECT_EQ(sum + terminal[path.back()], cost) << where;
}

// One random change: an edge cost goes up, down, to +inf (a new obstacle) or back from it, or a
// goal's terminal cost changes; the graph is updated first, then the engine is told.
void randomChange(std::mt19937& rng, RandomGraph& g, Engine& d, std::vector<double>& terminal) {
  const int kind = std::uniform_int_distribution<int>(0, 5)(rng);
  if (kind == 5 || g.edges.empty()) {
    const auto v = std::uniform_int_distribution<std::uint32_t>(0, g.vertexCount() - 1)(rng);
    const int t = std::uniform_int_distribution<int>(-3, 20)(rng);
    terminal[v] = t < 0 ? kInf : double(t);
    d.setTerminal(v, terminal[v]);
    return;
  }
  auto& e = g.edges[std::uniform_int_distribution<std::size_t>(0, g.edges.size() - 1)(rng)];
  const double base = g.chebyshev(e.from, e.to), old = e.cost;
  if (kind == 0) e.cost = (old < kInf ? old : base) + std::uniform_int_distribution<int>(1, 6)(rng);
  if (kind == 1) e.cost = base + std::uniform_int_distribution<int>(0, 2)(rng);
  if (kind == 2 || kind == 3) e.cost = kInf;
  if (kind == 4) e.cost = base + std::uniform_int_distribution<int>(0, 4)(rng);
  d.edgeCostChanged(e.from, e.to, old, e.cost);
}

struct TrialCounts {
  int checked = 0, reachable = 0;
  std::size_t reads = 0, priced = 0;
};

// 1500 random graphs, each through 6 batches of changes and start moves, every batch checked
// against the oracle and the invariants.
TrialCounts runRandomTrials(bool lazy) {
  std::mt19937 rng(20020);
  TrialCounts counts;
  for (int trial = 0; trial < 1500; ++trial) {
    RandomGraph g = makeGraph(rng);
    g.lazy = lazy;
    const std::size_t n = g.vertexCount();
    std::uniform_int_distribution<std::uint32_t> vertex(0, n - 1);
    std::vector<double> terminal(n, kInf);
    Engine d(g);
    d.reset(vertex(rng));
    for (int k = std::uniform_int_distribution<int>(1, 3)(rng); k > 0; --k) {
      const auto v = vertex(rng);
      terminal[v] = std::uniform_int_distribution<int>(0, 10)(rng);
      d.setTerminal(v, terminal[v]);
    }
    for (int batch = 0; batch < 6; ++batch) {
      const std::string where =
          "trial " + std::to_string(trial) + " batch " + std::to_string(batch);
      d.computeShortestPath();
      const double expect = oracleCost(g, d.start(), terminal);
      EXPECT_EQ(d.startCost(), expect) << where;
      checkInvariants(d, g, terminal, where);
      checkPath(d, g, terminal, expect, where);
      if (::testing::Test::HasFailure()) return counts;
      ++counts.checked;
      counts.reachable += expect < kInf;
      // Move the start: along the cheapest edge (as a vehicle would) or anywhere.
      const auto path = d.extractPath();
      if (path.size() > 1 && rng() % 2)
        d.moveStart(path[1]);
      else
        d.moveStart(vertex(rng));
      for (int c = std::uniform_int_distribution<int>(1, 4)(rng); c > 0; --c)
        randomChange(rng, g, d, terminal);
    }
    counts.reads += g.reads, counts.priced += g.priced;
  }
  return counts;
}

TEST(DStarLiteProperty, MatchesDijkstraAfterRandomChangesAndStartMoves) {
  const TrialCounts n = runRandomTrials(false);
  // The generator must produce both reachable and unreachable cases, or the test proves little.
  EXPECT_GT(n.reachable, n.checked / 4);
  EXPECT_LT(n.reachable, n.checked);
}

// The same trials with edges priced on demand: the same answers and invariants (an unpriced edge
// never holds an rhs), and the lower bounds spare a good share of the pricings.
TEST(DStarLiteProperty, EdgesPricedOnDemandGiveTheSameAnswersWithFewerPricings) {
  const TrialCounts eager = runRandomTrials(false), lazy = runRandomTrials(true);
  EXPECT_EQ(lazy.checked, eager.checked);
  EXPECT_EQ(lazy.reads, eager.reads);  // the same search, step for step
  EXPECT_LT(lazy.priced, 3 * eager.reads / 4);
  EXPECT_GT(lazy.priced, 0u);
}

// The stored-key check is what catches a wrong k_m: an engine that forgot k_m would store keys
// above their recomputed value after a start move. Here the invariant is seen to bite on a
// hand-made case: the start moves away from a queued vertex, so its key may only grow.
TEST(DStarLiteProperty, KeysStayLowerBoundsAcrossStartMoves) {
  RandomGraph g;
  g.pos = {{0, 0}, {5, 0}, {9, 0}, {9, 9}};
  g.out.resize(4), g.in.resize(4);
  auto add = [&](std::uint32_t u, std::uint32_t v, double c) {
    g.out[u].push_back(g.edges.size()), g.in[v].push_back(g.edges.size());
    g.edges.push_back({u, v, c});
  };
  add(0, 1, 5), add(1, 2, 4), add(0, 3, 20), add(3, 2, 9);
  Engine d(g);
  d.reset(0);
  d.setTerminal(2, 0.0);
  d.computeShortestPath();
  EXPECT_EQ(d.startCost(), 9.0);
  d.moveStart(1);
  EXPECT_EQ(d.keyModifier(), 5.0);
  g.edges[1].cost = kInf;
  d.edgeCostChanged(1, 2, 4, kInf);
  d.computeShortestPath();
  EXPECT_EQ(d.startCost(), kInf);  // from 1 there is no other way
  for (std::uint32_t v = 0; v < 4; ++v)
    if (d.inQueue(v)) {
      EXPECT_TRUE(d.storedKey(v) <= d.calculateKey(v));
    }
}

}  // namespace
}  // namespace tp::search
