// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/run_rankine.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/io/output_file.hpp"
#include "seakeep/io/wave_pattern.hpp"
#include "seakeep/io/wave_response_outputs.hpp"
#include "seakeep/results/wave_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

namespace seakeep::io {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const char* const mode_names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// free_surface.wave_pattern_omega_nd in rad/s.
std::vector<double> pattern_frequencies(const Case& c, double length) {
  std::vector<double> omegas;
  for (const double nd : c.free_surface.wave_pattern_omega_nd) omegas.push_back(nd * std::sqrt(c.environment.g / length));
  return omegas;
}

// Every encounter frequency the run solves at speed U [rad/s], increasing: the wave grid's,
// the radiation frequencies and the wave patterns'.
std::vector<double> encounter_frequencies(const Case& c, const CaseFrequencies& f, double length, double speed) {
  const results::WaveGrid grid = results::make_wave_grid(speed, f.headings, f.omega_wave, c.environment.g);
  std::vector<double> omegas = f.omega_radiation;
  for (std::size_t h = 0; h < grid.n_headings(); ++h)
    for (std::size_t k = 0; k < grid.n_frequencies(); ++k) omegas.push_back(grid.omega(h, k));
  const auto patterns = pattern_frequencies(c, length);
  omegas.insert(omegas.end(), patterns.begin(), patterns.end());
  std::sort(omegas.begin(), omegas.end());
  return omegas;
}

std::string heading_label(double heading_deg) {
  char text[32];
  std::snprintf(text, sizeof text, "diffraction_%gdeg", heading_deg);
  return text;
}

freesurface::FreeSurfaceGrid free_surface_grid(const Case& c, const freesurface::Waterline& waterline) {
  const FreeSurfaceInput& fs = c.free_surface;
  const freesurface::GridOptions options{fs.upstream, fs.downstream, fs.side, fs.panels_per_length, fs.waterline_rows,
                                         fs.collocation_shift};
  try {
    return freesurface::FreeSurfaceGrid(waterline, options);
  } catch (const InputError& e) {
    throw InputError(c.path.string() + ": [free_surface]: " + e.what());
  }
}

void add(frequency::PhaseTimings& sum, const frequency::PhaseTimings& t) {
  sum.assembly += t.assembly;
  sum.factorization += t.factorization;
  sum.solves += t.solves;
  sum.forces += t.forces;
}

// What every speed shares: the case, its frequencies, the grid and the base flow.
struct RankineSetup {
  const Case& c;
  const PreparedHull& p;
  CaseFrequencies frequencies;
  freesurface::Waterline waterline;
  freesurface::FreeSurfaceGrid grid;
  const baseflow::DoubleBodyFlow* double_body;  // null for Neumann-Kelvin

