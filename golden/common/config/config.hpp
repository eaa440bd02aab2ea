#pragma once
// The typed configuration of every golden method: one struct per TOML section of
// golden/common/config/thesis.toml, keys named after the thesis's variables in lower case (Fig 5.12).
// Member defaults equal thesis.toml (a test holds them equal). Units are in the names or comments.
#include <array>
#include <cstddef>
#include <string>
#include <cstdint>
#include <optional>
#include <vector>

namespace wf::golden {

/// A point or direction with three components (units given by the field that holds it).
using Triple = std::array<double, 3>;
/// A 3x3 matrix, row-major: m[row][col].
using Matrix3 = std::array<Triple, 3>;

/// [fusion]: complementary fusion of Method 2 and the camera count scale (Fig 5.12).
struct FusionConfig {
  double alpha_min = 0.01;       ///< smallest fusion coefficient alpha, unitless
  double alpha_max = 0.1;        ///< largest fusion coefficient alpha, unitless
  double disp_alpha_max = 70.0;  ///< |D_mx| at which alpha reaches alpha_max, camera counts per sample
  double dx_coef = 0.0035;       ///< side-wall camera scale, cm per count (Fig 5.12)
};

/// [belt]: the magnetometer belt (Fig 5.12 MAG_SESNOR_COORD, in that order).
struct BeltConfig {
  std::vector<Triple> sensor_positions_cm = {{10, 10, 0}, {10, 5, 0}, {10, 0, 0}, {5, 10, 0}, {5, 5, 0},
                                             {5, 0, 0},   {0, 10, 0}, {0, 5, 0},  {0, 0, 0}};
  double sample_period_s = 0.02;  ///< belt sample period, s
};

/// [magnet]: the capsule's permanent magnet.
struct MagnetConfig {
  double moment_Am2 = 1.0;  ///< magnitude of the magnetic moment, A*m^2 (m = Br*V/mu0)
};

/// [optimizer]: PSO and Levenberg-Marquardt of the magnetic solver (Fig 5.12).
struct OptimizerConfig {
  double pso_c1 = 0.5;        ///< PSO cognitive coefficient, unitless
  double pso_c2 = 0.3;        ///< PSO social coefficient, unitless
  double pso_w = 0.9;         ///< PSO inertia weight, unitless
  int pso_particles = 150;    ///< number of particles
  int pso_iterations = 150;   ///< number of iterations
  std::array<double, 6> bounds_lower = {-3, -3, -3, -1, -1, -1};  ///< a,b,c in cm; m,n,p unitless
  std::array<double, 6> bounds_upper = {15, 15, 15, 1, 1, 1};     ///< a,b,c in cm; m,n,p unitless
  int max_opt_cycle = 50;          ///< LM fixes before a new PSO
  int opt_avg_sample_num = 5;      ///< samples averaged per fix
  double update_loc_interval_ms = 100.0;  ///< interval between fixes, ms
};

/// [capsule]: the capsule hardware of Method 1 (chapter 3).
struct CapsuleConfig {
  int optic_sensor_num = 4;        ///< side-wall cameras on the capsule (OPTIC_SENSOR_NUM; 4 for Method 1)
  double timer_hz = 1000.0;        ///< capsule timer tick rate (capsule.csv columns A, B), ticks per s
  double sample_period_s = 0.02;   ///< nominal IMU sample period T_s (eq 3.2), s
  double mag_full_scale_uT = 4912.0;  ///< AK8963 range; a reading this large on any axis is clipped and not used, uT
  Triple imu_long_axis = {0, 0, 1};  ///< capsule long axis (direction of travel) in IMU axes (thesis: z)
};

/// [ahrs] kalman_*: the thesis's Kalman AHRS (docs/method1.md, "Kalman AHRS"). Defaults: the simulated
/// MPU-9250's noise figures (golden/testbed/imu.hpp) at the 50 Hz sample rate, and the capsule's motion.
struct KalmanAhrsConfig {
  double gyro_noise_dps = 0.07;           ///< gyro rate noise per sample (process noise), deg/s RMS
  double tilt_noise_deg = 0.5;            ///< tilt error of the accelerometer's quaternion (noise + motion), deg RMS
  double gd_rate_gain = 1.0;              ///< descent step = gain * angle turned this sample + floor (the adaptive step)
  double gd_step_floor_deg = 0.5;         ///< smallest descent step, deg (a still capsule is still levelled)
  int gd_iterations = 4;                  ///< descent iterations per sample (the step halves when one overshoots)
  double mag_heading_noise_deg = 2.0;     ///< yaw error of one magnetometer heading, deg RMS
  double initial_attitude_sd_deg = 10.0;  ///< attitude uncertainty after the TRIAD start, deg
};

/// [ahrs]: attitude filters (docs/method1.md). Hardware filter after x-io Fusion; Madgwick and the thesis's
/// Kalman AHRS for comparison.
struct AhrsConfig {
  std::string algorithm = "hardware";   ///< "hardware" (Fusion-like), "madgwick" or "kalman"
  double gain = 0.02;                   ///< feedback gain after start-up, 1/s per unit residual (time constant 1/gain: 50 s)
  double initial_gain = 10.0;           ///< feedback gain at start-up, ramped down to `gain`
  double initialisation_period_s = 3.0; ///< start-up ramp duration, s
  double gyroscope_range_dps = 250.0;   ///< gyroscope full scale; above 98 % of it the filter restarts, deg/s
  double acceleration_rejection_deg = 10.0;  ///< gravity residual above which accel is ignored, deg
  double magnetic_rejection_deg = 5.0;       ///< west residual above which mag is ignored, deg (docs/config.md)
  double recovery_trigger_period_s = 60.0;   ///< rejection time after which a sensor is forced back, s (> 1/gain)
  double madgwick_beta = 0.1;           ///< Madgwick gradient-descent gain, rad/s
  KalmanAhrsConfig kalman;              ///< the Kalman AHRS (keys kalman_*); its magnetic rejection is magnetic_rejection_deg
  double gyro_bias_still_s = 1.5;       ///< start-up window whose mean gyro is taken as residual bias, s (0 = off)
  double gyro_bias_still_max_std_dps = 0.3;  ///< the window counts as still only below this gyro std, deg/s
};

/// [odometry]: side-wall camera odometry (eq 3.5, 3.6).
struct OdometryConfig {
  int min_squal = 1;                  ///< camera surface quality at or above which it touches the wall
  std::string combine = "mean";       ///< how in-contact cameras' dx combine: "mean", "median", "best"
  Triple start_position_mm = {0, 0, 0};  ///< P_0 (eq 3.6), mm, in the output frame
  Triple start_heading = {0, 0, 0};  ///< if non-zero: turn the output frame about z so the heading at the end of the AHRS start-up points (horizontally) this way; for runs without a usable magnetometer
  double frame_yaw_deg = 0.0;  ///< output frame = AHRS earth frame (x magnetic north, z up) turned by this about z, deg
};

/// [calibration]: sensor corrections; `wcefuse calibrate` writes this section.
struct CalibrationConfig {
  Matrix3 imu_mag_s = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  ///< soft-iron matrix S (eq 3.3), unitless
  Triple imu_mag_b_uT = {0, 0, 0};   ///< hard-iron bias B (eq 3.3), uT
  Triple imu_gyro_bias_dps = {0, 0, 0};  ///< subtracted from the gyroscope, deg/s
  Triple imu_gyro_scale = {1, 1, 1};     ///< per-axis multiplier on the bias-corrected gyroscope, unitless
  Matrix3 imu_accel_s = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  ///< accelerometer scale/misalignment, unitless
  Triple imu_accel_b_mps2 = {0, 0, 0};   ///< accelerometer bias: corrected = S * raw + b, m/s^2
  std::vector<Triple> belt_offsets_uT;   ///< offset equalizer: added to each belt sensor, uT (empty: none)
  /// Belt soft iron (eq 5.10): per sensor, corrected = S·raw + b before the offset equalizer; empty: none.
  std::vector<Matrix3> belt_mag_s;       ///< S per belt sensor, unitless (3×3, rows)
  std::vector<Triple> belt_mag_b_uT;     ///< b per belt sensor, uT
  /// The device these corrections were fitted on (`wcefuse calibrate`: the run's meta.json device_seed); a
  /// calibration is refused on a run of another device (calibration_device_mismatch). None: any device.
  std::optional<std::uint64_t> device_seed;
};

/// Limits of the validation tables that the magnetic solver's own settings check (check_settings in
/// golden/algorithms/magnetic/settings.hpp) states too: generous, and tight enough that a typo cannot make
/// a run allocate without bound or never end (docs/config.md).
namespace config_limits {
inline constexpr double kMaxMomentAm2 = 1000.0;       ///< far above any capsule magnet (thesis: ~1 A m^2), A m^2
inline constexpr double kMaxPsoCoefficient = 10.0;    ///< PSO c1, c2, unitless
inline constexpr double kMaxPsoInertia = 2.0;         ///< PSO w, unitless
inline constexpr int kMaxPsoParticles = 100000;       ///< PSO swarm size
inline constexpr int kMaxPsoIterations = 100000;      ///< PSO iterations per run
inline constexpr double kMaxBoundCm = 1000.0;         ///< search box position bounds, +- cm
inline constexpr int kMaxCycle = 1000000;             ///< LM fixes between two PSO runs
inline constexpr int kMaxAveraged = 10000;            ///< belt samples averaged per fix
inline constexpr std::size_t kMaxBeltSensors = 1024;  ///< belt magnetometers
}  // namespace config_limits

/// [system]: the timed system model around the chip (`wcefuse system`, docs/system.md).
struct SystemConfig {
  double fix_latency_ms = 0.0;  ///< from the belt sample that completes a fix's window to the fix's arrival at the chip, ms
};

/// The whole configuration: one member per TOML section.
struct Config {
  FusionConfig fusion;
  BeltConfig belt;
  MagnetConfig magnet;
  OptimizerConfig optimizer;
  CapsuleConfig capsule;
  AhrsConfig ahrs;
  OdometryConfig odometry;
  CalibrationConfig calibration;
  SystemConfig system;
};

}  // namespace wf::golden
