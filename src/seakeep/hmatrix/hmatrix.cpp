// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/hmatrix/hmatrix.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/hmatrix/block_product.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>

namespace seakeep::hmatrix {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Entries below this fraction of a component's largest near-field entry count as zero: the
// round-off of a kernel that vanishes identically (phi_z of a panel on z = 0 at a point on
// z = 0), which ACA would otherwise chase to full rank.
constexpr double negligible = 1e-13;

// A row of the block that ACA cannot pivot on (zero residual): tries before the component is
// taken as zero in the block.
constexpr int zero_row_tries = 3;

// y += a x through the tiled kernel (block_product.hpp): Eigen's GEMM would pack a, the large
// operand, on every call.
template <class A, class X, class Y>
void add_product(const A& a, const X& x, Y&& y) {
  add_block_product(a.data(), a.outerStride(), a.rows(), a.cols(), x.data(), x.outerStride(), x.cols(), y.data(),
                    y.outerStride());
}

// The rows and columns of one block, evaluated at most once for all components.
class CrossCache {
 public:
  CrossCache(std::span<const Index> rows, std::span<const Index> cols, int n_components, const BlockEntries& entries)
      : rows_(rows), cols_(cols), n_components_(n_components), entries_(entries) {}

  // Row a of the block for every component: n_components x n.
  const MatrixXd& row(Index a) {
    auto it = row_cache_.find(a);
    if (it != row_cache_.end()) return it->second;
    std::vector<MatrixXd> out(static_cast<std::size_t>(n_components_), MatrixXd(1, static_cast<Index>(cols_.size())));
    entries_(rows_.subspan(static_cast<std::size_t>(a), 1), cols_, out);
    MatrixXd r(n_components_, static_cast<Index>(cols_.size()));
    for (int c = 0; c < n_components_; ++c) r.row(c) = out[static_cast<std::size_t>(c)].row(0);
    evaluated_ += cols_.size();
    return row_cache_.emplace(a, std::move(r)).first->second;
  }
  // Column b for every component: m x n_components.
  const MatrixXd& col(Index b) {
    auto it = col_cache_.find(b);
    if (it != col_cache_.end()) return it->second;
    std::vector<MatrixXd> out(static_cast<std::size_t>(n_components_), MatrixXd(static_cast<Index>(rows_.size()), 1));
    entries_(rows_, cols_.subspan(static_cast<std::size_t>(b), 1), out);
    MatrixXd r(static_cast<Index>(rows_.size()), n_components_);
    for (int c = 0; c < n_components_; ++c) r.col(c) = out[static_cast<std::size_t>(c)].col(0);
    evaluated_ += rows_.size();
    return col_cache_.emplace(b, std::move(r)).first->second;
  }
  [[nodiscard]] std::size_t evaluated() const { return evaluated_; }

