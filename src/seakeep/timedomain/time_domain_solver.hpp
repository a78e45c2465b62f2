// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Time-domain linear Rankine panel solver, Neumann-Kelvin (issue 7; equation sheet §6 with errata
/// E6-E8; theory/4 §1.6, the thesis's Runge-Kutta scheme), or about the double-body flow
/// (SolverOptions::double_body, equation sheet §2.1; the NK equations below are its W = -U x-hat case). Constant sources on the port half of the
/// hull (one y-parity per solver) and on a free-surface grid collocated at its own centroids
/// (no shift: the initial-value problem needs no radiation condition, the beach absorbs).
///
/// State: phi and eta at the free-surface centroids. At each stage, with the stream U(t) and a
/// forced mode q(t):
///   A sigma     = [U n1 + q_dot n_j + q m_j ; phi]            (hull: impermeability; FS: Dirichlet)
///   phi_t       = U phi_x - g eta                              (dynamic condition)
///   eta_t       = phi_z + U eta_x - 2 nu eta + (nu^2 / g) phi  (kinematic condition, beach)
/// with phi_z = K1z sigma and phi_x, eta_x by SurfaceDerivatives, and for the pressure
///   A sigma_dot = [U_t n1 + q_ddot n_j + q_dot m_j + q U_t m_j / U ; phi_t].
/// m_j of the uniform stream: m5 = U n3, m6 = -U n2. The matrix A = [n.K1 ; K0] depends on
/// neither time nor U: it is factored once, and P = K1z_FS A^-1 (with K1y A^-1 on the line beside
/// the hull for the differences, or K1x, K2xx for the panel derivatives) and the force rows are
/// formed once, so a stage costs n_fs N multiply-adds per
/// problem plus the sparse differences, and all problems of a run advance together as the
/// columns of one product.
///
/// Force (pressure without hydrostatics): F_k = -int p n_k dS, p = -rho (phi_t - U phi_x) on the
/// mean hull (fluid side), both halves; wave resistance R_w = -F_1.
///
/// Frame: ship frame (x to the bow, y to port, z up), stream -U x-hat, moments about
/// reference_point. Units: SI.

#pragma once

#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/core/environment.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/freesurface/surface_differences.hpp"
#include "seakeep/influence/image_sets.hpp"
#include "seakeep/mesh/panel_mesh.hpp"
#include "seakeep/freesurface/beach.hpp"
#include "seakeep/timedomain/histories.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <cmath>
#include <numbers>
#include <functional>
#include <iosfwd>
#include <span>
#include <utility>
#include <vector>


