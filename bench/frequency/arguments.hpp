// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Command-line lists of the study programs in bench/frequency: "10,15,20" -> {10, 15, 20}.

#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace seakeep::bench {

inline std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

}  // namespace seakeep::bench
