// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/case_file.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/io/case_schema.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace seakeep::io {

namespace {

class CaseReader {
 public:
  CaseReader(std::string name, const toml::table& root) : name_(std::move(name)), root_(root) {}

  [[noreturn]] void fail(const toml::source_region& where, const std::string& what) const {
    std::string location = name_;
    if (where.begin.line > 0) location += ":" + std::to_string(where.begin.line);
    throw InputError(location + ": " + what);
  }

  void validate(const toml::table& table, const std::string& prefix) const {
    for (auto&& [k, node] : table) {
      const std::string key(k.str());
      const std::string full = prefix.empty() ? key : prefix + "." + key;
      if (node.is_table()) {
        const auto tables = case_tables();
        if (std::find(tables.begin(), tables.end(), full) == tables.end()) {
          std::string hint = nearest_word(full, tables);
          fail(k.source(), "unknown table [" + full + "]" + (hint.empty() ? "" : "; did you mean [" + hint + "]?"));
        }
        validate(*node.as_table(), full);
        continue;
      }
      const KeySpec* spec = find_key(prefix, key);
      if (spec == nullptr) {
        std::vector<std::string> siblings;
        for (const auto& s : case_keys())
          if (s.table == prefix) siblings.emplace_back(s.key);
        std::string hint = nearest_word(key, siblings);
        std::string elsewhere;
        for (const auto& s : case_keys())
          if (s.key == key && s.table != prefix) elsewhere = std::string(s.table);
        std::string msg = "unknown key '" + full + "'";
        if (prefix.empty()) msg += " outside any table";
        if (!hint.empty()) msg += "; did you mean '" + (prefix.empty() ? hint : prefix + "." + hint) + "'?";
        else if (!elsewhere.empty()) msg += "; '" + key + "' belongs in [" + elsewhere + "]";
        fail(k.source(), msg);
      }
      check_value(*spec, full, node);
    }
  }

  [[nodiscard]] const toml::node* find(std::string_view table, std::string_view key) const {
    const toml::node* t = root_.at_path(table).node();
    if (t == nullptr || !t->is_table()) return nullptr;
    return t->as_table()->get(key);
  }

  [[nodiscard]] std::optional<double> number(std::string_view table, std::string_view key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    return n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
  }
  [[nodiscard]] double number_or(std::string_view table, std::string_view key, double fallback) const {
    return number(table, key).value_or(fallback);
  }
  [[nodiscard]] std::optional<int> integer(std::string_view table, std::string_view key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    return static_cast<int>(n->as_integer()->get());
  }
  [[nodiscard]] std::optional<bool> boolean(std::string_view table, std::string_view key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    return n->as_boolean()->get();
  }
  [[nodiscard]] std::optional<std::string> string(std::string_view table, std::string_view key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    return n->as_string()->get();
  }
  [[nodiscard]] std::vector<double> list(std::string_view table, std::string_view key) const {
    std::vector<double> out;
    if (const toml::node* n = find(table, key))
      for (const auto& e : *n->as_array()) out.push_back(as_double(e));
    return out;
  }
  [[nodiscard]] std::optional<Eigen::Vector3d> vector3(std::string_view table, std::string_view key) const {
    const toml::node* n = find(table, key);
    if (n == nullptr) return std::nullopt;
    const auto& a = *n->as_array();
    return Eigen::Vector3d(as_double(a[0]), as_double(a[1]), as_double(a[2]));
  }
  [[nodiscard]] const toml::source_region& where(std::string_view table, std::string_view key) const {
    static const toml::source_region none{};
    const toml::node* n = find(table, key);
    return n ? n->source() : none;
  }
  /// Fails unless table.key is present.
  void require(std::string_view table, std::string_view key, const std::string& why) const {
    if (find(table, key) == nullptr) {
      const toml::node* t = root_.at_path(table).node();
      fail(t ? t->source() : toml::source_region{}, "missing key '" + std::string(table) + "." + std::string(key) + "' (" + why + ")");
    }
  }

 private:
  static double as_double(const toml::node& n) {
    return n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  }

