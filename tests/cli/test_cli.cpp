// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// End-to-end tests of the seakeep command line. Every broken input must give exit status 1 and
// one line "seakeep: error: ..." that names the file and the fault (the regex of its manifest
// line), never a crash: sanitizer builds make a memory error or undefined behaviour exit with 86
// or 87, which fails the test. The shipped examples must run and write every output.

#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using seakeep::cli_testing::Result;

Result run(const std::string& args) { return seakeep::cli_testing::shell(std::string(SEAKEEP_EXE) + " " + args); }

/// The data rows of a seakeep CSV whose cells are all numbers (comments and the header left out).
std::vector<std::vector<double>> numeric_rows(const fs::path& file) {
  std::vector<std::vector<double>> rows;
  std::ifstream csv(file);
  std::string line;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0]))) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    rows.push_back(v);
  }
  return rows;
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct BadInput {
  std::string file, subcommand, regex;
};

std::vector<BadInput> read_bad_inputs() {
  std::vector<BadInput> out;
  const fs::path dir = fs::path(SEAKEEP_TEST_DATA_DIR) / "bad";
  auto read = [&](const fs::path& manifest, bool has_subcommand) {
    std::ifstream in(manifest);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line.front() == '#') continue;
      std::vector<std::string> cells;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, '\t')) cells.push_back(cell);
      if (has_subcommand && cells.size() == 3) out.push_back({cells[0], cells[1], cells[2]});
      if (!has_subcommand && cells.size() == 2) out.push_back({cells[0], "check-mesh", cells[1]});
    }
  };
  read(dir / "MANIFEST", false);
  read(dir / "CLI_CASES", true);
  return out;
}

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.file; }

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, FailWithOneLineNamingTheFault) {
  const BadInput& b = GetParam();
  const fs::path file = fs::path(SEAKEEP_TEST_DATA_DIR) / "bad" / b.file;
  ASSERT_TRUE(fs::exists(file)) << file;
  std::string args = b.subcommand + " '" + file.string() + "'";
  if (b.subcommand == "run") args += " --output '" + std::string(SEAKEEP_CLI_SCRATCH) + "/bad'";
  const Result r = run(args);
  EXPECT_EQ(r.status, 1) << "expected exit status 1 (an input error), output:\n" << r.output;
  // One line: the error. (check-mesh may list every finding on lines of its own before it.)
  std::string last = r.output;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  last = last.substr(last.find_last_of('\n') == std::string::npos ? 0 : last.find_last_of('\n') + 1);
  EXPECT_EQ(last.rfind("seakeep: error: ", 0), 0u) << r.output;
  EXPECT_TRUE(std::regex_search(last, std::regex(b.regex))) << "message: " << last << "\nexpected: " << b.regex;
}

