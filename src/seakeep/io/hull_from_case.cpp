// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/hull_from_case.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/hull/body_of_revolution.hpp"
#include "seakeep/hull/box_barge.hpp"
#include "seakeep/hull/offset_table_hull.hpp"
#include "seakeep/hull/wigley.hpp"
#include "seakeep/io/mesh_file.hpp"
#include "seakeep/io/offset_table_csv.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <memory>

namespace seakeep::io {

HullModel build_hull(const Case& c) {
  const HullInput& h = c.hull;
  const std::string& kind = h.kind;
  if (kind == "wigley") {
    hull::WigleyForm form = *hull::wigley_form(h.form);  // the schema admits only known forms
    form.length = h.length.value_or(form.length);
    form.beam = h.beam.value_or(form.beam);
    form.draft = h.draft.value_or(form.draft);
    auto wigley = std::make_shared<const hull::WigleyHull>(form);
    return {mesh::mesh_half_breadth_hull(*wigley, c.mesh), form.length, form.beam, wigley};
  }
  if (kind == "box") {
    auto box = std::make_shared<const hull::BoxBarge>(*h.length, *h.beam, *h.draft);
    return {mesh::mesh_half_breadth_hull(*box, c.mesh), *h.length, *h.beam, box};
  }
  if (kind == "offsets") {
    hull::OffsetTable table = read_offset_table_csv(h.file, h.offsets_normalized, *h.length, *h.beam, *h.draft);
    auto offsets = std::make_shared<const hull::OffsetTableHull>(std::move(table), *h.draft);
    return {mesh::mesh_half_breadth_hull(*offsets, c.mesh), *h.length, *h.beam, offsets};
  }
  if (kind == "hemisphere") {
    const hull::Sphere hemi(*h.radius, Eigen::Vector3d::Zero(), hull::RevolutionPart::below_waterline);
    return {mesh::mesh_body_of_revolution(hemi, c.mesh), 2.0 * *h.radius, 2.0 * *h.radius, nullptr};
  }
  if (kind == "sphere") {
    const Eigen::Vector3d centre = h.centre.value_or(Eigen::Vector3d(0, 0, -2.0 * *h.radius));
    SEAKEEP_REQUIRE(centre.z() + *h.radius <= 0.0, c.path.string() << ": hull.centre: the sphere must lie below z = 0 "
                                                                     << "(centre z " << centre.z() << " m, radius " << *h.radius << " m)");
    const hull::Sphere sphere(*h.radius, centre);
    return {mesh::mesh_body_of_revolution(sphere, c.mesh), 2.0 * *h.radius, 2.0 * *h.radius, nullptr};
  }
  if (kind == "spheroid" || kind == "rankine-ovoid") {
    const Eigen::Vector3d centre = h.centre.value_or(Eigen::Vector3d(0, 0, -*h.beam));
    SEAKEEP_REQUIRE(centre.z() + 0.5 * *h.beam <= 0.0, c.path.string() << ": hull.centre: the " << kind
                                                                       << " must lie below z = 0 (centre z " << centre.z()
                                                                       << " m, beam " << *h.beam << " m)");
    if (kind == "spheroid")
      return {mesh::mesh_body_of_revolution(hull::Spheroid(*h.length, *h.beam, centre), c.mesh), *h.length, *h.beam, nullptr};
    return {mesh::mesh_body_of_revolution(hull::RankineOvoid(*h.length, *h.beam, centre), c.mesh), *h.length, *h.beam, nullptr};
  }
  if (kind == "mesh") return {read_mesh_file(h.file), h.length, h.beam, nullptr};
  throw InputError(c.path.string() + ": hull.kind \"" + kind + "\" is not supported");
}

}  // namespace seakeep::io
