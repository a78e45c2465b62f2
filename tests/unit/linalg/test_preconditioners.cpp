// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Preconditioned GMRES on a complex 2-D convection-diffusion-Helmholtz matrix (n = 2500), where
// plain GMRES needs many steps: sparse LU of the matrix itself, ILUT and 50-index block Jacobi,
// each against the unpreconditioned iteration count; and the preconditioners' input checks.

#include "random_block.hpp"
#include "seakeep/linalg/gmres.hpp"
#include "seakeep/linalg/operators.hpp"
#include "seakeep/linalg/preconditioners.hpp"
#include "seakeep/linalg/two_level.hpp"

#include "seakeep/core/error.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace {

using seakeep::linalg::GmresOptions;
using seakeep::linalg::GmresReport;
using seakeep::linalg::MatrixXc;
using seakeep::linalg::SparseMatrixXc;
using Complex = std::complex<double>;
using Eigen::Index;

constexpr int grid = 50;             // grid x grid unknowns
constexpr Index n = grid * grid;     // 2500

// -Laplace(u) + b . grad(u) - (k^2 - i eta) u on the unit square, Dirichlet walls, central
// differences on h = 1/(grid + 1), scaled by h^2; natural ordering i + grid j. With k = 16, 15
// Laplacian eigenvalues pi^2 (p^2 + q^2) lie below k^2 = 256, so the matrix is indefinite; the
// damping eta keeps it off singular, and the convection b = (40, 20) (cell Peclet |b| h / 2 <
// 0.4, no wiggles) makes it non-symmetric. Restarted GMRES(100) then needs ~300 steps.
SparseMatrixXc convection_diffusion_helmholtz() {
  const double h = 1.0 / (grid + 1);
  const double k = 16.0;     // wavenumber [1/length]
  const double eta = 30.0;   // damping [1/length^2]
  const double bx = 40.0, by = 20.0;  // convection velocity [1/length]
  const Complex diag = 4.0 - h * h * Complex(k * k, -eta);
  std::vector<Eigen::Triplet<Complex>> t;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      const Index row = i + grid * j;
      t.emplace_back(row, row, diag);
      if (i > 0) t.emplace_back(row, row - 1, -1.0 - 0.5 * h * bx);
      if (i + 1 < grid) t.emplace_back(row, row + 1, -1.0 + 0.5 * h * bx);
      if (j > 0) t.emplace_back(row, row - grid, -1.0 - 0.5 * h * by);
      if (j + 1 < grid) t.emplace_back(row, row + grid, -1.0 + 0.5 * h * by);
    }
  SparseMatrixXc a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

using seakeep::linalg::testing::random_block;

struct Solve {
  GmresReport report;
  MatrixXc x;
};

Solve solve(const SparseMatrixXc& a, const seakeep::linalg::LinearOperator& m, const MatrixXc& b) {
  GmresOptions options;
  options.tolerance = 1e-8;
  options.restart = 100;
  options.max_iterations = 5000;
  Solve s;
  s.report = seakeep::linalg::gmres(seakeep::linalg::sparse_operator(a), m, b, s.x, options);
  return s;
}

class Preconditioned : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    a_ = new SparseMatrixXc(convection_diffusion_helmholtz());
    b_ = new MatrixXc(random_block(n, 2, 17));
    Eigen::SparseLU<SparseMatrixXc> lu(*a_);
    reference_ = new MatrixXc(lu.solve(*b_));
    plain_ = new Solve(solve(*a_, {}, *b_));
    std::cout << "no preconditioner: " << plain_->report.max_iterations() << " iterations, residual "
              << plain_->report.max_residual() << "\n";
  }
  static void TearDownTestSuite() {
    delete a_;
    delete b_;
    delete reference_;
    delete plain_;
  }
  // Relative error against the sparse direct solution. The tolerance 1e-8 bounds the relative
  // residual; the forward error is at most cond(A) times that, cond ~ 1e3 here.
  static double error(const MatrixXc& x) { return (x - *reference_).norm() / reference_->norm(); }

  static SparseMatrixXc* a_;
  static MatrixXc* b_;
  static MatrixXc* reference_;
  static Solve* plain_;
};

SparseMatrixXc* Preconditioned::a_ = nullptr;
MatrixXc* Preconditioned::b_ = nullptr;
MatrixXc* Preconditioned::reference_ = nullptr;
Solve* Preconditioned::plain_ = nullptr;

TEST_F(Preconditioned, PlainGmresNeedsManySteps) {
  EXPECT_TRUE(plain_->report.converged());
  EXPECT_GT(plain_->report.max_iterations(), 200);  // measured 305
  EXPECT_LT(error(plain_->x), 1e-4);
}

