// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The spurious downstream mode of the shifted collocation (theory/3 §5.3) in the steady
/// Neumann-Kelvin problem, and when a free-surface grid admits it.
///
/// Each free-surface row U^2 phi_xx + g phi_z = 0 sits at the centroid of the upstream
/// neighbour: on a uniform grid of a x b panels (a streamwise) the row operator is the unshifted
/// one translated by one panel, and its discrete symbol is e^{i k_x a} S0(k_x, k_y) with S0 real.
/// For a transverse mode k_y whose S0 keeps one sign over the whole band |k_x| <= pi / a (no
/// discrete wave), that symbol winds once round zero, and the finite system has a singular value
/// exponentially small in the number of streamwise panels: a null vector at the downstream edge,
/// sawtooth in x, alternating across the lines and decaying upstream (measured: docs/validation.md,
/// "The shifted collocation's downstream mode"). The finest transverse mode k_y = pi / b is the
/// worst. S0(0, pi / b) = -g / 2 (the phi_z jump; phi_xx of a mode constant in x vanishes), so that
/// mode is a discrete wave, and the system regular, when S0(pi / a, pi / b) > 0:
///   U^2 / (g a) > F*(a / b),   F* = 1 / (2 a K2xx of the checkerboard lattice of a x b panels).
/// F* is 0.50 for wide rows (a / b -> 0, the 2-D limit), 0.82 for square panels, 2.9 at a / b = 2 and
/// 50 at 4: thin rows need much finer streamwise spacing.

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"

#include <cstddef>
#include <string>

namespace seakeep::resistance {

/// Largest a / b accepted by sawtooth_threshold; beyond it F* exceeds 2e4 and the lattice sum
/// loses its digits to cancellation.
inline constexpr double max_sawtooth_aspect = 6.0;

/// F*(a / b): the least U^2 / (g a) for which the checkerboard mode of a uniform grid of a x b
/// panels is a discrete wave (see the file comment), by the lattice sum of the in-plane K2xx of
/// constant source panels (converged to 1e-4 relative for a / b <= 4).
/// @throws InputError for an aspect outside [1 / 16, max_sawtooth_aspect], naming it.
[[nodiscard]] double sawtooth_threshold(double aspect);

/// The free-surface panel closest to admitting the mode.
struct SawtoothMargin {
  std::size_t panel = 0;           ///< index in grid.mesh()
  double streamwise_length = 0.0;  ///< a [m]
  double width = 0.0;              ///< b, the mean of its two transverse sides [m]
  double froude = 0.0;             ///< U^2 / (g a) [-]
  double threshold = 0.0;          ///< F*(a / b), the aspect clamped to the accepted range [-]
  /// froude / threshold: below 1 a uniform grid admits the mode. For graded rows, whose thin rows
  /// are few, it is conservative: singular at up to 0.36, some regular from 0.26 (docs/validation.md).
  [[nodiscard]] double ratio() const { return froude / threshold; }
};

/// The panel of `grid` with the least U^2 / (g a) over F*(a / b). Tabulates F* on first use
/// (27 lattice sums), so it is meant for diagnosing a singular system, or for one check before a
/// steady solve (the command line's steady unit), not for every frequency.
/// @throws InputError for U or g not > 0.
[[nodiscard]] SawtoothMargin worst_sawtooth_margin(const freesurface::FreeSurfaceGrid& grid, double speed, double g);
/// The same on the panels of a FreeSurfaceGrid (FreeSurfaceGrid::mesh(), its corner order), for
/// solvers that keep the mesh only.
[[nodiscard]] SawtoothMargin worst_sawtooth_margin(const mesh::PanelMesh& surface, double speed, double g);

/// The clause a singular-system error appends when the grid admits the mode ("the grid admits
/// ...": the panel, its U^2 / (g a) and F*, and the streamwise spacing that would clear it), or
/// empty when worst_sawtooth_margin(surface, speed, g).ratio() >= 1.
[[nodiscard]] std::string sawtooth_mode_cause(const mesh::PanelMesh& surface, double speed, double g);

}  // namespace seakeep::resistance
