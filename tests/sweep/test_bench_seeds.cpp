// `wcefuse bench thesis --seeds 2` on the sweep's local runner (docs/sweep.md, "The bench on the runners"):
// one GNU parallel job per seed, each writing OUT/seeds/<index>.json, merged into the same results.json and
// plot tables as the one-process loop (`--runner inline`), byte for byte; a rerun runs no seed, and a
// half-written seed file runs that seed alone again. The scenarios come from a copy of golden/scenarios
// (`--scenarios`), so the seed files' inputs are the copy's bytes.
#include "tests/sweep/sweep_cli.hpp"

namespace wf::host::sweep_test {
namespace {

/// The bench command on `scenarios` into `out`, with no results page and no plots.
std::string bench_args(const fs::path& scenarios, const fs::path& out, const std::string& runner) {
  return "bench thesis --seeds 2 --jobs 2 --runner " + runner + " --scenarios " + scenarios.string() + " -o " +
         out.string() + " --results '' --no-plots";
}

TEST(BenchSeeds, LocalRunnerGivesTheInlineLoopsResultsAndResumes) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const fs::path dir = fresh_dir("bench_seeds");
  const fs::path scenarios = dir / "scenarios";
  fs::create_directories(scenarios);
  for (const auto& e : fs::directory_iterator("golden/scenarios"))
    if (e.path().extension() == ".toml") fs::copy_file(e.path(), scenarios / e.path().filename());
  ASSERT_EQ(wcefuse(bench_args(scenarios, dir / "inline", "inline"), dir / "inline.log"), 0) << slurp(dir / "inline.log");
  ASSERT_EQ(wcefuse(bench_args(scenarios, dir / "local", "local"), dir / "local.log"), 0) << slurp(dir / "local.log");
  EXPECT_NE(slurp(dir / "local.log").find("2 seed(s), 2 to run"), std::string::npos) << slurp(dir / "local.log");
  const std::string json = slurp(dir / "inline" / "results.json");
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(slurp(dir / "local" / "results.json"), json);
  for (const char* table : {"speed.csv", "method1.csv", "alpha.csv", "track_tracks_3d_1.csv", "track_m1_line_150mm.csv"})
    EXPECT_EQ(slurp(dir / "local" / table), slurp(dir / "inline" / table)) << table;
  ASSERT_TRUE(fs::exists(dir / "local" / "seeds" / "0.json"));
  ASSERT_TRUE(fs::exists(dir / "local" / "seeds" / "1.json"));

  // A rerun runs nothing and writes the same results.
  const auto before = fs::last_write_time(dir / "local" / "seeds" / "0.json");
  ASSERT_EQ(wcefuse(bench_args(scenarios, dir / "local", "local"), dir / "rerun.log"), 0) << slurp(dir / "rerun.log");
  EXPECT_NE(slurp(dir / "rerun.log").find("2 seed(s), 0 to run"), std::string::npos) << slurp(dir / "rerun.log");
  EXPECT_EQ(fs::last_write_time(dir / "local" / "seeds" / "0.json"), before);
  EXPECT_EQ(slurp(dir / "local" / "results.json"), json);

  // A half-written seed file is not a result: that seed alone runs again.
  const std::string seed1 = slurp(dir / "local" / "seeds" / "1.json");
  std::ofstream(dir / "local" / "seeds" / "1.json", std::ios::binary) << seed1.substr(0, seed1.size() / 2);
  ASSERT_EQ(wcefuse(bench_args(scenarios, dir / "local", "local"), dir / "resume.log"), 0) << slurp(dir / "resume.log");
  EXPECT_NE(slurp(dir / "resume.log").find("2 seed(s), 1 to run"), std::string::npos) << slurp(dir / "resume.log");
  EXPECT_EQ(slurp(dir / "local" / "seeds" / "1.json"), seed1);
  EXPECT_EQ(slurp(dir / "local" / "results.json"), json);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wf::host::sweep_test