  [[nodiscard]] double g() const { return c.environment.g; }
  [[nodiscard]] double length() const { return p.reference_length; }
};

struct SpeedSolution {
  SpeedCoefficients coefficients;
  frequency::PhaseTimings timings;  // summed over every solve of the speed
  double build_seconds = 0.0;
  std::size_t n_frequencies = 0;
};

frequency::BaseFlowSamples samples_at(const RankineSetup& s, double speed) {
  if (s.double_body != nullptr)
    return frequency::double_body_samples(*s.double_body, s.grid, speed, m_term_method(s.c.run.m_terms));
  return frequency::neumann_kelvin_samples(s.p.hull.mesh, s.grid, speed);
}

// The resolution check at the highest encounter frequency of the speed (the shortest waves).
void check_speed_resolution(const RankineSetup& s, const RestoringAtSpeed& sp, SolverStage& stage, std::ostream& log) {
  const double omega = encounter_frequencies(s.c, s.frequencies, s.length(), sp.speed).back();
  const auto report = freesurface::check_resolution(s.grid, omega, sp.speed, s.g(), s.c.free_surface.min_panels_per_wavelength);
  log << "seakeep: rankine: shortest generated wave at omega = " << omega << " rad/s: " << report.shortest_wavelength
      << " m, " << report.panels_per_wavelength << " panels per wavelength (panel side " << report.panel_side << " m)\n";
  for (const auto& w : report.warnings) {
    const std::string line = "rankine at Fr " + format_double(sp.froude) + ": " + w;
    log << "seakeep: warning: " << line << "\n";
    stage.warnings.push_back(line);
  }
}

// A and B at the case's own radiation frequencies, one solve() each (for their timings).
results::RadiationTable radiation_at(const frequency::RankineSolver& solver, const std::vector<double>& omegas,
                                     frequency::PhaseTimings& timings, std::ostream& log) {
  results::RadiationTable table;
  table.speed = solver.speed();
  for (std::size_t k = 0; k < omegas.size(); ++k) {
    const auto t0 = Clock::now();
    const frequency::FrequencyResult r = solver.solve(omegas[k]);
    table.omega.push_back(omegas[k]);
    table.added_mass.push_back(r.radiation.added_mass);
    table.damping.push_back(r.radiation.damping);
    add(timings, r.timings);
    log << "seakeep: rankine: radiation frequency " << k + 1 << "/" << omegas.size() << ", omega = " << omegas[k]
        << " rad/s, " << seconds_since(t0) << " s\n";
  }
  results::validate(table);
  return table;
}

// The wave elevation of every radiation mode and of the diffraction at every heading at
// encounter frequency omega_nd sqrt(g/L): one more solve(), then the .vtp and the .csv.
std::vector<std::string> write_wave_pattern(const RankineSetup& s, const frequency::RankineSolver& solver,
                                            const RestoringAtSpeed& sp, double omega_nd, frequency::PhaseTimings& timings,
                                            const std::filesystem::path& dir, std::ostream& log) {
  const auto t0 = Clock::now();
  const double omega = omega_nd * std::sqrt(s.g() / s.length());
  WavePattern pattern{sp.froude, sp.speed, omega, omega_nd, {mode_names, mode_names + 6}, {}};
  std::vector<frequency::IncidentWave> waves;
  for (std::size_t h = 0; h < s.frequencies.headings.size(); ++h) {
    waves.push_back(frequency::incident_wave_at_encounter(omega, sp.speed, s.frequencies.headings[h], s.g()));
    pattern.problems.push_back(heading_label(s.c.run.headings_deg[h]));
  }
  const frequency::FrequencyResult r = solver.solve(omega, waves, /*with_elevation=*/true);
  add(timings, r.timings);
  pattern.elevation.resize(r.elevation->radiation.rows(), static_cast<Eigen::Index>(pattern.problems.size()));
  pattern.elevation << r.elevation->radiation, r.elevation->diffraction;
  const std::string stem = wave_pattern_stem(sp.froude, omega_nd);
  const std::vector<std::string> files{"freesurface_" + stem + ".vtp", "wave_pattern_" + stem + ".csv"};
  write_text_file(dir / files[0], wave_pattern_vtp(s.grid, pattern));
  write_text_file(dir / files[1], wave_pattern_csv(s.grid, pattern));
  log << "seakeep: rankine: wave pattern at omega sqrt(L/g) = " << omega_nd << " (omega = " << omega << " rad/s), "
      << seconds_since(t0) << " s\n";
  return files;
}

SpeedSolution solve_speed(const RankineSetup& s, const RestoringAtSpeed& sp, SolverStage& stage,
                          const std::filesystem::path& dir, std::ostream& log) {
  log << "seakeep: rankine: Fr " << sp.froude << " (U = " << sp.speed << " m/s): building the influence blocks\n";
  const frequency::RankineSolver solver(s.p.hull.mesh, s.grid, samples_at(s, sp.speed), s.c.environment,
                                        frequency::Vec3::Zero(), frequency::ForceForm::pressure);
  log << "seakeep: rankine: " << solver.n_hull() << " hull + " << solver.n_free_surface() << " free-surface panels = "
      << solver.n_unknowns() << " unknowns per parity; influence blocks built in " << solver.build_seconds() << " s\n";
  check_speed_resolution(s, sp, stage, log);
  SpeedSolution out;
  out.build_seconds = solver.build_seconds();
  const results::WaveGrid grid = results::make_wave_grid(sp.speed, s.frequencies.headings, s.frequencies.omega_wave, s.g());
  frequency::WaveResults wave = frequency::wave_results(solver, grid, &log);
  out.timings = wave.timings;
  out.n_frequencies = wave.radiation.n_frequencies() + s.frequencies.omega_radiation.size();
  SpeedCoefficients& k = out.coefficients;
  k.restoring = sp;
  k.wave_radiation = wave.radiation;
  k.excitation = std::move(wave.excitation);
  if (s.frequencies.omega_radiation.empty()) {
    k.radiation = std::move(wave.radiation);
  } else {
    k.radiation = radiation_at(solver, s.frequencies.omega_radiation, out.timings, log);
    k.common_radiation = k.radiation;
  }
  for (const double omega_nd : s.c.free_surface.wave_pattern_omega_nd)
    for (auto& f : write_wave_pattern(s, solver, sp, omega_nd, out.timings, dir, log)) stage.files.push_back(std::move(f));
  return out;
}

toml::table speed_report(const RestoringAtSpeed& sp, const SpeedSolution& s) {
  return toml::table{{"froude", sp.froude},
                     {"speed", sp.speed},
                     {"encounter_frequencies", static_cast<int64_t>(s.n_frequencies)},
                     {"timings_s", toml::table{{"influence_build", s.build_seconds},
                                               {"assembly", s.timings.assembly},
                                               {"factorization", s.timings.factorization},
                                               {"solves", s.timings.solves},
                                               {"forces", s.timings.forces}}}};
}

toml::table grid_report(const freesurface::FreeSurfaceGrid& grid, const FreeSurfaceInput& fs) {
  const auto& o = grid.options();
  return toml::table{{"upstream", o.upstream},
                     {"downstream", o.downstream},
                     {"side", o.side},
                     {"panels_per_length", o.panels_per_length},
                     {"waterline_rows", o.waterline_rows},
                     {"collocation_shift", o.collocation_shift},
                     {"min_panels_per_wavelength", fs.min_panels_per_wavelength},
                     {"n_streamwise", static_cast<int64_t>(grid.n_streamwise())},
                     {"n_lines", static_cast<int64_t>(grid.n_lines())},
                     {"nominal_spacing", grid.nominal_spacing()},
                     {"largest_panel_side", grid.largest_panel_side()}};
}

std::vector<std::string> rankine_notes(const RankineSetup& s) {
  const Case& c = s.c;
  std::ostringstream method;
  method << "Rankine panel method in the frequency domain (" << c.run.linearization << " base flow"
         << (s.double_body ? ", m_j by " + c.run.m_terms : std::string()) << "): constant sources on the "
         << s.p.hull.mesh.n_panels() << " port-half hull panels and the " << s.grid.n_panels()
         << " port-half free-surface panels, one system per parity (y-even: surge, heave, pitch; y-odd: sway, roll, yaw); "
         << "radiation condition: free-surface collocation points shifted " << s.grid.options().collocation_shift
         << " panel upstream, valid for tau = omega U / g > 1/4 (checked for every frequency); forces from the "
            "linearized pressure rho int (i omega phi + W . grad phi) n_k dS on the hull (pressure form)";
  std::vector<std::string> notes{method.str()};
  if (s.frequencies.default_sweep)
    notes.emplace_back("run.wavelength_ratio absent: lambda/L = 0.3 to 3.0 step 0.1");
  if (s.frequencies.omega_radiation.empty())
    notes.emplace_back("no run.omega / omega_nd: radiation.csv holds A, B at the encounter frequencies of the wave grid "
                       "(different at each speed), and hydrodynamics.nc and the WAMIT files have no radiation tables");
  if (!c.free_surface.wave_pattern_omega_nd.empty())
    notes.emplace_back("freesurface_*.vtp, wave_pattern_*.csv: wave elevation per unit motion (surge..yaw) and the "
                       "scattered wave per unit incident amplitude (diffraction_<beta>deg, incident wave not included); "
                       "waterline.csv: the hull outline for `seakeep plot`");
  return notes;
}

}  // namespace