 private:
  std::span<const Index> rows_, cols_;
  int n_components_;
  const BlockEntries& entries_;
  std::map<Index, MatrixXd> row_cache_, col_cache_;
  std::size_t evaluated_ = 0;
};

struct LowRank {
  MatrixXd u, v;  // m x k, k x n
  bool converged = false;
};

// ACA with partial pivoting (Bebendorf 2008, alg. 3.9) of component c: stops when the last cross
// is below tolerance x the estimated norm of the approximation, or below the absolute floor.
LowRank aca(CrossCache& cache, int c, Index m, Index n, double tolerance, double floor, Index max_rank) {
  std::vector<VectorXd> us, vs;
  std::vector<bool> used(static_cast<std::size_t>(m), false);
  double norm2 = 0.0;
  Index a = 0;
  int zero_tries = 0;
  LowRank out;
  auto next_unused = [&](Index from) -> Index {
    for (Index s = 0; s < m; ++s) {
      const Index i = (from + s) % m;
      if (!used[static_cast<std::size_t>(i)]) return i;
    }
    return -1;
  };
  while (static_cast<Index>(us.size()) < max_rank) {
    VectorXd v = cache.row(a).row(c).transpose();
    for (std::size_t l = 0; l < us.size(); ++l) v -= us[l](a) * vs[l];
    used[static_cast<std::size_t>(a)] = true;
    Index j = 0;
    const double pivot = v.cwiseAbs().maxCoeff(&j);
    if (pivot <= floor) {
      // Nothing left in this row: try rows further on before calling the residual zero.
      if (++zero_tries >= zero_row_tries || (a = next_unused(a + m / zero_row_tries + 1)) < 0) {
        out.converged = true;
        break;
      }
      continue;
    }
    v /= v(j);
    VectorXd u = cache.col(j).col(c);
    for (std::size_t l = 0; l < us.size(); ++l) u -= vs[l](j) * us[l];
    double cross = 0.0;
    for (std::size_t l = 0; l < us.size(); ++l) cross += u.dot(us[l]) * v.dot(vs[l]);
    const double step = u.norm() * v.norm();
    norm2 += 2.0 * cross + step * step;
    us.push_back(std::move(u));
    vs.push_back(std::move(v));
    if (step <= tolerance * std::sqrt(std::max(norm2, 0.0)) || step <= floor * std::sqrt(double(m) * double(n))) {
      out.converged = true;
      break;
    }
    // Next pivot row: the largest entry of the new column among the unused rows.
    Index best = -1;
    double largest = -1.0;
    const VectorXd& last = us.back();
    for (Index i = 0; i < m; ++i)
      if (!used[static_cast<std::size_t>(i)] && std::abs(last(i)) > largest) {
        largest = std::abs(last(i));
        best = i;
      }
    if (best < 0) {
      out.converged = true;
      break;
    }
    a = best;
  }
  const auto k = static_cast<Index>(us.size());
  out.u.resize(m, k);
  out.v.resize(k, n);
  for (Index l = 0; l < k; ++l) {
    out.u.col(l) = us[static_cast<std::size_t>(l)];
    out.v.row(l) = vs[static_cast<std::size_t>(l)].transpose();
  }
  return out;
}

// Recompression of u v to the smallest rank with relative Frobenius error <= tolerance.
void recompress(LowRank& f, double tolerance) {
  const Index k = f.u.cols();
  if (k <= 1) return;
  const Eigen::HouseholderQR<MatrixXd> qu(f.u);
  const MatrixXd vt = f.v.transpose();
  const Eigen::HouseholderQR<MatrixXd> qv(vt);
  const MatrixXd ru = qu.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  const MatrixXd rv = qv.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<MatrixXd> svd(ru * rv.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const VectorXd& s = svd.singularValues();
  const double total2 = s.squaredNorm();
  Index keep = k;
  double tail2 = 0.0;
  while (keep > 1 && tail2 + s(keep - 1) * s(keep - 1) <= tolerance * tolerance * total2) {
    tail2 += s(keep - 1) * s(keep - 1);
    --keep;
  }
  const MatrixXd q_u = qu.householderQ() * MatrixXd::Identity(f.u.rows(), k);
  const MatrixXd q_v = qv.householderQ() * MatrixXd::Identity(vt.rows(), k);
  f.u = q_u * (svd.matrixU().leftCols(keep) * s.head(keep).asDiagonal());
  f.v = (q_v * svd.matrixV().leftCols(keep)).transpose();
}

}  // namespace

HMatrix::HMatrix(const ClusterTree& rows, const ClusterTree& cols, int n_components, const BlockEntries& entries,
                 const HMatrixOptions& options)
    : n_components_(n_components), options_(options), row_order_(rows.order()), col_order_(cols.order()) {
  SEAKEEP_REQUIRE(n_components >= 1, "a hierarchical matrix needs at least one component, got " << n_components);
  SEAKEEP_REQUIRE(options.tolerance > 0.0 && options.tolerance < 1.0 && options.eta > 0.0,
                  "hierarchical matrix: tolerance must lie in (0, 1) and eta be > 0, got " << options.tolerance << " and "
                                                                                            << options.eta);
  partition(rows, cols, 0, 0);

  const auto nc = static_cast<std::size_t>(n_components_);
  auto positions = [](const std::vector<Index>& order, std::size_t begin, std::size_t end) {
    return std::span<const Index>(order.data() + begin, end - begin);
  };
  auto fill_dense = [&](Block& b) -> std::size_t {
    const auto m = static_cast<Index>(b.row_end - b.row_begin), n = static_cast<Index>(b.col_end - b.col_begin);
    b.low_rank = false;
    b.u.assign(nc, MatrixXd(m, n));
    b.v.clear();
    entries(positions(row_order_, b.row_begin, b.row_end), positions(col_order_, b.col_begin, b.col_end), b.u);
    return static_cast<std::size_t>(m * n);
  };
  std::vector<std::size_t> evaluated(blocks_.size(), 0);

  // The near field first: its largest entries set the scale below which a component is zero.
  const auto n_blocks = static_cast<std::ptrdiff_t>(blocks_.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::ptrdiff_t i = 0; i < n_blocks; ++i)
    if (!blocks_[static_cast<std::size_t>(i)].low_rank) evaluated[static_cast<std::size_t>(i)] = fill_dense(blocks_[static_cast<std::size_t>(i)]);
  std::vector<double> scale(nc, 0.0);
  for (const Block& b : blocks_)
    if (!b.low_rank)
      for (std::size_t c = 0; c < nc; ++c) scale[c] = std::max(scale[c], b.u[c].cwiseAbs().maxCoeff());
  if (options_.single_precision)
    for (Block& b : blocks_)
      if (!b.low_rank) b.to_single();

  // Exceptions must not leave an OpenMP region: the first is kept and rethrown.
  std::exception_ptr failure;
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::ptrdiff_t i = 0; i < n_blocks; ++i) {
    Block& b = blocks_[static_cast<std::size_t>(i)];
    if (!b.low_rank) continue;
    try {
      const auto m = static_cast<Index>(b.row_end - b.row_begin), n = static_cast<Index>(b.col_end - b.col_begin);
      CrossCache cache(positions(row_order_, b.row_begin, b.row_end), positions(col_order_, b.col_begin, b.col_end),
                       n_components_, entries);
      const Index max_rank = std::min(m, n) / 2;
      std::vector<LowRank> factors;
      bool ok = true;
      for (std::size_t c = 0; c < nc && ok; ++c) {
        factors.push_back(aca(cache, static_cast<int>(c), m, n, options_.tolerance, negligible * scale[c], max_rank));
        ok = factors.back().converged;
      }
      evaluated[static_cast<std::size_t>(i)] = cache.evaluated();
      if (!ok) {
        // Not low rank at this size after all: stored dense.
        evaluated[static_cast<std::size_t>(i)] += fill_dense(b);
        if (options_.single_precision) b.to_single();
        continue;
      }
      b.u.resize(nc);
      b.v.resize(nc);
      for (std::size_t c = 0; c < nc; ++c) {
        recompress(factors[c], options_.tolerance);
        b.u[c] = std::move(factors[c].u);
        b.v[c] = std::move(factors[c].v);
      }
      if (options_.single_precision) b.to_single();
    } catch (...) {
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp critical(seakeep_hmatrix_failure)
#endif
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);

  // Statistics, and the blocks over each row leaf for apply().
  std::size_t rank_sum = 0;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    stats_.evaluated_entries += evaluated[i];
    if (b.low_rank) {
      ++stats_.low_rank_blocks;
      for (std::size_t c = 0; c < nc; ++c) {
        const auto rank = static_cast<std::size_t>(with_u(b, c, [](const auto& u) { return u.cols(); }));
        stats_.low_rank_entries += rank * (b.row_end - b.row_begin + b.col_end - b.col_begin);
        stats_.max_rank = std::max(stats_.max_rank, rank);
        rank_sum += rank;
      }
    } else {
      ++stats_.dense_blocks;
      stats_.dense_entries += nc * (b.row_end - b.row_begin) * (b.col_end - b.col_begin);
    }
  }
  stats_.entry_bytes = options_.single_precision ? sizeof(float) : sizeof(double);
  stats_.mean_rank = stats_.low_rank_blocks ? double(rank_sum) / double(stats_.low_rank_blocks * nc) : 0.0;
  stats_.compression = double(stats_.dense_entries + stats_.low_rank_entries) /
                       (double(nc) * double(row_order_.size()) * double(col_order_.size()));
  for (const auto& node : rows.nodes())
    if (node.is_leaf()) row_leaves_.emplace_back(node.begin, node.end);
  std::sort(row_leaves_.begin(), row_leaves_.end());
  leaf_blocks_.resize(row_leaves_.size());
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    auto first = std::lower_bound(row_leaves_.begin(), row_leaves_.end(), std::make_pair(b.row_begin, std::size_t{0}));
    for (auto it = first; it != row_leaves_.end() && it->first < b.row_end; ++it)
      leaf_blocks_[static_cast<std::size_t>(it - row_leaves_.begin())].push_back(i);
  }
}

