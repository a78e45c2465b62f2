// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/run_rankine.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/io/output_file.hpp"
#include "seakeep/io/rankine_units.hpp"
#include "seakeep/io/steady_resistance_table.hpp"
#include "seakeep/io/sweep.hpp"
#include "seakeep/io/wave_pattern.hpp"
#include "seakeep/io/wave_response_outputs.hpp"
#include "seakeep/resistance/michell_integral.hpp"
#include "seakeep/resistance/sawtooth_mode.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"
#include "seakeep/results/wave_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <memory>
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

freesurface::FreeSurfaceGrid free_surface_grid(const Case& c, const freesurface::Waterline& waterline,
                                               const freesurface::GridOptions& options) {
  try {
    return freesurface::FreeSurfaceGrid(waterline, options);
  } catch (const InputError& e) {
    throw InputError(c.path.string() + ": [free_surface]: " + e.what());
  }
}

// The case's grid, for the shifted-collocation radiation condition.
freesurface::FreeSurfaceGrid free_surface_grid(const Case& c, const freesurface::Waterline& waterline) {
  const FreeSurfaceInput& fs = c.free_surface;
  return free_surface_grid(c, waterline, {fs.upstream, fs.downstream, fs.side, fs.panels_per_length, fs.waterline_rows,
                                          fs.collocation_shift});
}

// The radiation condition of one speed and why it was chosen.
struct SpeedCondition {
  frequency::RadiationCondition condition;
  std::string reason;
  [[nodiscard]] bool beach() const { return condition.kind == frequency::RadiationConditionKind::beach; }
  [[nodiscard]] std::string name() const { return beach() ? "beach" : "shifted-collocation"; }
};

// free_surface.radiation_condition at speed U: "auto" takes the beach at zero speed or when any
// encounter frequency of the speed has tau <= 1/4 + tau_margin, and then for all of the speed's
// frequencies, so that a sweep across tau = 1/4 is solved by one method and its curves join.
SpeedCondition speed_condition(const Case& c, const CaseFrequencies& f, double length, double speed) {
  const FreeSurfaceInput& fs = c.free_surface;
  frequency::RadiationCondition beach{frequency::RadiationConditionKind::beach, fs.beach_width, fs.beach_strength};
  if (fs.beach_derivatives == "differences") beach.derivative = frequency::SurfaceDerivative::differences;
  const frequency::RadiationCondition shifted{};
  if (fs.radiation_condition == "beach") return {beach, "free_surface.radiation_condition = \"beach\""};
  if (fs.radiation_condition == "shifted-collocation")
    return {shifted, "free_surface.radiation_condition = \"shifted-collocation\""};
  if (speed == 0.0) return {beach, "auto: zero speed"};
  const double g = c.environment.g;
  const double omega = encounter_frequencies(c, f, length, speed).front();
  const double tau = omega * speed / g;
  if (tau <= 0.25 + freesurface::tau_margin)
    return {beach, "auto: tau = " + format_double(tau) + " <= 1/4 + " + format_double(freesurface::tau_margin) +
                       " at omega = " + format_double(omega) + " rad/s, so every frequency of this speed"};
  return {shifted, "auto: tau >= " + format_double(tau) + " > 1/4 + " + format_double(freesurface::tau_margin) +
                       " at every frequency"};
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
  std::optional<freesurface::FreeSurfaceGrid> grid;  // the case's grid, when a speed uses shifted collocation
  const baseflow::DoubleBodyFlow* double_body;  // null for Neumann-Kelvin (or zero speed only)

  [[nodiscard]] double g() const { return c.environment.g; }
  [[nodiscard]] double length() const { return p.reference_length; }
};

struct SpeedSolution {
  SpeedCondition condition;
  std::size_t min_fs_panels = 0, max_fs_panels = 0;  // over the frequencies (one grid: equal)
  SpeedCoefficients coefficients;
  frequency::PhaseTimings timings;  // summed over every solve of the speed
  double build_seconds = 0.0;
  std::size_t n_frequencies = 0;
  // The linear solves: how many units took each path, the largest influence memory, and the
  // GMRES figures of each unit (compressed path): omega, iterations and residual per parity.
  std::size_t dense_units = 0, compressed_units = 0;
  std::size_t max_influence_bytes = 0;
  toml::array gmres;
};

frequency::LinearSolverOptions linear_solver_options(const SolverInput& in) {
  using frequency::LinearSolverKind;
  using frequency::Preconditioner;
  frequency::LinearSolverOptions o;
  o.kind = in.linear == "dense" ? LinearSolverKind::dense_lu
           : in.linear == "compressed" ? LinearSolverKind::compressed
                                       : LinearSolverKind::automatic;
  o.automatic_limit = static_cast<std::size_t>(in.auto_limit);
  o.compression_tolerance = in.compression_tolerance;
  o.gmres_tolerance = in.gmres_tolerance;
  o.gmres_max_iterations = in.gmres_max_iterations;
  o.preconditioner = in.preconditioner == "near-field-lu"  ? Preconditioner::near_field_lu
                     : in.preconditioner == "block-jacobi" ? Preconditioner::block_jacobi
                                                           : Preconditioner::near_field_ilut;
  o.near_field_radius = in.near_field_radius;
  return o;
}

