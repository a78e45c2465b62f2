// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/freesurface/beach.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seakeep::freesurface {
namespace {

TEST(Beach, QuadraticRampFromTheInnerEdgeToTheBoundary) {
  const auto hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                 {.panels_length = 10, .panels_girth = 3, .cluster_ends = false});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 0.5, .downstream = 1.0, .side = 0.8, .panels_per_length = 10,
                                           .waterline_rows = 1, .collocation_shift = 0.0});
  const double g = 9.81, length = grid.ship_length();
  const Eigen::VectorXd nu = beach_damping(grid, {.width = 0.3, .strength = 2.0}, g);
  const double nu_max = 2.0 * std::sqrt(g / length);
  const double x_max = grid.x_nodes().back();
  for (std::size_t p = 0; p < grid.n_panels(); ++p) {
    const auto c = grid.mesh().panel(p).centroid();
    const auto i = static_cast<Eigen::Index>(p);
    EXPECT_GE(nu(i), 0.0);
    EXPECT_LE(nu(i), nu_max);
    if (std::abs(c.x()) < 0.5 * length && c.y() < 0.5 * length) {
      EXPECT_EQ(nu(i), 0.0);  // around the hull
    }
  }
  // The first panel of the upstream edge, half a panel (0.3 m / 2) inside: nu_max (1 - 0.15/0.9)^2.
  const auto edge = static_cast<Eigen::Index>(grid.index(grid.n_streamwise() - 1, 0));
  const double d = x_max - grid.mesh().panel(static_cast<std::size_t>(edge)).centroid().x();
  EXPECT_NEAR(nu(edge), nu_max * std::pow((0.3 * length - d) / (0.3 * length), 2), 1e-12);
  EXPECT_THROW((void)beach_damping(grid, {.width = -0.1, .strength = 1.0}, g), InputError);
  EXPECT_THROW((void)beach_damping(grid, {.width = 0.75, .strength = 1.0}, g), InputError);
  EXPECT_EQ(beach_damping(grid, {.width = 0.0, .strength = 1.0}, g).norm(), 0.0);
}

}  // namespace
}  // namespace seakeep::freesurface
