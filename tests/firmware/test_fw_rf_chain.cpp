// End to end: the simulator's camera counts (scenario line_150mm) go through the
// capsule firmware, the world's Gilbert-Elliott RF link model at 20 % frame loss (thesis Table 4.1 at
// 10 m, lost frames in bursts), the belt firmware and the host decoder; the odometry distance that
// comes out equals the simulated one exactly, for every camera.
#include "fake_board.hpp"
#include "firmware/belt/wf_belt.h"
#include "firmware/capsule/wf_capsule.h"
#include "host/link/stream_codec.hpp"
#include "golden/testbed/rf_link.hpp"
#include "golden/testbed/scenario.hpp"
#include "golden/testbed/simulator.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

using wf::fw::test::FakeBoard;
using wf::fw::test::split_packets;

TEST(RfChain, TwentyPercentBurstLossKeepsOdometryExact) {
  const auto scenario = wf::golden::load_scenario("golden/scenarios/line_150mm.toml");
  const auto run = wf::golden::simulate(scenario);
  ASSERT_FALSE(run.capsule.empty());
  const std::size_t ncam = std::min<std::size_t>(run.capsule.front().cameras.size(), WF_MAX_CAMERAS);
  ASSERT_GE(ncam, 1u);

  FakeBoard capsule_board;
  FakeBoard belt_board;
  capsule_board.dev.ncam = static_cast<std::uint8_t>(ncam);
  capsule_board.free_running = true;
  wf_capsule cap;
  wf_capsule_settings cs = wf_capsule_default_settings();
  cs.ncam = static_cast<std::uint8_t>(ncam);
  ASSERT_EQ(wf_capsule_init(&cap, &capsule_board.hal, &cs), 0);
  capsule_board.free_running = false;
  wf_belt belt;
  const wf_belt_settings bs = wf_belt_default_settings();
  ASSERT_EQ(wf_belt_init(&belt, &belt_board.hal, &bs), 0);

  wf::golden::RfLinkSettings ls;  // thesis Table 4.1: 20 % loss at 10 m
  const double distance_m = 10.0;
  ASSERT_DOUBLE_EQ(wf::golden::link_loss_at(ls, distance_m), 0.2);
  wf::golden::RfLink link(ls);
  wf::golden::Rng rng(42);

  wf::fw::CodecSettings codec;
  codec.cameras = ncam;
  wf::fw::BeltStreamDecoder dec(codec);
  std::vector<wf::fw::DecodedBelt> out;
  std::vector<std::int64_t> truth(ncam, 0);
  std::size_t sent = 0;
  std::size_t lost = 0;
  const std::size_t tail = 3u * cs.heartbeat_periods;  // still time: heartbeats carry the last counters
  for (std::size_t i = 0; i < run.capsule.size() + tail; ++i) {
    for (std::size_t k = 0; k < ncam; ++k) {
      const bool moving = i < run.capsule.size();
      const auto& c = moving ? run.capsule[i].cameras[k] : wf::golden::CameraReport{};
      capsule_board.dev.cam_dx[k] = c.dx;
      capsule_board.dev.cam_dy[k] = c.dy;
      capsule_board.dev.cam_squal[k] = c.squal;
      truth[k] += c.dx;
    }
    for (std::uint16_t ms = 0; ms < cs.period_ms; ++ms) {
      ++capsule_board.now_ms;
      ++belt_board.now_ms;
      wf_capsule_poll(&cap);
      for (const auto& p : split_packets(capsule_board.tx)) {
        ++sent;
        if (!link.deliver(distance_m, rng)) {
          ++lost;
          continue;
        }
        belt_board.rx.insert(belt_board.rx.end(), p.begin(), p.end());
      }
      capsule_board.tx.clear();
      wf_belt_poll(&belt);
      dec.push(belt_board.tx, out);
      belt_board.tx.clear();
    }
  }
  const double loss = static_cast<double>(lost) / static_cast<double>(sent);
  std::printf("radio: %zu capsule frames sent, %zu lost (%.1f %%); camera 0: %lld counts simulated, %lld decoded\n",
              sent, lost, 100.0 * loss, static_cast<long long>(truth[0]), static_cast<long long>(dec.total_dx(0)));
  EXPECT_NEAR(loss, 0.2, 0.06) << lost << " of " << sent;
  for (std::size_t k = 0; k < ncam; ++k) {
    EXPECT_EQ(dec.total_dx(k), truth[k]) << "camera " << k;
    std::int64_t csv = 0;
    for (const auto& d : out) csv += d.sample.cameras[k].dx;
    EXPECT_EQ(csv, truth[k]) << "camera " << k;
  }
  EXPECT_GT(truth[0], 0);
  EXPECT_EQ(dec.stats().errors(), dec.stats().radio.lost);  // the only errors are the lost frames
  EXPECT_NEAR(static_cast<double>(dec.stats().radio.lost), static_cast<double>(lost), 3.0);
}

}  // namespace
