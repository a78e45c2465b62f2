// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Prints the thin-ship table of docs/validation.md: the steady Neumann-Kelvin wave resistance
// coefficient of standard Wigley hulls y = (B/2)(1 - xi^2)(1 - zeta^2), L = 1 m, T/L = 1/16, for
// B/L = 0.1, 0.05, 0.02 against Michell's integral, over Froude numbers and free-surface grid
// densities (panels per ship length), with the unknowns N and the timings. Cw on the mesh's
// wetted surface for both, so the ratio is R_NK / R_Michell.
// Run: build/release/bench/thin_ship_convergence [B/L,...] [Fr,...] [ppl,...] [hull panels length]
//      [hull panels girth] [upstream] [downstream] [side]   (extents in ship lengths)
//      [waterline refinement: the free-surface rows at the hull h / r wide, growing to h; 1 uniform]
//      [dense | compressed: the steady solver, or frequency::RankineSolver::steady_forces on the
//       compressed path (t_lu_s is then the GMRES time, its iterations in `its`; 0 for dense)]
// The last four columns: Cw with the exact-Bernoulli pressure (resistance/near_field_resistance.hpp),
// its deviation from Michell, and the quadratic and waterline parts over the linear one.

#include "../frequency/arguments.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/michell_integral.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  const std::vector<double> beams = parse_list(argc > 1 ? argv[1] : "0.1,0.05,0.02");
  const std::vector<double> froudes = parse_list(argc > 2 ? argv[2] : "0.25,0.3,0.35,0.4,0.45");
  const std::vector<double> densities = parse_list(argc > 3 ? argv[3] : "20,40,60,80,100");
  const int panels_length = argc > 4 ? std::stoi(argv[4]) : 40;
  const int panels_girth = argc > 5 ? std::stoi(argv[5]) : 8;
  const double upstream = argc > 6 ? std::stod(argv[6]) : 0.3;
  const double downstream = argc > 7 ? std::stod(argv[7]) : 0.5;
  const double side = argc > 8 ? std::stod(argv[8]) : 0.4;
  const double refinement = argc > 9 ? std::stod(argv[9]) : 1.0;
  const bool compressed = argc > 10 && std::string(argv[10]) == "compressed";
  const Environment env;
  const double length = 1.0;
  std::printf("# standard Wigley, L = %.1f m, T/L = 1/16; hull %d x %d panels (port half, cosine ends);\n", length,
              panels_length, panels_girth);
  std::printf("# free surface %.2f L ahead, %.2f L behind, %.2f L aside, waterline refinement %.2f; Cw = R / (rho U^2 S / 2), S of the mesh\n",
              upstream, downstream, side, refinement);
  std::printf("%6s %5s %5s %7s %6s %11s %11s %8s %8s %8s %4s %11s %8s %8s %8s\n", "B/L", "Fr", "ppl", "ppw", "N",
              "Cw_NK", "Cw_Michell", "NK/Mi-1", "t_asm_s", "t_lu_s", "its", "Cw_full", "full/Mi-1", "quad/lin",
              "wl/lin");
  // The row's last columns: the exact-Bernoulli Cw, its deviation, and the parts over the linear one.
  const auto print_parts = [](const resistance::NearFieldResistance& r, double cw, double cw_michell) {
    const double cw_full = cw * r.complete() / r.linear;
    std::printf(" %11.4e %9.4f %8.4f %8.4f\n", cw_full, cw_full / cw_michell - 1.0, r.quadratic / r.linear,
                r.waterline / r.linear);
  };
  for (const double b_over_l : beams) {
    const hull::WigleyHull wigley(
        {.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = length, .beam = b_over_l * length,
         .draft = length / 16.0});
    const mesh::PanelMesh hull =
        mesh::mesh_half_breadth_hull(wigley, {.panels_length = panels_length, .panels_girth = panels_girth});
    const auto waterline = freesurface::waterline_of(hull);
    for (const double fr : froudes) {
      const double speed = fr * std::sqrt(env.g * length);
      const auto michell = resistance::MichellIntegral(wigley, speed, env.g).resistance(env.rho);
      const double cw_michell =
          resistance::resistance_coefficient(michell.resistance, env.rho, speed, hull.wetted_area());
      for (const double ppl : densities) {
        const freesurface::FreeSurfaceGrid grid(
            waterline, {.upstream = upstream, .downstream = downstream, .side = side, .panels_per_length = ppl,
                       .waterline_refinement = refinement});
        const double ppw = 2.0 * std::numbers::pi * fr * fr * ppl;  // panels per transverse wavelength
        if (compressed) {
          const auto t0 = std::chrono::steady_clock::now();
          const frequency::RankineSolver solver(hull, grid, speed, env, Eigen::Vector3d::Zero(),
                                                frequency::ForceForm::pressure, {}, frequency::HullCollocation::centroid,
                                                {.kind = frequency::LinearSolverKind::compressed});
          const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const auto f = solver.steady_forces();
          const double cw = resistance::resistance_coefficient(f.wave_resistance, env.rho, speed, hull.wetted_area());
          std::printf("%6.3f %5.2f %5.0f %7.1f %6zu %11.4e %11.4e %8.4f %8.2f %8.2f %4d", b_over_l, fr, ppl, ppw,
                      solver.n_unknowns(), cw, cw_michell, cw / cw_michell - 1.0, build + f.timings.assembly,
                      f.timings.solves, f.report.iterations);
          print_parts(f.resistance_parts, cw, cw_michell);
        } else {
          const auto s = resistance::solve_steady_neumann_kelvin(hull, grid, speed, env);
          std::printf("%6.3f %5.2f %5.0f %7.1f %6zu %11.4e %11.4e %8.4f %8.2f %8.2f %4d", b_over_l, fr, ppl, ppw,
                      s.n_unknowns, s.wave_resistance_coefficient, cw_michell,
                      s.wave_resistance_coefficient / cw_michell - 1.0, s.timings.assembly, s.timings.factorization, 0);
          print_parts(s.resistance_parts, s.wave_resistance_coefficient, cw_michell);
        }
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
