// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The steady Neumann-Kelvin wave resistance of thin Wigley hulls against Michell's thin-ship
// integral (Michell 1898; Wehausen 1973; Tuck 1989; SOURCE.md), the limit the Neumann-Kelvin
// problem reaches as B/L -> 0 (both are O(B^2); their difference is relatively O(B/L)).
// Case: standard Wigley f = (B/2)(1 - xi^2)(1 - zeta^2), L = 1 m, T/L = 1/16, B/L = 0.1, 0.05,
// 0.02, Fr 0.25-0.45; hull 40 x 8 panels on the half hull; grid 0.3 L ahead, 0.5 L behind,
// 0.4 L aside, 60 panels per length (24 panels per transverse wavelength at Fr 0.25, 76 at 0.45);
// N = 2912-3020; C_w of both on the mesh's wetted surface, so the ratio is R_NK / R_Michell.
//
// The issue asks for C_w within 5 % of Michell at B/L = 0.02 over Fr 0.25-0.45. That is NOT met
// on grids that fit this machine; what is measured (bench/results/thin_ship_convergence.txt):
//   C_w,NK / C_w,Michell - 1 at B/L = 0.02     Fr 0.25   0.30    0.35    0.40    0.45
//     60 panels per length (this test)          -2.3 %  -15.0 %  -5.7 %  -17.1 %  -15.0 %
//     100 panels per length (N = 7520)          -0.9 %  -13.0 %  -3.6 %  -15.1 %  -13.2 %
// The deviation still shrinks with the grid (by 1-3 points from 60 to 100 panels per length),
// and it is largest at the humps of the Michell curve (Fr 0.3, 0.4, 0.45) and smallest in the
// hollows (0.25, 0.35): the discrete bow waves reach the stern weakened, so the bow-stern
// interference is too weak. At Fr 0.45, 13 % of Michell's R comes from lambda > 2 (diverging
// waves shorter than 0.15 L across the track), which a uniform grid of 0.01-0.017 L resolves
// with 6-10 panels per wavelength only. Part of the gap is not the grid's: three beams (B/L
// 0.005, 0.01, 0.02) on one grid separate the Neumann-Kelvin problem's own O(B/L) departure from
// Michell, and at B/L = 0.02 it is 5.0-5.8 % (Fr 0.3), 5.3-6.0 % (0.4) and 6.0-6.9 % (0.45)
// below Michell, the same from 100 to 200 panels per length and on a hull of 160 x 32
// (bench/resistance/thickness_split.py, docs/validation.md): no converged Neumann-Kelvin value
// with the linear force comes within 5 % at the humps. With the exact-Bernoulli force (below)
// that departure is 3.1-4.7 % at Fr 0.3 and 0.4, and still 5.6-6.4 % at Fr 0.45.
// Asserted, with tolerances at what is measured: (1) at B/L = 0.02 every Fr lies within 18 % of
// Michell (17.1 % measured) and below it (the missing short waves); (2) the RMS deviation over
// the five Froude numbers falls as B/L falls, 21.8 -> 17.0 -> 12.5 % (the thin-ship limit).
// Runtime: 15 solves of N ~ 3000, 60-100 s on the shared 2-core machine.
//
// The second test checks the thin-ship ordering of the exact-Bernoulli parts of the pressure
// force (near_field_resistance.hpp): the quadratic and waterline parts are O(B/L) relative to the
// linear part, so their ratios to it double when the beam doubles. 9 solves of N = 1544, ~10 s.