void HMatrix::partition(const ClusterTree& rows, const ClusterTree& cols, int r, int c) {
  const ClusterNode& rn = rows.nodes()[static_cast<std::size_t>(r)];
  const ClusterNode& cn = cols.nodes()[static_cast<std::size_t>(c)];
  const double distance = rn.box.distance(cn.box);
  const bool admissible = distance > 0.0 && std::min(rn.box.diameter(), cn.box.diameter()) <= options_.eta * distance;
  const bool large = rn.size() >= options_.min_low_rank_size && cn.size() >= options_.min_low_rank_size;
  if ((admissible && large) || (rn.is_leaf() && cn.is_leaf()) || (admissible && (rn.is_leaf() || cn.is_leaf()))) {
    blocks_.push_back({rn.begin, rn.end, cn.begin, cn.end, admissible && large, {}, {}, {}, {}});
    return;
  }
  // Split the side that can be split (both when both can).
  if (rn.is_leaf()) {
    partition(rows, cols, r, cn.first_child);
    partition(rows, cols, r, cn.first_child + 1);
  } else if (cn.is_leaf()) {
    partition(rows, cols, rn.first_child, c);
    partition(rows, cols, rn.first_child + 1, c);
  } else {
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) partition(rows, cols, rn.first_child + i, cn.first_child + j);
  }
}

