// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/analytic/floating_hemisphere.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/core/gauss_legendre.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace seakeep::analytic {

namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr cd I{0.0, 1.0};

// Points of the panel rule: 16-point Gauss-Legendre integrates each panel's analytic integrand
// (about one e-fold of decay and one radian of oscillation per panel) to round-off.
constexpr std::size_t panel_points = 16;
// The integrands decay like e^{-d t}; 40 e-folds (e^{-40} = 4e-18) end the range.
constexpr double decay_e_folds = 40.0;
// The log singularity of K0(tR) at t = 0 is resolved by halving panels toward 0; 2^-48 of the
// first panel leaves a neglected piece below 1e-13.
constexpr int graded_panels = 48;

const GaussLegendreRule& panel_rule() {
  static const GaussLegendreRule rule = gauss_legendre(panel_points);
  return rule;
}

// Sum of f over [lo, hi] by the panel rule.
template <class F>
double integrate_panel(const F& f, double lo, double hi) {
  const auto& rule = panel_rule();
  const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
  double s = 0.0;
  for (std::size_t i = 0; i < rule.x.size(); ++i) s += rule.w[i] * f(mid + half * rule.x[i]);
  return s * half;
}

// Sum of f over [lo, hi] in panels no wider than width.
template <class F>
double integrate_panels(const F& f, double lo, double hi, double width) {
  const auto n = static_cast<int>(std::ceil((hi - lo) / width));
  const double h = (hi - lo) / n;
  double s = 0.0;
  for (int p = 0; p < n; ++p) s += integrate_panel(f, lo + p * h, lo + (p + 1) * h);
  return s;
}

double bessel_j(int m, double x) { return std::cyl_bessel_j(static_cast<double>(m), x); }

// PV int_0^inf e^{kz} J_m(kR) / (k - K) dk on the real axis (z < 0): the pole is subtracted on
// [0, 2K], where PV int dk/(k - K) = 0, and the rest is integrated in panels.
double pv_real_axis(int m, double R, double z, double K) {
  const double d = -z;
  const double width = 1.0 / std::max(d, R);
  const auto g = [&](double k) { return std::exp(k * z) * bessel_j(m, k * R); };
  const double gK = g(K);
  const double near = integrate_panels([&](double k) { return (g(k) - gK) / (k - K); }, 0.0, 2.0 * K, width);
  // Beyond 2K the panels grow geometrically from the pole's distance (each no longer than its
  // distance to k = K, so the rule sees an analytic integrand) up to the decay width.
  const auto f = [&](double k) { return g(k) / (k - K); };
  const double end = 2.0 * K + decay_e_folds / d;
  double far = 0.0;
  for (double lo = 2.0 * K; lo < end;) {
    const double hi = std::min(end, lo + std::min(width, lo - K));
    far += integrate_panel(f, lo, hi);
    lo = hi;
  }
  return near + far;
}

// The same integral with the contour turned onto the imaginary k axis (R > 0). With
// J_m = (H^(1)_m + H^(2)_m)/2, H^(1) goes to k = +it and H^(2) to k = -it (both decay like
// e^{-tR}); the half residues at k = K give -pi e^{Kz} Y_m(KR), and for m = 1 the quarter
// circles around k = 0, where H^(1,2)_1(kR) ~ -+2i/(pi k R), give -1/(KR):
//   F0 = -pi e^{Kz} Y0(KR) - (2/pi) int_0^inf [K cos tz - t sin tz] K0(tR) / (t^2 + K^2) dt,
//   F1 = -pi e^{Kz} Y1(KR) - 1/(KR)
//        - (2/pi) int_0^inf [t cos tz + K sin tz] K1(tR) / (t^2 + K^2) dt.
double pv_imaginary_axis(int m, double R, double z, double K) {
  const double width = 1.0 / std::max(R, std::abs(z));
  const auto f = [&](double t) {
    const double c = std::cos(t * z), s = std::sin(t * z);
    const double num = m == 0 ? K * c - t * s : t * c + K * s;
    return num * std::cyl_bessel_k(static_cast<double>(m), t * R) / (t * t + K * K);
  };
  double integral = 0.0;
  double hi = width;
  for (int j = 0; j < graded_panels; ++j) {
    integral += integrate_panel(f, 0.5 * hi, hi);
    hi *= 0.5;
  }
  integral += integrate_panels(f, width, decay_e_folds / R, width);
  const double arcs = m == 0 ? 0.0 : -1.0 / (K * R);
  return -pi * std::exp(K * z) * std::cyl_neumann(static_cast<double>(m), K * R) + arcs -
         2.0 / pi * integral;
}

