// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Right-preconditioned restarted GMRES for complex, non-Hermitian systems A X = B whose operator
/// is only available as a matrix-free apply of a block of vectors (a compressed dense matrix).
///
/// Each right-hand side has its own Krylov basis (CGS2 orthogonalization, complex Givens
/// rotations), but each iteration applies A and M^{-1} once to the block of columns still
/// iterating, so a blocked (BLAS-3 / compressed) apply is shared by all columns.
///
/// Memory: n x (restart + 1) complex values per right-hand side for the bases.

#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace seakeep::linalg {

using MatrixXc = Eigen::MatrixXcd;

/// y = A x for a block of columns (x: n x r, y resized by the callee to n x r).
using LinearOperator = std::function<void(const MatrixXc& x, MatrixXc& y)>;

struct GmresOptions {
  double tolerance = 1e-8;   ///< relative residual ||b - A x|| / ||b|| per column (true residual, checked at the end)
  int restart = 50;          ///< Krylov vectors before a restart
  int max_iterations = 500;  ///< matvecs per column, all restarts together
};

struct ColumnReport {
  int iterations = 0;              ///< Krylov steps (applications of A M^{-1}) of this column
  double relative_residual = 0;    ///< true ||b - A x|| / ||b|| at exit (0 for a zero column of b)
  bool converged = false;          ///< relative_residual <= tolerance
};

struct GmresReport {
  std::vector<ColumnReport> columns;
  /// How many times A was applied to a block: Krylov steps plus the true-residual evaluations
  /// (one at the start when the initial guess is not zero, one at the end of each restart cycle).
  int block_applications = 0;
  double seconds = 0;  ///< wall-clock time of the solve [s]

  /// True when every column converged (also when there are no columns).
  [[nodiscard]] bool converged() const;
  /// Largest iteration count over the columns (0 when there are none).
  [[nodiscard]] int max_iterations() const;
  /// Largest relative residual over the columns (0 when there are none).
  [[nodiscard]] double max_residual() const;
};

/// Right-preconditioned restarted GMRES (A M^{-1} u = b, x = M^{-1} u), all columns of b at once:
/// each column has its own Krylov basis (CGS2, Givens rotations), but each iteration applies A
/// (and M^{-1}) once to the block of still-unconverged columns, so the matvec cost is shared.
/// x holds the initial guess on entry (resized to zero if empty) and the solution on exit. A zero
/// column of b gives a zero column of x, converged, 0 iterations. Does not throw on
/// non-convergence: the report says so (caller decides); throws InputError for size mismatches,
/// non-finite input or options, or an operator that returns a block of the wrong size or a
/// non-finite block.
///
/// A cycle ends for a column when its Givens residual estimate reaches the tolerance, after
/// `restart` steps, or when its iteration budget is spent; the true residual is then evaluated
/// (one shared block apply), and a column whose true residual is still above the tolerance
/// restarts from it while iterations remain.
GmresReport gmres(const LinearOperator& a, const LinearOperator& preconditioner, const MatrixXc& b,
                  MatrixXc& x, const GmresOptions& options = {});

}  // namespace seakeep::linalg
