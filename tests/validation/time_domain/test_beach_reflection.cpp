// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The time-domain beach's reflection (issue 7: "a study showing that reflections stay below a
// stated level"; docs/theory/timedomain.md §3). Forced heave of Journée III (L = 3 m, hull 50 x 10
// half panels) at Fr 0.3, omega sqrt(L/g) = 3, Neumann-Kelvin, 10 panels/L, on the study grid
// (0.8 L ahead, 1.6 L behind, 1.4 L aside) against a reference grid of the same panels reaching
// 1.6 L further behind and aside (timedomain/beach_reflection.hpp). The stated level: the
// default beach (0.4 L x sqrt(g/L)) returns at most 5 % of the wave amplitude arriving within
// 0.3 L of it (measured 3.5 % here, 2.5 % at 15 panels/L: bench/results/beach_reflection.txt),
// and it moves a33, b33 by less than 0.5 % (measured 0.1 %). A wider zone reflects less
// (the smooth onset is what keeps reflection low): strictly decreasing from 0.2 to 0.6 L.

#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/timedomain/beach_reflection.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace seakeep::timedomain {
namespace {

struct HeaveRun {
  std::vector<std::complex<double>> eta;
  AddedMassDamping heave;
  Eigen::VectorXd damping;
};

HeaveRun forced_heave(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid, double width, double speed,
                 double omega) {
  const TimeDomainSolver td(hull, grid, influence::YReflection::even, {}, Vec3::Zero(),
                            {.beach = {.width = width, .strength = 1.0}});
  const double period = 2.0 * std::numbers::pi / omega;
  const double amplitude = 0.01;
  const std::vector<Problem> problems{forced_motion(speed, 2, HarmonicMotion{amplitude, omega, 2.0 * period})};
  const History h = td.run(problems, {.time_step = period / 30.0, .duration = 10.0 * period, .snapshot_every = 1});
  std::vector<double> f;
  for (const auto& v : h.force[0]) f.push_back(v(2));
  return {elevation_amplitudes(h, 0, omega, 4),
          radiation_coefficients(harmonic_amplitude(h.time, f, omega, 4), omega, amplitude), td.damping()};
}

TEST(TimeDomainBeach, ReflectsLessThanFivePercentAndLessWhenWider) {
  const Environment env;
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = 50, .panels_girth = 10});
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length), omega = 3.0 * std::sqrt(env.g / length);
  const ReflectionGrids grids = reflection_grids(wl, 10.0, 0.8, 1.6, 1.4, 1.6);
  const freesurface::FreeSurfaceGrid study(wl, grids.study), reference(wl, grids.reference);
  const HeaveRun ref = forced_heave(hull, reference, 1.0, speed, omega);
  std::vector<double> ring;
  for (const double width : {0.2, 0.4, 0.6}) {
    const HeaveRun run = forced_heave(hull, study, width, speed, omega);
    const ReflectionLevels r = reflection_levels(study, run.damping, width * length, run.eta, reference, ref.eta, 0.3 * length);
    std::printf("beach %.1f L: reflection %.2f %% within 0.3 L (%zu panels), %.2f %% over %zu undamped panels; "
                "a33 %+.2f %%, b33 %+.2f %%\n",
                width, 100 * r.ring, r.ring_panels, 100 * r.field, r.field_panels,
                100 * (run.heave.added_mass / ref.heave.added_mass - 1), 100 * (run.heave.damping / ref.heave.damping - 1));
    ring.push_back(r.ring);
    if (width == 0.4) {
      EXPECT_LT(r.ring, 0.05);
      EXPECT_NEAR(run.heave.added_mass / ref.heave.added_mass, 1.0, 0.005);
      EXPECT_NEAR(run.heave.damping / ref.heave.damping, 1.0, 0.005);
    }
  }
  EXPECT_GT(ring[0], ring[1]);
  EXPECT_GT(ring[1], ring[2]);
}

}  // namespace
}  // namespace seakeep::timedomain
