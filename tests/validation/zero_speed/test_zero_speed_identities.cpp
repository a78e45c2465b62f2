// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Exact identities of the zero-speed problem on Journee's Wigley III (L = 3 m) with the beach
/// radiation condition (issue 8; SOURCE.md): Haskind-Newman, A = A^T and B = B^T, and the damping
/// from the radiated energy flux. One frequency, omega sqrt(L/g) = 2.5 (lambda = L), 40 x 8 hull
/// panels, 40 free-surface panels per L at the hull (beach_grid_options otherwise at its
/// defaults); the symmetry study adds a coarse grid of 20 per L, and the surge flux and roll Haskind
/// test a fine one (80 x 16 hull panels, 160 per L). The second frequency and the
/// hemisphere have their own programs (test_zero_speed_wigley_long_waves.cpp,
/// test_zero_speed_hemisphere.cpp).

#include "zero_speed_identities.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

namespace seakeep::frequency::zero_speed {
namespace {

const Environment env;
constexpr std::array<double, 2> headings{180 * deg, 135 * deg};

BeachGridSettings grid_settings(double panels_per_length) {
  BeachGridSettings s;
  s.panels_per_length = panels_per_length;
  return s;
}

// The free-surface spacing at the hull controls every defect below: doubling the hull panels
// (80 x 16) changes none of them by more than 0.2 points at 40 per L (it does at 120-160 per L,
// the last test), 20 -> 40 panels per L halves them
// (bench/frequency/zero_speed_identities_convergence; SOURCE.md has the table).
const Case& fine_case() {
  static const Case c = make_case(Body::wigley, {40, 8}, wigley_omega(2.5, env.g), grid_settings(40.0));
  return c;
}
const Evaluation& fine() {
  static const Evaluation e = evaluate(fine_case(), headings);
  return e;
}

void check_haskind() {
  const Evaluation& e = fine();
  // Our phi0 gives the solver's Froude-Krylov force to round-off: the convention check of phi0.
  for (const auto& h : e.haskind) EXPECT_LT((h.fk_ours - h.fk_solver).norm(), 1e-10 * h.fk_solver.norm());
  // Head seas: surge, heave, pitch (the others vanish). 135 deg: sway and yaw as well. Roll is
  // left to the disabled test below.
  constexpr std::array<int, 3> even{0, 2, 4};
  constexpr std::array<int, 5> oblique{0, 1, 2, 4, 5};
  for (const auto& h : e.haskind) {
    const bool head = std::abs(h.beta - pi) < 1e-12;
    const std::span<const int> modes = head ? std::span<const int>(even) : std::span<const int>(oblique);
    const auto err = print_haskind("Wigley III omega' 2.5", h, modes);
    // 2 % (the issue's): exact for the continuous problem; measured 0.3-1.9 % here, 0.5-3.1 % at
    // 20 per L (first order in the spacing at the hull). The reversed sign misses by 50-150 %.
    for (const int k : modes)
      EXPECT_LT(err[static_cast<std::size_t>(k)], 0.02) << mode_names[k] << " beta " << h.beta / deg;
  }
}

void check_symmetry() {
  const double omega = wigley_omega(2.5, env.g);
  const Case coarse_case = make_case(Body::wigley, {40, 8}, omega, grid_settings(20.0));
  const auto coarse = coarse_case.solver.radiation(omega);
  const auto& fine_r = fine().result.radiation;
  // Fore-aft symmetric hull: heave-pitch, sway-yaw and roll-yaw couple not at all (both sides
  // vanish to round-off), so surge-pitch and sway-roll are the couplings that test anything.
  for (const auto& [k, j] : std::array<std::pair<int, int>, 3>{{{2, 4}, {1, 5}, {3, 5}}}) {
    const double scale = std::sqrt(std::abs(fine_r.added_mass(k, k) * fine_r.added_mass(j, j)));
    EXPECT_LT(std::abs(fine_r.added_mass(k, j)) + std::abs(fine_r.added_mass(j, k)), 1e-9 * scale);
  }
  for (const auto& [k, j] : std::array<std::pair<int, int>, 2>{{{0, 4}, {1, 3}}}) {
    const double ca = asymmetry(coarse.added_mass, k, j), fa = asymmetry(fine_r.added_mass, k, j);
    const double cb = asymmetry(coarse.damping, k, j), fb = asymmetry(fine_r.damping, k, j);
    std::printf("symmetry Wigley III omega' 2.5 %s-%s: A %.2f %% -> %.2f %%, B %.2f %% -> %.2f %% "
                "(20 -> 40 panels per L); "
                "A %.4g / %.4g, B %.4g / %.4g\n",
                mode_names[k], mode_names[j], 100 * ca, 100 * fa, 100 * cb, 100 * fb, fine_r.added_mass(k, j),
                fine_r.added_mass(j, k), fine_r.damping(k, j), fine_r.damping(j, k));
    // Green's identity makes the continuous A and B symmetric; the discrete defect is the
    // discretization error, first order in the spacing at the hull (measured ratios 0.56-0.72
    // for halving it). It must shrink (ratio < 0.8), and on the fine grid stay below the
    // first-order estimate from the coarse one with a margin: 4 % for A, 7 % for B (measured
    // 3.1 / 2.8 % and 5.9 / 5.4 %).
    EXPECT_LT(fa, 0.8 * ca) << mode_names[k] << "-" << mode_names[j];
    EXPECT_LT(fb, 0.8 * cb) << mode_names[k] << "-" << mode_names[j];
    EXPECT_LT(fa, 0.04) << mode_names[k] << "-" << mode_names[j];
    EXPECT_LT(fb, 0.07) << mode_names[k] << "-" << mode_names[j];
  }
}

void print_energy(const char* label, const Evaluation& e, int j) {
  const double b = e.result.radiation.damping(j, j), f = e.flux_damping[static_cast<std::size_t>(j)];
  std::printf("energy %s %-5s: b from the hull %.5g, from the flux %.5g, error %.2f %% "
              "(box x %.3f..%.3f m, |y| < %.3f m)\n",
              label, mode_names[j], b, f, 100 * (f / b - 1), e.box.x_aft, e.box.x_fore, e.box.y_side);
}

void check_energy() {
  const Evaluation& e = fine();
  ASSERT_TRUE(e.box.undamped) << "the control box reaches into the beach";
  for (const int j : {2, 4}) {
    print_energy("Wigley III omega' 2.5", e, j);
    // 3 % (the issue's): the flux sees the waves after they crossed the discretized free
    // surface, which loses energy on the way (the defect grows with the box: 4.4 / 5.7 / 7.9 %
    // at 0.3 / 0.5 / 0.7 of the way to the beach on 20 per L) and halves from 20 to 40 per L
    // at the hull (heave 5.7 -> 2.4 %).
    EXPECT_LT(std::abs(e.flux_damping[static_cast<std::size_t>(j)] / e.result.radiation.damping(j, j) - 1), 0.03)
        << mode_names[j];
  }
}

// One test: CTest runs every test in its own process, and the fine case is most of the cost.
TEST(ZeroSpeedIdentities, WigleyIIIAtOmegaPrime2p5) {
  {
    SCOPED_TRACE("Haskind-Newman");
    check_haskind();
  }
  {
    SCOPED_TRACE("symmetry of A and B");
    check_symmetry();
  }
  {
    SCOPED_TRACE("energy flux");
    check_energy();
  }
}

// The surge damping from the flux and the roll exciting moment by Haskind need a finer grid at the
// hull than the cases above, and a finer hull with it (SOURCE.md): surge flux -8.2 % and roll
// Haskind 5.2 % at 40 x 8 / 40 per L, -2.70 % and 2.92 % at 40 x 8 / 160 per L, -2.87 % and
// 1.66 % at 80 x 16 / 160 per L (17 100 free-surface panels, the compressed path, 80 s). b11 is
// 2 % of b33 on this slender hull, and |X4| 9 % of |X2| T. The 2 % for Haskind; 3 % for
// the flux, as check_energy.
TEST(ZeroSpeedIdentities, WigleyIIISurgeFluxAndRollHaskindOnTheFinestGrid) {
  const Case c = make_case(Body::wigley, {80, 16}, wigley_omega(2.5, env.g), grid_settings(160.0));
  const Evaluation e = evaluate(c, headings);
  print_energy("Wigley III omega' 2.5, 80 x 16, 160 per L", e, 0);
  EXPECT_LT(std::abs(e.flux_damping[0] / e.result.radiation.damping(0, 0) - 1), 0.03);
  constexpr std::array<int, 1> roll{3};
  const auto err = print_haskind("Wigley III omega' 2.5, 80 x 16, 160 per L", e.haskind[1], roll);
  EXPECT_LT(err[3], 0.02);
}

}  // namespace
}  // namespace seakeep::frequency::zero_speed
