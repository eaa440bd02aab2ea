// Run data <-> chip I/O records, registers from golden's derived settings, and the fixed-point localizers.
#include "host/chip_driver/chip_driver.hpp"

#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "golden/algorithms/method1/hardware_ahrs.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/algorithms/method1/output_frame.hpp"
#include "golden/common/records/units.hpp"
#include "model/formats/cast.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace wf::host {

namespace {

using golden::Vec3;
using model::Reg;
namespace method1 = golden::method1;
namespace fusion = golden::fusion;

/// Register value meaning "never" for thresholds the float model sets to infinity; writing it clamps
/// to the register's legal maximum (docs/model.md, "Registers").
constexpr double kNever = 1e30;
/// Threshold register value that never rejects (|half feedback|^2 <= 1 < this).
constexpr double kNeverReject = 1.5;

bool put(Chip& chip, Reg r, double v) { return chip.write_reg_real(r, v); }

/// The chip of one run: `make_chip`'s, or a view of `dp` when none is given.
std::unique_ptr<Chip> run_chip(const ChipMaker& make_chip, model::Datapath& dp) {
  return make_chip ? make_chip() : std::make_unique<ModelChip>(dp);
}

double reg_real(const model::Datapath& chip, Reg r) {
  return model::to_real(chip.regs().get(r), *model::kRegs[static_cast<int>(r)].format);
}

Reg reg_at(Reg first, int k) { return static_cast<Reg>(static_cast<int>(first) + k); }

double finite_or(double v, double never) { return std::isfinite(v) ? v : never; }

std::int64_t raw_of(double v, const model::FormatInfo& f) {
  bool clipped = false;
  return model::to_raw(v, f, clipped);
}

double real_of(std::int64_t raw, const model::FormatInfo& f) { return model::to_real(raw, f); }

Vec3 pos_of(const model::ChipOutput& o) {
  return {real_of(o.pos[0], model::fmts::Pos::info), real_of(o.pos[1], model::fmts::Pos::info),
          real_of(o.pos[2], model::fmts::Pos::info)};
}

Vec3 heading_of(const model::ChipOutput& o) {
  return {real_of(o.heading[0], model::fmts::Heading::info), real_of(o.heading[1], model::fmts::Heading::info),
          real_of(o.heading[2], model::fmts::Heading::info)};
}

model::Trace empty_trace(Chip& chip, const std::string& method) {
  model::Trace t;
  t.meta = {{"model", "wcefuse fixed datapath"}, {"method", method}};
  t.regs = chip.regs();
  return t;
}

/// The accelerometer matrix as a scalar gain (only the direction reaches the AHRS); throws when the
/// matrix is not a positive multiple of the identity, which the chip's offset-only accelerometer
/// calibration cannot apply.
double accel_gain(const Eigen::Matrix3d& s) {
  const double g = s(0, 0);
  if (!(g > 0.0) || !(s - g * Eigen::Matrix3d::Identity()).isZero(0.0))
    throw std::invalid_argument(
        "the chip calibrates the accelerometer by an offset only: [calibration] imu_accel_s must be a positive "
        "multiple of the identity");
  return g;
}

/// The chip's long-axis selector (0 x, 1 y, 2 z) for [capsule] imu_long_axis.
int heading_axis(const golden::Triple& a) {
  for (int i = 0; i < 3; ++i)
    if (a[static_cast<std::size_t>(i)] == 1.0 && a[0] + a[1] + a[2] == 1.0) return i;
  throw std::invalid_argument("the chip needs [capsule] imu_long_axis = +x, +y or +z");
}

}  // namespace

ChipMethod parse_chip_method(const std::string& name) {
  if (name == "odometry-imu") return ChipMethod::kOdometryImu;
  if (name == "odometry-mag") return ChipMethod::kOdometryMag;
  if (name == "magnetofuse") return ChipMethod::kMagnetOFuse;
  throw std::invalid_argument("the chip runs odometry-imu, odometry-mag or magnetofuse, not '" + name + "'");
}

std::string method_name(ChipMethod m) {
  switch (m) {
    case ChipMethod::kOdometryImu: return "odometry-imu";
    case ChipMethod::kOdometryMag: return "odometry-mag";
    default: return "magnetofuse";
  }
}

