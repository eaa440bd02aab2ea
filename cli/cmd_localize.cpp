// `wcefuse localize RUN_DIR --method M [--arith A] [--config FILE] [--calibration FILE [--any-device]] [-o FILE]`:
// runs a registered localization method on a run directory and writes its track (a calibration of another
// device than the run's is refused).
#include "cli/command.hpp"
#include "golden/common/records/units.hpp"
#include "cli/localizers.hpp"
#include "cli/rtl_available.hpp"
#include "cli/run_input.hpp"
#include "golden/common/config/load.hpp"
#include "golden/common/io/run_dir.hpp"
#include "golden/common/io/track_csv.hpp"
#include "golden/algorithms/localize/registry.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>


namespace {

struct LocalizeArgs {
  std::string run_dir;
  std::string method;
  std::string arith = "float";
  std::string config;
  std::string calibration;
  std::string output;
  bool quiet = false;
  bool no_verify = false;
  bool any_device = false;
};

/// "odometry-imu/float, magnetic/float, ..." for error messages.
std::string available_methods() {
  std::string out;
  for (const auto& e : wf::golden::registered_localizers()) {
    if (!e.fn) continue;  // live localizers run in `wcefuse capture`, not here
    if (!out.empty()) out += ", ";
    out += e.method + " (" + e.arith + ")";
  }
  return out.empty() ? "none" : out;
}

/// Length of the polyline through the track, m.
double track_length_m(const std::vector<wf::golden::TrackSample>& track) {
  double len = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i) len += (track[i].p_m - track[i - 1].p_m).norm();
  return len;
}

void run_localize(const LocalizeArgs& a) {
  wf::cli::register_all_localizers();
  if (a.arith == "rtl" && !wf::cli::kHaveRtl) throw wf::cli::UserError(std::string("--arith rtl: ") + wf::cli::kNoRtlMessage);
  const auto* entry = wf::golden::find_localizer(a.method, a.arith);
  if (!entry || !entry->fn)
    throw wf::cli::UserError("no method '" + a.method + "' with --arith " + a.arith + "; available: " +
                             available_methods());
  const wf::golden::Config config = wf::cli::load_cli_config(a.config, a.calibration);
  wf::cli::check_calibration_device(config, wf::cli::run_device_seed(a.run_dir), a.run_dir, a.any_device);
  const wf::golden::RunData run = wf::cli::read_cli_run(a.run_dir, config, !a.no_verify);
  if (run.capsule.empty() && run.belt.empty())
    throw wf::cli::UserError(a.run_dir + ": no capsule.csv or belt.csv with samples to localize from");

  wf::golden::LocalizeOptions options;
  options.method = a.method;
  options.arith = a.arith;
  options.run_dir = a.run_dir;
  options.quiet = a.quiet;
  std::vector<std::string> notes;
  options.notes = &notes;
  const auto track = entry->fn(run, config, options);

  const std::filesystem::path out =
      a.output.empty() ? std::filesystem::path(a.run_dir) / wf::golden::io::track_file_name(a.method, a.arith)
                       : std::filesystem::path(a.output);
  if (track.empty())
    throw wf::cli::UserError(fmt::format("{} ({}) gave no samples on {}; {} not written", a.method, a.arith,
                                         a.run_dir, out.string()));
  wf::golden::io::write_track_csv(out, track);
  const auto& first = track.front();
  const auto& last = track.back();
  using wf::golden::units::kMmPerM;
  fmt::print("{} ({}): {} samples, {:.2f} s\n", a.method, a.arith, track.size(), last.t_s - first.t_s);
  fmt::print("  start  [{:.2f}, {:.2f}, {:.2f}] mm\n", first.p_m.x() * kMmPerM, first.p_m.y() * kMmPerM,
             first.p_m.z() * kMmPerM);
  fmt::print("  end    [{:.2f}, {:.2f}, {:.2f}] mm\n", last.p_m.x() * kMmPerM, last.p_m.y() * kMmPerM,
             last.p_m.z() * kMmPerM);
  fmt::print("  path length {:.2f} mm, net displacement {:.2f} mm\n", track_length_m(track) * kMmPerM,
             (last.p_m - first.p_m).norm() * kMmPerM);
  for (const auto& note : notes) fmt::print("  {}\n", note);
  fmt::print("  wrote {}\n", out.string());
}

void setup_localize(CLI::App& app) {
  auto args = std::make_shared<LocalizeArgs>();
  auto* sub = app.add_subcommand("localize", "Localize the capsule in a run directory with one method");
  sub->add_option("run_dir", args->run_dir, "Run directory (from `wcefuse simulate`, or a thesis-layout "
                                            "capsule.csv / belt.csv alone)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--method,-m", args->method, "Method: odometry-imu, magnetic, magnetofuse, odometry-mag, ...")
      ->required();
  sub->add_option("--arith", args->arith, "Arithmetic: float (golden), fixed (bit-accurate model), rtl")
      ->check(CLI::IsMember({"float", "fixed", "rtl"}));
  wf::cli::add_config_option(*sub, args->config);
  wf::cli::add_calibration_option(*sub, args->calibration);
  wf::cli::add_any_device_flag(*sub, args->any_device);
  sub->add_option("-o,--output", args->output, "Track file (default RUN_DIR/track_<method>_<arith>.csv)");
  wf::cli::add_quiet_flag(*sub, args->quiet);
  wf::cli::add_no_verify_flag(*sub, args->no_verify);
  sub->callback([args] { run_localize(*args); });
}

}  // namespace

WF_CLI_COMMAND("localize", setup_localize);
