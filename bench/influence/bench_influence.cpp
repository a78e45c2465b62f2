// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Assembly time of the influence blocks K0+K1 and K0+K1+K2 (all panels' centroids as targets)
// for N = 256..4096 flat panels on a sphere, on 1 and 2 threads, against an Eigen PartialPivLU
// factorisation of an N x N real matrix timed in the same run.
//
// Sample runs:
//   build/release/bench/bench_influence --benchmark_min_time=0.01
//   build/release/bench/bench_influence --benchmark_filter='K0K1K2/1024' --benchmark_format=json
//
// Counters: pairs_per_s = N^2 target-panel pairs per second of assembly; lu_ratio = assembly time
// over the time of one PartialPivLU of a random N x N matrix on the same number of threads.

#include "../threads.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/mesh/panel_mesh.hpp"

#include <Eigen/LU>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace {

using seakeep::influence::Vec3;

// Latitude-longitude panelling of the unit sphere with n_theta x n_phi panels (trapezoids,
// triangles at the poles), normals outward.
seakeep::mesh::PanelMesh sphere(int n_theta, int n_phi) {
  const auto point = [&](int k, int l) {
    const double theta = std::numbers::pi * k / n_theta;
    const double phi = 2.0 * std::numbers::pi * l / n_phi;
    return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  seakeep::mesh::PanelMesh m("bench sphere", seakeep::mesh::Symmetry::none);
  for (int k = 0; k < n_theta; ++k)
    for (int l = 0; l < n_phi; ++l) {
      const std::array<Vec3, 4> c{point(k, l), point(k + 1, l), point(k + 1, l + 1), point(k, l + 1)};
      m.add_panel(seakeep::mesh::Panel(c));
    }
  return m;
}

// n_theta x n_phi for N = 256, 512, ..., 4096 panels.
std::pair<int, int> sphere_shape(int n) {
  switch (n) {
    case 256: return {16, 16};
    case 512: return {16, 32};
    case 1024: return {32, 32};
    case 2048: return {32, 64};
    default: return {64, n / 64};
  }
}

// Seconds for one PartialPivLU of a random N x N matrix on `threads` threads (best of 2; cached).
double lu_seconds(int n, int threads) {
  static std::map<std::pair<int, int>, double> cache;
  const auto key = std::make_pair(n, threads);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  seakeep::bench::set_threads(threads);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n) + n * Eigen::MatrixXd::Identity(n, n);
  double best = 1e300;
  for (int rep = 0; rep < 2; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    benchmark::DoNotOptimize(lu.matrixLU().data());
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  return cache[key] = best;
}

void assemble(benchmark::State& state, bool gradient) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto [nt, np] = sphere_shape(n);
  const seakeep::mesh::PanelMesh m = sphere(nt, np);
  const std::vector<Vec3> x = seakeep::influence::panel_centroids(m);
  seakeep::influence::AssemblyOptions opt;
  opt.blocks = {true, true, gradient, false};
  seakeep::bench::set_threads(threads);
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    seakeep::influence::InfluenceBlocks k = seakeep::influence::assemble_influence_blocks(x, m, opt);
    benchmark::DoNotOptimize(k.k0.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double pairs = static_cast<double>(m.n_panels()) * static_cast<double>(x.size());
  state.counters["panels"] = static_cast<double>(m.n_panels());
  state.counters["pairs_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  const double per_iteration = seconds / static_cast<double>(state.iterations());
  state.counters["lu_s"] = lu_seconds(static_cast<int>(m.n_panels()), threads);
  state.counters["lu_ratio"] = per_iteration / state.counters["lu_s"];
}

void BM_K0K1(benchmark::State& state) { assemble(state, false); }
void BM_K0K1K2(benchmark::State& state) { assemble(state, true); }

void BM_PartialPivLU(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  seakeep::bench::set_threads(static_cast<int>(state.range(1)));
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n) + n * Eigen::MatrixXd::Identity(n, n);
  for (auto _ : state) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    benchmark::DoNotOptimize(lu.matrixLU().data());
  }
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int n : {256, 512, 1024, 2048, 4096}) b->Args({n, threads});
  b->ArgNames({"N", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_K0K1)->Apply(sizes);
BENCHMARK(BM_K0K1K2)->Apply(sizes);
BENCHMARK(BM_PartialPivLU)->Apply(sizes);

BENCHMARK_MAIN();
