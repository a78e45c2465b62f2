// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The OpenMP thread count of a benchmark run (one and two threads are measured side by side).

#pragma once

#ifdef SEAKEEP_WITH_OPENMP
#include <omp.h>
#endif

namespace seakeep::bench {

inline void set_threads(int threads) {
#ifdef SEAKEEP_WITH_OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}

}  // namespace seakeep::bench
