// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/krylov_common.hpp"

#include "seakeep/core/error.hpp"

#include <cmath>
#include <cstddef>

namespace seakeep::linalg::detail {

void check_krylov_input(const LinearOperator& a, const MatrixXc& b, MatrixXc& x, const GmresOptions& options) {
  SEAKEEP_REQUIRE(static_cast<bool>(a), "gmres: the operator A is empty");
  SEAKEEP_REQUIRE(std::isfinite(options.tolerance) && options.tolerance > 0.0,
                  "gmres: tolerance must be finite and > 0, got " << options.tolerance);
  SEAKEEP_REQUIRE(options.restart >= 1, "gmres: restart must be >= 1, got " << options.restart);
  SEAKEEP_REQUIRE(options.max_iterations >= 0,
                  "gmres: max_iterations must be >= 0, got " << options.max_iterations);
  SEAKEEP_REQUIRE(b.allFinite(), "gmres: the right-hand side has non-finite entries");
  if (x.size() == 0) {
    x = MatrixXc::Zero(b.rows(), b.cols());
  } else {
    SEAKEEP_REQUIRE(x.rows() == b.rows() && x.cols() == b.cols(),
                    "gmres: the initial guess is " << x.rows() << " x " << x.cols()
                                                   << ", the right-hand side " << b.rows() << " x " << b.cols());
    SEAKEEP_REQUIRE(x.allFinite(), "gmres: the initial guess has non-finite entries");
  }
}

void apply_checked(const LinearOperator& op, const MatrixXc& in, MatrixXc& out, const char* what) {
  op(in, out);
  SEAKEEP_REQUIRE(out.rows() == in.rows() && out.cols() == in.cols(),
                  "gmres: " << what << " returned a " << out.rows() << " x " << out.cols()
                            << " block for a " << in.rows() << " x " << in.cols() << " input");
  SEAKEEP_REQUIRE(out.allFinite(), "gmres: " << what << " returned non-finite values");
}

MatrixXc initial_residuals(const LinearOperator& a, const MatrixXc& b, const MatrixXc& x,
                           const std::vector<Eigen::Index>& columns, int& applications) {
  using Eigen::Index;
  MatrixXc residual(b.rows(), static_cast<Index>(columns.size()));
  std::vector<std::size_t> guessed;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    residual.col(static_cast<Index>(k)) = b.col(columns[k]);
    if (!x.col(columns[k]).isZero(0.0)) guessed.push_back(k);
  }
  if (guessed.empty()) return residual;
  MatrixXc block(b.rows(), static_cast<Index>(guessed.size()));
  for (std::size_t q = 0; q < guessed.size(); ++q) block.col(static_cast<Index>(q)) = x.col(columns[guessed[q]]);
  MatrixXc ax;
  apply_checked(a, block, ax, "the operator A");
  ++applications;
  for (std::size_t q = 0; q < guessed.size(); ++q)
    residual.col(static_cast<Index>(guessed[q])) -= ax.col(static_cast<Index>(q));
  return residual;
}

GivensRotation givens_zeroing(Eigen::Index row, std::complex<double> a, std::complex<double> b) {
  const double t = std::hypot(std::abs(a), std::abs(b));
  if (t == 0.0) return {row, 1.0, 0.0};
  const std::complex<double> phase = std::abs(a) == 0.0 ? std::complex<double>(1.0) : a / std::abs(a);
  return {row, std::abs(a) / t, phase * std::conj(b) / t};
}

void update_and_refresh(const LinearOperator& a, const MatrixXc& b, const MatrixXc& dx,
                        const std::vector<Eigen::Index>& x_columns, const std::vector<std::size_t>& residual_columns,
                        MatrixXc& x, MatrixXc& residual, int& applications) {
  using Eigen::Index;
  MatrixXc xs(x.rows(), dx.cols());
  for (Index q = 0; q < dx.cols(); ++q) {
    const Index c = x_columns[static_cast<std::size_t>(q)];
    x.col(c) += dx.col(q);
    xs.col(q) = x.col(c);
  }
  MatrixXc ax;
  apply_checked(a, xs, ax, "the operator A");
  ++applications;
  for (Index q = 0; q < dx.cols(); ++q)
    residual.col(static_cast<Index>(residual_columns[static_cast<std::size_t>(q)])) =
        b.col(x_columns[static_cast<std::size_t>(q)]) - ax.col(q);
}

}  // namespace seakeep::linalg::detail
