// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/frequency/rankine_solver.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/frequency/compressed_influence.hpp"
#include "seakeep/frequency/difference_blocks.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/linalg/gmres.hpp"
#include "seakeep/linalg/preconditioners.hpp"
#include "seakeep/resistance/sawtooth_mode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <ostream>
#include <sstream>

namespace seakeep::frequency {

namespace {

using Complex = std::complex<double>;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Indices of K2xx, K2xy, K2yy in influence::gradient_components.
constexpr std::size_t xx = 0, xy = 1, yy = 3;

// Relative tolerance for "the same encounter frequency".
constexpr double same_frequency = 1e-9;

// A parity's part of a wave's forcing at most this fraction of the other parity's is round-off.
constexpr double parity_round_off = 1e-12;

// [left | right] column concatenation.
Eigen::MatrixXd columns(const Eigen::MatrixXd& left, const Eigen::MatrixXd& right) {
  Eigen::MatrixXd m(left.rows(), left.cols() + right.cols());
  m << left, right;
  return m;
}

// Mirror image in y = 0 of a point or vector.
Vec3 mirrored(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }

// The parity in y of the generalized normals n_k and of m_k, k = 1..6 (§7, mirror y -> -y).
constexpr std::array<double, 6> y_parity{1.0, -1.0, 1.0, -1.0, 1.0, -1.0};

// The incident wave of §1 (unit amplitude) at one point.
struct WaveAt {
  Complex phi;   // phi0
  Vec3 kappa;    // grad phi0 / phi0 = k0 (-i s cos b, -i s sin b, 1), as (kx, ky, 1) with kx = s k0 cos b
  double k0 = 0.0;
};

struct IncidentField {
  IncidentWave wave;
  double g;
  [[nodiscard]] Complex phi(const Vec3& x) const {
    const double k0 = wave.wave_number;
    const double s = wave.encounter_sign;
    const double omega0 = std::sqrt(g * k0);
    const double phase = -s * k0 * (x.x() * std::cos(wave.heading) + x.y() * std::sin(wave.heading));
    return Complex(0.0, s * g / omega0) * std::exp(k0 * x.z()) * std::exp(Complex(0.0, phase));
  }
  // grad phi0 at x.
  [[nodiscard]] Eigen::Vector3cd gradient(const Vec3& x) const {
    const double k0 = wave.wave_number;
    const double s = wave.encounter_sign;
    const Complex p = phi(x);
    return Eigen::Vector3cd(Complex(0.0, -s * k0 * std::cos(wave.heading)) * p,
                            Complex(0.0, -s * k0 * std::sin(wave.heading)) * p, k0 * p);
  }
  // The derivative d . grad phi0 along a real vector d (no conjugation, unlike Eigen's dot).
  [[nodiscard]] Complex derivative(const Vec3& x, const Vec3& d) const {
    const Eigen::Vector3cd grad = gradient(x);
    return grad(0) * d.x() + grad(1) * d.y() + grad(2) * d.z();
  }
  // L_omega[phi0] at x on z = 0 with base flow f (compact form of §2.3).
  [[nodiscard]] Complex surface_operator(const Vec3& x, const freesurface::SurfaceFlow& f, double omega) const {
    const double k0 = wave.wave_number;
    const double s = wave.encounter_sign;
    const double kx = s * k0 * std::cos(wave.heading);
    const double ky = s * k0 * std::sin(wave.heading);
    const double w = omega - (f.u * kx + f.v * ky);
    return phi(x) * (Complex(g * k0 - w * w, 0.0) - Complex(0.0, f.phi_zz * w) -
                     Complex(0.0, kx * f.dx_w2 + ky * f.dy_w2));
  }
};

// The base flow at the mirror image in y = 0 of a point of a port/starboard symmetric flow.
freesurface::SurfaceFlow mirrored(const freesurface::SurfaceFlow& f) {
  return {.u = f.u, .v = -f.v, .phi_zz = f.phi_zz, .dx_w2 = f.dx_w2, .dy_w2 = -f.dy_w2};
}

}  // namespace

IncidentWave incident_wave_at_encounter(double omega, double speed, double beta, double g) {
  const double a = speed * std::cos(beta) / g;
  // omega0 - a omega0^2 = +omega has a root unless the wave is a following one faster than
  // the ship can meet at this omega; then omega_e < 0 (s = -1) and a omega0^2 - omega0 = omega.
  // The first form avoids the cancellation of (1 - sqrt(.)) / (2a) at small a.
  if (a <= 0.0 || 4.0 * a * omega <= 1.0) {
    const double omega0 = 2.0 * omega / (1.0 + std::sqrt(1.0 - 4.0 * a * omega));
    return {beta, omega0 * omega0 / g, 1};
  }
  const double omega0 = (1.0 + std::sqrt(1.0 + 4.0 * a * omega)) / (2.0 * a);
  return {beta, omega0 * omega0 / g, -1};
}

std::vector<Vec3> RankineSolver::surface_points(const freesurface::FreeSurfaceGrid& grid) {
  std::vector<Vec3> points = influence::panel_centroids(grid.mesh());
  const auto& x = grid.x_nodes();
  const double ahead = x[x.size() - 1] - x[x.size() - 2];
  for (std::size_t k = 0; k < grid.n_lines(); ++k)
    points.push_back(grid.mesh().panel(grid.index(grid.n_streamwise() - 1, k)).centroid() + Vec3(ahead, 0.0, 0.0));
  return points;
}

BaseFlowSamples neumann_kelvin_samples(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                                       double speed, const Vec3& reference_point) {
  const baseflow::HullFlow h = baseflow::uniform_stream_hull_flow(hull, speed, reference_point);
  return {.speed = speed,
          .hull_velocity = h.velocity,
          .hull_m = h.m,
          .surface = freesurface::uniform_surface_flow(grid.n_panels() + grid.n_lines(), speed)};
}

BaseFlowSamples double_body_samples(const baseflow::DoubleBodyFlow& flow, const freesurface::FreeSurfaceGrid& grid,
                                    double speed, baseflow::MTermMethod method, const Vec3& reference_point) {
  SEAKEEP_REQUIRE(flow.speed() > 0.0, "the double-body flow to scale must be solved at U > 0, got U = " << flow.speed());
  SEAKEEP_REQUIRE(speed >= 0.0 && std::isfinite(speed), "speed must be >= 0 m/s, got " << speed);
  const double r = speed / flow.speed();
  const baseflow::HullFlow h = baseflow::hull_flow(flow, method, reference_point);
  BaseFlowSamples out{.speed = speed, .hull_velocity = {}, .hull_m = {}, .surface = {}};
  for (const auto& w : h.velocity) out.hull_velocity.push_back(r * w);
  for (const auto& m : h.m) out.hull_m.push_back(r * m);
  const auto points = RankineSolver::surface_points(grid);
  for (auto f : freesurface::surface_flow(flow, points)) {
    f.u *= r;
    f.v *= r;
    f.phi_zz *= r;
    f.dx_w2 *= r * r;
    f.dy_w2 *= r * r;
    out.surface.push_back(f);
  }
  return out;
}

double beach_wavelength(const RadiationCondition& condition, double omega, double speed, double g, double ship_length) {
  SEAKEEP_REQUIRE(omega > 0.0 && speed >= 0.0 && ship_length > 0.0,
                  "beach width needs omega > 0, U >= 0 and L > 0, got " << omega << " rad/s, " << speed << " m/s, "
                                                                         << ship_length << " m");
  const double k = speed > 0.0 ? freesurface::downstream_wavenumbers(omega, speed, g).first : omega * omega / g;
  const double lambda = 2.0 * std::numbers::pi / k;
  return speed > 0.0 ? std::min(lambda, condition.wavelength_cap * ship_length) : lambda;
}

double beach_width_at(const RadiationCondition& condition, double omega, double speed, double g, double ship_length) {
  return condition.beach_width * beach_wavelength(condition, omega, speed, g, ship_length);
}

RankineSolver::RankineSolver(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid, double speed,
                             Environment environment, Vec3 reference_point, ForceForm force_form,
                             RadiationCondition radiation_condition, HullCollocation hull_collocation,
                             LinearSolverOptions linear_solver)
    : RankineSolver(hull, grid, neumann_kelvin_samples(hull, grid, speed, reference_point), environment,
                    reference_point, force_form, radiation_condition, hull_collocation, linear_solver) {}

RankineSolver::RankineSolver(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                             BaseFlowSamples flow, Environment environment, Vec3 reference_point, ForceForm force_form,
                             RadiationCondition radiation_condition, HullCollocation hull_collocation,
                             LinearSolverOptions linear_solver)
    : n_hull_(hull.n_panels()),
      n_fs_(grid.n_panels()),
      collocation_shift_(grid.options().collocation_shift),
      force_form_(force_form),
      radiation_condition_(radiation_condition),
      hull_collocation_(hull_collocation),
      env_(environment),
      flow_(std::move(flow)),
      linear_options_(linear_solver) {
  SEAKEEP_REQUIRE(hull.has_port_starboard_symmetry(),
                  "the Rankine solver needs the port half of a symmetric hull, got '" << hull.name() << "'");
  SEAKEEP_REQUIRE(flow_.speed >= 0.0 && std::isfinite(flow_.speed), "speed must be >= 0 m/s, got " << flow_.speed);
  SEAKEEP_REQUIRE(env_.rho > 0.0 && env_.g > 0.0, "rho and g must be > 0, got " << env_.rho << ", " << env_.g);
  SEAKEEP_REQUIRE(flow_.hull_velocity.size() == n_hull_ && flow_.hull_m.size() == n_hull_,
                  "base flow samples: " << flow_.hull_velocity.size() << " hull velocities and " << flow_.hull_m.size()
                                        << " m_j rows for " << n_hull_ << " hull panels");
  SEAKEEP_REQUIRE(flow_.surface.size() == n_fs_ + grid.n_lines(),
                  "base flow samples: " << flow_.surface.size() << " free-surface points, expected "
                                        << n_fs_ + grid.n_lines() << " (surface_points of the grid)");
  if (radiation_condition_.kind == RadiationConditionKind::beach) {
    SEAKEEP_REQUIRE(collocation_shift_ == 0.0, "the beach radiation condition collocates at the panel centroids: "
                                               "build the grid with collocation_shift = 0, got "
                                                   << collocation_shift_);
    SEAKEEP_REQUIRE(radiation_condition_.beach_width > 0.0 && radiation_condition_.beach_strength > 0.0 &&
                        std::isfinite(radiation_condition_.beach_width) &&
                        std::isfinite(radiation_condition_.beach_strength) && radiation_condition_.wavelength_cap > 0.0,
                    "beach width (wavelengths), strength (nu_max / omega) and wavelength cap (ship lengths) must be > 0, got "
                        << radiation_condition_.beach_width << ", " << radiation_condition_.beach_strength << " and "
                        << radiation_condition_.wavelength_cap);
    beach_ = freesurface::beach_geometry(grid);
  } else {
    SEAKEEP_REQUIRE(radiation_condition_.derivative == SurfaceDerivative::sheet,
                    "finite-difference free-surface derivatives need the beach radiation condition (centroid "
                    "collocation); the shifted collocation takes the sheet's");
  }
  const auto t0 = Clock::now();
  build(hull, grid, reference_point);
  build_seconds_ = seconds_since(t0);
}

void RankineSolver::build(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                          const Vec3& reference_point) {
  hull_mesh_ = hull;
  surface_mesh_ = grid.mesh();
  hull_points_ = influence::panel_centroids(hull);
  hull_normal_vectors_ = influence::panel_normals(hull);
  surface_points_ = surface_points(grid);
  row_point_.resize(n_fs_);
  for (std::size_t p = 0; p < n_fs_; ++p) {
    if (collocation_shift_ == 0.0) {
      row_point_[p] = p;
    } else {
      const auto up = grid.upstream_neighbour(p);
      row_point_[p] = up ? *up : n_fs_ + p / grid.n_streamwise();
    }
  }
  bool streaming = false;  // u != 0 somewhere: the x-derivative blocks are needed
  for (const auto& f : flow_.surface) {
    lateral_flow_ = lateral_flow_ || f.v != 0.0 || f.dy_w2 != 0.0;
    streaming = streaming || f.u != 0.0 || f.dx_w2 != 0.0;
  }

  const auto n = static_cast<Eigen::Index>(n_hull_);
  normals_.resize(n, 6);
  m_.resize(n, 6);
  w_.resize(n, 3);
  areas_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& panel = hull.panel(static_cast<std::size_t>(i));
    const Vec3& nv = panel.normal();
    normals_.row(i).head<3>() = nv.transpose();
    normals_.row(i).tail<3>() = (panel.centroid() - reference_point).cross(nv).transpose();
    areas_(i) = panel.area();
    m_.row(i) = flow_.hull_m[static_cast<std::size_t>(i)].transpose();
    w_.row(i) = flow_.hull_velocity[static_cast<std::size_t>(i)].transpose();
  }

