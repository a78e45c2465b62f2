// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/wave_response_outputs.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/io/netcdf_writer.hpp"
#include "seakeep/io/output_file.hpp"
#include "seakeep/io/solution_tables.hpp"
#include "seakeep/io/wamit_writer.hpp"
#include "seakeep/motions/equation_of_motion.hpp"
#include "seakeep/motions/point_motion.hpp"
#include "seakeep/spectra/response_statistics.hpp"
#include "seakeep/spectra/spreading.hpp"
#include "seakeep/spectra/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seakeep::io {

namespace {

constexpr double degree = std::numbers::pi / 180.0;

// Default lambda/L sweep when run.wavelength_ratio is absent: 0.3 to 3.0 in steps of 0.1.
std::vector<double> default_wavelength_ratios() {
  std::vector<double> r;
  for (int k = 3; k <= 30; ++k) r.push_back(0.1 * k);
  return r;
}

spectra::WaveSpectrum sea_spectrum(const SeaStateInput& s) {
  if (s.spectrum == "pierson-moskowitz") return spectra::pierson_moskowitz(s.hs, s.tp);
  if (s.spectrum == "ittc-two-parameter") return spectra::ittc_two_parameter(s.hs, s.tp, spectra::PeriodKind::Peak);
  if (s.spectrum == "jonswap") return spectra::jonswap(s.hs, s.tp, s.gamma);
  throw InputError("sea_state.spectrum: unknown spectrum \"" + s.spectrum + "\"");
}

// The sea state of a case applied to one speed's transfer functions.
struct SeaState {
  const SeaStateInput& input;
  spectra::WaveSpectrum spectrum;
  std::vector<double> weights;  // per heading of the grid
  const RestoringAtSpeed& speed;

  StatisticsRow row(const std::string& response, const results::WaveGrid& grid,
                    const std::vector<std::complex<double>>& transfer) const {
    const auto m = spectra::response_moments(spectrum, grid, transfer, weights);
    const auto st = spectra::statistics(m);
    return {speed.froude, speed.speed, input.heading_deg, input.spectrum, input.hs, input.tp, response,
            m.m0, m.m2, m.m4, st.significant_amplitude, st.mean_period};
  }
};

SeaState sea_state_of(const SeaStateInput& s, const std::vector<double>& headings, const RestoringAtSpeed& speed) {
  const double mean = s.heading_deg * degree;
  auto weights = s.spreading ? spectra::spreading_weights(headings, mean, *s.spreading)
                             : spectra::long_crested_weights(headings, mean);
  return {s, sea_spectrum(s), std::move(weights.weights), speed};
}

// Statistics of the wave, the six motions and the derived motions at the case's points
// ([motions] points, responses pointK_<quantity>).
std::vector<StatisticsRow> statistics_rows(const Case& c, const SeaState& sea, const results::RaoTable& rao) {
  const results::WaveGrid& grid = rao.grid;
  std::vector<StatisticsRow> rows;
  const char* names[] = {"wave", "surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int r = 0; r < 7; ++r) {
    std::vector<std::complex<double>> transfer(grid.size(), 1.0);
    if (r > 0)
      for (std::size_t k = 0; k < grid.size(); ++k) transfer[k] = rao.rao[k][r - 1];
    rows.push_back(sea.row(names[r], grid, transfer));
  }
  for (std::size_t k = 0; k < c.motion_points.size(); ++k) {
    const auto motion = motions::point_motions(rao, c.motion_points[k]);
    using Getter = results::Complex (*)(const motions::PointMotion&);
    const std::pair<const char*, Getter> quantities[] = {
        {"vertical_displacement", [](const motions::PointMotion& q) { return q.vertical_displacement(); }},
        {"lateral_displacement", [](const motions::PointMotion& q) { return q.lateral_displacement(); }},
        {"vertical_acceleration", [](const motions::PointMotion& q) { return q.vertical_acceleration(); }},
        {"lateral_acceleration", [](const motions::PointMotion& q) { return q.lateral_acceleration(); }},
        {"relative_vertical_motion", [](const motions::PointMotion& q) { return q.relative_vertical; }},
    };
    for (const auto& [quantity, get] : quantities) {
      std::vector<std::complex<double>> transfer(grid.size());
      for (std::size_t g = 0; g < grid.size(); ++g) transfer[g] = get(motion[g]);
      rows.push_back(sea.row("point" + std::to_string(k + 1) + "_" + quantity, grid, transfer));
    }
  }
  return rows;
}

HydrodynamicsOutput hydrodynamics_frame(const Case& c, const PreparedHull& p, const std::vector<SpeedCoefficients>& speeds) {
  HydrodynamicsOutput hydro;
  hydro.environment = c.environment;
  hydro.reference_length = p.reference_length;
  hydro.displaced_volume = p.hydrostatics.volume;
  hydro.inertia_matrix = hydrostatics::mass_matrix(p.mass);
  hydro.hydrostatic_stiffness = speeds.empty() ? hydrostatics::Matrix6::Zero() : speeds.front().restoring.hydrostatic;
  hydro.title = c.path.string();
  return hydro;
}

}  // namespace

