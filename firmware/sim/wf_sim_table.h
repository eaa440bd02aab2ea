/* The table the simavr belt image replays (firmware/sim/gen_sim_table.py writes the values): LIS3MDL
 * readings per sample and sensor, and the capsule's camera-0 counts and IMU codes per sample. On AVR
 * it lives in flash; the host harness links the same file to know what was fed in. Plain C11. */
#ifndef WF_SIM_TABLE_H
#define WF_SIM_TABLE_H

#include <stdint.h>

#ifdef __AVR__
#include <avr/pgmspace.h>
/** Places a table in flash (read back with pgm_read_*). */
#define WF_SIM_ROM PROGMEM
#else
#define WF_SIM_ROM
#endif

#ifdef __cplusplus
extern "C" {
#endif

/** Rows (belt samples) in the table. */
#define WF_SIM_ROWS 120
/** Magnetometers per row. */
#define WF_SIM_MAGS 9
/** The simulated radio drops every WF_SIM_DROP_EVERY-th capsule frame (20 % loss). */
#define WF_SIM_DROP_EVERY 5
/** ... and puts garbage bytes before every WF_SIM_GARBAGE_EVERY-th one. */
#define WF_SIM_GARBAGE_EVERY 7

/** LIS3MDL codes [row][sensor][x,y,z], LSB. */
extern const int16_t wf_sim_mag_table[WF_SIM_ROWS][WF_SIM_MAGS][3] WF_SIM_ROM;
/** Camera 0 counts [row][dx, dy] read in that sample. */
extern const int8_t wf_sim_cam_table[WF_SIM_ROWS][2] WF_SIM_ROM;
/** IMU codes [row][accel xyz, gyro xyz, mag xyz], LSB. */
extern const int16_t wf_sim_imu_table[WF_SIM_ROWS][9] WF_SIM_ROM;

#ifdef __cplusplus
}
#endif

#endif
