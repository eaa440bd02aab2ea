// The simulator: deterministic per seed, truth consistent with the path, disturbances in the right frames.
#include "golden/common/io/run_dir.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wf::golden {
namespace {

Scenario load(const std::string& name) { return load_scenario("golden/scenarios/" + name + ".toml"); }

bool same_vec(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

bool same_cameras(const std::vector<CameraReport>& a, const std::vector<CameraReport>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].dx != b[i].dx || a[i].dy != b[i].dy || a[i].squal != b[i].squal) return false;
  }
  return true;
}

/// Bitwise equality of every simulated value.
bool identical(const RunData& a, const RunData& b) {
  if (a.truth.size() != b.truth.size() || a.belt.size() != b.belt.size() || a.capsule.size() != b.capsule.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.truth.size(); ++k) {
    const auto& x = a.truth[k];
    const auto& y = b.truth[k];
    if (x.t_s != y.t_s || x.arc_length_m != y.arc_length_m || x.path_length_m != y.path_length_m ||
        !same_vec(x.p_lumen_m, y.p_lumen_m) || !same_vec(x.p_body_m, y.p_body_m) || !same_vec(x.p_belt_m, y.p_belt_m) ||
        !same_vec(x.moment_belt_Am2, y.moment_belt_Am2) || x.q_body.coeffs() != y.q_body.coeffs() ||
        x.gut_moving != y.gut_moving || x.belt_moving != y.belt_moving) {
      return false;
    }
  }
  for (std::size_t k = 0; k < a.belt.size(); ++k) {
    if (a.belt[k].b_T.size() != b.belt[k].b_T.size() || !same_cameras(a.belt[k].cameras, b.belt[k].cameras)) return false;
    for (std::size_t i = 0; i < a.belt[k].b_T.size(); ++i) {
      if (!same_vec(a.belt[k].b_T[i], b.belt[k].b_T[i])) return false;
    }
  }
  for (std::size_t k = 0; k < a.capsule.size(); ++k) {
    const auto& x = a.capsule[k];
    const auto& y = b.capsule[k];
    if (x.timer != y.timer || x.accel != y.accel || x.gyro != y.gyro || x.mag != y.mag ||
        x.delivered != y.delivered || !same_cameras(x.cameras, y.cameras)) {
      return false;
    }
  }
  return true;
}

TEST(Simulator, SameSeedIdenticalDifferentSeedDiffers) {
  const Scenario sc = load("l_shape");
  const RunData a = simulate(sc, 11);
  const RunData b = simulate(sc, 11);
  const RunData c = simulate(sc, 12);
  EXPECT_EQ(a.truth.size(), 1500U);
  EXPECT_TRUE(identical(a, b));
  EXPECT_FALSE(identical(a, c));
  EXPECT_EQ(a.seed, 11U);
  EXPECT_EQ(a.scenario_name, "l_shape");
  EXPECT_EQ(a.scenario_toml, sc.source_text);
}

// A run cut at max_samples is the whole run's beginning, so a sweep point that keeps 500 samples measures
// the same samples as before, without simulating the rest.
TEST(Simulator, MaxSamplesSimulatesTheWholeRunsFirstSamples) {
  const Scenario sc = load("l_shape");
  RunData whole = simulate(sc, 11);
  const RunData cut = simulate(sc, 11, {}, 400);
  ASSERT_EQ(cut.truth.size(), 400U);
  whole.truth.resize(400);
  whole.belt.resize(400);
  whole.capsule.resize(400);
  EXPECT_TRUE(identical(cut, whole));
  EXPECT_EQ(simulate(sc, 11, {}, 100000).truth.size(), 1500U);  // a limit past the end keeps the whole run
}

/// Mean gyro reading over the first `n` capsule samples (the capsule is still there), LSB.
Vec3 still_gyro_mean(const RunData& run, std::size_t n) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) sum += Vec3(run.capsule[k].gyro[0], run.capsule[k].gyro[1], run.capsule[k].gyro[2]);
  return sum / static_cast<double>(n);
}

