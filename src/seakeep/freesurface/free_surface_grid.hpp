// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The structured panel grid on the calm free surface z = 0 around the waterline of a port-half
/// hull, with the shifted collocation points of the radiation condition (equation sheet §5.3) and
/// the resolution check against the generated wavelengths. docs/theory/freesurface.md.
///
/// Layout. Streamwise, the grid runs from x_aft - downstream L (stern side, index i = 0) to
/// x_fore + upstream L (i = n_streamwise - 1); the hull part [x_aft, x_fore] has exactly
/// round(panels_per_length) panels and the two outer parts their own uniform spacing as close as
/// possible to h = L / panels_per_length (mild stretching only, §5.3), or, with growth > 1,
/// sides growing geometrically away from the hull (capped at max_spacing L), scaled to fit. Transversely (grid line
/// k = 0 at the hull), the first n_waterline_rows lines follow the waterline: their nodes blend
/// linearly from the waterline y_wl(x) (0 outside the hull) to the straight line y = y_band; the
/// remaining lines are straight, up to y = side L. Every panel is a quadrilateral whose corners
/// are ordered counter-clockwise seen from above, so its normal is +z (upward).
///
/// Frame: ship frame (x toward the bow, y to port, z up). Units: SI. Only the port half y >= 0 is
/// stored (mesh::Symmetry::port_starboard).

#pragma once

#include "seakeep/mesh/panel_mesh.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace seakeep::freesurface {

using Vec3 = Eigen::Vector3d;

/// The calm-water waterline of the port half of a hull: y_wl(x) >= 0 at increasing stations x.
struct Waterline {
  std::vector<double> x;  ///< stations, strictly increasing [m]
  std::vector<double> y;  ///< half-breadth at the stations, >= 0 [m]
};

/// The waterline of a hull mesh: the corners of the panel edges that lie in z = 0 (within
/// on_waterline_fraction of the panel diameter), with y >= 0, sorted by x; corners at the same x
/// (within the same fraction) keep the largest y. The hull must cut z = 0 in one closed curve,
/// single-valued in x on the port side (ships, bodies of revolution centred on z = 0).
/// @throws InputError when fewer than two distinct stations lie on z = 0 (a submerged body).
[[nodiscard]] Waterline waterline_of(const mesh::PanelMesh& hull);

/// A corner counts as lying on z = 0 within this fraction of its panel's diameter: far above the
/// round-off of generated coordinates (~1e-16 L), far below any panel's height.
inline constexpr double on_waterline_fraction = 1e-9;

/// The waterline rows reach at least this far beyond the widest half-breadth, in ship lengths. A
/// narrower band squeezes the rows amidships against their width at the ends, and the strongly
/// curved grid lines so formed gave unbounded coefficients at Fr 0.2 and 30 panels per length
/// for Journée II (B/L = 0.2, band 0.13 L) and the modified Wigley (full waterline, 0.13 L), and
/// values independent of the band from 0.2 L up (measured at 30 and 40 panels per length;
/// Journée III moves by < 1 %; docs/validation.md).
inline constexpr double min_band_clearance = 0.2;

/// Only these collocation shifts are accepted (in streamwise panel lengths): 0 (no radiation
/// condition, for zero speed) and exactly 1 (§5.3: a fraction of a panel leaves an O(1) error in
/// phi_xx that does not shrink with the mesh).
inline constexpr double recommended_collocation_shift = 1.0;