  void check_number(const KeySpec& spec, const std::string& full, const toml::node& n, bool integer_only) const {
    if (integer_only ? !n.is_integer() : !(n.is_integer() || n.is_floating_point()))
      fail(n.source(), full + ": expected " + std::string(integer_only ? "an integer" : "a number") + ", got " +
                           type_name(n));
    const double v = as_double(n);
    std::string problem;
    if (!std::isfinite(v)) problem = "must be finite";
    else if (spec.bound == Bound::positive && !(v > 0)) problem = "must be > 0";
    else if (spec.bound == Bound::non_negative && !(v >= 0)) problem = "must be >= 0";
    else if (spec.bound == Bound::at_least_one && !(v >= 1)) problem = "must be >= 1";
    if (!problem.empty()) fail(n.source(), full + " " + problem + ", got " + format_double(v));
  }

  void check_value(const KeySpec& spec, const std::string& full, const toml::node& n) const {
    switch (spec.kind) {
      case ValueKind::number: check_number(spec, full, n, false); break;
      case ValueKind::integer: check_number(spec, full, n, true); break;
      case ValueKind::boolean:
        if (!n.is_boolean()) fail(n.source(), full + ": expected true or false, got " + type_name(n));
        break;
      case ValueKind::string: {
        if (!n.is_string()) fail(n.source(), full + ": expected a string, got " + type_name(n));
        const std::string v = n.as_string()->get();
        if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end()) {
          std::vector<std::string> choices(spec.choices.begin(), spec.choices.end());
          const std::string hint = nearest_word(v, choices);
          std::string all;
          for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
          fail(n.source(), full + ": unknown value \"" + v + "\"" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                               " (accepted: " + all + ")");
        }
        break;
      }
      case ValueKind::number_list:
      case ValueKind::vector3: {
        if (!n.is_array()) fail(n.source(), full + ": expected an array of numbers, got " + type_name(n));
        const auto& a = *n.as_array();
        if (spec.kind == ValueKind::vector3 && a.size() != 3)
          fail(n.source(), full + ": expected 3 numbers [x, y, z], got " + std::to_string(a.size()));
        for (std::size_t i = 0; i < a.size(); ++i) check_number(spec, full + "[" + std::to_string(i) + "]", a[i], false);
        break;
      }
      case ValueKind::vector3_list: {
        if (!n.is_array()) fail(n.source(), full + ": expected an array of points [[x, y, z], ...], got " + type_name(n));
        const auto& a = *n.as_array();
        for (std::size_t i = 0; i < a.size(); ++i) {
          const std::string item = full + "[" + std::to_string(i) + "]";
          if (!a[i].is_array() || a[i].as_array()->size() != 3) fail(a[i].source(), item + ": expected 3 numbers [x, y, z]");
          for (std::size_t k = 0; k < 3; ++k) check_number(spec, item + "[" + std::to_string(k) + "]", (*a[i].as_array())[k], false);
        }
        break;
      }
    }
  }

  static std::string type_name(const toml::node& n) {
    if (n.is_string()) return "the string \"" + n.as_string()->get() + "\"";
    if (n.is_integer()) return "the integer " + std::to_string(n.as_integer()->get());
    if (n.is_floating_point()) return "the number " + format_double(n.as_floating_point()->get());
    if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
    if (n.is_array()) return "an array";
    if (n.is_table()) return "a table";
    return "a date or time";
  }

  std::string name_;
  const toml::table& root_;
};

toml::table with_defaults(const toml::table& root) {
  toml::table resolved = root;
  for (const auto& spec : case_keys()) {
    if (spec.default_text.empty()) continue;
    // sea_state defaults only make sense when the user asked for a sea state.
    if (spec.table == "sea_state" && !root.contains("sea_state")) continue;
    toml::table* t = &resolved;
    std::string_view rest = spec.table;
    while (!rest.empty()) {
      const auto dot = rest.find('.');
      const std::string part(rest.substr(0, dot));
      if (!t->contains(part)) t->insert(part, toml::table{});
      t = t->get_as<toml::table>(part);
      rest = dot == std::string_view::npos ? std::string_view{} : rest.substr(dot + 1);
    }
    if (!t->contains(spec.key)) {
      toml::table literal = toml::parse("v = " + std::string(spec.default_text));
      t->insert(spec.key, *literal.get("v"));
    }
  }
  return resolved;
}

