// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The wave-pattern files of the Rankine run: file stem, VTK arrays (amplitude and phase of the
// complex elevation on the whole grid) and the tidy CSV that `seakeep plot` draws.

#include "seakeep/io/wave_pattern.hpp"

#include "seakeep/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <string>

namespace seakeep::io {
namespace {

freesurface::FreeSurfaceGrid small_grid() {
  const freesurface::Waterline waterline{{-1.0, 0.0, 1.0}, {0.0, 0.1, 0.0}};
  freesurface::GridOptions options;
  options.panels_per_length = 4.0;
  options.waterline_rows = 1;
  return freesurface::FreeSurfaceGrid(waterline, options);
}

WavePattern uniform_pattern(const freesurface::FreeSurfaceGrid& grid) {
  WavePattern p{0.3, 1.6, 6.3, 3.5, {"heave", "diffraction_180deg"}, {}};
  p.elevation = Eigen::MatrixXcd::Constant(static_cast<Eigen::Index>(2 * grid.n_panels()), 2, {1.0, 1.0});
  return p;
}

TEST(WavePattern, StemNamesFroudeAndFrequencyToFixedDecimals) {
  EXPECT_EQ(wave_pattern_stem(0.3, 3.5), "Fr0.300_w3.50");
  EXPECT_EQ(wave_pattern_stem(0.25, 10.0), "Fr0.250_w10.00");
}

TEST(WavePattern, CellArraysHoldAmplitudeAndPhaseOfEveryPanelOfTheWholeGrid) {
  const auto grid = small_grid();
  const auto arrays = wave_pattern_cell_arrays(uniform_pattern(grid));
  ASSERT_EQ(arrays.size(), 4u);
  EXPECT_EQ(arrays[0].name, "heave_amplitude");
  EXPECT_EQ(arrays[3].name, "diffraction_180deg_phase_deg");
  ASSERT_EQ(arrays[0].values.size(), 2 * grid.n_panels());
  const double round_off = 8 * std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(arrays[0].values.front(), std::sqrt(2.0), round_off);
  EXPECT_NEAR(arrays[1].values.back(), 45.0, 45.0 * round_off);
}

TEST(WavePattern, CsvHasOneRowPerPanelAndProblemAndMirrorPanelsOnTheStarboardSide) {
  const auto grid = small_grid();
  const std::string csv = wave_pattern_csv(grid, uniform_pattern(grid));
  EXPECT_NE(csv.find("# conventions: "), std::string::npos);
  std::istringstream in(csv);
  std::size_t rows = 0, starboard = 0;
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "problem,panel,x,y,re,im") header = true;
    if (line.rfind("heave,", 0) != 0 && line.rfind("diffraction_180deg,", 0) != 0) continue;
    ++rows;
    std::istringstream cells(line);
    std::string problem, panel, x, y;
    std::getline(cells, problem, ',');
    std::getline(cells, panel, ',');
    std::getline(cells, x, ',');
    std::getline(cells, y, ',');
    if (std::stod(y) < 0.0) ++starboard;
  }
  EXPECT_TRUE(header);
  EXPECT_EQ(rows, 2 * 2 * grid.n_panels());
  EXPECT_EQ(starboard, 2 * grid.n_panels());
}

TEST(WavePattern, ElevationsOfTheWrongSizeAreRefusedWithTheCounts) {
  const auto grid = small_grid();
  WavePattern p = uniform_pattern(grid);
  p.elevation.conservativeResize(grid.n_panels(), 2);  // the port half only
  try {
    (void)wave_pattern_vtp(grid, p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(2 * grid.n_panels()) + " panels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seakeep::io
