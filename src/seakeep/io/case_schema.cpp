// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/case_schema.hpp"

#include <sstream>

namespace seakeep::io {

namespace {
using K = ValueKind;
using B = Bound;

const std::vector<KeySpec>& keys() {
  static const std::vector<KeySpec> k{
      {"environment", "rho", K::number, B::positive, "1000.0", "water density [kg/m^3]"},
      {"environment", "g", K::number, B::positive, "9.81", "gravitational acceleration [m/s^2]"},

      {"hull", "kind", K::string, B::any, "", "hull type (required)",
       {"wigley", "box", "hemisphere", "sphere", "spheroid", "rankine-ovoid", "mesh", "offsets"}},
      {"hull", "form", K::string, B::any, "\"journee-III\"", "Wigley form (kind = \"wigley\")",
       {"journee-I", "journee-II", "journee-III", "journee-IV", "modified", "standard"}},
      {"hull", "length", K::number, B::positive, "",
       "length L [m]; default: the Wigley form's (3 m); required for box, spheroid, rankine-ovoid, offsets"},
      {"hull", "beam", K::number, B::positive, "",
       "beam B [m] (diameter for spheroid and ovoid); default: the Wigley form's (0.3 or 0.6 m)"},
      {"hull", "draft", K::number, B::positive, "",
       "draft T [m]; default: the Wigley form's (0.1875 m); required for box and offsets"},
      {"hull", "radius", K::number, B::positive, "", "radius a [m] of sphere and hemisphere (required for them)"},
      {"hull", "centre", K::vector3, B::any, "",
       "centre [x, 0, z] of a submerged sphere, spheroid or ovoid [m]; default [0, 0, -2 x radius (or beam)]"},
      {"hull", "file", K::string, B::any, "",
       "mesh file (.gdf, .stl, .dat) for kind = \"mesh\", offset table (.csv) for kind = \"offsets\"; "
       "relative to the case file"},
      {"hull", "offsets_normalized", K::boolean, B::any, "false",
       "offset table in fractions: stations 0 (aft) to 1 (fore) of L, heights of T, half-breadths of B/2"},

      {"hull.mesh", "panels_length", K::integer, B::at_least_one, "40", "panels along the length of the half hull"},
      {"hull.mesh", "panels_girth", K::integer, B::at_least_one, "16",
       "panels keel to waterline (ships) or around the half section (bodies of revolution)"},
      {"hull.mesh", "cluster_ends", K::boolean, B::any, "true",
       "cosine clustering toward bow and stern (the poles of bodies of revolution), where the base flow stagnates"},
      {"hull.mesh", "cluster_keel", K::boolean, B::any, "false", "half-cosine clustering toward the keel (ships)"},
      {"hull.mesh", "max_non_planarity", K::number, B::positive, "0.1",
       "largest corner offset from a panel's mean plane, as a fraction of its diameter"},

      {"mass", "mass", K::number, B::positive, "", "mass m [kg]; default rho x displaced volume (free floating)"},
      {"mass", "cog", K::vector3, B::any, "", "centre of gravity [x, y, z] [m]; default the centre of buoyancy"},
      {"mass", "radii_of_gyration", K::vector3, B::non_negative, "",
       "[kxx, kyy, kzz] about the CG [m]; default [0.35 B, 0.25 L, 0.25 L]"},

      // Defaults: freesurface::GridOptions, the thesis's smallest converged grid (its extent
      // study found the effect of the extents minimal); tests/unit/io checks they agree.
      {"free_surface", "panels_per_length", K::number, B::at_least_one, "30.0",
       "free-surface panels per ship length (streamwise; run.method = \"rankine\")"},
      {"free_surface", "upstream", K::number, B::non_negative, "0.4", "grid extent ahead of the bow [ship lengths]"},
      {"free_surface", "downstream", K::number, B::non_negative, "0.8", "grid extent behind the stern [ship lengths]"},
      {"free_surface", "side", K::number, B::positive, "1.0", "grid half-width from the centreplane [ship lengths]"},
      {"free_surface", "waterline_rows", K::integer, B::at_least_one, "4",
       "grid lines that follow the waterline before the straight ones"},
      {"free_surface", "collocation_shift", K::number, B::non_negative, "1.0",
       "upstream shift of free-surface collocation points [panel lengths]: 1 (the radiation condition) or 0"},
      {"free_surface", "min_panels_per_wavelength", K::number, B::positive, "8.0",
       "resolution check: warn when the shortest generated wave has fewer panels than this"},
      {"free_surface", "radiation_condition", K::string, B::any, "\"auto\"",
       "how the waves leave the grid: shifted-collocation (the thesis's, tau = omega U/g > 1/4 only), beach (any tau "
       "and zero speed; a grid per frequency), or auto (the beach at zero speed or when a frequency of the speed has "
       "tau <= 1/4 + 0.01, for all of that speed's frequencies)",
       {"auto", "shifted-collocation", "beach"}},
      {"free_surface", "beach_width", K::number, B::positive, "1.0",
       "beach zone width [longest generated wavelengths] (radiation_condition = beach)"},
      {"free_surface", "beach_strength", K::number, B::positive, "1.0", "beach peak damping nu_max / omega [-]"},
      {"free_surface", "beach_derivatives", K::string, B::any, "\"sheet\"",
       "x-derivatives of the beach rows at forward speed: sheet (the source sheet's K1x, K2xx; first-order) or "
       "differences (the time domain's fourth-order differences; Neumann-Kelvin, dense solver only)",
       {"sheet", "differences"}},
      {"free_surface", "growth", K::number, B::at_least_one, "1.1",
       "ratio of successive outer panel sides of the beach grids [-], 1 to 2"},
      {"free_surface", "wave_pattern_omega_nd", K::number_list, B::positive, "",
       "encounter frequencies omega sqrt(L/g) at which the wave elevation on the free-surface grid is written "
       "(freesurface_Fr*_w*.vtp, wave_pattern_Fr*_w*.csv); none by default"},
      {"free_surface", "steady_resistance", K::boolean, B::any, "true",
       "the steady wave resistance, sinkage force and trim moment at each speed U > 0 from the steady "
       "Neumann-Kelvin problem on the case's grid (shifted collocation; under either linearization), with "
       "Michell's thin-ship integral beside it (steady_resistance.csv)"},

      {"run", "method", K::string, B::any, "\"rankine\"", "solver", {"rankine", "strip", "time-domain"}},
      {"run", "linearization", K::string, B::any, "\"double-body\"", "base flow", {"double-body", "neumann-kelvin"}},
      {"run", "m_terms", K::string, B::any, "\"surface-fit\"",
       "how H = grad W and the m_j terms are taken on the hull (docs/theory/baseflow.md)",
       {"surface-fit", "thesis-extrapolation", "direct"}},
      {"run", "froude", K::number_list, B::non_negative, "", "Froude numbers U/sqrt(gL) [-]; default [0.0]"},
      {"run", "speed", K::number_list, B::non_negative, "", "or forward speeds U [m/s] (not with froude)"},
      {"run", "omega_nd", K::number_list, B::positive, "", "nondimensional encounter frequencies omega sqrt(L/g) for radiation"},
      {"run", "omega", K::number_list, B::positive, "", "or encounter frequencies [rad/s] (not with omega_nd)"},
      {"run", "wavelength_ratio", K::number_list, B::positive, "", "lambda/L of incident waves (diffraction, motions)"},
      {"run", "headings_deg", K::number_list, B::any, "[180.0]", "wave headings [deg], 180 = head seas, 0 = following"},

      {"motions", "points", K::vector3_list, B::any, "",
       "points [[x, y, z], ...] [m] whose vertical and lateral displacement and acceleration and motion "
       "relative to the incident wave get statistics (response pointK_...)"},

      {"solver", "linear", K::string, B::any, "\"auto\"",
       "linear solver of the Rankine frequency domain: dense (LAPACK LU, O(N^3)), compressed (hierarchical "
       "matrices + preconditioned GMRES, about O(N log N) per iteration), or auto (dense up to auto_limit unknowns)",
       {"auto", "dense", "compressed"}},
      {"solver", "auto_limit", K::integer, B::at_least_one, "6000", "unknowns per parity above which auto compresses"},
      {"solver", "compression_tolerance", K::number, B::positive, "1e-6",
       "relative ACA error of each far-field block of the compressed path [-], below 1e-2; from 1e-6 up the blocks "
       "are stored in float"},
      {"solver", "gmres_tolerance", K::number, B::positive, "1e-8", "relative GMRES residual of each right-hand side [-]"},
      {"solver", "gmres_max_iterations", K::integer, B::at_least_one, "600",
       "GMRES iterations before the frequency fails (reported with its residual)"},
      {"solver", "preconditioner", K::string, B::any, "\"near-field-ilut\"",
       "GMRES preconditioner: incomplete or exact sparse LU of the panel pairs within near_field_radius, or the "
       "exact diagonal blocks of clusters of panels",
       {"near-field-ilut", "near-field-lu", "block-jacobi"}},
      {"solver", "near_field_radius", K::number, B::positive, "5.0",
       "near field of the preconditioner [panel diameters]"},

      {"strip", "stations", K::integer, B::at_least_one, "20", "sections of the strip model (run.method = \"strip\")"},
      {"strip", "segments", K::integer, B::at_least_one, "24", "segments on each half section contour (close-fit)"},
      {"strip", "section_method", K::string, B::any, "\"close-fit\"", "2-D section solver",
       {"close-fit", "lewis"}},
      {"strip", "transom_terms", K::boolean, B::any, "false", "Salvesen-Tuck-Faltinsen end terms at a transom stern"},

      {"sea_state", "spectrum", K::string, B::any, "\"jonswap\"", "wave spectrum",
       {"pierson-moskowitz", "jonswap", "ittc-two-parameter"}},
      {"sea_state", "hs", K::number, B::positive, "", "significant wave height [m] (required with [sea_state])"},
      {"sea_state", "tp", K::number, B::positive, "", "peak period [s] (required with [sea_state])"},
      {"sea_state", "gamma", K::number, B::at_least_one, "3.3", "JONSWAP peak enhancement factor [-]"},
      {"sea_state", "heading_deg", K::number, B::any, "180.0", "mean wave heading [deg]"},
      {"sea_state", "spreading", K::number, B::non_negative, "",
       "cos-2s spreading exponent s; omitted: long-crested seas"},

      // run.method = "time-domain" (io/run_time_domain.hpp); the free-surface grid comes from
      // [free_surface], whose extents default wider there (upstream 0.8, downstream 1.6, side 1.4).
      {"time_domain", "time_step", K::number, B::positive, "",
       "time step [s]; default: the shortest forcing period / 40, or 0.04 s x sqrt(L / 3 m) without frequencies"},
      {"time_domain", "periods", K::integer, B::at_least_one, "12",
       "whole periods simulated at the longest forced period; A, B from the last 4 periods of each frequency"},
      {"time_domain", "ramp_periods", K::number, B::non_negative, "2.0",
       "periods over which each forced motion's amplitude is ramped up (periods - ramp_periods >= 4)"},
      {"time_domain", "start", K::string, B::any, "\"impulsive\"",
       "start of the wave-resistance run: U from rest at once, over speed_ramp_time, or impulsive from the "
       "double-body potential (the thesis's shorter start)",
       {"impulsive", "ramp", "double-body"}},
      {"time_domain", "speed_ramp_time", K::number, B::positive, "",
       "ramp time of the speed [s] for start = \"ramp\"; default 10 sqrt(L/g)"},
      {"time_domain", "resistance_duration", K::number, B::positive, "",
       "simulated time of the wave-resistance run [s]; default 40 sqrt(L/g)"},
      {"time_domain", "snapshot_interval", K::number, B::non_negative, "",
       "time between the free-surface snapshots of the wave-resistance run [s] (freesurface_td_*.vtp, .pvd), "
       "rounded to whole steps; default resistance_duration / 20; 0: none"},
      {"time_domain", "beach_width", K::number, B::non_negative, "0.4",
       "width of the damping zone at the outer edges of the free-surface grid [ship lengths]"},
      {"time_domain", "beach_strength", K::number, B::non_negative, "1.0", "peak damping of the beach [sqrt(g/L)]"},
      {"time_domain", "derivatives", K::string, B::any, "\"finite-difference\"",
       "horizontal derivatives in the free-surface conditions (panel and thesis: first order, for studies)",
       {"finite-difference", "panel", "thesis"}},
      {"time_domain", "scheme", K::string, B::any, "\"rk4\"", "time integrator (heun: the thesis's, weakly unstable)",
       {"rk4", "heun"}},
      {"time_domain", "motion_amplitude", K::number, B::positive, "",
       "forced surge, sway and heave amplitude [m]; pitch and yaw take it / L, roll it / B [rad]; default 0.05 T "
       "(the solver is linear: A, B do not depend on it)"},
  };
  return k;
}
}  // namespace

std::span<const KeySpec> case_keys() { return keys(); }

std::span<const std::string> case_tables() {
  static const std::vector<std::string> tables = [] {
    std::vector<std::string> t;
    for (const auto& k : keys())
      if (t.empty() || t.back() != k.table) t.emplace_back(k.table);
    return t;
  }();
  return tables;
}

const KeySpec* find_key(std::string_view table, std::string_view key) {
  for (const auto& k : keys())
    if (k.table == table && k.key == key) return &k;
  return nullptr;
}

std::string case_keys_help() {
  std::ostringstream os;
  std::string_view table;
  for (const auto& k : keys()) {
    if (k.table != table) {
      table = k.table;
      os << "\n[" << table << "]\n";
    }
    os << "  " << k.key;
    if (!k.default_text.empty()) os << " = " << k.default_text;
    os << "\n      " << k.doc;
    if (!k.choices.empty()) {
      os << "; one of:";
      for (const auto& c : k.choices) os << " \"" << c << "\"";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace seakeep::io
