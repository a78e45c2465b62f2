// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// y += A x for one stored block A of a hierarchical matrix and a few right-hand sides: the kernel
/// of HMatrix::apply. A is column-major (m x n, leading dimension lda) in double or in single
/// precision; x (n x r) and y (m x r) are column-major doubles, and every product and sum is
/// done in double, so single storage only rounds the entries (relative 2^-24).
///
/// The product reads each entry of A once for up to four columns of x, keeping an 8 x 4 tile of
/// y in registers. It is built for the baseline x86-64 and, where the compiler can, also for
/// x86-64-v3 (AVX2 with FMA) and x86-64-v4 (AVX-512), one chosen when the program starts: they
/// may differ in the last bits; one machine always gives the same.

#pragma once

#include <Eigen/Core>

namespace seakeep::hmatrix {

void add_block_product(const double* a, Eigen::Index lda, Eigen::Index m, Eigen::Index n, const double* x,
                       Eigen::Index ldx, Eigen::Index r, double* y, Eigen::Index ldy);
void add_block_product(const float* a, Eigen::Index lda, Eigen::Index m, Eigen::Index n, const double* x,
                       Eigen::Index ldx, Eigen::Index r, double* y, Eigen::Index ldy);

}  // namespace seakeep::hmatrix
