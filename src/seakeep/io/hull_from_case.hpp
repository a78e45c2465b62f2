// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The hull a case describes, as a panel mesh: analytic hulls meshed from [hull.mesh], mesh
/// files read, offset tables interpolated and meshed.

#pragma once

#include "seakeep/hull/half_breadth_hull.hpp"
#include "seakeep/io/case_file.hpp"
#include "seakeep/mesh/panel_mesh.hpp"

#include <memory>
#include <optional>

namespace seakeep::io {

struct HullModel {
  mesh::PanelMesh mesh;
  /// Ship length L used for Froude numbers and nondimensional frequencies [m]; nullopt when the
  /// case gives none (mesh files: the caller uses the waterline length).
  std::optional<double> reference_length;
  std::optional<double> beam;  ///< [m], for default radii of gyration
  /// The half-breadth form the mesh was made from (Wigley, box, offsets; Michell's integral needs
  /// it); null for bodies of revolution and mesh files.
  std::shared_ptr<const hull::HalfBreadthHull> form;
};

/// Builds the hull of `c`. Throws InputError naming the case key or the file at fault.
[[nodiscard]] HullModel build_hull(const Case& c);

}  // namespace seakeep::io