// The base flow of the case's linearization, or the uniform stream when neumann_kelvin (the steady
// problem's, under either linearization).
frequency::BaseFlowSamples samples_at(const RankineSetup& s, const freesurface::FreeSurfaceGrid& grid, double speed,
                                      bool neumann_kelvin) {
  if (s.double_body != nullptr && speed > 0.0 && !neumann_kelvin)
    return frequency::double_body_samples(*s.double_body, grid, speed, m_term_method(s.c.run.m_terms));
  return frequency::neumann_kelvin_samples(s.p.hull.mesh, grid, speed);
}

// The solvers of one speed: one on the case's grid (shifted collocation), or one per encounter
// frequency on a grid sized by its wavelengths (beach), built when first asked for; about the
// uniform stream whatever the linearization when neumann_kelvin (the steady problem).
class SpeedSolvers {
 public:
  SpeedSolvers(const RankineSetup& s, const RestoringAtSpeed& sp, SpeedCondition condition, std::ostream& log,
               bool neumann_kelvin = false)
      : s_(s), sp_(sp), condition_(std::move(condition)), log_(log), neumann_kelvin_(neumann_kelvin) {
    if (!condition_.beach()) build(*s_.grid);
  }

  // The solver for encounter frequency omega [rad/s], and its grid.
  const frequency::RankineSolver& at(double omega) {
    if (condition_.beach() && (!solver_ || std::abs(omega - omega_) > 1e-12 * omega)) {
      const FreeSurfaceInput& fs = s_.c.free_surface;
      const frequency::BeachGridSettings settings{.panels_per_length = fs.panels_per_length,
                                                  .growth = fs.growth,
                                                  .waterline_rows = fs.waterline_rows};
      solver_.reset();
      grid_.reset();
      grid_.emplace(free_surface_grid(
          s_.c, s_.waterline,
          frequency::beach_grid_options(s_.waterline, omega, sp_.speed, s_.g(), condition_.condition, settings)));
      omega_ = omega;
      build(*grid_);
    }
    return *solver_;
  }
  [[nodiscard]] const freesurface::FreeSurfaceGrid& grid() const { return grid_ ? *grid_ : *s_.grid; }
  [[nodiscard]] const SpeedCondition& condition() const { return condition_; }
  double build_seconds = 0.0;
  std::size_t min_fs_panels = 0, max_fs_panels = 0;

 private:
  void build(const freesurface::FreeSurfaceGrid& grid) {
    solver_.emplace(s_.p.hull.mesh, grid, samples_at(s_, grid, sp_.speed, neumann_kelvin_), s_.c.environment, frequency::Vec3::Zero(),
                    frequency::ForceForm::pressure, condition_.condition, frequency::HullCollocation::centroid,
                    linear_solver_options(s_.c.solver));
    build_seconds += solver_->build_seconds();
    min_fs_panels = min_fs_panels == 0 ? grid.n_panels() : std::min(min_fs_panels, grid.n_panels());
    max_fs_panels = std::max(max_fs_panels, grid.n_panels());
    if (!condition_.beach() || !logged_) {
      log_ << "seakeep: rankine: " << solver_->n_hull() << " hull + " << solver_->n_free_surface()
           << " free-surface panels = " << solver_->n_unknowns() << " unknowns per parity"
           << (condition_.beach() ? " at the first frequency (a grid per frequency, sized by its wavelengths)" : "")
           << (neumann_kelvin_ && s_.double_body != nullptr ? " (Neumann-Kelvin, for the steady problem)" : "")
           << "; influence blocks built in " << solver_->build_seconds() << " s ("
           << (solver_->linear_solver() == frequency::LinearSolverKind::compressed ? "compressed, " : "dense, ")
           << solver_->influence_bytes() / 1e6 << " MB)\n";
      logged_ = true;
    }
  }

  const RankineSetup& s_;
  const RestoringAtSpeed& sp_;
  SpeedCondition condition_;
  std::ostream& log_;
  bool neumann_kelvin_;
  std::optional<freesurface::FreeSurfaceGrid> grid_;
  std::optional<frequency::RankineSolver> solver_;
  double omega_ = -1.0;
  bool logged_ = false;
};

// The resolution check at the highest encounter frequency of the speed (the shortest waves).
void check_speed_resolution(const RankineSetup& s, const RestoringAtSpeed& sp, SolverStage& stage, std::ostream& log) {
  const double omega = encounter_frequencies(s.c, s.frequencies, s.length(), sp.speed).back();
  const auto report = freesurface::check_resolution(*s.grid, omega, sp.speed, s.g(), s.c.free_surface.min_panels_per_wavelength);
  log << "seakeep: rankine: shortest generated wave at omega = " << omega << " rad/s: " << report.shortest_wavelength
      << " m, " << report.panels_per_wavelength << " panels per wavelength (panel side " << report.panel_side << " m)\n";
  for (const auto& w : report.warnings) {
    const std::string line = "rankine at Fr " + format_double(sp.froude) + ": " + w;
    log << "seakeep: warning: " << line << "\n";
    stage.warnings.push_back(line);
  }
}

// A and B at the case's own radiation frequencies, from their units' results.
results::RadiationTable radiation_at(double speed, const std::vector<const RankineUnitResult*>& units,
                                     frequency::PhaseTimings& timings) {
  results::RadiationTable table;
  table.speed = speed;
  for (const RankineUnitResult* u : units) {
    table.omega.push_back(u->result.omega);
    table.added_mass.push_back(u->result.radiation.added_mass);
    table.damping.push_back(u->result.radiation.damping);
    add(timings, u->result.timings);
  }
  results::validate(table);
  return table;
}

