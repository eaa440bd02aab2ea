// Wire protocol: CRC check value, COBS and packet round trips, resynchronization after garbage, payload
// layouts byte by byte, and counted rejection of malformed input.
#include "firmware/protocol/wf_cobs.h"
#include "firmware/protocol/wf_crc16.h"
#include "firmware/protocol/wf_frames.h"
#include "firmware/protocol/wf_link.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes link_encode(const Bytes& payload) {
  Bytes wire(WF_LINK_MAX_WIRE(payload.size()));
  const std::size_t n = wf_link_encode(payload.data(), payload.size(), wire.data(), wire.size());
  EXPECT_GT(n, 0u);
  wire.resize(n);
  return wire;
}

/// Pushes bytes into a receiver and returns every payload it completed.
std::vector<Bytes> link_decode(wf_link_rx& rx, const Bytes& wire) {
  std::vector<Bytes> out;
  for (std::uint8_t b : wire) {
    const std::uint16_t n = wf_link_rx_push(&rx, b);
    if (n > 0) out.emplace_back(rx.buf, rx.buf + n);
  }
  return out;
}

wf_capsule_frame sample_capsule(std::uint8_t seq) {
  wf_capsule_frame f{};
  f.version = WF_CAPSULE_VERSION;
  f.seq = seq;
  f.flags = WF_CAPSULE_FLAG_MOTION;
  f.timer = 0xBEEF;
  for (int c = 0; c < 4; ++c) {
    f.dx[c] = static_cast<std::int8_t>(-128 + 50 * c);
    f.dy[c] = static_cast<std::int8_t>(127 - 7 * c);
    f.cum_dx[c] = static_cast<std::uint16_t>(0xFFF0 + c);
    f.cum_dy[c] = static_cast<std::uint16_t>(c * 1000);
    f.squal[c] = static_cast<std::uint8_t>(c * 60);
  }
  for (int k = 0; k < 3; ++k) {
    f.accel[k] = static_cast<std::int16_t>(-32768 + k);
    f.gyro[k] = static_cast<std::int16_t>(32767 - k);
    f.mag[k] = static_cast<std::int16_t>(k * 100 - 100);
  }
  f.ncam = 4;
  return f;
}

TEST(Crc16, CcittFalseCheckValue) {
  const char* check = "123456789";
  EXPECT_EQ(wf_crc16(reinterpret_cast<const std::uint8_t*>(check), 9), 0x29B1);
  EXPECT_EQ(wf_crc16(nullptr, 0), WF_CRC16_INIT);
}

TEST(Cobs, RoundTripsRandomAndLongRuns) {
  std::mt19937 rng(7);
  for (std::size_t len : {0u, 1u, 2u, 253u, 254u, 255u, 508u, 600u}) {
    for (int zero_pct : {0, 10, 100}) {
      Bytes src(len);
      for (auto& b : src) b = (static_cast<int>(rng() % 100) < zero_pct) ? 0 : static_cast<std::uint8_t>(1 + rng() % 255);
      Bytes enc(WF_COBS_MAX_ENCODED(len));
      const std::size_t n = wf_cobs_encode(src.data(), len, enc.data(), enc.size());
      ASSERT_GT(n, 0u) << len;
      ASSERT_LE(n, enc.size());
      for (std::size_t i = 0; i < n; ++i) ASSERT_NE(enc[i], 0) << "zero in COBS output";
      Bytes dec(len + 1);
      const std::int32_t m = wf_cobs_decode(enc.data(), n, dec.data(), dec.size());
      ASSERT_EQ(m, static_cast<std::int32_t>(len));
      dec.resize(len);
      EXPECT_EQ(dec, src);
    }
  }
}

TEST(Cobs, EncoderRefusesSmallBuffers) {
  Bytes src(40, 0x11);
  for (std::size_t cap = 0; cap < 41; ++cap) {
    Bytes enc(cap + 1, 0xAA);
    EXPECT_EQ(wf_cobs_encode(src.data(), src.size(), enc.data(), cap), 0u) << cap;
    EXPECT_EQ(enc[cap], 0xAA) << "wrote past capacity " << cap;
  }
}

