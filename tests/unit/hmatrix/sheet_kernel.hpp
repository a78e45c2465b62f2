// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The hierarchical-matrix tests' and benchmark's case: points on a jittered grid (a free
/// surface) and the kernels 1/r and d/dx(1/r) between two such sheets.

#pragma once

#include "seakeep/hmatrix/cluster_tree.hpp"

#include <Eigen/Core>

#include <random>
#include <span>
#include <vector>

namespace seakeep::hmatrix::testing {

inline std::vector<Box> point_sheet(int nx, int ny, double z, unsigned seed, double breadth = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Box> out;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      Box b;
      b.extend(Vec3((i + 0.5 + jitter(rng)) * 4.0 / nx, (j + 0.5 + jitter(rng)) * breadth / ny, z));
      out.push_back(b);
    }
  return out;
}

// Component 0: 1/r; component 1 (when asked): d/dx (1/r) = -(x - x') / r^3, between the target
// and source points (the boxes' corners); a BlockEntries.
struct InverseDistanceKernel {
  const std::vector<Box>* targets;
  const std::vector<Box>* sources;
  void operator()(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols,
                  std::span<Eigen::MatrixXd> out) const {
    for (std::size_t a = 0; a < rows.size(); ++a)
      for (std::size_t b = 0; b < cols.size(); ++b) {
        const Vec3 d = (*targets)[static_cast<std::size_t>(rows[a])].lo - (*sources)[static_cast<std::size_t>(cols[b])].lo;
        const double r = d.norm();
        out[0](static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = 1.0 / r;
        if (out.size() > 1) out[1](static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = -d.x() / (r * r * r);
      }
  }
};

}  // namespace seakeep::hmatrix::testing
