// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The thesis's first Wigley (Journée III, L = 3 m) as the forced-motion benches mesh it, with the
/// scales their nondimensional coefficients use.

#pragma once

#include "seakeep/core/environment.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <cmath>

namespace seakeep::bench {

struct JourneeIII {
  mesh::PanelMesh hull;           ///< half hull, panels_length x panels_girth
  freesurface::Waterline waterline;
  double length = 0.0;            ///< waterline length L [m]
  double speed = 0.0;             ///< U = Fr sqrt(g L) [m/s]
  double rho_volume = 0.0;        ///< rho V [kg]: a33 / (rho V), a55 / (rho V L^2)
  double time_scale = 0.0;        ///< sqrt(L / g) [s]: omega' = omega sqrt(L / g)
};

inline JourneeIII journee_iii(double froude, int panels_length, int panels_girth, const Environment& env) {
  JourneeIII c{mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                            {.panels_length = panels_length, .panels_girth = panels_girth}),
               {}};
  c.waterline = freesurface::waterline_of(c.hull);
  c.length = c.waterline.x.back() - c.waterline.x.front();
  c.speed = froude * std::sqrt(env.g * c.length);
  c.rho_volume = env.rho * hydrostatics::compute_hydrostatics(c.hull).volume;
  c.time_scale = std::sqrt(c.length / env.g);
  return c;
}

}  // namespace seakeep::bench
