// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/freesurface/free_surface_grid.hpp"

#include "seakeep/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace seakeep::freesurface {

Waterline waterline_of(const mesh::PanelMesh& hull) {
  struct Corner {
    double x, y, tol;
  };
  std::vector<Corner> corners;
  for (const auto& panel : hull.panels()) {
    const double tol = on_waterline_fraction * panel.diameter();
    const std::size_t n = panel.n_vertices();
    for (std::size_t e = 0; e < n; ++e) {
      const Vec3& a = panel.vertex(e);
      const Vec3& b = panel.vertex((e + 1) % n);
      if (std::abs(a.z()) > tol || std::abs(b.z()) > tol) continue;
      for (const Vec3* c : {&a, &b})
        if (c->y() >= -tol) corners.push_back({c->x(), std::max(c->y(), 0.0), tol});
    }
  }
  std::sort(corners.begin(), corners.end(), [](const Corner& l, const Corner& r) { return l.x < r.x; });
  Waterline wl;
  double last_tol = 0.0;
  for (const auto& c : corners) {
    if (!wl.x.empty() && c.x - wl.x.back() <= std::max(c.tol, last_tol)) {
      wl.y.back() = std::max(wl.y.back(), c.y);
      continue;
    }
    wl.x.push_back(c.x);
    wl.y.push_back(c.y);
    last_tol = c.tol;
  }
  SEAKEEP_REQUIRE(wl.x.size() >= 2, "hull '" << hull.name() << "' has " << wl.x.size()
                                             << " distinct waterline stations on z = 0; a free-surface grid needs a "
                                                "surface-piercing hull");
  return wl;
}

namespace {

// Linear interpolation of the waterline half-breadth; 0 outside [x_aft, x_fore].
double half_breadth_at(const Waterline& wl, double x) {
  if (x <= wl.x.front() || x >= wl.x.back()) {
    if (x == wl.x.front()) return wl.y.front();
    if (x == wl.x.back()) return wl.y.back();
    return 0.0;
  }
  const auto it = std::upper_bound(wl.x.begin(), wl.x.end(), x);
  const auto j = static_cast<std::size_t>(it - wl.x.begin());
  const double t = (x - wl.x[j - 1]) / (wl.x[j] - wl.x[j - 1]);
  return (1.0 - t) * wl.y[j - 1] + t * wl.y[j];
}

// n >= 1 uniform intervals of [a, b] appended to nodes (without a, which is already there).
void append_uniform(std::vector<double>& nodes, double a, double b, std::size_t n) {
  for (std::size_t j = 1; j <= n; ++j) nodes.push_back(j == n ? b : a + (b - a) * static_cast<double>(j) / static_cast<double>(n));
}

std::size_t intervals(double length, double h) {
  return static_cast<std::size_t>(std::max(1L, std::lround(length / h)));
}

// Interval lengths covering `length` away from the hull: uniform near h (growth 1), or h over
// the first `start`, then h growth, h growth^2, ... capped at h_max (> 0), scaled so that they
// sum to `length`.
std::vector<double> outer_intervals(double length, double h, double growth, double h_max, double start = 0.0) {
  std::vector<double> d;
  if (growth == 1.0) {
    const std::size_t n = intervals(length, h);
    d.assign(n, length / static_cast<double>(n));
    return d;
  }
  double sum = 0.0, side = h;
  while (sum + 0.5 * h < std::min(start, length)) {
    d.push_back(h);
    sum += h;
  }
  while (sum < length) {
    side = std::min(side * growth, std::max(h_max, h));
    d.push_back(side);
    sum += side;
  }
  // Drop the last one when that overshoots less than keeping it (then stretch instead of squeeze).
  if (d.size() > 1 && sum - length > 0.5 * d.back()) {
    sum -= d.back();
    d.pop_back();
  }
  for (double& x : d) x *= length / sum;
  return d;
}

// Appends nodes a + d0, a + d0 + d1, ... (toward +x) or a - d0, ... (toward -x; sign -1), ending
// exactly at b.
void append_intervals(std::vector<double>& nodes, double a, double b, const std::vector<double>& d, double sign) {
  double x = a;
  for (std::size_t j = 0; j < d.size(); ++j) {
    x += sign * d[j];
    nodes.push_back(j + 1 == d.size() ? b : x);
  }
}

}  // namespace

