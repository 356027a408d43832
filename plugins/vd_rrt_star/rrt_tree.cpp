#include "rrt_tree.hpp"

#include <algorithm>

namespace tp::rrt {

RrtTree::RrtTree()
    : index_(std::make_unique<Index>(2, *this, nanoflann::KDTreeSingleIndexAdaptorParams(10))) {}
RrtTree::~RrtTree() = default;

std::size_t RrtTree::add(TreeNode node) {
  const std::size_t i = nodes_.size();
  if (node.parent != TreeNode::kNoParent) nodes_[node.parent].children.push_back(i);
  nodes_.push_back(std::move(node));
  index_->addPoints(i, i);
  return i;
}

std::vector<std::size_t> RrtTree::within(const Pose2& p, double radius) const {
  std::vector<std::pair<std::size_t, double>> hits;
  nanoflann::RadiusResultSet<double, std::size_t> result(radius * radius, hits);
  const double q[2] = {p.x, p.y};
  index_->findNeighbors(result, q, nanoflann::SearchParams());
  // Ties broken by index: the order must not depend on the k-d tree's internal layout.
  std::sort(hits.begin(), hits.end(), [](auto& a, auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  std::vector<std::size_t> out;
  for (const auto& h : hits) out.push_back(h.first);
  return out;
}

std::vector<std::size_t> RrtTree::nearest(const Pose2& p, std::size_t k) const {
  k = std::min(k, nodes_.size());
  std::vector<std::size_t> idx(k);
  std::vector<double> d2(k);
  nanoflann::KNNResultSet<double, std::size_t> result(k);
  result.init(idx.data(), d2.data());
  const double q[2] = {p.x, p.y};
  index_->findNeighbors(result, q, nanoflann::SearchParams());
  idx.resize(result.size());
  return idx;
}

void RrtTree::reparent(std::size_t i, std::size_t parent, Primitive edge, double edge_cost) {
  auto& old = nodes_[nodes_[i].parent].children;
  old.erase(std::remove(old.begin(), old.end(), i), old.end());
  nodes_[parent].children.push_back(i);
  TreeNode& n = nodes_[i];
  n.parent = parent;
  n.edge = std::move(edge);
  n.edge_cost = edge_cost;
  // Propagate the new cost down the subtree (iteratively: trees can be deep).
  std::vector<std::size_t> stack{i};
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    nodes_[k].cost = nodes_[nodes_[k].parent].cost + nodes_[k].edge_cost;
    for (auto c : nodes_[k].children) stack.push_back(c);
  }
}

}  // namespace tp::rrt
