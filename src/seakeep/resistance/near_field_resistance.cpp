// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/resistance/near_field_resistance.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"

#include <cmath>
#include <optional>
#include <vector>

namespace seakeep::resistance {

namespace {

// A panel with an edge on z = 0 (the waterline of a hull cut there), and the panel under it.
struct WaterlinePanel {
  std::size_t panel = 0;
  double edge = 0.0;  // length of the edge on z = 0 [m]
  std::optional<std::size_t> below;  // the panel that shares the opposite edge (quadrilaterals)
};

bool has_vertex(const mesh::Panel& panel, const Eigen::Vector3d& x, double tolerance) {
  for (std::size_t k = 0; k < panel.n_vertices(); ++k)
    if ((panel.vertex(k) - x).norm() <= tolerance) return true;
  return false;
}

// The panels on the waterline, by the free-surface grid's own test (freesurface::waterline_of), so
// that the waterline the grid follows is the one whose strip is counted here. The search for the
// panel below is over all panels, but only for the waterline's few (O(sqrt N) of N).
std::vector<WaterlinePanel> waterline_panels(const mesh::PanelMesh& hull) {
  std::vector<WaterlinePanel> out;
  for (std::size_t i = 0; i < hull.n_panels(); ++i) {
    const auto& panel = hull.panel(i);
    const double tolerance = freesurface::on_waterline_fraction * panel.diameter();
    const std::size_t n = panel.n_vertices();
    WaterlinePanel w{i, 0.0, std::nullopt};
    std::size_t first_wet = n;  // the vertex after the waterline edge
    for (std::size_t k = 0; k < n; ++k) {
      const auto& a = panel.vertex(k);
      const auto& b = panel.vertex((k + 1) % n);
      if (std::abs(a.z()) <= tolerance && std::abs(b.z()) <= tolerance) {
        w.edge += (b - a).norm();
        first_wet = (k + 2) % n;
      }
    }
    if (w.edge == 0.0) continue;
    if (n == 4) {
      const auto& c = panel.vertex(first_wet);
      const auto& d = panel.vertex((first_wet + 1) % n);
      for (std::size_t j = 0; j < hull.n_panels() && !w.below; ++j)
        if (j != i && has_vertex(hull.panel(j), c, tolerance) && has_vertex(hull.panel(j), d, tolerance)) w.below = j;
    }
    out.push_back(w);
  }
  return out;
}

}  // namespace

NearFieldResistance near_field_resistance(const mesh::PanelMesh& hull, const Eigen::Ref<const Eigen::MatrixX3d>& grad_phi,
                                          double speed, const Environment& environment) {
  SEAKEEP_REQUIRE(grad_phi.rows() == static_cast<Eigen::Index>(hull.n_panels()),
                  "grad phi has " << grad_phi.rows() << " rows for the " << hull.n_panels() << " panels of '"
                                  << hull.name() << "'");
  SEAKEEP_REQUIRE(speed > 0.0 && std::isfinite(speed), "speed must be > 0 m/s, got " << speed);
  SEAKEEP_REQUIRE(hull.has_port_starboard_symmetry(),
                  "the near-field resistance needs the port half of a symmetric hull, got '" << hull.name() << "'");
  const double rho = environment.rho;
  const double g = environment.g;
  NearFieldResistance out;
  for (std::size_t i = 0; i < hull.n_panels(); ++i) {
    const auto& panel = hull.panel(i);
    const Eigen::Vector3d& n = panel.normal();
    const Eigen::Vector3d v = grad_phi.row(static_cast<Eigen::Index>(i)).transpose();
    // Both halves: n_x, phi_x and |grad phi| are y-even.
    out.linear += 2.0 * rho * speed * v.x() * n.x() * panel.area();
    out.quadratic -= rho * v.squaredNorm() * n.x() * panel.area();
  }
  for (const WaterlinePanel& w : waterline_panels(hull)) {
    const auto& panel = hull.panel(w.panel);
    const Eigen::Vector3d& n = panel.normal();
    const double horizontal = std::hypot(n.x(), n.y());
    if (horizontal == 0.0) continue;
    // phi_x on z = 0: linear from the centroids of the panel and the one below (second order in
    // the row height), the panel's own value where there is none below.
    const double z1 = panel.centroid().z();
    double phi_x = grad_phi(static_cast<Eigen::Index>(w.panel), 0);
    if (w.below) {
      const double z2 = hull.panel(*w.below).centroid().z();
      const double phi_x2 = grad_phi(static_cast<Eigen::Index>(*w.below), 0);
      if (z2 < z1) phi_x += (phi_x - phi_x2) * (-z1) / (z1 - z2);
    }
    const double eta = speed * phi_x / g;
    // The strip between z = 0 and eta on the panel's plane: area edge * eta / |n_h|, pressure
    // rho g (eta - z), so rho g eta^2 / 2 per unit edge and height; both halves.
    out.waterline += rho * g * eta * eta * n.x() * w.edge / horizontal;
  }
  return out;
}

}  // namespace seakeep::resistance
