// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The cost of the time-domain solver (issue 7): Journée III (L = 3 m, hull 50 x 10 half panels)
// at Fr 0.3, free surface 0.8 L ahead, 1.6 L behind, 1.4 L aside, over densities giving
// N = 1000 ... 8100 unknowns. Per density: the RK4 step of one problem (the wave resistance),
// of two (forced heave and pitch, as bench/timedomain/forced_motion_convergence runs them) and of
// eight advancing together (forced motions at several frequencies and modes),
// and the LAPACK LU (dgetrf) of a real N x N matrix measured in the same run, the reference of
// "1000 steps in less than 20 factorization times".
//
// Run: build/release/bench/bench_time_step --benchmark_format=json > time_step.json
// Counters: unknowns (N), free_surface (n_fs), step_s (seconds per step), lu_s (dgetrf of N),
// thousand_steps_per_lu (1000 step_s / lu_s).

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace {

using namespace seakeep;

struct Case {
  mesh::PanelMesh hull;
  freesurface::FreeSurfaceGrid grid;
  std::unique_ptr<timedomain::TimeDomainSolver> solver;
  double speed = 0.0;
};

// One solver per density, built once for both benchmarks.
Case& case_at(int panels_per_length) {
  static std::map<int, std::unique_ptr<Case>> cases;
  auto& c = cases[panels_per_length];
  if (!c) {
    mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                        {.panels_length = 50, .panels_girth = 10});
    const auto wl = freesurface::waterline_of(hull);
    freesurface::FreeSurfaceGrid grid(wl, {.upstream = 0.8, .downstream = 1.6, .side = 1.4,
                                           .panels_per_length = static_cast<double>(panels_per_length),
                                           .collocation_shift = 0.0});
    c = std::make_unique<Case>(Case{std::move(hull), std::move(grid), nullptr, 0.3 * std::sqrt(9.81 * 3.0)});
    c->solver = std::make_unique<timedomain::TimeDomainSolver>(c->hull, c->grid, influence::YReflection::even);
  }
  return *c;
}

double lu_seconds(Eigen::Index n) {
  // Diagonally dominant, like the hull rows (+1/2 on the diagonal): no pivoting trouble.
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n) + static_cast<double>(n) * Eigen::MatrixXd::Identity(n, n);
  const auto t0 = std::chrono::steady_clock::now();
  const DenseLu<double> lu(a);
  benchmark::DoNotOptimize(lu);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_steps(benchmark::State& state, int n_problems) {
  Case& c = case_at(static_cast<int>(state.range(0)));
  std::vector<timedomain::Problem> problems;
  for (int p = 0; p < n_problems; ++p)
    problems.push_back(timedomain::forced_motion(c.speed, p % 2 == 0 ? 2 : 4, timedomain::HarmonicMotion{0.01, 5.0 + p, 1.0}));
  problems[0].steady_disturbance = true;
  const int steps = 20;
  double stepping = 0.0;
  for (auto _ : state) {
    const auto h = c.solver->run(problems, {.time_step = 0.02, .duration = steps * 0.02});
    stepping += h.seconds_stepping;
  }
  const auto n = static_cast<Eigen::Index>(c.solver->n_unknowns());
  const double step = stepping / static_cast<double>(state.iterations()) / steps;
  const double lu = lu_seconds(n);
  state.counters["unknowns"] = static_cast<double>(n);
  state.counters["free_surface"] = static_cast<double>(c.solver->n_free_surface());
  state.counters["problems"] = n_problems;
  state.counters["step_s"] = step;
  state.counters["lu_s"] = lu;
  state.counters["thousand_steps_per_lu"] = 1000.0 * step / lu;
}

void BM_TimeStep(benchmark::State& state) { run_steps(state, 1); }
void BM_TimeStepTwoProblems(benchmark::State& state) { run_steps(state, 2); }
void BM_TimeStepEightProblems(benchmark::State& state) { run_steps(state, 8); }

BENCHMARK(BM_TimeStep)->Arg(10)->Arg(15)->Arg(20)->Arg(25)->Arg(30)->Arg(40)->Iterations(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TimeStepTwoProblems)->Arg(20)->Arg(30)->Arg(40)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TimeStepEightProblems)->Arg(10)->Arg(20)->Arg(30)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