// Body-condition matrix and right-hand side at Gauss points on r = 1, mu in [0, 1].
struct Fit {
  std::vector<double> mu, w;  // nodes and weights on [0, 1]
};

// Collocation points when MultipoleOptions.n_collocation = 0: twice the unknowns and a margin.
int collocation_points(const MultipoleOptions& o) {
  return o.n_collocation > 0 ? o.n_collocation : 2 * o.n_multipoles + 16;
}

Fit make_fit(const MultipoleOptions& o) {
  const GaussLegendreRule rule = gauss_legendre(static_cast<std::size_t>(collocation_points(o)));
  Fit fit;
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    fit.mu.push_back(0.5 * (rule.x[i] + 1.0));
    fit.w.push_back(0.5 * rule.w[i]);
  }
  return fit;
}

void check_options(const MultipoleOptions& o) {
  SEAKEEP_REQUIRE(o.n_multipoles >= 0, "MultipoleOptions.n_multipoles must be >= 0, got " << o.n_multipoles);
  SEAKEEP_REQUIRE(o.n_collocation == 0 || o.n_collocation > o.n_multipoles + 1,
                  "MultipoleOptions.n_collocation must be 0 (automatic) or exceed n_multipoles + 1 = "
                      << o.n_multipoles + 1 << ", got " << o.n_collocation);
}

void check_ka(double Ka) {
  SEAKEEP_REQUIRE(std::isfinite(Ka) && Ka > 0.0, "Ka must be finite and > 0, got " << Ka);
}

// Weighted least squares for the coefficients; returns them and the RMS body-condition misfit.
template <class Matrix, class Vector>
Vector solve_fit(const Fit& fit, const Matrix& dphi_dr, const Vector& rhs, double& residual) {
  const auto m = static_cast<Eigen::Index>(fit.mu.size());
  Matrix a = dphi_dr;
  Vector b = rhs;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double s = std::sqrt(fit.w[static_cast<std::size_t>(i)]);
    a.row(i) *= s;
    b(i) *= s;
  }
  const Vector c = a.colPivHouseholderQr().solve(b);
  residual = (a * c - b).norm();  // weights sum to 1: the RMS over mu in [0, 1]
  return c;
}

}  // namespace

namespace detail {

double pv_integral(int m, double R, double z, double K, PvPath path) {
  SEAKEEP_REQUIRE(m == 0 || m == 1, "pv_integral: order must be 0 or 1, got " << m);
  SEAKEEP_REQUIRE(K > 0.0, "pv_integral: K must be > 0, got " << K);
  if (path == PvPath::real_axis) {
    SEAKEEP_REQUIRE(z < 0.0, "pv_integral on the real axis needs z < 0, got " << z);
    return pv_real_axis(m, R, z, K);
  }
  SEAKEEP_REQUIRE(R > 0.0, "pv_integral on the imaginary axis needs R > 0, got " << R);
  return pv_imaginary_axis(m, R, z, K);
}

WaveSourceField wave_source(double R, double z, double K) {
  // The real-axis integrand decays like e^{kz}, the imaginary-axis one like e^{-tR}: take the
  // faster (a decay rate >= r / sqrt 2 either way).
  const PvPath path = (z < 0.0 && -z >= R) ? PvPath::real_axis : PvPath::imaginary_axis;
  const double F0 = pv_integral(0, R, z, K, path);
  const double F1 = R > 0.0 ? pv_integral(1, R, z, K, path) : 0.0;
  const double r2 = R * R + z * z, r = std::sqrt(r2), r3 = r2 * r, r5 = r3 * r2;
  // E1 = int_0^inf e^{kz} J1(kR) dk = (1 - |z|/r)/R, written without cancellation.
  const double E1 = R / (r * (r - z));
  const double E1_over_R = 1.0 / (r * (r - z));
  const double F1_over_R = R > 0.0 ? F1 / R : 0.0;  // F1 = O(R); only its limit matters at R = 0
  const double KR = K * R, eKz = std::exp(K * z);
  const double J0 = bessel_j(0, KR), J1 = bessel_j(1, KR);
  const double J1_over_KR = KR > 0.0 ? J1 / KR : 0.5;
  WaveSourceField f;
  f.G = 2.0 / r + 2.0 * K * F0 - 2.0 * pi * I * K * eKz * J0;
  f.G_z = -2.0 * z / r3 + 2.0 * K * (1.0 / r + K * F0) - 2.0 * pi * I * K * K * eKz * J0;
  f.G_R = -2.0 * R / r3 - 2.0 * K * E1 - 2.0 * K * K * F1 + 2.0 * pi * I * K * K * eKz * J1;
  f.G_RR = -2.0 / r3 + 6.0 * R * R / r5 - 2.0 * K * (-z / r3 - E1_over_R) -
           2.0 * K * K * (1.0 / r + K * F0 - F1_over_R) + 2.0 * pi * I * K * K * K * eKz * (J0 - J1_over_KR);
  f.G_Rz = 6.0 * R * z / r5 - 2.0 * K * R / r3 - 2.0 * K * K * (E1 + K * F1) +
           2.0 * pi * I * K * K * K * eKz * J1;
  return f;
}

double heave_multipole(int n, double r, double mu, double K) {
  const auto un = static_cast<unsigned>(n);
  return std::legendre(2 * un, mu) / std::pow(r, 2 * n + 1) +
         K / (2.0 * n) * std::legendre(2 * un - 1, mu) / std::pow(r, 2 * n);
}

double surge_multipole(int n, double r, double mu, double K) {
  const auto un = static_cast<unsigned>(n);
  return std::assoc_legendre(un, 1, mu) / std::pow(r, n + 1) +
         K / (n - 1.0) * std::assoc_legendre(un - 1, 1, mu) / std::pow(r, n);
}

}  // namespace detail

