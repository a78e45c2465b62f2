// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The influence blocks of influence_blocks.hpp, both y-parities at once, as one hierarchical
/// matrix (hmatrix/hmatrix.hpp) instead of dense matrices: for the large free surfaces where
/// n_targets x n_panels doubles no longer fit. Each entry is computed as the dense assembly
/// computes it (same panels, images, one-sided limit and panel averages), so the near-field
/// blocks equal the dense ones and the far field carries the ACA tolerance only.
///
/// Columns: the panels of one or more port/starboard meshes, concatenated (hull, then free
/// surface). Components: parity-major, c = parity x n_quantities + q, parity 0 the y-even
/// images (panel + mirror), 1 the y-odd (panel - mirror), one panel evaluation serving both.
/// Frame: ship frame (x to the bow, y to port, z up). Units: SI (as influence_blocks.hpp).

#pragma once

#include "seakeep/hmatrix/hmatrix.hpp"
#include "seakeep/influence/source_panel.hpp"
#include "seakeep/mesh/panel_mesh.hpp"

#include <span>
#include <vector>

namespace seakeep::influence {

/// One kind of row: K0, a velocity or gradient component, or the normal velocity n . K1.
enum class Quantity { potential, velocity_x, velocity_y, velocity_z, gradient_xx, gradient_xy, gradient_yy, normal_velocity };

/// Where the rows sample the field: target i is the weighted sum over points first[i] ..
/// first[i+1]-1 (one point of weight 1 for a collocation point, a panel's quadrature for a panel
/// average), with its unit normal (for Quantity::normal_velocity) and bounding box.
struct TargetSet {
  std::vector<Vec3> points;
  std::vector<double> weights;
  std::vector<std::size_t> first{0};
  std::vector<Vec3> normals;
  std::vector<hmatrix::Box> boxes;
  [[nodiscard]] std::size_t size() const { return first.size() - 1; }
};

/// Collocation points (normals may be empty when no row needs them).
[[nodiscard]] TargetSet point_targets(std::span<const Vec3> points, std::span<const Vec3> normals = {});

/// Averages over each panel of `mesh` (mesh/panel_quadrature.hpp), as
/// assemble_panel_averaged_blocks, with the panels' normals.
[[nodiscard]] TargetSet panel_average_targets(const mesh::PanelMesh& mesh);

/// The entries of both parities' blocks: a hmatrix::BlockEntries.
class ParityBlockEntries {
 public:
  /// @throws InputError for a mesh without port/starboard symmetry or a degenerate panel (by
  ///         image_sets), normal_velocity without target normals.
  ParityBlockEntries(TargetSet targets, std::span<const mesh::PanelMesh* const> meshes, std::vector<Quantity> quantities,
                     PlaneSide side);

  void operator()(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols,
                  std::span<Eigen::MatrixXd> out) const;

  [[nodiscard]] int n_components() const { return 2 * static_cast<int>(quantities_.size()); }
  /// The component of quantity q and parity (0 even, 1 odd); InputError when not held.
  [[nodiscard]] int component(int parity, Quantity q) const;
  [[nodiscard]] bool holds(Quantity q) const;
  [[nodiscard]] const TargetSet& targets() const { return targets_; }
  /// The bounding boxes of the column panels (their corners).
  [[nodiscard]] std::vector<hmatrix::Box> column_boxes() const;
  [[nodiscard]] std::size_t n_columns() const { return direct_.size(); }

 private:
  TargetSet targets_;
  std::vector<SourcePanel> direct_, mirror_;
  std::vector<Quantity> quantities_;
  PlaneSide side_;
  Order order_ = Order::potential;
};

}  // namespace seakeep::influence
