// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Dense influence blocks between a set of target (collocation) points and the panels of a mesh:
///   K0(i, j)    = int_{S_j} G(x_i, Q) dS_Q                                    [m]
///   K1[c](i, j) = int_{S_j} d/dx_c G(x_i, Q) dS_Q,       c = x, y, z          [-]
///   K2[c](i, j) = int_{S_j} d2/(dx_a dx_b) G(x_i, Q) dS_Q, (a, b) = gradient_components[c]  [1/m]
///   Kn(i, j)    = n_i . K1(i, j) for given target normals n_i                 [-]
/// with G = -1/(4 pi r), derivatives at the target point, each panel of unit source density, plus
/// the images asked for (equation sheet section 5.1; docs/theory/influence.md section 5).
///
/// Images. With YReflection::even / odd, column j is panel j plus / minus its mirror image in y=0
/// (the symmetric / antisymmetric part of a port/starboard mesh that stores only y >= 0). With
/// z_mirror, column j also gets the mirror image in z=0 with the same sign (double-body flow); with
/// both, also the image in y=0 and z=0 (with the y sign). Reflected panels have their corner order
/// reversed, so their normals are the mirror images of the original normals.
///
/// Cost: n_targets x n_panels x n_images panel evaluations (n_images = 1, 2 or 4); measured
/// 0.16 us per pair for K0+K1 and 0.32 us with K2 on one core (bench/influence). Memory:
/// 8 bytes x n_targets x n_panels per matrix: 1 for K0, 3 for K1, 6 for K2, 1 for Kn.
/// Frame: ship frame (x to the bow, y to port, z up). Units: SI.

#pragma once

#include "seakeep/influence/image_sets.hpp"
#include "seakeep/influence/source_panel.hpp"
#include "seakeep/mesh/panel_mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <span>
#include <utility>
#include <vector>

namespace seakeep::influence {

/// Which blocks to fill; the others stay empty (0 x 0), and cost nothing.
struct BlockSelection {
  bool potential = true;         ///< K0
  bool velocity = true;          ///< K1 (3 matrices)
  bool gradient = false;         ///< K2 (6 matrices)
  bool normal_velocity = false;  ///< Kn = n_i . K1 (needs AssemblyOptions::target_normals)
};

struct AssemblyOptions {
  BlockSelection blocks;
  ImageOptions images;
  /// The one-sided limit of the normal velocity for a target on a panel (see PlaneSide):
  /// positive for hull rows (n into the fluid), negative for free-surface rows with upward normals.
  PlaneSide side = PlaneSide::positive;
  /// Unit normals at the targets for Kn, one per target; not owned, must outlive the call.
  std::span<const Vec3> target_normals;
};

/// Index pairs (a, b) of the six stored components of the symmetric gradient K2:
/// xx, xy, xz, yy, yz, zz.
inline constexpr std::array<std::pair<int, int>, 6> gradient_components{
    {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};

/// Dense blocks, n_targets x n_panels each (column-major Eigen matrices).
struct InfluenceBlocks {
  Eigen::MatrixXd k0;                 ///< potential [m]
  std::array<Eigen::MatrixXd, 3> k1;  ///< velocity x, y, z [-]
  std::array<Eigen::MatrixXd, 6> k2;  ///< gradient xx, xy, xz, yy, yz, zz [1/m]
  Eigen::MatrixXd kn;                 ///< normal velocity n_i . K1 [-]
};

/// Fills the selected influence blocks of the panels of `mesh` (with the images of `options`) at
/// `targets`. Far pairs use the multipole expansion (SourcePanel::evaluate). Parallel over panels
/// with OpenMP when built with SEAKEEP_WITH_OPENMP.
/// @param targets  field points [m], ship frame; not owned
/// @param mesh     source panels; with Symmetry::port_starboard options.images.y must be even or odd
/// @param options  blocks, images, side of the jump, target normals
/// @throws InputError for a degenerate panel (naming its index and source line), a non-finite
///         target, a symmetric mesh with YReflection::none, or missing/wrong-sized target normals.
[[nodiscard]] InfluenceBlocks assemble_influence_blocks(std::span<const Vec3> targets,
                                                        const mesh::PanelMesh& mesh,
                                                        const AssemblyOptions& options = {});

/// The selected blocks averaged over each panel of `targets` (mesh/panel_quadrature.hpp: 9 or 12
/// points), with the target panels' normals for Kn (options.target_normals is ignored). On a
/// curved hull the field of the neighbouring flat panels has a log singularity along the creases,
/// so centroid values carry an O(h) error that the averages do not (docs/theory/baseflow.md).
/// Assembled a chunk of target panels at a time to bound the temporaries.
[[nodiscard]] InfluenceBlocks assemble_panel_averaged_blocks(const mesh::PanelMesh& targets,
                                                             const mesh::PanelMesh& mesh, AssemblyOptions options);

/// The panel centroids of a mesh (the usual hull collocation points) [m].
[[nodiscard]] std::vector<Vec3> panel_centroids(const mesh::PanelMesh& mesh);

/// The panel normals of a mesh (out of the hull into the fluid).
[[nodiscard]] std::vector<Vec3> panel_normals(const mesh::PanelMesh& mesh);

}  // namespace seakeep::influence
