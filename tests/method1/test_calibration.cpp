// Calibration: the ellipsoid fit recovers the distortion (S, b of eq 3.3) from a rotation sweep; the
// belt offset equalizer and the gyro bias.
#include "golden/algorithms/method1/calibration.hpp"
#include "golden/algorithms/method1/heading.hpp"
#include "tests/method1/synthetic_imu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace wf::golden {
namespace {

/// A rotation sweep: the sensor tumbles about a slowly changing axis for 60 s.
RunData sweep(const test::SyntheticWorld& w) {
  return test::synthesize(w, 3000, [](std::size_t i) {
    test::MotionSample m;
    const double t = static_cast<double>(i) * 0.02;
    const Vec3 axis = Vec3(std::sin(0.31 * t), std::cos(0.17 * t), std::sin(0.05 * t + 1)).normalized();
    m.q = method1::normalised(method1::multiply(method1::axis_angle(Vec3::UnitZ(), 0.9 * t),
                                                method1::axis_angle(axis, 1.3 * t)));
    return m;
  });
}

TEST(Calibration, AccelOffsetOnlyKeepsTheFitsCentre) {
  CalibrationConfig cal;
  const Eigen::Matrix3d s{{1.02, 0.01, -0.03}, {0.01, 0.97, 0.02}, {-0.03, 0.02, 1.01}};
  const Vec3 centre(0.3, -0.2, 0.5);
  const Vec3 b = -s * centre;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) cal.imu_accel_s[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = s(r, c);
  cal.imu_accel_b_mps2 = {b.x(), b.y(), b.z()};
  method1::accel_offset_only(cal);
  EXPECT_EQ(cal.imu_accel_s, CalibrationConfig{}.imu_accel_s);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(cal.imu_accel_b_mps2[static_cast<std::size_t>(k)], -centre(k), 1e-12);
}

TEST(Calibration, EllipsoidFitRecoversSoftAndHardIron) {
  test::SyntheticWorld w;
  w.mag_noise_uT = 0.3;
  w.mag_distortion << 1.10, 0.05, -0.02, 0.05, 0.92, 0.04, -0.02, 0.04, 1.03;  // symmetric soft iron
  w.mag_offset_uT = Vec3(25, -12, 40);                                         // hard iron
  const RunData run = sweep(w);
  method1::EllipsoidFit fit;
  const CalibrationConfig cal = method1::calibrate_run(run, w.field_uT, &fit);
  ASSERT_TRUE(fit.ok);
  // Truth: corrected = D^-1 (raw - o)  =>  S = D^-1, b = -D^-1 o.
  const Eigen::Matrix3d S_true = w.mag_distortion.inverse();
  const Vec3 b_true = -S_true * w.mag_offset_uT;
  EXPECT_LT((fit.S - S_true).cwiseAbs().maxCoeff(), 0.005);  // tolerance: 0.5 % per element
  EXPECT_LT((fit.b - b_true).norm(), 0.3);                   // tolerance: 0.3 uT
  EXPECT_LT((fit.centre - w.mag_offset_uT).norm(), 0.3);
  EXPECT_LT(fit.rms_residual, 0.5);
  EXPECT_NEAR(cal.imu_mag_b_uT[0], fit.b.x(), 1e-12);
  EXPECT_NEAR(cal.imu_mag_s[1][2], fit.S(1, 2), 1e-12);
}

TEST(Calibration, NonSymmetricDistortionRecoveredUpToRotation) {
  // A general distortion D = R * P (rotation times symmetric): only P^-1 is observable from magnitudes;
  // the fit must give corrected vectors of constant length and S^T S = (D D^T)^-1.
  test::SyntheticWorld w;
  const Eigen::Matrix3d P = (Eigen::Matrix3d() << 1.2, 0.1, 0, 0.1, 0.85, 0.05, 0, 0.05, 1.0).finished();
  const Eigen::Matrix3d R = method1::to_eigen(method1::axis_angle(Vec3(1, 1, 0).normalized(), 0.2)).toRotationMatrix();
  w.mag_distortion = R * P;
  w.mag_offset_uT = Vec3(-30, 5, 10);
  const RunData run = sweep(w);
  method1::EllipsoidFit fit;
  method1::calibrate_run(run, w.field_uT, &fit);
  ASSERT_TRUE(fit.ok);
  const Eigen::Matrix3d expected = (w.mag_distortion * w.mag_distortion.transpose()).inverse();
  EXPECT_LT((fit.S.transpose() * fit.S - expected).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((fit.centre - w.mag_offset_uT).norm(), 0.2);  // quantisation only (0.15 uT LSB)
}

TEST(Calibration, DegenerateInputIsNotOk) {
  EXPECT_FALSE(method1::fit_ellipsoid({}).ok);
  std::vector<Vec3> flat(100, Vec3(1, 2, 3));
  EXPECT_FALSE(method1::fit_ellipsoid(flat).ok);
}

TEST(Calibration, UnitDeterminantWithoutFieldMagnitude) {
  test::SyntheticWorld w;
  w.mag_distortion = Eigen::Vector3d(1.2, 0.9, 1.0).asDiagonal();
  const RunData run = sweep(w);
  std::vector<Vec3> mag;
  for (const auto& s : run.capsule) mag.push_back(Vec3(s.mag[0], s.mag[1], s.mag[2]) * 0.15);
  const auto fit = method1::fit_ellipsoid(mag);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.S.determinant(), 1.0, 1e-9);
}

TEST(Calibration, BeltOffsetEqualizerZeroesTheFirstSamples) {
  std::vector<BeltSample> belt(80);
  for (std::size_t i = 0; i < belt.size(); ++i)
    for (int k = 0; k < 9; ++k)
      belt[i].b_T.push_back(Vec3(10 + k, -20, 45 + (i % 2 ? 0.5 : -0.5)) * 1e-6);
  const auto off = method1::belt_offset_equalizer(belt, 50);
  ASSERT_EQ(off.size(), 9u);
  EXPECT_NEAR(off[3][0], -13.0, 1e-9);
  EXPECT_NEAR(off[3][1], 20.0, 1e-9);
  EXPECT_NEAR(off[3][2], -45.0, 1e-9);
}

/// Nine belt sensors with their own gains (symmetric soft iron) and offsets, turned through every
/// orientation in a 50 uT field with 0.3 uT of noise: the belt side of calib_rotation.
struct TurnedBelt {
  std::vector<Eigen::Matrix3d> gain;
  std::vector<Vec3> offset_T;
  std::vector<BeltSample> samples;
  TurnedBelt() {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.3e-6);
    for (int k = 0; k < 9; ++k) {
      Eigen::Matrix3d g;
      const double d = 0.01 * (k - 4);  // gains 0.96 .. 1.04
      g << 1.0 + d, 0.004 * k, -0.003, 0.004 * k, 1.0 - 0.5 * d, 0.002, -0.003, 0.002, 1.0 + 0.3 * d;
      gain.push_back(g);
      offset_T.push_back(Vec3(2.0 * k - 8, 5.0 - k, 3.0) * 1e-6);
    }
    const Vec3 earth_T(20e-6, 0.0, -45.8e-6);  // |B| = 50 uT
    for (int i = 0; i < 3000; ++i) {
      const double t = 0.02 * i;
      const Vec3 axis = Vec3(std::sin(0.31 * t), std::cos(0.17 * t), std::sin(0.05 * t + 1)).normalized();
      const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.9 * t, Vec3::UnitZ()) * Eigen::AngleAxisd(1.3 * t, axis)).toRotationMatrix();
      BeltSample b;
      b.t_s = t;
      for (int k = 0; k < 9; ++k)
        b.b_T.push_back(gain[k] * (r.transpose() * earth_T) + offset_T[k] + Vec3(noise(rng), noise(rng), noise(rng)));
      samples.push_back(b);
    }
  }
};

