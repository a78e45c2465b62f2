// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The steady Neumann-Kelvin solver on a coarse Wigley case (N ~ 200): its rows hold at the
// collocation points when re-evaluated from the returned sources with independent influence
// blocks, the outputs follow from the sources as documented (eta = U phi_x / g, R_w = -F_x with
// p = rho U phi_x), and bad inputs are refused with their value in the message.

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace seakeep::resistance {
namespace {

constexpr double g = 9.81;
constexpr double length = 1.0;

mesh::PanelMesh coarse_wigley(double beam = 0.1) {
  const hull::WigleyHull wigley(
      {.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = length, .beam = beam, .draft = length / 16});
  return mesh::mesh_half_breadth_hull(wigley, {.panels_length = 10, .panels_girth = 3});
}

freesurface::FreeSurfaceGrid coarse_grid(const mesh::PanelMesh& hull, double shift = 1.0) {
  return freesurface::FreeSurfaceGrid(freesurface::waterline_of(hull), {.upstream = 0.3,
                                                                        .downstream = 0.5,
                                                                        .side = 0.4,
                                                                        .panels_per_length = 10,
                                                                        .waterline_rows = 1,
                                                                        .collocation_shift = shift});
}

// The sources of both sets as one vector, columns [hull, free surface].
Eigen::VectorXd all_sources(const SteadySolution& s) {
  Eigen::VectorXd sigma(s.hull_sources.size() + s.surface_sources.size());
  sigma << s.hull_sources, s.surface_sources;
  return sigma;
}

// Blocks at `targets` of both panel sets, y-even images, concatenated as [hull | free surface].
struct Blocks {
  Eigen::MatrixXd k1x, k1z, k2xx, kn;
};
Blocks blocks_at(std::span<const Vec3> targets, const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                 influence::PlaneSide side, std::span<const Vec3> normals = {}) {
  influence::AssemblyOptions o;
  o.blocks = {.potential = false, .velocity = true, .gradient = true, .normal_velocity = !normals.empty()};
  o.images.y = influence::YReflection::even;
  o.side = side;
  o.target_normals = normals;
  const auto h = influence::assemble_influence_blocks(targets, hull, o);
  const auto f = influence::assemble_influence_blocks(targets, grid.mesh(), o);
  auto join = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    Eigen::MatrixXd m(a.rows(), a.cols() + b.cols());
    m << a, b;
    return m;
  };
  Blocks out{join(h.k1[0], f.k1[0]), join(h.k1[2], f.k1[2]), join(h.k2[0], f.k2[0]), {}};
  if (!normals.empty()) out.kn = join(h.kn, f.kn);
  return out;
}

TEST(SteadyNeumannKelvin, SourcesSatisfyTheHullAndFreeSurfaceRows) {
  const auto hull = coarse_wigley();
  const auto grid = coarse_grid(hull);
  const double speed = 0.35 * std::sqrt(g * length);
  const SteadySolution s = solve_steady_neumann_kelvin(hull, grid, speed);
  const Eigen::VectorXd sigma = all_sources(s);
  ASSERT_EQ(static_cast<std::size_t>(sigma.size()), s.n_unknowns);
  const double tol = 1e-9;  // LU back-substitution residual of an O(100) well-conditioned system

  // Hull: n . grad phi = U n_x at the centroids (fluid side).
  const auto points = influence::panel_centroids(hull);
  const auto normals = influence::panel_normals(hull);
  const Blocks hb = blocks_at(points, hull, grid, influence::PlaneSide::positive, normals);
  const Eigen::VectorXd dn = hb.kn * sigma;
  for (std::size_t i = 0; i < hull.n_panels(); ++i)
    EXPECT_NEAR(dn(static_cast<Eigen::Index>(i)), speed * normals[i].x(), tol * speed) << "hull panel " << i;

  // Free surface: U^2 phi_xx + g phi_z = 0 at the shifted collocation points (z = 0-).
  const auto p0 = grid.collocation_points();
  const Blocks fb = blocks_at(p0, hull, grid, influence::PlaneSide::negative);
  const Eigen::VectorXd residual = speed * speed * (fb.k2xx * sigma) + g * (fb.k1z * sigma);
  const double scale = g * (fb.k1z * sigma).cwiseAbs().maxCoeff();
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), tol * scale);
}

TEST(SteadyNeumannKelvin, ElevationIsUPhiXOverGAtTheCentroidsOnBothHalves) {
  const auto hull = coarse_wigley();
  const auto grid = coarse_grid(hull);
  const double speed = 0.3 * std::sqrt(g * length);
  const SteadySolution s = solve_steady_neumann_kelvin(hull, grid, speed);
  const auto n = static_cast<Eigen::Index>(grid.n_panels());
  ASSERT_EQ(s.elevation.size(), 2 * n);
  const auto centroids = influence::panel_centroids(grid.mesh());
  const Eigen::VectorXd phi_x = blocks_at(centroids, hull, grid, influence::PlaneSide::negative).k1x * all_sources(s);
  const double tol = 1e-12 * (speed / g) * phi_x.cwiseAbs().maxCoeff();  // same sums, another order
  for (Eigen::Index p = 0; p < n; ++p) {
    EXPECT_NEAR(s.elevation(p), speed * phi_x(p) / g, tol);
    EXPECT_EQ(s.elevation(n + p), s.elevation(p));  // the y-even flow: the mirror has the same eta
  }
}

