// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/baseflow/m_terms.hpp"

#include "seakeep/core/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace seakeep::baseflow {

namespace {

// Thesis extrapolation parameters [L8657-8665]: 9 nodes, spacing sqrt(2 A), inflection searched
// within c sqrt(A) with c = O(1) (3 here), fallback first node sqrt(A)/sqrt(2).
constexpr int extrapolation_nodes = 9;
constexpr double inflection_search_c = 3.0;
constexpr int inflection_samples_per_sqrt_area = 8;

// Surface fit: rank test and the face criterion (degrees and radii: SurfaceFitOptions).
constexpr double fit_rank_threshold = 1e-3;         // relative pivot below which a fit is rank deficient
constexpr double same_face_cosine = 0.7071;         // neighbours across a chine (> 45 degrees) are left out
constexpr int pole_valence = 8;                     // a vertex of more panels than this is a pole
constexpr double vertex_match_tolerance = 1e-9;  // of the largest panel diameter
constexpr double hull_height_radius = 1.6;       // panel diameters: the corners of the adjacent panels

Eigen::Matrix3d component_matrix(const std::array<double, 6>& c) {
  Eigen::Matrix3d h;
  h << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
  return h;
}

std::array<double, 6> components(const Eigen::Matrix3d& h) {
  return {h(0, 0), h(0, 1), h(0, 2), h(1, 1), h(1, 2), h(2, 2)};
}

// Value at 0 of the polynomial through (d_k, f_k) (Lagrange form).
double extrapolate_to_zero(const std::array<double, extrapolation_nodes>& d, const std::array<double, extrapolation_nodes>& f) {
  double value = 0.0;
  for (int k = 0; k < extrapolation_nodes; ++k) {
    double l = 1.0;
    for (int j = 0; j < extrapolation_nodes; ++j)
      if (j != k) l *= (0.0 - d[j]) / (d[k] - d[j]);
    value += l * f[k];
  }
  return value;
}

std::vector<Eigen::Matrix3d> thesis_extrapolation(const DoubleBodyFlow& flow) {
  const mesh::PanelMesh& m = flow.hull();
  const int n_search = static_cast<int>(inflection_search_c * inflection_samples_per_sqrt_area);
  // Pass 1: H along the normal at the search points of every panel.
  std::vector<Vec3> points;
  for (const auto& p : m.panels()) {
    const double h = std::sqrt(p.area());
    for (int k = 1; k <= n_search; ++k) points.push_back(p.centroid() + (k * h / inflection_samples_per_sqrt_area) * p.normal());
  }
  const auto search = flow.evaluate(points, influence::Order::gradient);
  // First node of each component: the first sign change of the second difference.
  std::vector<std::array<double, 6>> first_node(m.n_panels());
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    const double h = std::sqrt(m.panel(i).area());
    const double step = h / inflection_samples_per_sqrt_area;
    for (int c = 0; c < 6; ++c) {
      double start = h / std::sqrt(2.0);
      double previous = 0.0;
      for (int k = 1; k + 1 < n_search; ++k) {
        auto f = [&](int kk) { return components(search[i * static_cast<std::size_t>(n_search) + static_cast<std::size_t>(kk)].gradient)[static_cast<std::size_t>(c)]; };
        const double second = f(k + 1) - 2.0 * f(k) + f(k - 1);
        if (k > 1 && previous * second < 0.0) {  // inflection between samples k-1 and k
          const double t = previous / (previous - second);
          start = (k + t) * step;  // sample k sits at (k+1) step
          break;
        }
        previous = second;
      }
      first_node[i][static_cast<std::size_t>(c)] = start;
    }
  }
  // Pass 2: the 9 nodes of every component of every panel.
  points.clear();
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    const auto& p = m.panel(i);
    const double spacing = std::sqrt(2.0 * p.area());
    for (int c = 0; c < 6; ++c)
      for (int k = 0; k < extrapolation_nodes; ++k)
        points.push_back(p.centroid() + (first_node[i][static_cast<std::size_t>(c)] + k * spacing) * p.normal());
  }
  const auto nodes = flow.evaluate(points, influence::Order::gradient);
  std::vector<Eigen::Matrix3d> out(m.n_panels());
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    const double spacing = std::sqrt(2.0 * m.panel(i).area());
    std::array<double, 6> extrapolated{};
    for (int c = 0; c < 6; ++c) {
      std::array<double, extrapolation_nodes> d{}, f{};
      for (int k = 0; k < extrapolation_nodes; ++k) {
        d[static_cast<std::size_t>(k)] = first_node[i][static_cast<std::size_t>(c)] + k * spacing;
        f[static_cast<std::size_t>(k)] = components(nodes[(i * 6 + static_cast<std::size_t>(c)) * extrapolation_nodes + static_cast<std::size_t>(k)].gradient)[static_cast<std::size_t>(c)];
      }
      extrapolated[static_cast<std::size_t>(c)] = extrapolate_to_zero(d, f);
    }
    out[i] = component_matrix(extrapolated);
  }
  return out;
}