FreeSurfaceGrid::FreeSurfaceGrid(const Waterline& wl, const GridOptions& options, std::string name)
    : options_(options), mesh_(std::move(name), mesh::Symmetry::port_starboard) {
  SEAKEEP_REQUIRE(wl.x.size() >= 2 && wl.x.size() == wl.y.size(),
                  "free-surface grid: the waterline needs >= 2 stations with one half-breadth each, got "
                      << wl.x.size() << " stations and " << wl.y.size() << " half-breadths");
  for (std::size_t j = 0; j < wl.x.size(); ++j) {
    SEAKEEP_REQUIRE(std::isfinite(wl.x[j]) && std::isfinite(wl.y[j]) && wl.y[j] >= 0.0,
                    "free-surface grid: waterline station " << j << " (x = " << wl.x[j] << " m, y = " << wl.y[j]
                                                            << " m) must be finite with y >= 0");
    SEAKEEP_REQUIRE(j == 0 || wl.x[j] > wl.x[j - 1], "free-surface grid: waterline stations must increase, x["
                                                         << j << "] = " << wl.x[j] << " m after " << wl.x[j - 1] << " m");
  }
  SEAKEEP_REQUIRE(options.upstream >= 0.0 && std::isfinite(options.upstream),
                  "free_surface.upstream must be >= 0 ship lengths, got " << options.upstream);
  SEAKEEP_REQUIRE(options.downstream >= 0.0 && std::isfinite(options.downstream),
                  "free_surface.downstream must be >= 0 ship lengths, got " << options.downstream);
  SEAKEEP_REQUIRE(options.side > 0.0 && std::isfinite(options.side),
                  "free_surface.side must be > 0 ship lengths, got " << options.side);
  SEAKEEP_REQUIRE(options.panels_per_length >= 1.0 && std::isfinite(options.panels_per_length),
                  "free_surface.panels_per_length must be >= 1, got " << options.panels_per_length);
  SEAKEEP_REQUIRE(options.waterline_rows >= 1, "free_surface.waterline_rows must be >= 1, got " << options.waterline_rows);
  SEAKEEP_REQUIRE(options.collocation_shift == 0.0 || options.collocation_shift == recommended_collocation_shift,
                  "free_surface.collocation_shift must be 0 or exactly 1 panel length, got "
                      << options.collocation_shift
                      << ": a fractional shift leaves an O(1) error in phi_xx that does not shrink with the mesh "
                         "(equation sheet 5.3)");

  SEAKEEP_REQUIRE(options.growth >= 1.0 && options.growth <= 2.0,
                  "free_surface.growth must be in [1, 2] (ratio of successive outer panel sides), got " << options.growth);
  SEAKEEP_REQUIRE(options.growth_start >= 0.0 && std::isfinite(options.growth_start),
                  "free_surface.growth_start must be >= 0 ship lengths, got " << options.growth_start);
  SEAKEEP_REQUIRE(options.waterline_refinement >= 1.0 && options.waterline_refinement <= 16.0,
                  "free_surface.waterline_refinement must be in [1, 16], got " << options.waterline_refinement);
  SEAKEEP_REQUIRE(options.max_spacing >= 0.0 && std::isfinite(options.max_spacing),
                  "free_surface.max_spacing must be >= 0 ship lengths, got " << options.max_spacing);

  const double x_aft = wl.x.front();
  const double x_fore = wl.x.back();
  ship_length_ = x_fore - x_aft;
  const double h = nominal_spacing();
  const double h_max = options.max_spacing > 0.0 ? options.max_spacing * ship_length_ : 1e300;
  const double start = options.growth_start * ship_length_;

  // Streamwise nodes: downstream part (built from the stern outward, then reversed), hull part,
  // upstream part.
  if (options.downstream > 0.0) {
    std::vector<double> aft{x_aft};
    append_intervals(aft, x_aft, x_aft - options.downstream * ship_length_,
                     outer_intervals(options.downstream * ship_length_, h, options.growth, h_max, start), -1.0);
    x_nodes_.assign(aft.rbegin(), aft.rend());
  } else {
    x_nodes_.push_back(x_aft);
  }
  append_uniform(x_nodes_, x_aft, x_fore, intervals(ship_length_, h));
  if (options.upstream > 0.0)
    append_intervals(x_nodes_, x_fore, x_fore + options.upstream * ship_length_,
                     outer_intervals(options.upstream * ship_length_, h, options.growth, h_max, start), 1.0);
  n_streamwise_ = x_nodes_.size() - 1;

  // Transverse lines: the waterline rows end at y_band = y_max + max(waterline_rows h,
  // min_band_clearance L); with ceil((y_band - y_max) / h) + ceil(y_max / h) of them (at least
  // waterline_rows + ceil(y_max / h)), their spacing is <= h at every station.
  const double y_max = *std::max_element(wl.y.begin(), wl.y.end());
  y_band_ = y_max + std::max(options.waterline_rows * h, min_band_clearance * ship_length_);
  n_waterline_rows_ = static_cast<std::size_t>(std::max<double>(options.waterline_rows, std::ceil((y_band_ - y_max) / h - 1e-9))) +
                      static_cast<std::size_t>(std::ceil(y_max / h));
  // Fractions t of the band width at the row boundaries: uniform, or refined toward the hull with
  // widths (in the widest band, y_band at the ends) h / refinement growing to h.
  std::vector<double> t_rows;
  if (options.waterline_refinement > 1.0) {
    std::vector<double> widths;
    double total = 0.0;
    for (double w = h / options.waterline_refinement; total < y_band_ - 1e-9 * h; w = std::min(h, w * waterline_refinement_growth)) {
      widths.push_back(w);
      total += w;
    }
    n_waterline_rows_ = widths.size();
    t_rows.push_back(0.0);
    double sum = 0.0;
    for (const double w : widths) t_rows.push_back((sum += w) / total);
    t_rows.back() = 1.0;
  }
  const double y_side = options.side * ship_length_;
  SEAKEEP_REQUIRE(y_side > y_band_, "free_surface.side = " << options.side << " L = " << y_side
                                                           << " m must exceed the waterline band, y_max + waterline_rows h = "
                                                           << y_band_ << " m");
  std::vector<double> y_outer{y_band_};
  append_intervals(y_outer, y_band_, y_side, outer_intervals(y_side - y_band_, h, options.growth, h_max, start), 1.0);
  const std::size_t n_outer = y_outer.size() - 1;
  n_lines_ = n_waterline_rows_ + n_outer;

  // Node y of line boundary r (0 .. n_lines) at station x.
  auto node_y = [&](std::size_t r, double x) {
    if (r <= n_waterline_rows_) {
      const double y_in = half_breadth_at(wl, x);
      const double t = t_rows.empty() ? static_cast<double>(r) / static_cast<double>(n_waterline_rows_) : t_rows[r];
      return (1.0 - t) * y_in + t * y_band_;
    }
    return y_outer[r - n_waterline_rows_];
  };

  for (std::size_t k = 0; k < n_lines_; ++k) {
    for (std::size_t i = 0; i < n_streamwise_; ++i) {
      const double x0 = x_nodes_[i];
      const double x1 = x_nodes_[i + 1];
      // Counter-clockwise seen from above (+z): normal up.
      const std::array<Vec3, 4> corners{Vec3(x0, node_y(k, x0), 0.0), Vec3(x1, node_y(k, x1), 0.0),
                                        Vec3(x1, node_y(k + 1, x1), 0.0), Vec3(x0, node_y(k + 1, x0), 0.0)};
      mesh::Panel panel(corners);
      SEAKEEP_ASSERT(panel.n_vertices() == 4 && panel.normal().z() > 0.0);
      largest_side_ = std::max({largest_side_, x1 - x0, corners[3].y() - corners[0].y(), corners[2].y() - corners[1].y()});
      mesh_.add_panel(panel);
    }
  }
}

