// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/run_case.hpp"

#include "seakeep/core/conventions.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/version.hpp"
#include "seakeep/io/base_flow_outputs.hpp"
#include "seakeep/io/gdf.hpp"
#include "seakeep/io/hydrostatics_tables.hpp"
#include "seakeep/io/output_file.hpp"
#include "seakeep/io/run_rankine.hpp"
#include "seakeep/io/run_time_domain.hpp"
#include "seakeep/io/vtk_writer.hpp"
#include "seakeep/io/wave_response_outputs.hpp"
#include "seakeep/mesh/mesh_quality.hpp"
#include "seakeep/results/wave_grid.hpp"
#include "seakeep/strip/strip_theory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace seakeep::io {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

toml::array to_array(const Eigen::Vector3d& v) { return toml::array{v.x(), v.y(), v.z()}; }

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error(dir.string() + ": cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
}

// ---- strip theory (run.method = "strip"): coefficients per speed -------------------------------

std::string strip_note(const Case& c, bool default_sweep) {
  return "strip theory (Salvesen-Tuck-Faltinsen 1970): " + std::to_string(c.strip.stations) + " sections cut from the mesh, " +
         (c.strip.section_method == "lewis" ? std::string("Lewis forms") : std::string("Frank close-fit 2-D solver with an interior lid")) +
         (c.strip.transom_terms ? ", transom end terms" : "") + "; surge has no radiation coefficients (A11 = B11 = 0)" +
         std::string(default_sweep ? "; run.wavelength_ratio absent: lambda/L = 0.3 to 3.0 step 0.1" : "");
}

SolverStage run_strip(const Case& c, const PreparedHull& p, const std::vector<RestoringAtSpeed>& speeds,
                      const std::filesystem::path& dir, std::ostream& log, toml::table& timings) {
  const auto t0 = Clock::now();
  const Environment& env = c.environment;
  strip::StationOptions stations;
  stations.n_stations = static_cast<std::size_t>(c.strip.stations);
  stations.n_segments = static_cast<std::size_t>(c.strip.segments);
  strip::StripOptions options;
  options.method = c.strip.section_method == "lewis" ? strip::SectionMethod::Lewis : strip::SectionMethod::CloseFit;
  options.transom_terms = c.strip.transom_terms;
  const strip::StripGeometry geometry = strip::strip_geometry(p.hull.mesh, stations);
  log << "seakeep: strip theory: " << geometry.sections.size() << " sections cut from the mesh\n";

  const CaseFrequencies f = case_frequencies(c, p.reference_length);
  // hydrodynamics.nc and the WAMIT files need one radiation frequency list for every speed: the
  // case's, or else the wave frequencies taken as encounter frequencies.
  const std::vector<double>& omega_common = f.omega_radiation.empty() ? f.omega_wave : f.omega_radiation;
  std::vector<SpeedCoefficients> coefficients;
  for (const auto& sp : speeds) {
    try {
      const results::WaveGrid grid = results::make_wave_grid(sp.speed, f.headings, f.omega_wave, env.g);
      strip::StripWaveResults wave = strip::strip_wave_results(geometry, grid, env, options);
      SpeedCoefficients k{sp, wave.radiation, {}, strip::strip_radiation(geometry, sp.speed, omega_common, env, options),
                          std::move(wave.excitation)};
      k.radiation = f.omega_radiation.empty() ? std::move(wave.radiation) : *k.common_radiation;
      coefficients.push_back(std::move(k));
    } catch (...) {
      std::throw_with_nested(Error("strip theory at U = " + std::to_string(sp.speed) + " m/s"));
    }
  }
  SolverStage stage;
  stage.files = write_wave_responses(c, p, coefficients, "strip theory, STF", dir, log);
  stage.notes.push_back(strip_note(c, f.default_sweep));
  timings.insert("strip", seconds_since(t0));
  return stage;
}

}  // namespace

