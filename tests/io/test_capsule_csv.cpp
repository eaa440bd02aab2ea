// capsule.csv: the thesis Fig 3.13 layout; raw int16 codes survive the SI text exactly.
#include "golden/common/io/capsule_csv.hpp"

#include "golden/common/io/format_error.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <random>

namespace wf::golden::io {
namespace {

std::vector<CapsuleSample> random_capsule(std::size_t n, std::size_t cams, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> i16(-32768, 32767);
  std::uniform_int_distribution<int> i8(-128, 127);
  std::vector<CapsuleSample> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    CapsuleSample& s = out[i];
    s.timer = static_cast<std::uint16_t>(i * 20);
    s.t_s = static_cast<double>(i) * 0.02;
    s.cameras.resize(cams);
    for (auto& c : s.cameras) {
      c.dx = static_cast<std::int8_t>(i8(rng));
      c.dy = static_cast<std::int8_t>(i8(rng));
    }
    for (auto* v : {&s.accel, &s.gyro, &s.mag}) {
      for (auto& code : *v) code = static_cast<std::int16_t>(i16(rng));
    }
  }
  // The extremes.
  out[0].accel = {-32768, 32767, 0};
  out[0].gyro = {-32768, 32767, -1};
  out[0].mag = {-32768, 32767, 1};
  return out;
}

TEST(CapsuleCsv, ThirteenColumnsWithOneCamera) {
  wf::test::TempDir dir;
  write_capsule_csv(dir / "c.csv", random_capsule(2, 1, 1), ImuScale{});
  const std::string text = wf::test::slurp(dir / "c.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "timer_hi,timer_lo,optic_0_dy,optic_0_dx,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z");
  const std::string row = text.substr(text.find('\n') + 1);
  EXPECT_EQ(std::count(row.begin(), row.begin() + static_cast<long>(row.find('\n')), ','), 12);
}

TEST(CapsuleCsv, RawCodesRoundTripExactlyAndBytesAreIdentical) {
  wf::test::TempDir dir;
  for (const ImuScale& scale : {ImuScale{}, ImuScale{9.80665 / 2048.0, 0.017453292519943295 / 16.4, 0.6e-6}}) {
    for (std::size_t cams : {1u, 4u}) {
      const auto in = random_capsule(2000, cams, static_cast<std::uint32_t>(cams));
      write_capsule_csv(dir / "a.csv", in, scale);
      ReadOptions opt;
      opt.imu_scale = scale;
      opt.capsule_timer_hz = 1000.0;
      const auto back = read_capsule_csv(dir / "a.csv", opt);
      ASSERT_EQ(back.size(), in.size());
      for (std::size_t i = 0; i < in.size(); ++i) {
        ASSERT_EQ(back[i].accel, in[i].accel) << i;
        ASSERT_EQ(back[i].gyro, in[i].gyro) << i;
        ASSERT_EQ(back[i].mag, in[i].mag) << i;
        ASSERT_EQ(back[i].timer, in[i].timer) << i;
        for (std::size_t c = 0; c < cams; ++c) {
          ASSERT_EQ(back[i].cameras[c].dx, in[i].cameras[c].dx);
          ASSERT_EQ(back[i].cameras[c].dy, in[i].cameras[c].dy);
        }
      }
      write_capsule_csv(dir / "b.csv", back, scale);
      EXPECT_EQ(wf::test::slurp(dir / "a.csv"), wf::test::slurp(dir / "b.csv"));
    }
  }
}

TEST(CapsuleCsv, DecimalsFollowTheLsb) {
  EXPECT_EQ(capsule_decimals(9.80665 / 16384.0), 5);
  EXPECT_EQ(capsule_decimals(0.017453292519943295 / 131.0), 5);
  EXPECT_EQ(capsule_decimals(0.15), 5);
  EXPECT_EQ(capsule_decimals(2e-6), 7);
}

TEST(CapsuleCsv, TimesFromUnwrappedTimerBytes) {
  wf::test::TempDir dir;
  // Thesis Fig 3.13 rows 1-3 (timer bytes 200/82, 201/34, 201/242), then a wrap of the 16-bit timer.
  wf::test::spit(dir / "c.csv",
                 "timer_hi,timer_lo,optic_0_dy,optic_0_dx,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z\n"
                 "200,82,0,0,-0.22507,-9.76405,0.043098,-0.13356,0.028988,-0.04588,41.85464,82.05643,-74.0511\n"
                 "201,34,0,0,-0.22746,-9.75926,0.062252,-0.1522,0.015139,-0.03842,42.38001,83.2864,-73.5451\n"
                 "255,242,0,0,-0.22746,-9.78081,0.01676,-0.16685,0.006084,-0.0339,42.38001,83.2864,-73.5451\n"
                 "0,194,3,-5,-0.22746,-9.78081,0.01676,-0.16685,0.006084,-0.0339,42.38001,83.2864,-73.5451\n");
  ReadOptions opt;
  opt.capsule_timer_hz = 10000.0;
  const auto c = read_capsule_csv(dir / "c.csv", opt);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].t_s, (200 * 256 + 82) / 10000.0);
  EXPECT_DOUBLE_EQ(c[3].t_s, (65536 + 194) / 10000.0);
  EXPECT_EQ(c[3].cameras[0].dy, 3);
  EXPECT_EQ(c[3].cameras[0].dx, -5);
  EXPECT_TRUE(c[3].delivered);
  EXPECT_EQ(c[0].accel[1], static_cast<std::int16_t>(std::lround(-9.76405 / ImuScale{}.accel_mps2_per_lsb)));
  EXPECT_EQ(c[0].mag[0], static_cast<std::int16_t>(std::lround(41.85464 / 0.15)));
}

TEST(CapsuleCsv, ExtensionCarriesTimeDeliveryAndQuality) {
  wf::test::TempDir dir;
  auto in = random_capsule(10, 4, 3);
  in[4].delivered = false;
  in[5].cameras[2].squal = 77;
  write_capsule_csv(dir / "c.csv", in, ImuScale{});
  write_capsule_ext_csv(dir / "e.csv", in);
  auto back = read_capsule_csv(dir / "c.csv");
  read_capsule_ext_csv(dir / "e.csv", back);
  EXPECT_FALSE(back[4].delivered);
  EXPECT_TRUE(back[3].delivered);
  EXPECT_EQ(back[5].cameras[2].squal, 77);
  EXPECT_EQ(back[5].cameras[1].squal, 0);
  EXPECT_NEAR(back[9].t_s, 0.18, 1e-12);
}

}  // namespace
}  // namespace wf::golden::io
