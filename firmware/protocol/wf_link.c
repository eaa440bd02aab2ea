/* Packet layer: CRC then COBS on the way out, COBS then CRC on the way in. */
#include "firmware/protocol/wf_link.h"

#include "firmware/protocol/wf_cobs.h"
#include "firmware/protocol/wf_crc16.h"

size_t wf_link_encode(const uint8_t* payload, size_t n, uint8_t* dst, size_t cap) {
  if (cap < 2u + WF_LINK_CRC_BYTES + 1u) return 0;
  /* COBS runs over payload || crc read through one index, so no temporary copy is needed (the
   * ATmega32U4 has 2.5 KB of RAM). Every write goes to an index checked to be below `cap`. */
  uint16_t crc = wf_crc16(payload, n);
  dst[0] = WF_LINK_DELIM;
  size_t code_at = 1;
  size_t out = 2;
  uint8_t code = 1;
  const size_t total = n + WF_LINK_CRC_BYTES;
  for (size_t i = 0; i < total; ++i) {
    uint8_t b;
    if (i < n) {
      b = payload[i];
    } else if (i == n) {
      b = (uint8_t)(crc >> 8);
    } else {
      b = (uint8_t)(crc & 0xFFu);
    }
    if (b != 0) {
      if (out >= cap) return 0;
      dst[out++] = b;
      ++code;
    }
    if (b == 0 || code == 0xFFu) {
      dst[code_at] = code;
      if (out >= cap) return 0;
      code_at = out++;
      code = 1;
    }
  }
  dst[code_at] = code;
  if (out >= cap) return 0;
  dst[out++] = WF_LINK_DELIM;
  return out;
}

void wf_link_rx_init(wf_link_rx* rx, uint8_t* buf, uint16_t cap) {
  rx->buf = buf;
  rx->cap = cap;
  rx->len = 0;
  rx->overflowed = 0;
  rx->count.bytes = 0;
  rx->count.packets_ok = 0;
  rx->count.crc_errors = 0;
  rx->count.cobs_errors = 0;
  rx->count.overflows = 0;
}

/** Checks one complete encoded packet held in rx->buf; returns its payload length or 0. */
static uint16_t wf_link_rx_finish(wf_link_rx* rx) {
  const int32_t n = wf_cobs_decode(rx->buf, rx->len, rx->buf, rx->cap);
  if (n < (int32_t)(WF_LINK_CRC_BYTES + 1u)) {
    ++rx->count.cobs_errors;
    return 0;
  }
  const uint16_t payload = (uint16_t)(n - (int32_t)WF_LINK_CRC_BYTES);
  const uint16_t want = (uint16_t)(((uint16_t)rx->buf[payload] << 8) | rx->buf[payload + 1u]);
  if (wf_crc16(rx->buf, payload) != want) {
    ++rx->count.crc_errors;
    return 0;
  }
  ++rx->count.packets_ok;
  return payload;
}

uint16_t wf_link_rx_push(wf_link_rx* rx, uint8_t byte) {
  ++rx->count.bytes;
  if (byte != WF_LINK_DELIM) {
    if (rx->overflowed) return 0;
    if (rx->len >= rx->cap) {
      rx->overflowed = 1;
      ++rx->count.overflows;
      return 0;
    }
    rx->buf[rx->len++] = byte;
    return 0;
  }
  /* Delimiter: an empty packet is just resynchronization, not an error. */
  uint16_t result = 0;
  if (!rx->overflowed && rx->len > 0) result = wf_link_rx_finish(rx);
  rx->len = 0;
  rx->overflowed = 0;
  return result;
}