std::string test_name(const ::testing::TestParamInfo<BadInput>& info) {
  std::string n = info.param.file;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(TestsDataBad, BadInputs, ::testing::ValuesIn(read_bad_inputs()), test_name);

class Examples : public ::testing::TestWithParam<std::string> {};

TEST_P(Examples, RunAndWriteEveryOutput) {
  const fs::path out = fs::path(SEAKEEP_CLI_SCRATCH) / GetParam();
  fs::remove_all(out);
  const Result r = run("run '" + std::string(SEAKEEP_SOURCE_DIR) + "/examples/" + GetParam() + ".toml' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"hydrostatics.csv", "restoring.csv", "mesh.vtp", "run.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_FALSE(fs::exists(out / (std::string(f) + ".partial"))) << f;
  }
  if (GetParam().find("time_domain") != std::string::npos) {
    for (const char* f : {"radiation.csv", "resistance.csv", "forces.csv"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  } else if (GetParam().rfind("wigley3", 0) == 0) {
    for (const char* f : {"radiation.csv", "excitation.csv", "motions.csv", "statistics.csv"}) {
      EXPECT_TRUE(fs::exists(out / f)) << f;
    }
  }
  std::ifstream csv(out / "hydrostatics.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_NE(text.str().find("# conventions: "), std::string::npos);
  EXPECT_NE(text.str().find("\nquantity,value\n"), std::string::npos);
}

/// Every examples/*.toml, so that a new example is tested without being listed here.
std::vector<std::string> shipped_examples() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(SEAKEEP_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Shipped, Examples, ::testing::ValuesIn(shipped_examples()));

TEST(Cli, StripExampleWritesSolverOutputsAndHeaveRaoTendsToOneInLongWaves) {
  const fs::path out = fs::path(SEAKEEP_CLI_SCRATCH) / "wigley3_strip_raos";
  fs::remove_all(out);
  const Result r = run("run '" + std::string(SEAKEEP_SOURCE_DIR) + "/examples/wigley3_strip.toml' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"radiation.csv", "excitation.csv", "motions.csv", "statistics.csv"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  int checked = 0;
  for (const auto& v : numeric_rows(out / "motions.csv")) {
    ASSERT_EQ(v.size(), 11u);
    // lambda/L = 12: heave follows the wave within 2 % (the long-wave limit is 1, issue 5).
    if (std::abs(v[5] - 12.0) < 1e-9 && v[6] == 3.0) {
      EXPECT_NEAR(v[9], 1.0, 0.02) << v[0];
      ++checked;
    }
  }
  const bool header = file_text(out / "motions.csv").find(
                          "\nfroude,speed,heading_deg,omega_wave,omega,wavelength_ratio,i,re,im,abs,phase_deg\n") !=
                      std::string::npos;
  EXPECT_TRUE(header);
  EXPECT_EQ(checked, 2);  // one per Froude number
  const std::string json = file_text(out / "run.json");
  EXPECT_NE(json.find("\"motions.csv\""), std::string::npos);
  EXPECT_EQ(json.find("not solved yet"), std::string::npos);

  // Point motions: at the origin the vertical displacement is the heave itself (same m0); at the
  // bow pitch adds to it in head seas near resonance, and the relative motion is reported.
  std::map<std::string, double> m0;
  std::ifstream stats(out / "statistics.csv");
  std::string line;
  while (std::getline(stats, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("froude", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 12u) << line;
    if (cells[0].rfind("0.3", 0) == 0) m0[cells[6]] = std::stod(cells[7]);
  }
  ASSERT_TRUE(m0.count("heave") && m0.count("point1_vertical_displacement") && m0.count("point2_relative_vertical_motion"));
  EXPECT_NEAR(m0["point1_vertical_displacement"] / m0["heave"], 1.0, 1e-12);
  EXPECT_GT(m0["point2_vertical_displacement"], m0["heave"]);
}

// A coarse Rankine run (tests/data/cases/rankine_small.toml, seconds): every output is written,
// the heave coefficients are physical and heave excitation reaches its long-wave limit.
TEST(Cli, RankineCaseWritesSolverOutputsAndHeaveExcitationTendsToRhoGAwp) {
  const fs::path out = fs::path(SEAKEEP_CLI_SCRATCH) / "rankine_small";
  fs::remove_all(out);
  const Result r = run("run '" + std::string(SEAKEEP_TEST_DATA_DIR) + "/cases/rankine_small.toml' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"radiation.csv", "excitation.csv", "motions.csv", "run.json", "freesurface_Fr0.400_w4.00.vtp",
                        "wave_pattern_Fr0.400_w4.00.csv", "waterline.csv", "hydrodynamics.nc"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  int heave_rows = 0;
  for (const auto& v : numeric_rows(out / "radiation.csv")) {
    ASSERT_EQ(v.size(), 9u);
    if (v[5] == 3.0 && v[6] == 3.0) {
      EXPECT_GT(v[7], 0.0) << "A33 at omega = " << v[2];
      EXPECT_GT(v[8], 0.0) << "B33 at omega = " << v[2];
      ++heave_rows;
    }
  }
  EXPECT_EQ(heave_rows, 3);  // one per wave frequency (distinct encounter frequencies)

  double waterplane_area = 0.0;
  std::istringstream hydrostatics(file_text(out / "hydrostatics.csv"));
  for (std::string line; std::getline(hydrostatics, line);)
    if (line.rfind("waterplane_area,", 0) == 0) waterplane_area = std::stod(line.substr(16));
  ASSERT_GT(waterplane_area, 0.0);
  const double rho_g_awp = 1000.0 * 9.81 * waterplane_area;
  // Long-wave limit X3 -> rho g A_wp (issue 5). At lambda/L = 16 (k0 L = 0.39) the Froude-Krylov
  // force is below the limit by about k0 V / A_wp + (k0 L)^2 <xi^2> / 8 = 1.6 % + 0.4 % (depth
  // decay over the draft, the wave's variation along the waterplane, <xi^2> = 1/5 for a Wigley
  // waterline); diffraction at forward speed and the coarse 20 x 4 hull add a few per cent more.
  // 6 % allows that and still catches a wrong factor (2, rho g or the amplitude).
  constexpr double long_wave_tolerance = 0.06;
  int long_wave_rows = 0;
  for (const auto& v : numeric_rows(out / "excitation.csv"))
    if (std::abs(v[5] - 16.0) < 1e-9 && v[6] == 3.0) {
      EXPECT_NEAR(v[9] / rho_g_awp, 1.0, long_wave_tolerance) << "|X3| = " << v[9] << " N/m";
      ++long_wave_rows;
    }
  EXPECT_EQ(long_wave_rows, 1);

  const std::string json = file_text(out / "run.json");
  for (const char* key : {"\"rankine\"", "\"hull_panels\"", "\"free_surface_panels\"", "\"unknowns_per_parity\"",
                          "\"influence_build\"", "\"assembly\"", "\"factorization\"", "\"solves\"", "\"forces\"",
                          "shifted 1 panel upstream", "pressure form"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(json.find("not solved yet"), std::string::npos);
  const std::string vtp = file_text(out / "freesurface_Fr0.400_w4.00.vtp");
  for (const char* array : {"heave_amplitude", "pitch_phase_deg", "diffraction_180deg_amplitude", "conventions:"})
    EXPECT_NE(vtp.find(array), std::string::npos) << array;
}

// The same case on the compressed path ([solver] linear = "compressed"): the files agree with the
// dense run within issue 9's 1e-4 (each value against the largest of its column, since the cross
// terms carry the absolute error of the large ones), and run.json records the method, the
// memory and the GMRES iterations and residuals.
TEST(Cli, RankineCompressedPathAgreesWithTheDenseRun) {
  const fs::path dense = fs::path(SEAKEEP_CLI_SCRATCH) / "rankine_small_dense";
  const fs::path compressed = fs::path(SEAKEEP_CLI_SCRATCH) / "rankine_compressed_small";
  fs::remove_all(dense);
  fs::remove_all(compressed);
  const std::string cases = std::string(SEAKEEP_TEST_DATA_DIR) + "/cases/";
  const Result d = run("run '" + cases + "rankine_small.toml' --output '" + dense.string() + "'");
  ASSERT_EQ(d.status, 0) << d.output;
  const Result c = run("run '" + cases + "rankine_compressed_small.toml' --output '" + compressed.string() + "'");
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("compressed, "), std::string::npos) << c.output;
  // radiation.csv: added mass (7), damping (8); excitation.csv: re (7), im (8).
  for (const char* file : {"radiation.csv", "excitation.csv"}) {
    const auto a = numeric_rows(dense / file), b = numeric_rows(compressed / file);
    ASSERT_EQ(a.size(), b.size()) << file;
    ASSERT_FALSE(a.empty()) << file;
    for (const std::size_t col : {std::size_t{7}, std::size_t{8}}) {
      double scale = 0.0;
      for (const auto& row : a) scale = std::max(scale, std::abs(row[col]));
      for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(b[i][col], a[i][col], 1e-4 * scale) << file << " row " << i << " column " << col;
    }
  }
  const std::string json = file_text(compressed / "run.json");
  for (const char* key : {"\"linear_solver\"", "\"compressed\"", "\"influence_memory_mb\"", "\"gmres\"",
                          "\"iterations\"", "\"residual\"", "\"gmres_krylov_space\"", "\"near_field_tail\"",
                          "\"block_precision\" : \"single\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(file_text(dense / "run.json").find("\"method\" : \"dense\""), std::string::npos)
      << "the small case must stay on the dense path by default";
}

// A coarse zero-speed Rankine run (tests/data/cases/rankine_zero_speed.toml, seconds): the beach
// is chosen and recorded, heave is physical at every frequency, and the beam-sea sway force is
// there (zero speed, all headings).
TEST(Cli, RankineZeroSpeedCaseTakesTheBeach) {
  const fs::path out = fs::path(SEAKEEP_CLI_SCRATCH) / "rankine_zero_speed";
  fs::remove_all(out);
  const Result r =
      run("run '" + std::string(SEAKEEP_TEST_DATA_DIR) + "/cases/rankine_zero_speed.toml' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"radiation.csv", "excitation.csv", "motions.csv", "run.json", "freesurface_Fr0.000_w3.00.vtp"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  int heave_rows = 0;
  for (const auto& v : numeric_rows(out / "radiation.csv"))
    if (v[5] == 3.0 && v[6] == 3.0) {
      EXPECT_GT(v[7], 0.0) << "A33 at omega = " << v[2];
      EXPECT_GT(v[8], 0.0) << "B33 at omega = " << v[2];
      ++heave_rows;
    }
  EXPECT_EQ(heave_rows, 2);
  int beam_rows = 0;
  for (const auto& v : numeric_rows(out / "excitation.csv"))
    if (std::abs(v[2] - 90.0) < 1e-9 && v[6] == 2.0) {
      EXPECT_GT(v[9], 0.0) << "|X2| in beam seas";
      ++beam_rows;
    }
  EXPECT_EQ(beam_rows, 2);
  const std::string json = file_text(out / "run.json");
  for (const char* key : {"radiation_condition", "\"beach\"", "auto: zero speed", "beach_width_wavelengths", "beach_derivatives"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

// A coarse time-domain run (tests/data/cases/time_domain_small.toml, seconds): A and B of all 36
// pairs at both frequencies, heave's physical, the wave-resistance history and the force
// histories written, and run.json's time_domain section.
TEST(Cli, TimeDomainCaseWritesRadiationResistanceAndForces) {
  const fs::path out = fs::path(SEAKEEP_CLI_SCRATCH) / "time_domain_small";
  fs::remove_all(out);
  const Result r =
      run("run '" + std::string(SEAKEEP_TEST_DATA_DIR) + "/cases/time_domain_small.toml' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"radiation.csv", "resistance.csv", "forces.csv", "run.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_NE(file_text(out / f).find(f == std::string("run.json") ? "\"conventions\"" : "# conventions: "),
              std::string::npos) << f;
  }

  std::map<double, int> rows_per_omega;
  int heave_rows = 0;
  for (const auto& v : numeric_rows(out / "radiation.csv")) {
    ASSERT_EQ(v.size(), 9u);
    ++rows_per_omega[v[2]];
    EXPECT_TRUE(std::isfinite(v[7]) && std::isfinite(v[8])) << "A, B " << v[5] << v[6] << " at omega = " << v[2];
    if (v[5] == 3.0 && v[6] == 3.0) {
      EXPECT_GT(v[7], 0.0) << "A33 at omega = " << v[2];
      EXPECT_GT(v[8], 0.0) << "B33 at omega = " << v[2];
      ++heave_rows;
    }
  }
  ASSERT_EQ(rows_per_omega.size(), 2u);
  for (const auto& [omega, rows] : rows_per_omega) EXPECT_EQ(rows, 36) << "omega = " << omega;
  EXPECT_EQ(heave_rows, 2);

  const std::string resistance = file_text(out / "resistance.csv");
  EXPECT_NE(resistance.find("\nfroude,speed,time,wave_resistance,cw\n"), std::string::npos);
  const auto resistance_rows = numeric_rows(out / "resistance.csv");
  ASSERT_GT(resistance_rows.size(), 10u);
  for (const auto& v : resistance_rows) {
    ASSERT_EQ(v.size(), 5u);
    EXPECT_TRUE(std::isfinite(v[3]) && std::isfinite(v[4])) << "t = " << v[2];
  }
  EXPECT_NE(file_text(out / "forces.csv").find("\nfroude,speed,mode,omega,time,f1,f2,f3,f4,f5,f6\n"), std::string::npos);
  EXPECT_GT(numeric_rows(out / "forces.csv").size(), 12u);  // 6 modes x 2 frequencies, many times each

  const std::string json = file_text(out / "run.json");
  for (const char* key : {"\"time_domain\"", "\"time_step\"", "\"steps\"", "\"build_s\"", "\"factor_s\"",
                          "\"precompute_s\"", "\"stepping_s\"", "\"resistance_fit\"", "\"unknowns_per_parity\"",
                          "method = \\\"rankine\\\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(json.find("not solved yet"), std::string::npos);
}

// A time-domain case the solver cannot run stops before any work, naming the key: the double body
// with the sheet's derivatives, zero speed, an unknown scheme, too few periods.
TEST(Cli, TimeDomainRejectsZeroSpeedAndKeysItCannotRun) {
  const fs::path dir = fs::path(SEAKEEP_CLI_SCRATCH) / "time_domain_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string hull = "[hull]\nkind = \"wigley\"\n[hull.mesh]\npanels_length = 10\npanels_girth = 3\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"[run]\nmethod = \"time-domain\"\nlinearization = \"double-body\"\nfroude = [0.3]\n[time_domain]\n"
       "derivatives = \"panel\"\n",
       "time_domain.derivatives"},
      {"[run]\nmethod = \"time-domain\"\nlinearization = \"neumann-kelvin\"\nfroude = [0.0, 0.3]\n", "run.froude"},
      {"[run]\nmethod = \"time-domain\"\nlinearization = \"neumann-kelvin\"\nspeed = [0.0]\n", "run.speed"},
      {"[run]\nmethod = \"time-domain\"\nfroude = [0.3]\n[time_domain]\nscheme = \"euler\"\n", "time_domain.scheme"},
      {"[run]\nmethod = \"time-domain\"\nfroude = [0.3]\n[time_domain]\nperiods = 5\n", "time_domain.periods"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path file = dir / ("case" + std::to_string(k) + ".toml");
    std::ofstream(file) << hull << cases[k].first;
    const Result r = run("run '" + file.string() + "' --output '" + (dir / "out").string() + "'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("seakeep: error: " + file.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(cases[k].second), std::string::npos) << "expected " << cases[k].second << " in " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "run.json")) << "stopped before any work";
  }
}

// The double-body linearization in the time domain: the forced motions about the double-body flow
// (one frequency, a short resistance run, seconds), recorded as such in run.json and the notes.
TEST(Cli, TimeDomainDoubleBodyCaseWritesItsRadiation) {
  const fs::path dir = fs::path(SEAKEEP_CLI_SCRATCH) / "time_domain_double_body";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "case.toml";
  std::ofstream(file) << "[hull]\nkind = \"wigley\"\nform = \"journee-III\"\n[hull.mesh]\npanels_length = 20\n"
                         "panels_girth = 5\n[free_surface]\npanels_per_length = 8\n[run]\nmethod = \"time-domain\"\n"
                         "linearization = \"double-body\"\nfroude = [0.3]\nomega_nd = [3.0]\n[time_domain]\n"
                         "periods = 8\nresistance_duration = 2.0\n";
  const Result r = run("run '" + file.string() + "' --output '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  int rows = 0;
  for (const auto& v : numeric_rows(dir / "out" / "radiation.csv")) {
    ++rows;
    EXPECT_TRUE(std::isfinite(v[7]) && std::isfinite(v[8]));
    if (v[5] == 3.0 && v[6] == 3.0) {
      EXPECT_GT(v[7], 0.0) << "A33";
      EXPECT_GT(v[8], 0.0) << "B33";
    }
  }
  EXPECT_EQ(rows, 36);
  const std::string json = file_text(dir / "out" / "run.json");
  for (const char* key : {"\"linearization\" : \"double-body\"", "even_double_body_solver", "Neumann-Kelvin steady problem"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

TEST(Cli, HelpListsEveryCaseTable) {
  const Result r = run("run --help");
  EXPECT_EQ(r.status, 0);
  for (const char* t : {"[environment]", "[hull]", "[hull.mesh]", "[mass]", "[free_surface]", "[run]", "[sea_state]", "[time_domain]"})
    EXPECT_NE(r.output.find(t), std::string::npos) << t;
}

TEST(Cli, MissingCaseFileIsAnErrorNamingIt) {
  const Result r = run("run /nonexistent/case.toml --output " + std::string(SEAKEEP_CLI_SCRATCH) + "/none");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/case.toml: cannot open the case file"), std::string::npos) << r.output;
}

TEST(Cli, CheckMeshAcceptsAGoodMeshAndPrintsItsVolume) {
  const std::string box = std::string(SEAKEEP_SOURCE_DIR) + "/tests/data/meshes/box.gdf";
  const Result r = run("check-mesh '" + box + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no errors; volume"), std::string::npos) << r.output;
}


// The free-surface snapshots of the time-domain wave-resistance run (time_domain.snapshot_interval,
// by default resistance_duration / 20): a ParaView collection listing every snapshot .vtp that
// exists with its time, each .vtp the whole grid (2 n_fs cells with eta), the last snapshot as a
// tidy csv, all in run.json; `seakeep plot` draws that csv in plan view where matplotlib is there.
TEST(Cli, TimeDomainCaseWritesFreeSurfaceSnapshotsAndTheirCollection) {
  const fs::path out = fs::path(SEAKEEP_CLI_SCRATCH) / "time_domain_snapshots";
  fs::remove_all(out);
  const Result r =
      run("run '" + std::string(SEAKEEP_TEST_DATA_DIR) + "/cases/time_domain_small.toml' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string json = file_text(out / "run.json");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(json, m, std::regex("\"free_surface_panels\" : ([0-9]+)"))) << json;
  const std::size_t n_fs = std::stoul(m[1]);

  const fs::path pvd = out / "freesurface_td_Fr0.300.pvd";
  ASSERT_TRUE(fs::exists(pvd));
  const std::string collection = file_text(pvd);
  EXPECT_NE(collection.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(collection.find("conventions:"), std::string::npos);
  const std::regex dataset("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"/>");
  std::vector<std::pair<double, std::string>> sets;
  for (auto it = std::sregex_iterator(collection.begin(), collection.end(), dataset); it != std::sregex_iterator(); ++it)
    sets.emplace_back(std::stod((*it)[1]), (*it)[2]);
  // 20 intervals of whole steps in the 22 s run: 20 or 21 snapshots, t = 0 the first.
  ASSERT_GE(sets.size(), 20u);
  ASSERT_LE(sets.size(), 21u);
  EXPECT_EQ(sets.front().first, 0.0);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    EXPECT_TRUE(fs::exists(out / sets[k].second)) << sets[k].second;
    EXPECT_NE(json.find("\"" + sets[k].second + "\""), std::string::npos) << "run.json lists " << sets[k].second;
    if (k > 0) {
      EXPECT_GT(sets[k].first, sets[k - 1].first);
    }
  }
  const std::string last = file_text(out / sets.back().second);
  ASSERT_TRUE(std::regex_search(last, m, std::regex("NumberOfPolys=\"([0-9]+)\"")));
  EXPECT_EQ(std::stoul(m[1]), 2 * n_fs) << "the whole grid: the port half and its mirror image";
  EXPECT_NE(last.find("Name=\"eta_m\""), std::string::npos);
  EXPECT_NE(last.find("conventions:"), std::string::npos);

  const fs::path csv = out / "wave_pattern_td_Fr0.300.csv";
  const std::string table = file_text(csv);
  EXPECT_NE(table.find("# conventions: "), std::string::npos);
  EXPECT_NE(table.find("\nproblem,panel,x,y,time,eta\n"), std::string::npos);
  std::size_t rows = 0;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) rows += line.rfind("resistance,", 0) == 0 ? 1 : 0;
  EXPECT_EQ(rows, 2 * n_fs);
  for (const char* key : {"\"snapshots\"", "\"collection\"", "\"snapshot_interval\"", "wave_pattern_td_Fr0.300.csv"})
    EXPECT_NE(json.find(key), std::string::npos) << key;

  // As the plot script's tests: only where a python3 with matplotlib is installed.
  if (std::system("python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0 &&
      std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no python3 with matplotlib: the plan view is not drawn";
  const Result plot = run("plot '" + out.string() + "'");
  ASSERT_EQ(plot.status, 0) << plot.output;
  const std::string png = file_text(out / "wave_pattern_td_Fr0.300.png");
  EXPECT_EQ(png.rfind("\x89PNG\r\n\x1a\n", 0), 0u) << plot.output;
}

// A negative snapshot interval stops before any work, naming the key.
TEST(Cli, TimeDomainRejectsANegativeSnapshotInterval) {
  const fs::path dir = fs::path(SEAKEEP_CLI_SCRATCH) / "time_domain_bad_snapshot";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "case.toml";
  std::ofstream(file) << "[hull]\nkind = \"wigley\"\n[hull.mesh]\npanels_length = 10\npanels_girth = 3\n"
                         "[run]\nmethod = \"time-domain\"\nfroude = [0.3]\n[time_domain]\nsnapshot_interval = -1.0\n";
  const Result r = run("run '" + file.string() + "' --output '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("time_domain.snapshot_interval must be >= 0"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "run.json"));
}

}  // namespace