#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"
#include "seakeep/resistance/michell_integral.hpp"
#include "seakeep/resistance/near_field_resistance.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace seakeep::resistance {
namespace {

// The standard Wigley of the header (L = 1 m), its 40 x 8 half-hull mesh and the free-surface
// grid 0.3 L ahead, 0.5 L behind, 0.4 L aside at `ppl` panels per length.
struct ThinWigley {
  ThinWigley(double b_over_l, double ppl)
      : wigley({.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = 1.0, .beam = b_over_l,
                .draft = 1.0 / 16.0}),
        hull(mesh::mesh_half_breadth_hull(wigley, {.panels_length = 40, .panels_girth = 8})),
        grid(freesurface::waterline_of(hull),
             {.upstream = 0.3, .downstream = 0.5, .side = 0.4, .panels_per_length = ppl}) {}
  hull::WigleyHull wigley;
  mesh::PanelMesh hull;
  freesurface::FreeSurfaceGrid grid;
};

TEST(ThinShipMichell, NeumannKelvinApproachesMichellAsTheBeamFalls) {
  const Environment env;
  const double length = 1.0;
  const std::array<double, 3> beams{0.1, 0.05, 0.02};
  const std::array<double, 5> froudes{0.25, 0.30, 0.35, 0.40, 0.45};
  std::array<double, 3> rms{};
  for (std::size_t b = 0; b < beams.size(); ++b) {
    const ThinWigley c(beams[b], 60);
    const auto& [wigley, hull, grid] = c;
    double sum = 0.0;
    for (const double fr : froudes) {
      const double speed = fr * std::sqrt(env.g * length);
      const double r_michell = MichellIntegral(wigley, speed, env.g).resistance(env.rho).resistance;
      const SteadySolution s = solve_steady_neumann_kelvin(hull, grid, speed, env);
      const double deviation = s.wave_resistance / r_michell - 1.0;
      std::printf("B/L %.2f Fr %.2f: Cw NK %.4e, Michell %.4e, NK/Michell - 1 = %+.4f (N = %zu, %.1f s)\n", beams[b],
                  fr, s.wave_resistance_coefficient,
                  resistance_coefficient(r_michell, env.rho, speed, s.wetted_surface), deviation, s.n_unknowns,
                  s.timings.assembly + s.timings.factorization);
      sum += deviation * deviation;
      if (beams[b] == 0.02) {
        EXPECT_LT(deviation, 0.0) << "Fr " << fr;
        EXPECT_LT(std::abs(deviation), 0.18) << "Fr " << fr;
      }
    }
    rms[b] = std::sqrt(sum / static_cast<double>(froudes.size()));
  }
  std::printf("RMS deviation over Fr: B/L 0.1 %.4f, 0.05 %.4f, 0.02 %.4f\n", rms[0], rms[1], rms[2]);
  EXPECT_LT(rms[1], rms[0]);
  EXPECT_LT(rms[2], rms[1]);
}

TEST(ThinShipMichell, ExactBernoulliPartsAreFirstOrderInTheBeam) {
  // B/L 0.005, 0.01, 0.02 at Fr 0.25, 0.3, 0.35 (at 0.4 and 0.45 the quadratic part is below
  // 0.3 % of the linear one and its ratio is noise); 40 x 8 hull, 40 panels per length. Measured
  // ratios between successive beams 1.73-2.04; the tolerance 1.6-2.4 leaves the O((B/L)^2)
  // remainder (14 % at most here) and the grid's share of it room, and excludes both an O(1)
  // part (ratio 1) and an O((B/L)^2) one (ratio 4).
  const Environment env;
  const double length = 1.0;
  const std::array<double, 3> beams{0.005, 0.01, 0.02};
  for (const double fr : {0.25, 0.30, 0.35}) {
    const double speed = fr * std::sqrt(env.g * length);
    std::array<double, 3> quadratic{}, waterline{};
    for (std::size_t b = 0; b < beams.size(); ++b) {
      const ThinWigley c(beams[b], 40);
      const SteadySolution s = solve_steady_neumann_kelvin(c.hull, c.grid, speed, env);
      const NearFieldResistance& r = s.resistance_parts;
      EXPECT_NEAR(r.linear, s.wave_resistance, 1e-9 * s.wave_resistance);
      quadratic[b] = r.quadratic / r.linear;
      waterline[b] = r.waterline / r.linear;
      std::printf("Fr %.2f B/L %.3f: quadratic / linear %+.4f, waterline / linear %+.4f\n", fr, beams[b], quadratic[b],
                  waterline[b]);
    }
    for (std::size_t b = 1; b < beams.size(); ++b) {
      EXPECT_GT(quadratic[b] / quadratic[b - 1], 1.6) << "Fr " << fr << " B/L " << beams[b];
      EXPECT_LT(quadratic[b] / quadratic[b - 1], 2.4) << "Fr " << fr << " B/L " << beams[b];
      EXPECT_GT(waterline[b] / waterline[b - 1], 1.6) << "Fr " << fr << " B/L " << beams[b];
      EXPECT_LT(waterline[b] / waterline[b - 1], 2.4) << "Fr " << fr << " B/L " << beams[b];
    }
    // The bow wave's crest at the stem: the wetted strip adds drag; the quadratic part reduces it.
    EXPECT_GT(waterline[2], 0.0) << "Fr " << fr;
    EXPECT_LT(quadratic[2], 0.0) << "Fr " << fr;
  }
}

}  // namespace
}  // namespace seakeep::resistance
