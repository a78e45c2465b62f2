// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The numerical beach of the time-domain free surface (theory/4 §1.5, variant 2 of the thesis:
/// damping on the kinematic condition, eta_t = ... - 2 nu eta + (nu^2 / g) phi, which is
/// (D + nu)^2 phi + g phi_z = 0 where nu is constant, so a wave entering the zone decays as
/// e^{-nu t} without a change of its dispersion). The thesis gives no profile; we use the
/// quadratic ramp of Nakos, Kring & Sclavounos (theory/4 §1.5):
///   nu(d) = nu_max ((W - d) / W)^2 for d < W, 0 otherwise,
///   d = distance of the panel centroid from the nearest outer edge of the grid (upstream,
///       downstream, side; y = 0 is the plane of symmetry, not an edge), W = width L,
///   nu_max = strength sqrt(g / L).
/// A smooth onset reflects little; the strength sets how fast the waves die within the zone.
/// docs/theory/timedomain.md has the reflection study.

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"

#include <Eigen/Core>

namespace seakeep::timedomain {

struct BeachOptions {
  double width = 0.4;     ///< W in ship lengths, >= 0 (0: no beach)
  double strength = 1.0;  ///< nu_max in sqrt(g / L), >= 0
};

/// nu [1/s] at every panel centroid of `grid` (panel order).
/// @throws InputError for a negative width or strength, or a width that leaves no undamped
///         grid around the hull (the zone reaching the waterline band).
[[nodiscard]] Eigen::VectorXd beach_damping(const freesurface::FreeSurfaceGrid& grid, const BeachOptions& options,
                                            double g);

}  // namespace seakeep::timedomain
