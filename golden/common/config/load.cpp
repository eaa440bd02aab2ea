// TOML -> Config with toml++. One SectionReader per section binds keys to struct members, checks
// types, and reports keys it does not know; every message carries file and line. The block of each
// section in apply_table is that section's validation table: every key's range (numbers must be finite)
// and the order between keys (lower < upper), checked where the file is loaded, not in the solvers.
#include "golden/common/config/load.hpp"

#include "golden/common/io/format_error.hpp"
#include "golden/common/io/limits.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

namespace wf::golden {
namespace {

/// A bound as it appears in a message (no trailing zeros).
std::string fmt_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// "FILE:LINE" of a node (line 0 when toml++ has no position for it).
std::string where(const std::string& file, const toml::source_region& src) {
  return file + ":" + std::to_string(src.begin.line);
}

/// Binds the keys of one TOML table to members, checking type; remembers which keys it knew.
class SectionReader {
 public:
  SectionReader(const toml::table* table, std::string section, const std::string& file,
                const toml::source_region& section_src, bool require_all)
      : table_(table), section_(std::move(section)), file_(file), section_src_(section_src),
        require_all_(require_all) {}

  /// Reads `key` into `out` when present (a missing key is an error only with require_all).
  template <class T>
  void get(const char* key, T& out) {
    get(key, out, [](const T&) -> const char* { return nullptr; });
  }

  /// As get(), then `check(value)` returns an error text (or nullptr when the value is fine).
  template <class T, class Check>
  void get(const char* key, T& out, Check check) {
    known_.insert(key);
    const toml::node* node = table_ ? table_->get(key) : nullptr;
    if (!node) {
      if (require_all_) fail(section_src_, key, "missing key");
      return;
    }
    T value = out;
    read(*node, key, value);
    if (const std::string error = as_error(check(value)); !error.empty()) fail(node->source(), key, error);
    out = std::move(value);
  }

  /// Reads an optional integer >= 0 into `out` when present; never required (absence means unset).
  void get_unsigned(const char* key, std::optional<std::uint64_t>& out) {
    known_.insert(key);
    const toml::node* node = table_ ? table_->get(key) : nullptr;
    if (!node) return;
    if (!node->is_integer()) fail(node->source(), key, "expected an integer");
    const auto v = node->value<std::int64_t>().value_or(-1);
    if (v < 0) fail(node->source(), key, "must be an integer >= 0");
    out = static_cast<std::uint64_t>(v);
  }

  /// A rule between keys (e.g. alpha_min <= alpha_max) on the values after this file: when `ok` is false,
  /// fails at whichever of the keys this file sets (the second when both), or the section.
  void order(bool ok, const char* first, const char* second, const std::string& what) const {
    if (ok) return;
    const toml::node* b = table_ ? table_->get(second) : nullptr;
    const toml::node* a = table_ ? table_->get(first) : nullptr;
    const toml::node* at = b ? b : a;
    fail(at ? at->source() : section_src_, at == a && a ? first : second, what);
  }

  /// Fails on any key of the table that no get() asked for.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      if (!known_.count(std::string(k.str())))
        fail(k.source(), std::string(k.str()), "unknown key in [" + section_ + "]");
    }
  }

 private:
  [[noreturn]] void fail(const toml::source_region& src, const std::string& key,
                         const std::string& what) const {
    throw ConfigError(where(file_, src) + ": [" + section_ + "] " + key + ": " + what);
  }

  static std::string as_error(const char* e) { return e ? e : ""; }
  static std::string as_error(std::string e) { return e; }

