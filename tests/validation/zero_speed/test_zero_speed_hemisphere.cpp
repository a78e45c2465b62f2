// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Exact identities of the zero-speed problem on the floating hemisphere (a = 1 m) at Ka = 1 with
/// the beach radiation condition (issue 8; SOURCE.md): Haskind-Newman in surge, sway and heave,
/// and the heave and surge damping from the radiated energy flux. Hull 24 x 8 panels, panel
/// averages, beach_grid_options at its defaults (20 free-surface panels per diameter at the hull).

#include "zero_speed_identities.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

namespace seakeep::frequency::zero_speed {
namespace {

const Environment env;
constexpr std::array<double, 2> headings{180 * deg, 135 * deg};

const Evaluation& evaluation() {
  static const Case c = make_case(Body::hemisphere, {24, 8}, hemisphere_omega(1.0, env.g));
  static const Evaluation e = evaluate(c, headings);
  return e;
}

void check_haskind() {
  const Evaluation& e = evaluation();
  for (const auto& h : e.haskind) EXPECT_LT((h.fk_ours - h.fk_solver).norm(), 1e-10 * h.fk_solver.norm());
  // The sphere's normals pass through its centre O: x x n = 0, so roll, pitch and yaw carry no
  // force (what the panels give is discretization noise, 1e-3 of |X1| a) and are not checked.
  constexpr std::array<int, 2> head{0, 2};
  constexpr std::array<int, 3> oblique{0, 1, 2};
  for (const auto& h : e.haskind) {
    const bool is_head = std::abs(h.beta - pi) < 1e-12;
    const std::span<const int> modes = is_head ? std::span<const int>(head) : std::span<const int>(oblique);
    const auto err = print_haskind("hemisphere Ka 1", h, modes);
    // 2 % (the issue's): exact for the continuous problem; measured 0.2-0.4 %.
    for (const int k : modes)
      EXPECT_LT(err[static_cast<std::size_t>(k)], 0.02) << mode_names[k] << " beta " << h.beta / deg;
  }
}

void check_energy() {
  const Evaluation& e = evaluation();
  ASSERT_TRUE(e.box.undamped) << "the control box reaches into the beach";
  for (const int j : {2, 0}) {
    const double b = e.result.radiation.damping(j, j), f = e.flux_damping[static_cast<std::size_t>(j)];
    std::printf("energy hemisphere Ka 1 %-5s: b from the hull %.5g, from the flux %.5g, error %.2f %% "
                "(box x %.3f..%.3f m, |y| < %.3f m)\n",
                mode_names[j], b, f, 100 * (f / b - 1), e.box.x_aft, e.box.x_fore, e.box.y_side);
    // 3 % (the issue's): the waves lose energy crossing the discretized free surface between the
    // hull and the box (measured -1.4 % heave, -2.1 % surge; -5.0 / -5.9 % with outer panels
    // growing by 1.25 instead of 1.1).
    EXPECT_LT(std::abs(f / b - 1), 0.03) << mode_names[j];
  }
}

// One test: CTest runs every test in its own process, and the case is most of the cost.
TEST(ZeroSpeedIdentities, FloatingHemisphereKa1) {
  {
    SCOPED_TRACE("Haskind-Newman");
    check_haskind();
  }
  {
    SCOPED_TRACE("energy flux");
    check_energy();
  }
}

}  // namespace
}  // namespace seakeep::frequency::zero_speed
