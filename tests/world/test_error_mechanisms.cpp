// The testbed's error mechanisms (docs/testbed.md, "Error mechanisms"): each sensor sees the magnet at
// its own instant, the camera's slip grows with distance, the wall sticks at a start, the overlay
// changes only the keys it sets, and the capsule kind is checked.
#include "golden/testbed/ambient_field.hpp"
#include "golden/testbed/belt_magnetometers.hpp"
#include "golden/testbed/cameras.hpp"
#include "golden/testbed/rng.hpp"
#include "tests/world/exact_camera.hpp"
#include "golden/testbed/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace wf::golden {
namespace {

// A belt without errors or noise in a field-free room, so a reading is the magnet's field alone.
struct CleanBelt {
  BeltMagnetometerSettings s;
  AmbientFieldSettings as;
  CleanBelt() {
    s.position_error_m = 0.0;
    s.misalignment_rad = 0.0;
    s.gain_error = 0.0;
    s.noise_rms_T = 0.0;
    s.lsb_T = 1e-12;
    as.intensity_T = 0.0;
    as.gradient_T_per_m = 0.0;
    as.interference_components = 0;
  }
};

// One reading of `magnet` through a belt built from `c` in its room (generator seed 1; the clean belt draws
// nothing that changes a reading).
struct CleanReading {
  BeltMagnetometers belt;
  std::vector<Vec3> b_T;
};
CleanReading read_clean(const CleanBelt& c, const MagnetView& magnet) {
  Rng rng(1);
  const AmbientField ambient(c.as, rng);
  CleanReading r{BeltMagnetometers(c.s, rng), {}};
  r.belt.measure(magnet, Rigid{}, ambient, 1.0, rng, r.b_T);
  return r;
}

TEST(ErrorMechanisms, TransferLatencyShowsTheMagnetWhereItWas) {
  CleanBelt c;
  const CylinderMagnet magnet;
  // Moving at 7 cm/s along x: 40 ms late it was 2.8 mm back.
  const MagnetView moving{&magnet, Vec3(0.05, 0.05, 0.07), Vec3::UnitX(), Vec3(0.07, 0.0, 0.0), Vec3::Zero()};
  const MagnetView earlier{&magnet, Vec3(0.05 - 0.0028, 0.05, 0.07), Vec3::UnitX(), Vec3::Zero(), Vec3::Zero()};
  c.s.transfer_latency_s = 0.04;
  const std::vector<Vec3> a = read_clean(c, moving).b_T;
  c.s.transfer_latency_s = 0.0;
  const std::vector<Vec3> b = read_clean(c, earlier).b_T;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i] - b[i]).norm(), 1e-9) << i;
}

TEST(ErrorMechanisms, ReadIntervalOrdersTheSensors) {
  CleanBelt c;
  c.s.read_interval_s = 0.002;
  const CylinderMagnet magnet;
  const Vec3 v(0.07, 0.0, 0.0);
  const MagnetView moving{&magnet, Vec3(0.05, 0.05, 0.07), Vec3::UnitX(), v, Vec3::Zero()};
  const CleanReading r = read_clean(c, moving);
  const BeltMagnetometers& belt = r.belt;
  const std::vector<Vec3>& out = r.b_T;
  // Sensor 0 is read first, (n - 1) intervals before the scan completes; the last one at its end.
  const double n = static_cast<double>(belt.size());
  const Vec3 p0 = moving.position_m - (n - 1.0) * 0.002 * v;
  EXPECT_LT((out[0] - cylinder_field(magnet, Vec3::UnitX(), belt.actual_position(0) - p0)).norm(), 1e-9);
  const std::size_t last = belt.size() - 1;
  EXPECT_LT((out[last] - cylinder_field(magnet, Vec3::UnitX(), belt.actual_position(last) - moving.position_m)).norm(),
            1e-9);
}

