// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include "seakeep/core/dense_lu.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/influence/influence_blocks.hpp"
#include "seakeep/resistance/sawtooth_mode.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <vector>

namespace seakeep::resistance {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Index of K2xx in influence::gradient_components.
constexpr std::size_t xx = 0;

// Free-surface evaluation points per assembly call: bounds the K0/K1/K2 scratch blocks to
// 10 x 8 x chunk x N bytes (80 MB at N = 4000) instead of 10 full n_fs x N matrices.
constexpr std::size_t surface_chunk = 256;

// The free-surface evaluation points: the panel centroids (for the elevations, and the shifted
// collocation points of all rows but the most upstream one of each grid line), then the point
// ahead of the grid of each line's most upstream row. row_point[r] is the point of row r.
struct SurfacePoints {
  std::vector<Vec3> points;
  std::vector<std::size_t> row_point;
};

SurfacePoints surface_points(const freesurface::FreeSurfaceGrid& grid) {
  SurfacePoints s{influence::panel_centroids(grid.mesh()), std::vector<std::size_t>(grid.n_panels())};
  for (std::size_t p = 0; p < grid.n_panels(); ++p) {
    if (const auto up = grid.upstream_neighbour(p)) {
      s.row_point[p] = *up;
    } else {
      s.row_point[p] = s.points.size();
      s.points.push_back(grid.collocation_point(p));
    }
  }
  return s;
}

}  // namespace

double resistance_coefficient(double resistance, double rho, double speed, double area) {
  SEAKEEP_REQUIRE(rho > 0.0 && std::isfinite(rho), "rho must be > 0 kg/m^3, got " << rho);
  SEAKEEP_REQUIRE(speed > 0.0 && std::isfinite(speed), "speed must be > 0 m/s, got " << speed);
  SEAKEEP_REQUIRE(area > 0.0 && std::isfinite(area), "reference area must be > 0 m^2, got " << area);
  return resistance / (0.5 * rho * speed * speed * area);
}

