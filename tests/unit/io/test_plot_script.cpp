// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// python/seakeep_plot.py (run by `seakeep plot DIR`) over synthetic radiation / excitation /
// motions / statistics CSV files and a run.json: PNGs and report.html appear, the report shows
// them with the run's inputs. Skipped where no python3 with matplotlib is installed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::filesystem::path script = std::filesystem::path(SEAKEEP_SOURCE_DIR) / "python" / "seakeep_plot.py";

std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("seakeep_plot_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A python3 that imports matplotlib: $SEAKEEP_PYTHON, python3 on PATH, then Debian's.
std::optional<std::string> python_with_matplotlib() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SEAKEEP_PYTHON")) candidates.emplace_back(env);
  candidates.emplace_back("python3");
  candidates.emplace_back("/usr/bin/python3");
  for (const auto& c : candidates) {
    const std::string probe = "'" + c + "' -c 'import matplotlib, numpy' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return c;
  }
  return std::nullopt;
}

struct ScriptRun {
  int status = -1;
  std::string output;
};

ScriptRun run_script(const std::string& python, const std::filesystem::path& dir, const std::string& extra = {}) {
  const std::string command = "'" + python + "' '" + script.string() + "' '" + dir.string() + "' " + extra + " 2>&1";
  ScriptRun r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) r.output += buf;
  r.status = ::pclose(pipe);
  return r;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_png(const std::filesystem::path& p) { return read(p).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

// A small Wigley-like run at two speeds: L = 3 m, ∇ = 0.078 m^3 (the columns of ARCHITECTURE.md).
void write_synthetic_run(const std::filesystem::path& dir) {
  constexpr double g = 9.81, length = 3.0;
  std::ofstream rad(dir / "radiation.csv");
  rad << "# seakeep 0.1.0: radiation\n# conventions: ...\nfroude,speed,omega,omega_nd,tau,i,j,added_mass,damping\n";
  for (double fr : {0.2, 0.3})
    for (double wnd = 2.0; wnd <= 6.0; wnd += 0.5) {
      const double u = fr * std::sqrt(g * length), w = wnd * std::sqrt(g / length);
      for (int i : {3, 5})
        for (int j : {3, 5})
          rad << fr << "," << u << "," << w << "," << wnd << "," << u * w / g << "," << i << "," << j << ","
              << 80.0 * (1 + 0.1 * wnd) * (i == j ? 1 : 0.1) << "," << 40.0 / wnd << "\n";
    }
  const auto wave_file = [&](const std::filesystem::path& p, double level) {
    std::ofstream f(p);
    f << "froude,speed,heading_deg,omega_wave,omega,wavelength_ratio,i,re,im,abs,phase_deg\n";
    for (double ratio = 0.5; ratio <= 2.0; ratio += 0.25) {
      const double w0 = std::sqrt(2 * std::numbers::pi * g / (ratio * length));
      for (int i : {3, 5}) {
        const double re = level * ratio, im = -level / ratio;
        f << 0.3 << "," << 0.3 * std::sqrt(g * length) << ",180," << w0 << "," << 1.2 * w0 << "," << ratio << "," << i
          << "," << re << "," << im << "," << std::hypot(re, im) << "," << std::atan2(im, re) * 180 / std::numbers::pi
          << "\n";
      }
    }
  };
  wave_file(dir / "excitation.csv", 500.0);
  wave_file(dir / "motions.csv", 0.8);
  std::ofstream(dir / "statistics.csv")
      << "froude,speed,heading_deg,spectrum,hs,tp,response,m0,m2,m4,significant_amplitude,mean_period\n"
      << "0.3,1.627,180,jonswap,0.1,1.5,heave,0.0004,0.01,0.3,0.08,1.2566\n";
  std::ofstream(dir / "response_spectra.csv") << "froude,speed,heading_deg,response,omega,spectral_density\n"
                                              << "0.3,1.627,180,heave,3.0,0.001\n0.3,1.627,180,heave,4.0,0.002\n";
  std::ofstream(dir / "run.json") << R"({"case_file": "wigley-test-case.toml", "seakeep_version": "0.1.0",
    "conventions": "SI units",
    "inputs": {"environment": {"rho": 1000.0, "g": 9.81}, "hull": {"kind": "wigley", "length": 3.0}},
    "derived": {"reference_length": 3.0, "volume": 0.078}, "warnings": [], "notes": ["synthetic run"]})";
}

