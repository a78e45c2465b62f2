// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// io/sweep.hpp: the records of checkpoints and process messages give every double back bit for
// bit, and the assignment of work units to processes is deterministic and balanced.

#include "seakeep/io/sweep.hpp"

#include "seakeep/core/error.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

namespace seakeep::io {
namespace {

TEST(SweepRecord, DoublesComeBackBitForBit) {
  const std::vector<double> values{0.0, -0.0, 1.0, std::numbers::pi, -1.0 / 3.0, 1e-310 /* subnormal */,
                                   std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                                   std::nextafter(1.0, 2.0), 6.02214076e23};
  RecordWriter w;
  for (const double x : values) w.add(x);
  w.add(std::size_t{42}).add_text("two words and a\nnewline ");
  RecordReader r(w.str());
  for (const double x : values) EXPECT_EQ(std::bit_cast<std::uint64_t>(r.number()), std::bit_cast<std::uint64_t>(x)) << x;
  EXPECT_EQ(r.count(), 42u);
  EXPECT_EQ(r.text(), "two words and a\nnewline ");
  EXPECT_TRUE(r.at_end());
}

TEST(SweepRecord, MalformedInputThrows) {
  RecordReader cut("0x1p+0");  // no separator: cut short
  EXPECT_THROW((void)cut.number(), Error);
  RecordReader text("10 abc ");
  EXPECT_THROW((void)text.text(), Error);
  RecordReader word("abc ");
  EXPECT_THROW((void)word.number(), Error);
}

TEST(SweepAssignment, DeterministicAndBalanced) {
  std::vector<double> costs;
  for (int i = 0; i < 20; ++i) costs.push_back(1.0 + 0.37 * ((i * 7) % 11));
  const auto a = assign_units(costs, 2);
  EXPECT_EQ(a, assign_units(costs, 2));
  std::vector<double> load(2, 0.0);
  for (std::size_t i = 0; i < costs.size(); ++i) load[static_cast<std::size_t>(a[i])] += costs[i];
  const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
  // Greedy in decreasing cost: the loads differ by at most the largest single cost.
  EXPECT_LE(std::abs(load[0] - load[1]), *std::max_element(costs.begin(), costs.end()));
  EXPECT_NEAR(load[0] + load[1], total, 1e-12);
  for (const int o : assign_units(costs, 1)) EXPECT_EQ(o, 0);
  EXPECT_THROW((void)assign_units(costs, 0), Error);
  // More processes than units: each unit on its own process.
  const auto spread = assign_units({3.0, 2.0, 1.0}, 5);
  EXPECT_EQ(spread, (std::vector<int>{0, 1, 2}));
}

TEST(SweepFingerprint, Fnv1aKnownValues) {
  EXPECT_EQ(hex16(fnv1a("")), "cbf29ce484222325");
  EXPECT_EQ(hex16(fnv1a("a")), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace seakeep::io
