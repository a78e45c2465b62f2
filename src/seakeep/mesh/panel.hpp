// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// A flat panel (triangle or quadrilateral) of a boundary-element mesh.
///
/// Frame: the ship frame of docs/conventions.md (x toward the bow, y to port, z up, z=0 the calm
/// free surface). Units: m. The unit normal points out of the hull into the fluid: the vertices
/// are ordered counter-clockwise when the panel is seen from the fluid (as in WAMIT).
///
/// A quadrilateral that is not quite planar is replaced, for the panel method, by its mean plane
/// (Hess & Smith 1966): normal along d1 x d2 (the diagonals), vertices projected on the plane
/// through their average. `vertices()` keeps the original corners so that a mesh stays watertight.

#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <span>

namespace seakeep::mesh {

using Vec3 = Eigen::Vector3d;

class Panel {
 public:
  /// Builds a panel from 3 or 4 corners in counter-clockwise order seen from the fluid.
  /// Consecutive coincident corners (distance <= 1e-12 of the panel size) are merged, so a
  /// quadrilateral with a collapsed edge becomes a triangle. Degenerate panels are allowed here
  /// and reported by mesh::check_mesh.
  explicit Panel(std::span<const Vec3> corners);

  [[nodiscard]] std::size_t n_vertices() const { return n_vertices_; }
  [[nodiscard]] bool is_triangle() const { return n_vertices_ == 3; }
  /// Original corner i (0 <= i < n_vertices()) [m].
  [[nodiscard]] const Vec3& vertex(std::size_t i) const { return vertices_[i]; }
  /// Corner i projected on the panel's mean plane [m].
  [[nodiscard]] const Vec3& flat_vertex(std::size_t i) const { return flat_vertices_[i]; }
  /// Area centroid of the flat panel [m].
  [[nodiscard]] const Vec3& centroid() const { return centroid_; }
  /// Unit normal, out of the hull into the fluid (zero for a degenerate panel).
  [[nodiscard]] const Vec3& normal() const { return normal_; }
  /// In-plane unit vectors: (tangent1, tangent2, normal) is right-handed.
  [[nodiscard]] const Vec3& tangent1() const { return tangent1_; }
  [[nodiscard]] const Vec3& tangent2() const { return tangent2_; }
  /// Area of the flat panel [m^2]; |vector area| of the original corners.
  [[nodiscard]] double area() const { return area_; }
  /// Largest distance between two corners [m].
  [[nodiscard]] double diameter() const { return diameter_; }
  /// Largest distance of an original corner from the mean plane, over the diameter (0 if flat).
  [[nodiscard]] double non_planarity() const { return non_planarity_; }

  /// The same panel reflected in the plane y=0, with its corner order reversed so that the
  /// normal still points into the fluid.
  [[nodiscard]] Panel mirrored_in_y() const;

 private:
  std::array<Vec3, 4> vertices_{};
  std::array<Vec3, 4> flat_vertices_{};
  std::size_t n_vertices_ = 0;
  Vec3 centroid_ = Vec3::Zero();
  Vec3 normal_ = Vec3::Zero();
  Vec3 tangent1_ = Vec3::Zero();
  Vec3 tangent2_ = Vec3::Zero();
  double area_ = 0.0;
  double diameter_ = 0.0;
  double non_planarity_ = 0.0;
};

/// Corners that coincide to within `quantum` [m] get the same key: the corner on a grid of that
/// spacing, to match panels' shared corners in a std::map.
using CornerKey = std::array<long long, 3>;
[[nodiscard]] CornerKey corner_key(const Vec3& corner, double quantum);

}  // namespace seakeep::mesh
