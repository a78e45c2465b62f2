// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Forced heave and pitch of Journée III (L = 3 m, hull 30 x 6 half panels) at Fr 0.2 and
// tau = omega U / g < 1/4 (issue 8): the time-domain Neumann-Kelvin solver (RK4, ramped harmonic
// motion, Fourier coefficients over whole periods after the transient) against the
// frequency-domain Neumann-Kelvin solver with the beach radiation condition, both on the SAME
// hull mesh and the SAME free-surface grid: frequency::beach_grid_options at each frequency
// (graded outer panels, uniform 0.5 L around the hull, beach one capped longest wavelength wide
// on every outer edge). The time-domain beach has the frequency domain's profile: the same width
// and nu_max = strength omega, unless a width [L] / strength [sqrt(g/L)] is given.
// Prints, per (frequency, panels per length, time-step factor), the coefficients of both methods
// and their relative differences for analysis windows ending at several times (the transient).
// Run: low_tau_forced_motion_convergence [omega',...] [ppl,...] [periods] [window periods]
//      [dt factor,...] [td beach width L (0: as FD)] [td beach strength (0: as FD)] [growth]
//      [uniform_lengths] [differences|panel: the time domain's phi_x, eta_x] [Froude number, 0.2]
//      [hull panels along the length, 30] [hull panels around the girth, 6]
//      [sheet|differences|both: the frequency domain's phi_x, phi_xx (both: the TD against differences)]

#include "../frequency/arguments.hpp"
#include "../journee_iii.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <span>
#include <string>
#include <vector>

using seakeep::bench::parse_list;


