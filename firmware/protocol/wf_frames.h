/* Payload layouts of the two links (docs/firmware.md has the byte tables). All multi-byte fields are
 * big-endian, like the MPU-9250's registers and the thesis's "timer high, timer low" columns.
 *
 * Capsule payload (radio, capsule -> belt):
 *   0 type 'C' | 1 version | 2 seq (u8) | 3 flags | 4..31 the thesis's 28-byte frame:
 *     timer (u16) | 4 x camera (dy, dx as int8) | accel xyz, gyro xyz, mag xyz (9 x int16)
 *   version >= 1 appends: ncam | ncam x (cum_dx u16, cum_dy u16, squal u8)
 * Belt payload (UART/USB, belt -> host):
 *   0 type 'B' | 1 version | 2 seq (u16) | 4 time_ms (u32) | 8 flags | 9 nmag | 10 nmag x (x, y, z int16)
 *   | radio counters rx_ok, crc_err, frame_err, lost (4 x u16) | caplen (u8) | capsule payload
 * Plain C11, shared by the AVR firmware and the host. */
#ifndef WF_FRAMES_H
#define WF_FRAMES_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Payload type byte of a capsule frame. */
#define WF_CAPSULE_TYPE 0x43u
/** Payload type byte of a belt sample. */
#define WF_BELT_TYPE 0x42u
/** Capsule frame version: 0 = the thesis's 28 bytes only, 1 = plus cumulative camera counters. */
#define WF_CAPSULE_VERSION 1u
/** Belt sample version written by this firmware. */
#define WF_BELT_VERSION 1u
/** Side-wall cameras a capsule frame can carry (4 at 90 degrees, Method 1). */
#define WF_MAX_CAMERAS 4u
/** Magnetometers a belt sample can carry (the thesis's 3 x 3 belt). */
#define WF_MAX_MAGS 9u
/** The thesis's capsule frame: timer 2 + 4 cameras x 2 + IMU 18 bytes. */
#define WF_THESIS_FRAME_BYTES 28u
/** Capsule header before the thesis frame: type, version, seq, flags. */
#define WF_CAPSULE_HEADER_BYTES 4u
/** Bytes per camera in the version-1 extension: cum_dx, cum_dy, squal. */
#define WF_CAPSULE_EXT_CAMERA_BYTES 5u
/** Largest capsule payload this code writes or stores. */
#define WF_CAPSULE_MAX_PAYLOAD \
  (WF_CAPSULE_HEADER_BYTES + WF_THESIS_FRAME_BYTES + 1u + WF_MAX_CAMERAS * WF_CAPSULE_EXT_CAMERA_BYTES)
/** Belt header before the magnetometers: type, version, seq, time, flags, nmag. */
#define WF_BELT_HEADER_BYTES 10u
/** Radio counters in a belt sample: 4 x u16. */
#define WF_BELT_RADIO_BYTES 8u
/** Largest belt payload this code writes or accepts. */
#define WF_BELT_MAX_PAYLOAD \
  (WF_BELT_HEADER_BYTES + WF_MAX_MAGS * 6u + WF_BELT_RADIO_BYTES + 1u + WF_CAPSULE_MAX_PAYLOAD)

/** Capsule flag: a camera reported motion in this frame's interval. */
#define WF_CAPSULE_FLAG_MOTION 0x01u
/** Capsule flag: sent because the heartbeat interval elapsed without motion. */
#define WF_CAPSULE_FLAG_HEARTBEAT 0x02u
/** Capsule flag: a camera read failed; its counts are zero for this interval. */
#define WF_CAPSULE_FLAG_CAMERA_ERROR 0x04u
/** Capsule flag: the IMU read failed; its fields repeat the last good reading. */
#define WF_CAPSULE_FLAG_IMU_ERROR 0x08u

/** Belt flag: the embedded capsule frame arrived since the previous belt sample. */
#define WF_BELT_FLAG_CAPSULE_FRESH 0x01u
/** Belt flag: a capsule frame is embedded (at least one has been received). */
#define WF_BELT_FLAG_CAPSULE_VALID 0x02u
/** Belt flag: at least one magnetometer read failed; its triplet is zero. */
#define WF_BELT_FLAG_MAG_ERROR 0x04u

