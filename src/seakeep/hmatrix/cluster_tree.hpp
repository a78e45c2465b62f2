// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// A binary cluster tree over geometric items (points or panels, each given by its bounding
/// box): each node holds a contiguous range of a permutation of the items; a node splits at the
/// median of its items' box centres along the longest side of the box of those centres, until a
/// node holds at most leaf_size items. Balanced by construction (depth ~ log2(n / leaf_size)).
/// The basis of the hierarchical matrices of hmatrix.hpp (Hackbusch, "Hierarchical Matrices",
/// Springer 2015, ch. 5). Units: those of the boxes.

#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace seakeep::hmatrix {

using Vec3 = Eigen::Vector3d;

/// An axis-aligned box; empty (lo > hi) until a point is added.
struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  [[nodiscard]] Vec3 center() const { return 0.5 * (lo + hi); }
  /// Length of the diagonal.
  [[nodiscard]] double diameter() const { return (hi - lo).norm(); }
  /// Euclidean distance between the boxes (0 when they overlap).
  [[nodiscard]] double distance(const Box& b) const {
    const Vec3 gap = (lo - b.hi).cwiseMax(b.lo - hi).cwiseMax(0.0);
    return gap.norm();
  }
};

struct ClusterNode {
  Box box;                 ///< bounding box of the node's items (their whole boxes)
  std::size_t begin = 0;   ///< first position in ClusterTree::order()
  std::size_t end = 0;     ///< one past the last
  int first_child = -1;    ///< index of the first child in nodes(); the second is first_child + 1; -1 at a leaf
  [[nodiscard]] std::size_t size() const { return end - begin; }
  [[nodiscard]] bool is_leaf() const { return first_child < 0; }
};

class ClusterTree {
 public:
  /// @param items      bounding box of each item (a point is a box with lo = hi)
  /// @param leaf_size  most items in a leaf, >= 1
  /// @throws InputError for no items, leaf_size 0, or a non-finite box (naming the item).
  ClusterTree(std::span<const Box> items, std::size_t leaf_size);

  /// Node 0 is the root.
  [[nodiscard]] const std::vector<ClusterNode>& nodes() const { return nodes_; }
  /// order()[position] = item index: the items of node k are order()[begin..end).
  [[nodiscard]] const std::vector<Eigen::Index>& order() const { return order_; }
  [[nodiscard]] std::size_t n_items() const { return order_.size(); }
  [[nodiscard]] std::size_t leaf_size() const { return leaf_size_; }

 private:
  void split(std::size_t node, std::span<const Box> items);
  std::vector<ClusterNode> nodes_;
  std::vector<Eigen::Index> order_;
  std::size_t leaf_size_ = 0;
};

}  // namespace seakeep::hmatrix
