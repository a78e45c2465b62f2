// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The beach rows' x-derivatives by the time domain's finite differences
/// (`RadiationCondition::derivative = SurfaceDerivative::differences`).
///
/// Why: the in-plane derivative of the centroid-collocated constant-source sheet (the blocks K1x,
/// K2xx) is first-order accurate only (-4.6 % at k h = 0.2, -9 % at k h = 0.4;
/// freesurface/surface_differences.hpp); the fourth-order differences of the values at the
/// centroids are not. With them the frequency-domain Neumann-Kelvin rows are the exact e^{i omega t}
/// form of the time-domain solver's semi-discrete conditions (timedomain/time_domain_solver.hpp,
/// SurfaceDerivatives::finite_difference), so the two solvers differ only by what each does with
/// time: the causal start against the beach's limiting absorption (docs/theory/zero-speed.md).
///
/// The time domain's state on z = 0: phi = K0 sigma at the centroids,
///   phi_t = U phi_x - g eta,  eta_t = phi_z + U eta_x - 2 nu eta + (nu^2 / g) phi,
/// with phi_x = D phi - y' (K1y sigma) and eta_x = D eta - y' (Q eta) on the line beside the hull
/// (D = freesurface::x_derivative, which leaves the -y' d_y term out there; Q eta = K1y A_D^-1 [0; eta],
/// the sheet whose trace is eta with no normal velocity on the hull, A_D the Dirichlet system
/// [hull K1n; K0]), and phi = eta = 0 on the inflow (upstream) edge. With X = D K0 - S K1y and
/// E = D - S Q (S the slopes y' on the rows beside the hull) the e^{i omega t} form is
///   g K1z + s^2 K0 - 2 s U X + U^2 E X + i omega U (X - E K0) = 0,  s = i omega + nu,
/// which is the sheet form with K1x -> X, K2xx -> E X, plus the last term, non-zero on the rows
/// beside the hull only.

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

namespace seakeep::frequency {

struct DifferenceBlocks {
  Eigen::MatrixXd first;   ///< X (n_fs x N): phi_x = X sigma at the centroids
  Eigen::MatrixXd second;  ///< E X (n_fs x N): phi_xx
  std::vector<std::size_t> side_rows;  ///< free-surface rows beside the hull (the -y' d_y correction)
  Eigen::MatrixXd side_correction;     ///< X - E K0 on side_rows (side_rows.size() x N)
  std::vector<char> inflow;            ///< 1 on the rows of the inflow edge, held at phi = 0
};

/// The blocks for the y-parity `parity_sign` (+1 even, -1 odd) from the parity's influence rows:
/// `hull_kn` (n_hull x N, the body condition), `fs_k0` and `fs_k1y` (n_fs x N, at the centroids).
/// Costs one real LU of the N x N Dirichlet system.
[[nodiscard]] DifferenceBlocks difference_blocks(const freesurface::FreeSurfaceGrid& grid, double parity_sign,
                                                 const Eigen::MatrixXd& hull_kn, const Eigen::MatrixXd& fs_k0,
                                                 const Eigen::MatrixXd& fs_k1y);

}  // namespace seakeep::frequency
