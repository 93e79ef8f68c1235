/* SPIDAR-H wire protocol, version 1: constants shared by device and host.
 * docs/spidar-protocol.md is the normative description; this header mirrors it. */
#ifndef SPIDAR_PROTOCOL_H
#define SPIDAR_PROTOCOL_H

#define SPIDAR_PROTOCOL_VERSION 1u

#define SPIDAR_HANDS 2
#define SPIDAR_WIRES_PER_HAND 4
#define SPIDAR_WIRES (SPIDAR_HANDS * SPIDAR_WIRES_PER_HAND)

/* Frame sizes. A raw frame is type | seq | payload | crc16. Keeping the raw frame
 * below 254 bytes means COBS always adds exactly one code byte. */
#define SPIDAR_MAX_PAYLOAD 240
#define SPIDAR_FRAME_OVERHEAD 4
#define SPIDAR_MAX_RAW_FRAME (SPIDAR_MAX_PAYLOAD + SPIDAR_FRAME_OVERHEAD)   /* 244 */
#define SPIDAR_MAX_ENCODED_FRAME (SPIDAR_MAX_RAW_FRAME + 1)                 /* 245 */
#define SPIDAR_MAX_WIRE_FRAME (SPIDAR_MAX_ENCODED_FRAME + 1)                /* 246, with 0x00 */

/* Message types: host to device below 0x80, device to host from 0x80. */
enum {
    SPIDAR_MSG_HELLO = 0x01,
    SPIDAR_MSG_CONFIG = 0x02,
    SPIDAR_MSG_ARM = 0x03,
    SPIDAR_MSG_DISARM = 0x04,
    SPIDAR_MSG_FORCE = 0x05,
    SPIDAR_MSG_PING = 0x06,
    SPIDAR_MSG_INFO = 0x81,
    SPIDAR_MSG_STATE = 0x82,
    SPIDAR_MSG_PONG = 0x83,
    SPIDAR_MSG_ACK = 0x84,
    SPIDAR_MSG_NAK = 0x85,
    SPIDAR_MSG_FAULT = 0x86
};

/* Payload lengths in bytes; every message has exactly one length. */
enum {
    SPIDAR_LEN_HELLO = 1,
    SPIDAR_LEN_CONFIG = 12,
    SPIDAR_LEN_ARM = 0,
    SPIDAR_LEN_DISARM = 0,
    SPIDAR_LEN_FORCE = 24,
    SPIDAR_LEN_PING = 4,
    SPIDAR_LEN_INFO = 148,
    SPIDAR_LEN_STATE = 99,
    SPIDAR_LEN_PONG = 8,
    SPIDAR_LEN_ACK = 2,
    SPIDAR_LEN_NAK = 3,
    SPIDAR_LEN_FAULT = 3
};

/* STATE flags (u16). */
enum {
    SPIDAR_FLAG_ARMED = 1u << 0,
    SPIDAR_FLAG_CLAMPED_H0 = 1u << 1,
    SPIDAR_FLAG_CLAMPED_H1 = 1u << 2,
    SPIDAR_FLAG_WATCHDOG_TRIPPED = 1u << 3,
    SPIDAR_FLAG_CONFIG_VALID = 1u << 4,
    SPIDAR_FLAG_FORCE_FAULT = 1u << 5,
    SPIDAR_FLAG_SESSION_OPEN = 1u << 6
};

/* NAK reasons. */
enum {
    SPIDAR_NAK_NO_SESSION = 1,
    SPIDAR_NAK_BAD_LENGTH = 2,
    SPIDAR_NAK_BAD_VALUE = 3,
    SPIDAR_NAK_ARMED = 4,
    SPIDAR_NAK_NO_CONFIG = 5,
    SPIDAR_NAK_UNKNOWN_TYPE = 6,
    SPIDAR_NAK_VERSION = 7
};

/* FAULT codes. */
enum {
    SPIDAR_FAULT_BAD_FORCE = 1, /* detail: seq of the rejected FORCE */
    SPIDAR_FAULT_WATCHDOG = 2,  /* detail: ms since the last valid FORCE (saturated) */
    SPIDAR_FAULT_POSITION = 3   /* detail: hand << 8 | position status */
};

#endif
