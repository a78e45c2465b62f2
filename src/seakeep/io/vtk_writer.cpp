// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/vtk_writer.hpp"

#include "seakeep/core/conventions.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/core/version.hpp"
#include "seakeep/io/output_file.hpp"

#include <sstream>

namespace seakeep::io {

std::string vtp_text(const mesh::PanelMesh& stored, const std::vector<CellArray>& extra,
                     const std::vector<std::string>& comments) {
  const mesh::PanelMesh whole = stored.expanded();
  std::size_t n_points = 0;
  for (const auto& p : whole.panels()) n_points += p.n_vertices();

  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- seakeep " << version << ": panels of " << stored.name() << " -->\n"
     << "<!-- conventions: " << conventions::summary << " -->\n";
  // "--" may not appear inside an XML comment.
  for (std::string line : comments) {
    for (auto at = line.find("--"); at != std::string::npos; at = line.find("--")) line.replace(at, 2, "- ");
    os << "<!-- " << line << " -->\n";
  }
  os << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
     << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfPolys=\"" << whole.n_panels() << "\">\n"
     << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : whole.panels())
    for (std::size_t v = 0; v < p.n_vertices(); ++v)
      os << format_double(p.vertex(v).x()) << ' ' << format_double(p.vertex(v).y()) << ' ' << format_double(p.vertex(v).z()) << '\n';
  os << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t next = 0;
  for (const auto& p : whole.panels()) {
    for (std::size_t v = 0; v < p.n_vertices(); ++v) os << next++ << (v + 1 < p.n_vertices() ? ' ' : '\n');
  }
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  next = 0;
  for (const auto& p : whole.panels()) os << (next += p.n_vertices()) << '\n';
  os << "</DataArray>\n</Polys>\n<CellData Normals=\"normal\" Scalars=\"area\">\n"
     << "<DataArray type=\"Float64\" Name=\"normal\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : whole.panels())
    os << format_double(p.normal().x()) << ' ' << format_double(p.normal().y()) << ' ' << format_double(p.normal().z()) << '\n';
  os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"area\" format=\"ascii\">\n";
  for (const auto& p : whole.panels()) os << format_double(p.area()) << '\n';
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"panel_index\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < whole.n_panels(); ++i) os << i % stored.n_panels() << '\n';
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"mirror_image\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < whole.n_panels(); ++i) os << (i >= stored.n_panels() ? 1 : 0) << '\n';
  os << "</DataArray>\n";
  for (const auto& a : extra) {
    SEAKEEP_REQUIRE(a.values.size() == static_cast<std::size_t>(a.components) * whole.n_panels(),
                    "VTK cell array '" << a.name << "': " << a.values.size() << " values for " << whole.n_panels()
                                       << " panels x " << a.components << " components");
    os << "<DataArray type=\"Float64\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
       << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < a.values.size(); ++i)
      os << format_double(a.values[i]) << ((i + 1) % static_cast<std::size_t>(a.components) == 0 ? '\n' : ' ');
    os << "</DataArray>\n";
  }
  os << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return os.str();
}

void write_vtp(const mesh::PanelMesh& mesh, const std::filesystem::path& path, const std::vector<CellArray>& extra) {
  write_text_file(path, vtp_text(mesh, extra));
}

}  // namespace seakeep::io
