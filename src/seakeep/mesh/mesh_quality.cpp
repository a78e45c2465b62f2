// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/mesh/mesh_quality.hpp"

#include "seakeep/core/error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace seakeep::mesh {

namespace {

// At most this many errors are spelled out in one exception message.
constexpr std::size_t max_reported_errors = 5;
// A panel whose area is below this fraction of its diameter squared is degenerate.
constexpr double degenerate_area_fraction = 1e-10;

std::string where(const PanelMesh& mesh, std::size_t i) {
  std::string s = "panel " + std::to_string(i);
  if (mesh.origin(i).line > 0) s += " (line " + std::to_string(mesh.origin(i).line) + ")";
  return s;
}

std::string point_text(const Vec3& p) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

using Key = CornerKey;

struct EdgeUse {
  std::size_t panel = 0;  // stored index (mirror images map back to the stored panel)
  bool mirror = false;
  bool forward = true;  // traversed from the smaller key to the larger
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  // the corners as written, for messages
};

}  // namespace

std::vector<MeshFinding> check_mesh(const PanelMesh& mesh, const MeshCheckOptions& options) {
  std::vector<MeshFinding> findings;
  auto add = [&](Severity s, std::size_t i, const std::string& what) {
    findings.push_back({s, i, where(mesh, i) + ": " + what});
  };
  if (mesh.n_panels() == 0) {
    findings.push_back({Severity::error, 0, "the mesh has no panels"});
    return findings;
  }

  double size = 0.0;
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  bool all_finite = true;
  for (std::size_t i = 0; i < mesh.n_panels(); ++i) {
    const Panel& p = mesh.panel(i);
    for (std::size_t v = 0; v < p.n_vertices(); ++v) {
      if (!p.vertex(v).allFinite()) {
        all_finite = false;
        add(Severity::error, i, "corner " + std::to_string(v) + " has a non-finite coordinate " + point_text(p.vertex(v)));
        break;
      }
      lo = lo.cwiseMin(p.vertex(v));
      hi = hi.cwiseMax(p.vertex(v));
    }
  }
  if (!all_finite) return findings;  // geometry checks would only repeat the fault
  size = (hi - lo).norm();
  const double tol = options.relative_tolerance * size;

  for (std::size_t i = 0; i < mesh.n_panels(); ++i) {
    const Panel& p = mesh.panel(i);
    if (p.n_vertices() < 3 || p.area() <= degenerate_area_fraction * p.diameter() * p.diameter()) {
      std::ostringstream os;
      os << "degenerate panel (area " << p.area() << " m^2, corners";
      for (std::size_t v = 0; v < p.n_vertices(); ++v) os << " " << point_text(p.vertex(v));
      os << ")";
      add(Severity::error, i, os.str());
      continue;
    }
    if (p.non_planarity() > options.max_non_planarity) {
      std::ostringstream os;
      os << "non-planar panel: a corner lies " << p.non_planarity() * p.diameter() << " m off its mean plane, "
         << p.non_planarity() << " of the panel diameter (tolerance " << options.max_non_planarity << ")";
      add(Severity::error, i, os.str());
    }
    for (std::size_t v = 0; v < p.n_vertices(); ++v) {
      if (p.vertex(v).z() > tol) {
        add(Severity::error, i, "panel above the waterline: corner " + point_text(p.vertex(v)) +
                                    " has z > 0 (clip the hull at z = 0)");
        break;
      }
    }
    if (mesh.has_port_starboard_symmetry() && p.centroid().y() < -tol)
      add(Severity::error, i, "panel on the starboard side (centroid y = " + std::to_string(p.centroid().y()) +
                                  " m) in a mesh that stores only the port half");
  }

  // Edge topology over the whole hull (stored panels and, for a port half, their mirror images).
  const double quantum = std::max(tol, 1e-300);
  auto key_of = [&](const Vec3& v) { return corner_key(v, quantum); };
  std::map<std::pair<Key, Key>, std::vector<EdgeUse>> edges;
  const int copies = mesh.has_port_starboard_symmetry() ? 2 : 1;
  for (int copy = 0; copy < copies; ++copy) {
    for (std::size_t i = 0; i < mesh.n_panels(); ++i) {
      const Panel p = copy == 0 ? mesh.panel(i) : mesh.panel(i).mirrored_in_y();
      if (p.n_vertices() < 3) continue;
      for (std::size_t v = 0; v < p.n_vertices(); ++v) {
        const Key a = key_of(p.vertex(v)), b = key_of(p.vertex((v + 1) % p.n_vertices()));
        if (a == b) continue;
        const bool forward = a < b;
        edges[forward ? std::pair{a, b} : std::pair{b, a}].push_back(
            {i, copy == 1, forward, p.vertex(v), p.vertex((v + 1) % p.n_vertices())});
      }
    }
  }
  auto on_waterline = [&](const Key& k) { return std::abs(static_cast<double>(k[2]) * quantum) <= tol; };
  auto edge_text = [](const EdgeUse& u) { return point_text(u.from) + " - " + point_text(u.to); };
  // Topology findings are collected apart and sorted by panel, after the per-panel ones.
  const std::size_t first_topology = findings.size();
  std::vector<bool> reported(mesh.n_panels(), false);
  // Opposite orientation: a reversed panel disagrees with all its neighbours, each neighbour with
  // one panel, so the panel with more disagreements is the one to name.
  std::vector<int> disagreements(mesh.n_panels(), 0);
  std::vector<const std::vector<EdgeUse>*> inconsistent;
  for (const auto& [edge, uses] : edges) {
    const std::size_t first = uses.front().panel;
    if (uses.size() == 1) {
      if (on_waterline(edge.first) && on_waterline(edge.second)) continue;  // closed by the waterplane
      // A mirror image's open edge is the mirror of its stored panel's: report the stored one.
      if (!options.closed_at_waterline || reported[first] || uses.front().mirror) continue;
      add(Severity::error, first, "hole in the hull: its edge " + edge_text(uses.front()) +
                                      " is not shared with another panel");
      reported[first] = true;
    } else if (uses.size() == 2) {
      if (uses[0].forward == uses[1].forward) {
        ++disagreements[uses[0].panel];
        ++disagreements[uses[1].panel];
        inconsistent.push_back(&uses);
      }
    } else if (!reported[first]) {
 add(Severity::error, first, "edge " + edge_text(uses.front()) + " is shared by " + std::to_string(uses.size()) + " panels (non-manifold)");
      reported[first] = true;
    }
  }
  for (const auto* uses : inconsistent) {
    std::size_t culprit = (*uses)[0].panel, other = (*uses)[1].panel;
    if (disagreements[other] > disagreements[culprit]) std::swap(culprit, other);
    if (reported[culprit]) continue;
    add(Severity::error, culprit,
        "normal reversed relative to its neighbour " + where(mesh, other) + " (both traverse the edge " +
            edge_text((*uses)[0]) + " in the same direction: corner order reversed?)");
    reported[culprit] = true;
  }

  std::stable_sort(findings.begin() + static_cast<std::ptrdiff_t>(first_topology), findings.end(),
                   [](const MeshFinding& a, const MeshFinding& b) { return a.panel < b.panel; });

  // Orientation of the whole: enclosed volume (with the waterplane lid) must be positive.
  double volume = 0.0;
  for (int copy = 0; copy < copies; ++copy)
    for (std::size_t i = 0; i < mesh.n_panels(); ++i) {
      const Panel p = copy == 0 ? mesh.panel(i) : mesh.panel(i).mirrored_in_y();
      for (std::size_t v = 1; v + 1 < p.n_vertices(); ++v) {
        const Vec3 &a = p.vertex(0), &b = p.vertex(v), &c = p.vertex(v + 1);
        volume += (a + b + c).z() / 3.0 * 0.5 * (b - a).cross(c - a).z();
      }
    }
  if (volume < 0.0) {
    std::ostringstream os;
    os << "normals point into the hull: the enclosed volume is negative (" << volume
       << " m^3); reverse the corner order of every panel";
    findings.push_back({Severity::error, 0, os.str()});
  }
  return findings;
}

std::vector<MeshFinding> require_valid_mesh(const PanelMesh& mesh, const MeshCheckOptions& options) {
  const auto findings = check_mesh(mesh, options);
  std::vector<MeshFinding> warnings;
  std::string message;
  std::size_t n_errors = 0;
  for (const auto& f : findings) {
    if (f.severity == Severity::warning) {
      warnings.push_back(f);
      continue;
    }
    if (n_errors++ < max_reported_errors) message += (message.empty() ? "" : "; ") + f.message;
  }
  if (n_errors > max_reported_errors)
    message += "; and " + std::to_string(n_errors - max_reported_errors) + " more errors";
  if (n_errors > 0) throw InputError(mesh.name() + ": " + message);
  return warnings;
}

}  // namespace seakeep::mesh
