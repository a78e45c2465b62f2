// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The free-surface wave elevation of the Rankine solver at one speed and encounter frequency
/// (free_surface.wave_pattern_omega_nd): freesurface_<stem>.vtp (amplitude and phase per problem
/// on the grid panels, ParaView) and wave_pattern_<stem>.csv (the complex elevation at the panel
/// centroids, which `seakeep plot` draws in plan view), plus waterline.csv (the hull outline on
/// z = 0 for those plots). Elevation eta = -(i omega phi + W . grad phi)/g at the centroids of
/// the whole grid, port panels first, then their mirror images (frequency::Elevations).
/// Frame: ship frame (x to the bow, y to port), time factor e^{+i omega t}. Units: SI.

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/io/vtk_writer.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace seakeep::io {

/// One speed's wave elevations at one encounter frequency.
struct WavePattern {
  double froude = 0.0;    ///< U/sqrt(gL) [-]
  double speed = 0.0;     ///< U [m/s]
  double omega = 0.0;     ///< encounter frequency [rad/s]
  double omega_nd = 0.0;  ///< omega sqrt(L/g) [-]
  /// Column names: "surge".."yaw" (per unit motion: m/m, m/rad) and "diffraction_<beta>deg"
  /// (the scattered wave per unit incident amplitude, incident wave not included).
  std::vector<std::string> problems;
  Eigen::MatrixXcd elevation;  ///< 2 n_fs x problems.size()
};

/// "Fr<froude, 3 decimals>_w<omega_nd, 2 decimals>", e.g. "Fr0.300_w3.50".
[[nodiscard]] std::string wave_pattern_stem(double froude, double omega_nd);

/// "<problem>_amplitude" and "<problem>_phase_deg" per problem, on grid.mesh().expanded().
[[nodiscard]] std::vector<CellArray> wave_pattern_cell_arrays(const WavePattern& pattern);

/// The .vtp text of the grid with those arrays and a comment stating the conventions.
[[nodiscard]] std::string wave_pattern_vtp(const freesurface::FreeSurfaceGrid& grid, const WavePattern& pattern);

/// wave_pattern_<stem>.csv: problem,panel,x,y,re,im (one row per panel and problem; x, y the
/// centroid [m]; re, im of eta in m per unit motion or amplitude).
[[nodiscard]] std::string wave_pattern_csv(const freesurface::FreeSurfaceGrid& grid, const WavePattern& pattern);

/// waterline.csv: x,y of the port waterline [m], stern to bow.
[[nodiscard]] std::string waterline_csv(const freesurface::Waterline& waterline);

}  // namespace seakeep::io
