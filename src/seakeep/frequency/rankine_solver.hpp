// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Frequency-domain forward-speed Rankine panel solver (issue 4; equation sheet §2.2-§2.4, §3,
/// §4.2, §5), for the Neumann-Kelvin and the double-body linearization. Constant sources on the
/// port half of the hull (centroid collocation, as the thesis) and on the free-surface grid
/// (collocation shifted one panel upstream, §5.3). Per parity, the columns are [hull panels,
/// free-surface panels] with y-even images (surge, heave, pitch) or y-odd images (sway, roll,
/// yaw); the rows are
///   hull row i : n_i . K1 sigma = i omega n_j + m_j (j = 1..6)  |  -d phi0/dn (diffraction)
///   FS row i   : [g K1z + c0 K0 + cx K1x + cy K1y + u^2 K2xx + 2uv K2xy + v^2 K2yy] sigma
///                = 0 (radiation)  |  -L_omega[phi0](P0) (diffraction, sign of erratum E1)
///   c0 = -omega^2 - i omega Phi_zz,  cx = (2 i omega - Phi_zz) u + d_x W^2,  cy = (2 i omega - Phi_zz) v + d_y W^2,
/// everything at the collocation points P0 (the -1/2 sigma jump of phi_z comes with
/// PlaneSide::negative). The K blocks depend on geometry only: they are built once, in the
/// constructor, and every frequency and heading reuses them; one complex LU per parity and
/// frequency serves the three radiation modes and the parity's part of every incident wave
/// (the incident wave split into its y-even and y-odd parts).
///
/// Forces (§4.2): T_kj = rho int (i omega phi_j + W . grad phi_j) n_k dS = omega^2 A_kj - i omega B_kj
/// and X_k = rho int [i omega (phi0 + phi7) + W . grad (phi0 + phi7)] n_k dS, one point per panel,
/// the fluid-side gradient; or Tuck's form (ForceForm::tuck). Wave elevation (§2.4)
/// eta = -(i omega phi + W . grad phi) / g at the free-surface panel centroids.
///
/// Frame: ship frame (x to the bow, y to port, z up), moments about reference_point (on z = 0),
/// time factor e^{+i omega t}. Units: SI.

#pragma once

#include "seakeep/core/environment.hpp"
#include "seakeep/freesurface/beach.hpp"
#include "seakeep/freesurface/free_surface_flow.hpp"
#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/mesh/panel_mesh.hpp"
#include "seakeep/resistance/near_field_resistance.hpp"
#include "seakeep/results/excitation_table.hpp"
#include "seakeep/results/radiation_table.hpp"
#include "seakeep/results/types.hpp"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace seakeep::influence {
enum class Quantity;
}  // namespace seakeep::influence

namespace seakeep::baseflow {
class DoubleBodyFlow;
enum class MTermMethod;
}  // namespace seakeep::baseflow

