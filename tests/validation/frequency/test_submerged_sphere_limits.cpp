// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Zero-speed frequency limits of the Rankine solver on a submerged sphere (SOURCE.md): the
/// rigid-lid (omega -> 0) and phi = 0 (omega -> infinity) free surface act as a wall and as an
/// anti-wall, A33 = A0 (1 +/- (3/8)(a/h)^3 + O((a/h)^6)), A0 = 2/3 pi rho a^3 (Lamb 1932, §98).

#include "seakeep/frequency/rankine_solver.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace seakeep::frequency {
namespace {

constexpr double radius = 1.0;  // a [m]
constexpr double depth = 2.0;   // h, centre below z = 0 [m]

struct Case {
  RankineSolver solver;
  double a0;
};

Case sphere_case(int panels_length, int panels_girth) {
  const hull::Sphere sphere(radius, Vec3(0.0, 0.0, -depth));
  const mesh::PanelMesh hull =
      mesh::mesh_body_of_revolution(sphere, {.panels_length = panels_length, .panels_girth = panels_girth});
  // A submerged body has no waterline: a zero-width "waterline" over its length places the grid.
  const freesurface::Waterline wl{{-radius, radius}, {0.0, 0.0}};
  const freesurface::FreeSurfaceGrid grid(
      wl, {.upstream = 2.0, .downstream = 2.0, .side = 2.0, .panels_per_length = 6.0, .collocation_shift = 0.0});
  const Environment env;
  return {RankineSolver(hull, grid, 0.0, env), 2.0 / 3.0 * std::numbers::pi * env.rho * std::pow(radius, 3)};
}

TEST(SubmergedSphere, FreeSurfaceLimitsAreTheWallImages) {
  const Case c = sphere_case(32, 24);
  const auto lid = c.solver.limit(SurfaceCondition::rigid_lid);
  const auto inf = c.solver.limit(SurfaceCondition::infinite_frequency);
  const double eps3 = std::pow(radius / depth, 3);
  std::printf("unknowns %zu  A0 %.1f kg  A33 lid %.1f (first order %.1f)  inf %.1f (%.1f)  A11 lid %.1f (%.1f)  inf %.1f (%.1f)\n",
              c.solver.n_unknowns(), c.a0, lid.added_mass(2, 2), c.a0 * (1 + 3.0 / 8 * eps3), inf.added_mass(2, 2),
              c.a0 * (1 - 3.0 / 8 * eps3), lid.added_mass(0, 0), c.a0 * (1 + 3.0 / 16 * eps3), inf.added_mass(0, 0),
              c.a0 * (1 - 3.0 / 16 * eps3));
  // The mean of the two limits is A0 to O((a/h)^6) (0.07 %). What is left is the O(h) error of
  // centroid collocation on the curved sphere (baseflow's note: 3 % high at 1600 panels);
  // measured 3.4 % on this 32 x 24 half mesh.
  const double mesh_tol = 0.05;
  EXPECT_NEAR(0.5 * (lid.added_mass(2, 2) + inf.added_mass(2, 2)) / c.a0, 1.0, mesh_tol);
  // The difference is the image effect, (3/4)(a/h)^3 A0 = 9.4 % of A0 in heave (normal to the
  // surface) and half of it in surge. The mesh error largely cancels in it; the truncation of the
  // grid at 2 diameters from the centre does not. Measured 2.9 % (heave) and 0.2 % (surge).
  const double image_tol = 0.08;
  EXPECT_NEAR((lid.added_mass(2, 2) - inf.added_mass(2, 2)) / (0.75 * eps3 * c.a0), 1.0, image_tol);
  EXPECT_NEAR((lid.added_mass(0, 0) - inf.added_mass(0, 0)) / (0.375 * eps3 * c.a0), 1.0, image_tol);
  // Sway sees the same wall as surge (the sphere is axisymmetric about z).
  EXPECT_NEAR(lid.added_mass(1, 1) / lid.added_mass(0, 0), 1.0, mesh_tol);
  // Zero speed: no damping in either limit, and A symmetric.
  EXPECT_EQ(lid.damping.norm(), 0.0);
  EXPECT_EQ(inf.damping.norm(), 0.0);
  const double symmetry_tol = 0.01 * c.a0;  // discrete A is symmetric only to the mesh error
  EXPECT_NEAR((lid.added_mass - lid.added_mass.transpose()).norm(), 0.0, symmetry_tol);
  EXPECT_NEAR((inf.added_mass - inf.added_mass.transpose()).norm(), 0.0, symmetry_tol);
}

TEST(SubmergedSphere, MeshErrorShrinksUnderRefinement) {
  // Halving the panel size must roughly halve the O(h) error of the mean (measured 5.9 % -> 3.4 %).
  const auto mean_error = [](int nl, int ng) {
    const Case c = sphere_case(nl, ng);
    const double lid = c.solver.limit(SurfaceCondition::rigid_lid).added_mass(2, 2);
    const double inf = c.solver.limit(SurfaceCondition::infinite_frequency).added_mass(2, 2);
    return std::abs(0.5 * (lid + inf) / c.a0 - 1.0);
  };
  const double coarse = mean_error(16, 12);
  const double fine = mean_error(32, 24);
  const double max_ratio = 0.7;  // first order would give 0.5; allow for the cancelling O(h^2) part
  EXPECT_LT(fine, max_ratio * coarse) << "coarse " << coarse << ", fine " << fine;
}

TEST(SubmergedSphere, InfiniteFrequencySpeedTermsAreThoseOfTheDipole) {
  // §4.2 at omega -> infinity (sigma = i omega s_n + s_m): B35 = -rho int (phi[m5] - U phi_x[n5]) n3
  // and B53 = rho U int phi_x[n3] n5. NK has m5 = U n3, so phi[m5] = U phi[n3] exactly and
  // B35 = U A33 + rho U int phi_x[n5] n3. For the dipole of a sphere in unbounded fluid (surface
  // gradient -V/2 + (3/2)(V.n) n; pitch about O above the centre = surge times the depth) both
  // remaining integrals vanish by symmetry: B35 = U A33 and B53 = 0. This checks the m_j
  // right-hand side and the fluid-side phi_x force term away from any waterline. (It also shows that
  // B35 = -B53 does not hold for NK with uniform-stream m_j on a bluff body.)
  constexpr double deep = 4.0;  // centre depth [m]: phi = 0 image effects ~ (a/h)^3 / 8 = 0.2 %
  const hull::Sphere sphere(radius, Vec3(0.0, 0.0, -deep));
  const mesh::PanelMesh hull = mesh::mesh_body_of_revolution(sphere, {.panels_length = 16, .panels_girth = 12});
  const freesurface::FreeSurfaceGrid grid(freesurface::Waterline{{-radius, radius}, {0.0, 0.0}},
                                          {.upstream = 2.0, .downstream = 2.0, .side = 2.0, .panels_per_length = 6.0,
                                           .collocation_shift = 0.0});
  const double speed = 1.0;
  const RankineSolver solver(hull, grid, speed);
  const auto c = solver.limit(SurfaceCondition::infinite_frequency);
  const double ua33 = speed * c.added_mass(2, 2);
  std::printf("B35 %.2f  B53 %.2f  U A33 %.2f\n", c.damping(2, 4), c.damping(4, 2), ua33);
  // Images in z = 0 and the mesh: measured 0.3 % (B35) and 0.25 % (B53) of U A33.
  const double dipole_tol = 0.01;
  EXPECT_NEAR(c.damping(2, 4) / ua33, 1.0, dipole_tol);
  EXPECT_NEAR(c.damping(4, 2) / ua33, 0.0, dipole_tol);
  // Tuck's form of the force, rho int (i omega n_k - m_k) phi_j: B35 = -B53 = U A33 identically.
  const RankineSolver tuck(hull, grid, speed, Environment{}, Vec3::Zero(), ForceForm::tuck);
  const auto t = tuck.limit(SurfaceCondition::infinite_frequency);
  const double identity_tol = 1e-12;  // the same sums in another order
  EXPECT_NEAR(t.damping(2, 4) / ua33, 1.0, identity_tol);
  EXPECT_NEAR(t.damping(4, 2) / ua33, -1.0, identity_tol);
  EXPECT_EQ(t.added_mass, c.added_mass) << "A(inf) does not depend on the form";
}

TEST(SubmergedSphere, ForwardSpeedRunsStopBelowTheQuarterTau) {
  const Case c = sphere_case(8, 6);
  EXPECT_THROW((void)c.solver.radiation(1.0), InputError) << "zero speed has no radiation condition here";
  EXPECT_THROW((void)c.solver.limit(SurfaceCondition::linearized), InputError);
}

}  // namespace
}  // namespace seakeep::frequency
