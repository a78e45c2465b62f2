// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// Rankine sweeps as work units (docs/running-large-sweeps.md): `mpirun -n 2` writes the same
// files as one process, --resume recomputes only the units missing from checkpoint/ (after
// deleting some, and after a real SIGKILL), and a failed unit is reported while the others'
// results are kept. Case: tests/data/cases/rankine_sweep_small.toml (20 units, seconds).

#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

using seakeep::cli_testing::Result;
using seakeep::cli_testing::shell;

std::string quoted(const fs::path& p) {
  std::string q(1, '\'');  // (not "'" + s: GCC 12's -Wrestrict false positive)
  q += p.string();
  q += '\'';
  return q;
}

const fs::path sweep_case = fs::path(SEAKEEP_TEST_DATA_DIR) / "cases" / "rankine_sweep_small.toml";

std::string run_command(const fs::path& out, const std::string& extra = "") {
  return std::string(SEAKEEP_EXE) + " run " + quoted(sweep_case) + " --output " + quoted(out) + " --threads 1" + extra;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(SEAKEEP_CLI_SCRATCH) / name;
  fs::remove_all(dir);
  return dir;
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The result files of a run folder (checkpoint/ and run.json left out: run.json holds timings).
std::set<std::string> result_files(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "run.json") names.insert(e.path().filename().string());
  return names;
}

// Every result file of `b` is byte for byte the one of `a`, and no file is missing.
void expect_same_files(const fs::path& a, const fs::path& b) {
  const auto names = result_files(a);
  EXPECT_EQ(names, result_files(b));
  EXPECT_GE(names.size(), 10u);
  for (const auto& name : names) EXPECT_TRUE(file_text(a / name) == file_text(b / name)) << name << " differs";
}

// run.json with the values that may differ between process counts blanked: the timings and the
// process counts (docs/running-large-sweeps.md).
std::string run_json_without_timings(const fs::path& dir) {
  static const std::regex varying(
      "(\"(assembly|factorization|forces|influence_build|solves|double_body_flow|mesh_and_hydrostatics|rankine|"
      "total|write_outputs|processes)\" : )[-0-9.e+]+");
  return std::regex_replace(file_text(dir / "run.json"), varying, "$1X");
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::exists(dir / "checkpoint")) return files;
  for (const auto& e : fs::directory_iterator(dir / "checkpoint"))
    if (e.path().extension() == ".ckpt") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

constexpr std::size_t n_units = 20;  // 2 speeds x (6 encounter frequencies + 2 radiation + 1 pattern + 1 steady)

