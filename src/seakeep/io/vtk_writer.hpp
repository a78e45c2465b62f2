// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The panel mesh as a VTK XML PolyData file (.vtp, ParaView-readable): the whole hull (mirror
/// half included), with per-panel cell data: normal, area, index of the stored panel, and
/// whether the panel is a mirror image.

#pragma once

#include "seakeep/mesh/panel_mesh.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace seakeep::io {

/// Extra per-panel data: `components` values per panel of the whole hull, in the order of
/// PanelMesh::expanded() (stored panels, then their mirror images).
struct CellArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

/// The .vtp text of `mesh` with optional extra cell arrays and extra comment lines (what the
/// arrays mean, their units), each written as an XML comment after the conventions.
[[nodiscard]] std::string vtp_text(const mesh::PanelMesh& mesh, const std::vector<CellArray>& extra = {},
                                   const std::vector<std::string>& comments = {});

/// Writes vtp_text(mesh, extra) to `path` atomically.
void write_vtp(const mesh::PanelMesh& mesh, const std::filesystem::path& path, const std::vector<CellArray>& extra = {});

}  // namespace seakeep::io
