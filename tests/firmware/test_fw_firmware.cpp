// Capsule and belt firmware on fake boards: motion-gated sending with heartbeat, multiplexer
// sequencing of 9 magnetometers, capsule-frame merging, and the end-to-end chain capsule -> lossy
// radio -> belt -> lossy host link -> host decoder, whose odometry must be exact at 20 % loss.
#include "fake_board.hpp"
#include "firmware/belt/wf_belt.h"
#include "firmware/capsule/wf_capsule.h"
#include "host/link/stream_codec.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using wf::fw::BeltStreamDecoder;
using wf::fw::DecodedBelt;
using wf::fw::test::FakeBoard;
using wf::fw::test::split_packets;

/// Capsule frames decoded from a radio byte stream.
std::vector<wf_capsule_frame> capsule_frames(const std::vector<std::uint8_t>& bytes) {
  std::uint8_t buf[128];
  wf_link_rx rx;
  wf_link_rx_init(&rx, buf, sizeof buf);
  std::vector<wf_capsule_frame> out;
  for (std::uint8_t b : bytes) {
    const std::uint16_t n = wf_link_rx_push(&rx, b);
    wf_capsule_frame f;
    if (n > 0 && wf_capsule_unpack(buf, n, &f) == WF_FRAME_OK) out.push_back(f);
  }
  EXPECT_EQ(rx.count.crc_errors + rx.count.cobs_errors + rx.count.overflows, 0u);
  return out;
}

/// A capsule with the default settings, initialized on a fake board whose clock runs freely.
class Capsule : public ::testing::Test {
 protected:
  void SetUp() override {
    board.free_running = true;
    ASSERT_EQ(wf_capsule_init(&cap, &board.hal, &s), 0);
  }
  FakeBoard board;
  wf_capsule cap{};
  const wf_capsule_settings s = wf_capsule_default_settings();
};

TEST_F(Capsule, SendsOnMotionAndHeartbeatOnly) {
  board.free_running = false;
  EXPECT_GE(board.dev.spi_writes, 10u);  // IMU configured
  for (int k = 0; k < 9; ++k) board.dev.imu[k] = static_cast<std::int16_t>(1000 * k - 4000);
  // 10 still samples: nothing sent.
  for (int i = 0; i < 10; ++i) wf_capsule_sample(&cap);
  EXPECT_TRUE(board.tx.empty());
  // Motion on camera 2.
  board.dev.cam_dx[2] = -5;
  board.dev.cam_dy[2] = 3;
  board.dev.cam_squal[2] = 99;
  wf_capsule_sample(&cap);
  auto frames = capsule_frames(board.tx);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].flags & WF_CAPSULE_FLAG_MOTION, WF_CAPSULE_FLAG_MOTION);
  EXPECT_EQ(frames[0].dx[2], -5);
  EXPECT_EQ(frames[0].dy[2], 3);
  EXPECT_EQ(frames[0].cum_dx[2], static_cast<std::uint16_t>(-5));
  EXPECT_EQ(frames[0].squal[2], 99);
  EXPECT_EQ(frames[0].ncam, 4);
  EXPECT_EQ(frames[0].accel[0], -4000);
  EXPECT_EQ(frames[0].gyro[0], -1000);
  EXPECT_EQ(frames[0].mag[2], 4000);
  // Still again: the next frame is a heartbeat after heartbeat_periods.
  for (int i = 0; i < s.heartbeat_periods - 1; ++i) wf_capsule_sample(&cap);
  EXPECT_EQ(capsule_frames(board.tx).size(), 1u);
  wf_capsule_sample(&cap);
  frames = capsule_frames(board.tx);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].flags & WF_CAPSULE_FLAG_HEARTBEAT, WF_CAPSULE_FLAG_HEARTBEAT);
  EXPECT_EQ(frames[1].seq, 1);
  EXPECT_EQ(frames[1].dx[2], 0);
  EXPECT_EQ(frames[1].cum_dx[2], static_cast<std::uint16_t>(-5));
}

TEST_F(Capsule, CameraFailureIsFlaggedAndCounted) {
  board.dev.ncam = 3;  // camera 3 stops answering
  board.dev.cam_dx[0] = 1;
  wf_capsule_sample(&cap);
  const auto frames = capsule_frames(board.tx);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].flags & WF_CAPSULE_FLAG_CAMERA_ERROR);
  EXPECT_EQ(cap.cam_errors, 1u);
}

TEST(Belt, SequencesNineMagnetometersThroughTheMux) {
  FakeBoard board;
  wf_belt belt;
  const wf_belt_settings s = wf_belt_default_settings();
  ASSERT_EQ(wf_belt_init(&belt, &board.hal, &s), 0);
  for (int m = 0; m < 9; ++m) {
    EXPECT_EQ(board.dev.mag_ctrl[m][1], WF_LIS3MDL_CTRL2) << m;  // +-16 gauss on every sensor
    for (int k = 0; k < 3; ++k) board.dev.mag[m][k] = static_cast<std::int16_t>(m * 100 + k - 450);
  }
  const auto writes_before = board.dev.mux_writes;
  wf_belt_sample(&belt);
  // Channels 0..7, sensor 8 shares channel 0 with sensor 0 (other address): 8 mux writes at most.
  EXPECT_LE(board.dev.mux_writes - writes_before, 9u);
  BeltStreamDecoder dec;
  std::vector<DecodedBelt> out;
  dec.push(board.tx, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame.nmag, 9);
  for (int m = 0; m < 9; ++m) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(out[0].frame.mag[m][k], m * 100 + k - 450);
  }
  EXPECT_EQ(out[0].frame.flags & WF_BELT_FLAG_CAPSULE_VALID, 0);
}

