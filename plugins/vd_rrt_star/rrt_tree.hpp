#pragma once

// nanoflann 1.4's dynamic index trips GCC 12's -Wmaybe-uninitialized on its root_bbox member
// (a false positive inside the library's header), so that warning is off for this header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include <limits>
#include <memory>
#include <vector>

#include "tp/plugins/primitive_set.hpp"

namespace tp::rrt {

struct TreeNode {
  Pose2 pose;
  std::size_t parent = kNoParent;
  double cost = 0.0;  // J from the root
  Primitive edge;     // from the parent
  double edge_cost = 0.0;
  std::vector<std::size_t> children;

  static constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();
};

// The tree of VD-RRT* with a k-d tree (nanoflann) over the nodes' positions. Euclidean distance
// in (x, y) is a lower bound of every primitive's length, so it can prune before exact steering.
class RrtTree {
 public:
  RrtTree();
  ~RrtTree();
  RrtTree(const RrtTree&) = delete;  // the k-d tree refers to this object
  RrtTree& operator=(const RrtTree&) = delete;

  std::size_t add(TreeNode node);
  const TreeNode& operator[](std::size_t i) const { return nodes_[i]; }
  std::size_t size() const { return nodes_.size(); }
  // Indices of the nodes within `radius` of (x, y), nearest first.
  std::vector<std::size_t> within(const Pose2& p, double radius) const;
  std::vector<std::size_t> nearest(const Pose2& p, std::size_t k) const;
  // Gives node `i` a new parent and edge; costs of its whole subtree follow.
  void reparent(std::size_t i, std::size_t parent, Primitive edge, double edge_cost);

  // nanoflann's dataset interface.
  std::size_t kdtree_get_point_count() const { return nodes_.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? nodes_[i].pose.x : nodes_[i].pose.y;
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }

 private:
  using Index =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, RrtTree>,
                                                 RrtTree, 2>;
  std::vector<TreeNode> nodes_;
  std::unique_ptr<Index> index_;
};

}  // namespace tp::rrt
