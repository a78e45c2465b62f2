// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The zero-speed identities evaluated on the Rankine solver with the beach (SOURCE.md): the
/// Haskind-Newman exciting force, the asymmetry of A and B, and the damping from the energy flux
/// through a control box. Shared by the test programs of this folder and by
/// bench/frequency/zero_speed_identities_convergence.cpp. Ship frame, time factor e^{+i omega t},
/// F = (omega^2 A - i omega B) xi on the body; phi_j per unit motion (d phi_j/dn = i omega n_j).

#pragma once

#include "seakeep/core/gauss_legendre.hpp"
#include "seakeep/freesurface/beach.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/frequency/beach_grid.hpp"
#include "seakeep/frequency/rankine_solver.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <span>
#include <vector>

namespace seakeep::frequency::zero_speed {

using Complex = std::complex<double>;
inline constexpr Complex I{0.0, 1.0};
inline constexpr double pi = std::numbers::pi;
inline constexpr double deg = pi / 180.0;
inline const char* const mode_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

enum class Body { wigley, hemisphere };  // Journee's Wigley III (L = 3 m); hemisphere a = 1 m

struct Mesh {
  int length, girth;
};

inline constexpr double wigley_length = 3.0;
inline double wigley_omega(double nondimensional, double g) { return nondimensional * std::sqrt(g / wigley_length); }
inline double hemisphere_omega(double ka, double g) { return std::sqrt(ka * g / 1.0); }

inline mesh::PanelMesh hull_mesh(Body body, Mesh m) {
  if (body == Body::wigley)
    return mesh::mesh_half_breadth_hull(hull::WigleyHull(*hull::wigley_form("journee-III")),
                                        {.panels_length = m.length, .panels_girth = m.girth});
  const hull::Sphere sphere(1.0, Vec3::Zero(), hull::RevolutionPart::below_waterline);
  return mesh::mesh_body_of_revolution(sphere, {.panels_length = m.length, .panels_girth = m.girth});
}

/// One frequency: hull, beach grid (beach_grid_options), solver (panel-averaged hull rows).
struct Case {
  Environment env;
  mesh::PanelMesh hull;
  freesurface::FreeSurfaceGrid grid;
  RadiationCondition condition;
  RankineSolver solver;
  double omega;
};

inline Case make_case(Body body, Mesh m, double omega, const BeachGridSettings& settings = {},
                      RadiationCondition condition = {RadiationConditionKind::beach, 1.0, 1.0}, Environment env = {}) {
  mesh::PanelMesh hull = hull_mesh(body, m);
  const freesurface::Waterline wl = freesurface::waterline_of(hull);
  freesurface::FreeSurfaceGrid grid(wl, beach_grid_options(wl, omega, 0.0, env.g, condition, settings));
  RankineSolver solver(hull, grid, 0.0, env, Vec3::Zero(), ForceForm::pressure, condition,
                       HullCollocation::panel_average);
  return Case{env, std::move(hull), std::move(grid), condition, std::move(solver), omega};
}

// ----------------------------------------------------------------------------------------------
// Haskind-Newman. phi_7 and psi_k = phi_k / (i omega) (d psi_k/dn = n_k) obey the same free-surface
// condition, beach included, and both vanish far away, so Green's second identity over the hull
// gives int phi_7 n_k dS = int psi_k d phi_7/dn dS = -int psi_k d phi0/dn dS. With
// X_k = rho i omega int (phi0 + phi_7) n_k dS:
//   X_k = rho int_S (phi0 d phi_k/dn - phi_k d phi0/dn) dS = X_k^FK - rho int_S phi_k d phi0/dn dS.

struct HullSample {
  Vec3 x, n;
  double area;
  std::array<double, 6> nk;  // generalized normals about O
};

/// Both halves of the hull: the stored port panels' centroids, then their mirror images.
inline std::vector<HullSample> hull_samples(const mesh::PanelMesh& hull) {
  std::vector<HullSample> out;
  for (int side = 0; side < 2; ++side)
    for (const auto& p : hull.panels()) {
      Vec3 x = p.centroid(), n = p.normal();
      if (side == 1) {
        x.y() = -x.y();
        n.y() = -n.y();
      }
      const Vec3 r = x.cross(n);
      out.push_back({x, n, p.area(), {n.x(), n.y(), n.z(), r.x(), r.y(), r.z()}});
    }
  return out;
}

/// The incident wave of equation sheet §1 at U = 0 (s = +1, omega0 = omega), written out here
/// so that the test does not lean on the solver's own.
struct Wave {
  double k, beta, omega, g;
  [[nodiscard]] Complex phi(const Vec3& x) const {
    return I * g / omega * std::exp(k * x.z()) * std::exp(-I * k * (x.x() * std::cos(beta) + x.y() * std::sin(beta)));
  }
  [[nodiscard]] Complex dn(const Vec3& x, const Vec3& n) const {
    return k * phi(x) * (n.z() - I * (n.x() * std::cos(beta) + n.y() * std::sin(beta)));
  }
};

struct Haskind {
  double beta = 0.0;
  results::Vector6c direct;      ///< X of solve(): Froude-Krylov + diffraction
  results::Vector6c radiation;   ///< Froude-Krylov + the scattering part from the radiation potentials
  results::Vector6c wrong_sign;  ///< the same with the scattering part's sign reversed
  results::Vector6c fk_ours, fk_solver;
};

// ----------------------------------------------------------------------------------------------
// Energy. The mean power put into the fluid, (1/2) omega^2 b_jj |xi|^2, leaves through a control
// surface S_c around the body: with p = -rho i omega phi and the velocity d phi/dn out of S_c,
// E = (1/2) Re int p conj(d phi/dn) dS = (rho omega / 2) int Im(phi conj(d phi/dn)) dS, so
// b_jj = 2 E / omega^2 at unit amplitude. S_c: a vertical box whose faces lie on centroid lines
// of the free-surface grid (normal derivatives never on a panel edge), a fraction of the way
// from the hull (the waterline band, transversely) to the beach's inner edge, from z = 0 to
// infinite depth (the bottom's flux vanishes like e^{2kz}). Vertically t = e^{2kz} makes the
// far-field integrand constant: Gauss-Legendre in t on (0, 1).

struct BoxQuadrature {
  double fraction = 0.5;         ///< of the way from the hull to the beach
  std::size_t vertical = 10;     ///< Gauss points in t = e^{2kz}
  double per_wavelength = 12.0;  ///< Gauss points per wavelength along the faces (at least 16 a face)
};

struct ControlBox {
  double x_aft = 0.0, x_fore = 0.0, y_side = 0.0;
  bool undamped = true;  ///< no panel inside the box has beach damping
  std::vector<Vec3> points, normals;
  std::vector<double> weights;
};

inline double nearest(const std::vector<double>& centres, double target) {
  return *std::min_element(centres.begin(), centres.end(),
                           [&](double a, double b) { return std::abs(a - target) < std::abs(b - target); });
}

/// The port half of the box (the integrand of one mode is y-even for either parity: double it).
inline ControlBox control_box(const Case& c, const BoxQuadrature& q) {
  const auto& g = c.grid;
  const double width = beach_width_at(c.condition, c.omega, 0.0, c.env.g, g.ship_length());
  const double k = c.omega * c.omega / c.env.g;
  const double lambda = 2 * pi / k;
  const auto& xn = g.x_nodes();
  std::vector<double> xc, yc;
  for (std::size_t i = 0; i + 1 < xn.size(); ++i) xc.push_back(0.5 * (xn[i] + xn[i + 1]));
  for (std::size_t line = g.n_waterline_rows(); line < g.n_lines(); ++line)
    yc.push_back(g.mesh().panel(g.index(0, line)).centroid().y());
  const double y_edge = g.options().side * g.ship_length();
  const double hull_aft = -0.5 * g.ship_length(), hull_fore = 0.5 * g.ship_length();
  ControlBox box;
  box.x_aft = nearest(xc, hull_aft + q.fraction * (xn.front() + width - hull_aft));
  box.x_fore = nearest(xc, hull_fore + q.fraction * (xn.back() - width - hull_fore));
  box.y_side = nearest(yc, g.band_half_width() + q.fraction * (y_edge - width - g.band_half_width()));
  const Eigen::VectorXd nu = freesurface::beach_profile(g, width, c.condition.beach_strength * c.omega);
  for (std::size_t p = 0; p < g.n_panels(); ++p) {
    const Vec3 x = g.mesh().panel(p).centroid();
    if (x.x() > box.x_aft && x.x() < box.x_fore && x.y() < box.y_side && nu(static_cast<Eigen::Index>(p)) != 0.0)
      box.undamped = false;
  }
  const GaussLegendreRule vertical = gauss_legendre(q.vertical);
  const auto face = [&](const Vec3& start, const Vec3& end, const Vec3& normal) {
    const double length = (end - start).norm();
    const auto n = static_cast<std::size_t>(std::max(16.0, std::ceil(q.per_wavelength * length / lambda)));
    const GaussLegendreRule along = gauss_legendre(n);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t v = 0; v < q.vertical; ++v) {
        const double s = 0.5 * (1.0 + along.x[a]), t = 0.5 * (1.0 + vertical.x[v]);
        Vec3 p = start + s * (end - start);
        p.z() = std::log(t) / (2 * k);
        box.points.push_back(p);
        box.normals.push_back(normal);
        box.weights.push_back(0.5 * along.w[a] * length * 0.5 * vertical.w[v] / (2 * k * t));  // dz = dt / (2 k t)
      }
  };
  face({box.x_fore, 0.0, 0.0}, {box.x_fore, box.y_side, 0.0}, Vec3::UnitX());
  face({box.x_aft, box.y_side, 0.0}, {box.x_fore, box.y_side, 0.0}, Vec3::UnitY());
  face({box.x_aft, 0.0, 0.0}, {box.x_aft, box.y_side, 0.0}, -Vec3::UnitX());
  return box;
}