bool configure_chip(model::Datapath& chip, const golden::Config& c, const golden::ImuScale& imu,
                    const method1::ImuCalibration& cal, ChipMethod method) {
  ModelChip model_chip(chip);
  return configure_chip(model_chip, c, imu, cal, method);
}

bool configure_chip(Chip& chip, const golden::Config& c, const golden::ImuScale& imu,
                    const method1::ImuCalibration& cal, ChipMethod method) {
  if (c.odometry.combine != "mean")
    throw std::invalid_argument("the chip combines cameras by their mean; [odometry] combine = '" + c.odometry.combine + "'");
  if (method == ChipMethod::kOdometryImu && c.ahrs.algorithm != "hardware")
    throw std::invalid_argument("the chip runs the hardware AHRS; [ahrs] algorithm = '" + c.ahrs.algorithm + "'");
  if (c.capsule.optic_sensor_num > model::kCameras)
    throw std::invalid_argument("the chip has " + std::to_string(model::kCameras) + " camera inputs");
  const int axis = heading_axis(c.capsule.imu_long_axis);

  const double dt = c.capsule.sample_period_s;
  const double gyro_lsb = imu.gyro_radps_per_lsb;
  const double mag_uT_per_lsb = imu.mag_T_per_lsb * golden::units::kUtPerT;
  const double accel_lsb = accel_gain(cal.accel_s) * imu.accel_mps2_per_lsb;
  bool clamped = false;
  for (int i = 0; i < 3; ++i) {
    // S raw*lsb + b = lsb (raw - offset) with offset = -b / lsb; the AHRS uses the direction only.
    clamped |= put(chip, reg_at(Reg::AccOffX, i), -cal.accel_b_mps2[i] / accel_lsb);
    clamped |= put(chip, reg_at(Reg::GyroOffX, i), cal.gyro_bias_radps[i] / gyro_lsb);
    clamped |= put(chip, reg_at(Reg::MagOffX, i), cal.mag_b_uT[i] / mag_uT_per_lsb);
    for (int j = 0; j < 3; ++j) clamped |= put(chip, reg_at(Reg::MagS00, 3 * i + j), cal.mag_s(i, j));
  }
  clamped |= put(chip, Reg::MagClip, cal.mag_clip_code);

  // The AHRS constants exactly as the float filter derives them, turned into per-sample register values.
  const method1::HardwareAhrsConstants k = method1::HardwareAhrs(method1::hardware_ahrs_settings(c)).constants();
  for (int i = 0; i < 3; ++i)
    clamped |= put(chip, reg_at(Reg::GyroScaleX, i), 0.5 * gyro_lsb * dt * cal.gyro_scale[i]);
  clamped |= put(chip, Reg::GyroRange, finite_or(k.gyroscope_limit_radps / gyro_lsb, kNever));
  clamped |= put(chip, Reg::Gain, k.gain * dt);
  clamped |= put(chip, Reg::GainInit, k.initial_gain * dt);
  clamped |= put(chip, Reg::GainStep, finite_or(k.ramp_rate_per_s * dt * dt, kNever));
  clamped |= put(chip, Reg::AccReject, finite_or(k.acceleration_rejection, kNeverReject));
  clamped |= put(chip, Reg::MagReject, finite_or(k.magnetic_rejection, kNeverReject));
  clamped |= put(chip, Reg::RecoveryPeriod, k.recovery_trigger_period);

  clamped |= put(chip, Reg::SqualMin, c.odometry.min_squal);
  clamped |= put(chip, Reg::CamMask, (1 << model::kCameras) - 1);
  clamped |= put(chip, Reg::HeadingAxis, axis);
  clamped |= put(chip, Reg::DirSource, method == ChipMethod::kOdometryImu ? 0 : 1);
  clamped |= put(chip, Reg::FuseEnable,
                 method == ChipMethod::kOdometryImu ? 0 : (method == ChipMethod::kOdometryMag ? 2 : 1));

  const fusion::MagnetOFuseSettings f = golden::method2_settings_from(c).fusion;
  const double m_per_count = method1::metres_per_count(c);
  clamped |= put(chip, Reg::DxCoefR, m_per_count);
  clamped |= put(chip, Reg::AlphaMin, f.alpha_min);
  clamped |= put(chip, Reg::AlphaMax, f.alpha_max);
  clamped |= put(chip, Reg::AlphaSlopeR,
                 f.disp_alpha_max > 0.0 ? (f.alpha_max - f.alpha_min) / (f.disp_alpha_max * m_per_count) : kNever);
  for (int i = 0; i < 3; ++i) clamped |= put(chip, reg_at(Reg::StartX, i), 0.0);  // the host applies the output frame
  chip.reset_state();
  return clamped;
}

