// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Dense LU factorization with partial pivoting through LAPACK (dgetrf/zgetrf, then
/// dgetrs/zgetrs), multithreaded by OpenBLAS. Factor once, solve many right-hand sides: the panel
/// matrices do not depend on the problem j, only the right-hand sides do.

#pragma once

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace seakeep {

template <class Scalar>
class DenseLu {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// Factors the square matrix `a`. Throws ConvergenceError when it is exactly singular (LAPACK
  /// info > 0), naming the zero pivot, and InputError when it is not square or not finite.
  explicit DenseLu(Matrix a);

  /// Solves A X = B for the columns of B.
  [[nodiscard]] Matrix solve(const Matrix& b) const;

  /// Reciprocal condition number estimate in the 1-norm (LAPACK gecon).
  [[nodiscard]] double reciprocal_condition() const;

  [[nodiscard]] Eigen::Index size() const { return lu_.rows(); }

 private:
  Matrix lu_;
  std::vector<int> pivots_;
  double norm1_ = 0.0;
};

extern template class DenseLu<double>;
extern template class DenseLu<std::complex<double>>;

/// Below this reciprocal condition number a double-precision solve keeps fewer than three
/// correct digits: the system is numerically singular. Panel systems that are well posed stay
/// near 1e-3 (measured on the steady Neumann-Kelvin systems); the near-singular ones found were
/// at 1e-15 to 1e-19 (docs/validation.md, thin ships).
inline constexpr double numerically_singular_rcond = 1e-13;

/// Throws ConvergenceError (residual() = the reciprocal condition number) when `lu` is
/// numerically singular, with `what` naming the system in the message.
template <class Scalar>
void require_regular(const DenseLu<Scalar>& lu, const std::string& what);

extern template void require_regular(const DenseLu<double>&, const std::string&);
extern template void require_regular(const DenseLu<std::complex<double>>&, const std::string&);

}  // namespace seakeep