namespace seakeep::frequency {

using Vec3 = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The free-surface condition imposed on the free-surface rows.
enum class SurfaceCondition {
  linearized,          ///< L_omega[phi] = 0 of §2.2 (needs tau > 1/4)
  rigid_lid,           ///< phi_z = 0: the omega -> 0 limit at U = 0
  infinite_frequency,  ///< phi = 0: the omega -> infinity limit at any U
};

/// How the free-surface rows make the waves leave the grid (docs/theory/zero-speed.md).
enum class RadiationConditionKind {
  /// The thesis's: collocation points shifted one panel upstream (grid collocation_shift = 1).
  /// Needs tau = omega U / g > 1/4 + tau_margin: no wave may run ahead of the ship.
  shifted_collocation,
  /// Collocation at the centroids (grid collocation_shift = 0) and a numerical beach on the
  /// outer grid (freesurface/beach.hpp): i omega -> i omega + nu(x) in the free-surface rows,
  /// (i omega + nu - U d/dx)^2 phi + g phi_z = 0, for the radiated and the scattered waves (the
  /// incident wave is not damped). Any tau >= 0, zero speed included.
  beach,
};

/// How the beach rows take the x-derivatives phi_x and phi_xx at forward speed.
enum class SurfaceDerivative {
  /// The in-plane derivatives of the source sheet, K1x and K2xx at the centroids (first-order
  /// accurate: -9 % at k h = 0.4).
  sheet,
  /// Fourth-order differences of the centroid values along the grid lines, as the time-domain
  /// solver (frequency/difference_blocks.hpp): the rows are the time domain's semi-discrete
  /// conditions at e^{i omega t}. Neumann-Kelvin and the dense path only.
  differences,
};

/// The radiation condition and, for the beach, its zone: width in the longest generated
/// wavelength (2 pi g / omega^2 at U = 0, the long downstream wave 2 pi / k1 at U > 0) and peak
/// nu_max = strength omega. A wave crossing the quadratic zone of width W = lambda once is damped
/// by about exp(-(4 pi / 3) strength) (1.5 % at strength 1).
struct RadiationCondition {
  RadiationConditionKind kind = RadiationConditionKind::shifted_collocation;
  double beach_width = 1.0;     ///< [longest wavelengths], > 0
  double beach_strength = 1.0;  ///< nu_max / omega [-], > 0
  /// At U > 0 the longest wavelength the zone is sized for, in ship lengths: as omega -> 0 at
  /// speed the long wave 2 pi / k1 grows without bound (following seas meet omega -> 0 near
  /// lambda = 2 pi U^2 / g) while its share of the radiated energy vanishes; longer waves are
  /// damped less (docs/theory/zero-speed.md). At zero speed the ring wave carries all the
  /// damping: no cap.
  double wavelength_cap = 4.0;
  SurfaceDerivative derivative = SurfaceDerivative::sheet;  ///< beach only, at U > 0
};

/// How the solver solves its linear systems (docs/theory/fast-solvers.md).
enum class LinearSolverKind {
  /// dense_lu up to LinearSolverOptions::automatic_limit unknowns, compressed above.
  automatic,
  /// Dense influence blocks and one LAPACK LU per parity and frequency: O(N^2) memory, O(N^3) time.
  dense_lu,
  /// Hierarchical matrices (ACA, hmatrix/hmatrix.hpp) applied matrix-free and GMRES with a
  /// block-Jacobi preconditioner (linalg/): about O(N log N) memory and time per iteration.
  compressed,
};

/// The preconditioner of the compressed path's GMRES (chosen by measurement:
/// docs/theory/fast-solvers.md).
enum class Preconditioner {
  /// Exact diagonal blocks of clusters of preconditioner_block panels.
  block_jacobi,
  /// Sparse LU (Eigen::SparseLU) of the system restricted to pairs of panels within
  /// near_field_radius panel diameters: the local part of the free-surface operator (U^2 K2xx,
  /// g K1z), whose spectrum grows as 1/h and defeats block Jacobi on fine grids.
  near_field_lu,
  /// The same near field, factored incompletely (Eigen::IncompleteLUT, Saad's ILUT).
  near_field_ilut,
};

struct LinearSolverOptions {
  LinearSolverKind kind = LinearSolverKind::automatic;
  std::size_t automatic_limit = 6000;  ///< unknowns above which `automatic` compresses
  double compression_tolerance = 1e-6; ///< relative ACA error of each far-field block
  /// The compressed blocks are stored in float (products in double) when compression_tolerance
  /// is at least this: their rounding, 2^-24 = 6e-8 relative per entry, then stays below a
  /// sixteenth of the compression error, and the products read half the memory.
  static constexpr double single_precision_tolerance = 1e-6;
  [[nodiscard]] bool single_precision_blocks() const { return compression_tolerance >= single_precision_tolerance; }
  double eta = 2.0;                    ///< admissibility min(diam) <= eta dist
  std::size_t leaf_size = 64;          ///< panels (points) per cluster-tree leaf
  double gmres_tolerance = 1e-8;       ///< relative residual of each right-hand side
  int gmres_restart = 300;  ///< Krylov vectors kept before a restart (memory: restart x N x right-hand sides)
  int gmres_max_iterations = 600;
  /// Block GMRES (one Krylov space shared by the parity's right-hand sides, linalg/block_gmres.hpp)
  /// rather than a basis per right-hand side (linalg/gmres.hpp); chosen by measurement
  /// (docs/theory/fast-solvers.md).
  bool gmres_shared_space = true;
  Preconditioner preconditioner = Preconditioner::near_field_ilut;
  std::size_t preconditioner_block = 256;  ///< unknowns per block-Jacobi block (a cluster of panels)
  /// near_field_lu keeps the entries whose target lies within this many panel diameters of the
  /// source panel's centroid.
  double near_field_radius = 5.0;
  double ilut_drop_tolerance = 1e-3;  ///< near_field_ilut: entries below this x the row norm dropped
  int ilut_fill_factor = 5;           ///< near_field_ilut: fill per row over the row's entries
  /// The near field of a free-surface row also gets the far-field sum of its second-derivative
  /// blocks (K2xx, K2xy, K2yy; their 1/r^3 tails converge), spread evenly over its free-surface
  /// columns. That removes the constant shift which cutting the tail leaves on waves longer than
  /// the near field, and keeps its factors stable on fine grids (docs/theory/fast-solvers.md).
  bool near_field_tail = true;
  /// A coarse level under the near-field preconditioners (linalg/two_level.hpp): free-surface
  /// panels grouped in square cells of this size in (x, y) [m], hull panels one each, with the
  /// Galerkin coarse matrix P^T A P. 0: one level only.
  double coarse_spacing = 0.0;
};

/// One parity's linear solve at one frequency.
struct LinearSolveReport {
  int iterations = 0;            ///< GMRES iterations, the most over the right-hand sides (0: dense LU)
  double residual = 0.0;         ///< largest relative residual (0: dense LU, exact to round-off)
  double preconditioner_seconds = 0.0;
};

/// The longest generated wavelength the beach is sized for at encounter frequency omega
/// [rad/s], speed U [m/s] >= 0, ship length L [m] > 0 (the cap applies at U > 0) [m].
[[nodiscard]] double beach_wavelength(const RadiationCondition& condition, double omega, double speed, double g,
                                      double ship_length);

/// The beach's zone width [m]: beach_width x beach_wavelength.
[[nodiscard]] double beach_width_at(const RadiationCondition& condition, double omega, double speed, double g,
                                    double ship_length);

/// Where the hull rows impose the body condition (and the forces sample phi).
enum class HullCollocation {
  centroid,       ///< at the panel centroids, as the thesis
  /// averaged over each panel (influence::assemble_panel_averaged_blocks): removes the O(h)
  /// error of the creases between flat panels on curved hulls (a hemisphere's heave added mass
  /// 3.3 % high with 384 panels at Ka = 1 by centroids; docs/validation.md "Zero speed").
  panel_average,
};

/// How T_kj and X_k are integrated over the hull.
enum class ForceForm {
  /// The linearized pressure of §4.2, rho int (i omega phi + W . grad phi) n_k dS, with the
  /// fluid-side gradient of the panels (the thesis's way).
  pressure,
  /// Tuck's form rho int (i omega n_k - m_k) phi dS: needs phi only. It equals the pressure form
  /// when Tuck's theorem holds without its waterline integral, which a surface-piercing hull
  /// violates. With it, the Timman-Newman relations of §7 hold for Neumann-Kelvin; with the
  /// pressure form they do not (a submerged sphere: B35 = U A33, B53 = 0; SOURCE.md).
  tuck,
};

/// The base flow where the solver needs it: on the hull (collocation points = panel centroids,
/// stored port half) and on z = 0 at the free-surface evaluation points
/// (RankineSolver::surface_points(grid): the panel centroids, then one point ahead of each
/// streamwise grid line).
struct BaseFlowSamples {
  double speed = 0.0;                          ///< U [m/s] >= 0
  std::vector<Vec3> hull_velocity;             ///< W at the hull centroids [m/s]
  std::vector<Vector6d> hull_m;                ///< m_1..m_6 at the hull centroids (§3)
  std::vector<freesurface::SurfaceFlow> surface;  ///< at surface_points(grid)
};

/// The uniform stream -U x-hat (Neumann-Kelvin): m5 = U n3, m6 = -U n2.
[[nodiscard]] BaseFlowSamples neumann_kelvin_samples(const mesh::PanelMesh& hull,
                                                     const freesurface::FreeSurfaceGrid& grid, double speed,
                                                     const Vec3& reference_point = Vec3::Zero());

/// The double-body flow `flow` (solved at its own speed) scaled to speed U: W, H, m_j and Phi_zz
/// are linear in U, d(W^2) quadratic. m_j by `method` (baseflow/m_terms.hpp).
[[nodiscard]] BaseFlowSamples double_body_samples(const baseflow::DoubleBodyFlow& flow,
                                                  const freesurface::FreeSurfaceGrid& grid, double speed,
                                                  baseflow::MTermMethod method,
                                                  const Vec3& reference_point = Vec3::Zero());

/// A deep-water incident wave (equation sheet §1) of unit amplitude: heading beta [rad]
/// (180 deg = head seas), wave number k0 = omega0^2/g [1/m] and the sign s of omega_e.
struct IncidentWave {
  double heading = 0.0;
  double wave_number = 0.0;
  int encounter_sign = 1;
};

/// The incident wave of heading beta [rad] that meets a ship at speed U [m/s] >= 0 at encounter
/// frequency omega [rad/s] > 0: the lowest omega0 with |omega0 - U omega0^2 cos(beta) / g| = omega
/// (s = -1 for a following wave the ship overtakes).
[[nodiscard]] IncidentWave incident_wave_at_encounter(double omega, double speed, double beta, double g);

/// Wave elevation per unit motion (radiation) or per unit wave amplitude (the scattered wave
/// phi7 of diffraction; add eta0 for the total), at the centroids of the whole free-surface grid:
/// rows 0..n-1 the stored (port) panels, rows n..2n-1 their mirror images (PanelMesh::expanded()).
struct Elevations {
  Eigen::MatrixXcd radiation;    ///< 2 n_fs x 6 [m/m, m/rad]
  Eigen::MatrixXcd diffraction;  ///< 2 n_fs x n_waves [m/m]
};

/// The potential and its gradient at arbitrary points of the fluid (z <= 0) [m]: per unit motion
/// for the six radiation modes (columns 0..5, [m^2/s per m or rad]) and per unit incident
/// amplitude for the scattered wave phi7 of each wave (columns 6..; incident wave not included).
/// For energy-flux and Haskind checks and far-field evaluation.
struct FieldSamples {
  Eigen::MatrixXcd phi;                  ///< n_points x (6 + n_waves)
  std::array<Eigen::MatrixXcd, 3> grad;  ///< d/dx, d/dy, d/dz, each n_points x (6 + n_waves)
};

/// Wall-clock seconds of the phases of one frequency.
struct PhaseTimings {
  double assembly = 0.0;
  double factorization = 0.0;
  double solves = 0.0;
  double forces = 0.0;
};

/// The steady wave forces of RankineSolver::steady_forces: F = -int p n dS over both halves.
struct SteadyForces {
  double wave_resistance = 0.0;  ///< R_w = -F_1, drag positive [N]
  /// R_w (the linear part) and the exact-Bernoulli parts beyond it [N].
  resistance::NearFieldResistance resistance_parts;
  double sinkage_force = 0.0;    ///< F_3, upward positive [N]
  double trim_moment = 0.0;      ///< F_5 about the solver's reference point [N m]
  LinearSolveReport report;      ///< the GMRES iterations on the compressed path
  PhaseTimings timings;
};

/// Everything one encounter frequency gives.
struct FrequencyResult {
  double omega = 0.0;                       ///< encounter frequency [rad/s]
  results::RadiationCoefficients radiation;  ///< A, B (6 x 6)
  std::vector<results::Vector6c> excitation;     ///< X = FK + diffraction per wave [N/m, N m/m]
  std::vector<results::Vector6c> froude_krylov;  ///< the incident-wave part of X
  std::optional<Elevations> elevation;       ///< when asked for
  PhaseTimings timings;
  std::array<LinearSolveReport, 2> linear_solves{};  ///< y-even, y-odd parity
};

class CompressedInfluence;

class RankineSolver {
 public:
  /// Builds the influence blocks of `hull` (port half, Symmetry::port_starboard, panels below
  /// z = 0) and `grid` (which must lie outside the hull's waterline) with the base flow `flow`
  /// (sampled on this hull and grid). Cost: (n_hull + n_fs)^2 panel evaluations per parity, K2
  /// for the free-surface rows.
  /// @throws InputError for a hull without port/starboard symmetry, a negative speed, or
  ///         samples whose sizes do not match the hull and grid.
  /// The radiation condition must match the grid: shifted_collocation a grid shifted by one
  /// panel, beach a grid collocated at its centroids (InputError otherwise).
  RankineSolver(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid, BaseFlowSamples flow,
                Environment environment = {}, Vec3 reference_point = Vec3::Zero(),
                ForceForm force_form = ForceForm::pressure, RadiationCondition radiation_condition = {},
                HullCollocation hull_collocation = HullCollocation::centroid,
                LinearSolverOptions linear_solver = {});