/// Grid parameters; the defaults are the thesis's smallest converged grid ("Prima", ch. 6
/// sensitivity study, theory/3 §3.1) at its densest reported density.
struct GridOptions {
  double upstream = 0.4;             ///< bow to the upstream edge, in ship lengths, >= 0
  double downstream = 0.8;           ///< stern to the downstream edge, in ship lengths, >= 0
  double side = 1.0;                 ///< half-width of the grid (y from 0 to side L), in ship lengths, > 0
  double panels_per_length = 30.0;   ///< streamwise panels per ship length, >= 1
  int waterline_rows = 4;            ///< extra lines following the waterline beyond its widest point (at least; see min_band_clearance), >= 1
  double collocation_shift = recommended_collocation_shift;  ///< 0 or 1 panel lengths, upstream (+x)
  /// Ratio of successive panel sides in the outer parts (upstream, downstream, beyond the
  /// waterline band), growing away from the hull from the nominal spacing h; 1 keeps them uniform.
  /// For long waves at low frequency the grid must reach far (the beach is a wavelength wide)
  /// while the hull needs h: a graded grid does both with few panels. >= 1.
  double growth = 1.0;
  /// Cap of the graded panel side, in ship lengths (0: none). Used with growth > 1 to keep the
  /// outer panels below a fraction of the wavelength. >= 0.
  double max_spacing = 0.0;
  /// With growth > 1, the outer parts stay at the nominal spacing for this distance from the
  /// hull part (and from the waterline band), in ship lengths, then grow: at forward speed the
  /// short waves behind the ship need h there. >= 0.
  double growth_start = 0.0;
  /// Lateral refinement at the hull: the waterline rows start at h / waterline_refinement next
  /// to the hull and widen by waterline_refinement_growth per row up to h (fractions of the band
  /// width, so that the spacing is <= h at every station). The short diverging waves of a
  /// surface-piercing hull are made at the waterline (docs/validation.md, thin ships). 1 keeps
  /// the uniform rows. In [1, 16]. For studies only, not a case-file key: with the shifted
  /// collocation the thin rows admit the downstream sawtooth mode unless U^2 / (g h) exceeds
  /// F*(a / b), 2.9 for rows h / 2 wide and 50 for h / 4 (resistance/sawtooth_mode.hpp; measured:
  /// Michell's sheet at Fr 0.2 and 30 panels/L with 2, at Fr 0.3 with 2.5 and more, values off by
  /// 10^4; the steady solvers now refuse such systems). Rows h / 2 wide (r = 2, graded) were regular
  /// from U^2 / (g h) = 1.9 in every case measured (30 to 200 panels/L).
  double waterline_refinement = 1.0;
};

/// Ratio of successive row widths of the refined waterline rows (GridOptions::waterline_refinement).
inline constexpr double waterline_refinement_growth = 1.2;

class FreeSurfaceGrid {
 public:
  /// Builds the grid around `waterline` (its first and last stations are the stern and the bow;
  /// ship length L = x.back() - x.front()).
  /// @throws InputError for invalid options (naming the value), a waterline with fewer than two
  ///         stations, non-increasing x or negative y, a fractional collocation_shift, or a grid
  ///         narrower than the waterline band (side L <= y_band, with both numbers).
  FreeSurfaceGrid(const Waterline& waterline, const GridOptions& options, std::string name = "free surface");

  /// The panels, index p = k * n_streamwise() + i; normals +z; Symmetry::port_starboard.
  [[nodiscard]] const mesh::PanelMesh& mesh() const { return mesh_; }
  [[nodiscard]] std::size_t n_panels() const { return mesh_.n_panels(); }
  /// Panels per streamwise grid line.
  [[nodiscard]] std::size_t n_streamwise() const { return n_streamwise_; }
  /// Streamwise grid lines (transverse panel count); the first n_waterline_rows() follow the hull.
  [[nodiscard]] std::size_t n_lines() const { return n_lines_; }
  [[nodiscard]] std::size_t n_waterline_rows() const { return n_waterline_rows_; }
  /// Panel index of streamwise position i (0 = most downstream) on grid line k (0 = at the hull).
  [[nodiscard]] std::size_t index(std::size_t i, std::size_t k) const { return k * n_streamwise_ + i; }

  /// The upstream (+x) neighbour of panel p in its streamwise grid line; none for the most
  /// upstream panel of the line.
  [[nodiscard]] std::optional<std::size_t> upstream_neighbour(std::size_t p) const;

  /// Collocation point P0 of the free-surface row of panel p [m], on z = 0 (§5.3). Shift 0: the
  /// centroid. Shift 1: the centroid of the upstream neighbour; for the most upstream panel of a
  /// line, the centroid moved one own streamwise length ahead of the grid.
  [[nodiscard]] Vec3 collocation_point(std::size_t p) const;
  /// collocation_point of every panel, in panel order.
  [[nodiscard]] std::vector<Vec3> collocation_points() const;
  /// The panel that contains P0 of row p, which carries the -1/2 sigma jump of phi_z (§5.1);
  /// none when P0 lies ahead of the grid.
  [[nodiscard]] std::optional<std::size_t> collocation_panel(std::size_t p) const;

