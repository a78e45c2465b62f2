// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Cost of one frequency of the compressed Rankine path against the number of unknowns (issue
/// 9): Journee's Wigley III at Fr 0.3, omega' = 3, head seas, Neumann-Kelvin, the thesis's
/// shifted collocation, a free surface 0.5 L ahead, 1.0 L behind and 1.0 L aside refined to
/// reach N unknowns. One line per run: panels, build (hierarchical matrices + preconditioner
/// entries) and solve seconds, GMRES iterations, compressed bytes, peak resident memory, and,
/// with --dense, the dense LU path on the same mesh (its time and the agreement).
///
/// Usage: compressed_solver_scaling_sweeps [--fs-ppl 40] [--hull 40x10] [--dense] [--tolerance 1e-6]
///          [--preconditioner ilut|near-field|block-jacobi] [--radius 5] [--ilut 1e-3,5] [--leaf 64] [--eta 2] [--restart 300]
///          [--per-column] [--no-tail] [--coarse-ppl P]
/// (--no-tail: the near field without its far-field tail; --coarse-ppl: a Galerkin coarse level of
/// free-surface cells L / P wide.)
/// Run each size in its own process so the peak memory is its own (bench/results/compressed_scaling.txt).

#include "seakeep/frequency/compressed_influence.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