int main(int argc, char** argv) {
  using namespace seakeep;
  const std::vector<double> omegas_nd = parse_list(argc > 1 ? argv[1] : "1,1.2");
  const std::vector<double> ppls = parse_list(argc > 2 ? argv[2] : "10,15,20");
  const int periods = argc > 3 ? std::stoi(argv[3]) : 16;
  const int window = argc > 4 ? std::stoi(argv[4]) : 4;
  const std::vector<double> dt_factors = parse_list(argc > 5 ? argv[5] : "1");
  const double td_width = argc > 6 ? std::stod(argv[6]) : 0.0;
  const double td_strength = argc > 7 ? std::stod(argv[7]) : 0.0;
  const double growth = argc > 8 ? std::stod(argv[8]) : 1.2;
  const double uniform = argc > 9 ? std::stod(argv[9]) : 0.5;
  const auto derivatives = argc > 10 && std::string(argv[10]) == "panel" ? timedomain::SurfaceDerivatives::panel
                                                                          : timedomain::SurfaceDerivatives::finite_difference;
  const double froude = argc > 11 ? std::stod(argv[11]) : 0.2;
  const int hull_length = argc > 12 ? std::stoi(argv[12]) : 30;
  const int hull_girth = argc > 13 ? std::stoi(argv[13]) : 6;
  const std::string fd_derivative = argc > 14 ? argv[14] : "sheet";
  const Environment env;
  const bench::JourneeIII ship = bench::journee_iii(froude, hull_length, hull_girth, env);
  const mesh::PanelMesh& hull = ship.hull;
  const freesurface::Waterline& wl = ship.waterline;
  const double length = ship.length, speed = ship.speed, rv = ship.rho_volume;
  const double tn = ship.time_scale;
  frequency::RadiationCondition beach{frequency::RadiationConditionKind::beach, 1.0, 1.0};
  if (fd_derivative != "sheet") beach.derivative = frequency::SurfaceDerivative::differences;
  frequency::RadiationCondition sheet_beach = beach;
  sheet_beach.derivative = frequency::SurfaceDerivative::sheet;
  std::printf("Journee III, Fr %.2f, U = %.4f m/s, hull %zu panels (half), Neumann-Kelvin\n", froude, speed,
              hull.n_panels());
  std::printf("nondimensional: a33/(rho V), b33/(rho V sqrt(g/L)), a55/(rho V L^2), b55/(rho V L^2 sqrt(g/L))\n");
  std::printf("grids: beach_grid_options, growth %.2f after %.2f L; %d periods, coefficients over %d periods; TD x-derivatives: %s; "
              "FD x-derivatives: %s\n",
              growth, uniform, periods, window,
              derivatives == timedomain::SurfaceDerivatives::panel ? "panel (sheet)" : "finite differences",
              fd_derivative.c_str());
  for (const double w_nd : omegas_nd) {
    const double omega = w_nd / tn;
    const double period = 2.0 * std::numbers::pi / omega;
    for (const double ppl : ppls) {
      const frequency::BeachGridSettings settings{.panels_per_length = ppl, .growth = growth, .uniform_lengths = uniform};
      const freesurface::GridOptions go = frequency::beach_grid_options(wl, omega, speed, env.g, beach, settings);
      const freesurface::FreeSurfaceGrid grid(wl, go);
      auto t0 = std::chrono::steady_clock::now();
      const frequency::RankineSolver fd(hull, grid, speed, env, Eigen::Vector3d::Zero(), frequency::ForceForm::pressure,
                                        beach);
      const auto ref = fd.radiation(omega);
      const double fd_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double r[4] = {ref.added_mass(2, 2) / rv, ref.damping(2, 2) / rv * tn,
                           ref.added_mass(4, 4) / (rv * length * length), ref.damping(4, 4) / (rv * length * length) * tn};
      const double fd_width = frequency::beach_width_at(beach, omega, speed, env.g, length) / length;
      const freesurface::BeachOptions td_beach{.width = td_width > 0.0 ? td_width : fd_width,
                                               .strength = td_strength > 0.0 ? td_strength : beach.beach_strength * w_nd};
      std::printf("w' %.3f (tau %.3f), ppl %g: grid %.2f/%.2f/%.2f L, h %.4f L, outer <= %.3f L, %zu x %zu = %zu panels; "
                  "FD N = %zu (%.1f s); TD beach %.2f L x %.2f sqrt(g/L)\n",
                  w_nd, w_nd * froude, ppl, go.upstream, go.downstream, go.side, 1.0 / go.panels_per_length,
                  go.max_spacing, grid.n_streamwise(), grid.n_lines(), grid.n_panels(), fd.n_unknowns(), fd_seconds,
                  td_beach.width, td_beach.strength);
      if (fd_derivative == "both") {
        const frequency::RankineSolver fs(hull, grid, speed, env, Eigen::Vector3d::Zero(),
                                          frequency::ForceForm::pressure, sheet_beach);
        const auto rs = fs.radiation(omega);
        std::printf("  FD (sheet) a33 %.4f b33 %.4f a55 %.5f b55 %.5f\n", rs.added_mass(2, 2) / rv,
                    rs.damping(2, 2) / rv * tn, rs.added_mass(4, 4) / (rv * length * length),
                    rs.damping(4, 4) / (rv * length * length) * tn);
      }
      std::printf("  FD a33 %.4f b33 %.4f a55 %.5f b55 %.5f\n", r[0], r[1], r[2], r[3]);
      std::fflush(stdout);
      t0 = std::chrono::steady_clock::now();
      const timedomain::TimeDomainSolver td(hull, grid, influence::YReflection::even, env, Eigen::Vector3d::Zero(),
                                            {.beach = td_beach, .derivatives = derivatives});
      const double td_setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const double f : dt_factors) {
        const double dt_max = f * timedomain::rk4_time_step(grid.nominal_spacing(), speed, env.g);
        const double n_per = std::ceil(period / dt_max);
        std::vector<timedomain::Problem> problems;
        const double amplitudes[2] = {0.01, 0.01 / length};
        for (int j = 0; j < 2; ++j)
          problems.push_back(timedomain::forced_motion(
              speed, j == 0 ? 2 : 4, timedomain::HarmonicMotion{amplitudes[j], omega, 2.0 * period}));
        timedomain::History h;
        try {
          h = td.run(problems, {.time_step = period / n_per, .duration = periods * period});
        } catch (const std::exception& e) {
          std::printf("  TD %.0f steps/T: FAILED: %s\n", n_per, e.what());
          continue;
        }
        std::printf("  TD N = %zu (setup %.1f s), %.0f steps/T, %zu steps in %.1f s\n", td.n_unknowns(), td_setup, n_per,
                    h.time.size() - 1, h.seconds_stepping);
        const auto steps_per_period = static_cast<std::size_t>(n_per);
        for (int end = window + 4; end <= periods; end += 2) {
          const std::size_t n = static_cast<std::size_t>(end) * steps_per_period + 1;
          if (n > h.time.size()) break;
          double c[4];
          for (int j = 0; j < 2; ++j) {
            const int mode = j == 0 ? 2 : 4;
            std::vector<double> v;
            for (std::size_t s = 0; s < n; ++s) v.push_back(h.force[static_cast<std::size_t>(j)][s](mode));
            const auto ab = timedomain::radiation_coefficients(
                timedomain::harmonic_amplitude(std::span(h.time).first(n), v, omega, window), omega, amplitudes[j]);
            const double scale = j == 0 ? rv : rv * length * length;
            c[2 * j] = ab.added_mass / scale;
            c[2 * j + 1] = ab.damping / scale * tn;
          }
          std::printf("  TD to %2d T, last %d T: a33 %.4f b33 %.4f a55 %.5f b55 %.5f | diff %+.2f%% %+.2f%% %+.2f%% %+.2f%%\n",
                      end, window, c[0], c[1], c[2], c[3], 100 * (c[0] / r[0] - 1), 100 * (c[1] / r[1] - 1),
                      100 * (c[2] / r[2] - 1), 100 * (c[3] / r[3] - 1));
        }
        std::fflush(stdout);
      }
    }
  }
}
