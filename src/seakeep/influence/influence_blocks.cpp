// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/influence/influence_blocks.hpp"

#include "seakeep/mesh/panel_quadrature.hpp"

#include "seakeep/core/error.hpp"

#include <cmath>
#include <cstddef>

namespace seakeep::influence {


InfluenceBlocks assemble_influence_blocks(std::span<const Vec3> targets,
                                          const mesh::PanelMesh& mesh,
                                          const AssemblyOptions& options) {
  SEAKEEP_REQUIRE(!(mesh.has_port_starboard_symmetry() && options.images.y == YReflection::none),
                  "mesh '" << mesh.name()
                           << "' stores only y >= 0 (port/starboard symmetry): choose the even or "
                              "odd image in y=0 for its influence blocks");
  for (std::size_t i = 0; i < targets.size(); ++i)
    SEAKEEP_REQUIRE(targets[i].allFinite(),
                    "influence target " << i << " is not finite: (" << targets[i].transpose() << ")");
  const BlockSelection& want = options.blocks;
  if (want.normal_velocity)
    SEAKEEP_REQUIRE(options.target_normals.size() == targets.size(),
                    "normal-velocity block needs one normal per target: got "
                        << options.target_normals.size() << " normals for " << targets.size()
                        << " targets");

  const std::vector<ImageSet> sets = image_sets(mesh, options.images);
  const auto n_t = static_cast<Eigen::Index>(targets.size());
  const auto n_p = static_cast<Eigen::Index>(mesh.n_panels());

  // Every entry of a selected block is written below, so the matrices are only sized here (no
  // zeroing pass over up to 10 n_t n_p doubles; first touch happens in the parallel loop).
  InfluenceBlocks out;
  if (want.potential) out.k0.resize(n_t, n_p);
  if (want.velocity)
    for (auto& m : out.k1) m.resize(n_t, n_p);
  if (want.gradient)
    for (auto& m : out.k2) m.resize(n_t, n_p);
  if (want.normal_velocity) out.kn.resize(n_t, n_p);

  const Order order = want.gradient                             ? Order::gradient
                      : (want.velocity || want.normal_velocity) ? Order::velocity
                                                                : Order::potential;
  if (!(want.potential || want.velocity || want.gradient || want.normal_velocity)) return out;

  // Columns are independent: parallel over panels, each thread writing whole columns of the
  // column-major matrices. evaluate() does not throw, so no exception leaves the region. Small
  // blocks (< parallel_threshold evaluations, well under a millisecond) stay on one thread, where
  // waking a team would cost more than the work.
#ifdef SEAKEEP_WITH_OPENMP
  constexpr double parallel_threshold = 16384.0;
  const bool parallel = static_cast<double>(n_t) * static_cast<double>(n_p) *
                            static_cast<double>(sets.size()) >=
                        parallel_threshold;
#pragma omp parallel for schedule(dynamic, 4) if (parallel)
#endif
  for (Eigen::Index j = 0; j < n_p; ++j) {
    const auto pj = static_cast<std::size_t>(j);
    for (Eigen::Index i = 0; i < n_t; ++i) {
      const Vec3& x = targets[static_cast<std::size_t>(i)];
      double phi = 0.0;
      Vec3 v = Vec3::Zero();
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      for (const auto& set : sets) {
        const SourceInfluence s = set.panels[pj].evaluate(x, order, options.side);
        phi += set.sign * s.potential;
        if (order != Order::potential) v += set.sign * s.velocity;
        if (order == Order::gradient) h += set.sign * s.gradient;
      }
      if (want.potential) out.k0(i, j) = phi;
      if (want.velocity)
        for (int c = 0; c < 3; ++c) out.k1[static_cast<std::size_t>(c)](i, j) = v(c);
      if (want.gradient) {
        for (std::size_t c = 0; c < gradient_components.size(); ++c) {
          const auto [a, b] = gradient_components[c];
          out.k2[c](i, j) = a == b ? h(a, a) : 0.5 * (h(a, b) + h(b, a));
        }
      }
      if (want.normal_velocity) out.kn(i, j) = options.target_normals[static_cast<std::size_t>(i)].dot(v);
    }
  }
  return out;
}

InfluenceBlocks assemble_panel_averaged_blocks(const mesh::PanelMesh& targets, const mesh::PanelMesh& mesh,
                                               AssemblyOptions options) {
  // 12 x chunk x n_panels doubles per temporary block.
  constexpr std::size_t panels_per_chunk = 256;
  const auto n_rows = static_cast<Eigen::Index>(targets.n_panels());
  const auto n_cols = static_cast<Eigen::Index>(mesh.n_panels());
  const BlockSelection& b = options.blocks;
  InfluenceBlocks out;
  auto zero = [&](Eigen::MatrixXd& m, bool selected) {
    if (selected) m = Eigen::MatrixXd::Zero(n_rows, n_cols);
  };
  zero(out.k0, b.potential);
  for (auto& m : out.k1) zero(m, b.velocity);
  for (auto& m : out.k2) zero(m, b.gradient);
  zero(out.kn, b.normal_velocity);
  for (std::size_t first = 0; first < targets.n_panels(); first += panels_per_chunk) {
    const std::size_t last = std::min(targets.n_panels(), first + panels_per_chunk);
    std::vector<Vec3> points, normals;
    std::vector<double> weights;
    std::vector<Eigen::Index> owner;
    for (std::size_t i = first; i < last; ++i)
      for (const auto& q : mesh::panel_quadrature(targets.panel(i))) {
        points.push_back(q.point);
        normals.push_back(targets.panel(i).normal());
        weights.push_back(q.weight);
        owner.push_back(static_cast<Eigen::Index>(i));
      }
    options.target_normals = normals;
    const InfluenceBlocks part = assemble_influence_blocks(points, mesh, options);
    auto add = [&](Eigen::MatrixXd& to, const Eigen::MatrixXd& from) {
      if (from.size() == 0) return;
      for (std::size_t r = 0; r < points.size(); ++r) to.row(owner[r]) += weights[r] * from.row(static_cast<Eigen::Index>(r));
    };
    add(out.k0, part.k0);
    for (std::size_t a = 0; a < 3; ++a) add(out.k1[a], part.k1[a]);
    for (std::size_t a = 0; a < 6; ++a) add(out.k2[a], part.k2[a]);
    add(out.kn, part.kn);
  }
  return out;
}

std::vector<Vec3> panel_centroids(const mesh::PanelMesh& mesh) {
  std::vector<Vec3> out;
  out.reserve(mesh.n_panels());
  for (const auto& p : mesh.panels()) out.push_back(p.centroid());
  return out;
}

std::vector<Vec3> panel_normals(const mesh::PanelMesh& mesh) {
  std::vector<Vec3> out;
  out.reserve(mesh.n_panels());
  for (const auto& p : mesh.panels()) out.push_back(p.normal());
  return out;
}

}  // namespace seakeep::influence
