// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/preconditioners.hpp"

#include "seakeep/core/error.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#ifdef SEAKEEP_WITH_OPENMP
#include <omp.h>
#endif

namespace seakeep::linalg {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void require_square_finite(const SparseMatrixXc& s, const char* who) {
  SEAKEEP_REQUIRE(s.rows() == s.cols(), who << ": the matrix is " << s.rows() << " x " << s.cols()
                                            << ", not square");
  const auto* values = s.valuePtr();
  for (Eigen::Index k = 0; k < s.nonZeros(); ++k)
    SEAKEEP_REQUIRE(std::isfinite(values[k].real()) && std::isfinite(values[k].imag()),
                    who << ": the matrix has a non-finite entry");
}

// Applies under ~1e6 complex multiply-adds (about a millisecond) stay on one thread: waking the
// team would cost more than it saves.
constexpr double threaded_apply_work = 1048576.0;

void require_rows(const MatrixXc& x, Eigen::Index n, const char* who) {
  SEAKEEP_REQUIRE(x.rows() == n, who << ": a block of " << x.rows() << " rows for size " << n);
}

}  // namespace

namespace detail {

// Exposes the combined L\U factor and the permutation, which IncompleteLUT keeps protected.
class Ilut : public Eigen::IncompleteLUT<std::complex<double>> {
 public:
  [[nodiscard]] Eigen::Index factor_nonzeros() const { return m_lu.nonZeros(); }

  // x = (the factors)^-1 b for the columns of b at once: Eigen's solve sweeps the whole factor
  // once per column; here one sweep serves all of them. Each column gets Eigen's arithmetic in
  // Eigen's order (the same bits): row i of the factor holds L's entries (col < i), then the
  // pivot, then U's entries (col > i).
  void solve_columns(const MatrixXc& b, MatrixXc& x) const {
    switch (b.cols()) {
      case 1: sweep<1>(b, x); break;
      case 2: sweep<2>(b, x); break;
      case 3: sweep<3>(b, x); break;
      case 4: sweep<4>(b, x); break;
      default:
        for (Eigen::Index c = 0; c < b.cols(); c += 4) {
          MatrixXc part;
          solve_columns(b.middleCols(c, std::min<Eigen::Index>(4, b.cols() - c)), part);
          if (c == 0) x.resize(b.rows(), b.cols());
          x.middleCols(c, part.cols()) = part;
        }
    }
  }

