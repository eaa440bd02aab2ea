// Replay and capture joined over two pseudo-terminal pairs, with a forwarder in between that drops
// every 5th belt packet, prefixes garbage to every 7th and flips a bit in every 11th: the captured run
// keeps the 20 ms grid, its odometry is exact, and every injected fault is counted. A second test checks
// that a capture ends when the port hangs up.
#include "host/link/capture.hpp"
#include "golden/algorithms/localize/registry.hpp"
#include "golden/algorithms/method1/register.hpp"
#include "golden/common/config/config.hpp"
#include "golden/common/records/units.hpp"
#include "golden/common/io/belt_csv.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

/// One pty pair in raw mode (no echo, no newline translation).
struct Pty {
  int master = -1;
  int slave = -1;
  std::string slave_path;
  Pty() {
    termios t{};
    cfmakeraw(&t);
    char name[128] = {};
    if (openpty(&master, &slave, name, &t, nullptr) != 0) throw std::runtime_error("openpty failed");
    slave_path = name;
  }
  ~Pty() {
    if (master >= 0) close(master);
    if (slave >= 0) close(slave);
  }
};

/// Faults the forwarder injected.
struct Injected {
  int packets = 0;
  int dropped = 0;
  int garbage = 0;
  int flipped = 0;
};

/// Copies packets from `from` to `to` with faults until `done` is set and `from` runs dry.
Injected forward(int from, int to, const std::atomic<bool>& done, int last_packet) {
  Injected inj;
  std::vector<std::uint8_t> body;
  auto emit = [&](std::vector<std::uint8_t> pkt) {
    const int i = inj.packets++;
    if (i % 5 == 2 && i != last_packet) {
      ++inj.dropped;
      return;
    }
    if (i % 11 == 6 && i != last_packet) {
      pkt[pkt.size() / 2] ^= 0x01;  // never turns a byte into 0x00: COBS bytes are non-zero, bit 0 flips
      if (pkt[pkt.size() / 2] == 0) pkt[pkt.size() / 2] = 0x02;
      ++inj.flipped;
    }
    std::vector<std::uint8_t> out;
    if (i % 7 == 3) {
      const std::uint8_t junk[] = {0x31, 0x41, 0x59, 0x26, 0x53};
      out.insert(out.end(), std::begin(junk), std::end(junk));
      ++inj.garbage;
    }
    out.push_back(0);
    out.insert(out.end(), pkt.begin(), pkt.end());
    out.push_back(0);
    std::size_t off = 0;
    while (off < out.size()) {
      const ssize_t n = write(to, out.data() + off, out.size() - off);
      if (n > 0) off += static_cast<std::size_t>(n);
    }
  };
  std::uint8_t buf[1024];
  for (;;) {
    pollfd p{from, POLLIN, 0};
    const int r = poll(&p, 1, 20);
    ssize_t n = r == 0 ? 0 : -1;  // timeout, or hangup (no slave open)
    if (r > 0 && (p.revents & POLLIN)) n = read(from, buf, sizeof buf);
    if (n <= 0) {
      if (done.load()) break;  // replay has drained and closed its end; nothing more will come
      if (n < 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    for (ssize_t k = 0; k < n; ++k) {
      if (buf[k] == 0) {
        if (!body.empty()) emit(body);
        body.clear();
      } else {
        body.push_back(buf[k]);
      }
    }
  }
  return inj;
}

std::vector<wf::golden::BeltSample> make_run(int n, const wf::fw::CodecSettings& cs) {
  std::vector<wf::golden::BeltSample> v;
  for (int i = 0; i < n; ++i) {
    wf::golden::BeltSample s;
    s.t_s = i * cs.sample_period_s;
    for (int m = 0; m < 9; ++m) {
      s.b_T.emplace_back(wf::golden::Vec3(100 * m + i, -7 * i + m, 3000 - 11 * i) * cs.mag_T_per_lsb);
    }
    wf::golden::CameraReport c;
    c.dx = static_cast<std::int8_t>((i * 37) % 200 - 60);
    c.dy = static_cast<std::int8_t>(i % 5 - 2);
    c.squal = 150;
    s.cameras.push_back(c);
    v.push_back(s);
  }
  return v;
}

TEST(CaptureReplay, OverPtyWithGarbageAndDroppedFrames) {
  const fs::path dir = fs::temp_directory_path() / ("wf_fw_capture_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "in");
  wf::fw::CodecSettings cs;
  constexpr int kSamples = 150;
  const auto input = make_run(kSamples, cs);
  wf::golden::io::write_belt_csv(dir / "in" / "belt.csv", input);
  std::int64_t true_dx = 0;
  for (const auto& s : input) true_dx += s.cameras[0].dx;

  Pty a;  // replay -> forwarder
  Pty b;  // forwarder -> capture
  close(a.slave);  // replay opens the slave by path; the forwarder sees EIO once replay closes it
  a.slave = -1;

  wf::fw::CaptureOptions co;
  co.port = b.slave_path;
  co.out_dir = dir / "out";
  wf::golden::register_method1_localizers();
  co.localize = "odometry";
  co.print_every = 25;
  // The capture ends when the line goes quiet. (Closing the pty master instead would hang it up, but
  // Linux discards bytes still in the pty's buffers then, which makes the tail of the run racy.)
  co.idle_timeout_s = 2.0;
  std::ostringstream capture_log;
  wf::fw::CaptureResult result;
  std::thread capture([&] { result = wf::fw::run_capture(co, capture_log); });

  std::atomic<bool> replay_done{false};
  Injected inj;
  std::thread fwd([&] {
    inj = forward(a.master, b.master, replay_done, kSamples - 1);
  });

  wf::fw::ReplayOptions ro;
  ro.run_dir = dir / "in";
  ro.port = a.slave_path;
  ro.speed = 20.0;  // 150 samples in ~0.15 s
  std::ostringstream replay_log;
  EXPECT_EQ(wf::fw::run_replay(ro, replay_log), static_cast<std::uint64_t>(kSamples));
  replay_done.store(true);
  fwd.join();
  capture.join();

  EXPECT_EQ(inj.packets, kSamples);
  EXPECT_EQ(result.reason, "idle") << capture_log.str();
  const auto& st = result.stats;
  EXPECT_EQ(st.samples, static_cast<std::uint64_t>(kSamples - inj.dropped - inj.flipped));
  EXPECT_EQ(st.dropped, static_cast<std::uint64_t>(inj.dropped + inj.flipped));
  EXPECT_GE(st.link.crc_errors + st.link.cobs_errors, static_cast<std::uint64_t>(inj.flipped + inj.garbage));
  EXPECT_EQ(result.rows, static_cast<std::uint64_t>(kSamples));  // lost samples filled: 20 ms grid kept
  EXPECT_EQ(result.total_dx, true_dx);
  EXPECT_NE(capture_log.str().find("odometry"), std::string::npos);

  // The written belt.csv: same rows, the same total counts, real rows carry the sent field exactly.
  const auto got = wf::golden::io::read_belt_csv(dir / "out" / "belt.csv");
  ASSERT_EQ(got.size(), input.size());
  std::int64_t csv_dx = 0;
  for (const auto& s : got) csv_dx += s.cameras.at(0).dx;
  EXPECT_EQ(csv_dx, true_dx);
  EXPECT_TRUE(fs::exists(dir / "out" / "capture.json"));
  int same = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    bool eq = true;
    for (std::size_t m = 0; m < 9; ++m) eq = eq && (got[i].b_T[m] - input[i].b_T[m]).norm() < 1e-10;
    same += eq ? 1 : 0;
  }
  EXPECT_EQ(same, kSamples - inj.dropped - inj.flipped);
  fs::remove_all(dir);
}

TEST(CaptureReplay, EndsOnHangup) {
  const fs::path dir = fs::temp_directory_path() / ("wf_fw_hangup_" + std::to_string(getpid()));
  Pty b;
  wf::fw::CaptureOptions co;
  co.port = b.slave_path;
  co.out_dir = dir;
  co.idle_timeout_s = 30.0;  // a safety net only
  std::ostringstream log;
  wf::fw::CaptureResult result;
  std::thread capture([&] { result = wf::fw::run_capture(co, log); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  close(b.master);
  b.master = -1;
  capture.join();
  EXPECT_EQ(result.reason, "hangup");
  EXPECT_EQ(result.rows, 0u);
  EXPECT_TRUE(fs::exists(dir / "capture.json"));
  fs::remove_all(dir);
}

TEST(LiveLocalizer, UnknownNameListsTheKnownOnes) {
  try {
    wf::golden::register_method1_localizers();
    (void)wf::golden::make_live_localizer("nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("odometry"), std::string::npos);
  }
}

// Live and batch localizers share one table: the live one is found under arith "live" and has no batch
// function, so `wcefuse localize` does not offer it; it sums camera 0's counts at dx_coef.
TEST(LiveLocalizer, SharesTheRegistryWithTheBatchLocalizers) {
  wf::golden::register_method1_localizers();
  const auto* live = wf::golden::find_localizer("odometry", wf::golden::kLiveArith);
  ASSERT_NE(live, nullptr);
  EXPECT_TRUE(live->live);
  EXPECT_FALSE(live->fn);
  const auto names = wf::golden::live_localizer_names();
  EXPECT_EQ(std::count(names.begin(), names.end(), "odometry"), 1);
  EXPECT_EQ(std::count(names.begin(), names.end(), "odometry-imu"), 0);
  auto odo = wf::golden::make_live_localizer("odometry");
  wf::golden::BeltSample s;
  s.cameras.resize(1);
  s.cameras[0].dx = 100;
  odo->update(s);
  odo->update(s);
  namespace u = wf::golden::units;
  const double mm = 200 * wf::golden::FusionConfig{}.dx_coef * u::kMPerCm * u::kMmPerM;
  EXPECT_NE(odo->describe().find(fmt::format("{:.1f} mm (200 counts)", mm)), std::string::npos) << odo->describe();
}

}  // namespace