  /// The Neumann-Kelvin solver at speed U [m/s] >= 0.
  RankineSolver(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid, double speed,
                Environment environment = {}, Vec3 reference_point = Vec3::Zero(),
                ForceForm force_form = ForceForm::pressure, RadiationCondition radiation_condition = {},
                HullCollocation hull_collocation = HullCollocation::centroid,
                LinearSolverOptions linear_solver = {});

  /// Radiation and diffraction at encounter frequency omega [rad/s], one LU per parity.
  /// Each wave must have this encounter frequency: |omega0 - U k0 cos beta| = omega within 1e-9.
  /// @throws InputError for shifted_collocation unless U > 0 and tau = omega U / g > 1/4 +
  ///         tau_margin (freesurface); for the beach when its zone does not fit the grid; for a
  ///         wave of another encounter frequency.
  [[nodiscard]] FrequencyResult solve(double omega, std::span<const IncidentWave> waves = {},
                                      bool with_elevation = false) const;

  /// The potentials of solve(omega, waves) at `points`, meant for points in the fluid off the
  /// panels (on a panel the gradient is the limit on the side its normal points to: the fluid
  /// side of the hull, not of the free surface). Solves the systems again.
  [[nodiscard]] FieldSamples field_at(double omega, std::span<const Vec3> points,
                                      std::span<const IncidentWave> waves = {}) const;

