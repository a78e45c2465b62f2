// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The frequency-domain reference of the forced-motion comparison (issue 7) refined in the free
// surface alone: Journée III (L = 3 m) at Fr 0.3, Neumann-Kelvin, shifted collocation, the hull
// mesh of bench/timedomain/forced_motion_convergence (50 x 10 half panels by default) and its
// frequency-domain grid (0.4 L ahead, 0.8 L behind, 1.6 L aside) at each density. Above 6000
// unknowns the solver takes the compressed path (hierarchical matrices + GMRES). One row per
// (panels per length, omega'): N, a33, b33, a55, b55 (nondimensional as in the time-domain bench),
// the seconds and GMRES iterations.
// Run: build/release/bench/forced_motion_reference_convergence [omega',...] [ppl,...]
//      [hull panels along the length] [hull panels around the girth] [extent: upstream,downstream,side]
//      [automatic|dense|compressed] [ACA tolerance] [GMRES tolerance]

#include "arguments.hpp"
#include "../journee_iii.hpp"
#include "seakeep/frequency/rankine_solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  using Clock = std::chrono::steady_clock;
  const std::vector<double> omegas_nd = parse_list(argc > 1 ? argv[1] : "3,4.375");
  const std::vector<double> ppls = parse_list(argc > 2 ? argv[2] : "20,40");
  const int hull_length = argc > 3 ? std::stoi(argv[3]) : 50;
  const int hull_girth = argc > 4 ? std::stoi(argv[4]) : 10;
  const std::vector<double> extent = parse_list(argc > 5 ? argv[5] : "0.4,0.8,1.6");
  const std::string kind = argc > 6 ? argv[6] : "automatic";
  frequency::LinearSolverOptions solver_options{
      .kind = kind == "dense"        ? frequency::LinearSolverKind::dense_lu
              : kind == "compressed" ? frequency::LinearSolverKind::compressed
                                     : frequency::LinearSolverKind::automatic};
  if (argc > 7) solver_options.compression_tolerance = std::stod(argv[7]);
  if (argc > 8) solver_options.gmres_tolerance = std::stod(argv[8]);
  const Environment env;
  const bench::JourneeIII ship = bench::journee_iii(0.3, hull_length, hull_girth, env);
  const double tn = ship.time_scale, rv = ship.rho_volume, s55 = rv * ship.length * ship.length;
  std::printf("Journee III, Fr 0.3, U = %.4f m/s, hull %zu panels (half), Neumann-Kelvin, shifted collocation, "
              "grid %g L ahead, %g L behind, %g L aside; linear solver %s (ACA %g, GMRES %g)\n",
              ship.speed, ship.hull.n_panels(), extent[0], extent[1], extent[2], kind.c_str(), solver_options.compression_tolerance,
              solver_options.gmres_tolerance);
  for (const double ppl : ppls) {
    const auto t0 = Clock::now();
    const freesurface::FreeSurfaceGrid grid(ship.waterline, {.upstream = extent[0], .downstream = extent[1], .side = extent[2], .panels_per_length = ppl});
    const frequency::RankineSolver fd(ship.hull, grid, ship.speed, env, frequency::Vec3::Zero(), frequency::ForceForm::pressure, {},
                                      frequency::HullCollocation::centroid, solver_options);
    const double build = std::chrono::duration<double>(Clock::now() - t0).count();
    for (const double w_nd : omegas_nd) {
      const auto t1 = Clock::now();
      const frequency::FrequencyResult r = fd.solve(w_nd / tn, {});
      const double solve = std::chrono::duration<double>(Clock::now() - t1).count();
      const auto& a = r.radiation.added_mass;
      const auto& b = r.radiation.damping;
      std::printf("ppl %g N %zu (fs %zu) w' %.3f: a33 %.4f b33 %.4f a55 %.5f b55 %.5f | build %.1f s, solve %.1f s, "
                  "iterations %d/%d\n",
                  ppl, fd.n_unknowns(), fd.n_free_surface(), w_nd, a(2, 2) / rv, b(2, 2) / rv * tn, a(4, 4) / s55,
                  b(4, 4) / s55 * tn, build, solve, r.linear_solves[0].iterations, r.linear_solves[1].iterations);
      std::fflush(stdout);
    }
  }
}