PreparedHull prepare_hull(const Case& c) {
  PreparedHull p{build_hull(c), {}, {}, 0.0, {}};
  mesh::MeshCheckOptions checks;
  checks.max_non_planarity = c.max_non_planarity;
  for (const auto& w : mesh::require_valid_mesh(p.hull.mesh, checks)) p.warnings.push_back(w.message);
  p.hydrostatics = hydrostatics::compute_hydrostatics(p.hull.mesh);
  SEAKEEP_REQUIRE(p.hydrostatics.volume > 0.0, p.hull.mesh.name() << ": the hull displaces no volume ("
                                                                  << p.hydrostatics.volume << " m^3)");
  p.reference_length = p.hull.reference_length.value_or(p.hydrostatics.length());
  const double beam = p.hull.beam.value_or(p.hydrostatics.beam());
  const double mass = c.mass.mass.value_or(c.environment.rho * p.hydrostatics.volume);
  const Eigen::Vector3d cog = c.mass.cog.value_or(p.hydrostatics.centre_of_buoyancy);
  const Eigen::Vector3d radii =
      c.mass.radii_of_gyration.value_or(Eigen::Vector3d(0.35 * beam, 0.25 * p.reference_length, 0.25 * p.reference_length));
  p.mass = hydrostatics::mass_from_radii_of_gyration(mass, cog, radii);
  const double imbalance = mass / (c.environment.rho * p.hydrostatics.volume) - 1.0;
  // Beyond this relative difference between weight and buoyancy the hull is not at equilibrium.
  constexpr double equilibrium_tolerance = 1e-3;
  if (std::abs(imbalance) > equilibrium_tolerance) {
    std::ostringstream os;
    os << "mass.mass " << mass << " kg differs from the displacement rho*volume " << c.environment.rho * p.hydrostatics.volume
       << " kg by " << 100 * imbalance << " %: the hull is not floating freely at this draft";
    p.warnings.push_back(os.str());
  }
  return p;
}

