// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Restarted block GMRES on dense complex systems against LAPACK's LU: accuracy for 1, 3 and 8
// right-hand sides, restarts, reported non-convergence, zero columns and exact initial guesses,
// and the input checks.

#include "random_block.hpp"
#include "test_systems.hpp"
#include "seakeep/linalg/block_gmres.hpp"
#include "seakeep/linalg/gmres.hpp"
#include "seakeep/linalg/operators.hpp"

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using seakeep::linalg::GmresOptions;
using seakeep::linalg::GmresReport;
using seakeep::linalg::MatrixXc;
using Complex = std::complex<double>;

using seakeep::linalg::testing::column_relative_error;
using seakeep::linalg::testing::random_block;
using seakeep::linalg::testing::well_conditioned;

constexpr int n = 300;

class GmresDense : public ::testing::TestWithParam<int> {};

TEST_P(GmresDense, AgreesWithDenseLu) {
  const int r = GetParam();
  const MatrixXc a = well_conditioned(n, 7);
  const MatrixXc b = random_block(n, r, 11 + static_cast<unsigned>(r));
  const MatrixXc reference = seakeep::DenseLu<Complex>(a).solve(b);
  MatrixXc x;
  GmresOptions options;
  options.tolerance = 1e-12;
  const GmresReport report = seakeep::linalg::gmres(seakeep::linalg::dense_operator(a), {}, b, x, options);
  ASSERT_EQ(report.columns.size(), static_cast<std::size_t>(r));
  EXPECT_TRUE(report.converged());
  // Forward error <= cond(A) x residual ~ 1.6e-12 plus the LU reference's own error (~1e-15):
  // 1e-9 leaves three digits of margin, and would still catch a wrong column or a lost update.
  for (int c = 0; c < r; ++c) {
    EXPECT_TRUE(report.columns[static_cast<std::size_t>(c)].converged) << "column " << c;
    EXPECT_LT(column_relative_error(x, reference, c), 1e-9) << "column " << c;
    // The reported residual is the true one, recomputed here.
    const double residual = (b.col(c) - a * x.col(c)).norm() / b.col(c).norm();
    EXPECT_LE(report.columns[static_cast<std::size_t>(c)].relative_residual, options.tolerance);
    EXPECT_NEAR(report.columns[static_cast<std::size_t>(c)].relative_residual, residual, 1e-14);
  }
  // Contraction ~0.22 per step: 1e-12 takes ~18 steps; without restarts within 50, one cycle.
  EXPECT_GE(report.max_iterations(), 10);
  EXPECT_LE(report.max_iterations(), 40);
  // One block apply per Krylov step shared by all columns, plus one true-residual check.
  EXPECT_EQ(report.block_applications, report.max_iterations() + 1);
  EXPECT_LE(report.max_residual(), options.tolerance);
  std::cout << "r = " << r << ": iterations " << report.max_iterations() << ", residual "
            << report.max_residual() << ", block applications " << report.block_applications << "\n";
}

INSTANTIATE_TEST_SUITE_P(RightHandSides, GmresDense, ::testing::Values(1, 3, 8));

// Both solvers (a basis per column, linalg/gmres.hpp, and one block space, linalg/block_gmres.hpp)
// keep the same contract for restarts and for reporting non-convergence.
using Solver = GmresReport (*)(const seakeep::linalg::LinearOperator&, const seakeep::linalg::LinearOperator&,
                               const MatrixXc&, MatrixXc&, const GmresOptions&);
struct NamedSolver {
  const char* name;
  Solver solve;
};
class BothSolvers : public ::testing::TestWithParam<NamedSolver> {};

