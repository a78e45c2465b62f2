// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Journée III (L = 3 m) at Fr 0.3 in following seas (beta = 0), lambda/L = 0.5-3 (issue 8): every
/// encounter frequency has tau < 1/4, so the beach radiation condition solves them all; the
/// encounter mapping omega_e = omega0 - U omega0^2 / g is multiple-valued (omega_e < 0 for the
/// short waves the ship overtakes, lambda < 2 pi U^2 / g = 0.57 L).
/// Checks, each with its source:
/// - the long-wave limits of the RAOs (heave -> 1, pitch -> k0 per unit amplitude: the ship
///   follows the wave surface; equation sheet §1, the issue 5 limits);
/// - the statistics in a Pierson-Moskowitz sea: the moments integrated in omega0 (what
///   seakeep writes, spectra::response_moments) equal those integrated in encounter frequency over
///   the branches of the spectral module's inverse map (wave_frequencies_of_encounter, with the
///   Jacobian |d omega_e / d omega0|), the fold at tau = 1/4 removed by a change of variable.
///   Both use |H|^2 linear in omega0 between the grid points, so they must agree to quadrature
///   accuracy (1e-3 asserted; measured below).

#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/motions/equation_of_motion.hpp"
#include "seakeep/results/wave_grid.hpp"
#include "seakeep/spectra/encounter_spectrum.hpp"
#include "seakeep/spectra/response_statistics.hpp"
#include "seakeep/spectra/wave_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

namespace seakeep::frequency {
namespace {

constexpr double pi = std::numbers::pi;

struct FollowingSeaRun {
  results::RaoTable raos;
  double length = 0.0;
};

FollowingSeaRun following_sea_raos() {
  const Environment env;
  const hull::WigleyHull wigley(*hull::wigley_form("journee-III"));
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 20, .panels_girth = 4});
  const freesurface::Waterline wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length);
  std::vector<double> omega_wave;
  // lambda/L = 0.5-3 (the band) and 8 (the long-wave check).
  for (const double ratio : {8.0, 3.0, 2.5, 2.0, 1.6, 1.3, 1.0, 0.8, 0.65, 0.5})
    omega_wave.push_back(std::sqrt(2.0 * pi * env.g / (ratio * length)));
  const results::WaveGrid grid = results::make_wave_grid(speed, {0.0}, omega_wave, env.g);
  const RadiationCondition beach{RadiationConditionKind::beach, 1.0, 1.0};
  const BeachGridSettings settings{.panels_per_length = 12, .growth = 1.2, .uniform_lengths = 0.5};
  const WaveResults wave = wave_results(
      [&](double omega, std::span<const IncidentWave> waves) {
        const freesurface::FreeSurfaceGrid fs(wl, beach_grid_options(wl, omega, speed, env.g, beach, settings));
        const RankineSolver solver(hull, fs, speed, env, Vec3::Zero(), ForceForm::pressure, beach);
        return solver.solve(omega, waves);
      },
      grid);
  // Free floating: mass rho V at the centre of buoyancy, kyy = 0.25 L.
  const hydrostatics::Hydrostatics h = hydrostatics::compute_hydrostatics(hull);
  const hydrostatics::MassProperties mass = hydrostatics::mass_from_radii_of_gyration(
      env.rho * h.volume, h.centre_of_buoyancy, Eigen::Vector3d(0.35 * 0.3, 0.25 * length, 0.25 * length));
  const motions::MotionSystem system =
      motions::make_motion_system(mass, hydrostatics::restoring_matrix(h, mass, env));
  return {motions::compute_raos(system, wave.radiation, wave.excitation, results::Extrapolation::Hold), length};
}

