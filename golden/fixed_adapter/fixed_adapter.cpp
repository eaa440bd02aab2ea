// Run data <-> chip I/O records, registers from the configuration, and the fixed-point localizers.
#include "golden/fixed_adapter/fixed_adapter.hpp"

#include "golden/algorithms/fusion/register.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/magnetic/tracker.hpp"
#include "golden/algorithms/method1/heading.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/algorithms/method1/vector_ops.hpp"
#include "model/formats/cast.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace wf::golden::fixed {

namespace {

using model::Reg;
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMPerCm = 0.01;
constexpr double kMPerMm = 0.001;
constexpr double kUtPerT = 1e6;
/// x-io Fusion restarts above this fraction of the gyro full scale (golden hardware AHRS).
constexpr double kGyroRangeMargin = 0.98;
/// Threshold register value that never rejects (|half feedback|^2 <= 1).
constexpr double kNeverReject = 1.5;

bool put(model::Datapath& chip, Reg r, double v) { return chip.write_reg_real(r, v); }

Reg reg_at(Reg first, int k) { return static_cast<Reg>(static_cast<int>(first) + k); }

double rejection(double deg) {
  if (deg <= 0.0) return kNeverReject;
  const double h = 0.5 * std::sin(deg * kDegToRad);
  return h * h;
}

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

model::Trace empty_trace(const model::Datapath& chip, const std::string& method) {
  model::Trace t;
  t.meta = {{"model", "wcefuse fixed datapath"}, {"method", method}};
  for (int k = 0; k < model::kRegCount; ++k) t.regs[k] = chip.regs().get(static_cast<Reg>(k));
  return t;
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

bool configure_chip(model::Datapath& chip, const Config& c, const ImuScale& imu, ChipMethod method) {
  if (c.odometry.combine != "mean")
    throw std::invalid_argument("the chip combines cameras by their mean; [odometry] combine = '" + c.odometry.combine + "'");
  if (method == ChipMethod::kOdometryImu && c.ahrs.algorithm != "hardware")
    throw std::invalid_argument("the chip runs the hardware AHRS; [ahrs] algorithm = '" + c.ahrs.algorithm + "'");
  if (c.capsule.optic_sensor_num > model::kCameras)
    throw std::invalid_argument("the chip has " + std::to_string(model::kCameras) + " camera inputs");
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    const auto& a = c.capsule.imu_long_axis;
    if (a[static_cast<std::size_t>(i)] == 1.0 && a[0] + a[1] + a[2] == 1.0) axis = i;
  }
  if (axis < 0) throw std::invalid_argument("the chip needs [capsule] imu_long_axis = +x, +y or +z");

  const double dt = c.capsule.sample_period_s;
  const double gyro_lsb = imu.gyro_radps_per_lsb;
  const double mag_uT_per_lsb = imu.mag_T_per_lsb * kUtPerT;
  bool clamped = false;
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    clamped |= put(chip, reg_at(Reg::AccOffX, i), 0.0);
    clamped |= put(chip, reg_at(Reg::GyroOffX, i), c.calibration.imu_gyro_bias_dps[ui] * kDegToRad / gyro_lsb);
    clamped |= put(chip, reg_at(Reg::MagOffX, i), c.calibration.imu_mag_b_uT[ui] / mag_uT_per_lsb);
    for (int j = 0; j < 3; ++j)
      clamped |= put(chip, reg_at(Reg::MagS00, 3 * i + j), c.calibration.imu_mag_s[ui][static_cast<std::size_t>(j)]);
  }
  const auto& a = c.ahrs;
  const double init = std::max(a.initial_gain, a.gain);
  clamped |= put(chip, Reg::GyroScaleR, 0.5 * gyro_lsb * dt);
  clamped |= put(chip, Reg::GyroRange,
                 a.gyroscope_range_dps > 0.0 ? kGyroRangeMargin * a.gyroscope_range_dps * kDegToRad / gyro_lsb : 1e30);
  clamped |= put(chip, Reg::Gain, a.gain * dt);
  clamped |= put(chip, Reg::GainInit, init * dt);
  clamped |= put(chip, Reg::GainStep,
                 a.initialisation_period_s > 0.0 ? (init - a.gain) / a.initialisation_period_s * dt * dt : 1e30);
  clamped |= put(chip, Reg::AccReject, rejection(a.acceleration_rejection_deg));
  clamped |= put(chip, Reg::MagReject, rejection(a.magnetic_rejection_deg));
  clamped |= put(chip, Reg::RecoveryPeriod, dt > 0.0 ? std::round(a.recovery_trigger_period_s / dt) : 0.0);
  clamped |= put(chip, Reg::SqualMin, c.odometry.min_squal);
  clamped |= put(chip, Reg::CamMask, (1 << model::kCameras) - 1);
  clamped |= put(chip, Reg::HeadingAxis, axis);
  clamped |= put(chip, Reg::DirSource, method == ChipMethod::kOdometryImu ? 0 : 1);
  clamped |= put(chip, Reg::FuseEnable,
                 method == ChipMethod::kOdometryImu ? 0 : (method == ChipMethod::kOdometryMag ? 2 : 1));
  const double m_per_count = c.fusion.dx_coef * kMPerCm;
  clamped |= put(chip, Reg::DxCoefR, m_per_count);
  clamped |= put(chip, Reg::AlphaMin, c.fusion.alpha_min);
  clamped |= put(chip, Reg::AlphaMax, c.fusion.alpha_max);
  clamped |= put(chip, Reg::AlphaSlopeR,
                 c.fusion.disp_alpha_max > 0.0 ? (c.fusion.alpha_max - c.fusion.alpha_min) /
                                                     (c.fusion.disp_alpha_max * m_per_count)
                                               : 1e30);
  for (int i = 0; i < 3; ++i) clamped |= put(chip, reg_at(Reg::StartX, i), 0.0);  // host adds P_0 and yaw
  chip.reset_state();
  return clamped;
}

