// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Block GMRES (one Krylov space for all right-hand sides) on dense complex systems against
// LAPACK's LU: accuracy for 1, 3 and 8 right-hand sides, zero and linearly dependent columns
// (restarts and reported non-convergence: test_gmres.cpp, for both solvers), and the point of it: slow modes shared by the right-hand sides
// are found once, in fewer steps than with a basis per column (linalg/gmres.hpp).

#include "random_block.hpp"
#include "test_systems.hpp"
#include "seakeep/linalg/block_gmres.hpp"
#include "seakeep/linalg/operators.hpp"

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

namespace {

using seakeep::linalg::GmresOptions;
using seakeep::linalg::GmresReport;
using seakeep::linalg::MatrixXc;
using seakeep::linalg::testing::column_relative_error;
using seakeep::linalg::testing::random_block;
using seakeep::linalg::testing::well_conditioned;
using Complex = std::complex<double>;

constexpr int n = 300;

class BlockGmresDense : public ::testing::TestWithParam<int> {};

TEST_P(BlockGmresDense, AgreesWithDenseLu) {
  const int r = GetParam();
  const MatrixXc a = well_conditioned(n, 7);
  const MatrixXc b = random_block(n, r, 11 + static_cast<unsigned>(r));
  const MatrixXc reference = seakeep::DenseLu<Complex>(a).solve(b);
  MatrixXc x;
  GmresOptions options;
  options.tolerance = 1e-12;
  const GmresReport report = seakeep::linalg::block_gmres(seakeep::linalg::dense_operator(a), {}, b, x, options);
  ASSERT_EQ(report.columns.size(), static_cast<std::size_t>(r));
  EXPECT_TRUE(report.converged());
  // Forward error <= cond(A) x residual ~ 1.6e-12 (test_systems.hpp) plus LU's own ~1e-15.
  for (int c = 0; c < r; ++c) {
    EXPECT_LT(column_relative_error(x, reference, c), 1e-9) << "column " << c;
    const double residual = (b.col(c) - a * x.col(c)).norm() / b.col(c).norm();
    EXPECT_LE(report.columns[static_cast<std::size_t>(c)].relative_residual, options.tolerance);
    EXPECT_NEAR(report.columns[static_cast<std::size_t>(c)].relative_residual, residual, 1e-14);
  }
  // One right-hand side: the same Krylov space as gmres, so the same number of steps.
  if (r == 1) {
    MatrixXc x1;
    const GmresReport single = seakeep::linalg::gmres(seakeep::linalg::dense_operator(a), {}, b, x1, options);
    EXPECT_EQ(report.max_iterations(), single.max_iterations());
  }
  // A larger space per step can only help: at most the ~18 steps of one column (contraction ~0.22).
  EXPECT_GE(report.max_iterations(), 3);
  EXPECT_LE(report.max_iterations(), 40);
  EXPECT_EQ(report.block_applications, report.max_iterations() + 1);
  std::cout << "r = " << r << ": block steps " << report.max_iterations() << ", residual " << report.max_residual()
            << "\n";
}

INSTANTIATE_TEST_SUITE_P(RightHandSides, BlockGmresDense, ::testing::Values(1, 3, 8));

TEST(BlockGmres, ZeroAndLinearlyDependentColumns) {
  const MatrixXc a = well_conditioned(n, 7);
  MatrixXc b = random_block(n, 5, 2);
  b.col(1).setZero();
  b.col(3) = b.col(0);                      // a repeated column
  b.col(4) = b.col(0) - Complex(0, 2) * b.col(2);  // a combination of two others
  const MatrixXc exact = seakeep::DenseLu<Complex>(a).solve(b);
  MatrixXc x = MatrixXc::Ones(n, 5);  // the guess in the zero column is discarded
  const GmresReport report = seakeep::linalg::block_gmres(seakeep::linalg::dense_operator(a), {}, b, x, {});
  EXPECT_TRUE(report.converged());
  EXPECT_EQ(report.columns[1].iterations, 0);
  EXPECT_TRUE(x.col(1).isZero(0.0));
  // Default tolerance 1e-8, cond ~1.6: forward error ~2e-8; the initial guess of ones is not
  // a solution, so each column really is solved.
  for (const int c : {0, 2, 3, 4}) EXPECT_LT(column_relative_error(x, exact, c), 1e-7) << "column " << c;

  // The LU solution as the guess: no step, one application (the initial residual).
  MatrixXc guess = exact;
  const GmresReport none = seakeep::linalg::block_gmres(seakeep::linalg::dense_operator(a), {}, b, guess, {});
  EXPECT_TRUE(none.converged());
  EXPECT_EQ(none.max_iterations(), 0);
  EXPECT_EQ(none.block_applications, 1);
}

// A normal matrix Q D Q^H: k eigenvalues spread over 0.02 ... 0.5 (the slow modes, each of which
// a GMRES polynomial must vanish near) and the rest clustered within 0.05 of 1. One column's
// GMRES needs about k steps to deflate the slow modes; a block of p columns spans p new
// directions per step and needs about k / p.
TEST(BlockGmres, FindsSharedSlowModesInFewerStepsThanOneBasisPerColumn) {
  constexpr int k = 24, p = 4;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXc g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g(i, j) = Complex(normal(rng), normal(rng));
  const MatrixXc q = Eigen::HouseholderQR<MatrixXc>(g).householderQ();
  Eigen::VectorXcd d(n);
  for (int i = 0; i < n; ++i) {
    if (i < k) {
      d(i) = (0.02 + 0.48 * i / (k - 1.0)) * std::polar(1.0, 2.0 * std::numbers::pi * 0.37 * i);
    } else {
      d(i) = 1.0 + 0.05 * std::polar(std::abs(normal(rng)) / 3.0, 2.0 * std::numbers::pi * normal(rng));
    }
  }
  const MatrixXc a = q * d.asDiagonal() * q.adjoint();
  const MatrixXc b = random_block(n, p, 23);
  GmresOptions options;
  options.tolerance = 1e-10;
  MatrixXc x_block, x_columns;
  const auto op = seakeep::linalg::dense_operator(a);
  const GmresReport block = seakeep::linalg::block_gmres(op, {}, b, x_block, options);
  const GmresReport columns = seakeep::linalg::gmres(op, {}, b, x_columns, options);
  ASSERT_TRUE(block.converged());
  ASSERT_TRUE(columns.converged());
  const MatrixXc exact = seakeep::DenseLu<Complex>(a).solve(b);
  // cond(A) = 1.05 / 0.02 ~ 50: forward error <= 5e-9 at 1e-10.
  for (int c = 0; c < p; ++c) EXPECT_LT(column_relative_error(x_block, exact, c), 1e-8);
  // Per column: ~k steps for the slow modes plus ~8 for the cluster (contraction 0.05) ~ 32;
  // the block: ~k/p + 8 ~ 14. Asserting half leaves room for the estimates' spread and would
  // fail for a block solver that did not share its space.
  EXPECT_GE(columns.max_iterations(), k);
  EXPECT_LT(2 * block.max_iterations(), columns.max_iterations());
  std::cout << "slow modes " << k << ", " << p << " columns: block steps " << block.max_iterations()
            << ", steps per column " << columns.max_iterations() << "\n";
}

// An eigenvector of A as one column: A v is already in the space after the first step, so that
// column's new direction vanishes (a partial breakdown) while the other goes on. The arbitrary
// direction the QR gives there must be made orthogonal to the basis.
TEST(BlockGmres, AnEigenvectorColumnBreaksDownAlone) {
  const MatrixXc a = well_conditioned(n, 7);
  const Eigen::ComplexEigenSolver<MatrixXc> eigen(a);
  MatrixXc b = random_block(n, 2, 13);
  b.col(0) = eigen.eigenvectors().col(0);
  MatrixXc x;
  GmresOptions options;
  options.tolerance = 1e-12;
  const GmresReport report = seakeep::linalg::block_gmres(seakeep::linalg::dense_operator(a), {}, b, x, options);
  EXPECT_TRUE(report.converged());
  const MatrixXc exact = seakeep::DenseLu<Complex>(a).solve(b);
  // cond(A) ~ 1.6: forward error ~2e-12 at 1e-12.
  for (int c = 0; c < 2; ++c) EXPECT_LT(column_relative_error(x, exact, c), 1e-9) << "column " << c;
}

// Small systems: the block space would outgrow C^n. n = 12 with 4 columns holds at most 2 block
// steps per cycle (restarts); n = 6 with 4 columns goes to the per-column solver.
TEST(BlockGmres, SmallSystemsWithManyColumns) {
  for (const int size : {12, 6}) {
    const MatrixXc a = well_conditioned(size, 5);
    const MatrixXc b = random_block(size, 4, 7);
    MatrixXc x;
    const GmresReport report = seakeep::linalg::block_gmres(seakeep::linalg::dense_operator(a), {}, b, x, {});
    EXPECT_TRUE(report.converged()) << "n = " << size;
    const MatrixXc exact = seakeep::DenseLu<Complex>(a).solve(b);
    for (int c = 0; c < 4; ++c) EXPECT_LT(column_relative_error(x, exact, c), 1e-7) << "n = " << size;
  }
}

TEST(BlockGmres, RejectsBadInput) {
  const MatrixXc a = well_conditioned(20, 1);
  const auto op = seakeep::linalg::dense_operator(a);
  const MatrixXc b = random_block(20, 2, 3);
  MatrixXc x(19, 2);
  x.setZero();
  EXPECT_THROW((void)seakeep::linalg::block_gmres(op, {}, b, x, {}), seakeep::InputError);
  const auto wrong = seakeep::linalg::dense_operator(well_conditioned(21, 1));
  MatrixXc x2;
  EXPECT_THROW((void)seakeep::linalg::block_gmres(wrong, {}, b, x2, {}), seakeep::InputError);
  GmresOptions o;
  o.restart = 0;
  MatrixXc x3;
  EXPECT_THROW((void)seakeep::linalg::block_gmres(op, {}, b, x3, o), seakeep::InputError);
}

}  // namespace
