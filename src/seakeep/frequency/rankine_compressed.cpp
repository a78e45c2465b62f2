// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The compressed path of RankineSolver (LinearSolverKind::compressed): the influence blocks as
/// hierarchical matrices, the system applied matrix-free as the same linear combination of
/// blocks as RankineSolver::system() builds densely, and block GMRES preconditioned by the
/// factored near field (with the far-field tail of its second-derivative blocks), optionally under
/// a Galerkin coarse level, or by block Jacobi. docs/theory/fast-solvers.md.

#include "seakeep/core/error.hpp"
#include "seakeep/frequency/compressed_influence.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hmatrix/cluster_tree.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/linalg/block_gmres.hpp"
#include "seakeep/linalg/gmres.hpp"
#include "seakeep/linalg/preconditioners.hpp"
#include "seakeep/linalg/two_level.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

namespace seakeep::frequency {

namespace {

using Complex = std::complex<double>;
using Clock = std::chrono::steady_clock;
using Eigen::Index;
using influence::Quantity;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The free-surface blocks in the column order of surface_coefficients().
constexpr std::array<Quantity, 7> surface_blocks{Quantity::velocity_z, Quantity::potential,   Quantity::velocity_x,
                                                 Quantity::velocity_y, Quantity::gradient_xx, Quantity::gradient_xy,
                                                 Quantity::gradient_yy};

}  // namespace

std::size_t RankineSolver::influence_bytes() const {
  // The compressed blocks and the preconditioner's stored near-field entries.
  if (compressed_)
    return compressed_->bytes() + 8 * static_cast<std::size_t>(near_hull_.values.size() + near_surface_.values.size()) +
           16 * (near_hull_.rows.size() + near_surface_.rows.size());
  std::size_t doubles = 0;
  for (const Parity& p : parity_) {
    doubles += static_cast<std::size_t>(p.hull_kn.size() + p.hull_k0.size());
    for (const auto& m : p.hull_k1) doubles += static_cast<std::size_t>(m.size());
    for (const auto* m : {&p.fs_k0, &p.fs_k1x, &p.fs_k1y, &p.fs_k1z, &p.fs_k2xx, &p.fs_k2xy, &p.fs_k2yy})
      doubles += static_cast<std::size_t>(m->size());
  }
  return 8 * doubles;
}

void RankineSolver::build_compressed(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                                     bool gradient) {
  const LinearSolverOptions& o = linear_options_;
  SEAKEEP_REQUIRE(o.compression_tolerance > 0.0 && o.compression_tolerance < 1e-2 && o.eta > 0.0 && o.leaf_size >= 4 &&
                      o.gmres_tolerance > 0.0 && o.gmres_tolerance < 1.0 && o.gmres_restart > 0 &&
                      o.gmres_max_iterations > 0 && o.preconditioner_block >= 1 && std::isfinite(o.coarse_spacing) &&
                      o.coarse_spacing >= 0.0,
                  "compressed solver options out of range: tolerance " << o.compression_tolerance << " (0..1e-2), eta "
                      << o.eta << ", leaf size " << o.leaf_size << " (>= 4), GMRES tolerance " << o.gmres_tolerance
                      << ", restart " << o.gmres_restart << ", iterations " << o.gmres_max_iterations
                      << ", coarse spacing " << o.coarse_spacing << " [m] (>= 0; 0: no coarse level)");
  influence::TargetSet hull_targets = hull_collocation_ == HullCollocation::panel_average
                                          ? influence::panel_average_targets(hull)
                                          : influence::point_targets(hull_points_, hull_normal_vectors_);
  compressed_ = std::make_shared<const CompressedInfluence>(
      hull, grid.mesh(), std::move(hull_targets), surface_points_, gradient, lateral_flow_,
      hmatrix::HMatrixOptions{.tolerance = o.compression_tolerance,
                              .eta = o.eta,
                              .min_low_rank_size = 16,
                              .single_precision = o.single_precision_blocks()},
      o.leaf_size);

  if (o.preconditioner != Preconditioner::block_jacobi)
    collect_near_field();
  else
    collect_groups();
  if (o.coarse_spacing > 0.0) aggregate_unknowns(o.coarse_spacing);
}

void RankineSolver::aggregate_unknowns(double spacing) {
  // Hull panels stay single (the body condition's rows); free-surface panels go to the square
  // cell of the (x, y) lattice of the given spacing that holds their centre.
  const std::vector<hmatrix::Box> boxes = compressed_->column_boxes();
  aggregate_.assign(boxes.size(), -1);
  Index next = 0;
  for (std::size_t j = 0; j < n_hull_; ++j) aggregate_[j] = next++;
  std::map<std::pair<long, long>, Index> cells;
  for (std::size_t j = n_hull_; j < boxes.size(); ++j) {
    const Vec3 c = boxes[j].center();
    const std::pair<long, long> key{std::lround(std::floor(c.x() / spacing)), std::lround(std::floor(c.y() / spacing))};
    const auto [it, added] = cells.emplace(key, next);
    if (added) ++next;
    aggregate_[j] = it->second;
  }
  n_aggregates_ = next;
}

RankineSolver::MatrixXc RankineSolver::coarse_product(const Parity& p,
                                                      const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient,
                                                      std::span<const int> used, std::span<const Quantity> which) const {
  const auto nb = static_cast<Index>(n_hull_);
  const auto nf = static_cast<Index>(n_fs_);
  MatrixXc ap(nb + nf, n_aggregates_);
  std::vector<Eigen::MatrixXd> k;
  const std::array<int, 1> kn{compressed_->hull_component(p.index, Quantity::normal_velocity)};
  compressed_->hull_matrix().multiply_aggregated(aggregate_, n_aggregates_, kn, k);
  ap.topRows(nb) = k[0].cast<Complex>();
  ap.bottomRows(nf).setZero();
  // One component at a time: each is n_points x aggregates of doubles.
  for (std::size_t u = 0; u < used.size(); ++u) {
    const std::array<int, 1> component{compressed_->surface_component(p.index, which[u])};
    compressed_->surface_matrix().multiply_aggregated(aggregate_, n_aggregates_, component, k);
    for (Index r = 0; r < nf; ++r)
      ap.row(nb + r) += coefficient(r, used[u]) * k[0].row(static_cast<Index>(row_point_[static_cast<std::size_t>(r)]));
  }
  return ap;
}

void RankineSolver::collect_near_field() {
  const std::vector<hmatrix::Box> boxes = compressed_->column_boxes();
  std::vector<Index> point_row(surface_points_.size(), -1);  // free-surface point -> its row
  for (std::size_t r = 0; r < n_fs_; ++r) point_row[row_point_[r]] = static_cast<Index>(r);
  const double radius = linear_options_.near_field_radius;
  auto collect = [&](const hmatrix::HMatrix& h, bool hull_rows, NearField& out) {
    std::vector<double> values;
    h.for_each_dense_block([&](std::span<const Index> rows, std::span<const Index> cols,
                               std::span<const Eigen::MatrixXd> blocks) {
      for (std::size_t a = 0; a < rows.size(); ++a) {
        const auto t = static_cast<std::size_t>(rows[a]);
        const Index row = hull_rows ? rows[a] : point_row[t];
        if (row < 0) continue;
        const Vec3& x = hull_rows ? hull_points_[t] : surface_points_[t];
        for (std::size_t b = 0; b < cols.size(); ++b) {
          const hmatrix::Box& box = boxes[static_cast<std::size_t>(cols[b])];
          if ((x - box.center()).norm() > radius * box.diameter()) continue;
          out.rows.push_back(row);
          out.cols.push_back(cols[b]);
          for (const auto& k : blocks) values.push_back(k(static_cast<Index>(a), static_cast<Index>(b)));
        }
      }
    });
    const auto nc = static_cast<Index>(h.n_components());
    out.values = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        values.data(), static_cast<Index>(out.rows.size()), nc);
  };
  collect(compressed_->hull_matrix(), true, near_hull_);
  collect(compressed_->surface_matrix(), false, near_surface_);
  if (linear_options_.near_field_tail) collect_near_field_tail();
}