template <class F>
void HMatrix::for_each_leaf_block(F&& f) const {
  const auto n_leaves = static_cast<std::ptrdiff_t>(row_leaves_.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 2)
#endif
  for (std::ptrdiff_t l = 0; l < n_leaves; ++l) {
    const auto [begin, end] = row_leaves_[static_cast<std::size_t>(l)];
    const auto len = static_cast<Index>(end - begin);
    for (const std::size_t i : leaf_blocks_[static_cast<std::size_t>(l)])
      f(begin, len, i, static_cast<Index>(begin - blocks_[i].row_begin));
  }
}

void HMatrix::apply(const MatrixXd& x, std::vector<MatrixXd>& y) const {
  const std::vector<const MatrixXd*> all(static_cast<std::size_t>(n_components_), &x);
  apply(all, y);
}

void HMatrix::apply(std::span<const MatrixXd* const> x, std::vector<MatrixXd>& y) const {
  const auto nc = static_cast<std::size_t>(n_components_);
  SEAKEEP_REQUIRE(x.size() == nc, "hierarchical matrix apply: " << x.size() << " inputs for " << nc << " components");
  Index r = -1;
  for (const MatrixXd* xc : x)
    if (xc) {
      SEAKEEP_REQUIRE(xc->rows() == n_cols() && (r < 0 || xc->cols() == r),
                      "hierarchical matrix apply: x has " << xc->rows() << " x " << xc->cols() << ", the matrix "
                                                          << n_cols() << " columns");
      r = xc->cols();
    }
  y.assign(nc, MatrixXd());
  if (r < 0) return;
  // Inputs in the column tree's order (the same matrix is permuted once).
  std::vector<MatrixXd> permuted;
  std::vector<const MatrixXd*> xp(nc, nullptr);
  permuted.reserve(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    if (!x[c]) continue;
    for (std::size_t d = 0; d < c && !xp[c]; ++d)
      if (x[d] == x[c]) xp[c] = xp[d];
    if (xp[c]) continue;
    MatrixXd p(n_cols(), r);
    for (Index k = 0; k < n_cols(); ++k) p.row(k) = x[c]->row(col_order_[static_cast<std::size_t>(k)]);
    permuted.push_back(std::move(p));
    xp[c] = &permuted.back();
  }
  // V x of every low-rank block (all in one buffer, not one allocation per block), then each row
  // leaf sums its blocks in a fixed order.
  std::vector<std::size_t> vx_offset(blocks_.size() * nc, 0);
  std::size_t vx_size = 0;
  for (std::size_t i = 0; i < blocks_.size(); ++i)
    if (blocks_[i].low_rank)
      for (std::size_t c = 0; c < nc; ++c)
        if (xp[c]) {
          vx_offset[i * nc + c] = vx_size;
          vx_size += static_cast<std::size_t>(with_v(blocks_[i], c, [](const auto& v) { return v.rows(); }) * r);
        }
  // Kept per thread between calls: at N ~ 50 000 the buffer is ~40 MB, above malloc's largest
  // mmap threshold, and a fresh one would cost its page faults on every product.
  // (The OpenMP threads below see the calling thread's buffer through this pointer.)
  static thread_local std::vector<double> workspace;
  workspace.assign(vx_size, 0.0);
  double* const vx = workspace.data();
  auto vx_of = [&](std::size_t i, std::size_t c, Index rank) {
    return Eigen::Map<MatrixXd>(vx + vx_offset[i * nc + c], rank, r);
  };
  const auto n_blocks = static_cast<std::ptrdiff_t>(blocks_.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 4)
#endif
  for (std::ptrdiff_t i = 0; i < n_blocks; ++i) {
    const Block& b = blocks_[static_cast<std::size_t>(i)];
    if (!b.low_rank) continue;
    for (std::size_t c = 0; c < nc; ++c)
      if (xp[c])
        with_v(b, c, [&](const auto& v) {
          add_product(v, xp[c]->middleRows(static_cast<Index>(b.col_begin), static_cast<Index>(b.col_end - b.col_begin)),
                      vx_of(static_cast<std::size_t>(i), c, v.rows()));
        });
  }
  std::vector<MatrixXd> yp(nc);
  for (std::size_t c = 0; c < nc; ++c)
    if (xp[c]) yp[c] = MatrixXd::Zero(n_rows(), r);
  for_each_leaf_block([&](std::size_t begin, Index len, std::size_t i, Index offset) {
    const Block& b = blocks_[i];
    for (std::size_t c = 0; c < nc; ++c) {
      if (!xp[c]) continue;
      auto target = yp[c].middleRows(static_cast<Index>(begin), len);
      with_u(b, c, [&](const auto& u) {
        if (b.low_rank)
          add_product(u.middleRows(offset, len), vx_of(i, c, u.cols()), target);
        else
          add_product(u.middleRows(offset, len),
                      xp[c]->middleRows(static_cast<Index>(b.col_begin), static_cast<Index>(b.col_end - b.col_begin)),
                      target);
      });
    }
  });
  for (std::size_t c = 0; c < nc; ++c) {
    if (!xp[c]) continue;
    y[c].resize(n_rows(), r);
    for (Index p = 0; p < n_rows(); ++p) y[c].row(row_order_[static_cast<std::size_t>(p)]) = yp[c].row(p);
  }
}

