// Sensor models: measured noise RMS equals the configured one; quantization, saturation, camera
// counting and clipping, wall contact, RF loss and its bursts.
#include "golden/testbed/ambient_field.hpp"
#include "golden/testbed/belt_magnetometers.hpp"
#include "golden/testbed/cameras.hpp"
#include "golden/testbed/imu.hpp"
#include "golden/testbed/magnet_field.hpp"
#include "golden/testbed/rf_link.hpp"
#include "golden/testbed/rng.hpp"
#include "tests/world/exact_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace wf::golden {
namespace {

constexpr int kSamples = 20000;

TEST(Rng, SameSeedSameNumbersAndStandardNormal) {
  Rng a(42);
  Rng b(42);
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kSamples * 5; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal());
    sum += x;
    sum2 += x * x;
  }
  const double n = kSamples * 5;
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 0.01);
  EXPECT_NE(derive_seed(1, "a"), derive_seed(1, "b"));
  EXPECT_NE(derive_seed(1, "a"), derive_seed(2, "a"));
}

TEST(AmbientField, DisturbanceIsTheDipoleFieldAndNoneByDefault) {
  AmbientFieldSettings s;
  EXPECT_TRUE(s.disturbances.empty());
  Rng r0(7);
  const AmbientField plain(s, r0);
  const Vec3 centre(0.30, 0.25, 0.07);
  const Vec3 moment(0.0, 0.5, 0.0);
  EXPECT_EQ(plain.disturbance_at(centre + Vec3(0.0, -0.2, 0.0)), Vec3::Zero());
  s.disturbances.push_back({centre, moment});
  Rng r1(7);
  const AmbientField disturbed(s, r1);  // the same draws: the disturbance takes none
  const double k = kMu0 / (4.0 * std::numbers::pi);
  const double t = 3.0;
  // On the moment's axis at 0.2 m: 2 k m / r^3 along the moment (12.5 uT); broadside: -k m / r^3.
  const Vec3 on_axis = centre + Vec3(0.0, -0.2, 0.0);
  const Vec3 d_axis = disturbed.at(on_axis, t) - plain.at(on_axis, t);
  EXPECT_NEAR(d_axis.y(), 2.0 * k * 0.5 / 0.008, 1e-15);
  EXPECT_NEAR(d_axis.x(), 0.0, 1e-18);
  EXPECT_NEAR(d_axis.z(), 0.0, 1e-18);
  EXPECT_NEAR(d_axis.y(), 12.5e-6, 1e-14);
  const Vec3 broadside = centre + Vec3(0.2, 0.0, 0.0);
  const Vec3 d_side = disturbed.at(broadside, t) - plain.at(broadside, t);
  EXPECT_NEAR(d_side.y(), -k * 0.5 / 0.008, 1e-15);
  EXPECT_NEAR(d_side.x(), 0.0, 1e-18);
  // Anywhere: the field of golden's dipole (eq 5.1), and the rest of the room unchanged.
  const Vec3 p(0.1, -0.2, 0.3);
  EXPECT_EQ(disturbed.disturbance_at(p), dipole_field(moment, p - centre));
  EXPECT_LT((disturbed.at(p, t) - disturbed.disturbance_at(p) - plain.at(p, t)).norm(), 1e-18);
}

TEST(BeltMagnetometers, NoiseRmsIsTheConfiguredOne) {
  BeltMagnetometerSettings s;
  s.position_error_m = 0.0;
  s.misalignment_rad = 0.0;
  s.gain_error = 0.0;
  AmbientFieldSettings as;
  as.gradient_T_per_m = 0.0;
  as.interference_components = 0;
  Rng rng(1);
  const AmbientField ambient(as, rng);
  const BeltMagnetometers belt(s, rng);
  std::vector<Vec3> out;
  std::vector<double> sum(belt.size() * 3, 0.0);
  std::vector<double> sum2(belt.size() * 3, 0.0);
  for (int k = 0; k < kSamples; ++k) {
    belt.measure(nullptr, Vec3::Zero(), Vec3::UnitX(), Rigid{}, ambient, 0.02 * k, rng, out);
    for (std::size_t i = 0; i < belt.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        const double err = out[i][a] - ambient.earth()[a];
        sum[i * 3 + static_cast<std::size_t>(a)] += err;
        sum2[i * 3 + static_cast<std::size_t>(a)] += err * err;
      }
    }
  }
  const double expected = std::sqrt(s.noise_rms_T * s.noise_rms_T + s.lsb_T * s.lsb_T / 12.0);
  for (std::size_t j = 0; j < sum.size(); ++j) {
    const double mean = sum[j] / kSamples;
    const double rms = std::sqrt(sum2[j] / kSamples - mean * mean);
    EXPECT_NEAR(rms, expected, 0.03 * expected) << "channel " << j;
    EXPECT_NEAR(mean, 0.0, 0.05 * expected) << "channel " << j;
  }
}

TEST(BeltMagnetometers, QuantizesToLsbAndSaturates) {
  const double lsb = 1e-4 / 1711.0;
  EXPECT_DOUBLE_EQ(quantize(0.26 * lsb, lsb, 1.6e-3), 0.0);
  EXPECT_DOUBLE_EQ(quantize(2.7 * lsb, lsb, 1.6e-3), 3.0 * lsb);
  EXPECT_NEAR(quantize(5e-3, lsb, 1.6e-3), 1.6e-3, lsb);
  EXPECT_NEAR(quantize(-5e-3, lsb, 1.6e-3), -1.6e-3, lsb);
  EXPECT_EQ(thesis_belt_positions_m().size(), 9U);
  EXPECT_DOUBLE_EQ(thesis_belt_positions_m().front().x(), 0.10);
}

