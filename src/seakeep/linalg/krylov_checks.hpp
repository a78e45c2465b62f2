// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The input checks and the checked operator application shared by the Krylov solvers
/// (gmres.hpp, block_gmres.hpp). Internal to linalg.

#pragma once

#include "seakeep/linalg/gmres.hpp"

namespace seakeep::linalg::detail {

/// Checks A, the options, b and the guess x (resized to zero when empty); throws InputError
/// naming the fault.
void check_krylov_input(const LinearOperator& a, const MatrixXc& b, MatrixXc& x, const GmresOptions& options);

/// out = op(in); throws InputError when op returns a block of the wrong size or non-finite values.
void apply_checked(const LinearOperator& op, const MatrixXc& in, MatrixXc& out, const char* what);

}  // namespace seakeep::linalg::detail
