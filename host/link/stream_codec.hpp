#pragma once
// Host side of the belt link: turns the belt's byte stream into golden BeltSample records (and back,
// for replay), counting every error. Camera displacement comes from the capsule's cumulative 16-bit
// counters, so frames lost on either link lose no counts: they reappear in the next sample that arrives.
#include "firmware/hal/wf_devices.h"
#include "firmware/protocol/wf_frames.h"
#include "firmware/protocol/wf_link.h"
#include "golden/common/records/samples.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace wf::fw {

/// How raw codes map to SI and how many cameras belt.csv carries.
struct CodecSettings {
  double mag_T_per_lsb = 1e-4 / WF_LIS3MDL_LSB_PER_GAUSS_16;  ///< LIS3MDL at +-16 gauss, T/LSB
  double sample_period_s = 0.02;  ///< belt sample period, s (sample i is at i * period)
  std::size_t cameras = 1;        ///< cameras written per sample (thesis Method 2: 1)
  /// Capsule counters start at 0 at power-up, so the first frame seen counts from 0 (a capture
  /// started mid-run then begins at the capsule's distance since power-up, modulo 2^16 counts).
  bool counters_from_boot = true;
  /// Longest run of missing belt samples filled with repeats so rows stay on the 20 ms grid.
  std::size_t max_fill = 50;
};

/// Everything that went wrong (or right) on the host link and, as the belt reports it, the radio.
struct LinkStats {
  wf_link_counters link{};             ///< host-link receiver: bytes, packets, CRC/COBS/overflow errors
  std::uint64_t bad_payload = 0;       ///< CRC-valid packets that were not a belt sample
  std::uint64_t samples = 0;           ///< belt samples decoded
  std::uint64_t dropped = 0;           ///< belt samples missing by sequence number
  std::uint64_t counter_jumps = 0;     ///< camera counter steps too large to trust (> 2^15)
  wf_radio_counters radio{};           ///< radio counters of the latest belt sample
  /// Sum of every error counter (host link and radio).
  std::uint64_t errors() const;
};

/// Rebuilds per-sample counts from cumulative 16-bit counters: a step is the wrapped difference, and
/// what exceeds the int8 range of a report is carried into the next report, so the total is exact.
class CounterTracker {
 public:
  /// Feeds the capsule counter value seen at one belt sample; `from_boot` says the capsule's first
  /// frame since power-up was seen, so its counts start from 0 instead of being a baseline.
  void observe(std::uint16_t cumulative, bool from_boot);
  /// Adds counts of a frame without counters (thesis version 0).
  void add(std::int8_t counts);
  /// Takes the next report's counts (clipped to +-127; the rest stays pending).
  std::int8_t take();
  /// Counts observed since the start, exactly.
  std::int64_t total() const { return total_; }
  /// Counts observed but not yet reported.
  std::int32_t pending() const { return pending_; }

 private:
  bool have_ = false;
  std::uint16_t last_ = 0;
  std::int32_t pending_ = 0;
  std::int64_t total_ = 0;
};

/// One decoded belt sample.
struct DecodedBelt {
  wf_belt_frame frame{};                    ///< the payload as sent
  std::optional<wf_capsule_frame> capsule;  ///< the embedded capsule frame, when one is valid
  golden::BeltSample sample;                ///< SI fields and reconstructed camera counts
  bool filled = false;                      ///< stands in for a lost belt sample (repeat, no counts)
};

/// Byte-stream decoder of belt samples.
class BeltStreamDecoder {
 public:
  explicit BeltStreamDecoder(CodecSettings settings = {});
  /// Decodes bytes; every completed belt sample is appended to `out`.
  void push(std::span<const std::uint8_t> bytes, std::vector<DecodedBelt>& out);
  /// Counters so far.
  const LinkStats& stats() const;
  /// Exact counts along the axis (dx) since the start, per camera.
  std::int64_t total_dx(std::size_t camera) const;

 private:
  void on_payload(std::uint16_t n, std::vector<DecodedBelt>& out);
  CodecSettings settings_;
  std::vector<std::uint8_t> buf_;
  wf_link_rx rx_{};
  LinkStats stats_;
  bool have_seq_ = false;
  std::uint16_t last_seq_ = 0;
  std::array<CounterTracker, WF_MAX_CAMERAS> dx_{};
  std::array<CounterTracker, WF_MAX_CAMERAS> dy_{};
  std::array<std::uint8_t, WF_MAX_CAMERAS> squal_{};
  std::optional<DecodedBelt> last_;
};

/// Turns BeltSample records back into the belt's byte stream (what `wcefuse replay` sends): field
/// to raw codes, camera counts into cumulative counters of a synthesized version-1 capsule frame.
class BeltStreamEncoder {
 public:
  explicit BeltStreamEncoder(CodecSettings settings = {});
  /// Wire bytes of one belt sample.
  std::vector<std::uint8_t> encode(const golden::BeltSample& s);

 private:
  CodecSettings settings_;
  std::uint16_t seq_ = 0;
  std::uint8_t capsule_seq_ = 0;
  std::array<std::uint16_t, WF_MAX_CAMERAS> cum_dx_{};
  std::array<std::uint16_t, WF_MAX_CAMERAS> cum_dy_{};
};

}  // namespace wf::fw
