// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Prints the sensitivity tables of docs/validation.md for the frequency-domain Rankine solver:
// the thesis's case (first Wigley = Journée III, L = 3 m, Fr 0.3, omega sqrt(L/g) = 3.5, head
// seas, lambda/L = 1.380; hull 50 x 10 panels on the half hull) over free-surface densities and
// the three extents of the thesis (theory/3 §3.1), against table contab1/contab2/contab3.
// Run: build/release/bench/rankine_convergence [nk|db|both] [ppl,...] [grids: 1,2,3] [pressure|tuck] [omega',...]

#include "arguments.hpp"
#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/motions/equation_of_motion.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  using Vec3 = Eigen::Vector3d;
  const std::string which = argc > 1 ? argv[1] : "both";
  const std::vector<double> ppls = parse_list(argc > 2 ? argv[2] : "10,15,20,25,30");
  const std::vector<double> grid_ids = parse_list(argc > 3 ? argv[3] : "1");
  const auto form = argc > 4 && std::string(argv[4]) == "tuck" ? frequency::ForceForm::tuck : frequency::ForceForm::pressure;
  const std::vector<double> omegas_nd = parse_list(argc > 5 ? argv[5] : "3.5");
  const Environment env;
  const hull::WigleyHull wigley(*hull::wigley_form("journee-III"));
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 50, .panels_girth = 10});
  const auto hs = hydrostatics::compute_hydrostatics(hull);
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double draft = hs.draft();
  const double speed = 0.3 * std::sqrt(env.g * length);
  const double rv = env.rho * hs.volume;
  const double volume = hs.volume;
  const double t = std::sqrt(length / env.g);
  // Mass: free floating, CG 10 % of the draft below z = 0 (theory/3 §4.0), k_yy = 0.25 L.
  const auto mass = hydrostatics::mass_from_radii_of_gyration(rv, {hs.centre_of_buoyancy.x(), 0.0, -0.1 * draft},
                                                              {0.35 * hs.beam(), 0.25 * length, 0.25 * length});
  std::printf("Journée III L = %.3f m, hull %zu panels (half), U = %.4f m/s (Fr 0.3), head seas, %s force form\n\n", length,
              hull.n_panels(), speed, form == frequency::ForceForm::tuck ? "Tuck" : "pressure");
  struct Extent {
    double up, down, side;
  };
  const Extent extents[] = {{0.4, 0.8, 1.0}, {0.4, 0.8, 1.6}, {0.8, 1.4, 1.6}};
  std::optional<baseflow::DoubleBodyFlow> db;
  for (const std::string lin : {"nk", "db"}) {
    if (which != "both" && which != lin) continue;
    if (lin == "db") db.emplace(hull, 1.0);
    const auto c_hs = hydrostatics::restoring_matrix(hs, mass, env);
    hydrostatics::Matrix6 c_total = c_hs;
    if (lin == "db") c_total += speed * speed * baseflow::double_body_speed_correction(hull, baseflow::hull_flow(*db, baseflow::MTermMethod::surface_fit), env.rho);
    std::printf("%s\n\n| grid | ppl | N (half) | omega\' | lambda/L | a33 | b33 | a55 | b55 | a35 | b35 | a53 | b53 | |X3| | |X5| | |X5 FK| | xi3/A | arg xi3 | xi5 L/A | arg xi5 | build s | solve s |\n",
                lin == "nk" ? "Neumann-Kelvin" : "double body (m_j surface fit)");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const double gid : grid_ids) {
      const Extent e = extents[static_cast<int>(gid) - 1];
      for (const double ppl : ppls) {
        const freesurface::FreeSurfaceGrid grid(wl, {.upstream = e.up, .downstream = e.down, .side = e.side, .panels_per_length = ppl});
        const auto flow = lin == "nk" ? frequency::neumann_kelvin_samples(hull, grid, speed)
                                      : frequency::double_body_samples(*db, grid, speed, baseflow::MTermMethod::surface_fit);
        const frequency::RankineSolver solver(hull, grid, flow, env, Vec3::Zero(), form);
        for (const double omega_nd : omegas_nd) {
        const double omega = omega_nd * std::sqrt(env.g / length);
        const frequency::IncidentWave wave = frequency::incident_wave_at_encounter(omega, speed, std::numbers::pi, env.g);
        const double k0 = wave.wave_number;
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = solver.solve(omega, std::span(&wave, 1));
        const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const auto& a = r.radiation.added_mass;
        const auto& b = r.radiation.damping;
        // Heave-pitch motions from the 6 x 6 equations at this one frequency.
        const auto m6 = hydrostatics::mass_matrix(mass);
        const Eigen::Matrix<std::complex<double>, 6, 6> z =
            (-omega * omega * (m6 + a) + std::complex<double>(0, omega) * b + c_total).cast<std::complex<double>>();
        Eigen::Matrix<std::complex<double>, 6, 1> xi = Eigen::Matrix<std::complex<double>, 6, 1>::Zero();
        Eigen::Matrix2cd z2;
        z2 << z(2, 2), z(2, 4), z(4, 2), z(4, 4);
        const Eigen::Vector2cd x2 = z2.inverse() * Eigen::Vector2cd(r.excitation[0](2), r.excitation[0](4));
        xi(2) = x2(0);
        xi(4) = x2(1);
        const double deg = 180.0 / std::numbers::pi;
        std::printf("| %d | %.0f | %zu | %.2f | %.3f | %.5f | %.4f | %.5f | %.5f | %.5f | %.5f | %.5f | %.5f | %.4f | %.4f | %.4f | %.4f | %.1f | %.3f | %.1f | %.1f | %.1f |\n",
                    static_cast<int>(gid), ppl, solver.n_unknowns(), omega_nd, 2 * std::numbers::pi / k0 / length, a(2, 2) / rv, b(2, 2) / rv * t, a(4, 4) / (rv * length * length),
                    b(4, 4) / (rv * length * length) * t, a(2, 4) / (rv * length), b(2, 4) / (rv * length) * t, a(4, 2) / (rv * length),
                    b(4, 2) / (rv * length) * t, std::abs(r.excitation[0](2)) / (env.rho * env.g * volume / length),
                    std::abs(r.excitation[0](4)) / (env.rho * env.g * volume),
                    std::abs(r.froude_krylov[0](4)) / (env.rho * env.g * volume), std::abs(xi(2)), std::arg(xi(2)) * deg,
                    std::abs(xi(4)) * length, std::arg(xi(4)) * deg, solver.build_seconds(), solve_s);
        std::fflush(stdout);
        }
      }
    }
    std::printf("\n");
  }
}
