// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Exact relations of the forward-speed problem (equation sheet §1, §7; SOURCE.md):
// - Timman-Newman for a fore-aft symmetric body, T35 = -T53, exact for Neumann-Kelvin with
//   Tuck's form of the force when the body does not pierce the free surface (the waterline
//   integral of the U^2 phi_xx term breaks it otherwise, docs/theory/freesurface.md);
// - the long-wave limit of the heave exciting force, X3 -> rho g A_wp as k0 -> 0;
// - port/starboard symmetry of the exciting forces: X_k(-beta) = p_k X_k(beta).

#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace seakeep::frequency {
namespace {

const Environment env;

// Head-sea wave number whose encounter frequency is omega at speed U: omega = omega0 + U omega0^2/g.
double head_sea_wave_number(double omega, double speed) {
  return incident_wave_at_encounter(omega, speed, std::numbers::pi, env.g).wave_number;
}

TEST(TimmanNewman, SubmergedSpheroidNeumannKelvinIsAntisymmetric) {
  // Spheroid L = 3 m, D = 0.4 m, axis 0.3 m deep, Fr 0.3 on L; free surface 0.4 L ahead, 0.8 L
  // behind, 1.0 L aside at 30 panels per L. The bound: |a35 + a53| below 2 % of the
  // largest |a35|, |a53| over the sweep (a35 crosses zero inside it, so a pointwise ratio is
  // meaningless there), and the same for b. Measured: <= 0.8 % (bench/timman_newman_convergence
  // shows the defect falling with the density).
  const hull::Spheroid spheroid(3.0, 0.4, Eigen::Vector3d(0.0, 0.0, -0.3));
  const mesh::PanelMesh hull = mesh::mesh_body_of_revolution(spheroid, {.panels_length = 40, .panels_girth = 12});
  const freesurface::FreeSurfaceGrid grid(freesurface::Waterline{{-1.5, 1.5}, {0.0, 0.0}},
                                          {.upstream = 0.4, .downstream = 0.8, .side = 1.0, .panels_per_length = 30});
  const double speed = 0.3 * std::sqrt(env.g * 3.0);
  const RankineSolver solver(hull, grid, speed, env, Vec3::Zero(), ForceForm::tuck);
  double a_max = 0.0, b_max = 0.0, a_defect = 0.0, b_defect = 0.0;
  for (const double omega_nd : {2.0, 3.5, 5.0}) {
    const auto c = solver.radiation(omega_nd * std::sqrt(env.g / 3.0));
    const double a35 = c.added_mass(2, 4), a53 = c.added_mass(4, 2);
    const double b35 = c.damping(2, 4), b53 = c.damping(4, 2);
    std::printf("omega' %.1f: a35 %.4g a53 %.4g b35 %.4g b53 %.4g\n", omega_nd, a35, a53, b35, b53);
    a_max = std::max({a_max, std::abs(a35), std::abs(a53)});
    b_max = std::max({b_max, std::abs(b35), std::abs(b53)});
    a_defect = std::max(a_defect, std::abs(a35 + a53));
    b_defect = std::max(b_defect, std::abs(b35 + b53));
  }
  std::printf("defects: a %.2f %%, b %.2f %% of the sweep's largest value\n", 100 * a_defect / a_max, 100 * b_defect / b_max);
  const double tolerance = 0.02;
  EXPECT_LT(a_defect, tolerance * a_max);
  EXPECT_LT(b_defect, tolerance * b_max);
}

struct WigleyCase {
  mesh::PanelMesh hull;
  freesurface::Waterline waterline;
  double length;
  double waterplane_area;
};

WigleyCase wigley_iii() {
  mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                      {.panels_length = 40, .panels_girth = 8});
  auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double awp = hydrostatics::compute_hydrostatics(hull).waterplane_area;
  return {std::move(hull), std::move(wl), length, awp};
}

TEST(LongWaveLimit, HeaveExcitingForceTendsToTheWaterplaneStiffness) {
  // Fr 0.4 (tau > 1/4 down to lambda/L = 16), Neumann-Kelvin, 20 panels per L. The deviation
  // 1 - |X3|/(rho g Awp) is O(k0): the Froude-Krylov decay e^{k0 z} and the inertia of the
  // displaced water plus added mass, k0 (omega_e/omega0)(V + A33/rho)/A_wp ~ 0.04 at
  // lambda/L = 16 for this hull. So: within 8 % of 1 at lambda/L = 16, and the deviation must
  // shrink by at least 2.5x from lambda/L = 4 to 16 (4x for an exactly linear law). Measured:
  // 18.6 % and 2.4 %.
  const WigleyCase w = wigley_iii();
  const double speed = 0.4 * std::sqrt(env.g * w.length);
  const freesurface::FreeSurfaceGrid grid(w.waterline, {.upstream = 0.4, .downstream = 0.8, .side = 1.0, .panels_per_length = 20});
  const RankineSolver solver(w.hull, grid, speed, env);
  std::vector<double> deviation;
  for (const double ratio : {4.0, 16.0}) {
    const double k0 = 2.0 * std::numbers::pi / (ratio * w.length);
    const double omega = std::sqrt(env.g * k0) + speed * k0;
    const IncidentWave wave{std::numbers::pi, k0, 1};
    const auto r = solver.solve(omega, std::span(&wave, 1));
    const double x3 = std::abs(r.excitation[0](2)) / (env.rho * env.g * w.waterplane_area);
    std::printf("lambda/L %.0f: |X3|/(rho g Awp) = %.4f (Froude-Krylov %.4f)\n", ratio, x3,
                std::abs(r.froude_krylov[0](2)) / (env.rho * env.g * w.waterplane_area));
    deviation.push_back(std::abs(1.0 - x3));
  }
  EXPECT_LT(deviation[1], 0.08);
  EXPECT_LT(deviation[1] * 2.5, deviation[0]);
}

