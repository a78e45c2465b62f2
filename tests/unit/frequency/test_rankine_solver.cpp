// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/frequency/rankine_solver.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/sawtooth_mode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace seakeep::frequency {
namespace {

constexpr double g = 9.81;

struct HullCase {
  mesh::PanelMesh hull;
  double length;
};

HullCase small_wigley() {
  mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                                      {.panels_length = 10, .panels_girth = 3, .cluster_ends = false});
  const auto wl = freesurface::waterline_of(hull);
  return {std::move(hull), wl.x.back() - wl.x.front()};
}

freesurface::FreeSurfaceGrid coarse_grid(const mesh::PanelMesh& hull) {
  return freesurface::FreeSurfaceGrid(freesurface::waterline_of(hull), {.upstream = 0.3,
                                                                         .downstream = 0.5,
                                                                         .side = 0.4,
                                                                         .panels_per_length = 10,
                                                                         .waterline_rows = 1});
}

// A coarse smoke case (10 x 3 hull panels, 10 panels per length): the Wigley's forward-speed
// coefficients are not converged here (validation of issue 4 still to come), so only what must
// hold on any mesh is checked.
TEST(RankineSolver, ForwardSpeedRadiationIsFiniteAndDamped) {
  const HullCase s = small_wigley();
  const RankineSolver solver(s.hull, coarse_grid(s.hull), 0.3 * std::sqrt(g * s.length), Environment{});
  const double omega = 3.5 * std::sqrt(g / s.length);  // tau = 1.05
  const auto c = solver.radiation(omega);
  EXPECT_TRUE(c.added_mass.allFinite() && c.damping.allFinite());
  EXPECT_GT(c.damping(2, 2), 0.0) << "heave radiates energy";
  EXPECT_GT(c.added_mass(2, 2), 0.0);
}

TEST(RankineSolver, SymmetricAndAntisymmetricModesDoNotCouple) {
  const HullCase s = small_wigley();
  const RankineSolver solver(s.hull, coarse_grid(s.hull), 0.3 * std::sqrt(g * s.length), Environment{});
  const auto c = solver.radiation(3.5 * std::sqrt(g / s.length));
  for (int k : {0, 2, 4})
    for (int j : {1, 3, 5}) {
      EXPECT_EQ(c.added_mass(k, j), 0.0);
      EXPECT_EQ(c.damping(j, k), 0.0);
    }
}

TEST(RankineSolver, StopsWhereTheShiftedConditionDoesNotHold) {
  const HullCase s = small_wigley();
  const double speed = 0.3 * std::sqrt(g * s.length);
  const RankineSolver solver(s.hull, coarse_grid(s.hull), speed, Environment{});
  EXPECT_THROW((void)solver.radiation(0.2 * g / speed), InputError);  // tau = 0.2
  EXPECT_THROW((void)solver.limit(SurfaceCondition::rigid_lid), InputError);
  mesh::PanelMesh full = s.hull.expanded();
  EXPECT_THROW(RankineSolver(full, coarse_grid(s.hull), speed), InputError);
}

freesurface::FreeSurfaceGrid beach_grid(const mesh::PanelMesh& hull) {
  return freesurface::FreeSurfaceGrid(freesurface::waterline_of(hull), {.upstream = 1.2,
                                                                         .downstream = 1.2,
                                                                         .side = 1.4,
                                                                         .panels_per_length = 10,
                                                                         .waterline_rows = 1,
                                                                         .collocation_shift = 0.0,
                                                                         .growth = 1.15,
                                                                         .max_spacing = 0.2});
}

constexpr RadiationCondition beach{RadiationConditionKind::beach, 1.0, 1.0};