TEST(Simulator, DeviceSeedKeepsTheDevicesAndNothingElse) {
  Scenario sc = load("line_150mm");
  ASSERT_EQ(sc.info.device_seed, std::optional<std::uint64_t>(1));  // the committed scenarios: the bench's device
  sc.info.device_seed.reset();
  const RunData own = simulate(sc, 2);  // no device seed: the run's seed draws the devices too
  EXPECT_EQ(own.device_seed, 2U);
  sc.info.device_seed = 2;
  EXPECT_TRUE(identical(simulate(sc, 2), own));  // naming the run's own seed changes nothing
  sc.info.device_seed = 1;
  const RunData other_noise = simulate(sc, 2);
  EXPECT_EQ(other_noise.device_seed, 1U);
  sc.info.device_seed.reset();
  const RunData device1 = simulate(sc, 1);
  // Same device, other noise: the gyro's fixed bias is the same (its mean over 1 s differs by the noise's
  // share only), while another device's bias differs by the bias spread.
  const Vec3 bias1 = still_gyro_mean(device1, 50);
  EXPECT_LT((still_gyro_mean(other_noise, 50) - bias1).norm(), 2.0);
  EXPECT_GT((still_gyro_mean(own, 50) - bias1).norm(), 10.0);
  EXPECT_FALSE(identical(other_noise, device1));  // the noise is the run's
}

TEST(Simulator, DeviceSeedFromTheScenarioFile) {
  std::string text = load("line_150mm").source_text;
  ASSERT_NE(text.find("device_seed = 1"), std::string::npos);  // every committed scenario names one
  text.replace(text.find("device_seed = 1"), 15, "device_seed = 7");
  EXPECT_EQ(parse_scenario(text, "t.toml").info.device_seed, std::optional<std::uint64_t>(7));
  text.replace(text.find("device_seed = 7"), 15, "device_seed = -1");
  EXPECT_THROW(parse_scenario(text, "t.toml"), ScenarioError);
}

