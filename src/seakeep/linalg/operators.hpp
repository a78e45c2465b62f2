// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// LinearOperators over explicit matrices: a dense or sparse A as the y = A x callback of gmres()
/// (tests, benchmarks, small problems, and the near-field part of a compressed operator).

#pragma once

#include "seakeep/linalg/gmres.hpp"

#include <Eigen/SparseCore>

#include <complex>

namespace seakeep::linalg {

/// y = A x; the operator owns (a shared copy of) the matrix.
[[nodiscard]] LinearOperator dense_operator(MatrixXc a);
/// y = S x; the operator owns (a shared copy of) the matrix.
[[nodiscard]] LinearOperator sparse_operator(Eigen::SparseMatrix<std::complex<double>> s);

}  // namespace seakeep::linalg