namespace {

using namespace seakeep;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Peak resident set of this process [MB] (Linux /proc).
double peak_megabytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0.0;
      status >> kb;
      return kb / 1024.0;
    }
    std::getline(status, key);
  }
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  double fs_ppl = 40.0, tolerance = 1e-6, radius = 5.0, drop = 1e-3;
  int fill = 5;
  std::size_t leaf = 64;
  int restart = frequency::LinearSolverOptions{}.gmres_restart;
  double eta = 2.0;
  std::string preconditioner = "ilut";
  int hull_length = 40, hull_girth = 10;
  bool with_dense = false;
  double coarse_ppl = 0.0;   // --coarse-ppl: a coarse level of cells L / P wide
  bool shared_space = true;  // --per-column: a GMRES basis per right-hand side
  bool tail = true;          // --no-tail: the near field without its far-field tail
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fs-ppl" && i + 1 < argc) fs_ppl = std::stod(argv[++i]);
    else if (a == "--hull" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &hull_length, &hull_girth);
    else if (a == "--dense") with_dense = true;
    else if (a == "--per-column") shared_space = false;
    else if (a == "--no-tail") tail = false;
    else if (a == "--coarse-ppl" && i + 1 < argc) coarse_ppl = std::stod(argv[++i]);
    else if (a == "--tolerance" && i + 1 < argc) tolerance = std::stod(argv[++i]);
    else if (a == "--radius" && i + 1 < argc) radius = std::stod(argv[++i]);
    else if (a == "--leaf" && i + 1 < argc) leaf = std::stoul(argv[++i]);
    else if (a == "--restart" && i + 1 < argc) restart = std::stoi(argv[++i]);
    else if (a == "--eta" && i + 1 < argc) eta = std::stod(argv[++i]);
    else if (a == "--ilut" && i + 1 < argc) std::sscanf(argv[++i], "%lg,%d", &drop, &fill);
    else if (a == "--preconditioner" && i + 1 < argc) preconditioner = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--fs-ppl P] [--hull LxG] [--dense] [--tolerance T] [--preconditioner ilut|near-field|block-jacobi] [--radius R] [--ilut DROP,FILL] [--leaf N] [--eta E] [--restart K] [--per-column] [--no-tail] [--coarse-ppl P]\n", argv[0]);
      return 2;
    }
  }
  const Environment env;
  const double length = 3.0, speed = 0.3 * std::sqrt(env.g * length);
  const double omega = 3.0 * std::sqrt(env.g / length);
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = hull_length, .panels_girth = hull_girth});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 0.5, .downstream = 1.0, .side = 1.0, .panels_per_length = fs_ppl});
  const std::array<frequency::IncidentWave, 1> waves{
      frequency::incident_wave_at_encounter(omega, speed, std::numbers::pi, env.g)};

  auto t0 = Clock::now();
  const frequency::RankineSolver solver(hull, grid, speed, env, frequency::Vec3::Zero(), frequency::ForceForm::pressure,
                                        {}, frequency::HullCollocation::centroid,
                                        {.kind = frequency::LinearSolverKind::compressed,
                                         .compression_tolerance = tolerance,
                                         .eta = eta,
                                         .leaf_size = leaf,
                                         .gmres_restart = restart,
                                         .gmres_shared_space = shared_space,
                                         .preconditioner = preconditioner == "block-jacobi" ? frequency::Preconditioner::block_jacobi
                                                           : preconditioner == "ilut" ? frequency::Preconditioner::near_field_ilut
                                                                                      : frequency::Preconditioner::near_field_lu,
                                         .near_field_radius = radius,
                                         .ilut_drop_tolerance = drop,
                                         .ilut_fill_factor = fill,
                                         .near_field_tail = tail,
                                         .coarse_spacing = coarse_ppl > 0.0 ? length / coarse_ppl : 0.0});
  const double build = seconds_since(t0);
  t0 = Clock::now();
  const frequency::FrequencyResult r = solver.solve(omega, waves);
  const double solve = seconds_since(t0);
  std::printf("N %zu hull %zu fs %zu | compressed: build %.1f s, frequency %.1f s (preconditioner %.1f s, GMRES %.1f s, "
              "iterations %d/%d, residual %.1e), blocks %.0f MB (dense would be %.0f MB), peak RSS %.0f MB | "
              "a33 %.6e b33 %.6e |X3| %.6e\n",
              solver.n_unknowns(), solver.n_hull(), solver.n_free_surface(), build, solve, r.timings.factorization,
              r.timings.solves, r.linear_solves[0].iterations, r.linear_solves[1].iterations,
              std::max(r.linear_solves[0].residual, r.linear_solves[1].residual), solver.influence_bytes() / 1e6,
              2.0 * 8.0 * double(solver.n_unknowns()) * double(solver.n_unknowns()) * 5.0 / 1e6, peak_megabytes(),
              r.radiation.added_mass(2, 2), r.radiation.damping(2, 2), std::abs(r.excitation[0](2)));
  if (const auto* c = solver.compressed_influence())
    for (const auto* st : {&c->hull_stats(), &c->surface_stats()})
      std::printf("  %s rows: %zu dense blocks (%.0f MB), %zu low-rank blocks (%.0f MB, mean rank %.1f, max %zu), "
                  "%.2f of dense storage, %.3g entries evaluated\n",
                  st == &c->hull_stats() ? "hull" : "free-surface", st->dense_blocks, 1e-6 * double(st->entry_bytes * st->dense_entries),
                  st->low_rank_blocks, 1e-6 * double(st->entry_bytes * st->low_rank_entries), st->mean_rank, st->max_rank, st->compression,
                  double(st->evaluated_entries));
  std::fflush(stdout);
  if (with_dense) {
    t0 = Clock::now();
    const frequency::RankineSolver dense(hull, grid, speed, env, frequency::Vec3::Zero(), frequency::ForceForm::pressure,
                                         {}, frequency::HullCollocation::centroid,
                                         {.kind = frequency::LinearSolverKind::dense_lu});
    const double dense_build = seconds_since(t0);
    t0 = Clock::now();
    const frequency::FrequencyResult d = dense.solve(omega, waves);
    const double dense_solve = seconds_since(t0);
    double worst = 0.0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double sa = std::max(std::abs(d.radiation.added_mass(i, i)), std::abs(d.radiation.added_mass(j, j)));
        const double sb = std::max(std::abs(d.radiation.damping(i, i)), std::abs(d.radiation.damping(j, j)));
        worst = std::max({worst, std::abs(r.radiation.added_mass(i, j) - d.radiation.added_mass(i, j)) / sa,
                          std::abs(r.radiation.damping(i, j) - d.radiation.damping(i, j)) / sb});
      }
    for (int k = 0; k < 6; ++k)
      if (std::abs(d.excitation[0](k)) > 1e-9 * d.excitation[0].cwiseAbs().maxCoeff())
        worst = std::max(worst, std::abs(r.excitation[0](k) - d.excitation[0](k)) / std::abs(d.excitation[0](k)));
    std::printf("  dense LU: build %.1f s, frequency %.1f s (factorization %.1f s), blocks %.0f MB, peak RSS %.0f MB; "
                "largest relative difference in A, B, X %.2e\n",
                dense_build, dense_solve, d.timings.factorization, dense.influence_bytes() / 1e6, peak_megabytes(), worst);
  }
  return 0;
}
