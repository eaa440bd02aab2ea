/* Capsule image: cameras on TWI, MPU-9250 on SPI, LoRa serial bridge on USART1. */
#include "firmware/avr/wf_avr_hal.h"
#include "firmware/capsule/wf_capsule.h"

/** Radio UART rate, baud (LoRa module's serial side). */
#define WF_CAPSULE_RADIO_BAUD 115200UL

static wf_capsule g_capsule;
static wf_hal g_hal;

int main(void) {
  wf_avr_hal_init(&g_hal, WF_CAPSULE_RADIO_BAUD);
  const wf_capsule_settings s = wf_capsule_default_settings();
  (void)wf_capsule_init(&g_capsule, &g_hal, &s);
  for (;;) {
    wf_capsule_poll(&g_capsule);
    wf_avr_idle();
  }
}
