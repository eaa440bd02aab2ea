#pragma once
// The sweep's runners (docs/sweep.md): which points still need a run, and running them as independent
// jobs of the same program — on this machine through GNU parallel, or as a Slurm job array — then the
// merge of every point's result into the table.
#include "host/sweep/manifest.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wf::host {

/// The command the runners start for every job of a run, after the program: the same arguments for
/// every job but for its id, which goes where an argument is kJobId. The sweep's is point_command; the
/// bench's seed jobs have their own (cli/cmd_bench.cpp, docs/sweep.md "The bench on the runners").
struct JobCommand {
  std::vector<std::string> args;   ///< the arguments after the program, kJobId standing for the job's id
  std::string slurm_name;          ///< the Slurm job's name (`#SBATCH --job-name`)
  std::string script;              ///< the Slurm job script's file name, in the output folder
  std::string title;               ///< the job script's comment: what it runs and who wrote it
};

/// Stands for the job's id in JobCommand::args.
inline constexpr const char* kJobId = "{id}";

/// Where and how the point jobs run.
struct SweepRun {
  std::filesystem::path exe;       ///< this program: runs the points of the formats set it was compiled with
  std::filesystem::path source_dir;  ///< the source tree, for the builds of other formats sets
  std::filesystem::path manifest;  ///< the manifest, absolute
  std::filesystem::path dir;       ///< the output folder, absolute
  int jobs = 0;                    ///< jobs at once (0: one per core)
  bool progress = true;            ///< show a progress display
  JobCommand command;              ///< what every job runs (empty args: the sweep's point job, point_command)
};

/// The sweep's point job: `sweep --point ID MANIFEST -o DIR -q`, script DIR/sweep.sbatch.
JobCommand point_command(const SweepRun& run);

/// One job: the program that runs it (for a point, `EXE sweep --point ID MANIFEST -o DIR`) and its id.
struct PointJob {
  std::filesystem::path exe;  ///< this program, or the build of the point's formats set
  std::string id;             ///< the point's id
};

/// The points whose result file is absent or incomplete (read_point), in point order.
std::vector<SweepPoint> pending_points(const std::vector<SweepPoint>& points, const std::filesystem::path& dir);

/// The sign-off jobs whose result file is absent or incomplete (read_signoff), in manifest order.
std::vector<SignoffPoint> pending_signoffs(const std::vector<SignoffPoint>& signoffs, const std::filesystem::path& dir);

/// How far one formats set of a sweep is: its points and sign-off, and how many of them have results.
struct SetProgress {
  std::string name;           ///< the formats set
  std::size_t points = 0;     ///< its points in the manifest
  std::size_t done = 0;       ///< of them, with a complete result file
  bool signoff_missing = false;  ///< the manifest measures a sign-off and the set's has no result yet
  /// True when every point and the sign-off (if measured) have results: the set's rows are final.
  [[nodiscard]] bool complete() const { return done == points && !signoff_missing; }
};

/// Each formats set's progress, in manifest order, from the pending points and sign-offs
/// (`wcefuse sweep --merge-only` merges the complete sets and names the others).
std::vector<SetProgress> set_progress(const SweepManifest& manifest, const std::vector<SweepPoint>& points,
                                      const std::vector<SweepPoint>& pending, const std::vector<SignoffPoint>& pending_signoffs);

/// The jobs of `pending`. A point whose formats set is not the one this program was compiled with runs
/// from a build of that set, DIR/builds/<hash>/ (configured and built here, target wcefuse only, once per
/// distinct set and kept for the next run; cmake -DWF_FORMATS_DEF, docs/model.md "Alternative formats").
/// The sign-off jobs of `signoffs` come first (the longest jobs start first) and run from the same
/// program as their set's points. Throws std::runtime_error when a build fails.
std::vector<PointJob> point_jobs(const SweepRun& run, const SweepManifest& manifest,
                                 const std::vector<SweepPoint>& pending, const std::vector<SignoffPoint>& signoffs = {});

/// The formats package (SystemVerilog) of the set the program `exe` was compiled with: the package kept
/// next to a formats build (DIR/builds/<hash>/wf_formats_pkg.sv), else the source tree's
/// rtl/wf_formats_pkg.sv (the chip's set).
std::filesystem::path formats_pkg_of(const std::filesystem::path& exe, const std::filesystem::path& source_dir);

/// Runs `jobs` (each `EXE` and run.command with its id) through GNU parallel (`parallel --will-cite`).
/// Throws std::runtime_error when parallel is missing or a job failed.
void run_local(const SweepRun& run, const std::vector<PointJob>& jobs);

/// The Slurm job script for `jobs`: one array task per job, each running run.command with its id.
std::string sbatch_script(const SweepRun& run, const std::vector<PointJob>& jobs);

/// Writes the job script (DIR/sweep.sbatch for a sweep), submits it with `sbatch --wait` and returns when
/// the array is done (task logs in DIR/slurm/). Throws
/// std::runtime_error when sbatch is missing or a task failed.
void run_slurm(const SweepRun& run, const std::vector<PointJob>& jobs);

/// Reads every point's and sign-off's result and writes DIR/sweep.csv and DIR/sweep.json. Throws
/// std::runtime_error naming the points or sign-offs without a complete result.
void merge_points(const std::vector<SweepPoint>& points, const std::filesystem::path& dir,
                  const std::vector<SignoffPoint>& signoffs = {});

}  // namespace wf::host
