// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The floating-hemisphere multipole solution (Havelock 1955, Hulme 1982): the wave source against
// its two representations and finite differences, the free-surface condition of every basis
// function, the energy identity, the frequency limits, convergence in N, and Hulme's Table 2
// (tests/unit/analytic/SOURCE.md).

#include "seakeep/analytic/floating_hemisphere.hpp"

#include "seakeep/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace seakeep::analytic;
using cd = std::complex<double>;

// Fourth-order central difference of f at x with step h (error h^4 f^(5)/30).
template <class F>
auto central_difference(const F& f, double x, double h) {
  return (8.0 * (f(x + h) - f(x - h)) - (f(x + 2 * h) - f(x - 2 * h))) / (12.0 * h);
}

TEST(HemisphereWaveSource, RealAndImaginaryAxisPrincipalValuesAgree) {
  // Two independent quadratures of PV int e^{kz} J_m(kR)/(k-K) dk where both converge
  // (|z| = R or close): each is accurate to ~1e-13, so 1e-11 leaves room for the cancellations.
  const double tol = 1e-11;
  for (double K : {0.05, 0.3, 1.0, 3.0, 10.0}) {
    for (auto [R, z] : {std::pair{0.6, -0.6}, std::pair{0.5, -0.8}, std::pair{0.9, -0.5}}) {
      for (int m : {0, 1}) {
        const double real = detail::pv_integral(m, R, z, K, detail::PvPath::real_axis);
        const double imag = detail::pv_integral(m, R, z, K, detail::PvPath::imaginary_axis);
        EXPECT_NEAR(real, imag, tol * std::max(1.0, std::abs(real)))
            << "K=" << K << " R=" << R << " z=" << z << " m=" << m;
      }
    }
  }
}

TEST(HemisphereWaveSource, DerivativesMatchFiniteDifferences) {
  // h = 1e-3: truncation h^4 ~ 1e-12 times fifth derivatives O(10-100), round-off 1e-16/h.
  const double h = 1e-3, tol = 1e-8;
  const double K = 1.3;
  for (auto [R, z] : {std::pair{0.3, -0.95}, std::pair{0.8, -0.6}, std::pair{0.99, -0.14}}) {
    const auto f = detail::wave_source(R, z, K);
    const cd G_R = central_difference([&](double x) { return detail::wave_source(x, z, K).G; }, R, h);
    const cd G_z = central_difference([&](double x) { return detail::wave_source(R, x, K).G; }, z, h);
    const cd G_RR = central_difference([&](double x) { return detail::wave_source(x, z, K).G_R; }, R, h);
    const cd G_Rz = central_difference([&](double x) { return detail::wave_source(R, x, K).G_R; }, z, h);
    EXPECT_LT(std::abs(f.G_R - G_R), tol * std::abs(f.G_R)) << "R=" << R << " z=" << z;
    EXPECT_LT(std::abs(f.G_z - G_z), tol * std::abs(f.G_z)) << "R=" << R << " z=" << z;
    EXPECT_LT(std::abs(f.G_RR - G_RR), tol * std::abs(f.G_RR)) << "R=" << R << " z=" << z;
    EXPECT_LT(std::abs(f.G_Rz - G_Rz), tol * std::abs(f.G_Rz)) << "R=" << R << " z=" << z;
  }
}

TEST(HemisphereWaveSource, RadiatesOutgoingWavesForThePositiveTimeFactor) {
  // Far field -2 pi i K e^{Kz} H0^(2)(KR) (e^{+i omega t}: outgoing is e^{-iKR}); the non-wave
  // part decays like 1/R^3, so at KR = 60 the relative difference is below 1e-4.
  const double K = 1.0, R = 60.0, z = -0.2;
  const cd G = detail::wave_source(R, z, K).G;
  const cd H2{std::cyl_bessel_j(0.0, K * R), -std::cyl_neumann(0.0, K * R)};
  const cd expected = cd{0.0, -2.0 * std::numbers::pi * K} * std::exp(K * z) * H2;
  EXPECT_LT(std::abs(G - expected), 1e-4 * std::abs(expected));
}

