/* Device models: only the registers the firmware uses, with the parts' byte orders. */
#include "firmware/sim/wf_sim_devices.h"

#include "firmware/hal/wf_devices.h"

/** I2C status when no device (or more than one) answers. */
#define WF_SIM_NACK ((wf_hal_status)1)
/** Marks "no dead magnetometer". */
#define WF_SIM_NONE 0xFFu

void wf_sim_devices_init(wf_sim_devices* d) {
  d->mux_addr = WF_MUX_ADDR;
  d->mux_mask = 0;
  d->nmag = WF_MAX_MAGS;
  for (uint8_t i = 0; i < WF_MAX_MAGS; ++i) {
    d->mux_channel[i] = (uint8_t)(i % WF_MUX_CHANNELS);
    d->mag_addr[i] = i < WF_MUX_CHANNELS ? WF_LIS3MDL_ADDR_LOW : WF_LIS3MDL_ADDR_HIGH;
    for (uint8_t k = 0; k < 3u; ++k) d->mag[i][k] = 0;
    for (uint8_t k = 0; k < 4u; ++k) d->mag_ctrl[i][k] = 0;
  }
  d->mag_dead = WF_SIM_NONE;
  d->mux_writes = 0;
  d->ncam = WF_MAX_CAMERAS;
  for (uint8_t k = 0; k < WF_MAX_CAMERAS; ++k) {
    d->cam_addr[k] = (uint8_t)(WF_CAM_ADDR_BASE + k);
    d->cam_dx[k] = 0;
    d->cam_dy[k] = 0;
    d->cam_squal[k] = 0;
  }
  for (uint8_t k = 0; k < 9u; ++k) d->imu[k] = 0;
  d->spi_writes = 0;
}

/** The one magnetometer at `addr` on a connected channel, or WF_SIM_NONE (none or a collision). */
static uint8_t find_mag(const wf_sim_devices* d, uint8_t addr) {
  uint8_t found = WF_SIM_NONE;
  for (uint8_t i = 0; i < d->nmag; ++i) {
    if (d->mag_addr[i] != addr || !(d->mux_mask & (1u << d->mux_channel[i]))) continue;
    if (found != WF_SIM_NONE) return WF_SIM_NONE; /* two parts drive the bus */
    found = i;
  }
  return found == d->mag_dead ? WF_SIM_NONE : found;
}

/** LIS3MDL register access. */
static wf_hal_status mag_access(wf_sim_devices* d, uint8_t i, const uint8_t* w, uint8_t nw, uint8_t* r,
                                uint8_t nr) {
  if (nw < 1u) return WF_SIM_NACK;
  const uint8_t reg = (uint8_t)(w[0] & (uint8_t)~WF_LIS3MDL_AUTO_INC);
  if (nw == 2u && reg >= WF_LIS3MDL_REG_CTRL1 && reg < WF_LIS3MDL_REG_CTRL1 + 4u) {
    d->mag_ctrl[i][reg - WF_LIS3MDL_REG_CTRL1] = w[1];
    return 0;
  }
  if (reg == WF_LIS3MDL_REG_WHO_AM_I && nr == 1u) {
    r[0] = WF_LIS3MDL_WHO_AM_I;
    return 0;
  }
  if (reg == WF_LIS3MDL_REG_OUT_X_L && nr == 6u && (w[0] & WF_LIS3MDL_AUTO_INC)) {
    for (uint8_t k = 0; k < 3u; ++k) {
      const uint16_t v = (uint16_t)d->mag[i][k];
      r[2 * k] = (uint8_t)(v & 0xFFu);
      r[2 * k + 1] = (uint8_t)(v >> 8);
    }
    return 0;
  }
  return WF_SIM_NACK;
}

wf_hal_status wf_sim_i2c(void* ctx, uint8_t addr, const uint8_t* w, uint8_t nw, uint8_t* r, uint8_t nr) {
  wf_sim_devices* d = (wf_sim_devices*)ctx;
  if (addr == d->mux_addr) {
    if (nw != 1u || nr != 0u) return WF_SIM_NACK;
    d->mux_mask = w[0];
    ++d->mux_writes;
    return 0;
  }
  for (uint8_t k = 0; k < d->ncam; ++k) {
    if (addr != d->cam_addr[k]) continue;
    if (nw != 1u || w[0] != WF_CAM_REG_DELTA_X || nr != WF_CAM_BURST_BYTES) return WF_SIM_NACK;
    r[0] = (uint8_t)d->cam_dx[k];
    r[1] = (uint8_t)d->cam_dy[k];
    r[2] = d->cam_squal[k];
    d->cam_dx[k] = 0; /* the sensor clears its motion registers on read */
    d->cam_dy[k] = 0;
    return 0;
  }
  const uint8_t i = find_mag(d, addr);
  if (i == WF_SIM_NONE) return WF_SIM_NACK;
  return mag_access(d, i, w, nw, r, nr);
}

wf_hal_status wf_sim_spi(void* ctx, const uint8_t* tx, uint8_t* rx, uint8_t n) {
  wf_sim_devices* d = (wf_sim_devices*)ctx;
  if (n < 1u) return WF_SIM_NACK;
  if (!(tx[0] & WF_MPU_READ)) {
    ++d->spi_writes;
    return 0;
  }
  if (!rx) return WF_SIM_NACK;
  const uint8_t reg = (uint8_t)(tx[0] & (uint8_t)~WF_MPU_READ);
  for (uint8_t i = 0; i < n; ++i) rx[i] = 0;
  if (reg == WF_MPU_REG_WHO_AM_I && n >= 2u) {
    rx[1] = WF_MPU_WHO_AM_I;
    return 0;
  }
  if (reg != WF_MPU_REG_ACCEL_XOUT_H || n < WF_MPU_BURST_BYTES + 1u) return WF_SIM_NACK;
  uint8_t* p = rx + 1;
  for (uint8_t k = 0; k < 3u; ++k) { /* accel, big-endian */
    p[2 * k] = (uint8_t)((uint16_t)d->imu[k] >> 8);
    p[2 * k + 1] = (uint8_t)((uint16_t)d->imu[k] & 0xFFu);
  }
  for (uint8_t k = 0; k < 3u; ++k) { /* gyro after 2 temperature bytes, big-endian */
    p[8 + 2 * k] = (uint8_t)((uint16_t)d->imu[3 + k] >> 8);
    p[9 + 2 * k] = (uint8_t)((uint16_t)d->imu[3 + k] & 0xFFu);
  }
  for (uint8_t k = 0; k < 3u; ++k) { /* AK8963, little-endian, then ST2 */
    p[14 + 2 * k] = (uint8_t)((uint16_t)d->imu[6 + k] & 0xFFu);
    p[15 + 2 * k] = (uint8_t)((uint16_t)d->imu[6 + k] >> 8);
  }
  return 0;
}