// One point of the whole hull surface (mirror images included): the hull point over a centroid,
// the panel normal, W there, and whether its panel is near a pole (in its fan or touching it),
// where pole fits leave it out.
struct SurfacePoint {
  Vec3 point, normal, velocity;
  bool near_pole;
};

// Where each panel stands against the poles: a vertex shared by more than pole_valence panels of
// the whole hull (a quadrilateral grid has 4 per vertex, a triangulation about 6). On a body of
// revolution the fan of thin triangles round the axis is such a pole; the ring is the panels that
// share a vertex with the fan.
struct PoleNeighbourhood {
  std::vector<bool> fan, ring;
};

PoleNeighbourhood pole_neighbourhood(const mesh::PanelMesh& m) {
  double size = 0.0;
  for (const auto& p : m.panels()) size = std::max(size, p.diameter());
  const double quantum = vertex_match_tolerance * size;
  // Every corner of the whole hull: the stored half's and, on a port half, the mirror image's
  // (the same key for a corner on y = 0).
  auto for_each_corner = [&](const mesh::Panel& p, const auto& visit) {
    for (std::size_t c = 0; c < p.n_vertices(); ++c) {
      visit(mesh::corner_key(p.vertex(c), quantum));
      if (m.has_port_starboard_symmetry()) visit(mesh::corner_key(p.vertex(c).cwiseProduct(Vec3(1, -1, 1)), quantum));
    }
  };
  std::map<mesh::CornerKey, int> valence;
  for (const auto& p : m.panels()) for_each_corner(p, [&](const mesh::CornerKey& k) { ++valence[k]; });
  PoleNeighbourhood out{std::vector<bool>(m.n_panels(), false), std::vector<bool>(m.n_panels(), false)};
  std::set<mesh::CornerKey> fan_corners;
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    for_each_corner(m.panel(i), [&](const mesh::CornerKey& k) { out.fan[i] = out.fan[i] || valence[k] > pole_valence; });
    if (out.fan[i]) for_each_corner(m.panel(i), [&](const mesh::CornerKey& k) { fan_corners.insert(k); });
  }
  for (std::size_t i = 0; i < m.n_panels(); ++i)
    if (!out.fan[i]) for_each_corner(m.panel(i), [&](const mesh::CornerKey& k) { out.ring[i] = out.ring[i] || fan_corners.contains(k); });
  return out;
}

// body(i) for every panel index i < n, in parallel where OpenMP is on (dynamic: the fits' costs
// differ from panel to panel).
template <class Body>
void for_each_panel(std::size_t n, const Body& body) {
  const auto count = static_cast<std::ptrdiff_t>(n);
#ifdef SEAKEEP_WITH_OPENMP
#pragma omp parallel for schedule(dynamic, 8)
#endif
  for (std::ptrdiff_t i = 0; i < count; ++i) body(static_cast<std::size_t>(i));
}

