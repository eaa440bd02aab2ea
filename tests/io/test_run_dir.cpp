// Run directory: deterministic bytes, meta.json, checksums, partial directories.
#include "golden/common/io/run_dir.hpp"

#include "golden/common/io/atomic_file.hpp"
#include "golden/common/io/format_error.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wf::golden::io {
namespace {

RunData some_run() {
  RunData run;
  run.scenario_name = "unit";
  run.scenario_toml = "# a scenario\nname = \"unit\"\n";
  run.seed = 18446744073709551615ull;
  run.sample_period_s = 0.02;
  run.capsule_timer_hz = 1000.0;
  for (int i = 0; i < 100; ++i) {
    const double t = 0.02 * i;
    TruthSample ts;
    ts.t_s = t;
    ts.p_lumen_m = ts.p_body_m = ts.p_belt_m = Vec3(0.05 + 0.001 * t, 0.05, 0.08);
    run.truth.push_back(ts);
    BeltSample b;
    b.t_s = t;
    for (int m = 0; m < 9; ++m) b.b_T.emplace_back(1e-6 * m, -2e-6 * i, 50e-6);
    b.cameras = {CameraReport{static_cast<std::int8_t>(i % 5), 0, 100}};
    run.belt.push_back(b);
    CapsuleSample c;
    c.t_s = t;
    c.timer = static_cast<std::uint16_t>(20 * i);
    c.cameras.assign(4, CameraReport{1, 2, 50});
    c.accel = {static_cast<std::int16_t>(i), -16384, 3};
    c.delivered = i % 10 != 0;
    run.capsule.push_back(c);
  }
  return run;
}

const std::vector<std::string> kFiles = {"truth.csv", "belt.csv", "belt_ext.csv", "capsule.csv",
                                         "capsule_ext.csv", "scenario.toml", "meta.json"};

TEST(RunDir, WriteReadWriteGivesIdenticalBytes) {
  wf::test::TempDir dir;
  const RunData run = some_run();
  write_run_directory(dir / "a", run);
  const RunData back = read_run_directory(dir / "a");
  EXPECT_EQ(back.seed, run.seed);
  EXPECT_EQ(back.scenario_name, "unit");
  EXPECT_EQ(back.scenario_toml, run.scenario_toml);
  ASSERT_EQ(back.capsule.size(), 100u);
  EXPECT_FALSE(back.capsule[10].delivered);
  EXPECT_EQ(back.capsule[10].cameras[3].squal, 50);
  EXPECT_EQ(back.belt[3].cameras[0].squal, 100);
  write_run_directory(dir / "b", back);
  for (const auto& f : kFiles) {
    EXPECT_EQ(wf::test::slurp(dir / ("a/" + f)), wf::test::slurp(dir / ("b/" + f))) << f;
  }
  EXPECT_TRUE(verify_run_directory(dir / "a").empty());
}

TEST(RunDir, MetaJsonNamesEverything) {
  wf::test::TempDir dir;
  write_run_directory(dir.path(), some_run());
  const std::string meta = wf::test::slurp(dir / "meta.json");
  for (const char* key : {"\"seed\": 18446744073709551615", "\"version\"", "\"scenario\": \"unit\"",
                          "\"sample_period_s\": 0.02", "\"magnetometers\": 9", "\"capsule_cameras\": 4",
                          "\"capsule_timer_hz\": 1000.0", "\"imu_scale\"", "\"capsule_delivered\": 90",
                          "\"sha256\""}) {
    EXPECT_NE(meta.find(key), std::string::npos) << key << "\n" << meta;
  }
}

TEST(RunDir, ChecksumMismatchIsReported) {
  wf::test::TempDir dir;
  write_run_directory(dir.path(), some_run());
  std::string belt = wf::test::slurp(dir / "belt.csv");
  belt[belt.size() - 2] = '4';
  wf::test::spit(dir / "belt.csv", belt);
  const auto problems = verify_run_directory(dir.path());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("belt.csv"), std::string::npos);
  EXPECT_THROW(read_run_directory(dir.path()), IntegrityError);  // checked by default
  ReadOptions opt;
  opt.verify_checksums = false;
  EXPECT_EQ(read_run_directory(dir.path(), opt).belt.size(), 100u);
}

