// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// What the Krylov solvers share: the input checks, the checked operator application and the
/// initial residuals (gmres.hpp, block_gmres.hpp). Internal to linalg.

#pragma once

#include "seakeep/linalg/gmres.hpp"

#include <vector>

namespace seakeep::linalg::detail {

/// Checks A, the options, b and the guess x (resized to zero when empty); throws InputError
/// naming the fault.
void check_krylov_input(const LinearOperator& a, const MatrixXc& b, MatrixXc& x, const GmresOptions& options);

/// out = op(in); throws InputError when op returns a block of the wrong size or non-finite values.
void apply_checked(const LinearOperator& op, const MatrixXc& in, MatrixXc& out, const char* what);

/// residual.col(k) = b.col(columns[k]) - A x.col(columns[k]), applying A once to the columns whose
/// guess is not zero (counted in `applications`).
[[nodiscard]] MatrixXc initial_residuals(const LinearOperator& a, const MatrixXc& b, const MatrixXc& x,
                                         const std::vector<Eigen::Index>& columns, int& applications);

}  // namespace seakeep::linalg::detail