void RankineSolver::collect_near_field_tail() {
  // The truncation of d2(1/r) at the near-field radius R shifts its symbol by a constant ~ 1/R
  // for waves longer than R: at fine spacing that shift is as large as g / U^2 and the truncated
  // operator has near-null modes (for a random vector |S^-1 v| grew from 1 at N = 5 020 to 1e7
  // at 49 400). Its far-field row sum spread over the near free-surface columns removes that shift
  // on the long waves and cancels on the short ones. The sums do not depend on the frequency.
  const auto nb = static_cast<Index>(n_hull_);
  const auto nf = static_cast<Index>(n_fs_);
  const hmatrix::HMatrix& h = compressed_->surface_matrix();
  near_surface_.tail = Eigen::MatrixXd::Zero(nf, h.n_components());
  Eigen::VectorXd columns = Eigen::VectorXd::Zero(nf);  // near free-surface columns per row
  for (std::size_t k = 0; k < near_surface_.rows.size(); ++k)
    if (near_surface_.cols[k] >= nb) columns(near_surface_.rows[k]) += 1.0;
  // Row sums of every second-derivative component of both parities, in one product.
  const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(h.n_cols(), 1);
  std::vector<const Eigen::MatrixXd*> x(static_cast<std::size_t>(h.n_components()), nullptr);
  std::vector<int> tails;
  for (const Quantity q : {Quantity::gradient_xx, Quantity::gradient_xy, Quantity::gradient_yy})
    if (compressed_->has(q))
      for (int parity = 0; parity < 2; ++parity) {
        tails.push_back(compressed_->surface_component(parity, q));
        x[static_cast<std::size_t>(tails.back())] = &ones;
      }
  if (tails.empty()) return;
  std::vector<Eigen::MatrixXd> full;
  h.apply(x, full);
  for (const int c : tails) {
    Eigen::VectorXd near = Eigen::VectorXd::Zero(nf);
    for (std::size_t k = 0; k < near_surface_.rows.size(); ++k)
      near(near_surface_.rows[k]) += near_surface_.values(static_cast<Index>(k), c);
    for (Index r = 0; r < nf; ++r)
      if (columns(r) > 0.0)
        near_surface_.tail(r, c) =
            (full[static_cast<std::size_t>(c)](static_cast<Index>(row_point_[static_cast<std::size_t>(r)]), 0) - near(r)) /
            columns(r);
  }
}

