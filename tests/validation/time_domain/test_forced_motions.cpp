// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Forced heave and pitch of the thesis's first Wigley (Journée III, L = 3 m, hull 50 x 10 half
// panels) at Fr 0.3, omega sqrt(L/g) = 3 and 4.375 (the thesis's time-domain cases, ch. 7 figures
// heavemono/pitchmono; theory/4 §2): a33, b33, a55, b55 from the time-domain Neumann-Kelvin solver
// (RK4, amplitude ramped over 2 periods, Fourier coefficients over the last 4 periods of 12) at 35
// free-surface panels per length against the frequency-domain Neumann-Kelvin solver on the same
// hull mesh at 80 panels per length. Tolerance 5 % (issue 7) on all four. Each solver is refined in
// its own free surface: the time domain's b55 moves by +0.6 % from 35 to 60 panels/L, the frequency
// domain's (shifted collocation) keeps falling, by 0.6-1.0 % per 20 panels/L up to 140
// (bench/frequency/forced_motion_reference_convergence.cpp), toward the time domain's. At the same
// density all four meet 5 % from 60 panels/L, a grid too large for a test. Measured: SOURCE.md.

#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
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

// A and B of heave and pitch at the two frequencies: [frequency][mode] = {A, B}.
using Coefficients = std::array<std::array<AddedMassDamping, 2>, 2>;

// One time-domain run with the four problems. The periods are in the ratio 35 : 24, so
// dt = T(3) / 70 makes both whole numbers of steps (70 and 48 per period).
Coefficients time_domain(const mesh::PanelMesh& hull, const freesurface::Waterline& wl, double ppl, double speed,
                         const std::array<double, 2>& omegas, const std::array<double, 2>& amplitudes) {
  // A wider grid than the frequency domain's, its outer 0.4 L a beach (default strength), no shift.
  const freesurface::FreeSurfaceGrid grid(
      wl, {.upstream = 0.8, .downstream = 1.6, .side = 1.4, .panels_per_length = ppl, .collocation_shift = 0.0});
  const TimeDomainSolver td(hull, grid, influence::YReflection::even, {}, Vec3::Zero(), {.beach = {.width = 0.4}});
  std::vector<Problem> problems;
  for (const double omega : omegas)
    for (std::size_t m = 0; m < 2; ++m) {
      const HarmonicMotion motion{.amplitude = amplitudes[m], .omega = omega, .ramp_time = 4.0 * std::numbers::pi / omega};
      problems.push_back(forced_motion(speed, modes[m], motion));
    }
  const double period_low = 2.0 * std::numbers::pi / omegas[0];
  const History h = td.run(problems, {.time_step = period_low / 70.0, .duration = 12.0 * period_low});
  std::printf("TD %g panels/L: N = %zu, %zu steps in %.1f s\n", ppl, td.n_unknowns(), h.time.size() - 1,
              h.seconds_stepping);
  Coefficients c;
  for (std::size_t w = 0; w < 2; ++w)
    for (std::size_t m = 0; m < 2; ++m) {
      std::vector<double> f;
      for (const auto& v : h.force[2 * w + m]) f.push_back(v(modes[m]));
      c[w][m] = radiation_coefficients(harmonic_amplitude(h.time, f, omegas[w], 4), omegas[w], amplitudes[m]);
    }
  return c;
}

TEST(ForcedMotions, HeaveAndPitchCoefficientsMatchTheFrequencyDomainSolver) {
  const Environment env;
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = 50, .panels_girth = 10});
  const auto hs = hydrostatics::compute_hydrostatics(hull);
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length);
  const double tn = std::sqrt(length / env.g);
  const double rv = env.rho * hs.volume;
  const std::array<double, 2> omegas{3.0 / tn, 4.375 / tn};
  const std::array<double, 2> amplitudes{0.01, 0.01 / length};
  // Above 6000 unknowns (here 23 028) the frequency domain takes the compressed path.
  const freesurface::FreeSurfaceGrid fd_grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.6, .panels_per_length = 80});
  const frequency::RankineSolver fd(hull, fd_grid, speed, env);
  const Coefficients td = time_domain(hull, wl, 35, speed, omegas, amplitudes);

  const double tolerance = 0.05;
  for (std::size_t w = 0; w < 2; ++w) {
    const auto ref = fd.radiation(omegas[w]);
    for (std::size_t m = 0; m < 2; ++m) {
      const int k = modes[m];
      const double a_ref = ref.added_mass(k, k), b_ref = ref.damping(k, k);
      const double a = td[w][m].added_mass, b = td[w][m].damping;
      const double scale = m == 0 ? rv : rv * length * length;
      std::printf("omega' %.3f, mode %d: TD a %.5f b %.5f; FD a %.5f b %.5f (%+.2f %%, %+.2f %%)\n", omegas[w] * tn,
                  k + 1, a / scale, b / scale * tn, a_ref / scale, b_ref / scale * tn, 100 * (a / a_ref - 1),
                  100 * (b / b_ref - 1));
      EXPECT_NEAR(a / a_ref, 1.0, tolerance) << "omega' " << omegas[w] * tn << " a" << k + 1 << k + 1;
      EXPECT_NEAR(b / b_ref, 1.0, tolerance) << "omega' " << omegas[w] * tn << " b" << k + 1 << k + 1;
    }
  }
}

}  // namespace
}  // namespace seakeep::timedomain