  void read(const toml::node& n, const std::string& key, double& out) const {
    if (!n.is_number()) fail(n.source(), key, "expected a number");
    out = n.value<double>().value_or(0.0);
    if (!std::isfinite(out)) fail(n.source(), key, "must be a finite number (not nan or inf)");
  }
  void read(const toml::node& n, const std::string& key, int& out) const {
    if (!n.is_integer()) fail(n.source(), key, "expected an integer");
    const auto v = n.value<std::int64_t>().value_or(0);
    if (v < INT32_MIN || v > INT32_MAX) fail(n.source(), key, "integer out of range");
    out = static_cast<int>(v);
  }
  void read(const toml::node& n, const std::string& key, std::string& out) const {
    if (!n.is_string()) fail(n.source(), key, "expected a string");
    out = n.value<std::string>().value_or("");
  }
  template <std::size_t N>
  void read(const toml::node& n, const std::string& key, std::array<double, N>& out) const {
    const auto* arr = n.as_array();
    if (!arr || arr->size() != N)
      fail(n.source(), key, "expected an array of " + std::to_string(N) + " numbers");
    for (std::size_t i = 0; i < N; ++i) read((*arr)[i], key + "[" + std::to_string(i) + "]", out[i]);
  }
  void read(const toml::node& n, const std::string& key, Matrix3& out) const {
    const auto* arr = n.as_array();
    if (!arr || arr->size() != 3) fail(n.source(), key, "expected a 3x3 array of numbers");
    for (std::size_t i = 0; i < 3; ++i) read((*arr)[i], key + "[" + std::to_string(i) + "]", out[i]);
  }
  static const char* element_name(const Triple*) { return "[x, y, z]"; }
  static const char* element_name(const Matrix3*) { return "3x3 arrays"; }
  /// A list of triples or of 3x3 matrices, each element read and named by its index.
  template <class T>
  void read(const toml::node& n, const std::string& key, std::vector<T>& out) const {
    const auto* arr = n.as_array();
    if (!arr) fail(n.source(), key, std::string("expected an array of ") + element_name(static_cast<const T*>(nullptr)));
    out.assign(arr->size(), T{});
    for (std::size_t i = 0; i < arr->size(); ++i)
      read((*arr)[i], key + "[" + std::to_string(i) + "]", out[i]);
  }

  const toml::table* table_;
  std::string section_;
  const std::string& file_;
  toml::source_region section_src_;
  bool require_all_;
  std::set<std::string> known_;
};

/// Value checks shared by several keys.
const char* positive(double v) { return v > 0 ? nullptr : "must be > 0"; }

/// Every number of a value (a number, an array, a matrix or a list of triples), for range checks.
template <class F>
void each_number(double v, F f) { f(v); }
template <class T, std::size_t N, class F>
void each_number(const std::array<T, N>& a, F f) { for (const T& x : a) each_number(x, f); }
template <class T, class F>
void each_number(const std::vector<T>& a, F f) { for (const T& x : a) each_number(x, f); }
template <class F>
void each_number(int v, F f) { f(static_cast<double>(v)); }

/// A check: every number of the value lies in [lo, hi].
auto within(double lo, double hi) {
  return [lo, hi](const auto& value) {
    bool ok = true;
    each_number(value, [&](double x) { ok = ok && x >= lo && x <= hi; });
    return ok ? std::string() : "must be in [" + fmt_number(lo) + ", " + fmt_number(hi) + "]";
  };
}

/// A check: the value lies in (0, hi].
auto positive_up_to(double hi) {
  return [hi](double v) { return v > 0 && v <= hi ? std::string() : "must be in (0, " + fmt_number(hi) + "]"; };
}

/// A check: a list with `lo` to `hi` entries.
template <class T>
auto entries(std::size_t lo, std::size_t hi) {
  return [lo, hi](const std::vector<T>& v) {
    return v.size() >= lo && v.size() <= hi
               ? std::string()
               : "must have " + std::to_string(lo) + " to " + std::to_string(hi) + " entries";
  };
}

// The bounds of the validation tables: generous physical or run-time limits, far outside any sensible value
// and tight enough that a typo cannot make a run allocate without bound or never end.
using namespace config_limits;  // the limits the magnetic solver's own check shares
constexpr double kMaxBeltCoordCm = 1000.0;      // a belt 20 m across is not a belt
constexpr double kMaxPeriodS = 10.0;            // sample periods
constexpr double kMaxIntervalMs = 1e6;          // between fixes
constexpr double kMaxTimerHz = 1e9;             // capsule timer
constexpr double kMaxFieldUt = 1e5;             // magnetometer ranges and biases, uT
constexpr double kMaxGain = 1e3;                // AHRS gains
constexpr double kMaxAngleDeg = 360.0;          // rejection angles, yaw
constexpr double kMaxRateDps = 2000.0;          // MPU-9250's largest gyroscope range
constexpr double kMinGyroScale = 0.5;           // a gyro sensitivity off by a factor 2 is a broken sensor,
constexpr double kMaxGyroScale = 2.0;           // not a calibration (the MPU-9250 is within +-3 %)
constexpr double kMaxDurationS = 1e6;           // AHRS time constants
constexpr double kMaxPositionMm = 1e6;          // odometry start position
constexpr double kMaxUnit = 1e3;                // correction matrices, headings (any scale)
constexpr double kMaxAccelMps2 = 1e3;           // accelerometer bias

