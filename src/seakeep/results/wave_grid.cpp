// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/results/wave_grid.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/results/encounter_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace seakeep::results {

namespace {
/// omega_e stored in a grid may differ from a fresh evaluation only by rounding.
constexpr double encounter_consistency_rtol = 1e-12;
}  // namespace

double WaveGrid::omega(std::size_t h, std::size_t f) const {
  return std::abs(omega_encounter.at(index(h, f)));
}

int WaveGrid::encounter_sign(std::size_t h, std::size_t f) const {
  return omega_encounter.at(index(h, f)) < 0.0 ? -1 : 1;
}

double WaveGrid::wave_number(std::size_t f) const {
  return deep_water_wave_number(omega_wave.at(f), g);
}

WaveGrid make_wave_grid(double speed, std::vector<double> headings, std::vector<double> omega_wave,
                        double g) {
  WaveGrid grid;
  grid.speed = speed;
  grid.g = g;
  grid.headings = std::move(headings);
  grid.omega_wave = std::move(omega_wave);
  SEAKEEP_REQUIRE(std::isfinite(g) && g > 0.0, "g must be > 0 m/s^2, got " << g);
  SEAKEEP_REQUIRE(std::isfinite(speed), "speed must be finite, got " << speed);
  grid.omega_encounter.resize(grid.size());
  for (std::size_t h = 0; h < grid.n_headings(); ++h)
    for (std::size_t f = 0; f < grid.n_frequencies(); ++f)
      grid.omega_encounter[grid.index(h, f)] =
          signed_encounter_frequency(grid.omega_wave[f], speed, grid.headings[h], g);
  validate(grid);
  return grid;
}

void validate(const WaveGrid& grid) {
  SEAKEEP_REQUIRE(std::isfinite(grid.g) && grid.g > 0.0, "g must be > 0 m/s^2, got " << grid.g);
  SEAKEEP_REQUIRE(std::isfinite(grid.speed), "speed must be finite, got " << grid.speed);
  SEAKEEP_REQUIRE(!grid.headings.empty(), "a wave grid needs at least one heading");
  SEAKEEP_REQUIRE(!grid.omega_wave.empty(), "a wave grid needs at least one wave frequency");
  for (std::size_t h = 0; h < grid.n_headings(); ++h)
    SEAKEEP_REQUIRE(std::isfinite(grid.headings[h]),
                    "heading " << h << " must be finite, got " << grid.headings[h]);
  for (std::size_t f = 0; f < grid.n_frequencies(); ++f) {
    SEAKEEP_REQUIRE(std::isfinite(grid.omega_wave[f]) && grid.omega_wave[f] > 0.0,
                    "wave frequency " << f << " must be > 0 rad/s, got " << grid.omega_wave[f]);
    SEAKEEP_REQUIRE(f == 0 || grid.omega_wave[f] > grid.omega_wave[f - 1],
                    "wave frequencies must increase strictly: omega0[" << f << "] = "
                        << grid.omega_wave[f] << " after " << grid.omega_wave[f - 1]);
  }
  SEAKEEP_REQUIRE(grid.omega_encounter.size() == grid.size(),
                  "omega_encounter has " << grid.omega_encounter.size() << " entries, expected "
                                         << grid.size() << " (headings x frequencies)");
  for (std::size_t h = 0; h < grid.n_headings(); ++h)
    for (std::size_t f = 0; f < grid.n_frequencies(); ++f) {
      const double expected =
          signed_encounter_frequency(grid.omega_wave[f], grid.speed, grid.headings[h], grid.g);
      const double got = grid.omega_encounter[grid.index(h, f)];
      SEAKEEP_REQUIRE(std::abs(got - expected) <=
                          encounter_consistency_rtol * (std::abs(expected) + grid.omega_wave[f]),
                      "omega_encounter(" << h << "," << f << ") = " << got << " rad/s but U, beta, "
                                         << "omega0 give " << expected << " rad/s");
    }
}

EncounterGroups group_by_encounter_frequency(const WaveGrid& grid, double relative_tolerance) {
  std::vector<std::size_t> order(grid.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto omega_of = [&](std::size_t i) { return std::abs(grid.omega_encounter.at(i)); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return omega_of(a) < omega_of(b); });
  EncounterGroups groups;
  for (const std::size_t i : order) {
    if (groups.omega.empty() || omega_of(i) > groups.omega.back() * (1.0 + relative_tolerance)) {
      groups.omega.push_back(omega_of(i));
      groups.points.emplace_back();
    }
    groups.points.back().push_back(i);
  }
  return groups;
}

}  // namespace seakeep::results
