// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/timedomain/time_domain_solver.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/free_surface_flow.hpp"
#include "seakeep/freesurface/surface_differences.hpp"
#include "seakeep/influence/influence_blocks.hpp"

#include <chrono>
#include <cmath>
#include <ostream>

namespace seakeep::timedomain {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// [left | right] column concatenation.
Eigen::MatrixXd columns(const Eigen::MatrixXd& left, const Eigen::MatrixXd& right) {
  Eigen::MatrixXd m(left.rows(), left.cols() + right.cols());
  m << left, right;
  return m;
}
// dst = [left | right]^T, written in place: the N x N and n_fs x N blocks are not copied first.
void assign_transposed(Eigen::Ref<Eigen::MatrixXd> dst, const Eigen::Ref<const Eigen::MatrixXd>& left,
                       const Eigen::Ref<const Eigen::MatrixXd>& right) {
  dst.topRows(left.cols()) = left.transpose();
  dst.bottomRows(right.cols()) = right.transpose();
}

// P^T R for a tall P (N x m, contiguous columns) and a thin R (N x k, a few problems): one pass
// over P, its columns shared among the threads. Eigen's GEMM packs all of P on every call on one
// thread: 4 to 13 times slower with two problems at N = 2400 ... 8100 (bench_time_step).
Eigen::MatrixXd transposed_times(const Eigen::Ref<const Eigen::MatrixXd>& p, const Eigen::Ref<const Eigen::MatrixXd>& r) {
  Eigen::MatrixXd out(p.cols(), r.cols());
  const Eigen::Index m = p.cols();
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(static) if (p.size() >= 262144)
#endif
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index c = 0; c < r.cols(); ++c) out(j, c) = p.col(j).dot(r.col(c));
  return out;
}

}  // namespace

Eigen::VectorXd double_body_initial_potential(const baseflow::DoubleBodyFlow& flow,
                                              const freesurface::FreeSurfaceGrid& grid, double speed) {
  SEAKEEP_REQUIRE(flow.speed() > 0.0, "the double-body flow must be solved at U > 0, got U = " << flow.speed());
  const auto points = influence::panel_centroids(grid.mesh());
  const auto values = flow.evaluate(points, influence::Order::potential);
  Eigen::VectorXd phi(static_cast<Eigen::Index>(points.size()));
  // Phi_B = -U x + phi_B, linear in U.
  for (std::size_t p = 0; p < points.size(); ++p)
    phi(static_cast<Eigen::Index>(p)) = (values[p].potential + flow.speed() * points[p].x()) * speed / flow.speed();
  return phi;
}

