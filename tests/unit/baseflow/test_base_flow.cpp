// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace seakeep::baseflow {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

mesh::PanelMesh small_wigley() {
  return mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")), {.panels_length = 12, .panels_girth = 3});
}

TEST(MTerms, NeumannKelvinValuesAreTheClosedForms) {
  // Equation sheet §3: W = -U x̂, H = 0 gives m1..m4 = 0, m5 = U n3, m6 = -U n2.
  const double u = 1.7;
  const mesh::PanelMesh m = small_wigley();
  const HullFlow f = uniform_stream_hull_flow(m, u);
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    const Vec3& n = m.panel(i).normal();
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(f.m[i][j], 0.0, 4 * eps * u);
    EXPECT_NEAR(f.m[i][4], u * n.z(), 4 * eps * u);
    EXPECT_NEAR(f.m[i][5], -u * n.y(), 4 * eps * u);
  }
  EXPECT_TRUE(double_body_speed_correction(m, f, 1000.0).isZero(0.0)) << "no correction without H";
}

TEST(MTerms, RotationalTermsFollowTheDefinition) {
  // m4..6 = W x n + x̄ x m1..3 with m1..3 = -H n, for an arbitrary symmetric H.
  Eigen::Matrix3d h;
  h << 1, 2, 3, 2, -4, 5, 3, 5, 3;
  const Vec3 n(0.6, 0.8, 0.0), w(-1.0, 0.5, 0.25), x(0.3, -0.2, -0.1);
  const Vector6d m = m_terms(n, w, h, x);
  const Vec3 m123 = -h * n;
  EXPECT_NEAR((m.head<3>() - m123).norm(), 0.0, 8 * eps);
  EXPECT_NEAR((m.tail<3>() - (w.cross(n) + x.cross(m123))).norm(), 0.0, 8 * eps);
}

TEST(DoubleBodyFlow, HasNoVerticalVelocityOnTheFreeSurfaceAndNoFlowThroughTheHull) {
  const mesh::PanelMesh m = small_wigley();
  const DoubleBodyFlow flow(m, 2.0);
  const std::vector<Vec3> on_z0{{0.5, 0.3, 0.0}, {-1.0, 0.2, 0.0}, {1.8, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  for (const auto& v : flow.evaluate(on_z0, influence::Order::gradient)) {
    EXPECT_NEAR(v.velocity.z(), 0.0, 1e-13) << "W_z = 0 on z = 0 (image in z = 0)";
    EXPECT_NEAR(v.gradient(0, 2), 0.0, 1e-12);
    EXPECT_NEAR(v.gradient(1, 2), 0.0, 1e-12);
    EXPECT_NEAR(v.gradient.trace(), 0.0, 1e-11) << "Laplace";
  }
  const auto averages = flow.panel_averages(influence::Order::velocity);
  for (std::size_t i = 0; i < m.n_panels(); ++i)
    EXPECT_NEAR(averages[i].velocity.dot(m.panel(i).normal()), 0.0, 1e-12) << "panel " << i;
  // Far away the disturbance dies out and the stream -U x̂ is left.
  const std::vector<Vec3> far{{200.0, 50.0, -30.0}};
  EXPECT_NEAR((flow.evaluate(far, influence::Order::velocity)[0].velocity - Vec3(-2.0, 0, 0)).norm(), 0.0, 1e-6);
}

TEST(DoubleBodyFlow, SpeedCorrectionScalesWithTheSquareOfTheSpeedAndKeepsForeAftParities) {
  const mesh::PanelMesh m = small_wigley();
  const auto c1 = double_body_speed_correction(m, hull_flow(DoubleBodyFlow(m, 1.0), MTermMethod::surface_fit), 1000.0);
  const auto c2 = double_body_speed_correction(m, hull_flow(DoubleBodyFlow(m, 2.0), MTermMethod::surface_fit), 1000.0);
  EXPECT_TRUE(c2.isApprox(4.0 * c1, 1e-10));
  // A fore-aft symmetric hull has ΔC13 = ΔC31 = ΔC35 = ΔC53 = 0 (odd in x).
  const double scale = c1.cwiseAbs().maxCoeff();
  for (const auto& [i, j] : {std::pair{0, 2}, {2, 0}, {2, 4}, {4, 2}}) EXPECT_NEAR(c1(i, j), 0.0, 1e-10 * scale) << i << j;
  // Port/starboard symmetry: no coupling between symmetric (1,3,5) and antisymmetric (2,4,6) modes.
  for (int i : {0, 2, 4})
    for (int j : {1, 3, 5}) {
      EXPECT_NEAR(c1(i, j), 0.0, 1e-10 * scale);
      EXPECT_NEAR(c1(j, i), 0.0, 1e-10 * scale);
    }
}

TEST(DoubleBodyFlow, NegativeSpeedIsAnInputError) {
  EXPECT_THROW(DoubleBodyFlow(small_wigley(), -1.0), seakeep::InputError);
}

}  // namespace
}  // namespace seakeep::baseflow

namespace seakeep::baseflow {
namespace {

// A "sphere" of two stations is a double cone made of its two pole fans only: no panel has a
// ring beyond the fan, so every fit falls back to the ordinary one with the fan included. Both
// faces are stagnation regions: along n, W_x goes from 0 at the body to -U, so m1 = -(n·∇)W_x
// is positive, of order U/R (3 at a sphere's poles; measured 1.87 here, the same on every
// panel by symmetry). Without the fallback the fits had no points and gave m1 = 0.
TEST(SurfaceFit, PoleFansWithoutRingsFallBackToTheOrdinaryFit) {
  const mesh::PanelMesh m = mesh::mesh_body_of_revolution(hull::Sphere(1.0, {0, 0, 0}), {.panels_length = 2, .panels_girth = 8, .cluster_ends = true});
  const HullFlow f = hull_flow(DoubleBodyFlow(m, 1.0, false), MTermMethod::surface_fit);
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    for (int j = 0; j < 6; ++j) ASSERT_TRUE(std::isfinite(f.m[i][j])) << "panel " << i << " m" << j + 1;
    EXPECT_GT(f.m[i][0], 1.0) << "panel " << i;
    EXPECT_NEAR(f.m[i][0], f.m[0][0], 1e-9 * std::abs(f.m[0][0])) << "panel " << i;
  }
}

}  // namespace
}  // namespace seakeep::baseflow
