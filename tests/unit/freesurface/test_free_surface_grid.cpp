// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/freesurface/free_surface_grid.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/free_surface_flow.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace seakeep::freesurface {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double g = 9.81;

// Uniform stations (no end clustering), so that with panels_per_length = panels_length the grid's
// hull-part nodes coincide with the waterline stations and the grid fits the waterline exactly.
constexpr int hull_panels_length = 12;

mesh::PanelMesh small_wigley() {
  return mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                      {.panels_length = hull_panels_length, .panels_girth = 3, .cluster_ends = false});
}

GridOptions small_options() {
  return {.upstream = 0.4, .downstream = 0.8, .side = 0.6, .panels_per_length = hull_panels_length, .waterline_rows = 2};
}

TEST(Waterline, IsThePortWaterlineOfTheHullMesh) {
  const mesh::PanelMesh hull = small_wigley();
  const Waterline wl = waterline_of(hull);
  ASSERT_EQ(wl.x.size(), static_cast<std::size_t>(hull_panels_length + 1));
  const double length = wl.x.back() - wl.x.front();
  const double tol = 16 * eps * length;  // generated coordinates, a few operations each
  EXPECT_NEAR(wl.y.front(), 0.0, tol) << "Wigley waterline closes at the stern";
  EXPECT_NEAR(wl.y.back(), 0.0, tol) << "and at the bow";
  for (std::size_t j = 1; j < wl.x.size(); ++j) EXPECT_GT(wl.x[j], wl.x[j - 1]);
  const double y_max = *std::max_element(wl.y.begin(), wl.y.end());
  EXPECT_GT(y_max, 0.0);
}

TEST(Waterline, RefusesASubmergedBody) {
  mesh::PanelMesh deep("deep", mesh::Symmetry::none);
  const std::array<Vec3, 4> c{Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -1), Vec3(0, 1, -1)};
  deep.add_panel(mesh::Panel(c));
  EXPECT_THROW((void)waterline_of(deep), InputError);
}

TEST(FreeSurfaceGrid, CoversTheRectangleMinusTheWaterplaneWithUpwardNormals) {
  const Waterline wl = waterline_of(small_wigley());
  const GridOptions opt = small_options();
  const FreeSurfaceGrid grid(wl, opt);
  const double length = grid.ship_length();
  ASSERT_EQ(grid.n_panels(), grid.n_streamwise() * grid.n_lines());
  EXPECT_TRUE(grid.mesh().has_port_starboard_symmetry());
  EXPECT_NEAR(grid.x_nodes().front(), wl.x.front() - opt.downstream * length, 8 * eps * length);
  EXPECT_NEAR(grid.x_nodes().back(), wl.x.back() + opt.upstream * length, 8 * eps * length);

  double waterplane = 0.0;  // port half, trapezoidal: exact for the piecewise-linear inner boundary
  for (std::size_t j = 1; j < wl.x.size(); ++j) waterplane += 0.5 * (wl.y[j] + wl.y[j - 1]) * (wl.x[j] - wl.x[j - 1]);
  const double rectangle = (grid.x_nodes().back() - grid.x_nodes().front()) * opt.side * length;
  double area = 0.0, y_top = 0.0;
  for (const auto& p : grid.mesh().panels()) {
    area += p.area();
    EXPECT_EQ(p.n_vertices(), 4u);
    EXPECT_NEAR(p.normal().z(), 1.0, 4 * eps) << "upward normal";
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_EQ(p.vertex(c).z(), 0.0);
      y_top = std::max(y_top, p.vertex(c).y());
    }
  }
  const double tol = 64 * eps * rectangle * static_cast<double>(grid.n_panels());  // O(n) summation
  EXPECT_NEAR(area, rectangle - waterplane, tol);
  EXPECT_NEAR(y_top, opt.side * length, 8 * eps * length);
}

TEST(FreeSurfaceGrid, IsConformingAndNearlySquare) {
  const FreeSurfaceGrid grid(waterline_of(small_wigley()), small_options());
  const double h = grid.nominal_spacing();
  // Rounding the extents to whole panels stretches a part by at most half a panel over its length.
  const double max_stretch = 1.5;
  for (std::size_t k = 0; k < grid.n_lines(); ++k) {
    for (std::size_t i = 0; i < grid.n_streamwise(); ++i) {
      const mesh::Panel& p = grid.mesh().panel(grid.index(i, k));
      const double dx = p.vertex(1).x() - p.vertex(0).x();
      EXPECT_LE(dx, max_stretch * h);
      EXPECT_GE(dx, h / max_stretch);
      EXPECT_LE(p.vertex(3).y() - p.vertex(0).y(), max_stretch * h) << "transverse side <= h in the band";
      if (i + 1 < grid.n_streamwise()) {
        const mesh::Panel& q = grid.mesh().panel(grid.index(i + 1, k));
        EXPECT_EQ(p.vertex(1), q.vertex(0));
        EXPECT_EQ(p.vertex(2), q.vertex(3));
      }
      if (k + 1 < grid.n_lines()) {
        const mesh::Panel& q = grid.mesh().panel(grid.index(i, k + 1));
        EXPECT_EQ(p.vertex(3), q.vertex(0));
        EXPECT_EQ(p.vertex(2), q.vertex(1));
      }
    }
  }
  EXPECT_LE(grid.largest_panel_side(), max_stretch * h);
}

