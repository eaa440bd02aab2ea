// The simulation loop: kinematics at each sample, then every sensor.
#include "golden/testbed/simulator.hpp"

#include "golden/testbed/kinematics.hpp"

#include "golden/common/io/limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace wf::golden {
namespace {

constexpr double kDiffStep_s = 0.005;   // finite-difference step for acceleration and rate, s
constexpr int kProgressSteps = 200;     // progress callbacks per run
constexpr double kTimerWrap = 65536.0;  // the capsule timer is 16 bits
constexpr std::size_t kHeapBlockOverhead = 32;  // bytes the allocator adds to each vector's block (estimate)
constexpr int kVectorsPerSample = 3;            // belt fields, belt cameras, capsule cameras

/// Memory one simulated sample takes in RunData, bytes: the three records and their vectors.
std::size_t bytes_per_sample(std::size_t magnetometers, std::size_t cameras) {
  return sizeof(TruthSample) + sizeof(BeltSample) + sizeof(CapsuleSample) + magnetometers * sizeof(Vec3) +
         2 * cameras * sizeof(CameraReport) + kVectorsPerSample * kHeapBlockOverhead;
}

/// Angular rate (capsule frame) from attitudes h before and after, rad/s.
Vec3 body_rate(const Eigen::Matrix3d& before, const Eigen::Matrix3d& after, double h) {
  const Eigen::AngleAxisd rel(before.transpose() * after);
  return rel.axis() * (rel.angle() / (2.0 * h));
}

}  // namespace

RunData simulate(const Scenario& sc) { return simulate(sc, sc.info.seed); }

