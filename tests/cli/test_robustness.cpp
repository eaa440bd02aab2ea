// The robustness suite: for every subcommand that reads files, damaged inputs (a value out of range, a
// truncated or shortened file, a file edited after meta.json, bad settings, empty inputs, files too
// large) must give a non-zero exit, a message naming the file and the place, and leave every output
// file exactly as it was. Small inputs: one 17 s simulated run, copied per case (a few seconds in all).
#include "tests/cli/wcefuse_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace wf::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = "golden/scenarios/speed_70mm_s.toml";  // 17 s, magnet: every method
constexpr const char* kFusedTrack = "track_magnetofuse_float.csv";
constexpr const char* kOdoTrack = "track_odometry-imu_float.csv";

/// The lines of a text.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// Joins lines with '\n' (and a final one).
std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// Replaces field `col` (0-based) of line `line` (1-based) of a CSV file.
void set_field(const fs::path& file, std::size_t line, std::size_t col, const std::string& value) {
  auto lines = lines_of(read_bytes(file));
  std::vector<std::string> fields;
  std::stringstream row(lines.at(line - 1));
  for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
  fields.at(col) = value;
  std::string joined;
  for (std::size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + fields[i];
  lines.at(line - 1) = joined;
  write_bytes(file, join(lines));
}

/// Keeps the header and the first `rows` data rows of a CSV file.
void keep_rows(const fs::path& file, std::size_t rows) {
  auto lines = lines_of(read_bytes(file));
  lines.resize(std::min(lines.size(), rows + 1));
  write_bytes(file, join(lines));
}

class Robustness : public ::testing::Test {
 protected:
  static fs::path root_;
  static fs::path base_;  ///< a good run directory with two tracks and report.json

  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("wf_robustness_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    base_ = root_ / "base";
    const fs::path logs = root_;
    ASSERT_EQ(run_tool({"simulate", kScenario, "-o", base_.string(), "-q"}, logs).rc, 0);
    ASSERT_EQ(run_tool({"localize", base_.string(), "-m", "magnetofuse", "-q"}, logs).rc, 0);
    ASSERT_EQ(run_tool({"localize", base_.string(), "-m", "odometry-imu", "-q"}, logs).rc, 0);
    ASSERT_EQ(run_tool({"evaluate", base_.string()}, logs).rc, 0);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  /// A fresh copy of the good run for one case: <root>/<test name>/run.
  fs::path fresh_run() {
    const fs::path dir = case_dir();
    fs::copy(base_, dir / "run", fs::copy_options::recursive);
    return dir / "run";
  }
  /// <root>/logs/<test name>, created: the tool's stdout and stderr (outside every watched folder).
  fs::path logs() {
    const fs::path dir = root_ / "logs" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir);
    return dir;
  }
  /// <root>/<test name>, created.
  fs::path case_dir() {
    const fs::path dir = root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir);
    return dir;
  }

  /// Runs the tool on a damaged input and checks the three promises: non-zero exit, every `mentions`
  /// in the message, nothing under `watched` changed.
  void expect_refused(const std::vector<std::string>& args, const std::vector<std::string>& mentions,
                      const fs::path& watched) {
    const auto before = snapshot(watched);
    const ToolResult r = run_tool(args, logs());
    EXPECT_NE(r.rc, 0) << "accepted: " << r.out << r.err;
    for (const auto& m : mentions) EXPECT_NE(r.err.find(m), std::string::npos) << "no '" << m << "' in: " << r.err;
    EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
    const auto after = snapshot(watched);
    EXPECT_TRUE(before == after) << "an output file changed or was left behind under " << watched;
    for (const auto& [name, bytes] : after) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  }

  /// A settings file in the case folder.
  fs::path settings(const std::string& name, const std::string& text) {
    const fs::path p = case_dir() / name;
    write_bytes(p, text);
    return p;
  }
};

fs::path Robustness::root_;
fs::path Robustness::base_;

// --- localize -------------------------------------------------------------------------------------

TEST_F(Robustness, HugeTimeInBeltExtBlamesThatFileAndLine) {
  const fs::path run = fresh_run();
  set_field(run / "belt_ext.csv", 11, 0, "1e308");
  expect_refused({"localize", run.string(), "-m", "magnetofuse", "-q", "--no-verify"}, {"belt_ext.csv:11", "t_s"}, run);
  // Without --no-verify the edit itself is refused first.
  expect_refused({"localize", run.string(), "-m", "magnetofuse", "-q"}, {"belt_ext.csv", "meta.json"}, run);
}

