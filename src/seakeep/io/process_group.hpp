// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The processes of one run: rank, size, a barrier and a gather of bytes to rank 0. The one place
/// that knows MPI (process_group.cpp includes mpi.h when built with SEAKEEP_WITH_MPI); everywhere
/// else a run is a ProcessGroup, which is one process when seakeep was not started by mpirun or
/// was built without MPI. See docs/running-large-sweeps.md.

#pragma once

#include <string>
#include <vector>

namespace seakeep::io {

class ProcessGroup {
 public:
  /// One process (rank 0 of 1).
  ProcessGroup() = default;

  /// The processes started together by mpirun (MPI_COMM_WORLD), or one process when the program
  /// was not launched by mpirun (no OMPI_/PMIX_/PMI_ rank variables) or built without MPI. The
  /// first call initialises MPI; finalize() ends it.
  [[nodiscard]] static ProcessGroup& world();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool is_root() const { return rank_ == 0; }
  /// Whether the group is several MPI processes (false for one process, even under mpirun -n 1).
  [[nodiscard]] bool distributed() const { return size_ > 1; }

  /// Waits until every process has called it.
  void barrier() const;

  /// Every process's `bytes`, in rank order, on rank 0; an empty vector on the others.
  [[nodiscard]] std::vector<std::string> gather(const std::string& bytes) const;

  /// Rank 0's `bytes` on every process.
  [[nodiscard]] std::string broadcast(const std::string& bytes) const;

  /// Ends every process of the group at once (MPI_Abort) with `code`: a process that failed
  /// outside a work unit must not leave the others waiting in a gather. Returns only for one
  /// process (which then exits as usual).
  void abort(int code) const;

  /// Ends MPI (MPI_Finalize) if world() started it; does nothing otherwise.
  static void finalize();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

}  // namespace seakeep::io
