// `wcefuse sweep MANIFEST.toml -o DIR [--runner local|slurm] [--jobs N] [--sets A,B] [--build-only | --merge-only]`:
// runs every point of a sweep manifest that has no result yet as an independent job of this same program,
// then merges the points' results into DIR/sweep.csv and DIR/sweep.json (docs/sweep.md). Thin: the logic
// lives in host/sweep.
#include "cli/command.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/testbed/scenario_error.hpp"
#include "host/sweep/manifest.hpp"
#include "host/sweep/point.hpp"
#include "host/sweep/runner.hpp"
#include "host/sweep/signoff.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string manifest;
  std::string output;
  std::string runner = "local";
  int jobs = 0;
  std::vector<std::string> sets;  // narrow the formats axis to these sets, in this order (empty: the manifest's)
  bool build_only = false;        // build the programs the pending jobs need, run nothing
  bool merge_only = false;        // merge the sets whose results are all there, build and run nothing
  std::string point;  // internal: run this one point (what every runner's job does)
  bool quiet = false;
};

/// --merge-only: the table of the sets whose every point and sign-off has a result (the others named, with
/// what they lack); nothing is built or run, so a page can be regenerated while a study is under way.
void merge_complete_sets(const SweepArgs& a, const wf::host::SweepManifest& manifest,
                         const std::vector<wf::host::SweepPoint>& points, const std::vector<wf::host::SweepPoint>& pending,
                         const std::vector<wf::host::SignoffPoint>& pending_so, const fs::path& dir) {
  std::vector<std::string> complete;
  std::string incomplete;
  for (const wf::host::SetProgress& p : wf::host::set_progress(manifest, points, pending, pending_so)) {
    if (p.complete()) {
      complete.push_back(p.name);
      continue;
    }
    incomplete += fmt::format("\n  {}: {} of {} points{}", p.name, p.done, p.points,
                              p.signoff_missing ? ", no sign-off" : "");
  }
  if (complete.empty()) {
    throw wf::cli::UserError(fmt::format("--merge-only: no formats set of {} is complete in {}:{}", a.manifest,
                                         dir.string(), incomplete));
  }
  const wf::host::SweepManifest done = wf::host::with_sets(manifest, complete);
  wf::host::merge_points(wf::host::sweep_points(done), dir, wf::host::signoff_points(done));
  if (!a.quiet) {
    std::string names;
    for (const std::string& n : complete) names += (names.empty() ? "" : ",") + n;
    fmt::print("merged {} of {} formats sets ({}) into {} and {}\n", complete.size(), manifest.formats_sets.size(), names,
               (dir / "sweep.csv").string(), (dir / "sweep.json").string());
    if (!incomplete.empty()) fmt::print("not merged (incomplete):{}\n", incomplete);
  }
}