TEST(FroudeKrylov, MatchesTheIntegralOverTheExactHull) {
  // X_FK,k = -rho g int e^{k0 z} e^{-i s k0 (x cos b + y sin b)} n_k dS (equation sheet §1) on
  // the exact Wigley III surface y = f(x, z), where n dS = (-f_x, 1, -f_z) dx dz on the port side:
  // a 2-D trapezoid rule on 1200 x 300 points (converged to 1e-5) against the solver's
  // one-point-per-panel sum on 40 x 8 panels, head seas, lambda/L = 1.38. Tolerance 1 %:
  // the panel sum's O(h^2) error, measured 0.03 % (heave) and 0.09 % (pitch).
  const WigleyCase w = wigley_iii();
  const hull::WigleyHull exact(*hull::wigley_form("journee-III"));
  const double speed = 0.3 * std::sqrt(env.g * w.length);
  const double omega = 3.5 * std::sqrt(env.g / w.length);
  const double k0 = head_sea_wave_number(omega, speed);
  const double draft = 0.1875;
  const int nx = 1200, nz = 300;
  const double hx = w.length / nx, hz = draft / nz, d = 1e-6;
  std::complex<double> fk3 = 0.0, fk5 = 0.0;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= nz; ++j) {
      const double x = -0.5 * w.length + i * hx, z = -draft + j * hz;
      const double weight = (i == 0 || i == nx ? 0.5 : 1.0) * (j == 0 || j == nz ? 0.5 : 1.0) * hx * hz;
      const double xc = std::clamp(x, -0.5 * w.length + d, 0.5 * w.length - d), zc = std::clamp(z, -draft + d, -d);
      const double fx = (exact.half_breadth(xc + d, zc) - exact.half_breadth(xc - d, zc)) / (2 * d);
      const double fz = (exact.half_breadth(xc, zc + d) - exact.half_breadth(xc, zc - d)) / (2 * d);
      const std::complex<double> p = -2.0 * env.rho * env.g * std::exp(k0 * z) * std::exp(std::complex<double>(0.0, k0 * x)) * weight;
      fk3 += p * (-fz);
      fk5 += p * (z * -fx - x * -fz);
    }
  const freesurface::FreeSurfaceGrid grid(w.waterline, {.upstream = 0.3, .downstream = 0.5, .side = 0.5, .panels_per_length = 10});
  const RankineSolver solver(w.hull, grid, speed, env);
  const IncidentWave wave{std::numbers::pi, k0, 1};
  const auto r = solver.solve(omega, std::span(&wave, 1));
  std::printf("FK3 %.2f vs %.2f, FK5 %.3f vs %.3f\n", std::abs(r.froude_krylov[0](2)), std::abs(fk3),
              std::abs(r.froude_krylov[0](4)), std::abs(fk5));
  const double tolerance = 0.01;
  EXPECT_LT(std::abs(r.froude_krylov[0](2) - fk3), tolerance * std::abs(fk3));
  EXPECT_LT(std::abs(r.froude_krylov[0](4) - fk5), tolerance * std::abs(fk5));
}

TEST(HeadingSymmetry, MirrorHeadingsGiveMirrorForces) {
  // X_k(-beta) = p_k X_k(beta), p = (+, -, +, -, +, -): the incident wave's y-even and y-odd
  // parts solved with their images must recombine exactly (round-off), double-body base flow
  // included. And X2 = X4 = X6 = 0 in head seas.
  const WigleyCase w = wigley_iii();
  const double speed = 0.3 * std::sqrt(env.g * w.length);
  const freesurface::FreeSurfaceGrid grid(w.waterline, {.upstream = 0.3, .downstream = 0.5, .side = 0.5, .panels_per_length = 10});
  const RankineSolver solver(w.hull, grid, speed, env);
  const double beta = 150.0 * std::numbers::pi / 180.0;
  const double omega = 4.0 * std::sqrt(env.g / w.length);
  const double k0 = incident_wave_at_encounter(omega, speed, beta, env.g).wave_number;
  const std::array<IncidentWave, 3> waves{IncidentWave{beta, k0, 1}, IncidentWave{-beta, k0, 1},
                                          IncidentWave{std::numbers::pi, head_sea_wave_number(omega, speed), 1}};
  const auto r = solver.solve(omega, waves);
  const double scale = r.excitation[0].cwiseAbs().maxCoeff();
  const std::array<double, 6> parity{1, -1, 1, -1, 1, -1};
  for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(r.excitation[1](k) - parity[k] * r.excitation[0](k)), 1e-10 * scale) << k;
  for (int k : {1, 3, 5}) EXPECT_LT(std::abs(r.excitation[2](k)), 1e-10 * scale) << k;
  EXPECT_GT(std::abs(r.excitation[0](1)), 1e-3 * scale) << "oblique waves push sideways";
}

}  // namespace
}  // namespace seakeep::frequency
