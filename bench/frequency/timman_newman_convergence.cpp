// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Prints the Timman-Newman tables of docs/validation.md: for fore-aft symmetric bodies
// T35 = -T53 (equation sheet §7), i.e. a35 + a53 = 0 and b35 + b53 = 0, exact for the
// Neumann-Kelvin problem and approximate for the double body (erratum E12). Bodies: a submerged
// prolate spheroid (no waterline) and Journée's Wigley III (surface piercing), Fr 0.3, both
// force forms (pressure, Tuck), over free-surface densities.
// Run: build/release/bench/timman_newman_convergence [spheroid|wigley|both] [ppl,...]

#include "arguments.hpp"
#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  const std::string which = argc > 1 ? argv[1] : "both";
  const std::vector<double> ppls = parse_list(argc > 2 ? argv[2] : "10,20,30");
  const Environment env;
  const double froude = 0.3;
  const std::vector<double> omegas_nd{2.0, 3.0, 4.0, 5.0, 6.0};
  struct Body {
    std::string name;
    mesh::PanelMesh hull;
    freesurface::Waterline waterline;
  };
  std::vector<Body> bodies;
  if (which != "wigley") {
    // Spheroid L = 3 m, D = 0.4 m, axis 0.3 m below z = 0: a slender submerged body of the Wigley's length.
    const hull::Spheroid spheroid(3.0, 0.4, Eigen::Vector3d(0.0, 0.0, -0.3));
    bodies.push_back({"submerged spheroid L = 3 m, D = 0.4 m, axis depth 0.3 m",
                      mesh::mesh_body_of_revolution(spheroid, {.panels_length = 40, .panels_girth = 12}),
                      freesurface::Waterline{{-1.5, 1.5}, {0.0, 0.0}}});
  }
  if (which != "spheroid") {
    auto hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                             {.panels_length = 50, .panels_girth = 10});
    auto wl = freesurface::waterline_of(hull);
    bodies.push_back({"Wigley III (surface piercing)", std::move(hull), std::move(wl)});
  }
  for (const auto& body : bodies) {
    const double length = 3.0;
    const double speed = froude * std::sqrt(env.g * length);
    const double volume = hydrostatics::compute_hydrostatics(body.hull).volume;
    const double scale_a = env.rho * volume * length;
    const double scale_b = scale_a / std::sqrt(length / env.g);
    std::printf("%s, Fr %.1f, %zu hull panels (half)\n\n", body.name.c_str(), froude, body.hull.n_panels());
    std::printf("| base flow | force form | ppl | omega' | a35 | a53 | |a35+a53|/max | b35 | b53 | |b35+b53|/max |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    const baseflow::DoubleBodyFlow db(body.hull, 1.0, /*mirror_in_free_surface=*/true);
    for (const std::string lin : {"neumann-kelvin", "double-body"})
      for (const auto form : {frequency::ForceForm::pressure, frequency::ForceForm::tuck})
        for (const double ppl : ppls) {
          const freesurface::FreeSurfaceGrid grid(body.waterline,
                                                  {.upstream = 0.4, .downstream = 0.8, .side = 1.0, .panels_per_length = ppl});
          const auto flow = lin == "neumann-kelvin"
                                ? frequency::neumann_kelvin_samples(body.hull, grid, speed)
                                : frequency::double_body_samples(db, grid, speed, baseflow::MTermMethod::surface_fit);
          const frequency::RankineSolver solver(body.hull, grid, flow, env, Eigen::Vector3d::Zero(), form);
          for (const double w : omegas_nd) {
            const auto c = solver.radiation(w * std::sqrt(env.g / length));
            const double a35 = c.added_mass(2, 4) / scale_a, a53 = c.added_mass(4, 2) / scale_a;
            const double b35 = c.damping(2, 4) / scale_b, b53 = c.damping(4, 2) / scale_b;
            std::printf("| %s | %s | %.0f | %.1f | %.5f | %.5f | %.3f | %.5f | %.5f | %.3f |\n", lin.c_str(),
                        form == frequency::ForceForm::tuck ? "Tuck" : "pressure", ppl, w, a35, a53,
                        std::abs(a35 + a53) / std::max(std::abs(a35), std::abs(a53)), b35, b53,
                        std::abs(b35 + b53) / std::max(std::abs(b35), std::abs(b53)));
            std::fflush(stdout);
          }
        }
    std::printf("\n");
  }
}
