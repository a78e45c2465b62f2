// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/mesh/panel.hpp"

#include "seakeep/core/error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace seakeep::mesh {

namespace {
// Corners closer than this fraction of the panel size are the same point.
constexpr double coincidence_fraction = 1e-12;
}  // namespace

Panel::Panel(std::span<const Vec3> corners) {
  SEAKEEP_REQUIRE(corners.size() == 3 || corners.size() == 4,
                  "a panel has 3 or 4 corners, got " << corners.size());
  double size = 0.0;
  for (const auto& a : corners)
    for (const auto& b : corners) size = std::max(size, (a - b).norm());
  const double merge = coincidence_fraction * size;
  for (const auto& c : corners) {
    if (n_vertices_ > 0 && (c - vertices_[n_vertices_ - 1]).norm() <= merge) continue;
    vertices_[n_vertices_++] = c;
  }
  if (n_vertices_ > 1 && (vertices_[n_vertices_ - 1] - vertices_[0]).norm() <= merge) --n_vertices_;
  diameter_ = size;
  if (n_vertices_ < 3) {  // collapsed to a segment or a point: degenerate
    for (std::size_t i = 0; i < n_vertices_; ++i) flat_vertices_[i] = vertices_[i];
    centroid_ = n_vertices_ ? vertices_[0] : Vec3::Zero();
    return;
  }

  // Vector area from the diagonals (exact for any surface spanning the corner polygon).
  const Vec3 d1 = vertices_[2] - vertices_[0];
  const Vec3 d2 = n_vertices_ == 4 ? Vec3(vertices_[3] - vertices_[1]) : Vec3(vertices_[2] - vertices_[1]);
  const Vec3 vector_area = n_vertices_ == 4 ? Vec3(0.5 * d1.cross(d2))
                                            : Vec3(0.5 * (vertices_[1] - vertices_[0]).cross(d1));
  area_ = vector_area.norm();
  if (!(area_ > 0.0) || !std::isfinite(area_)) {
    for (std::size_t i = 0; i < n_vertices_; ++i) flat_vertices_[i] = vertices_[i];
    centroid_ = vertices_[0];
    area_ = std::isfinite(area_) ? area_ : 0.0;
    return;
  }
  normal_ = vector_area / area_;

  Vec3 average = Vec3::Zero();
  for (std::size_t i = 0; i < n_vertices_; ++i) average += vertices_[i];
  average /= static_cast<double>(n_vertices_);
  double max_offset = 0.0;
  for (std::size_t i = 0; i < n_vertices_; ++i) {
    const double offset = normal_.dot(vertices_[i] - average);
    max_offset = std::max(max_offset, std::abs(offset));
    flat_vertices_[i] = vertices_[i] - offset * normal_;
  }
  non_planarity_ = diameter_ > 0.0 ? max_offset / diameter_ : 0.0;

  // Area centroid of the flat polygon by a triangle fan from corner 0.
  Vec3 weighted = Vec3::Zero();
  double fan_area = 0.0;
  for (std::size_t i = 1; i + 1 < n_vertices_; ++i) {
    const Vec3& a = flat_vertices_[0];
    const Vec3& b = flat_vertices_[i];
    const Vec3& c = flat_vertices_[i + 1];
    const double t = 0.5 * (b - a).cross(c - a).dot(normal_);
    weighted += t * (a + b + c) / 3.0;
    fan_area += t;
  }
  centroid_ = std::abs(fan_area) > 0.0 ? Vec3(weighted / fan_area) : average;

  tangent1_ = (flat_vertices_[1] - flat_vertices_[0]).normalized();
  tangent2_ = normal_.cross(tangent1_);
}

Panel Panel::mirrored_in_y() const {
  if (n_vertices_ < 3) {  // degenerate: keep it degenerate, reflected
    Panel p = *this;
    for (auto* set : {&p.vertices_, &p.flat_vertices_})
      for (auto& v : *set) v.y() = -v.y();
    p.centroid_.y() = -p.centroid_.y();
    return p;
  }
  std::array<Vec3, 4> reflected;
  for (std::size_t i = 0; i < n_vertices_; ++i) {
    reflected[i] = vertices_[n_vertices_ - 1 - i];
    reflected[i].y() = -reflected[i].y();
  }
  return Panel(std::span<const Vec3>(reflected.data(), n_vertices_));
}

CornerKey corner_key(const Vec3& corner, double quantum) {
  return {std::llround(corner.x() / quantum), std::llround(corner.y() / quantum), std::llround(corner.z() / quantum)};
}

}  // namespace seakeep::mesh