  const std::array<influence::YReflection, 2> reflections{influence::YReflection::even, influence::YReflection::odd};
  parity_[0].modes = {0, 2, 4};
  parity_[1].modes = {1, 3, 5};
  parity_[1].sign = -1.0;
  parity_[1].index = 1;
  const bool compress = linear_options_.kind == LinearSolverKind::compressed ||
                        (linear_options_.kind == LinearSolverKind::automatic &&
                         n_hull_ + n_fs_ > linear_options_.automatic_limit);
  const bool differences = streaming && radiation_condition_.derivative == SurfaceDerivative::differences;
  if (differences) {
    SEAKEEP_REQUIRE(uniform_stream() && !compress,
                    "finite-difference free-surface derivatives (free_surface.beach_derivatives = \"differences\") "
                    "are implemented for the Neumann-Kelvin base flow (run.linearization = \"neumann-kelvin\") on "
                    "the dense path only (solver.linear = \"dense\"; this system has "
                        << n_hull_ + n_fs_ << " unknowns)");
  }
  if (compress) {
    build_compressed(hull, grid, streaming || lateral_flow_);
    return;
  }
  for (std::size_t q = 0; q < 2; ++q) {
    Parity& p = parity_[q];
    influence::AssemblyOptions on_hull;
    on_hull.blocks.normal_velocity = true;
    on_hull.images.y = reflections[q];
    on_hull.side = influence::PlaneSide::positive;  // fluid side of the hull panels (§5.1)
    on_hull.target_normals = hull_normal_vectors_;
    influence::AssemblyOptions on_fs;
    on_fs.blocks.gradient = streaming || lateral_flow_;  // at zero speed the rows need K0 and K1z only
    on_fs.images.y = reflections[q];
    on_fs.side = influence::PlaneSide::negative;  // z = 0-: phi_z = -sigma/2 on the own panel
    {
      const bool average = hull_collocation_ == HullCollocation::panel_average;
      const auto hb = average ? influence::assemble_panel_averaged_blocks(hull, hull, on_hull)
                              : influence::assemble_influence_blocks(hull_points_, hull, on_hull);
      const auto hf = average ? influence::assemble_panel_averaged_blocks(hull, grid.mesh(), on_hull)
                              : influence::assemble_influence_blocks(hull_points_, grid.mesh(), on_hull);
      p.hull_kn = columns(hb.kn, hf.kn);
      p.hull_k0 = columns(hb.k0, hf.k0);
      for (std::size_t a = 0; a < 3; ++a) p.hull_k1[a] = columns(hb.k1[a], hf.k1[a]);
    }
    const auto fb = influence::assemble_influence_blocks(surface_points_, hull, on_fs);
    const auto ff = influence::assemble_influence_blocks(surface_points_, grid.mesh(), on_fs);
    p.fs_k0 = columns(fb.k0, ff.k0);
    p.fs_k1x = columns(fb.k1[0], ff.k1[0]);
    p.fs_k1z = columns(fb.k1[2], ff.k1[2]);
    if (streaming || lateral_flow_) p.fs_k2xx = columns(fb.k2[xx], ff.k2[xx]);
    if (lateral_flow_) {
      p.fs_k1y = columns(fb.k1[1], ff.k1[1]);
      p.fs_k2xy = columns(fb.k2[xy], ff.k2[xy]);
      p.fs_k2yy = columns(fb.k2[yy], ff.k2[yy]);
    }
    if (differences) {
      const auto nf = static_cast<Eigen::Index>(n_fs_);
      DifferenceBlocks d = difference_blocks(grid, p.sign, p.hull_kn, p.fs_k0.topRows(nf),
                                             columns(fb.k1[1], ff.k1[1]).topRows(nf));
      p.fs_k1x.topRows(nf) = d.first;
      p.fs_k2xx.topRows(nf) = d.second;
      p.side_rows = std::move(d.side_rows);
      p.side_correction = std::move(d.side_correction);
      inflow_row_ = std::move(d.inflow);
    }
  }
}

