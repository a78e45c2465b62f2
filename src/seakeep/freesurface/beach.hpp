// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The numerical beach (damping zone) on the outer free surface, shared by the time-domain
/// solver and the frequency-domain solver's beach radiation condition. The damping nu enters
/// both as variant 2 of the thesis (theory/4 §1.5): damping on the kinematic condition,
/// eta_t = ... - 2 nu eta + (nu^2 / g) phi, which is (D + nu)^2 phi + g phi_z = 0 where nu is
/// constant (D = d/dt - U d/dx); in the frequency domain D + nu = i omega + nu - U d/dx, so a
/// wave entering the zone decays without a change of its dispersion. The thesis gives no
/// profile; we use the quadratic ramp of Nakos, Kring & Sclavounos (theory/4 §1.5):
///   nu(d) = nu_max ((W - d) / W)^2 for d < W, 0 otherwise,
///   d = distance of the panel centroid from the nearest outer edge of the grid (upstream,
///       downstream, side; y = 0 is the plane of symmetry, not an edge).
/// A smooth onset reflects little; nu_max sets how fast the waves die within the zone.
/// docs/theory/timedomain.md and docs/theory/zero-speed.md have the reflection studies.

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"

#include <Eigen/Core>

namespace seakeep::freesurface {

/// Where the beach can lie on a grid: the distance d of every panel centroid from the nearest
/// outer edge [m] (panel order), and the widest zone that leaves the waterline band undamped [m].
struct BeachGeometry {
  Eigen::VectorXd edge_distance;
  double max_width = 0.0;
  double ship_length = 0.0;  ///< for the messages [m]
};
[[nodiscard]] BeachGeometry beach_geometry(const FreeSurfaceGrid& grid);

/// nu [1/s] at every panel centroid for a zone of width W [m] and peak nu_max [1/s].
/// @throws InputError for a negative width or peak, or a zone that reaches the waterline band
///         (no undamped grid left around the hull), with the numbers.
[[nodiscard]] Eigen::VectorXd beach_profile(const BeachGeometry& geometry, double width, double nu_max);
[[nodiscard]] Eigen::VectorXd beach_profile(const FreeSurfaceGrid& grid, double width, double nu_max);

/// The time-domain beach, in ship units.
struct BeachOptions {
  double width = 0.4;     ///< W in ship lengths, >= 0 (0: no beach)
  double strength = 1.0;  ///< nu_max in sqrt(g / L), >= 0
};

/// beach_profile for `options` on the grid's ship length L and gravity g [m/s^2].
[[nodiscard]] Eigen::VectorXd beach_damping(const FreeSurfaceGrid& grid, const BeachOptions& options, double g);

}  // namespace seakeep::freesurface