void HMatrix::multiply_aggregated(std::span<const Index> aggregate, Index n_aggregates, std::span<const int> components,
                                  std::vector<MatrixXd>& out) const {
  SEAKEEP_REQUIRE(static_cast<Index>(aggregate.size()) == n_cols(),
                  "aggregated product: an aggregate map of " << aggregate.size() << " columns for " << n_cols());
  SEAKEEP_REQUIRE(n_aggregates >= 1, "aggregated product: " << n_aggregates << " aggregates");
  for (const Index a : aggregate)
    SEAKEEP_REQUIRE(a >= 0 && a < n_aggregates, "aggregated product: aggregate " << a << " outside 0.." << n_aggregates - 1);
  for (const int c : components)
    SEAKEEP_REQUIRE(c >= 0 && c < n_components_, "aggregated product: component " << c << " of " << n_components_);
  const std::size_t nk = components.size();
  // Per block: the aggregates its columns touch (local numbering), and for a low-rank block V P.
  struct Local {
    std::vector<Index> aggregates;  // local -> global aggregate
    std::vector<Index> column_slot; // block column -> local aggregate
    std::vector<MatrixXd> vp;       // per listed component: k x n_local (low rank only)
  };
  std::vector<Local> local(blocks_.size());
  const auto n_blocks = static_cast<std::ptrdiff_t>(blocks_.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 4)
#endif
  for (std::ptrdiff_t i = 0; i < n_blocks; ++i) {
    const Block& b = blocks_[static_cast<std::size_t>(i)];
    Local& l = local[static_cast<std::size_t>(i)];
    std::map<Index, Index> slot;
    for (std::size_t j = b.col_begin; j < b.col_end; ++j) {
      const Index a = aggregate[static_cast<std::size_t>(col_order_[j])];
      const auto [it, added] = slot.emplace(a, static_cast<Index>(l.aggregates.size()));
      if (added) l.aggregates.push_back(a);
      l.column_slot.push_back(it->second);
    }
    if (!b.low_rank) continue;
    const auto n_local = static_cast<Index>(l.aggregates.size());
    l.vp.resize(nk);
    for (std::size_t k = 0; k < nk; ++k) {
      with_v(b, static_cast<std::size_t>(components[k]), [&](const auto& v) {
        l.vp[k] = MatrixXd::Zero(v.rows(), n_local);
        for (Index j = 0; j < v.cols(); ++j)
          l.vp[k].col(l.column_slot[static_cast<std::size_t>(j)]) += v.col(j).template cast<double>();
      });
    }
  }
  out.assign(nk, MatrixXd());
  for (auto& o : out) o = MatrixXd::Zero(n_rows(), n_aggregates);
  // Each row leaf owns its rows of out: no two threads write the same entry.
  for_each_leaf_block([&](std::size_t begin, Index len, std::size_t i, Index offset) {
    const Block& b = blocks_[i];
    const Local& l = local[i];
    for (std::size_t k = 0; k < nk; ++k) {
      MatrixXd t;
      with_u(b, static_cast<std::size_t>(components[k]), [&](const auto& u) {
        if (b.low_rank) {
          t.noalias() = u.middleRows(offset, len).template cast<double>() * l.vp[k];
        } else {
          t = MatrixXd::Zero(len, static_cast<Index>(l.aggregates.size()));
          for (Index j = 0; j < u.cols(); ++j)
            t.col(l.column_slot[static_cast<std::size_t>(j)]) += u.col(j).segment(offset, len).template cast<double>();
        }
      });
      for (Index s = 0; s < t.cols(); ++s) {
        const Index a = l.aggregates[static_cast<std::size_t>(s)];
        for (Index p = 0; p < len; ++p) out[k](row_order_[begin + static_cast<std::size_t>(p)], a) += t(p, s);
      }
    }
  });
}