TEST_F(Robustness, RowsDeletedFromBeltAreRefused) {
  const fs::path run = fresh_run();
  keep_rows(run / "belt.csv", 200);
  keep_rows(run / "belt_ext.csv", 200);
  expect_refused({"localize", run.string(), "-m", "magnetofuse", "-q"}, {"belt.csv", "meta.json"}, run);
}

TEST_F(Robustness, TruncatedMidLineIsRefusedWithTheLine) {
  const fs::path run = fresh_run();
  std::string belt = read_bytes(run / "belt.csv");
  belt.resize(belt.size() / 2);
  if (belt.back() == '\n') belt.pop_back();
  write_bytes(run / "belt.csv", belt);
  expect_refused({"localize", run.string(), "-m", "magnetic", "-q", "--no-verify"}, {"belt.csv:", "newline"}, run);
  expect_refused({"localize", run.string(), "-m", "magnetic", "-q"}, {"belt.csv", "bytes"}, run);
}

TEST_F(Robustness, ReversedTimeIsRefused) {
  const fs::path run = fresh_run();
  set_field(run / "capsule_ext.csv", 20, 0, "0.001");
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q", "--no-verify"},
                 {"capsule_ext.csv:20", "does not increase"}, run);
}

TEST_F(Robustness, FieldBeyondPhysicsIsRefused) {
  const fs::path run = fresh_run();
  set_field(run / "belt.csv", 30, 4, "1e300");
  expect_refused({"localize", run.string(), "-m", "magnetic", "-q", "--no-verify"}, {"belt.csv:30", "mag_1_y"}, run);
}

TEST_F(Robustness, FileMissingOrUnlistedIsRefused) {
  const fs::path run = fresh_run();
  fs::remove(run / "capsule_ext.csv");
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q"}, {"capsule_ext.csv", "missing"}, run);
  const fs::path other = case_dir() / "other";
  fs::create_directories(other);
  ASSERT_EQ(run_tool({"simulate", "golden/scenarios/line_150mm.toml", "-o", other.string(), "-q"}, logs()).rc, 0);
  fs::remove(other / "belt.csv");
  fs::remove(other / "belt_ext.csv");
  auto meta = read_bytes(other / "meta.json");
  write_bytes(other / "belt.csv", read_bytes(run / "belt.csv"));  // a stale file meta.json does not list
  std::string m = meta;
  const auto at = m.find("\"belt.csv\"");
  ASSERT_NE(at, std::string::npos);
  m.replace(at, std::string("\"belt.csv\"").size(), "\"unused.csv\"");
  write_bytes(other / "meta.json", m);
  expect_refused({"localize", other.string(), "-m", "odometry-imu", "-q"}, {"belt.csv", "not listed"}, other);
}

TEST_F(Robustness, EmptyDirectoryIsAnError) {
  const fs::path dir = case_dir() / "empty";
  fs::create_directories(dir);
  expect_refused({"localize", dir.string(), "-m", "odometry-imu", "-q"}, {"no capsule.csv or belt.csv"}, dir);
}

TEST_F(Robustness, HeaderOnlyRunIsAnError) {
  const fs::path dir = case_dir() / "thesis";
  fs::create_directories(dir);
  write_bytes(dir / "capsule.csv", lines_of(read_bytes(base_ / "capsule.csv")).front() + "\n");
  expect_refused({"localize", dir.string(), "-m", "odometry-imu", "-q"}, {"no capsule.csv or belt.csv"}, dir);
}

TEST_F(Robustness, ThesisLayoutWithoutMetaIsAcceptedAndSaysSo) {
  const fs::path dir = case_dir() / "thesis";
  fs::create_directories(dir);
  fs::copy(base_ / "capsule.csv", dir / "capsule.csv");
  const ToolResult r = run_tool({"localize", dir.string(), "-m", "odometry-imu", "-q"}, logs());
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("no meta.json"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / kOdoTrack));
}