TEST(RankineSolver, BeachSolvesZeroSpeedAndLowTau) {
  // At zero speed (and at tau < 1/4, where the shifted condition stops) the beach gives finite
  // coefficients with positive damping; at U = 0 the hull-symmetric problem has A = A^T and
  // B = B^T exactly in the continuum (§7), here to the discretization (surge-pitch 10 % on this
  // coarse mesh: a smoke test; tests/validation/zero_speed checks the identities on fine meshes).
  const HullCase s = small_wigley();
  const double omega = 3.0 * std::sqrt(g / s.length);  // lambda = 0.7 L
  const RankineSolver still(s.hull, beach_grid(s.hull), 0.0, Environment{}, Vec3::Zero(), ForceForm::pressure, beach);
  const auto c = still.radiation(omega);
  ASSERT_TRUE(c.added_mass.allFinite() && c.damping.allFinite());
  for (int k : {0, 1, 2, 3, 5}) EXPECT_GT(c.damping(k, k), 0.0) << "mode " << k + 1 << " radiates";
  EXPECT_GT(c.added_mass(2, 2), 0.0);
  EXPECT_NEAR(c.added_mass(0, 4), c.added_mass(4, 0), 0.1 * std::abs(c.added_mass(4, 0)));
  const double speed = 0.05 * std::sqrt(g * s.length);  // Fr 0.05: tau = 3 * 0.05 = 0.15
  const RankineSolver slow(s.hull, beach_grid(s.hull), speed, Environment{}, Vec3::Zero(), ForceForm::pressure, beach);
  EXPECT_LT(omega * speed / g, 0.25);
  const auto d = slow.radiation(omega);
  ASSERT_TRUE(d.added_mass.allFinite() && d.damping.allFinite());
  EXPECT_GT(d.damping(2, 2), 0.0);
}

TEST(RankineSolver, BeachDifferencesOnlyWhereTheyApply) {
  // SurfaceDerivative::differences replaces the sheet's x-derivatives of the beach rows at forward
  // speed (difference_blocks.hpp; tests/validation/time_domain checks it against the time domain).
  // At zero speed the rows have no x-derivative: both forms are the same system. The shifted
  // collocation and the compressed path refuse it.
  const HullCase s = small_wigley();
  const double omega = 3.0 * std::sqrt(g / s.length);
  RadiationCondition differences = beach;
  differences.derivative = SurfaceDerivative::differences;
  const auto sheet_still =
      RankineSolver(s.hull, beach_grid(s.hull), 0.0, Environment{}, Vec3::Zero(), ForceForm::pressure, beach).radiation(omega);
  const auto differences_still =
      RankineSolver(s.hull, beach_grid(s.hull), 0.0, Environment{}, Vec3::Zero(), ForceForm::pressure, differences)
          .radiation(omega);
  EXPECT_EQ(sheet_still.added_mass, differences_still.added_mass);
  EXPECT_EQ(sheet_still.damping, differences_still.damping);

  const double speed = 0.05 * std::sqrt(g * s.length);  // tau = 0.15
  const auto slow = RankineSolver(s.hull, beach_grid(s.hull), speed, Environment{}, Vec3::Zero(), ForceForm::pressure,
                                  differences)
                        .radiation(omega);
  ASSERT_TRUE(slow.added_mass.allFinite() && slow.damping.allFinite());
  EXPECT_GT(slow.damping(2, 2), 0.0);
  EXPECT_THROW(RankineSolver(s.hull, coarse_grid(s.hull), 0.3 * std::sqrt(g * s.length), Environment{}, Vec3::Zero(),
                             ForceForm::pressure, RadiationCondition{.derivative = SurfaceDerivative::differences}),
               InputError);
  EXPECT_THROW(RankineSolver(s.hull, beach_grid(s.hull), speed, Environment{}, Vec3::Zero(), ForceForm::pressure,
                             differences, HullCollocation::centroid, {.kind = LinearSolverKind::compressed}),
               InputError);
}