TEST(Cobs, DecoderRejectsMalformed) {
  std::uint8_t out[8];
  const std::uint8_t run_past_end[] = {5, 1, 2};
  EXPECT_EQ(wf_cobs_decode(run_past_end, 3, out, 8), -1);
  const std::uint8_t zero_inside[] = {3, 0, 2};
  EXPECT_EQ(wf_cobs_decode(zero_inside, 3, out, 8), -1);
  const std::uint8_t too_long[] = {9, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(wf_cobs_decode(too_long, 9, out, 4), -1);
}

TEST(Link, PacketRoundTripAndCounters) {
  std::uint8_t buf[300];
  wf_link_rx rx;
  wf_link_rx_init(&rx, buf, sizeof buf);
  Bytes payload = {0x00, 0x01, 0x00, 0xFF, 0x00};
  const auto got = link_decode(rx, link_encode(payload));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], payload);
  EXPECT_EQ(rx.count.packets_ok, 1u);
  EXPECT_EQ(rx.count.crc_errors + rx.count.cobs_errors + rx.count.overflows, 0u);
}

TEST(Link, ResynchronizesAfterGarbageAndCountsEachError) {
  std::uint8_t buf[64];
  wf_link_rx rx;
  wf_link_rx_init(&rx, buf, sizeof buf);
  const Bytes good = {1, 2, 3, 4};
  Bytes stream;
  const Bytes garbage = {0x13, 0x37, 0x42};  // not followed by a delimiter: flushed by the next packet
  stream.insert(stream.end(), garbage.begin(), garbage.end());
  Bytes wire = link_encode(good);
  stream.insert(stream.end(), wire.begin(), wire.end());
  Bytes corrupt = wire;
  corrupt[3] ^= 0x40;  // a flipped bit inside the body: CRC error
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), 200, 0x55);  // longer than the buffer: overflow
  stream.push_back(0);
  stream.insert(stream.end(), wire.begin(), wire.end());
  const auto got = link_decode(rx, stream);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], good);
  EXPECT_EQ(got[1], good);
  EXPECT_EQ(rx.count.packets_ok, 2u);
  EXPECT_EQ(rx.count.crc_errors, 1u);
  EXPECT_EQ(rx.count.overflows, 1u);
  EXPECT_EQ(rx.count.cobs_errors, 1u);  // the garbage 13 37 42 announced a run of 0x13 past its end
}

TEST(CapsuleFrame, ThesisCoreIs28BytesAndLayoutIsByteExact) {
  wf_capsule_frame f = sample_capsule(9);
  f.version = 0;
  std::uint8_t p[WF_CAPSULE_MAX_PAYLOAD];
  ASSERT_EQ(wf_capsule_pack(&f, p, sizeof p), WF_CAPSULE_HEADER_BYTES + 28u);
  EXPECT_EQ(p[0], 'C');
  EXPECT_EQ(p[2], 9);
  EXPECT_EQ(p[4], 0xBE);  // timer high (thesis column A)
  EXPECT_EQ(p[5], 0xEF);  // timer low (column B)
  EXPECT_EQ(p[6], static_cast<std::uint8_t>(127));   // camera 0 dy (column C)
  EXPECT_EQ(p[7], static_cast<std::uint8_t>(-128));  // camera 0 dx (column D)
  EXPECT_EQ(p[14], 0x80);  // accel x high byte of -32768
  EXPECT_EQ(p[15], 0x00);
  f.version = 1;
  EXPECT_EQ(wf_capsule_pack(&f, p, sizeof p), WF_CAPSULE_MAX_PAYLOAD);
  EXPECT_EQ(p[32], 4);     // ncam
  EXPECT_EQ(p[33], 0xFF);  // cum_dx[0] = 0xFFF0
  EXPECT_EQ(p[34], 0xF0);
}

TEST(CapsuleFrame, RoundTripsBothVersions) {
  for (std::uint8_t version : {0, 1}) {
    for (std::uint8_t ncam = 1; ncam <= 4; ++ncam) {
      wf_capsule_frame f = sample_capsule(200);
      f.version = version;
      f.ncam = ncam;
      std::uint8_t p[WF_CAPSULE_MAX_PAYLOAD];
      const std::size_t n = wf_capsule_pack(&f, p, sizeof p);
      ASSERT_GT(n, 0u);
      wf_capsule_frame g;
      ASSERT_EQ(wf_capsule_unpack(p, n, &g), WF_FRAME_OK);
      EXPECT_EQ(std::memcmp(f.dx, g.dx, 4), 0);
      EXPECT_EQ(std::memcmp(f.dy, g.dy, 4), 0);
      EXPECT_EQ(std::memcmp(f.accel, g.accel, sizeof f.accel), 0);
      EXPECT_EQ(std::memcmp(f.gyro, g.gyro, sizeof f.gyro), 0);
      EXPECT_EQ(std::memcmp(f.mag, g.mag, sizeof f.mag), 0);
      EXPECT_EQ(g.timer, f.timer);
      EXPECT_EQ(g.seq, f.seq);
      EXPECT_EQ(g.ncam, version ? ncam : 0);
      for (std::uint8_t c = 0; c < (version ? ncam : 0); ++c) {
        EXPECT_EQ(g.cum_dx[c], f.cum_dx[c]);
        EXPECT_EQ(g.cum_dy[c], f.cum_dy[c]);
        EXPECT_EQ(g.squal[c], f.squal[c]);
      }
      // Every truncation is rejected, never read past.
      for (std::size_t cut = 0; cut < n; ++cut) {
        EXPECT_NE(wf_capsule_unpack(p, cut, &g), WF_FRAME_OK) << "cut " << cut;
      }
    }
  }
}

