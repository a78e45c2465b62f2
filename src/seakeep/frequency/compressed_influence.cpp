// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/frequency/compressed_influence.hpp"

#include "seakeep/core/error.hpp"

#include <array>

namespace seakeep::frequency {

namespace {

using Quantity = influence::Quantity;
using Eigen::Index;
using Eigen::MatrixXd;

std::vector<Quantity> surface_quantities(bool gradient, bool lateral) {
  std::vector<Quantity> q{Quantity::velocity_z, Quantity::potential, Quantity::velocity_x};
  if (gradient || lateral) q.push_back(Quantity::gradient_xx);
  if (lateral) {
    q.push_back(Quantity::velocity_y);
    q.push_back(Quantity::gradient_xy);
    q.push_back(Quantity::gradient_yy);
  }
  return q;
}

hmatrix::BlockEntries entries_of(const influence::ParityBlockEntries& e) {
  return [&e](std::span<const Index> rows, std::span<const Index> cols, std::span<MatrixXd> out) { e(rows, cols, out); };
}

std::vector<CompressedInfluence::MatrixXc> products(const hmatrix::HMatrix& h, const influence::ParityBlockEntries& e,
                                                    int parity, std::span<const Quantity> which,
                                                    const CompressedInfluence::MatrixXc& sigma) {
  // Real and imaginary parts side by side: one real product.
  const Index r = sigma.cols();
  MatrixXd x(sigma.rows(), 2 * r);
  x.leftCols(r) = sigma.real();
  x.rightCols(r) = sigma.imag();
  std::vector<const MatrixXd*> inputs(static_cast<std::size_t>(h.n_components()), nullptr);
  for (const Quantity q : which) inputs[static_cast<std::size_t>(e.component(parity, q))] = &x;
  std::vector<MatrixXd> y;
  h.apply(inputs, y);
  std::vector<CompressedInfluence::MatrixXc> out;
  for (const Quantity q : which) {
    const MatrixXd& yc = y[static_cast<std::size_t>(e.component(parity, q))];
    CompressedInfluence::MatrixXc c(yc.rows(), r);
    c.real() = yc.leftCols(r);
    c.imag() = yc.rightCols(r);
    out.push_back(std::move(c));
  }
  return out;
}

void entries(const influence::ParityBlockEntries& e, std::span<const Index> rows, std::span<const Index> cols,
             std::vector<MatrixXd>& out) {
  out.assign(static_cast<std::size_t>(e.n_components()),
             MatrixXd(static_cast<Index>(rows.size()), static_cast<Index>(cols.size())));
  e(rows, cols, out);
}

}  // namespace

CompressedInfluence::CompressedInfluence(const mesh::PanelMesh& hull, const mesh::PanelMesh& surface,
                                         influence::TargetSet hull_targets,
                                         std::span<const Eigen::Vector3d> surface_points, bool gradient, bool lateral,
                                         const hmatrix::HMatrixOptions& options, std::size_t leaf_size)
    : hull_entries_(std::move(hull_targets), std::array<const mesh::PanelMesh*, 2>{&hull, &surface},
                    {Quantity::normal_velocity, Quantity::potential, Quantity::velocity_x, Quantity::velocity_y,
                     Quantity::velocity_z},
                    influence::PlaneSide::positive),
      surface_entries_(influence::point_targets(surface_points), std::array<const mesh::PanelMesh*, 2>{&hull, &surface},
                       surface_quantities(gradient, lateral), influence::PlaneSide::negative),
      hull_(hmatrix::ClusterTree(hull_entries_.targets().boxes, leaf_size),
            hmatrix::ClusterTree(hull_entries_.column_boxes(), leaf_size), hull_entries_.n_components(),
            entries_of(hull_entries_), options),
      surface_(hmatrix::ClusterTree(surface_entries_.targets().boxes, leaf_size),
               hmatrix::ClusterTree(surface_entries_.column_boxes(), leaf_size), surface_entries_.n_components(),
               entries_of(surface_entries_), options) {}

std::vector<CompressedInfluence::MatrixXc> CompressedInfluence::hull_products(int parity, std::span<const Quantity> which,
                                                                              const MatrixXc& sigma) const {
  return products(hull_, hull_entries_, parity, which, sigma);
}

std::vector<CompressedInfluence::MatrixXc> CompressedInfluence::surface_products(int parity,
                                                                                 std::span<const Quantity> which,
                                                                                 const MatrixXc& sigma) const {
  return products(surface_, surface_entries_, parity, which, sigma);
}

void CompressedInfluence::hull_entries(std::span<const Index> rows, std::span<const Index> cols,
                                       std::vector<MatrixXd>& out) const {
  entries(hull_entries_, rows, cols, out);
}

void CompressedInfluence::surface_entries(std::span<const Index> rows, std::span<const Index> cols,
                                          std::vector<MatrixXd>& out) const {
  entries(surface_entries_, rows, cols, out);
}

}  // namespace seakeep::frequency