TEST(Simulator, ADisturbanceChangesTheMagnetometersAndNothingElse) {
  // line_600mm_disturbed is line_600mm plus one dipole: without it, the same run bit for bit (a disturbance
  // draws no random numbers); with it, only the IMU magnetometer and the belt's fields change.
  Scenario sc = load("line_600mm_disturbed");
  ASSERT_EQ(sc.ambient.disturbances.size(), 1U);
  sc.info.duration_s = 40.0;  // past mid-path (x = 0.30 m at t = 32 s), where the object is closest
  Scenario plain = load("line_600mm");
  plain.info.duration_s = sc.info.duration_s;
  const RunData disturbed = simulate(sc, 1);
  const RunData reference = simulate(plain, 1);
  sc.ambient.disturbances.clear();
  EXPECT_TRUE(identical(simulate(sc, 1), reference));
  ASSERT_EQ(disturbed.capsule.size(), reference.capsule.size());
  bool mag_differs = false;
  bool belt_differs = false;
  for (std::size_t k = 0; k < disturbed.capsule.size(); ++k) {
    const auto& d = disturbed.capsule[k];
    const auto& r = reference.capsule[k];
    EXPECT_EQ(d.accel, r.accel);
    EXPECT_EQ(d.gyro, r.gyro);
    EXPECT_TRUE(same_cameras(d.cameras, r.cameras));
    mag_differs = mag_differs || d.mag != r.mag;
    for (std::size_t i = 0; i < disturbed.belt[k].b_T.size(); ++i)
      belt_differs = belt_differs || !same_vec(disturbed.belt[k].b_T[i], reference.belt[k].b_T[i]);
  }
  EXPECT_TRUE(mag_differs);
  EXPECT_TRUE(belt_differs);
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Simulator, SameSeedGivesByteIdenticalRunDirectories) {
  const Scenario sc = load("peristalsis_150mm");
  const auto dir = std::filesystem::temp_directory_path() / ("wf_world_test_identical_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  io::write_run_directory(dir / "a", simulate(sc, 5));
  io::write_run_directory(dir / "b", simulate(sc, 5));
  io::write_run_directory(dir / "c", simulate(sc, 6));
  for (const char* f : {"truth.csv", "belt.csv", "capsule.csv", "scenario.toml", "meta.json"}) {
    const std::string a = file_bytes(dir / "a" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, file_bytes(dir / "b" / f)) << f;
  }
  EXPECT_NE(file_bytes(dir / "a" / "belt.csv"), file_bytes(dir / "c" / "belt.csv"));
  EXPECT_EQ(file_bytes(dir / "a" / "scenario.toml"), sc.source_text);
  std::filesystem::remove_all(dir);
}

TEST(Simulator, TruthIsConsistentWithPathArcLength) {
  const Scenario sc = load("l_shape");
  const RunData run = simulate(sc);
  double chords = 0.0;
  for (std::size_t k = 1; k < run.truth.size(); ++k) {
    const auto& p = run.truth[k - 1];
    const auto& q = run.truth[k];
    const double chord = (q.p_lumen_m - p.p_lumen_m).norm();
    const double ds = q.path_length_m - p.path_length_m;
    EXPECT_LE(chord, ds + 1e-12);
    EXPECT_NEAR(chord, ds, 1e-7);
    chords += chord;
    EXPECT_NEAR(q.heading_body.norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(run.truth.back().path_length_m, 0.19, 1e-9);
  EXPECT_NEAR(chords, 0.19, 1e-6);
  EXPECT_NEAR(run.truth.back().arc_length_m, 0.19, 1e-9);
  // No disturbance: the three frames agree, and the moment follows the heading.
  for (const auto& t : run.truth) {
    EXPECT_TRUE(t.p_lumen_m.isApprox(t.p_body_m, 1e-15));
    EXPECT_TRUE(t.p_body_m.isApprox(t.p_belt_m, 1e-15));
    EXPECT_NEAR((t.moment_belt_Am2.normalized() - t.heading_body).norm(), 0.0, 1e-12);
  }
}

TEST(Simulator, CapsuleAtRestSeesGravityAndTheCamerasCount) {
  const Scenario sc = load("line_150mm");
  const RunData run = simulate(sc);
  const auto& first = run.capsule.front();
  // Thesis mounting (Fig 3.13): at rest the accelerometer's y axis points down and reads -g.
  EXPECT_NEAR(first.accel[1] * run.imu_scale.accel_mps2_per_lsb, -9.81, 0.5);
  EXPECT_NEAR(first.accel[2] * run.imu_scale.accel_mps2_per_lsb, 0.0, 0.5);
  long dx = 0;
  for (const auto& c : run.capsule) dx += c.cameras[0].dx;
  // Camera 0 faces down onto the wall: it counts 150 mm within its scale error and slip.
  EXPECT_NEAR(dx * sc.camera.count_m, 0.15, 0.015);
  EXPECT_EQ(run.capsule.front().cameras.size(), 4U);
}

TEST(Simulator, GutMotionMovesBodyNotLumenAndCamerasSeeNothing) {
  const Scenario sc = load("relative_motion_m1");
  const RunData run = simulate(sc);
  double max_body = 0.0;
  std::vector<long> sums(run.capsule.front().cameras.size(), 0);
  bool any_window = false;
  for (std::size_t k = 0; k < run.truth.size(); ++k) {
    const auto& t = run.truth[k];
    EXPECT_TRUE(t.p_lumen_m.isApprox(run.truth.front().p_lumen_m, 1e-15));
    max_body = std::max(max_body, (t.p_body_m - t.p_lumen_m).norm());
    any_window = any_window || t.gut_moving;
    for (std::size_t i = 0; i < sums.size(); ++i) {
      if (run.capsule[k].cameras[i].squal > 0) sums[i] += run.capsule[k].cameras[i].dx;
    }
  }
  EXPECT_GT(max_body, 0.02);
  EXPECT_TRUE(any_window);
  for (const long s : sums) EXPECT_LE(std::abs(s), 3);  // in contact: no motion beyond noise
}

TEST(Simulator, GutShiftLeavesTheNetTwoCentimetres) {
  const Scenario sc = load("gut_motion_shift");
  const RunData run = simulate(sc);
  const auto& last = run.truth.back();
  EXPECT_NEAR((last.p_body_m - last.p_lumen_m).z(), 0.02, 1e-9);
  EXPECT_NEAR(last.arc_length_m, 0.08, 1e-9);
}

TEST(Simulator, BeltMotionMovesTheBeltFrameOnly) {
  const Scenario sc = load("belt_motion_1");
  const RunData run = simulate(sc);
  const auto& last = run.truth.back();
  EXPECT_TRUE(last.p_body_m.isApprox(run.truth.front().p_body_m, 1e-15));
  EXPECT_NEAR((last.p_belt_m - last.p_body_m).y(), -0.01, 1e-9);  // belt moved +1 cm in y
  bool window = false;
  for (const auto& t : run.truth) window = window || t.belt_moving;
  EXPECT_TRUE(window);
}

TEST(Simulator, BeltSeesTheMagnet) {
  const Scenario sc = load("stationary_60s");
  const RunData run = simulate(sc);
  // Sensor 4 sits under the capsule (belt centre): the horizontal magnet gives about -m mu0/(4 pi z^3).
  const Vec3& b = run.belt.front().b_T[4];
  EXPECT_NEAR(b.x(), -1e-7 * 0.975 / std::pow(0.07, 3), 60e-6);
  EXPECT_EQ(run.belt.front().b_T.size(), 9U);
  for (const auto& c : run.capsule) EXPECT_TRUE(c.delivered);  // 7 cm from the logger
}

}  // namespace
}  // namespace wf::golden
