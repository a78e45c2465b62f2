// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The frequency sweeps of docs/validation.md (issue 4, thesis ch. 6): Journée's Wigley I-IV and
// the modified Wigley at Fr 0.2 and 0.3, head seas, omega sqrt(L/g) = 1.5 ... 7, with the 3-D
// Rankine solver in both linearizations and with strip theory (STF, close-fit) for comparison.
// Each encounter frequency is solved once: radiation plus the head-sea wave that meets the ship
// at that frequency. One CSV per hull and Froude number; scripts/plot_wigley_sweeps.py draws them.
// Mass: free floating, CG 10 % of the draft below z = 0 (the thesis for hulls 1 and 3), radii
// of gyration 0.35 B, 0.25 L, 0.25 L (Journée 1992's k_yy).
// Run: build/release/bench/wigley_sweeps OUTDIR [panels_per_length (30)] [hulls,... (all)]

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/motions/equation_of_motion.hpp"
#include "seakeep/strip/strip_theory.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace seakeep;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

// One row per encounter frequency: nondimensional coefficients, exciting forces and motions.
void write_rows(std::ostream& os, const std::string& method, const results::WaveGrid& grid,
                const results::RadiationTable& radiation, const results::ExcitationTable& excitation,
                const results::RaoTable& rao, double length, double volume, double awp, const Environment& env) {
  const double rv = env.rho * volume;
  const double t = std::sqrt(length / env.g);
  for (std::size_t f = 0; f < grid.n_frequencies(); ++f) {
    const double omega = grid.omega(0, f);
    const auto c = results::interpolate(radiation, omega);
    const auto& a = c.added_mass;
    const auto& b = c.damping;
    const auto& x = excitation.force[grid.index(0, f)];
    const auto& xi = rao.rao[grid.index(0, f)];
    const double k0 = grid.wave_number(f);
    const double deg = 180.0 / std::numbers::pi;
    os << method << ',' << omega * t << ',' << 2.0 * std::numbers::pi / k0 / length << ',' << a(2, 2) / rv << ','
       << b(2, 2) / rv * t << ',' << a(4, 4) / (rv * length * length) << ',' << b(4, 4) / (rv * length * length) * t << ','
       << a(2, 4) / (rv * length) << ',' << b(2, 4) / (rv * length) * t << ',' << a(4, 2) / (rv * length) << ','
       << b(4, 2) / (rv * length) * t << ',' << std::abs(x(2)) / (env.rho * env.g * awp) << ',' << std::arg(x(2)) * deg
       << ',' << std::abs(x(4)) / (env.rho * env.g * awp * length) << ',' << std::arg(x(4)) * deg << ','
       << std::abs(xi(2)) << ',' << std::arg(xi(2)) * deg << ',' << std::abs(xi(4)) / k0 << ',' << std::arg(xi(4)) * deg
       << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: wigley_sweeps OUTDIR [panels_per_length] [hulls]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const double ppl = argc > 2 ? std::stod(argv[2]) : 30.0;
  const auto hulls = split(argc > 3 ? argv[3] : "journee-I,journee-II,journee-III,journee-IV,modified");
  const Environment env;
  std::vector<double> omegas_nd;
  for (double w = 1.5; w <= 7.0 + 1e-9; w += 0.5) omegas_nd.push_back(w);
  for (const auto& name : hulls) {
    const hull::WigleyHull wigley(*hull::wigley_form(name));
    const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 50, .panels_girth = 10});
    const auto hs = hydrostatics::compute_hydrostatics(hull);
    const auto wl = freesurface::waterline_of(hull);
    const double length = wl.x.back() - wl.x.front();
    const auto mass = hydrostatics::mass_from_radii_of_gyration(env.rho * hs.volume, {hs.centre_of_buoyancy.x(), 0.0, -0.1 * hs.draft()},
                                                                {0.35 * hs.beam(), 0.25 * length, 0.25 * length});
    const auto c_hs = hydrostatics::restoring_matrix(hs, mass, env);
    const baseflow::DoubleBodyFlow db(hull, 1.0);
    const auto unit_correction =
        baseflow::double_body_speed_correction(hull, baseflow::hull_flow(db, baseflow::MTermMethod::surface_fit), env.rho);
    const strip::StripGeometry strips = strip::strip_geometry(wigley, {.n_stations = 20, .n_segments = 24});
    const freesurface::FreeSurfaceGrid grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.0, .panels_per_length = ppl});
    for (const double froude : {0.2, 0.3}) {
      const double speed = froude * std::sqrt(env.g * length);
      // Head-sea waves whose encounter frequencies are omega': omega = omega0 + U omega0^2 / g.
      std::vector<double> omega_wave;
      for (const double w : omegas_nd) {
        const double omega = w * std::sqrt(env.g / length);
        omega_wave.push_back(std::sqrt(env.g * frequency::incident_wave_at_encounter(omega, speed, std::numbers::pi, env.g).wave_number));
      }
      const results::WaveGrid waves = results::make_wave_grid(speed, {std::numbers::pi}, omega_wave, env.g);
      std::ostringstream rows;
      rows << "# " << name << ", Fr " << froude << ", head seas; hull " << hull.n_panels() << " panels (half), free surface "
           << grid.n_panels() << " panels (" << ppl << " per L, 0.4 L ahead, 0.8 L behind, 1.0 L aside)\n"
           << "# coefficients as in ARCHITECTURE.md; x3 = |X3|/(rho g Awp), x5 = |X5|/(rho g Awp L); xi3 = |xi3|/A, "
              "xi5 = |xi5|/(k0 A); phases in degrees relative to the incident crest at O\n"
           << "method,omega_nd,lambda_L,a33,b33,a55,b55,a35,b35,a53,b53,x3,x3_deg,x5,x5_deg,xi3,xi3_deg,xi5,xi5_deg\n";
      for (const std::string lin : {"neumann-kelvin", "double-body"}) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto samples = lin == "neumann-kelvin"
                                 ? frequency::neumann_kelvin_samples(hull, grid, speed)
                                 : frequency::double_body_samples(db, grid, speed, baseflow::MTermMethod::surface_fit);
        const frequency::RankineSolver solver(hull, grid, samples, env);
        const auto r = frequency::wave_results(solver, waves);
        const auto restoring = lin == "double-body" ? c_hs + speed * speed * unit_correction : c_hs;
        const auto rao = motions::compute_raos(motions::make_motion_system(mass, restoring), r.radiation, r.excitation);
        write_rows(rows, lin, waves, r.radiation, r.excitation, rao, length, hs.volume, hs.waterplane_area, env);
        std::printf("%s Fr %.1f %s: N = %zu, %.1f s\n", name.c_str(), froude, lin.c_str(), solver.n_unknowns(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        std::fflush(stdout);
      }
      const auto s = strip::strip_wave_results(strips, waves, env);
      const auto rao = motions::compute_raos(motions::make_motion_system(mass, c_hs), s.radiation, s.excitation);
      write_rows(rows, "strip", waves, s.radiation, s.excitation, rao, length, hs.volume, hs.waterplane_area, env);
      char file[64];
      std::snprintf(file, sizeof file, "%s_Fr%.1f.csv", name.c_str(), froude);
      std::ofstream(dir / file) << rows.str();
    }
  }
}