// The wave elevation of every radiation mode and of the diffraction at every heading at
// encounter frequency omega_nd sqrt(g/L): one more solve(), then the texts of the .vtp and the .csv.
RankineUnitResult wave_pattern(const RankineSetup& s, SpeedSolvers& solvers, const RestoringAtSpeed& sp,
                               double omega_nd) {
  const double omega = omega_nd * std::sqrt(s.g() / s.length());
  WavePattern pattern{sp.froude, sp.speed, omega, omega_nd, {mode_names, mode_names + 6}, {}};
  std::vector<frequency::IncidentWave> waves;
  for (std::size_t h = 0; h < s.frequencies.headings.size(); ++h) {
    waves.push_back(frequency::incident_wave_at_encounter(omega, sp.speed, s.frequencies.headings[h], s.g()));
    pattern.problems.push_back(heading_label(s.c.run.headings_deg[h]));
  }
  RankineUnitResult out;
  frequency::FrequencyResult r = solvers.at(omega).solve(omega, waves, /*with_elevation=*/true);
  const freesurface::FreeSurfaceGrid& grid = solvers.grid();
  pattern.elevation.resize(r.elevation->radiation.rows(), static_cast<Eigen::Index>(pattern.problems.size()));
  pattern.elevation << r.elevation->radiation, r.elevation->diffraction;
  const std::string stem = wave_pattern_stem(sp.froude, omega_nd);
  out.files = {{"freesurface_" + stem + ".vtp", wave_pattern_vtp(grid, pattern)},
               {"wave_pattern_" + stem + ".csv", wave_pattern_csv(grid, pattern)}};
  out.result.omega = omega;
  out.result.timings = r.timings;
  return out;
}

// Why the steady problem of speed U is not solved on the case's grid, or empty. Below the sawtooth
// mode's threshold the system is singular, or so nearly that the LU's condition test may pass a
// meaningless solution (examples/wigley3.toml at Fr 0.2, margin 0.73: R_w = -1.2e4 N).
std::string steady_refusal(const RankineSetup& s, double speed) {
  return resistance::sawtooth_mode_cause(s.grid->mesh(), speed, s.g());
}

// The steady wave resistance of a speed with its Neumann-Kelvin solver. A singular system is
// recorded, not thrown, so that the speed's coefficients, which do not need it, are kept.
RankineUnitResult steady_unit(const frequency::RankineSolver& solver) {
  RankineUnitResult out;
  try {
    out.steady = solver.steady_forces();
    out.result.timings = out.steady->timings;
    out.result.linear_solves[0] = out.steady->report;
  } catch (const ConvergenceError& e) {
    out.steady_failure = e.what();
  }
  return out;
}

// The steady rows of the speeds whose steady unit ran (Michell's R beside them where the hull has
// a half-breadth form), their run.json entries, and a warning per unsolved one.
std::vector<SteadyResistanceRow> steady_rows(const RankineSetup& s, const std::vector<const RankineUnitResult*>& results,
                                             const std::vector<const RestoringAtSpeed*>& speeds, SolverStage& stage,
                                             toml::array& report, std::ostream& log) {
  std::vector<SteadyResistanceRow> rows;
  const double rho = s.c.environment.rho, area = s.p.hydrostatics.wetted_area;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RankineUnitResult& r = *results[i];
    const RestoringAtSpeed& sp = *speeds[i];
    if (!r.steady) {
      const std::string line = "rankine at Fr " + format_double(sp.froude) +
                               ": the steady wave resistance was not solved (steady_resistance.csv has no row): " +
                               r.steady_failure;
      log << "seakeep: warning: " << line << "\n";
      stage.warnings.push_back(line);
      report.push_back(toml::table{{"froude", sp.froude}, {"speed", sp.speed}, {"failure", r.steady_failure}});
      continue;
    }
    SteadyResistanceRow row{sp.froude, sp.speed, *r.steady, std::nullopt};
    if (s.p.hull.form) row.michell = resistance::MichellIntegral(*s.p.hull.form, sp.speed, s.g()).resistance(rho).resistance;
    const auto cw = [&](double x) { return resistance::resistance_coefficient(x, rho, sp.speed, area); };
    const double complete = row.forces.resistance_parts.complete();
    log << "seakeep: rankine: Fr " << sp.froude << ": steady wave resistance R_w = " << row.forces.wave_resistance
        << " N (cw = " << cw(row.forces.wave_resistance) << "), with the exact Bernoulli pressure " << complete
        << " N (cw = " << cw(complete) << ")";
    if (row.michell) log << "; Michell's thin-ship integral " << *row.michell << " N (cw = " << cw(*row.michell) << ")";
    log << "\n";
    toml::table t{{"froude", sp.froude},
                  {"speed", sp.speed},
                  {"wave_resistance", row.forces.wave_resistance},
                  {"cw", cw(row.forces.wave_resistance)},
                  {"wave_resistance_exact_bernoulli", complete},
                  {"sinkage_force", row.forces.sinkage_force},
                  {"trim_moment", row.forces.trim_moment},
                  {"gmres_iterations", static_cast<int64_t>(row.forces.report.iterations)},
                  {"timings_s", toml::table{{"assembly", row.forces.timings.assembly},
                                            {"factorization", row.forces.timings.factorization},
                                            {"solves", row.forces.timings.solves},
                                            {"forces", row.forces.timings.forces}}}};
    if (row.michell) t.insert("michell_resistance", *row.michell);
    report.push_back(std::move(t));
    rows.push_back(std::move(row));
  }
  return rows;
}