void run_case(const Case& c, const RunOptions& options, std::ostream& root_log) {
  const auto t_start = Clock::now();
  const ProcessGroup one;
  const ProcessGroup& group = options.group != nullptr ? *options.group : one;
  const bool rankine = c.run.method == "rankine" && has_frequencies(c);
  // Only the Rankine sweep is shared out; for any other run the other processes have no work.
  if (!group.is_root() && !rankine) return;
  std::ostream null_log(nullptr);  // the other processes log their work units only
  std::ostream& log = group.is_root() ? root_log : null_log;
  ensure_directory(options.output_dir);
  toml::table timings;

  log << "seakeep: case " << c.path.string() << "\n";
  auto t0 = Clock::now();
  const PreparedHull p = prepare_hull(c);
  timings.insert("mesh_and_hydrostatics", seconds_since(t0));
  const mesh::PanelMesh& m = p.hull.mesh;
  log << "seakeep: hull " << m.name() << ": " << m.n_panels() << " panels stored"
      << (m.has_port_starboard_symmetry() ? " (port half), " + std::to_string(m.n_panels_full()) + " on the whole hull" : "")
      << "\n";
  for (const auto& w : p.warnings) log << "seakeep: warning: " << w << "\n";
  log << "seakeep: volume " << p.hydrostatics.volume << " m^3, waterplane area " << p.hydrostatics.waterplane_area << " m^2\n";

  // Restoring per forward speed; the double-body speed correction joins with the base flow.
  std::vector<RestoringAtSpeed> restoring;
  const hydrostatics::Matrix6 c_hs = hydrostatics::restoring_matrix(p.hydrostatics, p.mass, c.environment);
  const double sqrt_gl = std::sqrt(c.environment.g * p.reference_length);
  if (!c.run.froude.empty())
    for (const double fr : c.run.froude) restoring.push_back({fr, fr * sqrt_gl, c_hs, hydrostatics::Matrix6::Zero()});
  else
    for (const double u : c.run.speed) restoring.push_back({u / sqrt_gl, u, c_hs, hydrostatics::Matrix6::Zero()});
  // A Rankine case the radiation condition cannot treat stops before any heavy work.
  if (rankine) require_rankine_frequencies(c, restoring, p.reference_length);
  std::optional<UnitSpeedBaseFlow> base;
  double top_speed = 0.0;
  for (const auto& r : restoring) top_speed = std::max(top_speed, r.speed);
  if (c.run.linearization == "double-body" && top_speed > 0.0) {
    t0 = Clock::now();
    log << "seakeep: double-body base flow (" << m.n_panels_full() << " panels, m_j by " << c.run.m_terms << ")\n";
    base = unit_speed_double_body(m, c.environment.rho, m_term_method(c.run.m_terms));
    for (auto& r : restoring) r.speed_correction = r.speed * r.speed * base->correction;
    timings.insert("double_body_flow", seconds_since(t0));
  }

  t0 = Clock::now();
  const auto& dir = options.output_dir;
  if (!group.is_root()) {
    (void)run_rankine(c, p, restoring, base ? &*base : nullptr, options, log, root_log, timings);
    return;
  }
  write_text_file(dir / "hydrostatics.csv", hydrostatics_csv(p.hydrostatics, p.mass, c.environment));
  write_text_file(dir / "restoring.csv", restoring_csv(restoring));
  write_vtp(m, dir / "mesh.vtp");
  if (base) write_vtp(m, dir / "baseflow.vtp", base_flow_cell_arrays(m, base->flow, top_speed));
  timings.insert("write_outputs", seconds_since(t0));

  // The solvers after the restoring outputs.
  toml::array outputs{"hydrostatics.csv", "restoring.csv", "mesh.vtp", "run.json"};
  if (base) outputs.push_back("baseflow.vtp");
  std::optional<SolverStage> stage;
  if (c.run.method == "strip") stage = run_strip(c, p, restoring, dir, log, timings);
  if (rankine) stage = run_rankine(c, p, restoring, base ? &*base : nullptr, options, log, root_log, timings);
  if (c.run.method == "time-domain") stage = run_time_domain(c, p, restoring, dir, log, timings);
  if (stage)
    for (const auto& f : stage->files) outputs.push_back(f);

  toml::array notes;
  if (stage)
    for (const auto& line : stage->notes) notes.push_back(line);
  else if (c.run.method == "rankine")
    notes.push_back("run.method = \"rankine\" without frequencies (run.omega, omega_nd or wavelength_ratio): "
                    "this run computes the mesh, hydrostatics and restoring only");
  else
    notes.push_back("this version computes the mesh, hydrostatics and restoring only: run.method = \"" + c.run.method +
                    "\" and its frequencies are validated but not solved yet");
  if (base)
    notes.push_back("double-body base flow: speed_correction in restoring.csv from H = grad W by " + base->method +
                    "; baseflow.vtp at U = " + std::to_string(top_speed) + " m/s");
  for (const auto& line : notes) log << "seakeep: note: " << line.value_or(std::string()) << "\n";
  toml::array warnings;
  for (const auto& w : p.warnings) warnings.push_back(w);
  if (stage)
    for (const auto& w : stage->warnings) warnings.push_back(w);
  timings.insert("total", seconds_since(t_start));

  toml::table report{
      {"seakeep_version", std::string(version)},
      {"conventions", std::string(conventions::summary)},
      {"case_file", c.path.string()},
      {"inputs", c.resolved},
      {"derived", toml::table{{"reference_length", p.reference_length},
                              {"mass", p.mass.mass},
                              {"cog", to_array(p.mass.centre_of_gravity)},
                              {"radii_of_gyration", to_array(Eigen::Vector3d(p.mass.inertia_about_cog.diagonal().cwiseQuotient(
                                                                                Eigen::Vector3d::Constant(p.mass.mass)).cwiseSqrt()))},
                              {"volume", p.hydrostatics.volume}}},
      {"mesh", toml::table{{"name", m.name()},
                           {"panels_stored", static_cast<int64_t>(m.n_panels())},
                           {"panels_whole_hull", static_cast<int64_t>(m.n_panels_full())},
                           {"symmetry", m.has_port_starboard_symmetry() ? "port-starboard" : "none"}}},
      {"threads", options.threads},
      {"processes", static_cast<int64_t>(group.size())},
      {"timings_s", timings},
      {"outputs", outputs},
      {"warnings", warnings},
      {"notes", notes},
  };
  // run.json sections are identifiers: "time-domain" becomes "time_domain".
  std::string section = c.run.method;
  std::replace(section.begin(), section.end(), '-', '_');
  if (stage && !stage->details.empty()) report.insert(section, stage->details);
  if (stage && !stage->sweep.empty()) report.insert("sweep", stage->sweep);
  std::ostringstream json;
  json << toml::json_formatter{report} << "\n";
  write_text_file(dir / "run.json", json.str());
  std::string written;
  for (const auto& f : outputs) written += (written.empty() ? "" : ", ") + f.value_or(std::string());
  log << "seakeep: wrote " << written << " to " << dir.string() << " in " << seconds_since(t_start) << " s\n";
  if (stage && !stage->failures.empty()) {
    for (const auto& f : stage->failures) log << "seakeep: failed: " << f << "\n";
    throw IncompleteRunError(c.path.string() + ": " + std::to_string(stage->failures.size()) +
                             " work unit(s) failed (listed above and in run.json sweep.failed_units); the first: " +
                             stage->failures.front());
  }
}

void write_case_mesh(const Case& c, const std::filesystem::path& output_dir, std::ostream& log) {
  ensure_directory(output_dir);
  const PreparedHull p = prepare_hull(c);
  for (const auto& w : p.warnings) log << "seakeep: warning: " << w << "\n";
  write_vtp(p.hull.mesh, output_dir / "mesh.vtp");
  write_gdf(p.hull.mesh, output_dir / "mesh.gdf", 1.0, c.environment.g);
  log << "seakeep: " << p.hull.mesh.name() << ": " << p.hull.mesh.n_panels() << " panels stored, "
      << p.hull.mesh.n_panels_full() << " on the whole hull; wrote mesh.vtp and mesh.gdf to " << output_dir.string() << "\n";
}

}  // namespace seakeep::io
