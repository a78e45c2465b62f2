// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/krylov_checks.hpp"

#include "seakeep/core/error.hpp"

#include <cmath>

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

}  // namespace seakeep::linalg::detail