// What the root logs of a speed before its units run: the radiation condition and, for the
// shifted collocation, the resolution check and the tau warning.
void announce_speed(const RankineSetup& s, const RestoringAtSpeed& sp, const SpeedCondition& condition,
                    SolverStage& stage, std::ostream& log) {
  log << "seakeep: rankine: Fr " << sp.froude << " (U = " << sp.speed << " m/s): radiation condition " << condition.name()
      << " (" << condition.reason << ")\n";
  if (!condition.beach()) {
    check_speed_resolution(s, sp, stage, log);
    // Measured on Journee III at Fr 0.2 (docs/theory/zero-speed.md): on the thesis's grid the
    // shifted collocation departs from the beach by > 20 % at tau = 0.5 and agrees within 2 %
    // from tau = 0.6 up.
    constexpr double reliable_tau = 0.6;
    const double omega = encounter_frequencies(s.c, s.frequencies, s.length(), sp.speed).front();
    const double tau = omega * sp.speed / s.g();
    if (tau < reliable_tau) {
      const std::string line = "rankine at Fr " + format_double(sp.froude) + ": tau = " + format_double(tau) +
                               " at omega = " + format_double(omega) +
                               " rad/s is below 0.6, where the shifted collocation was measured unreliable "
                               "(docs/theory/zero-speed.md); free_surface.radiation_condition = \"beach\" treats it";
      log << "seakeep: warning: " << line << "\n";
      stage.warnings.push_back(line);
    }
  }
}

// Whether speed sp gets a steady unit: at U > 0, with the shifted collocation on the case's grid
// (the beach's grids are sized per frequency).
bool has_steady_unit(const RankineSetup& s, const RestoringAtSpeed& sp, const SpeedCondition& condition) {
  return s.c.free_surface.steady_resistance && sp.speed > 0.0 && !condition.beach() &&
         s.c.free_surface.collocation_shift == 1.0;
}

// The work units of one speed, in the order one process solves them: the encounter frequencies
// of the wave grid exactly as wave_results groups them (a pass that records its calls), the
// radiation frequencies, the wave patterns, the steady problem.
std::vector<RankineUnit> speed_units(const RankineSetup& s, const RestoringAtSpeed& sp, std::size_t k, bool steady) {
  std::vector<RankineUnit> units;
  const results::WaveGrid grid = results::make_wave_grid(sp.speed, s.frequencies.headings, s.frequencies.omega_wave, s.g());
  (void)frequency::wave_results(
      [&](double omega, std::span<const frequency::IncidentWave> waves) {
        units.push_back({k, RankineUnitKind::wave, sp.froude, sp.speed, omega, 0.0, {waves.begin(), waves.end()}});
        frequency::FrequencyResult zero;  // only the grouping is wanted here
        zero.excitation.assign(waves.size(), results::Vector6c::Zero());
        return zero;
      },
      grid);
  for (const double omega : s.frequencies.omega_radiation)
    units.push_back({k, RankineUnitKind::radiation, sp.froude, sp.speed, omega, 0.0, {}});
  for (const double omega_nd : s.c.free_surface.wave_pattern_omega_nd)
    units.push_back({k, RankineUnitKind::pattern, sp.froude, sp.speed, omega_nd * std::sqrt(s.g() / s.length()),
                     omega_nd, {}});
  if (steady) units.push_back({k, RankineUnitKind::steady, sp.froude, sp.speed, 0.0, 0.0, {}});
  return units;
}

// The estimated cost of a unit, for the balance between processes: LU of the two parities
// ~ N^3 (N = hull + free-surface panels) and, with the beach, the unit's own influence build
// ~ 9300 N^2 (the ratio measured on Wigley III, N = 1060: build 1.5 s, two LUs 0.17 s); the beach's
// grid is built here (cheap: no influence) to count its panels. A grid that cannot be built
// gives the unit a nominal cost (it will fail at once).
double unit_cost(const RankineSetup& s, const RankineUnit& u, const SpeedCondition& condition,
                 const RestoringAtSpeed& sp) {
  constexpr double build_per_lu = 9300.0;
  double n_fs = s.grid ? static_cast<double>(s.grid->n_panels()) : 0.0;
  if (condition.beach()) {
    const FreeSurfaceInput& fs = s.c.free_surface;
    const frequency::BeachGridSettings settings{.panels_per_length = fs.panels_per_length,
                                                .growth = fs.growth,
                                                .waterline_rows = fs.waterline_rows};
    try {
      n_fs = static_cast<double>(freesurface::FreeSurfaceGrid(s.waterline, frequency::beach_grid_options(
                                                                               s.waterline, u.omega, sp.speed, s.g(),
                                                                               condition.condition, settings))
                                     .n_panels());
    } catch (const std::exception&) {
      n_fs = 0.0;
    }
  }
  const double n = static_cast<double>(s.p.hull.mesh.n_panels()) + n_fs;
  const double waves = 1.0 + 0.02 * static_cast<double>(std::max<std::size_t>(u.waves.size(), 1));
  const frequency::LinearSolverOptions linear = linear_solver_options(s.c.solver);
  const double limit = static_cast<double>(linear.automatic_limit);
  if (linear.kind == frequency::LinearSolverKind::compressed ||
      (linear.kind == frequency::LinearSolverKind::automatic && n > limit))
    // The compressed path grows as about N^1.3 (bench/results/compressed_scaling.txt), taken
    // equal to the dense one at the automatic limit.
    return limit * limit * limit * std::pow(n / limit, 1.3) * waves;
  return n * n * (n * waves + (condition.beach() ? build_per_lu : 0.0));
}