// [time_domain], and the run keys the time domain cannot take (Neumann-Kelvin only, U > 0).
void read_time_domain(const CaseReader& r, Case& c) {
  TimeDomainInput& td = c.time_domain;
  td.time_step = r.number("time_domain", "time_step");
  td.periods = r.integer("time_domain", "periods").value_or(td.periods);
  td.ramp_periods = r.number_or("time_domain", "ramp_periods", td.ramp_periods);
  td.start = r.string("time_domain", "start").value_or(td.start);
  td.speed_ramp_time = r.number("time_domain", "speed_ramp_time");
  td.resistance_duration = r.number("time_domain", "resistance_duration");
  td.snapshot_interval = r.number("time_domain", "snapshot_interval");
  td.beach_width = r.number_or("time_domain", "beach_width", td.beach_width);
  td.beach_strength = r.number_or("time_domain", "beach_strength", td.beach_strength);
  td.derivatives = r.string("time_domain", "derivatives").value_or(td.derivatives);
  td.scheme = r.string("time_domain", "scheme").value_or(td.scheme);
  td.motion_amplitude = r.number("time_domain", "motion_amplitude");
  // The forced-motion coefficients come from the last 4 periods, which must follow the ramp.
  constexpr int analysis_periods = 4;
  if (td.periods < td.ramp_periods + analysis_periods)
    r.fail(r.where("time_domain", "periods"),
           "time_domain.periods must be at least time_domain.ramp_periods + " + std::to_string(analysis_periods) +
               " (the coefficients come from the last 4 periods, after the ramp), got periods = " +
               std::to_string(td.periods) + ", ramp_periods = " + format_double(td.ramp_periods));
  if (c.run.method != "time-domain") return;

  RunInput& run = c.run;
  // The time domain's default is the thesis's Neumann-Kelvin; "double-body" when asked for.
  if (r.find("run", "linearization") == nullptr) run.linearization = "neumann-kelvin";
  if (run.linearization == "double-body" && c.time_domain.derivatives != "finite-difference")
    r.fail(r.where("time_domain", "derivatives"),
           "run.linearization = \"double-body\" with run.method = \"time-domain\" needs time_domain.derivatives = "
           "\"finite-difference\", got \"" + c.time_domain.derivatives + "\"");
  const bool by_speed = !run.speed.empty();
  const std::string key = by_speed ? "speed" : "froude";
  for (const double v : by_speed ? run.speed : run.froude)
    if (!(v > 0.0))
      r.fail(r.where("run", key),
             "run." + key + " = " + format_double(v) + ": run.method = \"time-domain\" needs a forward speed U > 0 (it "
             "solves the start to steady advance and the motions about it)" + (r.find("run", key) ? std::string() : "; run.froude defaults to [0.0]") +
             ": give run.froude or run.speed > 0, or use run.method = \"rankine\" or \"strip\" at zero speed");
}

}  // namespace

