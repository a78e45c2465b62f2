// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/hmatrix/block_product.hpp"

#include <algorithm>

// One clone per instruction set, picked at load time (GCC's function multiversioning).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(SEAKEEP_NO_TARGET_CLONES)
#define SEAKEEP_TARGET_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEAKEEP_TARGET_CLONES
#endif

namespace seakeep::hmatrix {

namespace {

using Eigen::Index;

// Eight and four doubles: one AVX-512 or AVX register (two or four SSE registers in the
// baseline clone).
using Double8 = double __attribute__((vector_size(64)));
using Double4 = double __attribute__((vector_size(32)));
using Float8 = float __attribute__((vector_size(32)));
using Float4 = float __attribute__((vector_size(16)));

// (Out parameters: a vector return value would change the baseline clone's ABI.)
template <class V>
[[gnu::always_inline]] inline void load(const double* p, V& v) {
  __builtin_memcpy(&v, p, sizeof v);
}
[[gnu::always_inline]] inline void load(const float* p, Double8& v) {
  Float8 f;
  __builtin_memcpy(&f, p, sizeof f);
  v = __builtin_convertvector(f, Double8);
}
[[gnu::always_inline]] inline void load(const float* p, Double4& v) {
  Float4 f;
  __builtin_memcpy(&f, p, sizeof f);
  v = __builtin_convertvector(f, Double4);
}

// y(0:L, 0:NC) += a(0:L, 0:n) x(0:n, 0:NC), L = the lanes of V, with the tile of y in registers.
template <class V, int NC, class T>
[[gnu::always_inline]] inline void tile(const T* a, Index lda, Index n, const double* x, Index ldx, double* y,
                                        Index ldy) {
  V acc[NC] = {};
  for (Index j = 0; j < n; ++j) {
    V aj;
    load(a + j * lda, aj);
    for (int c = 0; c < NC; ++c) acc[c] += aj * x[c * ldx + j];
  }
  for (int c = 0; c < NC; ++c) {
    V yc;
    load(y + c * ldy, yc);
    yc += acc[c];
    __builtin_memcpy(y + c * ldy, &yc, sizeof yc);
  }
}

// The rows left over from the tiles, one by one.
template <int NC, class T>
[[gnu::always_inline]] inline void row(const T* a, Index lda, Index n, const double* x, Index ldx, double* y,
                                       Index ldy) {
  double acc[NC] = {};
  for (Index j = 0; j < n; ++j)
    for (int c = 0; c < NC; ++c) acc[c] += static_cast<double>(a[j * lda]) * x[c * ldx + j];
  for (int c = 0; c < NC; ++c) y[c * ldy] += acc[c];
}

// The last 1..3 rows of a block of at least 4 rows: the 4-row tile that ends at row m, storing
// only its last `keep` rows (the others belong to the tile before).
template <int NC, class T>
[[gnu::always_inline]] inline void last_rows(const T* a, Index lda, Index n, const double* x, Index ldx, double* y,
                                             Index ldy, int keep) {
  double tail[NC * 4] = {};
  tile<Double4, NC>(a, lda, n, x, ldx, tail, 4);
  for (int c = 0; c < NC; ++c)
    for (int i = 4 - keep; i < 4; ++i) y[c * ldy + i] += tail[c * 4 + i];
}

template <int NC, class T>
[[gnu::always_inline]] inline void columns(const T* a, Index lda, Index m, Index n, const double* x, Index ldx,
                                           double* y, Index ldy) {
  Index i = 0;
  for (; i + 8 <= m; i += 8) tile<Double8, NC>(a + i, lda, n, x, ldx, y + i, ldy);
  if (i + 4 <= m) {
    tile<Double4, NC>(a + i, lda, n, x, ldx, y + i, ldy);
    i += 4;
  }
  if (i < m && m >= 4) {
    last_rows<NC>(a + m - 4, lda, n, x, ldx, y + m - 4, ldy, static_cast<int>(m - i));
    return;
  }
  for (; i < m; ++i) row<NC>(a + i, lda, n, x, ldx, y + i, ldy);
}

template <class T>
[[gnu::always_inline]] inline void product(const T* a, Index lda, Index m, Index n, const double* x, Index ldx,
                                           Index r, double* y, Index ldy) {
  for (Index c = 0; c < r; c += 4) {
    const double* xc = x + c * ldx;
    double* yc = y + c * ldy;
    switch (std::min<Index>(4, r - c)) {
      case 4: columns<4>(a, lda, m, n, xc, ldx, yc, ldy); break;
      case 3: columns<3>(a, lda, m, n, xc, ldx, yc, ldy); break;
      case 2: columns<2>(a, lda, m, n, xc, ldx, yc, ldy); break;
      default: columns<1>(a, lda, m, n, xc, ldx, yc, ldy); break;
    }
  }
}

}  // namespace

SEAKEEP_TARGET_CLONES void add_block_product(const double* a, Index lda, Index m, Index n, const double* x, Index ldx,
                                             Index r, double* y, Index ldy) {
  product(a, lda, m, n, x, ldx, r, y, ldy);
}

SEAKEEP_TARGET_CLONES void add_block_product(const float* a, Index lda, Index m, Index n, const double* x, Index ldx,
                                             Index r, double* y, Index ldy) {
  product(a, lda, m, n, x, ldx, r, y, ldy);
}

}  // namespace seakeep::hmatrix
