// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Heading dependence of the exciting forces (issue 4): Journée III, Fr 0.3, lambda/L = 1.0,
// headings 90 ... 180 deg, 3-D Rankine (both linearizations) and strip theory; and the port/
// starboard mirror beta -> -beta, which must give X_k(-beta) = p_k X_k(beta). One CSV;
// bench/frequency/plot_wigley_sweeps.py draws it.
// Run: build/release/bench/heading_sweeps OUTDIR [panels_per_length (30)]

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/strip/strip_theory.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace seakeep;
  if (argc < 2) {
    std::cerr << "usage: heading_sweeps OUTDIR [panels_per_length]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const double ppl = argc > 2 ? std::stod(argv[2]) : 30.0;
  const Environment env;
  const hull::WigleyHull wigley(*hull::wigley_form("journee-III"));
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 50, .panels_girth = 10});
  const auto hs = hydrostatics::compute_hydrostatics(hull);
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length);
  const double omega0 = std::sqrt(2.0 * std::numbers::pi * env.g / length);  // lambda = L
  std::vector<double> headings;
  for (int d = 90; d <= 180; d += 15) headings.push_back(d * std::numbers::pi / 180.0);
  const results::WaveGrid waves = results::make_wave_grid(speed, headings, {omega0}, env.g);
  const freesurface::FreeSurfaceGrid grid(wl, {.upstream = 0.4, .downstream = 0.8, .side = 1.0, .panels_per_length = ppl});
  const baseflow::DoubleBodyFlow db(hull, 1.0);
  std::ofstream out(dir / "heading_journee-III_Fr0.3.csv");
  out << "# journee-III, Fr 0.3, lambda/L = 1; |X_k| per rho g Awp (k <= 3) and rho g Awp L (k >= 4), phases in degrees\n"
      << "method,heading_deg,omega_e_nd,x1,x2,x3,x4,x5,x6,x1_deg,x2_deg,x3_deg,x4_deg,x5_deg,x6_deg,mirror_defect\n";
  const auto write = [&](const std::string& method, const results::ExcitationTable& x, const std::vector<double>& defect) {
    for (std::size_t h = 0; h < headings.size(); ++h) {
      const auto& f = x.force[waves.index(h, 0)];
      out << method << ',' << headings[h] * 180.0 / std::numbers::pi << ',' << waves.omega(h, 0) * std::sqrt(length / env.g);
      for (int k = 0; k < 6; ++k) out << ',' << std::abs(f(k)) / (env.rho * env.g * hs.waterplane_area * (k >= 3 ? length : 1.0));
      for (int k = 0; k < 6; ++k) out << ',' << std::arg(f(k)) * 180.0 / std::numbers::pi;
      out << ',' << defect[h] << '\n';
    }
  };
  for (const std::string lin : {"neumann-kelvin", "double-body"}) {
    const auto samples = lin == "neumann-kelvin" ? frequency::neumann_kelvin_samples(hull, grid, speed)
                                                 : frequency::double_body_samples(db, grid, speed, baseflow::MTermMethod::surface_fit);
    const frequency::RankineSolver solver(hull, grid, samples, env);
    results::ExcitationTable x{waves, std::vector<results::Vector6c>(waves.size())};
    std::vector<double> defect;
    for (std::size_t h = 0; h < headings.size(); ++h) {
      const std::array<frequency::IncidentWave, 2> pair{frequency::IncidentWave{headings[h], waves.wave_number(0), 1},
                                                        frequency::IncidentWave{-headings[h], waves.wave_number(0), 1}};
      const auto r = solver.solve(waves.omega(h, 0), pair);
      x.force[waves.index(h, 0)] = r.excitation[0];
      const std::array<double, 6> parity{1, -1, 1, -1, 1, -1};
      double d = 0.0;
      for (int k = 0; k < 6; ++k) d = std::max(d, std::abs(r.excitation[1](k) - parity[k] * r.excitation[0](k)));
      defect.push_back(d / r.excitation[0].cwiseAbs().maxCoeff());
      std::printf("%s heading %.0f: |X3| %.1f, mirror defect %.1e\n", lin.c_str(), headings[h] * 180 / std::numbers::pi,
                  std::abs(r.excitation[0](2)), defect.back());
    }
    write(lin, x, defect);
  }
  const auto s = strip::strip_wave_results(strip::strip_geometry(wigley, {.n_stations = 20, .n_segments = 24}), waves, env);
  write("strip", s.excitation, std::vector<double>(headings.size(), 0.0));
}
