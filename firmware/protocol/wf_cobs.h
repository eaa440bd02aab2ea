/* Consistent Overhead Byte Stuffing: removes every 0x00 from a packet so 0x00 can delimit packets on
 * a byte stream; a receiver resynchronizes at the next 0x00 after any garbage. Plain C11. */
#ifndef WF_COBS_H
#define WF_COBS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Worst-case encoded size of `n` bytes (one overhead byte per started 254-byte run, plus one). */
#define WF_COBS_MAX_ENCODED(n) ((n) + (n) / 254u + 1u)

/** Encodes `n` bytes of `src` into `dst` (capacity `cap`, no delimiter written).
 *  Returns the encoded length, or 0 when `dst` is too small. */
size_t wf_cobs_encode(const uint8_t* src, size_t n, uint8_t* dst, size_t cap);

/** Decodes `n` COBS bytes (no delimiter) into `dst` (capacity `cap`); `dst` may equal `src`.
 *  Returns the decoded length, or -1 when the input is not valid COBS or does not fit. */
int32_t wf_cobs_decode(const uint8_t* src, size_t n, uint8_t* dst, size_t cap);

#ifdef __cplusplus
}
#endif

#endif
