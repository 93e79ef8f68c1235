/* CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor.
 * Check value: "123456789" -> 0x29B1. */
#ifndef SPIDAR_CRC16_H
#define SPIDAR_CRC16_H

#include <stddef.h>
#include <stdint.h>

uint16_t spidar_crc16(const uint8_t *data, size_t len);

#endif