model::ChipInput chip_input(const CapsuleSample& s) {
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

model::ChipInput chip_input(const std::vector<CameraReport>& cameras, const fusion::MagFix* fix) {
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

FixedRun run_fixed_method1(const RunData& run, const Config& config) {
  model::Datapath chip;
  configure_chip(chip, config, run.imu_scale, ChipMethod::kOdometryImu);
  FixedRun out;
  out.trace = empty_trace(chip, "odometry-imu");
  const auto readings = method1::calibrated_readings(run, config);  // times of the delivered rows
  const method1::Quaternion frame =
      method1::axis_angle(Vec3::UnitZ(), config.odometry.frame_yaw_deg * kDegToRad);
  const Vec3 start = Vec3(config.odometry.start_position_mm[0], config.odometry.start_position_mm[1],
                          config.odometry.start_position_mm[2]) * kMPerMm;
  std::size_t row = 0;
  for (const CapsuleSample& s : run.capsule) {
    model::ChipRecord rec;
    rec.in = chip_input(s);
    rec.out = chip.step(rec.in);
    out.trace.records.push_back(rec);
    if (!s.delivered || row >= readings.size()) continue;
    TrackSample t;
    t.t_s = readings[row++].t_s;
    t.p_m = start + method1::rotate(frame, pos_of(rec.out));
    t.heading = method1::rotate(frame, heading_of(rec.out));
    out.track.push_back(t);
    out.row_record.push_back(out.trace.records.size() - 1);
  }
  return out;
}

FixedRun run_fixed_method2(const std::vector<BeltSample>& belt, const std::vector<fusion::MagFix>& fixes,
                           const std::vector<std::size_t>& available_at, const Config& config, const ImuScale& imu,
                           ChipMethod method) {
  if (fixes.size() != available_at.size()) throw std::invalid_argument("fixes/available_at sizes differ");
  model::Datapath chip;
  configure_chip(chip, config, imu, method);
  FixedRun out;
  out.trace = empty_trace(chip, method_name(method));
  const double m_per_count = config.fusion.dx_coef * kMPerCm;
  const int min_squal = config.odometry.min_squal;
  std::size_t next = 0;
  std::optional<fusion::MagFix> latest;  // host side: newest fix aged by odometry (float MagnetOFuse)
  for (std::size_t k = 0; k < belt.size(); ++k) {
    const double counts = fusion::axial_counts(belt[k].cameras, min_squal);
    if (latest) latest->p_m += counts * m_per_count * latest->h;
    while (next < fixes.size() && available_at[next] <= k) {
      fusion::MagFix f = fixes[next++];
      for (std::size_t j = k + 1; j-- > 0 && belt[j].t_s > f.t_s;)
        f.p_m += fusion::axial_counts(belt[j].cameras, min_squal) * m_per_count * f.h;
      latest = f;
    }
    model::ChipRecord rec;
    rec.in = chip_input(belt[k].cameras, latest ? &*latest : nullptr);
    rec.out = chip.step(rec.in);
    out.trace.records.push_back(rec);
    if (!latest) continue;  // no position before the first fix (as the float track)
    TrackSample t;
    t.t_s = belt[k].t_s;
    t.p_m = pos_of(rec.out);
    t.heading = latest->h;
    if (method == ChipMethod::kMagnetOFuse) t.alpha = real_of(rec.out.alpha, model::fmts::Alpha::info);
    out.track.push_back(t);
    out.row_record.push_back(out.trace.records.size() - 1);
  }
  return out;
}

FixedRun run_fixed(const RunData& run, const Config& config, ChipMethod method) {
  if (method == ChipMethod::kOdometryImu) return run_fixed_method1(run, config);
  const fusion::Method2Settings s = method2_settings_from(config);
  const std::vector<BeltSample> belt = equalized_belt(run.belt, config.calibration);
  const auto fixes = magnetic::localize_magnetic(belt, s.magnetic, nullptr);
  std::vector<fusion::MagFix> mf;
  std::vector<std::size_t> at;
  fusion::fixes_for_fusion(fixes, &mf, &at);
  return run_fixed_method2(belt, mf, at, config, run.imu_scale, method);
}

void register_fixed_localizers() {
  for (const ChipMethod m : {ChipMethod::kOdometryImu, ChipMethod::kOdometryMag, ChipMethod::kMagnetOFuse}) {
    register_localizer(
        method_name(m), "fixed",
        [m](const RunData& run, const Config& config, const LocalizeOptions&) {
          return run_fixed(run, config, m).track;
        },
        "bit-accurate fixed-point chip model (model/datapath) of " + method_name(m));
  }
}

}  // namespace wf::golden::fixed
