// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/results/encounter_frequency.hpp"
#include "seakeep/results/excitation_table.hpp"
#include "seakeep/results/radiation_table.hpp"
#include "seakeep/results/rao_table.hpp"
#include "seakeep/results/wave_grid.hpp"

#include "seakeep/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace seakeep::results {
namespace {

using std::numbers::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double g = 9.81;

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(EncounterFrequency, HeadSeasAddAndFollowingSeasSubtractUk) {
  const double w0 = 0.8, u = 5.0, k0 = w0 * w0 / g;
  EXPECT_NEAR(signed_encounter_frequency(w0, u, pi, g), w0 + u * k0, 4 * eps);
  EXPECT_NEAR(signed_encounter_frequency(w0, u, 0.0, g), w0 - u * k0, 4 * eps);
  EXPECT_NEAR(signed_encounter_frequency(w0, u, pi / 2, g), w0, 4 * eps);
  // Short following waves are overtaken by the ship: omega_e < 0 beyond omega0 = g/(U cos beta).
  EXPECT_LT(signed_encounter_frequency(3.0, u, 0.0, g), 0.0);
  EXPECT_NEAR(encounter_frequency(3.0, u, 0.0, g), u * 9.0 / g - 3.0, 16 * eps);
  // The Jacobian vanishes at the fold omega0 = g/(2U), tau = U omega_e/g = 1/4.
  const double fold = g / (2 * u);
  EXPECT_NEAR(encounter_jacobian(fold, u, 0.0, g), 0.0, 4 * eps);
  EXPECT_NEAR(u * signed_encounter_frequency(fold, u, 0.0, g) / g, 0.25, 4 * eps);
}

TEST(WaveGrid, StoresTheSignedEncounterFrequencyHeadingMajor) {
  const WaveGrid grid = make_wave_grid(4.0, {0.0, pi}, {0.5, 1.0, 4.0}, g);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid.index(1, 2), 5u);
  EXPECT_EQ(grid.encounter_sign(0, 2), -1);
  EXPECT_EQ(grid.encounter_sign(1, 2), 1);
  EXPECT_NEAR(grid.omega(0, 2), 4.0 * 16.0 / g - 4.0, 16 * eps);
  EXPECT_NEAR(grid.wave_number(1), 1.0 / g, eps);
}

TEST(WaveGrid, RejectsBadFrequenciesNamingTheValue) {
  EXPECT_NE(message_of([] { (void)make_wave_grid(0.0, {pi}, {1.0, 0.5}, g); }).find("0.5"), std::string::npos);
  EXPECT_NE(message_of([] { (void)make_wave_grid(0.0, {pi}, {-2.0}, g); }).find("-2"), std::string::npos);
  WaveGrid bad = make_wave_grid(1.0, {pi}, {1.0}, g);
  bad.omega_encounter[0] = 7.25;
  EXPECT_NE(message_of([&] { validate(bad); }).find("7.25"), std::string::npos);
}

RadiationTable two_point_table() {
  RadiationTable t;
  t.speed = 2.0;
  t.omega = {1.0, 3.0};
  t.added_mass = {Matrix6::Constant(1.0), Matrix6::Constant(3.0)};
  t.damping = {Matrix6::Constant(10.0), Matrix6::Constant(30.0)};
  return t;
}

TEST(RadiationTable, InterpolatesLinearlyAndHoldsOrThrowsOutside) {
  const RadiationTable t = two_point_table();
  validate(t);
  const auto mid = interpolate(t, 2.5);
  EXPECT_NEAR(mid.added_mass(3, 1), 2.5, 4 * eps);
  EXPECT_NEAR(mid.damping(0, 5), 25.0, 32 * eps);
  const auto low = interpolate(t, 0.2, Extrapolation::Hold);
  EXPECT_EQ(low.added_mass(0, 0), 1.0);
  const std::string msg = message_of([&] { (void)interpolate(t, 3.5); });
  EXPECT_NE(msg.find("3.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside"), std::string::npos) << msg;
}

TEST(RadiationTable, ValidateNamesTheInconsistency) {
  RadiationTable t = two_point_table();
  t.damping.pop_back();
  EXPECT_NE(message_of([&] { validate(t); }).find("1 damping"), std::string::npos);
  t = two_point_table();
  t.omega = {3.0, 1.0};
  EXPECT_NE(message_of([&] { validate(t); }).find("increase"), std::string::npos);
}

TEST(WaveTables, ValidateChecksOneEntryPerGridPoint) {
  ExcitationTable x;
  x.grid = make_wave_grid(0.0, {pi, pi / 2}, {0.5, 1.0}, g);
  x.force.assign(3, Vector6c::Zero());
  EXPECT_NE(message_of([&] { validate(x); }).find("3 forces for 4"), std::string::npos);
  x.force.assign(4, Vector6c::Zero());
  EXPECT_NO_THROW(validate(x));
  RaoTable r;
  r.grid = x.grid;
  r.rao.assign(4, Vector6c::Zero());
  EXPECT_NO_THROW(validate(r));
}

TEST(WaveGrid, PointsOfOneEncounterFrequencyFormOneGroup) {
  // At zero speed every heading meets the ship at omega0: 3 groups of 2 points, increasing. At
  // speed head seas (180 deg) and beam seas (90 deg) meet it at different frequencies.
  const WaveGrid still = make_wave_grid(0.0, {std::numbers::pi, 0.5 * std::numbers::pi}, {0.5, 1.0, 2.0}, 9.81);
  const EncounterGroups groups = group_by_encounter_frequency(still, 1e-9);
  ASSERT_EQ(groups.omega.size(), 3u);
  EXPECT_EQ(groups.omega, (std::vector<double>{0.5, 1.0, 2.0}));
  for (std::size_t n = 0; n < 3; ++n)
    EXPECT_EQ(groups.points[n], (std::vector<std::size_t>{still.index(0, n), still.index(1, n)}));
  const WaveGrid moving = make_wave_grid(1.0, {std::numbers::pi, 0.5 * std::numbers::pi}, {0.5, 1.0}, 9.81);
  const EncounterGroups m = group_by_encounter_frequency(moving, 1e-9);
  ASSERT_EQ(m.omega.size(), 4u);
  for (std::size_t n = 1; n < m.omega.size(); ++n) EXPECT_GT(m.omega[n], m.omega[n - 1]);
  for (const auto& points : m.points) EXPECT_EQ(points.size(), 1u);
}

}  // namespace
}  // namespace seakeep::results