// A harder matrix for restarts: eigenvalues in |z - c| <= 0.5 with |c| = 0.6 (contraction ~0.8
// per step for full GMRES), so restarting every 5 steps slows convergence but still converges.
TEST_P(BothSolvers, RestartConvergesToTheSameSolution) {
  MatrixXc a = well_conditioned(n, 3);
  a.diagonal().array() -= Complex(1.4, 0.6);  // shift c = 2 + i to c = 0.6 + 0.4i
  const MatrixXc b = random_block(n, 2, 5);
  const MatrixXc reference = seakeep::DenseLu<Complex>(a).solve(b);
  const auto op = seakeep::linalg::dense_operator(a);
  GmresOptions full;
  full.tolerance = 1e-11;
  full.restart = 200;
  full.max_iterations = 1000;
  GmresOptions short_restart = full;
  short_restart.restart = 5;
  MatrixXc x_full, x_short;
  const GmresReport r_full = GetParam().solve(op, {}, b, x_full, full);
  const GmresReport r_short = GetParam().solve(op, {}, b, x_short, short_restart);
  EXPECT_TRUE(r_full.converged());
  EXPECT_TRUE(r_short.converged());
  // Restarted GMRES(5) loses the superlinear convergence of full GMRES: more steps.
  EXPECT_GT(r_short.max_iterations(), r_full.max_iterations());
  EXPECT_GT(r_short.max_iterations(), 2 * short_restart.restart);  // several cycles
  // cond(A) <= (0.72 + 0.5) / (0.72 - 0.5) ~ 6 for |c| = 0.72: forward error <= 6e-11 per
  // solution, so both agree with LU (and with each other) to 1e-9 with margin.
  for (int c = 0; c < 2; ++c) {
    EXPECT_LT(column_relative_error(x_full, reference, c), 1e-9);
    EXPECT_LT(column_relative_error(x_short, reference, c), 1e-9);
  }
  std::cout << GetParam().name << ": restart 200: " << r_full.max_iterations() << " iterations; restart 5: "
            << r_short.max_iterations() << " iterations, " << r_short.block_applications << " block applications\n";
}

