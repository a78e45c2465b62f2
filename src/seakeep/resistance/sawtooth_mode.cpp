// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/resistance/sawtooth_mode.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/influence/influence_blocks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace seakeep::resistance {

namespace {

using Vec3 = Eigen::Vector3d;

// Half-size of the lattice in streamwise panels; the checkerboard sum of K2xx (~1/r^3 with
// alternating signs) changes by < 1e-4 relative from 10 to 40 for a / b <= 4.
constexpr int lattice_half_size = 20;

// Tabulation of F* for worst_sawtooth_margin: aspects 2^(j / 4), j = -16 .. 10 (1/16 to 5.66).
constexpr int table_first = -16;
constexpr int table_last = 10;

}  // namespace

double sawtooth_threshold(double aspect) {
  SEAKEEP_REQUIRE(std::isfinite(aspect) && aspect >= 1.0 / 16.0 && aspect <= max_sawtooth_aspect,
                  "sawtooth_threshold: panel aspect a / b must be in [1/16, " << max_sawtooth_aspect << "], got "
                                                                              << aspect);
  const double a = 1.0, b = a / aspect;
  const int m_max = lattice_half_size;
  const int n_max = static_cast<int>(std::ceil(lattice_half_size * aspect));
  mesh::PanelMesh lattice("checkerboard lattice", mesh::Symmetry::none);
  std::vector<double> sign;
  for (int m = -m_max; m <= m_max; ++m)
    for (int n = -n_max; n <= n_max; ++n) {
      const double x0 = m * a - 0.5 * a, y0 = n * b - 0.5 * b;
      lattice.add_panel(mesh::Panel(std::vector<Vec3>{Vec3(x0, y0, 0.0), Vec3(x0 + a, y0, 0.0), Vec3(x0 + a, y0 + b, 0.0),
                                                      Vec3(x0, y0 + b, 0.0)}));
      sign.push_back((m + n) % 2 == 0 ? 1.0 : -1.0);
    }
  influence::AssemblyOptions options;
  options.blocks = {.potential = false, .velocity = false, .gradient = true, .normal_velocity = false};
  options.images.y = influence::YReflection::none;
  options.side = influence::PlaneSide::negative;  // the fluid below z = 0, as the free-surface rows
  const std::array<Vec3, 1> centre{Vec3::Zero()};
  const auto blocks = influence::assemble_influence_blocks(centre, lattice, options);
  double k2xx = 0.0;
  for (Eigen::Index j = 0; j < blocks.k2[0].cols(); ++j) k2xx += sign[static_cast<std::size_t>(j)] * blocks.k2[0](0, j);
  // S0(pi/a, pi/b) = g (-1/2 + F a K2xx) changes sign at F* = 1 / (2 a K2xx); K2xx > 0 here.
  return 1.0 / (2.0 * a * k2xx);
}

SawtoothMargin worst_sawtooth_margin(const freesurface::FreeSurfaceGrid& grid, double speed, double g) {
  return worst_sawtooth_margin(grid.mesh(), speed, g);
}

SawtoothMargin worst_sawtooth_margin(const mesh::PanelMesh& surface, double speed, double g) {
  SEAKEEP_REQUIRE(speed > 0.0 && g > 0.0, "sawtooth margin needs U > 0 and g > 0, got " << speed << " m/s, " << g);
  static const std::vector<double> table = [] {
    std::vector<double> t;
    for (int j = table_first; j <= table_last; ++j) t.push_back(std::log(sawtooth_threshold(std::exp2(0.25 * j))));
    return t;
  }();
  // log F* interpolated linearly in log2(aspect), clamped to the table.
  const auto threshold = [](double aspect) {
    const double s = std::clamp(4.0 * std::log2(aspect), double(table_first), double(table_last)) - table_first;
    const auto i = std::min(static_cast<std::size_t>(s), table.size() - 2);
    const double w = s - static_cast<double>(i);
    return std::exp((1.0 - w) * table[i] + w * table[i + 1]);
  };
  SawtoothMargin worst;
  double worst_ratio = std::numeric_limits<double>::infinity();
  const auto& panels = surface.panels();
  for (std::size_t p = 0; p < panels.size(); ++p) {
    // Grid panels are (x0, y0(x0)), (x1, y0(x1)), (x1, y1(x1)), (x0, y1(x0)), counter-clockwise.
    const auto& panel = panels[p];
    const double a = panel.vertex(1).x() - panel.vertex(0).x();
    const double b = 0.5 * ((panel.vertex(3).y() - panel.vertex(0).y()) + (panel.vertex(2).y() - panel.vertex(1).y()));
    const double froude = speed * speed / (g * a);
    const double f_star = threshold(a / b);
    if (froude / f_star < worst_ratio) {
      worst_ratio = froude / f_star;
      worst = {.panel = p, .streamwise_length = a, .width = b, .froude = froude, .threshold = f_star};
    }
  }
  return worst;
}

std::string sawtooth_mode_cause(const mesh::PanelMesh& surface, double speed, double g) {
  const SawtoothMargin margin = worst_sawtooth_margin(surface, speed, g);
  if (margin.ratio() >= 1.0) return {};
  std::ostringstream message;
  message << "the grid admits the shifted collocation's downstream sawtooth mode (resistance/sawtooth_mode.hpp): "
          << "free-surface panel " << margin.panel << " (" << margin.streamwise_length << " m streamwise, "
          << margin.width << " m across) has U^2 / (g a) = " << margin.froude << " below the threshold F*(a / b) = "
          << margin.threshold << "; make the streamwise spacing smaller than U^2 / (g F*) = "
          << speed * speed / (g * margin.threshold) << " m, or the rows wider";
  return message.str();
}

}  // namespace seakeep::resistance
