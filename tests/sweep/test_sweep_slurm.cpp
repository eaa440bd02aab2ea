// The Slurm runner end to end (docs/sweep.md, "Runners"): tests/sweep/slurm_local.sh starts munge, slurmctld
// and slurmd on localhost under a fresh temporary directory, the 4-point smoke sweep runs as a Slurm job
// array, and its merged table must equal the local runner's byte for byte; so must the thesis bench's
// results.json with its two seeds as a Slurm array ("The bench on the runners"). Needs root and the Debian
// packages slurm-wlm, munge and parallel; skipped otherwise.
#include "tests/sweep/sweep_cli.hpp"

#include <unistd.h>

namespace wf::host::sweep_test {
namespace {

/// Why a single-node Slurm cannot run here ("" when it can).
std::string no_slurm_because() {
  if (::geteuid() != 0) return "needs root (slurmd and munged run as root here)";
  for (const char* program : {"slurmctld", "slurmd", "munged", "sbatch", "parallel"}) {
    if (std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) != 0)
      return std::string(program) + " is not installed (Debian packages slurm-wlm, munge, parallel)";
  }
  return "";
}

TEST(SweepSlurm, SingleNodeArrayGivesTheLocalRunnersTable) {
  if (const std::string why = no_slurm_because(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = fresh_dir("sweep_slurm");
  ASSERT_EQ(wcefuse("sweep " + kSmokeManifest.string() + " -o " + (dir / "local").string(), dir / "local.log"), 0)
      << slurp(dir / "local.log");
  const std::string cmd = "tests/sweep/slurm_local.sh " + std::string(WF_WCEFUSE_DIR) + "/wcefuse sweep " +
                          kSmokeManifest.string() + " -o " + (dir / "slurm").string() + " --runner slurm >" +
                          (dir / "slurm.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "slurm.log");
  EXPECT_NE(slurp(dir / "slurm" / "sweep.sbatch").find("#SBATCH --array=0-3"), std::string::npos);
  const std::string local = slurp(dir / "local" / "sweep.csv");
  ASSERT_FALSE(local.empty());
  EXPECT_EQ(slurp(dir / "slurm" / "sweep.csv"), local);
  EXPECT_EQ(slurp(dir / "slurm" / "sweep.json"), slurp(dir / "local" / "sweep.json"));
  fs::remove_all(dir);
}

TEST(SweepSlurm, BenchSeedsAsAnArrayGiveTheLocalRunnersResults) {
  if (const std::string why = no_slurm_because(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = fresh_dir("bench_slurm");
  const std::string bench = " bench thesis --seeds 2 --results '' --no-plots -o ";
  ASSERT_EQ(wcefuse(bench + (dir / "local").string(), dir / "local.log"), 0) << slurp(dir / "local.log");
  const std::string cmd = "tests/sweep/slurm_local.sh " + std::string(WF_WCEFUSE_DIR) + "/wcefuse" + bench +
                          (dir / "slurm").string() + " --runner slurm >" + (dir / "slurm.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "slurm.log");
  EXPECT_NE(slurp(dir / "slurm" / "bench.sbatch").find("#SBATCH --array=0-1"), std::string::npos);
  const std::string local = slurp(dir / "local" / "results.json");
  ASSERT_FALSE(local.empty());
  EXPECT_EQ(slurp(dir / "slurm" / "results.json"), local);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wf::host::sweep_test
