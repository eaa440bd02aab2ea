/* CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor) closing every packet
 * on both links (capsule radio, belt USB/UART). Plain C11: shared by the AVR firmware and the host. */
#ifndef WF_CRC16_H
#define WF_CRC16_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Initial CRC register value. */
#define WF_CRC16_INIT 0xFFFFu

/** Feeds one byte into a running CRC and returns the new register value. */
uint16_t wf_crc16_update(uint16_t crc, uint8_t byte);

/** CRC of `n` bytes starting from WF_CRC16_INIT; "123456789" gives 0x29B1. */
uint16_t wf_crc16(const uint8_t* data, size_t n);

#ifdef __cplusplus
}
#endif

#endif