// The mirror images of the stored half that make up the whole hull: y (a port half) and z (the
// double body's image in z = 0), the identity first.
std::vector<Vec3> mirror_signs(const DoubleBodyFlow& flow) {
  std::vector<Vec3> out;
  for (const double sy : {1.0, -1.0}) {
    if (sy < 0 && !flow.hull().has_port_starboard_symmetry()) continue;
    for (const double sz : {1.0, -1.0}) {
      if (sz < 0 && !flow.solver().images().z_mirror) continue;
      out.emplace_back(1.0, sy, sz);
    }
  }
  return out;
}

std::vector<SurfacePoint> whole_surface(const DoubleBodyFlow& flow, const std::vector<FieldValue>& averages, const std::vector<double>& heights,
                                        const PoleNeighbourhood& poles) {
  const mesh::PanelMesh& m = flow.hull();
  std::vector<SurfacePoint> out;
  const auto mirrors = mirror_signs(flow);
  for (std::size_t i = 0; i < m.n_panels(); ++i) {
    const auto& p = m.panel(i);
    const Vec3 on_hull = p.centroid() + heights[i] * p.normal();
    for (const Vec3& s : mirrors)
      out.push_back({on_hull.cwiseProduct(s), p.normal().cwiseProduct(s), averages[i].velocity.cwiseProduct(s), poles.fan[i] || poles.ring[i]});
  }
  return out;
}

// Exponents (of s1, s2) of the polynomial fit of total degree `degree`, constant term first,
// then s1, s2.
std::size_t fit_terms(int degree) { return static_cast<std::size_t>((degree + 1) * (degree + 2) / 2); }

std::vector<std::array<int, 2>> fit_exponents(int degree) {
  std::vector<std::array<int, 2>> out;
  for (int d = 0; d <= degree; ++d)
    for (int a = d; a >= 0; --a) out.push_back({a, d - a});
  return out;
}

// Weighted least-squares fit of polynomials of total degree `degree` in the scaled tangent
// coordinates (s1, s2) of `points` to the columns of `values`, weight 1 / (1 + 4 s²) so that the
// nearest points count most. Coefficients in fit_exponents' order; none where the points cannot
// support a degree above 1 (rank test), the last resort being taken as it comes.
std::optional<Eigen::MatrixXd> weighted_polynomial_fit(const std::vector<Eigen::Vector2d>& points, const Eigen::MatrixXd& values, int degree) {
  const auto exponents = fit_exponents(degree);
  const auto k = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd a(k, static_cast<Eigen::Index>(exponents.size()));
  Eigen::MatrixXd b(k, values.cols());
  for (Eigen::Index r = 0; r < k; ++r) {
    const Eigen::Vector2d& s = points[static_cast<std::size_t>(r)];
    const double weight = 1.0 / (1.0 + 4.0 * s.squaredNorm());
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      a(r, j) = weight * std::pow(s.x(), exponents[static_cast<std::size_t>(j)][0]) * std::pow(s.y(), exponents[static_cast<std::size_t>(j)][1]);
    b.row(r) = weight * values.row(r);
  }
  if (degree == 1) return Eigen::MatrixXd(a.colPivHouseholderQr().solve(b));
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(fit_rank_threshold);
  if (qr.rank() < a.cols()) return std::nullopt;
  return Eigen::MatrixXd(qr.solve(b));
}

