// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Diagnostic of the thin-ship gap (docs/validation.md, "Steady wave resistance"): Michell's own
// problem solved by the free-surface discretization of the steady Neumann-Kelvin solver. The body
// is not a hull mesh but Michell's source sheet on the centreplane, sigma = -2 U f_x (outflux per
// unit area, the thin-ship body condition), prescribed on nx x nz constant panels; the free-surface
// sheet on the same grid as the hull run (collocation one panel upstream, U^2 phi_xx + g phi_z = 0)
// is solved for, and the wave resistance is the Lagally force of the free-surface flow on the
// prescribed sources, R = rho sum_j Q_j u_x(x_j) (the stream and the sources' own flow give no
// net force). Michell's integral is the exact answer of this discrete-free problem, so R/R_Michell - 1
// is the error of the free-surface discretization alone; the hull run on the same grid beside it
// adds the hull and its junction with the free surface.
// Run: build/release/bench/centreplane_sources_convergence [B/L] [Fr,...] [ppl,...] [centreplane nx] [nz]
//      [hull panels length] [hull panels girth] [free-surface source height, in nominal spacings: 0 (the
//      solver's sheet on z = 0) or > 0 (desingularized: the sheet raised, collocation still on z = 0)]
//      [upstream,downstream,side extents in L] [sheet|differences: phi_xx at the collocation points from
//      the sheet's K2xx, or by five-point differences of the potential at the centroids along the line]
//      [submergence d/L: 0, the Wigley's sheet up to z = 0; > 0, a submerged lens f = (B/2)(1 - xi^2)
//      (1 - zeta^2) with zeta = (z + d + T/2)/(T/2), from z = -d - T to -d, and no hull run]
//      [growth,growth_start L,max_spacing L of the outer panels,waterline rows,waterline refinement: 1,0,0,4,1 uniform]
//      [upstream damping mu_max / k0 U (Rayleigh term - mu U phi_x on the rows ahead of the bow, mu rising as a
//      quadratic from 0 at the bow to mu_max at the upstream edge; 0: none)]

#include "../frequency/arguments.hpp"
#include "seakeep/core/dense_lu.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/michell_integral.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using seakeep::bench::parse_list;
using Vec3 = Eigen::Vector3d;

