/* Capsule firmware: every sample period it reads the side-wall cameras (I2C) and the IMU (SPI), keeps
 * cumulative camera counters, and sends a frame over the radio UART only when a camera saw motion, or
 * when the heartbeat interval has passed without one (the thesis's "send only on motion", plus a sign
 * of life so the belt can tell a still capsule from a lost one). Plain C11 over wf_hal. */
#ifndef WF_CAPSULE_H
#define WF_CAPSULE_H

#include <stdint.h>

#include "firmware/hal/wf_hal.h"
#include "firmware/protocol/wf_frames.h"
#include "firmware/protocol/wf_link.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Capsule configuration. */
typedef struct {
  uint8_t ncam;                         /**< side-wall cameras fitted, 1..4 */
  uint8_t cam_addr[WF_MAX_CAMERAS];     /**< 7-bit I2C address per camera */
  uint16_t period_ms;                   /**< sample period, ms (the cameras report every 20 ms) */
  uint8_t heartbeat_periods;            /**< periods without motion before a heartbeat frame */
  uint8_t motion_threshold;             /**< |dx| + |dy| counts of one camera that mean motion */
  uint8_t frame_version;                /**< 0 = thesis 28-byte frame only, 1 = with counters */
} wf_capsule_settings;

/** The thesis's capsule: 4 cameras, 20 ms, heartbeat every second, any count is motion. */
wf_capsule_settings wf_capsule_default_settings(void);

/** Capsule state; one static instance on the AVR. */
typedef struct {
  const wf_hal* hal;
  wf_capsule_settings s;
  uint32_t next_ms;                        /**< when the next sample is due, ms */
  uint8_t seq;                             /**< sequence number of the next frame */
  uint8_t idle_periods;                    /**< periods since the last frame sent */
  int16_t pend_dx[WF_MAX_CAMERAS];         /**< counts since the last frame sent */
  int16_t pend_dy[WF_MAX_CAMERAS];
  uint16_t cum_dx[WF_MAX_CAMERAS];         /**< counts since power-up, modulo 2^16 */
  uint16_t cum_dy[WF_MAX_CAMERAS];
  uint8_t squal[WF_MAX_CAMERAS];           /**< latest surface quality per camera */
  int16_t imu[9];                          /**< latest accel xyz, gyro xyz, mag xyz, raw LSB */
  uint8_t flags;                           /**< error flags gathered since the last frame */
  uint16_t frames_sent;                    /**< frames sent since power-up */
  uint16_t cam_errors;                     /**< failed camera reads */
  uint16_t imu_errors;                     /**< failed IMU reads */
  uint8_t imu_ok;                          /**< the IMU answered WHO_AM_I at init */
  uint8_t wire[WF_LINK_MAX_WIRE(WF_CAPSULE_MAX_PAYLOAD)]; /**< one encoded frame */
} wf_capsule;

/** Sets up the state and configures the IMU; returns 0 when the IMU identified itself. */
int8_t wf_capsule_init(wf_capsule* c, const wf_hal* hal, const wf_capsule_settings* s);

/** Runs one sample (read, decide, maybe send) if its period has come; call from the main loop. */
void wf_capsule_poll(wf_capsule* c);

/** Runs one sample now: reads cameras and IMU, sends a frame on motion or heartbeat. */
void wf_capsule_sample(wf_capsule* c);

#ifdef __cplusplus
}
#endif

#endif
