// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/run_time_domain.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/io/base_flow_outputs.hpp"
#include "seakeep/io/output_file.hpp"
#include "seakeep/io/solution_tables.hpp"
#include "seakeep/io/time_domain_snapshots.hpp"
#include "seakeep/io/time_domain_tables.hpp"
#include "seakeep/io/wave_pattern.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

namespace seakeep::io {

namespace {

namespace td = timedomain;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double steps_per_period = 40.0;   // default time step: the shortest period / 40 (RK4 phase error ~1e-5)
constexpr int analysis_periods = 4;         // A, B from the last 4 periods of each frequency
constexpr double min_steps_per_period = 20.0;  // below this a given time_step gets a warning
// Wider than the frequency domain's grid: the outer beach_width of it is the beach.
constexpr double default_upstream = 0.8, default_downstream = 1.6, default_side = 1.4;  // [ship lengths]
constexpr std::array<int, 3> even_modes{0, 2, 4}, odd_modes{1, 3, 5};  // surge, heave, pitch; sway, roll, yaw

// Everything the speeds share.
struct Setup {
  const Case& c;
  const PreparedHull& p;
  std::vector<double> omegas;  // run.omega / omega_nd [rad/s], increasing; may be empty
  freesurface::FreeSurfaceGrid grid;
  td::SolverOptions solver = {};
  td::RunOptions run = {};        // time step, scheme, progress (duration set per run)
  double radiation_duration = 0;  // [s]
  double resistance_duration = 0;
  double speed_ramp_time = 0;     // [s], start = "ramp"
  std::size_t snapshot_every = 0;  // steps between the eta snapshots of the resistance run (0: none)
  td::Vector6d amplitude = td::Vector6d::Zero();  // forced motion amplitudes [m, rad]
  // The double-body flow at U = 1 m/s (linear in U: the solver and the start scale it to each
  // speed), for the double-body linearization or start; null otherwise.
  std::shared_ptr<const baseflow::DoubleBodyFlow> double_body = nullptr;