TEST(SteadyNeumannKelvin, ForcesAreTheIntegralsOfRhoUPhiX) {
  const auto hull = coarse_wigley();
  const auto grid = coarse_grid(hull);
  const Environment env{.rho = 1025.0, .g = g};
  const double speed = 0.4 * std::sqrt(g * length);
  const Vec3 ref(0.1, 0.0, -0.02);
  const SteadySolution s = solve_steady_neumann_kelvin(hull, grid, speed, env, ref);
  const auto points = influence::panel_centroids(hull);
  const Eigen::VectorXd phi_x = blocks_at(points, hull, grid, influence::PlaneSide::positive).k1x * all_sources(s);
  double f1 = 0.0, f3 = 0.0, f5 = 0.0;
  for (std::size_t i = 0; i < hull.n_panels(); ++i) {
    const auto& panel = hull.panel(i);
    const double p = env.rho * speed * phi_x(static_cast<Eigen::Index>(i));
    const Vec3 r = panel.centroid() - ref;
    const Vec3 m = r.cross(panel.normal());
    f1 -= 2.0 * p * panel.normal().x() * panel.area();
    f3 -= 2.0 * p * panel.normal().z() * panel.area();
    f5 -= 2.0 * p * m.y() * panel.area();
  }
  const double tol = 1e-10 * env.rho * speed * speed * hull.wetted_area();  // summation order only
  EXPECT_NEAR(s.wave_resistance, -f1, tol);
  EXPECT_NEAR(s.sinkage_force, f3, tol);
  EXPECT_NEAR(s.trim_moment, f5, tol * length);
  EXPECT_DOUBLE_EQ(s.wetted_surface, hull.wetted_area());
  EXPECT_NEAR(s.wave_resistance_coefficient, s.wave_resistance / (0.5 * env.rho * speed * speed * s.wetted_surface),
              1e-14);
  // A ship making waves feels a drag (a negative R_w would mean a sign slip in p or n).
  EXPECT_GT(s.wave_resistance, 0.0);
  EXPECT_GE(s.timings.assembly, 0.0);
}

TEST(SteadyNeumannKelvin, ResistanceScalesLikeTheBeamSquaredForThinHulls) {
  // Thin-ship theory: R is quadratic in the half-breadth (Michell). At B/L = 0.01 and 0.005 the
  // next term, relative O(B/L), moves the ratio by about 2 % at most on this grid.
  const double speed = 0.4 * std::sqrt(g * length);
  const auto thin = coarse_wigley(0.01), thinner = coarse_wigley(0.005);
  const double r1 = solve_steady_neumann_kelvin(thin, coarse_grid(thin), speed).wave_resistance;
  const double r2 = solve_steady_neumann_kelvin(thinner, coarse_grid(thinner), speed).wave_resistance;
  EXPECT_NEAR(r1 / r2, 4.0, 0.1);
}

// A grid whose free-surface rows make the system numerically singular (measured: rows refined
// twice at the waterline, Fr 0.2, 30 panels per length; reciprocal condition 2e-16, resistances
// off by 10^4, docs/validation.md) is an error, not an answer; the uniform grid is well posed.
TEST(SteadyNeumannKelvin, NumericallySingularSystemIsAnErrorNotAnAnswer) {
  const hull::WigleyHull wigley({.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = length,
                                 .beam = 0.005 * length, .draft = length / 16});
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 20, .panels_girth = 4});
  const double speed = 0.2 * std::sqrt(g * length);
  freesurface::GridOptions options{.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = 30};
  const auto uniform = solve_steady_neumann_kelvin(hull, freesurface::FreeSurfaceGrid(freesurface::waterline_of(hull), options), speed);
  EXPECT_GT(uniform.reciprocal_condition, 1e-6);
  options.waterline_refinement = 2.0;
  try {
    (void)solve_steady_neumann_kelvin(hull, freesurface::FreeSurfaceGrid(freesurface::waterline_of(hull), options), speed);
    ADD_FAILURE() << "solved a numerically singular system";
  } catch (const ConvergenceError& e) {
    EXPECT_LT(e.residual(), numerically_singular_rcond);
    EXPECT_NE(std::string(e.what()).find("numerically singular"), std::string::npos) << e.what();
    // and names the cause: the thin rows admit the downstream mode (sawtooth_mode.hpp)
    EXPECT_NE(std::string(e.what()).find("downstream sawtooth mode"), std::string::npos) << e.what();
  }
}

TEST(SteadyNeumannKelvin, RefusesBadInputsNamingTheValue) {
  const auto hull = coarse_wigley();
  const auto grid = coarse_grid(hull);
  for (const double speed : {0.0, -1.5, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      (void)solve_steady_neumann_kelvin(hull, grid, speed);
      ADD_FAILURE() << "accepted U = " << speed;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("U > 0"), std::string::npos) << e.what();
    }
  }
  try {
    (void)solve_steady_neumann_kelvin(hull, grid, -1.5);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("-1.5"), std::string::npos) << e.what();
  }
  try {
    (void)solve_steady_neumann_kelvin(hull, coarse_grid(hull, 0.0), 1.0);
    ADD_FAILURE() << "accepted an unshifted grid";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("got 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)solve_steady_neumann_kelvin(hull.expanded(), grid, 1.0), InputError);
  EXPECT_THROW((void)resistance_coefficient(1.0, 1000.0, 0.0, 1.0), InputError);
  EXPECT_THROW((void)resistance_coefficient(1.0, 1000.0, 1.0, -2.0), InputError);
}

}  // namespace
}  // namespace seakeep::resistance
