#include "lattice_search_graph.hpp"

#include <algorithm>
#include <cmath>

namespace tp::dstar {

LatticeSearchGraph::LatticeSearchGraph(const StateLattice& lattice, search::LatticeEdgeCost cost,
                                       SearchWindow window, double heuristic_scale)
    : lattice_(&lattice),
      prims_(lattice.primitives().data()),
      cost_fn_(std::move(cost)),
      window_(window),
      heuristic_per_cell_(heuristic_scale * lattice.resolution()) {
  const int headings = lattice.headings().size();
  out_slot_.assign(lattice.primitives().size(), -1);
  // J >= heuristic_scale x length; shrunk by 1e-9 so that the sum of the evaluator's rounded
  // sub-interval lengths still exceeds it.
  for (const LatticePrimitive& p : lattice.primitives())
    lower_.push_back((1.0 - 1e-9) * heuristic_scale * p.length());
  for (int h = 0; h < headings; ++h) {
    const auto& out = lattice.departing(h);
    const auto& in = lattice.arriving(h);
    max_out_ = std::max(max_out_, int(out.size()));
    max_in_ = std::max(max_in_, int(in.size()));
    for (int k = 0; k < int(out.size()); ++k) out_slot_[index(*out[k])] = k;
  }
  // The window's bounding square of lattice positions.
  const double r = lattice.resolution();
  const int ix0 = int(std::floor((window.x - window.radius) / r)),
            iy0 = int(std::floor((window.y - window.radius) / r));
  const int ix1 = int(std::ceil((window.x + window.radius) / r)),
            iy1 = int(std::ceil((window.y + window.radius) / r));
  ids_ = LatticeStateIndex(ix0, iy0, ix1 - ix0 + 1, iy1 - iy0 + 1, headings);
}

bool LatticeSearchGraph::contains(const LatticeState& s) const {
  const double r = lattice_->resolution();
  return s.heading >= 0 && s.heading < lattice_->headings().size() &&
         window_.contains(s.ix * r, s.iy * r);
}

std::optional<LatticeSearchGraph::Vertex> LatticeSearchGraph::find(const LatticeState& s) const {
  const Vertex v = ids_.find(s);
  if (v == LatticeStateIndex::kNone) return std::nullopt;
  return v;
}

std::optional<LatticeSearchGraph::Vertex> LatticeSearchGraph::vertex(const LatticeState& s) {
  if (!contains(s)) return std::nullopt;
  Vertex& id = ids_.slot(s);
  if (id == LatticeStateIndex::kNone) {
    id = Vertex(states_.size());
    states_.push_back(s);
    cost_.resize(cost_.size() + max_out_, std::numeric_limits<double>::quiet_NaN());
    stale_.resize(stale_.size() + max_out_, 0);
    succ_.resize(succ_.size() + max_out_, kUnknown);
    pred_.resize(pred_.size() + max_in_, kUnknown);
  }
  return id;
}

LatticeSearchGraph::Vertex LatticeSearchGraph::successorId(Vertex u, int slot) {
  const std::size_t at = std::size_t(u) * max_out_ + slot;
  if (succ_[at] != kUnknown) return succ_[at];
  const LatticeState s = states_[u];
  const LatticePrimitive& p = *lattice_->departing(s.heading)[slot];
  const auto v = vertex({s.ix + p.dx, s.iy + p.dy, p.end_heading});
  succ_[at] = v ? *v : kOutside;  // vertex() may have grown the arrays: index afresh
  return succ_[at];
}

LatticeSearchGraph::Vertex LatticeSearchGraph::predecessorId(Vertex v, int slot) {
  const std::size_t at = std::size_t(v) * max_in_ + slot;
  if (pred_[at] != kUnknown) return pred_[at];
  const LatticeState s = states_[v];
  const LatticePrimitive& p = *lattice_->arriving(s.heading)[slot];
  const auto u = vertex({s.ix - p.dx, s.iy - p.dy, p.start_heading});
  pred_[at] = u ? *u : kOutside;
  return pred_[at];
}

double LatticeSearchGraph::edgeCost(std::size_t at) {
  return std::isnan(cost_[at]) ? reprice(at) : cost_[at];
}

double LatticeSearchGraph::reprice(std::size_t at) {
  const Vertex u = Vertex(at / std::size_t(max_out_));
  const int slot = int(at % std::size_t(max_out_));
  const double c = cost_fn_(states_[u], *lattice_->departing(states_[u].heading)[slot]);
  ++evaluations_;
  cost_[at] = std::isnan(c) ? kInf : c;
  stale_[at] = 0;
  return cost_[at];
}

void LatticeSearchGraph::markStale(std::size_t at) {
  cost_[at] = std::numeric_limits<double>::quiet_NaN();
  stale_[at] = 1;
}

std::optional<LatticeSearchGraph::CachedEdge> LatticeSearchGraph::cachedEdge(
    const LatticeState& s, const LatticePrimitive& p) const {
  const auto u = find(s);
  if (!u) return std::nullopt;
  const std::size_t at = std::size_t(*u) * max_out_ + out_slot_[index(p)];
  const bool stale = stale_[at] != 0;
  if (std::isnan(cost_[at]) && !stale) return std::nullopt;
  return CachedEdge{*u, succ_[at], at, stale, cost_[at]};
}

double LatticeSearchGraph::heuristic(Vertex a, Vertex b) const {
  const double dx = states_[a].ix - states_[b].ix, dy = states_[a].iy - states_[b].iy;
  return heuristic_per_cell_ * std::sqrt(dx * dx + dy * dy);  // exact integers: no hypot needed
}

const LatticePrimitive* LatticeSearchGraph::primitiveBetween(Vertex u, Vertex v) const {
  const auto& out = lattice_->departing(states_[u].heading);
  const LatticePrimitive* best = nullptr;
  double best_cost = kInf;
  for (int k = 0; k < int(out.size()); ++k) {
    const std::size_t at = std::size_t(u) * max_out_ + k;
    if (succ_[at] == v && cost_[at] < best_cost) best_cost = cost_[at], best = out[k];
  }
  return best;
}

double LatticeSearchGraph::cachedCost(Vertex u, const LatticePrimitive& p) const {
  return cost_[std::size_t(u) * max_out_ + out_slot_[index(p)]];
}

}  // namespace tp::dstar
