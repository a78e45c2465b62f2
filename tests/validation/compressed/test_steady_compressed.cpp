// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// frequency::RankineSolver::steady_forces, the steady Neumann-Kelvin problem through the
/// frequency domain's rows at omega = 0 on its dense or compressed path (the way to grids the
/// dense steady solver cannot hold), against resistance::solve_steady_neumann_kelvin, the steady
/// solver written on its own (its rows checked in tests/unit/resistance): standard Wigley B/L =
/// 0.1, Fr 0.3, hull 20 x 4, grid 0.3 L ahead, 0.5 L behind, 0.4 L aside at 20 panels per length.
/// Dense: the same system, so round-off (1e-9). Compressed: issue 9's 1e-4 (compression 1e-6,
/// GMRES 1e-8). Forces, and the exact-Bernoulli parts of R (resistance/near_field_resistance.hpp).

#include "seakeep/core/error.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seakeep::frequency {
namespace {

TEST(SteadyCompressed, TheFrequencySolverAtZeroFrequencyGivesTheSteadySolversForces) {
  const Environment env;
  const hull::WigleyHull wigley(
      {.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = 1.0, .beam = 0.1, .draft = 1.0 / 16});
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 20, .panels_girth = 4});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = 20});
  const double speed = 0.3 * std::sqrt(env.g * 1.0);
  const resistance::SteadySolution reference = resistance::solve_steady_neumann_kelvin(hull, grid, speed, env);
  for (const auto kind : {LinearSolverKind::dense_lu, LinearSolverKind::compressed}) {
    const RankineSolver solver(hull, grid, speed, env, Vec3::Zero(), ForceForm::pressure, {}, HullCollocation::centroid,
                               {.kind = kind});
    const SteadyForces f = solver.steady_forces();
    const double tolerance = kind == LinearSolverKind::dense_lu ? 1e-9 : 1e-4;
    const char* path = kind == LinearSolverKind::dense_lu ? "dense" : "compressed";
    EXPECT_NEAR(f.wave_resistance / reference.wave_resistance, 1.0, tolerance) << path;
    EXPECT_NEAR(f.sinkage_force / reference.sinkage_force, 1.0, tolerance) << path;
    EXPECT_NEAR(f.trim_moment / reference.trim_moment, 1.0, tolerance) << path;
    // The exact-Bernoulli parts, from grad phi on the hull (phi_y, phi_z too), to the same
    // tolerance relative to R_w.
    const double r = reference.wave_resistance;
    EXPECT_NEAR(f.resistance_parts.linear, reference.resistance_parts.linear, tolerance * r) << path;
    EXPECT_NEAR(f.resistance_parts.quadratic, reference.resistance_parts.quadratic, tolerance * r) << path;
    EXPECT_NEAR(f.resistance_parts.waterline, reference.resistance_parts.waterline, tolerance * r) << path;
    EXPECT_GT(std::abs(reference.resistance_parts.quadratic), 1e-3 * r);  // both parts are there to compare
    EXPECT_GT(std::abs(reference.resistance_parts.waterline), 1e-3 * r);
  }
  const RankineSolver still(hull, grid, 0.0, env);
  EXPECT_THROW((void)still.steady_forces(), InputError);
}

}  // namespace
}  // namespace seakeep::frequency