// The coefficients of one speed from its units (rank 0): the wave grid through wave_results
// with each encounter frequency's stored result, the radiation frequencies, the patterns'
// timings. `units` are the speed's results in speed_units order.
SpeedSolution assemble_speed(const RankineSetup& s, const RestoringAtSpeed& sp, SpeedCondition condition,
                             const std::vector<RankineUnit>& defs, const std::vector<const RankineUnitResult*>& units) {
  SpeedSolution out;
  const results::WaveGrid grid = results::make_wave_grid(sp.speed, s.frequencies.headings, s.frequencies.omega_wave, s.g());
  std::size_t next = 0;
  frequency::WaveResults wave = frequency::wave_results(
      [&](double omega, std::span<const frequency::IncidentWave> waves) {
        SEAKEEP_REQUIRE(next < units.size() && defs[next].kind == RankineUnitKind::wave && defs[next].omega == omega &&
                            defs[next].waves.size() == waves.size(),
                        "work unit " << next << " of Fr " << sp.froude << " does not match encounter frequency " << omega);
        return units[next++]->result;
      },
      grid);
  std::vector<const RankineUnitResult*> radiation, patterns;
  for (std::size_t i = next; i < units.size(); ++i)
    (defs[i].kind == RankineUnitKind::radiation ? radiation : patterns).push_back(units[i]);
  out.timings = wave.timings;
  out.n_frequencies = wave.radiation.n_frequencies() + s.frequencies.omega_radiation.size();
  SpeedCoefficients& k = out.coefficients;
  k.restoring = sp;
  k.wave_radiation = wave.radiation;
  k.excitation = std::move(wave.excitation);
  if (s.frequencies.omega_radiation.empty()) {
    k.radiation = std::move(wave.radiation);
  } else {
    k.radiation = radiation_at(sp.speed, radiation, out.timings);
    k.common_radiation = k.radiation;
  }
  for (const RankineUnitResult* u : patterns) add(out.timings, u->result.timings);
  for (const RankineUnitResult* u : units) {
    (u->compressed ? out.compressed_units : out.dense_units) += 1;
    out.max_influence_bytes = std::max(out.max_influence_bytes, u->influence_bytes);
    if (u->compressed) {
      const auto& l = u->result.linear_solves;
      out.gmres.push_back(toml::table{
          {"omega", u->result.omega},
          {"iterations", toml::array{static_cast<int64_t>(l[0].iterations), static_cast<int64_t>(l[1].iterations)}},
          {"residual", toml::array{l[0].residual, l[1].residual}}});
    }
    out.build_seconds += u->build_seconds;
    out.min_fs_panels = out.min_fs_panels == 0 ? u->fs_panels : std::min(out.min_fs_panels, u->fs_panels);
    out.max_fs_panels = std::max(out.max_fs_panels, u->fs_panels);
  }
  out.condition = std::move(condition);
  return out;
}

// The linear solves of a speed for run.json: the path taken (per unit), the largest memory of
// the influence blocks and, on the compressed path, GMRES iterations and residuals per unit
// and parity (y-even, y-odd).
toml::table linear_solver_report(const SpeedSolution& s, const frequency::LinearSolverOptions& options) {
  const char* method = s.compressed_units == 0 ? "dense" : s.dense_units == 0 ? "compressed" : "mixed";
  toml::table t{{"method", method},
                {"dense_units", static_cast<int64_t>(s.dense_units)},
                {"compressed_units", static_cast<int64_t>(s.compressed_units)},
                {"influence_memory_mb", static_cast<double>(s.max_influence_bytes) / 1e6}};
  if (!s.gmres.empty()) {
    // The case file keeps the library's default Krylov solver; the iterations are its steps.
    t.insert("gmres_krylov_space", frequency::LinearSolverOptions{}.gmres_shared_space
                                       ? "one per parity, shared by its right-hand sides (block GMRES)"
                                       : "one per right-hand side");
    // The near-field preconditioners carry the far-field tail of the second-derivative blocks.
    t.insert("near_field_tail", frequency::LinearSolverOptions{}.near_field_tail);
    t.insert("block_precision", options.single_precision_blocks() ? "single" : "double");
    t.insert("gmres", s.gmres);
  }
  return t;
}

