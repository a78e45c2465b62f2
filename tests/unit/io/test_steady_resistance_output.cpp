// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// steady_resistance.csv of run.method = "rankine": the writer's columns, and a whole run whose
// row is the library's steady Neumann-Kelvin solution on the same hull and grid (the parity, the
// factor 2 of the halves and the coefficient's area are the run's plumbing, so they must agree to
// round-off), with Michell's integral of the same Wigley form beside it.

#include "seakeep/io/steady_resistance_table.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/io/case_file.hpp"
#include "seakeep/io/hull_from_case.hpp"
#include "seakeep/io/rankine_units.hpp"
#include "seakeep/io/run_case.hpp"
#include "seakeep/resistance/michell_integral.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seakeep::io {
namespace {

namespace fs = std::filesystem;

// The cells of the data rows (comments and the header left out), as text.
std::vector<std::vector<std::string>> data_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  bool header_seen = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      EXPECT_EQ(line, "froude,speed,wave_resistance,cw,wave_resistance_exact_bernoulli,cw_exact_bernoulli,"
                      "sinkage_force,trim_moment,michell_resistance,cw_michell");
      header_seen = true;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(SteadyResistanceCsv, CoefficientsUseTheWholeHullAndMichellCellsStayEmptyWithoutAForm) {
  SteadyResistanceRow with{0.3, 2.0, {}, 5.0};
  with.forces.wave_resistance = 4.0;
  with.forces.resistance_parts = {4.0, -0.5, 1.5};
  with.forces.sinkage_force = -30.0;
  with.forces.trim_moment = 2.0;
  SteadyResistanceRow without{0.4, 3.0, {}, std::nullopt};
  without.forces.wave_resistance = 9.0;
  const std::string csv = steady_resistance_csv({with, without}, 1000.0, 0.5);
  EXPECT_NE(csv.find("# conventions:"), std::string::npos);
  EXPECT_NE(csv.find("S = 0.5 m^2"), std::string::npos);
  const auto rows = data_rows(csv);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 10u);
  const double q = 0.5 * 1000.0 * 4.0 * 0.5;  // rho U^2 S / 2 at U = 2
  EXPECT_DOUBLE_EQ(std::stod(rows[0][2]), 4.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][3]), 4.0 / q);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][4]), 5.0);  // linear + quadratic + waterline
  EXPECT_DOUBLE_EQ(std::stod(rows[0][5]), 5.0 / q);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][6]), -30.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][7]), 2.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][8]), 5.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][9]), 5.0 / q);
  ASSERT_EQ(rows[1].size(), 10u);
  EXPECT_TRUE(rows[1][8].empty() && rows[1][9].empty());
  EXPECT_THROW((void)steady_resistance_csv({with}, 0.0, 0.5), InputError);
  without.speed = 0.0;
  EXPECT_THROW((void)steady_resistance_csv({without}, 1000.0, 0.5), InputError);
}

// A steady unit's checkpoint gives back its forces bit for bit (files assembled after --resume
// are the bytes of one run), and a refusal's reason.
TEST(SteadyResistanceCsv, SteadyUnitPayloadRoundTripsBitForBit) {
  RankineUnitResult r;
  frequency::SteadyForces& f = r.steady.emplace();
  f.wave_resistance = 1.0 / 3.0;
  f.resistance_parts = {1.0 / 3.0, -1e-17, 2.0 / 7.0};
  f.sinkage_force = -std::sqrt(2.0);
  f.trim_moment = 1e300;
  f.report.iterations = 41;
  f.report.residual = 3e-9;
  const RankineUnitResult back = from_payload(to_payload(r));
  ASSERT_TRUE(back.steady.has_value());
  EXPECT_EQ(back.steady->wave_resistance, f.wave_resistance);
  EXPECT_EQ(back.steady->resistance_parts.quadratic, f.resistance_parts.quadratic);
  EXPECT_EQ(back.steady->resistance_parts.waterline, f.resistance_parts.waterline);
  EXPECT_EQ(back.steady->sinkage_force, f.sinkage_force);
  EXPECT_EQ(back.steady->trim_moment, f.trim_moment);
  EXPECT_EQ(back.steady->report.iterations, 41);
  EXPECT_TRUE(back.steady_failure.empty());
  RankineUnitResult refused;
  refused.steady_failure = "the grid admits the mode, panel 25";
  const RankineUnitResult refused_back = from_payload(to_payload(refused));
  EXPECT_FALSE(refused_back.steady.has_value());
  EXPECT_EQ(refused_back.steady_failure, refused.steady_failure);
}

// Journee III (hull 20 x 4) at Fr 0.4 on 10 free-surface panels per length (U^2 / (g a) = 1.6,
// clear of the sawtooth threshold), Neumann-Kelvin, one wave and one radiation frequency.
constexpr const char* case_text = R"(
[hull]
kind = "wigley"
form = "journee-III"

