// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/base_flow_outputs.hpp"

#include "seakeep/baseflow/double_body_flow.hpp"
#include "seakeep/baseflow/speed_correction.hpp"
#include "seakeep/core/error.hpp"

namespace seakeep::io {

baseflow::MTermMethod m_term_method(const std::string& name) {
  if (name == "surface-fit") return baseflow::MTermMethod::surface_fit;
  if (name == "thesis-extrapolation") return baseflow::MTermMethod::thesis_extrapolation;
  if (name == "direct") return baseflow::MTermMethod::direct;
  throw InputError("run.m_terms: unknown method \"" + name + "\"");
}

UnitSpeedBaseFlow unit_speed_double_body(const mesh::PanelMesh& hull, double rho, baseflow::MTermMethod method) {
  auto flow = std::make_shared<const baseflow::DoubleBodyFlow>(hull, 1.0, /*mirror_in_free_surface=*/true);
  UnitSpeedBaseFlow out;
  out.flow = baseflow::hull_flow(*flow, method);
  out.correction = baseflow::double_body_speed_correction(hull, out.flow, rho);
  out.method = method == baseflow::MTermMethod::surface_fit ? "surface-fit"
               : method == baseflow::MTermMethod::thesis_extrapolation ? "thesis-extrapolation" : "direct";
  out.solution = std::move(flow);
  return out;
}

std::vector<CellArray> base_flow_cell_arrays(const mesh::PanelMesh& hull, const baseflow::HullFlow& unit_flow, double speed) {
  SEAKEEP_REQUIRE(speed > 0.0, "baseflow.vtp needs a forward speed > 0, got " << speed);
  CellArray velocity{"velocity", 3, {}}, magnitude{"speed", 1, {}}, cp{"pressure_coefficient", 1, {}}, m{"m_terms", 6, {}};
  const int copies = hull.has_port_starboard_symmetry() ? 2 : 1;
  for (int copy = 0; copy < copies; ++copy) {
    // Mirror image in y = 0: polar vectors flip y; m4..m6 (moments) flip x and z.
    const double s = copy == 0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < hull.n_panels(); ++i) {
      const Eigen::Vector3d w = speed * unit_flow.velocity[i];
      const baseflow::Vector6d mj = speed * unit_flow.m[i];
      velocity.values.insert(velocity.values.end(), {w.x(), s * w.y(), w.z()});
      magnitude.values.push_back(w.norm());
      cp.values.push_back(1.0 - w.squaredNorm() / (speed * speed));
      m.values.insert(m.values.end(), {mj[0], s * mj[1], mj[2], s * mj[3], mj[4], s * mj[5]});
    }
  }
  return {velocity, magnitude, cp, m};
}

}  // namespace seakeep::io