Eigen::Matrix<Complex, Eigen::Dynamic, 7> RankineSolver::surface_coefficients(SurfaceCondition condition, double omega,
                                                                              const Eigen::VectorXd& nu) const {
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  enum Block { z, zero, x, y, xx, xy, yy };
  Eigen::Matrix<Complex, Eigen::Dynamic, 7> coefficient = Eigen::Matrix<Complex, Eigen::Dynamic, 7>::Zero(nf, 7);
  const Complex i_omega(0.0, omega);
  for (Eigen::Index r = 0; r < nf; ++r) {
    const freesurface::SurfaceFlow& f = flow_.surface[row_point_[static_cast<std::size_t>(r)]];
    switch (condition) {
      case SurfaceCondition::rigid_lid: coefficient(r, z) = 1.0; break;
      case SurfaceCondition::infinite_frequency: coefficient(r, zero) = 1.0; break;
      case SurfaceCondition::linearized: {
        if (!inflow_row_.empty() && inflow_row_[static_cast<std::size_t>(r)] != 0) {
          coefficient(r, zero) = 1.0;  // the inflow edge held at rest (difference_blocks.hpp)
          break;
        }
        // The beach replaces i omega by i omega + nu (beach.hpp); nu = 0 outside it.
        const Complex s = nu.size() == 0 ? i_omega : i_omega + nu(r);
        coefficient(r, z) = env_.g;
        coefficient(r, zero) = s * s - s * f.phi_zz;
        coefficient(r, x) = (2.0 * s - f.phi_zz) * f.u + f.dx_w2;
        coefficient(r, y) = (2.0 * s - f.phi_zz) * f.v + f.dy_w2;
        coefficient(r, xx) = f.u * f.u;
        coefficient(r, xy) = 2.0 * f.u * f.v;
        coefficient(r, yy) = f.v * f.v;
        break;
      }
    }
  }
  return coefficient;
}

