// Evaluation on hand-made truth and tracks whose errors are known by construction.
#include "golden/experiments/eval/evaluate.hpp"

#include "golden/common/io/track_csv.hpp"
#include "golden/common/io/truth_csv.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace wf::golden::eval {
namespace {

constexpr double kPeriod = 0.02;
constexpr std::size_t kN = 101;
constexpr double kStep_m = 0.0002;  // 10 mm/s
const Vec3 kGutShift(0, 0, 0.005);  // gut moves the capsule 5 mm up during samples 40..59
const Vec3 kBeltShift(0, 0.003, 0);  // belt moves 3 mm on the body during samples 70..79

std::vector<TruthSample> truth() {
  std::vector<TruthSample> out(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    TruthSample& s = out[i];
    s.t_s = kPeriod * static_cast<double>(i);
    s.arc_length_m = s.path_length_m = kStep_m * static_cast<double>(i);
    s.p_lumen_m = Vec3(0.05 + s.arc_length_m, 0.04, 0.06);
    s.gut_moving = i >= 40 && i < 60;
    s.belt_moving = i >= 70 && i < 80;
    s.p_body_m = s.p_lumen_m + (s.gut_moving ? kGutShift : Vec3::Zero());
    s.p_belt_m = s.p_body_m - (s.belt_moving ? kBeltShift : Vec3::Zero());
    s.heading_body = Vec3(std::cos(10.0 * M_PI / 180), std::sin(10.0 * M_PI / 180), 0);
    s.moment_belt_Am2 = 2.0 * Vec3::UnitX();
  }
  return out;
}

std::vector<TrackSample> track(const std::vector<TruthSample>& t, double belt_weight, const Vec3& offset) {
  std::vector<TrackSample> out;
  for (const TruthSample& s : t) {
    TrackSample k;
    k.t_s = s.t_s + 0.004;  // within the matching tolerance (half a period)
    k.p_m = s.p_lumen_m + belt_weight * (s.p_belt_m - s.p_lumen_m) + offset;
    k.heading = Vec3::UnitX();
    out.push_back(k);
  }
  return out;
}

TEST(Evaluate, OdometryErrorsDriftAndHeading) {
  const auto t = truth();
  auto odo = track(t, 0.0, Vec3(0.001, 0, 0));
  odo.push_back(TrackSample{5.0, Vec3::Zero(), Vec3::UnitX(), kNaN});  // after the truth: not matched
  const TrackReport r = evaluate_track(t, odo, TrackFrame::kLumen, nullptr);
  EXPECT_EQ(r.samples, kN + 1);
  EXPECT_EQ(r.matched, kN);
  EXPECT_NEAR(r.lumen.mean_mm, 1.0, 1e-9);
  EXPECT_NEAR(r.lumen.std_mm, 0.0, 1e-6);
  EXPECT_NEAR(r.lumen.rms_mm, 1.0, 1e-9);
  EXPECT_NEAR(r.lumen.max_mm, 1.0, 1e-9);
  EXPECT_NEAR(r.body.max_mm, std::sqrt(26.0), 1e-9);
  EXPECT_EQ(r.belt.n, 0u);
  EXPECT_NEAR(r.distance_travelled_mm, 20.0, 1e-9);
  EXPECT_NEAR(r.drift_percent, 5.0, 1e-9);
  EXPECT_NEAR(r.heading.mean_deg, 10.0, 1e-9);
  ASSERT_EQ(r.gut.windows.size(), 1u);
  EXPECT_NEAR(r.gut.windows[0].start_s, 0.8, 1e-12);
  EXPECT_NEAR(r.gut.windows[0].end_s, 1.18, 1e-12);
  EXPECT_EQ(r.gut.windows[0].samples, 20u);
  EXPECT_TRUE(std::isnan(r.gut.all.rejection));  // no magnetic reference
}

TEST(Evaluate, DistanceErrorPathScaleExcursionAndHeadingStartUp) {
  // Forth 10 mm then back 5 mm along x (net 5 mm, path 15 mm); the track sees 10 % more of every step
  // and its heading is 10 deg off for the first 0.5 s, then exact.
  std::vector<TruthSample> t(kN);
  std::vector<TrackSample> odo;
  double x = 0.0;
  double s_m = 0.0;
  for (std::size_t i = 0; i < kN; ++i) {
    const double step = i == 0 ? 0.0 : (i <= 50 ? 0.0002 : -0.0001);
    x += step;
    s_m += std::abs(step);
    t[i].t_s = kPeriod * static_cast<double>(i);
    t[i].arc_length_m = x;
    t[i].path_length_m = s_m;
    t[i].p_lumen_m = t[i].p_body_m = t[i].p_belt_m = Vec3(x, 0, 0);
    t[i].heading_body = Vec3::UnitX();
    const Vec3 h = t[i].t_s < 0.5 ? Vec3(std::cos(10.0 * M_PI / 180), std::sin(10.0 * M_PI / 180), 0) : Vec3::UnitX();
    odo.push_back(TrackSample{t[i].t_s, Vec3(1.1 * x, 0, 0), h, kNaN});
  }
  EvalOptions o;
  o.heading_after_s = 0.5;
  const TrackReport r = evaluate_track(t, odo, TrackFrame::kLumen, nullptr, o);
  EXPECT_NEAR(r.net_distance_mm, 5.0, 1e-9);
  EXPECT_NEAR(r.distance_travelled_mm, 15.0, 1e-9);
  EXPECT_NEAR(r.final_error_mm, 0.5, 1e-9);
  EXPECT_NEAR(r.distance_error_pct, 10.0, 1e-9);  // 0.5 mm over the net 5 mm
  EXPECT_NEAR(r.drift_percent, 100.0 / 30.0, 1e-9);  // 0.5 mm over the 15 mm travelled
  EXPECT_NEAR(r.estimated_path_mm, 16.5, 1e-9);
  EXPECT_NEAR(r.path_scale_pct, 10.0, 1e-9);
  EXPECT_NEAR(r.max_excursion_mm, 11.0, 1e-9);
  EXPECT_EQ(r.heading.n, kN - 25);  // rows at t >= 0.5 s only
  EXPECT_NEAR(r.heading.max_deg, 0.0, 1e-9);
  const TrackReport all = evaluate_track(t, odo, TrackFrame::kLumen, nullptr);
  EXPECT_EQ(all.heading.n, kN);
  EXPECT_NEAR(all.heading.max_deg, 10.0, 1e-9);
}

TEST(Evaluate, RelativeMotionRejectionAgainstMagnetic) {
  const auto t = truth();
  const auto mag = track(t, 1.0, Vec3::Zero());
  const auto fuse = track(t, 0.25, Vec3::Zero());
  const TrackReport m = evaluate_track(t, mag, TrackFrame::kBelt, &mag);
  EXPECT_NEAR(m.belt.max_mm, 0.0, 1e-9);
  EXPECT_NEAR(m.gut.all.mean_error_mm, 5.0, 1e-9);
  EXPECT_NEAR(m.belt_motion.all.mean_error_mm, 3.0, 1e-9);
  EXPECT_NEAR(m.gut.all.rejection, 0.0, 1e-12);
  EXPECT_NEAR(m.heading.max_deg, 0.0, 1e-9);  // belt-frame heading is compared with the moment axis
  const TrackReport f = evaluate_track(t, fuse, TrackFrame::kBelt, &mag);
  EXPECT_NEAR(f.gut.all.mean_error_mm, 1.25, 1e-9);
  EXPECT_NEAR(f.gut.all.rejection, 0.75, 1e-9);
  EXPECT_NEAR(f.belt_motion.all.rejection, 0.75, 1e-9);
  EXPECT_NEAR(f.belt_motion.windows.at(0).magnetic_mean_error_mm, 3.0, 1e-9);
}

TEST(Evaluate, RejectsBadTruth) {
  EXPECT_THROW(evaluate_track({}, {}, TrackFrame::kLumen, nullptr), std::invalid_argument);
  auto t = truth();
  t[5].t_s = t[4].t_s;
  EXPECT_THROW(evaluate_track(t, {}, TrackFrame::kLumen, nullptr), std::invalid_argument);
}

TEST(Evaluate, FramesFromMethodNames) {
  EXPECT_EQ(default_frame("odometry-imu"), TrackFrame::kLumen);
  EXPECT_EQ(default_frame("magnetic"), TrackFrame::kBelt);
  EXPECT_EQ(default_frame("magnetofuse"), TrackFrame::kBelt);
  EXPECT_EQ(default_frame("odometry-mag"), TrackFrame::kBelt);
}

TEST(Evaluate, RunDirectoryWithTracksOnDisk) {
  wf::test::TempDir dir;
  const auto t = truth();
  io::write_truth_csv(dir / "truth.csv", t);
  io::write_track_csv(dir / "track_magnetic_float.csv", track(t, 1.0, Vec3::Zero()));
  io::write_track_csv(dir / "track_magnetofuse_float.csv", track(t, 0.5, Vec3::Zero()));
  io::write_track_csv(dir / "track_odometry-imu_float.csv", track(t, 0.0, Vec3(0, 0.002, 0)));
  const RunReport rep = evaluate_run(dir.path(), {});
  ASSERT_EQ(rep.tracks.size(), 3u);
  EXPECT_EQ(rep.truth_samples, kN);
  EXPECT_EQ(rep.tracks[0].method, "magnetic");
  EXPECT_EQ(rep.tracks[1].method, "magnetofuse");
  EXPECT_EQ(rep.tracks[2].method, "odometry-imu");
  EXPECT_EQ(rep.tracks[2].frame, TrackFrame::kLumen);
  EXPECT_NEAR(rep.tracks[1].gut.all.rejection, 0.5, 1e-6);
  EXPECT_NEAR(rep.tracks[2].lumen.mean_mm, 2.0, 1e-6);
  EXPECT_NE(rep.tracks[2].magnetic_reference.find("track_magnetic_float.csv"), std::string::npos);

  const auto j = nlohmann::json::parse(report_json(rep));
  EXPECT_EQ(j["tracks"].size(), 3u);
  EXPECT_NEAR(j["tracks"][2]["error_lumen"]["mean_mm"].get<double>(), 2.0, 1e-6);
  EXPECT_TRUE(j["tracks"][2]["error_belt"]["mean_mm"].is_null());
  const std::string table = format_table(rep);
  EXPECT_NE(table.find("magnetofuse/float"), std::string::npos);
  EXPECT_NE(table.find("odometry-imu/float"), std::string::npos);
  EXPECT_EQ(report_json(evaluate_run(dir.path(), {})), report_json(rep));  // deterministic
}

// The hand-made run of tests/eval/data/handmade (written by hand, see its README.md).
TEST(Evaluate, HandMadeTrackFile) {
  const RunReport rep = evaluate_run("tests/eval/data/handmade", {});
  ASSERT_EQ(rep.tracks.size(), 2u);
  const TrackReport& odo = rep.tracks[1];
  EXPECT_EQ(odo.method, "odometry-imu");
  EXPECT_EQ(odo.matched, 5u);
  EXPECT_NEAR(odo.lumen.mean_mm, 0.6, 1e-9);  // errors 0, 0.5, 1, 0.5, 1 mm
  EXPECT_NEAR(odo.lumen.max_mm, 1.0, 1e-9);
  EXPECT_NEAR(odo.final_error_mm, 1.0, 1e-9);
  EXPECT_NEAR(odo.drift_percent, 25.0, 1e-9);  // 1 mm after 4 mm
  const TrackReport& mag = rep.tracks[0];
  EXPECT_NEAR(mag.gut.all.mean_error_mm, 2.0, 1e-9);
  EXPECT_NEAR(odo.gut.all.rejection, 1.0 - 0.75 / 2.0, 1e-9);  // odometry errors 0.5, 1 in the window
}

}  // namespace
}  // namespace wf::golden::eval