TEST_F(Preconditioned, SparseLuOfTheMatrixItselfConvergesInOneOrTwoSteps) {
  const seakeep::linalg::SparseLuPreconditioner lu(*a_);
  const Solve s = solve(*a_, lu.linear_operator(), *b_);
  std::cout << "SparseLU: " << s.report.max_iterations() << " iterations, residual "
            << s.report.max_residual() << ", factor nonzeros " << lu.factorization().factor_nonzeros
            << ", " << lu.factorization().seconds << " s\n";
  EXPECT_TRUE(s.report.converged());
  // A M^{-1} = I to rounding (backward error of the LU ~ 1e-15 cond): one step reaches 1e-8,
  // a second may be needed when the first lands just above it.
  EXPECT_GE(s.report.max_iterations(), 1);
  EXPECT_LE(s.report.max_iterations(), 2);
  EXPECT_LE(s.report.max_residual(), 1e-8);
  EXPECT_LT(error(s.x), 1e-4);
  // The factors hold at least A's own 5-point pattern and, for a 2-D grid, fill of order n log n.
  EXPECT_GE(lu.factorization().factor_nonzeros, a_->nonZeros());
  EXPECT_GT(lu.factorization().bytes, 0);
}

TEST_F(Preconditioned, IncompleteLutCutsTheIterationCount) {
  seakeep::linalg::IncompleteLutOptions options;
  options.drop_tolerance = 1e-3;
  options.fill_factor = 10;
  const seakeep::linalg::IncompleteLutPreconditioner ilut(*a_, options);
  const Solve s = solve(*a_, ilut.linear_operator(), *b_);
  const double ratio = static_cast<double>(plain_->report.max_iterations()) / s.report.max_iterations();
  std::cout << "ILUT(1e-3, 10): " << s.report.max_iterations() << " iterations (ratio " << ratio
            << "), residual " << s.report.max_residual() << ", factor nonzeros "
            << ilut.factorization().factor_nonzeros << ", " << ilut.factorization().seconds << " s\n";
  EXPECT_TRUE(s.report.converged());
  // Measured 305 / 11 ~ 28 (ILUT keeps ~18 entries per row, the exact LU ~47): asserting 10
  // leaves a factor ~3 for rounding-dependent iteration counts on other platforms.
  EXPECT_GT(ratio, 10.0);
  // Incomplete: fewer stored entries than the exact sparse LU of the same matrix.
  EXPECT_LT(ilut.factorization().factor_nonzeros,
            seakeep::linalg::SparseLuPreconditioner(*a_).factorization().factor_nonzeros);
  EXPECT_LT(error(s.x), 1e-4);
  EXPECT_GT(ilut.factorization().factor_nonzeros, 0);
}

TEST_F(Preconditioned, IncompleteLutAppliesEachColumnAsAlone) {
  // Eight uncoupled copies of the test matrix: a factor large enough (>= 262 144 entries, times 4
  // columns >= the 2^20 multiply-adds from which an apply is threaded) that the columns of a block
  // are solved in groups on several threads. Each must be exactly its own solve, so
  // results do not depend on how many right-hand sides GMRES carries or on the thread count.
  constexpr int copies = 8;
  std::vector<Eigen::Triplet<Complex>> t;
  for (int c = 0; c < copies; ++c)
    for (Index k = 0; k < a_->outerSize(); ++k)
      for (SparseMatrixXc::InnerIterator it(*a_, k); it; ++it) t.emplace_back(c * n + it.row(), c * n + it.col(), it.value());
  SparseMatrixXc big(copies * n, copies * n);
  big.setFromTriplets(t.begin(), t.end());
  const seakeep::linalg::IncompleteLutPreconditioner ilut(big, {.drop_tolerance = 1e-4, .fill_factor = 10});
  ASSERT_GE(ilut.factorization().factor_nonzeros, 262144) << "the block must take the threaded path";
  const MatrixXc x = random_block(copies * n, 4, 5);
  MatrixXc together;
  ilut.apply(x, together);
  // The block sweep does each column's arithmetic in the order of Eigen's own solve: the same bits.
  Eigen::IncompleteLUT<Complex> eigen;
  eigen.setDroptol(1e-4);
  eigen.setFillfactor(10);
  eigen.compute(big);
  for (Index c = 0; c < x.cols(); ++c) {
    MatrixXc alone;
    ilut.apply(x.col(c), alone);
    EXPECT_EQ((together.col(c) - alone).cwiseAbs().maxCoeff(), 0.0) << "column " << c;
    const Eigen::VectorXcd reference = eigen.solve(x.col(c));
    EXPECT_EQ((together.col(c) - reference).cwiseAbs().maxCoeff(), 0.0) << "column " << c << " against Eigen";
  }
  EXPECT_TRUE(together.allFinite());
  EXPECT_GT((together - x).norm(), 0.1 * x.norm()) << "M^-1 is not the identity";
}