RankineSolver::MatrixXc RankineSolver::system(const Parity& p, SurfaceCondition condition, double omega,
                                              const Eigen::VectorXd& nu) const {
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  const Eigen::Index n = nb + nf;
  constexpr int n_blocks = 7;
  const Eigen::Matrix<Complex, Eigen::Dynamic, 7> coefficient = surface_coefficients(condition, omega, nu);
  const std::array<const Eigen::MatrixXd*, n_blocks> blocks{&p.fs_k1z, &p.fs_k0, &p.fs_k1x, &p.fs_k1y,
                                                            &p.fs_k2xx, &p.fs_k2xy, &p.fs_k2yy};
  MatrixXc a(n, n);
  // Column by column (the storage order): the hull rows, then each free-surface row gathers its
  // collocation point's entries, contiguous for the shifted rows of one grid line.
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(static)
#endif
  for (Eigen::Index j = 0; j < n; ++j) {
    Complex* column = a.col(j).data();
    const double* kn = p.hull_kn.col(j).data();
    for (Eigen::Index i = 0; i < nb; ++i) column[i] = kn[i];
    for (Eigen::Index r = 0; r < nf; ++r) column[nb + r] = 0.0;
    for (int b = 0; b < n_blocks; ++b) {
      if (blocks[static_cast<std::size_t>(b)]->size() == 0) continue;  // Neumann-Kelvin: no y blocks (v = 0)
      const double* k = blocks[static_cast<std::size_t>(b)]->col(j).data();
      const Complex* c = coefficient.col(b).data();
      for (Eigen::Index r = 0; r < nf; ++r) column[nb + r] += c[r] * k[row_point_[static_cast<std::size_t>(r)]];
    }
  }
  if (condition == SurfaceCondition::linearized && !p.side_rows.empty()) {
    // The differences' term beside the hull: i omega U (X - E K0) (difference_blocks.hpp).
    const Complex factor(0.0, omega * flow_.speed);
    for (std::size_t q = 0; q < p.side_rows.size(); ++q)
      a.row(nb + static_cast<Eigen::Index>(p.side_rows[q])) +=
          factor * p.side_correction.row(static_cast<Eigen::Index>(q)).cast<Complex>();
  }
  return a;
}

RankineSolver::MatrixXc RankineSolver::hull_integral(const Parity& p, const MatrixXc& f, const MatrixXc& w) const {
  // The mirrored half doubles the integral for the parity's own modes k and cancels the others
  // (n_k and m_k have the same parity in y).
  MatrixXc t(3, f.cols());
  for (Eigen::Index r = 0; r < 3; ++r) {
    const Eigen::VectorXcd weight =
        2.0 * env_.rho * w.col(p.modes[static_cast<std::size_t>(r)]).cwiseProduct(areas_.cast<Complex>());
    for (Eigen::Index c = 0; c < f.cols(); ++c) t(r, c) = weight.cwiseProduct(f.col(c)).sum();
  }
  return t;
}

std::array<RankineSolver::MatrixXc, 4> RankineSolver::hull_fields(const Parity& p, const MatrixXc& sigma) const {
  if (compressed_) {
    using influence::Quantity;
    constexpr std::array<Quantity, 4> which{Quantity::potential, Quantity::velocity_x, Quantity::velocity_y,
                                            Quantity::velocity_z};
    auto f = compressed_->hull_products(p.index, which, sigma);
    return {std::move(f[0]), std::move(f[1]), std::move(f[2]), std::move(f[3])};
  }
  return {p.hull_k0.cast<Complex>() * sigma, p.hull_k1[0].cast<Complex>() * sigma, p.hull_k1[1].cast<Complex>() * sigma,
          p.hull_k1[2].cast<Complex>() * sigma};
}