void RankineSolver::collect_groups() {
  // Block-Jacobi groups: the leaves of a cluster tree of the unknowns' panels, with the exact
  // entries of their diagonal blocks kept for every frequency (only the coefficients change).
  const hmatrix::ClusterTree tree(compressed_->column_boxes(), linear_options_.preconditioner_block);
  for (const auto& node : tree.nodes()) {
    if (!node.is_leaf()) continue;
    // Hull unknowns first, so the group's rows split into hull and free-surface rows.
    PreconditionerGroup g;
    for (std::size_t k = node.begin; k < node.end; ++k)
      if (tree.order()[k] < static_cast<Index>(n_hull_)) g.unknowns.push_back(tree.order()[k]);
    g.n_hull = static_cast<Index>(g.unknowns.size());
    for (std::size_t k = node.begin; k < node.end; ++k)
      if (tree.order()[k] >= static_cast<Index>(n_hull_)) g.unknowns.push_back(tree.order()[k]);
    groups_.push_back(std::move(g));
  }
  const auto n_groups = static_cast<std::ptrdiff_t>(groups_.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::ptrdiff_t k = 0; k < n_groups; ++k) {
    PreconditionerGroup& g = groups_[static_cast<std::size_t>(k)];
    const std::span<const Index> cols(g.unknowns);
    const std::span<const Index> hull_rows(g.unknowns.data(), static_cast<std::size_t>(g.n_hull));
    std::vector<Index> points;
    for (std::size_t i = static_cast<std::size_t>(g.n_hull); i < g.unknowns.size(); ++i)
      points.push_back(static_cast<Index>(row_point_[static_cast<std::size_t>(g.unknowns[i]) - n_hull_]));
    if (!hull_rows.empty()) compressed_->hull_entries(hull_rows, cols, g.hull);
    if (!points.empty()) compressed_->surface_entries(points, cols, g.surface);
  }
}