std::optional<std::size_t> FreeSurfaceGrid::upstream_neighbour(std::size_t p) const {
  SEAKEEP_REQUIRE(p < n_panels(), "free-surface panel " << p << " out of range (" << n_panels() << " panels)");
  if (p % n_streamwise_ + 1 == n_streamwise_) return std::nullopt;
  return p + 1;
}

Vec3 FreeSurfaceGrid::collocation_point(std::size_t p) const {
  SEAKEEP_REQUIRE(p < n_panels(), "free-surface panel " << p << " out of range (" << n_panels() << " panels)");
  const Vec3& own = mesh_.panel(p).centroid();
  if (options_.collocation_shift == 0.0) return own;
  if (const auto up = upstream_neighbour(p)) return mesh_.panel(*up).centroid();
  const std::size_t i = p % n_streamwise_;
  return own + Vec3(x_nodes_[i + 1] - x_nodes_[i], 0.0, 0.0);
}

std::vector<Vec3> FreeSurfaceGrid::collocation_points() const {
  std::vector<Vec3> points;
  points.reserve(n_panels());
  for (std::size_t p = 0; p < n_panels(); ++p) points.push_back(collocation_point(p));
  return points;
}

std::optional<std::size_t> FreeSurfaceGrid::collocation_panel(std::size_t p) const {
  SEAKEEP_REQUIRE(p < n_panels(), "free-surface panel " << p << " out of range (" << n_panels() << " panels)");
  if (options_.collocation_shift == 0.0) return p;
  return upstream_neighbour(p);
}

