// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The compressed path of the Rankine solver (hierarchical matrices + GMRES, issue 9) against
/// the dense LU path on the frequency-domain validation cases: Journee's Wigley III at Fr 0.3 with
/// the thesis's shifted collocation (Neumann-Kelvin and double body) and the floating hemisphere
/// at zero speed with the beach and panel-averaged hull rows. Issue 9 asks for 1e-4 relative in
/// A, B and X; the compression tolerance 1e-6 and the GMRES tolerance 1e-8 leave two orders
/// of margin. Scale of an entry: the largest |A_ii| (|B_ii|, |X_k|) of the modes it couples,
/// because the small cross terms carry the absolute error of the large ones.

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/compressed_influence.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace seakeep::frequency {
namespace {

const Environment env;
constexpr double tolerance = 1e-4;  // issue 9

LinearSolverOptions compressed() { return {.kind = LinearSolverKind::compressed}; }
LinearSolverOptions dense() { return {.kind = LinearSolverKind::dense_lu}; }

// Largest relative difference of a (compressed) from b (dense), each entry against the larger
// diagonal scale of its two modes.
double relative_difference(const Eigen::Matrix<double, 6, 6>& a, const Eigen::Matrix<double, 6, 6>& b) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scale = std::max(std::abs(b(i, i)), std::abs(b(j, j)));
      if (scale > 0.0) worst = std::max(worst, std::abs(a(i, j) - b(i, j)) / scale);
    }
  return worst;
}

double relative_difference(const results::Vector6c& a, const results::Vector6c& b) {
  double worst = 0.0;
  for (int k = 0; k < 6; ++k)
    if (std::abs(b(k)) > 1e-9 * b.cwiseAbs().maxCoeff()) worst = std::max(worst, std::abs(a(k) - b(k)) / std::abs(b(k)));
  return worst;
}

void compare(const char* name, const RankineSolver& c, const RankineSolver& d, double omega,
             std::span<const IncidentWave> waves) {
  ASSERT_EQ(c.linear_solver(), LinearSolverKind::compressed);
  ASSERT_EQ(d.linear_solver(), LinearSolverKind::dense_lu);
  const FrequencyResult rc = c.solve(omega, waves);
  const FrequencyResult rd = d.solve(omega, waves);
  const double da = relative_difference(rc.radiation.added_mass, rd.radiation.added_mass);
  const double db = relative_difference(rc.radiation.damping, rd.radiation.damping);
  double dx = 0.0;
  for (std::size_t w = 0; w < waves.size(); ++w) dx = std::max(dx, relative_difference(rc.excitation[w], rd.excitation[w]));
  std::printf("%s: N = %zu, compressed %.1f MB vs dense %.1f MB; GMRES %d + %d iterations; |dA| %.2e |dB| %.2e |dX| %.2e\n",
              name, c.n_unknowns(), c.influence_bytes() / 1e6, d.influence_bytes() / 1e6, rc.linear_solves[0].iterations,
              rc.linear_solves[1].iterations, da, db, dx);
  EXPECT_LT(da, tolerance) << name;
  EXPECT_LT(db, tolerance) << name;
  EXPECT_LT(dx, tolerance) << name;
  EXPECT_LE(rc.linear_solves[0].residual, 1e-8);
  EXPECT_LE(rc.linear_solves[1].residual, 1e-8);
}

struct Wigley {
  mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                      {.panels_length = 24, .panels_girth = 8});
  freesurface::FreeSurfaceGrid grid{freesurface::waterline_of(hull),
                                    {.upstream = 0.5, .downstream = 1.0, .side = 1.0, .panels_per_length = 20}};
  double speed = 0.3 * std::sqrt(env.g * 3.0);
};

TEST(CompressedSolver, WigleyNeumannKelvinShiftedCollocation) {
  const Wigley w;
  const RankineSolver c(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        compressed());
  const RankineSolver d(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        dense());
  const double omega = 3.0 * std::sqrt(env.g / 3.0);
  const std::array<IncidentWave, 2> waves{incident_wave_at_encounter(omega, w.speed, std::numbers::pi, env.g),
                                          incident_wave_at_encounter(omega, w.speed, 0.75 * std::numbers::pi, env.g)};
  compare("Wigley III NK Fr 0.3 omega' 3", c, d, omega, waves);
  // The far field is compressed even at this size: the hierarchical matrices take 0.47 of the
  // dense blocks (measured; 1.0 if nothing were compressed). The preconditioner's near-field
  // entries come on top (influence_bytes).
  ASSERT_NE(c.compressed_influence(), nullptr);
  EXPECT_LT(static_cast<double>(c.compressed_influence()->bytes()), 0.6 * static_cast<double>(d.influence_bytes()));
}