// ----------------------------------------------------------------------------------------------

/// Everything the identities need at one frequency, from one solve() and one field_at().
struct Evaluation {
  FrequencyResult result;            ///< A, B and X of every heading
  std::vector<Haskind> haskind;      ///< per heading
  ControlBox box;
  std::array<double, 6> flux_damping{};  ///< b_jj from the energy flux, every mode
};

inline Evaluation evaluate(const Case& c, std::span<const double> headings, const BoxQuadrature& q = {}) {
  const double omega = c.omega;
  std::vector<IncidentWave> waves;
  for (const double beta : headings) waves.push_back(incident_wave_at_encounter(omega, 0.0, beta, c.env.g));
  Evaluation e;
  e.result = c.solver.solve(omega, waves);
  e.box = control_box(c, q);
  const auto samples = hull_samples(c.hull);
  std::vector<Vec3> points;
  for (const auto& s : samples) points.push_back(s.x);
  points.insert(points.end(), e.box.points.begin(), e.box.points.end());
  const FieldSamples field = c.solver.field_at(omega, points);
  for (std::size_t w = 0; w < waves.size(); ++w) {
    const Wave wave{waves[w].wave_number, headings[w], omega, c.env.g};
    Haskind h;
    h.beta = headings[w];
    h.direct = e.result.excitation[w];
    h.fk_solver = e.result.froude_krylov[w];
    h.fk_ours.setZero();
    results::Vector6c scattering = results::Vector6c::Zero();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& s = samples[i];
      const Complex phi0 = wave.phi(s.x), dphi0 = wave.dn(s.x, s.n);
      for (int k = 0; k < 6; ++k) {
        // phi0 d phi_k/dn = i omega n_k phi0 gives the Froude-Krylov force.
        h.fk_ours(k) += c.env.rho * s.area * I * omega * s.nk[static_cast<std::size_t>(k)] * phi0;
        scattering(k) -= c.env.rho * s.area * field.phi(static_cast<Eigen::Index>(i), k) * dphi0;
      }
    }
    h.radiation = h.fk_ours + scattering;
    h.wrong_sign = h.fk_ours - scattering;
    e.haskind.push_back(h);
  }
  const auto offset = static_cast<Eigen::Index>(samples.size());
  for (int j = 0; j < 6; ++j) {
    double flux = 0.0;
    for (std::size_t p = 0; p < e.box.points.size(); ++p) {
      const auto r = offset + static_cast<Eigen::Index>(p);
      const Complex dn = e.box.normals[p].x() * field.grad[0](r, j) + e.box.normals[p].y() * field.grad[1](r, j);
      flux += e.box.weights[p] * std::imag(field.phi(r, j) * std::conj(dn));
    }
    const double power = 2.0 * 0.5 * c.env.rho * omega * flux;  // both halves
    e.flux_damping[static_cast<std::size_t>(j)] = 2.0 * power / (omega * omega);
  }
  return e;
}