std::pair<double, double> downstream_wavenumbers(double omega, double speed, double g) {
  SEAKEEP_REQUIRE(omega > 0.0 && speed > 0.0 && g > 0.0,
                  "downstream wave numbers need omega, U, g > 0, got " << omega << " rad/s, " << speed << " m/s, " << g);
  const double b = 2.0 * omega * speed + g;
  const double root = std::sqrt(g * g + 4.0 * omega * speed * g);
  const double u2 = 2.0 * speed * speed;
  // k1 = (b - root) / u2 loses digits when U omega << g; (b - root)(b + root) = omega^2 * 4 U^2.
  const double k1 = 2.0 * omega * omega / (b + root);
  return {k1, (b + root) / u2};
}

ResolutionReport check_resolution(const FreeSurfaceGrid& grid, double omega, double speed, double g,
                                  double min_panels_per_wavelength) {
  SEAKEEP_REQUIRE(omega > 0.0 && speed >= 0.0 && g > 0.0,
                  "resolution check needs omega > 0, U >= 0, g > 0, got " << omega << " rad/s, " << speed << " m/s, " << g);
  constexpr double two_pi = 2.0 * std::numbers::pi;
  ResolutionReport r;
  r.radiated_wavelength = two_pi * g / (omega * omega);
  r.shortest_wavelength = r.radiated_wavelength;
  if (speed > 0.0) {
    const auto [k1, k2] = downstream_wavenumbers(omega, speed, g);
    r.long_downstream_wavelength = two_pi / k1;
    r.short_downstream_wavelength = two_pi / k2;
    r.shortest_wavelength = std::min(r.shortest_wavelength, r.short_downstream_wavelength);
  }
  r.panel_side = grid.largest_panel_side();
  r.panels_per_wavelength = r.shortest_wavelength / r.panel_side;
  r.threshold = min_panels_per_wavelength;
  if (r.panels_per_wavelength < min_panels_per_wavelength) {
    std::ostringstream os;
    os << "free surface under-resolved at omega = " << omega << " rad/s, U = " << speed << " m/s: shortest wavelength "
       << r.shortest_wavelength << " m (2 pi g/omega^2 = " << r.radiated_wavelength << " m";
    if (speed > 0.0)
      os << ", head-on downstream " << r.long_downstream_wavelength << " m and " << r.short_downstream_wavelength << " m";
    os << ") over largest panel side " << r.panel_side << " m = " << r.panels_per_wavelength
       << " panels per wavelength, below " << min_panels_per_wavelength;
    r.warnings.push_back(os.str());
  }
  return r;
}

void require_supercritical(double omega, double speed, double g) {
  SEAKEEP_REQUIRE(speed > 0.0, "the shifted-collocation radiation condition needs forward speed U > 0, got "
                                   << speed << " m/s; at zero speed use the beach radiation condition (docs/theory/zero-speed.md)");
  const double tau = omega * speed / g;
  SEAKEEP_REQUIRE(tau > 0.25 + tau_margin,
                  "tau = omega U / g = " << tau << " (omega = " << omega << " rad/s, U = " << speed
                                         << " m/s) must exceed 1/4 + " << tau_margin
                                         << ": below it waves run ahead of the ship and the shifted-collocation "
                                            "radiation condition gives wrong fields (equation sheet 5.3); "
                                            "use the beach radiation condition (docs/theory/zero-speed.md)");
}

}  // namespace seakeep::freesurface
