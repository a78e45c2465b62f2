// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/linalg/two_level.hpp"

#include "seakeep/core/error.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <utility>

namespace seakeep::linalg {

namespace {

// Below this reciprocal condition estimate the coarse solve would amplify round-off past what a
// preconditioner can use (1e-12 leaves about four digits of a double).
constexpr double singular_rcond = 1e-12;

// y -= a c for a tall a (n x m) and a few columns c (m x r). Eigen's GEMM would pack a, the
// large operand, on every call (three passes over memory for a product that is memory bound);
// here each thread reads its rows of every column of a once, for all r columns.
void subtract_product(const MatrixXc& a, const MatrixXc& c, MatrixXc& y) {
  const Eigen::Index n = a.rows(), m = a.cols(), r = c.cols();
  constexpr Eigen::Index rows_per_task = 2048;
  const Eigen::Index n_tasks = (n + rows_per_task - 1) / rows_per_task;
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(static) if (n_tasks > 1 && double(n) * double(m) * double(r) > 1e6)
#endif
  for (Eigen::Index t = 0; t < n_tasks; ++t) {
    const Eigen::Index begin = t * rows_per_task, len = std::min(rows_per_task, n - begin);
    for (Eigen::Index j = 0; j < m; ++j) {
      const std::complex<double>* aj = a.data() + j * n + begin;
      for (Eigen::Index k = 0; k < r; ++k) {
        const std::complex<double> cjk = c(j, k);
        std::complex<double>* yk = y.data() + k * n + begin;
        const double cr = cjk.real(), ci = cjk.imag();
        for (Eigen::Index i = 0; i < len; ++i) {
          const double ar = aj[i].real(), ai = aj[i].imag();
          yk[i] -= std::complex<double>(ar * cr - ai * ci, ar * ci + ai * cr);
        }
      }
    }
  }
}

}  // namespace

struct TwoLevelPreconditioner::Impl {
  std::vector<Index> aggregate;
  Index m = 0;
  MatrixXc ap;
  Eigen::PartialPivLU<MatrixXc> coarse;
  LinearOperator smoother;
  FactorizationReport report;

  MatrixXc restrict_rows(const MatrixXc& x) const {
    MatrixXc out = MatrixXc::Zero(m, x.cols());
    for (Index j = 0; j < x.rows(); ++j) out.row(aggregate[static_cast<std::size_t>(j)]) += x.row(j);
    return out;
  }
};

TwoLevelPreconditioner::TwoLevelPreconditioner(std::vector<Index> aggregate, MatrixXc ap, LinearOperator smoother) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto n = static_cast<Index>(aggregate.size());
  const Index m = ap.cols();
  SEAKEEP_REQUIRE(ap.rows() == n, "two-level preconditioner: A P has " << ap.rows() << " rows for " << n << " unknowns");
  SEAKEEP_REQUIRE(m >= 1 && m <= n, "two-level preconditioner: " << m << " aggregates for " << n << " unknowns");
  SEAKEEP_REQUIRE(static_cast<bool>(smoother), "two-level preconditioner: no smoother");
  SEAKEEP_REQUIRE(ap.allFinite(), "two-level preconditioner: A P has non-finite entries");
  std::vector<int> members(static_cast<std::size_t>(m), 0);
  for (Index j = 0; j < n; ++j) {
    const Index a = aggregate[static_cast<std::size_t>(j)];
    SEAKEEP_REQUIRE(a >= 0 && a < m, "two-level preconditioner: unknown " << j << " in aggregate " << a
                                                                          << ", outside 0.." << m - 1);
    ++members[static_cast<std::size_t>(a)];
  }
  for (Index a = 0; a < m; ++a)
    SEAKEEP_REQUIRE(members[static_cast<std::size_t>(a)] > 0, "two-level preconditioner: aggregate " << a << " is empty");
  auto impl = std::make_shared<Impl>();
  impl->aggregate = std::move(aggregate);
  impl->m = m;
  impl->ap = std::move(ap);
  impl->smoother = std::move(smoother);
  impl->coarse.compute(impl->restrict_rows(impl->ap));
  const double rcond = impl->coarse.rcond();
  SEAKEEP_REQUIRE(rcond > singular_rcond, "two-level preconditioner: the coarse matrix P^T A P (" << m << " x " << m
                                              << ") is numerically singular (reciprocal condition " << rcond
                                              << "); use fewer or larger aggregates");
  impl->report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  impl->report.factor_nonzeros = m * m;
  impl->report.bytes = static_cast<std::int64_t>(sizeof(std::complex<double>)) * (m * m + n * m);
  impl_ = std::move(impl);
}

void TwoLevelPreconditioner::apply(const MatrixXc& x, MatrixXc& y) const {
  const Impl& p = *impl_;
  SEAKEEP_REQUIRE(x.rows() == static_cast<Index>(p.aggregate.size()),
                  "two-level preconditioner: a block of " << x.rows() << " rows for size " << p.aggregate.size());
  const MatrixXc c = p.coarse.solve(p.restrict_rows(x));
  MatrixXc left = x;  // y may alias x
  subtract_product(p.ap, c, left);
  p.smoother(left, y);
  for (Index j = 0; j < y.rows(); ++j) y.row(j) += c.row(p.aggregate[static_cast<std::size_t>(j)]);
}

LinearOperator TwoLevelPreconditioner::linear_operator() const {
  return [self = *this](const MatrixXc& x, MatrixXc& y) { self.apply(x, y); };
}

Eigen::Index TwoLevelPreconditioner::size() const { return static_cast<Index>(impl_->aggregate.size()); }
Eigen::Index TwoLevelPreconditioner::coarse_size() const { return impl_->m; }
const FactorizationReport& TwoLevelPreconditioner::factorization() const { return impl_->report; }

}  // namespace seakeep::linalg
