// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// m_j by surface fit against the analytic double-body flows of the sphere and the Rankine ovoid
// (theory/4 §4.7; the thesis's tables Tab4/Tab5), and the first Wigley's restoring corrections
// against the thesis's table "cij" (docs/validation.md, "m_j terms" and "First Wigley restoring").
//
//   m_terms_convergence fits    the fit settings against both collocations (how the default was chosen)
//   m_terms_convergence bodies  the default fit against the grid
//   m_terms_convergence wigley  Δc at Fr 0.3 against the grid
// RMS of the absolute differences over the stored half, U = 1, R = 1 (as the test
// tests/validation/baseflow/test_m_terms_and_restoring.cpp).

#include "../../tests/validation/baseflow/analytic_double_body.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace seakeep;
using baseflow::Vec3;
using baseflow::testing::Exact;
using baseflow::testing::ovoid_flow;
using baseflow::testing::rms_errors;
using baseflow::testing::sphere_flow;

struct Body {
  std::string name;
  const hull::BodyOfRevolution* body;
  int stations, girth;  // girth: panels round the half section (the thesis's quarter is half that)
  Exact exact;
};

void fits(const std::vector<Body>& bodies) {
  const std::vector<baseflow::SurfaceFitOptions> settings = {{2, 1.6, 3, 4.0}, {3, 2.2, 3, 4.0}, {3, 2.6, 4, 6.0},
                                                             {3, 3.0, 4, 6.0}, {4, 3.0, 4, 6.0}, {4, 3.5, 4, 6.0}};
  std::printf("| collocation | body, grid (quarter) | degree | radius | pole degree | pole radius | m1 | m2 | m5 |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const auto collocation : {baseflow::Collocation::centroid, baseflow::Collocation::panel_average}) {
    for (const Body& b : bodies) {
      const auto m = mesh::mesh_body_of_revolution(*b.body, {.panels_length = b.stations, .panels_girth = b.girth, .cluster_ends = true});
      const baseflow::DoubleBodyFlow flow(m, 1.0, false, collocation);
      for (const auto& s : settings) {
        const auto e = rms_errors(m, baseflow::hull_flow(flow, baseflow::MTermMethod::surface_fit, Vec3::Zero(), s), b.exact);
        std::printf("| %s | %s %d × %d | %d | %.1f | %d | %.1f | %.4f | %.4f | %.4f |\n",
                    collocation == baseflow::Collocation::centroid ? "centroid" : "panel average", b.name.c_str(), b.stations,
                    b.girth / 2, s.degree, s.radius, s.pole_degree, s.pole_radius, e[0], e[1], e[4]);
        std::fflush(stdout);
      }
    }
  }
}

void bodies_convergence(const std::vector<Body>& bodies) {
  std::printf("| body, grid (quarter) | N (half) | m1 | m2 | m5 |\n|---|---|---|---|---|\n");
  for (const Body& b : bodies) {
    const auto m = mesh::mesh_body_of_revolution(*b.body, {.panels_length = b.stations, .panels_girth = b.girth, .cluster_ends = true});
    const auto e = rms_errors(m, baseflow::hull_flow(baseflow::DoubleBodyFlow(m, 1.0, false), baseflow::MTermMethod::surface_fit), b.exact);
    std::printf("| %s %d × %d | %zu | %.4f | %.4f | %.4f |\n", b.name.c_str(), b.stations, b.girth / 2, m.n_panels(), e[0], e[1], e[4]);
    std::fflush(stdout);
  }
}

void wigley() {
  const hull::WigleyHull w(*hull::wigley_form("journee-III"));
  const double rho = 1000.0, u = 0.3 * std::sqrt(9.81 * 3.0);
  struct Grid {
    int length, girth;
    bool cosine;
    baseflow::MTermMethod method;
  };
  // The thesis's extrapolation on the thesis's centroid collocation, the fit on the solver's
  // panel averages (as the m_j tables above). Uniform grids like the thesis's converge from above
  // in Δc51, cosine ones from below.
  using baseflow::MTermMethod;
  std::printf("| grid | m_j | Δc11 [N/m] | Δc15 [N] | Δc33 [N/m] | Δc51 [N] | Δc55 [N m] |\n|---|---|---|---|---|---|---|\n");
  for (const Grid g : {Grid{40, 8, false, MTermMethod::thesis_extrapolation}, Grid{50, 10, false, MTermMethod::thesis_extrapolation},
                       Grid{100, 20, false, MTermMethod::thesis_extrapolation}, Grid{40, 8, false, MTermMethod::surface_fit},
                       Grid{50, 10, false, MTermMethod::surface_fit}, Grid{100, 20, false, MTermMethod::surface_fit},
                       Grid{200, 20, false, MTermMethod::surface_fit}, Grid{40, 8, true, MTermMethod::surface_fit},
                       Grid{80, 16, true, MTermMethod::surface_fit}, Grid{120, 12, true, MTermMethod::surface_fit},
                       Grid{160, 24, true, MTermMethod::surface_fit}, Grid{240, 24, true, MTermMethod::surface_fit}}) {
    const auto m = mesh::mesh_half_breadth_hull(w, {.panels_length = g.length, .panels_girth = g.girth, .cluster_ends = g.cosine});
    const bool thesis = g.method == MTermMethod::thesis_extrapolation;
    const baseflow::DoubleBodyFlow flow(m, u, true, thesis ? baseflow::Collocation::centroid : baseflow::Collocation::panel_average);
    const auto dc = baseflow::double_body_speed_correction(m, baseflow::hull_flow(flow, g.method), rho);
    std::printf("| %d × %d %s | %s | %.1f | %.2f | %.1f | %.2f | %.2f |\n", g.length, g.girth, g.cosine ? "cosine" : "uniform",
                thesis ? "thesis extrapolation" : "surface fit", dc(0, 0), dc(0, 4), dc(2, 2), dc(4, 0), dc(4, 4));
    std::fflush(stdout);
  }
  std::printf("| thesis (50 × 10 uniform) | 9-node extrapolation | 64.11 | -12.83 | 129.7 | 39.52 | 72.77 |\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "bodies";
  const hull::Sphere sphere(1.0, {0, 0, 0});
  const hull::RankineOvoid ovoid(2 * baseflow::testing::ovoid_half_length, 2 * baseflow::testing::ovoid_half_breadth, {0, 0, 0});
  if (which == "fits") {
    fits({{"sphere", &sphere, 20, 20, sphere_flow}, {"sphere", &sphere, 40, 40, sphere_flow},
          {"ovoid", &ovoid, 50, 20, ovoid_flow}, {"ovoid", &ovoid, 100, 20, ovoid_flow}});
  } else if (which == "bodies") {
    bodies_convergence({{"sphere", &sphere, 20, 20, sphere_flow}, {"sphere", &sphere, 40, 40, sphere_flow},
                        {"sphere", &sphere, 80, 80, sphere_flow}, {"ovoid", &ovoid, 50, 20, ovoid_flow},
                        {"ovoid", &ovoid, 100, 20, ovoid_flow}, {"ovoid", &ovoid, 100, 40, ovoid_flow},
                        {"ovoid", &ovoid, 200, 40, ovoid_flow}});
  } else if (which == "wigley") {
    wigley();
  } else {
    std::fprintf(stderr, "usage: m_terms_convergence fits|bodies|wigley\n");
    return 2;
  }
  return 0;
}
