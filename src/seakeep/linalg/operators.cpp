// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/operators.hpp"

#include "seakeep/core/error.hpp"

#include <memory>
#include <utility>

namespace seakeep::linalg {

// The matrices sit behind a shared_ptr so that copying the std::function does not copy them.

LinearOperator dense_operator(MatrixXc a) {
  auto m = std::make_shared<const MatrixXc>(std::move(a));
  return [m](const MatrixXc& x, MatrixXc& y) {
    SEAKEEP_REQUIRE(x.rows() == m->cols(), "dense_operator: a block of " << x.rows() << " rows for a "
                                                                         << m->rows() << " x " << m->cols() << " matrix");
    y = *m * x;  // through a temporary: y may alias x
  };
}

LinearOperator sparse_operator(Eigen::SparseMatrix<std::complex<double>> s) {
  auto m = std::make_shared<const Eigen::SparseMatrix<std::complex<double>>>(std::move(s));
  return [m](const MatrixXc& x, MatrixXc& y) {
    SEAKEEP_REQUIRE(x.rows() == m->cols(), "sparse_operator: a block of " << x.rows() << " rows for a "
                                                                          << m->rows() << " x " << m->cols() << " matrix");
    y = *m * x;
  };
}

}  // namespace seakeep::linalg