void require_rankine_frequencies(const Case& c, const std::vector<RestoringAtSpeed>& speeds, double length) {
  const CaseFrequencies f = case_frequencies(c, length);
  const double g = c.environment.g;
  for (const auto& sp : speeds) {
    const auto omegas = encounter_frequencies(c, f, length, sp.speed);
    std::size_t failing = 0;
    std::optional<double> first;
    for (const double omega : omegas) {
      try {
        freesurface::require_supercritical(omega, sp.speed, g);  // the one statement of the rule
      } catch (const InputError&) {
        ++failing;
        if (!first) first = omega;
      }
    }
    if (!first) continue;
    std::ostringstream os;
    os << c.path.string() << ": run.method = \"rankine\" at Fr " << sp.froude << " (U = " << sp.speed
       << " m/s): encounter frequency omega = " << *first << " rad/s (omega sqrt(L/g) = " << *first * std::sqrt(length / g)
       << ") has tau = omega U / g = " << *first * sp.speed / g << ", not above 1/4 + " << freesurface::tau_margin << " ("
       << failing << " of " << omegas.size() << " frequencies of this speed); low tau (<= 1/4) and zero speed are not "
       << "supported yet by the shifted-collocation radiation condition, which cannot represent waves that run "
          "ahead of the ship: raise the speed or the frequencies, or use run.method = \"strip\"";
    throw InputError(os.str());
  }
}

