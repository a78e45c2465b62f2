// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/gmres.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/linalg/krylov_common.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>

namespace seakeep::linalg {

namespace {

using Complex = std::complex<double>;
using Eigen::Index;

// Krylov state of one right-hand side within a restart cycle.
struct Column {
  Index index = 0;       // column of b and x
  double b_norm = 0.0;   // ||b_c||
  MatrixXc v;            // n x (m + 1) orthonormal basis
  MatrixXc h;            // (m + 1) x m Hessenberg matrix, rotated to upper triangular in place
  Eigen::VectorXd c;     // Givens cosines
  Eigen::VectorXcd s;    // Givens sines
  Eigen::VectorXcd g;    // rotated beta e1; |g(j + 1)| is the residual norm after step j
  int steps = 0;         // Krylov steps of the current cycle that enter the update
  bool done = false;     // the current cycle has ended for this column
};

// One Arnoldi step j for column `col` with w = A M^{-1} v_j: CGS2 against v_0..v_j (two passes
// keep the basis orthogonal to rounding even when w is nearly in its span, at BLAS-2 speed), then
// the previous rotations and a new one on column j of H. Returns the residual estimate |g(j+1)|.
// Does not throw (it runs inside a parallel loop).
double arnoldi_step(Column& col, Index j, Eigen::Ref<Eigen::VectorXcd> w) {
  const double w_norm0 = w.norm();
  const auto basis = col.v.leftCols(j + 1);
  Eigen::VectorXcd hcol = basis.adjoint() * w;
  w.noalias() -= basis * hcol;
  const Eigen::VectorXcd correction = basis.adjoint() * w;
  w.noalias() -= basis * correction;
  hcol += correction;
  const double h_next = w.norm();
  col.h.col(j).head(j + 1) = hcol;
  col.h(j + 1, j) = h_next;
  // Lucky breakdown: w lies in the span of the basis (to rounding), the Krylov space is invariant
  // and the least-squares solution below is exact; v_{j+1} is never used.
  const bool breakdown = !(h_next > 8.0 * std::numeric_limits<double>::epsilon() * w_norm0);
  if (!breakdown) col.v.col(j + 1) = w / h_next;

  for (Index i = 0; i < j; ++i) detail::GivensRotation{i, col.c(i), col.s(i)}.apply(col.h.col(j));
  const Complex a = col.h(j, j);
  const Complex b = col.h(j + 1, j);
  if (std::abs(a) == 0.0 && std::abs(b) == 0.0) {
    // A M^{-1} is singular on the Krylov space: keep the steps before this one.
    col.steps = static_cast<int>(j);
    col.done = true;
    return std::abs(col.g(j));
  }
  const detail::GivensRotation rot = detail::givens_zeroing(j, a, b);
  col.c(j) = rot.c;
  col.s(j) = rot.s;
  rot.apply(col.h.col(j));
  col.h(j + 1, j) = 0.0;
  rot.apply(col.g);  // g(j + 1) was 0
  col.steps = static_cast<int>(j + 1);
  if (breakdown) col.done = true;
  return std::abs(col.g(j + 1));
}

}  // namespace

bool GmresReport::converged() const {
  return std::all_of(columns.begin(), columns.end(), [](const ColumnReport& c) { return c.converged; });
}

int GmresReport::max_iterations() const {
  int most = 0;
  for (const auto& c : columns) most = std::max(most, c.iterations);
  return most;
}

double GmresReport::max_residual() const {
  double most = 0.0;
  for (const auto& c : columns) most = std::max(most, c.relative_residual);
  return most;
}

GmresReport gmres(const LinearOperator& a, const LinearOperator& preconditioner, const MatrixXc& b,
                  MatrixXc& x, const GmresOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  detail::check_krylov_input(a, b, x, options);
  const Index n = b.rows();
  const Index n_rhs = b.cols();
  const bool preconditioned = static_cast<bool>(preconditioner);
  const Index m = options.restart;

  GmresReport report;
  report.columns.resize(static_cast<std::size_t>(n_rhs));
  std::vector<Column> cols;
  for (Index c = 0; c < n_rhs; ++c) {
    const double norm = b.col(c).norm();
    if (norm == 0.0) {
      x.col(c).setZero();
      report.columns[static_cast<std::size_t>(c)].converged = true;
      continue;
    }
    Column col;
    col.index = c;
    col.b_norm = norm;
    cols.push_back(std::move(col));
  }

  // residual.col(k) = b - A x for cols[k]; only the columns with a nonzero guess need A.
  std::vector<Index> indices;
  for (const Column& col : cols) indices.push_back(col.index);
  MatrixXc residual = detail::initial_residuals(a, b, x, indices, report.block_applications);

  // Indices into cols (and residual) of the columns still being solved.
  std::vector<std::size_t> active(cols.size());
  for (std::size_t k = 0; k < cols.size(); ++k) active[k] = k;

  while (!active.empty()) {
    // True-residual test, then the columns that go on start a cycle from their residual.
    std::vector<std::size_t> cycle;
    for (const std::size_t k : active) {
      Column& col = cols[k];
      ColumnReport& rep = report.columns[static_cast<std::size_t>(col.index)];
      const double beta = residual.col(static_cast<Index>(k)).norm();
      rep.relative_residual = beta / col.b_norm;
      if (rep.relative_residual <= options.tolerance) {
        rep.converged = true;
        continue;
      }
      if (rep.iterations >= options.max_iterations) continue;
      if (col.v.size() == 0) {
        col.v.resize(n, m + 1);
        col.h.resize(m + 1, m);
        col.c.resize(m);
        col.s.resize(m);
        col.g.resize(m + 1);
      }
      col.h.setZero();
      col.g.setZero();
      col.g(0) = beta;
      col.v.col(0) = residual.col(static_cast<Index>(k)) / beta;
      col.steps = 0;
      col.done = false;
      cycle.push_back(k);
    }
    if (cycle.empty()) break;

    std::vector<std::size_t> iterating = cycle;
    for (Index j = 0; j < m && !iterating.empty(); ++j) {
      const auto width = static_cast<Index>(iterating.size());
      MatrixXc block(n, width);
      for (Index q = 0; q < width; ++q) block.col(q) = cols[iterating[static_cast<std::size_t>(q)]].v.col(j);
      MatrixXc z;
      if (preconditioned) detail::apply_checked(preconditioner, block, z, "the preconditioner");
      MatrixXc w;
      detail::apply_checked(a, preconditioned ? z : block, w, "the operator A");
      ++report.block_applications;

      // The columns' orthogonalizations are independent; thread them only when there are ~4e6
      // complex multiply-adds or more (milliseconds): below that, waking the team (worse on a
      // loaded machine) costs more than it saves.
#ifdef SEAKEEP_WITH_OPENMP
      const bool parallel = width > 1 && static_cast<double>(width) * static_cast<double>(n) *
                                                 static_cast<double>(j + 1) >=
                                             1048576.0;
#pragma omp parallel for schedule(static) if (parallel)
#endif
      for (Index q = 0; q < width; ++q) {
        Column& col = cols[iterating[static_cast<std::size_t>(q)]];
        ColumnReport& rep = report.columns[static_cast<std::size_t>(col.index)];
        const double estimate = arnoldi_step(col, j, w.col(q)) / col.b_norm;
        ++rep.iterations;
        if (estimate <= options.tolerance || rep.iterations >= options.max_iterations || j + 1 == m)
          col.done = true;
      }
      std::erase_if(iterating, [&](std::size_t k) { return cols[k].done; });
    }

    // x += M^{-1} V y with H y = g (upper triangular after the rotations), one block for the cycle.
    const auto width = static_cast<Index>(cycle.size());
    MatrixXc update(n, width);
    for (Index q = 0; q < width; ++q) {
      const Column& col = cols[cycle[static_cast<std::size_t>(q)]];
      const Index s = col.steps;
      if (s == 0) {
        update.col(q).setZero();
        continue;
      }
      const Eigen::VectorXcd y =
          col.h.topLeftCorner(s, s).triangularView<Eigen::Upper>().solve(col.g.head(s));
      update.col(q).noalias() = col.v.leftCols(s) * y;
    }
    MatrixXc correction;
    if (preconditioned) detail::apply_checked(preconditioner, update, correction, "the preconditioner");
    const MatrixXc& dx = preconditioned ? correction : update;
    std::vector<Index> x_columns;
    for (const std::size_t k : cycle) x_columns.push_back(cols[k].index);
    detail::update_and_refresh(a, b, dx, x_columns, cycle, x, residual, report.block_applications);
    active = std::move(cycle);
  }

  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace seakeep::linalg