TEST(FollowingSeas, RaosTakeTheLongWaveLimitsAndTheStatisticsBothRoutesAgree) {
  const FollowingSeaRun run = following_sea_raos();
  const results::RaoTable& t = run.raos;
  const results::WaveGrid& grid = t.grid;
  ASSERT_TRUE(t.failures.empty());
  bool overtaken = false, overtaking = false;
  std::printf("lambda/L  omega_e sqrt(L/g)  sign  tau    |xi3|   |xi5|/k0\n");
  for (std::size_t f = 0; f < grid.n_frequencies(); ++f) {
    const double k0 = grid.wave_number(f);
    const double we = grid.omega(0, f);
    const int s = grid.encounter_sign(0, f);
    (s > 0 ? overtaking : overtaken) = true;
    std::printf("%6.2f    %8.4f          %+d   %.3f  %.4f  %.4f\n", 2.0 * pi / (k0 * run.length),
                we * std::sqrt(run.length / grid.g), s, we * grid.speed / grid.g, std::abs(t.rao[grid.index(0, f)](2)),
                std::abs(t.rao[grid.index(0, f)](4)) / k0);
  }
  EXPECT_TRUE(overtaken && overtaking) << "the grid spans both branches of the encounter map";
  // Long-wave limits at lambda/L = 8 (k0 L = 0.79): the ship follows the surface, corrected by the
  // depth decay and the wave's variation along the hull (the Froude-Krylov heave force is about
  // 1 - k0 V/A_wp - (k0 L)^2 <xi^2>/8 = 0.97 of rho g A_wp there, <xi^2> = 1/5 for the Wigley
  // waterline, issue 5's estimate) and by the dynamics (omega_e sqrt(L/g) = 0.65 against a heave
  // natural frequency near 2.4: +8 %). 10 % covers both and still catches a lost factor or sign.
  // (At lambda/L = 3 the hull spans a third of the wave: |xi3| = 0.77 is no limit.)
  const std::size_t longest = 0;  // omega_wave ascends: the first is lambda/L = 8
  EXPECT_NEAR(std::abs(t.rao[grid.index(0, longest)](2)), 1.0, 0.10);
  EXPECT_NEAR(std::abs(t.rao[grid.index(0, longest)](4)) / grid.wave_number(longest), 1.0, 0.10);

  // Statistics in a Pierson-Moskowitz sea with its peak inside the grid, long-crested from astern.
  const spectra::WaveSpectrum pm = spectra::pierson_moskowitz(0.1, 2.0 * pi / grid.omega_wave[4]);
  for (const int mode : {2, 4}) {
    std::vector<std::complex<double>> transfer;
    for (std::size_t f = 0; f < grid.n_frequencies(); ++f) transfer.push_back(t.rao[grid.index(0, f)](mode));
    const std::vector<double> one{1.0};
    const spectra::SpectralMoments m = spectra::response_moments(pm, grid, transfer, one, 64);
    // The encounter route: sum over the branches omega0_b(omega_e) of |H|^2 S / |J| d omega_e, on
    // omega_e in [0, omega_fold] in v = sqrt(1 - 4 a omega_e) (dv cancels the Jacobian's zero),
    // and on omega_e < 0 (omega0 > 1/a) directly.
    const double a = grid.speed / grid.g;
    auto h2 = [&](double w0) {  // |H|^2 linear in omega0, zero outside the grid
      if (w0 < grid.omega_wave.front() || w0 > grid.omega_wave.back()) return 0.0;
      std::size_t f = 0;
      while (f + 2 < grid.n_frequencies() && grid.omega_wave[f + 1] < w0) ++f;
      const double x = (w0 - grid.omega_wave[f]) / (grid.omega_wave[f + 1] - grid.omega_wave[f]);
      return (1.0 - x) * std::norm(transfer[f]) + x * std::norm(transfer[f + 1]);
    };
    double m0 = 0.0, m2 = 0.0;
    constexpr int n = 20000;
    for (int i = 0; i < n; ++i) {  // midpoint rule in v in (0, 1): omega_e = (1 - v^2) / (4 a)
      const double v = (i + 0.5) / n;
      const double we = (1.0 - v * v) / (4.0 * a);
      const auto roots = spectra::wave_frequencies_of_encounter(we, grid.speed, 0.0, grid.g);
      for (const double w0 : roots) {
        if (w0 * a > 1.0) continue;  // the omega_e < 0 branch: below
        const double jacobian = std::abs(1.0 - 2.0 * a * w0);  // = v on both folding branches
        const double s = h2(w0) * pm.density(w0) / jacobian * (v / (2.0 * a)) / n;
        m0 += s;
        m2 += s * we * we;
      }
    }
    for (int i = 0; i < n; ++i) {  // omega0 > 1/a: |omega_e| = a w0^2 - w0 up to the grid's end
      const double w_hi = a * grid.omega_wave.back() * grid.omega_wave.back() - grid.omega_wave.back();
      if (w_hi <= 0.0) break;
      const double we = (i + 0.5) / n * w_hi;
      for (const double w0 : spectra::wave_frequencies_of_encounter(we, grid.speed, 0.0, grid.g)) {
        if (w0 * a <= 1.0) continue;
        const double s = h2(w0) * pm.density(w0) / std::abs(1.0 - 2.0 * a * w0) * w_hi / n;
        m0 += s;
        m2 += s * we * we;
      }
    }
    std::printf("mode %d: m0 %.6e (omega0) %.6e (encounter branches), m2 %.6e %.6e, coverage %.3f\n", mode + 1, m.m0,
                m0, m.m2, m2, m.coverage);
    EXPECT_NEAR(m0 / m.m0, 1.0, 1e-3) << "mode " << mode + 1;
    EXPECT_NEAR(m2 / m.m2, 1.0, 1e-3) << "mode " << mode + 1;
  }
}

}  // namespace
}  // namespace seakeep::frequency