int main(int argc, char** argv) {
  using namespace seakeep;
  const double b_over_l = argc > 1 ? std::stod(argv[1]) : 0.005;
  const std::vector<double> froudes = parse_list(argc > 2 ? argv[2] : "0.3,0.4");
  const std::vector<double> densities = parse_list(argc > 3 ? argv[3] : "40,60,100");
  const int nx = argc > 4 ? std::stoi(argv[4]) : 80;
  const int nz = argc > 5 ? std::stoi(argv[5]) : 16;
  const int hull_nx = argc > 6 ? std::stoi(argv[6]) : 80;
  const int hull_nz = argc > 7 ? std::stoi(argv[7]) : 16;
  const double height = argc > 8 ? std::stod(argv[8]) : 0.0;
  const std::vector<double> extent = parse_list(argc > 9 ? argv[9] : "0.3,0.5,0.4");
  const bool differences = argc > 10 && std::string(argv[10]) == "differences";
  const double submergence = argc > 11 ? std::stod(argv[11]) : 0.0;
  const std::vector<double> grading = parse_list(argc > 12 ? argv[12] : "1,0,0,4");
  const double upstream_damping = argc > 13 ? std::stod(argv[13]) : 0.0;
  const Environment env;
  const double length = 1.0, draft = length / 16.0, beam = b_over_l * length;
  const hull::WigleyHull wigley(
      {.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = length, .beam = beam, .draft = draft});
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = hull_nx, .panels_girth = hull_nz});
  const auto waterline = freesurface::waterline_of(hull);

  // The centreplane sheet: uniform panels on y = 0, -L/2 < x < L/2, -T < z < 0; f_x of the
  // standard Wigley f = (B/2)(1 - xi^2)(1 - zeta^2), xi = 2x/L, zeta = z/T.
  mesh::PanelMesh sheet("centreplane", mesh::Symmetry::none);
  std::vector<double> slope;  // f_x at the centroids
  const double dx = length / nx, dz = draft / nz;
  // zeta of the sheet's height z: the Wigley's z / T, or the submerged lens's.
  const auto zeta_of = [&](double z) { return submergence > 0.0 ? (z + submergence + 0.5 * draft) / (0.5 * draft) : z / draft; };
  const resistance::HalfBreadthFunction lens = [&](double x, double z) {
    const double xi = 2.0 * x / length, zeta = zeta_of(z);
    return z < -submergence && std::abs(zeta) < 1.0 ? 0.5 * beam * (1.0 - xi * xi) * (1.0 - zeta * zeta) : 0.0;
  };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      const double x0 = -0.5 * length + i * dx, z0 = -draft - submergence + k * dz;
      const std::array<Vec3, 4> c{Vec3(x0, 0.0, z0), Vec3(x0 + dx, 0.0, z0), Vec3(x0 + dx, 0.0, z0 + dz),
                                  Vec3(x0, 0.0, z0 + dz)};
      sheet.add_panel(mesh::Panel(c));
      const double xi = 2.0 * (x0 + 0.5 * dx) / length, zeta = zeta_of(z0 + 0.5 * dz);
      slope.push_back(0.5 * beam * (-2.0 * xi * 2.0 / length) * (1.0 - zeta * zeta));
    }
  const auto sheet_points = influence::panel_centroids(sheet);
  const auto ns = static_cast<Eigen::Index>(sheet.n_panels());

  std::printf("# standard Wigley B/L = %.3f, T/L = 1/16; Michell's centreplane sheet %d x %d constant panels against\n",
              b_over_l, nx, nz);
  std::printf("# the hull %d x %d (port half) on the same free-surface grid (%.2f L ahead, %.2f L behind, %.2f L aside);\n"
              "# sheet's free-surface sources %.2f spacings above z = 0; phi_xx %s\n",
              hull_nx, hull_nz, extent[0], extent[1], extent[2], height,
              differences ? "by 5-point differences of phi along the lines" : "from the sheet (K2xx)");
  std::printf("%5s %5s %6s %12s %12s %9s %12s %9s %9s\n", "Fr", "ppl", "N_fs", "R_sheet", "R_Michell", "sheet-1",
              "R_hull", "hull-1", "rcond_fs");
  for (const double fr : froudes) {
    const double speed = fr * std::sqrt(env.g * length);
    const double michell =
        (submergence > 0.0 ? resistance::MichellIntegral(lens, -0.5 * length, 0.5 * length, draft + submergence, speed, env.g)
                           : resistance::MichellIntegral(wigley, speed, env.g))
            .resistance(env.rho)
            .resistance;
    Eigen::VectorXd sigma_sheet(ns);
    for (Eigen::Index j = 0; j < ns; ++j) sigma_sheet(j) = -2.0 * speed * slope[static_cast<std::size_t>(j)];
    for (const double ppl : densities) {
      const freesurface::FreeSurfaceGrid grid(waterline,
                                              {.upstream = extent[0], .downstream = extent[1], .side = extent[2], .panels_per_length = ppl,
                                               .waterline_rows = grading.size() > 3 ? static_cast<int>(grading[3]) : 4, .growth = grading[0],
                                               .max_spacing = grading[2], .growth_start = grading[1],
                                               .waterline_refinement = grading.size() > 4 ? grading[4] : 1.0});
      // The free-surface panels the sheet case solves for: the grid's, raised by `height` spacings.
      mesh::PanelMesh surface("free surface", mesh::Symmetry::port_starboard);
      const double lift = height * length / ppl;
      for (const auto& panel : grid.mesh().panels()) {
        std::vector<Vec3> corners;
        for (std::size_t v = 0; v < panel.n_vertices(); ++v) corners.push_back(panel.vertex(v) + Vec3(0.0, 0.0, lift));
        surface.add_panel(mesh::Panel(corners));
      }
      const auto nf = static_cast<Eigen::Index>(grid.n_panels());
      // The free-surface rows at the shifted collocation points, as the steady solver forms them.
      std::vector<Vec3> points;
      for (std::size_t p = 0; p < grid.n_panels(); ++p) {
        const auto up = grid.upstream_neighbour(p);
        points.push_back(up ? grid.mesh().panel(*up).centroid() : grid.collocation_point(p));
      }
      influence::AssemblyOptions fs_from_fs;
      fs_from_fs.blocks = {.potential = false, .velocity = true, .gradient = true, .normal_velocity = false};
      fs_from_fs.images.y = influence::YReflection::even;
      fs_from_fs.side = influence::PlaneSide::negative;
      influence::AssemblyOptions fs_from_sheet = fs_from_fs;
      fs_from_sheet.images.y = influence::YReflection::none;  // the sheet on y = 0 is its own image
      const auto ff = influence::assemble_influence_blocks(points, surface, fs_from_fs);
      const auto fc = influence::assemble_influence_blocks(points, sheet, fs_from_sheet);
      constexpr std::size_t xx = 0;
      const double g = env.g, u2 = speed * speed;
      Eigen::MatrixXd a = g * ff.k1[2];
      Eigen::VectorXd rhs = -(g * fc.k1[2]) * sigma_sheet;
      if (upstream_damping != 0.0) {
        const double x_bow = waterline.x.back(), reach = extent[0] * length, k0 = g / u2;
        for (Eigen::Index r = 0; r < nf; ++r) {
          const double s_up = (points[static_cast<std::size_t>(r)].x() - x_bow) / reach;
          if (s_up <= 0.0) continue;
          const double mu = upstream_damping * k0 * speed * std::min(1.0, s_up * s_up);
          a.row(r) -= mu * speed * ff.k1[0].row(r);
          rhs(r) += mu * speed * fc.k1[0].row(r).dot(sigma_sheet);
        }
      }
      if (!differences) {
        a += u2 * ff.k2[xx];
        rhs -= u2 * fc.k2[xx] * sigma_sheet;
      } else {
        // phi at the centroids, then d2/dx2 along each line at the row's point (x only: the
        // lines of this thin a hull are straight to within B/2).
        const auto centroids = influence::panel_centroids(grid.mesh());
        influence::AssemblyOptions potential = fs_from_fs;
        potential.blocks = {.potential = true, .velocity = false, .gradient = false, .normal_velocity = false};
        influence::AssemblyOptions potential_sheet = potential;
        potential_sheet.images.y = influence::YReflection::none;
        const auto pf = influence::assemble_influence_blocks(centroids, surface, potential);
        const auto pc = influence::assemble_influence_blocks(centroids, sheet, potential_sheet);
        const std::size_t ni = grid.n_streamwise();
        Eigen::MatrixXd d2 = Eigen::MatrixXd::Zero(nf, nf);
        for (std::size_t k = 0; k < grid.n_lines(); ++k)
          for (std::size_t i = 0; i < ni; ++i) {
            const std::size_t row = grid.index(i, k);
            const double x0 = points[row].x();
            const std::size_t m = std::min(i + 1, ni - 1);
            const std::size_t first = std::min(m < 2 ? 0 : m - 2, ni - 5);
            Eigen::Matrix<double, 5, 5> taylor;
            for (int j = 0; j < 5; ++j) {
              const double d = centroids[grid.index(first + static_cast<std::size_t>(j), k)].x() - x0;
              double term = 1.0;
              for (int q = 0; q < 5; ++q) {
                taylor(q, j) = term;
                term *= d / (q + 1);
              }
            }
            Eigen::Matrix<double, 5, 1> e = Eigen::Matrix<double, 5, 1>::Zero();
            e(2) = 1.0;
            const Eigen::Matrix<double, 5, 1> w = taylor.fullPivLu().solve(e);
            for (int j = 0; j < 5; ++j)
              d2(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(grid.index(first + static_cast<std::size_t>(j), k))) = w(j);
          }
        a += u2 * (d2 * pf.k0);
        rhs -= u2 * (d2 * (pc.k0 * sigma_sheet));
      }
      const DenseLu<double> lu(std::move(a));
      const Eigen::VectorXd sigma_fs = lu.solve(rhs);
      const double rcond = lu.reciprocal_condition();
      influence::AssemblyOptions sheet_from_fs;
      sheet_from_fs.blocks = {.potential = false, .velocity = true, .gradient = false, .normal_velocity = false};
      sheet_from_fs.images.y = influence::YReflection::even;
      const auto cf = influence::assemble_influence_blocks(sheet_points, surface, sheet_from_fs);
      const Eigen::VectorXd u_x = cf.k1[0] * sigma_fs;
      // Lagally: F = -rho sum Q u, R = -F_x; Q = sigma A.
      double r_sheet = 0.0;
      for (Eigen::Index j = 0; j < ns; ++j)
        r_sheet += env.rho * sigma_sheet(j) * sheet.panel(static_cast<std::size_t>(j)).area() * u_x(j);
      const double r_hull = submergence > 0.0 ? std::nan("")
                                              : resistance::solve_steady_neumann_kelvin(hull, grid, speed, env).wave_resistance;
      std::printf("%5.2f %5.0f %6td %12.5e %12.5e %9.4f %12.5e %9.4f %9.2e\n", fr, ppl, nf, r_sheet, michell,
                  r_sheet / michell - 1.0, r_hull, r_hull / michell - 1.0, rcond);
      std::fflush(stdout);
    }
  }
  return 0;
}
