// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Test-only: dense complex systems with known spectra for the Krylov solvers' tests.

#pragma once

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <random>

namespace seakeep::linalg::testing {

/// A = c I + E with E complex Gaussian of entry variance 0.25 / n: the eigenvalues of E fill the
/// disk of radius 0.5 (circular law), so those of A lie in |z - c| <= 0.5 with |c| = sqrt(5), far
/// from 0. GMRES then contracts the residual by about 0.5 / |c| ~ 0.22 per step, and
/// cond(A) <= (|c| + 0.5) / (|c| - 0.5) ~ 1.6 (to the spread of the circular law at finite n).
inline Eigen::MatrixXcd well_conditioned(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, std::sqrt(0.125 / n));
  Eigen::MatrixXcd a(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a(i, j) = std::complex<double>(normal(rng), normal(rng));
  a.diagonal().array() += std::complex<double>(2.0, 1.0);
  return a;
}

/// ||x_c - ref_c|| / ||ref_c||.
inline double column_relative_error(const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& ref, int c) {
  return (x.col(c) - ref.col(c)).norm() / ref.col(c).norm();
}

}  // namespace seakeep::linalg::testing