toml::table speed_report(const RestoringAtSpeed& sp, const SpeedSolution& s,
                         const frequency::LinearSolverOptions& options) {
  toml::table condition{{"kind", s.condition.name()}, {"reason", s.condition.reason}};
  if (s.condition.beach()) {
    condition.insert("beach_width_wavelengths", s.condition.condition.beach_width);
    condition.insert("beach_strength", s.condition.condition.beach_strength);
    condition.insert("beach_derivatives", s.condition.condition.derivative == frequency::SurfaceDerivative::differences
                                              ? "differences"
                                              : "sheet");
  }
  return toml::table{{"froude", sp.froude},
                     {"speed", sp.speed},
                     {"radiation_condition", condition},
                     {"free_surface_panels", toml::array{static_cast<int64_t>(s.min_fs_panels), static_cast<int64_t>(s.max_fs_panels)}},
                     {"encounter_frequencies", static_cast<int64_t>(s.n_frequencies)},
                     {"linear_solver", linear_solver_report(s, options)},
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

std::vector<std::string> rankine_notes(const RankineSetup& s, const std::vector<SpeedCondition>& conditions,
                                       const std::vector<RestoringAtSpeed>& speeds) {
  const Case& c = s.c;
  std::ostringstream method;
  method << "Rankine panel method in the frequency domain (" << c.run.linearization << " base flow"
         << (s.double_body ? ", m_j by " + c.run.m_terms : std::string()) << "): constant sources on the "
         << s.p.hull.mesh.n_panels() << " port-half hull panels and the port-half free surface, one system per parity "
         << "(y-even: surge, heave, pitch; y-odd: sway, roll, yaw); forces from the linearized pressure "
            "rho int (i omega phi + W . grad phi) n_k dS on the hull (pressure form)";
  std::vector<std::string> notes{method.str()};
  for (std::size_t k = 0; k < conditions.size() && k < s.c.run.froude.size() + s.c.run.speed.size(); ++k) {
    const SpeedCondition& sc = conditions[k];
    std::ostringstream os;
    os << "speed " << k + 1 << ": radiation condition " << sc.name() << " (" << sc.reason << "): ";
    if (sc.beach())
      os << "collocation at the free-surface centroids and a beach (i omega -> i omega + nu) over the outer "
         << sc.condition.beach_width << " longest wavelength(s), peak nu = " << sc.condition.beach_strength
         << " omega; a grid per frequency sized by its wavelengths (any tau, zero speed included)";
    else
      os << "free-surface collocation points shifted " << s.grid->options().collocation_shift
         << " panel upstream on the case's grid of " << s.grid->n_panels() << " panels, valid for tau = omega U / g > 1/4";
    notes.push_back(os.str());
  }
  if (s.frequencies.default_sweep)
    notes.emplace_back("run.wavelength_ratio absent: lambda/L = 0.3 to 3.0 step 0.1");
  if (s.frequencies.omega_radiation.empty())
    notes.emplace_back("no run.omega / omega_nd: radiation.csv holds A, B at the encounter frequencies of the wave grid "
                       "(different at each speed), and hydrodynamics.nc and the WAMIT files have no radiation tables");
  if (!c.free_surface.wave_pattern_omega_nd.empty())
    notes.emplace_back("freesurface_*.vtp, wave_pattern_*.csv: wave elevation per unit motion (surge..yaw) and the "
                       "scattered wave per unit incident amplitude (diffraction_<beta>deg, incident wave not included); "
                       "waterline.csv: the hull outline for `seakeep plot`");
  if (c.free_surface.steady_resistance) {
    std::ostringstream os;
    std::string without;  // the speeds U > 0 without one
    bool any = false;
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      const bool has = has_steady_unit(s, speeds[k], conditions[k]);
      any = any || has;
      if (speeds[k].speed > 0.0 && !has) without += (without.empty() ? "" : ", ") + format_double(speeds[k].froude);
    }
    if (any)
      os << "steady_resistance.csv: the steady Neumann-Kelvin problem (the omega -> 0 limit with the shifted "
            "collocation) on the case's grid, one more solve per speed: wave resistance from the linear pressure "
            "rho U phi_x and with the exact Bernoulli pressure, sinkage force and trim moment (hull fixed)"
         << (s.p.hull.form ? ", and Michell's thin-ship integral of the hull form" : "");
    if (any && s.double_body)
      os << "; it is the Neumann-Kelvin problem, with a solver of its own (the double-body steady problem is not "
            "implemented)";
    if (!without.empty())
      os << (any ? "; " : "") << "no steady wave resistance at Fr " << without
         << " (it needs the shifted collocation, free_surface.collocation_shift = 1, not the beach)";
    if (any || !without.empty()) notes.push_back(os.str());
  }
  return notes;
}

}  // namespace

void require_rankine_frequencies(const Case& c, const std::vector<RestoringAtSpeed>& speeds, double length) {
  if (c.free_surface.radiation_condition != "shifted-collocation") return;  // the beach takes any tau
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
    os << c.path.string() << ": free_surface.radiation_condition = \"shifted-collocation\" at Fr " << sp.froude
       << " (U = " << sp.speed << " m/s): encounter frequency omega = " << *first
       << " rad/s (omega sqrt(L/g) = " << *first * std::sqrt(length / g) << ") has tau = omega U / g = "
       << *first * sp.speed / g << ", not above 1/4 + " << freesurface::tau_margin << " (" << failing << " of "
       << omegas.size() << " frequencies of this speed): the shifted collocation cannot represent waves that run "
       << "ahead of the ship; use radiation_condition = \"auto\" or \"beach\"";
    throw InputError(os.str());
  }
}