RankineSolver::MatrixXc RankineSolver::solve_compressed(const Parity& p,
                                                        const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient,
                                                        const MatrixXc& rhs, PhaseTimings& timings,
                                                        LinearSolveReport& report) const {
  const auto nb = static_cast<Index>(n_hull_);
  const auto nf = static_cast<Index>(n_fs_);
  const Index n = nb + nf;
  // The blocks this surface condition uses (K2 only at speed, the y blocks only with lateral flow).
  std::vector<int> used;
  std::vector<Quantity> which;
  for (int b = 0; b < 7; ++b)
    if (compressed_->has(surface_blocks[static_cast<std::size_t>(b)]) && !coefficient.col(b).isZero(0.0)) {
      used.push_back(b);
      which.push_back(surface_blocks[static_cast<std::size_t>(b)]);
    }
  constexpr std::array<Quantity, 1> normal{Quantity::normal_velocity};
  const linalg::LinearOperator a = [&](const MatrixXc& x, MatrixXc& y) {
    y.resize(n, x.cols());
    y.topRows(nb) = compressed_->hull_products(p.index, normal, x)[0];
    const std::vector<MatrixXc> k = compressed_->surface_products(p.index, which, x);
    y.bottomRows(nf).setZero();
    for (std::size_t u = 0; u < used.size(); ++u)
      for (Index r = 0; r < nf; ++r)
        y.row(nb + r) += coefficient(r, used[u]) * k[u].row(static_cast<Index>(row_point_[static_cast<std::size_t>(r)]));
  };

  auto t0 = Clock::now();
  linalg::LinearOperator preconditioner = linear_options_.preconditioner == Preconditioner::block_jacobi
                                              ? block_jacobi(p, coefficient, used, which)
                                              : near_field_preconditioner(p, coefficient, used, which);
  if (n_aggregates_ > 0)
    preconditioner = linalg::TwoLevelPreconditioner(aggregate_, coarse_product(p, coefficient, used, which),
                                                    std::move(preconditioner))
                         .linear_operator();
  report.preconditioner_seconds = seconds_since(t0);
  timings.factorization += report.preconditioner_seconds;

  t0 = Clock::now();
  MatrixXc x;
  const linalg::GmresOptions gmres_options{.tolerance = linear_options_.gmres_tolerance,
                                           .restart = linear_options_.gmres_restart,
                                           .max_iterations = linear_options_.gmres_max_iterations};
  const linalg::GmresReport g = linear_options_.gmres_shared_space
                                    ? linalg::block_gmres(a, preconditioner, rhs, x, gmres_options)
                                    : linalg::gmres(a, preconditioner, rhs, x, gmres_options);
  timings.solves += seconds_since(t0);
  report.iterations = g.max_iterations();
  report.residual = g.max_residual();
  if (!g.converged()) {
    std::ostringstream m;
    m << "GMRES did not converge (" << (p.index == 0 ? "y-even" : "y-odd") << " parity, " << n
      << " unknowns): relative residual " << g.max_residual() << " after " << g.max_iterations()
      << " iterations, asked " << linear_options_.gmres_tolerance
      << " (raise gmres_max_iterations, or use the dense solver)";
    throw ConvergenceError(m.str(), g.max_iterations(), g.max_residual());
  }
  return x;
}

