/* Belt firmware: every 20 ms it sequences the 9 LIS3MDL magnetometers through the I2C multiplexer,
 * merges the latest capsule frame heard on the radio UART, and streams one belt sample to the host
 * UART (115200 baud). Between samples it drains the radio receiver, counting every link error.
 * Plain C11 over wf_hal. */
#ifndef WF_BELT_H
#define WF_BELT_H

#include <stdint.h>

#include "firmware/hal/wf_hal.h"
#include "firmware/protocol/wf_frames.h"
#include "firmware/protocol/wf_link.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Belt configuration: where each magnetometer sits on the multiplexer. */
typedef struct {
  uint8_t nmag;                       /**< magnetometers fitted, 1..9 */
  uint8_t mux_addr;                   /**< 7-bit I2C address of the TCA9548A */
  uint8_t mux_channel[WF_MAX_MAGS];   /**< multiplexer channel per magnetometer, 0..7 */
  uint8_t mag_addr[WF_MAX_MAGS];      /**< 7-bit LIS3MDL address per magnetometer */
  uint16_t period_ms;                 /**< sample period, ms (thesis: 20) */
} wf_belt_settings;

/** The thesis belt: 9 sensors; the 8-channel mux carries sensors 0..7 at SA1 low and sensor 8 on
 *  channel 0 at SA1 high; 20 ms. */
wf_belt_settings wf_belt_default_settings(void);

/** Receive buffer for one encoded capsule packet (plus slack for a longer future version). */
#define WF_BELT_RADIO_BUF (WF_COBS_MAX_ENCODED(WF_CAPSULE_MAX_PAYLOAD + WF_LINK_CRC_BYTES) + 8u)

/** Belt state; one static instance on the AVR. */
typedef struct {
  const wf_hal* hal;
  wf_belt_settings s;
  uint32_t next_ms;                        /**< when the next sample is due, ms */
  uint16_t seq;                            /**< sequence number of the next sample */
  uint8_t mux_selected;                    /**< channel mask last written to the mux; 0 = unknown */
  uint16_t mag_errors;                     /**< failed magnetometer reads */
  wf_link_rx radio_rx;                     /**< capsule packet receiver */
  uint8_t radio_buf[WF_BELT_RADIO_BUF];
  uint16_t radio_bad_payload;              /**< radio packets with a good CRC but a bad payload */
  uint16_t radio_lost;                     /**< capsule frames missed by sequence number */
  uint8_t have_capsule;                    /**< a capsule frame has been received */
  uint8_t capsule_fresh;                   /**< ... since the previous belt sample */
  uint8_t last_capsule_seq;
  uint8_t capsule_len;
  uint8_t capsule[WF_CAPSULE_MAX_PAYLOAD]; /**< latest capsule payload, verbatim */
  int16_t mag[WF_MAX_MAGS][3];             /**< this sample's raw readings */
  uint8_t payload[WF_BELT_MAX_PAYLOAD];
  uint8_t wire[WF_LINK_MAX_WIRE(WF_BELT_MAX_PAYLOAD)];
} wf_belt;

/** Sets up the state and configures every magnetometer; returns how many failed to identify. */
uint8_t wf_belt_init(wf_belt* b, const wf_hal* hal, const wf_belt_settings* s);

/** Drains waiting radio bytes, then runs a sample if its period has come; call from the main loop. */
void wf_belt_poll(wf_belt* b);

/** Feeds one radio byte to the capsule receiver. */
void wf_belt_radio_byte(wf_belt* b, uint8_t byte);

/** Runs one sample now: reads the magnetometers, sends the belt sample. */
void wf_belt_sample(wf_belt* b);

#ifdef __cplusplus
}
#endif

#endif
