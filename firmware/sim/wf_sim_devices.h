/* Register-level models of the capsule's and belt's parts (cameras, MPU-9250, TCA9548A, LIS3MDL),
 * answering wf_hal bus transfers from values the caller sets. Host tests and the simavr image share
 * them, so the firmware's real driver code runs unchanged against them. Plain C11. */
#ifndef WF_SIM_DEVICES_H
#define WF_SIM_DEVICES_H

#include <stdint.h>

#include "firmware/hal/wf_hal.h"
#include "firmware/protocol/wf_frames.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Device state on the simulated buses. */
typedef struct {
  /* belt: multiplexer and magnetometers */
  uint8_t mux_addr;                    /**< multiplexer address */
  uint8_t mux_mask;                    /**< channels currently connected */
  uint8_t nmag;                        /**< magnetometers present */
  uint8_t mux_channel[WF_MAX_MAGS];    /**< channel each magnetometer hangs on */
  uint8_t mag_addr[WF_MAX_MAGS];       /**< its address */
  int16_t mag[WF_MAX_MAGS][3];         /**< its current reading, LSB */
  uint8_t mag_ctrl[WF_MAX_MAGS][4];    /**< CTRL_REG1..4 as written */
  uint8_t mag_dead;                    /**< index of a magnetometer that does not answer, or 0xFF */
  uint16_t mux_writes;                 /**< multiplexer writes seen */
  /* capsule: cameras on I2C, IMU on SPI */
  uint8_t ncam;                        /**< cameras present */
  uint8_t cam_addr[WF_MAX_CAMERAS];    /**< their addresses */
  int8_t cam_dx[WF_MAX_CAMERAS];       /**< counts waiting per camera; cleared when read */
  int8_t cam_dy[WF_MAX_CAMERAS];
  uint8_t cam_squal[WF_MAX_CAMERAS];   /**< surface quality reported */
  int16_t imu[9];                      /**< accel xyz, gyro xyz, mag xyz, LSB */
  uint16_t spi_writes;                 /**< IMU register writes seen */
} wf_sim_devices;

/** Default wiring: the belt and capsule layouts of wf_belt_default_settings / wf_capsule_default_settings. */
void wf_sim_devices_init(wf_sim_devices* d);

/** wf_hal.i2c_transfer over the modelled I2C bus; ctx is a wf_sim_devices*. */
wf_hal_status wf_sim_i2c(void* ctx, uint8_t addr, const uint8_t* w, uint8_t nw, uint8_t* r, uint8_t nr);

/** wf_hal.spi_transfer to the modelled MPU-9250; ctx is a wf_sim_devices*. */
wf_hal_status wf_sim_spi(void* ctx, const uint8_t* tx, uint8_t* rx, uint8_t n);

#ifdef __cplusplus
}
#endif

#endif
