// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/frequency/difference_blocks.hpp"

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/surface_differences.hpp"

namespace seakeep::frequency {

DifferenceBlocks difference_blocks(const freesurface::FreeSurfaceGrid& grid, double parity_sign,
                                   const Eigen::MatrixXd& hull_kn, const Eigen::MatrixXd& fs_k0,
                                   const Eigen::MatrixXd& fs_k1y) {
  const auto nb = hull_kn.rows();
  const auto nf = fs_k0.rows();
  const Eigen::Index n = nb + nf;
  SEAKEEP_REQUIRE(nf == static_cast<Eigen::Index>(grid.mesh().n_panels()) && hull_kn.cols() == n &&
                      fs_k0.cols() == n && fs_k1y.rows() == nf && fs_k1y.cols() == n,
                  "difference blocks: inconsistent sizes (hull " << nb << " rows, free surface " << nf << " rows, "
                                                                  << grid.mesh().n_panels() << " grid panels)");
  std::vector<freesurface::LineSlope> beside;
  const Eigen::SparseMatrix<double> d = freesurface::x_derivative(grid, parity_sign, &beside);

  DifferenceBlocks out;
  out.inflow.assign(static_cast<std::size_t>(nf), 0);
  for (std::size_t k = 0; k < grid.n_lines(); ++k) out.inflow[grid.index(grid.n_streamwise() - 1, k)] = 1;
  // The inflow rows are held at rest, so only the others take the side terms.
  std::vector<freesurface::LineSlope> side;
  for (const auto& b : beside)
    if (out.inflow[b.panel] == 0) side.push_back(b);
  const auto n_side = static_cast<Eigen::Index>(side.size());

  Eigen::MatrixXd k1y_side(n_side, n);
  for (Eigen::Index q = 0; q < n_side; ++q) {
    const auto row = side[static_cast<std::size_t>(q)].panel;
    out.side_rows.push_back(row);
    k1y_side.row(q) = fs_k1y.row(static_cast<Eigen::Index>(row));
  }
  // Q = K1y_side A_D^-1 restricted to the free-surface columns: A_D^T Z = K1y_side^T.
  Eigen::MatrixXd q_side;
  if (n_side > 0) {
    Eigen::MatrixXd a_t(n, n);
    a_t.leftCols(nb) = hull_kn.transpose();
    a_t.rightCols(nf) = fs_k0.transpose();
    const DenseLu<double> lu(std::move(a_t));
    q_side = lu.solve(k1y_side.transpose()).bottomRows(nf).transpose();  // n_side x nf
  }
  // phi_x = X sigma, X = D K0 - S K1y; phi_xx = E X with E M = D M - S (Q M) on the side rows.
  out.first = d * fs_k0;
  for (Eigen::Index q = 0; q < n_side; ++q)
    out.first.row(static_cast<Eigen::Index>(side[static_cast<std::size_t>(q)].panel)) -=
        side[static_cast<std::size_t>(q)].slope * k1y_side.row(q);
  for (Eigen::Index r = 0; r < nf; ++r)
    if (out.inflow[static_cast<std::size_t>(r)] != 0) out.first.row(r).setZero();
  out.second = d * out.first;
  if (n_side > 0) {
    const Eigen::MatrixXd q_first = q_side * out.first, q_k0 = q_side * fs_k0;
    out.side_correction.resize(n_side, n);
    for (Eigen::Index q = 0; q < n_side; ++q) {
      const auto& sq = side[static_cast<std::size_t>(q)];
      out.second.row(static_cast<Eigen::Index>(sq.panel)) -= sq.slope * q_first.row(q);
      // X - E K0 on a side row (the D K0 terms cancel): y' (Q K0 - K1y).
      out.side_correction.row(q) = sq.slope * (q_k0.row(q) - k1y_side.row(q));
    }
  }
  return out;
}

}  // namespace seakeep::frequency
