// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Floating hemisphere at zero speed, deep water (issue 8): heave and surge added mass and damping
/// of the Rankine solver with the beach radiation condition against the multipole solution of
/// Hulme (1982, J. Fluid Mech. 121, 443-463) as computed by analytic/floating_hemisphere (checked
/// there against Hulme's Table 2 for surge and the energy identity; tests/unit/analytic/SOURCE.md).
/// The full range omega^2 a / g = 0.1-3 and the convergence study over the hull mesh, the grid
/// spacing, the undamped margin and the beach width and strength are in docs/validation.md
/// ("Zero speed"; bench/frequency/hemisphere_zero_speed_convergence.cpp); here two frequencies
/// near the damping peak of each mode on a cheap mesh (seconds), and the short-wave end Ka = 3 on
/// the finest setting of the study (42 s).

#include "zero_speed_identities.hpp"

#include "seakeep/analytic/floating_hemisphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace seakeep::frequency::zero_speed {
namespace {

constexpr double a = 1.0;  // radius [m] (zero_speed_identities.hpp's hemisphere)

// The tolerance, 3 %. On this mesh (32 x 12 panels on the half hemisphere, panel-averaged
// collocation, 20 free-surface panels per diameter at the hull, growth 1.2) the errors measured
// are <= 2.4 % (heave damping at Ka = 2); refining the hull to 48 x 16 changes the heave values by < 0.5 %,
// and the surge values move with the free-surface spacing at the waterline (docs/validation.md).
constexpr double tolerance = 0.03;

// a33, b33, a11, b11 of one case against Hulme within the tolerance.
void expect_hulme(const Case& c, double ka) {
  const double omega = c.omega;
  const double mass = 2.0 / 3.0 * std::numbers::pi * c.env.rho * std::pow(a, 3);
  const auto r = c.solver.radiation(omega);
  const auto heave = analytic::hemisphere_heave(ka);
  const auto surge = analytic::hemisphere_surge(ka);
  const double a33 = r.added_mass(2, 2) / mass, b33 = r.damping(2, 2) / (mass * omega);
  const double a11 = r.added_mass(0, 0) / mass, b11 = r.damping(0, 0) / (mass * omega);
  std::printf("Ka %.1f (%zu free-surface panels): a33 %.4f (Hulme %.4f)  b33 %.4f (%.4f)  a11 %.4f (%.4f)  b11 %.4f (%.4f)\n",
              ka, c.grid.n_panels(), a33, heave.added_mass, b33, heave.damping, a11, surge.added_mass, b11,
              surge.damping);
  EXPECT_NEAR(a33 / heave.added_mass, 1.0, tolerance) << "Ka " << ka;
  EXPECT_NEAR(b33 / heave.damping, 1.0, tolerance) << "Ka " << ka;
  EXPECT_NEAR(a11 / surge.added_mass, 1.0, tolerance) << "Ka " << ka;
  EXPECT_NEAR(b11 / surge.damping, 1.0, tolerance) << "Ka " << ka;
}

TEST(FloatingHemisphere, HeaveAndSurgeAgainstHulmeWithTheBeach) {
  for (const double ka : {1.0, 2.0})
    expect_hulme(make_case(Body::hemisphere, {32, 12}, hemisphere_omega(ka, Environment{}.g), {.growth = 1.2}), ka);
}

// The short-wave end, Ka = 3, where the heave damping is a tenth of its peak: on the 32 x 12 hull
// b33 is 6.5 % high, and it needs the finest hull of the study (96 x 28, 60 free-surface panels
// per diameter at the hull) with a zone of 2 wavelengths and an undamped margin of 1 (measured
// +1.95 %; +3.06 % with the default zone of 1 and margin of 0.5; docs/validation.md).
TEST(FloatingHemisphere, ShortWaveEndOnTheFinestHull) {
  constexpr double ka = 3.0;
  expect_hulme(make_case(Body::hemisphere, {96, 28}, hemisphere_omega(ka, Environment{}.g),
                         {.panels_per_length = 60.0, .margin = 1.0},
                         {RadiationConditionKind::beach, 2.0, 1.0}),
               ka);
}

}  // namespace
}  // namespace seakeep::frequency::zero_speed
