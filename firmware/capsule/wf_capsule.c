/* Capsule sampling loop body: sensors in, motion decision, frame out. */
#include "firmware/capsule/wf_capsule.h"

#include "firmware/hal/wf_devices.h"

#include <string.h>

/** Heartbeat interval: 50 periods of 20 ms = 1 s. */
#define WF_CAPSULE_DEFAULT_HEARTBEAT 50u
/** Thesis side-wall cameras report every 20 ms. */
#define WF_CAPSULE_DEFAULT_PERIOD_MS 20u
/** Pause after each AK8963 configuration write so its I2C transaction completes, ms. */
#define WF_CAPSULE_AK_SETTLE_MS 2u

wf_capsule_settings wf_capsule_default_settings(void) {
  wf_capsule_settings s;
  s.ncam = WF_MAX_CAMERAS;
  for (uint8_t k = 0; k < WF_MAX_CAMERAS; ++k) s.cam_addr[k] = (uint8_t)(WF_CAM_ADDR_BASE + k);
  s.period_ms = WF_CAPSULE_DEFAULT_PERIOD_MS;
  s.heartbeat_periods = WF_CAPSULE_DEFAULT_HEARTBEAT;
  s.motion_threshold = 1u;
  s.frame_version = WF_CAPSULE_VERSION;
  return s;
}

/** Writes one MPU-9250 register over SPI. */
static wf_hal_status mpu_write(wf_capsule* c, uint8_t reg, uint8_t value) {
  const uint8_t tx[2] = {reg, value};
  return c->hal->spi_transfer(c->hal->ctx, tx, 0, 2u);
}

/** Waits `ms` on the HAL clock. */
static void wait_ms(const wf_hal* hal, uint32_t ms) {
  const uint32_t start = hal->millis(hal->ctx);
  while ((uint32_t)(hal->millis(hal->ctx) - start) < ms) {
  }
}

int8_t wf_capsule_init(wf_capsule* c, const wf_hal* hal, const wf_capsule_settings* s) {
  memset(c, 0, sizeof *c); /* counters, flags, camera counts and IMU readings start at zero */
  c->hal = hal;
  c->s = *s;
  if (c->s.ncam < 1u || c->s.ncam > WF_MAX_CAMERAS) c->s.ncam = WF_MAX_CAMERAS;

  /* Wake, I2C master on (AK8963 behind it), SPI only; AK8963 to 16-bit continuous mode; then SLV0
   * reads its 7 data bytes into EXT_SENS_DATA every sample, so one burst returns all 9 axes. */
  wf_hal_status st = mpu_write(c, WF_MPU_REG_PWR_MGMT_1, 0x01u);
  st |= mpu_write(c, WF_MPU_REG_USER_CTRL, 0x30u);
  st |= mpu_write(c, WF_MPU_REG_I2C_MST_CTRL, 0x0Du);
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_ADDR, WF_AK8963_ADDR);
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_REG, WF_AK8963_REG_CNTL1);
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_DO, WF_AK8963_CNTL1_16BIT_100HZ);
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_CTRL, 0x81u);
  wait_ms(hal, WF_CAPSULE_AK_SETTLE_MS);
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_ADDR, (uint8_t)(WF_MPU_READ | WF_AK8963_ADDR));
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_REG, WF_AK8963_REG_HXL);
  st |= mpu_write(c, WF_MPU_REG_I2C_SLV0_CTRL, 0x87u);
  const uint8_t who_tx[2] = {(uint8_t)(WF_MPU_READ | WF_MPU_REG_WHO_AM_I), 0u};
  uint8_t who_rx[2] = {0u, 0u};
  st |= c->hal->spi_transfer(c->hal->ctx, who_tx, who_rx, 2u);
  c->imu_ok = (uint8_t)(st == 0 && who_rx[1] == WF_MPU_WHO_AM_I);
  wf_period_start(hal, &c->next_ms, c->s.period_ms);
  return c->imu_ok ? 0 : -1;
}

/** Reads every camera into the pending and cumulative counters; returns 1 if one saw motion. */
static uint8_t read_cameras(wf_capsule* c) {
  uint8_t motion = 0;
  for (uint8_t k = 0; k < c->s.ncam; ++k) {
    const uint8_t reg = WF_CAM_REG_DELTA_X;
    uint8_t r[WF_CAM_BURST_BYTES];
    if (c->hal->i2c_transfer(c->hal->ctx, c->s.cam_addr[k], &reg, 1u, r, WF_CAM_BURST_BYTES) != 0) {
      ++c->cam_errors;
      c->flags |= WF_CAPSULE_FLAG_CAMERA_ERROR;
      continue;
    }
    const int8_t dx = (int8_t)r[0];
    const int8_t dy = (int8_t)r[1];
    c->pend_dx[k] = (int16_t)(c->pend_dx[k] + dx);
    c->pend_dy[k] = (int16_t)(c->pend_dy[k] + dy);
    c->cum_dx[k] = (uint16_t)(c->cum_dx[k] + (uint16_t)dx);
    c->cum_dy[k] = (uint16_t)(c->cum_dy[k] + (uint16_t)dy);
    c->squal[k] = r[2];
    const uint16_t mag = (uint16_t)((dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy));
    if (mag >= c->s.motion_threshold && (dx != 0 || dy != 0)) motion = 1;
  }
  return motion;
}