TimeDomainSolver::TimeDomainSolver(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                                   influence::YReflection parity, Environment environment, Vec3 reference_point,
                                   SolverOptions options)
    : n_hull_(hull.n_panels()), n_fs_(grid.n_panels()), derivatives_(options.derivatives), env_(environment) {
  SEAKEEP_REQUIRE(hull.has_port_starboard_symmetry(),
                  "the time-domain solver needs the port half of a symmetric hull, got '" << hull.name() << "'");
  SEAKEEP_REQUIRE(grid.options().collocation_shift == 0.0,
                  "the time-domain solver collocates at the free-surface centroids: build the grid with "
                  "collocation_shift = 0, got "
                      << grid.options().collocation_shift);
  SEAKEEP_REQUIRE(parity != influence::YReflection::none, "the time-domain solver needs the even or the odd parity");
  SEAKEEP_REQUIRE(env_.rho > 0.0 && env_.g > 0.0, "rho and g must be > 0, got " << env_.rho << ", " << env_.g);
  const bool even = parity == influence::YReflection::even;
  modes_ = even ? std::array<int, 3>{0, 2, 4} : std::array<int, 3>{1, 3, 5};
  parity_sign_ = even ? 1.0 : -1.0;
  nu_ = freesurface::beach_damping(grid, options.beach, env_.g);
  if (derivatives_ == SurfaceDerivatives::finite_difference) {
    dx_ = freesurface::x_derivative(grid, parity_sign_, &beside_hull_);
    interior_ = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n_fs_));
    for (std::size_t k = 0; k < grid.n_lines(); ++k)
      interior_(static_cast<Eigen::Index>(grid.index(grid.n_streamwise() - 1, k))) = 0.0;
  }

  const auto t0 = Clock::now();
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  const Eigen::Index n = nb + nf;
  normals_.resize(nb, 6);
  const baseflow::DoubleBodyFlow* db = options.double_body;
  if (db != nullptr)
    SEAKEEP_REQUIRE(db->speed() > 0.0 && db->hull().n_panels() == n_hull_ &&
                        derivatives_ == SurfaceDerivatives::finite_difference,
                    "the double-body time domain needs a double-body flow solved at U > 0 on this hull ("
                        << n_hull_ << " panels, got " << db->hull().n_panels() << ") and the finite-difference "
                        << "surface derivatives");
  // The base flow at U = 1 on the hull: W and m_j.
  const baseflow::HullFlow unit_stream = db != nullptr
                                             ? baseflow::hull_flow(*db, options.m_terms, reference_point)
                                             : baseflow::uniform_stream_hull_flow(hull, 1.0, reference_point);
  const double unit = db != nullptr ? 1.0 / db->speed() : 1.0;
  Eigen::MatrixXd w_unit(nb, 3);
  m_unit_.resize(nb, 6);
  Eigen::MatrixXd weight(nb, 3);  // 2 n_k dS for the parity's modes (the mirror half doubles them)
  for (Eigen::Index i = 0; i < nb; ++i) {
    const auto& panel = hull.panel(static_cast<std::size_t>(i));
    normals_.row(i).head<3>() = panel.normal().transpose();
    normals_.row(i).tail<3>() = (panel.centroid() - reference_point).cross(panel.normal()).transpose();
    m_unit_.row(i) = unit * unit_stream.m[static_cast<std::size_t>(i)].transpose();
    w_unit.row(i) = unit * unit_stream.velocity[static_cast<std::size_t>(i)].transpose();
    for (Eigen::Index r = 0; r < 3; ++r) weight(i, r) = 2.0 * panel.area() * normals_(i, modes_[static_cast<std::size_t>(r)]);
  }

  // A^T and the right-hand sides of A^T X = [K1z (; K1x (; K2xx))]_FS^T and the force rows^T. The
  // influence blocks live only in this scope, so they are freed before the LU (peak memory).
  Eigen::MatrixXd at, rhs;
  Eigen::Index n_rows = 0;
  {
    const auto hull_points = influence::panel_centroids(hull);
    const auto hull_normals = influence::panel_normals(hull);
    const auto fs_points = influence::panel_centroids(grid.mesh());
    influence::AssemblyOptions on_hull;
    on_hull.blocks.normal_velocity = true;
    on_hull.images.y = parity;
    on_hull.side = influence::PlaneSide::positive;  // fluid side of the hull panels
    on_hull.target_normals = hull_normals;
    influence::AssemblyOptions on_fs;
    on_fs.blocks.gradient = derivatives_ == SurfaceDerivatives::thesis;
    on_fs.images.y = parity;
    on_fs.side = influence::PlaneSide::negative;  // z = 0-: phi_z = -sigma/2 on the own panel
    const auto hb = influence::assemble_influence_blocks(hull_points, hull, on_hull);
    const auto hf = influence::assemble_influence_blocks(hull_points, grid.mesh(), on_hull);
    const auto fb = influence::assemble_influence_blocks(fs_points, hull, on_fs);
    const auto ff = influence::assemble_influence_blocks(fs_points, grid.mesh(), on_fs);
    constexpr std::size_t xx = 0;  // influence::gradient_components
    at.resize(n, n);
    assign_transposed(at.leftCols(nb), hb.kn, hf.kn);
    assign_transposed(at.rightCols(nf), fb.k0, ff.k0);
    const Eigen::Index n_blocks = derivatives_ == SurfaceDerivatives::finite_difference ? 1
                                  : derivatives_ == SurfaceDerivatives::panel            ? 2
                                                                                         : 3;
    const auto n_side = static_cast<Eigen::Index>(beside_hull_.size());
    dy_column_ = n_blocks * nf + n_side;
    n_rows = dy_column_ + (db != nullptr ? nf : 0);
    rhs.resize(n, n_rows + 6);
    // The sheet's d_y rows: beside the hull (the differences' correction) and, for the double body, everywhere.
    if (db != nullptr) {
      // d_y over all centroids from the sheet, and the base flow on z = 0 at U = 1.
      assign_transposed(rhs.middleCols(dy_column_, nf), fb.k1[1], ff.k1[1]);
      const auto flow = freesurface::surface_flow(*db, fs_points);
      u_unit_.resize(nf);
      v_unit_.resize(nf);
      phi_zz_unit_.resize(nf);
      dx_w2_unit_.resize(nf);
      dy_w2_unit_.resize(nf);
      for (Eigen::Index p = 0; p < nf; ++p) {
        const auto& f = flow[static_cast<std::size_t>(p)];
        u_unit_(p) = unit * f.u;
        v_unit_(p) = unit * f.v;
        phi_zz_unit_(p) = unit * f.phi_zz;
        dx_w2_unit_(p) = unit * unit * f.dx_w2;
        dy_w2_unit_(p) = unit * unit * f.dy_w2;
      }
    }
    if (n_side > 0) {
      // d_y beside the hull from the sheet (K1y A^-1): only the -y' d_y correction of those rows.
      for (Eigen::Index r = 0; r < n_side; ++r) {
        const auto panel = static_cast<Eigen::Index>(beside_hull_[static_cast<std::size_t>(r)].panel);
        assign_transposed(rhs.col(n_blocks * nf + r), fb.k1[1].row(panel), ff.k1[1].row(panel));
      }
    }
    assign_transposed(rhs.middleCols(0, nf), fb.k1[2], ff.k1[2]);
    if (n_blocks > 1) assign_transposed(rhs.middleCols(nf, nf), fb.k1[0], ff.k1[0]);
    if (n_blocks > 2) assign_transposed(rhs.middleCols(2 * nf, nf), fb.k2[xx], ff.k2[xx]);
    rhs.middleCols(n_rows, 3) = env_.rho * (columns(hb.k0, hf.k0).transpose() * weight);
    // rho int (w_B . grad phi) n_k dS: the fluid-side gradient rows weighted by the base flow at U = 1.
    rhs.middleCols(n_rows + 3, 3).setZero();
    for (std::size_t c = 0; c < 3; ++c)
      if (!w_unit.col(static_cast<Eigen::Index>(c)).isZero(0.0))
        rhs.middleCols(n_rows + 3, 3) += env_.rho * (columns(hb.k1[c], hf.k1[c]).transpose() *
                                                     (w_unit.col(static_cast<Eigen::Index>(c)).asDiagonal() * weight));
  }
  build_seconds_ = seconds_since(t0);

  const auto t1 = Clock::now();
  const DenseLu<double> lu(std::move(at));
  factor_seconds_ = seconds_since(t1);
  const auto t2 = Clock::now();
  pt_ = lu.solve(rhs);
  rhs.resize(0, 0);
  force_t_ = pt_.rightCols(6);
  pt_.conservativeResize(Eigen::NoChange, n_rows);
  precompute_seconds_ = seconds_since(t2);
}

