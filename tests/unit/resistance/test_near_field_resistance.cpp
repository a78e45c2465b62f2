// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The parts of the exact-Bernoulli wave resistance on fields whose integrals are known in closed
// form: on flat panels with centroid values, int x n_x dS over the port half of a closed hull cut
// at z = 0 is its volume exactly (divergence theorem; the centreplane and the waterplane have
// n_x = 0), and int n_x dS is zero, so each part is exact to rounding.

#include "seakeep/resistance/near_field_resistance.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/hull/box_barge.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace seakeep::resistance {
namespace {

constexpr double l = 4.0, b = 1.5, t = 0.75;  // box barge [m], x in [-l/2, l/2]
constexpr double speed = 2.0;                  // U [m/s]
const Environment env;

mesh::PanelMesh box() {
  return mesh::mesh_half_breadth_hull(hull::BoxBarge(l, b, t), {.panels_length = 6, .panels_girth = 3,
                                                                .cluster_ends = true, .cluster_keel = true});
}

// grad phi at the centroids from f(centroid).
template <class F>
Eigen::MatrixX3d field(const mesh::PanelMesh& hull, F f) {
  Eigen::MatrixX3d v(static_cast<Eigen::Index>(hull.n_panels()), 3);
  for (std::size_t i = 0; i < hull.n_panels(); ++i) v.row(static_cast<Eigen::Index>(i)) = f(hull.panel(i).centroid());
  return v;
}

TEST(NearFieldResistance, AUniformFieldGivesNoResistance) {
  // int n_x dS = 0 and the bow and stern edges of the waterline cancel.
  const auto hull = box();
  const auto r = near_field_resistance(hull, field(hull, [](const Eigen::Vector3d&) {
                                         return Eigen::RowVector3d(0.3, -0.2, 0.1);
                                       }), speed, env);
  const double scale = env.rho * speed * 0.3 * b * t;  // one face's linear part [N]
  EXPECT_NEAR(r.linear, 0.0, 1e-13 * scale);
  EXPECT_NEAR(r.quadratic, 0.0, 1e-13 * scale);
  EXPECT_NEAR(r.waterline, 0.0, 1e-13 * scale);
}

TEST(NearFieldResistance, LinearAndQuadraticPartsAreVolumeIntegrals) {
  const auto hull = box();
  const double volume = l * b * t;
  // phi_x = alpha x: rho U alpha int x n_x dS over both halves = rho U alpha V.
  const double alpha = 0.7;
  const auto lin = near_field_resistance(hull, field(hull, [&](const Eigen::Vector3d& x) {
                                           return Eigen::RowVector3d(alpha * x.x(), 0.0, 0.0);
                                         }), speed, env);
  EXPECT_NEAR(lin.linear, env.rho * speed * alpha * volume, 1e-12 * env.rho * speed * alpha * volume);
  // |grad phi|^2 = beta (x + x0) (phi_y alone, so no linear or waterline part):
  // -(rho / 2) int beta (x + x0) n_x dS = -rho beta V / 2.
  const double beta = 0.4, x0 = 3.0;
  const auto quad = near_field_resistance(hull, field(hull, [&](const Eigen::Vector3d& x) {
                                            return Eigen::RowVector3d(0.0, std::sqrt(beta * (x.x() + x0)), 0.0);
                                          }), speed, env);
  EXPECT_NEAR(quad.quadratic, -0.5 * env.rho * beta * volume, 1e-12 * env.rho * beta * volume);
  EXPECT_EQ(quad.linear, 0.0);
  EXPECT_EQ(quad.waterline, 0.0);
  EXPECT_DOUBLE_EQ(quad.complete(), quad.linear + quad.quadratic + quad.waterline);
}

TEST(NearFieldResistance, WaterlinePartIsTheHydrostaticForceOnTheWettedStrip) {
  // eta = U phi_x / g: a at the bow face (n_x = +1), c at the stern (n_x = -1); on each the strip
  // of height eta and width b carries rho g eta^2 / 2 per unit width.
  const auto hull = box();
  const double a = 0.5, c = -0.3;
  const auto r = near_field_resistance(hull, field(hull, [&](const Eigen::Vector3d& x) {
                                         return Eigen::RowVector3d(x.x() > 0.0 ? a : c, 0.0, 0.0);
                                       }), speed, env);
  const double eta_bow = speed * a / env.g, eta_stern = speed * c / env.g;
  const double expected = 0.5 * env.rho * env.g * b * (eta_bow * eta_bow - eta_stern * eta_stern);
  EXPECT_NEAR(r.waterline, expected, 1e-12 * std::abs(expected));
}

TEST(NearFieldResistance, FlaredPanelStripIsMeasuredAlongTheSlope) {
  // One panel of unit width, its top edge on z = 0, leaning out by s per unit depth: the strip up
  // to eta is eta sqrt(1 + s^2) long on the slope, its pressure rho g (eta - z), so the force is
  // rho g eta^2 sqrt(1 + s^2) / 2 per half, along the panel normal.
  const double s = 0.6;
  mesh::PanelMesh hull("flared", mesh::Symmetry::port_starboard);
  const std::array<Eigen::Vector3d, 4> corners{Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(-s, 0.1, -1.0),
                                               Eigen::Vector3d(-s, 1.1, -1.0), Eigen::Vector3d(0.0, 1.1, 0.0)};
  hull.add_panel(mesh::Panel(corners));
  const Eigen::Vector3d n = hull.panel(0).normal();
  const double phi_x = 0.8;
  const auto r = near_field_resistance(hull, Eigen::RowVector3d(phi_x, 0.0, 0.0), speed, env);
  const double eta = speed * phi_x / env.g;
  const double expected = 2.0 * 0.5 * env.rho * env.g * eta * eta * std::sqrt(1.0 + s * s) * n.x();
  EXPECT_NEAR(r.waterline, expected, 1e-12 * std::abs(expected));
  EXPECT_GT(std::abs(n.x()), 0.5);  // the panel faces along x, so the check is not trivially 0
}

TEST(NearFieldResistance, RefusesBadInputsNamingTheValue) {
  const auto hull = box();
  const Eigen::MatrixX3d short_field = Eigen::MatrixX3d::Zero(3, 3);
  try {
    (void)near_field_resistance(hull, short_field, speed, env);
    FAIL() << "a field of the wrong size was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 rows"), std::string::npos) << e.what();
  }
  const Eigen::MatrixX3d ok = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(hull.n_panels()), 3);
  EXPECT_THROW((void)near_field_resistance(hull, ok, 0.0, env), InputError);
  mesh::PanelMesh whole("whole", mesh::Symmetry::none);
  for (std::size_t i = 0; i < hull.n_panels(); ++i) whole.add_panel(hull.panel(i));
  try {
    (void)near_field_resistance(whole, ok, speed, env);
    FAIL() << "a hull without port/starboard symmetry was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'whole'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seakeep::resistance
