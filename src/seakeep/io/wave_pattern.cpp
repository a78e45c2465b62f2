// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/wave_pattern.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/io/output_file.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace seakeep::io {

namespace {

void require_matching(const freesurface::FreeSurfaceGrid& grid, const WavePattern& pattern) {
  SEAKEEP_REQUIRE(pattern.elevation.rows() == static_cast<Eigen::Index>(2 * grid.n_panels()) &&
                      pattern.elevation.cols() == static_cast<Eigen::Index>(pattern.problems.size()),
                  "wave pattern: " << pattern.elevation.rows() << " x " << pattern.elevation.cols()
                                   << " elevations for " << 2 * grid.n_panels() << " panels x "
                                   << pattern.problems.size() << " problems");
}

std::string description(const WavePattern& p) {
  std::ostringstream os;
  os << "wave elevation eta on the free-surface grid at Fr " << format_double(p.froude) << " (U = "
     << format_double(p.speed) << " m/s), encounter frequency omega = " << format_double(p.omega)
     << " rad/s (omega sqrt(L/g) = " << format_double(p.omega_nd)
     << "); eta = Re{(amplitude e^{i phase}) e^{+i omega t}}, eta = -(i omega phi + W . grad phi)/g; "
        "surge..yaw: per unit motion (m/m, m/rad), diffraction_<beta>deg: the scattered wave per unit incident "
        "amplitude (incident wave not included), phase relative to the incident crest at the origin";
  return os.str();
}

}  // namespace

std::string wave_pattern_stem(double froude, double omega_nd) {
  char text[64];
  std::snprintf(text, sizeof text, "Fr%.3f_w%.2f", froude, omega_nd);
  return text;
}

std::vector<CellArray> wave_pattern_cell_arrays(const WavePattern& pattern) {
  std::vector<CellArray> arrays;
  for (std::size_t j = 0; j < pattern.problems.size(); ++j) {
    CellArray amplitude{pattern.problems[j] + "_amplitude", 1, {}}, phase{pattern.problems[j] + "_phase_deg", 1, {}};
    for (Eigen::Index r = 0; r < pattern.elevation.rows(); ++r) {
      const std::complex<double> eta = pattern.elevation(r, static_cast<Eigen::Index>(j));
      amplitude.values.push_back(std::abs(eta));
      phase.values.push_back(std::arg(eta) * 180.0 / std::numbers::pi);
    }
    arrays.push_back(std::move(amplitude));
    arrays.push_back(std::move(phase));
  }
  return arrays;
}

std::string wave_pattern_vtp(const freesurface::FreeSurfaceGrid& grid, const WavePattern& pattern) {
  require_matching(grid, pattern);
  return vtp_text(grid.mesh(), wave_pattern_cell_arrays(pattern), {description(pattern)});
}

std::string wave_pattern_csv(const freesurface::FreeSurfaceGrid& grid, const WavePattern& pattern) {
  require_matching(grid, pattern);
  const mesh::PanelMesh whole = grid.mesh().expanded();
  std::ostringstream os;
  os << csv_preamble(description(pattern))
     << "# units: x, y m (panel centroid, ship frame); re, im m per unit motion (m/rad for roll..yaw) or per unit "
        "wave amplitude; panel: index on the whole grid (port panels, then their mirror images)\n"
     << "problem,panel,x,y,re,im\n";
  for (std::size_t j = 0; j < pattern.problems.size(); ++j)
    for (std::size_t r = 0; r < whole.n_panels(); ++r) {
      const auto& centre = whole.panels()[r].centroid();
      const std::complex<double> eta = pattern.elevation(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j));
      os << pattern.problems[j] << ',' << r << ',' << format_double(centre.x()) << ',' << format_double(centre.y())
         << ',' << format_double(eta.real()) << ',' << format_double(eta.imag()) << '\n';
    }
  return os.str();
}

std::string waterline_csv(const freesurface::Waterline& waterline) {
  std::ostringstream os;
  os << csv_preamble("calm-water waterline of the port half of the hull (outline for the wave-pattern plots)")
     << "# units: x, y m (ship frame)\nx,y\n";
  for (std::size_t k = 0; k < waterline.x.size(); ++k)
    os << format_double(waterline.x[k]) << ',' << format_double(waterline.y[k]) << '\n';
  return os.str();
}

}  // namespace seakeep::io