 private:
  // The sweeps for R columns, with the complex products written out, (a + bi)(c + di) =
  // (ac - bd) + (ad + bc)i as std::complex computes them, on a fixed-size row the compiler keeps
  // in registers.
  template <int R>
  void sweep(const MatrixXc& b, MatrixXc& x) const {
    using Rows = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, R, R == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
    const Eigen::Index n = m_lu.rows();
    Rows w = m_Pinv * b;
    double* wd = reinterpret_cast<double*>(w.data());
    const int* outer = m_lu.outerIndexPtr();
    const int* inner = m_lu.innerIndexPtr();
    const double* value = reinterpret_cast<const double*>(m_lu.valuePtr());
    std::vector<int> pivot(static_cast<std::size_t>(n));
    auto subtract = [&](double* t, int k) {
      const double vr = value[2 * k], vi = value[2 * k + 1];
      const double* wj = wd + 2 * R * static_cast<std::ptrdiff_t>(inner[k]);
      for (int c = 0; c < R; ++c) {
        t[2 * c] -= vr * wj[2 * c] - vi * wj[2 * c + 1];
        t[2 * c + 1] -= vr * wj[2 * c + 1] + vi * wj[2 * c];
      }
    };
    for (Eigen::Index i = 0; i < n; ++i) {  // unit lower: rows in order
      double t[2 * R];
      std::copy_n(wd + 2 * R * i, 2 * R, t);
      int k = outer[i];
      for (; k < outer[i + 1] && inner[k] != i; ++k) subtract(t, k);
      pivot[static_cast<std::size_t>(i)] = k;
      std::copy_n(t, 2 * R, wd + 2 * R * i);
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) {  // upper: rows backwards
      double t[2 * R];
      std::copy_n(wd + 2 * R * i, 2 * R, t);
      const int d = pivot[static_cast<std::size_t>(i)];
      for (int k = d + 1; k < outer[i + 1]; ++k) subtract(t, k);
      const std::complex<double> p(value[2 * d], value[2 * d + 1]);
      for (int c = 0; c < R; ++c) w(i, c) = std::complex<double>(t[2 * c], t[2 * c + 1]) / p;
    }
    x = m_P * w;
  }
};

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// BlockJacobi

struct BlockJacobi::Impl {
  Index n = 0;
  std::vector<std::vector<Index>> sets;
  std::vector<Eigen::PartialPivLU<MatrixXc>> lu;
  std::int64_t lu_entries = 0;  // sum of the squared block sizes (work of one apply per column)
  FactorizationReport report;
};

namespace {

void check_partition(Eigen::Index n, const std::vector<std::vector<Eigen::Index>>& sets) {
  SEAKEEP_REQUIRE(n >= 0, "BlockJacobi: size must be >= 0, got " << n);
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    SEAKEEP_REQUIRE(!sets[k].empty(), "BlockJacobi: index set " << k << " is empty");
    for (const Eigen::Index i : sets[k]) {
      SEAKEEP_REQUIRE(i >= 0 && i < n, "BlockJacobi: index " << i << " of set " << k
                                                             << " is outside 0.." << n - 1);
      SEAKEEP_REQUIRE(seen[static_cast<std::size_t>(i)] == 0,
                      "BlockJacobi: index " << i << " appears twice (again in set " << k << ")");
      seen[static_cast<std::size_t>(i)] = 1;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    SEAKEEP_REQUIRE(seen[static_cast<std::size_t>(i)] != 0, "BlockJacobi: index " << i << " is in no set");
}

// Factors the blocks (in parallel), checks for zero pivots after.
std::shared_ptr<const BlockJacobi::Impl> make_block_jacobi(Eigen::Index n,
                                                           std::vector<std::vector<Eigen::Index>> sets,
                                                           std::vector<MatrixXc> blocks,
                                                           Clock::time_point t0) {
  SEAKEEP_REQUIRE(blocks.size() == sets.size(),
                  "BlockJacobi: " << blocks.size() << " blocks for " << sets.size() << " index sets");
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const auto size = static_cast<Eigen::Index>(sets[k].size());
    SEAKEEP_REQUIRE(blocks[k].rows() == size && blocks[k].cols() == size,
                    "BlockJacobi: block " << k << " is " << blocks[k].rows() << " x " << blocks[k].cols()
                                          << " for a set of " << size << " indices");
    SEAKEEP_REQUIRE(blocks[k].allFinite(), "BlockJacobi: block " << k << " has non-finite entries");
  }
  auto impl = std::make_shared<BlockJacobi::Impl>();
  impl->n = n;
  impl->lu.resize(sets.size());
  const auto n_blocks = static_cast<std::ptrdiff_t>(sets.size());
  // Factoring costs ~(8/3) m^3 real flops per block of m: thread from ~1e7 in all.
#ifdef SEAKEEP_WITH_OPENMP
  double work = 0.0;
  for (const auto& set : sets) work += std::pow(static_cast<double>(set.size()), 3);
  const bool parallel = n_blocks > 1 && work >= 4.0e6;
#pragma omp parallel for schedule(dynamic, 1) if (parallel)
#endif
  for (std::ptrdiff_t k = 0; k < n_blocks; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    impl->lu[kk].compute(blocks[kk]);
    blocks[kk] = MatrixXc();  // release the copy as soon as it is factored
  }
  std::int64_t entries = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    // PartialPivLU does not report singularity; an exactly zero pivot would give inf in apply().
    const auto& u = impl->lu[k].matrixLU();
    for (Eigen::Index i = 0; i < u.rows(); ++i)
      SEAKEEP_REQUIRE(u(i, i) != std::complex<double>(0.0),
                      "BlockJacobi: block " << k << " (" << u.rows() << " indices, the first "
                                            << sets[k].front() << ") is singular");
    entries += static_cast<std::int64_t>(u.size());
  }
  impl->sets = std::move(sets);
  impl->lu_entries = entries;
  impl->report.factor_nonzeros = entries;
  impl->report.bytes = entries * static_cast<std::int64_t>(sizeof(std::complex<double>)) +
                       static_cast<std::int64_t>(n) * static_cast<std::int64_t>(2 * sizeof(Eigen::Index));
  impl->report.seconds = seconds_since(t0);
  return impl;
}

}  // namespace