// Height of the hull above each panel's centroid along its normal: the sag of the flat panel
// under the curved hull, from a weighted quadratic fit of the heights of the vertices (which lie
// on the hull) of the panels of the same face within hull_height_radius diameters. The panel W
// belongs to the hull there, not to the centroid (docs/theory/baseflow.md).
std::vector<double> hull_heights(const DoubleBodyFlow& flow) {
  const mesh::PanelMesh& m = flow.hull();
  struct Corner {
    Vec3 point, normal;
  };
  std::vector<Corner> corners;
  const auto mirrors = mirror_signs(flow);
  for (const auto& p : m.panels())
    for (const Vec3& s : mirrors)
      for (std::size_t c = 0; c < p.n_vertices(); ++c) corners.push_back({p.vertex(c).cwiseProduct(s), p.normal().cwiseProduct(s)});
  std::vector<double> out(m.n_panels(), 0.0);
  for_each_panel(m.n_panels(), [&](std::size_t i) {
    const auto& p = m.panel(i);
    const double scale = hull_height_radius * p.diameter();
    std::vector<Eigen::Vector2d> local;  // s1, s2, scaled
    std::vector<double> height;          // scaled
    for (const Corner& c : corners) {
      const Vec3 offset = c.point - p.centroid();
      if (offset.squaredNorm() <= scale * scale && c.normal.dot(p.normal()) > same_face_cosine) {
        local.emplace_back(p.tangent1().dot(offset) / scale, p.tangent2().dot(offset) / scale);
        height.push_back(p.normal().dot(offset) / scale);
      }
    }
    const auto fit = weighted_polynomial_fit(local, Eigen::Map<const Eigen::VectorXd>(height.data(), static_cast<Eigen::Index>(height.size())), 2);
    if (fit) out[i] = scale * (*fit)(0, 0);  // else too few corners: leave the panel flat
  });
  return out;
}

// The fit at one panel: H on the fitted hull surface a height ζ0 above the panel's centroid
// along its normal, and H's derivative along the surface normal there.
struct LocalFit {
  Eigen::Matrix3d h, dh_dn;
  double height;
};