/// Applies one parsed document onto the config.
void apply_table(Config& c, const toml::table& root, const std::string& file, bool require_all) {
  static const std::set<std::string> sections = {"fusion",  "belt", "magnet",   "optimizer",
                                                 "capsule", "ahrs", "odometry", "calibration",
                                                 "system"};
  for (const auto& [k, v] : root) {
    if (!sections.count(std::string(k.str())))
      throw ConfigError(where(file, k.source()) + ": unknown section or top-level key '" +
                        std::string(k.str()) + "'");
    if (!v.is_table())
      throw ConfigError(where(file, k.source()) + ": '" + std::string(k.str()) + "' must be a [section]");
  }
  auto section = [&](const char* name) {
    const toml::node* n = root.get(name);
    const toml::table* t = n ? n->as_table() : nullptr;
    if (!t && require_all) throw ConfigError(file + ":0: missing section [" + std::string(name) + "]");
    return SectionReader(t, name, file, t ? t->source() : root.source(), require_all);
  };
  {
    auto s = section("fusion");
    s.get("alpha_min", c.fusion.alpha_min, within(0.0, 1.0));
    s.get("alpha_max", c.fusion.alpha_max, within(0.0, 1.0));
    s.get("disp_alpha_max", c.fusion.disp_alpha_max, positive);
    s.get("dx_coef", c.fusion.dx_coef, positive);
    s.order(c.fusion.alpha_min <= c.fusion.alpha_max, "alpha_min", "alpha_max", "alpha_min must be <= alpha_max");
    s.finish();
  }
  {
    auto s = section("belt");
    s.get("sensor_positions_cm", c.belt.sensor_positions_cm, [](const std::vector<Triple>& v) {
      const std::string n = entries<Triple>(1, kMaxBeltSensors)(v);
      return n.empty() ? within(-kMaxBeltCoordCm, kMaxBeltCoordCm)(v) : n;
    });
    s.get("sample_period_s", c.belt.sample_period_s, positive_up_to(kMaxPeriodS));
    s.finish();
  }
  {
    auto s = section("magnet");
    s.get("moment_Am2", c.magnet.moment_Am2, positive_up_to(kMaxMomentAm2));
    s.finish();
  }
  {
    auto s = section("optimizer");
    s.get("pso_c1", c.optimizer.pso_c1, within(0.0, kMaxPsoCoefficient));
    s.get("pso_c2", c.optimizer.pso_c2, within(0.0, kMaxPsoCoefficient));
    s.get("pso_w", c.optimizer.pso_w, within(0.0, kMaxPsoInertia));
    s.get("pso_particles", c.optimizer.pso_particles, within(1.0, kMaxPsoParticles));
    s.get("pso_iterations", c.optimizer.pso_iterations, within(1.0, kMaxPsoIterations));
    // a, b, c in cm; m, n, p are direction components in [-1, 1]
    const auto box = [](const std::array<double, 6>& b) {
      const std::string p = within(-kMaxBoundCm, kMaxBoundCm)(std::array<double, 3>{b[0], b[1], b[2]});
      return p.empty() ? within(-1.0, 1.0)(std::array<double, 3>{b[3], b[4], b[5]}) : p;
    };
    s.get("bounds_lower", c.optimizer.bounds_lower, box);
    s.get("bounds_upper", c.optimizer.bounds_upper, box);
    bool ordered = true;
    for (std::size_t i = 0; i < c.optimizer.bounds_lower.size(); ++i)
      ordered = ordered && c.optimizer.bounds_lower[i] < c.optimizer.bounds_upper[i];
    s.order(ordered, "bounds_lower", "bounds_upper", "every bounds_lower component must be < its bounds_upper");
    s.get("max_opt_cycle", c.optimizer.max_opt_cycle, within(1.0, kMaxCycle));
    s.get("opt_avg_sample_num", c.optimizer.opt_avg_sample_num, within(1.0, kMaxAveraged));
    s.get("update_loc_interval_ms", c.optimizer.update_loc_interval_ms, positive_up_to(kMaxIntervalMs));
    s.finish();
  }
  {
    auto s = section("capsule");
    s.get("optic_sensor_num", c.capsule.optic_sensor_num,
          [](int v) -> const char* { return v >= 1 && v <= 16 ? nullptr : "must be 1..16"; });
    s.get("timer_hz", c.capsule.timer_hz, positive_up_to(kMaxTimerHz));
    s.get("sample_period_s", c.capsule.sample_period_s, positive_up_to(kMaxPeriodS));
    s.get("mag_full_scale_uT", c.capsule.mag_full_scale_uT, positive_up_to(kMaxFieldUt));
    s.get("imu_long_axis", c.capsule.imu_long_axis, [](const Triple& a) -> const char* {
      return a[0] * a[0] + a[1] * a[1] + a[2] * a[2] > 1e-12 ? nullptr : "must be a non-zero vector";
    });
    s.finish();
  }
  {
    auto s = section("ahrs");
    s.get("algorithm", c.ahrs.algorithm, [](const std::string& v) -> const char* {
      return v == "hardware" || v == "madgwick" || v == "kalman" ? nullptr
                                                                 : "must be \"hardware\", \"madgwick\" or \"kalman\"";
    });
    s.get("gain", c.ahrs.gain, within(0.0, kMaxGain));
    s.get("initial_gain", c.ahrs.initial_gain, within(0.0, kMaxGain));
    s.get("initialisation_period_s", c.ahrs.initialisation_period_s, within(0.0, kMaxDurationS));
    s.get("gyroscope_range_dps", c.ahrs.gyroscope_range_dps, positive_up_to(kMaxRateDps));
    s.get("acceleration_rejection_deg", c.ahrs.acceleration_rejection_deg, within(0.0, kMaxAngleDeg));
    s.get("magnetic_rejection_deg", c.ahrs.magnetic_rejection_deg, within(0.0, kMaxAngleDeg));
    s.get("recovery_trigger_period_s", c.ahrs.recovery_trigger_period_s, within(0.0, kMaxDurationS));
    s.get("madgwick_beta", c.ahrs.madgwick_beta, within(0.0, kMaxGain));
    s.get("kalman_gyro_noise_dps", c.ahrs.kalman.gyro_noise_dps, positive_up_to(kMaxRateDps));
    s.get("kalman_tilt_noise_deg", c.ahrs.kalman.tilt_noise_deg, positive_up_to(kMaxAngleDeg));
    s.get("kalman_gd_rate_gain", c.ahrs.kalman.gd_rate_gain, within(0.0, kMaxGain));
    s.get("kalman_gd_step_floor_deg", c.ahrs.kalman.gd_step_floor_deg, within(0.0, kMaxAngleDeg));
    s.get("kalman_gd_iterations", c.ahrs.kalman.gd_iterations,
          [](int v) -> const char* { return v >= 0 && v <= 100 ? nullptr : "must be 0..100"; });
    s.get("kalman_mag_heading_noise_deg", c.ahrs.kalman.mag_heading_noise_deg, positive_up_to(kMaxAngleDeg));
    s.get("kalman_initial_attitude_sd_deg", c.ahrs.kalman.initial_attitude_sd_deg, positive_up_to(kMaxAngleDeg));
    s.get("gyro_bias_still_s", c.ahrs.gyro_bias_still_s, within(0.0, kMaxDurationS));
    s.get("gyro_bias_still_max_std_dps", c.ahrs.gyro_bias_still_max_std_dps, within(0.0, kMaxRateDps));
    s.finish();
  }
  {
    auto s = section("odometry");
    s.get("min_squal", c.odometry.min_squal,
          [](int v) -> const char* { return v >= 0 && v <= 255 ? nullptr : "must be 0..255"; });
    s.get("combine", c.odometry.combine, [](const std::string& v) -> const char* {
      return v == "mean" || v == "median" || v == "best" ? nullptr
                                                         : "must be \"mean\", \"median\" or \"best\"";
    });
    s.get("start_position_mm", c.odometry.start_position_mm, within(-kMaxPositionMm, kMaxPositionMm));
    s.get("start_heading", c.odometry.start_heading, within(-kMaxUnit, kMaxUnit));
    s.get("frame_yaw_deg", c.odometry.frame_yaw_deg, within(-kMaxAngleDeg, kMaxAngleDeg));
    s.finish();
  }
  {
    auto s = section("calibration");
    s.get("imu_mag_s", c.calibration.imu_mag_s, within(-kMaxUnit, kMaxUnit));
    s.get("imu_mag_b_uT", c.calibration.imu_mag_b_uT, within(-kMaxFieldUt, kMaxFieldUt));
    s.get("imu_gyro_bias_dps", c.calibration.imu_gyro_bias_dps, within(-kMaxRateDps, kMaxRateDps));
    s.get("imu_gyro_scale", c.calibration.imu_gyro_scale, within(kMinGyroScale, kMaxGyroScale));
    s.get("imu_accel_s", c.calibration.imu_accel_s, within(-kMaxUnit, kMaxUnit));
    s.get("imu_accel_b_mps2", c.calibration.imu_accel_b_mps2, within(-kMaxAccelMps2, kMaxAccelMps2));
    s.get("belt_offsets_uT", c.calibration.belt_offsets_uT, within(-kMaxFieldUt, kMaxFieldUt));
    s.get("belt_mag_s", c.calibration.belt_mag_s, within(-kMaxUnit, kMaxUnit));
    s.get("belt_mag_b_uT", c.calibration.belt_mag_b_uT, within(-kMaxFieldUt, kMaxFieldUt));
    s.get_unsigned("device_seed", c.calibration.device_seed);
    s.order(c.calibration.belt_mag_s.size() == c.calibration.belt_mag_b_uT.size(), "belt_mag_s", "belt_mag_b_uT",
            "belt_mag_s and belt_mag_b_uT need one entry per belt sensor each");
    s.finish();
  }
  {
    auto s = section("system");
    s.get("fix_latency_ms", c.system.fix_latency_ms, within(0.0, kMaxIntervalMs));
    s.finish();
  }
}

}  // namespace

