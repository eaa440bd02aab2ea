/* Byte-exact packing of the capsule and belt payloads; every read is checked against the length. */
#include "firmware/protocol/wf_frames.h"

/** Stores a big-endian u16. */
static uint8_t* put16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v >> 8);
  p[1] = (uint8_t)(v & 0xFFu);
  return p + 2;
}

/** Loads a big-endian u16. */
static uint16_t get16(const uint8_t* p) { return (uint16_t)(((uint16_t)p[0] << 8) | p[1]); }

/** Two's-complement reinterpretation without implementation-defined conversion. */
static int16_t as_i16(uint16_t v) { return v < 0x8000u ? (int16_t)v : (int16_t)(-(int16_t)(0xFFFFu - v) - 1); }

/** Same for one byte. */
static int8_t as_i8(uint8_t v) { return v < 0x80u ? (int8_t)v : (int8_t)(-(int8_t)(0xFFu - v) - 1); }

/** Bytes of a capsule payload of the given version and camera count. */
static size_t capsule_len(uint8_t version, uint8_t ncam) {
  size_t n = WF_CAPSULE_HEADER_BYTES + WF_THESIS_FRAME_BYTES;
  if (version >= 1u) n += 1u + (size_t)ncam * WF_CAPSULE_EXT_CAMERA_BYTES;
  return n;
}

size_t wf_capsule_pack(const wf_capsule_frame* f, uint8_t* dst, size_t cap) {
  if (f->version >= 1u && (f->ncam < 1u || f->ncam > WF_MAX_CAMERAS)) return 0;
  const size_t n = capsule_len(f->version, f->ncam);
  if (cap < n) return 0;
  uint8_t* p = dst;
  *p++ = WF_CAPSULE_TYPE;
  *p++ = f->version;
  *p++ = f->seq;
  *p++ = f->flags;
  p = put16(p, f->timer);
  for (uint8_t c = 0; c < WF_MAX_CAMERAS; ++c) {
    *p++ = (uint8_t)f->dy[c];
    *p++ = (uint8_t)f->dx[c];
  }
  for (uint8_t k = 0; k < 3u; ++k) p = put16(p, (uint16_t)f->accel[k]);
  for (uint8_t k = 0; k < 3u; ++k) p = put16(p, (uint16_t)f->gyro[k]);
  for (uint8_t k = 0; k < 3u; ++k) p = put16(p, (uint16_t)f->mag[k]);
  if (f->version >= 1u) {
    *p++ = f->ncam;
    for (uint8_t c = 0; c < f->ncam; ++c) {
      p = put16(p, f->cum_dx[c]);
      p = put16(p, f->cum_dy[c]);
      *p++ = f->squal[c];
    }
  }
  return (size_t)(p - dst);
}

wf_frame_status wf_capsule_unpack(const uint8_t* src, size_t n, wf_capsule_frame* f) {
  if (n < WF_CAPSULE_HEADER_BYTES + WF_THESIS_FRAME_BYTES) return WF_FRAME_SHORT;
  if (src[0] != WF_CAPSULE_TYPE) return WF_FRAME_BAD_TYPE;
  const uint8_t* p = src + 1;
  f->version = *p++;
  f->seq = *p++;
  f->flags = *p++;
  f->timer = get16(p);
  p += 2;
  for (uint8_t c = 0; c < WF_MAX_CAMERAS; ++c) {
    f->dy[c] = as_i8(*p++);
    f->dx[c] = as_i8(*p++);
  }
  for (uint8_t k = 0; k < 3u; ++k, p += 2) f->accel[k] = as_i16(get16(p));
  for (uint8_t k = 0; k < 3u; ++k, p += 2) f->gyro[k] = as_i16(get16(p));
  for (uint8_t k = 0; k < 3u; ++k, p += 2) f->mag[k] = as_i16(get16(p));
  f->ncam = 0;
  for (uint8_t c = 0; c < WF_MAX_CAMERAS; ++c) {
    f->cum_dx[c] = 0;
    f->cum_dy[c] = 0;
    f->squal[c] = 0;
  }
  if (f->version == 0u) return WF_FRAME_OK;
  if (n < capsule_len(1u, 0u)) return WF_FRAME_SHORT;
  const uint8_t ncam = *p++;
  if (ncam < 1u || ncam > WF_MAX_CAMERAS) return WF_FRAME_BAD_COUNT;
  if (n < capsule_len(1u, ncam)) return WF_FRAME_SHORT;
  f->ncam = ncam;
  for (uint8_t c = 0; c < ncam; ++c) {
    f->cum_dx[c] = get16(p);
    f->cum_dy[c] = get16(p + 2);
    f->squal[c] = p[4];
    p += WF_CAPSULE_EXT_CAMERA_BYTES;
  }
  return WF_FRAME_OK;
}

