#pragma once

#include <boost/heap/d_ary_heap.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace tp::search {

// The priority of a vertex in D* Lite: [min(g, rhs) + h(s_start, s) + k_m ; min(g, rhs)],
// compared lexicographically.
struct DStarKey {
  double k1 = std::numeric_limits<double>::infinity();
  double k2 = std::numeric_limits<double>::infinity();

  friend bool operator<(const DStarKey& a, const DStarKey& b) {
    return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2);
  }
  friend bool operator<=(const DStarKey& a, const DStarKey& b) { return !(b < a); }
};

// An edge cost the graph hands over: a double, or an object priced on demand.
inline double edgeLowerBound(double c) { return c; }
inline double edgeCost(double c) { return c; }
template <class Edge>
double edgeLowerBound(const Edge& e) {
  return e.lowerBound();
}
template <class Edge>
double edgeCost(const Edge& e) {
  return e.value();
}

// The optimised D* Lite of Koenig & Likhachev (2002, Fig. 4) with the k_m key modifier for a
// moving start, generic over the graph. The search runs backwards from a set of goal vertices,
// each with a terminal cost (rhs(goal) = terminal: a goal absorbs, the search never continues
// through it), towards the start; rhs(start) is then the cost of the cheapest start-to-goal
// path plus that goal's terminal cost.
//
// Graph requirements (vertices are dense ids 0 .. vertexCount() - 1, which may grow while the
// search runs; edge costs may be +inf):
//   std::size_t vertexCount() const;
//   template <class F> void forEachSuccessor(Vertex u, F&& f);    // f(Vertex v, Cost c(u, v))
//   template <class F> void forEachPredecessor(Vertex v, F&& f);  // f(Vertex u, Cost c(u, v))
//   double heuristic(Vertex a, Vertex b) const;  // consistent lower bound of the a-b distance
// Cost is a double, or an edge priced on demand (edgeCost above): a graph whose edge costs
// are expensive (J(e) on the lattice) passes `lowerBound()` (<= the cost, map-independent) and
// `value()` (prices the edge), and the search prices only the edges whose lower bound does not
// already show they cannot lower an rhs. Unpriced edges keep lowerBound + g(v) >= rhs(u) for
// every non-goal u (each change of g(v) or rise of rhs(u) walks the edge again), so an edge
// never priced needs no update when its cost changes.
// The iteration functions must be re-entrant: an rhs recomputation walks successors from inside a
// predecessor walk. A graph with self-loops is not supported.
//
// When an edge cost changes, the graph stores the new cost and then calls edgeCostChanged() with
// the old one, which is what the optimised variant's `rhs(u) == c_old + g(v)` test needs: the
// comparison is exact because rhs(u) was computed from the very same doubles.
template <class Graph>
class DStarLite {
 public:
  using Vertex = std::uint32_t;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  explicit DStarLite(Graph& graph) : graph_(&graph) {}
  DStarLite(const DStarLite&) = delete;
  DStarLite& operator=(const DStarLite&) = delete;

  // Forgets every value and starts over at `start` (Initialize() of the paper, no goals yet).
  void reset(Vertex start) {
    queue_.clear();
    nodes_.clear();
    k_m_ = 0.0;
    start_ = last_ = start;
    ensure(start);
  }

  // Makes v a goal with rhs(v) = terminal, or (terminal = +inf) an ordinary vertex again.
  void setTerminal(Vertex v, double terminal) {
    ensure(v);
    Node& n = nodes_[v];
    n.terminal = terminal;
    n.goal = terminal < kInf;
    nodes_[v].rhs = n.goal ? terminal : recomputeRhs(v);
    updateVertex(v);
  }

  // The start moved: keys already queued stay lower bounds once k_m grows by h(last, new).
  void moveStart(Vertex s) {
    ensure(s);
    if (s == start_) return;
    k_m_ += graph_->heuristic(last_, s);
    last_ = start_ = s;
  }