/** Reads accel, gyro and magnetometer in one SPI burst. */
static void read_imu(wf_capsule* c) {
  uint8_t tx[WF_MPU_BURST_BYTES + 1u];
  uint8_t rx[WF_MPU_BURST_BYTES + 1u];
  tx[0] = (uint8_t)(WF_MPU_READ | WF_MPU_REG_ACCEL_XOUT_H);
  for (uint8_t i = 1; i < sizeof tx; ++i) tx[i] = 0;
  if (c->hal->spi_transfer(c->hal->ctx, tx, rx, (uint8_t)sizeof tx) != 0) {
    ++c->imu_errors;
    c->flags |= WF_CAPSULE_FLAG_IMU_ERROR;
    return;
  }
  const uint8_t* d = rx + 1;
  for (uint8_t k = 0; k < 3u; ++k) c->imu[k] = (int16_t)(((uint16_t)d[2 * k] << 8) | d[2 * k + 1]);
  for (uint8_t k = 0; k < 3u; ++k) {
    c->imu[3 + k] = (int16_t)(((uint16_t)d[8 + 2 * k] << 8) | d[9 + 2 * k]);
  }
  /* AK8963 stores little-endian. */
  for (uint8_t k = 0; k < 3u; ++k) {
    c->imu[6 + k] = (int16_t)(((uint16_t)d[15 + 2 * k] << 8) | d[14 + 2 * k]);
  }
}

/** Clips pending counts to the frame's int8 field; the remainder stays pending for the next frame. */
static int8_t take_int8(int16_t* pending) {
  int16_t v = *pending;
  if (v > INT8_MAX) v = INT8_MAX;
  if (v < INT8_MIN) v = INT8_MIN;
  *pending = (int16_t)(*pending - v);
  return (int8_t)v;
}

/** Packs the current state into a frame and writes it to the radio. */
static void send_frame(wf_capsule* c, uint8_t reason) {
  wf_capsule_frame f;
  f.version = c->s.frame_version;
  f.seq = c->seq;
  f.flags = (uint8_t)(c->flags | reason);
  f.timer = (uint16_t)c->hal->millis(c->hal->ctx);
  for (uint8_t k = 0; k < WF_MAX_CAMERAS; ++k) {
    f.dx[k] = take_int8(&c->pend_dx[k]);
    f.dy[k] = take_int8(&c->pend_dy[k]);
    f.cum_dx[k] = c->cum_dx[k];
    f.cum_dy[k] = c->cum_dy[k];
    f.squal[k] = c->squal[k];
  }
  for (uint8_t k = 0; k < 3u; ++k) {
    f.accel[k] = c->imu[k];
    f.gyro[k] = c->imu[3 + k];
    f.mag[k] = c->imu[6 + k];
  }
  f.ncam = c->s.ncam;
  uint8_t payload[WF_CAPSULE_MAX_PAYLOAD];
  const size_t n = wf_capsule_pack(&f, payload, sizeof payload);
  const size_t w = wf_link_encode(payload, n, c->wire, sizeof c->wire);
  c->hal->uart_write(c->hal->ctx, c->wire, w);
  ++c->seq;
  ++c->frames_sent;
  c->idle_periods = 0;
  c->flags = 0;
}

void wf_capsule_sample(wf_capsule* c) {
  const uint8_t motion = read_cameras(c);
  read_imu(c);
  if (c->idle_periods < UINT8_MAX) ++c->idle_periods;
  uint8_t pending = 0;
  for (uint8_t k = 0; k < c->s.ncam; ++k) pending |= (uint8_t)(c->pend_dx[k] != 0 || c->pend_dy[k] != 0);
  if (motion || (pending && c->idle_periods >= c->s.heartbeat_periods)) {
    send_frame(c, WF_CAPSULE_FLAG_MOTION);
  } else if (c->idle_periods >= c->s.heartbeat_periods) {
    send_frame(c, WF_CAPSULE_FLAG_HEARTBEAT);
  }
}

void wf_capsule_poll(wf_capsule* c) {
  if (wf_period_due(c->hal, &c->next_ms, c->s.period_ms)) wf_capsule_sample(c);
}