method1::ImuCalibration programmed_calibration(const model::Datapath& chip, const golden::ImuScale& imu,
                                               double sample_period_s, method1::ImuCalibration cal) {
  const double accel_lsb = accel_gain(cal.accel_s) * imu.accel_mps2_per_lsb;
  const double mag_uT_per_lsb = imu.mag_T_per_lsb * golden::units::kUtPerT;
  for (int i = 0; i < 3; ++i) {
    cal.accel_b_mps2[i] = -reg_real(chip, reg_at(Reg::AccOffX, i)) * accel_lsb;
    cal.gyro_bias_radps[i] = reg_real(chip, reg_at(Reg::GyroOffX, i)) * imu.gyro_radps_per_lsb;
    cal.mag_b_uT[i] = reg_real(chip, reg_at(Reg::MagOffX, i)) * mag_uT_per_lsb;
    cal.gyro_scale[i] = reg_real(chip, reg_at(Reg::GyroScaleX, i)) / (0.5 * imu.gyro_radps_per_lsb * sample_period_s);
    for (int j = 0; j < 3; ++j) cal.mag_s(i, j) = reg_real(chip, reg_at(Reg::MagS00, 3 * i + j));
  }
  cal.mag_clip_code = static_cast<int>(chip.regs().get(Reg::MagClip));
  return cal;
}

model::ChipInput chip_input(const golden::CapsuleSample& s) {
  model::ChipInput in;
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    in.accel[ui] = s.accel[ui];
    in.gyro[ui] = s.gyro[ui];
    in.mag[ui] = s.mag[ui];
  }
  for (std::size_t k = 0; k < s.cameras.size() && k < model::kCameras; ++k)
    in.cam[k] = {s.cameras[k].dx, s.cameras[k].dy, s.cameras[k].squal};
  return in;
}

model::ChipInput chip_input(const std::vector<golden::CameraReport>& cameras, const fusion::MagFix* fix) {
  model::ChipInput in;
  for (std::size_t k = 0; k < cameras.size() && k < model::kCameras; ++k)
    in.cam[k] = {cameras[k].dx, cameras[k].dy, cameras[k].squal};
  if (fix) {
    in.fix_valid = 1;
    for (int i = 0; i < 3; ++i) {
      in.fix_pos[static_cast<std::size_t>(i)] = raw_of(fix->p_m[i], model::fmts::FixPos::info);
      in.fix_moment[static_cast<std::size_t>(i)] = raw_of(fix->h[i], model::fmts::FixMoment::info);
    }
  }
  return in;
}

FixedRun run_fixed_method1(const golden::RunData& run, const golden::Config& config, const ChipMaker& make_chip) {
  return run_fixed_method1(run, config, method1::host_calibration(run, config), make_chip);
}

FixedRun run_fixed_method1(const golden::RunData& run, const golden::Config& config,
                           const method1::ImuCalibration& cal, const ChipMaker& make_chip) {
  model::Datapath dp;
  const std::unique_ptr<Chip> owned = run_chip(make_chip, dp);
  Chip& chip = *owned;
  configure_chip(chip, config, run.imu_scale, cal, ChipMethod::kOdometryImu);
  FixedRun out;
  out.trace = empty_trace(chip, "odometry-imu");
  out.trace.records.reserve(run.capsule.size());
  const std::vector<double> t = method1::delivered_times(run);  // the float method's row times
  std::vector<Vec3> headings;
  std::vector<Vec3> positions;
  headings.reserve(t.size());
  positions.reserve(t.size());
  for (const golden::CapsuleSample& s : run.capsule) {
    model::ChipRecord rec;
    rec.in = chip_input(s);
    rec.out = chip.step(rec.in);
    out.trace.records.push_back(rec);
    if (!s.delivered) continue;
    headings.push_back(heading_of(rec.out));
    positions.push_back(pos_of(rec.out));
    out.row_record.push_back(out.trace.records.size() - 1);
  }
  const method1::OutputFrame frame = method1::output_frame(t, headings, config);
  out.track.resize(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    out.track[i].t_s = t[i];
    out.track[i].p_m = frame.position(positions[i]);
    out.track[i].heading = frame.heading(headings[i]);
  }
  return out;
}

