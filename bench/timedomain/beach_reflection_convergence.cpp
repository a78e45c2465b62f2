// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// How much the time-domain beach reflects (issue 7): forced heave of Journee III (L = 3 m, hull
// 50 x 10 half panels) at Fr 0.3, Neumann-Kelvin, RK4, on the study grid (extents 0.8 L ahead,
// 1.6 L behind, 1.4 L aside) with each beach, against a reference grid of the same spacing that
// reaches `extra` L further behind and aside (wide beach, 1 L x 1): over the study grid's
// undamped panels the two share the waves the hull radiates, and what the study grid's beach
// sends back is the difference. Its first harmonic over the last 4 periods, at each undamped
// centroid, gives
//   - ring: rms |eta_study - eta_ref| / rms |eta_ref| over the undamped panels within `ring` L of
//     the beach (the reflected wave against the wave arriving there: a reflection coefficient);
//   - field: the same over all undamped panels (what reaches the hull's neighbourhood);
//   - a33, b33: the change of the heave coefficients against the reference run.
// The reference grid's own beach reflects too, from `extra` L further away.
// Run: build/release/bench/beach_reflection_convergence [ppl] [omega'] [width,...] [strength,...]
//      [extra] [periods] [steps/period] [ring]

#include "../frequency/arguments.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/timedomain/beach_reflection.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

namespace {

using namespace seakeep;

struct RunResult {
  std::vector<std::complex<double>> eta;  // first harmonic at each free-surface centroid [m]
  double a33 = 0.0, b33 = 0.0;            // nondimensional
  double seconds = 0.0;
};

RunResult forced_heave(const timedomain::TimeDomainSolver& td, double speed, double omega, int periods,
                       double steps_per_period, double rv, double tn) {
  const double period = 2.0 * std::numbers::pi / omega;
  const double amplitude = 0.01;
  const std::vector<timedomain::Problem> problems{
      timedomain::forced_motion(speed, 2, timedomain::HarmonicMotion{amplitude, omega, 2.0 * period})};
  const auto h = td.run(problems, {.time_step = period / steps_per_period, .duration = periods * period,
                                   .snapshot_every = 1});
  std::vector<double> f;
  for (const auto& v : h.force[0]) f.push_back(v(2));
  const auto ab = timedomain::radiation_coefficients(timedomain::harmonic_amplitude(h.time, f, omega, 4), omega, amplitude);
  return {timedomain::elevation_amplitudes(h, 0, omega, 4), ab.added_mass / rv, ab.damping / rv * tn, h.seconds_stepping};
}

}  // namespace

int main(int argc, char** argv) {
  const double ppl = argc > 1 ? std::stod(argv[1]) : 15.0;
  const double omega_nd = argc > 2 ? std::stod(argv[2]) : 3.0;
  const std::vector<double> widths = parse_list(argc > 3 ? argv[3] : "0.2,0.4,0.6");
  const std::vector<double> strengths = parse_list(argc > 4 ? argv[4] : "0.5,1,2");
  const double extra = argc > 5 ? std::stod(argv[5]) : 1.6;
  const int periods = argc > 6 ? std::stoi(argv[6]) : 14;
  const double steps_per_period = argc > 7 ? std::stod(argv[7]) : 40.0;
  const double ring = argc > 8 ? std::stod(argv[8]) : 0.3;

  const Environment env;
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                            {.panels_length = 50, .panels_girth = 10});
  const auto hs = hydrostatics::compute_hydrostatics(hull);
  const auto wl = freesurface::waterline_of(hull);
  const double length = wl.x.back() - wl.x.front();
  const double speed = 0.3 * std::sqrt(env.g * length);
  const double rv = env.rho * hs.volume, tn = std::sqrt(length / env.g);
  const double omega = omega_nd / tn;

  const auto grids = timedomain::reflection_grids(wl, ppl, 0.8, 1.6, 1.4, extra);
  const freesurface::FreeSurfaceGrid study(wl, grids.study), reference(wl, grids.reference);

  const timedomain::TimeDomainSolver ref_td(hull, reference, influence::YReflection::even, env, Eigen::Vector3d::Zero(),
                                            {.beach = {.width = 1.0, .strength = 1.0}});
  const RunResult ref = forced_heave(ref_td, speed, omega, periods, steps_per_period, rv, tn);
  std::printf("Journee III, Fr 0.3, forced heave at omega' %.3f (tau %.2f), %g panels/L, %d periods x %g steps; "
              "reference grid +%.2f L behind and aside, beach 1 L x 1: N = %zu, a33 %.4f b33 %.4f (%.0f s)\n",
              omega_nd, omega * speed / env.g, ppl, periods, steps_per_period, extra, ref_td.n_unknowns(), ref.a33,
              ref.b33, ref.seconds);

  std::printf("study grid %zu panels (%.3f L ahead, %.3f L behind, %.3f L aside), reference %zu panels\n",
              study.n_panels(), grids.study.upstream, grids.study.downstream, grids.study.side, reference.n_panels());
  std::printf("width [L]  strength  N      ring panels  ring reflection  field panels  field difference  a33 diff  b33 diff  seconds\n");
  for (const double width : widths)
    for (const double strength : strengths) {
      const timedomain::TimeDomainSolver td(hull, study, influence::YReflection::even, env, Eigen::Vector3d::Zero(),
                                            {.beach = {.width = width, .strength = strength}});
      const RunResult run = forced_heave(td, speed, omega, periods, steps_per_period, rv, tn);
      const auto levels = timedomain::reflection_levels(study, td.damping(), width * length, run.eta, reference,
                                                        ref.eta, ring * length);
      std::printf("%8.2f  %8.2f  %5zu  %11zu  %14.2f%%  %12zu  %15.2f%%  %+7.2f%%  %+7.2f%%  %7.0f\n", width, strength,
                  td.n_unknowns(), levels.ring_panels, 100.0 * levels.ring, levels.field_panels,
                  100.0 * levels.field, 100.0 * (run.a33 / ref.a33 - 1.0),
                  100.0 * (run.b33 / ref.b33 - 1.0), run.seconds);
      std::fflush(stdout);
    }
}
