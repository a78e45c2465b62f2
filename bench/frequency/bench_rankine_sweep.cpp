// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The cost of the frequency-domain Rankine solver (issue 4): the thesis's sensitivity case
// (Journée III, L = 3 m, Fr 0.3, double body, hull 50 x 10 panels on the half hull, free surface
// 0.4 L ahead, 0.8 L behind, 1.0 L aside) swept over 20 head-sea encounter frequencies
// omega sqrt(L/g) = 2.0 ... 6.75, against the LAPACK LU factorization (zgetrf) of matrices of
// the same size measured in the same run: N = the unknowns of one parity (what the solver
// factors, twice per frequency) and 2N (the whole-domain matrix without the symmetry).
// Influence build and per-frequency assembly over densities give the scaling exponents.
//
// Run and report (the ratios and exponents of docs/validation.md):
//   build/release/bench/bench_rankine_sweep --benchmark_format=json > rankine.json
//   python3 bench/frequency/rankine_sweep_report.py rankine.json
//
// Counters: unknowns (N per parity), build_s, assembly_s, factorization_s, solves_s, forces_s.

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/core/dense_lu.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <vector>

namespace {

using namespace seakeep;

const Environment env;

struct SensitivityCase {
  mesh::PanelMesh hull;
  freesurface::FreeSurfaceGrid grid;
  frequency::BaseFlowSamples samples;
  results::WaveGrid waves;
};

SensitivityCase make_case(double panels_per_length) {
  mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                      {.panels_length = 50, .panels_girth = 10});
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  freesurface::FreeSurfaceGrid grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.0, .panels_per_length = panels_per_length});
  const double speed = 0.3 * std::sqrt(env.g * length);
  const baseflow::DoubleBodyFlow db(hull, 1.0);
  auto samples = frequency::double_body_samples(db, grid, speed, baseflow::MTermMethod::surface_fit);
  std::vector<double> omega_wave;
  for (int k = 0; k < 20; ++k) {
    const double omega = (2.0 + 0.25 * k) * std::sqrt(env.g / length);
    omega_wave.push_back(std::sqrt(env.g * frequency::incident_wave_at_encounter(omega, speed, std::numbers::pi, env.g).wave_number));
  }
  auto waves = results::make_wave_grid(speed, {std::numbers::pi}, omega_wave, env.g);
  return {std::move(hull), std::move(grid), std::move(samples), std::move(waves)};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The whole sweep: influence build, then 20 frequencies (radiation + one diffraction each).
void BM_RankineSweep20(benchmark::State& state) {
  const SensitivityCase c = make_case(static_cast<double>(state.range(0)));
  double build = 0.0;
  frequency::PhaseTimings phases;
  std::size_t unknowns = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const frequency::RankineSolver solver(c.hull, c.grid, c.samples, env);
    build += seconds_since(t0);
    auto r = frequency::wave_results(solver, c.waves);
    benchmark::DoNotOptimize(r);
    phases.assembly += r.timings.assembly;
    phases.factorization += r.timings.factorization;
    phases.solves += r.timings.solves;
    phases.forces += r.timings.forces;
    unknowns = solver.n_unknowns();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["unknowns"] = static_cast<double>(unknowns);
  state.counters["build_s"] = build / n;
  state.counters["assembly_s"] = phases.assembly / n;
  state.counters["factorization_s"] = phases.factorization / n;
  state.counters["solves_s"] = phases.solves / n;
  state.counters["forces_s"] = phases.forces / n;
}
BENCHMARK(BM_RankineSweep20)->Arg(15)->Arg(20)->Arg(30)->Arg(40)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// zgetrf of an N x N complex matrix; range(0) = panels per length of the case (N as its
// solver), range(1) = 1 for N, 2 for the whole-domain size 2N.
void BM_ComplexLu(benchmark::State& state) {
  const SensitivityCase c = make_case(static_cast<double>(state.range(0)));
  const auto n = static_cast<Eigen::Index>((c.hull.n_panels() + c.grid.n_panels()) * static_cast<std::size_t>(state.range(1)));
  // Diagonally dominant, like the hull rows (+1/2 on the diagonal), so no pivot trouble.
  const Eigen::MatrixXcd a = Eigen::MatrixXcd::Random(n, n) + static_cast<double>(n) * Eigen::MatrixXcd::Identity(n, n);
  for (auto _ : state) {
    const DenseLu<std::complex<double>> lu(a);
    benchmark::DoNotOptimize(lu);
  }
  state.counters["unknowns"] = static_cast<double>(n);
}
BENCHMARK(BM_ComplexLu)->Args({40, 1})->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_ComplexLu)->Args({40, 2})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
