// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The beach radiation condition's two x-derivatives under grid refinement (issue 8): forced heave
// and pitch of Journée III (L = 3 m) at Fr 0.2, frequency-domain Neumann-Kelvin with the beach,
// phi_x and phi_xx from the source sheet (K1x, K2xx; first-order accurate) or from the time
// domain's fourth-order differences (frequency/difference_blocks.hpp), on the grids of
// frequency::beach_grid_options at each panels-per-length, dense LU.
// Run: beach_derivative_convergence [omega',...] [ppl,...] [Froude, 0.2] [hull panels along the
//      length, 30] [around the girth, 6] [growth, 1.2] [uniform lengths, 0.5]

#include "../journee_iii.hpp"
#include "arguments.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace seakeep;
  const std::vector<double> omegas_nd = bench::parse_list(argc > 1 ? argv[1] : "1,1.2,2,3");
  const std::vector<double> ppls = bench::parse_list(argc > 2 ? argv[2] : "10,15,20,30");
  const double froude = argc > 3 ? std::stod(argv[3]) : 0.2;
  const int hull_length = argc > 4 ? std::stoi(argv[4]) : 30;
  const int hull_girth = argc > 5 ? std::stoi(argv[5]) : 6;
  const double growth = argc > 6 ? std::stod(argv[6]) : 1.2;
  const double uniform = argc > 7 ? std::stod(argv[7]) : 0.5;
  const Environment env;
  const bench::JourneeIII ship = bench::journee_iii(froude, hull_length, hull_girth, env);
  const double length = ship.length, rv = ship.rho_volume, tn = ship.time_scale;
  std::printf("Journee III, Fr %.2f, U = %.4f m/s, hull %zu panels (half), Neumann-Kelvin, beach (1 wavelength, nu_max = omega)\n",
              froude, ship.speed, ship.hull.n_panels());
  std::printf("nondimensional: a33/(rho V), b33/(rho V sqrt(g/L)), a55/(rho V L^2), b55/(rho V L^2 sqrt(g/L)); "
              "grids: beach_grid_options, growth %.2f after %.2f L\n", growth, uniform);
  std::printf("%6s %5s %6s %7s | %-11s %8s %8s %9s %9s %7s\n", "w'", "tau", "ppl", "N", "derivative", "a33", "b33",
              "a55", "b55", "s");
  for (const double w_nd : omegas_nd) {
    const double omega = w_nd / tn;
    for (const double ppl : ppls) {
      frequency::RadiationCondition beach{frequency::RadiationConditionKind::beach, 1.0, 1.0};
      const frequency::BeachGridSettings settings{.panels_per_length = ppl, .growth = growth, .uniform_lengths = uniform};
      const freesurface::FreeSurfaceGrid grid(
          ship.waterline, frequency::beach_grid_options(ship.waterline, omega, ship.speed, env.g, beach, settings));
      for (const auto derivative : {frequency::SurfaceDerivative::sheet, frequency::SurfaceDerivative::differences}) {
        beach.derivative = derivative;
        const auto t0 = std::chrono::steady_clock::now();
        try {
          const frequency::RankineSolver fd(ship.hull, grid, ship.speed, env, Eigen::Vector3d::Zero(),
                                            frequency::ForceForm::pressure, beach, frequency::HullCollocation::centroid,
                                            {.kind = frequency::LinearSolverKind::dense_lu});
          const auto r = fd.radiation(omega);
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::printf("%6.3f %5.3f %6g %7zu | %-11s %8.4f %8.4f %9.5f %9.5f %7.1f\n", w_nd, w_nd * froude, ppl,
                      fd.n_unknowns(), derivative == frequency::SurfaceDerivative::sheet ? "sheet" : "differences",
                      r.added_mass(2, 2) / rv, r.damping(2, 2) / rv * tn, r.added_mass(4, 4) / (rv * length * length),
                      r.damping(4, 4) / (rv * length * length) * tn, s);
        } catch (const std::exception& e) {
          std::printf("%6.3f %5.3f %6g | FAILED: %s\n", w_nd, w_nd * froude, ppl, e.what());
        }
        std::fflush(stdout);
      }
    }
  }
}