void apply_config_text(Config& config, std::string_view text, const std::string& source,
                       bool require_all) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(where(source, e.source()) + ": " + std::string(e.description()));
  }
  Config updated = config;
  apply_table(updated, root, source, require_all);
  config = std::move(updated);
}

void apply_config_file(Config& config, const std::string& path) {
  std::string text;
  try {
    text = io::read_file_bounded(path, io::kMaxSettingsFileBytes, "configuration file");
  } catch (const io::IoError& e) {
    throw ConfigError(std::string(e.what()));
  }
  apply_config_text(config, text, path);
}

std::string calibration_device_mismatch(std::optional<std::uint64_t> calibration_device_seed,
                                        std::optional<std::uint64_t> run_device_seed) {
  if (!calibration_device_seed || !run_device_seed || *calibration_device_seed == *run_device_seed) return {};
  const std::string run = std::to_string(*run_device_seed);
  return "the calibration is of device seed " + std::to_string(*calibration_device_seed) +
         " but the run measures device seed " + run +
         ": another simulated IMU and belt, whose scale errors, biases and offsets it does not correct (calibrate a "
         "calib_rotation run simulated with --device-seed " + run + ")";
}

Config default_config() {
  Config c;
  apply_config_text(c, thesis_toml_text(), "golden/common/config/thesis.toml", true);
  return c;
}

