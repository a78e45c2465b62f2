// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The m_j tests' and benchmark's references: the analytic double-body flows of the sphere and
/// of the thesis's Rankine ovoid in the stream −x̂ (theory/4 §4.7, Batchelor), and the RMS of a
/// computed HullFlow's m_j against them at the flat-panel centroids, as the thesis measures.

#pragma once

#include "seakeep/baseflow/m_terms.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <utility>

namespace seakeep::baseflow::testing {

using Exact = std::function<std::pair<Vec3, Eigen::Matrix3d>(const Vec3&)>;

/// RMS over the stored panels of the absolute differences of the m_j from `exact`'s.
inline std::array<double, 6> rms_errors(const mesh::PanelMesh& m, const HullFlow& f, const Exact& exact) {
  std::array<double, 6> s{};
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    const auto [w, h] = exact(m.panel(i).centroid());  // at the flat-panel centroid, as the thesis
    const Vector6d e = m_terms(m.panel(i).normal(), w, h, m.panel(i).centroid());
    for (int j = 0; j < 6; ++j) s[static_cast<std::size_t>(j)] += std::pow(f.m[i][j] - e[j], 2);
  }
  for (auto& x : s) x = std::sqrt(x / static_cast<double>(m.n_panels()));
  return s;
}

/// Sphere of radius 1 at the origin in the stream −x̂ (ours), i.e. the thesis's +x̂ flow with
/// every sign reversed: W and H = ∇W.
inline std::pair<Vec3, Eigen::Matrix3d> sphere_flow(const Vec3& x) {
  const double r = x.norm();
  const Vec3 w = -(Vec3(1, 0, 0) * (1 + 1 / (2 * r * r * r)) - 1.5 * x.x() * x / std::pow(r, 5));
  Eigen::Matrix3d h;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      h(a, b) = -0.5 * (15 * x.x() * x[a] * x[b] / std::pow(r, 7) - 3 * ((a == b) * x.x() + (a == 0) * x[b] + (b == 0) * x[a]) / std::pow(r, 5));
  return {w, h};
}

/// The thesis's ovoid: a source and a sink of strength m = 0.04 at x = ∓d, d = 0.45, in the unit
/// stream (semi-axes a = 0.506321, b = 0.111179).
constexpr double ovoid_strength = 0.04, ovoid_source_offset = 0.45, ovoid_half_length = 0.506321, ovoid_half_breadth = 0.111179;

inline std::pair<Vec3, Eigen::Matrix3d> ovoid_flow(const Vec3& x) {
  const double d = ovoid_source_offset, k = ovoid_strength / (4 * std::numbers::pi);
  const Vec3 x1 = x + Vec3(d, 0, 0), x2 = x - Vec3(d, 0, 0);
  const double r1 = x1.norm(), r2 = x2.norm();
  const Vec3 w = Vec3(1, 0, 0) + k * (x1 / std::pow(r1, 3) - x2 / std::pow(r2, 3));
  const Eigen::Matrix3d h = -k * (3 * x1 * x1.transpose() / std::pow(r1, 5) - Eigen::Matrix3d::Identity() / std::pow(r1, 3)) +
                            k * (3 * x2 * x2.transpose() / std::pow(r2, 5) - Eigen::Matrix3d::Identity() / std::pow(r2, 3));
  return {-w, -h};
}

}  // namespace seakeep::baseflow::testing