// phi_z - K phi on z = 0 by central differences across z = 0 (each basis function is harmonic
// and analytic there); relative to |K phi| + |phi_z|. h^4 ~ 6e-14 times the fifth derivative
// relative to the value, O(n^5 / R^5) for a multipole of order n: tolerance 1e-9.
template <class Phi>
double free_surface_residual(const Phi& phi, double R, double K) {
  const double h = 5e-4;
  const auto value = phi(R, 0.0);
  const auto phi_z = central_difference([&](double z) { return phi(R, z); }, 0.0, h);
  return std::abs(phi_z - K * value) / (std::abs(phi_z) + std::abs(K * value));
}

TEST(HemisphereFreeSurfaceCondition, HoldsForTheWaveSourceAndDipole) {
  const double tol = 1e-9;
  for (double K : {0.2, 1.0, 3.0}) {
    for (double R : {0.5, 1.0, 2.0, 4.0}) {
      EXPECT_LT(free_surface_residual([&](double x, double z) { return detail::wave_source(x, z, K).G; }, R, K), tol)
          << "G, K=" << K << " R=" << R;
      EXPECT_LT(free_surface_residual([&](double x, double z) { return detail::wave_source(x, z, K).G_R; }, R, K),
                tol)
          << "dG/dx, K=" << K << " R=" << R;
    }
  }
}

TEST(HemisphereFreeSurfaceCondition, HoldsForTheHeaveAndSurgeMultipoles) {
  const double tol = 1e-9;
  const auto polar = [](double R, double z, auto&& f) {
    const double r = std::hypot(R, z);
    return f(r, -z / r);
  };
  for (double K : {0.2, 1.0, 3.0}) {
    for (double R : {1.0, 1.5, 2.5}) {  // r >= a: the fluid side of the body
      for (int n = 1; n <= 5; ++n) {
        const auto heave = [&](double x, double z) {
          return polar(x, z, [&](double r, double mu) { return detail::heave_multipole(n, r, mu, K); });
        };
        EXPECT_LT(free_surface_residual(heave, R, K), tol) << "heave n=" << n << " K=" << K << " R=" << R;
        const int order = 2 * n + 1;
        const auto surge = [&](double x, double z) {
          return polar(x, z, [&](double r, double mu) { return detail::surge_multipole(order, r, mu, K); });
        };
        EXPECT_LT(free_surface_residual(surge, R, K), tol) << "surge n=" << order << " K=" << K << " R=" << R;
      }
    }
  }
}

TEST(FloatingHemisphere, DampingEqualsTheRadiatedEnergyFlux) {
  // Exact identity (Green's theorem between the body and a far cylinder); it holds to the
  // truncation error of the body condition, < 1e-7 at N = 64 (measured 6e-8).
  const double tol = 1e-6;
  for (double Ka : {0.3, 1.0, 2.5}) {
    const auto heave = hemisphere_heave(Ka);
    const auto surge = hemisphere_surge(Ka);
    EXPECT_GT(heave.damping, 0.0);
    EXPECT_GT(surge.damping, 0.0);
    EXPECT_NEAR(heave.damping, 1.5 * std::norm(heave.far_field_amplitude) / (Ka * Ka), tol) << "Ka=" << Ka;
    EXPECT_NEAR(surge.damping, 0.75 * std::norm(surge.far_field_amplitude) / (Ka * Ka), tol) << "Ka=" << Ka;
  }
}

TEST(FloatingHemisphere, DefaultTruncationIsConvergedTo1e6) {
  // The error falls like N^-3; N = 128 is 8x closer than the default N = 64.
  const double tol = 1e-6;
  const double Ka = 1.0;
  const MultipoleOptions fine{.n_multipoles = 128};
  const auto h64 = hemisphere_heave(Ka), h128 = hemisphere_heave(Ka, fine);
  const auto s64 = hemisphere_surge(Ka), s128 = hemisphere_surge(Ka, fine);
  EXPECT_NEAR(h64.added_mass, h128.added_mass, tol);
  EXPECT_NEAR(h64.damping, h128.damping, tol);
  EXPECT_NEAR(s64.added_mass, s128.added_mass, tol);
  EXPECT_NEAR(s64.damping, s128.damping, tol);
}

