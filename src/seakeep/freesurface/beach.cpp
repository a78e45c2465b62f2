// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/freesurface/beach.hpp"

#include "seakeep/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::freesurface {

BeachGeometry beach_geometry(const FreeSurfaceGrid& grid) {
  const auto& x = grid.x_nodes();
  const double x_min = x.front();
  const double x_max = x.back();
  double y_max = 0.0;
  for (const auto& panel : grid.mesh().panels())
    for (std::size_t v = 0; v < panel.n_vertices(); ++v) y_max = std::max(y_max, panel.vertex(v).y());
  BeachGeometry out{Eigen::VectorXd(static_cast<Eigen::Index>(grid.n_panels())), y_max - grid.band_half_width(),
                    grid.ship_length()};
  for (std::size_t p = 0; p < grid.n_panels(); ++p) {
    const Eigen::Vector3d c = grid.mesh().panel(p).centroid();
    out.edge_distance(static_cast<Eigen::Index>(p)) = std::min({c.x() - x_min, x_max - c.x(), y_max - c.y()});
  }
  return out;
}

Eigen::VectorXd beach_profile(const BeachGeometry& geometry, double width, double nu_max) {
  SEAKEEP_REQUIRE(width >= 0.0 && std::isfinite(width), "beach width must be >= 0 m, got " << width);
  SEAKEEP_REQUIRE(nu_max >= 0.0 && std::isfinite(nu_max), "beach peak damping must be >= 0 1/s, got " << nu_max);
  const double length = geometry.ship_length;
  SEAKEEP_REQUIRE(width == 0.0 || width < geometry.max_width,
                  "beach width " << width << " m = " << width / length
                                 << " L reaches the waterline band (room for at most " << geometry.max_width << " m = "
                                 << geometry.max_width / length << " L): widen the grid or narrow the beach");
  Eigen::VectorXd nu = Eigen::VectorXd::Zero(geometry.edge_distance.size());
  if (width == 0.0) return nu;
  for (Eigen::Index p = 0; p < nu.size(); ++p) {
    const double d = geometry.edge_distance(p);
    if (d < width) nu(p) = nu_max * std::pow((width - d) / width, 2);
  }
  return nu;
}

Eigen::VectorXd beach_profile(const FreeSurfaceGrid& grid, double width, double nu_max) {
  return beach_profile(beach_geometry(grid), width, nu_max);
}

Eigen::VectorXd beach_damping(const FreeSurfaceGrid& grid, const BeachOptions& options, double g) {
  SEAKEEP_REQUIRE(options.width >= 0.0 && std::isfinite(options.width),
                  "beach width must be >= 0 ship lengths, got " << options.width);
  SEAKEEP_REQUIRE(options.strength >= 0.0 && std::isfinite(options.strength),
                  "beach strength must be >= 0 (in sqrt(g/L)), got " << options.strength);
  const double length = grid.ship_length();
  return beach_profile(grid, options.width * length, options.strength * std::sqrt(g / length));
}

}  // namespace seakeep::freesurface