void run_sweep(const SweepArgs& a) {
  const wf::host::SweepManifest manifest = a.sets.empty() ? wf::host::read_manifest(a.manifest)
                                                          : wf::host::with_sets(wf::host::read_manifest(a.manifest), a.sets);
  const std::vector<wf::host::SweepPoint> points = wf::host::sweep_points(manifest);
  const std::vector<wf::host::SignoffPoint> signoffs = wf::host::signoff_points(manifest);
  const fs::path dir = fs::absolute(a.output);
  fs::create_directories(dir / "points");
  const fs::path self = fs::read_symlink("/proc/self/exe");

  if (!a.point.empty()) {
    const auto so = std::find_if(signoffs.begin(), signoffs.end(), [&](const auto& q) { return q.id == a.point; });
    if (so != signoffs.end()) {  // a sign-off job: this program is the build of its set (point_jobs)
      const auto set = std::find_if(manifest.formats_sets.begin(), manifest.formats_sets.end(),
                                    [&](const auto& s) { return s.name == so->formats; });
      // Done meanwhile (another sweep on the same folder, a requeued task): a finished job is not run again.
      if (wf::host::read_signoff(wf::host::signoff_file(dir, *so), *so)) {
        if (!a.quiet) fmt::print("{}: already done\n", so->id);
        return;
      }
      if (!wf::host::is_compiled_set(*set)) {
        throw wf::cli::UserError(fmt::format("--point {}: formats set '{}' is not the set this wcefuse was compiled with",
                                             a.point, so->formats));
      }
      (void)wf::host::run_signoff(manifest, *so, dir, WF_SOURCE_DIR, self, wf::host::formats_pkg_of(self, WF_SOURCE_DIR));
      if (!a.quiet) fmt::print("{}: wrote {}\n", so->id, wf::host::signoff_file(dir, *so).string());
      return;
    }
    const auto p = std::find_if(points.begin(), points.end(), [&](const auto& q) { return q.id == a.point; });
    if (p == points.end()) throw wf::cli::UserError(fmt::format("--point {}: no such point in {}", a.point, a.manifest));
    const wf::host::PointResult r = wf::host::run_point(manifest, *p);
    wf::golden::io::write_file_atomic(wf::host::point_file(dir, *p), wf::host::point_json(r));
    if (!a.quiet) fmt::print("{}: wrote {}\n", p->id, wf::host::point_file(dir, *p).string());
    return;
  }

  const std::vector<wf::host::SweepPoint> pending = wf::host::pending_points(points, dir);
  const std::vector<wf::host::SignoffPoint> pending_so = wf::host::pending_signoffs(signoffs, dir);
  if (a.merge_only) {
    merge_complete_sets(a, manifest, points, pending, pending_so, dir);
    return;
  }
  if (!a.quiet) {
    fmt::print("{} points, {} to run ({} runner), results in {}\n", points.size(), pending.size(), a.runner,
               dir.string());
    if (!signoffs.empty()) fmt::print("{} sign-offs, {} to run\n", signoffs.size(), pending_so.size());
  }
  wf::host::SweepRun run;
  run.exe = self;
  run.source_dir = WF_SOURCE_DIR;
  run.manifest = fs::absolute(a.manifest);
  run.dir = dir;
  run.jobs = a.jobs;
  run.progress = !a.quiet && ::isatty(STDERR_FILENO) != 0;
  const std::vector<wf::host::PointJob> jobs = wf::host::point_jobs(run, manifest, pending, pending_so);
  if (a.build_only) {  // the builds are what point_jobs leaves; a later run without --build-only reuses them
    if (!a.quiet) {
      std::vector<fs::path> programs;
      for (const wf::host::PointJob& j : jobs) {
        if (std::find(programs.begin(), programs.end(), j.exe) == programs.end()) programs.push_back(j.exe);
      }
      fmt::print("{} program(s) ready for the {} pending job(s), nothing run (--build-only)\n", programs.size(), jobs.size());
      for (const fs::path& p : programs) fmt::print("  {}\n", p.string());
    }
    return;
  }
  if (a.runner == "slurm") {
    wf::host::run_slurm(run, jobs);
  } else {
    wf::host::run_local(run, jobs);
  }
  wf::host::merge_points(points, dir, signoffs);
  if (!a.quiet) fmt::print("wrote {} and {}\n", (dir / "sweep.csv").string(), (dir / "sweep.json").string());
}

void setup_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* sub = app.add_subcommand("sweep", "Run a sweep manifest's points (local or Slurm) and merge the table (docs/sweep.md)");
  sub->add_option("manifest", args->manifest, "Sweep manifest (TOML, docs/sweep.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->output, "Output folder: points/<id>.json, sweep.csv, sweep.json")->required();
  sub->add_option("--runner", args->runner, "Where the point jobs run")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  sub->add_option("--jobs", args->jobs, "Point jobs at once with the local runner (default: one per core)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--sets", args->sets,
                  "Only these formats sets of the manifest, in this order (comma-separated); their results are "
                  "the whole manifest's, and the table lists only them")
      ->delimiter(',');
  auto* build_only = sub->add_flag("--build-only", args->build_only,
                                   "Build the programs of the formats sets with pending jobs, then stop (no job runs, no table)");
  sub->add_flag("--merge-only", args->merge_only,
                "Merge the table of the formats sets whose results are all there and name the others; build and run "
                "nothing")
      ->excludes(build_only);
  // Internal: the job every runner starts for one point; hidden from --help.
  sub->add_option("--point", args->point, "Run only the point with this id")->group("");
  wf::cli::add_quiet_flag(*sub, args->quiet);
  sub->callback([args] { run_sweep(*args); });
}

}  // namespace

WF_CLI_COMMAND("sweep", setup_sweep);
