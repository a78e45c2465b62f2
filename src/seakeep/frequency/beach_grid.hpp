// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The free-surface grid of the beach radiation condition at one encounter frequency
/// (docs/theory/zero-speed.md): the wavelengths set the extent and the outer spacing, so each
/// frequency gets its own grid. Around the hull the spacing is the hull's, h = min(L /
/// panels_per_length, lambda_long / panels_per_wavelength); away from it the panels grow by
/// `growth` per panel up to lambda_long / panels_per_wavelength (at zero speed the ring wave is
/// the only one: lambda_short = lambda_long). At forward speed the grid keeps h over
/// `uniform_lengths` L around the hull first, where the short downstream wave 2 pi / k2 runs.
/// Beyond the waterline band an undamped margin of `margin` longest wavelengths (at least
/// min_margin_lengths L) separates the hull from the beach, whose width is the condition's
/// beach_width longest wavelengths (beach_wavelength: capped at forward speed).

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"

namespace seakeep::frequency {

struct BeachGridSettings {
  double panels_per_length = 20.0;      ///< streamwise panels per ship length at the hull (at least), >= 1
  double panels_per_wavelength = 10.0;  ///< panels per longest generated wavelength (largest side), >= 4
  double margin = 0.5;                  ///< undamped distance from the band to the beach [longest wavelengths], >= 0
  double min_margin_lengths = 0.5;      ///< ... but at least this many ship lengths, >= 0
  double growth = 1.1;                  ///< ratio of successive outer panel sides, in [1, 2]
  double uniform_lengths = 1.0;         ///< at U > 0: the uniform region around the hull [L], >= 0
  int waterline_rows = 4;               ///< as GridOptions
};

/// Grid options (collocation_shift 0) for the beach at encounter frequency omega [rad/s], speed
/// U [m/s] around `waterline` (ship length L = its x extent).
/// @throws InputError for invalid settings, naming the value.
[[nodiscard]] freesurface::GridOptions beach_grid_options(const freesurface::Waterline& waterline, double omega,
                                                          double speed, double g, const RadiationCondition& condition,
                                                          const BeachGridSettings& settings);

}  // namespace seakeep::frequency
