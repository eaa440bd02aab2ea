/* Belt image: TCA9548A + 9 LIS3MDL on TWI; USART1 RX from the LoRa bridge, TX to the host at 115200. */
#include "firmware/avr/wf_avr_hal.h"
#include "firmware/belt/wf_belt.h"

/** Belt serial rate, baud (thesis serial_baudrate). */
#define WF_BELT_BAUD 115200UL

static wf_belt g_belt;
static wf_hal g_hal;

int main(void) {
  wf_avr_hal_init(&g_hal, WF_BELT_BAUD);
  const wf_belt_settings s = wf_belt_default_settings();
  (void)wf_belt_init(&g_belt, &g_hal, &s);
  for (;;) {
    wf_belt_poll(&g_belt);
    wf_avr_idle();
  }
}