TEST_F(Preconditioned, BlockJacobiReducesTheIterationCount) {
  // 50-index sets = one grid row each: M^{-1} solves the x-direction couplings exactly.
  auto sets = seakeep::linalg::BlockJacobi::contiguous_sets(n, 50);
  const SparseMatrixXc& a = *a_;
  const seakeep::linalg::BlockJacobi jacobi(n, sets, [&](std::span<const Index> set) {
    MatrixXc block(static_cast<Index>(set.size()), static_cast<Index>(set.size()));
    for (std::size_t r = 0; r < set.size(); ++r)
      for (std::size_t c = 0; c < set.size(); ++c)
        block(static_cast<Index>(r), static_cast<Index>(c)) = a.coeff(set[r], set[c]);
    return block;
  });
  EXPECT_EQ(jacobi.n_blocks(), 50U);
  const Solve s = solve(*a_, jacobi.linear_operator(), *b_);
  const double ratio = static_cast<double>(plain_->report.max_iterations()) / s.report.max_iterations();
  std::cout << "block Jacobi (50): " << s.report.max_iterations() << " iterations (ratio " << ratio
            << "), residual " << s.report.max_residual() << ", " << jacobi.factorization().seconds
            << " s\n";
  EXPECT_TRUE(s.report.converged());
  // Measured 305 / 104 ~ 2.9 (exact in x, nothing in y); 1.5 leaves a factor ~2 of margin.
  EXPECT_GT(ratio, 1.5);
  EXPECT_LT(error(s.x), 1e-4);
  EXPECT_EQ(jacobi.factorization().factor_nonzeros, 50 * 50 * 50);
}

TEST_F(Preconditioned, ACoarseLevelSolvesItsSpaceExactlyAndCutsTheIterations) {
  // Block Jacobi over the grid rows (as above) under a coarse level of 2 x 2 aggregates
  // (625 coarse unknowns) with the Galerkin matrix P^T A P: the indefinite matrix's smooth,
  // slowly converging modes (the 15 Laplacian modes below k^2, wavelength 2 pi / k ~ 20 h and
  // longer) are resolved by the coarse space.
  const SparseMatrixXc& a = *a_;
  auto block = [&](std::span<const Index> set) {
    MatrixXc out(static_cast<Index>(set.size()), static_cast<Index>(set.size()));
    for (std::size_t r = 0; r < set.size(); ++r)
      for (std::size_t c = 0; c < set.size(); ++c) out(static_cast<Index>(r), static_cast<Index>(c)) = a.coeff(set[r], set[c]);
    return out;
  };
  const seakeep::linalg::BlockJacobi jacobi(n, seakeep::linalg::BlockJacobi::contiguous_sets(n, 50), block);
  constexpr int cells = 2;
  std::vector<Index> aggregate(static_cast<std::size_t>(n));
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) aggregate[static_cast<std::size_t>(i + grid * j)] = i / cells + (grid / cells) * (j / cells);
  const Index m = (grid / cells) * (grid / cells);
  MatrixXc p = MatrixXc::Zero(n, m);
  for (Index j = 0; j < n; ++j) p(j, aggregate[static_cast<std::size_t>(j)]) = 1.0;
  const MatrixXc ap = a * p;
  const seakeep::linalg::TwoLevelPreconditioner two_level(aggregate, ap, jacobi.linear_operator());
  EXPECT_EQ(two_level.coarse_size(), m);
  // The coarse space is solved exactly: M^{-1} A P = P (to the rounding of the coarse LU).
  MatrixXc mp;
  two_level.apply(ap, mp);
  EXPECT_LT((mp - p).norm(), 1e-10 * p.norm());
  const Solve one = solve(*a_, jacobi.linear_operator(), *b_);
  const Solve two = solve(*a_, two_level.linear_operator(), *b_);
  std::cout << "block Jacobi (50): " << one.report.max_iterations() << " iterations; with a 2 x 2 coarse level: "
            << two.report.max_iterations() << ", residual " << two.report.max_residual() << "\n";
  EXPECT_TRUE(two.report.converged());
  EXPECT_LT(error(two.x), 1e-4);
  // Measured 104 -> 32 steps; a factor 2 is asserted. (5 x 5 aggregates, four per wavelength, give
  // 77: piecewise-constant cells must be a fraction of the wave they are to resolve.)
  EXPECT_LT(2 * two.report.max_iterations(), one.report.max_iterations());
  // A map that does not match, an empty aggregate.
  EXPECT_THROW(seakeep::linalg::TwoLevelPreconditioner(std::vector<Index>(10, 0), ap, jacobi.linear_operator()),
               seakeep::InputError);
  std::vector<Index> gap = aggregate;
  for (auto& g : gap)
    if (g == 3) g = 4;
  EXPECT_THROW(seakeep::linalg::TwoLevelPreconditioner(gap, ap, jacobi.linear_operator()), seakeep::InputError);
}

