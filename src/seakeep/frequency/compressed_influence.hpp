// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The Rankine solver's influence blocks as two hierarchical matrices (influence/compressed_blocks.hpp)
/// over the columns [hull panels, free-surface panels], both parities in each:
///   hull rows (collocation points or panel averages, fluid side): Kn, K0, K1x, K1y, K1z
///   free-surface rows (RankineSolver::surface_points, z = 0-):    K1z, K0, K1x, K2xx, and with
///                                                                 lateral flow K1y, K2xy, K2yy
/// with the products by complex source strengths that the matrix-free solver and the force and
/// elevation integrals need, and the exact entries of any sub-block for the preconditioner.
/// Built once per speed, as the dense blocks. Frame and units: those of influence_blocks.hpp.

#pragma once

#include "seakeep/hmatrix/hmatrix.hpp"
#include "seakeep/influence/compressed_blocks.hpp"
#include "seakeep/mesh/panel_mesh.hpp"

#include <Eigen/Core>

#include <complex>
#include <span>
#include <vector>

namespace seakeep::frequency {

class CompressedInfluence {
 public:
  using Quantity = influence::Quantity;
  using MatrixXc = Eigen::MatrixXcd;

  /// @param hull_targets    the hull rows (with their normals)
  /// @param surface_points  the free-surface rows
  /// @param gradient        K2xx is needed (U > 0)
  /// @param lateral         the y-derivative blocks are needed (double body)
  CompressedInfluence(const mesh::PanelMesh& hull, const mesh::PanelMesh& surface, influence::TargetSet hull_targets,
                      std::span<const Eigen::Vector3d> surface_points, bool gradient, bool lateral,
                      const hmatrix::HMatrixOptions& options, std::size_t leaf_size);

  /// K_q sigma on the hull rows (parity 0 even, 1 odd) for each quantity of `which`.
  [[nodiscard]] std::vector<MatrixXc> hull_products(int parity, std::span<const Quantity> which, const MatrixXc& sigma) const;
  /// K_q sigma on the free-surface rows.
  [[nodiscard]] std::vector<MatrixXc> surface_products(int parity, std::span<const Quantity> which,
                                                       const MatrixXc& sigma) const;
  /// Exact entries (as the dense path) of every component, both parities: out[c](a, b) =
  /// K_c(rows[a], cols[b]), c = hull_component / surface_component(parity, q).
  void hull_entries(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols,
                    std::vector<Eigen::MatrixXd>& out) const;
  void surface_entries(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols,
                       std::vector<Eigen::MatrixXd>& out) const;
  [[nodiscard]] int hull_component(int parity, Quantity q) const { return hull_entries_.component(parity, q); }
  [[nodiscard]] int surface_component(int parity, Quantity q) const { return surface_entries_.component(parity, q); }
  /// Whether the free-surface rows hold quantity q.
  [[nodiscard]] bool has(Quantity q) const { return surface_entries_.holds(q); }
  [[nodiscard]] const hmatrix::HMatrix& hull_matrix() const { return hull_; }
  [[nodiscard]] const hmatrix::HMatrix& surface_matrix() const { return surface_; }
  [[nodiscard]] const hmatrix::HMatrixStats& hull_stats() const { return hull_.stats(); }
  [[nodiscard]] const hmatrix::HMatrixStats& surface_stats() const { return surface_.stats(); }
  [[nodiscard]] std::size_t bytes() const { return hull_.stats().bytes() + surface_.stats().bytes(); }
  /// Bounding boxes of the unknowns' panels (hull, then free surface), for grouping them.
  [[nodiscard]] std::vector<hmatrix::Box> column_boxes() const { return surface_entries_.column_boxes(); }

 private:
  influence::ParityBlockEntries hull_entries_, surface_entries_;
  hmatrix::HMatrix hull_, surface_;
};

}  // namespace seakeep::frequency
