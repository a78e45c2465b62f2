// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/timedomain/beach.hpp"

#include "seakeep/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::timedomain {

Eigen::VectorXd beach_damping(const freesurface::FreeSurfaceGrid& grid, const BeachOptions& options, double g) {
  SEAKEEP_REQUIRE(options.width >= 0.0 && std::isfinite(options.width),
                  "beach width must be >= 0 ship lengths, got " << options.width);
  SEAKEEP_REQUIRE(options.strength >= 0.0 && std::isfinite(options.strength),
                  "beach strength must be >= 0 (in sqrt(g/L)), got " << options.strength);
  const double length = grid.ship_length();
  const double width = options.width * length;
  const auto& x = grid.x_nodes();
  const double x_min = x.front();
  const double x_max = x.back();
  double y_max = 0.0;
  for (const auto& panel : grid.mesh().panels())
    for (std::size_t v = 0; v < panel.n_vertices(); ++v) y_max = std::max(y_max, panel.vertex(v).y());
  SEAKEEP_REQUIRE(width == 0.0 || y_max - width > grid.band_half_width(),
                  "beach width " << options.width << " L reaches the waterline band (grid half-width "
                                 << y_max / length << " L, band " << grid.band_half_width() / length
                                 << " L): widen the grid or narrow the beach");
  const double nu_max = options.strength * std::sqrt(g / length);
  Eigen::VectorXd nu = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grid.n_panels()));
  if (width == 0.0) return nu;
  for (std::size_t p = 0; p < grid.n_panels(); ++p) {
    const Eigen::Vector3d c = grid.mesh().panel(p).centroid();
    const double d = std::min({c.x() - x_min, x_max - c.x(), y_max - c.y()});
    if (d < width) nu(static_cast<Eigen::Index>(p)) = nu_max * std::pow((width - d) / width, 2);
  }
  return nu;
}

}  // namespace seakeep::timedomain