Case parse_case(std::string_view text, const std::string& name, const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name + ":" + std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  const CaseReader r(name, root);
  r.validate(root, "");

  Case c;
  c.path = name;
  c.environment.rho = r.number_or("environment", "rho", c.environment.rho);
  c.environment.g = r.number_or("environment", "g", c.environment.g);

  if (!root.contains("hull")) r.fail({}, "missing table [hull] (every case describes a hull)");
  r.require("hull", "kind", "the hull type");
  HullInput& h = c.hull;
  h.kind = *r.string("hull", "kind");
  h.form = r.string("hull", "form").value_or("journee-III");
  h.length = r.number("hull", "length");
  h.beam = r.number("hull", "beam");
  h.draft = r.number("hull", "draft");
  h.radius = r.number("hull", "radius");
  h.centre = r.vector3("hull", "centre");
  h.offsets_normalized = r.boolean("hull", "offsets_normalized").value_or(false);
  if (auto f = r.string("hull", "file")) h.file = std::filesystem::path(*f).is_absolute() ? std::filesystem::path(*f) : base_dir / *f;
  if (h.kind == "sphere" || h.kind == "hemisphere") r.require("hull", "radius", "the radius of the " + h.kind);
  if (h.kind == "box" || h.kind == "offsets")
    for (const char* k : {"length", "beam", "draft"}) r.require("hull", k, "the main dimensions of the " + h.kind + " hull");
  if (h.kind == "spheroid" || h.kind == "rankine-ovoid")
    for (const char* k : {"length", "beam"}) r.require("hull", k, "the length and diameter of the " + h.kind);
  if (h.kind == "mesh" || h.kind == "offsets") r.require("hull", "file", "the file that describes the hull");
  if (h.centre && std::abs(h.centre->y()) > 0.0)
    r.fail(r.where("hull", "centre"), "hull.centre: y must be 0 (hulls are symmetric about y = 0), got " + format_double(h.centre->y()));
  if (h.kind == "hemisphere" && h.centre)
    r.fail(r.where("hull", "centre"), "hull.centre: a floating hemisphere is centred on the waterplane; remove hull.centre");

  c.mesh.panels_length = r.integer("hull.mesh", "panels_length").value_or(c.mesh.panels_length);
  c.mesh.panels_girth = r.integer("hull.mesh", "panels_girth").value_or(c.mesh.panels_girth);
  c.mesh.cluster_ends = r.boolean("hull.mesh", "cluster_ends").value_or(true);
  c.mesh.cluster_keel = r.boolean("hull.mesh", "cluster_keel").value_or(false);
  if (c.mesh.panels_length < 2)
    r.fail(r.where("hull.mesh", "panels_length"), "hull.mesh.panels_length must be >= 2, got " + std::to_string(c.mesh.panels_length));
  c.max_non_planarity = r.number_or("hull.mesh", "max_non_planarity", c.max_non_planarity);

  c.mass.mass = r.number("mass", "mass");
  c.mass.cog = r.vector3("mass", "cog");
  c.mass.radii_of_gyration = r.vector3("mass", "radii_of_gyration");

  FreeSurfaceInput& fs = c.free_surface;
  fs.panels_per_length = r.number_or("free_surface", "panels_per_length", fs.panels_per_length);
  fs.upstream = r.number_or("free_surface", "upstream", fs.upstream);
  fs.downstream = r.number_or("free_surface", "downstream", fs.downstream);
  fs.side = r.number_or("free_surface", "side", fs.side);
  fs.upstream_given = r.find("free_surface", "upstream") != nullptr;
  fs.downstream_given = r.find("free_surface", "downstream") != nullptr;
  fs.side_given = r.find("free_surface", "side") != nullptr;
  fs.waterline_rows = r.integer("free_surface", "waterline_rows").value_or(fs.waterline_rows);
  fs.collocation_shift = r.number_or("free_surface", "collocation_shift", fs.collocation_shift);
  // A fraction of a panel leaves an O(1) error in phi_xx that refinement does not remove (§5.3).
  if (fs.collocation_shift != 0.0 && fs.collocation_shift != 1.0)
    r.fail(r.where("free_surface", "collocation_shift"),
           "free_surface.collocation_shift must be 0 or 1 panel length, got " + format_double(fs.collocation_shift) +
               " (a fractional shift leaves an error in phi_xx that mesh refinement does not remove)");
  fs.min_panels_per_wavelength = r.number_or("free_surface", "min_panels_per_wavelength", fs.min_panels_per_wavelength);
  fs.wave_pattern_omega_nd = r.list("free_surface", "wave_pattern_omega_nd");
  fs.steady_resistance = r.boolean("free_surface", "steady_resistance").value_or(fs.steady_resistance);
  fs.radiation_condition = r.string("free_surface", "radiation_condition").value_or(fs.radiation_condition);
  fs.beach_width = r.number_or("free_surface", "beach_width", fs.beach_width);
  fs.beach_strength = r.number_or("free_surface", "beach_strength", fs.beach_strength);
  fs.beach_derivatives = r.string("free_surface", "beach_derivatives").value_or(fs.beach_derivatives);
  fs.growth = r.number_or("free_surface", "growth", fs.growth);
  if (fs.growth < 1.0 || fs.growth > 2.0)
    r.fail(r.where("free_surface", "growth"),
           "free_surface.growth must be in [1, 2] (ratio of successive outer panel sides), got " + format_double(fs.growth));

  RunInput& run = c.run;
  run.method = r.string("run", "method").value_or(run.method);
  run.linearization = r.string("run", "linearization").value_or(run.linearization);
  if (fs.beach_derivatives == "differences" && run.linearization != "neumann-kelvin")
    r.fail(r.where("free_surface", "beach_derivatives"),
           "free_surface.beach_derivatives = \"differences\" is implemented for run.linearization = "
           "\"neumann-kelvin\" only, got \"" + run.linearization + "\"");
  run.m_terms = r.string("run", "m_terms").value_or(run.m_terms);
  run.froude = r.list("run", "froude");
  run.speed = r.list("run", "speed");
  if (!run.froude.empty() && !run.speed.empty())
    r.fail(r.where("run", "speed"), "give either run.froude or run.speed, not both");
  if (r.find("run", "froude") == nullptr && r.find("run", "speed") == nullptr) run.froude = {0.0};
  run.omega_nd = r.list("run", "omega_nd");
  run.omega = r.list("run", "omega");
  if (!run.omega_nd.empty() && !run.omega.empty())
    r.fail(r.where("run", "omega"), "give either run.omega_nd or run.omega, not both");
  run.wavelength_ratio = r.list("run", "wavelength_ratio");
  run.headings_deg = r.find("run", "headings_deg") ? r.list("run", "headings_deg") : std::vector<double>{180.0};

  if (const toml::node* points = r.find("motions", "points"))
    for (const auto& p : *points->as_array()) {
      const auto& xyz = *p.as_array();
      auto value = [](const toml::node& v) {
        return v.is_integer() ? static_cast<double>(v.as_integer()->get()) : v.as_floating_point()->get();
      };
      c.motion_points.emplace_back(value(xyz[0]), value(xyz[1]), value(xyz[2]));
    }
  SolverInput& sv = c.solver;
  sv.linear = r.string("solver", "linear").value_or(sv.linear);
  sv.auto_limit = r.integer("solver", "auto_limit").value_or(sv.auto_limit);
  sv.compression_tolerance = r.number_or("solver", "compression_tolerance", sv.compression_tolerance);
  sv.gmres_tolerance = r.number_or("solver", "gmres_tolerance", sv.gmres_tolerance);
  sv.gmres_max_iterations = r.integer("solver", "gmres_max_iterations").value_or(sv.gmres_max_iterations);
  sv.preconditioner = r.string("solver", "preconditioner").value_or(sv.preconditioner);
  sv.near_field_radius = r.number_or("solver", "near_field_radius", sv.near_field_radius);
  if (sv.compression_tolerance >= 1e-2)
    r.fail(r.where("solver", "compression_tolerance"),
           "solver.compression_tolerance must be below 1e-2, got " + format_double(sv.compression_tolerance));
  if (sv.gmres_tolerance >= 1.0)
    r.fail(r.where("solver", "gmres_tolerance"),
           "solver.gmres_tolerance must be below 1, got " + format_double(sv.gmres_tolerance));
  c.strip.stations = r.integer("strip", "stations").value_or(c.strip.stations);
  c.strip.segments = r.integer("strip", "segments").value_or(c.strip.segments);
  c.strip.section_method = r.string("strip", "section_method").value_or(c.strip.section_method);
  c.strip.transom_terms = r.boolean("strip", "transom_terms").value_or(c.strip.transom_terms);
  if (c.strip.stations < 2)
    r.fail(r.where("strip", "stations"), "strip.stations must be >= 2, got " + std::to_string(c.strip.stations));

  read_time_domain(r, c);

  if (root.contains("sea_state")) {
    SeaStateInput s;
    r.require("sea_state", "hs", "the significant wave height");
    r.require("sea_state", "tp", "the peak period");
    s.spectrum = r.string("sea_state", "spectrum").value_or(s.spectrum);
    s.hs = *r.number("sea_state", "hs");
    s.tp = *r.number("sea_state", "tp");
    s.gamma = r.number_or("sea_state", "gamma", s.gamma);
    s.heading_deg = r.number_or("sea_state", "heading_deg", s.heading_deg);
    s.spreading = r.number("sea_state", "spreading");
    c.sea_state = s;
  }
  c.resolved = with_defaults(root);
  // The time domain is Neumann-Kelvin only: its linearization default is that one.
  if (run.method == "time-domain") c.resolved["run"].as_table()->insert_or_assign("linearization", run.linearization);
  return c;
}

Case read_case_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  SEAKEEP_REQUIRE(in, path.string() << ": cannot open the case file");
  std::ostringstream text;
  text << in.rdbuf();
  Case c = parse_case(text.str(), path.string(), path.parent_path());
  c.path = path;
  return c;
}

}  // namespace seakeep::io
