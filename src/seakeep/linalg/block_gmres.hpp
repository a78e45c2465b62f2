// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Right-preconditioned restarted block GMRES: all right-hand sides share one block Krylov space
/// span{R, (A M^{-1}) R, (A M^{-1})^2 R, ...} of the residual block R (Saad 2003, "Iterative
/// methods for sparse linear systems", 2nd ed., §6.12, block Arnoldi; Gutknecht 2007 for the
/// block least-squares problem).
///
/// Why: the Rankine free-surface systems of one frequency (radiation modes and waves of one
/// parity) share their slow modes, the wave patterns the near-field preconditioner does not
/// capture. With a basis per column (linalg/gmres.hpp) every column has to find them; here each
/// block step adds p directions for all p columns (docs/theory/fast-solvers.md has the measured
/// iteration counts).
///
/// Memory: n x p x (steps + 1) complex values for the basis, steps <= restart (grown as needed).

#pragma once

#include "seakeep/linalg/gmres.hpp"

namespace seakeep::linalg {

/// Block GMRES with the contract of `gmres` (same options, report and checks): x holds the initial
/// guess on entry and the solution on exit; a zero column of b gives a zero column of x, converged,
/// 0 iterations; non-convergence is reported, not thrown. `restart` counts block steps. A cycle
/// ends when every column's residual estimate reaches the tolerance, after `restart` block steps,
/// or when the iteration budget is spent; the true residuals are then evaluated and the columns
/// still above the tolerance start the next cycle together. Every column of a cycle is credited
/// with its block steps. A cycle holds at most n / p - 1 block steps (the space cannot outgrow
/// C^n); with more than n / 2 right-hand sides, `gmres` solves them.
GmresReport block_gmres(const LinearOperator& a, const LinearOperator& preconditioner, const MatrixXc& b,
                        MatrixXc& x, const GmresOptions& options = {});

}  // namespace seakeep::linalg
