// Strict scenario loading: every key typed and range-checked, unknown keys rejected (docs/testbed.md).
#include "golden/testbed/scenario.hpp"
#include "golden/common/records/units.hpp"

#include "golden/testbed/toml_reader.hpp"

#include "golden/common/io/format_error.hpp"
#include "golden/common/io/limits.hpp"

#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace wf::golden {
namespace {

// The bounds of the validation tables below. Each read_* function is the table of one section: every
// key's range (numbers must be finite; integers within their type), then the rules between keys
// (TomlReader::order), every message "FILE:LINE: key 'section.key': what" (docs/testbed.md).
constexpr double kBig = 1e9;             // generic upper bound for positive quantities
constexpr double kMaxCoord = 100.0;      // m: scenario coordinates stay within +-100 m
constexpr double kMaxDuration = 1e6;     // s: about 11.6 days
constexpr double kMinSamples = 2.0;      // a run needs two samples for its times to increase
constexpr double kTimerWrapTicks = 65536.0;  // the capsule's 16-bit timer (capsule.csv columns A, B)

void read_info(TomlReader r, ScenarioInfo& info) {
  if (!r.has("name")) r.fail("name", "required key is missing");
  info.name = r.string("name", "");
  if (info.name.empty()) r.fail("name", "must not be empty");
  info.description = r.string("description", "");
  info.duration_s = r.required_number("duration_s", 0.02, kMaxDuration);
  info.sample_rate_hz = r.number("sample_rate_hz", info.sample_rate_hz, 1.0, 1000.0);
  info.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  if (r.has("device_seed"))
    info.device_seed = static_cast<std::uint64_t>(r.integer("device_seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  r.order(info.duration_s * info.sample_rate_hz >= kMinSamples, "sample_rate_hz", "duration_s",
          "must hold at least 2 samples at sample_rate_hz");
  r.finish();
}

void read_path(TomlReader r, PathSettings& p) {
  const std::string type = r.choice("type", "line", {"line", "polyline", "helix", "spline"});
  p.lumen_diameter_m = r.number("lumen_diameter_m", p.lumen_diameter_m, 0.005, 0.1);
  if (type == "line") {
    p.kind = PathKind::kLine;
    p.start_m = r.vec3("start_m", p.start_m, -kMaxCoord, kMaxCoord);
    p.direction = r.vec3("direction", p.direction, -kBig, kBig);
    if (p.direction.norm() < 1e-12) r.fail("direction", "must not be zero");
    p.length_m = r.required_number("length_m", 1e-6, kMaxCoord);
  } else if (type == "polyline" || type == "spline") {
    p.kind = type == "polyline" ? PathKind::kPolyline : PathKind::kSpline;
    if (!r.has("points_m")) r.fail("points_m", "required key is missing");
    p.points_m = r.vec3_list("points_m", {}, -kMaxCoord, kMaxCoord);
    if (p.points_m.size() < 2) r.fail("points_m", "needs at least 2 points");
    if (p.kind == PathKind::kPolyline) p.corner_radius_m = r.number("corner_radius_m", p.corner_radius_m, 0.0, kMaxCoord);
  } else {
    p.kind = PathKind::kHelix;
    p.center_m = r.vec3("center_m", p.center_m, -kMaxCoord, kMaxCoord);
    p.axis = r.vec3("axis", p.axis, -kBig, kBig);
    if (p.axis.norm() < 1e-12) r.fail("axis", "must not be zero");
    p.radius_m = r.number("radius_m", p.radius_m, 1e-4, kMaxCoord);
    p.pitch_m = r.number("pitch_m", p.pitch_m, -kMaxCoord, kMaxCoord);
    p.turns = r.number("turns", p.turns, 1e-3, 1e4);
    p.start_angle_rad = r.number("start_angle_deg", 0.0, -360.0, 360.0) * units::kDegToRad;
  }
  try {
    (void)make_path(p);
  } catch (const std::invalid_argument& e) {
    r.fail("type", std::string("invalid path: ") + e.what());
  }
  r.finish();
}

/// How the magnet sits in the capsule and how steadily the arm holds it (scenario [capsule] and the
/// testbed overlay).
void read_magnet_mount(TomlReader& r, CapsuleSettings& c) {
  c.holder.jitter_rms_m = r.number("holder_jitter_rms_m", c.holder.jitter_rms_m, 0.0, 0.01);
  c.holder.jitter_corr_s = r.number("holder_jitter_corr_s", c.holder.jitter_corr_s, 1e-3, 1e3);
  c.holder.backlash_m = r.number("holder_backlash_m", c.holder.backlash_m, 0.0, 0.01);
  c.holder.drag_max_m = r.number("holder_drag_max_m", c.holder.drag_max_m, 0.0, 0.01);
  c.holder.drag_speed_mps = r.number("holder_drag_speed_mps", c.holder.drag_speed_mps, 1e-4, 1.0);
  c.magnet_offset_rms_m = r.number("magnet_offset_rms_m", c.magnet_offset_rms_m, 0.0, 0.01);
  c.magnet_tilt_rms_rad =
      r.number("magnet_tilt_rms_deg", c.magnet_tilt_rms_rad / units::kDegToRad, 0.0, 45.0) * units::kDegToRad;
}

void read_capsule(TomlReader r, CapsuleSettings& c, double sample_rate_hz) {
  c.diameter_m = r.number("diameter_m", c.diameter_m, 0.005, 0.05);
  c.length_m = r.number("length_m", c.length_m, 0.005, 0.1);
  c.kind = r.choice("kind", "method2", {"method1", "method2"}) == "method1" ? CapsuleKind::kMethod1 : CapsuleKind::kMethod2;
  c.has_magnet = r.boolean("magnet", c.kind == CapsuleKind::kMethod2);
  r.order(!(c.kind == CapsuleKind::kMethod1 && c.has_magnet), "kind", "magnet",
          "a method1 capsule carries no magnet (its IMU magnetometer must stay usable)");
  c.magnet.diameter_m = r.number("magnet_diameter_m", c.magnet.diameter_m, 1e-4, 0.05);
  c.magnet.length_m = r.number("magnet_length_m", c.magnet.length_m, 1e-4, 0.1);
  c.magnet.remanence_T = r.number("remanence_T", c.magnet.remanence_T, 0.0, 2.0);
  c.start_arc_m = r.number("start_arc_m", c.start_arc_m, 0.0, kMaxCoord);
  c.roll0_rad = r.number("roll_deg", c.roll0_rad / units::kDegToRad, -360.0, 360.0) * units::kDegToRad;
  c.timer_hz = r.number("timer_hz", c.timer_hz, 1.0, 1e7);
  read_magnet_mount(r, c);
  r.order(!c.has_magnet || c.magnet.diameter_m <= c.diameter_m, "diameter_m", "magnet_diameter_m",
          "the magnet must fit in the capsule (<= diameter_m)");
  r.order(!c.has_magnet || c.magnet.length_m <= c.length_m, "length_m", "magnet_length_m",
          "the magnet must fit in the capsule (<= length_m)");
  // capsule.csv's time is this 16-bit timer: it must advance between two samples and wrap at most once.
  const double ticks = c.timer_hz / sample_rate_hz;
  if (!(ticks >= 1.0 && ticks < kTimerWrapTicks - 1.0)) {
    r.fail("timer_hz", "must give 1 to 65534 timer ticks per sample at [scenario] sample_rate_hz (capsule.csv's "
                       "16-bit timer is its time column); this gives " + std::to_string(ticks));
  }
  r.finish();
}

/// The keys `<name>_min<unit>` and `<name>_max<unit>`, each in [lo, hi], with min <= max.
UniformRange read_range(TomlReader& r, const std::string& name, const std::string& unit, UniformRange def,
                        double lo, double hi) {
  const std::string min_key = name + "_min" + unit;
  const std::string max_key = name + "_max" + unit;
  UniformRange out;
  out.lo = r.number(min_key, def.lo, lo, hi);
  out.hi = r.number(max_key, def.hi, lo, hi);
  r.order(out.lo <= out.hi, min_key, max_key, min_key + " must be <= " + max_key);
  return out;
}

MotionSegment read_segment(TomlReader r) {
  MotionSegment m;
  const std::string type =
      r.choice("type", "", {"stationary", "constant", "peristalsis", "surge", "scripted", "bursts"});
  m.roll_rate_rad_s = r.number("roll_rate_dps", 0.0, -3600.0, 3600.0) * units::kDegToRad;
  m.squeeze = r.boolean("squeeze", type == "peristalsis" || type == "surge");
  const auto speed = [&] { m.speed_mps = r.number("speed_mps", m.speed_mps, 1e-6, 10.0); };
  const auto ramp = [&] { m.ramp_s = r.number("ramp_s", m.ramp_s, 0.0, 1e3); };
  const auto rest = [&] { m.rest_s = r.number("rest_s", 0.0, 0.0, kMaxDuration); };
  if (type == "stationary") {
    m.kind = MotionKind::kStationary;
    m.duration_s = r.required_number("duration_s", 0.0, kMaxDuration);
  } else if (type == "constant") {
    m.kind = MotionKind::kConstant;
    m.distance_m = r.required_number("distance_m", -kMaxCoord, kMaxCoord);
    speed();
    ramp();
    rest();
  } else if (type == "peristalsis") {
    m.kind = MotionKind::kPeristalsis;
    m.distance_m = r.required_number("forward_m", 0.0, kMaxCoord);
    m.back_m = r.required_number("back_m", 0.0, kMaxCoord);
    m.cycles = static_cast<int>(r.integer("cycles", 1, 1, 100000));
    speed();
    ramp();
    rest();
  } else if (type == "surge") {
    m.kind = MotionKind::kSurge;
    m.distance_m = r.required_number("distance_m", -kMaxCoord, kMaxCoord);
    m.cycles = static_cast<int>(r.integer("count", 1, 1, 100000));
    m.speed_mps = 0.05;
    m.ramp_s = 0.05;
    speed();
    ramp();
    rest();
  } else if (type == "scripted") {
    m.kind = MotionKind::kScripted;
    if (!r.has("times_s")) r.fail("times_s", "required key is missing");
    m.times_s = r.numbers("times_s", {}, 0.0, kMaxDuration);
    m.arc_m = r.numbers("arc_m", {}, -kMaxCoord, kMaxCoord);
    if (m.times_s.size() != m.arc_m.size()) r.fail("arc_m", "must have as many entries as times_s");
    if (m.times_s.empty() || m.times_s.front() != 0.0) r.fail("times_s", "must start at 0");
    for (std::size_t i = 1; i < m.times_s.size(); ++i) {
      if (m.times_s[i] <= m.times_s[i - 1])
        r.fail("times_s", "must increase strictly: entry " + std::to_string(i) + " (" + std::to_string(m.times_s[i]) +
                              " s) is not after entry " + std::to_string(i - 1) + " (" +
                              std::to_string(m.times_s[i - 1]) + " s)");
    }
  } else {
    m.kind = MotionKind::kBursts;
    m.duration_s = r.required_number("duration_s", 0.0, kMaxDuration);
    BurstSettings& p = m.bursts;
    p.mean_rest_s = r.number("mean_rest_s", p.mean_rest_s, 1e-3, kMaxDuration);
    p.push_m = read_range(r, "push", "_m", p.push_m, 0.0, kMaxCoord);
    p.speed_mps = read_range(r, "speed", "_mps", p.speed_mps, 1e-6, 10.0);
    p.back_probability = r.number("back_probability", p.back_probability, 0.0, 1.0);
    p.back_fraction = r.number("back_fraction", p.back_fraction, 0.0, 1.0);
    ramp();
  }
  r.finish();
  return m;
}

RigidEvent read_event(TomlReader r) {
  RigidEvent e;
  const std::string type = r.choice("type", "", {"shift", "breathing", "tumble"});
  e.start_s = r.number("start_s", 0.0, 0.0, kMaxDuration);
  e.pivot_m = r.vec3("pivot_m", e.pivot_m, -kMaxCoord, kMaxCoord);
  if (type == "tumble") {
    e.kind = RigidKind::kTumble;
    e.rates_rad_s = r.vec3("rates_dps", Vec3::Zero(), -3600.0, 3600.0) * units::kDegToRad;
    e.duration_s = r.number("duration_s", -1.0, -1.0, kMaxDuration);
  } else {
    e.translation_m = r.vec3("translation_m", Vec3::Zero(), -kMaxCoord, kMaxCoord);
    e.rotation_rad = r.vec3("rotation_deg", Vec3::Zero(), -360.0, 360.0) * units::kDegToRad;
    if (type == "shift") {
      e.kind = RigidKind::kShift;
      e.rise_s = r.number("rise_s", e.rise_s, 0.0, kMaxDuration);
      e.hold_s = r.number("hold_s", e.hold_s, 0.0, kMaxDuration);
      e.return_s = r.number("return_s", e.return_s, 0.0, kMaxDuration);
      e.return_fraction = r.number("return_fraction", e.return_fraction, 0.0, 1.0);
    } else {
      e.kind = RigidKind::kBreathing;
      e.period_s = r.number("period_s", e.period_s, 0.1, 1e4);
      e.duration_s = r.number("duration_s", -1.0, -1.0, kMaxDuration);
    }
  }
  r.finish();
  return e;
}

void read_belt(TomlReader r, BeltMagnetometerSettings& b) {
  b.positions_m = r.vec3_list("positions_m", b.positions_m, -kMaxCoord, kMaxCoord);
  if (b.positions_m.size() < 2 || b.positions_m.size() > 64) r.fail("positions_m", "needs 2 to 64 sensors");
  b.noise_rms_T = r.number("noise_rms_uT", b.noise_rms_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  b.lsb_T = r.number("lsb_uT", b.lsb_T / units::kTPerUt, 1e-6, 1e3) * units::kTPerUt;
  b.full_scale_T = r.number("full_scale_uT", b.full_scale_T / units::kTPerUt, 1.0, 1e6) * units::kTPerUt;
  b.position_error_m = r.number("position_error_m", b.position_error_m, 0.0, 0.1);
  b.misalignment_rad = r.number("misalignment_deg", b.misalignment_rad / units::kDegToRad, 0.0, 45.0) * units::kDegToRad;
  b.gain_error = r.number("gain_error", b.gain_error, 0.0, 0.5);
  b.offset_rms_T = r.number("offset_rms_uT", b.offset_rms_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  b.odr_hz = r.number("odr_hz", b.odr_hz, 0.0, 1e5);
  b.read_interval_s = r.number("read_interval_s", b.read_interval_s, 0.0, 1.0);
  b.transfer_latency_s = r.number("transfer_latency_s", b.transfer_latency_s, 0.0, 10.0);
  r.finish();
}

void read_imu(TomlReader r, ImuSettings& s) {
  const auto pick = [&](std::string_view key, double def, std::initializer_list<double> allowed) {
    const double v = r.number(key, def, 0.0, 1e5);
    for (const double a : allowed) {
      if (v == a) return v;
    }
    r.fail(key, "not a full scale the MPU-9250 offers");
  };
  const std::string mounting = r.choice("mounting", "thesis", {"thesis", "aligned"});
  s.mounting = mounting == "thesis" ? thesis_imu_mounting() : Eigen::Matrix3d::Identity();
  s.accel_full_scale_g = pick("accel_full_scale_g", s.accel_full_scale_g, {2.0, 4.0, 8.0, 16.0});
  s.gyro_full_scale_dps = pick("gyro_full_scale_dps", s.gyro_full_scale_dps, {250.0, 500.0, 1000.0, 2000.0});
  s.bandwidth_hz = r.number("bandwidth_hz", s.bandwidth_hz, 0.1, 4000.0);
  s.gyro_noise_density = r.number("gyro_noise_density_dps_rthz", s.gyro_noise_density / units::kDegToRad, 0.0, 10.0) * units::kDegToRad;
  s.gyro_bias_rms = r.number("gyro_bias_rms_dps", s.gyro_bias_rms / units::kDegToRad, 0.0, 100.0) * units::kDegToRad;
  s.gyro_bias_walk = r.number("gyro_bias_walk_dps_rts", s.gyro_bias_walk / units::kDegToRad, 0.0, 10.0) * units::kDegToRad;
  s.gyro_scale_error_rms = r.number("gyro_scale_error_rms", s.gyro_scale_error_rms, 0.0, 0.5);
  s.accel_noise_density = r.number("accel_noise_density_ug_rthz", s.accel_noise_density / (units::kMicro * s.gravity_mps2),
                                   0.0, 1e5) * units::kMicro * s.gravity_mps2;
  s.accel_bias_rms = r.number("accel_bias_rms_mg", s.accel_bias_rms / (units::kMilli * s.gravity_mps2), 0.0, 1e4) * units::kMilli *
                     s.gravity_mps2;
  s.accel_scale_error_rms = r.number("accel_scale_error_rms", s.accel_scale_error_rms, 0.0, 0.5);
  s.mag_noise_rms_T = r.number("mag_noise_rms_uT", s.mag_noise_rms_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  s.mag_hard_iron_rms_T = r.number("mag_hard_iron_rms_uT", s.mag_hard_iron_rms_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  s.mag_soft_iron_rms = r.number("mag_soft_iron_rms", s.mag_soft_iron_rms, 0.0, 0.5);
  s.mag_offset_from_magnet_m = r.vec3("mag_offset_from_magnet_m", s.mag_offset_from_magnet_m, -1.0, 1.0);
  r.finish();
}

void read_camera(TomlReader r, CameraSettings& c) {
  c.count = static_cast<int>(r.integer("count", c.count, 1, 8));
  c.first_angle_rad = r.number("first_angle_deg", c.first_angle_rad / units::kDegToRad, -360.0, 360.0) * units::kDegToRad;
  c.count_m = r.number("dx_coef_cm", c.count_m * units::kCmPerM, 1e-6, 1.0) / units::kCmPerM;
  c.scale_error_rms = r.number("scale_error_rms", c.scale_error_rms, 0.0, 0.5);
  c.scale_bias = r.number("scale_bias", c.scale_bias, -0.5, 0.5);
  c.slip_mean = r.number("slip_mean", c.slip_mean, 0.0, 1.0);
  c.slip_rms = r.number("slip_rms", c.slip_rms, 0.0, 1.0);
  c.clip_counts = r.number("clip_counts", c.clip_counts, 1.0, 127.0);
  c.max_speed_mps = r.number("max_speed_mps", c.max_speed_mps, 0.0, 100.0);
  c.focus_gap_m = r.number("focus_gap_m", c.focus_gap_m, 0.0, 0.05);
  c.noise_counts_rms = r.number("noise_counts_rms", c.noise_counts_rms, 0.0, 100.0);
  c.out_of_contact_noise_counts_rms =
      r.number("out_of_contact_noise_counts_rms", c.out_of_contact_noise_counts_rms, 0.0, 100.0);
  c.squal_contact = r.number("squal_contact", c.squal_contact, 1.0, 255.0);
  c.squal_rms = r.number("squal_rms", c.squal_rms, 0.0, 255.0);
  c.slip_growth_per_m = r.number("slip_growth_per_m", c.slip_growth_per_m, 0.0, 10.0);
  c.stick_m = r.number("stick_m", c.stick_m, 0.0, 0.05);
  c.squeeze_stick_m = r.number("squeeze_stick_m", c.squeeze_stick_m, 0.0, 0.05);
  r.finish();
}

constexpr double kMaxMoment_Am2 = 1e3;  // A*m^2: a tonne of fully magnetized steel is ~1e5; room objects ~0.01-10

FieldDisturbance read_disturbance(TomlReader r) {
  FieldDisturbance d;
  if (!r.has("position_m")) r.fail("position_m", "required key is missing");
  if (!r.has("moment_Am2")) r.fail("moment_Am2", "required key is missing");
  d.position_m = r.vec3("position_m", d.position_m, -kMaxCoord, kMaxCoord);
  d.moment_Am2 = r.vec3("moment_Am2", d.moment_Am2, -kMaxMoment_Am2, kMaxMoment_Am2);
  r.finish();
  return d;
}

void read_ambient(TomlReader r, AmbientFieldSettings& a) {
  a.intensity_T = r.number("intensity_uT", a.intensity_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  a.inclination_rad = r.number("inclination_deg", a.inclination_rad / units::kDegToRad, -90.0, 90.0) * units::kDegToRad;
  a.declination_rad = r.number("declination_deg", a.declination_rad / units::kDegToRad, -180.0, 180.0) * units::kDegToRad;
  a.gradient_T_per_m = r.number("gradient_uT_per_m", a.gradient_T_per_m / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  a.interference_rms_T = r.number("interference_rms_uT", a.interference_rms_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  a.interference_period_min_s = r.number("interference_period_min_s", a.interference_period_min_s, 0.01, 1e6);
  a.interference_period_max_s = r.number("interference_period_max_s", a.interference_period_max_s, 0.01, 1e6);
  r.order(a.interference_period_min_s <= a.interference_period_max_s, "interference_period_min_s",
          "interference_period_max_s", "interference_period_min_s must be <= interference_period_max_s");
  a.interference_components = static_cast<int>(r.integer("interference_components", a.interference_components, 0, 64));
  a.interference_gradient_per_m = r.number("interference_gradient_per_m", a.interference_gradient_per_m, 0.0, 100.0);
  a.reference_m = r.vec3("reference_m", a.reference_m, -kMaxCoord, kMaxCoord);
  a.mains_rms_T = r.number("mains_rms_uT", a.mains_rms_T / units::kTPerUt, 0.0, 1e4) * units::kTPerUt;
  a.mains_hz = r.number("mains_hz", a.mains_hz, 1.0, 1e4);
  if (r.has("disturbance")) {  // an overlay that lists disturbances replaces the scenario's
    a.disturbances.clear();
    for (auto& d : r.table_array("disturbance")) a.disturbances.push_back(read_disturbance(std::move(d)));
  }
  r.finish();
}

void read_link(TomlReader r, RfLinkSettings& l) {
  const std::string medium = r.choice("medium", "minced_meat", {"minced_meat", "liquid_phantom", "custom"});
  if (medium == "liquid_phantom") l.table_loss = {0.0, 0.0, 0.0, 0.1};  // Table 4.1: 90 % at 10 m
  if (medium == "custom") {
    l.table_distance_m = r.numbers("table_distance_m", l.table_distance_m, 0.0, 1e4);
    l.table_loss = r.numbers("table_loss", l.table_loss, 0.0, 1.0);
    if (l.table_distance_m.empty() || l.table_distance_m.size() != l.table_loss.size()) {
      r.fail("table_loss", "needs as many entries as table_distance_m (at least 1)");
    }
    for (std::size_t i = 1; i < l.table_distance_m.size(); ++i) {
      if (l.table_distance_m[i] <= l.table_distance_m[i - 1]) r.fail("table_distance_m", "must increase strictly");
    }
  }
  l.extra_loss = r.number("extra_loss", l.extra_loss, 0.0, 1.0);
  l.mean_burst_frames = r.number("mean_burst_frames", l.mean_burst_frames, 1.0, 1e6);
  const Vec3 logger = r.vec3("logger_m", Vec3(l.logger_x_m, l.logger_y_m, l.logger_z_m), -1e4, 1e4);
  l.logger_x_m = logger.x();
  l.logger_y_m = logger.y();
  l.logger_z_m = logger.z();
  r.finish();
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source) {
  const toml::table root = parse_toml(text, source);
  auto file = std::make_shared<const std::string>(source);
  TomlReader top(&root, "", file);
  Scenario sc;
  sc.source_text = std::string(text);
  sc.source_name = source;
  if (!top.has("scenario")) top.fail("scenario", "required table [scenario] is missing");
  read_info(top.table("scenario"), sc.info);
  if (!top.has("path")) top.fail("path", "required table [path] is missing");
  read_path(top.table("path"), sc.path);
  read_capsule(top.table("capsule"), sc.capsule, sc.info.sample_rate_hz);
  for (auto& seg : top.table_array("motion")) sc.motion.push_back(read_segment(std::move(seg)));
  for (auto& ev : top.table_array("gut_motion")) sc.gut_motion.push_back(read_event(std::move(ev)));
  for (auto& ev : top.table_array("belt_motion")) sc.belt_motion.push_back(read_event(std::move(ev)));
  TomlReader sensors = top.table("sensors");
  read_belt(sensors.table("belt"), sc.belt);
  read_imu(sensors.table("imu"), sc.imu);
  read_camera(sensors.table("camera"), sc.camera);
  read_ambient(sensors.table("ambient"), sc.ambient);
  sensors.finish();
  read_link(top.table("link"), sc.link);
  top.finish();
  const double len = make_path(sc.path)->length();
  if (sc.capsule.start_arc_m > len) {
    TomlReader cap = TomlReader(root["capsule"].as_table(), "capsule", file);
    cap.fail("start_arc_m", "beyond the end of the path");
  }
  return sc;
}

void apply_scenario_overlay(Scenario& sc, std::string_view text, const std::string& source) {
  const toml::table root = parse_toml(text, source);
  auto file = std::make_shared<const std::string>(source);
  TomlReader top(&root, "", file);
  {
    TomlReader cap = top.table("capsule");
    read_magnet_mount(cap, sc.capsule);
    cap.finish();
  }
  TomlReader sensors = top.table("sensors");
  read_belt(sensors.table("belt"), sc.belt);
  read_camera(sensors.table("camera"), sc.camera);
  read_ambient(sensors.table("ambient"), sc.ambient);
  sensors.finish();
  top.finish();
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::string text;
  try {
    text = io::read_file_bounded(file, io::kMaxSettingsFileBytes, "scenario file");
  } catch (const io::IoError& e) {
    throw ScenarioError(e.what());
  }
  return parse_scenario(text, file.string());
}

}  // namespace wf::golden