RunData simulate(const Scenario& sc, std::uint64_t seed, const ProgressFn& progress, std::size_t max_samples) {
  // A device's fixed errors come from the device seed, everything that changes from run to run from the
  // run's seed; each from its own stream, so one mechanism's draws never shift another's.
  const std::uint64_t device_seed = sc.info.device_seed.value_or(seed);
  Rng motion_rng(derive_seed(seed, "motion"));
  Rng belt_err_rng(derive_seed(device_seed, "belt-errors"));
  Rng belt_noise(derive_seed(seed, "belt-noise"));
  Rng imu_err_rng(derive_seed(device_seed, "imu-errors"));
  Rng imu_noise(derive_seed(seed, "imu-noise"));
  Rng cam_err_rng(derive_seed(device_seed, "camera-errors"));
  Rng cam_noise(derive_seed(seed, "camera-noise"));
  Rng ambient_rng(derive_seed(seed, "ambient"));
  Rng link_rng(derive_seed(seed, "link"));
  Rng mount_rng(derive_seed(device_seed, "magnet-mount"));
  Rng holder_rng(derive_seed(seed, "holder-jitter"));

  const Kinematics kin(sc, motion_rng);
  const AmbientField ambient(sc.ambient, ambient_rng);
  const BeltMagnetometers belt(sc.belt, belt_err_rng);
  const double dt = 1.0 / sc.info.sample_rate_hz;
  const CylinderMagnet* magnet = sc.capsule.has_magnet ? &sc.capsule.magnet : nullptr;
  const Vec3 magnet_at_imu = magnet != nullptr
                                 ? cylinder_field(*magnet, Vec3::UnitX(), sc.imu.mag_offset_from_magnet_m)
                                 : Vec3::Zero();
  Imu imu(sc.imu, magnet_at_imu, dt, imu_err_rng);
  Cameras cameras(sc.camera, cam_err_rng);
  RfLink link(sc.link);
  const Vec3 logger(sc.link.logger_x_m, sc.link.logger_y_m, sc.link.logger_z_m);
  const double moment = magnet != nullptr ? magnet->moment_Am2() : 0.0;
  const Vec3 gravity(0.0, 0.0, -sc.imu.gravity_mps2);
  // How the magnet sits in the capsule (capsule frame): offset of its centre, and its axis.
  const double off = sc.capsule.magnet_offset_rms_m;
  const double tilt = sc.capsule.magnet_tilt_rms_rad;
  const Vec3 magnet_offset = off > 0.0 ? Vec3(mount_rng.normal(off), mount_rng.normal(off), mount_rng.normal(off))
                                       : Vec3::Zero();
  const Vec3 magnet_axis = tilt > 0.0 ? Vec3(1.0, mount_rng.normal(tilt), mount_rng.normal(tilt)).normalized()
                                      : Vec3::UnitX();
  const bool mounted_exactly = off == 0.0 && tilt == 0.0;
  const double inv_2h = 1.0 / (2.0 * kDiffStep_s);
  ArmHold arm(sc.capsule.holder, dt, holder_rng);

  RunData run;
  run.scenario_toml = sc.source_text;
  run.scenario_name = sc.info.name;
  run.seed = seed;
  run.device_seed = device_seed;
  run.sample_period_s = dt;
  run.capsule_timer_hz = sc.capsule.timer_hz;
  run.imu_scale = imu.scale();
  const auto whole = static_cast<std::size_t>(std::llround(sc.info.duration_s * sc.info.sample_rate_hz));
  const std::size_t n = max_samples > 0 ? std::min(whole, max_samples) : whole;
  const std::size_t per_sample = bytes_per_sample(sc.belt.positions_m.size(), static_cast<std::size_t>(sc.camera.count));
  io::check_memory(static_cast<std::uintmax_t>(n) * per_sample,
                   fmt::format("simulating '{}' ({} samples of {} bytes: {} s at {} Hz)", sc.info.name, n, per_sample,
                               sc.info.duration_s, sc.info.sample_rate_hz));
  run.truth.reserve(n);
  run.belt.reserve(n);
  run.capsule.reserve(n);

  const std::size_t progress_every = n / kProgressSteps + 1;
  std::optional<CapsulePose> prev;
  const double h = kDiffStep_s;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const CapsulePose pose = kin.at(t);
    const CapsulePose before = kin.at(t - h);
    const CapsulePose after = kin.at(t + h);

    TruthSample tr;
    tr.t_s = t;
    tr.arc_length_m = pose.s - sc.capsule.start_arc_m;
    tr.path_length_m = kin.motion().travelled(t);
    tr.p_lumen_m = pose.p_lumen;
    tr.p_body_m = pose.p_body;
    tr.p_belt_m = pose.p_belt;
    tr.q_body = Quat(pose.R_body).normalized();
    tr.heading_body = pose.R_body.col(0);
    tr.moment_belt_Am2 = moment * pose.R_belt.col(0);
    tr.gut_moving = kin.gut().active(t);
    tr.belt_moving = kin.belt().active(t);

    CapsuleSample cs;
    cs.t_s = t;
    cs.timer = static_cast<std::uint16_t>(std::fmod(std::round(t * sc.capsule.timer_hz), kTimerWrap));
    ImuInput in;
    const Vec3 accel = (after.p_body - 2.0 * pose.p_body + before.p_body) / (h * h);
    in.specific_force_mps2 = pose.R_body.transpose() * (accel - gravity);
    in.rate_rad_s = body_rate(before.R_body, after.R_body, h);
    in.field_T = pose.R_body.transpose() * ambient.at(pose.p_body, t);
    imu.sample(in, imu_noise, cs.accel, cs.gyro, cs.mag);

    CameraInput ci;
    const double ds = prev ? pose.s - prev->s : 0.0;
    ci.axial_m = ds;
    ci.roll_rad = prev ? pose.roll - prev->roll : 0.0;
    ci.speed_mps = std::abs(ds) / dt;
    ci.down_capsule = pose.R_body.transpose() * Vec3(0.0, 0.0, -1.0);
    ci.squeezed = kin.motion().squeezed(t);
    ci.capsule_diameter_m = sc.capsule.diameter_m;
    ci.lumen_diameter_m = sc.path.lumen_diameter_m;
    cameras.sample(ci, cam_noise, cs.cameras);
    cs.delivered = link.deliver((pose.p_belt - logger).norm(), link_rng);

    BeltSample bs;
    bs.t_s = t;
    MagnetView mv;
    mv.magnet = magnet;
    if (mounted_exactly) {
      mv.position_m = pose.p_belt;
      mv.axis = pose.R_belt.col(0);
    } else {
      mv.position_m = pose.p_belt + pose.R_belt * magnet_offset;
      mv.axis = pose.R_belt * magnet_axis;
    }
    // Rates for the sensors' own sampling instants (docs/testbed.md, "Belt timing").
    mv.velocity_mps = (after.p_belt + after.R_belt * magnet_offset - before.p_belt - before.R_belt * magnet_offset) * inv_2h;
    mv.axis_rate_per_s = (after.R_belt * magnet_axis - before.R_belt * magnet_axis) * inv_2h;
    // The magnet is where the arm really holds the capsule (the truth is where it is programmed to).
    if (arm.active()) {
      arm.step(mv.velocity_mps, std::abs(after.s - before.s) * inv_2h, holder_rng);
      mv.position_m += arm.wander();
      mv.position_m += arm.lag();
      mv.position_m += arm.drag();
    }
    belt.measure(mv, pose.belt, ambient, t, belt_noise, bs.b_T);
    bs.cameras = belt_cameras(cs);

    run.truth.push_back(tr);
    run.capsule.push_back(std::move(cs));
    run.belt.push_back(std::move(bs));
    prev = pose;
    if (progress && k % progress_every == 0) progress(static_cast<double>(k) / static_cast<double>(n));
  }
  if (progress) progress(1.0);
  return run;
}

}  // namespace wf::golden