namespace seakeep::timedomain {

using Vec3 = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The explicit integrators (theory/4 §1.6: the thesis's coefficients are Heun's, not the
/// midpoint rule printed above them).
enum class Scheme {
  rk4,   ///< classical 4th-order Runge-Kutta (stable for |lambda dt| up to 2.8 on the imaginary axis)
  heun,  ///< the thesis's 2nd-order scheme (weakly unstable for undamped modes: |R(iy)|^2 = 1 + y^4/4)
};

/// How the free-surface conditions get the horizontal derivatives phi_x and eta_x.
enum class SurfaceDerivatives {
  /// Fourth-order differences of the state along the grid lines (freesurface/surface_differences),
  /// with the state held at rest on the inflow (upstream) edge.
  finite_difference,
  /// The in-plane derivative of the source sheet, K1x A^-1, for both. Stable with the beach, but
  /// first-order accurate only: at panel Froude numbers U/sqrt(g h) near 1 the ship's stationary
  /// waves do not form (docs/theory/timedomain.md).
  panel,
  /// The thesis's: phi_x from the sheet and eta_x = -(phi_tx - U phi_xx) / g from the x-derivative
  /// of the dynamic condition. It differs from `panel` by (U/g)(K_xx - K_x K_x) phi, which has a
  /// real eigenvalue of about 1.3 U/h at the inflow edge, beach or not: kept to show it.
  thesis,
};

struct SolverOptions {
  freesurface::BeachOptions beach;
  SurfaceDerivatives derivatives = SurfaceDerivatives::finite_difference;
  /// The double-body linearization (equation sheet §2.1) when set: the base flow of this solution
  /// (at any U_B > 0), scaled to the stream U(t) of each problem (W, Phi_zz and m_j linear in U,
  /// grad W^2 quadratic). On z = 0:
  ///   phi_t = -(u phi_x + v phi_y) - g eta,
  ///   eta_t = phi_z + (d_x W^2 phi_x + d_y W^2 phi_y) / (2 g) - (u eta_x + v eta_y) + Phi_zz eta,
  /// on the hull the m_j of the double-body flow (by `m_terms`), and the pressure
  /// -rho (phi_t + W . grad phi). d_x by the differences, d_y from the sheet (K1y A^-1; the
  /// y-terms carry v, small beside a slender hull). Forced motions only (the steady problem's
  /// forcing is not implemented) and SurfaceDerivatives::finite_difference only. Used in the
  /// constructor only. nullptr: Neumann-Kelvin.
  const baseflow::DoubleBodyFlow* double_body = nullptr;
  baseflow::MTermMethod m_terms = baseflow::MTermMethod::surface_fit;  ///< double body: how m_j is computed
};

/// One problem of a run: the stream and at most one forced mode. All problems of a run share the
/// solver's y-parity and time step.
struct Problem {
  SpeedHistory stream;              ///< U(t) of the free-surface condition
  bool steady_disturbance = false;  ///< hull condition includes U(t) n1: the ship's own steady wave (resistance)
  int mode = -1;                    ///< forced mode 0..5 (surge..yaw), of the solver's parity; -1 none
  std::function<Sample(double)> motion;  ///< q(t) of the forced mode [m or rad]
  Eigen::VectorXd initial_potential;     ///< phi at the FS centroids at t = 0 (empty: rest)
};

/// The radiation problem: `motion` (anything with Sample at(double t), e.g. HarmonicMotion or
/// GaussianPulse) of `mode` (0..5) in the steady stream at `speed` [m/s].
template <class Motion>
[[nodiscard]] Problem forced_motion(double speed, int mode, const Motion& motion) {
  Problem p;
  p.stream = {.speed = speed, .ramp_time = 0.0};
  p.mode = mode;
  p.motion = [motion](double t) { return motion.at(t); };
  return p;
}

/// The ship's own steady wave (the wave resistance): the stream U(t) in the hull condition too,
/// from `initial_potential` (empty: rest).
[[nodiscard]] inline Problem steady_advance(SpeedHistory stream, Eigen::VectorXd initial_potential = {}) {
  Problem p;
  p.stream = stream;
  p.steady_disturbance = true;
  p.initial_potential = std::move(initial_potential);
  return p;
}

/// A time step inside RK4's stability bound for the shortest wave a grid of panel size h [m]
/// resolves: |lambda dt| = 2 (the bound on the imaginary axis is 2.8) with
/// lambda = U k + sqrt(g k), k = pi / h.
[[nodiscard]] inline double rk4_time_step(double panel_size, double speed, double g) {
  const double k = std::numbers::pi / panel_size;
  return 2.0 / (speed * k + std::sqrt(g * k));
}

struct RunOptions {
  double time_step = 0.0;  ///< [s] > 0
  double duration = 0.0;   ///< [s] > 0 (rounded up to whole steps)
  Scheme scheme = Scheme::rk4;
  std::size_t snapshot_every = 0;  ///< keep eta every so many steps (0: none)
  std::ostream* progress = nullptr;  ///< one line per 10 % of the steps
};

/// The force histories of a run, at t_n = n dt, n = 0..n_steps.
struct History {
  std::vector<double> time;                  ///< [s]
  std::vector<std::vector<Vector6d>> force;  ///< [problem][n]: F_1..F_6 [N, N m]; the other parity's entries are 0
  std::vector<double> snapshot_time;         ///< [s]
  std::vector<Eigen::MatrixXd> snapshot_eta;  ///< n_fs x n_problems per snapshot [m]
  double seconds_stepping = 0.0;             ///< wall clock of the time loop
};

/// The thesis's shorter start (theory/4 §1.7): phi = phi_B, the double-body perturbation
/// potential of `flow` scaled to speed U [m/s], at the centroids of `grid` (eta = 0: the
/// double-body flow has a flat z = 0).
[[nodiscard]] Eigen::VectorXd double_body_initial_potential(const baseflow::DoubleBodyFlow& flow,
                                                            const freesurface::FreeSurfaceGrid& grid, double speed);

class TimeDomainSolver {
 public:
  /// Builds the blocks and factors the matrix for `hull` (port half, Symmetry::port_starboard,
  /// below z = 0) and `grid` (collocation_shift 0) with the images of `parity` (even: surge,
  /// heave, pitch and the steady disturbance; odd: sway, roll, yaw).
  /// @throws InputError for a hull without port/starboard symmetry, a grid with a collocation
  ///         shift, YReflection::none, or bad beach options.
  TimeDomainSolver(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                   influence::YReflection parity, Environment environment = {},
                   Vec3 reference_point = Vec3::Zero(), SolverOptions options = {});

  /// Integrates the problems from t = 0.
  /// @throws InputError for a non-positive step or duration, a mode of the other parity, a steady
  ///         disturbance in the odd parity, a missing motion, or an initial potential of the
  ///         wrong size; ConvergenceError when the state blows up (naming the step and time).
  [[nodiscard]] History run(std::span<const Problem> problems, const RunOptions& options) const;

  [[nodiscard]] std::size_t n_unknowns() const { return n_hull_ + n_fs_; }
  [[nodiscard]] std::size_t n_hull() const { return n_hull_; }
  [[nodiscard]] std::size_t n_free_surface() const { return n_fs_; }
  [[nodiscard]] const Eigen::VectorXd& damping() const { return nu_; }
  /// Wall clock of the influence blocks, of the factorization, and of forming P and the force rows.
  [[nodiscard]] double build_seconds() const { return build_seconds_; }
  [[nodiscard]] double factor_seconds() const { return factor_seconds_; }
  [[nodiscard]] double precompute_seconds() const { return precompute_seconds_; }

  /// The right-hand side of the state equations at time t: phi_t and eta_t (n_fs x n_problems)
  /// for the states phi, eta (one column per problem), and the force F of each problem when
  /// `force` is set. The run's stages call it; tests and studies use it for the linear operator.
  void rates(std::span<const Problem> problems, double t, const Eigen::MatrixXd& phi, const Eigen::MatrixXd& eta,
             Eigen::MatrixXd& phi_t, Eigen::MatrixXd& eta_t, std::vector<Vector6d>* force = nullptr) const;

 private:

  std::size_t n_hull_ = 0;
  std::size_t n_fs_ = 0;
  SurfaceDerivatives derivatives_ = SurfaceDerivatives::finite_difference;
  std::array<int, 3> modes_{};
  double parity_sign_ = 1.0;
  Environment env_;
  Eigen::MatrixXd normals_;  // n_hull x 6: n_j
  Eigen::MatrixXd m_unit_;   // n_hull x 6: m_j of the stream at U = 1
  Eigen::VectorXd nu_;       // n_fs beach damping
  Eigen::MatrixXd pt_;       // P^T, columns: phi_z at the FS centroids, then phi_y beside the hull (differences)
                             // or phi_x (, phi_xx) at the FS centroids (panel, thesis)
  Eigen::SparseMatrix<double> dx_;  // finite_difference: d/dx on the grid
  Eigen::VectorXd interior_;        // finite_difference: 0 on the inflow edge, 1 elsewhere
  std::vector<freesurface::LineSlope> beside_hull_;  // finite_difference: rows corrected by the sheet's d_y
  Eigen::MatrixXd force_t_;  // N x 6: force rows^T: [rho w^T K0_B, rho w^T (w_B . K1_B)] A^-1, the parity's 3 modes
                             // (w = 2 n_k dS; w_B the base flow at U = 1: -x-hat for Neumann-Kelvin)
  // Double body: the base flow on z = 0 at U = 1 (u, v, Phi_zz at the centroids; d(W^2) / 2g),
  // and where P^T's d_y columns over all centroids start (empty / 0 for Neumann-Kelvin).
  Eigen::VectorXd u_unit_, v_unit_, phi_zz_unit_, dx_w2_unit_, dy_w2_unit_;
  Eigen::Index dy_column_ = 0;
  double build_seconds_ = 0.0;
  double factor_seconds_ = 0.0;
  double precompute_seconds_ = 0.0;
};

}  // namespace seakeep::timedomain