TEST(HemisphereFrequencyLimits, ExactLimitsAreReproducedByTheirOwnBases) {
  // K -> inf heave: phi = mu/(2 r^2) (half of a sphere translating in unbounded fluid) is in the
  // basis, a33 = 1/2 to round-off. K -> 0 surge: the same for phi = -sin(theta)/(2 r^2), a11 = 1/2.
  const double tol = 1e-12;
  EXPECT_NEAR(hemisphere_heave_limit(FrequencyLimit::infinite).added_mass, 0.5, tol);
  EXPECT_NEAR(hemisphere_surge_limit(FrequencyLimit::zero).added_mass, 0.5, tol);
  EXPECT_LT(hemisphere_heave_limit(FrequencyLimit::infinite).boundary_residual, tol);
  EXPECT_LT(hemisphere_surge_limit(FrequencyLimit::zero).boundary_residual, tol);
}

TEST(HemisphereFrequencyLimits, FiniteFrequencyValuesApproachTheLimits) {
  // N = 32 is within 1e-5 of N = 64 at these Ka, far inside the margins below.
  const MultipoleOptions o{.n_multipoles = 32};
  const double heave0 = hemisphere_heave_limit(FrequencyLimit::zero).added_mass;
  const double surge_inf = hemisphere_surge_limit(FrequencyLimit::infinite).added_mass;
  // Heave, Ka -> 0: a33 - a33(0) = O(Ka log Ka), measured 5.8e-4 at Ka = 1e-4; b33 = O(Ka).
  const auto h4 = hemisphere_heave(1e-4, o), h2 = hemisphere_heave(1e-2, o);
  EXPECT_LT(std::abs(h4.added_mass - heave0), 1e-3);
  EXPECT_LT(std::abs(h4.added_mass - heave0), std::abs(h2.added_mass - heave0) / 10.0);
  EXPECT_LT(h4.damping, 1e-3);
  // Heave, Ka -> inf: a33 -> 1/2 like 1/Ka (measured 0.5 - a33 = 1.9e-3 at Ka = 100); b33 -> 0.
  const auto h100 = hemisphere_heave(100.0, o), h10 = hemisphere_heave(10.0, o);
  EXPECT_LT(std::abs(h100.added_mass - 0.5), 2.5e-3);
  EXPECT_LT(std::abs(h100.added_mass - 0.5), std::abs(h10.added_mass - 0.5) / 5.0);
  EXPECT_LT(h100.damping, 1e-6);
  // Surge, Ka -> 0: a11 -> 1/2 like Ka (1.9e-5 at Ka = 1e-4), b11 = O(Ka^3).
  const auto s4 = hemisphere_surge(1e-4, o);
  EXPECT_LT(std::abs(s4.added_mass - 0.5), 5e-5);
  EXPECT_LT(s4.damping, 1e-10);
  // Surge, Ka -> inf: a11 -> a11(inf) like 1/Ka (measured 6e-3 at Ka = 100).
  const auto s100 = hemisphere_surge(100.0, o), s10 = hemisphere_surge(10.0, o);
  EXPECT_LT(std::abs(s100.added_mass - surge_inf), 1e-2);
  EXPECT_LT(std::abs(s100.added_mass - surge_inf), std::abs(s10.added_mass - surge_inf) / 5.0);
}

TEST(HemisphereFrequencyLimits, RigidLidHeaveAndHighFrequencySurgeAddedMass) {
  // The two limits without a closed form. Heave K = 0 converges like N^-3 (N = 128 and 256 agree
  // to 2e-10); surge K = inf has a velocity singularity at the waterline and converges like
  // N^-2: N = 256 is 2e-6 below the extrapolated 0.273240, N = 64 is 2.8e-5 below.
  EXPECT_NEAR(hemisphere_heave_limit(FrequencyLimit::zero).added_mass, 0.8309513, 1e-7);
  const double surge_inf = hemisphere_surge_limit(FrequencyLimit::infinite).added_mass;
  EXPECT_NEAR(surge_inf, 0.27324, 4e-5);
}

struct TableRow {
  double Ka;
  double value;  // the printed table value [-]
  int decimals;  // printed decimals
};

