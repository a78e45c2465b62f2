// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/steady_resistance_table.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/core/text.hpp"
#include "seakeep/io/output_file.hpp"
#include "seakeep/resistance/steady_neumann_kelvin.hpp"

#include <sstream>

namespace seakeep::io {

std::string steady_resistance_csv(const std::vector<SteadyResistanceRow>& rows, double rho, double wetted_area) {
  SEAKEEP_REQUIRE(rho > 0.0 && wetted_area > 0.0,
                  "steady_resistance.csv: rho and the wetted area must be > 0, got " << rho << ", " << wetted_area);
  std::ostringstream os;
  os << csv_preamble("steady wave resistance R_w = -F_1 of the Neumann-Kelvin problem (the omega -> 0 limit, "
                     "collocation shifted one panel upstream), hull fixed at its calm-water position")
     << "# wave_resistance: the linear pressure rho U phi_x on the mean hull (the thesis's); "
        "wave_resistance_exact_bernoulli: with the quadratic Bernoulli term and the waterline strip; "
        "michell_resistance: Michell's thin-ship integral of the hull's half-breadth form (empty: none)\n"
     << "# units: speed m/s, resistances N (positive: drag), sinkage_force N (F_3, positive up), trim_moment N m "
        "(F_5 about the origin, positive bow down), cw = R / (rho U^2 S / 2) - with S = "
     << format_double(wetted_area) << " m^2 the wetted surface of the whole hull\n"
     << "froude,speed,wave_resistance,cw,wave_resistance_exact_bernoulli,cw_exact_bernoulli,sinkage_force,"
        "trim_moment,michell_resistance,cw_michell\n";
  for (const auto& r : rows) {
    const auto cw = [&](double resistance) {
      return format_double(resistance::resistance_coefficient(resistance, rho, r.speed, wetted_area));
    };
    const double complete = r.forces.resistance_parts.complete();
    os << format_double(r.froude) << ',' << format_double(r.speed) << ',' << format_double(r.forces.wave_resistance)
       << ',' << cw(r.forces.wave_resistance) << ',' << format_double(complete) << ',' << cw(complete) << ','
       << format_double(r.forces.sinkage_force) << ',' << format_double(r.forces.trim_moment) << ',';
    if (r.michell) os << format_double(*r.michell) << ',' << cw(*r.michell);
    else os << ',';
    os << '\n';
  }
  return os.str();
}

}  // namespace seakeep::io
