// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

// The seakeep command line: parses arguments, calls the library, reports errors on one line.
// Sample runs:
//   seakeep run examples/wigley3.toml --output out/
//   seakeep mesh examples/hemisphere.toml --output out/mesh
//   seakeep check-mesh tests/data/meshes/box.gdf
//   seakeep plot out/

#include "seakeep/core/error.hpp"
#include "seakeep/hydrostatics/hydrostatics.hpp"
#include "seakeep/io/case_file.hpp"
#include "seakeep/io/case_schema.hpp"
#include "seakeep/io/mesh_file.hpp"
#include "seakeep/io/process_group.hpp"
#include "seakeep/io/run_case.hpp"
#include "seakeep/mesh/mesh_quality.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#ifdef SEAKEEP_WITH_OPENMP
#include <omp.h>
#endif

#include <dlfcn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

void set_threads(int threads) {
  if (threads <= 0) return;
#ifdef SEAKEEP_WITH_OPENMP
  omp_set_num_threads(threads);
#endif
  Eigen::setNbThreads(threads);
  // OpenBLAS (Debian's LAPACK) runs threads of its own, and its LU's last digits depend on how
  // many: --threads bounds them too, so that a run gives the same bytes on one process or under
  // mpirun at the same threads per process. Looked up at run time: another LAPACK lacks it.
  using SetBlasThreads = void (*)(int);
  if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<SetBlasThreads>(f)(threads);
}

int check_mesh_file(const std::string& file, double max_non_planarity) {
  const seakeep::mesh::PanelMesh m = seakeep::io::read_mesh_file(file);
  seakeep::mesh::MeshCheckOptions options;
  options.max_non_planarity = max_non_planarity;
  const auto findings = seakeep::mesh::check_mesh(m, options);
  for (const auto& f : findings)
    std::cerr << "seakeep: " << (f.severity == seakeep::mesh::Severity::error ? "error" : "warning") << ": " << file
              << ": " << f.message << "\n";
  seakeep::mesh::require_valid_mesh(m, options);  // throws the one-line summary on errors
  const auto h = seakeep::hydrostatics::compute_hydrostatics(m);
  std::cout << file << ": " << m.n_panels() << " panels"
            << (m.has_port_starboard_symmetry() ? " (port half, " + std::to_string(m.n_panels_full()) + " whole)" : "")
            << ", no errors; volume " << h.volume << " m^3 (forms x " << h.volume_x << ", y " << h.volume_y
            << "), waterplane area " << h.waterplane_area << " m^2, centre of buoyancy (" << h.centre_of_buoyancy.transpose()
            << ") m\n";
  return 0;
}

// ---- seakeep plot: runs python/seakeep_plot.py (matplotlib) over an output folder --------------

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The plot script: --script, else $SEAKEEP_PLOT_SCRIPT, else <prefix>/share/seakeep/python/ next
/// to an installed executable, else python/ in a folder above the executable (a build tree inside
/// the source tree).
std::optional<std::filesystem::path> find_plot_script(const std::string& given) {
  namespace fs = std::filesystem;
  if (!given.empty()) return fs::path(given);
  if (const char* env = std::getenv("SEAKEEP_PLOT_SCRIPT")) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const fs::path installed = exe.parent_path().parent_path() / "share" / "seakeep" / "python" / "seakeep_plot.py";
  if (fs::exists(installed)) return installed;
  for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
    if (fs::exists(dir / "python" / "seakeep_plot.py")) return dir / "python" / "seakeep_plot.py";
  return std::nullopt;
}

/// A python3 with matplotlib: --python, else $SEAKEEP_PYTHON, else python3 on PATH, else Debian's.
std::string find_python(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("SEAKEEP_PYTHON")) return env;
  for (const std::string candidate : {"python3", "/usr/bin/python3"}) {
    const std::string probe = shell_quoted(candidate) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return candidate;
  }
  return "python3";  // its own error message then says what is missing
}

