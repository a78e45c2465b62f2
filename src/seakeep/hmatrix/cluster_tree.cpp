// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/hmatrix/cluster_tree.hpp"

#include "seakeep/core/error.hpp"

#include <algorithm>
#include <numeric>

namespace seakeep::hmatrix {

ClusterTree::ClusterTree(std::span<const Box> items, std::size_t leaf_size) : leaf_size_(leaf_size) {
  SEAKEEP_REQUIRE(!items.empty(), "a cluster tree needs at least one item");
  SEAKEEP_REQUIRE(leaf_size > 0, "cluster tree leaf size must be >= 1");
  for (std::size_t i = 0; i < items.size(); ++i)
    SEAKEEP_REQUIRE(items[i].lo.allFinite() && items[i].hi.allFinite() && (items[i].lo.array() <= items[i].hi.array()).all(),
                    "cluster tree item " << i << " has no finite bounding box: lo (" << items[i].lo.transpose()
                                         << "), hi (" << items[i].hi.transpose() << ")");
  order_.resize(items.size());
  std::iota(order_.begin(), order_.end(), Eigen::Index{0});
  nodes_.reserve(4 * (items.size() / leaf_size + 1));
  nodes_.push_back({Box{}, 0, items.size(), -1});
  split(0, items);
}

void ClusterTree::split(std::size_t node, std::span<const Box> items) {
  const std::size_t begin = nodes_[node].begin, end = nodes_[node].end;
  Box box, centres;
  for (std::size_t p = begin; p < end; ++p) {
    const Box& b = items[static_cast<std::size_t>(order_[p])];
    box.extend(b);
    centres.extend(b.center());
  }
  nodes_[node].box = box;
  if (end - begin <= leaf_size_) return;
  Eigen::Index axis = 0;
  (centres.hi - centres.lo).maxCoeff(&axis);
  const std::size_t middle = begin + (end - begin) / 2;
  // Ties broken by item index, so the tree does not depend on the library's nth_element.
  std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(begin), order_.begin() + static_cast<std::ptrdiff_t>(middle),
                   order_.begin() + static_cast<std::ptrdiff_t>(end), [&](Eigen::Index a, Eigen::Index b) {
                     const double ca = items[static_cast<std::size_t>(a)].center()(axis);
                     const double cb = items[static_cast<std::size_t>(b)].center()(axis);
                     return ca < cb || (ca == cb && a < b);
                   });
  const auto first = static_cast<int>(nodes_.size());
  nodes_[node].first_child = first;
  nodes_.push_back({Box{}, begin, middle, -1});
  nodes_.push_back({Box{}, middle, end, -1});
  split(static_cast<std::size_t>(first), items);
  split(static_cast<std::size_t>(first) + 1, items);
}

}  // namespace seakeep::hmatrix