TEST_P(BothSolvers, ReportsNonConvergenceWithoutThrowing) {
  const MatrixXc a = well_conditioned(n, 7);
  const MatrixXc b = random_block(n, 3, 1);
  GmresOptions options;
  options.tolerance = 1e-12;
  options.max_iterations = 3;
  MatrixXc x;
  GmresReport report;
  ASSERT_NO_THROW(report = GetParam().solve(seakeep::linalg::dense_operator(a), {}, b, x, options));
  EXPECT_FALSE(report.converged());
  for (const auto& c : report.columns) {
    EXPECT_FALSE(c.converged);
    EXPECT_EQ(c.iterations, 3);
    // Three steps at contraction ~0.22 leave ~1e-2 (the block space helps a little): far above
    // 1e-12, and below 1 (progress made).
    EXPECT_GT(c.relative_residual, 1e-6);
    EXPECT_LT(c.relative_residual, 0.1);
  }
  EXPECT_GT(report.max_residual(), options.tolerance);
  EXPECT_TRUE(x.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Krylov, BothSolvers,
                         ::testing::Values(NamedSolver{"PerColumn", &seakeep::linalg::gmres},
                                           NamedSolver{"Block", &seakeep::linalg::block_gmres}),
                         [](const ::testing::TestParamInfo<NamedSolver>& p) { return std::string(p.param.name); });

TEST(Gmres, ZeroColumnAndExactGuess) {
  const MatrixXc a = well_conditioned(n, 7);
  MatrixXc b = random_block(n, 3, 2);
  b.col(1).setZero();
  const MatrixXc exact = seakeep::DenseLu<Complex>(a).solve(b);
  const auto op = seakeep::linalg::dense_operator(a);

  // A nonzero guess in the zero column is discarded: x = 0 there.
  MatrixXc x = MatrixXc::Ones(n, 3);
  const GmresReport report = seakeep::linalg::gmres(op, {}, b, x, {});
  EXPECT_TRUE(report.converged());
  EXPECT_TRUE(report.columns[1].converged);
  EXPECT_EQ(report.columns[1].iterations, 0);
  EXPECT_EQ(report.columns[1].relative_residual, 0.0);
  EXPECT_TRUE(x.col(1).isZero(0.0));
  EXPECT_GT(report.columns[0].iterations, 0);

  // The LU solution as the guess: its residual (~1e-16 relative, LU backward stability) already
  // meets 1e-8, so no Krylov step and one block apply (the initial residual).
  MatrixXc guess = exact;
  const GmresReport none = seakeep::linalg::gmres(op, {}, b, guess, {});
  EXPECT_TRUE(none.converged());
  EXPECT_EQ(none.max_iterations(), 0);
  EXPECT_EQ(none.block_applications, 1);
  EXPECT_LT(none.max_residual(), 1e-13);
  EXPECT_EQ(guess, exact);  // untouched

  // All columns zero: no operator application at all.
  MatrixXc zero_x;
  int calls = 0;
  const seakeep::linalg::LinearOperator counting = [&](const MatrixXc& in, MatrixXc& out) {
    ++calls;
    out = a * in;
  };
  const GmresReport zero = seakeep::linalg::gmres(counting, {}, MatrixXc::Zero(n, 2), zero_x, {});
  EXPECT_TRUE(zero.converged());
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(zero_x.isZero(0.0));
  EXPECT_EQ(zero_x.rows(), n);
  EXPECT_EQ(zero_x.cols(), 2);
}

TEST(Gmres, SharesEachBlockApplicationAmongTheColumns) {
  const MatrixXc a = well_conditioned(n, 7);
  const MatrixXc b = random_block(n, 8, 9);
  std::vector<Eigen::Index> widths;
  const seakeep::linalg::LinearOperator op = [&](const MatrixXc& in, MatrixXc& out) {
    widths.push_back(in.cols());
    out = a * in;
  };
  MatrixXc x;
  const GmresReport report = seakeep::linalg::gmres(op, {}, b, x, {});
  EXPECT_TRUE(report.converged());
  EXPECT_EQ(static_cast<int>(widths.size()), report.block_applications);
  EXPECT_EQ(widths.front(), 8);  // the first Krylov step: all columns in one block
  for (const auto w : widths) EXPECT_LE(w, 8);
}

TEST(Gmres, RejectsBadInput) {
  const MatrixXc a = well_conditioned(20, 1);
  const auto op = seakeep::linalg::dense_operator(a);
  const MatrixXc b = random_block(20, 2, 3);
  MatrixXc x(19, 2);
  x.setZero();
  EXPECT_THROW((void)seakeep::linalg::gmres(op, {}, b, x, {}), seakeep::InputError);  // guess size
  MatrixXc bad = b;
  bad(4, 1) = Complex(std::numeric_limits<double>::quiet_NaN(), 0.0);
  MatrixXc x2;
  EXPECT_THROW((void)seakeep::linalg::gmres(op, {}, bad, x2, {}), seakeep::InputError);  // NaN in b
  MatrixXc guess = MatrixXc::Zero(20, 2);
  guess(0, 0) = Complex(0.0, std::numeric_limits<double>::infinity());
  EXPECT_THROW((void)seakeep::linalg::gmres(op, {}, b, guess, {}), seakeep::InputError);  // inf in x
  // An operator of the wrong size, or one that returns NaN.
  const auto wrong = seakeep::linalg::dense_operator(well_conditioned(21, 1));
  MatrixXc x3;
  EXPECT_THROW((void)seakeep::linalg::gmres(wrong, {}, b, x3, {}), seakeep::InputError);
  const seakeep::linalg::LinearOperator nan_op = [](const MatrixXc& in, MatrixXc& out) {
    out = in;
    out(0, 0) = std::numeric_limits<double>::quiet_NaN();
  };
  MatrixXc x4;
  EXPECT_THROW((void)seakeep::linalg::gmres(nan_op, {}, b, x4, {}), seakeep::InputError);
  const seakeep::linalg::LinearOperator short_op = [](const MatrixXc& in, MatrixXc& out) {
    out = in.topRows(in.rows() - 1);
  };
  MatrixXc x5;
  EXPECT_THROW((void)seakeep::linalg::gmres(op, short_op, b, x5, {}), seakeep::InputError);
  // Options out of range, and an empty operator.
  MatrixXc x6;
  GmresOptions o;
  o.restart = 0;
  EXPECT_THROW((void)seakeep::linalg::gmres(op, {}, b, x6, o), seakeep::InputError);
  o = {};
  o.tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)seakeep::linalg::gmres(op, {}, b, x6, o), seakeep::InputError);
  EXPECT_THROW((void)seakeep::linalg::gmres({}, {}, b, x6, {}), seakeep::InputError);
  try {
    MatrixXc x7(19, 2);
    (void)seakeep::linalg::gmres(op, {}, b, x7, {});
    ADD_FAILURE() << "a 19 x 2 guess for a 20 x 2 right-hand side was accepted";
  } catch (const seakeep::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("19 x 2"), std::string::npos) << e.what();
  }
}

}  // namespace
