#pragma once
// The sample records that flow between the simulator, the file readers/writers, the algorithms and the
// evaluation (docs/architecture.md). SI units inside: m, s, T, rad, m/s^2, rad/s. Raw sensor codes are kept as the
// integers the sensors report; their scale lives in the sensor settings.
#include "golden/common/records/units.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace wf::golden {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// Ground truth of one sample, in the three frames of the testbed.
///  - lumen frame: where along the undisturbed gut path the capsule is (what a doctor needs; the thesis's
///    ground truth). Errors are reported against it unless a column says otherwise.
///  - body frame: where the capsule physically is in the body (lumen frame moved by gut motion).
///  - belt frame: where it is relative to the belt (body frame moved by belt motion); the magnetic solver
///    sees this frame. Belt sensors lie in its z = 0 plane.
struct TruthSample {
  double t_s = 0.0;             ///< sample time, s
  double arc_length_m = 0.0;    ///< distance travelled along the lumen centre line, m (signed progress)
  double path_length_m = 0.0;   ///< total distance travelled (sum of |ds|), m
  Vec3 p_lumen_m = Vec3::Zero();
  Vec3 p_body_m = Vec3::Zero();
  Vec3 p_belt_m = Vec3::Zero();
  Quat q_body = Quat::Identity();  ///< capsule attitude: capsule frame -> body frame
  Vec3 heading_body = Vec3::UnitX();  ///< capsule long axis (its x axis) in the body frame, unit
  Vec3 moment_belt_Am2 = Vec3::Zero();  ///< magnet moment in the belt frame, A*m^2
  bool gut_moving = false;      ///< a gut-motion disturbance is active (relative-motion windows)
  bool belt_moving = false;     ///< a belt-motion disturbance is active
};

/// One side-wall camera report (YS8008B-like optical flow sensor), as the chip receives it.
struct CameraReport {
  std::int8_t dx = 0;       ///< counts along the capsule axis since the last report, clipped to +-127
  std::int8_t dy = 0;       ///< counts across (roll) since the last report
  std::uint8_t squal = 0;   ///< surface quality 0..255; 0 means no wall contact
};

/// One capsule sample: what the capsule's microcontroller reads (thesis 28-byte frame, docs/firmware.md).
struct CapsuleSample {
  double t_s = 0.0;                      ///< sample time, s (not transmitted; for bookkeeping)
  std::uint16_t timer = 0;               ///< capsule internal timer, ticks (thesis columns A, B)
  std::vector<CameraReport> cameras;     ///< one report per side-wall camera
  std::array<std::int16_t, 3> accel{};   ///< MPU-9250 accelerometer, raw LSB
  std::array<std::int16_t, 3> gyro{};    ///< MPU-9250 gyroscope, raw LSB
  std::array<std::int16_t, 3> mag{};     ///< MPU-9250 (AK8963) magnetometer, raw LSB
  bool delivered = true;                 ///< false when the RF link lost this frame
};

/// One belt sample: 9 (configurable) three-axis magnetometers plus the latest capsule camera counts.
struct BeltSample {
  double t_s = 0.0;                   ///< sample time, s
  std::vector<Vec3> b_T;              ///< field per magnetometer, sensor axes, T
  std::vector<CameraReport> cameras;  ///< latest capsule camera counts as merged by the belt
};


/// Scale of the MPU-9250's raw codes at its configured full scales (SI per LSB).
struct ImuScale {
  double accel_mps2_per_lsb = 9.80665 / 16384.0;  ///< +-2 g full scale
  double gyro_radps_per_lsb = units::kDegToRad / 131.0;  ///< +-250 deg/s full scale
  double mag_T_per_lsb = 0.15e-6;  ///< AK8963 16-bit mode, 0.15 uT/LSB
};

/// One sample of an estimated track (output of `wcefuse localize`), in the frame its method reports.
struct TrackSample {
  double t_s = 0.0;                    ///< sample time, s
  Vec3 p_m = Vec3::Zero();             ///< estimated position, m
  Vec3 heading = Vec3::UnitX();        ///< estimated heading / moment direction, unit
  double alpha = std::numeric_limits<double>::quiet_NaN();  ///< fusion coefficient (magnetofuse only)
};

/// Everything one simulation produces: what a run directory holds (docs/files.md).
struct RunData {
  std::vector<TruthSample> truth;
  std::vector<BeltSample> belt;
  std::vector<CapsuleSample> capsule;
  ImuScale imu_scale;
  std::string scenario_toml;    ///< the scenario file's text, copied verbatim into the run
  std::string scenario_name;
  std::uint64_t seed = 0;
  std::uint64_t device_seed = 0;  ///< seed of the devices' fixed errors (the run's seed unless the scenario names one)
  double sample_period_s = 0.02;
  double capsule_timer_hz = 1000.0;  ///< capsule timer tick rate (timer column A,B)
};

}  // namespace wf::golden