int plot_folder(const std::string& dir, const std::string& python, const std::string& script_given,
                const std::vector<std::string>& compare = {}, const std::string& output = {}) {
  const auto script = find_plot_script(script_given);
  if (!script || !std::filesystem::exists(*script))
    throw seakeep::Error("cannot find python/seakeep_plot.py" +
                         (script ? " at " + script->string() : std::string()) +
                         "; give it with --script PATH or SEAKEEP_PLOT_SCRIPT");
  std::string command = shell_quoted(find_python(python)) + " " + shell_quoted(script->string()) + " " +
                        shell_quoted(dir);
  if (!compare.empty()) {
    command += " --compare";
    for (const auto& other : compare) command += " " + shell_quoted(other);
  }
  if (!output.empty()) command += " --output " + shell_quoted(output);
  const int status = std::system(command.c_str());
  if (status == -1) throw seakeep::Error("cannot start " + command);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"seakeep " SEAKEEP_VERSION ": motions and loads of a ship advancing in waves (linear potential flow)"};
  app.set_version_flag("--version", std::string("seakeep ") + SEAKEEP_VERSION);
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "number of threads (default: all cores)")->check(CLI::NonNegativeNumber);

  std::string case_file, output_dir = "out";
  auto* run = app.add_subcommand("run", "run a case: mesh, hydrostatics, restoring, and the solver of run.method");
  run->add_option("case", case_file, "case file (TOML)")->required();
  run->add_option("--output,-o", output_dir, "output folder (created if needed)")->capture_default_str();
  run->add_option("--threads", threads, "number of threads (default: all cores; 1 per process under mpirun)")
      ->check(CLI::NonNegativeNumber);
  bool resume = false;
  run->add_flag("--resume", resume,
                "reuse the work units checkpointed in OUTPUT/checkpoint by an earlier run of the same case "
                "(killed or failed) and compute only the missing ones (run.method = \"rankine\")");
  run->footer("Outputs: hydrostatics.csv, restoring.csv, mesh.vtp, run.json; with frequencies (run.method = \"strip\"\n"
              "or \"rankine\") also radiation.csv, excitation.csv, motions.csv, hydrodynamics.nc, WAMIT files and\n"
              "statistics.csv ([sea_state]); rankine with free_surface.wave_pattern_omega_nd: freesurface_*.vtp,\n"
              "wave_pattern_*.csv, waterline.csv; run.method = \"time-domain\": radiation.csv and forces.csv (with\n"
              "run.omega or omega_nd) and resistance.csv.\n\n"
              "Rankine sweeps: every encounter frequency of every speed (with all headings that share it), radiation\n"
              "frequency and wave pattern is a work unit, written to OUTPUT/checkpoint/ as it completes; --resume\n"
              "computes only the units missing there. `mpirun -n K seakeep run ...` shares the units out over K\n"
              "processes (one thread each unless --threads) and writes the same files as one process. A failed\n"
              "unit is reported with its reason at the end (log and run.json sweep.failed_units), the others go\n"
              "on, and the exit status is 1. See docs/running-large-sweeps.md.\n\nCase file keys (TOML), with defaults:\n" +
              seakeep::io::case_keys_help());

  std::string mesh_case, mesh_output = "out";
  auto* mesh_cmd = app.add_subcommand("mesh", "build and check the hull mesh of a case; write mesh.vtp and mesh.gdf");
  mesh_cmd->add_option("case", mesh_case, "case file (TOML)")->required();
  mesh_cmd->add_option("--output,-o", mesh_output, "output folder (created if needed)")->capture_default_str();

  std::string mesh_file;
  double max_non_planarity = seakeep::mesh::MeshCheckOptions{}.max_non_planarity;
  auto* check = app.add_subcommand("check-mesh", "check a mesh file (.gdf, .stl, .dat) and print its hydrostatics");
  check->add_option("file", mesh_file, "mesh file")->required();
  check->add_option("--max-non-planarity", max_non_planarity, "largest corner offset / panel diameter")
      ->capture_default_str()->check(CLI::PositiveNumber);

  std::string plot_dir, plot_python, plot_script;
  auto* plot = app.add_subcommand("plot", "plots (PNG) and report.html of an output folder, with matplotlib");
  plot->add_option("dir", plot_dir, "output folder of `seakeep run`")->required();
  plot->add_option("--python", plot_python, "python3 with matplotlib (default: $SEAKEEP_PYTHON, python3)");
  plot->add_option("--script", plot_script, "path of seakeep_plot.py (default: found next to the program)");
  std::vector<std::string> compare_dirs;
  std::string compare_output = "compare";
  auto* compare = app.add_subcommand("compare", "overlay the coefficients and motions of several runs of one case "
                                                "(say run.method = \"strip\" and the 3-D solver) in one set of plots");
  compare->add_option("dirs", compare_dirs, "two or more output folders of `seakeep run`")->required()->expected(2, 64);
  compare->add_option("--output,-o", compare_output, "folder for the PNGs and report.html")->capture_default_str();
  compare->add_option("--python", plot_python, "python3 with matplotlib (default: $SEAKEEP_PYTHON, python3)");
  compare->add_option("--script", plot_script, "path of seakeep_plot.py (default: found next to the program)");
  plot->footer("Reads radiation.csv, excitation.csv, motions.csv, statistics.csv, response_spectra.csv and run.json;\n"
               "writes added_mass.png, damping.png, excitation.png, motions.png, response_spectra.png, report.html.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  const seakeep::io::ProcessGroup& group = seakeep::io::ProcessGroup::world();
  // Under mpirun each process runs on one thread unless --threads says otherwise.
  if (group.distributed() && threads == 0) threads = 1;
  // A process of several that fails outside a work unit names its rank and ends them all (the
  // others would wait for it in the gather of results).
  const std::string who = group.distributed() ? " (process " + std::to_string(group.rank()) + ")" : std::string();
  int status = 0;
  try {
    set_threads(threads);
    if (*run) {
      const seakeep::io::Case c = seakeep::io::read_case_file(case_file);
      seakeep::io::run_case(c, {output_dir, threads, resume, &group}, std::cerr);
    } else if (*mesh_cmd) {
      if (group.is_root()) seakeep::io::write_case_mesh(seakeep::io::read_case_file(mesh_case), mesh_output, std::cerr);
    } else if (*check) {
      status = check_mesh_file(mesh_file, max_non_planarity);
    } else if (*plot) {
      status = plot_folder(plot_dir, plot_python, plot_script);
    } else if (*compare) {
      status = plot_folder(compare_dirs.front(), plot_python, plot_script,
                           std::vector<std::string>(compare_dirs.begin() + 1, compare_dirs.end()), compare_output);
    }
  } catch (const seakeep::io::IncompleteRunError& e) {
    // Rank 0 only, after every process has handed in its units: the others have finished.
    std::cerr << "seakeep: error: " << seakeep::describe_nested(e) << "\n";
    status = 1;
  } catch (const std::exception& e) {
    std::cerr << "seakeep: error" << who << ": " << seakeep::describe_nested(e) << "\n";
    group.abort(1);
    status = 1;
  } catch (...) {
    std::cerr << "seakeep: error" << who << ": unknown failure\n";
    group.abort(1);
    status = 1;
  }
  seakeep::io::ProcessGroup::finalize();
  return status;
}