  [[nodiscard]] double g() const { return c.environment.g; }
  [[nodiscard]] double length() const { return p.reference_length; }
};

freesurface::FreeSurfaceGrid time_domain_grid(const Case& c, const mesh::PanelMesh& hull) {
  const FreeSurfaceInput& fs = c.free_surface;
  const freesurface::GridOptions options{fs.upstream_given ? fs.upstream : default_upstream,
                                         fs.downstream_given ? fs.downstream : default_downstream,
                                         fs.side_given ? fs.side : default_side,
                                         fs.panels_per_length,
                                         fs.waterline_rows,
                                         0.0};
  try {
    return freesurface::FreeSurfaceGrid(freesurface::waterline_of(hull), options);
  } catch (const InputError& e) {
    throw InputError(c.path.string() + ": [free_surface] (run.method = \"time-domain\"): " + e.what());
  }
}

td::SurfaceDerivatives derivatives(const std::string& name) {
  if (name == "panel") return td::SurfaceDerivatives::panel;
  if (name == "thesis") return td::SurfaceDerivatives::thesis;
  return td::SurfaceDerivatives::finite_difference;
}

Setup make_setup(const Case& c, const PreparedHull& p, std::ostream& log, std::vector<std::string>& warnings) {
  const TimeDomainInput& in = c.time_domain;
  Setup s{c, p, case_frequencies(c, p.reference_length).omega_radiation, time_domain_grid(c, p.hull.mesh)};
  const double tn = std::sqrt(s.length() / s.g());  // sqrt(L/g) [s]
  s.solver.beach = {in.beach_width, in.beach_strength};
  s.solver.derivatives = derivatives(in.derivatives);
  s.run.scheme = in.scheme == "heun" ? td::Scheme::heun : td::Scheme::rk4;
  s.run.progress = &log;
  // 0.04 s for the 3 m models of the thesis, scaled with Froude similarity.
  constexpr double resistance_step_3m = 0.04, model_length = 3.0;
  const double t_min = s.omegas.empty() ? 0.0 : two_pi / s.omegas.back();
  s.run.time_step = in.time_step.value_or(s.omegas.empty() ? resistance_step_3m * std::sqrt(s.length() / model_length)
                                                           : t_min / steps_per_period);
  if (!s.omegas.empty()) {
    s.radiation_duration = in.periods * two_pi / s.omegas.front();
    if (t_min / s.run.time_step < min_steps_per_period) {
      std::ostringstream os;
      os << "time_domain.time_step = " << s.run.time_step << " s leaves " << t_min / s.run.time_step
         << " steps in the shortest period " << t_min << " s (fewer than " << min_steps_per_period
         << "): the coefficients at the highest frequency lose accuracy";
      warnings.push_back(os.str());
      log << "seakeep: warning: " << os.str() << "\n";
    }
  }
  constexpr double resistance_periods = 40.0, speed_ramp_periods = 10.0;  // in sqrt(L/g)
  s.resistance_duration = in.resistance_duration.value_or(resistance_periods * tn);
  s.speed_ramp_time = in.speed_ramp_time.value_or(speed_ramp_periods * tn);
  constexpr double snapshots_per_run = 20.0;
  const double interval = in.snapshot_interval.value_or(s.resistance_duration / snapshots_per_run);
  if (interval > 0.0)
    s.snapshot_every = static_cast<std::size_t>(std::max(1.0, std::round(interval / s.run.time_step)));
  // Small against the draft so that the linear theory holds; the solver is linear, so A and B
  // do not depend on it.
  constexpr double draft_fraction = 0.05;
  const double a = in.motion_amplitude.value_or(draft_fraction * p.hydrostatics.draft());
  const double beam = p.hull.beam.value_or(p.hydrostatics.beam());
  s.amplitude << a, a, a, a / beam, a / s.length(), a / s.length();
  if (c.run.linearization == "double-body" || in.start == "double-body")
    s.double_body = std::make_shared<const baseflow::DoubleBodyFlow>(p.hull.mesh, 1.0);
  return s;
}

// The forced harmonic motions of `modes` at every frequency: problem 3 w + m is mode modes[m] at omegas[w].
std::vector<td::Problem> forced_problems(const Setup& s, double speed, const std::array<int, 3>& modes) {
  std::vector<td::Problem> problems;
  for (const double omega : s.omegas)
    for (const int mode : modes) {
      const td::HarmonicMotion motion{s.amplitude(mode), omega, s.c.time_domain.ramp_periods * two_pi / omega};
      problems.push_back(td::forced_motion(speed, mode, motion));
    }
  return problems;
}

struct SpeedResult {
  results::RadiationTable radiation;
  std::vector<ForceHistory> forces;
  ResistanceHistory resistance;
  td::LateTimeFit fit;
  ElevationSnapshots snapshots;  // of the resistance run
  toml::table report;
};

// One run of `solver` with a log line and its entry in the speed's report.
td::History run_logged(const Setup& s, const td::TimeDomainSolver& solver, std::span<const td::Problem> problems,
                       double duration, const std::string& what, toml::table& report, std::ostream& log,
                       std::size_t snapshot_every = 0) {
  td::RunOptions options = s.run;
  options.duration = duration;
  options.snapshot_every = snapshot_every;
  td::History h = solver.run(problems, options);
  log << "seakeep: time domain: " << what << ": " << problems.size() << " problems, " << h.time.size() - 1
      << " steps of " << options.time_step << " s (" << h.time.back() << " s) in " << h.seconds_stepping << " s\n";
  report.insert(what, toml::table{{"problems", static_cast<int64_t>(problems.size())},
                                  {"steps", static_cast<int64_t>(h.time.size() - 1)},
                                  {"duration", h.time.back()},
                                  {"stepping_s", h.seconds_stepping}});
  return h;
}

// `double_body`: the base flow of the double-body linearization (nullptr: Neumann-Kelvin).
td::TimeDomainSolver build_solver(const Setup& s, influence::YReflection parity, const std::string& name,
                                  toml::table& report, std::ostream& log,
                                  const baseflow::DoubleBodyFlow* double_body = nullptr) {
  td::SolverOptions options = s.solver;
  options.double_body = double_body;
  options.m_terms = m_term_method(s.c.run.m_terms);
  td::TimeDomainSolver solver(s.p.hull.mesh, s.grid, parity, s.c.environment, td::Vec3::Zero(), options);
  log << "seakeep: time domain: " << name << " solver: " << solver.n_hull() << " hull + " << solver.n_free_surface()
      << " free-surface panels; blocks " << solver.build_seconds() << " s, factorization " << solver.factor_seconds()
      << " s, precompute " << solver.precompute_seconds() << " s\n";
  report.insert(name + "_solver", toml::table{{"build_s", solver.build_seconds()},
                                              {"factor_s", solver.factor_seconds()},
                                              {"precompute_s", solver.precompute_seconds()}});
  return solver;
}

// A(:, j) and B(:, j) of every problem's forced mode j, and its force history.
void extract_coefficients(const Setup& s, const RestoringAtSpeed& sp, std::span<const td::Problem> problems,
                          const td::History& h, SpeedResult& out) {
  for (std::size_t q = 0; q < problems.size(); ++q) {
    const std::size_t w = q / 3;
    const int j = problems[q].mode;
    const double omega = s.omegas[w];
    std::vector<double> f(h.time.size());
    for (int k = 0; k < 6; ++k) {
      for (std::size_t n = 0; n < f.size(); ++n) f[n] = h.force[q][n](k);
      const auto ab = td::radiation_coefficients(td::harmonic_amplitude(h.time, f, omega, analysis_periods), omega,
                                                 s.amplitude(j));
      out.radiation.added_mass[w](k, j) = ab.added_mass;
      out.radiation.damping[w](k, j) = ab.damping;
    }
    out.forces.push_back({sp.froude, sp.speed, j + 1, omega, s.amplitude(j), h.time, h.force[q]});
  }
}

// Forced motions of `modes` with `solver` at every frequency: their columns of A and B.
void forced_run(const Setup& s, const td::TimeDomainSolver& solver, const std::array<int, 3>& modes,
                const std::string& name, const RestoringAtSpeed& sp, SpeedResult& out, std::ostream& log) {
  const auto problems = forced_problems(s, sp.speed, modes);
  extract_coefficients(s, sp, problems, run_logged(s, solver, problems, s.radiation_duration, name, out.report, log), out);
}

void wave_resistance(const Setup& s, const td::TimeDomainSolver& even, const RestoringAtSpeed& sp, SpeedResult& out,
                std::ostream& log) {
  const std::string& start = s.c.time_domain.start;
  td::Problem pr = td::steady_advance({sp.speed, start == "ramp" ? s.speed_ramp_time : 0.0});
  if (start == "double-body")
    pr.initial_potential = td::double_body_initial_potential(*s.double_body, s.grid, sp.speed);
  const td::History h =
      run_logged(s, even, std::span(&pr, 1), s.resistance_duration, "resistance", out.report, log, s.snapshot_every);
  out.resistance = {sp.froude, sp.speed, h.time, {}};
  out.snapshots = {sp.froude, sp.speed, start, h.snapshot_time, {}};
  for (const auto& eta : h.snapshot_eta) out.snapshots.eta.emplace_back(eta.col(0));
  for (const auto& f : h.force[0]) out.resistance.resistance.push_back(-f(0));
  const double t_start = 0.5 * h.time.back();  // the second half of the record
  out.fit = td::fit_late_time(h.time, out.resistance.resistance, s.g() / (4.0 * sp.speed), t_start);
  const double cw = out.fit.limit / (0.5 * s.c.environment.rho * sp.speed * sp.speed * s.p.hydrostatics.wetted_area);
  log << "seakeep: time domain: Fr " << sp.froude << ": wave resistance (late-time fit over t >= " << t_start
      << " s) R_w = " << out.fit.limit << " N, cw = " << cw << " (oscillation amplitude " << out.fit.amplitude
      << " N s, rms residual " << out.fit.rms_residual << " N)\n";
  out.report.insert("resistance_fit", toml::table{{"t_start", t_start},
                                                  {"wave_resistance", out.fit.limit},
                                                  {"cw", cw},
                                                  {"omega_c", s.g() / (4.0 * sp.speed)},
                                                  {"amplitude", out.fit.amplitude},
                                                  {"rms_residual", out.fit.rms_residual},
                                                  {"samples", static_cast<int64_t>(out.fit.samples)}});
}

SpeedResult solve_speed(const Setup& s, const RestoringAtSpeed& sp, std::ostream& log) {
  const auto t0 = Clock::now();
  log << "seakeep: time domain: Fr " << sp.froude << " (U = " << sp.speed << " m/s)\n";
  SpeedResult out;
  out.report = toml::table{{"froude", sp.froude}, {"speed", sp.speed}};
  // Double body: the forced motions about the double-body flow; the wave resistance stays the
  // Neumann-Kelvin steady problem (the double-body steady forcing is not implemented).
  const baseflow::DoubleBodyFlow* db = s.c.run.linearization == "double-body" ? s.double_body.get() : nullptr;
  const td::TimeDomainSolver even = build_solver(s, influence::YReflection::even, "even", out.report, log);
  if (!s.omegas.empty()) {
    out.radiation.speed = sp.speed;
    out.radiation.omega = s.omegas;
    out.radiation.added_mass.assign(s.omegas.size(), results::Matrix6::Zero());
    out.radiation.damping.assign(s.omegas.size(), results::Matrix6::Zero());
    if (db != nullptr) {
      const td::TimeDomainSolver even_db = build_solver(s, influence::YReflection::even, "even_double_body", out.report, log, db);
      forced_run(s, even_db, even_modes, "surge_heave_pitch", sp, out, log);
    } else {
      forced_run(s, even, even_modes, "surge_heave_pitch", sp, out, log);
    }
    const td::TimeDomainSolver odd = build_solver(s, influence::YReflection::odd, "odd", out.report, log, db);
    forced_run(s, odd, odd_modes, "sway_roll_yaw", sp, out, log);
    results::validate(out.radiation);
  }
  wave_resistance(s, even, sp, out, log);
  out.report.insert("total_s", seconds_since(t0));
  log << "seakeep: time domain: Fr " << sp.froude << " done in " << seconds_since(t0) << " s\n";
  return out;
}

std::vector<std::string> time_domain_notes(const Setup& s) {
  const Case& c = s.c;
  std::ostringstream method;
  method << "Rankine panel method in the time domain (" << c.run.linearization
         << (c.run.linearization == "double-body" ? " base flow, m_j by " + c.run.m_terms : std::string()) << ", "
         << c.time_domain.scheme << ", "
         << c.time_domain.derivatives << " derivatives): constant sources on the " << s.p.hull.mesh.n_panels()
         << " port-half hull panels and the " << s.grid.n_panels()
         << " port-half free-surface panels (collocation at the centroids, no shift; free_surface.collocation_shift is "
            "not used), beach over the outer " << c.time_domain.beach_width << " L, one solver per parity";
  std::vector<std::string> notes{method.str()};
  if (!s.omegas.empty())
    notes.push_back("radiation.csv: A, B from forced harmonic motions (amplitude ramped over " +
                    format_double(c.time_domain.ramp_periods) + " periods, " + std::to_string(c.time_domain.periods) +
                    " periods of the lowest frequency simulated), the first harmonic of the force over the last 4 "
                    "periods of each frequency; forces.csv: the force histories");
  else
    notes.emplace_back("no run.omega / omega_nd: no forced motions, only the wave resistance");
  if (c.run.linearization == "double-body")
    notes.emplace_back("double body: the forced motions (radiation.csv) are linearized about the double-body flow; the "
                       "wave resistance (resistance.csv) is the Neumann-Kelvin steady problem");
  notes.push_back("resistance.csv: R_w = -F_1 from the " + c.time_domain.start +
                  " start; run.json time_domain.speeds[].resistance_fit: the late-time limit of the fit "
                  "R_w(t) = R_inf + (a sin(omega_c t) + b cos(omega_c t)) / t, omega_c = g / (4 U), over the second half");
  if (s.snapshot_every > 0)
    notes.push_back("freesurface_td_Fr<froude>_<index>.vtp: the elevation eta [m] of the resistance run every " +
                    std::to_string(s.snapshot_every) + " steps (" +
                    format_double(static_cast<double>(s.snapshot_every) * s.run.time_step) +
                    " s) on the whole grid, listed with their times in freesurface_td_Fr<froude>.pvd (ParaView); "
                    "wave_pattern_td_Fr<froude>.csv: the last one at the panel centroids");
  notes.emplace_back("motions, excitation and statistics need the diffraction problem, which the time domain does not "
                     "solve: use run.method = \"rankine\" for them");
  if (!c.run.wavelength_ratio.empty())
    notes.emplace_back("run.wavelength_ratio and run.headings_deg are not used by run.method = \"time-domain\"");
  return notes;
}

}  // namespace

SolverStage run_time_domain(const Case& c, const PreparedHull& p, const std::vector<RestoringAtSpeed>& speeds,
                            const std::filesystem::path& dir, std::ostream& log, toml::table& timings) {
  const auto t0 = Clock::now();
  SolverStage stage;
  const Setup s = make_setup(c, p, log, stage.warnings);
  log << "seakeep: time domain: free-surface grid " << s.grid.n_streamwise() << " x " << s.grid.n_lines() << " = "
      << s.grid.n_panels() << " panels (port half), time step " << s.run.time_step << " s, "
      << s.omegas.size() << " forced frequencies\n";
  std::vector<RadiationAtSpeed> radiation;
  std::vector<ForceHistory> forces;
  std::vector<ResistanceHistory> resistance;
  toml::array speed_reports;
  std::vector<std::string> snapshot_files;
  for (const auto& sp : speeds) {
    try {
      SpeedResult r = solve_speed(s, sp, log);
      if (!s.omegas.empty()) radiation.push_back({sp.froude, std::move(r.radiation)});
      for (auto& f : r.forces) forces.push_back(std::move(f));
      resistance.push_back(std::move(r.resistance));
      const std::vector<std::string> snapshots = write_snapshots(s.grid, r.snapshots, dir);
      if (!snapshots.empty()) {
        toml::array vtp;
        for (std::size_t k = 2; k < snapshots.size(); ++k) vtp.push_back(snapshots[k]);
        toml::array times;
        for (const double t : r.snapshots.time) times.push_back(t);
        r.report.insert("snapshots", toml::table{{"every_steps", static_cast<int64_t>(s.snapshot_every)},
                                                 {"interval", static_cast<double>(s.snapshot_every) * s.run.time_step},
                                                 {"collection", snapshots[0]},
                                                 {"last_csv", snapshots[1]},
                                                 {"time", times},
                                                 {"files", vtp}});
        log << "seakeep: time domain: Fr " << sp.froude << ": " << r.snapshots.time.size()
            << " free-surface snapshots to " << snapshots[0] << "\n";
        snapshot_files.insert(snapshot_files.end(), snapshots.begin(), snapshots.end());
      }
      speed_reports.push_back(std::move(r.report));
    } catch (...) {
      std::throw_with_nested(Error("time-domain solver at Fr " + format_double(sp.froude) + " (U = " +
                                   format_double(sp.speed) + " m/s)"));
    }
  }
  if (!s.omegas.empty()) {
    write_text_file(dir / "radiation.csv", radiation_csv(radiation, p.reference_length, s.g()));
    write_text_file(dir / "forces.csv", forces_csv(forces));
    stage.files = {"radiation.csv", "forces.csv"};
  }
  write_text_file(dir / "resistance.csv", resistance_csv(resistance, c.environment.rho, p.hydrostatics.wetted_area));
  stage.files.emplace_back("resistance.csv");
  if (!snapshot_files.empty()) {
    // The hull outline of the plan views `seakeep plot` draws from wave_pattern_td_*.csv.
    write_text_file(dir / "waterline.csv", waterline_csv(freesurface::waterline_of(p.hull.mesh)));
    stage.files.emplace_back("waterline.csv");
    stage.files.insert(stage.files.end(), snapshot_files.begin(), snapshot_files.end());
  }
  stage.notes = time_domain_notes(s);
  const auto& o = s.grid.options();
  stage.details = toml::table{
      {"linearization", c.run.linearization},
      {"hull_panels", static_cast<int64_t>(p.hull.mesh.n_panels())},
      {"free_surface_panels", static_cast<int64_t>(s.grid.n_panels())},
      {"unknowns_per_parity", static_cast<int64_t>(p.hull.mesh.n_panels() + s.grid.n_panels())},
      {"grid", toml::table{{"upstream", o.upstream}, {"downstream", o.downstream}, {"side", o.side},
                           {"panels_per_length", o.panels_per_length}, {"waterline_rows", o.waterline_rows}}},
      {"time_step", s.run.time_step},
      {"radiation_duration", s.radiation_duration},
      {"resistance_duration", s.resistance_duration},
      {"snapshot_interval", static_cast<double>(s.snapshot_every) * s.run.time_step},
      {"start", c.time_domain.start},
      {"speeds", speed_reports}};
  timings.insert("time_domain", seconds_since(t0));
  return stage;
}

}  // namespace seakeep::io