  [[nodiscard]] double ship_length() const { return ship_length_; }
  /// Nominal streamwise spacing h = L / panels_per_length [m].
  [[nodiscard]] double nominal_spacing() const { return ship_length_ / options_.panels_per_length; }
  /// Largest panel side, streamwise or transverse, over the grid [m].
  [[nodiscard]] double largest_panel_side() const { return largest_side_; }
  /// y of the first straight grid line, where the waterline rows end [m].
  [[nodiscard]] double band_half_width() const { return y_band_; }
  /// Streamwise node coordinates x_0 < ... < x_{n_streamwise} [m].
  [[nodiscard]] const std::vector<double>& x_nodes() const { return x_nodes_; }
  [[nodiscard]] const GridOptions& options() const { return options_; }

 private:
  GridOptions options_;
  mesh::PanelMesh mesh_;
  std::vector<double> x_nodes_;
  std::size_t n_streamwise_ = 0;
  std::size_t n_lines_ = 0;
  std::size_t n_waterline_rows_ = 0;
  double ship_length_ = 0.0;
  double y_band_ = 0.0;
  double largest_side_ = 0.0;
};

/// Default threshold of the resolution check: 8 panels per wavelength (the lambda/8 rule of
/// STYLE.md B.6). The 2-D analogue of §5.3 shows that the short downstream wave needs far more
/// (48-64 panels for 6-10 % amplitude error; at 16 it is mostly lost), so passing this check is
/// necessary, not sufficient.
inline constexpr double default_min_panels_per_wavelength = 8.0;

/// Wavelengths generated at encounter frequency omega and speed U, and how well the grid
/// resolves them (panels per wavelength = wavelength / largest panel side).
struct ResolutionReport {
  double radiated_wavelength = 0.0;     ///< 2 pi g / omega^2, the zero-speed ring wave [m]
  double long_downstream_wavelength = 0.0;   ///< 2 pi / k1 head-on, §5.3 (U > 0; else 0) [m]
  double short_downstream_wavelength = 0.0;  ///< 2 pi / k2 head-on, §5.3 (U > 0; else 0) [m]
  double shortest_wavelength = 0.0;     ///< the smallest of the above that exists [m]
  double panel_side = 0.0;              ///< largest panel side of the grid [m]
  double panels_per_wavelength = 0.0;   ///< shortest_wavelength / panel_side [-]
  double threshold = 0.0;               ///< the threshold checked against [-]
  std::vector<std::string> warnings;    ///< one line with the numbers when below the threshold
};

/// Head-on downstream wave numbers of the Neumann-Kelvin dispersion relation
/// (omega - U k)^2 = g k for k > 0 (§5.3): k1,2 = [(2 omega U + g) -/+ sqrt(g^2 + 4 omega U g)] / (2 U^2).
/// @param omega  encounter frequency [rad/s], > 0;  @param speed U [m/s], > 0;  @param g [m/s^2], > 0
/// @return {k1, k2} [1/m], k1 < k2
[[nodiscard]] std::pair<double, double> downstream_wavenumbers(double omega, double speed, double g);

/// The resolution check of `grid` at encounter frequency omega [rad/s] (> 0) and speed U [m/s]
/// (>= 0), gravity g [m/s^2]; warns, with the numbers, below `min_panels_per_wavelength`.
[[nodiscard]] ResolutionReport check_resolution(const FreeSurfaceGrid& grid, double omega, double speed, double g,
                                                double min_panels_per_wavelength = default_min_panels_per_wavelength);

/// tau = omega U / g must exceed 1/4 by at least this margin for the shifted-collocation
/// radiation condition: at tau <= 1/4 waves run ahead of the ship (§5.3), which the upstream
/// shift cannot represent, and just above 1/4 those roots have only just disappeared (at the
/// margin their discriminant g(g - 4 U omega) = g^2 (1 - 4 tau) is -4 % of g^2): the waves that
/// barely fail to outrun the ship pile up near the grid's upstream edge. A judgement, not a
/// derived bound.
inline constexpr double tau_margin = 0.01;

/// Stops runs the shifted-collocation radiation condition cannot treat: U > 0 and
/// tau = omega U / g > 1/4 + tau_margin are required.
/// @throws InputError naming omega, U, tau and the limit otherwise.
void require_supercritical(double omega, double speed, double g);

}  // namespace seakeep::freesurface
