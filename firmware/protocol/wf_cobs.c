/* COBS encoder/decoder over caller buffers: no allocation, every index checked against its bound. */
#include "firmware/protocol/wf_cobs.h"

/** Largest code byte: a run of 254 non-zero bytes with no implied zero after it. */
#define WF_COBS_MAX_CODE 0xFFu

size_t wf_cobs_encode(const uint8_t* src, size_t n, uint8_t* dst, size_t cap) {
  /* Invariant: every write goes to an index already checked to be below `cap`. */
  if (cap == 0) return 0;
  size_t code_at = 0; /* where the current run's code byte goes */
  size_t out = 1;
  uint8_t code = 1;
  for (size_t i = 0; i < n; ++i) {
    if (src[i] != 0) {
      if (out >= cap) return 0;
      dst[out++] = src[i];
      ++code;
    }
    if (src[i] == 0 || code == WF_COBS_MAX_CODE) {
      dst[code_at] = code;
      if (out >= cap) return 0;
      code_at = out++;
      code = 1;
    }
  }
  dst[code_at] = code;
  return out;
}

int32_t wf_cobs_decode(const uint8_t* src, size_t n, uint8_t* dst, size_t cap) {
  size_t in = 0;
  size_t out = 0;
  while (in < n) {
    uint8_t code = src[in++];
    if (code == 0) return -1; /* a delimiter inside a packet */
    for (uint8_t k = 1; k < code; ++k) {
      if (in >= n) return -1; /* run announced beyond the packet */
      if (src[in] == 0) return -1;
      if (out >= cap) return -1;
      dst[out++] = src[in++];
    }
    /* A run shorter than 254 bytes implies a zero, except after the packet's last run. */
    if (code != WF_COBS_MAX_CODE && in < n) {
      if (out >= cap) return -1;
      dst[out++] = 0;
    }
  }
  return (int32_t)out;
}
