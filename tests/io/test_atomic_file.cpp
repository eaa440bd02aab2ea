// AtomicFile: the target changes only on commit; a failure leaves the previous file and no temporary.
#include "golden/common/io/atomic_file.hpp"

#include "golden/common/io/format_error.hpp"
#include "golden/common/io/track_csv.hpp"
#include "tests/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>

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

}  // namespace
}  // namespace wf::golden::io
