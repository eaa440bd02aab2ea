/* wf_hal for the ATmega32U4: polled TWI (I2C) master at 400 kHz, SPI master (mode 3, F_CPU/16) with
 * chip select on PB0, USART1 (8N1, TX polled, RX by interrupt into a ring buffer), Timer0 1 ms tick.
 * Only the AVR cross build compiles this file. */
#ifndef WF_AVR_HAL_H
#define WF_AVR_HAL_H

#include <stdint.h>

#include "firmware/hal/wf_hal.h"

/** Configures the peripherals for `baud` on USART1 and enables interrupts; fills `hal`. */
void wf_avr_hal_init(wf_hal* hal, uint32_t baud);

/** Sleeps until the next interrupt (the 1 ms tick at the latest). */
void wf_avr_idle(void);

/** Stops the core for good (the simulator ends its run on sleep with interrupts off). */
void wf_avr_halt(void);

#endif
