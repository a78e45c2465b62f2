// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The work units of a Rankine sweep (io/sweep.hpp) and their payloads: one encounter frequency
/// of one speed with every wave (heading) that meets the ship at it, one radiation frequency
/// (run.omega / omega_nd), one wave pattern (free_surface.wave_pattern_omega_nd), or the steady
/// wave resistance of a speed (free_surface.steady_resistance). Payloads hold
/// the results bit-exactly (hexadecimal floating point), so that files assembled from them, on
/// any number of processes or after --resume, are the same bytes as one uninterrupted run.

#pragma once

#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/io/case_file.hpp"
#include "seakeep/io/run_case.hpp"
#include "seakeep/io/sweep.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace seakeep::io {

enum class RankineUnitKind { wave, radiation, pattern, steady };

struct RankineUnit {
  std::size_t speed = 0;  ///< index into the run's speeds
  RankineUnitKind kind = RankineUnitKind::wave;
  double froude = 0.0, speed_ms = 0.0;
  double omega = 0.0;     ///< encounter frequency [rad/s]
  double omega_nd = 0.0;  ///< pattern: omega sqrt(L/g) as given in the case
  std::vector<frequency::IncidentWave> waves;  ///< wave: the waves of this encounter frequency
};

/// What one unit gives: the solve's radiation, excitation and timings, the solver build time it
/// caused, its free-surface panels, and (pattern) the files' names and texts.
struct RankineUnitResult {
  frequency::FrequencyResult result;  ///< with its linear_solves (GMRES iterations, residuals)
  double build_seconds = 0.0;
  std::size_t fs_panels = 0;
  bool compressed = false;           ///< the solver took the compressed path
  std::size_t influence_bytes = 0;   ///< memory of its influence blocks
  std::vector<std::pair<std::string, std::string>> files;
  /// steady: the steady forces, or (steady_failure) why the steady system could not be solved. A
  /// steady unit does not fail the sweep: the speed's other outputs do not depend on it.
  std::optional<frequency::SteadyForces> steady;
  std::string steady_failure;
};

/// The unit as the sweep sees it: a name for messages (the case file, speed, kind and omega), an
/// exact key, and a cost estimate.
[[nodiscard]] SweepUnit sweep_unit(const Case& c, const RankineUnit& u, double cost);

[[nodiscard]] std::string to_payload(const RankineUnitResult& r);
/// @throws Error on a payload that is not one of to_payload's.
[[nodiscard]] RankineUnitResult from_payload(const std::string& payload);

/// A fingerprint of everything that changes a unit's result: the seakeep version, the resolved
/// case (every key with its default) and the hull's panel corners.
[[nodiscard]] std::string case_fingerprint(const Case& c, const PreparedHull& p);

}  // namespace seakeep::io
