#pragma once
// A scenario: everything one simulated experiment needs (path, capsule, motion, gut and belt motion,
// sensor settings, RF link), loaded strictly from TOML (docs/testbed.md describes the schema).
#include "golden/testbed/ambient_field.hpp"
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
};

/// [capsule]: the capsule body and its magnet.
struct CapsuleSettings {
  double diameter_m = 0.016;      ///< thesis §5.3: the uC board is 16 mm across
  double length_m = 0.030;
  bool has_magnet = true;         ///< Method 2 capsules carry the magnet; Method 1 capsules do not
  CylinderMagnet magnet;
  double start_arc_m = 0.0;       ///< where on the path the capsule starts
  double roll0_rad = 0.0;         ///< initial roll about the long axis
  double timer_hz = 1000.0;       ///< capsule timer tick rate (capsule.csv columns A, B)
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

/// Reads and parses a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file);

}  // namespace wf::golden
