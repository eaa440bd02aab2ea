// AtomicFile: the target changes only on commit; a failure leaves the previous file and no temporary.
#include "golden/common/io/atomic_file.hpp"

#include "golden/common/io/format_error.hpp"
#include "golden/common/io/track_csv.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <limits>
#include <stdexcept>

namespace wf::golden::io {
namespace {

namespace fs = std::filesystem;

/// Names in dir that are writer temporaries.
std::size_t temporaries(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += is_temporary_name(e.path().filename().string()) ? 1 : 0;
  return n;
}

TEST(AtomicFile, CommitReplacesAndLeavesNoTemporary) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "out.txt", "old\n");
  {
    AtomicFile f(dir / "out.txt");
    f.write("new ");
    EXPECT_EQ(wf::test::slurp(dir / "out.txt"), "old\n");  // not yet
    EXPECT_EQ(temporaries(dir.path()), 1u);
    f.write("content\n");
    f.commit();
  }
  EXPECT_EQ(wf::test::slurp(dir / "out.txt"), "new content\n");
  EXPECT_EQ(temporaries(dir.path()), 0u);
}

TEST(AtomicFile, UncommittedLeavesThePreviousFile) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "out.txt", "old\n");
  {
    AtomicFile f(dir / "out.txt");
    f.write("partial");
  }  // an exception unwinding through here is the same
  EXPECT_EQ(wf::test::slurp(dir / "out.txt"), "old\n");
  EXPECT_EQ(temporaries(dir.path()), 0u);
}

TEST(AtomicFile, AValueThatCannotBeWrittenLeavesThePreviousTrack) {
  wf::test::TempDir dir;
  std::vector<TrackSample> track(3);
  for (std::size_t i = 0; i < track.size(); ++i) track[i].t_s = 0.1 * static_cast<double>(i);
  write_track_csv(dir / "track_magnetic_float.csv", track);
  const std::string before = wf::test::slurp(dir / "track_magnetic_float.csv");
  track[2].p_m.x() = 1e300;
  EXPECT_THROW(write_track_csv(dir / "track_magnetic_float.csv", track), std::invalid_argument);
  EXPECT_EQ(wf::test::slurp(dir / "track_magnetic_float.csv"), before);
  EXPECT_EQ(temporaries(dir.path()), 0u);
}

TEST(AtomicFile, AFullDiskLeavesThePreviousFile) {
  wf::test::TempDir dir;
  wf::test::spit(dir / "out.txt", "old\n");
  // A file-size limit makes write() fail with EFBIG, as a full disk fails with ENOSPC.
  constexpr rlim_t kLimit = 1024;
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* const old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = kLimit;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_file_atomic(dir / "out.txt", std::string(4 * kLimit, 'x'));
  } catch (const IoError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("out.txt"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(wf::test::slurp(dir / "out.txt"), "old\n");
  EXPECT_EQ(temporaries(dir.path()), 0u);
}

TEST(AtomicFile, NoDirectoryIsAnIoErrorNamingTheFile) {
  wf::test::TempDir dir;
  try {
    write_file_atomic(dir / "no/such/dir/out.txt", "x");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("out.txt"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, TwoWritersOfOneFileNeverMix) {
  wf::test::TempDir dir;
  AtomicFile a(dir / "out.txt");
  AtomicFile b(dir / "out.txt");
  a.write("first writer\n");
  b.write("second\n");
  a.write("first again\n");
  b.commit();
  a.commit();
  EXPECT_EQ(wf::test::slurp(dir / "out.txt"), "first writer\nfirst again\n");
  EXPECT_EQ(temporaries(dir.path()), 0u);
}

// A killed writer's temporaries (files and staging directories) are removed by the next writer to the
// same directory; a live writer's temporary (this process, or a running one) and other hidden files stay.
TEST(AtomicFile, StaleTemporariesOfDeadWritersAreRemoved) {
  wf::test::TempDir dir;
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);
  const std::string d = std::to_string(dead);
  const fs::path stale_file = dir / (".track_a.csv.tmp-" + d + "-Ab12Cd");
  const fs::path stale_dir = dir / (".run.tmp-" + d + "-Zz09Yy");
  const fs::path live = dir / (".track_b.csv.tmp-" + std::to_string(::getppid()) + "-Ab12Cd");  // a running process
  const fs::path other = dir / ".hidden.tmp-notapid";
  wf::test::spit(stale_file, "partial");
  fs::create_directories(stale_dir / "inner");
  wf::test::spit(stale_dir / "inner" / "belt.csv", "partial");
  wf::test::spit(live, "being written");
  wf::test::spit(other, "not ours");
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const auto& p : {stale_file, stale_dir, live, other}) fs::last_write_time(p, old);
  write_file_atomic(dir / "out.txt", "new\n");
  EXPECT_FALSE(fs::exists(stale_file));
  EXPECT_FALSE(fs::exists(stale_dir));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_EQ(wf::test::slurp(dir / "out.txt"), "new\n");
  // A dead writer's temporary modified after this process started may be another machine's live writer.
  wf::test::spit(stale_file, "recent");
  EXPECT_EQ(remove_stale_temporaries(dir.path()), 0u);
  EXPECT_TRUE(fs::exists(stale_file));
}

}  // namespace
}  // namespace wf::golden::io
