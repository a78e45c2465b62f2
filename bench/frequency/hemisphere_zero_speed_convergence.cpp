// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// Floating hemisphere at zero speed with the beach radiation condition (issue 8): heave and
/// surge added mass and damping against Hulme's multipole solution (analytic/floating_hemisphere),
/// and their sensitivity to the hull mesh, the free-surface spacing, the undamped margin and the
/// beach width and strength. Prints the tables of docs/validation.md ("Zero speed").
///   hemisphere_zero_speed_convergence [study]   study: default | hull | spacing | beach | all | high | finer | ...

#include "seakeep/analytic/floating_hemisphere.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace seakeep;

constexpr double a = 1.0;  // radius [m]

struct Setting {
  int hull_length = 32, hull_girth = 12;
  bool cluster_ends = true;  // false with hull_length = panels_per_length: the grid meets the hull's waterline vertices
  frequency::HullCollocation collocation = frequency::HullCollocation::panel_average;
  frequency::BeachGridSettings grid;
  frequency::RadiationCondition condition{frequency::RadiationConditionKind::beach, 1.0, 1.0};
};

// The finest hull of the "finer" study: 96 x 28 panels, 60 free-surface panels per diameter at the hull.
Setting finest_hull(Setting s) {
  s.hull_length = 96;
  s.hull_girth = 28;
  s.grid.panels_per_length = 60.0;
  return s;
}

void run(const Setting& s, const std::vector<double>& kas, const char* label) {
  const Environment env;
  const hull::Sphere body(a, Eigen::Vector3d::Zero(), hull::RevolutionPart::below_waterline);
  const mesh::PanelMesh hull =
      mesh::mesh_body_of_revolution(body, {.panels_length = s.hull_length, .panels_girth = s.hull_girth,
                                           .cluster_ends = s.cluster_ends});
  const freesurface::Waterline wl = freesurface::waterline_of(hull);
  const double mass = 2.0 / 3.0 * std::numbers::pi * env.rho * a * a * a;
  std::printf("# %s: hull %d x %d (%zu panels, %s), spacing %.3g a (hull), %.3g per wavelength, margin %.3g wavelengths, "
              "growth %.3g, beach %.3g wavelengths x strength %.3g\n",
              label, s.hull_length, s.hull_girth, hull.n_panels(),
              s.collocation == frequency::HullCollocation::centroid ? "centroids" : "panel averages", 2.0 * a / s.grid.panels_per_length,
              s.grid.panels_per_wavelength, s.grid.margin, s.grid.growth, s.condition.beach_width,
              s.condition.beach_strength);
  std::printf("#  Ka     N_fs   a33      ref      err%%    b33      ref      err%%    a11      ref      err%%    b11      ref      err%%   seconds\n");
  for (const double ka : kas) {
    const double omega = std::sqrt(ka * env.g / a);
    const auto t0 = std::chrono::steady_clock::now();
    const freesurface::FreeSurfaceGrid grid(wl, frequency::beach_grid_options(wl, omega, 0.0, env.g, s.condition, s.grid));
    const frequency::RankineSolver solver(hull, grid, 0.0, env, Eigen::Vector3d::Zero(), frequency::ForceForm::pressure,
                                          s.condition, s.collocation);
    const auto c = solver.radiation(omega);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto h = analytic::hemisphere_heave(ka);
    const auto su = analytic::hemisphere_surge(ka);
    const double v[4] = {c.added_mass(2, 2) / mass, c.damping(2, 2) / (mass * omega), c.added_mass(0, 0) / mass,
                         c.damping(0, 0) / (mass * omega)};
    const double r[4] = {h.added_mass, h.damping, su.added_mass, su.damping};
    std::printf("%6.3f %6zu", ka, grid.n_panels());
    for (int k = 0; k < 4; ++k) std::printf("  %7.4f  %7.4f %6.2f", v[k], r[k], 100.0 * (v[k] / r[k] - 1.0));
    std::printf("  %6.1f\n", seconds);
    std::fflush(stdout);
  }
}