RankineSolver::MatrixXc RankineSolver::force(const Parity& p, const MatrixXc& sigma, double omega) const {
  const Complex i_omega(0.0, omega);
  const std::array<MatrixXc, 4> field = hull_fields(p, sigma);
  const MatrixXc& phi = field[0];
  if (force_form_ == ForceForm::tuck)
    return hull_integral(p, phi, i_omega * normals_.cast<Complex>() - m_.cast<Complex>());
  MatrixXc pressure = i_omega * phi;  // i omega phi + W . grad phi (over -rho)
  for (std::size_t a = 0; a < 3; ++a)
    pressure += w_.col(static_cast<Eigen::Index>(a)).cast<Complex>().asDiagonal() * field[a + 1];
  return hull_integral(p, pressure, normals_.cast<Complex>());
}

Eigen::VectorXd RankineSolver::surface_damping(double omega) const {
  if (radiation_condition_.kind != RadiationConditionKind::beach) {
    freesurface::require_supercritical(omega, flow_.speed, env_.g);
    return {};
  }
  SEAKEEP_REQUIRE(omega > 0.0 && std::isfinite(omega), "encounter frequency must be > 0, got " << omega << " rad/s");
  const double width = beach_width_at(radiation_condition_, omega, flow_.speed, env_.g, beach_.ship_length);
  try {
    return freesurface::beach_profile(beach_, width, radiation_condition_.beach_strength * omega);
  } catch (const InputError& e) {
    throw InputError("at omega = " + std::to_string(omega) + " rad/s the beach of " +
                     std::to_string(radiation_condition_.beach_width) + " wavelengths (" + std::to_string(width) +
                     " m) does not fit the free-surface grid: " + e.what());
  }
}

RankineSolver::MatrixXc RankineSolver::sources(const Parity& p, double omega, const Eigen::VectorXd& nu,
                                               const MatrixXc& wave_rhs, PhaseTimings& timings,
                                               LinearSolveReport& report) const {
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto n = static_cast<Eigen::Index>(n_hull_ + n_fs_);
  const Complex i_omega(0.0, omega);
  MatrixXc b = MatrixXc::Zero(n, 3 + wave_rhs.cols());
  for (Eigen::Index c = 0; c < 3; ++c) {
    const auto j = p.modes[static_cast<std::size_t>(c)];
    b.col(c).head(nb) = i_omega * normals_.col(j).cast<Complex>() + m_.col(j).cast<Complex>();
  }
  b.rightCols(wave_rhs.cols()) = wave_rhs;
  return solve_system(p, SurfaceCondition::linearized, omega, nu, b, timings, report);
}

RankineSolver::MatrixXc RankineSolver::solve_system(const Parity& p, SurfaceCondition condition, double omega,
                                                    const Eigen::VectorXd& nu, const MatrixXc& rhs,
                                                    PhaseTimings& timings, LinearSolveReport& report) const {
  try {
    auto t0 = Clock::now();
    if (compressed_) {
      const auto coefficient = surface_coefficients(condition, omega, nu);
      timings.assembly += seconds_since(t0);
      return solve_compressed(p, coefficient, rhs, timings, report);
    }
    MatrixXc a = system(p, condition, omega, nu);
    timings.assembly += seconds_since(t0);
    t0 = Clock::now();
    const DenseLu<Complex> lu(std::move(a));
    {
      std::ostringstream what;
      what << "the Rankine system at omega = " << omega << " rad/s (" << lu.size() << " unknowns)";
      require_regular(lu, what.str());
    }
    timings.factorization += seconds_since(t0);
    t0 = Clock::now();
    MatrixXc sigma = lu.solve(rhs);
    timings.solves += seconds_since(t0);
    report = {};
    return sigma;
  } catch (const ConvergenceError& failure) {
    // A singular or non-converging system at forward speed: name the downstream sawtooth mode when
    // the grid admits it in the steady limit (resistance/sawtooth_mode.hpp); the rows at omega > 0
    // differ from the steady ones, so it is the likely cause, not a proof.
    if (collocation_shift_ == 0.0 || flow_.speed <= 0.0) throw;
    const std::string cause = resistance::sawtooth_mode_cause(surface_mesh_, flow_.speed, env_.g);
    if (cause.empty()) throw;
    throw ConvergenceError(std::string(failure.what()) + "; likely cause: " + cause, failure.iterations(),
                           failure.residual());
  }
}