TEST(RankineSolver, FieldAtTheHullSatisfiesTheBodyCondition) {
  // d phi_j / dn = i omega n_j at the hull centroids (the hull rows, §5.2, at U = 0 where m_j = 0),
  // and the scattered wave cancels the incident normal velocity there: d phi7/dn = -d phi0/dn.
  const HullCase s = small_wigley();
  const double omega = 3.0 * std::sqrt(g / s.length);
  const RankineSolver still(s.hull, beach_grid(s.hull), 0.0, Environment{}, Vec3::Zero(), ForceForm::pressure, beach);
  std::vector<Vec3> points;
  for (const auto& panel : s.hull.panels()) points.push_back(panel.centroid());
  const IncidentWave wave = incident_wave_at_encounter(omega, 0.0, 0.75 * std::numbers::pi, g);
  const FieldSamples f = still.field_at(omega, points, std::span(&wave, 1));
  const double k0 = wave.wave_number;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const Vec3& n = s.hull.panel(i).normal();
    const Vec3 moment = points[i].cross(n);
    const std::array<double, 6> nj{n.x(), n.y(), n.z(), moment.x(), moment.y(), moment.z()};
    for (Eigen::Index j = 0; j < 6; ++j) {
      const std::complex<double> dn = f.grad[0](r, j) * n.x() + f.grad[1](r, j) * n.y() + f.grad[2](r, j) * n.z();
      EXPECT_NEAR(std::abs(dn - std::complex<double>(0.0, omega * nj[static_cast<std::size_t>(j)])), 0.0, 1e-9 * omega)
          << "panel " << i << " mode " << j + 1;
    }
    // phi0 = (i g / omega) e^{k z} e^{-i k (x cos b + y sin b)} (unit amplitude, §1)
    const Vec3& x = points[i];
    const std::complex<double> phi0 = std::complex<double>(0.0, g / omega) * std::exp(k0 * x.z()) *
                                      std::exp(std::complex<double>(0.0, -k0 * (x.x() * std::cos(wave.heading) + x.y() * std::sin(wave.heading))));
    const std::complex<double> dphi0 = phi0 * (std::complex<double>(0.0, -k0 * std::cos(wave.heading)) * n.x() +
                                               std::complex<double>(0.0, -k0 * std::sin(wave.heading)) * n.y() + k0 * n.z());
    const std::complex<double> dn7 = f.grad[0](r, 6) * n.x() + f.grad[1](r, 6) * n.y() + f.grad[2](r, 6) * n.z();
    EXPECT_NEAR(std::abs(dn7 + dphi0), 0.0, 1e-9 * std::abs(phi0) * k0) << "panel " << i;
  }
}

TEST(RankineSolver, BeachNeedsAnUnshiftedGridWideEnoughForTheZone) {
  const HullCase s = small_wigley();
  EXPECT_THROW(RankineSolver(s.hull, coarse_grid(s.hull), 0.0, Environment{}, Vec3::Zero(), ForceForm::pressure, beach),
               InputError);
  const RankineSolver shifted(s.hull, coarse_grid(s.hull), 0.0, Environment{});
  EXPECT_THROW((void)shifted.radiation(3.0 * std::sqrt(g / s.length)), InputError);  // U = 0 needs the beach
  const RankineSolver still(s.hull, beach_grid(s.hull), 0.0, Environment{}, Vec3::Zero(), ForceForm::pressure, beach);
  // omega sqrt(L/g) = 1: lambda = 6.3 L, a beach of 6.3 L does not fit a grid 1.2 L wide.
  EXPECT_THROW((void)still.radiation(1.0 * std::sqrt(g / s.length)), InputError);
}

TEST(RankineSolver, InfiniteFrequencyAddedMassIsSymmetricAtSpeed) {
  // §7: A(omega -> inf) is symmetric at any U (the m_j part falls off as 1/omega^2); with the
  // fore-aft symmetric Wigley about O = midship, A35 = A53 = 0 there. Discretely both hold only
  // to the collocation error (the matrix is not symmetric, and the grid is longer downstream
  // than upstream); measured 5e-5 of max |A| here.
  const HullCase s = small_wigley();
  const double speed = 0.3 * std::sqrt(g * s.length);
  freesurface::GridOptions opt{.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = 10,
                               .waterline_rows = 1, .collocation_shift = 0.0};
  const RankineSolver solver(s.hull, freesurface::FreeSurfaceGrid(freesurface::waterline_of(s.hull), opt), speed);
  const auto c = solver.limit(SurfaceCondition::infinite_frequency);
  const double scale = c.added_mass.cwiseAbs().maxCoeff();
  const double tol = 1e-3 * scale;
  EXPECT_NEAR((c.added_mass - c.added_mass.transpose()).norm(), 0.0, tol);
  EXPECT_NEAR(c.added_mass(2, 4), 0.0, tol);
  for (int k = 0; k < 6; ++k) EXPECT_GT(c.added_mass(k, k), 0.0) << "mode " << k;
  EXPECT_GT(c.damping.norm(), 0.0) << "B(inf) = -rho int (phi[m] - U phi_x[n]) n is non-zero at speed";
}