/** Results of unpacking a payload. */
typedef enum {
  WF_FRAME_OK = 0,
  WF_FRAME_SHORT = 1,      /**< fewer bytes than the header/fields announce */
  WF_FRAME_BAD_TYPE = 2,   /**< type byte is not the expected one */
  WF_FRAME_BAD_COUNT = 3,  /**< camera or magnetometer count out of range */
  WF_FRAME_BAD_VERSION = 4 /**< version this decoder cannot read */
} wf_frame_status;

/** One capsule frame, decoded. Counts are the side-wall camera's raw units (dx_coef cm per count). */
typedef struct {
  uint8_t version;                    /**< 0 = thesis frame only, >= 1 = with the extension */
  uint8_t seq;                        /**< increments once per frame sent; gaps mean lost frames */
  uint8_t flags;                      /**< WF_CAPSULE_FLAG_* */
  uint16_t timer;                     /**< capsule timer, ticks (thesis columns A, B) */
  int8_t dy[WF_MAX_CAMERAS];          /**< counts across the axis since the previous frame sent */
  int8_t dx[WF_MAX_CAMERAS];          /**< counts along the axis since the previous frame sent */
  int16_t accel[3];                   /**< MPU-9250 accelerometer, raw LSB */
  int16_t gyro[3];                    /**< MPU-9250 gyroscope, raw LSB */
  int16_t mag[3];                     /**< AK8963 magnetometer, raw LSB */
  uint8_t ncam;                       /**< cameras in the extension (version >= 1), 1..4 */
  uint16_t cum_dx[WF_MAX_CAMERAS];    /**< counts along the axis since power-up, modulo 2^16 */
  uint16_t cum_dy[WF_MAX_CAMERAS];    /**< counts across the axis since power-up, modulo 2^16 */
  uint8_t squal[WF_MAX_CAMERAS];      /**< surface quality, 0 = no wall contact */
} wf_capsule_frame;

/** Cumulative radio-link counters the belt reports (each modulo 2^16). */
typedef struct {
  uint16_t rx_ok;      /**< capsule frames received intact */
  uint16_t crc_err;    /**< radio packets with a bad CRC */
  uint16_t frame_err;  /**< radio packets with bad COBS, overflow, or an undecodable payload */
  uint16_t lost;       /**< capsule frames missing according to their sequence numbers */
} wf_radio_counters;

/** One belt sample, decoded. The capsule frame is kept as its payload bytes (forwarded verbatim). */
typedef struct {
  uint8_t version;                        /**< belt sample version */
  uint16_t seq;                           /**< increments every sample (20 ms); gaps mean drops */
  uint32_t time_ms;                       /**< belt clock, ms */
  uint8_t flags;                          /**< WF_BELT_FLAG_* */
  uint8_t nmag;                           /**< magnetometers, 1..9 */
  int16_t mag[WF_MAX_MAGS][3];            /**< LIS3MDL raw x, y, z per sensor, LSB */
  wf_radio_counters radio;                /**< radio-link health */
  uint8_t capsule_len;                    /**< bytes in capsule_payload; 0 = no frame yet */
  uint8_t capsule_payload[WF_CAPSULE_MAX_PAYLOAD]; /**< latest capsule payload, verbatim */
} wf_belt_frame;

/** Writes a capsule payload (version from f->version) into dst; returns its length or 0 if cap is
 *  too small or f->ncam is out of range. */
size_t wf_capsule_pack(const wf_capsule_frame* f, uint8_t* dst, size_t cap);

/** Reads a capsule payload of n bytes. Trailing bytes after the known fields are ignored (newer
 *  versions may append); a version-0 frame gets ncam = 0 and zero counters. */
wf_frame_status wf_capsule_unpack(const uint8_t* src, size_t n, wf_capsule_frame* f);

/** Writes a belt payload into dst; returns its length or 0 if cap is too small or counts are bad. */
size_t wf_belt_pack(const wf_belt_frame* f, uint8_t* dst, size_t cap);

/** Reads a belt payload of n bytes; the embedded capsule payload is copied, not parsed. */
wf_frame_status wf_belt_unpack(const uint8_t* src, size_t n, wf_belt_frame* f);

#ifdef __cplusplus
}
#endif

#endif
