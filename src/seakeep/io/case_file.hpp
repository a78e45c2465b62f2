// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// The TOML case file (ARCHITECTURE.md "The command-line and file contract"): read, validate
/// against io/case_schema.hpp, fill defaults. Every error is an InputError that names the file,
/// the line and the key, and for a typo suggests the nearest valid key.

#pragma once

#include "seakeep/core/environment.hpp"
#include "seakeep/mesh/hull_meshing.hpp"

#include <Eigen/Core>

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace seakeep::io {

struct HullInput {
  std::string kind;  ///< wigley, box, hemisphere, sphere, spheroid, rankine-ovoid, mesh, offsets
  std::string form;  ///< Wigley form name
  std::optional<double> length, beam, draft, radius;  ///< [m]
  std::optional<Eigen::Vector3d> centre;              ///< [m]
  std::filesystem::path file;                         ///< resolved against the case file's folder
  bool offsets_normalized = false;
};

struct MassInput {
  std::optional<double> mass;                       ///< [kg]
  std::optional<Eigen::Vector3d> cog;               ///< [m]
  std::optional<Eigen::Vector3d> radii_of_gyration; ///< [m]
};

/// [free_surface]: the Rankine solver's grid (defaults: freesurface::GridOptions).
struct FreeSurfaceInput {
  double panels_per_length = 30.0;
  double upstream = 0.4;    ///< [ship lengths]
  double downstream = 0.8;  ///< [ship lengths]
  double side = 1.0;        ///< [ship lengths]
  int waterline_rows = 4;
  double collocation_shift = 1.0;  ///< [panel lengths], 0 or 1
  double min_panels_per_wavelength = 8.0;
  std::string radiation_condition = "auto";  ///< auto, shifted-collocation, beach
  double beach_width = 1.0;                  ///< [longest generated wavelengths]
  double beach_strength = 1.0;               ///< nu_max / omega [-]
  std::string beach_derivatives = "sheet";   ///< sheet, differences (frequency::SurfaceDerivative)
  double growth = 1.1;                       ///< outer panel growth of the beach grids [-]
  std::vector<double> wave_pattern_omega_nd;  ///< [-]
  bool steady_resistance = true;  ///< the steady Neumann-Kelvin wave resistance per speed (steady_resistance.csv)
  /// Which of upstream, downstream, side the case gave: the time domain widens the others.
  bool upstream_given = false, downstream_given = false, side_given = false;
};

struct RunInput {
  std::string method = "rankine";
  std::string linearization = "double-body";
  std::string m_terms = "surface-fit";   ///< m_j method: surface-fit, thesis-extrapolation, direct
  std::vector<double> froude;            ///< [-] (empty when speeds are given)
  std::vector<double> speed;             ///< [m/s] (empty when Froude numbers are given)
  std::vector<double> omega_nd;          ///< [-]
  std::vector<double> omega;             ///< [rad/s]
  std::vector<double> wavelength_ratio;  ///< [-]
  std::vector<double> headings_deg;      ///< [deg]
};

/// [solver]: how the Rankine frequency-domain solver solves its linear systems
/// (frequency::LinearSolverOptions; docs/running-large-sweeps.md).
struct SolverInput {
  std::string linear = "auto";          ///< auto, dense, compressed
  int auto_limit = 6000;                ///< unknowns above which auto compresses
  double compression_tolerance = 1e-6;  ///< [-]
  double gmres_tolerance = 1e-8;        ///< [-]
  int gmres_max_iterations = 600;
  std::string preconditioner = "near-field-ilut";  ///< near-field-ilut, near-field-lu, block-jacobi
  double near_field_radius = 5.0;       ///< [panel diameters]
};

struct StripInput {
  int stations = 20;
  int segments = 24;
  std::string section_method = "close-fit";
  bool transom_terms = false;
};

/// [time_domain]: run.method = "time-domain" (io/run_time_domain.hpp). Unset optionals take the
/// derived defaults of io/case_schema.cpp.
struct TimeDomainInput {
  std::optional<double> time_step;            ///< [s]
  int periods = 12;                           ///< whole periods at the longest forced period
  double ramp_periods = 2.0;                  ///< motion amplitude ramp [periods]
  std::string start = "impulsive";            ///< impulsive, ramp, double-body
  std::optional<double> speed_ramp_time;      ///< [s]
  std::optional<double> resistance_duration;  ///< [s]
  std::optional<double> snapshot_interval;    ///< [s] between eta snapshots of the resistance run; 0: none
  double beach_width = 0.4;                   ///< [ship lengths]
  double beach_strength = 1.0;                ///< [sqrt(g/L)]
  std::string derivatives = "finite-difference";
  std::string scheme = "rk4";
  std::optional<double> motion_amplitude;     ///< [m]
};

struct SeaStateInput {
  std::string spectrum = "jonswap";
  double hs = 0.0;   ///< [m]
  double tp = 0.0;   ///< [s]
  double gamma = 3.3;
  double heading_deg = 180.0;
  std::optional<double> spreading;
};

struct Case {
  std::filesystem::path path;  ///< the case file, as given
  Environment environment;
  HullInput hull;
  mesh::HullMeshOptions mesh;
  double max_non_planarity = 0.1;
  MassInput mass;
  FreeSurfaceInput free_surface;
  RunInput run;
  SolverInput solver;
  StripInput strip;
  TimeDomainInput time_domain;
  std::vector<Eigen::Vector3d> motion_points;  ///< [motions] points [m], ship frame
  std::optional<SeaStateInput> sea_state;
  toml::table resolved;  ///< the input with every literal default filled in (for run.json)
};

/// Reads and validates a case file. Throws InputError ("FILE:LINE: key: problem").
[[nodiscard]] Case read_case_file(const std::filesystem::path& path);

/// The same from text; `name` is used in messages, relative files resolve against `base_dir`.
[[nodiscard]] Case parse_case(std::string_view text, const std::string& name, const std::filesystem::path& base_dir);

}  // namespace seakeep::io