HemisphereCoefficients hemisphere_heave(double Ka, const MultipoleOptions& options) {
  check_ka(Ka);
  check_options(options);
  const double K = Ka;  // lengths in units of a
  const Fit fit = make_fit(options);
  const auto m = static_cast<Eigen::Index>(fit.mu.size());
  const Eigen::Index n = options.n_multipoles + 1;
  Eigen::MatrixXcd phi(m, n), dphi(m, n);
  Eigen::VectorXcd rhs(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double mu = fit.mu[static_cast<std::size_t>(i)], s = std::sqrt(1.0 - mu * mu);
    const detail::WaveSourceField g = detail::wave_source(s, -mu, K);
    phi(i, 0) = g.G;
    dphi(i, 0) = s * g.G_R - mu * g.G_z;  // d/dr = sin(theta) d/dR + (z/r) d/dz
    for (Eigen::Index j = 1; j < n; ++j) {
      const auto jj = static_cast<int>(j);
      const auto uj = static_cast<unsigned>(j);
      phi(i, j) = detail::heave_multipole(jj, 1.0, mu, K);
      dphi(i, j) = -(2.0 * jj + 1.0) * std::legendre(2 * uj, mu) - K * std::legendre(2 * uj - 1, mu);
    }
    rhs(i) = -mu;  // n . e_z with n = e_r out of the body: z/r = -mu
  }
  HemisphereCoefficients out{};
  const Eigen::VectorXcd c = solve_fit(fit, dphi, rhs, out.boundary_residual);
  const Eigen::VectorXcd phi_body = phi * c;
  cd integral = 0.0;  // int_0^1 phi mu dmu on r = 1
  for (Eigen::Index i = 0; i < m; ++i) integral += fit.w[static_cast<std::size_t>(i)] * phi_body(i) * fit.mu[static_cast<std::size_t>(i)];
  // i omega a + b = -i omega rho int phi n_z dS = i omega rho 2 pi a^3 int_0^1 phi mu dmu.
  out.added_mass = 3.0 * integral.real();
  out.damping = -3.0 * integral.imag();
  // Far field of c0 G: -2 pi i K c0 H0^(2)(KR); eta = -(i omega/g) phi.
  out.far_field_amplitude = -2.0 * std::sqrt(2.0 * pi) * std::pow(K, 1.5) * c(0);
  return out;
}

