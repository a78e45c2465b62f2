// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The base flow of a run: the double-body flow on the hull, its restoring correction per speed
/// (restoring.csv column speed_correction) and baseflow.vtp (W, |W|, pressure coefficient and
/// m_j on the hull panels). The double-body flow is linear in U: it is solved once for U = 1 and
/// scaled (W, H, m_j ∝ U; ΔC ∝ U²).

#pragma once

#include "seakeep/baseflow/m_terms.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/io/vtk_writer.hpp"

#include <memory>
#include <optional>
#include <string>

namespace seakeep::baseflow {
class DoubleBodyFlow;
}  // namespace seakeep::baseflow

namespace seakeep::io {

/// The double-body hull flow for unit speed and its restoring correction for unit speed.
struct UnitSpeedBaseFlow {
  baseflow::HullFlow flow;                  ///< W [m/s per m/s], H [1/s per m/s], m_j per m/s
  hydrostatics::Matrix6 correction;         ///< ΔC for U = 1 m/s [N/m, N, N m per (m/s)²]
  std::string method;                       ///< the m_j method used
  /// The solved U = 1 flow itself: the Rankine solver samples it on the free surface too
  /// (frequency::double_body_samples), so the flow is solved once per run.
  std::shared_ptr<const baseflow::DoubleBodyFlow> solution;
};

/// Parses run.m_terms ("surface-fit", "thesis-extrapolation", "direct").
[[nodiscard]] baseflow::MTermMethod m_term_method(const std::string& name);

/// Solves the double-body flow of `hull` for U = 1 and integrates ΔC about the origin.
[[nodiscard]] UnitSpeedBaseFlow unit_speed_double_body(const mesh::PanelMesh& hull, double rho, baseflow::MTermMethod method);

/// baseflow.vtp cell arrays at speed U (> 0) for the whole hull: velocity, speed, pressure
/// coefficient C_p = 1 − |W|²/U², m (6 components).
[[nodiscard]] std::vector<CellArray> base_flow_cell_arrays(const mesh::PanelMesh& hull, const baseflow::HullFlow& unit_flow,
                                                           double speed);

}  // namespace seakeep::io
