// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Heave resonance of a freely floating hemisphere at zero speed in deep water (issue 5, RAOs):
/// the library's RAO path (frequency::wave_results with a beach grid per frequency, as the CLI's
/// run_rankine does, except that the three points next to resonance share one; then
/// motions::compute_raos with hydrostatics' mass and restoring matrices, as io/wave_response_outputs)
/// against the closed-form single-DOF response built from the same coefficients, and the
/// resonance against the multipole solution of Hulme (1982, J. Fluid Mech. 121, 443-463;
/// analytic/floating_hemisphere) with the exciting force from the Haskind relation.
///
/// Body: radius a = 1 m, centre on the calm surface, mass = rho x the mesh's displaced volume,
/// CG at the true centre of mass of a solid hemisphere, 3a/8 below the centre (heave does not
/// depend on it; it makes pitch stable: GM = 3a/8). Head seas (beta = pi). Conventions of
/// motions/equation_of_motion.hpp: time factor e^{+i omega t}, xi3 per unit wave amplitude, phase
/// a lead relative to the incident crest at O. With Z33 = C33 - omega^2 (M + A33) + i omega B33,
/// xi3 = X3 / Z33: at the undamped natural frequency omega_n (Re Z33 = 0) the heave lags the heave
/// exciting force by exactly 90 deg, arg(xi3 / X3) = -90 deg, and |xi3| = |X3| / (omega_n B33).
///
/// Haskind relation for deep water (Newman 1977, Marine Hydrodynamics, MIT Press, §6.19;
/// Newman 1962, J. Ship Res. 6): B_jj = k / (8 pi rho g c_g) int_0^{2 pi} |X_j(beta)|^2 d beta.
/// An axisymmetric body's X3 does not depend on beta, so B33 = k |X3|^2 / (4 rho g c_g), and with
/// k = omega^2 / g, c_g = g / (2 omega): |X3| = sqrt(2 rho g^3 B33 / omega^3).

#include "seakeep/analytic/floating_hemisphere.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/motions/equation_of_motion.hpp"
#include "seakeep/results/wave_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace seakeep::motions {
namespace {

using std::numbers::pi;
using Clock = std::chrono::steady_clock;
using Vec3 = Eigen::Vector3d;

constexpr double a = 1.0;  // radius [m]

// Coarse but adequate meshes (run time): the hull 24 x 8 panels on the half hemisphere, 12
// free-surface panels per diameter at the waterline, growth 1.3, 10 panels per wavelength outside
// (the library's default); at K a <= 0.2, where |xi3| hardly depends on the coefficients, growth
// 1.4 and 8 panels per wavelength (see the figures printed).
constexpr mesh::HullMeshOptions hull_options{.panels_length = 24, .panels_girth = 8};
constexpr frequency::BeachGridSettings grid_settings{.panels_per_length = 12.0, .growth = 1.3};
constexpr frequency::BeachGridSettings long_wave_grid_settings{
    .panels_per_length = 12.0, .panels_per_wavelength = 8.0, .growth = 1.4};

// Nondimensional frequencies K a = omega^2 a / g around the resonance (times Ka_n, the Rankine
// undamped natural frequency, itself a point of the band) and the two long-wave points. The points
// within [shared_from, shared_to] Ka_n share one solver, on the beach grid of the Hulme estimate
// omega_H (within 0.3 % of omega_n: beach >= 0.93 longest wavelengths wide, >= 9.3 panels per
// wavelength outside); the others, as in the CLI, each get the beach grid of their own
// frequency. Building the influence blocks dominates the cost (about 5 s a grid here).
constexpr double band_factors[] = {0.75, 0.93, 1.07, 1.2, 1.35};
constexpr double shared_from = 0.93, shared_to = 1.07;
constexpr double long_wave_ka[] = {0.1, 0.2};

// Hulme-based single-DOF heave response at K a: a33, b33 from the multipole solution, |X3| from
// the Haskind relation (header), exact hemisphere C33 = rho g pi a^2, M = rho (2/3) pi a^3.
struct HulmeResponse {
  double omega = 0.0, amplitude = 0.0, a33 = 0.0, b33 = 0.0;
};
HulmeResponse hulme_response(double ka, const Environment& env) {
  const double mass = env.rho * 2.0 / 3.0 * pi * a * a * a, c33 = env.rho * env.g * pi * a * a;
  const double omega = std::sqrt(ka * env.g / a);
  const auto h = analytic::hemisphere_heave(ka);
  const double b = h.damping * mass * omega;
  const double x3 = std::sqrt(2.0 * env.rho * std::pow(env.g, 3) * b / std::pow(omega, 3));
  const std::complex<double> z(c33 - omega * omega * mass * (1.0 + h.added_mass), omega * b);
  return {omega, x3 / std::abs(z), h.added_mass, h.damping};
}

// Everything the checks use, computed once.
struct Study {
  Environment env;
  mesh::PanelMesh hull;
  freesurface::Waterline waterline;
  frequency::RadiationCondition beach{frequency::RadiationConditionKind::beach, 1.0, 1.0};
  hydrostatics::MassProperties mass;
  MotionSystem system;
  double omega_hulme = 0.0;  // Hulme-based undamped natural frequency [rad/s]
  double omega_n = 0.0;      // the Rankine one [rad/s]
  int secant_iterations = 0;
  std::vector<double> omega;  // wave (= encounter) frequencies, increasing
  frequency::WaveResults wave;
  results::RaoTable rao;
  double seconds = 0.0;
  std::size_t min_fs = 0, max_fs = 0;
  std::vector<std::size_t> fs_panels;  // per frequency
  std::vector<double> solve_seconds;   // per frequency (grid, solver build and solve)

