// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/influence/compressed_blocks.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/influence/image_sets.hpp"
#include "seakeep/mesh/panel_quadrature.hpp"

#include <algorithm>
#include <array>

namespace seakeep::influence {

TargetSet point_targets(std::span<const Vec3> points, std::span<const Vec3> normals) {
  SEAKEEP_REQUIRE(normals.empty() || normals.size() == points.size(),
                  "targets: " << normals.size() << " normals for " << points.size() << " points");
  TargetSet t;
  for (std::size_t i = 0; i < points.size(); ++i) {
    SEAKEEP_REQUIRE(points[i].allFinite(), "influence target " << i << " is not finite: (" << points[i].transpose() << ")");
    t.points.push_back(points[i]);
    t.weights.push_back(1.0);
    t.first.push_back(t.points.size());
    hmatrix::Box b;
    b.extend(points[i]);
    t.boxes.push_back(b);
  }
  t.normals.assign(normals.begin(), normals.end());
  return t;
}

TargetSet panel_average_targets(const mesh::PanelMesh& mesh) {
  TargetSet t;
  for (const auto& panel : mesh.panels()) {
    hmatrix::Box b;
    for (const auto& q : mesh::panel_quadrature(panel)) {
      t.points.push_back(q.point);
      t.weights.push_back(q.weight);
      b.extend(q.point);
    }
    for (std::size_t k = 0; k < panel.n_vertices(); ++k) b.extend(panel.vertex(k));
    t.first.push_back(t.points.size());
    t.normals.push_back(panel.normal());
    t.boxes.push_back(b);
  }
  return t;
}

ParityBlockEntries::ParityBlockEntries(TargetSet targets, std::span<const mesh::PanelMesh* const> meshes,
                                       std::vector<Quantity> quantities, PlaneSide side)
    : targets_(std::move(targets)), quantities_(std::move(quantities)), side_(side) {
  SEAKEEP_REQUIRE(!quantities_.empty(), "compressed influence blocks need at least one quantity");
  for (const mesh::PanelMesh* m : meshes) {
    SEAKEEP_REQUIRE(m->has_port_starboard_symmetry(),
                    "mesh '" << m->name() << "': both-parity blocks need a port/starboard mesh (y >= 0 stored)");
    const auto sets = image_sets(*m, {YReflection::even, false});
    direct_.insert(direct_.end(), sets[0].panels.begin(), sets[0].panels.end());
    mirror_.insert(mirror_.end(), sets[1].panels.begin(), sets[1].panels.end());
  }
  for (const Quantity q : quantities_) {
    if (q == Quantity::normal_velocity)
      SEAKEEP_REQUIRE(targets_.normals.size() == targets_.size(),
                      "normal-velocity rows need one normal per target: got " << targets_.normals.size() << " for "
                                                                              << targets_.size() << " targets");
    const Order need = q == Quantity::potential ? Order::potential
                       : (q == Quantity::gradient_xx || q == Quantity::gradient_xy || q == Quantity::gradient_yy)
                           ? Order::gradient
                           : Order::velocity;
    order_ = std::max(order_, need);
  }
}

int ParityBlockEntries::component(int parity, Quantity q) const {
  const auto it = std::find(quantities_.begin(), quantities_.end(), q);
  SEAKEEP_REQUIRE(it != quantities_.end() && (parity == 0 || parity == 1), "compressed blocks hold no such component");
  return parity * static_cast<int>(quantities_.size()) + static_cast<int>(it - quantities_.begin());
}

bool ParityBlockEntries::holds(Quantity q) const {
  return std::find(quantities_.begin(), quantities_.end(), q) != quantities_.end();
}

std::vector<hmatrix::Box> ParityBlockEntries::column_boxes() const {
  std::vector<hmatrix::Box> out;
  out.reserve(direct_.size());
  for (const auto& p : direct_) {
    hmatrix::Box b;
    for (std::size_t k = 0; k < p.n_vertices(); ++k) b.extend(p.vertex(k));
    out.push_back(b);
  }
  return out;
}

void ParityBlockEntries::operator()(std::span<const Eigen::Index> rows, std::span<const Eigen::Index> cols,
                                    std::span<Eigen::MatrixXd> out) const {
  const std::size_t nq = quantities_.size();
  for (std::size_t b = 0; b < cols.size(); ++b) {
    const auto j = static_cast<std::size_t>(cols[b]);
    for (std::size_t a = 0; a < rows.size(); ++a) {
      const auto i = static_cast<std::size_t>(rows[a]);
      // Per parity: potential, velocity and gradient, summed over the target's points.
      std::array<double, 2> phi{};
      std::array<Vec3, 2> v{Vec3::Zero(), Vec3::Zero()};
      std::array<Eigen::Matrix3d, 2> h{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
      for (std::size_t k = targets_.first[i]; k < targets_.first[i + 1]; ++k) {
        const Vec3& x = targets_.points[k];
        const double w = targets_.weights[k];
        const SourceInfluence s = direct_[j].evaluate(x, order_, side_);
        const SourceInfluence m = mirror_[j].evaluate(x, order_, side_);
        for (int p = 0; p < 2; ++p) {
          const double sign = p == 0 ? 1.0 : -1.0;
          phi[p] += w * (s.potential + sign * m.potential);
          if (order_ != Order::potential) v[p] += w * (s.velocity + sign * m.velocity);
          if (order_ == Order::gradient) h[p] += w * (s.gradient + sign * m.gradient);
        }
      }
      for (std::size_t p = 0; p < 2; ++p)
        for (std::size_t q = 0; q < nq; ++q) {
          double value = 0.0;
          switch (quantities_[q]) {
            case Quantity::potential: value = phi[p]; break;
            case Quantity::velocity_x: value = v[p].x(); break;
            case Quantity::velocity_y: value = v[p].y(); break;
            case Quantity::velocity_z: value = v[p].z(); break;
            case Quantity::gradient_xx: value = h[p](0, 0); break;
            case Quantity::gradient_xy: value = 0.5 * (h[p](0, 1) + h[p](1, 0)); break;
            case Quantity::gradient_yy: value = h[p](1, 1); break;
            case Quantity::normal_velocity: value = targets_.normals[i].dot(v[p]); break;
          }
          out[p * nq + q](static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = value;
        }
    }
  }
}

}  // namespace seakeep::influence
