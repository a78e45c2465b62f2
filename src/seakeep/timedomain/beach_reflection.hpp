// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// How much the time-domain beach reflects (docs/theory/timedomain.md §3): the same forced motion
/// on a study grid with its beach and on a reference grid that shares every panel of the study
/// grid but reaches further out (its own beach far away). Over the study grid's undamped panels
/// both carry the waves the hull radiates; the study beach's reflection is their difference.

#pragma once

#include "seakeep/freesurface/free_surface_grid.hpp"
#include "seakeep/timedomain/time_domain_solver.hpp"

#include <Eigen/Core>

#include <complex>
#include <span>
#include <vector>

namespace seakeep::timedomain {

/// The study grid (upstream, downstream, side in ship lengths, rounded to whole panels of
/// h = L / panels_per_length beyond the hull part and the waterline band) and a reference grid
/// `extra` L (rounded to whole panels) longer behind and wider aside, whose panels include every
/// study panel. Collocation at the centroids (the time domain's).
struct ReflectionGrids {
  freesurface::GridOptions study, reference;
};
[[nodiscard]] ReflectionGrids reflection_grids(const freesurface::Waterline& waterline, double panels_per_length,
                                               double upstream, double downstream, double side, double extra);

/// The first harmonic of the free-surface elevation of problem `problem` at every panel over the
/// last n_periods whole periods of the snapshots (RunOptions::snapshot_every = 1) [m].
/// @throws InputError when the history has no snapshots or fewer than n_periods periods.
[[nodiscard]] std::vector<std::complex<double>> elevation_amplitudes(const History& history, std::size_t problem,
                                                                     double omega, int n_periods);

/// rms |eta_study - eta_reference| / rms |eta_reference| over the study grid's undamped panels
/// (damping 0): `ring` over those within ring_width of the beach's inner edge (the reflected
/// wave against the wave arriving there), `field` over all of them.
struct ReflectionLevels {
  double ring = 0.0, field = 0.0;
  std::size_t ring_panels = 0, field_panels = 0;
};
/// @param beach_width the study beach's width W [m]; study panels are matched to the reference
///        grid's panel with the same centroid (InputError if none lies within 1e-6 L).
[[nodiscard]] ReflectionLevels reflection_levels(const freesurface::FreeSurfaceGrid& study,
                                                 const Eigen::VectorXd& study_damping, double beach_width,
                                                 std::span<const std::complex<double>> study_eta,
                                                 const freesurface::FreeSurfaceGrid& reference,
                                                 std::span<const std::complex<double>> reference_eta,
                                                 double ring_width);

}  // namespace seakeep::timedomain