// The reference: one process, one thread (a folder per test: ctest may run them in parallel).
const fs::path& reference() {
  static const fs::path dir = [] {
    const fs::path d = scratch(std::string("sweep_reference_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const Result r = shell(run_command(d));
    EXPECT_EQ(r.status, 0) << r.output;
    return d;
  }();
  return dir;
}

TEST(Sweep, OneProcessCheckpointsEveryUnit) {
  EXPECT_EQ(checkpoints(reference()).size(), n_units);
  const std::string json = file_text(reference() / "run.json");
  EXPECT_NE(json.find("\"sweep\""), std::string::npos);
  EXPECT_NE(json.find("\"work_units\" : 20"), std::string::npos) << json;
  EXPECT_NE(json.find("\"processes\" : 1"), std::string::npos);
}

TEST(Sweep, TwoMpiProcessesWriteTheSameFilesAsOne) {
  const std::string mpiexec = SEAKEEP_MPIEXEC;
  if (mpiexec.empty()) GTEST_SKIP() << "mpirun was not found at configure time (SEAKEEP_WITH_MPI off): not tested";
  const fs::path out = scratch("sweep_mpi2");
  std::string launcher = mpiexec + " -n 2 --oversubscribe";
  if (::geteuid() == 0) launcher += " --allow-run-as-root";
  // Sanitizer builds: LeakSanitizer reports OpenMPI's own allocations at exit (libmpi, ORTE,
  // OPAL, libevent); tests/cli/lsan_mpi.supp suppresses those libraries only.
  launcher += " -x LSAN_OPTIONS=fast_unwind_on_malloc=0:suppressions=" + quoted(SEAKEEP_MPI_LSAN_SUPPRESSIONS);
  // Not --threads 1: under mpirun each process takes one thread by itself.
  const Result r = shell(launcher + " " + std::string(SEAKEEP_EXE) + " run " + quoted(sweep_case) + " --output " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("rank 1 of 2"), std::string::npos) << r.output;
  expect_same_files(reference(), out);
  const std::string json = file_text(out / "run.json");
  EXPECT_NE(json.find("\"processes\" : 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"threads\" : 1"), std::string::npos);
  EXPECT_EQ(checkpoints(out).size(), n_units);
  // run.json differs in the timings and the process counts only (the case path and outputs alike).
  EXPECT_EQ(run_json_without_timings(reference()), run_json_without_timings(out));
}

TEST(Sweep, ResumeRecomputesOnlyTheDeletedUnits) {
  const fs::path out = scratch("sweep_resume");
  ASSERT_EQ(shell(run_command(out)).status, 0);
  // Half the units' checkpoints and every result file gone.
  const auto files = checkpoints(out);
  ASSERT_EQ(files.size(), n_units);
  for (std::size_t i = 0; i < files.size(); i += 2) fs::remove(files[i]);
  for (const auto& name : result_files(out)) fs::remove(out / name);
  fs::remove(out / "run.json");
  const Result r = shell(run_command(out, " --resume"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("resume: 10 of 20 work units reused"), std::string::npos) << r.output;
  expect_same_files(reference(), out);
  EXPECT_NE(file_text(out / "run.json").find("\"reused_from_checkpoints\" : 10"), std::string::npos);

  // Without --resume every unit is computed again; a stale checkpoint is not taken.
  const Result again = shell(run_command(out));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(again.output.find("reused"), std::string::npos) << again.output;
  expect_same_files(reference(), out);
}

TEST(Sweep, ResumeRejectsCheckpointsOfAnotherCase) {
  const fs::path out = scratch("sweep_other_case");
  ASSERT_EQ(shell(run_command(out)).status, 0);
  // The same units under another case content (a different wave pattern): the fingerprint
  // differs and nothing is reused.
  const fs::path edited = out.parent_path() / "sweep_other_case.toml";
  std::string text = file_text(sweep_case);
  text.replace(text.find("wave_pattern_omega_nd = [4.0]"), 29, "wave_pattern_omega_nd = [4.5]");
  std::ofstream(edited) << text;
  const Result r = shell(std::string(SEAKEEP_EXE) + " run " + quoted(edited) + " --output " + quoted(out) +
                         " --threads 1 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("resume: 0 of 20 work units reused"), std::string::npos) << r.output;
}

TEST(Sweep, KilledRunResumesToTheSameFiles) {
  const fs::path out = scratch("sweep_killed");
  fs::create_directories(out);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (out.parent_path() / "sweep_killed.log").string();
    std::freopen(log.c_str(), "w", stderr);
    ::execl(SEAKEEP_EXE, SEAKEEP_EXE, "run", sweep_case.c_str(), "--output", out.c_str(), "--threads", "1",
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  // SIGKILL as soon as a few units are checkpointed.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t at_kill = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    at_kill = checkpoints(out).size();
    if (at_kill >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const bool killed = WIFSIGNALED(status);
  at_kill = checkpoints(out).size();
  if (!killed) std::cerr << "note: the run ended before SIGKILL; resuming a complete run instead\n";
  else EXPECT_LT(at_kill, n_units) << "killed after every unit";
  EXPECT_FALSE(fs::exists(out / "radiation.csv") && killed && at_kill < n_units);
  const Result r = shell(run_command(out, " --resume"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("resume: " + std::to_string(at_kill) + " of 20 work units reused")))
      << r.output;
  expect_same_files(reference(), out);
}

TEST(Sweep, FailedUnitIsReportedAndTheOthersAreWritten) {
  const fs::path out = scratch("sweep_failed");
  // Unit 2 is speed 1's second encounter frequency (SEAKEEP_FAIL_UNITS: a test hook).
  const Result r = shell("SEAKEEP_FAIL_UNITS=2 " + run_command(out));
  EXPECT_EQ(r.status, 1) << r.output;
  const std::string case_name = sweep_case.string();
  EXPECT_TRUE(std::regex_search(r.output, std::regex("seakeep: failed: .*rankine_sweep_small\\.toml: Fr 0\\.4 .*encounter "
                                                     "frequency [0-9.]+ rad/s, 1 wave: failure injected")))
      << r.output;
  std::string last = r.output;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  last = last.substr(last.find_last_of('\n') + 1);
  EXPECT_EQ(last.rfind("seakeep: error: ", 0), 0u) << last;
  EXPECT_NE(last.find("1 work unit(s) failed"), std::string::npos) << last;
  // The other 19 units are checkpointed; speed 2 (Fr 0.5) is complete and written, speed 1 not.
  EXPECT_EQ(checkpoints(out).size(), n_units - 1);
  for (const char* f : {"hydrostatics.csv", "run.json", "radiation.csv", "motions.csv", "wave_pattern_Fr0.400_w4.00.csv",
                        "wave_pattern_Fr0.500_w4.00.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string radiation = file_text(out / "radiation.csv");
  EXPECT_NE(radiation.find("\n0.5,"), std::string::npos);
  EXPECT_EQ(radiation.find("\n0.4,"), std::string::npos);
  const std::string json = file_text(out / "run.json");
  for (const char* key : {"\"failed_units\"", "\"failed\" : 1", "failure injected", "\"speeds_left_out_froude\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  // Resumed without the fault: only the failed unit is computed, and the files are complete.
  const Result resumed = shell(run_command(out, " --resume"));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resume: 19 of 20 work units reused"), std::string::npos) << resumed.output;
  expect_same_files(reference(), out);
}

}  // namespace
