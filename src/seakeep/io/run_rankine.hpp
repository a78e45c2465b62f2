// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// run.method = "rankine" in `seakeep run`: the frequency-domain Rankine panel method
/// (frequency/rankine_solver.hpp) per speed, with the double-body or Neumann-Kelvin base flow,
/// over the case's wave grid (run.wavelength_ratio x run.headings_deg) and radiation frequencies
/// (run.omega / omega_nd), and the free-surface wave patterns of
/// free_surface.wave_pattern_omega_nd. The coefficients go on to io/wave_response_outputs.hpp.

#pragma once

#include "seakeep/io/base_flow_outputs.hpp"
#include "seakeep/io/case_file.hpp"
#include "seakeep/io/hydrostatics_tables.hpp"
#include "seakeep/io/run_case.hpp"
#include "seakeep/io/wave_response_outputs.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace seakeep::io {

/// Stops a Rankine case at once when any encounter frequency of any speed (wave grid, radiation
/// frequencies, wave patterns) has U = 0 or tau = omega U / g <= 1/4 + freesurface::tau_margin,
/// which the shifted-collocation radiation condition cannot treat.
/// @throws InputError naming the case file, the speed, the frequency and tau.
void require_rankine_frequencies(const Case& c, const std::vector<RestoringAtSpeed>& speeds, double length);

/// Runs the Rankine solver for every speed and writes its outputs into options.output_dir.
/// `base` is the double-body flow of the run (required for run.linearization = "double-body").
/// The work units (speed x encounter frequency, radiation frequencies, wave patterns) run over
/// options.group's processes, each checkpointed in output_dir/checkpoint as it completes
/// (options.resume reuses valid ones); only rank 0 writes files and returns a full stage. A
/// failed unit is listed in stage.failures and stage.sweep, and its speed is left out of the
/// coefficient files. `log` is the run's log (rank 0), `unit_log` gets the per-unit lines of
/// every process. Adds the stage's total time to `timings` (key "rankine").
[[nodiscard]] SolverStage run_rankine(const Case& c, const PreparedHull& p, const std::vector<RestoringAtSpeed>& speeds,
                                      const UnitSpeedBaseFlow* base, const RunOptions& options, std::ostream& log,
                                      std::ostream& unit_log, toml::table& timings);

}  // namespace seakeep::io
