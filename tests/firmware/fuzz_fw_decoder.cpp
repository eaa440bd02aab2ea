// libFuzzer target for every decoder of the wire protocol: the packet receiver (small and large
// buffers), COBS, both payload unpackers, and the host's belt-stream decoder. Properties checked
// beyond "no crash, no out-of-bounds access" (ASan/UBSan): every payload that unpacks re-packs to
// the same bytes, and the receiver's counters account for every completed packet.
// Built and run by scripts/checks/40-firmware.sh with clang -fsanitize=fuzzer,address,undefined.
#include "host/link/stream_codec.hpp"
#include "firmware/protocol/wf_cobs.h"
#include "firmware/protocol/wf_frames.h"
#include "firmware/protocol/wf_link.h"

#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

/// Aborts (a finding) when a property fails.
void require(bool ok) {
  if (!ok) std::abort();
}

/// A capsule payload that unpacks must pack back to its known fields' bytes.
void check_capsule(const std::uint8_t* p, std::size_t n) {
  wf_capsule_frame f;
  if (wf_capsule_unpack(p, n, &f) != WF_FRAME_OK) return;
  if (f.version > 1) f.version = 1;  // newer versions: only the fields this decoder knows round-trip
  std::uint8_t q[WF_CAPSULE_MAX_PAYLOAD];
  const std::size_t m = wf_capsule_pack(&f, q, sizeof q);
  require(m > 0 && m <= n);
  require(std::memcmp(p + 2, q + 2, m - 2) == 0);  // type fixed; version may have been clamped
}

/// Same for a belt payload.
void check_belt(const std::uint8_t* p, std::size_t n) {
  wf_belt_frame f;
  if (wf_belt_unpack(p, n, &f) != WF_FRAME_OK) return;
  std::uint8_t q[WF_BELT_MAX_PAYLOAD];
  const std::size_t m = wf_belt_pack(&f, q, sizeof q);
  require(m > 0 && m <= n && std::memcmp(p, q, m) == 0);
  check_capsule(f.capsule_payload, f.capsule_len);
}

/// Streams the input through a receiver with a `cap`-byte buffer.
void run_receiver(const std::uint8_t* data, std::size_t size, std::uint16_t cap) {
  std::vector<std::uint8_t> buf(cap);
  wf_link_rx rx;
  wf_link_rx_init(&rx, buf.data(), cap);
  std::uint32_t done = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const std::uint16_t n = wf_link_rx_push(&rx, data[i]);
    if (n == 0) continue;
    ++done;
    require(n <= cap);
    check_belt(buf.data(), n);
    check_capsule(buf.data(), n);
  }
  require(done == rx.count.packets_ok && rx.count.bytes == size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  run_receiver(data, size, 16);
  run_receiver(data, size, WF_COBS_MAX_ENCODED(WF_BELT_MAX_PAYLOAD + WF_LINK_CRC_BYTES));
  // The raw input as a payload and as a COBS body.
  check_belt(data, size);
  check_capsule(data, size);
  std::vector<std::uint8_t> out(size);
  const std::int32_t n = wf_cobs_decode(data, size, out.data(), out.size());
  require(n <= static_cast<std::int32_t>(size));
  if (n >= 0) {
    // Whatever decodes re-encodes within the worst-case bound.
    std::vector<std::uint8_t> again(WF_COBS_MAX_ENCODED(static_cast<std::size_t>(n)));
    const std::size_t m = wf_cobs_encode(out.data(), static_cast<std::size_t>(n), again.data(), again.size());
    require(m > 0);
  }
  // The host decoder, fed in two chunks.
  wf::fw::BeltStreamDecoder dec;
  std::vector<wf::fw::DecodedBelt> got;
  dec.push(std::span<const std::uint8_t>(data, size / 2), got);
  dec.push(std::span<const std::uint8_t>(data + size / 2, size - size / 2), got);
  require(dec.stats().samples + dec.stats().bad_payload == dec.stats().link.packets_ok);
  return 0;
}