// The fit at panel p: a weighted least-squares fit, in the panel's tangent coordinates, of W and
// of the height of the surface above the panel's plane over the points `near` of `surface`.
// Falls to lower degrees where the points cannot support the fit (all on one circle, say).
LocalFit fitted_gradient(const mesh::Panel& p, const std::vector<SurfacePoint>& surface, const std::vector<std::size_t>& near, double scale,
                         int degree) {
  const Vec3 &t1 = p.tangent1(), &t2 = p.tangent2(), &nn = p.normal();
  std::vector<Eigen::Vector2d> at;  // s1, s2, scaled
  Eigen::MatrixXd values(static_cast<Eigen::Index>(near.size()), 4);  // W and the height ζ above the panel's plane, scaled
  for (std::size_t r = 0; r < near.size(); ++r) {
    const SurfacePoint& sp = surface[near[r]];
    const Vec3 offset = sp.point - p.centroid();
    at.emplace_back(t1.dot(offset) / scale, t2.dot(offset) / scale);
    values.block(static_cast<Eigen::Index>(r), 0, 1, 3) = sp.velocity.transpose();
    values(static_cast<Eigen::Index>(r), 3) = nn.dot(offset) / scale;
  }
  Eigen::MatrixXd c;
  int fitted_degree = degree;
  for (; fitted_degree >= 1; --fitted_degree)
    if (auto fit = weighted_polynomial_fit(at, values, fitted_degree)) {
      c = std::move(*fit);
      break;
    }
  // The fitted derivatives follow the surface through the neighbours, whose tangents are
  // T_a = t_a + (dζ/ds_a) n, not the panel's own t_a: H T_a = dW/ds_a. The two differ by the
  // tilt of the panel against that surface (a pole triangle's plane, say), a first-order error
  // in H n that does not shrink with the mesh. Orthonormal e1, e2 span T_1, T_2; e3 is normal;
  // H symmetric and trace-free give H e3.
  const Vec3 g1 = c.block(1, 0, 1, 3).transpose() / scale, g2 = c.block(2, 0, 1, 3).transpose() / scale;
  const Vec3 tangent1 = t1 + c(1, 3) * nn, tangent2 = t2 + c(2, 3) * nn;
  const double l1 = tangent1.norm();
  const Vec3 e1 = tangent1 / l1, he1 = g1 / l1;
  const double t2_on_e1 = tangent2.dot(e1);
  const Vec3 across = tangent2 - t2_on_e1 * e1;
  const double l2 = across.norm();
  const Vec3 e2 = across / l2, he2 = (g2 - t2_on_e1 * he1) / l2;
  const Vec3 e3 = e1.cross(e2);
  const Vec3 he3 = e3.dot(he1) * e1 + e3.dot(he2) * e2 - (e1.dot(he1) + e2.dot(he2)) * e3;
  Eigen::Matrix3d local;  // columns H e1, H e2, H e3 in global components
  local.col(0) = he1;
  local.col(1) = he2;
  local.col(2) = he3;
  Eigen::Matrix3d frame;
  frame.col(0) = e1;
  frame.col(1) = e2;
  frame.col(2) = e3;
  Eigen::Matrix3d h = local * frame.transpose();
  h = 0.5 * (h + h.transpose());
  LocalFit out{h, Eigen::Matrix3d::Zero(), c(0, 3) * scale};
  if (fitted_degree < 2) return out;
  // The third derivatives D_ijk = ∂_k H_ij, fully symmetric and trace-free, from the second
  // surface derivatives of W: d²W/ds_a ds_b = D(·, T_a, T_b) + (d²ζ/ds_a ds_b) H n. In the frame
  // e1, e2, e3 the in-surface slices V_ij = D(·, e_i, e_j) give every D(·, ·, e3).
  const Vec3 hn = h * nn;
  std::array<std::array<Vec3, 2>, 2> along;  // D(·, T_a, T_b)
  along[0][0] = 2.0 * c.block(3, 0, 1, 3).transpose() / (scale * scale) - 2.0 * c(3, 3) / scale * hn;
  along[0][1] = c.block(4, 0, 1, 3).transpose() / (scale * scale) - c(4, 3) / scale * hn;
  along[1][1] = 2.0 * c.block(5, 0, 1, 3).transpose() / (scale * scale) - 2.0 * c(5, 3) / scale * hn;
  along[1][0] = along[0][1];
  // e = Q T: e1 = T1 / l1, e2 = (T2 − (T2·e1) e1) / l2.
  Eigen::Matrix2d q;
  q << 1.0 / l1, 0.0, -t2_on_e1 / (l1 * l2), 1.0 / l2;
  std::array<std::array<Vec3, 2>, 2> v{};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      v[i][j].setZero();
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) v[i][j] += q(i, a) * q(j, b) * along[a][b];
    }
  Eigen::Matrix3d d3;  // D(e_i, e_j, e3)
  d3(0, 0) = e3.dot(v[0][0]);
  d3(0, 1) = d3(1, 0) = e3.dot(v[0][1]);
  d3(1, 1) = e3.dot(v[1][1]);
  d3(0, 2) = d3(2, 0) = -(e1.dot(v[0][0]) + e2.dot(v[1][0]));
  d3(1, 2) = d3(2, 1) = -(e1.dot(v[0][1]) + e2.dot(v[1][1]));
  d3(2, 2) = -(d3(0, 0) + d3(1, 1));
  out.dh_dn = frame * d3 * frame.transpose();
  return out;
}

