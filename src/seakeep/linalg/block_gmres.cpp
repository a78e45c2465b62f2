// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/block_gmres.hpp"

#include "seakeep/linalg/krylov_common.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace seakeep::linalg {

namespace {

using Complex = std::complex<double>;
using Eigen::Index;

// Orthonormal basis q (n x p) and upper-triangular r (p x p) with w = q r, q orthogonal to
// `basis` as well. A direction in which w is (nearly) rank deficient gets an arbitrary unit
// vector from the Householder QR; it is made orthogonal to the basis by a second pass whose
// coefficients go into `h` (r's rows for it are ~0, so the Arnoldi relation stays exact to
// rounding).
void orthonormalize(Eigen::Ref<MatrixXc> w, const Eigen::Ref<const MatrixXc>& basis, Eigen::Ref<MatrixXc> h,
                    Eigen::Ref<MatrixXc> q, Eigen::Ref<MatrixXc> r) {
  const Index p = w.cols();
  const double w_norm = w.norm();
  const Eigen::HouseholderQR<MatrixXc> qr(w);
  q = qr.householderQ() * MatrixXc::Identity(w.rows(), p);
  r = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const double smallest = r.diagonal().cwiseAbs().minCoeff();
  if (basis.cols() > 0 && !(smallest > 1e-8 * w_norm)) {
    const MatrixXc c = basis.adjoint() * q;
    q.noalias() -= basis * c;
    h.noalias() += c * r;
    const Eigen::HouseholderQR<MatrixXc> again(q);
    const MatrixXc r2 = again.matrixQR().topRows(p).triangularView<Eigen::Upper>();
    q = again.householderQ() * MatrixXc::Identity(w.rows(), p);
    r = r2 * r;
  }
}

// Block steps the basis first has room for; it doubles when a cycle needs more, so a system that
// converges in a few steps does not hold restart x p x n values (nor a (restart p)^2 Hessenberg).
constexpr Index initial_capacity = 16;

void grow_with_zeros(MatrixXc& a, Index rows, Index cols) {
  const Index r0 = a.rows(), c0 = a.cols();
  a.conservativeResize(rows, cols);
  a.bottomRows(rows - r0).setZero();
  a.rightCols(cols - c0).topRows(r0).setZero();
}

}  // namespace