inline double relative(Complex a, Complex b) { return std::abs(a - b) / std::abs(b); }

/// |T_kj - T_jk| / sqrt(|T_kk T_jj|) (bounded by 2 for B, positive semi-definite).
inline double asymmetry(const Eigen::MatrixXd& m, int k, int j) {
  return std::abs(m(k, j) - m(j, k)) / std::sqrt(std::abs(m(k, k) * m(j, j)));
}

/// Prints one line per mode of `modes`: |X|, |X7|, the error of X and of X7, and the error with
/// the opposite sign of the scattering part (the sign check); returns the error of X per mode.
inline std::array<double, 6> print_haskind(const char* label, const Haskind& h, std::span<const int> modes) {
  std::array<double, 6> err{};
  for (const int k : modes) {
    err[static_cast<std::size_t>(k)] = relative(h.radiation(k), h.direct(k));
    const Complex s_direct = h.direct(k) - h.fk_solver(k), s_rad = h.radiation(k) - h.fk_solver(k);
    std::printf("Haskind %s beta %3.0f deg %-5s: |X| %.4g, |X7| %.4g, error of X %.2f %% "
                "(of X7 %.2f %%; opposite sign %.1f %%)\n",
                label, h.beta / deg, mode_names[k], std::abs(h.direct(k)), std::abs(s_direct),
                100 * err[static_cast<std::size_t>(k)], 100 * relative(s_rad, s_direct),
                100 * relative(h.wrong_sign(k), h.direct(k)));
  }
  return err;
}

}  // namespace seakeep::frequency::zero_speed