void TimeDomainSolver::rates(std::span<const Problem> problems, double t, const Eigen::MatrixXd& phi,
                             const Eigen::MatrixXd& eta, Eigen::MatrixXd& phi_t, Eigen::MatrixXd& eta_t,
                             std::vector<Vector6d>* force) const {
  const auto nb = static_cast<Eigen::Index>(n_hull_);
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  const auto np = static_cast<Eigen::Index>(problems.size());
  const double g = env_.g;
  Eigen::MatrixXd r(nb + nf, np), r_dot(nb + nf, np);
  Eigen::VectorXd u(np), u_dot(np);
  for (Eigen::Index c = 0; c < np; ++c) {
    const Problem& pr = problems[static_cast<std::size_t>(c)];
    const Sample s = pr.stream.at(t);
    u(c) = s.value;
    u_dot(c) = s.rate;
    auto hull = r.col(c).head(nb);
    auto hull_dot = r_dot.col(c).head(nb);
    hull.setZero();
    hull_dot.setZero();
    if (pr.steady_disturbance) {
      hull = s.value * normals_.col(0);
      hull_dot = s.rate * normals_.col(0);
    }
    if (pr.mode >= 0) {
      const Sample q = pr.motion(t);
      hull += q.rate * normals_.col(pr.mode) + (q.value * s.value) * m_unit_.col(pr.mode);
      hull_dot += q.acceleration * normals_.col(pr.mode) + (q.rate * s.value + q.value * s.rate) * m_unit_.col(pr.mode);
    }
  }
  r.bottomRows(nf) = phi;
  const Eigen::MatrixXd d = transposed_times(pt_, r);  // phi_z (, phi_x (, phi_xx))
  const auto phi_z = d.topRows(nf);
  if (derivatives_ == SurfaceDerivatives::finite_difference) {
    Eigen::MatrixXd phi_x = dx_ * phi, eta_x = dx_ * eta;
    if (!beside_hull_.empty()) {
      const auto n_side = static_cast<Eigen::Index>(beside_hull_.size());
      const auto phi_y = d.middleRows(nf, n_side);  // the rows of P^T r beside the hull
      const Eigen::MatrixXd eta_y = transposed_times(pt_.block(nb, nf, nf, n_side), eta);
      for (Eigen::Index q = 0; q < n_side; ++q) {
        const auto& side = beside_hull_[static_cast<std::size_t>(q)];
        phi_x.row(static_cast<Eigen::Index>(side.panel)) -= side.slope * phi_y.row(q);
        eta_x.row(static_cast<Eigen::Index>(side.panel)) -= side.slope * eta_y.row(q);
      }
    }
    if (u_unit_.size() == 0) {
      phi_t = phi_x * u.asDiagonal() - g * eta;
      eta_t = phi_z + eta_x * u.asDiagonal();
    } else {  // double body (SolverOptions::double_body)
      const auto phi_y = d.middleRows(dy_column_, nf);
      const Eigen::MatrixXd eta_y = transposed_times(pt_.block(nb, dy_column_, nf, nf), eta);
      const Eigen::MatrixXd w_phi = u_unit_.asDiagonal() * phi_x + v_unit_.asDiagonal() * phi_y;
      const Eigen::MatrixXd w_eta = u_unit_.asDiagonal() * eta_x + v_unit_.asDiagonal() * eta_y;
      const Eigen::MatrixXd w2_phi = dx_w2_unit_.asDiagonal() * phi_x + dy_w2_unit_.asDiagonal() * phi_y;
      phi_t = -w_phi * u.asDiagonal() - g * eta;
      eta_t = phi_z + w2_phi * (u.array().square() / (2.0 * g)).matrix().asDiagonal() - w_eta * u.asDiagonal() +
              (phi_zz_unit_.asDiagonal() * eta) * u.asDiagonal();
    }
  } else {
    const auto phi_x = d.middleRows(nf, nf);
    phi_t = phi_x * u.asDiagonal() - g * eta;
    if (derivatives_ == SurfaceDerivatives::panel) {
      // eta_x: the in-plane x-derivative of the sheet whose trace is eta.
      eta_t = phi_z + transposed_times(pt_.block(nb, nf, nf, nf), eta) * u.asDiagonal();
    } else {
      // eta_x = -(phi_tx - U phi_xx) / g (the thesis; erratum E7 for the sign).
      r_dot.bottomRows(nf) = phi_t;
      const Eigen::MatrixXd phi_tx = transposed_times(pt_.middleCols(nf, nf), r_dot);
      eta_t = phi_z - (phi_tx - d.bottomRows(nf) * u.asDiagonal()) * (u / g).asDiagonal();
    }
  }
  eta_t -= (2.0 * nu_).asDiagonal() * eta;
  eta_t += (nu_.array().square() / g).matrix().asDiagonal() * phi;
  if (derivatives_ == SurfaceDerivatives::finite_difference) {  // the inflow edge stays at rest
    phi_t = interior_.asDiagonal() * phi_t;
    eta_t = interior_.asDiagonal() * eta_t;
  }
  if (force == nullptr) return;
  r_dot.bottomRows(nf) = phi_t;
  // F = rho int (phi_t + W . grad phi) n dS = force rows: K0_B sigma_dot + U (w_B . K1_B) sigma.
  const Eigen::MatrixXd f0 = force_t_.leftCols(3).transpose() * r_dot;
  const Eigen::MatrixXd f1 = force_t_.rightCols(3).transpose() * r;
  force->assign(problems.size(), Vector6d::Zero());
  for (Eigen::Index c = 0; c < np; ++c)
    for (Eigen::Index k = 0; k < 3; ++k)
      (*force)[static_cast<std::size_t>(c)](modes_[static_cast<std::size_t>(k)]) = f0(k, c) + u(c) * f1(k, c);
}

