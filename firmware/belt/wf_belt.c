/* Belt sampling loop body: multiplexer sequencing, magnetometer reads, radio merge, stream out. */
#include "firmware/belt/wf_belt.h"

#include "firmware/hal/wf_devices.h"

#include <string.h>

/** Thesis belt period, ms. */
#define WF_BELT_DEFAULT_PERIOD_MS 20u

wf_belt_settings wf_belt_default_settings(void) {
  wf_belt_settings s;
  s.nmag = WF_MAX_MAGS;
  s.mux_addr = WF_MUX_ADDR;
  for (uint8_t i = 0; i < WF_MAX_MAGS; ++i) {
    s.mux_channel[i] = (uint8_t)(i % WF_MUX_CHANNELS);
    s.mag_addr[i] = i < WF_MUX_CHANNELS ? WF_LIS3MDL_ADDR_LOW : WF_LIS3MDL_ADDR_HIGH;
  }
  s.period_ms = WF_BELT_DEFAULT_PERIOD_MS;
  return s;
}

/** Routes the I2C bus to `channel`; skips the write when it is already routed there. */
static wf_hal_status select_channel(wf_belt* b, uint8_t channel) {
  const uint8_t mask = (uint8_t)(1u << channel);
  if (b->mux_selected == mask) return 0;
  const wf_hal_status st = b->hal->i2c_transfer(b->hal->ctx, b->s.mux_addr, &mask, 1u, 0, 0u);
  b->mux_selected = st == 0 ? mask : 0u;
  return st;
}

/** Writes one LIS3MDL register. */
static wf_hal_status mag_write(wf_belt* b, uint8_t addr, uint8_t reg, uint8_t value) {
  const uint8_t w[2] = {reg, value};
  return b->hal->i2c_transfer(b->hal->ctx, addr, w, 2u, 0, 0u);
}

uint8_t wf_belt_init(wf_belt* b, const wf_hal* hal, const wf_belt_settings* s) {
  memset(b, 0, sizeof *b); /* counters, flags and buffers start at zero; mux_selected 0 = unknown */
  b->hal = hal;
  b->s = *s;
  if (b->s.nmag < 1u || b->s.nmag > WF_MAX_MAGS) b->s.nmag = WF_MAX_MAGS;
  wf_link_rx_init(&b->radio_rx, b->radio_buf, (uint16_t)sizeof b->radio_buf);
  uint8_t failed = 0;
  for (uint8_t i = 0; i < b->s.nmag; ++i) {
    const uint8_t a = b->s.mag_addr[i];
    wf_hal_status st = select_channel(b, b->s.mux_channel[i]);
    const uint8_t reg = WF_LIS3MDL_REG_WHO_AM_I;
    uint8_t who = 0;
    st |= b->hal->i2c_transfer(b->hal->ctx, a, &reg, 1u, &who, 1u);
    st |= mag_write(b, a, WF_LIS3MDL_REG_CTRL1, WF_LIS3MDL_CTRL1);
    st |= mag_write(b, a, (uint8_t)(WF_LIS3MDL_REG_CTRL1 + 1u), WF_LIS3MDL_CTRL2);
    st |= mag_write(b, a, (uint8_t)(WF_LIS3MDL_REG_CTRL1 + 2u), WF_LIS3MDL_CTRL3);
    st |= mag_write(b, a, (uint8_t)(WF_LIS3MDL_REG_CTRL1 + 3u), WF_LIS3MDL_CTRL4);
    if (st != 0 || who != WF_LIS3MDL_WHO_AM_I) ++failed;
  }
  wf_period_start(hal, &b->next_ms, b->s.period_ms);
  return failed;
}

