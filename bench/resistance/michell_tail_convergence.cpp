// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// How much of Michell's wave resistance of the standard Wigley (L = 1 m, T/L = 1/16) comes from
// the short diverging waves: R with the lambda = sec theta integral cut at lambda_max, against the
// full R, for the transverse-wave-resolving cut-offs lambda_max = sqrt(kh / (k0 h)) of a grid with
// ppl panels per length resolving wavenumbers up to k h (docs/validation.md, thin-ship section).
// Run: build/release/bench/michell_tail_convergence [B/L] [Fr,...] [ppl,...] [k h resolved, e.g. 1]

#include "../frequency/arguments.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/resistance/michell_integral.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using seakeep::bench::parse_list;

int main(int argc, char** argv) {
  using namespace seakeep;
  const double b_over_l = argc > 1 ? std::stod(argv[1]) : 0.005;
  const std::vector<double> froudes = parse_list(argc > 2 ? argv[2] : "0.25,0.3,0.35,0.4,0.45");
  const std::vector<double> densities = parse_list(argc > 3 ? argv[3] : "30,60,100");
  const double kh = argc > 4 ? std::stod(argv[4]) : 1.0;
  const double g = 9.81, rho = 1000.0, length = 1.0;
  const hull::WigleyHull wigley(
      {.name = "standard", .a1 = 0.0, .a2 = 0.0, .alpha = 0.0, .length = length, .beam = b_over_l * length,
       .draft = length / 16.0});
  std::printf("# Michell R with lambda <= lambda_max = sqrt(kh / (k0 h)), kh = %.2f, h = L / ppl; standard Wigley B/L %.3f\n",
              kh, b_over_l);
  std::printf("%5s %5s %10s %12s %12s %9s\n", "Fr", "ppl", "lambda_max", "R_cut", "R_full", "cut/full-1");
  for (const double fr : froudes) {
    const double speed = fr * std::sqrt(g * length);
    const double k0 = g / (speed * speed);
    const double full = resistance::MichellIntegral(wigley, speed, g).resistance(rho).resistance;
    for (const double ppl : densities) {
      const double lambda_max = std::sqrt(kh * ppl / (k0 * length));
      if (lambda_max <= 1.0) continue;
      const double cut = resistance::MichellIntegral(wigley, speed, g, {.lambda_max = lambda_max}).resistance(rho).resistance;
      std::printf("%5.2f %5.0f %10.3f %12.5e %12.5e %9.4f\n", fr, ppl, lambda_max, cut, full, cut / full - 1.0);
    }
  }
  return 0;
}
