// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The shifted collocation's downstream sawtooth mode (resistance/sawtooth_mode.hpp), measured:
// the free-surface rows of the steady problem alone (g K1z + U^2 K2xx at the shifted points, the
// grid's own sources, no hull), their smallest singular values against the largest, where the
// last right singular vector lives (streamwise index i, 0 = most downstream; grid line k, 0 = at
// the hull; its ratio to the next panel upstream), and the grid's margin U^2 / (g a) over F*(a/b).
// First the lattice threshold F* for a range of panel aspects a / b.
// Grid: standard Wigley waterline (B/L given, L = 1 m, hull 80 x 16), 0.3 L ahead, 0.5 L behind,
// 0.4 L aside.
// Run: build/release/bench/sawtooth_mode_sweeps [ppl,...] [waterline refinement,...] [Fr,...] [B/L]

#include "../frequency/arguments.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/sawtooth_mode.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  const std::vector<double> densities = parse_list(argc > 1 ? argv[1] : "30");
  const std::vector<double> refinements = parse_list(argc > 2 ? argv[2] : "1,2,2.5");
  const std::vector<double> froudes = parse_list(argc > 3 ? argv[3] : "0.15,0.18,0.2,0.22,0.25,0.3,0.35");
  const double b_over_l = argc > 4 ? std::stod(argv[4]) : 0.005;
  const double g = 9.81;

  std::printf("# lattice threshold F*(a/b): the checkerboard mode of a x b panels is a discrete wave for U^2/(g a) > F*\n");
  std::printf("%8s %10s\n", "a/b", "F*");
  for (const double aspect : {1.0 / 16.0, 0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0})
    std::printf("%8.4f %10.4f\n", aspect, resistance::sawtooth_threshold(aspect));

  const hull::WigleyHull wigley({.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = 1.0, .beam = b_over_l,
                                 .draft = 1.0 / 16.0});
  const auto hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 80, .panels_girth = 16});
  const auto waterline = freesurface::waterline_of(hull);
  std::printf("# free-surface rows alone, B/L = %.3f; s: singular values; mode: the last right singular vector\n", b_over_l);
  std::printf("%5s %5s %5s %8s %7s %6s %10s %10s %10s %5s %4s %9s\n", "ppl", "r", "Fr", "U2/(gh)", "margin", "N",
              "s_max", "s_min", "s_min2", "i", "k", "v(i+1)/v");
  for (const double ppl : densities)
    for (const double r : refinements) {
      const freesurface::FreeSurfaceGrid grid(waterline, {.upstream = 0.3, .downstream = 0.5, .side = 0.4,
                                                          .panels_per_length = ppl, .waterline_refinement = r});
      const auto points = grid.collocation_points();
      influence::AssemblyOptions options;
      options.blocks = {.potential = false, .velocity = true, .gradient = true, .normal_velocity = false};
      options.images.y = influence::YReflection::even;
      options.side = influence::PlaneSide::negative;
      const auto blocks = influence::assemble_influence_blocks(points, grid.mesh(), options);
      for (const double fr : froudes) {
        const double speed = fr * std::sqrt(g);
        const Eigen::MatrixXd rows = g * blocks.k1[2] + speed * speed * blocks.k2[0];
        const Eigen::BDCSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeThinV);
        const auto& s = svd.singularValues();
        const Eigen::Index n = s.size();
        const Eigen::VectorXd v = svd.matrixV().col(n - 1);
        Eigen::Index top = 0;
        v.cwiseAbs().maxCoeff(&top);
        const std::size_t i = static_cast<std::size_t>(top) % grid.n_streamwise();
        const std::size_t k = static_cast<std::size_t>(top) / grid.n_streamwise();
        const double decay = i + 1 < grid.n_streamwise() ? v(static_cast<Eigen::Index>(grid.index(i + 1, k))) / v(top) : 0.0;
        const auto margin = resistance::worst_sawtooth_margin(grid, speed, g);
        std::printf("%5.0f %5.2f %5.2f %8.3f %7.3f %6ld %10.3e %10.3e %10.3e %5zu %4zu %+9.3f\n", ppl, r, fr,
                    speed * speed / (g * grid.nominal_spacing()), margin.ratio(), static_cast<long>(n), s(0), s(n - 1),
                    s(n - 2), i, k, decay);
        std::fflush(stdout);
      }
    }
  return 0;
}
