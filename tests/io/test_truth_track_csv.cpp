// truth.csv and track_*.csv: columns, units, resolution, stable bytes.
#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"

#include "golden/common/io/format_error.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wf::golden::io {
namespace {

std::vector<TruthSample> some_truth(std::size_t n) {
  std::vector<TruthSample> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.02 * static_cast<double>(i);
    TruthSample& s = out[i];
    s.t_s = t;
    s.arc_length_m = 0.005 * t;
    s.path_length_m = 0.005 * t;
    s.p_lumen_m = Vec3(0.05 + 0.005 * t, 0.05, 0.08);
    s.p_body_m = s.p_lumen_m + Vec3(0, 0, 0.001 * std::sin(t));
    s.p_belt_m = s.p_body_m + Vec3(0.0001, 0, 0);
    s.q_body = Quat(Eigen::AngleAxisd(0.1 * t, Vec3::UnitZ()));
    s.heading_body = s.q_body * Vec3::UnitX();
    s.moment_belt_Am2 = 1.0 * s.heading_body;
    s.gut_moving = i % 7 == 3;
    s.belt_moving = i % 11 == 5;
  }
  return out;
}

TEST(TruthCsv, RoundTripWithinTheWrittenResolution) {
  wf::test::TempDir dir;
  const auto in = some_truth(500);
  write_truth_csv(dir / "t.csv", in);
  const std::string text = wf::test::slurp(dir / "t.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t_s,arc_length_mm,path_length_mm,lumen_x_mm,lumen_y_mm,lumen_z_mm,body_x_mm,body_y_mm,body_z_mm,"
            "belt_x_mm,belt_y_mm,belt_z_mm,qw,qx,qy,qz,hx,hy,hz,mx_Am2,my_Am2,mz_Am2,gut_moving,belt_moving");
  const auto back = read_truth_csv(dir / "t.csv");
  ASSERT_EQ(back.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(back[i].t_s, in[i].t_s, 1e-6);
    EXPECT_NEAR((back[i].p_lumen_m - in[i].p_lumen_m).norm(), 0.0, 1e-7);
    EXPECT_NEAR((back[i].p_body_m - in[i].p_body_m).norm(), 0.0, 1e-7);
    EXPECT_NEAR((back[i].p_belt_m - in[i].p_belt_m).norm(), 0.0, 1e-7);
    EXPECT_NEAR(back[i].q_body.angularDistance(in[i].q_body), 0.0, 1e-6);
    EXPECT_NEAR((back[i].heading_body - in[i].heading_body).norm(), 0.0, 1e-6);
    EXPECT_NEAR((back[i].moment_belt_Am2 - in[i].moment_belt_Am2).norm(), 0.0, 1e-5);
    EXPECT_EQ(back[i].gut_moving, in[i].gut_moving);
    EXPECT_EQ(back[i].belt_moving, in[i].belt_moving);
  }
  write_truth_csv(dir / "t2.csv", back);
  EXPECT_EQ(wf::test::slurp(dir / "t2.csv"), text);
}

TEST(TrackCsv, AlphaColumnOnlyWhenSomeAlphaIsFinite) {
  wf::test::TempDir dir;
  std::vector<TrackSample> track(3);
  for (std::size_t i = 0; i < 3; ++i) {
    track[i].t_s = 0.02 * static_cast<double>(i);
    track[i].p_m = Vec3(0.001 * static_cast<double>(i), -0.0125, 0.1);
  }
  write_track_csv(dir / "a.csv", track);
  EXPECT_EQ(wf::test::slurp(dir / "a.csv"),
            "t_s,x_mm,y_mm,z_mm,hx,hy,hz\n0,0,-12.5,100,1,0,0\n0.02,1,-12.5,100,1,0,0\n0.04,2,-12.5,100,1,0,0\n");
  track[1].alpha = 0.05;
  write_track_csv(dir / "b.csv", track);
  EXPECT_EQ(wf::test::slurp(dir / "b.csv"),
            "t_s,x_mm,y_mm,z_mm,hx,hy,hz,alpha\n0,0,-12.5,100,1,0,0,\n0.02,1,-12.5,100,1,0,0,0.05\n"
            "0.04,2,-12.5,100,1,0,0,\n");
  const auto back = read_track_csv(dir / "b.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_TRUE(std::isnan(back[0].alpha));
  EXPECT_DOUBLE_EQ(back[1].alpha, 0.05);
  EXPECT_NEAR(back[2].p_m.y(), -0.0125, 1e-12);
  EXPECT_TRUE(std::isnan(read_track_csv(dir / "a.csv")[0].alpha));
}

TEST(TrackCsv, FileNames) {
  EXPECT_EQ(track_file_name("odometry-imu", "float"), "track_odometry-imu_float.csv");
  const auto n = parse_track_file_name("track_odometry-imu_float.csv");
  ASSERT_TRUE(n.has_value());
  EXPECT_EQ(n->method, "odometry-imu");
  EXPECT_EQ(n->arith, "float");
  const auto m = parse_track_file_name("track_a_b_fixed.csv");
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->method, "a_b");
  EXPECT_EQ(m->arith, "fixed");
  EXPECT_FALSE(parse_track_file_name("track_.csv").has_value());
  EXPECT_FALSE(parse_track_file_name("track_x.csv").has_value());
  EXPECT_FALSE(parse_track_file_name("truth.csv").has_value());
  EXPECT_FALSE(parse_track_file_name("track_a_b.txt").has_value());
}

}  // namespace
}  // namespace wf::golden::io
