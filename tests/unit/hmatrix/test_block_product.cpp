// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The blocked product y += A x of hierarchical-matrix blocks against a plain loop, for every
/// tile path (8- and 4-row tiles, the rows left over, 1..4 columns at a time), leading
/// dimensions larger than the block, and blocks stored in double and in single precision.

#include "seakeep/hmatrix/block_product.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace seakeep::hmatrix {
namespace {

using Eigen::Index;

template <class T>
void check(Index m, Index n, Index r, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const Index lda = m + 3, ldx = n + 2, ldy = m + 5;
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> a(lda, n);
  Eigen::MatrixXd x(ldx, r), y(ldy, r);
  for (Index k = 0; k < a.size(); ++k) a.data()[k] = static_cast<T>(normal(rng));
  for (Index k = 0; k < x.size(); ++k) x.data()[k] = normal(rng);
  for (Index k = 0; k < y.size(); ++k) y.data()[k] = normal(rng);
  const Eigen::MatrixXd before = y;
  add_block_product(a.data(), lda, m, n, x.data(), ldx, r, y.data(), ldy);
  for (Index c = 0; c < r; ++c)
    for (Index i = 0; i < ldy; ++i) {
      if (i >= m) {  // rows past the block (the padding of ldy) untouched
        EXPECT_EQ(y(i, c), before(i, c));
        continue;
      }
      long double expected = 0.0L, scale = std::abs(before(i, c));
      for (Index j = 0; j < n; ++j) {
        const long double t = static_cast<long double>(static_cast<double>(a(i, j))) * x(j, c);
        expected += t;
        scale += std::abs(t);
      }
      expected += before(i, c);
      // Rounding of n + 1 double sums and products: below (n + 1) 2^-53 of the sum of magnitudes.
      EXPECT_LE(std::abs(static_cast<long double>(y(i, c)) - expected), (n + 1) * 1.2e-16L * scale)
          << "m " << m << ", n " << n << ", r " << r << ", row " << i << ", column " << c;
    }
}

TEST(BlockProduct, EqualsThePlainProductOnEveryTilePath) {
  unsigned seed = 1;
  for (const Index m : {1, 3, 4, 7, 8, 12, 13, 19, 64})
    for (const Index r : {1, 2, 3, 4, 5, 8, 9})
      for (const Index n : {1, 17}) {
        check<double>(m, n, r, seed++);
        check<float>(m, n, r, seed++);
      }
}

TEST(BlockProduct, AnEmptyBlockLeavesYAsItWas) {
  Eigen::MatrixXd y = Eigen::MatrixXd::Constant(5, 2, 1.5);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Ones(3, 2);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Ones(5, 3);
  add_block_product(a.data(), 5, 5, 0, x.data(), 3, 2, y.data(), 5);  // n = 0
  add_block_product(a.data(), 5, 0, 3, x.data(), 3, 2, y.data(), 5);  // m = 0
  EXPECT_EQ((y.array() - 1.5).abs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace seakeep::hmatrix