TEST(FreeSurfaceGrid, CollocatesOnePanelUpstreamInTheSameGridLine) {
  const FreeSurfaceGrid grid(waterline_of(small_wigley()), small_options());
  const std::vector<Vec3> p0 = grid.collocation_points();
  ASSERT_EQ(p0.size(), grid.n_panels());
  for (std::size_t k = 0; k < grid.n_lines(); ++k) {
    for (std::size_t i = 0; i < grid.n_streamwise(); ++i) {
      const std::size_t p = grid.index(i, k);
      const auto up = grid.upstream_neighbour(p);
      const Vec3& c = grid.mesh().panel(p).centroid();
      if (i + 1 < grid.n_streamwise()) {
        ASSERT_TRUE(up.has_value());
        EXPECT_EQ(*up, grid.index(i + 1, k));
        EXPECT_EQ(p0[p], grid.mesh().panel(*up).centroid());
        EXPECT_GT(p0[p].x(), c.x()) << "upstream = toward the bow";
        EXPECT_EQ(grid.collocation_panel(p), up);
      } else {
        EXPECT_FALSE(up.has_value());
        EXPECT_FALSE(grid.collocation_panel(p).has_value());
        EXPECT_GT(p0[p].x(), grid.x_nodes().back()) << "one panel ahead of the grid";
        EXPECT_EQ(p0[p].y(), c.y());
      }
      EXPECT_EQ(p0[p].z(), 0.0);
    }
  }
}

TEST(FreeSurfaceGrid, ShiftedRowsCarryTheJumpOfTheirCollocationPanelOnly) {
  // §5.1/§5.3: phi_z(z = 0-) = -sigma/2 of the panel containing P0, nothing from other z = 0
  // panels, and no jump for a P0 ahead of the grid.
  GridOptions opt = small_options();
  opt.side = 0.3;
  opt.upstream = 0.2;
  opt.downstream = 0.2;
  const FreeSurfaceGrid grid(waterline_of(small_wigley()), opt);
  const std::vector<Vec3> p0 = grid.collocation_points();
  influence::AssemblyOptions assembly;
  assembly.blocks.potential = false;
  assembly.images.y = influence::YReflection::even;
  assembly.side = influence::PlaneSide::negative;
  const influence::InfluenceBlocks k = influence::assemble_influence_blocks(p0, grid.mesh(), assembly);
  const double tol = 64 * eps;  // solid angle of an in-plane point: round-off of atan2 sums
  for (std::size_t p = 0; p < grid.n_panels(); ++p) {
    const auto own = grid.collocation_panel(p);
    for (std::size_t q = 0; q < grid.n_panels(); ++q) {
      const double expected = own && *own == q ? -0.5 : 0.0;
      EXPECT_NEAR(k.k1[2](static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(q)), expected, tol);
    }
  }
}

TEST(FreeSurfaceGrid, ZeroShiftCollocatesAtTheCentroids) {
  GridOptions opt = small_options();
  opt.collocation_shift = 0.0;
  const FreeSurfaceGrid grid(waterline_of(small_wigley()), opt);
  for (std::size_t p = 0; p < grid.n_panels(); ++p) {
    EXPECT_EQ(grid.collocation_point(p), grid.mesh().panel(p).centroid());
    EXPECT_EQ(grid.collocation_panel(p), p);
  }
}

