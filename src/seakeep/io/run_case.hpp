// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The main job, `seakeep run CASE.toml --output DIR`: build and check the hull mesh, compute
/// hydrostatics and restoring, and write hydrostatics.csv, restoring.csv, mesh.vtp and run.json.
/// Progress goes to `log`, one line per stage.

#pragma once

#include "seakeep/core/error.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/io/case_file.hpp"
#include "seakeep/io/hull_from_case.hpp"
#include "seakeep/io/process_group.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace seakeep::io {

/// What a case produced before any solver: its hull, mesh checks and hydrostatics.
struct PreparedHull {
  HullModel hull;
  hydrostatics::Hydrostatics hydrostatics;
  hydrostatics::MassProperties mass;
  double reference_length = 0.0;  ///< L [m]
  std::vector<std::string> warnings;
};

/// Builds, checks (InputError on a bad mesh) and integrates the hull of `c`, and fills the mass
/// defaults: m = ρ∇, CG at the centre of buoyancy, radii of gyration (0.35 B, 0.25 L, 0.25 L).
[[nodiscard]] PreparedHull prepare_hull(const Case& c);

struct RunOptions {
  std::filesystem::path output_dir;
  int threads = 0;                      ///< 0: the default (all cores)
  bool resume = false;                  ///< reuse the valid checkpoints of output_dir/checkpoint (Rankine)
  const ProcessGroup* group = nullptr;  ///< the processes of the run (mpirun); null: one process
};

/// Failed work units of a sweep: the files of what succeeded are written, run.json lists each
/// failed unit with its reason, and the run ends with this (exit status 1).
class IncompleteRunError : public Error {
 public:
  using Error::Error;
};

/// Runs the case and writes its outputs into options.output_dir (created if needed). Under
/// several processes, every process prepares the hull and solves its share of the Rankine work
/// units; rank 0 alone logs to `log` (the others' per-unit lines too) and writes the files.
/// @throws IncompleteRunError after writing the outputs when a work unit failed.
void run_case(const Case& c, const RunOptions& options, std::ostream& log);

/// `seakeep mesh`: writes mesh.vtp and mesh.gdf of the case's hull into `output_dir`.
void write_case_mesh(const Case& c, const std::filesystem::path& output_dir, std::ostream& log);

}  // namespace seakeep::io
