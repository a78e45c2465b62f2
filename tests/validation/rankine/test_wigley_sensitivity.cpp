// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The thesis's sensitivity case (ch. 6, theory/3 §3): the first Wigley (Journée III, L = 3 m),
// Fr 0.3, omega sqrt(L/g) = 3.5, head seas, double-body linearization, hull 50 x 10 panels on the
// half hull, the second free-surface grid ("Seconda": 0.4 L ahead, 0.8 L behind, 1.6 L aside) at
// 30 panels per ship length. Reference: table contab1 of the thesis, row 30 of that block
// (SOURCE.md). Tolerance 5 % (issue 4): the thesis's own spread between neighbouring rows and
// grids at 25-35 panels is 1-2 % for a33, b33 and up to 12 % for b55 (its two solution
// families); our m_j (surface fit, docs/theory/baseflow.md) differ from the thesis's
// extrapolation, which moves a55, b55 by a few per cent.
// Motions: heave and pitch RAOs against table contab3 of the same row (xi3/A and xi5 L/A, phases
// relative to the incident crest at O). The thesis gives no mass data beyond a free-floating hull
// with its CG 10 % of the draft below z = 0; the radii of gyration are Journee's 0.25 L (pitch)
// and an assumed 0.35 B (roll, uncoupled here). Tolerance 5 % and 5 deg: the thesis's own spread
// at 25-35 panels is 0.7 % and 0.2 deg, and the unknown k_yy moves the pitch resonance.

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/motions/equation_of_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace seakeep::frequency {
namespace {

TEST(WigleySensitivityCase, DoubleBodyCoefficientsMatchTheThesisTable) {
  const Environment env;
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = 50, .panels_girth = 10});
  const auto hs = hydrostatics::compute_hydrostatics(hull);
  const double volume = hs.volume;
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length);
  const double omega = 3.5 * std::sqrt(env.g / length);
  const freesurface::FreeSurfaceGrid grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.6, .panels_per_length = 30});
  const baseflow::DoubleBodyFlow db(hull, 1.0);
  const RankineSolver solver(hull, grid, double_body_samples(db, grid, speed, baseflow::MTermMethod::surface_fit), env);
  const IncidentWave wave = incident_wave_at_encounter(omega, speed, std::numbers::pi, env.g);
  const FrequencyResult r = solver.solve(omega, std::span(&wave, 1));
  const auto& c = r.radiation;
  const double rv = env.rho * volume;
  const double t = std::sqrt(length / env.g);
  const double a33 = c.added_mass(2, 2) / rv, b33 = c.damping(2, 2) / rv * t;
  const double a55 = c.added_mass(4, 4) / (rv * length * length), b55 = c.damping(4, 4) / (rv * length * length) * t;
  std::printf("N = %zu: a33 %.5f b33 %.4f a55 %.5f b55 %.5f\n", solver.n_unknowns(), a33, b33, a55, b55);
  // contab1, second block, 30 panels per length.
  const double tolerance = 0.05;
  EXPECT_NEAR(a33 / 0.49133, 1.0, tolerance);
  EXPECT_NEAR(b33 / 1.8247, 1.0, tolerance);
  EXPECT_NEAR(a55 / 0.023527, 1.0, tolerance);
  EXPECT_NEAR(b55 / 0.053367, 1.0, tolerance);

  const auto mass = hydrostatics::mass_from_radii_of_gyration(rv, {hs.centre_of_buoyancy.x(), 0.0, -0.1 * hs.draft()},
                                                              {0.35 * hs.beam(), 0.25 * length, 0.25 * length});
  const baseflow::HullFlow hull_flow = baseflow::hull_flow(db, baseflow::MTermMethod::surface_fit);
  hydrostatics::Matrix6 restoring = baseflow::double_body_speed_correction(hull, hull_flow, env.rho);
  restoring *= speed * speed;
  restoring += hydrostatics::restoring_matrix(hs, mass, env);
  const auto xi = motions::solve_motion(motions::make_motion_system(mass, restoring), c, omega, r.excitation[0]);
  const double deg = 180.0 / std::numbers::pi;
  std::printf("xi3/A %.4f (%.2f deg), xi5 L/A %.4f (%.2f deg)\n", std::abs(xi(2)), std::arg(xi(2)) * deg,
              std::abs(xi(4)) * length, std::arg(xi(4)) * deg);
  EXPECT_NEAR(std::abs(xi(2)) / 1.0486, 1.0, tolerance);
  EXPECT_NEAR(std::arg(xi(2)) * deg, -6.4969, 5.0);
  EXPECT_NEAR(std::abs(xi(4)) * length / 8.5967, 1.0, tolerance);
  EXPECT_NEAR(std::arg(xi(4)) * deg, -118.51, 5.0);
}

}  // namespace
}  // namespace seakeep::frequency
