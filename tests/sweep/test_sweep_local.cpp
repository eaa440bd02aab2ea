// The local runner end to end (docs/sweep.md): the 4-point smoke sweep through GNU parallel; a rerun runs
// nothing and gives the same table byte for byte; a deleted or half-written point result re-runs only
// that point.
#include "tests/sweep/sweep_cli.hpp"

#include <unistd.h>

namespace wf::host::sweep_test {
namespace {

TEST(SweepLocal, SmokeSweepIsResumableAndByteStable) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const fs::path dir = fresh_dir("sweep_local");
  const fs::path out = dir / "out";
  const std::string run = kSmokeManifest.string() + " -o " + out.string() + " --jobs 2";
  ASSERT_EQ(wcefuse("sweep " + run, dir / "1.log"), 0) << slurp(dir / "1.log");
  EXPECT_NE(slurp(dir / "1.log").find("4 points, 4 to run"), std::string::npos) << slurp(dir / "1.log");
  const std::string csv = slurp(out / "sweep.csv");
  const std::string json = slurp(out / "sweep.json");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;  // header + 4 points
  const auto times = point_times(out);
  ASSERT_EQ(times.size(), 4u);

  // Rerun: nothing runs, nothing is rewritten but the table, which is the same.
  ASSERT_EQ(wcefuse("sweep " + run, dir / "2.log"), 0) << slurp(dir / "2.log");
  EXPECT_NE(slurp(dir / "2.log").find("4 points, 0 to run"), std::string::npos) << slurp(dir / "2.log");
  EXPECT_EQ(point_times(out), times);
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
  EXPECT_EQ(slurp(out / "sweep.json"), json);

  // One result deleted and one cut short (never counts as done): exactly those two run again.
  auto it = times.begin();
  const std::string deleted = it->first;
  const std::string truncated = (++it)->first;
  fs::remove(out / "points" / deleted);
  {
    const std::string half = slurp(out / "points" / truncated);
    std::ofstream(out / "points" / truncated, std::ios::binary | std::ios::trunc) << half.substr(0, half.size() / 2);
  }
  ASSERT_EQ(wcefuse("sweep " + run, dir / "3.log"), 0) << slurp(dir / "3.log");
  EXPECT_NE(slurp(dir / "3.log").find("4 points, 2 to run"), std::string::npos) << slurp(dir / "3.log");
  for (const auto& [name, t] : point_times(out)) {
    if (name == deleted || name == truncated) continue;
    EXPECT_EQ(t, times.at(name)) << name << " ran again";
  }
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
  EXPECT_EQ(slurp(out / "sweep.json"), json);
  fs::remove_all(dir);
}

TEST(SweepLocal, BuildOnlyRunsNothingAndSetsAreChecked) {
  const fs::path dir = fresh_dir("sweep_build_only");
  const fs::path out = dir / "out";
  const std::string run = kSmokeManifest.string() + " -o " + out.string();
  // The chip's set needs no build: this program runs its points, and nothing runs or merges.
  ASSERT_EQ(wcefuse("sweep " + run + " --sets chip --build-only", dir / "1.log"), 0) << slurp(dir / "1.log");
  EXPECT_NE(slurp(dir / "1.log").find("nothing run (--build-only)"), std::string::npos) << slurp(dir / "1.log");
  EXPECT_TRUE(point_times(out).empty());
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
  // A set the manifest does not have is refused, naming it and the manifest's axis.
  EXPECT_NE(wcefuse("sweep " + run + " --sets chip,lean", dir / "2.log"), 0);
  EXPECT_NE(slurp(dir / "2.log").find("'lean' is not on the manifest's formats axis (chip)"), std::string::npos)
      << slurp(dir / "2.log");
  fs::remove_all(dir);
}

// --merge-only: the table of the complete sets only, nothing built or run, the incomplete sets named; the
// table is the one a sweep of those sets alone writes, byte for byte.
TEST(SweepLocal, MergeOnlyMergesTheCompleteSetsAndRunsNothing) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const fs::path dir = fresh_dir("sweep_merge_only");
  const fs::path out = dir / "out";
  const fs::path manifest = fs::absolute(dir / "two_sets.toml");
  std::ofstream(manifest) << "[sweep]\nformats = [\"chip\", \"pos37\"]\n"
                             "scenarios = [\"speed_70mm_s\"]\nmethods = [\"odometry-imu\"]\nmax_samples = 100\n"
                             "[formats.pos37.Pos]\nw = 37\n";
  const std::string run = manifest.string() + " -o " + out.string();
  // Nothing complete yet: refused, naming every set and what it lacks.
  EXPECT_NE(wcefuse("sweep " + run + " --merge-only", dir / "0.log"), 0);
  EXPECT_NE(slurp(dir / "0.log").find("pos37: 0 of 1 points"), std::string::npos) << slurp(dir / "0.log");
  ASSERT_EQ(wcefuse("sweep " + run + " --sets chip", dir / "1.log"), 0) << slurp(dir / "1.log");
  const std::string csv = slurp(out / "sweep.csv");
  const std::string json = slurp(out / "sweep.json");
  fs::remove(out / "sweep.csv");
  const auto times = point_times(out);
  ASSERT_EQ(wcefuse("sweep " + run + " --merge-only", dir / "2.log"), 0) << slurp(dir / "2.log");
  EXPECT_NE(slurp(dir / "2.log").find("merged 1 of 2 formats sets (chip)"), std::string::npos) << slurp(dir / "2.log");
  EXPECT_NE(slurp(dir / "2.log").find("pos37: 0 of 1 points"), std::string::npos) << slurp(dir / "2.log");
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
  EXPECT_EQ(slurp(out / "sweep.json"), json);
  EXPECT_EQ(point_times(out), times);  // nothing ran
  EXPECT_FALSE(fs::exists(out / "builds"));  // nothing was built for pos37
  EXPECT_NE(wcefuse("sweep " + run + " --merge-only --build-only", dir / "3.log"), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wf::host::sweep_test
