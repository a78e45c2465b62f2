// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The steady Neumann-Kelvin problem (the omega -> 0 limit of the frequency-domain problem of
/// equation sheet §2.2, §5.2 with W = -U x-hat), solved directly: the steady wave resistance
/// reference of the time-domain solver (issue 7).
///
/// Unknowns: constant sources on the port half hull (centroid collocation) and on the
/// free-surface grid (collocation shifted one panel upstream, §5.3), all with y-even images
/// (the steady flow is symmetric about y = 0). Rows:
///   hull row i : n_i . K1 sigma = U n_x,i              (Phi = -U x + phi, dPhi/dn = 0, n into the fluid)
///   FS row i   : [g K1z + U^2 K2xx] sigma = 0  at P0     (U^2 phi_xx + g phi_z = 0 on z = 0, fluid below)
/// the FS rows being those of frequency::RankineSolver at omega = 0 (c0 = cx = 0 for the uniform
/// stream). One real dense LU.
///
/// Outputs. Linear Bernoulli in the ship frame, p = -rho (phi_t + W . grad phi) = rho U phi_x
/// (§6, without the hydrostatic -rho g z), the fluid-side phi_x at the hull centroids; the force
/// on the body F = -int p n dS over the whole hull (n into the fluid), so that the wave
/// resistance is R_w = -F_x (drag positive), the sinkage force F_3 and the trim moment F_5 about
/// reference_point; from grad phi there, the exact-Bernoulli parts of R (near_field_resistance.hpp).
/// Wave elevation eta = U phi_x / g (§6, steady limit) at the free-surface panel
/// centroids.
///
/// Frame: ship frame (x toward the bow, y to port, z up), the ship advancing at U toward +x (the
/// stream -U x-hat). Units: SI.

#pragma once

#include "seakeep/core/environment.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/mesh/panel_mesh.hpp"
#include "seakeep/resistance/near_field_resistance.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace seakeep::resistance {

using Vec3 = Eigen::Vector3d;

/// Wall-clock seconds of the phases of one steady solve.
struct SteadyTimings {
  double assembly = 0.0;       ///< influence blocks and the system matrix
  double factorization = 0.0;  ///< LU
  double solve = 0.0;          ///< back substitution
  double outputs = 0.0;        ///< pressure integration and elevations
};

/// Everything one steady solve gives.
struct SteadySolution {
  double speed = 0.0;            ///< U [m/s]
  double wave_resistance = 0.0;  ///< R_w = -F_x, drag positive [N]
  /// R_w (the linear part) and the exact-Bernoulli parts beyond it [N].
  NearFieldResistance resistance_parts;
  double wetted_surface = 0.0;   ///< S of the whole hull (both halves) [m^2]
  double wave_resistance_coefficient = 0.0;  ///< C_w = R_w / (rho U^2 S / 2) [-]
  double sinkage_force = 0.0;    ///< F_3, upward positive (the dynamic lift) [N]
  double trim_moment = 0.0;      ///< F_5 about reference_point, + bow down [N m]
  Eigen::VectorXd hull_sources;  ///< sigma on the port hull panels (hull order) [m/s]
  Eigen::VectorXd surface_sources;  ///< sigma on the free-surface panels (grid order) [m/s]
  /// eta at the centroids of the whole free-surface grid: rows 0..n-1 the stored (port) panels,
  /// rows n..2n-1 their mirror images (PanelMesh::expanded(); equal values, the flow is y-even) [m].
  Eigen::VectorXd elevation;
  std::size_t n_unknowns = 0;    ///< hull + free-surface panels (port half)
  double reciprocal_condition = 0.0;  ///< of the system matrix, 1-norm estimate (LAPACK gecon) [-]
  SteadyTimings timings;
};

/// Solves the steady Neumann-Kelvin problem of `hull` (the port half, Symmetry::port_starboard,
/// panels below z = 0) at speed U on `grid` (built around the hull's waterline with
/// collocation_shift = 1, the radiation condition of §5.3).
/// Cost: about (n_hull + n_fs)^2 panel evaluations with second derivatives for the
/// free-surface rows, and (n_hull + n_fs)^3 / 3 flops for the LU; memory
/// 8 (n_hull + n_fs) (n_fs + 3 n_hull) bytes beyond the matrix (the K1x block kept for the
/// elevations, K1 on the hull for grad phi there).
/// @param speed            U [m/s], > 0
/// @param environment      rho, g
/// @param reference_point  for the trim moment [m], ship frame
/// @throws InputError for U <= 0 or not finite, a hull without port/starboard symmetry, or a
///         grid built with collocation_shift != 1, each naming the value; ConvergenceError when
///         the system is numerically singular (require_regular).
[[nodiscard]] SteadySolution solve_steady_neumann_kelvin(const mesh::PanelMesh& hull,
                                                         const freesurface::FreeSurfaceGrid& grid, double speed,
                                                         const Environment& environment = {},
                                                         const Vec3& reference_point = Vec3::Zero());

/// C = R / (rho U^2 S / 2) [-].
/// @param resistance R [N]; @param rho [kg/m^3] > 0; @param speed U [m/s] > 0; @param area S [m^2] > 0
/// @throws InputError for rho, U or S not > 0.
[[nodiscard]] double resistance_coefficient(double resistance, double rho, double speed, double area);

}  // namespace seakeep::resistance
