// belt.csv: the thesis Fig 5.13 layout, byte-exact round trip, units, and belt_ext.csv.
#include "golden/common/io/belt_csv.hpp"

#include "golden/common/io/format_error.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

namespace wf::golden::io {
namespace {

// Rows of thesis Fig 5.13 (its columns for magnetometers 0, 1 and 8, here named 0, 1, 2).
const std::string kThesisBelt =
    "mag_0_x,mag_0_y,mag_0_z,mag_1_x,mag_1_y,mag_1_z,mag_2_x,mag_2_y,mag_2_z,optic_0_dx,optic_0_dy\n"
    "13.8448,-20.6468,37.9346,13.6204,-3.3384,67.8392,27.8482,-14.986,-62.3026,0,0\n"
    "14.2648,-20.6468,38.0946,13.2804,-3.4584,68.2792,27.4882,-15.116,-62.9726,0,0\n"
    "14.1948,-20.7568,37.6946,12.7604,-3.5984,68.5092,27.9682,-15.366,-62.8626,0,0\n"
    "13.6648,-20.8068,37.4446,13.4904,-3.2184,68.0292,27.9382,-14.726,-61.8926,12,-3\n";

TEST(BeltCsv, ThesisLayoutRoundTripsByteIdentically) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "in.csv", kThesisBelt);
  const auto belt = read_belt_csv(dir / "in.csv");
  write_belt_csv(dir / "out.csv", belt);
  EXPECT_EQ(wf::test::slurp(dir / "out.csv"), kThesisBelt);
}

TEST(BeltCsv, ValuesAreMicroteslaAndTimesFromThePeriod) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "in.csv", kThesisBelt);
  ReadOptions opt;
  opt.sample_period_s = 0.02;
  opt.assumed_squal = 200;
  const auto belt = read_belt_csv(dir / "in.csv", opt);
  ASSERT_EQ(belt.size(), 4u);
  ASSERT_EQ(belt[0].b_T.size(), 3u);
  ASSERT_EQ(belt[0].cameras.size(), 1u);
  EXPECT_NEAR(belt[0].b_T[0].x(), 13.8448e-6, 1e-15);
  EXPECT_NEAR(belt[0].b_T[2].z(), -62.3026e-6, 1e-15);
  EXPECT_DOUBLE_EQ(belt[3].t_s, 0.06);
  EXPECT_EQ(belt[3].cameras[0].dx, 12);
  EXPECT_EQ(belt[3].cameras[0].dy, -3);
  EXPECT_EQ(belt[3].cameras[0].squal, 200);
}

TEST(BeltCsv, NineSensorsHeaderAndRounding) {
  wf::test::TempDir dir;
  BeltSample s;
  s.b_T.assign(9, Vec3(1.23456789e-6, -0.00004e-6, -1600e-6));
  s.cameras = {CameraReport{-127, 127, 9}, CameraReport{1, 2, 3}};
  write_belt_csv(dir / "b.csv", {s});
  const std::string text = wf::test::slurp(dir / "b.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "mag_0_x,mag_0_y,mag_0_z,mag_1_x,mag_1_y,mag_1_z,mag_2_x,mag_2_y,mag_2_z,mag_3_x,mag_3_y,mag_3_z,"
            "mag_4_x,mag_4_y,mag_4_z,mag_5_x,mag_5_y,mag_5_z,mag_6_x,mag_6_y,mag_6_z,mag_7_x,mag_7_y,mag_7_z,"
            "mag_8_x,mag_8_y,mag_8_z,optic_0_dx,optic_0_dy,optic_1_dx,optic_1_dy");
  EXPECT_EQ(text.substr(text.find('\n') + 1, 20), "1.2346,0,-1600,1.234");  // "-0" is written as "0"
  EXPECT_EQ(text.substr(text.size() - 13), "-127,127,1,2\n");
}

TEST(BeltCsv, ExtensionCarriesTimeAndQuality) {
  wf::test::TempDir dir;
  std::vector<BeltSample> belt(3);
  for (std::size_t i = 0; i < belt.size(); ++i) {
    belt[i].t_s = 0.5 + 0.02 * static_cast<double>(i);
    belt[i].b_T = {Vec3(1e-6, 2e-6, 3e-6)};
    belt[i].cameras = {CameraReport{1, -1, static_cast<std::uint8_t>(10 * i)}};
  }
  write_belt_csv(dir / "b.csv", belt);
  write_belt_ext_csv(dir / "e.csv", belt);
  auto back = read_belt_csv(dir / "b.csv");
  read_belt_ext_csv(dir / "e.csv", back);
  for (std::size_t i = 0; i < belt.size(); ++i) {
    EXPECT_NEAR(back[i].t_s, belt[i].t_s, 1e-9);
    EXPECT_EQ(back[i].cameras[0].squal, belt[i].cameras[0].squal);
  }
  back.pop_back();
  EXPECT_THROW(read_belt_ext_csv(dir / "e.csv", back), FormatError);
}

TEST(BeltCsv, WriterRejectsInconsistentOrEmptyInput) {
  wf::test::TempDir dir;
  EXPECT_THROW(write_belt_csv(dir / "b.csv", {}), std::invalid_argument);
  std::vector<BeltSample> belt(2);
  belt[0].b_T = {Vec3::Zero()};
  belt[1].b_T = {Vec3::Zero(), Vec3::Zero()};
  EXPECT_THROW(write_belt_csv(dir / "b.csv", belt), std::invalid_argument);
  belt[1].b_T = {Vec3(std::nan(""), 0, 0)};
  EXPECT_THROW(write_belt_csv(dir / "b.csv", belt), std::invalid_argument);
}

}  // namespace
}  // namespace wf::golden::io