TEST_F(Preconditioned, EightRightHandSidesBehaveAsOneAtATime) {
  // Eight columns through one block-Jacobi GMRES: wide enough that, with OpenMP, the per-column
  // orthogonalization (8 x 2500 x (j + 1) >= 2^20 from step 52) and the block solves
  // (125000 x 8 >= 2^20 entries) run threaded; each column must still behave as if alone.
  const MatrixXc b = random_block(n, 8, 23);
  const MatrixXc reference = Eigen::SparseLU<SparseMatrixXc>(*a_).solve(b);
  const seakeep::linalg::BlockJacobi jacobi(n, seakeep::linalg::BlockJacobi::contiguous_sets(n, 50),
                                            [&](std::span<const Index> set) {
                                              MatrixXc block(static_cast<Index>(set.size()),
                                                             static_cast<Index>(set.size()));
                                              for (std::size_t r = 0; r < set.size(); ++r)
                                                for (std::size_t c = 0; c < set.size(); ++c)
                                                  block(static_cast<Index>(r), static_cast<Index>(c)) =
                                                      a_->coeff(set[r], set[c]);
                                              return block;
                                            });
  const Solve all = solve(*a_, jacobi.linear_operator(), b);
  const Solve first = solve(*a_, jacobi.linear_operator(), b.col(0));
  EXPECT_TRUE(all.report.converged());
  // Rounding differs between 1- and 8-column products (blocked triangular solves), which may
  // move the step where the residual crosses 1e-8 by one or two.
  EXPECT_NEAR(all.report.columns[0].iterations, first.report.columns[0].iterations, 2);
  for (int c = 0; c < 8; ++c) {
    // Residual <= 1e-8 and cond ~ 1e3: forward error ~1e-5 at worst, 1e-4 leaves margin.
    EXPECT_LT((all.x.col(c) - reference.col(c)).norm() / reference.col(c).norm(), 1e-4) << c;
    EXPECT_LE(all.report.columns[static_cast<std::size_t>(c)].relative_residual, 1e-8) << c;
  }
  std::cout << "block Jacobi (50), 8 columns: " << all.report.max_iterations() << " iterations, "
            << all.report.block_applications << " block applications, " << all.report.seconds
            << " s (one column alone: " << first.report.max_iterations() << " iterations, "
            << first.report.seconds << " s)\n";
}

TEST(Preconditioners, ApplyToABlockMatchesTheFactoredMatrix) {
  // M^{-1} (M x) = x for each preconditioner when M is the matrix it factors exactly: SparseLU
  // of a small sparse matrix, and block Jacobi of a block-diagonal one given as a vector of
  // blocks with a non-contiguous partition. Rounding ~ cond x 1e-16, cond < 10 here: 1e-12.
  const Index m = 40;
  std::vector<Eigen::Triplet<Complex>> t;
  for (Index i = 0; i < m; ++i) {
    t.emplace_back(i, i, Complex(4.0, 1.0));
    if (i % 2 == 0 && i + 2 < m) t.emplace_back(i, i + 2, Complex(-1.0, 0.5));
    if (i % 2 == 0 && i + 2 < m) t.emplace_back(i + 2, i, Complex(0.5, -1.0));
  }
  SparseMatrixXc s(m, m);
  s.setFromTriplets(t.begin(), t.end());
  const MatrixXc x = random_block(m, 3, 4);
  const MatrixXc sx = s * x;
  MatrixXc y;
  seakeep::linalg::SparseLuPreconditioner(s).apply(sx, y);
  EXPECT_LT((y - x).norm() / x.norm(), 1e-12);

  // s couples only indices of equal parity: two blocks, the even and the odd indices.
  std::vector<std::vector<Index>> sets(2);
  for (Index i = 0; i < m; ++i) sets[static_cast<std::size_t>(i % 2)].push_back(i);
  const MatrixXc dense = MatrixXc(s);
  std::vector<MatrixXc> blocks;
  for (const auto& set : sets) {
    MatrixXc block(static_cast<Index>(set.size()), static_cast<Index>(set.size()));
    for (std::size_t r = 0; r < set.size(); ++r)
      for (std::size_t c = 0; c < set.size(); ++c)
        block(static_cast<Index>(r), static_cast<Index>(c)) = dense(set[r], set[c]);
    blocks.push_back(block);
  }
  const seakeep::linalg::BlockJacobi jacobi(m, sets, blocks);
  MatrixXc z;
  jacobi.linear_operator()(sx, z);
  EXPECT_LT((z - x).norm() / x.norm(), 1e-12);
  // The operator keeps the factors alive after the object is gone.
  seakeep::linalg::LinearOperator op;
  {
    const seakeep::linalg::BlockJacobi scoped(m, sets, blocks);
    op = scoped.linear_operator();
  }
  MatrixXc w = sx;
  op(w, w);  // in place
  EXPECT_LT((w - x).norm() / x.norm(), 1e-12);
}

