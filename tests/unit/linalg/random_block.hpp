// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Test-only: a reproducible block of complex right-hand sides, entries uniform in [-1, 1] + i [-1, 1].

#pragma once

#include <Eigen/Core>

#include <complex>
#include <random>

namespace seakeep::linalg::testing {

inline Eigen::MatrixXcd random_block(Eigen::Index rows, int r, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXcd b(rows, r);
  for (int j = 0; j < r; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) b(i, j) = std::complex<double>(u(rng), u(rng));
  return b;
}

}  // namespace seakeep::linalg::testing
