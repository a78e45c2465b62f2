// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

/// @file
/// Running a shell command from the CLI tests: its exit status and its output (stdout and
/// stderr together).

#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace seakeep::cli_testing {

struct Result {
  int status = -1;  ///< exit status, or -1 if killed by a signal
  std::string output;
};

inline Result shell(const std::string& command) {
  Result r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace seakeep::cli_testing
