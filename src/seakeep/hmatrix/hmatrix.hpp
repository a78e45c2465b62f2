// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// A hierarchical matrix (Hackbusch 2015; Bebendorf, "Hierarchical Matrices", Springer 2008) of
/// several real matrices that share their rows and columns: the components K_c, c = 0..C-1 (for
/// the Rankine panels: the potential, velocity and gradient blocks of both y-parities, all given
/// by one panel evaluation). The block tree pairs a row and a column cluster and stops where
///   min(diam(rows), diam(cols)) <= eta * dist(rows, cols)     (admissible: low rank)
/// or at a leaf of either tree (dense). Each admissible block of each component is approximated by
/// adaptive cross approximation with partial pivoting (ACA, Bebendorf 2000) to a relative
/// Frobenius error `tolerance`, then recompressed by QR + SVD. Entries are read only through the
/// caller's BlockEntries, which fills the C components of any sub-block at once.
///
/// Cost: O(n log n) entries and memory for kernels smooth away from the diagonal (1/r and its
/// derivatives). apply() is deterministic: every output row sums its blocks in the same order
/// whatever the number of threads.

#pragma once

#include "seakeep/hmatrix/cluster_tree.hpp"

#include <Eigen/Core>

#include <functional>
#include <span>
#include <vector>

namespace seakeep::hmatrix {

/// Fills out[c](a, b) = K_c(rows[a], cols[b]) for every component c; `out` holds C matrices
/// already sized rows.size() x cols.size(). Called concurrently from several threads.
using BlockEntries =
    std::function<void(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols, std::span<Eigen::MatrixXd> out)>;

struct HMatrixOptions {
  double tolerance = 1e-6;  ///< relative Frobenius error of each low-rank block and component, > 0
  double eta = 2.0;         ///< admissibility parameter, > 0 (smaller: more dense blocks, lower ranks)
  /// Blocks with fewer rows or columns than this stay dense (ACA would not pay off).
  std::size_t min_low_rank_size = 16;
  /// Store the blocks in float (products still in double): half the memory and memory traffic,
  /// for a rounding of each entry by 2^-24 (6e-8) relative, well inside a tolerance >= 1e-6.
  bool single_precision = false;
};

/// Storage and compression figures.
struct HMatrixStats {
  std::size_t dense_blocks = 0;
  std::size_t low_rank_blocks = 0;
  std::size_t dense_entries = 0;     ///< stored dense entries, all components
  std::size_t low_rank_entries = 0;  ///< stored entries of the U and V factors, all components
  std::size_t max_rank = 0;
  double mean_rank = 0.0;            ///< over the low-rank blocks and components
  std::size_t evaluated_entries = 0; ///< entries asked of BlockEntries while building (per component)
  /// Stored doubles over those of the dense matrices (C n_rows n_cols).
  double compression = 0.0;
  std::size_t entry_bytes = 8;       ///< 8 (double) or 4 (single-precision storage)
  [[nodiscard]] std::size_t bytes() const { return entry_bytes * (dense_entries + low_rank_entries); }
};

class HMatrix {
 public:
  /// Builds the blocks of `n_components` matrices rows.n_items() x cols.n_items() (parallel over
  /// the blocks with OpenMP when built with it).
  /// @throws InputError for n_components < 1 or options out of range.
  HMatrix(const ClusterTree& rows, const ClusterTree& cols, int n_components, const BlockEntries& entries,
          const HMatrixOptions& options = {});

  /// y[c] = K_c x for every component (x: n_cols x r, original column order; y[c] resized to
  /// n_rows x r, original row order).
  void apply(const Eigen::MatrixXd& x, std::vector<Eigen::MatrixXd>& y) const;

  /// y[c] = K_c x[c] for the components with x[c] != nullptr (each n_cols x r, the same r); the
  /// others are skipped (y[c] left empty) and cost nothing.
  void apply(std::span<const Eigen::MatrixXd* const> x, std::vector<Eigen::MatrixXd>& y) const;

  /// K_c P for the components listed, where P (n_cols x n_aggregates) sums the columns of each
  /// aggregate: column j of the matrix belongs to aggregate aggregate[j] (0..n_aggregates-1), and
  /// (K_c P)(i, a) = sum of K_c(i, j) over the j of aggregate a. out[k] is n_rows x n_aggregates
  /// (original row order) for component components[k]. Costs about n_rows n_cols rank /
  /// (columns per aggregate) per component, from the stored blocks (the coarse level of a two-level
  /// preconditioner: linalg/two_level.hpp).
  /// @throws InputError for a map of the wrong size, an aggregate out of range, or a bad component.
  void multiply_aggregated(std::span<const Eigen::Index> aggregate, Eigen::Index n_aggregates,
                           std::span<const int> components, std::vector<Eigen::MatrixXd>& out) const;

  /// The dense matrix of component c, from the stored blocks (for tests of small problems).
  [[nodiscard]] Eigen::MatrixXd to_dense(int component) const;

  [[nodiscard]] Eigen::Index n_rows() const { return static_cast<Eigen::Index>(row_order_.size()); }
  [[nodiscard]] Eigen::Index n_cols() const { return static_cast<Eigen::Index>(col_order_.size()); }
  [[nodiscard]] int n_components() const { return n_components_; }
  [[nodiscard]] const HMatrixStats& stats() const { return stats_; }

  /// The dense (inadmissible) blocks, in the original row and column indices: the near field,
  /// for preconditioners. f(rows, cols, blocks) is called once per dense block, blocks[c] of size
  /// rows.size() x cols.size().
  void for_each_dense_block(const std::function<void(std::span<const Eigen::Index>, std::span<const Eigen::Index>,
                                                     std::span<const Eigen::MatrixXd>)>& f) const;

 private:
  struct Block {
    std::size_t row_begin = 0, row_end = 0, col_begin = 0, col_end = 0;  // positions in the orders
    bool low_rank = false;
    std::vector<Eigen::MatrixXd> u;  // per component: m x k (low rank) or the m x n dense block
    std::vector<Eigen::MatrixXd> v;  // per component: k x n (low rank only)
    std::vector<Eigen::MatrixXf> uf, vf;  // the same in single precision (u, v then empty)
    void to_single();
  };
  // f(u or uf of component c), f(v or vf of component c): whichever the block stores.
  template <class F>
  static decltype(auto) with_u(const Block& b, std::size_t c, F&& f) {
    return b.uf.empty() ? f(b.u[c]) : f(b.uf[c]);
  }
  template <class F>
  static decltype(auto) with_v(const Block& b, std::size_t c, F&& f) {
    return b.vf.empty() ? f(b.v[c]) : f(b.vf[c]);
  }
  void partition(const ClusterTree& rows, const ClusterTree& cols, int r, int c);
  // f(begin, len, block index, offset of the leaf in the block) for every row leaf (positions
  // begin..begin+len-1) and every block over it: the leaves in parallel (each owns its rows), the
  // blocks of a leaf in a fixed order, so sums are the same bits on any thread count.
  template <class F>
  void for_each_leaf_block(F&& f) const;

  int n_components_ = 1;
  HMatrixOptions options_;
  std::vector<Eigen::Index> row_order_, col_order_;
  std::vector<Block> blocks_;
  std::vector<std::vector<std::size_t>> leaf_blocks_;  // per row leaf: the blocks over its rows
  std::vector<std::pair<std::size_t, std::size_t>> row_leaves_;  // [begin, end) positions per row leaf
  HMatrixStats stats_;
};

}  // namespace seakeep::hmatrix
