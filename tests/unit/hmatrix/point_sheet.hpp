// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Points on a jittered grid over 0 <= x <= 4, 0 <= y <= breadth at height z, as one-point boxes:
/// a free surface for the hierarchical-matrix tests and benchmark.

#pragma once

#include "seakeep/hmatrix/cluster_tree.hpp"

#include <random>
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

}  // namespace seakeep::hmatrix::testing
