// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/process_group.hpp"

#include "seakeep/core/error.hpp"

#include <cstdlib>
#include <limits>

#ifdef SEAKEEP_WITH_MPI
#include <mpi.h>
#endif

namespace seakeep::io {

namespace {

// mpirun (OpenMPI, PMIx, MPICH/Hydra) sets one of these in every process it starts. Without them
// the program runs as one process and MPI is never initialised (no singleton start-up cost).
bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

#ifdef SEAKEEP_WITH_MPI
bool started_here = false;

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed (error code " + std::to_string(status) + ")");
}
#endif

}  // namespace

ProcessGroup& ProcessGroup::world() {
  static ProcessGroup group = [] {
    ProcessGroup g;
#ifdef SEAKEEP_WITH_MPI
    if (launched_by_mpirun()) {
      int initialised = 0;
      MPI_Initialized(&initialised);
      if (initialised == 0) {
        check(MPI_Init(nullptr, nullptr), "MPI_Init");
        started_here = true;
      }
      MPI_Comm_rank(MPI_COMM_WORLD, &g.rank_);
      MPI_Comm_size(MPI_COMM_WORLD, &g.size_);
      g.mpi_ = true;
    }
#else
    (void)launched_by_mpirun;
#endif
    return g;
  }();
  return group;
}

void ProcessGroup::barrier() const {
#ifdef SEAKEEP_WITH_MPI
  if (mpi_) check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
#endif
}

std::vector<std::string> ProcessGroup::gather(const std::string& bytes) const {
  if (!mpi_ || size_ == 1) return {bytes};
#ifdef SEAKEEP_WITH_MPI
  SEAKEEP_REQUIRE(bytes.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
                  "MPI gather: " << bytes.size() << " bytes from rank " << rank_ << " exceed one message");
  int n = static_cast<int>(bytes.size());
  std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::string all;
  if (rank_ == 0) {
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = static_cast<int>(total);
      total += counts[r];
    }
    SEAKEEP_REQUIRE(total <= std::numeric_limits<int>::max(), "MPI gather: " << total << " bytes exceed one message");
    all.resize(static_cast<std::size_t>(total));
  }
  check(MPI_Gatherv(bytes.data(), n, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  std::vector<std::string> out;
  for (int r = 0; r < static_cast<int>(counts.size()); ++r)
    out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r])));
  return out;
#else
  return {bytes};
#endif
}

std::string ProcessGroup::broadcast(const std::string& bytes) const {
  if (!mpi_ || size_ == 1) return bytes;
#ifdef SEAKEEP_WITH_MPI
  SEAKEEP_REQUIRE(bytes.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
                  "MPI broadcast: " << bytes.size() << " bytes exceed one message");
  int n = static_cast<int>(bytes.size());
  check(MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string out = rank_ == 0 ? bytes : std::string(static_cast<std::size_t>(n), '\0');
  check(MPI_Bcast(out.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return out;
#else
  return bytes;
#endif
}

void ProcessGroup::abort(int code) const {
#ifdef SEAKEEP_WITH_MPI
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

void ProcessGroup::finalize() {
#ifdef SEAKEEP_WITH_MPI
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (started_here && finalized == 0) MPI_Finalize();
#endif
}

}  // namespace seakeep::io