  /// A and B at encounter frequency omega (solve() without waves).
  [[nodiscard]] results::RadiationCoefficients radiation(double omega) const;

  /// The steady (omega -> 0) Neumann-Kelvin problem on this solver's grid and linear solver (dense
  /// or compressed): hull rows n . grad phi = U n_x, the free-surface rows at omega = 0
  /// (U^2 phi_xx + g phi_z = 0 at the shifted collocation points), p = rho U phi_x on the hull.
  /// The same problem as resistance::solve_steady_neumann_kelvin, which is dense only; this one
  /// reaches the grids of the compressed path. Needs the shifted collocation and the uniform
  /// stream (Neumann-Kelvin) at U > 0.
  [[nodiscard]] SteadyForces steady_forces() const;

  /// radiation() at each frequency (strictly increasing), as the hand-off table; prints nothing.
  [[nodiscard]] results::RadiationTable radiation_table(std::span<const double> omegas) const;

  /// The frequency limits, from sigma = i omega s_n + s_m (s_n, s_m real, for the RHS n_j and
  /// m_j): A = -rho int phi[s_n] n_k dS and B = -rho int (phi[s_m] + W . grad phi[s_n]) n_k dS
  /// (ForceForm::tuck: B = -rho int (n_k phi[s_m] - m_k phi[s_n]) dS), the limits of A and B as
  /// omega -> 0 (rigid_lid, U = 0 only, where B = 0) or omega -> infinity (infinite_frequency:
  /// B(inf) is non-zero at forward speed). These problems have no radiation condition: the grid
  /// must collocate at its own centroids (collocation_shift = 0).
  /// @throws InputError for rigid_lid at U > 0, for linearized (use radiation()), or for a
  ///         grid built with collocation_shift != 0.
  [[nodiscard]] results::RadiationCoefficients limit(SurfaceCondition condition) const;

