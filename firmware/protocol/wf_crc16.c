/* CRC-16/CCITT-FALSE, bitwise: 16 bytes of code per bit loop beat a 512-byte table on a 32 KB part. */
#include "firmware/protocol/wf_crc16.h"

/** Generator polynomial x^16 + x^12 + x^5 + 1. */
#define WF_CRC16_POLY 0x1021u

uint16_t wf_crc16_update(uint16_t crc, uint8_t byte) {
  crc = (uint16_t)(crc ^ (uint16_t)((uint16_t)byte << 8));
  for (uint8_t bit = 0; bit < 8; ++bit) {
    if (crc & 0x8000u) {
      crc = (uint16_t)((uint16_t)(crc << 1) ^ WF_CRC16_POLY);
    } else {
      crc = (uint16_t)(crc << 1);
    }
  }
  return crc;
}

uint16_t wf_crc16(const uint8_t* data, size_t n) {
  uint16_t crc = WF_CRC16_INIT;
  for (size_t i = 0; i < n; ++i) crc = wf_crc16_update(crc, data[i]);
  return crc;
}
