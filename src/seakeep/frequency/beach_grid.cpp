// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/frequency/beach_grid.hpp"

#include "seakeep/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::frequency {

freesurface::GridOptions beach_grid_options(const freesurface::Waterline& waterline, double omega, double speed,
                                            double g, const RadiationCondition& condition,
                                            const BeachGridSettings& s) {
  SEAKEEP_REQUIRE(waterline.x.size() >= 2 && waterline.x.back() > waterline.x.front(),
                  "beach grid: the waterline needs two stations or more");
  SEAKEEP_REQUIRE(s.panels_per_length >= 1.0, "beach grid: panels_per_length must be >= 1, got " << s.panels_per_length);
  SEAKEEP_REQUIRE(s.panels_per_wavelength >= 4.0,
                  "beach grid: panels_per_wavelength must be >= 4, got " << s.panels_per_wavelength);
  SEAKEEP_REQUIRE(s.uniform_lengths >= 0.0, "beach grid: uniform_lengths must be >= 0, got " << s.uniform_lengths);
  SEAKEEP_REQUIRE(s.margin >= 0.0 && s.min_margin_lengths >= 0.0,
                  "beach grid: margins must be >= 0, got " << s.margin << " wavelengths and " << s.min_margin_lengths << " L");
  const double length = waterline.x.back() - waterline.x.front();
  // The longest wave the zone is sized for (capped at speed) sets the outer spacing, the margin and
  // the zone. At forward speed the short downstream wave (2 pi / k2, 2 pi U^2 / g as omega -> 0)
  // is as under-resolved by panels_per_length as on the shifted-collocation grid (the resolution
  // check says so); resolving it would take 60-130 panels per length at Fr 0.2.
  const double lambda = beach_wavelength(condition, omega, speed, g, length);
  const double h_max = lambda / s.panels_per_wavelength;
  const double h = std::min(length / s.panels_per_length, h_max);
  const double width = condition.beach_width * lambda;
  const double margin = std::max(s.margin * lambda, s.min_margin_lengths * length);
  // The band ends at y_max + max(rows h, 0.2 L) (free_surface_grid.hpp); the side adds the margin
  // and the beach to it, plus one outer panel of slack so the zone stays clear of the band.
  const double y_max = *std::max_element(waterline.y.begin(), waterline.y.end());
  const double band = y_max + std::max(s.waterline_rows * h, freesurface::min_band_clearance * length);
  freesurface::GridOptions o;
  o.upstream = (margin + width) / length;
  o.downstream = o.upstream;
  o.side = (band + margin + width + h_max) / length;
  o.panels_per_length = length / h;
  o.waterline_rows = s.waterline_rows;
  o.collocation_shift = 0.0;
  o.growth = s.growth;
  o.max_spacing = h_max / length;
  o.growth_start = speed > 0.0 ? s.uniform_lengths : 0.0;
  return o;
}

}  // namespace seakeep::frequency