TEST(RankineSolver, TableHoldsOneEntryPerFrequencyAndNamesTheFailingOne) {
  const HullCase s = small_wigley();
  const double speed = 0.3 * std::sqrt(g * s.length);
  const RankineSolver solver(s.hull, coarse_grid(s.hull), speed);
  const double w0 = 3.5 * std::sqrt(g / s.length);
  const std::vector<double> omegas{w0, 1.2 * w0};
  const results::RadiationTable t = solver.radiation_table(omegas);
  ASSERT_EQ(t.n_frequencies(), 2u);
  EXPECT_EQ(t.speed, speed);
  EXPECT_EQ(t.added_mass[0], solver.radiation(w0).added_mass) << "the same solve";
  const std::vector<double> low{0.1 * g / speed, w0};  // tau = 0.1 first
  try {
    (void)solver.radiation_table(low);
    ADD_FAILURE() << "tau = 0.1 must stop the sweep";
  } catch (const Error& e) {
    EXPECT_NE(describe_nested(e).find("tau"), std::string::npos) << describe_nested(e);
  }
}

TEST(RankineSolver, TuckFormMakesTheInfiniteFrequencyDampingAntisymmetric) {
  // ForceForm::tuck: B(inf)_kj = -rho int (n_k phi[m_j] - m_k phi[n_j]) dS. With m5 = U n3 and
  // m3 = 0 this gives B35 = -B53 = U A33 on any mesh.
  const HullCase s = small_wigley();
  const double speed = 0.3 * std::sqrt(g * s.length);
  freesurface::GridOptions opt{.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = 10,
                               .waterline_rows = 1, .collocation_shift = 0.0};
  const RankineSolver solver(s.hull, freesurface::FreeSurfaceGrid(freesurface::waterline_of(s.hull), opt), speed,
                                   Environment{}, Vec3::Zero(), ForceForm::tuck);
  const auto c = solver.limit(SurfaceCondition::infinite_frequency);
  const double ua33 = speed * c.added_mass(2, 2);
  const double identity_tol = 1e-12 * std::abs(ua33);  // the same sums in another order
  EXPECT_NEAR(c.damping(2, 4), ua33, identity_tol);
  EXPECT_NEAR(c.damping(4, 2), -ua33, identity_tol);
}

TEST(RankineSolver, LimitsRefuseAShiftedGrid) {
  const HullCase s = small_wigley();
  const RankineSolver solver(s.hull, coarse_grid(s.hull), 1.0);
  EXPECT_THROW((void)solver.limit(SurfaceCondition::infinite_frequency), InputError);
}

TEST(RankineSolver, WaveElevationHasTheParityOfEachProblem) {
  // Heave, surge, pitch and a head-sea wave are even in y; sway, roll, yaw odd (mirror rows
  // n..2n-1 of Elevations are the stored panels' images).
  const HullCase s = small_wigley();
  const double speed = 0.3 * std::sqrt(g * s.length);
  const auto grid = coarse_grid(s.hull);
  const RankineSolver solver(s.hull, grid, speed);
  const double omega = 3.5 * std::sqrt(g / s.length);
  const IncidentWave head = incident_wave_at_encounter(omega, speed, std::numbers::pi, g);
  const auto r = solver.solve(omega, std::span(&head, 1), true);
  ASSERT_TRUE(r.elevation.has_value());
  const auto n = static_cast<Eigen::Index>(grid.n_panels());
  const auto& e = *r.elevation;
  ASSERT_EQ(e.radiation.rows(), 2 * n);
  ASSERT_EQ(e.diffraction.cols(), 1);
  for (int j = 0; j < 6; ++j) {
    const double parity = j % 2 == 0 ? 1.0 : -1.0;
    EXPECT_GT(e.radiation.col(j).head(n).norm(), 0.0) << "mode " << j;
    EXPECT_LT((e.radiation.col(j).tail(n) - parity * e.radiation.col(j).head(n)).norm(),
              1e-12 * e.radiation.col(j).norm())
        << "mode " << j;
  }
  // A head sea has no odd part at all: its round-off is not solved for (it cost the iterative path
  // a full right-hand side), so the mirror rows are equal and the lateral forces vanish exactly.
  EXPECT_EQ((e.diffraction.col(0).tail(n) - e.diffraction.col(0).head(n)).norm(), 0.0);
  for (int j : {1, 3, 5}) EXPECT_EQ(std::abs(r.excitation[0](j)), 0.0) << "mode " << j;
  EXPECT_GT(std::abs(r.excitation[0](2)), 0.0);
  // More right-hand sides change only the rounding of the blocked LAPACK solve.
  EXPECT_LT((r.radiation.added_mass - solver.radiation(omega).added_mass).norm(), 1e-10 * r.radiation.added_mass.norm())
      << "waves do not change the radiation solve";
}

