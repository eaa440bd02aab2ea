#pragma once
// The host's chip driver: converts run data to chip I/O records, programs the chip's registers from
// the golden configuration, runs model::Datapath and converts its outputs back to tracks. This is the
// chip boundary, so floating point appears here (and only here) to convert. Every host step around the
// chip (calibration and still-start gyro bias, clipped-magnetometer code, AHRS constants, output frame,
// fix aging) is golden's own function, called here, never restated (docs/model.md, "Host and chip").
// The three methods map onto one chip by registers: odometry-imu (AHRS heading, no fix), odometry-mag
// (host moment direction, start at the first fix), magnetofuse (host moment direction, fuse every fix).
#include "golden/algorithms/fusion/magnetofuse.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/method1/imu_calibration.hpp"
#include "golden/algorithms/method1/method1.hpp"
#include "golden/common/config/config.hpp"
#include "golden/common/records/samples.hpp"
#include "host/chip_driver/chip.hpp"
#include "model/datapath/datapath.hpp"
#include "model/record/trace_io.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wf::host {

/// The methods the chip runs.
enum class ChipMethod { kOdometryImu, kOdometryMag, kMagnetOFuse };

/// "odometry-imu" | "odometry-mag" | "magnetofuse" -> ChipMethod (throws std::invalid_argument).
ChipMethod parse_chip_method(const std::string& name);
/// Method name as on the command line.
std::string method_name(ChipMethod m);

/// Writes every register from the configuration, the IMU scale and the host calibration `cal` for
/// `method`; throws std::invalid_argument for settings the chip does not implement (median/best
/// combine, Madgwick, a long axis that is not an IMU axis, more than 4 cameras, an accelerometer matrix
/// that is not a multiple of the identity). Returns true if a value was clamped.
bool configure_chip(Chip& chip, const golden::Config& config, const golden::ImuScale& imu,
                    const golden::method1::ImuCalibration& cal, ChipMethod method);
/// configure_chip on the fixed-point model.
bool configure_chip(model::Datapath& chip, const golden::Config& config, const golden::ImuScale& imu,
                    const golden::method1::ImuCalibration& cal, ChipMethod method);

/// `cal` as the chip's registers hold it (offsets, matrices and gyro scales rounded to their register
/// formats; the gyro scale registers carry the sample period `sample_period_s`, s), so that the float
/// pipeline can run on exactly the numbers the chip was given.
golden::method1::ImuCalibration programmed_calibration(const model::Datapath& chip, const golden::ImuScale& imu,
                                                       double sample_period_s, golden::method1::ImuCalibration cal);

/// Chip inputs of one capsule sample (no host fix).
model::ChipInput chip_input(const golden::CapsuleSample& s);
/// Chip inputs of one belt sample's cameras plus an optional host fix (position m, moment direction).
model::ChipInput chip_input(const std::vector<golden::CameraReport>& cameras, const golden::fusion::MagFix* fix);

/// Result of a fixed-point run: the track (float columns as the float localizers) and the chip trace.
struct FixedRun {
  std::vector<golden::TrackSample> track;  ///< same rows and columns as the float method's track
  model::Trace trace;                      ///< registers and every record the chip saw
  std::vector<std::size_t> row_record;     ///< record index of each track row
};

/// Method 1 on the chip with calibration `cal`: every capsule sample goes through the chip (it lives in
/// the capsule); a track row is written for each delivered sample, at the float method's time, in the
/// output frame of golden's output_frame(). `make_chip` makes the chip (empty: the fixed-point model).
FixedRun run_fixed_method1(const golden::RunData& run, const golden::Config& config,
                           const golden::method1::ImuCalibration& cal, const ChipMaker& make_chip = {});
/// Method 1 on the chip with the host calibration of golden::method1::host_calibration().
FixedRun run_fixed_method1(const golden::RunData& run, const golden::Config& config,
                           const ChipMaker& make_chip = {});

/// Method 2 on the chip from the magnetic fixes (float host solver): the host sends golden's aged fix
/// (fusion::AgedFix) with every belt sample from the first fix on.
FixedRun run_fixed_method2(const std::vector<golden::BeltSample>& belt, const std::vector<golden::fusion::MagFix>& fixes,
                           const std::vector<std::size_t>& available_at, const golden::Config& config,
                           const golden::ImuScale& imu, ChipMethod method, const ChipMaker& make_chip = {});

/// Method 2 on the chip one belt sample at a time, for a caller that learns the belt samples and the
/// host's fixes as time goes on (the system model, host/system); run_fixed_method2 is this over a whole
/// run, so both run the same host steps. The vectors are the caller's and may grow between steps.
class Method2Stream {
 public:
  /// Configures a fresh chip from `make_chip` (empty: the fixed-point model) for `method` (odometry-mag or
  /// magnetofuse). `belt`, `fixes` and `available_at` (fixes sorted by the belt sample at which each
  /// became available) must outlive the stream.
  Method2Stream(const std::vector<golden::BeltSample>& belt, const std::vector<golden::fusion::MagFix>& fixes,
                const std::vector<std::size_t>& available_at, const golden::Config& config,
                const golden::ImuScale& imu, ChipMethod method, const ChipMaker& make_chip = {});
  Method2Stream(const Method2Stream&) = delete;  // the chip may be a view of dp_
  Method2Stream& operator=(const Method2Stream&) = delete;
  /// Runs belt sample `k` (call for k = 0, 1, 2, ... in order, once belt[k] and every fix available at
  /// k are in the vectors): the cameras and golden's aged fix through the chip. Returns the track row,
  /// or nothing before the first fix (as the float track).
  std::optional<golden::TrackSample> step(std::size_t k);
  /// The run so far (track rows, trace, row records).
  const FixedRun& result() const { return out_; }
  /// Moves the run out; the stream is done.
  FixedRun take() { return std::move(out_); }

 private:
  const std::vector<golden::BeltSample>& belt_;
  ChipMethod method_;
  model::Datapath dp_;
  std::unique_ptr<Chip> chip_;
  golden::fusion::AgedFix aged_;
  FixedRun out_;
};

/// Whole method from run data (Method 2 runs the float magnetic solver first).
FixedRun run_fixed(const golden::RunData& run, const golden::Config& config, ChipMethod method,
                   const ChipMaker& make_chip = {});

/// How often the chip's magnetic rejection fired over a trace: every record's live MagIgnored and MagRecovery
/// flags, counted by golden's rule (the float pipeline's count of the same flags).
golden::method1::MagneticRejectionCount magnetic_rejection_count(const model::Trace& trace);

/// Adds the rejection count of an odometry-imu run to `options.notes` (other methods run no AHRS: nothing).
void note_magnetic_rejection(const FixedRun& run, ChipMethod method, const golden::Config& config,
                             const golden::LocalizeOptions& options);

/// Registers odometry-imu, odometry-mag and magnetofuse with --arith fixed in the localize registry.
void register_fixed_localizers();

}  // namespace wf::host