/** Bytes of a belt payload with the given counts. */
static size_t belt_len(uint8_t nmag, uint8_t caplen) {
  return WF_BELT_HEADER_BYTES + (size_t)nmag * 6u + WF_BELT_RADIO_BYTES + 1u + caplen;
}

size_t wf_belt_pack(const wf_belt_frame* f, uint8_t* dst, size_t cap) {
  if (f->nmag < 1u || f->nmag > WF_MAX_MAGS || f->capsule_len > WF_CAPSULE_MAX_PAYLOAD) return 0;
  const size_t n = belt_len(f->nmag, f->capsule_len);
  if (cap < n) return 0;
  uint8_t* p = dst;
  *p++ = WF_BELT_TYPE;
  *p++ = f->version;
  p = put16(p, f->seq);
  p = put16(p, (uint16_t)(f->time_ms >> 16));
  p = put16(p, (uint16_t)(f->time_ms & 0xFFFFu));
  *p++ = f->flags;
  *p++ = f->nmag;
  for (uint8_t m = 0; m < f->nmag; ++m) {
    for (uint8_t k = 0; k < 3u; ++k) p = put16(p, (uint16_t)f->mag[m][k]);
  }
  p = put16(p, f->radio.rx_ok);
  p = put16(p, f->radio.crc_err);
  p = put16(p, f->radio.frame_err);
  p = put16(p, f->radio.lost);
  *p++ = f->capsule_len;
  for (uint8_t i = 0; i < f->capsule_len; ++i) *p++ = f->capsule_payload[i];
  return (size_t)(p - dst);
}

wf_frame_status wf_belt_unpack(const uint8_t* src, size_t n, wf_belt_frame* f) {
  if (n < WF_BELT_HEADER_BYTES) return WF_FRAME_SHORT;
  if (src[0] != WF_BELT_TYPE) return WF_FRAME_BAD_TYPE;
  if (src[1] < 1u) return WF_FRAME_BAD_VERSION;
  const uint8_t nmag = src[9];
  if (nmag < 1u || nmag > WF_MAX_MAGS) return WF_FRAME_BAD_COUNT;
  if (n < belt_len(nmag, 0u)) return WF_FRAME_SHORT;
  const uint8_t caplen = src[belt_len(nmag, 0u) - 1u];
  if (caplen > WF_CAPSULE_MAX_PAYLOAD) return WF_FRAME_BAD_COUNT;
  if (n < belt_len(nmag, caplen)) return WF_FRAME_SHORT;
  const uint8_t* p = src + 1;
  f->version = *p++;
  f->seq = get16(p);
  f->time_ms = ((uint32_t)get16(p + 2) << 16) | get16(p + 4);
  p += 6;
  f->flags = *p++;
  f->nmag = *p++;
  for (uint8_t m = 0; m < WF_MAX_MAGS; ++m) {
    for (uint8_t k = 0; k < 3u; ++k) {
      f->mag[m][k] = 0;
      if (m < nmag) {
        f->mag[m][k] = as_i16(get16(p));
        p += 2;
      }
    }
  }
  f->radio.rx_ok = get16(p);
  f->radio.crc_err = get16(p + 2);
  f->radio.frame_err = get16(p + 4);
  f->radio.lost = get16(p + 6);
  p += WF_BELT_RADIO_BYTES;
  f->capsule_len = *p++;
  for (uint8_t i = 0; i < caplen; ++i) f->capsule_payload[i] = p[i];
  return WF_FRAME_OK;
}