  // Call after the graph changed c(u, v) from c_old to c_new (Fig. 4, lines 29-36).
  void edgeCostChanged(Vertex u, Vertex v, double c_old, double c_new) {
    ensure(u);
    ensure(v);
    if (c_old == c_new || nodes_[u].goal) return;
    if (c_old > c_new)
      nodes_[u].rhs = std::min(nodes_[u].rhs, c_new + nodes_[v].g);
    else if (nodes_[u].rhs == c_old + nodes_[v].g)
      nodes_[u].rhs = recomputeRhs(u);
    updateVertex(u);
  }

  // ComputeShortestPath() with the optimised termination test. `stop()` is polled every 64
  // expansions (a budget); returns false when it stopped the search before it converged.
  template <class Stop>
  bool computeShortestPath(Stop&& stop) {
    while (!queue_.empty()) {
      const Entry top = queue_.top();
      const DStarKey k_start = calculateKey(start_);
      if (!atMost(top.key, k_start) && !(nodes_[start_].rhs > nodes_[start_].g)) break;
      if ((expansions_ & 63) == 0 && stop()) return false;
      const Vertex u = top.vertex;
      const DStarKey k_new = calculateKey(u);
      if (top.key < k_new) {
        queue_.update(nodes_[u].handle, Entry{k_new, u});
      } else if (nodes_[u].g > nodes_[u].rhs) {
        expandOverconsistent(u);
      } else {
        expandUnderconsistent(u);
      }
    }
    return true;
  }
  bool computeShortestPath() {
    return computeShortestPath([] { return false; });
  }

  // The path read off by cheapest successors (c + g) from the start to the goal it reaches; empty
  // when rhs(start) is +inf. Ties go to the first successor the graph lists.
  std::vector<Vertex> extractPath() {
    std::vector<Vertex> path{start_};
    if (!(nodes_[start_].rhs < kInf)) return {};
    const std::size_t limit = graph_->vertexCount() + 1;
    while (!nodes_[path.back()].goal) {
      Vertex best = path.back();
      double best_cost = kInf;
      graph_->forEachSuccessor(path.back(), [&](Vertex v, const auto& c) {
        ensure(v);
        const double gv = nodes_[v].g;
        if (!(edgeLowerBound(c) + gv < best_cost)) return;
        if (const double cv = edgeCost(c); cv + gv < best_cost) best_cost = cv + gv, best = v;
      });
      if (best_cost == kInf || path.size() > limit) return {};
      path.push_back(best);
    }
    return path;
  }

  // State, for callers and for the invariant checks of the tests.
  Vertex start() const { return start_; }
  double startCost() const { return rhs(start_); }
  double g(Vertex v) const { return v < nodes_.size() ? nodes_[v].g : kInf; }
  double rhs(Vertex v) const { return v < nodes_.size() ? nodes_[v].rhs : kInf; }
  double terminal(Vertex v) const { return v < nodes_.size() ? nodes_[v].terminal : kInf; }
  bool isGoal(Vertex v) const { return v < nodes_.size() && nodes_[v].goal; }
  bool inQueue(Vertex v) const { return v < nodes_.size() && nodes_[v].queued; }
  DStarKey storedKey(Vertex v) const { return (*nodes_[v].handle).key; }
  DStarKey calculateKey(Vertex v) const {
    const double m = std::min(g(v), rhs(v));
    return {m + graph_->heuristic(start_, v) + k_m_, m};
  }
  std::size_t queueSize() const { return queue_.size(); }
  std::size_t knownVertices() const { return nodes_.size(); }
  double keyModifier() const { return k_m_; }
  std::uint64_t expansions() const { return expansions_; }  // cumulative
  // min over successors of c + g, or the terminal cost for a goal: what rhs(v) must equal.
  double recomputeRhs(Vertex v) {
    if (isGoal(v)) return nodes_[v].terminal;
    double best = kInf;
    graph_->forEachSuccessor(v, [&](Vertex s, const auto& c) {
      ensure(s);
      const double gs = nodes_[s].g;
      if (edgeLowerBound(c) + gs < best) best = std::min(best, edgeCost(c) + gs);
    });
    return best;
  }

