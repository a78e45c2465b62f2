// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/strip/strip_theory.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/strip/lewis_form.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>


namespace seakeep::strip {

namespace {

using Complex = std::complex<double>;
using results::Matrix6;
using results::Vector6c;
constexpr Complex I(0.0, 1.0);

// Two encounter frequencies closer than this relative difference share one section solve.
constexpr double same_frequency = 1e-12;

// Global DOF index d (0..5) -> section mode, or -1 for surge.
int base_mode(int d) {
  switch (d) {
    case 1: return sway;
    case 2: return heave;
    case 3: return roll;
    case 4: return heave;
    case 5: return sway;
    default: return -1;
  }
}
// e_d(x): n_d = e_d(x) n_b(d) on a slender hull; and its x-derivative.
double e_of(int d, double x) { return d == 4 ? -x : (d == 5 ? x : 1.0); }
double de_of(int d) { return d == 4 ? -1.0 : (d == 5 ? 1.0 : 0.0); }
// h_d(x): phi_d = h_d psi_b(d) (STF eq. 15-16 with the m-terms of the uniform stream).
Complex h_of(int d, double x, double omega, double speed) {
  if (d == 4) return -I * omega * x + speed;
  if (d == 5) return I * omega * x - speed;
  return I * omega;
}

// P = rho int_c psi_l n_k ds = -(a - i b/omega), the sectional complex coefficient.
Complex sectional(const SectionSolution& s, int k, int l) {
  return -(s.added_mass(k, l) - I * s.damping(k, l) / s.omega);
}

}  // namespace

StripGeometry strip_geometry(const hull::HalfBreadthHull& hull, const StationOptions& options) {
  return {sections_from_hull(hull, options), transom_section(hull, options)};
}

StripGeometry strip_geometry(const mesh::PanelMesh& mesh, const StationOptions& options) {
  return {sections_from_mesh(mesh, options), transom_section(mesh, options)};
}

StripSolution solve_strips(const StripGeometry& geometry, double omega, const Environment& env,
                           const StripOptions& options) {
  SEAKEEP_REQUIRE(!geometry.sections.empty(), "strip: the hull has no sections");
  StripSolution out;
  out.omega = omega;
  out.sections.resize(geometry.sections.size());
  out.solved.assign(geometry.sections.size(), 0);
  // Sections are independent: solve them in parallel; the first failure is rethrown after the loop.
  std::vector<std::exception_ptr> errors(geometry.sections.size());
  const auto n = static_cast<std::ptrdiff_t>(geometry.sections.size());
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (geometry.sections[i].is_empty()) continue;
    try {
      out.sections[i] = options.method == SectionMethod::Lewis
                            ? solve_lewis_section(fit_lewis_form(geometry.sections[i]), omega, env)
                            : solve_section(geometry.sections[i], omega, env, options.section);
      out.solved[i] = true;
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!errors[i]) continue;
    try {
      std::rethrow_exception(errors[i]);
    } catch (...) {
      std::throw_with_nested(Error("strip: section " + std::to_string(i) + " at x = " +
                                   std::to_string(geometry.sections[i].x) + " m, omega = " + std::to_string(omega) +
                                   " rad/s"));
    }
  }
  if (options.transom_terms && !geometry.transom.is_empty()) {
    out.transom = options.method == SectionMethod::Lewis
                      ? solve_lewis_section(fit_lewis_form(geometry.transom), omega, env)
                      : solve_section(geometry.transom, omega, env, options.section);
    out.has_transom = true;
  }
  return out;
}

results::RadiationCoefficients global_radiation(const StripGeometry& geometry, const StripSolution& solution,
                                                double speed, const StripOptions& options) {
  const double omega = solution.omega;
  results::RadiationCoefficients out;
  for (int k = 1; k < 6; ++k)
    for (int j = 1; j < 6; ++j) {
      const int bk = base_mode(k);
      const int bj = base_mode(j);
      if (mode_parity(bk) != mode_parity(bj)) continue;
      Complex t = 0.0;
      for (std::size_t i = 0; i < geometry.sections.size(); ++i) {
        if (!solution.solved[i]) continue;
        const double x = geometry.sections[i].x;
        t += geometry.sections[i].weight * (I * omega * e_of(k, x) + speed * de_of(k)) * h_of(j, x, omega, speed) *
             sectional(solution.sections[i], bk, bj);
      }
      if (options.transom_terms && solution.has_transom) {
        const double xa = geometry.transom.x;
        t += speed * e_of(k, xa) * h_of(j, xa, omega, speed) * sectional(solution.transom, bk, bj);
      }
      out.added_mass(k, j) = t.real() / (omega * omega);
      out.damping(k, j) = -t.imag() / omega;
    }
  return out;
}

