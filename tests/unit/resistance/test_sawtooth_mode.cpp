// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The shifted collocation's downstream mode (resistance/sawtooth_mode.hpp): the checkerboard
// threshold F* against its 2-D closed form, and its prediction of when the steady system of a
// uniform grid is singular, on both sides of it.

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/sawtooth_mode.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace seakeep::resistance {
namespace {

constexpr double g = 9.81;

// Wide rows (a / b -> 0) leave the 2-D sawtooth of strips: a phi_xx = (1/2pi) sum (-1)^m
// [1/(1/2 - m) + 1/(1/2 + m)] = 1, from sum (-1)^m / (m + 1/2) = pi, so F* = 1/2 exactly. The
// lattice at a / b = 1/16 is within 0.5 % of it (its rows 16 a apart still see each other).
TEST(SawtoothMode, WideRowsReachTheTwoDimensionalThreshold) {
  EXPECT_NEAR(sawtooth_threshold(1.0 / 16.0), 0.5, 0.0025);
  // Thinner rows need faster streams: F* rises with a / b (0.82 at 1, 2.9 at 2, 50 at 4).
  double previous = sawtooth_threshold(1.0 / 16.0);
  for (const double aspect : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    const double f = sawtooth_threshold(aspect);
    EXPECT_GT(f, previous) << "a / b = " << aspect;
    previous = f;
  }
  EXPECT_GT(sawtooth_threshold(4.0), 40.0);
}

// The threshold predicts the singular steady system of a uniform grid: below it the downstream
// mode makes the reciprocal condition number fall under 1e-13 (its singular value is exponentially
// small in the 54 streamwise panels), above it the system is regular. The margins 0.7 and 1.4
// keep clear of the transition, where the mode's upstream decay is slow (measured on this grid:
// singular at 0.83 F*, regular with smallest singular value 0.02 at 1.19 F*; docs/validation.md).
TEST(SawtoothMode, PredictsTheSingularUniformGrid) {
  const hull::WigleyHull wigley({.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = 1.0, .beam = 0.005,
                                 .draft = 1.0 / 16});
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 20, .panels_girth = 4});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = 30});
  const SawtoothMargin unit = worst_sawtooth_margin(grid, 1.0, g);
  EXPECT_NEAR(unit.streamwise_length, 1.0 / 30.0, 1e-12);  // the uniform streamwise spacing
  EXPECT_NEAR(unit.froude, 30.0 / g, 1e-9);
  EXPECT_GE(unit.threshold, sawtooth_threshold(1.0));      // the band rows are at most h wide
  EXPECT_LT(unit.threshold, sawtooth_threshold(1.5));
  // The margin goes as U^2.
  const double regular_speed = std::sqrt(1.4 / unit.ratio());
  const double singular_speed = std::sqrt(0.7 / unit.ratio());
  EXPECT_NEAR(worst_sawtooth_margin(grid, regular_speed, g).ratio(), 1.4, 1e-9);
  EXPECT_GT(solve_steady_neumann_kelvin(hull, grid, regular_speed).reciprocal_condition, 1e-8);
  try {
    (void)solve_steady_neumann_kelvin(hull, grid, singular_speed);
    ADD_FAILURE() << "solved the steady system at " << 0.7 << " of the sawtooth threshold";
  } catch (const ConvergenceError& e) {
    EXPECT_LT(e.residual(), numerically_singular_rcond);
    const std::string message = e.what();
    EXPECT_NE(message.find("downstream sawtooth mode"), std::string::npos) << message;
    EXPECT_NE(message.find("free-surface panel " + std::to_string(worst_sawtooth_margin(grid, singular_speed, g).panel)),
              std::string::npos)
        << message;
  }
}

TEST(SawtoothMode, RefusesBadInputsNamingTheValue) {
  for (const double aspect : {0.0, 0.05, 7.0, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      (void)sawtooth_threshold(aspect);
      ADD_FAILURE() << "accepted a / b = " << aspect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("got"), std::string::npos) << e.what();
    }
  }
  try {
    (void)sawtooth_threshold(7.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("got 7"), std::string::npos) << e.what();
  }
  const hull::WigleyHull wigley({.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = 1.0, .beam = 0.05,
                                 .draft = 1.0 / 16});
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 10, .panels_girth = 3});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 0.3, .downstream = 0.5, .side = 0.6, .panels_per_length = 10});
  EXPECT_THROW((void)worst_sawtooth_margin(grid, 0.0, g), InputError);
  EXPECT_THROW((void)worst_sawtooth_margin(grid, 1.0, -g), InputError);
}

}  // namespace
}  // namespace seakeep::resistance
