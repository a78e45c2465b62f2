// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// The zero-speed identities of tests/validation/zero_speed (Haskind-Newman, symmetry of A and B,
/// damping = radiated energy flux through a control box) against the hull mesh, the
/// free-surface spacing, the grading and the control box, with the beach radiation condition
/// (issue 8). Prints the figures quoted in tests/validation/zero_speed/SOURCE.md.
///   zero_speed_identities_convergence body omega hull_length hull_girth panels_per_length
///       panels_per_wavelength [box_fraction n_vertical points_per_wavelength growth]
///   body: wigley (omega in sqrt(g/L), L = 3 m) | hemisphere (omega as Ka, a = 1 m)

#include "../../tests/validation/zero_speed/zero_speed_identities.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

namespace {

using namespace seakeep::frequency;
using namespace seakeep::frequency::zero_speed;

void study(Body body, double omega, Mesh m, const BeachGridSettings& s, const BoxQuadrature& q) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = make_case(body, m, omega, s);
  const char* label = body == Body::wigley ? "Wigley III" : "hemisphere";
  std::printf("# %s omega %.4f rad/s, hull %d x %d (%zu panels), %.3g panels per L, %.3g per wavelength, growth %.3g: "
              "%zu free-surface panels; box at %.2f of the way to the beach, %zu x %.3g points\n",
              label, omega, m.length, m.girth, c.hull.n_panels(), s.panels_per_length, s.panels_per_wavelength,
              s.growth,
              c.grid.n_panels(), q.fraction, q.vertical, q.per_wavelength);
  constexpr std::array<double, 2> headings{180 * deg, 135 * deg};
  const Evaluation e = evaluate(c, headings, q);
  constexpr std::array<int, 3> head{0, 2, 4};
  constexpr std::array<int, 6> oblique{0, 1, 2, 3, 4, 5};
  print_haskind(label, e.haskind[0], head);
  print_haskind(label, e.haskind[1], oblique);
  const auto& r = e.result.radiation;
  for (const auto& [k, j] : std::array<std::pair<int, int>, 2>{{{0, 4}, {1, 3}}})
    std::printf("symmetry %s-%s: A %.3f %%, B %.3f %% (A %.5g %.5g, B %.5g %.5g)\n", mode_names[k], mode_names[j],
                100 * asymmetry(r.added_mass, k, j), 100 * asymmetry(r.damping, k, j), r.added_mass(k, j),
                r.added_mass(j, k), r.damping(k, j), r.damping(j, k));
  std::printf("control box x %.3f..%.3f m, |y| < %.3f m (%s), %zu points\n", e.box.x_aft, e.box.x_fore, e.box.y_side,
              e.box.undamped ? "undamped" : "IN THE BEACH", e.box.points.size());
  for (const int j : {2, 0, 1, 4}) {
    const double b = r.damping(j, j), f = e.flux_damping[static_cast<std::size_t>(j)];
    std::printf("energy %-5s: b hull %.5g flux %.5g error %.2f %%\n", mode_names[j], b, f, 100 * (f / b - 1));
  }
  std::printf("# %.1f s (build %.1f s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              c.solver.build_seconds());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr,
                 "usage: %s wigley|hemisphere omega hull_length hull_girth panels_per_length panels_per_wavelength "
                 "[box_fraction n_vertical per_wavelength growth]\n",
                 argv[0]);
    return 2;
  }
  const seakeep::Environment env;
  const Body body = std::string(argv[1]) == "wigley" ? Body::wigley : Body::hemisphere;
  const double nd = std::atof(argv[2]);
  const double omega = body == Body::wigley ? wigley_omega(nd, env.g) : hemisphere_omega(nd, env.g);
  BeachGridSettings s;
  s.panels_per_length = std::atof(argv[5]);
  s.panels_per_wavelength = std::atof(argv[6]);
  BoxQuadrature q;
  if (argc > 7) q.fraction = std::atof(argv[7]);
  if (argc > 8) q.vertical = static_cast<std::size_t>(std::atoi(argv[8]));
  if (argc > 9) q.per_wavelength = std::atof(argv[9]);
  if (argc > 10) s.growth = std::atof(argv[10]);
  study(body, omega, {std::atoi(argv[3]), std::atoi(argv[4])}, s, q);
  return 0;
}