History TimeDomainSolver::run(std::span<const Problem> problems, const RunOptions& options) const {
  SEAKEEP_REQUIRE(options.time_step > 0.0 && std::isfinite(options.time_step),
                  "time step must be > 0 s, got " << options.time_step);
  SEAKEEP_REQUIRE(options.duration > 0.0 && std::isfinite(options.duration),
                  "duration must be > 0 s, got " << options.duration);
  SEAKEEP_REQUIRE(!problems.empty(), "a time-domain run needs at least one problem");
  const auto nf = static_cast<Eigen::Index>(n_fs_);
  const auto np = static_cast<Eigen::Index>(problems.size());
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(nf, np), eta = Eigen::MatrixXd::Zero(nf, np);
  for (std::size_t c = 0; c < problems.size(); ++c) {
    const Problem& pr = problems[c];
    SEAKEEP_REQUIRE(pr.stream.speed >= 0.0 && pr.stream.ramp_time >= 0.0,
                    "problem " << c << ": speed and ramp time must be >= 0, got " << pr.stream.speed << " m/s, "
                               << pr.stream.ramp_time << " s");
    SEAKEEP_REQUIRE(!pr.steady_disturbance || parity_sign_ > 0.0,
                    "problem " << c << ": the steady disturbance is y-even; this solver has the odd parity");
    SEAKEEP_REQUIRE(!pr.steady_disturbance || u_unit_.size() == 0,
                    "problem " << c << ": the double-body time domain solves forced motions only (the steady "
                               << "problem's forcing is not implemented)");
    if (pr.mode >= 0) {
      SEAKEEP_REQUIRE(pr.mode < 6 && (pr.mode % 2 == 0) == (parity_sign_ > 0.0),
                      "problem " << c << ": mode " << pr.mode + 1 << " is not of this solver's parity");
      SEAKEEP_REQUIRE(static_cast<bool>(pr.motion), "problem " << c << ": forced mode " << pr.mode + 1 << " has no motion");
    }
    if (pr.initial_potential.size() != 0) {
      SEAKEEP_REQUIRE(pr.initial_potential.size() == nf,
                      "problem " << c << ": initial potential has " << pr.initial_potential.size()
                                 << " values for " << nf << " free-surface panels");
      phi.col(static_cast<Eigen::Index>(c)) = pr.initial_potential;
    }
  }
  const double dt = options.time_step;
  const auto n_steps = static_cast<std::size_t>(std::ceil(options.duration / dt - 1e-9));
  History h;
  h.time.reserve(n_steps + 1);
  h.force.assign(problems.size(), {});
  std::vector<Vector6d> f;
  Eigen::MatrixXd k1p, k1e, k2p, k2e, k3p, k3e, k4p, k4e;
  const auto t0 = Clock::now();
  for (std::size_t step = 0; step <= n_steps; ++step) {
    const double t = static_cast<double>(step) * dt;
    rates(problems, t, phi, eta, k1p, k1e, &f);
    h.time.push_back(t);
    for (std::size_t c = 0; c < problems.size(); ++c) h.force[c].push_back(f[c]);
    if (options.snapshot_every > 0 && step % options.snapshot_every == 0) {
      h.snapshot_time.push_back(t);
      h.snapshot_eta.push_back(eta);
    }
    if (!phi.allFinite() || !eta.allFinite())
      throw ConvergenceError("time-domain run blew up at step " + std::to_string(step) + " (t = " +
                             std::to_string(t) + " s): reduce the time step or check the grid and beach",
                           static_cast<int>(step), phi.cwiseAbs().maxCoeff());
    if (step == n_steps) break;
    if (options.scheme == Scheme::heun) {
      rates(problems, t + dt, phi + dt * k1p, eta + dt * k1e, k2p, k2e, nullptr);
      phi += 0.5 * dt * (k1p + k2p);
      eta += 0.5 * dt * (k1e + k2e);
    } else {
      rates(problems, t + 0.5 * dt, phi + 0.5 * dt * k1p, eta + 0.5 * dt * k1e, k2p, k2e, nullptr);
      rates(problems, t + 0.5 * dt, phi + 0.5 * dt * k2p, eta + 0.5 * dt * k2e, k3p, k3e, nullptr);
      rates(problems, t + dt, phi + dt * k3p, eta + dt * k3e, k4p, k4e, nullptr);
      phi += dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
      eta += dt / 6.0 * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
    }
    if (options.progress != nullptr && n_steps >= 10 && (step + 1) % (n_steps / 10) == 0)
      *options.progress << "  time domain: step " << step + 1 << " / " << n_steps << " (t = " << t + dt << " s)\n"
                        << std::flush;
  }
  h.seconds_stepping = seconds_since(t0);
  return h;
}

}  // namespace seakeep::timedomain
