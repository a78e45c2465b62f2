// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The hierarchical matrix against the dense matrix of the same kernel: 1/r between two point
/// clouds (smooth away from the diagonal, the case of the Rankine panels) and its x-derivative,
/// as two components; a kernel that vanishes identically; deterministic products.

#include "seakeep/core/error.hpp"
#include "seakeep/hmatrix/hmatrix.hpp"
#include "sheet_kernel.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace seakeep::hmatrix {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

std::vector<Box> sheet(int nx, int ny, double dz, unsigned seed) { return testing::point_sheet(nx, ny, dz, seed); }

// The targets sit 0.01 or 0.02 above the sources, so the kernel is large but finite on the diagonal.
using Kernel = testing::InverseDistanceKernel;

MatrixXd dense(const Kernel& k, int component) {
  const auto m = static_cast<Index>(k.targets->size()), n = static_cast<Index>(k.sources->size());
  std::vector<Index> rows(static_cast<std::size_t>(m)), cols(static_cast<std::size_t>(n));
  for (Index i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = i;
  for (Index j = 0; j < n; ++j) cols[static_cast<std::size_t>(j)] = j;
  std::vector<MatrixXd> out(2, MatrixXd(m, n));
  k(rows, cols, out);
  return out[static_cast<std::size_t>(component)];
}

TEST(HMatrix, MatchesTheDenseKernelToTheTolerance) {
  const auto targets = sheet(64, 16, 0.01, 1);
  const auto sources = sheet(64, 16, 0.0, 2);
  const Kernel kernel{&targets, &sources};
  const ClusterTree rows(targets, 32), cols(sources, 32);
  for (const double tolerance : {1e-4, 1e-7}) {
    const HMatrix h(rows, cols, 2, kernel, {.tolerance = tolerance, .eta = 2.0, .min_low_rank_size = 16});
    for (int c = 0; c < 2; ++c) {
      const MatrixXd exact = dense(kernel, c);
      const double error = (h.to_dense(c) - exact).norm() / exact.norm();
      // Each block is within `tolerance` (Frobenius), so the whole matrix is; ACA's norm
      // estimate allows a small excess, hence the factor 3.
      EXPECT_LT(error, 3.0 * tolerance) << "component " << c << ", tolerance " << tolerance;
    }
    // 1024 x 1024 points: the far field must be compressed. Measured 0.33 (1e-4) and 0.51 (1e-7) of
    // the dense storage; a far field stored dense would give 1.
    std::printf("tolerance %.0e: %.2f of the dense storage, mean rank %.1f\n", tolerance, h.stats().compression,
                h.stats().mean_rank);
    EXPECT_LT(h.stats().compression, tolerance > 1e-5 ? 0.4 : 0.6) << "tolerance " << tolerance;
    EXPECT_GT(h.stats().low_rank_blocks, 0u);
  }
}

TEST(HMatrix, ApplyEqualsTheStoredMatrixAndIsRepeatable) {
  const auto targets = sheet(60, 15, 0.02, 3);
  const auto sources = sheet(50, 15, 0.0, 4);
  const Kernel kernel{&targets, &sources};
  const HMatrix h(ClusterTree(targets, 24), ClusterTree(sources, 24), 2, kernel, {.tolerance = 1e-7});
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  MatrixXd x(h.n_cols(), 3);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  std::vector<MatrixXd> y, again;
  h.apply(x, y);
  h.apply(x, again);
  for (int c = 0; c < 2; ++c) {
    const MatrixXd expected = h.to_dense(c) * x;
    EXPECT_LT((y[static_cast<std::size_t>(c)] - expected).norm(), 1e-12 * expected.norm());
    // Fixed summation order: bit for bit the same.
    EXPECT_EQ((y[static_cast<std::size_t>(c)] - again[static_cast<std::size_t>(c)]).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(HMatrix, SinglePrecisionStorageHalvesTheBytesWithinTheTolerance) {
  // Float storage rounds each stored entry by 2^-24 relative: at tolerance 1e-4 the error against
  // the exact kernel must stay within the double-precision bound, the blocks and ranks be the same,
  // the bytes half, and the products (in double) equal the stored matrix's.
  const auto targets = sheet(64, 16, 0.01, 1);
  const auto sources = sheet(64, 16, 0.0, 2);
  const Kernel kernel{&targets, &sources};
  const ClusterTree rows(targets, 32), cols(sources, 32);
  const HMatrixOptions options{.tolerance = 1e-4, .eta = 2.0, .min_low_rank_size = 16};
  HMatrixOptions single_options = options;
  single_options.single_precision = true;
  const HMatrix wide(rows, cols, 2, kernel, options), single(rows, cols, 2, kernel, single_options);
  EXPECT_EQ(single.stats().entry_bytes, 4u);
  EXPECT_EQ(single.stats().dense_entries, wide.stats().dense_entries);
  EXPECT_EQ(single.stats().low_rank_entries, wide.stats().low_rank_entries);
  EXPECT_EQ(2 * single.stats().bytes(), wide.stats().bytes());
  std::mt19937 rng(6);
  std::normal_distribution<double> normal;
  MatrixXd x(single.n_cols(), 3);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  std::vector<MatrixXd> y;
  single.apply(x, y);
  for (int c = 0; c < 2; ++c) {
    const MatrixXd exact = dense(kernel, c), stored = single.to_dense(c);
    EXPECT_LT((stored - exact).norm() / exact.norm(), 3.0 * options.tolerance) << "component " << c;
    // The rounding alone: within a few 2^-24 of the double-precision blocks.
    EXPECT_LT((stored - wide.to_dense(c)).norm() / exact.norm(), 3e-7) << "component " << c;
    const MatrixXd expected = stored * x;
    EXPECT_LT((y[static_cast<std::size_t>(c)] - expected).norm(), 1e-12 * expected.norm()) << "component " << c;
  }
  // The dense blocks handed to preconditioners are the stored (rounded) entries.
  std::size_t seen = 0;
  single.for_each_dense_block([&](std::span<const Index> r, std::span<const Index> k, std::span<const MatrixXd> blocks) {
    ASSERT_EQ(blocks.size(), 2u);
    EXPECT_EQ(blocks[0].rows(), static_cast<Index>(r.size()));
    EXPECT_EQ(blocks[0].cols(), static_cast<Index>(k.size()));
    EXPECT_EQ(static_cast<double>(static_cast<float>(blocks[1](0, 0))), blocks[1](0, 0));
    ++seen;
  });
  EXPECT_EQ(seen, single.stats().dense_blocks);
}

TEST(HMatrix, AggregatedProductEqualsTheStoredMatrixTimesTheAggregation) {
  // Columns grouped in strips of the sheet (aggregates straddle the column clusters), and one
  // aggregate of a single column: K P from the blocks equals the stored matrix times P.
  const auto targets = sheet(60, 15, 0.02, 8);
  const auto sources = sheet(50, 15, 0.0, 9);
  const Kernel kernel{&targets, &sources};
  const HMatrix h(ClusterTree(targets, 24), ClusterTree(sources, 24), 2, kernel,
                  {.tolerance = 1e-6, .single_precision = true});
  std::vector<Index> aggregate(sources.size());
  Index n_aggregates = 1;  // aggregate 0: column 0 alone
  for (std::size_t j = 1; j < sources.size(); ++j) {
    aggregate[j] = 1 + static_cast<Index>(std::floor(sources[j].lo.x() / 0.3));
    n_aggregates = std::max(n_aggregates, aggregate[j] + 1);
  }
  MatrixXd p = MatrixXd::Zero(h.n_cols(), n_aggregates);
  for (std::size_t j = 0; j < sources.size(); ++j) p(static_cast<Index>(j), aggregate[j]) = 1.0;
  std::vector<MatrixXd> kp;
  const std::array<int, 2> components{1, 0};
  h.multiply_aggregated(aggregate, n_aggregates, components, kp);
  ASSERT_EQ(kp.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const MatrixXd expected = h.to_dense(components[k]) * p;
    EXPECT_LT((kp[k] - expected).norm(), 1e-12 * expected.norm()) << "component " << components[k];
  }
  std::vector<Index> short_map(aggregate.begin(), aggregate.end() - 1);
  EXPECT_THROW(h.multiply_aggregated(short_map, n_aggregates, components, kp), InputError);
  aggregate[3] = n_aggregates;
  EXPECT_THROW(h.multiply_aggregated(aggregate, n_aggregates, components, kp), InputError);
}

TEST(HMatrix, AKernelThatVanishesGivesRankZeroBlocks) {
  const auto targets = sheet(40, 10, 0.0, 6);
  const auto sources = sheet(40, 10, 0.0, 7);
  // Component 1 is zero off the near field, as phi_z of panels on z = 0 at points on z = 0, with
  // round-off noise 1e-18 that ACA must not chase.
  const auto kernel = [&](std::span<const Index> rows, std::span<const Index> cols, std::span<MatrixXd> out) {
    for (std::size_t a = 0; a < rows.size(); ++a)
      for (std::size_t b = 0; b < cols.size(); ++b) {
        const double r = (targets[static_cast<std::size_t>(rows[a])].lo - sources[static_cast<std::size_t>(cols[b])].lo).norm();
        out[0](static_cast<Index>(a), static_cast<Index>(b)) = 1.0 / (r + 0.01);
        out[1](static_cast<Index>(a), static_cast<Index>(b)) = r < 0.02 ? 0.5 : 1e-18 * std::sin(1e3 * r);
      }
  };
  const HMatrix h(ClusterTree(targets, 16), ClusterTree(sources, 16), 2, kernel, {.tolerance = 1e-6});
  EXPECT_GT(h.stats().low_rank_blocks, 0u);
  // Where component 1 is only noise, the stored matrix holds the noise (dense leaves) or exact
  // zeros (rank-0 blocks), never an ACA approximation of it, which would be of the size of the
  // pivots it chased; and most of it is zero blocks.
  const MatrixXd z = h.to_dense(1);
  std::size_t zeros = 0, noise = 0;
  for (Index i = 0; i < z.rows(); ++i)
    for (Index j = 0; j < z.cols(); ++j) {
      const double r = (targets[static_cast<std::size_t>(i)].lo - sources[static_cast<std::size_t>(j)].lo).norm();
      if (r < 0.02) continue;
      ++noise;
      EXPECT_LE(std::abs(z(i, j)), 1e-18) << i << ", " << j;
      if (z(i, j) == 0.0) ++zeros;
    }
  EXPECT_GT(zeros, noise / 2);
}

TEST(HMatrix, RejectsBadInput) {
  const auto points = sheet(4, 4, 0.0, 8);
  const auto none = [](std::span<const Index>, std::span<const Index>, std::span<MatrixXd>) {};
  const ClusterTree t(points, 4);
  EXPECT_THROW(HMatrix(t, t, 0, none), InputError);
  EXPECT_THROW(HMatrix(t, t, 1, none, {.tolerance = 0.0}), InputError);
  EXPECT_THROW(ClusterTree(std::span<const Box>{}, 4), InputError);
  std::vector<Box> bad = points;
  bad[3].lo.x() = std::nan("");
  try {
    ClusterTree tree(bad, 4);
    FAIL() << "a NaN box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("item 3"), std::string::npos) << e.what();
  }
}

TEST(ClusterTree, LeavesPartitionTheItemsAndRespectTheLeafSize) {
  const auto points = sheet(37, 11, 0.0, 9);
  const ClusterTree t(points, 10);
  std::vector<int> seen(points.size(), 0);
  for (const auto& node : t.nodes()) {
    if (!node.is_leaf()) {
      const auto& a = t.nodes()[static_cast<std::size_t>(node.first_child)];
      const auto& b = t.nodes()[static_cast<std::size_t>(node.first_child + 1)];
      EXPECT_EQ(a.begin, node.begin);
      EXPECT_EQ(a.end, b.begin);
      EXPECT_EQ(b.end, node.end);
      continue;
    }
    EXPECT_LE(node.size(), 10u);
    EXPECT_GE(node.size(), 5u);  // median splits: balanced
    for (std::size_t p = node.begin; p < node.end; ++p) {
      const auto item = static_cast<std::size_t>(t.order()[p]);
      ++seen[item];
      EXPECT_LE((node.box.lo - points[item].lo).maxCoeff(), 0.0);
      EXPECT_GE((node.box.hi - points[item].hi).minCoeff(), 0.0);
    }
  }
  for (const int s : seen) EXPECT_EQ(s, 1);
}

}  // namespace
}  // namespace seakeep::hmatrix