HemisphereCoefficients hemisphere_surge(double Ka, const MultipoleOptions& options) {
  check_ka(Ka);
  check_options(options);
  const double K = Ka;
  const Fit fit = make_fit(options);
  const auto m = static_cast<Eigen::Index>(fit.mu.size());
  const Eigen::Index n = options.n_multipoles + 1;
  Eigen::MatrixXcd psi(m, n), dpsi(m, n);
  Eigen::VectorXcd rhs(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double mu = fit.mu[static_cast<std::size_t>(i)], s = std::sqrt(1.0 - mu * mu);
    const detail::WaveSourceField g = detail::wave_source(s, -mu, K);
    psi(i, 0) = g.G_R;  // dG/dx = cos(varphi) dG/dR
    dpsi(i, 0) = s * g.G_RR - mu * g.G_Rz;
    for (Eigen::Index j = 1; j < n; ++j) {
      const int order = 2 * static_cast<int>(j) + 1;
      const auto uo = static_cast<unsigned>(order);
      psi(i, j) = detail::surge_multipole(order, 1.0, mu, K);
      dpsi(i, j) = -(order + 1.0) * std::assoc_legendre(uo, 1, mu) -
                   K * order / (order - 1.0) * std::assoc_legendre(uo - 1, 1, mu);
    }
    rhs(i) = s;  // n . e_x = sin(theta) cos(varphi)
  }
  HemisphereCoefficients out{};
  const Eigen::VectorXcd c = solve_fit(fit, dpsi, rhs, out.boundary_residual);
  const Eigen::VectorXcd psi_body = psi * c;
  cd integral = 0.0;  // int_0^1 psi sin(theta) dmu on r = 1
  for (Eigen::Index i = 0; i < m; ++i) {
    const double mu = fit.mu[static_cast<std::size_t>(i)];
    integral += fit.w[static_cast<std::size_t>(i)] * psi_body(i) * std::sqrt(1.0 - mu * mu);
  }
  // i omega a + b = -i omega rho int phi n_x dS = -i omega rho pi a^3 int_0^1 psi sin(theta) dmu.
  out.added_mass = -1.5 * integral.real();
  out.damping = 1.5 * integral.imag();
  // Far field of d0 dG/dR: 2 pi i K^2 d0 H1^(2)(KR), H1^(2)(x) ~ i sqrt(2/(pi x)) e^{-i(x - pi/4)}.
  out.far_field_amplitude = 2.0 * I * std::sqrt(2.0 * pi) * std::pow(K, 2.5) * c(0);
  return out;
}

namespace {

// A limit problem: real basis functions b_j(mu) and d b_j/dr on r = 1, the body condition rhs,
// and the force weight n_j (with its sign) in a = scale * int_0^1 phi weight dmu.
template <class Basis>
HemisphereCoefficients solve_limit(const MultipoleOptions& options, const Basis& basis, bool heave) {
  check_options(options);
  const Fit fit = make_fit(options);
  const auto m = static_cast<Eigen::Index>(fit.mu.size());
  const Eigen::Index n = options.n_multipoles + 1;
  Eigen::MatrixXd phi(m, n), dphi(m, n);
  Eigen::VectorXd rhs(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double mu = fit.mu[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j) basis(static_cast<int>(j), mu, phi(i, j), dphi(i, j));
    rhs(i) = heave ? -mu : std::sqrt(1.0 - mu * mu);
  }
  HemisphereCoefficients out{};
  const Eigen::VectorXd c = solve_fit(fit, dphi, rhs, out.boundary_residual);
  const Eigen::VectorXd phi_body = phi * c;
  double integral = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double mu = fit.mu[static_cast<std::size_t>(i)];
    integral += fit.w[static_cast<std::size_t>(i)] * phi_body(i) * (heave ? mu : std::sqrt(1.0 - mu * mu));
  }
  out.added_mass = heave ? 3.0 * integral : -1.5 * integral;
  out.damping = 0.0;
  return out;
}

}  // namespace

HemisphereCoefficients hemisphere_heave_limit(FrequencyLimit limit, const MultipoleOptions& options) {
  if (limit == FrequencyLimit::zero) {
    // Even in z (phi_z = 0 on z = 0): r^{-(2j+1)} P_{2j}(mu).
    return solve_limit(options, [](int j, double mu, double& b, double& db) {
      const double p = std::legendre(2 * static_cast<unsigned>(j), mu);
      b = p;
      db = -(2.0 * j + 1.0) * p;
    }, true);
  }
  // Odd in z (phi = 0 on z = 0): r^{-(2j+2)} P_{2j+1}(mu).
  return solve_limit(options, [](int j, double mu, double& b, double& db) {
    const double p = std::legendre(2 * static_cast<unsigned>(j) + 1, mu);
    b = p;
    db = -(2.0 * j + 2.0) * p;
  }, true);
}

HemisphereCoefficients hemisphere_surge_limit(FrequencyLimit limit, const MultipoleOptions& options) {
  // zero: P^1_n(mu)/r^{n+1}, n = 1, 3, 5, ... (even in z); infinite: n = 2, 4, 6, ... (odd in z).
  const unsigned first = limit == FrequencyLimit::zero ? 1U : 2U;
  return solve_limit(options, [first](int j, double mu, double& b, double& db) {
    const unsigned order = first + 2 * static_cast<unsigned>(j);
    const double p = std::assoc_legendre(order, 1, mu);
    b = p;
    db = -(order + 1.0) * p;
  }, false);
}

}  // namespace seakeep::analytic