TEST_F(Robustness, MagneticFixesStayInsideTheSearchBounds) {
  // The magnet travels x = 10..90 mm; a box ending at x = 40 mm: fixes beyond it are dropped, never output.
  const fs::path run = fresh_run();
  const fs::path cfg = settings("box.toml", "[optimizer]\nbounds_upper = [4, 15, 15, 1, 1, 1]\n");
  const fs::path track = case_dir() / "track.csv";
  const ToolResult r = run_tool({"localize", run.string(), "-m", "magnetic", "--config", cfg.string(), "-o", track.string()},
                                logs());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("outside the search bounds"), std::string::npos) << r.err;
  const auto rows = lines_of(read_bytes(track));
  ASSERT_GT(rows.size(), 1U);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double x_mm = std::stod(rows[i].substr(rows[i].find(',') + 1));
    EXPECT_LE(x_mm, 40.001) << "line " << i + 1 << ": " << rows[i];
  }
}

// --- settings (--config, --calibration) -------------------------------------------------------------

TEST_F(Robustness, BadSettingsNameFileLineAndKey) {
  const fs::path run = fresh_run();
  struct Case {
    std::string text;
    std::string key;
  };
  const std::vector<Case> cases = {
      {"[fusion]\nalpha_min = nan\n", "alpha_min"},
      {"[fusion]\nalpha_min = 0.5\nalpha_max = 0.1\n", "alpha_max"},
      {"[optimizer]\npso_particles = 0\n", "pso_particles"},
      {"[optimizer]\npso_particles = 2000000000\n", "pso_particles"},
      {"[optimizer]\npso_iterations = 2000000000\n", "pso_iterations"},
      {"[optimizer]\npso_iterations = 2e9\n", "pso_iterations"},
      {"[optimizer]\npso_particles = 99999999999999\n", "pso_particles"},
      {"[optimizer]\nbounds_lower = [-inf, -3, -3, -1, -1, -1]\n", "bounds_lower"},
      {"[optimizer]\nmax_opt_cycle = 0\n", "max_opt_cycle"},
      {"[optimizer]\nupdate_loc_interval_ms = nan\n", "update_loc_interval_ms"},
      {"[fusion]\nalpha_max = 1.5\n", "alpha_max"},
      {"[magnet]\nmoment_Am2 = -1\n", "moment_Am2"},
      {"[optimizer]\nbounds_upper = [inf, 15, 15, 1, 1, 1]\n", "bounds_upper"},
      {"[optimizer]\nbounds_lower = [15, -3, -3, -1, -1, -1]\nbounds_upper = [-3, 15, 15, 1, 1, 1]\n",
       "bounds_upper"},
      {"[magnet]\nmoment_Am2 = 0\n", "moment_Am2"},
      {"[calibration]\nimu_gyro_bias_dps = [1e9, 0, 0]\n", "imu_gyro_bias_dps"},
      {"[belt]\nsample_period_s = -1\n", "sample_period_s"},
  };
  int n = 0;
  for (const auto& c : cases) {
    const fs::path file = settings("bad" + std::to_string(n++) + ".toml", c.text);
    SCOPED_TRACE(c.text);
    expect_refused({"localize", run.string(), "-m", "magnetofuse", "-q", "--config", file.string()},
                   {file.filename().string() + ":", c.key}, run);
  }
  const fs::path cal = settings("cal.toml", "[calibration]\nimu_gyro_bias_dps = [1e9, 0, 0]\n");
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q", "--calibration", cal.string()},
                 {"cal.toml:2", "imu_gyro_bias_dps"}, run);
}

TEST_F(Robustness, ConfigTooLargeIsRefusedBeforeReading) {
  const fs::path run = fresh_run();
  const fs::path big = case_dir() / "big.toml";
  write_bytes(big, std::string((std::size_t{4} << 20) + 1, '#'));
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q", "--config", big.string()},
                 {"big.toml", "limit"}, run);
}

TEST_F(Robustness, ConfigFromADeviceIsRefused) {
  const fs::path run = fresh_run();
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q", "--config", "/dev/zero"}, {"/dev/zero"}, run);
}

