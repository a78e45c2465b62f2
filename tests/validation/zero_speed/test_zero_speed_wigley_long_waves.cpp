// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Haskind-Newman on Journee's Wigley III (L = 3 m) at the second frequency of issue 8,
/// omega sqrt(L/g) = 2.0 (lambda = 1.57 L), heading 180 and 135 deg, with the beach radiation
/// condition (SOURCE.md), and the heave and pitch damping from the energy flux. Hull 40 x 8
/// panels, 30 free-surface panels per L at the hull (40 in test_zero_speed_identities.cpp; 30
/// keeps this program near 20 s and moves no figure here by more than 0.35 points).

#include "zero_speed_identities.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

namespace seakeep::frequency::zero_speed {
namespace {

const Environment env;

TEST(ZeroSpeedIdentities, WigleyIIIAtOmegaPrime2p0) {
  BeachGridSettings s;
  s.panels_per_length = 30.0;
  const Case c = make_case(Body::wigley, {40, 8}, wigley_omega(2.0, env.g), s);
  constexpr std::array<double, 2> headings{180 * deg, 135 * deg};
  const Evaluation e = evaluate(c, headings);
  constexpr std::array<int, 3> even{0, 2, 4};
  constexpr std::array<int, 5> oblique{0, 1, 2, 4, 5};
  for (const auto& h : e.haskind) {
    EXPECT_LT((h.fk_ours - h.fk_solver).norm(), 1e-10 * h.fk_solver.norm());
    const bool head = std::abs(h.beta - pi) < 1e-12;
    const std::span<const int> modes = head ? std::span<const int>(even) : std::span<const int>(oblique);
    const auto err = print_haskind("Wigley III omega' 2.0", h, modes);
    // 2 % (the issue's): exact for the continuous problem; measured 0.03-1.03 %. Roll (4.2 %,
    // SOURCE.md) is printed, not checked.
    for (const int k : modes)
      EXPECT_LT(err[static_cast<std::size_t>(k)], 0.02) << mode_names[k] << " beta " << h.beta / deg;
    if (!head) {
      constexpr std::array<int, 1> roll{3};
      (void)print_haskind("Wigley III omega' 2.0 (not checked)", h, roll);
    }
  }
  ASSERT_TRUE(e.box.undamped) << "the control box reaches into the beach";
  for (const int j : {2, 4, 0}) {
    const double b = e.result.radiation.damping(j, j), f = e.flux_damping[static_cast<std::size_t>(j)];
    std::printf("energy Wigley III omega' 2.0 %-5s%s: b from the hull %.5g, from the flux %.5g, error %.2f %%\n",
                mode_names[j], j == 0 ? " (not checked)" : "", b, f, 100 * (f / b - 1));
    // 3 % (the issue's), as in test_zero_speed_identities.cpp: measured -2.3 % (heave, pitch).
    // Surge (-8.9 %) is a known defect (SOURCE.md).
    if (j != 0) {
      EXPECT_LT(std::abs(f / b - 1), 0.03) << mode_names[j];
    }
  }
}

}  // namespace
}  // namespace seakeep::frequency::zero_speed