SolverStage run_rankine(const Case& c, const PreparedHull& p, const std::vector<RestoringAtSpeed>& speeds,
                        const UnitSpeedBaseFlow* base, const RunOptions& options, std::ostream& log,
                        std::ostream& unit_log, toml::table& timings) {
  const std::filesystem::path& dir = options.output_dir;
  const ProcessGroup one;
  const ProcessGroup& group = options.group != nullptr ? *options.group : one;
  const auto t0 = Clock::now();
  // At zero speed the double-body flow is absent (there is none) and both linearizations coincide.
  const bool double_body = c.run.linearization == "double-body" && base != nullptr && base->solution;
  double top_speed = 0.0;
  for (const auto& sp : speeds) top_speed = std::max(top_speed, sp.speed);
  SEAKEEP_REQUIRE(c.run.linearization != "double-body" || top_speed == 0.0 || double_body,
                  "run.method = \"rankine\" with the double-body linearization needs the double-body flow");
  const CaseFrequencies frequencies = case_frequencies(c, p.reference_length);
  std::vector<SpeedCondition> conditions;
  bool any_shifted = false;
  for (const auto& sp : speeds) {
    conditions.push_back(speed_condition(c, frequencies, p.reference_length, sp.speed));
    any_shifted = any_shifted || !conditions.back().beach();
  }
  freesurface::Waterline waterline = freesurface::waterline_of(p.hull.mesh);
  std::optional<freesurface::FreeSurfaceGrid> grid;
  if (any_shifted) grid.emplace(free_surface_grid(c, waterline));
  const RankineSetup setup{c, p, frequencies, std::move(waterline), std::move(grid),
                           double_body ? base->solution.get() : nullptr};
  if (setup.grid)
    log << "seakeep: rankine: free-surface grid " << setup.grid->n_streamwise() << " x " << setup.grid->n_lines()
        << " = " << setup.grid->n_panels() << " panels (port half), largest side " << setup.grid->largest_panel_side()
        << " m\n";

  SolverStage stage;
  // The work units of every speed, run over the processes (io/sweep.hpp), checkpointed as each
  // completes; a failed unit leaves its speed out of the coefficient files.
  std::vector<RankineUnit> units;
  std::vector<std::size_t> first_unit;
  std::size_t n_steady = 0;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (group.is_root()) announce_speed(setup, speeds[k], conditions[k], stage, log);
    first_unit.push_back(units.size());
    const bool steady = has_steady_unit(setup, speeds[k], conditions[k]);
    n_steady += steady ? 1 : 0;
    for (auto& u : speed_units(setup, speeds[k], k, steady)) units.push_back(std::move(u));
  }
  first_unit.push_back(units.size());
  std::vector<SweepUnit> sweep_units;
  for (const auto& u : units)
    sweep_units.push_back(sweep_unit(c, u, unit_cost(setup, u, conditions[u.speed], speeds[u.speed])));
  log << "seakeep: rankine: " << units.size() << " work units (encounter frequencies, radiation frequencies, wave "
      << "patterns, steady problems) over " << group.size() << " process" << (group.size() == 1 ? "" : "es") << "\n";
  std::unique_ptr<SpeedSolvers> solvers;  // of one speed at a time: a process takes its units in order
  std::size_t solvers_speed = speeds.size();
  const std::vector<UnitOutcome> outcomes = run_sweep(
      sweep_units,
      [&](std::size_t i) {
        const RankineUnit& u = units[i];
        const RestoringAtSpeed& sp = speeds[u.speed];
        if (u.kind == RankineUnitKind::steady) {
          RankineUnitResult refused;  // checked before any solver is built for it
          refused.steady_failure = steady_refusal(setup, sp.speed);
          if (!refused.steady_failure.empty()) return to_payload(refused);
        }
        // Under the double-body linearization the steady unit (its speed's last) gets a
        // Neumann-Kelvin solver of its own, built after the speed's is freed.
        const bool own_solver = u.kind == RankineUnitKind::steady && setup.double_body != nullptr;
        double built = 0.0;
        if (!solvers || solvers_speed != u.speed || own_solver) {  // (a build that threw is tried again by the next unit)
          solvers.reset();
          solvers = std::make_unique<SpeedSolvers>(setup, sp, conditions[u.speed], log, own_solver);
          solvers_speed = own_solver ? speeds.size() : u.speed;
        } else {
          built = solvers->build_seconds;
        }
        RankineUnitResult r;
        if (u.kind == RankineUnitKind::pattern) {
          r = wave_pattern(setup, *solvers, sp, u.omega_nd);
        } else if (u.kind == RankineUnitKind::steady) {
          r = steady_unit(solvers->at(u.omega));
        } else {
          r.result = solvers->at(u.omega).solve(u.omega, u.waves);
          r.result.omega = u.omega;
          r.result.froude_krylov.clear();
          r.result.elevation.reset();
        }
        r.build_seconds = solvers->build_seconds - built;
        r.fs_panels = solvers->grid().n_panels();
        r.compressed = solvers->at(u.omega).linear_solver() == frequency::LinearSolverKind::compressed;
        r.influence_bytes = solvers->at(u.omega).influence_bytes();
        return to_payload(r);
      },
      {dir / "checkpoint", case_fingerprint(c, p), options.resume, &group}, unit_log);
  solvers.reset();
  if (!group.is_root()) return stage;  // rank 0 writes the files

  std::vector<RankineUnitResult> results(units.size());
  std::size_t n_reused = 0, n_failed = 0;
  toml::array failed;
  for (std::size_t i = 0; i < units.size(); ++i) {
    if (outcomes[i].done) {
      results[i] = from_payload(outcomes[i].payload);
      n_reused += outcomes[i].reused ? 1 : 0;
    } else {
      ++n_failed;
      const RankineUnit& u = units[i];
      stage.failures.push_back(outcomes[i].failure);
      toml::array headings;
      for (const auto& w : u.waves) headings.push_back(w.heading * 180.0 / std::numbers::pi);
      failed.push_back(toml::table{{"unit", static_cast<int64_t>(i + 1)},
                                   {"kind", u.kind == RankineUnitKind::wave        ? "encounter-frequency"
                                            : u.kind == RankineUnitKind::radiation ? "radiation-frequency"
                                            : u.kind == RankineUnitKind::steady    ? "steady-resistance"
                                                                                   : "wave-pattern"},
                                   {"froude", u.froude},
                                   {"speed", u.speed_ms},
                                   {"omega", u.omega},
                                   {"headings_deg", headings},
                                   {"rank", static_cast<int64_t>(outcomes[i].rank)},
                                   {"reason", outcomes[i].failure}});
    }
  }
  std::vector<SpeedCoefficients> coefficients;
  toml::array speed_reports, missing_speeds;
  // The steady units stand apart: the coefficients do not need them.
  std::vector<const RankineUnitResult*> steady_results;
  std::vector<const RestoringAtSpeed*> steady_speeds;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const RestoringAtSpeed& sp = speeds[k];
    std::vector<RankineUnit> defs;
    std::vector<const RankineUnitResult*> speed_results;
    bool complete = true;
    for (std::size_t i = first_unit[k]; i < first_unit[k + 1]; ++i) {
      if (units[i].kind == RankineUnitKind::steady) {
        if (outcomes[i].done) {
          steady_results.push_back(&results[i]);
          steady_speeds.push_back(&sp);
        }
        continue;
      }
      defs.push_back(units[i]);
      speed_results.push_back(&results[i]);
      complete = complete && outcomes[i].done;
      if (outcomes[i].done && units[i].kind == RankineUnitKind::pattern)
        for (const auto& [name, text] : results[i].files) {
          write_text_file(dir / name, text);
          stage.files.push_back(name);
        }
    }
    if (!complete) {
      missing_speeds.push_back(sp.froude);
      continue;
    }
    try {
      SpeedSolution solution = assemble_speed(setup, sp, conditions[k], defs, speed_results);
      speed_reports.push_back(speed_report(sp, solution, linear_solver_options(c.solver)));
      coefficients.push_back(std::move(solution.coefficients));
    } catch (...) {
      std::throw_with_nested(Error("Rankine solver at Fr " + format_double(sp.froude) + " (U = " +
                                   format_double(sp.speed) + " m/s)"));
    }
  }
  stage.sweep = toml::table{{"processes", static_cast<int64_t>(group.size())},
                            {"work_units", static_cast<int64_t>(units.size())},
                            {"reused_from_checkpoints", static_cast<int64_t>(n_reused)},
                            {"computed", static_cast<int64_t>(units.size() - n_reused - n_failed)},
                            {"failed", static_cast<int64_t>(n_failed)},
                            {"checkpoint_folder", "checkpoint"}};
  if (n_failed > 0) {
    stage.sweep.insert("failed_units", failed);
    stage.sweep.insert("speeds_left_out_froude", missing_speeds);
  }
  toml::array steady_report;
  if (n_steady > 0) {
    const auto rows = steady_rows(setup, steady_results, steady_speeds, stage, steady_report, log);
    write_text_file(dir / "steady_resistance.csv",
                    steady_resistance_csv(rows, c.environment.rho, p.hydrostatics.wetted_area));
    stage.files.emplace_back("steady_resistance.csv");
  }
  if (!c.free_surface.wave_pattern_omega_nd.empty()) {
    write_text_file(dir / "waterline.csv", waterline_csv(setup.waterline));
    stage.files.emplace_back("waterline.csv");
  }
  const std::string solver = "Rankine panel method, " + c.run.linearization + " linearization";
  if (!coefficients.empty())
    for (auto& f : write_wave_responses(c, p, coefficients, solver, dir, log)) stage.files.push_back(std::move(f));
  std::string failure_note;
  if (n_failed > 0) {
    std::ostringstream os;
    os << n_failed << " of " << units.size() << " work units failed (run.json sweep.failed_units): ";
    if (coefficients.empty())
      os << "no speed is complete, so radiation.csv, excitation.csv, motions.csv, hydrodynamics.nc, the WAMIT files "
            "and statistics.csv were not written; ";
    else
      os << "the coefficient files hold only the complete speeds; ";
    os << "left out: Fr";
    for (const auto& fr : missing_speeds) os << " " << format_double(fr.value_or(0.0));
    os << "; the completed units are kept in checkpoint/ for --resume";
    failure_note = os.str();
  }
  stage.notes = rankine_notes(setup, conditions, speeds);
  if (!failure_note.empty()) stage.notes.push_back(failure_note);
  const std::size_t n_hull = p.hull.mesh.n_panels();
  stage.details = toml::table{{"linearization", c.run.linearization},
                              {"force_form", "pressure"},
                              {"hull_panels", static_cast<int64_t>(n_hull)},
                              {"radiation_condition", c.free_surface.radiation_condition},
                              {"speeds", speed_reports}};
  if (setup.grid) {
    stage.details.insert("free_surface_panels", static_cast<int64_t>(setup.grid->n_panels()));
    stage.details.insert("unknowns_per_parity", static_cast<int64_t>(n_hull + setup.grid->n_panels()));
    stage.details.insert("grid", grid_report(*setup.grid, c.free_surface));
  }
  if (double_body) stage.details.insert("m_terms", c.run.m_terms);
  if (n_steady > 0) stage.details.insert("steady_resistance", steady_report);
  timings.insert("rankine", seconds_since(t0));
  return stage;
}

}  // namespace seakeep::io