  /// The free-surface evaluation points of `grid` [m]: its panel centroids (panel order), then
  /// the point one own streamwise panel length ahead of the most upstream panel of each line.
  [[nodiscard]] static std::vector<Vec3> surface_points(const freesurface::FreeSurfaceGrid& grid);

  [[nodiscard]] std::size_t n_unknowns() const { return n_hull_ + n_fs_; }
  [[nodiscard]] std::size_t n_hull() const { return n_hull_; }
  [[nodiscard]] std::size_t n_free_surface() const { return n_fs_; }
  [[nodiscard]] double speed() const { return flow_.speed; }
  [[nodiscard]] const RadiationCondition& radiation_condition() const { return radiation_condition_; }
  /// Wall-clock seconds spent building the influence blocks (constructor).
  [[nodiscard]] double build_seconds() const { return build_seconds_; }
  /// The linear solver in use: dense_lu or compressed (automatic resolved by size).
  [[nodiscard]] LinearSolverKind linear_solver() const {
    return compressed_ ? LinearSolverKind::compressed : LinearSolverKind::dense_lu;
  }
  /// Memory of the stored influence blocks [bytes], dense or compressed (with the
  /// preconditioner's near-field entries).
  [[nodiscard]] std::size_t influence_bytes() const;
  /// The compressed blocks (nullptr on the dense path).
  [[nodiscard]] const CompressedInfluence* compressed_influence() const { return compressed_.get(); }

