// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// A two-level preconditioner: a coarse-space correction with a Galerkin coarse operator,
/// followed by a one-level preconditioner (the smoother S^{-1}) on what the coarse space leaves:
///   M^{-1} v = Q v + S^{-1} (v - A Q v),   Q = P (P^T A P)^{-1} P^T,
/// the "A-DEF1" form of Tang, Nabben, Vuik & Erlangga (J. Sci. Comput. 39, 2009, 340-370). P is
/// piecewise constant: unknown j belongs to aggregate aggregate[j], (P c)_j = c_{aggregate[j]},
/// and P^T sums over each aggregate. Given A P (n x m, dense), one application costs one product
/// by A P, one coarse LU solve and one smoother application, and no application of A.
///
/// Why: GMRES preconditioned by a local (near-field) factorization alone spends its iterations
/// on the modes the factorization misses, the long waves (docs/theory/fast-solvers.md); the
/// coarse space resolves them exactly (M^{-1} A P = P), whatever the fine spacing.

#pragma once

#include "seakeep/linalg/gmres.hpp"
#include "seakeep/linalg/preconditioners.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace seakeep::linalg {

class TwoLevelPreconditioner {
 public:
  using Index = Eigen::Index;

  /// @param aggregate  aggregate of each unknown, every aggregate 0..m-1 holding at least one
  /// @param ap         A P: n x m, m = the number of aggregates
  /// @param smoother   S^{-1} (for instance a near-field incomplete LU)
  /// @throws InputError for a map that does not match `ap`, an empty aggregate, non-finite
  ///         entries, or a numerically singular coarse matrix P^T A P.
  TwoLevelPreconditioner(std::vector<Index> aggregate, MatrixXc ap, LinearOperator smoother);

  /// y = M^{-1} x for the columns of x (n x r).
  void apply(const MatrixXc& x, MatrixXc& y) const;
  /// M^{-1} as a LinearOperator sharing this object's data.
  [[nodiscard]] LinearOperator linear_operator() const;

  [[nodiscard]] Index size() const;
  [[nodiscard]] Index coarse_size() const;
  /// The coarse LU: its time and storage (A P included in bytes).
  [[nodiscard]] const FactorizationReport& factorization() const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace seakeep::linalg