Vector6c exciting_force(const StripGeometry& geometry, const StripSolution& solution, double speed, double heading,
                        double omega_wave, const Environment& env) {
  const double k0 = omega_wave * omega_wave / env.g;
  const double omega_e = omega_wave - speed * k0 * std::cos(heading);
  SEAKEEP_REQUIRE(std::abs(std::abs(omega_e) - solution.omega) <= 1e-9 * solution.omega,
                  "strip: exciting force at |omega_e| = " << std::abs(omega_e) << " rad/s from sections solved at "
                                                          << solution.omega << " rad/s");
  // omega_e < 0: compute the signed-frequency force, where psi(-omega) = conj psi(omega), and
  // return its conjugate (the same real force at the positive frequency |omega_e|).
  const bool conjugate = omega_e < 0.0;
  const double cb = std::cos(heading);
  const double sb = std::sin(heading);
  Vector6c x_total = Vector6c::Zero();
  for (std::size_t i = 0; i < geometry.sections.size(); ++i) {
    if (!solution.solved[i]) continue;
    const Section& sec = geometry.sections[i];
    const SectionSolution& s = solution.sections[i];
    // Sectional FK force (modes sway, heave, roll), diffraction force and the surge volume term,
    // both halves: starboard point (-y, z), normal (-n2, n3, -n4), psi mirrored with its parity.
    Eigen::Vector3cd fk = Eigen::Vector3cd::Zero();
    Eigen::Vector3cd fd = Eigen::Vector3cd::Zero();
    Complex area_pressure = 0.0;
    for (std::size_t p = 0; p < s.midpoints.size(); ++p) {
      const double y = s.midpoints[p].x();
      const double z = s.midpoints[p].y();
      const Eigen::Vector3d& n = s.normals[p];
      const double ds = s.lengths[p];
      const double decay = std::exp(k0 * z);
      for (int side = 0; side < 2; ++side) {
        const double ys = side == 0 ? y : -y;
        const double sgn = side == 0 ? 1.0 : -1.0;
        const Complex wave = decay * std::exp(-I * k0 * ys * sb);  // e^{kz - i k y sin beta}
        const Eigen::Vector3d ns(sgn * n.x(), n.y(), sgn * n.z());
        // p_I = rho g e^{kz} e^{-ik(x cos b + y sin b)}; f = -int p n ds
        fk -= env.rho * env.g * wave * ds * ns.cast<Complex>();
        const Complex dn_factor = ns.y() - I * ns.x() * sb;  // n3 - i n2 sin beta
        for (int mode = 0; mode < 3; ++mode) {
          Complex psi = (side == 0 ? 1.0 : static_cast<double>(mode_parity(mode))) * s.potential(static_cast<Eigen::Index>(p), mode);
          if (conjugate) psi = std::conj(psi);
          fd[mode] += env.rho * omega_e * omega_wave * psi * dn_factor * wave * ds;
        }
      }
      // Surge: int_section p dA = int_c Q n2 ds, Q(y) = int_{-y}^{y} e^{kz - i k y' sin b} dy'.
      const double q = std::abs(k0 * sb) > 1e-12 ? 2.0 * std::sin(k0 * y * sb) / (k0 * sb) : 2.0 * y;
      area_pressure += env.rho * env.g * decay * q * n.x() * ds;
    }
    const Complex phase_x = std::exp(-I * k0 * sec.x * cb);
    x_total[0] += sec.weight * I * k0 * cb * area_pressure * phase_x;
    for (int d = 1; d < 6; ++d) {
      const int b = base_mode(d);
      const Complex fd_d = (e_of(d, sec.x) + speed * de_of(d) / (I * omega_e)) * fd[b];
      x_total[d] += sec.weight * (e_of(d, sec.x) * fk[b] + fd_d) * phase_x;
    }
  }
  if (conjugate) x_total = x_total.conjugate();
  return x_total;
}

results::RadiationTable strip_radiation(const StripGeometry& geometry, double speed, const std::vector<double>& omega,
                                        const Environment& env, const StripOptions& options) {
  results::RadiationTable table;
  table.speed = speed;
  for (const double w : omega) {
    const StripSolution s = solve_strips(geometry, w, env, options);
    const auto c = global_radiation(geometry, s, speed, options);
    table.omega.push_back(w);
    table.added_mass.push_back(c.added_mass);
    table.damping.push_back(c.damping);
  }
  results::validate(table);
  return table;
}

StripWaveResults strip_wave_results(const StripGeometry& geometry, const results::WaveGrid& grid,
                                    const Environment& env, const StripOptions& options) {
  results::validate(grid);
  const results::EncounterGroups groups = results::group_by_encounter_frequency(grid, same_frequency);
  SEAKEEP_REQUIRE(!groups.omega.empty() && groups.omega.front() > 0.0,
                  "strip: an encounter frequency is 0 (tau = 1/4 ... the ship rides with the waves); "
                  "choose another wavelength_ratio or heading");
  StripWaveResults out;
  out.radiation.speed = grid.speed;
  out.excitation.grid = grid;
  out.excitation.force.assign(grid.size(), Vector6c::Zero());
  for (std::size_t n = 0; n < groups.omega.size(); ++n) {
    const StripSolution s = solve_strips(geometry, groups.omega[n], env, options);
    const auto c = global_radiation(geometry, s, grid.speed, options);
    out.radiation.omega.push_back(groups.omega[n]);
    out.radiation.added_mass.push_back(c.added_mass);
    out.radiation.damping.push_back(c.damping);
    for (const std::size_t i : groups.points[n]) {
      const std::size_t h = i / grid.n_frequencies(), f = i % grid.n_frequencies();
      out.excitation.force[i] = exciting_force(geometry, s, grid.speed, grid.headings[h], grid.omega_wave[f], env);
    }
  }
  results::validate(out.radiation);
  results::validate(out.excitation);
  return out;
}

}  // namespace seakeep::strip
