// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/baseflow/neumann_solver.hpp"

namespace seakeep::baseflow {

NeumannSolver::Rows NeumannSolver::assemble(const mesh::PanelMesh& mesh, const influence::ImageOptions& images,
                                            Collocation collocation) {
  influence::AssemblyOptions o;
  o.blocks = {.potential = true, .velocity = false, .gradient = false, .normal_velocity = true};
  o.images = images;
  o.side = influence::PlaneSide::positive;
  if (collocation == Collocation::centroid) {
    const auto centroids = influence::panel_centroids(mesh);
    const auto normals = influence::panel_normals(mesh);
    o.target_normals = normals;
    auto b = influence::assemble_influence_blocks(centroids, mesh, o);
    return {std::move(b.k0), std::move(b.kn)};
  }
  auto b = influence::assemble_panel_averaged_blocks(mesh, mesh, o);
  return {std::move(b.k0), std::move(b.kn)};
}

NeumannSolver::NeumannSolver(const mesh::PanelMesh& mesh, influence::ImageOptions images, Collocation collocation)
    : NeumannSolver(images, collocation, assemble(mesh, images, collocation)) {}

NeumannSolver::NeumannSolver(influence::ImageOptions images, Collocation collocation, Rows rows)
    : images_(images), collocation_(collocation), k0_(std::move(rows.k0)), lu_(std::move(rows.kn)) {}

Eigen::MatrixXd NeumannSolver::solve(const Eigen::MatrixXd& normal_velocity) const { return lu_.solve(normal_velocity); }

Eigen::MatrixXd NeumannSolver::potential_on_panels(const Eigen::MatrixXd& sigma) const { return k0_ * sigma; }

}  // namespace seakeep::baseflow