Method2Stream::Method2Stream(const std::vector<golden::BeltSample>& belt, const std::vector<fusion::MagFix>& fixes,
                             const std::vector<std::size_t>& available_at, const golden::Config& config,
                             const golden::ImuScale& imu, ChipMethod method, const ChipMaker& make_chip)
    : belt_(belt),
      method_(method),
      chip_(run_chip(make_chip, dp_)),
      aged_(belt, fixes, available_at, golden::method2_settings_from(config).fusion) {
  configure_chip(*chip_, config, imu, method1::configured_calibration(config, imu), method);
  out_.trace = empty_trace(*chip_, method_name(method));
  out_.trace.records.reserve(belt.size());
}

std::optional<golden::TrackSample> Method2Stream::step(std::size_t k) {
  const std::optional<fusion::MagFix>& latest = aged_.advance(k);
  model::ChipRecord rec;
  rec.in = chip_input(belt_[k].cameras, latest ? &*latest : nullptr);
  rec.out = chip_->step(rec.in);
  out_.trace.records.push_back(rec);
  if (!latest) return std::nullopt;  // no position before the first fix (as the float track)
  golden::TrackSample t;
  t.t_s = belt_[k].t_s;
  t.p_m = pos_of(rec.out);
  t.heading = latest->h;
  if (method_ == ChipMethod::kMagnetOFuse) t.alpha = real_of(rec.out.alpha, model::fmts::Alpha::info);
  out_.track.push_back(t);
  out_.row_record.push_back(out_.trace.records.size() - 1);
  return t;
}

FixedRun run_fixed_method2(const std::vector<golden::BeltSample>& belt, const std::vector<fusion::MagFix>& fixes,
                           const std::vector<std::size_t>& available_at, const golden::Config& config,
                           const golden::ImuScale& imu, ChipMethod method, const ChipMaker& make_chip) {
  Method2Stream stream(belt, fixes, available_at, config, imu, method, make_chip);
  for (std::size_t k = 0; k < belt.size(); ++k) stream.step(k);
  FixedRun out = stream.take();
  return out;
}

FixedRun run_fixed(const golden::RunData& run, const golden::Config& config, ChipMethod method,
                   const ChipMaker& make_chip) {
  if (method == ChipMethod::kOdometryImu) return run_fixed_method1(run, config, make_chip);
  const fusion::Method2Settings s = golden::method2_settings_from(config);
  const std::vector<golden::BeltSample> belt = golden::method1::calibrated_belt(run.belt, config.calibration);
  const auto fixes = golden::magnetic::localize_magnetic(belt, s.magnetic, nullptr);
  std::vector<fusion::MagFix> mf;
  std::vector<std::size_t> at;
  fusion::fixes_for_fusion(fixes, &mf, &at);
  return run_fixed_method2(belt, mf, at, config, run.imu_scale, method, make_chip);
}

method1::MagneticRejectionCount magnetic_rejection_count(const model::Trace& trace) {
  method1::MagneticRejectionCount count;
  for (const auto& rec : trace.records)
    count.add((rec.out.flags & model::live::MagIgnored) != 0, (rec.out.flags & model::live::MagRecovery) != 0);
  return count;
}

void note_magnetic_rejection(const FixedRun& run, ChipMethod method, const golden::Config& config,
                             const golden::LocalizeOptions& options) {
  if (options.notes == nullptr || method != ChipMethod::kOdometryImu) return;
  options.notes->push_back(
      method1::describe_magnetic_rejection(magnetic_rejection_count(run.trace), config.capsule.sample_period_s));
}

void register_fixed_localizers() {
  for (const ChipMethod m : {ChipMethod::kOdometryImu, ChipMethod::kOdometryMag, ChipMethod::kMagnetOFuse}) {
    golden::register_localizer(
        method_name(m), "fixed",
        [m](const golden::RunData& run, const golden::Config& config, const golden::LocalizeOptions& options) {
          FixedRun r = run_fixed(run, config, m);
          note_magnetic_rejection(r, m, config, options);
          return std::move(r.track);
        },
        "bit-accurate fixed-point chip model (model/datapath) of " + method_name(m));
  }
}

}  // namespace wf::host
