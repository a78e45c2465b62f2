// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/rankine_units.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/core/version.hpp"

#include <toml++/toml.h>

#include <sstream>

namespace seakeep::io {

namespace {

const char* kind_name(RankineUnitKind k) {
  switch (k) {
    case RankineUnitKind::wave: return "wave";
    case RankineUnitKind::radiation: return "radiation";
    case RankineUnitKind::pattern: return "pattern";
    case RankineUnitKind::steady: return "steady";
  }
  return "?";
}

void add_matrix(RecordWriter& w, const results::Matrix6& m) {
  for (Eigen::Index j = 0; j < 6; ++j)
    for (Eigen::Index i = 0; i < 6; ++i) w.add(m(i, j));
}

results::Matrix6 read_matrix(RecordReader& r) {
  results::Matrix6 m;
  for (Eigen::Index j = 0; j < 6; ++j)
    for (Eigen::Index i = 0; i < 6; ++i) m(i, j) = r.number();
  return m;
}

}  // namespace

SweepUnit sweep_unit(const Case& c, const RankineUnit& u, double cost) {
  RecordWriter key;
  key.add_text(kind_name(u.kind)).add(u.speed).add(u.speed_ms).add(u.omega).add(u.omega_nd).add(u.waves.size());
  for (const auto& w : u.waves) key.add(w.heading).add(w.wave_number).add(static_cast<double>(w.encounter_sign));
  std::ostringstream name;
  name << c.path.string() << ": Fr " << format_double(u.froude) << " (U = " << format_double(u.speed_ms) << " m/s), ";
  if (u.kind == RankineUnitKind::wave)
    name << "encounter frequency " << format_double(u.omega) << " rad/s, " << u.waves.size() << " wave"
         << (u.waves.size() == 1 ? "" : "s");
  else if (u.kind == RankineUnitKind::radiation)
    name << "radiation frequency " << format_double(u.omega) << " rad/s";
  else if (u.kind == RankineUnitKind::steady)
    name << "steady wave resistance";
  else
    name << "wave pattern at omega sqrt(L/g) = " << format_double(u.omega_nd) << " (omega = " << format_double(u.omega)
         << " rad/s)";
  return {name.str(), key.str(), cost};
}

std::string to_payload(const RankineUnitResult& u) {
  RecordWriter w;
  const frequency::FrequencyResult& r = u.result;
  w.add(r.omega);
  add_matrix(w, r.radiation.added_mass);
  add_matrix(w, r.radiation.damping);
  w.add(r.excitation.size());
  for (const auto& x : r.excitation)
    for (Eigen::Index i = 0; i < 6; ++i) w.add(x(i).real()).add(x(i).imag());
  w.add(r.timings.assembly).add(r.timings.factorization).add(r.timings.solves).add(r.timings.forces);
  for (const auto& l : r.linear_solves) w.add(static_cast<std::size_t>(l.iterations)).add(l.residual).add(l.preconditioner_seconds);
  w.add(u.build_seconds).add(u.fs_panels).add(static_cast<std::size_t>(u.compressed)).add(u.influence_bytes).add(u.files.size());
  for (const auto& [name, text] : u.files) w.add_text(name).add_text(text);
  w.add(static_cast<std::size_t>(u.steady.has_value()));
  if (u.steady) {
    const frequency::SteadyForces& f = *u.steady;
    w.add(f.wave_resistance).add(f.resistance_parts.linear).add(f.resistance_parts.quadratic);
    w.add(f.resistance_parts.waterline).add(f.sinkage_force).add(f.trim_moment);
    w.add(static_cast<std::size_t>(f.report.iterations)).add(f.report.residual).add(f.report.preconditioner_seconds);
    w.add(f.timings.assembly).add(f.timings.factorization).add(f.timings.solves).add(f.timings.forces);
  }
  w.add_text(u.steady_failure);
  return w.str();
}

RankineUnitResult from_payload(const std::string& payload) {
  RecordReader r(payload);
  RankineUnitResult u;
  frequency::FrequencyResult& f = u.result;
  f.omega = r.number();
  f.radiation.added_mass = read_matrix(r);
  f.radiation.damping = read_matrix(r);
  f.excitation.resize(r.count());
  for (auto& x : f.excitation)
    for (Eigen::Index i = 0; i < 6; ++i) {
      const double re = r.number();
      x(i) = {re, r.number()};
    }
  f.timings.assembly = r.number();
  f.timings.factorization = r.number();
  f.timings.solves = r.number();
  f.timings.forces = r.number();
  for (auto& l : f.linear_solves) {
    l.iterations = static_cast<int>(r.count());
    l.residual = r.number();
    l.preconditioner_seconds = r.number();
  }
  u.build_seconds = r.number();
  u.fs_panels = r.count();
  u.compressed = r.count() != 0;
  u.influence_bytes = r.count();
  u.files.resize(r.count());
  for (auto& [name, text] : u.files) {
    name = r.text();
    text = r.text();
  }
  if (r.count() != 0) {
    frequency::SteadyForces& steady = u.steady.emplace();
    steady.wave_resistance = r.number();
    steady.resistance_parts.linear = r.number();
    steady.resistance_parts.quadratic = r.number();
    steady.resistance_parts.waterline = r.number();
    steady.sinkage_force = r.number();
    steady.trim_moment = r.number();
    steady.report.iterations = static_cast<int>(r.count());
    steady.report.residual = r.number();
    steady.report.preconditioner_seconds = r.number();
    steady.timings.assembly = r.number();
    steady.timings.factorization = r.number();
    steady.timings.solves = r.number();
    steady.timings.forces = r.number();
  }
  u.steady_failure = r.text();
  SEAKEEP_REQUIRE(r.at_end(), "Rankine work unit payload has trailing bytes");
  return u;
}

std::string case_fingerprint(const Case& c, const PreparedHull& p) {
  std::ostringstream inputs;
  inputs << toml::json_formatter{c.resolved};
  std::uint64_t h = fnv1a(version);
  h = fnv1a(inputs.str(), h);
  RecordWriter corners;
  const mesh::PanelMesh& m = p.hull.mesh;
  for (std::size_t i = 0; i < m.n_panels(); ++i)
    for (std::size_t v = 0; v < m.panel(i).n_vertices(); ++v)
      for (Eigen::Index k = 0; k < 3; ++k) corners.add(m.panel(i).vertex(v)(k));
  return hex16(fnv1a(corners.str(), h));
}

}  // namespace seakeep::io