TEST(Calibration, BeltSoftIronEqualizesTheSensorsGains) {
  const TurnedBelt belt;
  CalibrationConfig cal;
  std::vector<method1::EllipsoidFit> fits;
  ASSERT_TRUE(method1::fit_belt_soft_iron(belt.samples, 50.0, cal, &fits));
  ASSERT_EQ(cal.belt_mag_s.size(), 9u);
  ASSERT_EQ(cal.belt_mag_b_uT.size(), 9u);
  for (int k = 0; k < 9; ++k) {
    // S undoes the sensor's gain (S G = I) and b its offset (S o + b = 0), to the noise.
    EXPECT_LT((fits[k].S * belt.gain[k] - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 2e-3) << "sensor " << k;
    EXPECT_LT((fits[k].S * belt.offset_T[k] * 1e6 + fits[k].b).norm(), 0.1) << "sensor " << k;
  }
  // Applied: every corrected reading has the field's magnitude, to the noise; before, up to 4 % off.
  const auto corrected = method1::calibrated_belt(belt.samples, cal);
  double worst_before = 0.0;
  double worst_after = 0.0;
  for (std::size_t i = 0; i < corrected.size(); ++i) {
    for (int k = 0; k < 9; ++k) {
      worst_before = std::max(worst_before, std::abs((belt.samples[i].b_T[k] - belt.offset_T[k]).norm() * 1e6 - 50.0));
      worst_after = std::max(worst_after, std::abs(corrected[i].b_T[k].norm() * 1e6 - 50.0));
    }
  }
  EXPECT_GT(worst_before, 1.5);
  EXPECT_LT(worst_after, 1.5);
  // Without a field magnitude the sensors are brought to their common mean radius.
  CalibrationConfig mean_cal;
  ASSERT_TRUE(method1::fit_belt_soft_iron(belt.samples, 0.0, mean_cal, &fits));
  EXPECT_NEAR(fits[0].radius, 50.0, 0.5);
  for (const auto& f : fits) EXPECT_DOUBLE_EQ(f.radius, fits[0].radius);
}

TEST(Calibration, BeltSoftIronNeedsATurnedBelt) {
  std::vector<BeltSample> still(200);
  for (auto& b : still)
    for (int k = 0; k < 9; ++k) b.b_T.push_back(Vec3(20, 0, -45) * 1e-6);
  CalibrationConfig cal;
  EXPECT_FALSE(method1::fit_belt_soft_iron(still, 0.0, cal));
  EXPECT_TRUE(cal.belt_mag_s.empty());
  EXPECT_EQ(method1::calibrated_belt(still, cal)[5].b_T[3], still[5].b_T[3]);  // none: unchanged
  cal.belt_mag_s.assign(8, Matrix3{});
  cal.belt_mag_b_uT.assign(8, Triple{});
  EXPECT_THROW(method1::calibrated_belt(still, cal), std::invalid_argument);  // 8 entries, 9 sensors
}

TEST(Calibration, GyroBiasFromStillStart) {
  test::SyntheticWorld w;
  w.gyro_bias_dps = Vec3(0.5, -1.0, 0.25);
  w.gyro_noise_dps = 0.05;
  const RunData run = test::synthesize(w, 200, [](std::size_t) { return test::MotionSample{}; });
  const Triple b = method1::gyro_bias_from_still_start(run.capsule, run.imu_scale);
  EXPECT_NEAR(b[0], 0.5, 0.02);
  EXPECT_NEAR(b[1], -1.0, 0.02);
  EXPECT_NEAR(b[2], 0.25, 0.02);
}

}  // namespace
}  // namespace wf::golden