TEST(ErrorMechanisms, MainsFieldDoesNotCancelAcrossSensorsSampledApart) {
  CleanBelt c;
  c.as.mains_rms_T = 10e-6;
  Rng rng(3);
  const AmbientField ambient(c.as, rng);
  c.s.odr_hz = 80.0;
  const BeltMagnetometers belt(c.s, rng);
  std::vector<Vec3> out;
  double diff = 0.0;
  for (int k = 0; k < 200; ++k) {
    belt.measure(MagnetView{}, Rigid{}, ambient, 0.02 * k, rng, out);
    diff += (out[0] - out[1]).squaredNorm();
  }
  EXPECT_GT(std::sqrt(diff / 200.0), 2e-6);  // sampled up to 12.5 ms apart: a large part of 10 uT differs
}

/// A squeezed wall moving past camera 0 by `step_m` per sample at `speed_mps`: the distance its counts
/// add up to over `samples` samples, m.
double counted_m(Cameras& cams, const CameraSettings& s, double step_m, double speed_mps, int samples, Rng& rng) {
  CameraInput in;
  in.squeezed = true;
  in.axial_m = step_m;
  in.speed_mps = speed_mps;
  std::vector<CameraReport> out;
  double counts = 0.0;
  for (int k = 0; k < samples; ++k) {
    cams.sample(in, rng, out);
    counts += out[0].dx;
  }
  return counts * s.count_m;
}

TEST(ErrorMechanisms, SlipGrowsWithDistance) {
  CameraSettings s = test::exact_camera(1);
  s.slip_growth_per_m = 0.1;
  Rng rng(1);
  Cameras cams(s, rng);
  // 60 cm in 1 mm steps: the mean slip over it is 0.1 * 0.3 m = 3 %.
  EXPECT_NEAR(counted_m(cams, s, 0.001, 0.05, 600, rng) / 0.6, 0.97, 0.002);
}

TEST(ErrorMechanisms, TheWallSticksAtEachStart) {
  CameraSettings s = test::exact_camera(1);
  s.squeeze_stick_m = 0.0005;
  Rng rng(1);
  Cameras cams(s, rng);
  // 10 mm forward, 10 mm back: 0.5 mm lost at each start, the same both ways.
  const double forth_m = counted_m(cams, s, 0.0002, 0.01, 50, rng);
  const double back_m = counted_m(cams, s, -0.0002, 0.01, 50, rng);
  EXPECT_NEAR(forth_m + back_m, 0.0, 0.0001);
  (void)counted_m(cams, s, 0.0, 0.0, 1, rng);  // one sample at rest
  EXPECT_NEAR(counted_m(cams, s, 0.0002, 0.01, 50, rng), 0.0095, 0.0001);
}

const char* kScenario = R"(
[scenario]
name = "t"
duration_s = 1.0
[path]
length_m = 0.05
[capsule]
kind = "method1"
[sensors.camera]
count = 4
first_angle_deg = 10.0
)";

TEST(ErrorMechanisms, OverlayChangesOnlyItsKeys) {
  Scenario sc = parse_scenario(kScenario, "t.toml");
  EXPECT_EQ(sc.capsule.kind, CapsuleKind::kMethod1);
  EXPECT_FALSE(sc.capsule.has_magnet);
  apply_scenario_overlay(sc, "[sensors.camera]\nslip_mean = 0.03\n[sensors.belt]\ntransfer_latency_s = 0.02\n"
                             "[capsule]\nmagnet_tilt_rms_deg = 2.0\n", "overlay.toml");
  EXPECT_DOUBLE_EQ(sc.camera.slip_mean, 0.03);
  EXPECT_EQ(sc.camera.count, 4);
  EXPECT_NEAR(sc.camera.first_angle_rad * 180.0 / 3.14159265358979323846, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(sc.belt.transfer_latency_s, 0.02);
  EXPECT_NEAR(sc.capsule.magnet_tilt_rms_rad, 2.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_EQ(sc.capsule.kind, CapsuleKind::kMethod1);
  EXPECT_THROW(apply_scenario_overlay(sc, "[capsule]\nmagnet = true\n", "overlay.toml"), ScenarioError);
}

TEST(ErrorMechanisms, Method1CapsuleHasNoMagnet) {
  std::string text = kScenario;
  text.replace(text.find("kind = \"method1\""), 16, "kind = \"method1\"\nmagnet = true");
  try {
    (void)parse_scenario(text, "t.toml");
    FAIL() << "a method1 capsule with a magnet was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("capsule.magnet"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wf::golden
