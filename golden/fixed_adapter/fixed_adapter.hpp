#pragma once
// Golden-side adapter of the fixed-point chip model: converts run data to chip I/O records, sets the
// chip's registers from the golden configuration, runs model::Datapath and converts its outputs back to
// tracks. This is the chip boundary, so floating point appears here (and only here) to convert.
// The three methods map onto one chip by registers: odometry-imu (AHRS heading, no fix), odometry-mag
// (host moment direction, start at the first fix), magnetofuse (host moment direction, fuse every fix).
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "golden/algorithms/fusion/magnetofuse.hpp"
#include "model/datapath/datapath.hpp"
#include "model/record/trace_io.hpp"

#include <string>
#include <vector>

namespace wf::golden::fixed {

/// The methods the chip runs.
enum class ChipMethod { kOdometryImu, kOdometryMag, kMagnetOFuse };

/// "odometry-imu" | "odometry-mag" | "magnetofuse" -> ChipMethod (throws std::invalid_argument).
ChipMethod parse_chip_method(const std::string& name);
/// Method name as on the command line.
std::string method_name(ChipMethod m);

/// Writes every register from the configuration and the IMU scale for `method`; throws
/// std::invalid_argument for settings the chip does not implement (median/best combine, Madgwick,
/// a long axis that is not an IMU axis, more than 4 cameras). Returns true if a value was clamped.
bool configure_chip(model::Datapath& chip, const Config& config, const ImuScale& imu, ChipMethod method);

/// Chip inputs of one capsule sample (no host fix).
model::ChipInput chip_input(const CapsuleSample& s);
/// Chip inputs of one belt sample's cameras plus an optional host fix (position m, moment direction).
model::ChipInput chip_input(const std::vector<CameraReport>& cameras, const fusion::MagFix* fix);

/// Result of a fixed-point run: the track (float columns as the float localizers) and the chip trace.
struct FixedRun {
  std::vector<TrackSample> track;  ///< same rows and columns as the float method's track
  model::Trace trace;              ///< registers and every record the chip saw
  std::vector<std::size_t> row_record;  ///< record index of each track row
};

/// Method 1 on the chip: every capsule sample goes through the chip (it lives in the capsule); a track
/// row is written for each delivered sample, at the float method's time, in its output frame.
FixedRun run_fixed_method1(const RunData& run, const Config& config);

/// Method 2 on the chip from the magnetic fixes (float host solver): the host ages the newest fix by
/// odometry as the float MagnetOFuse does and sends it with every belt sample from the first fix on.
FixedRun run_fixed_method2(const std::vector<BeltSample>& belt, const std::vector<fusion::MagFix>& fixes,
                           const std::vector<std::size_t>& available_at, const Config& config, const ImuScale& imu,
                           ChipMethod method);

/// Whole method from run data (Method 2 runs the float magnetic solver first).
FixedRun run_fixed(const RunData& run, const Config& config, ChipMethod method);

/// Registers odometry-imu, odometry-mag and magnetofuse with --arith fixed in the localize registry.
void register_fixed_localizers();

}  // namespace wf::golden::fixed
