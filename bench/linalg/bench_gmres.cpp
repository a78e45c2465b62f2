// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Solve time of unpreconditioned GMRES, with a basis per column and as block GMRES (tolerance 1e-10, dense matrix-vector products) on a
// well-conditioned random complex N x N matrix, N = 256..1024, for 1 and 8 right-hand sides, on
// 1 and 2 OpenMP threads (Eigen's products and the per-column orthogonalisations), against the
// LAPACK LU factorisation (DenseLu<complex<double>>, OpenBLAS's own threads) of the same matrix
// timed in the same run. A compressed operator replaces the dense products in use; the ratio says how much
// room GMRES leaves before its iterations cost as much as factoring.
//
// Sample runs:
//   build/release/bench/bench_gmres --benchmark_min_time=0.01
//   build/release/bench/bench_gmres --benchmark_filter='Gmres/1024' --benchmark_format=json
//
// Counters: iterations = Krylov steps of the slowest column (block steps for BlockGmres); lu_s = one DenseLu factorisation
// (best of 2); lu_ratio = GMRES solve time over lu_s; lu_solve_ratio = GMRES time over lu_s plus
// the LU triangular solves for the same right-hand sides.

#include "../threads.hpp"
#include "seakeep/linalg/block_gmres.hpp"
#include "seakeep/linalg/gmres.hpp"
#include "seakeep/linalg/operators.hpp"

#include "seakeep/core/dense_lu.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <utility>

namespace {

using seakeep::linalg::MatrixXc;
using Complex = std::complex<double>;
using Clock = std::chrono::steady_clock;

// (2 + i) I + E, E complex Gaussian of entry variance 0.25 / N: eigenvalues in |z - 2 - i| <= 0.5
// (circular law), GMRES contracts ~0.22 per step independently of N (the test matrix of
// tests/unit/linalg/test_systems.hpp).
MatrixXc well_conditioned(Eigen::Index n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, std::sqrt(0.125 / static_cast<double>(n)));
  MatrixXc a(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = Complex(normal(rng), normal(rng));
  a.diagonal().array() += Complex(2.0, 1.0);
  return a;
}

MatrixXc right_hand_sides(Eigen::Index n, Eigen::Index r) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixXc b(n, r);
  for (Eigen::Index j = 0; j < r; ++j)
    for (Eigen::Index i = 0; i < n; ++i) b(i, j) = Complex(u(rng), u(rng));
  return b;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// {factorisation, solve of r columns} seconds of DenseLu for N (best of 2; cached per N, r).
std::pair<double, double> lu_seconds(Eigen::Index n, Eigen::Index r) {
  static std::map<std::pair<Eigen::Index, Eigen::Index>, std::pair<double, double>> cache;
  const auto key = std::make_pair(n, r);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const MatrixXc a = well_conditioned(n);
  const MatrixXc b = right_hand_sides(n, r);
  double factor = 1e300, solve = 1e300;
  for (int rep = 0; rep < 2; ++rep) {
    const auto t0 = Clock::now();
    const seakeep::DenseLu<Complex> lu(a);
    factor = std::min(factor, seconds_since(t0));
    const auto t1 = Clock::now();
    const MatrixXc x = lu.solve(b);
    benchmark::DoNotOptimize(x.data());
    solve = std::min(solve, seconds_since(t1));
  }
  return cache[key] = {factor, solve};
}

// Solve is linalg::gmres (a basis per column) or linalg::block_gmres (one space for all columns).
template <auto Solve>
void BM_Krylov(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const Eigen::Index r = state.range(1);
  seakeep::bench::set_threads(static_cast<int>(state.range(2)));
  const auto op = seakeep::linalg::dense_operator(well_conditioned(n));
  const MatrixXc b = right_hand_sides(n, r);
  seakeep::linalg::GmresOptions options;
  options.tolerance = 1e-10;
  double seconds = 0.0;
  seakeep::linalg::GmresReport report;
  for (auto _ : state) {
    MatrixXc x;
    const auto t0 = Clock::now();
    report = Solve(op, {}, b, x, options);
    seconds += seconds_since(t0);
    benchmark::DoNotOptimize(x.data());
  }
  if (!report.converged()) state.SkipWithError("GMRES did not converge");
  const double per_solve = seconds / static_cast<double>(state.iterations());
  const auto [factor, solve] = lu_seconds(n, r);
  state.counters["iterations"] = report.max_iterations();
  state.counters["residual"] = report.max_residual();
  state.counters["lu_s"] = factor;
  state.counters["lu_ratio"] = per_solve / factor;
  state.counters["lu_solve_ratio"] = per_solve / (factor + solve);
}

void BM_DenseLu(benchmark::State& state) {
  const MatrixXc a = well_conditioned(state.range(0));
  for (auto _ : state) {
    const seakeep::DenseLu<Complex> lu(a);
    benchmark::DoNotOptimize(&lu);
  }
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int r : {1, 8})
      for (int n : {256, 512, 1024}) b->Args({n, r, threads});
  b->ArgNames({"N", "rhs", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Krylov<seakeep::linalg::gmres>)->Name("Gmres")->Apply(sizes);
BENCHMARK(BM_Krylov<seakeep::linalg::block_gmres>)->Name("BlockGmres")->Apply(sizes);
BENCHMARK(BM_DenseLu)->Arg(256)->Arg(512)->Arg(1024)->ArgName("N")->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
