// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Preconditioners for gmres(): each applies M^{-1} to a block of vectors and hands itself out as
/// a LinearOperator. BlockJacobi factors dense diagonal blocks A(set, set) of a partition of the
/// unknowns; SparseLuPreconditioner and IncompleteLutPreconditioner factor a sparse matrix (for
/// instance the near-field part of a compressed operator) exactly or incompletely.
///
/// The objects are cheap to copy (the factors are shared), and the LinearOperator they return
/// keeps the factors alive on its own.

#pragma once

#include "seakeep/linalg/gmres.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <complex>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace seakeep::linalg {

using SparseMatrixXc = Eigen::SparseMatrix<std::complex<double>>;

/// What a factorization cost.
struct FactorizationReport {
  double seconds = 0;               ///< wall-clock time of the factorization [s]
  std::int64_t factor_nonzeros = 0; ///< stored entries of the factors (L and U together)
  std::int64_t bytes = 0;           ///< approximate memory of the factors [bytes]
};

/// M = block diagonal of A over a partition of 0..n-1 into index sets; M^{-1} is applied by one
/// dense LU (partial pivoting) per block, blocks in parallel with OpenMP.
class BlockJacobi {
 public:
  using Index = Eigen::Index;
  /// Returns the dense block A(set, set), rows and columns in the order of `set`.
  using BlockCallback = std::function<MatrixXc(std::span<const Index> set)>;

  /// `sets` must partition 0..n-1 (every index exactly once; sets not empty). The callback is
  /// called once per set, in order, from the calling thread (it need not be thread-safe); the
  /// factorizations then run in parallel. Throws InputError for a bad partition, a block of the
  /// wrong size or with non-finite entries, or an exactly singular block.
  BlockJacobi(Index n, std::vector<std::vector<Index>> sets, const BlockCallback& block);
  /// The same with the blocks given: blocks[k] = A(sets[k], sets[k]).
  BlockJacobi(Index n, std::vector<std::vector<Index>> sets, std::vector<MatrixXc> blocks);

  /// y = M^{-1} x for the columns of x (x: n x r).
  void apply(const MatrixXc& x, MatrixXc& y) const;
  /// M^{-1} as a LinearOperator sharing these factors.
  [[nodiscard]] LinearOperator linear_operator() const;

  [[nodiscard]] Index size() const;
  [[nodiscard]] std::size_t n_blocks() const;
  [[nodiscard]] const FactorizationReport& factorization() const;

  /// Consecutive index sets of `block_size` (the last one shorter): 0..b-1, b..2b-1, ...
  [[nodiscard]] static std::vector<std::vector<Index>> contiguous_sets(Index n, Index block_size);

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

/// M = S, a sparse matrix, factored exactly by Eigen::SparseLU with COLAMD column ordering.
class SparseLuPreconditioner {
 public:
  /// Throws InputError when `s` is not square, not finite, or the factorization fails (singular).
  explicit SparseLuPreconditioner(const SparseMatrixXc& s);

  void apply(const MatrixXc& x, MatrixXc& y) const;
  [[nodiscard]] LinearOperator linear_operator() const;
  [[nodiscard]] Eigen::Index size() const;
  /// factor_nonzeros = nnz(L) + nnz(U) as counted by SparseLU (supernodal storage).
  [[nodiscard]] const FactorizationReport& factorization() const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

struct IncompleteLutOptions {
  /// Entries below drop_tolerance x (the norm of the current row of S) are dropped; a zero pivot
  /// is replaced by sqrt(drop_tolerance) x that norm (Eigen's rule), so ILUT does not fail on it.
  double drop_tolerance = 1e-4;
  /// Keeps about fill_factor x (mean nonzeros per row of S) / 2 entries per row in L, as many in U.
  int fill_factor = 10;
};

/// M = L U, an incomplete LU with dual threshold of a sparse matrix (Eigen::IncompleteLUT, Saad's
/// ILUT; no pivoting, rows reordered by AMD on the pattern of S + S^T).
class IncompleteLutPreconditioner {
 public:
  /// Throws InputError when `s` is not square or not finite, the options are out of range, or
  /// the factorization fails.
  explicit IncompleteLutPreconditioner(const SparseMatrixXc& s, const IncompleteLutOptions& options = {});

  void apply(const MatrixXc& x, MatrixXc& y) const;
  [[nodiscard]] LinearOperator linear_operator() const;
  [[nodiscard]] Eigen::Index size() const;
  /// factor_nonzeros = stored entries of the combined L\U factor.
  [[nodiscard]] const FactorizationReport& factorization() const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace seakeep::linalg