 private:
  using Complex = std::complex<double>;
  using MatrixXc = Eigen::MatrixXcd;
  struct Parity {
    int index = 0;              // 0 y-even, 1 y-odd
    std::array<int, 3> modes;   // 0-based modes solved with these images
    double sign = 1.0;          // +1 y-even, -1 y-odd
    Eigen::MatrixXd hull_kn;    // n_hull x N: rows of the body condition
    Eigen::MatrixXd hull_k0;    // n_hull x N: potential on the hull (force)
    std::array<Eigen::MatrixXd, 3> hull_k1;  // n_hull x N: fluid-side grad phi on the hull (force)
    // At surface_points (n_fs + n_lines rows): K0, K1x, K1y, K1z, K2xx, K2xy, K2yy; the
    // y-derivative blocks stay empty for Neumann-Kelvin, where v = 0.
    Eigen::MatrixXd fs_k0, fs_k1x, fs_k1y, fs_k1z, fs_k2xx, fs_k2xy, fs_k2yy;
    // SurfaceDerivative::differences: K1x and K2xx hold the differences' X and E X, and these
    // rows the extra term i omega U (X - E K0) beside the hull (difference_blocks.hpp).
    std::vector<std::size_t> side_rows;
    Eigen::MatrixXd side_correction;
  };
  void build(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid, const Vec3& reference_point);
  void build_compressed(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid, bool gradient);
  // The coefficients of the blocks [K1z, K0, K1x, K1y, K2xx, K2xy, K2yy] in each free-surface
  // row (nf x 7); nu: the beach damping of each row (empty: none).
  [[nodiscard]] Eigen::Matrix<Complex, Eigen::Dynamic, 7> surface_coefficients(SurfaceCondition condition, double omega,
                                                                              const Eigen::VectorXd& nu) const;
  // The base flow on z = 0 is the uniform stream (Neumann-Kelvin): no v, d(W^2) or Phi_zz.
  [[nodiscard]] bool uniform_stream() const;
  // SurfaceDerivative::differences: 1 on the inflow rows, held at phi = 0 (empty otherwise).
  std::vector<char> inflow_row_;
  [[nodiscard]] MatrixXc system(const Parity& p, SurfaceCondition condition, double omega,
                                const Eigen::VectorXd& nu = {}) const;
  // Solves the parity's system for the columns of rhs: dense LU or compressed GMRES.
  [[nodiscard]] MatrixXc solve_system(const Parity& p, SurfaceCondition condition, double omega,
                                      const Eigen::VectorXd& nu, const MatrixXc& rhs, PhaseTimings& timings,
                                      LinearSolveReport& report) const;
  void collect_near_field();
  void collect_near_field_tail();
  void collect_groups();
  void aggregate_unknowns(double spacing);
  [[nodiscard]] std::function<void(const MatrixXc&, MatrixXc&)> near_field_preconditioner(
      const Parity& p, const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient, std::span<const int> used,
      std::span<const influence::Quantity> which) const;
  [[nodiscard]] std::function<void(const MatrixXc&, MatrixXc&)> block_jacobi(
      const Parity& p, const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient, std::span<const int> used,
      std::span<const influence::Quantity> which) const;
  // The coarse level's A P for the parity's system (n x aggregates), from the stored blocks.
  [[nodiscard]] MatrixXc coarse_product(const Parity& p, const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient,
                                        std::span<const int> used, std::span<const influence::Quantity> which) const;
  [[nodiscard]] MatrixXc solve_compressed(const Parity& p, const Eigen::Matrix<Complex, Eigen::Dynamic, 7>& coefficient,
                                          const MatrixXc& rhs, PhaseTimings& timings, LinearSolveReport& report) const;
  // phi and the fluid-side grad phi (x, y, z) on the hull rows for the columns of sigma.
  [[nodiscard]] std::array<MatrixXc, 4> hull_fields(const Parity& p, const MatrixXc& sigma) const;
  [[nodiscard]] MatrixXc hull_integral(const Parity& p, const MatrixXc& f, const MatrixXc& w) const;
  // The parity's part of the diffraction forcing of each wave (-d phi0/dn on the hull, -L[phi0]
  // on z = 0), per parity; checks that every wave meets the ship at omega.
  [[nodiscard]] std::array<MatrixXc, 2> wave_forcing(double omega, std::span<const IncidentWave> waves) const;
  // The beach damping of the free-surface rows at omega (empty for shifted collocation, which
  // it checks instead).
  [[nodiscard]] Eigen::VectorXd surface_damping(double omega) const;
  // The source strengths of the parity: columns 0..2 its radiation modes, 3.. the parity's part
  // of each wave (RHS of the incident fields as solve() builds them); timings added to t.
  [[nodiscard]] MatrixXc sources(const Parity& p, double omega, const Eigen::VectorXd& nu, const MatrixXc& wave_rhs,
                                 PhaseTimings& t, LinearSolveReport& report) const;
  // rho int (i omega phi + W . grad phi) n_k dS (or Tuck's form) for the parity's modes, per column of sigma.
  [[nodiscard]] MatrixXc force(const Parity& p, const MatrixXc& sigma, double omega) const;