linalg::LinearOperator RankineSolver::near_field_preconditioner(const Parity& p,
                                                               const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient,
                                                               std::span<const int> used,
                                                               std::span<const Quantity> which) const {
  const auto nb = static_cast<Index>(n_hull_);
  const auto n = static_cast<Index>(n_hull_ + n_fs_);
  std::vector<Eigen::Triplet<Complex>> entries;
  entries.reserve(near_hull_.rows.size() + near_surface_.rows.size());
  const Index kn = compressed_->hull_component(p.index, Quantity::normal_velocity);
  for (std::size_t k = 0; k < near_hull_.rows.size(); ++k)
    entries.emplace_back(near_hull_.rows[k], near_hull_.cols[k], near_hull_.values(static_cast<Index>(k), kn));
  std::vector<Index> components;
  for (const Quantity q : which) components.push_back(compressed_->surface_component(p.index, q));
  for (std::size_t k = 0; k < near_surface_.rows.size(); ++k) {
    const Index r = near_surface_.rows[k];
    Complex value = 0.0;
    const bool tail = near_surface_.tail.size() > 0 && near_surface_.cols[k] >= nb;
    for (std::size_t u = 0; u < used.size(); ++u)
      value += coefficient(r, used[u]) * (near_surface_.values(static_cast<Index>(k), components[u]) +
                                          (tail ? near_surface_.tail(r, components[u]) : 0.0));
    entries.emplace_back(nb + r, near_surface_.cols[k], value);
  }
  linalg::SparseMatrixXc s(n, n);
  s.setFromTriplets(entries.begin(), entries.end());
  if (linear_options_.preconditioner == Preconditioner::near_field_ilut)
    return linalg::IncompleteLutPreconditioner(s, {.drop_tolerance = linear_options_.ilut_drop_tolerance,
                                                   .fill_factor = linear_options_.ilut_fill_factor})
        .linear_operator();
  return linalg::SparseLuPreconditioner(s).linear_operator();
}

linalg::LinearOperator RankineSolver::block_jacobi(const Parity& p,
                                                   const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient,
                                                   std::span<const int> used, std::span<const Quantity> which) const {
  const auto nb = static_cast<Index>(n_hull_);
  const auto n = static_cast<Index>(n_hull_ + n_fs_);
  std::vector<std::vector<Index>> sets;
  std::vector<MatrixXc> blocks(groups_.size());
  for (const auto& g : groups_) sets.push_back(g.unknowns);
  const auto n_groups = static_cast<std::ptrdiff_t>(groups_.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::ptrdiff_t k = 0; k < n_groups; ++k) {
    const PreconditionerGroup& g = groups_[static_cast<std::size_t>(k)];
    const auto size = static_cast<Index>(g.unknowns.size());
    MatrixXc& block = blocks[static_cast<std::size_t>(k)];
    block.setZero(size, size);
    if (g.n_hull > 0)
      block.topRows(g.n_hull) =
          g.hull[static_cast<std::size_t>(compressed_->hull_component(p.index, Quantity::normal_velocity))].cast<Complex>();
    for (std::size_t u = 0; u < used.size(); ++u) {
      const Eigen::MatrixXd& kb = g.surface[static_cast<std::size_t>(compressed_->surface_component(p.index, which[u]))];
      for (Index i = g.n_hull; i < size; ++i) {
        const Index r = g.unknowns[static_cast<std::size_t>(i)] - nb;
        block.row(i) += coefficient(r, used[u]) * kb.row(i - g.n_hull).cast<Complex>();
      }
    }
  }
  return linalg::BlockJacobi(n, std::move(sets), std::move(blocks)).linear_operator();
}

}  // namespace seakeep::frequency
