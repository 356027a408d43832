#pragma once

// nanoflann 1.4's dynamic index trips GCC 12's -Wmaybe-uninitialized on its root_bbox member
// (a false positive inside the library's header), so that warning is off for this header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tp::ompl_bridge {

// The OMPL state behind an element of a planner's nearest-neighbour structure: the state itself,
// or a planner's motion / vertex holding one (`->state` as in RRT*, RRTXstatic; `->state()`).
template <class T>
const ompl::base::State* stateOf(const T& element) {
  if constexpr (std::is_convertible_v<T, const ompl::base::State*>)
    return element;
  else if constexpr (requires { element->state(); })
    return element->state();
  else
    return element->state;
}

// Exact nearest neighbours for a distance that is bounded below by the Euclidean distance of the
// states' (x, y) — every curvature-bounded path (Dubins, Reeds-Shepp, bicycle) is at least as
// long as the straight line. A k-d tree (nanoflann) over (x, y) finds candidates; the exact
// distance (the planner's distance function, i.e. the steering length) ranks them. Because the
// bound holds, pruning is exact: the results equal a linear scan with the exact distance
// (ompl::NearestNeighborsLinear), ties broken by insertion order as it does for nearest().
// OMPL's default on a non-metric space (NearestNeighborsSqrtApprox) computes the exact distance
// to every element instead.
//
// Like NearestNeighborsLinear, the distance is called as distFun(element, query): the motion
// from a stored element to the query (the direction a tree planner steers). Elements must be
// states of an SE2StateSpace (or hold one, see stateOf()). A distance found below the Euclidean
// bound throws std::logic_error: pruning would silently be wrong.
template <class T>
class KdTreeNearestNeighbors : public ompl::NearestNeighbors<T> {
 public:
  KdTreeNearestNeighbors() { resetIndex(); }
  KdTreeNearestNeighbors(const KdTreeNearestNeighbors&) = delete;  // the index refers to this
  KdTreeNearestNeighbors& operator=(const KdTreeNearestNeighbors&) = delete;

  bool reportsSortedResults() const override { return true; }

  void clear() override {
    items_.clear();
    xy_.clear();
    alive_.clear();
    slot_.clear();
    live_ = 0;
    resetIndex();
  }

  void add(const T& data) override {
    const std::size_t i = items_.size();
    items_.push_back(data);
    xy_.push_back(positionOf(data));
    alive_.push_back(1);
    slot_[data] = i;
    ++live_;
    index_->addPoints(i, i);
  }

  bool remove(const T& data) override {
    auto it = slot_.find(data);
    if (it == slot_.end()) return false;
    alive_[it->second] = 0;
    index_->removePoint(it->second);
    slot_.erase(it);
    --live_;
    // Removed points stay in nanoflann's trees; compact once they are the majority.
    if (items_.size() > 1024 && live_ < items_.size() / 2) compact();
    return true;
  }

