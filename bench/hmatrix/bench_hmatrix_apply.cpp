// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The product of a hierarchical matrix by 8 real columns (4 complex right-hand sides, as GMRES
// carries them) with the blocks stored in double and in single precision, on 1 and 2 threads,
// against a plain read of as many bytes as the blocks hold, timed in the same run. The matrix:
// 1/r and d/dx(1/r) (two components, the Rankine kernels' kind) between two point sheets of
// 128 x 48 points 0.01 apart, tolerance 1e-6, eta 2, leaves of 64.
//
// Sample run:
//   build/release/bench/bench_hmatrix_apply --benchmark_min_time=0.5
//
// Counters: bytes_per_second = stored block bytes over the product time; stream_ratio = the
// product time over the time to read the same bytes (sum of a float array on the same threads).

#include "../../tests/unit/hmatrix/sheet_kernel.hpp"
#include "../threads.hpp"
#include "seakeep/hmatrix/hmatrix.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using seakeep::hmatrix::Box;
using seakeep::hmatrix::ClusterTree;
using seakeep::hmatrix::HMatrix;
using seakeep::hmatrix::HMatrixOptions;
using Clock = std::chrono::steady_clock;

const HMatrix& matrix(bool single) {
  using seakeep::hmatrix::testing::point_sheet;
  static const std::vector<Box> targets = point_sheet(128, 48, 0.01, 1, 1.5), sources = point_sheet(128, 48, 0.0, 2, 1.5);
  static const seakeep::hmatrix::testing::InverseDistanceKernel kernel{&targets, &sources};
  auto build = [](bool s) {
    return HMatrix(ClusterTree(targets, 64), ClusterTree(sources, 64), 2, kernel,
                   HMatrixOptions{.tolerance = 1e-6, .eta = 2.0, .single_precision = s});
  };
  static const HMatrix wide = build(false), narrow = build(true);
  return single ? narrow : wide;
}

// Seconds to read `bytes` bytes (a float array summed, vectorised, on the current threads), best of 3.
double stream_seconds(std::size_t bytes) {
  static std::vector<float> data;
  data.assign(bytes / sizeof(float), 1.0f);
  double best = 1e30;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = Clock::now();
    double sum = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(data.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for simd reduction(+ : sum)
#endif
    for (std::ptrdiff_t i = 0; i < n; ++i) sum += data[static_cast<std::size_t>(i)];
    benchmark::DoNotOptimize(sum);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

void BM_Apply(benchmark::State& state) {
  const bool single = state.range(0) == 1;
  seakeep::bench::set_threads(static_cast<int>(state.range(1)));
  const HMatrix& h = matrix(single);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  MatrixXd x(h.n_cols(), 8);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  std::vector<MatrixXd> y;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    h.apply(x, y);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(y.data());
  }
  const double per_apply = seconds / static_cast<double>(state.iterations());
  const auto bytes = h.stats().bytes();
  state.counters["stored_mb"] = static_cast<double>(bytes) / 1e6;
  state.counters["bytes_per_second"] = static_cast<double>(bytes) / per_apply;
  state.counters["stream_ratio"] = per_apply / stream_seconds(bytes);
  state.SetLabel(single ? "single-precision blocks" : "double-precision blocks");
}

}  // namespace

BENCHMARK(BM_Apply)->ArgsProduct({{0, 1}, {1, 2}})->ArgNames({"single", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
