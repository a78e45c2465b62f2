// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Forced heave and pitch of the thesis's first Wigley (Journée III, L = 3 m, hull 30 x 6 half
// panels) at Fr 0.2 below tau = omega U / g = 1/4 (issue 8): omega sqrt(L/g) = 1.0 and 1.2
// (tau = 0.20, 0.24), where waves also run ahead of the ship. a33, b33, a55, b55 of the
// time-domain Neumann-Kelvin solver (RK4 at rk4_time_step of the hull spacing, amplitude ramped
// over 2 periods, Fourier coefficients over the last 12 of 40 periods) against the
// frequency-domain Neumann-Kelvin solver with the beach radiation condition (width 1 capped
// longest wavelength, nu_max = omega) and the time domain's x-derivatives
// (SurfaceDerivative::differences: its rows are the time domain's semi-discrete conditions at
// e^{i omega t}, frequency/difference_blocks.hpp). Both on the same hull mesh and the same
// free-surface grid: frequency::beach_grid_options at each frequency, 10 panels per length (the
// hull's) uniform over 0.5 L around the hull, then growing by 1.2 up to 0.4 L, 6 L upstream and
// downstream, the beach 4 L wide on every outer edge (1512 panels); the time-domain beach has the
// same profile (4 L, nu_max = omega). So what is compared is the radiation condition: the time
// domain's causal start against the beach's limiting absorption. Tolerance 5 % (issue 8).
// Measured (stop 23): tau = 0.20 a33 +0.00, b33 +0.02, a55 +0.03, b55 +0.0 %; tau = 0.24 -0.03,
// +0.07, -0.04, +0.6 % (over windows ending at 16-40 periods b55 scatters by +-2 % at tau = 0.24:
// an oscillation near g/(4U) decays slowly). Against the sheet's derivatives (the default) the
// time domain differs by up to +10 % (b55, tau = 0.20) and +31 % (b55, tau = 0.24): that is the
// two discretizations, not the radiation condition (SOURCE.md).

#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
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
#include <map>
#include <numbers>
#include <vector>

namespace seakeep::timedomain {
namespace {

constexpr double tolerance = 0.05;  // issue 8
constexpr double froude = 0.2;
constexpr double panels_per_length = 10.0;
constexpr int periods = 40;
constexpr int window = 12;

// Nondimensional a33, b33, a55, b55 of both methods: a33/(rho V), b33/(rho V sqrt(g/L)),
// a55/(rho V L^2), b55/(rho V L^2 sqrt(g/L)).
struct Comparison {
  std::array<double, 4> time_domain{};
  std::array<double, 4> frequency_domain{};
};

Comparison compute(double omega_nd) {
  const Environment env;
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = 30, .panels_girth = 6});
  const auto hs = hydrostatics::compute_hydrostatics(hull);
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = froude * std::sqrt(env.g * length);
  const double tn = std::sqrt(length / env.g);
  const double rv = env.rho * hs.volume;
  const double omega = omega_nd / tn;
  const double period = 2.0 * std::numbers::pi / omega;

  frequency::RadiationCondition beach{frequency::RadiationConditionKind::beach, 1.0, 1.0};
  beach.derivative = frequency::SurfaceDerivative::differences;
  const frequency::BeachGridSettings settings{.panels_per_length = panels_per_length, .growth = 1.2, .uniform_lengths = 0.5};
  const freesurface::FreeSurfaceGrid grid(wl, frequency::beach_grid_options(wl, omega, speed, env.g, beach, settings));
  const frequency::RankineSolver fd(hull, grid, speed, env, Vec3::Zero(), frequency::ForceForm::pressure, beach);
  const auto ref = fd.radiation(omega);

  const freesurface::BeachOptions td_beach{.width = frequency::beach_width_at(beach, omega, speed, env.g, length) / length,
                                           .strength = beach.beach_strength * omega_nd};
  const TimeDomainSolver td(hull, grid, influence::YReflection::even, env, Vec3::Zero(), {.beach = td_beach});
  const std::array<double, 2> amplitudes{0.01, 0.01 / length};
  const std::array<int, 2> modes{2, 4};
  std::vector<Problem> problems;
  for (std::size_t m = 0; m < 2; ++m)
    problems.push_back(forced_motion(speed, modes[m], HarmonicMotion{amplitudes[m], omega, 2.0 * period}));
  const double steps = std::ceil(period / rk4_time_step(grid.nominal_spacing(), speed, env.g));
  const History h = td.run(problems, {.time_step = period / steps, .duration = periods * period});

  Comparison c;
  for (std::size_t m = 0; m < 2; ++m) {
    const int k = modes[m];
    std::vector<double> f;
    for (const auto& v : h.force[m]) f.push_back(v(k));
    const auto ab = radiation_coefficients(harmonic_amplitude(h.time, f, omega, window), omega, amplitudes[m]);
    const double scale = m == 0 ? rv : rv * length * length;
    c.time_domain[2 * m] = ab.added_mass / scale;
    c.time_domain[2 * m + 1] = ab.damping / scale * tn;
    c.frequency_domain[2 * m] = ref.added_mass(k, k) / scale;
    c.frequency_domain[2 * m + 1] = ref.damping(k, k) / scale * tn;
  }
  std::printf("omega' %.2f (tau %.2f), %zu free-surface panels, %.0f steps/T, stepping %.1f s\n", omega_nd,
              omega_nd * froude, grid.n_panels(), steps, h.seconds_stepping);
  const char* names[4] = {"a33", "b33", "a55", "b55"};
  for (std::size_t i = 0; i < 4; ++i)
    std::printf("  %s TD %.5f FD %.5f (%+.2f %%)\n", names[i], c.time_domain[i], c.frequency_domain[i],
                100 * (c.time_domain[i] / c.frequency_domain[i] - 1));
  return c;
}

// One computation per frequency per process, shared by the tests of that frequency.
const Comparison& comparison(double omega_nd) {
  static std::map<double, Comparison> cache;
  auto it = cache.find(omega_nd);
  if (it == cache.end()) it = cache.emplace(omega_nd, compute(omega_nd)).first;
  return it->second;
}

enum Coefficient { a33 = 0, b33 = 1, a55 = 2, b55 = 3 };

void expect_agreement(double omega_nd, Coefficient i) {
  const Comparison& c = comparison(omega_nd);
  const char* names[4] = {"a33", "b33", "a55", "b55"};
  EXPECT_NEAR(c.time_domain[i] / c.frequency_domain[i], 1.0, tolerance)
      << names[i] << " at omega' " << omega_nd << ", TD " << c.time_domain[i] << ", FD " << c.frequency_domain[i];
}

// One test per frequency: CTest runs each test as its own process.
TEST(LowTauForcedMotions, HeaveAndPitchAddedMassAndDampingAtTau020) {
  for (const Coefficient i : {a33, b33, a55, b55}) expect_agreement(1.0, i);
}

TEST(LowTauForcedMotions, HeaveAndPitchAddedMassAndDampingAtTau024) {
  for (const Coefficient i : {a33, b33, a55, b55}) expect_agreement(1.2, i);
}

}  // namespace
}  // namespace seakeep::timedomain