TEST(Imu, GyroAndAccelNoiseRmsAreTheConfiguredOnes) {
  ImuSettings s;
  s.mounting = Eigen::Matrix3d::Identity();
  s.gyro_bias_walk = 0.0;
  s.gyro_full_scale_dps = 250.0;
  Rng rng(3);
  Imu imu(s, Vec3::Zero(), 0.02, rng);
  ImuInput in;
  in.specific_force_mps2 = Vec3(0.0, 0.0, 9.80665);
  std::array<std::int16_t, 3> a{};
  std::array<std::int16_t, 3> g{};
  std::array<std::int16_t, 3> m{};
  double gs = 0.0;
  double gs2 = 0.0;
  double as = 0.0;
  double as2 = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    imu.sample(in, rng, a, g, m);
    const double gx = g[0] * imu.scale().gyro_radps_per_lsb;
    const double ax = a[0] * imu.scale().accel_mps2_per_lsb;
    gs += gx;
    gs2 += gx * gx;
    as += ax;
    as2 += ax * ax;
  }
  const double g_rms = std::sqrt(gs2 / kSamples - (gs / kSamples) * (gs / kSamples));
  const double a_rms = std::sqrt(as2 / kSamples - (as / kSamples) * (as / kSamples));
  const double g_exp = std::hypot(s.gyro_noise_density * std::sqrt(s.bandwidth_hz),
                                  imu.scale().gyro_radps_per_lsb / std::sqrt(12.0));
  const double a_exp = std::hypot(s.accel_noise_density * std::sqrt(s.bandwidth_hz),
                                  imu.scale().accel_mps2_per_lsb / std::sqrt(12.0));
  EXPECT_NEAR(g_rms, g_exp, 0.05 * g_exp);
  EXPECT_NEAR(a_rms, a_exp, 0.05 * a_exp);
}

TEST(Imu, ThesisMountingPutsTheLongAxisOnZ) {
  const Eigen::Matrix3d m = thesis_imu_mounting();
  EXPECT_TRUE((m * Vec3::UnitX()).isApprox(Vec3::UnitZ()));   // capsule long axis -> IMU z (eq 3.4)
  EXPECT_TRUE((m * Vec3::UnitZ()).isApprox(-Vec3::UnitY()));  // capsule up -> IMU -y (Fig 3.13)
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
}

TEST(Imu, Int16CodesSaturate) {
  EXPECT_EQ(to_int16_code(1e9, 1.0), 32767);
  EXPECT_EQ(to_int16_code(-1e9, 1.0), -32768);
  EXPECT_EQ(to_int16_code(2.6, 1.0), 3);
}

TEST(Cameras, CountDisplacementOverDxCoef) {
  Rng rng(5);
  Cameras cams(test::exact_camera(4), rng);
  std::vector<CameraReport> out;
  CameraInput in;
  in.axial_m = 0.0002;  // 1 cm/s over 20 ms
  in.speed_mps = 0.01;
  long total = 0;
  for (int k = 0; k < 500; ++k) {
    cams.sample(in, rng, out);
    total += out[0].dx;
    EXPECT_GT(out[0].squal, 0);
    EXPECT_EQ(out[2].squal, 0);  // the camera facing up does not touch the wall
  }
  EXPECT_NEAR(total * CameraSettings{}.count_m, 500 * in.axial_m, CameraSettings{}.count_m);
}

TEST(Cameras, ClipAtInt8AndLoseTheRest) {
  Rng rng(6);
  Cameras cams(test::exact_camera(4), rng);
  std::vector<CameraReport> out;
  CameraInput in;
  in.speed_mps = 0.25;
  in.axial_m = 0.25 * 0.02;  // 143 counts per report > 127
  in.squeezed = true;
  for (int k = 0; k < 10; ++k) {
    cams.sample(in, rng, out);
    for (const auto& r : out) EXPECT_EQ(r.dx, 127);
  }
}

TEST(Cameras, SqueezeTouchesEveryCameraAndRollGivesDy) {
  Rng rng(8);
  Cameras cams(test::exact_camera(4), rng);
  std::vector<CameraReport> out;
  CameraInput in;
  in.squeezed = true;
  in.roll_rad = 0.01;
  double dy = 0.0;
  for (int k = 0; k < 100; ++k) {
    cams.sample(in, rng, out);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_TRUE(cams.in_contact(i));
    dy += out[1].dy;
  }
  EXPECT_NEAR(dy * CameraSettings{}.count_m, -100 * 0.008 * 0.01, CameraSettings{}.count_m);
}

TEST(RfLink, TableLossAndBursts) {
  RfLinkSettings s;
  EXPECT_DOUBLE_EQ(link_loss_at(s, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(link_loss_at(s, 5.0), 0.0);
  EXPECT_NEAR(link_loss_at(s, 10.0), 0.2, 1e-12);
  EXPECT_NEAR(link_loss_at(s, 7.5), 0.1, 1e-12);
  RfLink link(s);
  Rng rng(9);
  int lost = 0;
  int bursts = 0;
  bool prev_ok = true;
  constexpr int kFrames = 200000;
  for (int k = 0; k < kFrames; ++k) {
    const bool ok = link.deliver(10.0, rng);
    if (!ok) ++lost;
    if (!ok && prev_ok) ++bursts;
    prev_ok = ok;
  }
  EXPECT_NEAR(static_cast<double>(lost) / kFrames, 0.2, 0.01);
  EXPECT_NEAR(static_cast<double>(lost) / bursts, s.mean_burst_frames, 0.15);
  RfLink near(s);
  for (int k = 0; k < 1000; ++k) EXPECT_TRUE(near.deliver(0.3, rng));
}

}  // namespace
}  // namespace wf::golden