TEST(CapsuleFrame, RejectsBadTypeAndCount) {
  wf_capsule_frame f = sample_capsule(1);
  std::uint8_t p[WF_CAPSULE_MAX_PAYLOAD];
  const std::size_t n = wf_capsule_pack(&f, p, sizeof p);
  wf_capsule_frame g;
  p[0] = 'X';
  EXPECT_EQ(wf_capsule_unpack(p, n, &g), WF_FRAME_BAD_TYPE);
  p[0] = 'C';
  p[32] = 5;
  EXPECT_EQ(wf_capsule_unpack(p, n, &g), WF_FRAME_BAD_COUNT);
  f.ncam = 0;
  EXPECT_EQ(wf_capsule_pack(&f, p, sizeof p), 0u);
}

TEST(BeltFrame, RoundTripsWithEmbeddedCapsule) {
  wf_belt_frame f{};
  f.version = WF_BELT_VERSION;
  f.seq = 0xABCD;
  f.time_ms = 0x01020304;
  f.flags = WF_BELT_FLAG_CAPSULE_FRESH | WF_BELT_FLAG_CAPSULE_VALID;
  f.nmag = 9;
  for (int m = 0; m < 9; ++m) {
    for (int k = 0; k < 3; ++k) f.mag[m][k] = static_cast<std::int16_t>(m * 1000 - k * 7 - 4000);
  }
  f.radio = {1, 2, 3, 4};
  const wf_capsule_frame c = sample_capsule(3);
  f.capsule_len = static_cast<std::uint8_t>(wf_capsule_pack(&c, f.capsule_payload, sizeof f.capsule_payload));
  std::uint8_t p[WF_BELT_MAX_PAYLOAD];
  const std::size_t n = wf_belt_pack(&f, p, sizeof p);
  ASSERT_EQ(n, WF_BELT_MAX_PAYLOAD);
  EXPECT_EQ(p[10], static_cast<std::uint8_t>((-4000) >> 8));  // mag_0_x high byte
  wf_belt_frame g;
  ASSERT_EQ(wf_belt_unpack(p, n, &g), WF_FRAME_OK);
  EXPECT_EQ(g.seq, f.seq);
  EXPECT_EQ(g.time_ms, f.time_ms);
  EXPECT_EQ(g.flags, f.flags);
  EXPECT_EQ(std::memcmp(g.mag, f.mag, sizeof f.mag), 0);
  EXPECT_EQ(g.radio.lost, 4);
  ASSERT_EQ(g.capsule_len, f.capsule_len);
  EXPECT_EQ(std::memcmp(g.capsule_payload, f.capsule_payload, f.capsule_len), 0);
  for (std::size_t cut = 0; cut < n; ++cut) EXPECT_NE(wf_belt_unpack(p, cut, &g), WF_FRAME_OK) << cut;
}

TEST(Decoders, RandomBytesNeverCrashAndAreCounted) {
  std::mt19937 rng(1234);
  std::uint8_t buf[WF_COBS_MAX_ENCODED(WF_BELT_MAX_PAYLOAD + 2)];
  wf_link_rx rx;
  wf_link_rx_init(&rx, buf, sizeof buf);
  std::uint32_t completed = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint8_t b = (rng() % 16 == 0) ? 0 : static_cast<std::uint8_t>(rng());
    const std::uint16_t n = wf_link_rx_push(&rx, b);
    if (n > 0) {
      ++completed;
      wf_belt_frame bf;
      wf_capsule_frame cf;
      (void)wf_belt_unpack(buf, n, &bf);
      (void)wf_capsule_unpack(buf, n, &cf);
    }
  }
  EXPECT_EQ(rx.count.bytes, 200000u);
  EXPECT_EQ(completed, rx.count.packets_ok);
  EXPECT_GT(rx.count.cobs_errors + rx.count.crc_errors, 1000u);
}

}  // namespace