SteadySolution solve_steady_neumann_kelvin(const mesh::PanelMesh& hull, const freesurface::FreeSurfaceGrid& grid,
                                           double speed, const Environment& environment,
                                           const Vec3& reference_point) {
  SEAKEEP_REQUIRE(speed > 0.0 && std::isfinite(speed),
                  "the steady Neumann-Kelvin problem needs a forward speed U > 0 m/s, got U = " << speed);
  SEAKEEP_REQUIRE(environment.rho > 0.0 && environment.g > 0.0,
                  "rho and g must be > 0, got " << environment.rho << ", " << environment.g);
  SEAKEEP_REQUIRE(hull.has_port_starboard_symmetry(),
                  "the steady solver needs the port half of a symmetric hull, got '" << hull.name() << "'");
  SEAKEEP_REQUIRE(grid.options().collocation_shift == freesurface::recommended_collocation_shift,
                  "the steady Neumann-Kelvin problem needs the radiation condition: a grid with collocation_shift = "
                      << freesurface::recommended_collocation_shift << ", got "
                      << grid.options().collocation_shift);
  const double g = environment.g;
  const std::size_t n_hull = hull.n_panels();
  const std::size_t n_fs = grid.n_panels();
  const auto nb = static_cast<Eigen::Index>(n_hull);
  const auto nf = static_cast<Eigen::Index>(n_fs);
  const Eigen::Index n = nb + nf;

  SteadySolution out;
  out.speed = speed;
  out.n_unknowns = static_cast<std::size_t>(n);
  auto t0 = Clock::now();

  // Hull rows: n . grad phi (fluid side) = U n_x; phi_x kept for the pressure.
  const std::vector<Vec3> hull_points = influence::panel_centroids(hull);
  const std::vector<Vec3> hull_normals = influence::panel_normals(hull);
  influence::AssemblyOptions on_hull;
  on_hull.blocks = {.potential = false, .velocity = true, .gradient = false, .normal_velocity = true};
  on_hull.images.y = influence::YReflection::even;
  on_hull.side = influence::PlaneSide::positive;
  on_hull.target_normals = hull_normals;
  Eigen::MatrixXd a(n, n);
  std::array<Eigen::MatrixXd, 3> hull_k1;  // grad phi at the hull centroids, fluid side
  {
    const auto hb = influence::assemble_influence_blocks(hull_points, hull, on_hull);
    const auto hf = influence::assemble_influence_blocks(hull_points, grid.mesh(), on_hull);
    a.topLeftCorner(nb, nb) = hb.kn;
    a.topRightCorner(nb, nf) = hf.kn;
    for (std::size_t c = 0; c < 3; ++c) {
      hull_k1[c].resize(nb, n);
      hull_k1[c] << hb.k1[c], hf.k1[c];
    }
  }

  // Free-surface rows: g K1z + U^2 K2xx at the shifted collocation points, z = 0- (the -sigma/2
  // jump of phi_z on the panel that contains the point); K1x at the centroids for eta.
  const SurfacePoints sp = surface_points(grid);
  std::vector<std::ptrdiff_t> point_row(sp.points.size(), -1);
  for (std::size_t r = 0; r < n_fs; ++r) point_row[sp.row_point[r]] = static_cast<std::ptrdiff_t>(r);
  influence::AssemblyOptions on_fs;
  on_fs.blocks = {.potential = false, .velocity = true, .gradient = true, .normal_velocity = false};
  on_fs.images.y = influence::YReflection::even;
  on_fs.side = influence::PlaneSide::negative;
  Eigen::MatrixXd surface_kx(nf, n);
  const double u2 = speed * speed;
  for (std::size_t first = 0; first < sp.points.size(); first += surface_chunk) {
    const std::size_t count = std::min(surface_chunk, sp.points.size() - first);
    const std::span<const Vec3> targets(sp.points.data() + first, count);
    const auto fb = influence::assemble_influence_blocks(targets, hull, on_fs);
    const auto ff = influence::assemble_influence_blocks(targets, grid.mesh(), on_fs);
    for (std::size_t c = 0; c < count; ++c) {
      const std::size_t point = first + c;
      const auto i = static_cast<Eigen::Index>(c);
      if (point < n_fs) {
        const auto row = static_cast<Eigen::Index>(point);
        surface_kx.row(row).head(nb) = fb.k1[0].row(i);
        surface_kx.row(row).tail(nf) = ff.k1[0].row(i);
      }
      if (point_row[point] >= 0) {
        const Eigen::Index row = nb + point_row[point];
        a.row(row).head(nb) = g * fb.k1[2].row(i) + u2 * fb.k2[xx].row(i);
        a.row(row).tail(nf) = g * ff.k1[2].row(i) + u2 * ff.k2[xx].row(i);
      }
    }
  }
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < nb; ++i) b(i) = speed * hull_normals[static_cast<std::size_t>(i)].x();
  out.timings.assembly = seconds_since(t0);

  t0 = Clock::now();
  const DenseLu<double> lu(std::move(a));
  out.timings.factorization = seconds_since(t0);
  out.reciprocal_condition = lu.reciprocal_condition();
  {
    std::ostringstream what;
    what << "the steady Neumann-Kelvin system (" << n << " unknowns, U = " << speed << " m/s, grid '"
         << grid.mesh().name() << "')";
    try {
      require_regular(lu, what.str());
    } catch (const ConvergenceError& singular) {
      // Name the cause when it is the shifted collocation's downstream mode (sawtooth_mode.hpp).
      const std::string cause = sawtooth_mode_cause(grid.mesh(), speed, environment.g);
      if (cause.empty()) throw;
      throw ConvergenceError(std::string(singular.what()) + "; " + cause, singular.iterations(), singular.residual());
    }
  }
  t0 = Clock::now();
  const Eigen::VectorXd sigma = lu.solve(b);
  out.timings.solve = seconds_since(t0);

  t0 = Clock::now();
  out.hull_sources = sigma.head(nb);
  out.surface_sources = sigma.tail(nf);
  // p = rho U phi_x; F = -int p n dS over both halves: n_x, n_z, n_5 and p are y-even, so the
  // starboard half doubles the port half's integral.
  Eigen::MatrixX3d grad_phi(nb, 3);
  for (std::size_t c = 0; c < 3; ++c) grad_phi.col(static_cast<Eigen::Index>(c)) = hull_k1[c] * sigma;
  const auto phi_x = grad_phi.col(0);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // F_1, F_3, F_5
  for (std::size_t i = 0; i < n_hull; ++i) {
    const auto& panel = hull.panel(i);
    const Vec3& nv = panel.normal();
    const Vec3 r = panel.centroid() - reference_point;
    const double n5 = r.z() * nv.x() - r.x() * nv.z();
    const double p = environment.rho * speed * phi_x(static_cast<Eigen::Index>(i));
    force -= 2.0 * p * panel.area() * Eigen::Vector3d(nv.x(), nv.z(), n5);
  }
  out.wave_resistance = -force(0);
  out.resistance_parts = near_field_resistance(hull, grad_phi, speed, environment);
  out.sinkage_force = force(1);
  out.trim_moment = force(2);
  out.wetted_surface = hull.wetted_area();
  out.wave_resistance_coefficient =
      resistance_coefficient(out.wave_resistance, environment.rho, speed, out.wetted_surface);
  const Eigen::VectorXd eta = (speed / g) * (surface_kx * sigma);
  out.elevation.resize(2 * nf);
  out.elevation << eta, eta;
  out.timings.outputs = seconds_since(t0);
  return out;
}

}  // namespace seakeep::resistance