SolverStage run_rankine(const Case& c, const PreparedHull& p, const std::vector<RestoringAtSpeed>& speeds,
                        const UnitSpeedBaseFlow* base, const std::filesystem::path& dir, std::ostream& log,
                        toml::table& timings) {
  const auto t0 = Clock::now();
  const bool double_body = c.run.linearization == "double-body";
  SEAKEEP_REQUIRE(!double_body || (base != nullptr && base->solution),
                  "run.method = \"rankine\" with the double-body linearization needs the double-body flow");
  freesurface::Waterline waterline = freesurface::waterline_of(p.hull.mesh);
  freesurface::FreeSurfaceGrid grid = free_surface_grid(c, waterline);
  const RankineSetup setup{c, p, case_frequencies(c, p.reference_length), std::move(waterline), std::move(grid),
                           double_body ? base->solution.get() : nullptr};
  log << "seakeep: rankine: free-surface grid " << setup.grid.n_streamwise() << " x " << setup.grid.n_lines() << " = "
      << setup.grid.n_panels() << " panels (port half), largest side " << setup.grid.largest_panel_side() << " m\n";

  SolverStage stage;
  std::vector<SpeedCoefficients> coefficients;
  toml::array speed_reports;
  for (const auto& sp : speeds) {
    try {
      SpeedSolution s = solve_speed(setup, sp, stage, dir, log);
      speed_reports.push_back(speed_report(sp, s));
      coefficients.push_back(std::move(s.coefficients));
    } catch (...) {
      std::throw_with_nested(Error("Rankine solver at Fr " + format_double(sp.froude) + " (U = " +
                                   format_double(sp.speed) + " m/s)"));
    }
  }
  if (!c.free_surface.wave_pattern_omega_nd.empty()) {
    write_text_file(dir / "waterline.csv", waterline_csv(setup.waterline));
    stage.files.emplace_back("waterline.csv");
  }
  const std::string solver = "Rankine panel method, " + c.run.linearization + " linearization";
  for (auto& f : write_wave_responses(c, p, coefficients, solver, dir, log)) stage.files.push_back(std::move(f));
  stage.notes = rankine_notes(setup);
  const std::size_t n_hull = p.hull.mesh.n_panels();
  stage.details = toml::table{{"linearization", c.run.linearization},
                              {"force_form", "pressure"},
                              {"hull_panels", static_cast<int64_t>(n_hull)},
                              {"free_surface_panels", static_cast<int64_t>(setup.grid.n_panels())},
                              {"unknowns_per_parity", static_cast<int64_t>(n_hull + setup.grid.n_panels())},
                              {"grid", grid_report(setup.grid, c.free_surface)},
                              {"speeds", speed_reports}};
  if (double_body) stage.details.insert("m_terms", c.run.m_terms);
  timings.insert("rankine", seconds_since(t0));
  return stage;
}

}  // namespace seakeep::io
