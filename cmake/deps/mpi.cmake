# MPI (Debian's OpenMPI) distributes the work units of a Rankine sweep over processes
# (`mpirun -n K seakeep run ...`, docs/running-large-sweeps.md); without it seakeep still builds and
# every run is one process. Only src/seakeep/io/process_group.cpp includes mpi.h.
find_package(MPI COMPONENTS CXX QUIET)
option(SEAKEEP_WITH_MPI "Distribute Rankine sweeps over MPI processes" ${MPI_CXX_FOUND})
if(SEAKEEP_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(WARNING "MPI not found: building without mpirun support (install openmpi-bin libopenmpi-dev)")
  set(SEAKEEP_WITH_MPI OFF)
endif()
# mpirun for the CLI tests (tests/cli): empty when absent, and the MPI test is skipped visibly.
set(SEAKEEP_MPIEXEC "")
if(SEAKEEP_WITH_MPI AND MPIEXEC_EXECUTABLE)
  set(SEAKEEP_MPIEXEC "${MPIEXEC_EXECUTABLE}")
endif()

# Called after the modules exist: only seakeep_io links MPI, and only io/process_group.cpp uses
# SEAKEEP_WITH_MPI (mpi.h stays out of every other file).
function(seakeep_link_mpi)
  if(SEAKEEP_WITH_MPI)
    target_link_libraries(seakeep_io PRIVATE MPI::MPI_CXX)
    target_compile_definitions(seakeep_io PRIVATE SEAKEEP_WITH_MPI=1)
  endif()
endfunction()
