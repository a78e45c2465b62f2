// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The stage of `seakeep run` that follows any hydrodynamic solver (strip theory or the Rankine
/// panel method): RAOs from the equation of motion, sea-state statistics (of the six motions and
/// of the [motions] points), and the files radiation.csv, excitation.csv, motions.csv,
/// statistics.csv, hydrodynamics.nc and the WAMIT set. The solvers hand over plain tables
/// (results/), one set per speed, so both share this code.

#pragma once

#include "seakeep/io/case_file.hpp"
#include "seakeep/io/hydrostatics_tables.hpp"
#include "seakeep/io/run_case.hpp"
#include "seakeep/results/excitation_table.hpp"
#include "seakeep/results/radiation_table.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace seakeep::io {

/// The frequencies and headings a case asks for, in SI units.
struct CaseFrequencies {
  std::vector<double> omega_wave;       ///< omega0 of run.wavelength_ratio (or the default sweep) [rad/s], increasing
  std::vector<double> headings;         ///< run.headings_deg [rad]
  std::vector<double> omega_radiation;  ///< run.omega or run.omega_nd [rad/s], increasing; may be empty
  bool default_sweep = false;           ///< run.wavelength_ratio was absent: lambda/L = 0.3 to 3.0 step 0.1
};

/// The frequencies of case `c` for ship length `length` [m] > 0.
[[nodiscard]] CaseFrequencies case_frequencies(const Case& c, double length);

/// True when case `c` names any frequency (run.omega, omega_nd or wavelength_ratio).
[[nodiscard]] bool has_frequencies(const Case& c);

/// One speed's hydrodynamic coefficients, from any solver.
struct SpeedCoefficients {
  RestoringAtSpeed restoring;             ///< Froude number, U, C^hs and the speed correction
  results::RadiationTable wave_radiation;  ///< A, B covering the encounter frequencies of `excitation` (RAOs)
  results::RadiationTable radiation;      ///< radiation.csv: at the case's radiation frequencies, else wave_radiation
  /// hydrodynamics.nc and WAMIT .1: the same frequencies at every speed; none when the solver
  /// has no such list (radiation is then left out of those files for every speed).
  std::optional<results::RadiationTable> common_radiation;
  results::ExcitationTable excitation;     ///< X on the speed's wave grid
};

/// What a solver stage adds to the outputs, the log and run.json.
struct SolverStage {
  std::vector<std::string> files;     ///< files written
  std::vector<std::string> notes;     ///< run.json notes (conventions and choices of the method)
  std::vector<std::string> warnings;  ///< run.json warnings (already logged)
  toml::table details;                ///< run.json section of the method
  toml::table sweep;                  ///< run.json "sweep": processes, work units, reused, failed
  std::vector<std::string> failures;  ///< work units that failed, each with its reason (exit non-zero)
};

/// Solves the equation of motion per speed and writes the outputs into `dir`; `solver` names
/// the method in the CSV preambles (e.g. "strip theory, STF"). RAO failures go to `log`.
/// @return the names of the files written
[[nodiscard]] std::vector<std::string> write_wave_responses(const Case& c, const PreparedHull& p,
                                                            const std::vector<SpeedCoefficients>& speeds,
                                                            const std::string& solver,
                                                            const std::filesystem::path& dir, std::ostream& log);

}  // namespace seakeep::io
