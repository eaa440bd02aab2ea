/* Belt image for simavr: the belt firmware as on hardware (USART1 at 115200, Timer0), but its I2C bus
 * is the register-level device model of firmware/sim, fed per sample from the table in flash, and its
 * radio input comes from the capsule firmware running on the same core over the same models, through
 * a link that drops every 5th frame and prefixes garbage to every 7th. After the table's last row the
 * core halts, which ends the simulation. */
#include <avr/pgmspace.h>

#include "firmware/avr/wf_avr_hal.h"
#include "firmware/belt/wf_belt.h"
#include "firmware/capsule/wf_capsule.h"
#include "firmware/sim/wf_sim_devices.h"
#include "firmware/sim/wf_sim_table.h"

/** Belt serial rate, baud. */
#define WF_BELT_BAUD 115200UL
/** Radio FIFO between the simulated capsule and the belt, bytes. */
#define WF_SIM_RADIO_FIFO 192u
/** Surface quality the simulated camera reports (wall contact). */
#define WF_SIM_SQUAL 200u
/** Garbage bytes inserted before a frame. */
#define WF_SIM_GARBAGE_BYTES 5u

static wf_sim_devices g_dev;
static wf_belt g_belt;
static wf_capsule g_capsule;
static wf_hal g_belt_hal;
static wf_hal g_capsule_hal;
static uint8_t g_radio[WF_SIM_RADIO_FIFO];
static uint8_t g_radio_len;
static uint8_t g_radio_pos;
static uint8_t g_frames_sent;

static void radio_put(uint8_t b) {
  if (g_radio_len < WF_SIM_RADIO_FIFO) g_radio[g_radio_len++] = b;
}

/** Capsule's radio UART: the lossy link into the belt's FIFO. */
static void capsule_radio_write(void* ctx, const uint8_t* data, size_t n) {
  (void)ctx;
  ++g_frames_sent;
  if (g_frames_sent % WF_SIM_DROP_EVERY == 0u) return;
  if (g_frames_sent % WF_SIM_GARBAGE_EVERY == 0u) {
    for (uint8_t i = 0; i < WF_SIM_GARBAGE_BYTES; ++i) radio_put((uint8_t)(0xA5u + 17u * i));
  }
  for (size_t i = 0; i < n; ++i) radio_put(data[i]);
}

/** Belt's radio UART: drains the FIFO. */
static int16_t belt_radio_read(void* ctx) {
  (void)ctx;
  if (g_radio_pos >= g_radio_len) {
    g_radio_pos = 0;
    g_radio_len = 0;
    return -1;
  }
  return g_radio[g_radio_pos++];
}

/** Loads table row `r` into the device models. */
static void load_row(uint8_t r) {
  for (uint8_t m = 0; m < WF_SIM_MAGS; ++m) {
    for (uint8_t k = 0; k < 3u; ++k) g_dev.mag[m][k] = (int16_t)pgm_read_word(&wf_sim_mag_table[r][m][k]);
  }
  g_dev.cam_dx[0] = (int8_t)pgm_read_byte(&wf_sim_cam_table[r][0]);
  g_dev.cam_dy[0] = (int8_t)pgm_read_byte(&wf_sim_cam_table[r][1]);
  g_dev.cam_squal[0] = WF_SIM_SQUAL;
  for (uint8_t k = 0; k < 9u; ++k) g_dev.imu[k] = (int16_t)pgm_read_word(&wf_sim_imu_table[r][k]);
}

int main(void) {
  wf_hal hw;
  wf_avr_hal_init(&hw, WF_BELT_BAUD);
  wf_sim_devices_init(&g_dev);
  g_dev.ncam = 1;

  g_capsule_hal = hw;
  g_capsule_hal.ctx = &g_dev;
  g_capsule_hal.i2c_transfer = wf_sim_i2c;
  g_capsule_hal.spi_transfer = wf_sim_spi;
  g_capsule_hal.uart_write = capsule_radio_write;
  g_capsule_hal.uart_read = 0;
  wf_capsule_settings cs = wf_capsule_default_settings();
  cs.ncam = 1;
  (void)wf_capsule_init(&g_capsule, &g_capsule_hal, &cs);

  g_belt_hal = hw;
  g_belt_hal.ctx = &g_dev;
  g_belt_hal.i2c_transfer = wf_sim_i2c;
  g_belt_hal.spi_transfer = 0;
  g_belt_hal.uart_read = belt_radio_read;
  g_belt_hal.uart_write = hw.uart_write; /* the real USART1 */
  const wf_belt_settings bs = wf_belt_default_settings();
  (void)wf_belt_init(&g_belt, &g_belt_hal, &bs);

  for (uint8_t r = 0; r < WF_SIM_ROWS; ++r) {
    load_row(r);
    wf_capsule_sample(&g_capsule);
    while (g_belt.seq == r) {
      wf_belt_poll(&g_belt);
      wf_avr_idle();
    }
  }
  /* Let the last sample's bytes leave the shift register before halting. */
  const uint32_t t0 = hw.millis(0);
  while ((uint32_t)(hw.millis(0) - t0) < 5u) wf_avr_idle();
  wf_avr_halt();
  return 0;
}