CaseFrequencies case_frequencies(const Case& c, double length) {
  const double g = c.environment.g;
  CaseFrequencies f;
  f.default_sweep = c.run.wavelength_ratio.empty();
  for (const double r : f.default_sweep ? default_wavelength_ratios() : c.run.wavelength_ratio)
    f.omega_wave.push_back(std::sqrt(2.0 * std::numbers::pi * g / (r * length)));
  std::sort(f.omega_wave.begin(), f.omega_wave.end());
  for (const double h : c.run.headings_deg) f.headings.push_back(h * degree);
  f.omega_radiation = c.run.omega;
  for (const double w : c.run.omega_nd) f.omega_radiation.push_back(w * std::sqrt(g / length));
  std::sort(f.omega_radiation.begin(), f.omega_radiation.end());
  return f;
}

bool has_frequencies(const Case& c) {
  return !c.run.omega.empty() || !c.run.omega_nd.empty() || !c.run.wavelength_ratio.empty();
}

std::vector<std::string> write_wave_responses(const Case& c, const PreparedHull& p,
                                              const std::vector<SpeedCoefficients>& speeds, const std::string& solver,
                                              const std::filesystem::path& dir, std::ostream& log) {
  const double length = p.reference_length;
  std::vector<RadiationAtSpeed> radiation;
  std::vector<WaveValuesAtSpeed> excitation, raos;
  std::vector<StatisticsRow> stats;
  HydrodynamicsOutput hydro = hydrodynamics_frame(c, p, speeds);
  const bool common_radiation =
      std::all_of(speeds.begin(), speeds.end(), [](const SpeedCoefficients& s) { return s.common_radiation.has_value(); });
  for (const auto& sp : speeds) {
    try {
      // Restoring of this speed: hydrostatic plus the speed correction of restoring.csv.
      const motions::MotionSystem system =
          motions::make_motion_system(p.mass, sp.restoring.hydrostatic + sp.restoring.speed_correction);
      const results::RaoTable rao =
          motions::compute_raos(system, sp.wave_radiation, sp.excitation, results::Extrapolation::Hold);
      for (const auto& f : rao.failures) log << "seakeep: warning: " << f << "\n";
      radiation.push_back({sp.restoring.froude, sp.radiation});
      excitation.push_back({sp.restoring.froude, sp.excitation.grid, sp.excitation.force});
      raos.push_back({sp.restoring.froude, rao.grid, rao.rao});
      hydro.restoring_speed_correction.push_back(sp.restoring.speed_correction);
      if (common_radiation) hydro.radiation.push_back(*sp.common_radiation);
      hydro.excitation.push_back(sp.excitation);
      hydro.rao.push_back(rao);
      if (c.sea_state) {
        const auto rows = statistics_rows(c, sea_state_of(*c.sea_state, sp.excitation.grid.headings, sp.restoring), rao);
        stats.insert(stats.end(), rows.begin(), rows.end());
      }
    } catch (...) {
      std::throw_with_nested(Error("motions and statistics (" + solver + ") at U = " +
                                   std::to_string(sp.restoring.speed) + " m/s"));
    }
  }
  write_text_file(dir / "radiation.csv", radiation_csv(radiation, length, c.environment.g));
  write_text_file(dir / "excitation.csv",
                  wave_values_csv(excitation, length, "wave exciting forces X per unit wave amplitude (" + solver + ")",
                                  "re, im, abs: N/m (i <= 3), N m/m (i >= 4); phase relative to the incident crest at the origin"));
  write_text_file(dir / "motions.csv",
                  wave_values_csv(raos, length, "motion RAOs xi per unit wave amplitude (" + solver + ")",
                                  "re, im, abs: m/m (i <= 3), rad/m (i >= 4); phase relative to the incident crest at the origin"));
  std::vector<std::string> files{"radiation.csv", "excitation.csv", "motions.csv", "hydrodynamics.nc"};
  write_hydrodynamics_nc(dir / "hydrodynamics.nc", hydro);
  for (const auto& set : write_wamit_files(dir, "seakeep", hydro))
    for (const auto* f : {&set.added_mass_damping, &set.excitation, &set.rao, &set.hydrostatics})
      if (!f->empty()) files.push_back(f->filename().string());
  if (c.sea_state) {
    write_text_file(dir / "statistics.csv", statistics_csv(stats));
    files.emplace_back("statistics.csv");
  }
  return files;
}

}  // namespace seakeep::io
