// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/timedomain/beach_reflection.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/freesurface/beach.hpp"
#include "seakeep/timedomain/harmonic_analysis.hpp"

#include <cmath>
#include <limits>

namespace seakeep::timedomain {

ReflectionGrids reflection_grids(const freesurface::Waterline& waterline, double panels_per_length, double upstream,
                                 double downstream, double side, double extra) {
  SEAKEEP_REQUIRE(panels_per_length >= 1.0 && extra > 0.0,
                  "reflection grids need panels_per_length >= 1 and extra > 0 L, got " << panels_per_length << ", "
                                                                                         << extra);
  const double h = 1.0 / panels_per_length;  // [L]
  auto whole = [h](double lengths) { return std::max(1.0, std::round(lengths / h)) * h; };
  ReflectionGrids out;
  out.study = {.upstream = whole(upstream), .downstream = whole(downstream), .side = side,
               .panels_per_length = panels_per_length, .collocation_shift = 0.0};
  // The band's edge depends on h only: the straight lines beyond it then fall on whole panels.
  const freesurface::FreeSurfaceGrid probe(waterline, out.study);
  const double band = probe.band_half_width() / probe.ship_length();
  out.study.side = band + whole(side - band);
  out.reference = out.study;
  out.reference.downstream += whole(extra);
  out.reference.side += whole(extra);
  return out;
}

std::vector<std::complex<double>> elevation_amplitudes(const History& history, std::size_t problem, double omega,
                                                       int n_periods) {
  SEAKEEP_REQUIRE(!history.snapshot_eta.empty() && problem < static_cast<std::size_t>(history.snapshot_eta.front().cols()),
                  "elevation amplitudes need snapshots (RunOptions::snapshot_every) of problem " << problem);
  const Eigen::Index n = history.snapshot_eta.front().rows();
  std::vector<std::complex<double>> out;
  std::vector<double> series(history.snapshot_eta.size());
  for (Eigen::Index p = 0; p < n; ++p) {
    for (std::size_t k = 0; k < series.size(); ++k) series[k] = history.snapshot_eta[k](p, static_cast<Eigen::Index>(problem));
    out.push_back(harmonic_amplitude(history.snapshot_time, series, omega, n_periods));
  }
  return out;
}

ReflectionLevels reflection_levels(const freesurface::FreeSurfaceGrid& study, const Eigen::VectorXd& study_damping,
                                   double beach_width, std::span<const std::complex<double>> study_eta,
                                   const freesurface::FreeSurfaceGrid& reference,
                                   std::span<const std::complex<double>> reference_eta, double ring_width) {
  const auto& sm = study.mesh();
  const auto& rm = reference.mesh();
  SEAKEEP_REQUIRE(study_eta.size() == sm.n_panels() && static_cast<std::size_t>(study_damping.size()) == sm.n_panels() &&
                      reference_eta.size() == rm.n_panels(),
                  "reflection levels: " << study_eta.size() << " and " << study_damping.size() << " values for "
                                        << sm.n_panels() << " study panels, " << reference_eta.size() << " for "
                                        << rm.n_panels() << " reference panels");
  const Eigen::VectorXd edge = freesurface::beach_geometry(study).edge_distance;
  const double match = 1e-6 * study.ship_length();
  double ring_diff = 0.0, ring_ref = 0.0, field_diff = 0.0, field_ref = 0.0;
  ReflectionLevels out;
  for (std::size_t p = 0; p < sm.n_panels(); ++p) {
    const auto i = static_cast<Eigen::Index>(p);
    if (study_damping(i) > 0.0) continue;
    double best = std::numeric_limits<double>::infinity();
    std::size_t twin = 0;
    for (std::size_t q = 0; q < rm.n_panels(); ++q) {
      const double d = (rm.panel(q).centroid() - sm.panel(p).centroid()).squaredNorm();
      if (d < best) {
        best = d;
        twin = q;
      }
    }
    SEAKEEP_REQUIRE(std::sqrt(best) <= match, "study panel " << p << " has no reference panel at its centroid (nearest "
                                                             << std::sqrt(best) << " m away): build the grids with "
                                                                                   "reflection_grids");
    const double d2 = std::norm(study_eta[p] - reference_eta[twin]), r2 = std::norm(reference_eta[twin]);
    field_diff += d2;
    field_ref += r2;
    ++out.field_panels;
    if (edge(i) - beach_width < ring_width) {
      ring_diff += d2;
      ring_ref += r2;
      ++out.ring_panels;
    }
  }
  SEAKEEP_REQUIRE(out.ring_panels > 0 && ring_ref > 0.0, "reflection levels: no undamped wave within "
                                                             << ring_width << " m of the beach");
  out.ring = std::sqrt(ring_diff / ring_ref);
  out.field = std::sqrt(field_diff / field_ref);
  return out;
}

}  // namespace seakeep::timedomain
