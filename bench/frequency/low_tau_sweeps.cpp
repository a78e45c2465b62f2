// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Journée III (the thesis's first Wigley, L = 3 m) at Fr 0.2 over omega sqrt(L/g) = 0.5-7
/// (tau = 0.1-1.4), Neumann-Kelvin (issue 8): heave and pitch added mass and damping with the beach
/// radiation condition at every frequency, and with the shifted collocation where tau > 1/4 +
/// tau_margin, for the continuity plot of docs/validation.md ("Across tau = 1/4").
///   low_tau_sweeps [panels_per_length] [hull_panels_length] > bench/results/low_tau_fr0.2.csv

#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  using namespace seakeep;
  const double ppl = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int hull_length = argc > 2 ? std::atoi(argv[2]) : 30;
  const Environment env;
  const hull::WigleyHull wigley(*hull::wigley_form("journee-III"));
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = hull_length, .panels_girth = 6});
  const freesurface::Waterline wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double froude = 0.2;
  const double speed = froude * std::sqrt(env.g * length);
  const double volume = 0.0764666;  // m^3 (hydrostatics of this hull form, seakeep run)
  const double m = env.rho * volume;
  const frequency::RadiationCondition beach{frequency::RadiationConditionKind::beach, 1.0, 1.0};
  std::printf("# building the shifted-collocation solver\n");
  std::fflush(stdout);
  const freesurface::FreeSurfaceGrid shifted_grid(wl, {.panels_per_length = ppl});
  const frequency::RankineSolver shifted(hull, shifted_grid, speed, env);
  std::printf("# Journee III, Fr %.2f, Neumann-Kelvin, hull %d x 6 (%zu panels), %.0f free-surface panels per length\n"
              "# nondimensional: a33/m, b33/(m sqrt(g/L)), a55/(m L^2), b55/(m L^2 sqrt(g/L)); shifted grid %zu panels\n",
              froude, hull_length, hull.n_panels(), ppl, shifted_grid.n_panels());
  std::printf("method,omega_nd,tau,n_free_surface,a33,b33,a55,b55,a35,b35,a53,b53,seconds\n");
  // The long-wave end last: its grids are the largest.
  const std::vector<double> omegas{1.0, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 0.75, 0.5};
  const double sg = std::sqrt(env.g / length);
  auto print = [&](const char* method, double w, std::size_t n_fs, const results::RadiationCoefficients& c, double s) {
    std::printf("%s,%.3f,%.4f,%zu,%.5f,%.5f,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.1f\n", method, w, w * froude, n_fs,
                c.added_mass(2, 2) / m, c.damping(2, 2) / (m * sg), c.added_mass(4, 4) / (m * length * length),
                c.damping(4, 4) / (m * length * length * sg), c.added_mass(2, 4) / (m * length),
                c.damping(2, 4) / (m * length * sg), c.added_mass(4, 2) / (m * length), c.damping(4, 2) / (m * length * sg), s);
    std::fflush(stdout);
  };
  const frequency::BeachGridSettings settings{.panels_per_length = ppl, .growth = 1.2, .uniform_lengths = 0.5};
  std::printf("# beach grids: growth %.2f after %.2f L, %.0f panels per longest wavelength\n", settings.growth,
              settings.uniform_lengths, settings.panels_per_wavelength);
  for (const double w : omegas) {
    const double omega = w * sg;
    auto t0 = std::chrono::steady_clock::now();
    const freesurface::FreeSurfaceGrid grid(wl, frequency::beach_grid_options(wl, omega, speed, env.g, beach, settings));
    const frequency::RankineSolver solver(hull, grid, speed, env, Eigen::Vector3d::Zero(), frequency::ForceForm::pressure, beach);
    const auto c = solver.radiation(omega);
    print("beach", w, grid.n_panels(), c, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (w * froude > 0.25 + freesurface::tau_margin) {
      t0 = std::chrono::steady_clock::now();
      print("shifted", w, shifted_grid.n_panels(), shifted.radiation(omega),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  return 0;
}
