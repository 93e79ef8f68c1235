/* Device geometry: where each wire leaves the frame, how encoder counts map to wire
 * length, and the tension range the hardware allows. Device frame: origin at the frame
 * centre, x to the user's right, y forward (towards the screen), z up, metres. */
#ifndef SPIDAR_GEOMETRY_H
#define SPIDAR_GEOMETRY_H

#include <stdbool.h>
#include <stdint.h>

#include "protocol.h"

typedef struct {
    float anchor[SPIDAR_HANDS][SPIDAR_WIRES_PER_HAND][3]; /* wire exit points, m */
    float home[SPIDAR_HANDS][3];   /* grip centre where the encoders read 0, m */
    float metres_per_count;        /* wire length change per encoder count (pay-out positive) */
    float grip_radius;             /* m */
    float tension_floor;           /* smallest t_min a CONFIG may ask for, N */
    float tension_ceiling;         /* largest t_max a CONFIG may ask for, N */
} spidar_geometry_t;

/* Hand 0 (right) uses the four even-parity corners of a 2 m cube, hand 1 (left) the
 * odd ones, as in SPIDAR-H; each set is a regular tetrahedron around the user. */
void spidar_geometry_default(spidar_geometry_t *g);

bool spidar_geometry_valid(const spidar_geometry_t *g);

/* Anchor-to-grip-centre lengths of one hand's wires from encoder counts. The encoders
 * are zeroed with the grip at home, so the length is |home - anchor| + count * m/count
 * and the grip radius cancels. */
void spidar_lengths_from_counts(const spidar_geometry_t *g, int hand, const int32_t counts[4],
                                float lengths[4]);

/* The inverse, for emulators and tests: the counts a grip centred at p would read. */
void spidar_counts_from_position(const spidar_geometry_t *g, int hand, const float p[3],
                                 int32_t counts[4]);

#endif
