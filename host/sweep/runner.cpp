// Local (GNU parallel) and Slurm runners of a sweep, and the merge (docs/sweep.md).
#include "host/sweep/runner.hpp"

#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/sha256.hpp"
#include "host/sweep/formats_point.hpp"
#include "host/sweep/point.hpp"
#include "host/sweep/process.hpp"
#include "host/sweep/signoff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <thread>
#include <string_view>

#include <unistd.h>


namespace wf::host {

namespace {

namespace fs = std::filesystem;

/// The command of a run's jobs: its own, else the sweep's point job.
JobCommand command_of(const SweepRun& run) { return run.command.args.empty() ? point_command(run) : run.command; }

/// A job's arguments after the program, `id` (a runner's placeholder for it) where kJobId stands.
std::vector<std::string> job_args(const JobCommand& command, const std::string& id) {
  std::vector<std::string> out = command.args;
  for (std::string& a : out) {
    if (a == kJobId) a = id;
  }
  return out;
}

/// A word for a POSIX shell, single-quoted.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Hex digits of a formats set's hash in its build folder's name.
constexpr std::size_t kBuildHashDigits = 12;

/// The formats package kept next to a formats build's program.
constexpr const char* kBuildPkgName = "wf_formats_pkg.sv";

/// The wcefuse of one formats set, DIR/builds/<hash>/wcefuse, built when absent, with the set's formats
/// package (DIR/builds/<hash>/wf_formats_pkg.sv, what the sign-off maps). One build tree per sweep
/// (DIR/builds/tree) is reconfigured for each set: the set is on the model library's interface only
/// (cmake/WfFormats.cmake), so a new set recompiles the model and its users, not golden/ or firmware/.
fs::path formats_build(const SweepRun& run, const FormatsSet& set) {
  // The cache key is the set and the sources, the latter seen through the sweeping program's own bytes:
  // after a source change and a rebuild of wcefuse, every set is built again instead of reusing a stale one.
  const std::string key = golden::io::sha256_hex(set.sha256 + golden::io::sha256_file(run.exe));
  const fs::path home = run.dir / "builds" / key.substr(0, kBuildHashDigits);
  const fs::path exe = home / "wcefuse";
  if (fs::exists(exe) && fs::exists(home / kBuildPkgName)) return exe;  // built by an earlier run of the same program
  fs::create_directories(home);
  const fs::path def = home / "formats.def";
  golden::io::write_file_atomic(def, formats_def_text(read_text_file(run.source_dir / "model/formats/formats.def"), set.formats, set.knobs));
  const fs::path tree = run.dir / "builds" / "tree";
  std::vector<std::string> cfg = {"cmake", "-S", run.source_dir.string(), "-B", tree.string(), "-G", "Ninja",
                                  "-DCMAKE_BUILD_TYPE=RelWithDebInfo", "-DWF_FORMATS_DEF=" + def.string(),
                                  "-DWF_WITH_VERILATOR=OFF", "-DWF_BUILD_BENCH=OFF"};
  if (on_path("ccache")) cfg.insert(cfg.end(), {"-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"});
  // The build's output is kept beside the set's program, so a failure can be read after the sweep stops.
  const fs::path configure_log = home / "configure.log";
  const fs::path build_log = home / "build.log";
  fmt::print(stderr, "formats set '{}': building wcefuse in {} (log: {})\n", set.name, tree.string(), build_log.string());
  if (run_program(cfg, {}, configure_log) != 0)
    throw std::runtime_error(fmt::format("formats set '{}': cmake configure failed in {} (its output: {})", set.name,
                                         tree.string(), configure_log.string()));
  const int jobs = run.jobs > 0 ? run.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // wf_formats_pkg: the set's SystemVerilog package (tree/generated/rtl/, cmake/WfFormats.cmake).
  if (run_program({"cmake", "--build", tree.string(), "--target", "wcefuse", "wf_formats_pkg", "-j", std::to_string(jobs)}, {},
                  build_log) != 0)
    throw std::runtime_error(fmt::format("formats set '{}': the build failed in {} (its output: {})", set.name,
                                         tree.string(), build_log.string()));
  // Copied, then renamed: a half-copied program or package is never taken for a build (the package first:
  // the program's presence says the build is complete).
  const fs::path pkg_tmp = home / "wf_formats_pkg.sv.tmp";
  fs::copy_file(tree / "generated" / "rtl" / kBuildPkgName, pkg_tmp, fs::copy_options::overwrite_existing);
  fs::rename(pkg_tmp, home / kBuildPkgName);
  const fs::path tmp = home / "wcefuse.tmp";
  fs::copy_file(tree / "bin" / "wcefuse", tmp, fs::copy_options::overwrite_existing);
  fs::rename(tmp, exe);
  return exe;
}

}  // namespace

JobCommand point_command(const SweepRun& run) {
  JobCommand c;
  c.args = {"sweep", "--point", kJobId, run.manifest.string(), "-o", run.dir.string(), "-q"};
  c.slurm_name = "wcefuse-sweep";
  c.script = "sweep.sbatch";
  c.title = "A wcefuse sweep: one array task per point (docs/sweep.md). Written by `wcefuse sweep`.";
  return c;
}

std::vector<PointJob> point_jobs(const SweepRun& run, const SweepManifest& manifest,
                                 const std::vector<SweepPoint>& pending, const std::vector<SignoffPoint>& signoffs) {
  std::map<std::string, fs::path> exe_of_set;  // formats set name -> the program that runs its points
  const auto program = [&](const std::string& formats, const std::string& id) {
    auto it = exe_of_set.find(formats);
    if (it == exe_of_set.end()) {
      const auto set = std::find_if(manifest.formats_sets.begin(), manifest.formats_sets.end(),
                                    [&](const FormatsSet& s) { return s.name == formats; });
      if (set == manifest.formats_sets.end()) throw std::runtime_error("point " + id + ": unknown formats set");
      it = exe_of_set.emplace(formats, is_compiled_set(*set) ? run.exe : formats_build(run, *set)).first;
    }
    return it->second;
  };
  std::vector<PointJob> jobs;
  for (const SignoffPoint& s : signoffs) jobs.push_back({program(s.formats, s.id), s.id});
  for (const SweepPoint& p : pending) jobs.push_back({program(p.formats, p.id), p.id});
  return jobs;
}

fs::path formats_pkg_of(const fs::path& exe, const fs::path& source_dir) {
  const fs::path kept = exe.parent_path() / kBuildPkgName;
  return fs::exists(kept) ? kept : source_dir / "rtl" / kBuildPkgName;
}

std::vector<SignoffPoint> pending_signoffs(const std::vector<SignoffPoint>& signoffs, const fs::path& dir) {
  std::vector<SignoffPoint> out;
  for (const SignoffPoint& s : signoffs) {
    if (!read_signoff(signoff_file(dir, s), s)) out.push_back(s);
  }
  return out;
}

std::vector<SetProgress> set_progress(const SweepManifest& manifest, const std::vector<SweepPoint>& points,
                                      const std::vector<SweepPoint>& pending, const std::vector<SignoffPoint>& pending_signoffs) {
  std::vector<SetProgress> out;
  for (const FormatsSet& set : manifest.formats_sets) {
    SetProgress p;
    p.name = set.name;
    const auto of_set = [&](const SweepPoint& q) { return q.formats == set.name; };
    p.points = static_cast<std::size_t>(std::count_if(points.begin(), points.end(), of_set));
    p.done = p.points - static_cast<std::size_t>(std::count_if(pending.begin(), pending.end(), of_set));
    p.signoff_missing = std::any_of(pending_signoffs.begin(), pending_signoffs.end(),
                                    [&](const SignoffPoint& q) { return q.formats == set.name; });
    out.push_back(p);
  }
  return out;
}

std::vector<SweepPoint> pending_points(const std::vector<SweepPoint>& points, const fs::path& dir) {
  std::vector<SweepPoint> out;
  for (const SweepPoint& p : points) {
    if (!read_point(point_file(dir, p), p)) out.push_back(p);
  }
  return out;
}

void run_local(const SweepRun& run, const std::vector<PointJob>& jobs) {
  if (jobs.empty()) return;
  if (!on_path("parallel")) throw std::runtime_error("the local runner needs GNU parallel (Debian package 'parallel')");
  // The jobs go through a file, not the command line, so a sweep of any size fits: "EXE<TAB>ID" a line.
  std::string lines;
  for (const PointJob& j : jobs) lines += j.exe.string() + "\t" + j.id + "\n";
  // One list per sweep process: two sweeps may share an output folder (scripts/study_by_set.py runs two
  // formats sets at once into one), and neither may read or remove the other's list.
  const fs::path list = run.dir / fmt::format("pending-{}.txt", ::getpid());
  golden::io::write_file_atomic(list, lines);
  std::vector<std::string> args = {"parallel", "--will-cite", "--quote", "--halt", "never", "--colsep", "\t",
                                   "--arg-file", list.string()};
  if (run.jobs > 0) args.insert(args.end(), {"--jobs", std::to_string(run.jobs)});
  if (run.progress) args.push_back("--bar");
  args.push_back("{1}");
  for (std::string& a : job_args(command_of(run), "{2}")) args.push_back(a);
  const int rc = run_program(args);
  fs::remove(list);
  if (rc != 0) throw std::runtime_error(fmt::format("{} of {} jobs failed (parallel exit code {})",
                                                    rc < 101 ? std::to_string(rc) : "some", jobs.size(), rc));
}

std::string sbatch_script(const SweepRun& run, const std::vector<PointJob>& jobs) {
  const JobCommand command = command_of(run);
  std::string s = "#!/bin/bash\n# " + command.title + "\n";
  s += "#SBATCH --job-name=" + command.slurm_name + "\n";
  s += fmt::format("#SBATCH --array=0-{}\n", jobs.size() - 1);
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += fmt::format("#SBATCH --chdir={}\n", fs::current_path().string());
  s += fmt::format("#SBATCH --output={}/%A_%a.log\n", (run.dir / "slurm").string());
  s += "set -euo pipefail\nexes=(\n";
  for (const PointJob& j : jobs) s += "  " + sh_quote(j.exe.string()) + "\n";
  s += ")\nids=(\n";
  for (const PointJob& j : jobs) s += "  " + j.id + "\n";
  s += ")\nexec \"${exes[$SLURM_ARRAY_TASK_ID]}\"";
  for (const std::string& a : job_args(command, "${ids[$SLURM_ARRAY_TASK_ID]}")) {
    s += " " + (a.rfind("${", 0) == 0 ? "\"" + a + "\"" : sh_quote(a));
  }
  return s + "\n";
}

void run_slurm(const SweepRun& run, const std::vector<PointJob>& jobs) {
  if (jobs.empty()) return;
  if (!on_path("sbatch")) throw std::runtime_error("the slurm runner needs sbatch (Debian package 'slurm-wlm')");
  fs::create_directories(run.dir / "slurm");
  const fs::path script = run.dir / command_of(run).script;
  golden::io::write_file_atomic(script, sbatch_script(run, jobs));
  // --wait: sbatch returns when every task has ended, with the highest task exit code.
  const int rc = run_program({"sbatch", "--parsable", "--wait", script.string()});
  if (rc != 0) {
    throw std::runtime_error(fmt::format("the Slurm array failed (sbatch exit code {}; logs in {})", rc,
                                         (run.dir / "slurm").string()));
  }
}

void merge_points(const std::vector<SweepPoint>& points, const fs::path& dir, const std::vector<SignoffPoint>& signoffs) {
  std::vector<PointResult> results;
  std::vector<SignoffResult> signed_off;
  std::string missing;
  std::size_t n_missing = 0;
  for (const SweepPoint& p : points) {
    if (auto r = read_point(point_file(dir, p), p)) {
      results.push_back(*r);
    } else if (++n_missing <= 5) {
      missing += " " + p.id;
    }
  }
  for (const SignoffPoint& s : signoffs) {
    if (auto r = read_signoff(signoff_file(dir, s), s)) {
      signed_off.push_back(*r);
    } else if (++n_missing <= 5) {
      missing += " " + s.id;
    }
  }
  if (n_missing > 0) {
    throw std::runtime_error(fmt::format("{} of {} points and sign-offs have no complete result:{}{}", n_missing,
                                         points.size() + signoffs.size(), missing, n_missing > 5 ? " ..." : ""));
  }
  golden::io::write_file_atomic(dir / "sweep.csv", sweep_csv(results, signed_off));
  golden::io::write_file_atomic(dir / "sweep.json", sweep_json(results, signed_off));
}

}  // namespace wf::host