TEST(PlotScript, WritesPngsAndReportWithTheRunInputs) {
  const auto python = python_with_matplotlib();
  if (!python) GTEST_SKIP() << "no python3 with matplotlib (scripts/setup installs python3-matplotlib)";
  const auto dir = scratch_dir();
  write_synthetic_run(dir);
  const ScriptRun r = run_script(*python, dir);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* png : {"added_mass.png", "damping.png", "excitation.png", "motions.png", "response_spectra.png"}) {
    EXPECT_TRUE(is_png(dir / png)) << png << "\n" << r.output;
    EXPECT_NE(r.output.find(png), std::string::npos) << "the script lists what it wrote";
  }
  const std::string report = read(dir / "report.html");
  EXPECT_NE(report.find("<img src='added_mass.png'"), std::string::npos);
  EXPECT_NE(report.find("<img src='motions.png'"), std::string::npos);
  EXPECT_NE(report.find("wigley-test-case.toml"), std::string::npos) << "the case file";
  EXPECT_NE(report.find("environment.rho"), std::string::npos) << "the inputs table";
  EXPECT_NE(report.find("synthetic run"), std::string::npos) << "run.json notes";
  EXPECT_NE(report.find("jonswap"), std::string::npos) << "the statistics table";
}

TEST(PlotScript, CompareOverlaysTheCurvesOfSeveralRunsLabelledByTheirFolders) {
  // `seakeep compare A B` runs the script with --compare: one legend entry per run and speed.
  const auto python = python_with_matplotlib();
  if (!python) GTEST_SKIP() << "no python3 with matplotlib";
  const auto root = scratch_dir();
  const auto a = root / "strip_run", b = root / "rankine_run", out = root / "both";
  std::filesystem::create_directories(a);
  std::filesystem::create_directories(b);
  write_synthetic_run(a);
  write_synthetic_run(b);
  const ScriptRun r = run_script(*python, a, "--compare '" + b.string() + "' --output '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* png : {"added_mass.png", "damping.png", "excitation.png", "motions.png"})
    EXPECT_TRUE(is_png(out / png)) << png << "\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(a / "added_mass.png")) << "--output keeps the run folders clean";
}

TEST(PlotScript, WavePatternGetsOnePlanViewPerProblemAroundTheHull) {
  const auto python = python_with_matplotlib();
  if (!python) GTEST_SKIP() << "no python3 with matplotlib";
  const auto dir = scratch_dir();
  write_synthetic_run(dir);
  // A 3 m hull with a parabolic waterline, centroids on a plan-view grid outside it (both sides).
  std::ofstream(dir / "waterline.csv") << "# waterline\nx,y\n-1.5,0\n-0.75,0.1125\n0,0.15\n0.75,0.1125\n1.5,0\n";
  std::ofstream pattern(dir / "wave_pattern_Fr0.300_w3.50.csv");
  pattern << "# seakeep: wave elevation\nproblem,panel,x,y,re,im\n";
  for (const char* problem : {"heave", "diffraction_180deg"}) {
    int panel = 0;
    for (double x = -3.0; x <= 1.5; x += 0.15)
      for (double y = -3.0; y <= 3.0; y += 0.15) {
        const double half_breadth = std::abs(x) < 1.5 ? 0.15 * (1 - x * x / 2.25) : 0.0;
        if (std::abs(y) <= half_breadth) continue;
        pattern << problem << "," << panel++ << "," << x << "," << y << "," << std::cos(4 * x) * std::exp(-std::abs(y))
                << ",0\n";
      }
  }
  pattern.close();
  const ScriptRun r = run_script(*python, dir);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* png : {"wave_pattern_Fr0.300_w3.50_heave.png", "wave_pattern_Fr0.300_w3.50_diffraction_180deg.png"}) {
    EXPECT_TRUE(is_png(dir / png)) << png << "\n" << r.output;
    EXPECT_NE(read(dir / "report.html").find(std::string("<img src='") + png), std::string::npos) << png;
  }
}

TEST(PlotScript, FolderWithoutResultsStillGetsAReport) {
  const auto python = python_with_matplotlib();
  if (!python) GTEST_SKIP() << "no python3 with matplotlib";
  const auto dir = scratch_dir();
  const ScriptRun r = run_script(*python, dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string report = read(dir / "report.html");
  EXPECT_NE(report.find("nothing to plot"), std::string::npos) << report;
  EXPECT_FALSE(std::filesystem::exists(dir / "added_mass.png"));
}

TEST(PlotScript, MissingFolderIsNamedInTheError) {
  const auto python = python_with_matplotlib();
  if (!python) GTEST_SKIP() << "no python3 with matplotlib";
  const auto dir = scratch_dir() / "not-there";
  const ScriptRun r = run_script(*python, dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find(dir.string() + ": not a folder"), std::string::npos) << r.output;
}

}  // namespace
