// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// steady_resistance.csv of run.method = "rankine": per speed, the steady Neumann-Kelvin wave
/// resistance (frequency::RankineSolver::steady_forces on the case's grid), its exact-Bernoulli
/// form, the sinkage force and trim moment, and Michell's thin-ship integral of the hull's
/// half-breadth form where the case has one.

#pragma once

#include "seakeep/frequency/rankine_solver.hpp"

#include <optional>
#include <string>
#include <vector>

namespace seakeep::io {

/// One speed's steady solution.
struct SteadyResistanceRow {
  double froude = 0.0;  ///< U/sqrt(gL) [-]
  double speed = 0.0;   ///< U [m/s] > 0
  frequency::SteadyForces forces;
  std::optional<double> michell;  ///< Michell's R [N], when the hull has a half-breadth form
};

/// steady_resistance.csv: froude,speed,wave_resistance,cw,wave_resistance_exact_bernoulli,
/// cw_exact_bernoulli,sinkage_force,trim_moment,michell_resistance,cw_michell (the Michell columns
/// empty without a half-breadth form); cw = R / (rho U^2 S / 2).
/// @param rho          [kg/m^3] > 0
/// @param wetted_area  S of the whole hull [m^2] > 0
/// @throws InputError for rho or S not > 0, or a row with U <= 0.
[[nodiscard]] std::string steady_resistance_csv(const std::vector<SteadyResistanceRow>& rows, double rho,
                                                double wetted_area);

}  // namespace seakeep::io