std::array<RankineSolver::MatrixXc, 2> RankineSolver::wave_forcing(double omega,
                                                                   std::span<const IncidentWave> waves) const {
  const double speed = flow_.speed;
  for (const auto& wave : waves) {
    const double omega0 = std::sqrt(env_.g * wave.wave_number);
    const double omega_e = omega0 - speed * wave.wave_number * std::cos(wave.heading);
    SEAKEEP_REQUIRE(wave.wave_number > 0.0 && (wave.encounter_sign == 1 || wave.encounter_sign == -1) &&
                        std::abs(wave.encounter_sign * omega_e - omega) <= same_frequency * omega * 10.0,
                    "incident wave (k0 = " << wave.wave_number << " 1/m, heading " << wave.heading
                                           << " rad, sign " << wave.encounter_sign << ") meets the ship at "
                                           << omega_e << " rad/s, not at omega = " << omega << " rad/s");
  }
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  const auto nw = static_cast<Eigen::Index>(waves.size());
  // The incident wave on the hull and at the collocation points, at each point and its mirror
  // image; the parity's part of -d phi0/dn on the hull and of -L[phi0] on z = 0.
  MatrixXc dn_port(nb, nw), dn_star(nb, nw), fs_port(nf, nw), fs_star(nf, nw);
  for (Eigen::Index w = 0; w < nw; ++w) {
    const IncidentField field{waves[static_cast<std::size_t>(w)], env_.g};
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Vec3& x = hull_points_[static_cast<std::size_t>(i)];
      const Vec3& nv = hull_normal_vectors_[static_cast<std::size_t>(i)];
      dn_port(i, w) = field.derivative(x, nv);
      dn_star(i, w) = field.derivative(mirrored(x), mirrored(nv));
    }
    for (Eigen::Index r = 0; r < nf; ++r) {
      const std::size_t pt = row_point_[static_cast<std::size_t>(r)];
      const Vec3& x = surface_points_[pt];
      const auto& f = flow_.surface[pt];
      const bool at_rest = !inflow_row_.empty() && inflow_row_[static_cast<std::size_t>(r)] != 0;
      fs_port(r, w) = at_rest ? Complex(0.0) : field.surface_operator(x, f, omega);
      fs_star(r, w) = at_rest ? Complex(0.0) : field.surface_operator(mirrored(x), mirrored(f), omega);
    }
  }
  std::array<MatrixXc, 2> out;
  for (std::size_t q = 0; q < 2; ++q) {
    const double sign = parity_[q].sign;
    out[q].resize(nb + nf, nw);
    out[q].topRows(nb) = -0.5 * (dn_port + sign * dn_star);
    out[q].bottomRows(nf) = -0.5 * (fs_port + sign * fs_star);
  }
  // A wave along x (head or following sea) has no odd part: what the split leaves there is
  // round-off, which GMRES would otherwise iterate on as long as on a real right-hand side.
  for (Eigen::Index w = 0; w < nw; ++w)
    for (std::size_t q = 0; q < 2; ++q)
      if (out[q].col(w).norm() <= parity_round_off * out[1 - q].col(w).norm()) out[q].col(w).setZero();
  return out;
}

FieldSamples RankineSolver::field_at(double omega, std::span<const Vec3> points,
                                     std::span<const IncidentWave> waves) const {
  const Eigen::VectorXd nu = surface_damping(omega);
  const std::array<MatrixXc, 2> forcing = wave_forcing(omega, waves);
  const auto np = static_cast<Eigen::Index>(points.size());
  const auto nw = static_cast<Eigen::Index>(waves.size());
  FieldSamples out{MatrixXc::Zero(np, 6 + nw), {MatrixXc::Zero(np, 6 + nw), MatrixXc::Zero(np, 6 + nw), MatrixXc::Zero(np, 6 + nw)}};
  PhaseTimings unused;
  LinearSolveReport unused_report;
  const std::array<influence::YReflection, 2> reflections{influence::YReflection::even, influence::YReflection::odd};
  for (std::size_t q = 0; q < 2; ++q) {
    const Parity& p = parity_[q];
    const MatrixXc sigma = sources(p, omega, nu, forcing[q], unused, unused_report);
    influence::AssemblyOptions options;
    options.images.y = reflections[q];
    const auto hb = influence::assemble_influence_blocks(points, hull_mesh_, options);
    const auto fb = influence::assemble_influence_blocks(points, surface_mesh_, options);
    const auto nb = static_cast<Eigen::Index>(n_hull_);
    auto apply = [&](const Eigen::MatrixXd& on_hull, const Eigen::MatrixXd& on_surface) -> MatrixXc {
      return on_hull.cast<Complex>() * sigma.topRows(nb) + on_surface.cast<Complex>() * sigma.bottomRows(sigma.rows() - nb);
    };
    const MatrixXc phi = apply(hb.k0, fb.k0);
    std::array<MatrixXc, 3> grad;
    for (std::size_t a = 0; a < 3; ++a) grad[a] = apply(hb.k1[a], fb.k1[a]);
    // The parity's solution holds its own modes and its part of every scattered wave.
    for (Eigen::Index c = 0; c < 3; ++c) {
      const auto j = p.modes[static_cast<std::size_t>(c)];
      out.phi.col(j) = phi.col(c);
      for (std::size_t a = 0; a < 3; ++a) out.grad[a].col(j) = grad[a].col(c);
    }
    out.phi.rightCols(nw) += phi.rightCols(nw);
    for (std::size_t a = 0; a < 3; ++a) out.grad[a].rightCols(nw) += grad[a].rightCols(nw);
  }
  return out;
}

bool RankineSolver::uniform_stream() const {
  if (lateral_flow_) return false;
  return std::all_of(flow_.surface.begin(), flow_.surface.end(),
                     [](const freesurface::SurfaceFlow& f) { return f.dx_w2 == 0.0 && f.phi_zz == 0.0; });
}

SteadyForces RankineSolver::steady_forces() const {
  SEAKEEP_REQUIRE(radiation_condition_.kind == RadiationConditionKind::shifted_collocation && flow_.speed > 0.0 &&
                      uniform_stream(),
                  "the steady problem needs the shifted collocation, U > 0 and the uniform stream (Neumann-Kelvin), "
                  "got U = " << flow_.speed << " m/s");
  const Parity& p = parity_[0];  // the steady flow is y-even
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  MatrixXc b = MatrixXc::Zero(nb + static_cast<Eigen::Index>(n_fs_), 1);
  b.col(0).head(nb) = flow_.speed * normals_.col(0).cast<Complex>();
  SteadyForces out;
  const MatrixXc sigma = solve_system(p, SurfaceCondition::linearized, 0.0, {}, b, out.timings, out.report);
  const auto t0 = Clock::now();
  const std::array<MatrixXc, 4> field = hull_fields(p, sigma);
  const MatrixXc& phi_x = field[1];
  Eigen::MatrixX3d grad_phi(nb, 3);
  for (Eigen::Index c = 0; c < 3; ++c) grad_phi.col(c) = field[static_cast<std::size_t>(c) + 1].col(0).real();
  out.resistance_parts = resistance::near_field_resistance(hull_mesh_, grad_phi, flow_.speed, env_);
  // p = rho U phi_x; n_1, n_3, n_5 and p are y-even, so the starboard half doubles the port half.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // F_1, F_3, F_5
  for (Eigen::Index i = 0; i < nb; ++i) {
    const double pressure = env_.rho * flow_.speed * phi_x(i, 0).real();
    force -= 2.0 * pressure * areas_(i) * Eigen::Vector3d(normals_(i, 0), normals_(i, 2), normals_(i, 4));
  }
  out.wave_resistance = -force(0);
  out.sinkage_force = force(1);
  out.trim_moment = force(2);
  out.timings.forces += seconds_since(t0);
  return out;
}

