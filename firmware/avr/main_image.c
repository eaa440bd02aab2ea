/* Entry point of the two hardware images: the HAL at the image's UART rate, the firmware's init with its
 * default settings, then its poll loop, sleeping between polls. The build picks the firmware with
 * WF_IMAGE_BELT or WF_IMAGE_CAPSULE (firmware/avr/CMakeLists.txt); WF_APP(_x) names its wf_<app>_x. */
#include "firmware/avr/wf_avr_hal.h"

#if defined(WF_IMAGE_BELT)
/* Belt: TCA9548A + 9 LIS3MDL on TWI; USART1 RX from the LoRa bridge, TX to the host at 115200. */
#include "firmware/belt/wf_belt.h"
#define WF_APP(name) wf_belt##name
/** Belt serial rate, baud (thesis serial_baudrate). */
#define WF_IMAGE_BAUD 115200UL
#elif defined(WF_IMAGE_CAPSULE)
/* Capsule: cameras on TWI, MPU-9250 on SPI, LoRa serial bridge on USART1. */
#include "firmware/capsule/wf_capsule.h"
#define WF_APP(name) wf_capsule##name
/** Radio UART rate, baud (LoRa module's serial side). */
#define WF_IMAGE_BAUD 115200UL
#else
#error "define WF_IMAGE_BELT or WF_IMAGE_CAPSULE"
#endif

static WF_APP() g_app;
static wf_hal g_hal;

int main(void) {
  wf_avr_hal_init(&g_hal, WF_IMAGE_BAUD);
  const WF_APP(_settings) s = WF_APP(_default_settings)();
  (void)WF_APP(_init)(&g_app, &g_hal, &s);
  for (;;) {
    WF_APP(_poll)(&g_app);
    wf_avr_idle();
  }
}