TEST(RunDir, MissingShortenedAndUnlistedFilesAreRefusedByName) {
  wf::test::TempDir dir;
  write_run_directory(dir.path(), some_run());
  const std::string truth = wf::test::slurp(dir / "truth.csv");
  wf::test::spit(dir / "truth.csv", truth.substr(0, truth.size() / 2));
  try {
    read_run_directory(dir.path());
    FAIL() << "a shortened truth.csv was read";
  } catch (const IntegrityError& e) {
    EXPECT_NE(std::string(e.what()).find("truth.csv: is "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--no-verify"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir / "truth.csv");
  EXPECT_THROW(read_run_directory(dir.path()), IntegrityError);
  wf::test::spit(dir / "truth.csv", truth);
  EXPECT_NO_THROW(read_run_directory(dir.path()));
  const auto problems = verify_run_files(dir.path(), {"truth.csv", "other.csv"});
  EXPECT_TRUE(problems.empty());  // other.csv: neither listed nor present
  wf::test::spit(dir / "other.csv", "x\n");
  ASSERT_EQ(verify_run_files(dir.path(), {"other.csv"}).size(), 1u);
  EXPECT_NE(verify_run_files(dir.path(), {"other.csv"})[0].find("not listed"), std::string::npos);
}

TEST(RunDir, ANonEmptyDirectoryNeedsForceAndForceReplacesEverything) {
  wf::test::TempDir dir;
  const auto run_dir = dir / "run";
  write_run_directory(run_dir, some_run());
  wf::test::spit(run_dir / "track_magnetic_float.csv", "old track\n");
  const std::string meta = wf::test::slurp(run_dir / "meta.json");
  RunData other = some_run();
  other.scenario_name = "other";
  EXPECT_THROW(write_run_directory(run_dir, other), IoError);
  EXPECT_EQ(wf::test::slurp(run_dir / "meta.json"), meta);
  EXPECT_TRUE(std::filesystem::exists(run_dir / "track_magnetic_float.csv"));
  write_run_directory(run_dir, other, {.force = true});
  EXPECT_FALSE(std::filesystem::exists(run_dir / "track_magnetic_float.csv"));
  EXPECT_EQ(read_run_meta(run_dir).scenario, "other");
  EXPECT_TRUE(verify_run_directory(run_dir).empty());
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_FALSE(is_temporary_name(e.path().filename().string())) << e.path();  // no staging left
  }
}

TEST(RunDir, AFailedWriteLeavesNoDirectory) {
  wf::test::TempDir dir;
  RunData bad = some_run();
  bad.truth[50].t_s = std::numeric_limits<double>::infinity();  // cannot be written
  EXPECT_THROW(write_run_directory(dir / "run", bad), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "staging directory left behind";
}

TEST(RunDir, OnlyAThesisBeltFile) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "belt.csv", "mag_0_x,mag_0_y,mag_0_z,optic_0_dx,optic_0_dy\n1,2,3,4,5\n1,2,3,4,5\n");
  ReadOptions opt;
  opt.sample_period_s = 0.05;
  const RunData run = read_run_directory(dir.path(), opt);
  EXPECT_TRUE(run.truth.empty());
  EXPECT_TRUE(run.capsule.empty());
  ASSERT_EQ(run.belt.size(), 2u);
  EXPECT_DOUBLE_EQ(run.belt[1].t_s, 0.05);
  EXPECT_DOUBLE_EQ(run.sample_period_s, 0.05);
}

TEST(RunDir, OnlyAThesisCapsuleFile) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "capsule.csv",
                 "timer_hi,timer_lo,optic_0_dy,optic_0_dx,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z\n"
                 "0,100,0,7,0,0,9.80665,0,0,0,20,0,-40\n");
  ReadOptions opt;
  opt.capsule_timer_hz = 500.0;
  const RunData run = read_run_directory(dir.path(), opt);
  ASSERT_EQ(run.capsule.size(), 1u);
  EXPECT_DOUBLE_EQ(run.capsule[0].t_s, 0.2);
  EXPECT_EQ(run.capsule[0].accel[2], 16384);
  EXPECT_EQ(run.capsule[0].cameras[0].dx, 7);
}

TEST(RunDir, BadMetaIsAFormatError) {
  wf::test::TempDir dir;
  write_run_directory(dir.path(), some_run());
  wf::test::spit(dir / "meta.json", "{\"format\": \"wcefuse-run-1\", \"seed\": 1");
  EXPECT_THROW(read_run_directory(dir.path()), FormatError);
  wf::test::spit(dir / "meta.json", "[1,2]");
  EXPECT_THROW(read_run_directory(dir.path()), FormatError);
  EXPECT_THROW(read_run_directory(dir / "nope"), IoError);
}

}  // namespace
}  // namespace wf::golden::io
