// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include <complex>
#define lapack_complex_double std::complex<double>
#define lapack_complex_float std::complex<float>

#include "seakeep/core/dense_lu.hpp"

#include "seakeep/core/error.hpp"

#include <lapacke.h>

#include <sstream>
#include <string>
#include <type_traits>

namespace seakeep {

namespace {

template <class Scalar>
lapack_int getrf(lapack_int n, Scalar* a, lapack_int* ipiv) {
  if constexpr (std::is_same_v<Scalar, double>) return LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, ipiv);
  else return LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, a, n, ipiv);
}

template <class Scalar>
lapack_int getrs(lapack_int n, lapack_int nrhs, const Scalar* a, const lapack_int* ipiv, Scalar* b) {
  if constexpr (std::is_same_v<Scalar, double>) return LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, nrhs, a, n, ipiv, b, n);
  else return LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, nrhs, a, n, ipiv, b, n);
}

template <class Scalar>
lapack_int gecon(lapack_int n, const Scalar* a, double anorm, double* rcond) {
  if constexpr (std::is_same_v<Scalar, double>) return LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', n, a, n, anorm, rcond);
  else return LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', n, a, n, anorm, rcond);
}

}  // namespace

template <class Scalar>
DenseLu<Scalar>::DenseLu(Matrix a) : lu_(std::move(a)) {
  SEAKEEP_REQUIRE(lu_.rows() == lu_.cols(), "LU needs a square matrix, got " << lu_.rows() << " x " << lu_.cols());
  SEAKEEP_REQUIRE(lu_.allFinite(), "the " << lu_.rows() << " x " << lu_.cols() << " panel matrix has non-finite entries");
  const auto n = static_cast<lapack_int>(lu_.rows());
  pivots_.assign(static_cast<std::size_t>(n), 0);
  norm1_ = lu_.cwiseAbs().colwise().sum().maxCoeff();
  if (n == 0) return;
  const lapack_int info = getrf<Scalar>(n, lu_.data(), pivots_.data());
  if (info > 0)
    throw ConvergenceError("the " + std::to_string(n) + " x " + std::to_string(n) + " panel matrix is singular (zero pivot " +
                               std::to_string(info) + "): check the mesh for duplicate or overlapping panels",
                           0, 0.0);
  if (info < 0) throw Error("LAPACK getrf: illegal argument " + std::to_string(-info));
}

template <class Scalar>
typename DenseLu<Scalar>::Matrix DenseLu<Scalar>::solve(const Matrix& b) const {
  SEAKEEP_REQUIRE(b.rows() == lu_.rows(), "right-hand side has " << b.rows() << " rows for a " << lu_.rows() << " system");
  Matrix x = b;
  if (lu_.rows() == 0 || b.cols() == 0) return x;
  const lapack_int info = getrs<Scalar>(static_cast<lapack_int>(lu_.rows()), static_cast<lapack_int>(b.cols()), lu_.data(),
                                        pivots_.data(), x.data());
  if (info != 0) throw Error("LAPACK getrs failed with info " + std::to_string(info));
  return x;
}

template <class Scalar>
double DenseLu<Scalar>::reciprocal_condition() const {
  if (lu_.rows() == 0) return 1.0;
  double rcond = 0.0;
  const lapack_int info = gecon<Scalar>(static_cast<lapack_int>(lu_.rows()), lu_.data(), norm1_, &rcond);
  if (info != 0) throw Error("LAPACK gecon failed with info " + std::to_string(info));
  return rcond;
}

template class DenseLu<double>;
template class DenseLu<std::complex<double>>;

template <class Scalar>
void require_regular(const DenseLu<Scalar>& lu, const std::string& what) {
  const double rcond = lu.reciprocal_condition();
  if (rcond < numerically_singular_rcond) {
    std::ostringstream message;
    message << what << " is numerically singular (reciprocal condition number " << rcond << " < "
            << numerically_singular_rcond << "): its solution would carry no correct digits; change the grid "
            << "density or extent";
    throw ConvergenceError(message.str(), 0, rcond);
  }
}

template void require_regular(const DenseLu<double>&, const std::string&);
template void require_regular(const DenseLu<std::complex<double>>&, const std::string&);

}  // namespace seakeep
