// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Prints the floating-hemisphere reference (Havelock 1955 / Hulme 1982 multipole expansion,
// src/seakeep/analytic/floating_hemisphere.hpp): the table Ka, a33, b33, a11, b11 at the default
// truncation, the energy-flux check, the convergence with the number of multipoles N, and the
// frequency limits. Nondimensional: a/(rho (2/3) pi a^3), b/(rho (2/3) pi a^3 omega).
// Run: build/release/bench/hemisphere_multipole_convergence > bench/results/hemisphere_multipole.txt

#include "seakeep/analytic/floating_hemisphere.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

int main() {
  using namespace seakeep::analytic;
  const double table_ka[] = {0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 2.5, 3.0};
  const MultipoleOptions defaults{};
  std::printf("# Floating hemisphere, deep water, multipole expansion, N = %d\n", defaults.n_multipoles);
  std::printf("# energy_*: damping minus the radiated energy flux (3/2 or 3/4) |A|^2/(Ka)^2\n");
  std::printf("%5s %12s %12s %12s %12s %10s %10s %9s %9s\n", "Ka", "a33", "b33", "a11", "b11", "energy_3",
              "energy_1", "resid_3", "resid_1");
  for (const double ka : table_ka) {
    const auto h = hemisphere_heave(ka);
    const auto s = hemisphere_surge(ka);
    std::printf("%5.2f %12.8f %12.8f %12.8f %12.8f %10.1e %10.1e %9.1e %9.1e\n", ka, h.added_mass, h.damping,
                s.added_mass, s.damping, h.damping - 1.5 * std::norm(h.far_field_amplitude) / (ka * ka),
                s.damping - 0.75 * std::norm(s.far_field_amplitude) / (ka * ka), h.boundary_residual,
                s.boundary_residual);
  }

  std::printf("\n# Convergence with N (collocation 2N + 16); d* = change from the previous N\n");
  std::printf("%5s %4s %12s %9s %12s %9s %12s %9s %12s %9s\n", "Ka", "N", "a33", "d", "b33", "d", "a11", "d", "b11",
              "d");
  for (const double ka : {0.1, 1.0, 3.0}) {
    HemisphereCoefficients ph{}, ps{};
    for (const int n : {4, 8, 16, 32, 64, 128, 256}) {
      const MultipoleOptions o{.n_multipoles = n};
      const auto h = hemisphere_heave(ka, o);
      const auto s = hemisphere_surge(ka, o);
      if (n == 4) {
        std::printf("%5.2f %4d %12.9f %9s %12.9f %9s %12.9f %9s %12.9f %9s\n", ka, n, h.added_mass, "", h.damping, "",
                    s.added_mass, "", s.damping, "");
      } else {
        std::printf("%5.2f %4d %12.9f %9.1e %12.9f %9.1e %12.9f %9.1e %12.9f %9.1e\n", ka, n, h.added_mass,
                    h.added_mass - ph.added_mass, h.damping, h.damping - ph.damping, s.added_mass,
                    s.added_mass - ps.added_mass, s.damping, s.damping - ps.damping);
      }
      ph = h;
      ps = s;
    }
  }

  std::printf("\n# Frequency limits from their own bases (no wave source); d = change from the previous N\n");
  std::printf("%4s %14s %9s %14s %9s\n", "N", "a33(Ka=0)", "d", "a11(Ka=inf)", "d");
  double p3 = 0.0, p1 = 0.0;
  for (const int n : {8, 16, 32, 64, 128, 256, 512}) {
    const MultipoleOptions o{.n_multipoles = n};
    const double a3 = hemisphere_heave_limit(FrequencyLimit::zero, o).added_mass;
    const double a1 = hemisphere_surge_limit(FrequencyLimit::infinite, o).added_mass;
    std::printf("%4d %14.10f %9.1e %14.10f %9.1e\n", n, a3, a3 - p3, a1, a1 - p1);
    p3 = a3;
    p1 = a1;
  }
  std::printf("# exact: a33(Ka=inf) = %.12f, a11(Ka=0) = %.12f\n",
              hemisphere_heave_limit(FrequencyLimit::infinite).added_mass,
              hemisphere_surge_limit(FrequencyLimit::zero).added_mass);
  std::printf("\n# Approach to the limits\n%8s %12s %12s %12s %12s\n", "Ka", "a33", "b33", "a11", "b11");
  for (const double ka : {1e-4, 1e-3, 1e-2, 10.0, 30.0, 100.0}) {
    const auto h = hemisphere_heave(ka);
    const auto s = hemisphere_surge(ka);
    std::printf("%8.0e %12.8f %12.4e %12.8f %12.4e\n", ka, h.added_mass, h.damping, s.added_mass, s.damping);
  }
  return 0;
}
