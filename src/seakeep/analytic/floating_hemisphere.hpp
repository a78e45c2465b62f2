// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Added mass and damping of a floating hemisphere (radius a, centre on the calm surface) in heave
/// and surge at zero speed in deep water, by the multipole expansion of Havelock (1955, Proc. R.
/// Soc. A 231, heave) and Hulme (1982, J. Fluid Mech. 121, 443-463, heave and surge): an
/// independent semi-analytic reference for the panel codes.
///
/// Frame: origin at the centre of the hemisphere on the calm free surface, z up, fluid in z < 0.
/// r = distance from the centre, theta = angle from the downward vertical, mu = cos(theta) = -z/r,
/// R = r sin(theta) the horizontal distance, varphi the azimuth from +x. Time factor
/// Re{X e^{+i omega t}}. Deep water; free-surface condition phi_z = K phi on z = 0, K = omega^2/g.
///
/// Method. Heave: phi = c_0 G + sum_{n=1}^{N} c_n [P_{2n}(mu)/r^{2n+1} + K/(2n) P_{2n-1}(mu)/r^{2n}],
/// with G the pulsating wave source at the origin,
///   G = 2/r + 2K PV int_0^inf e^{kz} J0(kR)/(k-K) dk - 2 pi i K e^{Kz} J0(KR)
/// (outgoing waves -2 pi i K e^{Kz} H0^(2)(KR) for e^{+i omega t}). Surge: phi = cos(varphi) psi,
/// psi = d_0 dG/dR + sum_{j=1}^{N} d_j [P^1_n(mu)/r^{n+1} + K/(n-1) P^1_{n-1}(mu)/r^n], n = 2j+1.
/// Every term satisfies the free-surface condition. The principal-value integral is evaluated on
/// the real k axis where |z| >= R and, where |z| < R, after turning the contour onto the imaginary
/// k axis (Havelock's K0/K1 form), by panel-wise Gauss-Legendre to about 1e-13. The coefficients
/// solve the body condition d phi/dr = n . V on r = a in the least-squares sense over Gauss points
/// in mu in [0, 1] (weighted, i.e. an L2 fit over the wetted surface).
///
/// Nondimensional results (a = 1, unit velocity amplitude):
///   added_mass = a_jj / (rho (2/3) pi a^3),   damping = b_jj / (rho (2/3) pi a^3 omega),
/// with the hydrodynamic force F_j = -(i omega a_jj + b_jj) V_j from p = -rho i omega phi.

#pragma once

#include <complex>

namespace seakeep::analytic {

/// Truncation and quadrature of the multipole solution.
/// The body condition has a corner at the waterline, so the expansion converges algebraically:
/// the coefficients' error falls like N^-3 (about 8x per doubling of N, bench/results/
/// hemisphere_multipole.txt). N = 64 leaves < 3e-7 against N = 256 (measured at Ka = 0.1, 1, 3).
struct MultipoleOptions {
  int n_multipoles = 64;  ///< N, multipoles besides the wave source (heave) or wave dipole (surge), >= 0
  /// Gauss points in mu on [0, 1] for the least-squares fit, > N + 1; 0 picks 2N + 16 (more
  /// changes the coefficients by < 1e-10).
  int n_collocation = 0;
};

/// Nondimensional radiation coefficients of the floating hemisphere for one mode.
struct HemisphereCoefficients {
  double added_mass;  ///< a_jj / (rho (2/3) pi a^3) [-]
  double damping;     ///< b_jj / (rho (2/3) pi a^3 omega) [-], >= 0
  /// Far-field wave: eta(R, varphi) -> (V/omega) * far_field_amplitude * sqrt(a/R)
  /// * exp(-i (K R - pi/4)) * Theta(varphi) as K R -> inf, with Theta = 1 (heave) or cos(varphi)
  /// (surge), for unit velocity amplitude V [m/s]. Dimensionless. The radiated energy flux gives
  /// damping = (3/2) |A|^2 / (Ka)^2 (heave) and (3/4) |A|^2 / (Ka)^2 (surge).
  std::complex<double> far_field_amplitude{};
  /// RMS misfit of the body condition d phi/dr = n . V over the wetted surface [-], a
  /// truncation-error indicator.
  double boundary_residual{};
};

/// The two frequency limits in which the free-surface condition becomes a plain one.
enum class FrequencyLimit {
  zero,     ///< K a -> 0: phi_z = 0 on z = 0 (rigid lid); damping 0
  infinite  ///< K a -> inf: phi = 0 on z = 0; damping 0
};

/// Heave (unit velocity +z) of the floating hemisphere.
/// @param Ka  nondimensional wave number K a = omega^2 a / g [-], > 0 and finite
/// @throws InputError for Ka <= 0, non-finite Ka, or options out of range.
[[nodiscard]] HemisphereCoefficients hemisphere_heave(double Ka, const MultipoleOptions& options = {});

/// Surge (unit velocity +x) of the floating hemisphere; same normalisation as heave.
/// @param Ka  nondimensional wave number K a [-], > 0 and finite
/// @throws InputError for Ka <= 0, non-finite Ka, or options out of range.
[[nodiscard]] HemisphereCoefficients hemisphere_surge(double Ka, const MultipoleOptions& options = {});

/// Heave in a frequency limit, solved directly with the limit's own basis (no wave source):
/// zero: r^{-(2n+1)} P_{2n}(mu), n >= 0; infinite: r^{-2n} P_{2n-1}(mu), n >= 1 (exact: 1/2).
[[nodiscard]] HemisphereCoefficients hemisphere_heave_limit(FrequencyLimit limit,
                                                            const MultipoleOptions& options = {});

/// Surge in a frequency limit: zero: r^{-(n+1)} P^1_n(mu), n odd (exact: 1/2); infinite:
/// r^{-(n+1)} P^1_n(mu), n even >= 2.
[[nodiscard]] HemisphereCoefficients hemisphere_surge_limit(FrequencyLimit limit,
                                                            const MultipoleOptions& options = {});

namespace detail {

/// The wave source G (above) and its derivatives at (R, z), in units of a, for wave number K.
struct WaveSourceField {
  std::complex<double> G, G_R, G_z, G_RR, G_Rz;
};

/// Evaluates the wave source of the header comment at R > 0 or z < 0 (r > 0); valid also for small
/// z > 0 with |z| < R (the analytic continuation of the imaginary-axis form), which the
/// free-surface tests use for central differences across z = 0.
[[nodiscard]] WaveSourceField wave_source(double R, double z, double K);

/// F_m(R, z) = PV int_0^inf e^{kz} J_m(kR) / (k - K) dk, m = 0 or 1, by the chosen representation
/// (real_axis: needs z < 0; imaginary_axis: needs R > 0). Exposed so that tests can compare both.
enum class PvPath { real_axis, imaginary_axis };
[[nodiscard]] double pv_integral(int m, double R, double z, double K, PvPath path);

/// The heave multipole P_{2n}(mu)/r^{2n+1} + K/(2n) P_{2n-1}(mu)/r^{2n} (n >= 1) at (r, mu).
[[nodiscard]] double heave_multipole(int n, double r, double mu, double K);

/// The surge multipole (without cos varphi) P^1_n(mu)/r^{n+1} + K/(n-1) P^1_{n-1}(mu)/r^n, n odd >= 3.
[[nodiscard]] double surge_multipole(int n, double r, double mu, double K);

}  // namespace detail

}  // namespace seakeep::analytic