TEST(FreeSurfaceGrid, GradedOuterPartsGrowAwayFromTheHullUpToTheCap) {
  const Waterline wl = waterline_of(small_wigley());
  GridOptions opt = small_options();
  opt.upstream = 3.0;
  opt.downstream = 3.0;
  opt.side = 3.0;
  opt.growth = 1.25;
  opt.max_spacing = 0.5;  // 6 nominal spacings
  const FreeSurfaceGrid grid(wl, opt);
  const auto& x = grid.x_nodes();
  const double length = grid.ship_length();
  const double h = grid.nominal_spacing();
  EXPECT_NEAR(x.front(), wl.x.front() - 3.0 * length, 1e-12 * length);
  EXPECT_NEAR(x.back(), wl.x.back() + 3.0 * length, 1e-12 * length);
  // Upstream of the bow: sides grow by at most the ratio (the fit scales them all by one factor,
  // within 10 %) and never exceed the cap; far fewer panels than the uniform 36 per part.
  std::size_t bow = 0;
  while (x[bow] < wl.x.back() - 1e-12) ++bow;
  double previous = h;
  std::size_t upstream_panels = 0;
  for (std::size_t i = bow; i + 1 < x.size(); ++i, ++upstream_panels) {
    const double side = x[i + 1] - x[i];
    EXPECT_LE(side, 1.25 * previous * (1.0 + 1e-9) + 1e-12);
    EXPECT_LE(side, 0.5 * length * 1.1);
    previous = side;
  }
  EXPECT_LT(upstream_panels, 15u);
  EXPECT_NEAR(previous, 0.5 * length, 0.02 * length);  // reached the cap
  // The downstream part mirrors it; the side lines grow the same way.
  EXPECT_NEAR(x[1] - x[0], previous, 1e-9 * length);
  // The fit stretches by at most half the last side over the part (here 6 %).
  EXPECT_LE(grid.largest_panel_side(), 0.5 * length * 1.1);
  // growth outside [1, 2] and a negative cap are refused.
  opt.growth = 0.9;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
  opt.growth = 1.2;
  opt.max_spacing = -1.0;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
}

TEST(FreeSurfaceGrid, RefinedWaterlineRowsStartAtAFractionOfTheSpacingAndGrowToIt) {
  const Waterline wl = waterline_of(small_wigley());
  GridOptions opt = small_options();
  const FreeSurfaceGrid uniform(wl, opt);
  opt.waterline_refinement = 1.0;
  EXPECT_EQ(FreeSurfaceGrid(wl, opt).n_lines(), uniform.n_lines());  // 1 is the uniform grid
  opt.waterline_refinement = 4.0;
  const FreeSurfaceGrid grid(wl, opt);
  const double h = grid.nominal_spacing();
  EXPECT_NEAR(grid.band_half_width(), uniform.band_half_width(), 1e-15);
  // Row widths at the upstream end (no hull: the band is widest, y_band) and amidships.
  const auto widths = [&](std::size_t i) {
    std::vector<double> w;
    for (std::size_t k = 0; k < grid.n_waterline_rows(); ++k) {
      const auto& panel = grid.mesh().panel(grid.index(i, k));
      w.push_back(panel.vertex(3).y() - panel.vertex(0).y());
    }
    return w;
  };
  const auto ends = widths(grid.n_streamwise() - 1);
  // The first row h / 4, scaled down by at most one row in the band to fit it exactly.
  EXPECT_LE(ends.front(), h / 4.0 * (1.0 + 1e-12));
  EXPECT_GE(ends.front(), h / 4.0 * (1.0 - h / grid.band_half_width()));
  for (std::size_t k = 1; k < ends.size(); ++k) {
    EXPECT_LE(ends[k], waterline_refinement_growth * ends[k - 1] * (1.0 + 1e-12)) << "row " << k;
    EXPECT_LE(ends[k], h * (1.0 + 1e-12)) << "row " << k;
  }
  EXPECT_GT(grid.n_waterline_rows(), uniform.n_waterline_rows());
  std::size_t mid = 0;
  while (grid.x_nodes()[mid + 1] < 0.5 * (wl.x.front() + wl.x.back())) ++mid;
  EXPECT_LT(widths(mid).front(), ends.front());  // the hull narrows the band there
  opt.waterline_refinement = 0.5;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
  opt.waterline_refinement = 20.0;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
}

TEST(FreeSurfaceGrid, RefusesFractionalShiftsAndBadExtents) {
  const Waterline wl = waterline_of(small_wigley());
  GridOptions opt = small_options();
  opt.collocation_shift = 0.5;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
  opt = small_options();
  opt.side = 0.01;  // narrower than the waterline band
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
  opt = small_options();
  opt.panels_per_length = 0.5;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
  opt = small_options();
  opt.upstream = -0.1;
  EXPECT_THROW(FreeSurfaceGrid(wl, opt), InputError);
  EXPECT_THROW(FreeSurfaceGrid(Waterline{{0.0, 0.0}, {0.0, 0.1}}, small_options()), InputError);
  const FreeSurfaceGrid grid(wl, small_options());
  EXPECT_THROW((void)grid.collocation_point(grid.n_panels()), InputError);
  EXPECT_THROW((void)grid.upstream_neighbour(grid.n_panels()), InputError);
}

