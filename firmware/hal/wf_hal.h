/* The hardware-abstraction layer both firmwares run on: a table of functions over one context pointer.
 * The AVR build fills it with register-level drivers (firmware/avr), host tests with fakes, the simavr
 * image with a table-driven device model (firmware/sim). Plain C11. */
#ifndef WF_HAL_H
#define WF_HAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Status of a bus transfer: 0 on success, non-zero when the device did not acknowledge. */
typedef int8_t wf_hal_status;

/** Hardware access for one firmware image; unused entries may be NULL. */
typedef struct {
  void* ctx; /**< passed back to every function */
  /** I2C: writes `nw` bytes to 7-bit `addr`, then (if nr > 0) reads `nr` bytes with a repeated start. */
  wf_hal_status (*i2c_transfer)(void* ctx, uint8_t addr, const uint8_t* w, uint8_t nw, uint8_t* r,
                                uint8_t nr);
  /** SPI: full-duplex transfer of n bytes with chip select asserted around it; rx may be NULL. */
  wf_hal_status (*spi_transfer)(void* ctx, const uint8_t* tx, uint8_t* rx, uint8_t n);
  /** Output UART (radio on the capsule, host link on the belt): queues n bytes, blocking if full. */
  void (*uart_write)(void* ctx, const uint8_t* data, size_t n);
  /** Input UART (radio on the belt): next received byte, or -1 when none is waiting. */
  int16_t (*uart_read)(void* ctx);
  /** Free-running millisecond clock (wraps at 2^32). */
  uint32_t (*millis)(void* ctx);
} wf_hal;

/** Starts a sample clock: the first sample is due one period after now. */
static inline void wf_period_start(const wf_hal* hal, uint32_t* next_ms, uint16_t period_ms) {
  *next_ms = hal->millis(hal->ctx) + period_ms;
}

/** 1 when `now_ms` is at or after `t_ms` on the wrapping millisecond clock (within half its range). */
static inline uint8_t wf_clock_reached(uint32_t now_ms, uint32_t t_ms) {
  return ((now_ms - t_ms) & 0x80000000UL) == 0u;
}

/** 1 when a sample is due by the HAL clock, advancing `*next_ms` by one period (after a long stall it
 *  skips the missed periods rather than bursting samples); 0 when not yet. */
static inline uint8_t wf_period_due(const wf_hal* hal, uint32_t* next_ms, uint16_t period_ms) {
  const uint32_t now = hal->millis(hal->ctx);
  if (!wf_clock_reached(now, *next_ms)) return 0u;
  *next_ms += period_ms;
  if (wf_clock_reached(now, *next_ms)) *next_ms = now + period_ms;
  return 1u;
}

#ifdef __cplusplus
}
#endif

#endif