 private:
  struct Entry {
    DStarKey key;
    Vertex vertex;
  };
  // Boost heaps are max-heaps: the entry with the larger key has the lower priority.
  struct Lower {
    bool operator()(const Entry& a, const Entry& b) const {
      return b.key < a.key || (!(a.key < b.key) && a.vertex > b.vertex);
    }
  };
  using Queue = boost::heap::d_ary_heap<Entry, boost::heap::arity<4>, boost::heap::mutable_<true>,
                                        boost::heap::compare<Lower>>;
  struct Node {
    double g = kInf;
    double rhs = kInf;
    double terminal = kInf;
    typename Queue::handle_type handle{};
    bool queued = false;
    bool goal = false;
  };

  // The loop's `TopKey() < CalculateKey(s_start)`, made safe against rounding. With a
  // real-valued heuristic, first key components that are equal mathematically (a straight edge on
  // flat ground has J = length = h, so a whole line of vertices ties with the start) come out a
  // few ulps apart, and the second component then no longer decides: the heap may put a tied
  // vertex with a large k2 on top of one with a small k2 that must still be processed. So the
  // search goes on through every vertex whose k1 is within 1e-10 (relative) of the start's,
  // whatever its k2. Processing more vertices is always allowed in D* Lite; only stopping early
  // is not.
  static bool atMost(const DStarKey& a, const DStarKey& b) {
    return a.k1 <= b.k1 + 1e-10 * (1.0 + std::abs(b.k1));
  }

  void ensure(Vertex v) {
    if (v >= nodes_.size()) nodes_.resize(std::max<std::size_t>(v + 1, graph_->vertexCount()));
  }

  // UpdateVertex() of Fig. 4: queued exactly when inconsistent, with its current key.
  void updateVertex(Vertex v) {
    Node& n = nodes_[v];
    const bool consistent = n.g == n.rhs;
    if (!consistent && n.queued) {
      queue_.update(n.handle, Entry{calculateKey(v), v});
    } else if (!consistent) {
      n.handle = queue_.push(Entry{calculateKey(v), v});
      n.queued = true;
    } else if (n.queued) {
      queue_.erase(n.handle);
      n.queued = false;
    }
  }

  void expandOverconsistent(Vertex u) {
    ++expansions_;
    nodes_[u].g = nodes_[u].rhs;
    queue_.erase(nodes_[u].handle);
    nodes_[u].queued = false;
    const double gu = nodes_[u].g;
    graph_->forEachPredecessor(u, [&](Vertex s, const auto& c) {
      ensure(s);
      if (!nodes_[s].goal && edgeLowerBound(c) + gu < nodes_[s].rhs)
        nodes_[s].rhs = std::min(nodes_[s].rhs, edgeCost(c) + gu);
      updateVertex(s);
    });
  }

  void expandUnderconsistent(Vertex u) {
    ++expansions_;
    const double g_old = nodes_[u].g;
    nodes_[u].g = kInf;
    graph_->forEachPredecessor(u, [&](Vertex s, const auto& c) {
      ensure(s);
      // c + g_old >= lowerBound + g_old (rounding is monotone): rhs(s) came from this edge only
      // if the bound does not exceed it.
      if (!nodes_[s].goal && edgeLowerBound(c) + g_old <= nodes_[s].rhs &&
          nodes_[s].rhs == edgeCost(c) + g_old)
        nodes_[s].rhs = recomputeRhs(s);
      updateVertex(s);
    });
    // u itself: without self-loops rhs(u) does not depend on g(u); it is inconsistent now.
    updateVertex(u);
  }

  Graph* graph_;
  std::vector<Node> nodes_;
  Queue queue_;
  double k_m_ = 0.0;
  Vertex start_ = 0, last_ = 0;
  std::uint64_t expansions_ = 0;
};

}  // namespace tp::search