void wf_belt_radio_byte(wf_belt* b, uint8_t byte) {
  const uint16_t n = wf_link_rx_push(&b->radio_rx, byte);
  if (n == 0) return;
  wf_capsule_frame f;
  if (n > WF_CAPSULE_MAX_PAYLOAD || wf_capsule_unpack(b->radio_buf, n, &f) != WF_FRAME_OK) {
    ++b->radio_bad_payload;
    return;
  }
  if (b->have_capsule) {
    const uint8_t gap = (uint8_t)(f.seq - b->last_capsule_seq);
    if (gap == 0u) return; /* a repeat (the radio retransmits); nothing new */
    b->radio_lost = (uint16_t)(b->radio_lost + (uint8_t)(gap - 1u));
  }
  b->last_capsule_seq = f.seq;
  b->have_capsule = 1;
  b->capsule_fresh = 1;
  b->capsule_len = (uint8_t)n;
  for (uint16_t i = 0; i < n; ++i) b->capsule[i] = b->radio_buf[i];
}

/** Reads one magnetometer's x, y, z; zero and an error flag on failure. */
static uint8_t read_mag(wf_belt* b, uint8_t i) {
  const uint8_t reg = (uint8_t)(WF_LIS3MDL_AUTO_INC | WF_LIS3MDL_REG_OUT_X_L);
  uint8_t r[6];
  wf_hal_status st = select_channel(b, b->s.mux_channel[i]);
  if (st == 0) st = b->hal->i2c_transfer(b->hal->ctx, b->s.mag_addr[i], &reg, 1u, r, 6u);
  for (uint8_t k = 0; k < 3u; ++k) {
    /* LIS3MDL stores little-endian: low byte first. */
    int16_t v = 0;
    if (st == 0) v = (int16_t)(((uint16_t)r[2 * k + 1] << 8) | r[2 * k]);
    b->mag[i][k] = v;
  }
  if (st != 0) ++b->mag_errors;
  return (uint8_t)(st != 0);
}

void wf_belt_sample(wf_belt* b) {
  uint8_t flags = 0;
  for (uint8_t i = 0; i < b->s.nmag; ++i) {
    if (read_mag(b, i)) flags |= WF_BELT_FLAG_MAG_ERROR;
  }
  wf_belt_frame f;
  f.version = WF_BELT_VERSION;
  f.seq = b->seq;
  f.time_ms = b->hal->millis(b->hal->ctx);
  if (b->capsule_fresh) flags |= WF_BELT_FLAG_CAPSULE_FRESH;
  if (b->have_capsule) flags |= WF_BELT_FLAG_CAPSULE_VALID;
  f.flags = flags;
  f.nmag = b->s.nmag;
  for (uint8_t i = 0; i < b->s.nmag; ++i) {
    for (uint8_t k = 0; k < 3u; ++k) f.mag[i][k] = b->mag[i][k];
  }
  const wf_link_counters* rc = &b->radio_rx.count;
  f.radio.rx_ok = (uint16_t)(rc->packets_ok - b->radio_bad_payload);
  f.radio.crc_err = (uint16_t)rc->crc_errors;
  f.radio.frame_err = (uint16_t)(rc->cobs_errors + rc->overflows + b->radio_bad_payload);
  f.radio.lost = b->radio_lost;
  f.capsule_len = b->capsule_len;
  for (uint8_t i = 0; i < b->capsule_len; ++i) f.capsule_payload[i] = b->capsule[i];
  const size_t n = wf_belt_pack(&f, b->payload, sizeof b->payload);
  const size_t w = wf_link_encode(b->payload, n, b->wire, sizeof b->wire);
  b->hal->uart_write(b->hal->ctx, b->wire, w);
  ++b->seq;
  b->capsule_fresh = 0;
}

void wf_belt_poll(wf_belt* b) {
  if (b->hal->uart_read) {
    for (int16_t c = b->hal->uart_read(b->hal->ctx); c >= 0; c = b->hal->uart_read(b->hal->ctx)) {
      wf_belt_radio_byte(b, (uint8_t)c);
    }
  }
  if (wf_period_due(b->hal, &b->next_ms, b->s.period_ms)) wf_belt_sample(b);
}
