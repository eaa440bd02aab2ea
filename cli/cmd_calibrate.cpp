// `wcefuse calibrate RUN_DIR -o calibration.toml`: magnetometer ellipsoid fit (eq 3.3), gyro bias and scale, the
// belt's soft iron (eq 5.10) and offset equalizer from a calibration run (scenario calib_rotation), written with
// the run's device seed.
#include "cli/command.hpp"
#include "cli/run_input.hpp"
#include "golden/common/config/load.hpp"
#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/run_dir.hpp"
#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/method1/gyro_calibration.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

namespace {

struct CalibrateArgs {
  std::string run_dir;
  std::string output = "calibration.toml";
  std::string config;
  double field_uT = 0.0;
  std::size_t belt_samples = 50;
  bool no_belt_soft_iron = false;
  bool no_gyro_scale = false;
  bool accel_matrix = false;
  bool no_verify = false;
};

void run_calibrate(const CalibrateArgs& a) {
  const wf::golden::Config config = wf::cli::load_cli_config(a.config, "");
  wf::golden::RunData run = wf::cli::read_cli_run(a.run_dir, config, !a.no_verify);
  if (run.capsule.empty() && run.belt.empty())
    throw wf::cli::UserError(a.run_dir + ": no capsule.csv or belt.csv to calibrate from");
  if (a.belt_samples == 0) run.belt.clear();
  wf::golden::method1::EllipsoidFit fit;
  wf::golden::CalibrationConfig cal = wf::golden::method1::calibrate_run(run, a.field_uT, &fit);
  // The corrections belong to the run's devices: the file names them, and localize refuses it on another device.
  cal.device_seed = wf::cli::run_device_seed(a.run_dir);
  // By default the calibration is one the chip can run too (`--arith fixed`, `rtl`), so that float and
  // chip localize from the same calibrated inputs.
  if (!a.accel_matrix) wf::golden::method1::accel_offset_only(cal);
  // The gyro scale is fitted against the attitude the calibrated accelerometer and magnetometer give.
  wf::golden::method1::GyroScaleFit gyro_fit;
  if (!a.no_gyro_scale && !run.capsule.empty())
    gyro_fit = wf::golden::method1::calibrate_gyro_scale(run, config, cal);
  std::vector<wf::golden::method1::EllipsoidFit> belt_fits;
  const bool belt_soft_iron = a.belt_samples > 0 && !a.no_belt_soft_iron &&
                              wf::golden::method1::fit_belt_soft_iron(run.belt, a.field_uT, cal, &belt_fits);
  // The equalizer zeroes what the corrected sensors read at rest, so it is taken after the soft iron.
  cal.belt_offsets_uT.clear();
  if (a.belt_samples > 0)
    cal.belt_offsets_uT = wf::golden::method1::belt_offset_equalizer(
        wf::golden::method1::calibrated_belt(run.belt, cal), a.belt_samples);

  wf::golden::io::write_file_atomic(a.output, wf::golden::calibration_to_toml(cal));
  if (cal.device_seed)
    fmt::print("device seed {} (run '{}', seed {}): the file calibrates that device only\n",
               *cal.device_seed, run.scenario_name, run.seed);
  else
    fmt::print("device: not recorded (no meta.json in {}): the file names no device and applies to any run\n",
               a.run_dir);

  if (!run.capsule.empty()) {
    if (fit.ok) {
      fmt::print("IMU magnetometer (eq 3.3), {} samples: |corrected| = {:.3f} uT, RMS residual {:.3f} uT\n",
                 run.capsule.size(), fit.radius, fit.rms_residual);
      for (int r = 0; r < 3; ++r)
        fmt::print("  S[{}] = [{:9.6f} {:9.6f} {:9.6f}]   b[{}] = {:9.3f} uT\n", r, fit.S(r, 0), fit.S(r, 1),
                   fit.S(r, 2), r, fit.b(r));
    } else {
      fmt::print("IMU magnetometer: the samples do not span an ellipsoid (is it a rotation sweep?); "
                 "S = identity, b = 0 written\n");
    }
    fmt::print("gyro bias [{:.4f}, {:.4f}, {:.4f}] deg/s\n", cal.imu_gyro_bias_dps[0], cal.imu_gyro_bias_dps[1],
               cal.imu_gyro_bias_dps[2]);
    if (gyro_fit.ok) {
      fmt::print("gyro scale [{:.5f}, {:.5f}, {:.5f}] from {:.0f} deg turned, {} reference attitudes, RMS residual "
                 "tilt {:.3f} deg, yaw {:.3f} deg\n",
                 cal.imu_gyro_scale[0], cal.imu_gyro_scale[1], cal.imu_gyro_scale[2], gyro_fit.rotation_deg,
                 gyro_fit.compared, gyro_fit.rms_tilt_residual_deg, gyro_fit.rms_yaw_residual_deg);
    } else if (!a.no_gyro_scale) {
      fmt::print("gyro scale: not observable ({:.0f} deg turned, {} reference attitudes; a rotation sweep with a "
                 "usable magnetometer is needed); 1 written\n",
                 gyro_fit.rotation_deg, gyro_fit.compared);
    }
  }
  if (belt_soft_iron) {
    double worst_residual = 0.0;
    double gain_lo = belt_fits.front().S(0, 0);
    double gain_hi = gain_lo;
    for (const auto& f : belt_fits) {
      worst_residual = std::max(worst_residual, f.rms_residual);
      for (int k = 0; k < 3; ++k) {
        gain_lo = std::min(gain_lo, f.S(k, k));
        gain_hi = std::max(gain_hi, f.S(k, k));
      }
    }
    fmt::print("belt soft iron (eq 5.10): {} sensors, |corrected| = {:.3f} uT, RMS residual <= {:.3f} uT, "
               "S diagonal {:.4f} .. {:.4f}\n",
               belt_fits.size(), belt_fits.front().radius, worst_residual, gain_lo, gain_hi);
  } else if (a.belt_samples > 0 && !a.no_belt_soft_iron && !run.belt.empty()) {
    fmt::print("belt soft iron: the belt samples do not span an ellipsoid per sensor (was the belt turned?); "
               "none written\n");
  }
  if (!cal.belt_offsets_uT.empty())
    fmt::print("belt offset equalizer: {} sensors from {} samples\n", cal.belt_offsets_uT.size(),
               std::min(a.belt_samples, run.belt.size()));
  fmt::print("wrote {}\n", a.output);
}

void setup_calibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* sub = app.add_subcommand("calibrate", "Fit magnetometer S and b (eq 3.3), gyro bias and scale, belt soft iron and offsets");
  sub->add_option("run_dir", args->run_dir, "Run directory of a calibration run (calib_rotation)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("-o,--output", args->output, "Calibration file to write (TOML, [calibration])");
  wf::cli::add_config_option(*sub, args->config);
  sub->add_option("--field-uT", args->field_uT,
                  "Local geomagnetic magnitude, uT: scales S so |corrected| equals it (default: det S = 1)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--belt-samples", args->belt_samples,
                  "Belt samples (no magnet near) for the offset equalizer; 0 = none")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-gyro-scale", args->no_gyro_scale,
                "Do not fit the gyroscope's per-axis scale (default: fitted on the rotation, 1 when not observable)");
  sub->add_flag("--accel-matrix", args->accel_matrix,
                "Write the accelerometer's full ellipsoid fit (S and b; float arithmetic only: the chip applies an "
                "offset, so `--arith fixed` refuses it). Default: the offset that centres the fit, S = identity");
  sub->add_flag("--no-belt-soft-iron", args->no_belt_soft_iron,
                "Do not fit the belt magnetometers' S and b (eq 5.10; default: fitted when the belt was turned)");
  wf::cli::add_no_verify_flag(*sub, args->no_verify);
  sub->callback([args] { run_calibrate(*args); });
}

}  // namespace

WF_CLI_COMMAND("calibrate", setup_calibrate);