  std::size_t n_hull_ = 0;
  std::size_t n_fs_ = 0;
  std::vector<std::size_t> row_point_;  // FS row r -> index into surface_points
  double collocation_shift_ = 0.0;
  bool lateral_flow_ = false;           // v != 0 somewhere on z = 0 (double body)
  ForceForm force_form_ = ForceForm::pressure;
  RadiationCondition radiation_condition_;
  HullCollocation hull_collocation_ = HullCollocation::centroid;
  freesurface::BeachGeometry beach_;   // where the beach can lie (beach only)
  Environment env_;
  BaseFlowSamples flow_;
  std::vector<Vec3> hull_points_, hull_normal_vectors_, surface_points_;
  Eigen::MatrixXd normals_;  // n_hull x 6 generalized normals n_j
  Eigen::MatrixXd m_;        // n_hull x 6 m_j terms
  Eigen::MatrixXd w_;        // n_hull x 3 base flow W
  Eigen::VectorXd areas_;    // n_hull panel areas
  std::array<Parity, 2> parity_;
  mesh::PanelMesh hull_mesh_, surface_mesh_;  // the source panels, for field_at
  double build_seconds_ = 0.0;
  LinearSolverOptions linear_options_;
  std::shared_ptr<const CompressedInfluence> compressed_;  // set on the compressed path
  // The block-Jacobi groups of unknowns, and per group the raw entries of its diagonal block:
  // for each component of compressed_ the rows of the group's unknowns (hull rows first).
  struct PreconditionerGroup {
    std::vector<Eigen::Index> unknowns;
    Eigen::Index n_hull = 0;                     // how many of them are hull panels
    std::vector<Eigen::MatrixXd> hull, surface;  // per component: n_hull x |G|, (|G| - n_hull) x |G|
  };
  std::vector<PreconditionerGroup> groups_;
  // near_field_lu: the kept pairs (system row, unknown) and their raw entries, per component of
  // compressed_ (hull rows: its hull components; free-surface rows: its surface components).
  struct NearField {
    std::vector<Eigen::Index> rows, cols;
    Eigen::MatrixXd values;  // n_pairs x n_components
    // Free-surface rows, near_field_tail: per row and component, the row's far-field sum of the
    // component over the row's near free-surface columns (zero for the other components).
    Eigen::MatrixXd tail;    // n_fs x n_components
  };
  NearField near_hull_, near_surface_;
  // coarse_spacing > 0: the aggregate of each unknown (hull panels, then free-surface panels).
  std::vector<Eigen::Index> aggregate_;
  Eigen::Index n_aggregates_ = 0;
};

/// Radiation at the encounter frequencies of `grid` and the exciting forces of all its waves:
/// one solve() per distinct encounter frequency (equal within 1e-9 relative), all headings
/// with that frequency sharing the factorization. `progress` (if set) gets one line per frequency.
struct WaveResults {
  results::RadiationTable radiation;    ///< at the distinct encounter frequencies
  results::ExcitationTable excitation;  ///< on `grid`
  PhaseTimings timings;                 ///< summed over the frequencies
};
[[nodiscard]] WaveResults wave_results(const RankineSolver& solver, const results::WaveGrid& grid,
                                       std::ostream* progress = nullptr);

/// The same with a solve per encounter frequency that may use its own solver (the beach
/// radiation condition builds a grid per frequency): solve(omega, waves) must return what
/// RankineSolver::solve does.
using SolveAtFrequency = std::function<FrequencyResult(double omega, std::span<const IncidentWave> waves)>;
[[nodiscard]] WaveResults wave_results(const SolveAtFrequency& solve, const results::WaveGrid& grid,
                                       std::ostream* progress = nullptr);

}  // namespace seakeep::frequency
