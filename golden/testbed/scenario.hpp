#pragma once
// A scenario: everything one simulated experiment needs (path, capsule, motion, gut and belt motion,
// sensor settings, RF link), loaded strictly from TOML (docs/testbed.md describes the schema).
#include "golden/testbed/ambient_field.hpp"
#include "golden/testbed/arm_hold.hpp"
#include "golden/testbed/belt_magnetometers.hpp"
#include "golden/testbed/cameras.hpp"
#include "golden/testbed/imu.hpp"
#include "golden/testbed/magnet_field.hpp"
#include "golden/testbed/motion.hpp"
#include "golden/testbed/path.hpp"
#include "golden/testbed/rf_link.hpp"
#include "golden/testbed/rigid_motion.hpp"
#include "golden/testbed/scenario_error.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wf::golden {

/// [scenario]: name, length and rate of the run.
struct ScenarioInfo {
  std::string name;
  std::string description;
  double duration_s = 60.0;       ///< run length
  double sample_rate_hz = 50.0;   ///< belt and capsule sample rate (thesis: every 20 ms)
  std::uint64_t seed = 1;         ///< default seed (--seed overrides)
  /// Seed of the simulated devices' fixed errors: the IMU's, the cameras', the magnet's mounting and the belt
  /// magnetometers'; noise, motion, the room and the link draw from `seed`. Unset: `seed` (each run its own
  /// devices). Runs that name the same device seed measure the same capsule and belt (--device-seed overrides).
  std::optional<std::uint64_t> device_seed;
};

/// Which of the thesis's two capsules a scenario uses.
enum class CapsuleKind {
  kMethod1,  ///< chapters 3-4: IMU + four side-wall cameras, no magnet, so the IMU magnetometer is usable
  kMethod2,  ///< chapters 5-6: the NdFeB magnet the belt locates, one camera facing the tray
};

/// [capsule]: the capsule body and its magnet.
struct CapsuleSettings {
  CapsuleKind kind = CapsuleKind::kMethod2;  ///< key `kind`: "method1" or "method2"
  double diameter_m = 0.016;      ///< thesis §5.3: the uC board is 16 mm across
  double length_m = 0.030;
  bool has_magnet = true;         ///< Method 2 capsules carry the magnet; Method 1 capsules do not
  CylinderMagnet magnet;
  double start_arc_m = 0.0;       ///< where on the path the capsule starts
  double roll0_rad = 0.0;         ///< initial roll about the long axis
  double timer_hz = 1000.0;       ///< capsule timer tick rate (capsule.csv columns A, B)
  /// RMS per axis of the magnet centre's offset from the capsule centre (hand-glued in its pocket), m;
  /// drawn once per run. The solver locates the magnet, the truth is the capsule centre (0: centred).
  double magnet_offset_rms_m = 0.0;
  /// RMS per transverse axis of the magnet axis' tilt from the capsule's long axis, rad; drawn once per
  /// run. MagnetOFuse steps along the moment (eq 5.11), so a tilt turns every odometry step (0: aligned).
  double magnet_tilt_rms_rad = 0.0;
  /// How steadily the robot arm holds it (`holder_jitter_rms_m`, `holder_jitter_corr_s`, `holder_backlash_m`,
  /// `holder_drag_max_m`, `holder_drag_speed_mps`);
  /// only the belt sees these: the truth is the programmed position, the cameras are not moved.
  ArmHoldSettings holder;
};

/// A complete scenario.
struct Scenario {
  ScenarioInfo info;
  PathSettings path;
  CapsuleSettings capsule;
  std::vector<MotionSegment> motion;
  std::vector<RigidEvent> gut_motion;
  std::vector<RigidEvent> belt_motion;
  BeltMagnetometerSettings belt;
  ImuSettings imu;
  CameraSettings camera;
  AmbientFieldSettings ambient;
  RfLinkSettings link;
  std::string source_text;        ///< the TOML text it was loaded from
  std::string source_name;        ///< the file it was loaded from
};

/// Parses scenario TOML text; `source` names it in errors. Throws ScenarioError.
Scenario parse_scenario(std::string_view text, const std::string& source);

/// Applies a testbed error overlay (TOML text, e.g. the bench's fitted golden/experiments/bench/testbed_fit.toml)
/// on top of a loaded scenario: `[capsule]` magnet_offset_rms_m, magnet_tilt_rms_deg, holder_jitter_rms_m,
/// holder_jitter_corr_s, holder_backlash_m, holder_drag_max_m and holder_drag_speed_mps, and every key of
/// `[sensors.belt]`, `[sensors.camera]`, `[sensors.ambient]` (same schema as a scenario); keys it does not
/// set keep the scenario's values. `source` names it in errors. Throws ScenarioError.
void apply_scenario_overlay(Scenario& sc, std::string_view text, const std::string& source);

/// Reads and parses a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file);

}  // namespace wf::golden