// H from surface derivatives of W (docs/theory/baseflow.md): on the hull H T_a = dW/ds_a along
// the surface's tangents, and H is symmetric and trace-free. dW/ds_a come from the fit above over
// the panels of the same smooth face (normals within 45 degrees) within options.radius panel
// diameters. A panel at a pole is fitted differently: the W of the fan and of the ring that
// touches it is off by a few per cent (an error that does not shrink with the mesh), so its fit
// leaves both out and takes options.pole_degree over the wider disc options.pole_radius.
void surface_fits(const DoubleBodyFlow& flow, const SurfaceFitOptions& options, std::vector<Vec3>& w, std::vector<Eigen::Matrix3d>& h_out) {
  const mesh::PanelMesh& m = flow.hull();
  const auto averages = flow.panel_averages(influence::Order::velocity);
  const auto poles = pole_neighbourhood(m);
  const auto heights = hull_heights(flow);
  const auto surface = whole_surface(flow, averages, heights, poles);
  w.resize(m.n_panels());
  h_out.resize(m.n_panels());
  for_each_panel(m.n_panels(), [&](std::size_t i) {
    const auto& p = m.panel(i);
    // Neighbours within a radius set by the panel's diameter (not the k nearest, which round a
    // pole all lie on one ring and leave the radial derivative undetermined).
    auto neighbours = [&](double radius, bool without_poles) {
      std::vector<std::size_t> near;
      for (std::size_t q = 0; q < surface.size(); ++q) {
        if (without_poles && surface[q].near_pole) continue;
        if ((surface[q].point - p.centroid()).squaredNorm() <= radius * radius && surface[q].normal.dot(p.normal()) > same_face_cosine)
          near.push_back(q);
      }
      return near;
    };
    bool pole = poles.fan[i];
    std::vector<std::size_t> near;
    if (pole) {
      near = neighbours(options.pole_radius * p.diameter(), true);
      // A coarse cap with no ring beyond its fan within reach: the ordinary fit, fan included.
      if (near.size() < fit_terms(options.pole_degree)) pole = false;
    }
    const double radius = (pole ? options.pole_radius : options.radius) * p.diameter();
    if (!pole) near = neighbours(radius, false);
    const LocalFit fit = fitted_gradient(p, surface, near, radius, pole ? options.pole_degree : options.degree);
    // From the hull back to the centroid, where the m_j are asked (by the solver's rows and the
    // thesis's tables alike): first order along the normal, a correction of O(sag).
    h_out[i] = fit.h - fit.height * fit.dh_dn;
    w[i] = averages[i].velocity - heights[i] * (fit.h * p.normal());
  });
}

}  // namespace

Vector6d m_terms(const Vec3& normal, const Vec3& w, const Eigen::Matrix3d& h, const Vec3& xbar) {
  const Vec3 m123 = -h * normal;
  Vector6d m;
  m.head<3>() = m123;
  m.tail<3>() = w.cross(normal) + xbar.cross(m123);
  return m;
}

HullFlow hull_flow(const DoubleBodyFlow& flow, MTermMethod method, const Vec3& reference_point, const SurfaceFitOptions& fit) {
  const mesh::PanelMesh& m = flow.hull();
  HullFlow out;
  const auto centroids = influence::panel_centroids(m);
  if (method == MTermMethod::surface_fit) {
    surface_fits(flow, fit, out.velocity, out.gradient);
  } else {
    const auto at = flow.evaluate(centroids, influence::Order::gradient);
    for (const auto& v : at) {
      out.velocity.push_back(v.velocity);
      out.gradient.push_back(v.gradient);
    }
    if (method == MTermMethod::thesis_extrapolation) out.gradient = thesis_extrapolation(flow);
  }
  for (std::size_t i = 0; i < m.n_panels(); ++i)
    out.m.push_back(m_terms(m.panel(i).normal(), out.velocity[i], out.gradient[i], centroids[i] - reference_point));
  return out;
}

HullFlow uniform_stream_hull_flow(const mesh::PanelMesh& hull, double speed, const Vec3& reference_point) {
  HullFlow out;
  for (const auto& p : hull.panels()) {
    out.velocity.emplace_back(-speed, 0.0, 0.0);
    out.gradient.push_back(Eigen::Matrix3d::Zero());
    out.m.push_back(m_terms(p.normal(), out.velocity.back(), out.gradient.back(), p.centroid() - reference_point));
  }
  return out;
}

}  // namespace seakeep::baseflow