BlockJacobi::BlockJacobi(Index n, std::vector<std::vector<Index>> sets, const BlockCallback& block) {
  const auto t0 = Clock::now();
  check_partition(n, sets);
  SEAKEEP_REQUIRE(static_cast<bool>(block), "BlockJacobi: the block callback is empty");
  std::vector<MatrixXc> blocks;
  blocks.reserve(sets.size());
  for (const auto& set : sets) blocks.push_back(block(std::span<const Index>(set)));
  impl_ = make_block_jacobi(n, std::move(sets), std::move(blocks), t0);
}

BlockJacobi::BlockJacobi(Index n, std::vector<std::vector<Index>> sets, std::vector<MatrixXc> blocks) {
  const auto t0 = Clock::now();
  check_partition(n, sets);
  impl_ = make_block_jacobi(n, std::move(sets), std::move(blocks), t0);
}

void BlockJacobi::apply(const MatrixXc& x, MatrixXc& y) const {
  const Impl& p = *impl_;
  require_rows(x, p.n, "BlockJacobi");
  MatrixXc out(x.rows(), x.cols());  // y may alias x
  const auto n_blocks = static_cast<std::ptrdiff_t>(p.sets.size());
  // Each block reads and writes its own rows only.
#ifdef SEAKEEP_WITH_OPENMP
  const bool parallel =
      n_blocks > 1 && static_cast<double>(p.lu_entries) * static_cast<double>(x.cols()) >= threaded_apply_work;
#pragma omp parallel for schedule(dynamic, 4) if (parallel)
#endif
  for (std::ptrdiff_t k = 0; k < n_blocks; ++k) {
    const auto& set = p.sets[static_cast<std::size_t>(k)];
    const auto size = static_cast<Index>(set.size());
    MatrixXc local(size, x.cols());
    for (Index i = 0; i < size; ++i) local.row(i) = x.row(set[static_cast<std::size_t>(i)]);
    const MatrixXc solved = p.lu[static_cast<std::size_t>(k)].solve(local);
    for (Index i = 0; i < size; ++i) out.row(set[static_cast<std::size_t>(i)]) = solved.row(i);
  }
  y = std::move(out);
}

LinearOperator BlockJacobi::linear_operator() const {
  return [self = *this](const MatrixXc& x, MatrixXc& y) { self.apply(x, y); };
}

Eigen::Index BlockJacobi::size() const { return impl_->n; }
std::size_t BlockJacobi::n_blocks() const { return impl_->sets.size(); }
const FactorizationReport& BlockJacobi::factorization() const { return impl_->report; }

std::vector<std::vector<Eigen::Index>> BlockJacobi::contiguous_sets(Index n, Index block_size) {
  SEAKEEP_REQUIRE(n >= 0, "BlockJacobi::contiguous_sets: size must be >= 0, got " << n);
  SEAKEEP_REQUIRE(block_size >= 1, "BlockJacobi::contiguous_sets: block size must be >= 1, got " << block_size);
  std::vector<std::vector<Index>> sets;
  for (Index first = 0; first < n; first += block_size) {
    std::vector<Index> set;
    for (Index i = first; i < std::min(n, first + block_size); ++i) set.push_back(i);
    sets.push_back(std::move(set));
  }
  return sets;
}

// ---------------------------------------------------------------------------------------------
// SparseLuPreconditioner

struct SparseLuPreconditioner::Impl {
  Eigen::SparseLU<SparseMatrixXc, Eigen::COLAMDOrdering<int>> lu;
  Eigen::Index n = 0;
  FactorizationReport report;
};

SparseLuPreconditioner::SparseLuPreconditioner(const SparseMatrixXc& s) {
  const auto t0 = Clock::now();
  require_square_finite(s, "SparseLuPreconditioner");
  auto impl = std::make_shared<Impl>();
  impl->n = s.rows();
  SparseMatrixXc a = s;
  a.makeCompressed();  // SparseLU needs compressed column storage
  impl->lu.analyzePattern(a);
  impl->lu.factorize(a);
  SEAKEEP_REQUIRE(impl->lu.info() == Eigen::Success,
                  "SparseLuPreconditioner: the factorization failed: " << impl->lu.lastErrorMessage());
  impl->report.factor_nonzeros = static_cast<std::int64_t>(impl->lu.nnzL()) + impl->lu.nnzU();
  // Values plus one row index each (supernodal L stores indices per supernode, so this is an
  // upper bound for L).
  impl->report.bytes = impl->report.factor_nonzeros *
                       static_cast<std::int64_t>(sizeof(std::complex<double>) + sizeof(int));
  impl->report.seconds = seconds_since(t0);
  impl_ = std::move(impl);
}

