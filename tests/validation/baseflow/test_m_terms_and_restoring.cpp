// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// m_j terms and the double-body restoring correction against the thesis (Colagrossi, appendix A
// tables Tab4/Tab5 and the chapter 6 table "cij"; theory/4 §4.7-4.8 and theory/3 §4.1) and the
// analytic double-body flows of the sphere and the Rankine ovoid (theory/4 §4.7, Batchelor).
// RMS differences are absolute, over the panels of the stored half (= the thesis's quarter by
// the z symmetry of a body in unbounded fluid). Measured figures: docs/validation.md.

#include "analytic_double_body.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seakeep::baseflow {
namespace {

using testing::ovoid_flow;
using testing::rms_errors;
using testing::sphere_flow;

TEST(SphereMTerms, ThesisMethodsAndTheSurfaceFitAgainstTableTab4) {
  const hull::Sphere sphere(1.0, {0, 0, 0});
  // The thesis's 20 x 10 quarter grid: 9 degree panels.
  const mesh::PanelMesh m = mesh::mesh_body_of_revolution(sphere, {.panels_length = 20, .panels_girth = 20, .cluster_ends = true});
  const DoubleBodyFlow flow(m, 1.0, false, Collocation::centroid);
  const auto direct = rms_errors(m, hull_flow(flow, MTermMethod::direct), sphere_flow);
  const auto extrapolated = rms_errors(m, hull_flow(flow, MTermMethod::thesis_extrapolation), sphere_flow);
  // The surface fit on the solver's own flow (panel-average collocation, the default).
  const auto fitted = rms_errors(m, hull_flow(DoubleBodyFlow(m, 1.0, false), MTermMethod::surface_fit), sphere_flow);
  // Tab4 "without extrapolation": 0.8582, 0.7134, 0.7134 — the same failure, within a factor 2.
  EXPECT_NEAR(direct[0] / 0.8582, 1.0, 0.5);
  EXPECT_NEAR(direct[1] / 0.7134, 1.0, 0.5);
  // Tab4 "extrap. 1 (9 nodes)" m1 = 0.07942: reproduced within a factor 2 (m2, m3 are not: 0.19
  // against 0.062, dominated by the pole triangles; docs/validation.md).
  EXPECT_NEAR(extrapolated[0] / 0.07942, 1.0, 0.5);
  // The surface fit at the same grid against the thesis's best column, m1 0.0732 (4-node), m2 and
  // m3 0.0625: the 4 times below (measured 0.0096, 0.0046: 7.6 and 13.6 times).
  EXPECT_LT(fitted[0], 0.0732 / 4);
  EXPECT_LT(fitted[1], 0.06248 / 4);
  EXPECT_LT(fitted[2], 0.06297 / 4);
  // and m4..m6 vanish about the centre for every method's input W (sphere: W x n = 0 exactly).
  EXPECT_LT(fitted[3], 1e-10);
}

TEST(SphereMTerms, SurfaceFitConvergesOnARefinedGrid) {
  const hull::Sphere sphere(1.0, {0, 0, 0});
  auto errors = [&](int stations) {
    const mesh::PanelMesh m = mesh::mesh_body_of_revolution(sphere, {.panels_length = stations, .panels_girth = stations, .cluster_ends = true});
    return rms_errors(m, hull_flow(DoubleBodyFlow(m, 1.0, false), MTermMethod::surface_fit), sphere_flow);
  };
  const auto coarse = errors(20), fine = errors(40);
  // Measured 0.0096 -> 0.0047 (m1) and 0.0046 -> 0.0009 (m2, m3): m1 falls at first order, m2
  // and m3 faster than second; 15 and 70 times below the thesis's best column (its grid's).
  for (const std::size_t j : {0u, 1u, 2u}) EXPECT_LT(fine[j], 0.7 * coarse[j]) << "m" << j + 1;
  EXPECT_LT(fine[0], 0.0732 / 8);
  EXPECT_LT(fine[1], 0.06248 / 8);
}

TEST(RankineOvoidMTerms, DirectAndSurfaceFitAgainstTableTab5) {
  // Test geometry of the thesis: m = 0.04, d = 0.45, stream U = 1 (a = 0.506321, b = 0.111179).
  const hull::RankineOvoid ovoid(2 * testing::ovoid_half_length, 2 * testing::ovoid_half_breadth, {0, 0, 0});
  ASSERT_NEAR(ovoid.source_offset(), testing::ovoid_source_offset, 1e-5);
  ASSERT_NEAR(ovoid.strength_over_speed(), testing::ovoid_strength, 1e-5);
  const mesh::PanelMesh m = mesh::mesh_body_of_revolution(ovoid, {.panels_length = 50, .panels_girth = 20, .cluster_ends = true});
  const DoubleBodyFlow flow(m, 1.0, false, Collocation::centroid);
  const auto direct = rms_errors(m, hull_flow(flow, MTermMethod::direct), ovoid_flow);
  const auto fitted = rms_errors(m, hull_flow(DoubleBodyFlow(m, 1.0, false), MTermMethod::surface_fit), ovoid_flow);
  // Tab5 "without extrapolation": m1 6.355, m2 3.672, m5 1.701.
  EXPECT_NEAR(direct[0] / 6.355, 1.0, 0.5);
  EXPECT_NEAR(direct[1] / 3.672, 1.0, 0.5);
  EXPECT_NEAR(direct[4] / 1.701, 1.0, 0.5);
  // Tab5 best (9-node extrapolation): m1 0.6644, m2 0.2836, m5 0.1379. The fit is 5.5, 11.7 and
  // 11.8 times below at this grid (0.120, 0.024, 0.012), the 4; m1's error sits on the
  // pole fans and their rings, where m1 is 18-36 (docs/validation.md).
  EXPECT_LT(fitted[0], 0.6644 / 4);
  EXPECT_LT(fitted[1], 0.2836 / 4);
  EXPECT_LT(fitted[4], 0.1379 / 4);
  EXPECT_LT(fitted[3], 1e-10) << "m4 = 0 on a body of revolution";
}

TEST(FirstWigleyRestoring, NeumannKelvinColumnAndDoubleBodyCorrectionsAgainstTableCij) {
  const hull::WigleyHull w(*hull::wigley_form("journee-III"));
  const double rho = 1000.0, g = 9.81;
  const mesh::PanelMesh m = mesh::mesh_half_breadth_hull(w, {.panels_length = 80, .panels_girth = 16, .cluster_ends = true});
  const auto h = hydrostatics::compute_hydrostatics(m);
  // NK column, in the thesis's body-axis form without weight (erratum E14): c15 = ρg∇,
  // c33 = ρgA_wp, c55 = ρg(∫x²dA + ∇z_b). Tolerance: the 1 %.
  EXPECT_NEAR(rho * g * h.volume / 762.8, 1.0, 0.01);
  EXPECT_NEAR(rho * g * h.waterplane_area / 6119.0, 1.0, 0.01);
  EXPECT_NEAR(rho * g * (h.waterplane_iyy + h.volume * h.centre_of_buoyancy.z()) / 2821.0, 1.0, 0.01);
  // Double-body corrections at Fr = 0.3 (the table matches 0.3, not 0.2: ΔC ∝ U²).
  const double u = 0.3 * std::sqrt(g * 3.0);
  const auto dc = double_body_speed_correction(m, hull_flow(DoubleBodyFlow(m, u), MTermMethod::surface_fit), rho);
  const mesh::PanelMesh finer = mesh::mesh_half_breadth_hull(w, {.panels_length = 120, .panels_girth = 12, .cluster_ends = true});
  const auto dc_finer = double_body_speed_correction(finer, hull_flow(DoubleBodyFlow(finer, u), MTermMethod::surface_fit), rho);
  // Δc33, Δc51, Δc55 are mesh-converged: 80 x 16 and 120 x 12 agree to 0.1, 0.1 and 0.3 %
  // (160 x 24 within 1.4 % of 120 x 12). Tolerance 3 %.
  for (const auto& [j, k] : {std::pair{2, 2}, std::pair{4, 0}, std::pair{4, 4}}) EXPECT_NEAR(dc(j, k) / dc_finer(j, k), 1.0, 0.03);
  // Δc33 is within the 10 % of the thesis (measured +6.5 %); Δc51 and Δc55 are not
  // (KnownDefects below).
  EXPECT_NEAR(dc(2, 2) / 129.7, 1.0, 0.10);
  // Δc11 and Δc15 reach about 81-92 N/m and -18 to -19 N, 1.3-1.5 times the thesis's 64.11 and -12.83,
  // which its uniform 50 x 10 grid could not resolve at the stem; they still move with the mesh.
  EXPECT_GT(dc(0, 0), 64.11);
  EXPECT_LT(dc(0, 4), -12.83);
}

// The 10 % for Δc51 and Δc55 (thesis table "cij": 39.52 N and 72.77 N m). The converged
// values are 34.3 N (cosine grids to 240 x 24; uniform ones still falling, 36.6 at 200 x 20) and
// 83 N m (-13 %, +14 %). Our thesis-extrapolation on the thesis's own 50 x 10 uniform grid gives
// 39.1 and 67.1 (-1.2 %, -8 %): the table is the thesis's method on its coarse grid.
TEST(KnownDefects, DISABLED_FirstWigleyDc51AndDc55WithinTenPercentOfTheThesis) {
  const hull::WigleyHull w(*hull::wigley_form("journee-III"));
  const mesh::PanelMesh m = mesh::mesh_half_breadth_hull(w, {.panels_length = 80, .panels_girth = 16, .cluster_ends = true});
  const double u = 0.3 * std::sqrt(9.81 * 3.0);
  const auto dc = double_body_speed_correction(m, hull_flow(DoubleBodyFlow(m, u), MTermMethod::surface_fit), 1000.0);
  EXPECT_NEAR(dc(4, 0) / 39.52, 1.0, 0.10);
  EXPECT_NEAR(dc(4, 4) / 72.77, 1.0, 0.10);
}

}  // namespace
}  // namespace seakeep::baseflow