FrequencyResult RankineSolver::solve(double omega, std::span<const IncidentWave> waves, bool with_elevation) const {
  const Eigen::VectorXd nu = surface_damping(omega);
  const std::array<MatrixXc, 2> forcing = wave_forcing(omega, waves);
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  const auto nw = static_cast<Eigen::Index>(waves.size());
  const Complex i_omega(0.0, omega);
  FrequencyResult out;
  out.omega = omega;
  out.excitation.assign(waves.size(), results::Vector6c::Zero());
  out.froude_krylov.assign(waves.size(), results::Vector6c::Zero());
  if (with_elevation)
    out.elevation = Elevations{MatrixXc::Zero(2 * nf, 6), MatrixXc::Zero(2 * nf, nw)};

  for (Eigen::Index w = 0; w < nw; ++w) {
    const IncidentField field{waves[static_cast<std::size_t>(w)], env_.g};
    // Froude-Krylov over both halves: rho int (i omega phi0 + W . grad phi0) n_k dS, or Tuck's form.
    results::Vector6c fk = results::Vector6c::Zero();
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Vec3& x = hull_points_[static_cast<std::size_t>(i)];
      const Vec3 w_port = w_.row(i).transpose();
      for (int side = 0; side < 2; ++side) {
        const Vec3 xs = side == 0 ? x : mirrored(x);
        const Vec3 ws = side == 0 ? w_port : mirrored(w_port);
        const Complex phi0 = field.phi(xs);
        const Complex pressure = i_omega * phi0 + field.derivative(xs, ws);
        for (int k = 0; k < 6; ++k) {
          const double parity = side == 0 ? 1.0 : y_parity[static_cast<std::size_t>(k)];
          const double nk = parity * normals_(i, k);
          const double mk = parity * m_(i, k);
          fk(k) += env_.rho * areas_(i) * (force_form_ == ForceForm::tuck ? (i_omega * nk - mk) * phi0 : pressure * nk);
        }
      }
    }
    out.froude_krylov[static_cast<std::size_t>(w)] = fk;
    out.excitation[static_cast<std::size_t>(w)] = fk;
  }

  for (std::size_t q = 0; q < 2; ++q) {
    const Parity& p = parity_[q];
    const MatrixXc sigma = sources(p, omega, nu, forcing[q], out.timings, out.linear_solves[q]);
    const auto t0 = Clock::now();
    const MatrixXc t = force(p, sigma, omega);  // 3 x (3 + nw)
    for (Eigen::Index r = 0; r < 3; ++r) {
      const auto k = p.modes[static_cast<std::size_t>(r)];
      for (Eigen::Index c = 0; c < 3; ++c) {
        const auto j = p.modes[static_cast<std::size_t>(c)];
        out.radiation.added_mass(k, j) = t(r, c).real() / (omega * omega);
        out.radiation.damping(k, j) = -t(r, c).imag() / omega;
      }
      for (Eigen::Index w = 0; w < nw; ++w) out.excitation[static_cast<std::size_t>(w)](k) += t(r, 3 + w);
    }
    if (with_elevation) {
      // eta = -(i omega phi + u phi_x + v phi_y) / g at the centroids (the first n_fs surface points).
      std::array<MatrixXc, 3> field;  // phi, phi_x, phi_y at the free-surface points
      if (compressed_) {
        using influence::Quantity;
        std::vector<Quantity> which{Quantity::potential, Quantity::velocity_x};
        if (lateral_flow_) which.push_back(Quantity::velocity_y);
        auto f = compressed_->surface_products(p.index, which, sigma);
        for (std::size_t k = 0; k < f.size(); ++k) field[k] = f[k].topRows(nf);
      } else {
        field[0] = p.fs_k0.topRows(nf).cast<Complex>() * sigma;
        field[1] = p.fs_k1x.topRows(nf).cast<Complex>() * sigma;
        if (lateral_flow_) field[2] = p.fs_k1y.topRows(nf).cast<Complex>() * sigma;
      }
      MatrixXc eta = i_omega * field[0];
      Eigen::VectorXd u(nf), v(nf);
      for (Eigen::Index r = 0; r < nf; ++r) {
        u(r) = flow_.surface[static_cast<std::size_t>(r)].u;
        v(r) = flow_.surface[static_cast<std::size_t>(r)].v;
      }
      eta += u.cast<Complex>().asDiagonal() * field[1];
      if (lateral_flow_) eta += v.cast<Complex>().asDiagonal() * field[2];
      eta *= -1.0 / env_.g;
      Elevations& e = *out.elevation;
      for (Eigen::Index c = 0; c < 3; ++c) {
        const auto j = p.modes[static_cast<std::size_t>(c)];
        e.radiation.col(j).head(nf) = eta.col(c);
        e.radiation.col(j).tail(nf) = p.sign * eta.col(c);
      }
      for (Eigen::Index w = 0; w < nw; ++w) {
        e.diffraction.col(w).head(nf) += eta.col(3 + w);
        e.diffraction.col(w).tail(nf) += p.sign * eta.col(3 + w);
      }
    }
    out.timings.forces += seconds_since(t0);
  }
  return out;
}