TEST(Belt, DeadMagnetometerIsFlaggedOthersStillRead) {
  FakeBoard board;
  wf_belt belt;
  const wf_belt_settings s = wf_belt_default_settings();
  board.dev.mag_dead = 4;
  EXPECT_EQ(wf_belt_init(&belt, &board.hal, &s), 1);
  board.dev.mag[5][0] = 77;
  wf_belt_sample(&belt);
  BeltStreamDecoder dec;
  std::vector<DecodedBelt> out;
  dec.push(board.tx, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].frame.flags & WF_BELT_FLAG_MAG_ERROR);
  EXPECT_EQ(out[0].frame.mag[5][0], 77);
  EXPECT_EQ(belt.mag_errors, 1u);
}

/// Runs capsule and belt together for `samples` periods of motion plus a still tail, dropping each
/// radio packet and each host packet with the given probabilities; returns decoder and true counts.
struct ChainResult {
  std::int64_t true_dx = 0;
  std::int64_t decoded_dx = 0;
  std::int64_t csv_dx = 0;
  wf::fw::LinkStats stats;
  std::uint16_t belt_lost = 0;
  std::size_t radio_dropped = 0;
  std::size_t host_dropped = 0;
};

ChainResult run_chain(int samples, double radio_loss, double host_loss, bool garbage, unsigned seed) {
  FakeBoard capsule_board;
  FakeBoard belt_board;
  capsule_board.free_running = true;
  wf_capsule cap;
  const wf_capsule_settings cs = wf_capsule_default_settings();
  EXPECT_EQ(wf_capsule_init(&cap, &capsule_board.hal, &cs), 0);
  capsule_board.free_running = false;
  belt_board.now_ms = capsule_board.now_ms + 7;  // unrelated clocks
  wf_belt belt;
  const wf_belt_settings bs = wf_belt_default_settings();
  EXPECT_EQ(wf_belt_init(&belt, &belt_board.hal, &bs), 0);

  std::mt19937 rng(seed);
  std::bernoulli_distribution drop_radio(radio_loss);
  std::bernoulli_distribution drop_host(host_loss);
  std::uniform_int_distribution<int> counts(-40, 90);
  BeltStreamDecoder dec;
  std::vector<DecodedBelt> out;
  ChainResult r;
  const int tail = 3 * cs.heartbeat_periods;  // still time so heartbeats carry the final counters
  for (int i = 0; i < (samples + tail) * cs.period_ms; ++i) {
    if (i % cs.period_ms == 0) {
      const bool moving = i / cs.period_ms < samples && (i / cs.period_ms) % 37 < 30;
      const auto dx = static_cast<std::int8_t>(moving ? counts(rng) : 0);
      capsule_board.dev.cam_dx[0] = dx;
      capsule_board.dev.cam_squal[0] = 120;
      r.true_dx += dx;
    }
    ++capsule_board.now_ms;
    ++belt_board.now_ms;
    wf_capsule_poll(&cap);
    for (auto& p : split_packets(capsule_board.tx)) {
      if (drop_radio(rng)) {
        ++r.radio_dropped;
        continue;
      }
      if (garbage && rng() % 10 == 0) {
        for (int g = 0; g < 5; ++g) belt_board.rx.push_back(static_cast<std::uint8_t>(rng()));
      }
      if (garbage && rng() % 20 == 0) p[p.size() / 2] ^= 0x10;  // bit error: CRC must catch it
      belt_board.rx.insert(belt_board.rx.end(), p.begin(), p.end());
    }
    capsule_board.tx.clear();
    wf_belt_poll(&belt);
    for (auto& p : split_packets(belt_board.tx)) {
      if (drop_host(rng)) {
        ++r.host_dropped;
        continue;
      }
      dec.push(p, out);
    }
    belt_board.tx.clear();
  }
  r.decoded_dx = dec.total_dx(0);
  for (const auto& d : out) r.csv_dx += d.sample.cameras.at(0).dx;
  r.stats = dec.stats();
  r.belt_lost = belt.radio_lost;
  return r;
}

TEST(Chain, LosslessOdometryIsExact) {
  const ChainResult r = run_chain(500, 0.0, 0.0, false, 1);
  EXPECT_EQ(r.decoded_dx, r.true_dx);
  EXPECT_EQ(r.csv_dx, r.true_dx);
  EXPECT_EQ(r.stats.errors(), 0u);
}

TEST(Chain, TwentyPercentRadioLossOdometryIsExactAndLossIsCounted) {
  const ChainResult r = run_chain(1000, 0.2, 0.0, false, 2);
  EXPECT_GT(r.radio_dropped, 100u);
  EXPECT_EQ(r.decoded_dx, r.true_dx);
  EXPECT_EQ(r.csv_dx, r.true_dx);
  EXPECT_EQ(r.stats.radio.lost, r.belt_lost);
  // The tail's last frames may be lost undetectably (no later frame); all others are counted.
  EXPECT_NEAR(static_cast<double>(r.stats.radio.lost), static_cast<double>(r.radio_dropped), 3.0);
}

TEST(Chain, LossOnBothLinksWithGarbageStaysExactAndEveryErrorIsCounted) {
  const ChainResult r = run_chain(1000, 0.2, 0.2, true, 3);
  EXPECT_EQ(r.decoded_dx, r.true_dx);
  EXPECT_EQ(r.csv_dx, r.true_dx);
  EXPECT_GT(r.stats.radio.crc_err + r.stats.radio.frame_err, 0u);
  EXPECT_GT(r.stats.dropped, 100u);
  EXPECT_NEAR(static_cast<double>(r.stats.dropped), static_cast<double>(r.host_dropped), 3.0);
}

}  // namespace