MatrixXd HMatrix::to_dense(int component) const {
  SEAKEEP_REQUIRE(component >= 0 && component < n_components_, "component " << component << " of " << n_components_);
  const auto c = static_cast<std::size_t>(component);
  MatrixXd out(n_rows(), n_cols());
  for (const Block& b : blocks_) {
    const MatrixXd u = with_u(b, c, [](const auto& f) { return MatrixXd(f.template cast<double>()); });
    const MatrixXd block = b.low_rank ? MatrixXd(u * with_v(b, c, [](const auto& f) { return MatrixXd(f.template cast<double>()); }))
                                      : u;
    for (std::size_t i = b.row_begin; i < b.row_end; ++i)
      for (std::size_t j = b.col_begin; j < b.col_end; ++j)
        out(row_order_[i], col_order_[j]) = block(static_cast<Index>(i - b.row_begin), static_cast<Index>(j - b.col_begin));
  }
  return out;
}

void HMatrix::for_each_dense_block(
    const std::function<void(std::span<const Index>, std::span<const Index>, std::span<const MatrixXd>)>& f) const {
  std::vector<MatrixXd> widened;
  for (const Block& b : blocks_) {
    if (b.low_rank) continue;
    if (!b.uf.empty()) {
      widened.clear();
      for (const auto& u : b.uf) widened.emplace_back(u.cast<double>());
    }
    f(std::span<const Index>(row_order_.data() + b.row_begin, b.row_end - b.row_begin),
      std::span<const Index>(col_order_.data() + b.col_begin, b.col_end - b.col_begin), b.uf.empty() ? b.u : widened);
  }
}

void HMatrix::Block::to_single() {
  for (const auto& f : u) uf.emplace_back(f.cast<float>());
  for (const auto& f : v) vf.emplace_back(f.cast<float>());
  std::vector<MatrixXd>().swap(u);
  std::vector<MatrixXd>().swap(v);
}

}  // namespace seakeep::hmatrix