// The omega -> infinity limit (phi = 0 on z = 0: the half of a sphere translating in unbounded
// fluid in heave, a33 = 0.5) and the rigid lid (the same in surge, a11 = 0.5), on a grid of
// 2 diameters: the hull-mesh error alone.
void limits(int hull_length, int hull_girth, frequency::HullCollocation collocation) {
  const Environment env;
  const hull::Sphere body(a, Eigen::Vector3d::Zero(), hull::RevolutionPart::below_waterline);
  const mesh::PanelMesh hull = mesh::mesh_body_of_revolution(body, {.panels_length = hull_length, .panels_girth = hull_girth});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 2.0, .downstream = 2.0, .side = 2.5, .panels_per_length = 10,
                                           .waterline_rows = 4, .collocation_shift = 0.0, .growth = 1.2, .max_spacing = 0.5});
  const frequency::RankineSolver solver(hull, grid, 0.0, env, Eigen::Vector3d::Zero(), frequency::ForceForm::pressure,
                                        {}, collocation);
  const double mass = 2.0 / 3.0 * std::numbers::pi * env.rho * a * a * a;
  const auto inf = solver.limit(frequency::SurfaceCondition::infinite_frequency);
  const auto lid = solver.limit(frequency::SurfaceCondition::rigid_lid);
  const auto h_inf = analytic::hemisphere_heave_limit(analytic::FrequencyLimit::infinite);
  const auto s_lid = analytic::hemisphere_surge_limit(analytic::FrequencyLimit::zero);
  const auto h_lid = analytic::hemisphere_heave_limit(analytic::FrequencyLimit::zero);
  const auto s_inf = analytic::hemisphere_surge_limit(analytic::FrequencyLimit::infinite);
  std::printf("# limits, hull %d x %d (%zu panels, %s): a33(inf) %.4f (ref %.4f)  a11(0) %.4f (ref %.4f)  a33(0) %.4f (ref %.4f)  a11(inf) %.4f (ref %.4f)\n",
              hull_length, hull_girth, hull.n_panels(),
              collocation == frequency::HullCollocation::centroid ? "centroids" : "panel averages", inf.added_mass(2, 2) / mass, h_inf.added_mass,
              lid.added_mass(0, 0) / mass, s_lid.added_mass, lid.added_mass(2, 2) / mass, h_lid.added_mass,
              inf.added_mass(0, 0) / mass, s_inf.added_mass);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string study = argc > 1 ? argv[1] : "default";
  const std::vector<double> kas{0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 2.5, 3.0};
  const Setting base;
  if (study == "limits" || study == "all")
    for (const auto c : {frequency::HullCollocation::centroid, frequency::HullCollocation::panel_average})
      for (const auto& [nl, ng] : {std::pair{16, 6}, std::pair{24, 8}, std::pair{48, 16}}) limits(nl, ng, c);
  if (study == "default" || study == "all") run(base, kas, "default");
  if (study == "hull" || study == "all") {
    for (const auto& [nl, ng] : {std::pair{16, 6}, std::pair{24, 8}, std::pair{48, 16}}) {
      Setting s = base;
      s.hull_length = nl;
      s.hull_girth = ng;
      run(s, {0.3, 1.0, 2.0}, "hull mesh");
      s.collocation = frequency::HullCollocation::centroid;
      run(s, {0.3, 1.0, 2.0}, "hull mesh");
    }
  }
  if (study == "high") {  // the short-wave end on finer meshes
    for (const auto& [nl, ng, ppl] : {std::tuple{48, 16, 20.0}, std::tuple{32, 12, 30.0}, std::tuple{48, 16, 30.0}}) {
      Setting s = base;
      s.hull_length = nl;
      s.hull_girth = ng;
      s.grid.panels_per_length = ppl;
      run(s, {2.5, 3.0}, "short waves");
    }
  }
  if (study == "finer") {  // the short-wave end, refined further (compressed solver above 6000 unknowns)
    for (const auto& [nl, ng, ppl] : {std::tuple{64, 20, 40.0}, std::tuple{96, 28, 60.0}}) {
      Setting s = base;
      s.hull_length = nl;
      s.hull_girth = ng;
      s.grid.panels_per_length = ppl;
      run(s, {2.5, 3.0}, "short waves, finer");
    }
  }
  if (study == "finer-outer") {  // the finest hull of "finer": outer resolution, zone width and margin
    Setting s = finest_hull(base);
    Setting t = s;
    t.grid.panels_per_wavelength = 20.0;
    run(t, {3.0}, "short waves, finest hull, outer spacing");
    t = s;
    t.condition.beach_width = 2.0;
    run(t, {3.0}, "short waves, finest hull, beach width");
    t = s;
    t.grid.margin = 1.0;
    run(t, {3.0}, "short waves, finest hull, margin");
  }
  if (study == "finest") {  // every Ka on the finest hull with the wider zone and margin of "finer-outer"
    Setting s = finest_hull(base);
    s.condition.beach_width = 2.0;
    s.grid.margin = 1.0;
    run(s, kas, "finest hull, beach 2 wavelengths, margin 1");
  }
  if (study == "finest-zone") {  // is "finest" converged in the zone? A wider zone, a wider margin, 20 per wavelength
    Setting s = finest_hull(base);
    s.condition.beach_width = 3.0;
    s.grid.margin = 1.0;
    run(s, {2.5, 3.0}, "finest hull, beach 3 wavelengths, margin 1");
    s.condition.beach_width = 2.0;
    s.grid.margin = 1.5;
    run(s, {2.5, 3.0}, "finest hull, beach 2 wavelengths, margin 1.5");
    s.grid.margin = 1.0;
    s.grid.panels_per_wavelength = 20.0;
    run(s, {2.5, 3.0}, "finest hull, beach 2 wavelengths, margin 1, 20 per wavelength");
  }
  if (study == "matched") {  // the grid's first line on the hull's waterline polygon (no gaps)
    for (const int n : {20, 30}) {
      Setting s = base;
      s.hull_length = n;
      s.cluster_ends = false;
      s.grid.panels_per_length = n;
      run(s, {1.0, 2.0, 3.0}, "matched waterline");
    }
  }
  if (study == "high-beach") {  // the short-wave end: outer resolution and the zone
    Setting s = base;
    s.grid.panels_per_wavelength = 20.0;
    run(s, {2.5, 3.0}, "short waves, outer spacing");
    s = base;
    s.condition.beach_width = 2.0;
    run(s, {2.5, 3.0}, "short waves, beach width");
    s = base;
    s.condition.beach_strength = 0.5;
    run(s, {2.5, 3.0}, "short waves, beach strength");
  }
  if (study == "ci") {  // the cheap setting of tests/validation/zero_speed/test_hemisphere.cpp
    Setting s = base;
    s.hull_length = 24;
    s.hull_girth = 8;
    s.grid.growth = 1.2;
    run(s, {1.0, 2.0}, "ci");
  }
  if (study == "spacing" || study == "all") {
    for (const double ppw : {7.0, 14.0}) {
      Setting s = base;
      s.grid.panels_per_wavelength = ppw;
      run(s, {0.3, 1.0, 2.0}, "outer spacing");
    }
    for (const double ppl : {10.0, 30.0}) {
      Setting s = base;
      s.grid.panels_per_length = ppl;
      run(s, {0.3, 1.0, 2.0}, "spacing at the hull");
    }
  }
  if (study == "beach" || study == "all") {
    for (const double margin : {0.25, 1.0}) {
      Setting s = base;
      s.grid.margin = margin;
      run(s, {0.3, 1.0, 2.0}, "undamped margin");
    }
    for (const double width : {0.5, 2.0}) {
      Setting s = base;
      s.condition.beach_width = width;
      run(s, {0.3, 1.0, 2.0}, "beach width");
    }
    for (const double strength : {0.5, 2.0}) {
      Setting s = base;
      s.condition.beach_strength = strength;
      run(s, {0.3, 1.0, 2.0}, "beach strength");
    }
  }
  return 0;
}
