// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// A sweep of independent work units (for the Rankine solver: one encounter frequency of one
/// speed, with every heading that shares it) run over the processes of a ProcessGroup, each unit
/// checkpointed as soon as it completes, a failed unit recorded with its reason while the others
/// go on. The payload of a unit is opaque bytes (see Record) that rank 0 gets back in unit order.
/// Checkpoint files and the assignment: docs/running-large-sweeps.md.

#pragma once

#include "seakeep/io/process_group.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace seakeep::io {

/// 64-bit FNV-1a of `bytes` continued from `seed` (the fingerprints of cases and units).
[[nodiscard]] std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);
/// The 16 hexadecimal digits of `h`.
[[nodiscard]] std::string hex16(std::uint64_t h);

/// Bit-exact text of numbers and strings: doubles as hexadecimal floating point ("%a"), sizes as
/// integers, strings length-prefixed; tokens separated by one space.
class RecordWriter {
 public:
  RecordWriter& add(double x);
  RecordWriter& add(std::size_t n);
  RecordWriter& add_text(std::string_view text);
  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  std::string out_;
};

/// Reads what RecordWriter wrote, in the same order. @throws Error on malformed input.
class RecordReader {
 public:
  explicit RecordReader(std::string_view in) : in_(in) {}
  [[nodiscard]] double number();
  [[nodiscard]] std::size_t count();
  [[nodiscard]] std::string text();
  [[nodiscard]] bool at_end() const { return pos_ >= in_.size(); }

 private:
  [[nodiscard]] std::string_view token();
  std::string_view in_;
  std::size_t pos_ = 0;
};

struct SweepUnit {
  std::string name;   ///< for messages: "Fr 0.4 (U = 2.4 m/s), encounter frequency 1.2 rad/s, 1 wave"
  std::string key;    ///< exact identity (kind, speed, omega, waves in hex floats), checked on resume
  double cost = 1.0;  ///< relative cost estimate, for the balance between processes
};

struct UnitOutcome {
  bool done = false;    ///< payload holds the result
  bool reused = false;  ///< read from a checkpoint of an earlier run (--resume)
  int rank = 0;         ///< the process that computed it
  std::string payload;
  std::string failure;  ///< the reason when !done
};

struct SweepOptions {
  std::filesystem::path checkpoint_dir;  ///< DIR/checkpoint
  std::string case_fingerprint;          ///< changes with any input that changes a result
  bool resume = false;                   ///< reuse valid checkpoints (else they are removed first)
  const ProcessGroup* group = nullptr;   ///< null: one process
};

/// The static assignment: the units in decreasing cost (ties by index), each to the process with
/// the least total cost so far (ties: the lowest rank). Deterministic for (costs, n_processes).
[[nodiscard]] std::vector<int> assign_units(const std::vector<double>& costs, int n_processes);

/// Runs compute(i) for every unit not reused, on the process the assignment gives, writes each
/// completed unit at once to options.checkpoint_dir (temporary file + rename) and gathers the
/// outcomes on rank 0. A unit whose compute throws is recorded with describe_nested() of the
/// exception, after unit.name, and the sweep goes on. `log` gets one line per unit (prefixed
/// with the rank when distributed) and the number of reused units.
/// @return every unit's outcome on rank 0, an empty vector on the other processes.
[[nodiscard]] std::vector<UnitOutcome> run_sweep(const std::vector<SweepUnit>& units,
                                                 const std::function<std::string(std::size_t)>& compute,
                                                 const SweepOptions& options, std::ostream& log);

}  // namespace seakeep::io