GmresReport block_gmres(const LinearOperator& a, const LinearOperator& preconditioner, const MatrixXc& b,
                        MatrixXc& x, const GmresOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  detail::check_krylov_input(a, b, x, options);
  // No room for even two blocks of directions in C^n: one basis per column.
  if (2 * b.cols() > b.rows()) return gmres(a, preconditioner, b, x, options);
  const Index n = b.rows();
  const bool preconditioned = static_cast<bool>(preconditioner);
  const Index m = options.restart;

  GmresReport report;
  report.columns.resize(static_cast<std::size_t>(b.cols()));
  // The columns with a nonzero right-hand side, their norms, and their residuals b - A x.
  std::vector<Index> live;
  std::vector<double> b_norm;
  for (Index c = 0; c < b.cols(); ++c) {
    const double norm = b.col(c).norm();
    if (norm == 0.0) {
      x.col(c).setZero();
      report.columns[static_cast<std::size_t>(c)].converged = true;
      continue;
    }
    live.push_back(c);
    b_norm.push_back(norm);
  }
  MatrixXc residual = detail::initial_residuals(a, b, x, live, report.block_applications);

  std::vector<std::size_t> active(live.size());
  for (std::size_t k = 0; k < live.size(); ++k) active[k] = k;
  MatrixXc v;  // the block basis, grown as the cycle needs it (at most n x (m + 1) p)
  while (!active.empty()) {
    // True-residual test; the columns that go on form the next cycle's block.
    std::vector<std::size_t> cycle;
    int budget = options.max_iterations;
    for (const std::size_t k : active) {
      ColumnReport& rep = report.columns[static_cast<std::size_t>(live[k])];
      rep.relative_residual = residual.col(static_cast<Index>(k)).norm() / b_norm[k];
      if (rep.relative_residual <= options.tolerance) {
        rep.converged = true;
        continue;
      }
      if (rep.iterations >= options.max_iterations) continue;
      budget = std::min(budget, options.max_iterations - rep.iterations);
      cycle.push_back(k);
    }
    if (cycle.empty()) break;
    const auto p = static_cast<Index>(cycle.size());
    // The block space cannot outgrow C^n: (steps + 1) p <= n (>= 1 step since 2 p <= n).
    const Index steps_max = std::min<Index>({m, budget, n / p - 1});

    // R = V_0 S: the block Krylov space starts from the residuals' span.
    MatrixXc r0(n, p);
    for (Index q = 0; q < p; ++q) r0.col(q) = residual.col(static_cast<Index>(cycle[static_cast<std::size_t>(q)]));
    Index capacity = std::min<Index>(steps_max, initial_capacity);
    v.resize(n, (capacity + 1) * p);
    MatrixXc h = MatrixXc::Zero((capacity + 1) * p, capacity * p);  // block Hessenberg, rotated in place
    MatrixXc g = MatrixXc::Zero((capacity + 1) * p, p);             // rotated [S; 0]
    {
      MatrixXc none(0, 0);
      MatrixXc s(p, p);
      orthonormalize(r0, v.leftCols(0), none, v.leftCols(p), s);
      g.topRows(p) = s;
    }
    std::vector<detail::GivensRotation> rotations;
    Index steps = 0;
    for (Index j = 0; j < steps_max; ++j) {
      if (j == capacity) {
        capacity = std::min<Index>(steps_max, 2 * capacity);
        v.conservativeResize(n, (capacity + 1) * p);
        grow_with_zeros(h, (capacity + 1) * p, capacity * p);
        grow_with_zeros(g, (capacity + 1) * p, p);
      }
      const MatrixXc block = v.middleCols(j * p, p);
      MatrixXc z;
      if (preconditioned) detail::apply_checked(preconditioner, block, z, "the preconditioner");
      MatrixXc w;
      detail::apply_checked(a, preconditioned ? z : block, w, "the operator A");
      ++report.block_applications;

      // Block CGS2 against the basis so far, then the QR of what is left.
      const auto basis = v.leftCols((j + 1) * p);
      auto hj = h.block(0, j * p, (j + 1) * p, p);
      hj.noalias() = basis.adjoint() * w;
      w.noalias() -= basis * hj;
      const MatrixXc correction = basis.adjoint() * w;
      w.noalias() -= basis * correction;
      hj += correction;
      MatrixXc sub(p, p);
      orthonormalize(w, basis, hj, v.middleCols((j + 1) * p, p), sub);
      h.block((j + 1) * p, j * p, p, p) = sub;

      // Bring the new block column to upper-triangular form: the earlier rotations, then p
      // rotations per column from the bottom of its band up.
      for (Index c = 0; c < p; ++c) {
        auto col = h.col(j * p + c);
        for (const detail::GivensRotation& rot : rotations) rot.apply(col);
      }
      for (Index c = 0; c < p; ++c) {
        const Index k = j * p + c;
        for (Index i = k + p; i > k; --i) {
          const detail::GivensRotation rot = detail::givens_zeroing(i - 1, h(i - 1, k), h(i, k));
          for (Index cc = c; cc < p; ++cc) rot.apply(h.col(j * p + cc));
          for (Index q = 0; q < p; ++q) rot.apply(g.col(q));
          h(i, k) = 0.0;
          rotations.push_back(rot);
        }
      }
      steps = j + 1;
      for (const std::size_t k : cycle) ++report.columns[static_cast<std::size_t>(live[k])].iterations;

      // The residual of column q is the part of g below the triangular rows.
      bool all_met = true;
      for (Index q = 0; q < p; ++q) {
        const double estimate = g.col(q).segment(steps * p, p).norm() / b_norm[cycle[static_cast<std::size_t>(q)]];
        all_met = all_met && estimate <= options.tolerance;
      }
      if (all_met) break;
    }

    // x += M^{-1} V Y with (upper-triangular H) Y = g.
    const Index s = steps * p;
    const MatrixXc y = h.topLeftCorner(s, s).triangularView<Eigen::Upper>().solve(g.topRows(s));
    const MatrixXc update = v.leftCols(s) * y;
    MatrixXc correction;
    if (preconditioned) detail::apply_checked(preconditioner, update, correction, "the preconditioner");
    const MatrixXc& dx = preconditioned ? correction : update;
    std::vector<Index> x_columns;
    for (const std::size_t k : cycle) x_columns.push_back(live[k]);
    detail::update_and_refresh(a, b, dx, x_columns, cycle, x, residual, report.block_applications);
    active = std::move(cycle);
  }

  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace seakeep::linalg
