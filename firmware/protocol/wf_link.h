/* Packet layer shared by both links: a packet is payload || CRC-16 (big-endian), COBS-encoded and sent
 * as 0x00 <cobs bytes> 0x00. The leading delimiter flushes any garbage the receiver holds, so the first
 * packet after noise is not lost. The receiver is a byte-at-a-time state machine that counts every
 * kind of error; it never reads or writes outside the buffer it was given. Plain C11. */
#ifndef WF_LINK_H
#define WF_LINK_H

#include <stddef.h>
#include <stdint.h>

#include "firmware/protocol/wf_cobs.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Byte that delimits packets on the wire. */
#define WF_LINK_DELIM 0x00u
/** Bytes of CRC closing each packet. */
#define WF_LINK_CRC_BYTES 2u
/** Wire bytes added to a payload of `n` bytes in the worst case (CRC, COBS overhead, 2 delimiters). */
#define WF_LINK_MAX_WIRE(n) (WF_COBS_MAX_ENCODED((n) + WF_LINK_CRC_BYTES) + 2u)

/** Encodes `payload` (n bytes) as one wire packet into `dst` (capacity `cap`).
 *  Returns the number of wire bytes, or 0 when `dst` is too small. */
size_t wf_link_encode(const uint8_t* payload, size_t n, uint8_t* dst, size_t cap);

/** Error and traffic counters of one receiver; all wrap at 2^32. */
typedef struct {
  uint32_t bytes;          /**< bytes pushed */
  uint32_t packets_ok;     /**< packets with a valid COBS body and CRC */
  uint32_t crc_errors;     /**< COBS-valid packets whose CRC did not match */
  uint32_t cobs_errors;    /**< packets that were not valid COBS (or shorter than a CRC) */
  uint32_t overflows;      /**< packets longer than the receive buffer; dropped up to the next 0x00 */
} wf_link_counters;

/** Streaming receiver state; the caller owns the buffer (its size bounds the largest packet). */
typedef struct {
  uint8_t* buf;           /**< receive buffer, `cap` bytes */
  uint16_t cap;           /**< buffer capacity, bytes (encoded packet without delimiters) */
  uint16_t len;           /**< bytes held for the current packet */
  uint8_t overflowed;     /**< current packet exceeded `cap`; discard until the next delimiter */
  wf_link_counters count; /**< what has been seen so far */
} wf_link_rx;

/** Prepares a receiver over `buf` (capacity `cap` bytes, at most 65535). */
void wf_link_rx_init(wf_link_rx* rx, uint8_t* buf, uint16_t cap);

/** Pushes one received byte. Returns the payload length (>0) when a valid packet completed; its
 *  payload then sits at rx->buf[0..len) until the next push. Returns 0 otherwise. */
uint16_t wf_link_rx_push(wf_link_rx* rx, uint8_t byte);

#ifdef __cplusplus
}
#endif

#endif