TEST(CompressedSolver, WigleyWithACoarseLevelAndWithoutTheNearFieldTail) {
  // The preconditioner changes the iterations, never the answer: the two-level form (cells of
  // L / 7) and the near field without its far-field tail agree with the dense LU as the default.
  const Wigley w;
  const RankineSolver d(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        dense());
  const double omega = 3.0 * std::sqrt(env.g / 3.0);
  const std::array<IncidentWave, 1> waves{incident_wave_at_encounter(omega, w.speed, std::numbers::pi, env.g)};
  LinearSolverOptions coarse = compressed();
  coarse.coarse_spacing = 3.0 / 7.0;
  const RankineSolver c(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        coarse);
  compare("Wigley III NK, coarse level L/7", c, d, omega, waves);
  LinearSolverOptions no_tail = compressed();
  no_tail.near_field_tail = false;
  const RankineSolver t(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        no_tail);
  compare("Wigley III NK, near field without its tail", t, d, omega, waves);
  coarse.coarse_spacing = -1.0;
  EXPECT_THROW(RankineSolver(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {},
                             HullCollocation::centroid, coarse),
               InputError);
}

TEST(CompressedSolver, WigleyDoubleBody) {
  const Wigley w;
  const baseflow::DoubleBodyFlow flow(w.hull, w.speed);
  const auto samples = [&] { return double_body_samples(flow, w.grid, w.speed, baseflow::MTermMethod::surface_fit); };
  const RankineSolver c(w.hull, w.grid, samples(), env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        compressed());
  const RankineSolver d(w.hull, w.grid, samples(), env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        dense());
  const double omega = 4.375 * std::sqrt(env.g / 3.0);
  const std::array<IncidentWave, 1> waves{incident_wave_at_encounter(omega, w.speed, std::numbers::pi, env.g)};
  compare("Wigley III double body Fr 0.3 omega' 4.375", c, d, omega, waves);
}

TEST(CompressedSolver, HemisphereZeroSpeedBeach) {
  const hull::Sphere sphere(1.0, Vec3::Zero(), hull::RevolutionPart::below_waterline);
  const mesh::PanelMesh hull = mesh::mesh_body_of_revolution(sphere, {.panels_length = 16, .panels_girth = 6});
  const double omega = std::sqrt(1.0 * env.g);  // Ka = 1
  const RadiationCondition beach{RadiationConditionKind::beach, 1.0, 1.0};
  const freesurface::Waterline wl = freesurface::waterline_of(hull);
  const freesurface::FreeSurfaceGrid grid(wl, beach_grid_options(wl, omega, 0.0, env.g, beach, {.panels_per_length = 12}));
  const RankineSolver c(hull, grid, 0.0, env, Vec3::Zero(), ForceForm::pressure, beach, HullCollocation::panel_average,
                        compressed());
  const RankineSolver d(hull, grid, 0.0, env, Vec3::Zero(), ForceForm::pressure, beach, HullCollocation::panel_average,
                        dense());
  const std::array<IncidentWave, 1> waves{incident_wave_at_encounter(omega, 0.0, std::numbers::pi, env.g)};
  compare("hemisphere zero speed Ka 1 beach", c, d, omega, waves);
}

TEST(CompressedSolver, AutomaticChoiceFollowsTheSize) {
  const Wigley w;
  const RankineSolver small(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                            {.kind = LinearSolverKind::automatic, .automatic_limit = w.hull.n_panels() + w.grid.n_panels()});
  EXPECT_EQ(small.linear_solver(), LinearSolverKind::dense_lu);
  const RankineSolver large(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                            {.kind = LinearSolverKind::automatic, .automatic_limit = w.hull.n_panels() + w.grid.n_panels() - 1});
  EXPECT_EQ(large.linear_solver(), LinearSolverKind::compressed);
}

TEST(CompressedSolver, NonConvergenceIsReportedWithItsFigures) {
  const Wigley w;
  const RankineSolver c(w.hull, w.grid, w.speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                        {.kind = LinearSolverKind::compressed, .gmres_max_iterations = 2});
  try {
    (void)c.radiation(3.0 * std::sqrt(env.g / 3.0));
    FAIL() << "two GMRES iterations were enough";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("GMRES did not converge"), std::string::npos) << e.what();
    EXPECT_EQ(e.iterations(), 2);
    EXPECT_GT(e.residual(), 1e-8);
  }
}

}  // namespace
}  // namespace seakeep::frequency