  T nearest(const T& data) const override {
    std::vector<T> one;
    nearestK(data, 1, one);
    if (one.empty()) throw ompl::Exception("No elements found in nearest neighbors data structure");
    return one.front();
  }

  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    k = std::min(k, live_);
    if (k == 0) return;
    const auto q = positionOf(data);
    // Any k elements bound the k-th exact distance from above; the k Euclidean-nearest are a
    // good guess. Every element farther than that bound in (x, y) is farther exactly too.
    std::vector<Ranked> ranked;
    for (std::size_t i : euclideanNearest(q, k)) ranked.push_back(rank(i, data, q));
    double bound = 0.0;
    for (const Ranked& r : ranked) bound = std::max(bound, r.distance);
    if (!std::isfinite(bound)) {
      for (std::size_t i = 0; i < items_.size(); ++i)
        if (alive_[i]) ranked.push_back(rank(i, data, q));
    } else {
      for (std::size_t i : euclideanWithin(q, bound)) ranked.push_back(rank(i, data, q));
    }
    std::sort(ranked.begin(), ranked.end());
    ranked.erase(std::unique(ranked.begin(), ranked.end(),
                             [](const Ranked& a, const Ranked& b) { return a.index == b.index; }),
                 ranked.end());
    for (std::size_t j = 0; j < k && j < ranked.size(); ++j) nbh.push_back(items_[ranked[j].index]);
  }

  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    if (live_ == 0 || !(radius >= 0.0)) return;
    const auto q = positionOf(data);
    std::vector<Ranked> ranked;
    if (!std::isfinite(radius)) {
      for (std::size_t i = 0; i < items_.size(); ++i)
        if (alive_[i]) ranked.push_back(rank(i, data, q));
    } else {
      for (std::size_t i : euclideanWithin(q, radius)) ranked.push_back(rank(i, data, q));
    }
    std::sort(ranked.begin(), ranked.end());
    for (const Ranked& r : ranked)
      if (r.distance <= radius) nbh.push_back(items_[r.index]);
  }

  std::size_t size() const override { return live_; }

  void list(std::vector<T>& data) const override {
    data.clear();
    for (std::size_t i = 0; i < items_.size(); ++i)
      if (alive_[i]) data.push_back(items_[i]);
  }

  // nanoflann's dataset interface.
  std::size_t kdtree_get_point_count() const { return items_.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return xy_[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }

 private:
  using Point = std::array<double, 2>;
  using Index = nanoflann::KDTreeSingleIndexDynamicAdaptor<
      nanoflann::L2_Simple_Adaptor<double, KdTreeNearestNeighbors>, KdTreeNearestNeighbors, 2>;

  // Sorted by exact distance, ties by insertion order (what a linear scan returns first).
  struct Ranked {
    double distance;
    std::size_t index;
    bool operator<(const Ranked& o) const {
      return distance != o.distance ? distance < o.distance : index < o.index;
    }
  };

  static Point positionOf(const T& element) {
    const auto* s = stateOf(element)->template as<ompl::base::SE2StateSpace::StateType>();
    return {s->getX(), s->getY()};
  }

  Ranked rank(std::size_t i, const T& query, const Point& q) const {
    const double d = this->distFun_(items_[i], query);
    const double euclid = std::hypot(xy_[i][0] - q[0], xy_[i][1] - q[1]);
    if (d < euclid * (1.0 - 1e-12) - 1e-12)
      throw std::logic_error(
          "KdTreeNearestNeighbors: the distance function is below the Euclidean (x, y) distance, "
          "so k-d tree pruning would be wrong");
    return {d, i};
  }

  std::vector<std::size_t> euclideanNearest(const Point& q, std::size_t k) const {
    std::vector<std::size_t> idx(k);
    std::vector<double> d2(k);
    nanoflann::KNNResultSet<double, std::size_t> result(k);
    result.init(idx.data(), d2.data());
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    idx.resize(result.size());
    return idx;
  }

  // Every live element within `radius` in (x, y), padded so that rounding of the squared
  // distance never drops one on the boundary.
  std::vector<std::size_t> euclideanWithin(const Point& q, double radius) const {
    const double r = radius * (1.0 + 1e-9) + 1e-9;
    std::vector<std::pair<std::size_t, double>> hits;
    nanoflann::RadiusResultSet<double, std::size_t> result(r * r, hits);
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    std::vector<std::size_t> out;
    out.reserve(hits.size());
    for (const auto& h : hits) out.push_back(h.first);
    return out;
  }

  void resetIndex() {
    index_ = std::make_unique<Index>(2, *this, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  }

  // Rebuilds the storage and the index from the live elements, keeping their order.
  void compact() {
    std::vector<T> live;
    list(live);
    clear();
    for (const T& e : live) add(e);
  }

  std::vector<T> items_;
  std::vector<Point> xy_;
  std::vector<char> alive_;
  std::unordered_map<T, std::size_t> slot_;
  std::size_t live_ = 0;
  std::unique_ptr<Index> index_;
};

}  // namespace tp::ompl_bridge
