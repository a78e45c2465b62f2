// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Floating hemisphere at zero speed, deep water (issue 8): heave and surge added mass and damping
/// of the Rankine solver with the beach radiation condition against the multipole solution of
/// Hulme (1982, J. Fluid Mech. 121, 443-463) as computed by analytic/floating_hemisphere (checked
/// there against Hulme's Table 2 for surge and the energy identity; tests/unit/analytic/SOURCE.md).
/// The full range omega^2 a / g = 0.1-3 and the convergence study over the hull mesh, the grid
/// spacing, the undamped margin and the beach width and strength are in docs/validation.md
/// ("Zero speed"; bench/frequency/hemisphere_zero_speed_convergence.cpp); here two frequencies
/// near the damping peak of each mode keep the test to seconds.

#include "seakeep/analytic/floating_hemisphere.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace seakeep::frequency {
namespace {

constexpr double a = 1.0;  // radius [m]

// The tolerance, 3 %. On this mesh (32 x 12 panels on the half hemisphere, panel-averaged
// collocation, 20 free-surface panels per diameter at the hull, growth 1.2) the errors measured
// are <= 2.4 % (heave damping at Ka = 2); refining the hull to 48 x 16 changes the heave values by < 0.5 %,
// and the surge values move with the free-surface spacing at the waterline (docs/validation.md).
constexpr double tolerance = 0.03;

TEST(FloatingHemisphere, HeaveAndSurgeAgainstHulmeWithTheBeach) {
  const Environment env;
  const hull::Sphere body(a, Vec3::Zero(), hull::RevolutionPart::below_waterline);
  const mesh::PanelMesh hull = mesh::mesh_body_of_revolution(body, {.panels_length = 32, .panels_girth = 12});
  const freesurface::Waterline wl = freesurface::waterline_of(hull);
  const RadiationCondition beach{RadiationConditionKind::beach, 1.0, 1.0};
  const double mass = 2.0 / 3.0 * std::numbers::pi * env.rho * std::pow(a, 3);
  for (const double ka : {1.0, 2.0}) {
    const double omega = std::sqrt(ka * env.g / a);
    const freesurface::FreeSurfaceGrid grid(wl, beach_grid_options(wl, omega, 0.0, env.g, beach, {.growth = 1.2}));
    const RankineSolver solver(hull, grid, 0.0, env, Vec3::Zero(), ForceForm::pressure, beach,
                               HullCollocation::panel_average);
    const auto c = solver.radiation(omega);
    const auto heave = analytic::hemisphere_heave(ka);
    const auto surge = analytic::hemisphere_surge(ka);
    const double a33 = c.added_mass(2, 2) / mass, b33 = c.damping(2, 2) / (mass * omega);
    const double a11 = c.added_mass(0, 0) / mass, b11 = c.damping(0, 0) / (mass * omega);
    std::printf("Ka %.1f (%zu free-surface panels): a33 %.4f (Hulme %.4f)  b33 %.4f (%.4f)  a11 %.4f (%.4f)  b11 %.4f (%.4f)\n",
                ka, grid.n_panels(), a33, heave.added_mass, b33, heave.damping, a11, surge.added_mass, b11,
                surge.damping);
    EXPECT_NEAR(a33 / heave.added_mass, 1.0, tolerance) << "Ka " << ka;
    EXPECT_NEAR(b33 / heave.damping, 1.0, tolerance) << "Ka " << ka;
    EXPECT_NEAR(a11 / surge.added_mass, 1.0, tolerance) << "Ka " << ka;
    EXPECT_NEAR(b11 / surge.damping, 1.0, tolerance) << "Ka " << ka;
  }
}

}  // namespace
}  // namespace seakeep::frequency