TEST(HemispherePublishedValues, SurgeAgreesWithHulme1982Table2) {
  // Hulme (1982) Table 2 as transcribed in a public code file (tests/unit/analytic/SOURCE.md),
  // printed to 4 decimals: tolerance half a unit of the last digit (5e-5) plus Hulme's own
  // truncation, which his neighbouring entries show to be about 5e-5. Three entries of the transcription (Ka = 0.7, 2.5, 3.4) are left out as
  // typing slips; SOURCE.md gives the reasons.
  const std::vector<TableRow> a11 = {
      {0.1, 0.5223, 4}, {0.2, 0.5515, 4}, {0.3, 0.5848, 4}, {0.4, 0.6175, 4}, {0.5, 0.6439, 4},
      {0.6, 0.6586, 4}, {0.8, 0.6421, 4}, {0.9, 0.6127, 4}, {1.0, 0.5740, 4}, {1.2, 0.4860, 4},
      {1.4, 0.4038, 4}, {1.6, 0.3371, 4}, {1.8, 0.2866, 4}, {2.0, 0.2493, 4}, {3.0, 0.1720, 4},
      {4.0, 0.1620, 4}, {4.5, 0.1641, 4}, {5.0, 0.1679, 4}, {6.0, 0.1772, 4}, {7.0, 0.1865, 4},
      {8.0, 0.1949, 4}, {9.0, 0.2022, 4}, {10.0, 0.2085, 4}};
  const std::vector<TableRow> b11 = {
      {0.1, 0.001, 3},  {0.2, 0.0082, 4}, {0.3, 0.0255, 4}, {0.4, 0.0557, 4},
      {0.5, 0.0987, 4}, {0.6, 0.1516, 4}, {0.7, 0.2092, 4}, {0.8, 0.2653, 4},
      {0.9, 0.3145, 4}, {1.0, 0.3535, 4}, {1.2, 0.3978, 4}, {1.4, 0.406, 3}};
  const double hulme_truncation = 5e-5;
  const MultipoleOptions options{.n_multipoles = 16};  // within 1e-5 of converged (N^-3 study)
  const auto tolerance = [&](int decimals) { return 0.5 * std::pow(10.0, -decimals) + hulme_truncation; };
  for (const auto& row : a11) {
    EXPECT_NEAR(hemisphere_surge(row.Ka, options).added_mass, row.value, tolerance(row.decimals)) << "Ka=" << row.Ka;
  }
  for (const auto& row : b11) {
    EXPECT_NEAR(hemisphere_surge(row.Ka, options).damping, row.value, tolerance(row.decimals)) << "Ka=" << row.Ka;
  }
  // The table's last row (Ka = infinity, transcribed as a second "10.0"): 0.2732.
  EXPECT_NEAR(hemisphere_surge_limit(FrequencyLimit::infinite).added_mass, 0.2732, tolerance(4));
}

TEST(HemispherePublishedValues, HeaveHasTheKnownShape) {
  // No heave table was found (SOURCE.md); the rough shape of Hulme's Fig. / Havelock (1955):
  // a33 about 0.8 as Ka -> 0, a minimum about 0.4 near Ka ~ 1-2, damping peaking at 0.3-0.4.
  EXPECT_GT(hemisphere_heave(0.1).added_mass, 0.8);
  const double a1 = hemisphere_heave(1.0).added_mass;
  EXPECT_GT(a1, 0.35);
  EXPECT_LT(a1, 0.45);
  double b_max = 0.0;
  for (double Ka : {0.3, 0.5, 0.7, 1.0}) b_max = std::max(b_max, hemisphere_heave(Ka, {.n_multipoles = 16}).damping);
  EXPECT_GT(b_max, 0.3);
  EXPECT_LT(b_max, 0.4);
}

TEST(FloatingHemisphere, RejectsBadInputWithTheValue) {
  try {
    (void)hemisphere_heave(-0.5);
    FAIL() << "no exception";
  } catch (const seakeep::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("-0.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)hemisphere_surge(0.0), seakeep::InputError);
  EXPECT_THROW((void)hemisphere_surge(std::nan("")), seakeep::InputError);
  try {
    (void)hemisphere_surge(1.0, {.n_multipoles = 10, .n_collocation = 8});
    FAIL() << "no exception";
  } catch (const seakeep::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("got 8"), std::string::npos) << e.what();
  }
}

}  // namespace