void SparseLuPreconditioner::apply(const MatrixXc& x, MatrixXc& y) const {
  require_rows(x, impl_->n, "SparseLuPreconditioner");
  MatrixXc out = impl_->lu.solve(x);  // y may alias x
  y = std::move(out);
}

LinearOperator SparseLuPreconditioner::linear_operator() const {
  return [self = *this](const MatrixXc& x, MatrixXc& y) { self.apply(x, y); };
}

Eigen::Index SparseLuPreconditioner::size() const { return impl_->n; }
const FactorizationReport& SparseLuPreconditioner::factorization() const { return impl_->report; }

// ---------------------------------------------------------------------------------------------
// IncompleteLutPreconditioner

struct IncompleteLutPreconditioner::Impl {
  detail::Ilut ilut;
  Eigen::Index n = 0;
  FactorizationReport report;
};

IncompleteLutPreconditioner::IncompleteLutPreconditioner(const SparseMatrixXc& s,
                                                         const IncompleteLutOptions& options) {
  const auto t0 = Clock::now();
  require_square_finite(s, "IncompleteLutPreconditioner");
  SEAKEEP_REQUIRE(std::isfinite(options.drop_tolerance) && options.drop_tolerance >= 0.0,
                  "IncompleteLutPreconditioner: drop_tolerance must be finite and >= 0, got "
                      << options.drop_tolerance);
  SEAKEEP_REQUIRE(options.fill_factor >= 1,
                  "IncompleteLutPreconditioner: fill_factor must be >= 1, got " << options.fill_factor);
  auto impl = std::make_shared<Impl>();
  impl->n = s.rows();
  impl->ilut.setDroptol(options.drop_tolerance);
  impl->ilut.setFillfactor(options.fill_factor);
  impl->ilut.compute(s);
  SEAKEEP_REQUIRE(impl->ilut.info() == Eigen::Success, "IncompleteLutPreconditioner: the factorization failed");
  impl->report.factor_nonzeros = static_cast<std::int64_t>(impl->ilut.factor_nonzeros());
  impl->report.bytes = impl->report.factor_nonzeros *
                       static_cast<std::int64_t>(sizeof(std::complex<double>) + sizeof(int));
  impl->report.seconds = seconds_since(t0);
  impl_ = std::move(impl);
}

void IncompleteLutPreconditioner::apply(const MatrixXc& x, MatrixXc& y) const {
  require_rows(x, impl_->n, "IncompleteLutPreconditioner");
  // The triangular solves are sequential within a column, so the columns (the right-hand sides
  // GMRES carries together) are split in one group per thread, each group solved in one sweep of
  // the factor; each column's arithmetic is the same on any count.
  MatrixXc out(x.rows(), x.cols());  // y may alias x
  const Eigen::Index n_columns = x.cols();
  Eigen::Index n_groups = 1;
#ifdef SEAKEEP_WITH_OPENMP
  if (static_cast<double>(impl_->report.factor_nonzeros) * static_cast<double>(n_columns) >= threaded_apply_work)
    n_groups = std::min<Eigen::Index>(n_columns, omp_get_max_threads());
#pragma omp parallel for schedule(static, 1) if (n_groups > 1)
#endif
  for (Eigen::Index g = 0; g < n_groups; ++g) {
    const Eigen::Index begin = g * n_columns / n_groups, end = (g + 1) * n_columns / n_groups;
    MatrixXc part;
    impl_->ilut.solve_columns(x.middleCols(begin, end - begin), part);
    out.middleCols(begin, end - begin) = part;
  }
  y = std::move(out);
}

LinearOperator IncompleteLutPreconditioner::linear_operator() const {
  return [self = *this](const MatrixXc& x, MatrixXc& y) { self.apply(x, y); };
}

Eigen::Index IncompleteLutPreconditioner::size() const { return impl_->n; }
const FactorizationReport& IncompleteLutPreconditioner::factorization() const { return impl_->report; }

}  // namespace seakeep::linalg