  [[nodiscard]] std::size_t index_of(double w) const {
    return static_cast<std::size_t>(std::find(omega.begin(), omega.end(), w) - omega.begin());
  }
  [[nodiscard]] freesurface::FreeSurfaceGrid grid_for(double w) const {
    const bool long_wave = w * w * a / env.g < 0.25;
    return {waterline, frequency::beach_grid_options(waterline, w, 0.0, env.g, beach,
                                                     long_wave ? long_wave_grid_settings : grid_settings)};
  }
  [[nodiscard]] std::unique_ptr<frequency::RankineSolver> solver_on(
      const freesurface::FreeSurfaceGrid& grid) const {
    return std::make_unique<frequency::RankineSolver>(hull, grid, 0.0, env, Vec3::Zero(),
                                                      frequency::ForceForm::pressure, beach,
                                                      frequency::HullCollocation::panel_average);
  }
};

const Study& study() {
  static const Study computed = [] {
    const auto t0 = Clock::now();
    Study s;
    const auto lap = [&t0](const char* what) {
      std::printf("  %s: %.1f s\n", what, std::chrono::duration<double>(Clock::now() - t0).count());
    };
    const hull::Sphere body(a, Vec3::Zero(), hull::RevolutionPart::below_waterline);
    s.hull = mesh::mesh_body_of_revolution(body, hull_options);
    s.waterline = freesurface::waterline_of(s.hull);
    const hydrostatics::Hydrostatics h = hydrostatics::compute_hydrostatics(s.hull);
    // Solid hemisphere: I about horizontal axes through G = (83/320) m a^2, about the axis (2/5) m a^2.
    const double m = s.env.rho * h.volume, kh = std::sqrt(83.0 / 320.0) * a, kv = std::sqrt(0.4) * a;
    s.mass = hydrostatics::mass_from_radii_of_gyration(m, Vec3(0.0, 0.0, -3.0 * a / 8.0), Vec3(kh, kh, kv));
    s.system = make_motion_system(s.mass, hydrostatics::restoring_matrix(h, s.mass, s.env));
    const double c33 = s.system.restoring(2, 2), m33 = s.system.mass(2, 2);

    // Hulme-based omega_n: fixed point of omega^2 = C33 / (M (1 + a33(omega))) (exact hemisphere).
    // Contracting (|d a33 / d Ka| ~ 0.15 here): about ten steps to 1e-13.
    double ka = 1.0, previous = 0.0;
    for (int i = 0; i < 50 && std::abs(ka - previous) > 1e-13 * ka; ++i)
      previous = ka, ka = 1.5 / (1.0 + analytic::hemisphere_heave(ka).added_mass);
    s.omega_hulme = std::sqrt(ka * s.env.g / a);
    lap("Hulme omega_n");

    // Rankine omega_n: secant on f(omega) = C33 - omega^2 (M + A33(omega)), all with the shared
    // solver (one grid: A33 is then a smooth function of omega; a grid per frequency would make
    // it jump where the grid's panel counts change).
    const freesurface::FreeSurfaceGrid grid_n = s.grid_for(s.omega_hulme);
    const auto solver_n = s.solver_on(grid_n);
    const auto f = [&](double w) { return c33 - w * w * (m33 + solver_n->radiation(w).added_mass(2, 2)); };
    double w0 = s.omega_hulme, w1 = 1.01 * s.omega_hulme, f0 = f(w0), f1 = f(w1);
    while (std::abs(f1) > 1e-13 * c33 && s.secant_iterations < 12) {
      const double w2 = w1 - f1 * (w1 - w0) / (f1 - f0);
      w0 = w1, f0 = f1, w1 = w2, f1 = f(w1);
      ++s.secant_iterations;
    }
    s.omega_n = w1;
    lap("shared solver and secant");

    const double ka_n = s.omega_n * s.omega_n * a / s.env.g;
    for (const double k : long_wave_ka) s.omega.push_back(std::sqrt(k * s.env.g / a));
    for (const double q : band_factors) s.omega.push_back(std::sqrt(q * ka_n * s.env.g / a));
    s.omega.push_back(s.omega_n);
    std::sort(s.omega.begin(), s.omega.end());

    // The CLI's path: one solve per encounter frequency with its own beach grid (the points in
    // [shared_from, shared_to] Ka_n with the solver above), then the 6-DOF equation of motion.
    // Heave is on Z's diagonal only by symmetry (A3j, B3j, C3j ~ round-off for j != 3).
    const results::WaveGrid grid = results::make_wave_grid(0.0, {pi}, s.omega, s.env.g);
    s.min_fs = grid_n.n_panels(), s.max_fs = grid_n.n_panels();
    s.wave = frequency::wave_results(
        [&, ka_n](double w, std::span<const frequency::IncidentWave> waves) {
          const auto t1 = Clock::now();
          const double q = w * w * a / (s.env.g * ka_n);
          if (w == s.omega_n || (q > shared_from * (1 - 1e-9) && q < shared_to * (1 + 1e-9))) {
            s.fs_panels.push_back(grid_n.n_panels());
            auto r = solver_n->solve(w, waves);
            s.solve_seconds.push_back(std::chrono::duration<double>(Clock::now() - t1).count());
            return r;
          }
          const freesurface::FreeSurfaceGrid g = s.grid_for(w);
          s.min_fs = std::min(s.min_fs, g.n_panels()), s.max_fs = std::max(s.max_fs, g.n_panels());
          s.fs_panels.push_back(g.n_panels());
          auto r = s.solver_on(g)->solve(w, waves);
          s.solve_seconds.push_back(std::chrono::duration<double>(Clock::now() - t1).count());
          return r;
        },
        grid);
    s.rao = compute_raos(s.system, s.wave.radiation, s.wave.excitation);
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("hull %zu panels, free surface %zu-%zu panels; omega_n %.6f rad/s (Ka_n %.5f, %d secant steps), "
                "Hulme-based %.6f (Ka_n %.5f); %.1f s\n",
                s.hull.n_panels(), s.min_fs, s.max_fs, s.omega_n, ka_n, s.secant_iterations, s.omega_hulme,
                s.omega_hulme * s.omega_hulme * a / s.env.g, s.seconds);
    for (std::size_t k = 0; k < s.omega.size(); ++k) {
      const double w = s.omega[k], kk = w * w * a / s.env.g;
      const Complex xi = s.rao.rao[grid.index(0, k)][2], x3 = s.wave.excitation.force[grid.index(0, k)][2];
      const HulmeResponse hr = hulme_response(kk, s.env);
      const double a33 = s.wave.radiation.added_mass[k](2, 2), b33 = s.wave.radiation.damping[k](2, 2);
      const double haskind = std::sqrt(2.0 * s.env.rho * std::pow(s.env.g, 3) * b33 / std::pow(w, 3));
      std::printf("Ka %.4f (%zu free-surface panels, %.1f s): a33 %.4f (Hulme %.4f) b33 %.4f (%.4f) "
                  "|X3|/C33 %.4f (Haskind %.4f) |xi3| %.5f (Hulme-based %.5f) arg xi3 %.2f deg, "
                  "arg(xi3/X3) %.2f deg\n",
                  kk, s.fs_panels[k], s.solve_seconds[k], a33 / m33, hr.a33, b33 / (m33 * w), hr.b33,
                  std::abs(x3) / c33, haskind / c33, std::abs(xi), hr.amplitude, std::arg(xi) * 180 / pi,
                  std::arg(xi / x3) * 180 / pi);
    }
    return s;
  }();
  return computed;
}

// The closed form xi3 = X3 / (C33 - omega^2 (M + A33) + i omega B33) from the table's own A33,
// B33, X3 and the system's C33, M.
Complex closed_form(const Study& s, std::size_t k) {
  const double w = s.omega[k];
  const double a33 = s.wave.radiation.added_mass[k](2, 2), b33 = s.wave.radiation.damping[k](2, 2);
  const Complex z(s.system.restoring(2, 2) - w * w * (s.system.mass(2, 2) + a33), w * b33);
  return s.wave.excitation.force[k][2] / z;
}

void check_closed_form_identity(const Study& s) {
  ASSERT_TRUE(s.rao.failures.empty());
  double worst = 0.0;
  for (std::size_t k = 0; k < s.omega.size(); ++k) {
    ASSERT_EQ(s.wave.radiation.omega[k], s.omega[k]);
    const Complex lib = s.rao.rao[k][2], ref = closed_form(s, k);
    worst = std::max(worst, std::abs(lib / ref - 1.0));
    // An identity once the coefficients are shared: only the heave couplings that vanish by
    // symmetry (A3j, B3j, C3j, j != 3, round-off of the symmetric mesh) and the 6 x 6 solve's
    // rounding separate them. 1e-9 relative (the issue).
    EXPECT_NEAR(std::abs(lib) / std::abs(ref), 1.0, 1e-9) << "omega " << s.omega[k];
    EXPECT_NEAR(std::arg(lib / ref), 0.0, 1e-9) << "omega " << s.omega[k];
  }
  std::printf("library heave RAO against the closed form: max |xi_lib / xi_closed - 1| = %.1e\n", worst);
}

void check_resonance(const Study& s) {
  const std::size_t n = s.index_of(s.omega_n);
  ASSERT_LT(n, s.omega.size());
  const double c33 = s.system.restoring(2, 2), m33 = s.system.mass(2, 2);
  const double a33 = s.wave.radiation.added_mass[n](2, 2), b33 = s.wave.radiation.damping[n](2, 2);
  // The fixed point itself, on the table's A33: C33 = omega_n^2 (M + A33(omega_n)) to 1e-12 relative
  // (the secant's stopping rule is 1e-13).
  EXPECT_NEAR(s.omega_n * s.omega_n * (m33 + a33) / c33, 1.0, 1e-12);
  const Complex xi = s.rao.rao[n][2], x3 = s.wave.excitation.force[n][2];
  // At omega_n, Z33 = i omega_n B33: |xi3| = |X3| / (omega_n B33) and arg(xi3 / X3) = -90 deg,
  // to 1e-9 (the issue; the residual of Re Z33 is 1e-12 C33 ~ 1e-11 omega_n B33).
  EXPECT_NEAR(std::abs(xi) * s.omega_n * b33 / std::abs(x3), 1.0, 1e-9);
  EXPECT_NEAR(std::arg(xi / x3), -pi / 2, 1e-9);
  // The phase of xi3 relative to X3 passes through -90 deg at omega_n: in (-90, 0) below, in
  // (-180, -90) above, decreasing through the band (a single-DOF oscillator with B33 > 0). Relative
  // to the incident crest at O, arg xi3 = arg X3 - 90 deg there (printed).
  for (std::size_t k = 0; k < s.omega.size(); ++k) {
    const double lag = std::arg(s.rao.rao[k][2] / s.wave.excitation.force[k][2]);
    if (k < n) {
      EXPECT_GT(lag, -pi / 2) << "omega " << s.omega[k];
    }
    if (k > n) {
      EXPECT_LT(lag, -pi / 2) << "omega " << s.omega[k];
    }
    if (k > 0) {
      EXPECT_LT(lag, std::arg(s.rao.rao[k - 1][2] / s.wave.excitation.force[k - 1][2])) << "omega " << s.omega[k];
    }
  }
  // The peak of |xi3| over the band is an interior point next to omega_n: the damped resonance of
  // displacement lies just below omega_n (omega_n sqrt(1 - 2 zeta^2) for constant coefficients).
  std::size_t peak = 0;
  for (std::size_t k = 1; k < s.omega.size(); ++k)
    if (std::abs(s.rao.rao[k][2]) > std::abs(s.rao.rao[peak][2])) peak = k;
  const double zeta = b33 / (2.0 * std::sqrt(c33 * (m33 + a33)));
  std::printf("peak |xi3| %.5f at Ka %.4f; at omega_n |xi3| %.5f, |X3|/(omega_n B33) %.5f, zeta %.4f, "
              "arg xi3 %.3f deg (arg X3 %.3f deg)\n",
              std::abs(s.rao.rao[peak][2]), s.omega[peak] * s.omega[peak] * a / s.env.g, std::abs(xi),
              std::abs(x3) / (s.omega_n * b33), zeta, std::arg(xi) * 180 / pi, std::arg(x3) * 180 / pi);
  EXPECT_GT(peak, 0U);
  EXPECT_LT(peak + 1, s.omega.size());
  EXPECT_LE(std::max(peak, n) - std::min(peak, n), 1U) << "peak at omega " << s.omega[peak];
}

void check_against_hulme(const Study& s) {
  // Long waves: the body follows the surface, |xi3| -> 1 as K a -> 0. The Hulme-based response
  // (printed) departs from 1 by O(K a) at K a = 0.1-0.2: tolerance 5 % (the 5-10 %).
  for (const double ka : long_wave_ka) {
    const std::size_t k = s.index_of(std::sqrt(ka * s.env.g / a));
    ASSERT_LT(k, s.omega.size());
    const HulmeResponse hr = hulme_response(ka, s.env);
    EXPECT_NEAR(std::abs(s.rao.rao[k][2]), 1.0, 0.05) << "Ka " << ka << " (Hulme-based " << hr.amplitude << ")";
    // ... and the same departure as the Hulme-based response, to 1 % (measured: 2e-4; |xi3| is
    // insensitive to the coefficients' errors here, the body following the wave).
    EXPECT_NEAR(std::abs(s.rao.rao[k][2]) / hr.amplitude, 1.0, 0.01) << "Ka " << ka;
  }
  // The resonant amplitude |xi3(omega_n)| = |X3| / (omega_n B33) = sqrt(2 rho g^3 / (omega_n^5 B33))
  // against the same with Hulme's a33 (for omega_n) and b33: 3 % (issue 5; the coefficients are
  // within ~2 % of Hulme on this mesh, and the amplitude goes as B33^-1/2 omega_n^-5/2).
  const std::size_t n = s.index_of(s.omega_n);
  const double ka_h = s.omega_hulme * s.omega_hulme * a / s.env.g;
  const HulmeResponse hr = hulme_response(ka_h, s.env);
  EXPECT_NEAR(std::abs(s.rao.rao[n][2]) / hr.amplitude, 1.0, 0.03)
      << "Rankine " << std::abs(s.rao.rao[n][2]) << ", Hulme-based " << hr.amplitude;
  // omega_n against the Hulme fixed point: 1 % (a33 within ~3 % of Hulme moves omega_n by
  // ~ 0.5 x 3 % x a33 / (1 + a33) ~ 0.5 %).
  EXPECT_NEAR(s.omega_n / s.omega_hulme, 1.0, 0.01);
  std::printf("resonant |xi3|: Rankine %.5f, Hulme-based %.5f (%+.2f %%); omega_n / omega_H - 1 = %+.3f %%\n",
              std::abs(s.rao.rao[n][2]), hr.amplitude, 100 * (std::abs(s.rao.rao[n][2]) / hr.amplitude - 1),
              100 * (s.omega_n / s.omega_hulme - 1));
}

// One test: under CTest each TEST is its own process, and the study is the cost.
TEST(HemisphereResonance, HeaveRaoAgainstTheClosedFormAndHulme) {
  const Study& s = study();
  {
    SCOPED_TRACE("closed-form identity");
    check_closed_form_identity(s);
  }
  {
    SCOPED_TRACE("resonance");
    check_resonance(s);
  }
  {
    SCOPED_TRACE("long waves and Hulme");
    check_against_hulme(s);
  }
  RecordProperty("seconds", std::to_string(s.seconds));
}

}  // namespace
}  // namespace seakeep::motions
