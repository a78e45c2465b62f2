// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The near-field wave resistance of a steady Neumann-Kelvin solution, R = int p n_x dS over the
/// wetted hull (n into the fluid, drag positive), split into the parts of the exact Bernoulli
/// pressure in the ship frame, p = rho U phi_x - rho |grad phi|^2 / 2 - rho g z, on the stream
/// Phi = -U x + phi:
///   linear    : rho U int phi_x n_x dS                   (the Neumann-Kelvin pressure; O(eps^2))
///   quadratic : -(rho / 2) int |grad phi|^2 n_x dS      (O(eps^3) for a hull of beam ratio eps)
///   waterline : (rho g / 2) oint eta^2 n_x / |n_h| dl   (the wetted strip between z = 0 and the
///               wave, hydrostatic pressure rho g (eta - z) on it; eta = U phi_x / g; O(eps^3))
/// (the hydrostatic -rho g z gives no x-force on a hull cut at z = 0). Together they are the
/// force on S_B of theory/2 §2.7, with the exact Bernoulli pressure on the exact wetted
/// surface, expanded to third order in the perturbation for the linear solution. Thin-ship theory
/// keeps the linear part only; the other two are O(eps) relative to it: the same order as the
/// Neumann-Kelvin problem's own departure from Michell's integral (docs/validation.md), so which
/// parts are kept decides that departure.
///
/// eta at the waterline: phi_x extrapolated to z = 0 from the centroids of each panel with an edge
/// there and of the panel below it (second order in the row height; the panel's own value where
/// none is below, as at a triangle). On the Wigley of B/L = 0.02 at Fr 0.3 the waterline part is
/// 2.75 / 2.97 / 3.00 % of the linear one on hulls of 40 x 8 / 80 x 16 / 160 x 32 panels, against
/// 2.46 / 2.78 / 2.91 % with the centroid values.
///
/// Frame: ship frame (x toward the bow, y to port, z up). Units: SI.

#pragma once

#include "seakeep/core/environment.hpp"
#include "seakeep/mesh/panel_mesh.hpp"

#include <Eigen/Core>

namespace seakeep::resistance {

/// The parts of R = int p n_x dS [N], drag positive.
struct NearFieldResistance {
  double linear = 0.0;
  double quadratic = 0.0;
  double waterline = 0.0;
  /// The exact-Bernoulli pressure force: the sum of the three [N].
  [[nodiscard]] double complete() const { return linear + quadratic + waterline; }
};

/// The parts of the wave resistance of `hull` (the port half of a y-symmetric hull, panels below
/// z = 0; the starboard half doubles each part) at speed U, from the fluid-side grad phi at the
/// panel centroids (row i = panel i; columns phi_x, phi_y, phi_z) [m/s].
/// @throws InputError when grad_phi does not have one row per panel, U <= 0, or the hull is not
///         stored as a port half.
[[nodiscard]] NearFieldResistance near_field_resistance(const mesh::PanelMesh& hull,
                                                        const Eigen::Ref<const Eigen::MatrixX3d>& grad_phi,
                                                        double speed, const Environment& environment = {});

}  // namespace seakeep::resistance
