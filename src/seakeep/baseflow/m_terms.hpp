// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The base flow on the hull panels and the m_j terms of the body boundary condition
/// (equation sheet §3; theory/4 §4):
///   (m1, m2, m3) = −(n·∇)W = −H n,     (m4, m5, m6) = W × n + x̄ × (m1, m2, m3),   x̄ = x − x_O.
/// Neumann–Kelvin: W = −U x̂, H = 0, so m1..m4 = 0, m5 = U n3, m6 = −U n2.
///
/// Zero-order panels give H on the hull poorly (theory/4 §4.1). Three ways to get it:
/// - direct: H of the panel solution at the centroid (fluid side); large errors, for reference;
/// - thesis_extrapolation: the thesis's method [L8657–8665]: H sampled along the panel normal,
///   first node at the inflection point of each component within 3 √A (else √A/√2), 9 nodes
///   spaced √2 √A, the 8th-degree interpolating polynomial evaluated at the panel;
/// - surface_fit (default): H from tangential derivatives of the hull velocity only. Along the
///   hull H T_a = ∂W/∂s_a for surface tangents T_a, and H symmetric and trace-free give H e_3
///   in an orthonormal frame of the surface, with no second derivative of the panel solution.
///   ∂W/∂s_a and T_a come from a least-squares fit of the panel-averaged W, placed on the hull
///   over each centroid (the corners give the sag), and of the surface's height over the panels
///   round each panel on the same face (SurfaceFitOptions); panels at a pole are fitted without
///   the pole's fan and the ring touching it. H and W are carried back from the hull to the
///   centroid along the normal, with ∂_n H from the fit's second derivatives.

#pragma once

#include "seakeep/baseflow/double_body_flow.hpp"

#include <Eigen/Core>

#include <vector>

namespace seakeep::baseflow {

using Vector6d = Eigen::Matrix<double, 6, 1>;

enum class MTermMethod { direct, thesis_extrapolation, surface_fit };

/// The surface fit's neighbourhoods (docs/theory/baseflow.md): polynomial degree in the panel's
/// tangent coordinates and radius in panel diameters, for ordinary panels and for the panels
/// that touch a pole (a vertex of more than 8 panels).
/// Defaults: the quartic over 3 diameters (about 3 rings) has the lowest errors of the fits
/// measured on the sphere and the Rankine ovoid with the solver's panel-average collocation, at
/// every grid: its second derivatives carry H from the hull to the centroid (docs/validation.md).
struct SurfaceFitOptions {
  int degree = 4;
  double radius = 3.0;
  int pole_degree = 4;
  double pole_radius = 6.0;
};

/// W, H and m_j at the centroid of every stored hull panel.
struct HullFlow {
  std::vector<Vec3> velocity;             ///< W [m/s]
  std::vector<Eigen::Matrix3d> gradient;  ///< H = ∇W [1/s]
  std::vector<Vector6d> m;                ///< m_1..m_3 [1/s], m_4..m_6 [m/s]
};

/// m_j from the normal n (out of the hull), the base flow W, H at x̄ = x − x_O.
[[nodiscard]] Vector6d m_terms(const Vec3& normal, const Vec3& w, const Eigen::Matrix3d& h, const Vec3& xbar);

/// Double-body flow on the hull of `flow` with the chosen method; x_O = reference_point.
[[nodiscard]] HullFlow hull_flow(const DoubleBodyFlow& flow, MTermMethod method, const Vec3& reference_point = Vec3::Zero(),
                                 const SurfaceFitOptions& fit = {});

/// The uniform stream −U x̂ on the hull (Neumann–Kelvin).
[[nodiscard]] HullFlow uniform_stream_hull_flow(const mesh::PanelMesh& hull, double speed,
                                                const Vec3& reference_point = Vec3::Zero());

}  // namespace seakeep::baseflow
