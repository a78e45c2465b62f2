// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// What the Krylov solvers share: the input checks, the checked operator application, the
/// initial residuals, the Givens rotation and the end-of-cycle update (gmres.hpp, block_gmres.hpp). Internal to linalg.

#pragma once

#include "seakeep/linalg/gmres.hpp"

#include <complex>
#include <cstddef>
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

/// A complex Givens rotation of rows (row, row + 1): G = [c s; -conj(s) c], c real.
struct GivensRotation {
  Eigen::Index row = 0;
  double c = 1.0;
  std::complex<double> s = 0.0;

  template <typename Vector>
  void apply(Vector&& v) const {
    const std::complex<double> a = v(row), b = v(row + 1);
    v(row) = c * a + s * b;
    v(row + 1) = -std::conj(s) * a + c * b;
  }
};

/// The rotation of rows (row, row + 1) that zeroes b in (a, b): c = |a|/t, s = (a/|a|) conj(b)/t,
/// t = sqrt(|a|^2 + |b|^2) (the identity when a = b = 0); G (a, b) = ((a/|a|) t, 0).
[[nodiscard]] GivensRotation givens_zeroing(Eigen::Index row, std::complex<double> a, std::complex<double> b);

/// The end of a restart cycle: x.col(x_columns[q]) += dx.col(q), then
/// residual.col(residual_columns[q]) = b.col(x_columns[q]) - A x.col(x_columns[q]) (one application
/// of A, counted in `applications`).
void update_and_refresh(const LinearOperator& a, const MatrixXc& b, const MatrixXc& dx,
                        const std::vector<Eigen::Index>& x_columns, const std::vector<std::size_t>& residual_columns,
                        MatrixXc& x, MatrixXc& residual, int& applications);

}  // namespace seakeep::linalg::detail
