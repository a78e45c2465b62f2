// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The (heading, wave frequency) grid of one speed, shared by ExcitationTable and RaoTable.
///
/// Conventions: ARCHITECTURE.md. Heading beta [rad] from +x to the direction of wave propagation
/// (pi = head seas); omega0 the absolute wave frequency; omega_e = omega0 - U k0 cos(beta) the signed
/// encounter frequency, k0 = omega0^2/g (deep water). Values are stored heading-major:
/// entry (h, f) is at index h * n_frequencies() + f.

#pragma once

#include <cstddef>
#include <vector>

namespace seakeep::results {

/// Speed, headings and wave frequencies of a wave-response table, with the encounter frequency of
/// every (heading, frequency) pair.
struct WaveGrid {
  double speed = 0.0;                   ///< ship speed U [m/s], toward +x
  double g = 9.81;                      ///< gravity used for k0 and omega_e [m/s^2]
  std::vector<double> headings;         ///< beta [rad], any order
  std::vector<double> omega_wave;       ///< omega0 [rad/s], > 0, strictly increasing
  std::vector<double> omega_encounter;  ///< signed omega_e [rad/s], n_headings * n_frequencies

  [[nodiscard]] std::size_t n_headings() const { return headings.size(); }
  [[nodiscard]] std::size_t n_frequencies() const { return omega_wave.size(); }
  [[nodiscard]] std::size_t size() const { return headings.size() * omega_wave.size(); }
  /// Flat index of (heading h, wave frequency f).
  [[nodiscard]] std::size_t index(std::size_t h, std::size_t f) const {
    return h * omega_wave.size() + f;
  }
  /// Encounter frequency omega = |omega_e| [rad/s] of (h, f): the frequency of the ship-frame problem.
  [[nodiscard]] double omega(std::size_t h, std::size_t f) const;
  /// Sign s of omega_e at (h, f): +1, or -1 for short following waves (equations sheet §1).
  [[nodiscard]] int encounter_sign(std::size_t h, std::size_t f) const;
  /// Deep-water wave number k0 = omega0^2/g of frequency f [rad/m].
  [[nodiscard]] double wave_number(std::size_t f) const;
};

/// Builds the grid and its encounter frequencies. Throws InputError for an empty list, a
/// non-positive or non-increasing omega0, or a non-finite value (the message names it).
/// @param speed       U [m/s]
/// @param headings    beta [rad]
/// @param omega_wave  omega0 [rad/s], > 0, strictly increasing
/// @param g           [m/s^2], > 0
[[nodiscard]] WaveGrid make_wave_grid(double speed, std::vector<double> headings,
                                      std::vector<double> omega_wave, double g);

/// Checks the invariants of a grid (sizes, ordering, omega_e consistent with U, beta, g to 1e-12
/// relative). Throws InputError naming the first violation.
void validate(const WaveGrid& grid);

/// The grid's points grouped by the frequency of their ship-frame problem, so a solver factors
/// once per group: `omega` the distinct |omega_e|, increasing (values within relative_tolerance
/// of the group's first are one), `points` the flat indices grid.index(h, f) of each group.
struct EncounterGroups {
  std::vector<double> omega;                     ///< [rad/s]
  std::vector<std::vector<std::size_t>> points;  ///< one list per omega
};
[[nodiscard]] EncounterGroups group_by_encounter_frequency(const WaveGrid& grid, double relative_tolerance);

}  // namespace seakeep::results
