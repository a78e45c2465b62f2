// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Forced heave and pitch of Journée III (L = 3 m, hull 50 x 10 half panels by default) at Fr 0.3 in the time
// domain (Neumann-Kelvin, RK4, ramped harmonic motion, Fourier coefficients over the last periods)
// against the frequency-domain Neumann-Kelvin solver on the same hull mesh (issue 7). Prints one
// row per (panels per length, steps per period, beach), with N and timings.
// Run: build/release/bench/forced_motion_convergence [omega',...] [ppl,...] [steps/period,...]
//      [periods] [beach width,...] [beach strength,...] [extent: upstream,downstream,side] [rk4|heun]
//      [neumann-kelvin|double-body] (both solvers in that linearization; m_j by the surface fit)
//      [hull panels along the length] [hull panels around the girth] (default 50 10)

#include "../frequency/arguments.hpp"
#include "../journee_iii.hpp"
#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  const std::vector<double> omegas_nd = parse_list(argc > 1 ? argv[1] : "3,4.375");
  const std::vector<double> ppls = parse_list(argc > 2 ? argv[2] : "15,20");
  const std::vector<double> steps = parse_list(argc > 3 ? argv[3] : "40");
  const int periods = argc > 4 ? std::stoi(argv[4]) : 12;
  const std::vector<double> widths = parse_list(argc > 5 ? argv[5] : "0.4");
  const std::vector<double> strengths = parse_list(argc > 6 ? argv[6] : "1");
  const std::vector<double> extent = parse_list(argc > 7 ? argv[7] : "0.8,1.6,1.4");
  const auto scheme = argc > 8 && std::string(argv[8]) == "heun" ? timedomain::Scheme::heun : timedomain::Scheme::rk4;
  const bool double_body = argc > 9 && std::string(argv[9]) == "double-body";
  const int hull_length = argc > 10 ? std::stoi(argv[10]) : 50;
  const int hull_girth = argc > 11 ? std::stoi(argv[11]) : 10;
  const Environment env;
  const bench::JourneeIII ship = bench::journee_iii(0.3, hull_length, hull_girth, env);
  const mesh::PanelMesh& hull = ship.hull;
  const freesurface::Waterline& wl = ship.waterline;
  const double length = ship.length, speed = ship.speed, rv = ship.rho_volume;
  const double tn = ship.time_scale;
  std::printf("Journee III, Fr 0.3, U = %.4f m/s, hull %zu panels (half), %s\n", speed, hull.n_panels(),
              double_body ? "double body" : "Neumann-Kelvin");
  const std::optional<baseflow::DoubleBodyFlow> flow =
      double_body ? std::optional<baseflow::DoubleBodyFlow>(std::in_place, hull, speed) : std::nullopt;
  for (const double ppl : ppls) {
    // Frequency-domain reference: NK, grid Seconda at the same density.
    const freesurface::FreeSurfaceGrid fd_grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.6, .panels_per_length = ppl});
    const frequency::RankineSolver fd =
        double_body ? frequency::RankineSolver(hull, fd_grid,
                                               frequency::double_body_samples(*flow, fd_grid, speed, baseflow::MTermMethod::surface_fit),
                                               env)
                    : frequency::RankineSolver(hull, fd_grid, speed, env);
    const freesurface::FreeSurfaceGrid grid(wl, {.upstream = extent[0], .downstream = extent[1], .side = extent[2],
                                                 .panels_per_length = ppl, .collocation_shift = 0.0});
    for (const double width : widths)
      for (const double strength : strengths) {
        const timedomain::TimeDomainSolver td(hull, grid, influence::YReflection::even, env, Eigen::Vector3d::Zero(),
                                              {.beach = {.width = width, .strength = strength},
                                               .double_body = flow ? &*flow : nullptr});
        std::printf("ppl %g: FD N = %zu, TD N = %zu (build %.1f s, LU %.1f s, P %.1f s), beach %.2f L x %.2f\n", ppl,
                    fd.n_unknowns(), td.n_unknowns(), td.build_seconds(), td.factor_seconds(), td.precompute_seconds(),
                    width, strength);
        for (const double w_nd : omegas_nd) {
          const double omega = w_nd / tn;
          const auto ref = fd.radiation(omega);
          const double period = 2.0 * std::numbers::pi / omega;
          for (const double n_per : steps) {
            std::vector<timedomain::Problem> problems(2);
            for (int j = 0; j < 2; ++j) {
              const int mode = j == 0 ? 2 : 4;
              const double amplitude = j == 0 ? 0.01 : 0.01 / length;
              problems[static_cast<std::size_t>(j)] =
                  timedomain::forced_motion(speed, mode, timedomain::HarmonicMotion{amplitude, omega, 2.0 * period});
            }
            const auto h = td.run(problems, {.time_step = period / n_per, .duration = periods * period, .scheme = scheme});
            double c[4];
            for (int j = 0; j < 2; ++j) {
              const int mode = j == 0 ? 2 : 4;
              const double amplitude = j == 0 ? 0.01 : 0.01 / length;
              std::vector<double> f;
              for (const auto& v : h.force[static_cast<std::size_t>(j)]) f.push_back(v(mode));
              const auto ab = timedomain::radiation_coefficients(timedomain::harmonic_amplitude(h.time, f, omega, 4),
                                                                 omega, amplitude);
              const double scale = j == 0 ? rv : rv * length * length;
              c[2 * j] = ab.added_mass / scale;
              c[2 * j + 1] = ab.damping / scale * tn;
            }
            const double r33 = ref.added_mass(2, 2) / rv, q33 = ref.damping(2, 2) / rv * tn;
            const double r55 = ref.added_mass(4, 4) / (rv * length * length),
                         q55 = ref.damping(4, 4) / (rv * length * length) * tn;
            std::printf("  w' %.3f, %3.0f steps/T: TD a33 %.4f b33 %.4f a55 %.5f b55 %.5f | FD %.4f %.4f %.5f %.5f | "
                        "diff %+.1f%% %+.1f%% %+.1f%% %+.1f%% (%.1f s, %zu steps)\n",
                        w_nd, n_per, c[0], c[1], c[2], c[3], r33, q33, r55, q55, 100 * (c[0] / r33 - 1),
                        100 * (c[1] / q33 - 1), 100 * (c[2] / r55 - 1), 100 * (c[3] / q55 - 1), h.seconds_stepping,
                        h.time.size() - 1);
            std::fflush(stdout);
          }
        }
      }
  }
}