TEST(Preconditioners, RejectBadInput) {
  using seakeep::InputError;
  using seakeep::linalg::BlockJacobi;
  using Blocks = std::vector<MatrixXc>;
  const Blocks two = {MatrixXc::Identity(2, 2), MatrixXc::Identity(2, 2)};
  // Not a partition: an index twice, one missing, one out of range, an empty set.
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {1, 2}}, two), InputError);
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {2}}, Blocks{MatrixXc::Identity(2, 2), MatrixXc::Identity(1, 1)}),
               InputError);
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {2, 4}}, two), InputError);
  EXPECT_THROW(BlockJacobi(2, {{0, 1}, {}}, Blocks{MatrixXc::Identity(2, 2), MatrixXc()}), InputError);
  // Blocks of the wrong size or count, non-finite, singular.
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {2, 3}}, Blocks{MatrixXc::Identity(2, 2), MatrixXc::Identity(3, 3)}),
               InputError);
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {2, 3}}, Blocks{MatrixXc::Identity(2, 2)}), InputError);
  MatrixXc nan = MatrixXc::Identity(2, 2);
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {2, 3}}, Blocks{MatrixXc::Identity(2, 2), nan}), InputError);
  try {
    (void)BlockJacobi(4, {{0, 1}, {2, 3}}, Blocks{MatrixXc::Identity(2, 2), MatrixXc::Zero(2, 2)});
    ADD_FAILURE() << "a singular block was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BlockJacobi(4, {{0, 1}, {2, 3}}, BlockJacobi::BlockCallback{}), InputError);
  EXPECT_THROW(BlockJacobi::contiguous_sets(10, 0), InputError);
  // Applying to a block of the wrong height.
  const BlockJacobi ok(4, {{0, 1}, {2, 3}}, two);
  MatrixXc y;
  EXPECT_THROW(ok.apply(MatrixXc::Ones(5, 1), y), InputError);

  // Sparse: not square, NaN, structurally singular for SparseLU, bad ILUT options.
  SparseMatrixXc rect(3, 4);
  rect.insert(0, 0) = 1.0;
  EXPECT_THROW(seakeep::linalg::SparseLuPreconditioner{rect}, InputError);
  EXPECT_THROW(seakeep::linalg::IncompleteLutPreconditioner{rect}, InputError);
  SparseMatrixXc s(3, 3);
  s.insert(0, 0) = 1.0;
  s.insert(1, 1) = Complex(std::numeric_limits<double>::quiet_NaN(), 0.0);
  s.insert(2, 2) = 1.0;
  EXPECT_THROW(seakeep::linalg::SparseLuPreconditioner{s}, InputError);
  EXPECT_THROW(seakeep::linalg::IncompleteLutPreconditioner{s}, InputError);
  SparseMatrixXc singular(3, 3);
  singular.insert(0, 0) = 1.0;
  singular.insert(2, 2) = 1.0;
  EXPECT_THROW(seakeep::linalg::SparseLuPreconditioner{singular}, InputError);
  SparseMatrixXc eye(3, 3);
  eye.setIdentity();
  seakeep::linalg::IncompleteLutOptions bad;
  bad.fill_factor = 0;
  EXPECT_THROW((seakeep::linalg::IncompleteLutPreconditioner{eye, bad}), InputError);
  bad = {};
  bad.drop_tolerance = -1.0;
  EXPECT_THROW((seakeep::linalg::IncompleteLutPreconditioner{eye, bad}), InputError);
}

}  // namespace