Config load_config(const std::string& config_path, const std::string& calibration_path) {
  Config c = default_config();
  if (!config_path.empty()) apply_config_file(c, config_path);
  if (!calibration_path.empty()) apply_config_file(c, calibration_path);
  return c;
}

std::string calibration_to_toml(const CalibrationConfig& cal) {
  std::ostringstream o;
  o << std::setprecision(17);
  auto triple = [&](const Triple& t) { o << "[" << t[0] << ", " << t[1] << ", " << t[2] << "]"; };
  o << "# Written by `wcefuse calibrate`; load with --calibration FILE (docs/config.md).\n";
  o << "[calibration]\n";
  if (cal.device_seed)
    o << "device_seed = " << *cal.device_seed
      << "  # the device fitted (its runs' meta.json device_seed): localize refuses the file on another device\n";
  o << "imu_mag_s = [";
  for (int r = 0; r < 3; ++r) {
    if (r) o << ", ";
    triple(cal.imu_mag_s[static_cast<std::size_t>(r)]);
  }
  o << "]\n";
  o << "imu_mag_b_uT = ";
  triple(cal.imu_mag_b_uT);
  o << "\nimu_gyro_bias_dps = ";
  triple(cal.imu_gyro_bias_dps);
  o << "\nimu_gyro_scale = ";
  triple(cal.imu_gyro_scale);
  o << "\nimu_accel_s = [";
  for (int r = 0; r < 3; ++r) {
    if (r) o << ", ";
    triple(cal.imu_accel_s[static_cast<std::size_t>(r)]);
  }
  o << "]\nimu_accel_b_mps2 = ";
  triple(cal.imu_accel_b_mps2);
  o << "\nbelt_offsets_uT = [";
  for (std::size_t i = 0; i < cal.belt_offsets_uT.size(); ++i) {
    if (i) o << ", ";
    triple(cal.belt_offsets_uT[i]);
  }
  o << "]\nbelt_mag_s = [";
  for (std::size_t i = 0; i < cal.belt_mag_s.size(); ++i) {
    o << (i ? ",\n  [" : "\n  [");
    for (int r = 0; r < 3; ++r) {
      if (r) o << ", ";
      triple(cal.belt_mag_s[i][static_cast<std::size_t>(r)]);
    }
    o << "]";
  }
  o << (cal.belt_mag_s.empty() ? "]" : "\n]") << "\nbelt_mag_b_uT = [";
  for (std::size_t i = 0; i < cal.belt_mag_b_uT.size(); ++i) {
    if (i) o << ", ";
    triple(cal.belt_mag_b_uT[i]);
  }
  o << "]\n";
  return o.str();
}

}  // namespace wf::golden