TEST_F(Robustness, InfiniteBoundsAreRefusedForTheFixedChipToo) {
  // The fixed-point chip takes its host fixes from the same solver and the same settings table.
  const fs::path run = fresh_run();
  const fs::path cfg = settings("inf.toml", "[optimizer]\nbounds_upper = [inf, 15, 15, 1, 1, 1]\n");
  expect_refused({"localize", run.string(), "-m", "magnetofuse", "--arith", "fixed", "-q", "--config", cfg.string()},
                 {"inf.toml:2", "bounds_upper"}, run);
}

TEST_F(Robustness, ConstantTimeIsRefused) {
  const fs::path run = fresh_run();
  const auto lines = lines_of(read_bytes(run / "belt_ext.csv"));
  set_field(run / "belt_ext.csv", 15, 0, lines.at(13).substr(0, lines.at(13).find(',')));  // line 15 = line 14's time
  expect_refused({"localize", run.string(), "-m", "magnetic", "-q", "--no-verify"}, {"belt_ext.csv:15", "does not increase"},
                 run);
}

TEST_F(Robustness, TwoLocalizeRunsIntoOneFileNeverMix) {
  const fs::path run = fresh_run();
  const fs::path out = case_dir() / "track.csv";
  const fs::path la = logs() / "a", lb = logs() / "b";
  fs::create_directories(la);
  fs::create_directories(lb);
  const pid_t a = wf::test::start_tool({"localize", run.string(), "-m", "odometry-imu", "-q", "-o", out.string()}, la);
  const pid_t b = wf::test::start_tool({"localize", run.string(), "-m", "magnetofuse", "-q", "-o", out.string()}, lb);
  ASSERT_EQ(wf::test::wait_tool(a, la).rc, 0);
  ASSERT_EQ(wf::test::wait_tool(b, lb).rc, 0);
  const std::string got = read_bytes(out);
  ASSERT_EQ(run_tool({"localize", run.string(), "-m", "odometry-imu", "-q", "-o", (case_dir() / "a.csv").string()}, la).rc, 0);
  ASSERT_EQ(run_tool({"localize", run.string(), "-m", "magnetofuse", "-q", "-o", (case_dir() / "b.csv").string()}, lb).rc, 0);
  EXPECT_TRUE(got == read_bytes(case_dir() / "a.csv") || got == read_bytes(case_dir() / "b.csv"))
      << "the file holds neither complete track";
  for (const auto& e : fs::directory_iterator(case_dir()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

// --- simulate -----------------------------------------------------------------------------------------

TEST_F(Robustness, SimulateRefusesADeviceAndAHugeRun) {
  const fs::path out = case_dir() / "out";
  expect_refused({"simulate", "/dev/zero", "-o", out.string(), "-q"}, {"/dev/zero", "limit"}, case_dir());
  const std::string text = read_bytes(kScenario);
  std::string huge = text;
  const auto at = huge.find("duration_s = ");
  huge.replace(at, huge.find('\n', at) - at, "duration_s = 999999.0\nsample_rate_hz = 1000.0");
  const fs::path sc = settings("huge.toml", huge);
  expect_refused({"simulate", sc.string(), "-o", out.string(), "-q"}, {"needs", "MiB"}, case_dir());
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Robustness, SimulateIntoAUsedDirectoryNeedsForceAndForceClears) {
  const fs::path run = fresh_run();
  expect_refused({"simulate", "golden/scenarios/line_150mm.toml", "-o", run.string(), "-q"}, {"not empty", "--force"},
                 run);
  const ToolResult r =
      run_tool({"simulate", "golden/scenarios/line_150mm.toml", "-o", run.string(), "-q", "--force"}, logs());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_FALSE(fs::exists(run / kFusedTrack)) << "an old track survived --force";
  EXPECT_FALSE(fs::exists(run / "report.json"));
  EXPECT_NE(read_bytes(run / "meta.json").find("line_150mm"), std::string::npos);
  for (const auto& e : fs::directory_iterator(case_dir()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(Robustness, BadScenariosNameFileLineAndKey) {
  const fs::path out = case_dir() / "out";
  write_bytes(case_dir() / "keep.txt", "old\n");
  const std::string text = read_bytes(kScenario);
  struct Case {
    std::string from, to;  ///< replace the first `from` in the scenario by `to`
    std::string key;       ///< the key the message must name
  };
  const std::vector<Case> cases = {
      {"duration_s = 17.1", "duration_s = inf", "scenario.duration_s"},
      {"duration_s = 17.1", "duration_s = nan", "scenario.duration_s"},
      {"duration_s = 17.1", "duration_s = 0.02\nsample_rate_hz = 50.0", "scenario.duration_s"},
      {"seed = 1", "seed = 1.5", "scenario.seed"},
      {"cycles = 3", "cycles = 1e9", "cycles"},
      {"cycles = 3", "cycles = 9999999999", "cycles"},
      {"speed_mps = 0.07", "speed_mps = -0.07", "speed_mps"},
      {"length_m = 0.08", "length_m = 1e308", "path.length_m"},
      {"magnet = true", "magnet = true\ntimer_hz = 1e7", "capsule.timer_hz"},
      {"magnet = true", "magnet = true\nmagnet_diameter_m = 0.03", "capsule.magnet_diameter_m"},
      {"magnet = true", "magnet = true\nbogus_key = 1", "capsule.bogus_key"},
      {"[sensors.camera]", "[sensors.ambient]\ninterference_period_min_s = 50.0\ninterference_period_max_s = 5.0\n\n"
                           "[sensors.camera]", "sensors.ambient.interference_period_max_s"},
      {"[[motion]]\ntype = \"stationary\"", "[[motion]]\ntype = \"bursts\"\nduration_s = 1.0\npush_min_m = 0.09\n[[motion]]\ntype = \"stationary\"",
       "push_max_m"},
      {"[[motion]]\ntype = \"stationary\"", "[[motion]]\ntype = \"scripted\"\ntimes_s = [0.0, 2.0, 1.0]\narc_m = [0.0, 0.01, 0.02]\n"
                                               "[[motion]]\ntype = \"stationary\"", "times_s"},
  };
  int n = 0;
  for (const auto& c : cases) {
    std::string bad = text;
    const auto at = bad.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    bad.replace(at, c.from.size(), c.to);
    const fs::path sc = settings("bad" + std::to_string(n++) + ".toml", bad);
    SCOPED_TRACE(c.to);
    expect_refused({"simulate", sc.string(), "-o", out.string(), "-q"}, {sc.filename().string() + ":", c.key}, case_dir());
    EXPECT_FALSE(fs::exists(out));
  }
}

// --- evaluate ----------------------------------------------------------------------------------------

TEST_F(Robustness, EvaluateRefusesDamagedTracksAndTruth) {
  const fs::path run = fresh_run();
  const std::string fused = read_bytes(run / kFusedTrack);
  set_field(run / kFusedTrack, 7, 1, "1e308");
  expect_refused({"evaluate", run.string()}, {std::string(kFusedTrack) + ":7", "x_mm"}, run);
  write_bytes(run / kFusedTrack, fused);

  // A track of another run: its times match no truth sample.
  auto lines = lines_of(fused);
  for (std::size_t i = 1; i < lines.size(); ++i) lines[i] = "1000" + lines[i];
  write_bytes(run / kFusedTrack, join(lines));
  expect_refused({"evaluate", run.string()}, {kFusedTrack, "matches"}, run);
  write_bytes(run / kFusedTrack, lines.front() + "\n");
  expect_refused({"evaluate", run.string()}, {kFusedTrack, "no track samples"}, run);
  write_bytes(run / kFusedTrack, fused);

  set_field(run / "truth.csv", 12, 3, "12.5");
  expect_refused({"evaluate", run.string()}, {"truth.csv", "meta.json"}, run);
}

TEST_F(Robustness, CalibrationOfAnotherDeviceIsRefused) {
  const fs::path run = fresh_run();
  const fs::path dir = case_dir();
  const fs::path own = dir / "own.toml";
  const ToolResult cal = run_tool({"calibrate", run.string(), "-o", own.string(), "--belt-samples", "0"}, logs());
  ASSERT_EQ(cal.rc, 0) << cal.err;
  EXPECT_NE(cal.out.find("device seed 1"), std::string::npos) << cal.out;  // says which device it calibrated
  std::string text = read_bytes(own);
  const std::size_t at = text.find("device_seed = 1 ");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 15, "device_seed = 2");
  const fs::path other = dir / "other.toml";
  write_bytes(other, text);
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q", "--calibration", other.string()},
                 {"device seed 2", "device seed 1", "--any-device"}, run);
  const ToolResult anyway = run_tool({"localize", run.string(), "-m", "odometry-imu", "-q", "--calibration",
                                      other.string(), "--any-device", "-o", (dir / "anyway.csv").string()},
                                     logs());
  EXPECT_EQ(anyway.rc, 0) << anyway.err;
  EXPECT_NE(anyway.err.find("warning"), std::string::npos) << anyway.err;
  const ToolResult same = run_tool({"localize", run.string(), "-m", "odometry-imu", "-q", "--calibration",
                                    own.string(), "-o", (dir / "same.csv").string()},
                                   logs());
  EXPECT_EQ(same.rc, 0) << same.err;
  EXPECT_EQ(same.err.find("warning"), std::string::npos) << same.err;
}

// --- trace, calibrate, replay, cosim, precision --------------------------------------------------------

TEST_F(Robustness, OtherRunReadersRefuseADamagedRun) {
  const fs::path run = fresh_run();
  set_field(run / "capsule.csv", 40, 2, "5");
  const fs::path out = case_dir() / "out";
  fs::create_directories(out);
  write_bytes(out / "trace.csv", "old\n");
  write_bytes(out / "cal.toml", "old\n");
  expect_refused({"trace", run.string(), "-o", (out / "trace.csv").string()}, {"capsule.csv", "meta.json"}, out);
  expect_refused({"calibrate", run.string(), "-o", (out / "cal.toml").string()}, {"capsule.csv", "meta.json"}, out);
  set_field(run / "belt.csv", 40, 0, "5");
  expect_refused({"replay", run.string(), "--port", (out / "no_such_port").string(), "--speed", "0"},
                 {"belt.csv", "meta.json"}, out);
}

TEST_F(Robustness, ReplayRefusesTimesItCannotPace) {
  const fs::path run = fresh_run();
  const fs::path out = case_dir() / "out";
  fs::create_directories(out);
  // Row 19 (line 21) comes 0.5 ms after row 18: pacing by it would send the rest at once.
  set_field(run / "belt_ext.csv", 21, 0, "0.3605");
  expect_refused({"replay", run.string(), "--port", (out / "no_such_port").string(), "--no-verify"},
                 {"belt_ext.csv:21", "t_s", "cannot be paced"}, out);
  expect_refused({"replay", run.string(), "--port", (out / "no_such_port").string(), "--speed", "1e-9"},
                 {"--speed"}, out);
  expect_refused({"replay", run.string(), "--port", (out / "no_such_port").string(), "--max-gap", "1e9"},
                 {"--max-gap"}, out);
  EXPECT_FALSE(fs::exists(out / "no_such_port"));
}

TEST_F(Robustness, CapsuleTimerThatDoesNotAdvanceIsRefused) {
  const fs::path run = fresh_run();
  const auto lines = lines_of(read_bytes(run / "capsule.csv"));
  auto edited = lines;
  edited.at(30) = edited.at(29);  // a duplicated row: the timer (the layout's time column) stands still
  write_bytes(run / "capsule.csv", join(edited));
  fs::remove(run / "capsule_ext.csv");  // the thesis layout alone: time comes from the timer
  expect_refused({"localize", run.string(), "-m", "odometry-imu", "-q", "--no-verify"}, {"capsule.csv:31", "timer"}, run);
}

TEST_F(Robustness, CosimRefusesEmptyAndMalformedTraces) {
  if (!WF_TEST_HAS_RTL) GTEST_SKIP() << "built without the verilated RTL";
  const fs::path run = fresh_run();
  const fs::path dir = case_dir();
  ASSERT_EQ(run_tool({"trace", run.string(), "-o", (dir / "good.csv").string()}, logs()).rc, 0);
  const auto good = lines_of(read_bytes(dir / "good.csv"));
  std::vector<std::string> header;
  std::size_t first_reg = 0;
  for (std::size_t i = 0; i < good.size() && good[i].rfind("#", 0) == 0; ++i) {
    header.push_back(good[i]);
    if (first_reg == 0 && good[i].rfind("# reg ", 0) == 0) first_reg = i;
  }
  ASSERT_GT(first_reg, 0U);
  write_bytes(dir / "empty.csv", "");
  write_bytes(dir / "header_only.csv", join(header) + good.at(header.size()) + "\n");
  auto bad_reg = good;
  bad_reg[first_reg] = bad_reg[first_reg].substr(0, bad_reg[first_reg].find(" = ")) + " = 12xyz";
  write_bytes(dir / "bad_reg.csv", join(bad_reg));
  auto no_reg = good;
  no_reg.erase(no_reg.begin() + static_cast<std::ptrdiff_t>(first_reg));
  write_bytes(dir / "no_reg.csv", join(no_reg));
  const fs::path fst = dir / "m.fst";
  expect_refused({"cosim", (dir / "empty.csv").string(), "--fst", fst.string()}, {"empty.csv"}, run);
  expect_refused({"cosim", (dir / "header_only.csv").string(), "--fst", fst.string()}, {"header_only.csv", "no records"},
                 run);
  expect_refused({"cosim", (dir / "bad_reg.csv").string(), "--fst", fst.string()},
                 {"bad_reg.csv:" + std::to_string(first_reg + 1), "12xyz"}, run);
  expect_refused({"cosim", (dir / "no_reg.csv").string(), "--fst", fst.string()}, {"no_reg.csv", "no header line"}, run);
  EXPECT_FALSE(fs::exists(fst));
}

// The two newest readers: `system` reads a scenario like `simulate`, `vectors` a trace or a run directory
// like `cosim`; both refuse damaged input by name and write nothing.
TEST_F(Robustness, SystemAndVectorsRefuseDamagedInputs) {
  const fs::path dir = case_dir();
  std::string bad = read_bytes(kScenario);
  const auto at = bad.find("duration_s = 17.1");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, std::string("duration_s = 17.1").size(), "duration_s = inf");
  const fs::path sc = settings("bad_system.toml", bad);
  expect_refused({"system", sc.string(), "-o", (dir / "sys").string(), "--arith", "fixed", "-q"},
                 {"bad_system.toml:", "scenario.duration_s"}, dir);
  EXPECT_FALSE(fs::exists(dir / "sys"));
  write_bytes(dir / "empty.csv", "");
  expect_refused({"vectors", (dir / "empty.csv").string(), "-o", (dir / "v").string()}, {"empty.csv"}, dir);
  EXPECT_FALSE(fs::exists(dir / "v"));
  const fs::path run = fresh_run();
  keep_rows(run / "belt.csv", 200);
  expect_refused({"vectors", run.string(), "--method", "magnetofuse", "-o", (dir / "v").string()},
                 {"belt.csv", "meta.json"}, run);
  EXPECT_FALSE(fs::exists(dir / "v"));
}

// `bench thesis` reads its scenarios from --scenarios: a damaged one is named before anything runs, and
// neither the results page nor the tables are written.
TEST_F(Robustness, BenchRefusesADamagedScenario) {
  const fs::path dir = case_dir();
  const fs::path scenarios = dir / "scenarios";
  fs::create_directories(scenarios);
  for (const auto& e : fs::directory_iterator("golden/scenarios"))
    if (e.path().extension() == ".toml") fs::copy_file(e.path(), scenarios / e.path().filename());
  std::string bad = read_bytes(scenarios / "tracks_3d_1.toml");
  const auto at = bad.find("duration_s = ");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, bad.find('\n', at) - at, "duration_s = inf");
  write_bytes(scenarios / "tracks_3d_1.toml", bad);
  expect_refused({"bench", "thesis", "--scenarios", scenarios.string(), "-o", (dir / "out").string(), "--results",
                  (dir / "results.md").string(), "--no-plots"},
                 {"tracks_3d_1.toml:", "scenario.duration_s"}, scenarios);
  EXPECT_FALSE(fs::exists(dir / "results.md"));
}

TEST_F(Robustness, PrecisionWithNoScenarioIsAnError) {
  const fs::path dir = case_dir();
  const fs::path out = dir / "precision.md";
  write_bytes(out, "old\n");
  const fs::path empty = dir / "no_scenarios";
  fs::create_directories(empty);
  expect_refused({"precision", "--only", "no_such", "-o", out.string()}, {"no_such"}, dir);
  expect_refused({"precision", "--scenarios", empty.string(), "-o", out.string()}, {"no scenario"}, dir);
  EXPECT_EQ(read_bytes(out), "old\n");
}

}  // namespace
}  // namespace wf::test