TEST(Resolution, DownstreamWavenumbersSolveTheDispersionRelation) {
  const double omega = 2.0, speed = 1.5;
  const auto [k1, k2] = downstream_wavenumbers(omega, speed, g);
  ASSERT_LT(k1, k2);
  for (const double k : {k1, k2}) {
    const double residual = (omega - speed * k) * (omega - speed * k) - g * k;
    EXPECT_NEAR(residual, 0.0, 64 * eps * g * k2) << "k = " << k;
  }
  // U -> 0: the long wave tends to the zero-speed wave omega^2 / g.
  const auto [k1_slow, k2_slow] = downstream_wavenumbers(omega, 1e-6, g);
  EXPECT_NEAR(k1_slow, omega * omega / g, 1e-5 * omega * omega / g);
  EXPECT_GT(k2_slow, 1e10);
}

TEST(Resolution, WarnsWithNumbersBelowTheThreshold) {
  const FreeSurfaceGrid grid(waterline_of(small_wigley()), small_options());
  const double length = grid.ship_length();
  // The thesis's sensitivity case: Fr 0.3, omega sqrt(L/g) = 3.5; the short downstream wave is
  // ~0.21 L, about 2.5 of these 12-per-length panels.
  const double speed = 0.3 * std::sqrt(g * length);
  const double omega = 3.5 * std::sqrt(g / length);
  const ResolutionReport r = check_resolution(grid, omega, speed, g);
  EXPECT_NEAR(r.radiated_wavelength, 2 * std::numbers::pi * g / (omega * omega), 8 * eps * length);
  EXPECT_LT(r.short_downstream_wavelength, r.radiated_wavelength);
  EXPECT_EQ(r.shortest_wavelength, r.short_downstream_wavelength);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("panels per wavelength"), std::string::npos) << r.warnings[0];
  // A long wave at zero speed is resolved: no warning.
  const ResolutionReport calm = check_resolution(grid, 1.0 * std::sqrt(g / length), 0.0, g);
  EXPECT_GT(calm.panels_per_wavelength, default_min_panels_per_wavelength);
  EXPECT_TRUE(calm.warnings.empty());
}

TEST(Resolution, ShiftedCollocationNeedsTauAboveAQuarter) {
  const double speed = 2.0;
  EXPECT_NO_THROW(require_supercritical(1.05 * g / speed, speed, g));
  EXPECT_THROW(require_supercritical(0.2 * g / speed, speed, g), InputError);
  EXPECT_THROW(require_supercritical(0.25 * g / speed, speed, g), InputError);
  EXPECT_THROW(require_supercritical(1.0, 0.0, g), InputError);
}

TEST(SurfaceFlow, IsTheStreamForNeumannKelvinAndConsistentForTheDoubleBody) {
  const double speed = 1.3;
  for (const auto& f : uniform_surface_flow(3, speed)) {
    EXPECT_EQ(f.u, -speed);
    EXPECT_EQ(f.v, 0.0);
    EXPECT_EQ(f.phi_zz + f.dx_w2 + f.dy_w2, 0.0);
  }
  const mesh::PanelMesh hull = small_wigley();
  const baseflow::DoubleBodyFlow flow(hull, speed);
  // d(W^2)/dx by central differences of the evaluated W along x beside the hull.
  const Vec3 p(0.1, 0.35, 0.0);
  const double dx = 1e-4;  // step [m]: truncation ~ dx^2 * W''' well below the tolerance
  const std::vector<Vec3> pts{p, p + Vec3(dx, 0, 0), p - Vec3(dx, 0, 0), p + Vec3(0, dx, 0), p - Vec3(0, dx, 0)};
  const auto f = surface_flow(flow, pts);
  const auto w2 = [&](std::size_t j) { return f[j].u * f[j].u + f[j].v * f[j].v; };
  const double fd_tol = 1e-6 * speed * speed;  // differencing error ~ eps W^2 / dx plus O(dx^2)
  EXPECT_NEAR(f[0].dx_w2, (w2(1) - w2(2)) / (2 * dx), fd_tol);
  EXPECT_NEAR(f[0].dy_w2, (w2(3) - w2(4)) / (2 * dx), fd_tol);
  EXPECT_NEAR(f[0].phi_zz, -((f[1].u - f[2].u) + (f[3].v - f[4].v)) / (2 * dx), fd_tol);
  EXPECT_LT(f[0].u, 0.0);
}

}  // namespace
}  // namespace seakeep::freesurface