results::RadiationCoefficients RankineSolver::radiation(double omega) const { return solve(omega).radiation; }

results::RadiationTable RankineSolver::radiation_table(std::span<const double> omegas) const {
  results::RadiationTable table;
  table.speed = flow_.speed;
  for (const double omega : omegas) {
    try {
      const auto c = radiation(omega);
      table.omega.push_back(omega);
      table.added_mass.push_back(c.added_mass);
      table.damping.push_back(c.damping);
    } catch (...) {
      std::throw_with_nested(Error("Rankine radiation, omega = " + std::to_string(omega) + " rad/s"));
    }
  }
  results::validate(table);
  return table;
}

results::RadiationCoefficients RankineSolver::limit(SurfaceCondition condition) const {
  SEAKEEP_REQUIRE(condition != SurfaceCondition::linearized, "limit() takes rigid_lid or infinite_frequency");
  SEAKEEP_REQUIRE(condition != SurfaceCondition::rigid_lid || flow_.speed == 0.0,
                  "the rigid-lid limit holds at zero speed only, got U = " << flow_.speed << " m/s");
  SEAKEEP_REQUIRE(collocation_shift_ == 0.0, "the free-surface limits need a grid collocated at its centroids "
                                             "(collocation_shift = 0), got a shift of "
                                                 << collocation_shift_ << " panels");
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  results::RadiationCoefficients out;
  for (const Parity& p : parity_) {
    MatrixXc rhs = MatrixXc::Zero(nb + nf, 6);
    for (Eigen::Index c = 0; c < 3; ++c) {
      const auto j = p.modes[static_cast<std::size_t>(c)];
      rhs.col(c).head(nb) = normals_.col(j).cast<Complex>();
      rhs.col(3 + c).head(nb) = m_.col(j).cast<Complex>();
    }
    PhaseTimings unused;
    LinearSolveReport report;
    const MatrixXc s = solve_system(p, condition, 0.0, {}, rhs, unused, report);
    const std::array<MatrixXc, 4> field = hull_fields(p, s);  // phi, grad phi of s_n (0..2) and s_m (3..5)
    const MatrixXc n = normals_.cast<Complex>();
    const MatrixXc phi_n = field[0].leftCols(3);
    const MatrixXc phi_m = field[0].rightCols(3);
    const MatrixXc a = -hull_integral(p, phi_n, n);
    MatrixXc b;
    if (force_form_ == ForceForm::pressure) {
      MatrixXc f = phi_m;
      for (std::size_t c = 0; c < 3; ++c)
        f += w_.col(static_cast<Eigen::Index>(c)).cast<Complex>().asDiagonal() * field[c + 1].leftCols(3);
      b = -hull_integral(p, f, n);
    } else {
      b = hull_integral(p, phi_n, m_.cast<Complex>()) - hull_integral(p, phi_m, n);
    }
    for (Eigen::Index r = 0; r < 3; ++r)
      for (Eigen::Index c = 0; c < 3; ++c) {
        const auto k = p.modes[static_cast<std::size_t>(r)];
        const auto j = p.modes[static_cast<std::size_t>(c)];
        out.added_mass(k, j) = a(r, c).real();
        out.damping(k, j) = b(r, c).real();
      }
  }
  return out;
}

WaveResults wave_results(const RankineSolver& solver, const results::WaveGrid& grid, std::ostream* progress) {
  return wave_results([&solver](double omega, std::span<const IncidentWave> waves) { return solver.solve(omega, waves); },
                      grid, progress);
}

WaveResults wave_results(const SolveAtFrequency& solve, const results::WaveGrid& grid, std::ostream* progress) {
  results::validate(grid);
  const results::EncounterGroups groups = results::group_by_encounter_frequency(grid, same_frequency);
  WaveResults out;
  out.radiation.speed = grid.speed;
  out.excitation.grid = grid;
  out.excitation.force.assign(grid.size(), results::Vector6c::Zero());
  for (std::size_t n = 0; n < groups.omega.size(); ++n) {
    const auto t0 = Clock::now();
    const double omega = groups.omega[n];
    std::vector<IncidentWave> waves;
    for (const std::size_t i : groups.points[n]) {
      const std::size_t h = i / grid.n_frequencies(), f = i % grid.n_frequencies();
      waves.push_back({grid.headings[h], grid.wave_number(f), grid.encounter_sign(h, f)});
    }
    FrequencyResult r;
    try {
      r = solve(omega, waves);
    } catch (...) {
      std::throw_with_nested(Error("Rankine solver at encounter frequency " + std::to_string(omega) + " rad/s"));
    }
    out.radiation.omega.push_back(omega);
    out.radiation.added_mass.push_back(r.radiation.added_mass);
    out.radiation.damping.push_back(r.radiation.damping);
    for (std::size_t w = 0; w < waves.size(); ++w) out.excitation.force[groups.points[n][w]] = r.excitation[w];
    out.timings.assembly += r.timings.assembly;
    out.timings.factorization += r.timings.factorization;
    out.timings.solves += r.timings.solves;
    out.timings.forces += r.timings.forces;
    if (progress)
      *progress << "seakeep: rankine: frequency " << n + 1 << "/" << groups.omega.size() << ", omega = " << omega
                << " rad/s (tau = " << omega * grid.speed / grid.g << "), " << waves.size() << " wave"
                << (waves.size() == 1 ? "" : "s") << ", " << seconds_since(t0) << " s\n";
  }
  results::validate(out.radiation);
  results::validate(out.excitation);
  return out;
}

}  // namespace seakeep::frequency