TEST(RankineSolver, WavesMustMeetTheShipAtTheSolvedFrequency) {
  const HullCase s = small_wigley();
  const double speed = 0.3 * std::sqrt(g * s.length);
  const RankineSolver solver(s.hull, coarse_grid(s.hull), speed);
  const double omega = 3.5 * std::sqrt(g / s.length);
  const IncidentWave wrong{std::numbers::pi, omega * omega / g, 1};  // meets the ship faster than omega
  EXPECT_THROW((void)solver.solve(omega, std::span(&wrong, 1)), InputError);
}

TEST(RankineSolver, DoubleBodySamplesScaleWithSpeed) {
  // W, H, m_j and Phi_zz are linear in U, d(W^2) quadratic: the flow is solved once.
  const HullCase s = small_wigley();
  const auto grid = coarse_grid(s.hull);
  const baseflow::DoubleBodyFlow flow(s.hull, 1.0);
  const auto one = double_body_samples(flow, grid, 1.0, baseflow::MTermMethod::surface_fit);
  const auto two = double_body_samples(flow, grid, 2.0, baseflow::MTermMethod::surface_fit);
  ASSERT_EQ(one.surface.size(), RankineSolver::surface_points(grid).size());
  ASSERT_EQ(one.hull_m.size(), s.hull.n_panels());
  for (std::size_t i = 0; i < one.hull_m.size(); ++i) {
    EXPECT_LT((two.hull_m[i] - 2.0 * one.hull_m[i]).norm(), 1e-12 * (1.0 + one.hull_m[i].norm()));
    EXPECT_LT((two.hull_velocity[i] - 2.0 * one.hull_velocity[i]).norm(), 1e-12);
  }
  for (std::size_t i = 0; i < one.surface.size(); ++i) {
    EXPECT_NEAR(two.surface[i].u, 2.0 * one.surface[i].u, 1e-12);
    EXPECT_NEAR(two.surface[i].dx_w2, 4.0 * one.surface[i].dx_w2, 1e-12 * (1.0 + std::abs(one.surface[i].dx_w2)));
  }
  EXPECT_NEAR(one.surface.back().u, -1.0, 0.05) << "far ahead of the bow the stream is nearly uniform";
}

TEST(RankineSolver, RefusesSamplesOfAnotherGrid) {
  const HullCase s = small_wigley();
  const auto grid = coarse_grid(s.hull);
  auto samples = neumann_kelvin_samples(s.hull, grid, 1.0);
  samples.surface.pop_back();
  EXPECT_THROW(RankineSolver(s.hull, grid, samples), InputError);
}

// A singular system at forward speed names the downstream sawtooth mode when the grid admits it
// (resistance/sawtooth_mode.hpp): here the steady rows (omega = 0) of a uniform grid at 0.7 of the
// threshold, which resistance/test_sawtooth_mode.cpp shows singular in the steady solver too.
TEST(RankineSolver, SingularSystemAtSpeedNamesTheSawtoothMode) {
  const hull::WigleyHull wigley({.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = 1.0, .beam = 0.005,
                                 .draft = 1.0 / 16});
  const mesh::PanelMesh hull = mesh::mesh_half_breadth_hull(wigley, {.panels_length = 20, .panels_girth = 4});
  const freesurface::FreeSurfaceGrid grid(freesurface::waterline_of(hull),
                                          {.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = 30});
  const Environment env;
  const double speed = std::sqrt(0.7 / resistance::worst_sawtooth_margin(grid, 1.0, env.g).ratio());
  const RankineSolver solver(hull, grid, speed, env, Eigen::Vector3d::Zero(), ForceForm::pressure, {},
                             HullCollocation::centroid, {.kind = LinearSolverKind::dense_lu});
  try {
    (void)solver.steady_forces();
    ADD_FAILURE() << "solved the steady rows at 0.7 of the sawtooth threshold";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("numerically singular"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("likely cause: the grid admits the shifted collocation's downstream sawtooth mode"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace seakeep::frequency