[hull.mesh]
panels_length = 20
panels_girth = 4

[free_surface]
panels_per_length = 10

[run]
method = "rankine"
linearization = "neumann-kelvin"
froude = [0.4]
omega_nd = [4.0]
wavelength_ratio = [1.0]
)";

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SteadyResistanceRun, RowIsTheSteadySolverOnTheSameGridWithMichellBeside) {
  const char* tmp = std::getenv("TMPDIR");
  const fs::path dir = fs::path(tmp != nullptr ? tmp : fs::temp_directory_path().string()) / "steady_resistance_run";
  fs::remove_all(dir);
  const Case c = parse_case(case_text, "steady.toml", dir);
  std::ostringstream log;
  run_case(c, {.output_dir = dir}, log);
  const auto rows = data_rows(read_text(dir / "steady_resistance.csv"));
  ASSERT_EQ(rows.size(), 1u) << log.str();
  ASSERT_EQ(rows[0].size(), 10u);

  const HullModel hull = build_hull(c);
  const auto waterline = freesurface::waterline_of(hull.mesh);
  const freesurface::FreeSurfaceGrid grid(waterline, {.panels_per_length = 10.0});
  const double length = 3.0;  // Journee III
  const double speed = 0.4 * std::sqrt(c.environment.g * length);
  const auto reference = resistance::solve_steady_neumann_kelvin(hull.mesh, grid, speed, c.environment);
  // Both are one LU of the same system (complex in the run, real here): round-off of a system
  // with reciprocal condition above 1e-8.
  constexpr double round_off = 1e-8;
  EXPECT_NEAR(std::stod(rows[0][1]), speed, 1e-12 * speed);
  EXPECT_NEAR(std::stod(rows[0][2]) / reference.wave_resistance, 1.0, round_off);
  // cw on hydrostatics.csv's wetted area (the triangulated panels, as resistance.csv of the time
  // domain), not the flat panels' sum of the library's coefficient (0.08 % apart on this mesh).
  const double area = hydrostatics::compute_hydrostatics(hull.mesh).wetted_area;
  const double q = 0.5 * c.environment.rho * speed * speed * area;
  EXPECT_NEAR(std::stod(rows[0][3]) * q / reference.wave_resistance, 1.0, round_off);
  EXPECT_NEAR(std::stod(rows[0][4]) / reference.resistance_parts.complete(), 1.0, round_off);
  EXPECT_NEAR(std::stod(rows[0][6]) / reference.sinkage_force, 1.0, round_off);
  EXPECT_NEAR(std::stod(rows[0][7]) / reference.trim_moment, 1.0, round_off);
  EXPECT_GT(reference.wave_resistance, 0.0);

  const hull::WigleyHull wigley(*hull::wigley_form("journee-III"));
  const double michell = resistance::MichellIntegral(wigley, speed, c.environment.g).resistance(c.environment.rho).resistance;
  EXPECT_NEAR(std::stod(rows[0][8]) / michell, 1.0, 1e-12);

  const std::string json = read_text(dir / "run.json");
  EXPECT_NE(json.find("steady_resistance"), std::string::npos);
  EXPECT_NE(log.str().find("steady wave resistance R_w"), std::string::npos) << log.str();
}

// The double-body linearization gets the Neumann-Kelvin steady problem from a solver of its
// own; a grid below the sawtooth threshold (Fr 0.28 at 10 panels per length: U^2 / (g a) = 0.78
// against F* = 1.1 for the waterline rows, while the two frequencies solve) gets no row and a
// warning naming the mode, and the coefficient files are still written.
TEST(SteadyResistanceRun, GridBelowTheSawtoothThresholdIsReportedNotSolved) {
  const char* tmp = std::getenv("TMPDIR");
  const fs::path dir = fs::path(tmp != nullptr ? tmp : fs::temp_directory_path().string()) / "steady_resistance_refused";
  fs::remove_all(dir);
  std::string text = case_text;
  text.replace(text.find("neumann-kelvin"), 14, "double-body");
  text.replace(text.find("froude = [0.4]"), 14, "froude = [0.28, 0.4]");
  const Case c = parse_case(text, "steady_db.toml", dir);
  std::ostringstream log;
  run_case(c, {.output_dir = dir}, log);
  const auto rows = data_rows(read_text(dir / "steady_resistance.csv"));
  ASSERT_EQ(rows.size(), 1u) << log.str();
  EXPECT_EQ(rows[0][0], "0.4");
  EXPECT_GT(std::stod(rows[0][2]), 0.0);
  EXPECT_NE(log.str().find("Fr 0.28: the steady wave resistance was not solved"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("sawtooth mode"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("with a solver of its own"), std::string::npos) << log.str();
  EXPECT_TRUE(fs::exists(dir / "radiation.csv"));
  EXPECT_NE(read_text(dir / "run.json").find("\"failure\""), std::string::npos);
}

}  // namespace
}  // namespace seakeep::io
