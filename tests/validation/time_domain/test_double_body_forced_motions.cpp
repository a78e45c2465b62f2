// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The double-body linearization of the time domain (SolverOptions::double_body; equation sheet
// §2.1) against the frequency-domain double-body solver on the same hull mesh: forced heave and
// pitch of Journée III (L = 3 m, hull 50 x 10 half panels) at Fr 0.3, omega sqrt(L/g) = 3, 15
// free-surface panels per length, m_j by the surface fit in both. Tolerance 5 % (issue 7, as for
// Neumann-Kelvin) for a33, b33, a55; b55 converges at first order in both linearizations (SOURCE.md)
// and is not asserted here. The linearization's own effect, the change of a55 from Neumann-Kelvin
// to the double body (+18 % in the frequency domain), must be reproduced within 2 % of the ratio:
// both runs share the grid and its discretization error, which divides out.
// Measured: SOURCE.md.

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace seakeep::timedomain {
namespace {

constexpr std::array<int, 2> modes{2, 4};  // heave, pitch

// {A, B} of heave and pitch at omega from one run with both problems.
std::array<AddedMassDamping, 2> forced_heave_and_pitch(const TimeDomainSolver& td, double speed, double omega,
                                                       double length) {
  const std::array<double, 2> amplitudes{0.01, 0.01 / length};
  std::vector<Problem> problems;
  for (std::size_t m = 0; m < 2; ++m)
    problems.push_back(forced_motion(speed, modes[m], HarmonicMotion{amplitudes[m], omega, 4.0 * std::numbers::pi / omega}));
  const double period = 2.0 * std::numbers::pi / omega;
  const History h = td.run(problems, {.time_step = period / 40.0, .duration = 12.0 * period});
  std::array<AddedMassDamping, 2> out;
  for (std::size_t m = 0; m < 2; ++m) {
    std::vector<double> f;
    for (const auto& v : h.force[m]) f.push_back(v(modes[m]));
    out[m] = radiation_coefficients(harmonic_amplitude(h.time, f, omega, 4), omega, amplitudes[m]);
  }
  return out;
}

TEST(DoubleBodyTimeDomain, HeaveAndPitchMatchTheFrequencyDomainDoubleBody) {
  const Environment env;
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = 50, .panels_girth = 10});
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length), tn = std::sqrt(length / env.g);
  const double omega = 3.0 / tn, ppl = 15.0;
  const baseflow::DoubleBodyFlow flow(hull, speed);

  const freesurface::FreeSurfaceGrid fd_grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.6, .panels_per_length = ppl});
  const frequency::RankineSolver fd_db(hull, fd_grid,
                                       frequency::double_body_samples(flow, fd_grid, speed, baseflow::MTermMethod::surface_fit), env);
  const frequency::RankineSolver fd_nk(hull, fd_grid, speed, env);
  const freesurface::FreeSurfaceGrid grid(
      wl, {.upstream = 0.8, .downstream = 1.6, .side = 1.4, .panels_per_length = ppl, .collocation_shift = 0.0});
  const TimeDomainSolver td_db(hull, grid, influence::YReflection::even, env, Vec3::Zero(),
                               {.beach = {.width = 0.4}, .double_body = &flow});
  const TimeDomainSolver td_nk(hull, grid, influence::YReflection::even, env, Vec3::Zero(), {.beach = {.width = 0.4}});
  const auto db = forced_heave_and_pitch(td_db, speed, omega, length);
  const auto nk = forced_heave_and_pitch(td_nk, speed, omega, length);
  const auto ref_db = fd_db.radiation(omega), ref_nk = fd_nk.radiation(omega);

  for (std::size_t m = 0; m < 2; ++m) {
    const int k = modes[m];
    const double a = db[m].added_mass / ref_db.added_mass(k, k), b = db[m].damping / ref_db.damping(k, k);
    std::printf("mode %d: double body TD / FD: a %+.2f %%, b %+.2f %%; NK TD / FD: a %+.2f %%, b %+.2f %%\n", k + 1,
                100 * (a - 1), 100 * (b - 1), 100 * (nk[m].added_mass / ref_nk.added_mass(k, k) - 1),
                100 * (nk[m].damping / ref_nk.damping(k, k) - 1));
    EXPECT_NEAR(a, 1.0, 0.05) << "a" << k + 1 << k + 1;
    if (k == 2) {
      EXPECT_NEAR(b, 1.0, 0.05) << "b33";
    }
  }
  const double td_ratio = db[1].added_mass / nk[1].added_mass;
  const double fd_ratio = ref_db.added_mass(4, 4) / ref_nk.added_mass(4, 4);
  std::printf("a55 double body / Neumann-Kelvin: TD %.4f, FD %.4f\n", td_ratio, fd_ratio);
  EXPECT_GT(fd_ratio, 1.1) << "the linearization must matter for this check to mean anything";
  EXPECT_NEAR(td_ratio / fd_ratio, 1.0, 0.02);
}

}  // namespace
}  // namespace seakeep::timedomain
