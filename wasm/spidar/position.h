/* Grip position from its four wire lengths. */
#ifndef SPIDAR_POSITION_H
#define SPIDAR_POSITION_H

#include "protocol.h"

/* Reported per hand in STATE; a failed status means the lengths are not a point the
 * device can be at, which is what bad calibration or a slipped encoder looks like. */
typedef enum {
    SPIDAR_POS_OK = 0,
    SPIDAR_POS_SINGULAR = 1,      /* anchors (nearly) coplanar, or grip on an anchor */
    SPIDAR_POS_NOT_CONVERGED = 2, /* Gauss-Newton did not settle */
    SPIDAR_POS_RESIDUAL = 3,      /* lengths disagree: RMS residual > SPIDAR_POS_MAX_RMS */
    SPIDAR_POS_OUTSIDE = 4,       /* grip centre outside the frame */
    SPIDAR_POS_BAD_INPUT = 5      /* non-finite, negative or absurd lengths */
} spidar_pos_status_t;

/* Four wires for three unknowns leave one redundant length, so only part of a length
 * error shows in the residual: an error e on one wire leaves an RMS of about e/6 to e/4
 * near the frame centre. 2 mm flags a 1-2 cm calibration error; encoder quantisation
 * is ~3e-5 m. */
#define SPIDAR_POS_MAX_RMS 0.002f   /* m */
#define SPIDAR_POS_MAX_ITER 10
#define SPIDAR_POS_STEP_TOL 1e-5f   /* m; Gauss-Newton converges once a step is smaller */
#define SPIDAR_POS_MAX_LENGTH 100.0f /* m; longer means garbage counts */

typedef struct {
    float pos[3];   /* m, device frame; finite even on failure */
    float rms;      /* RMS of |p - a_i| - L_i, m */
    int iterations; /* Gauss-Newton iterations used */
} spidar_pos_result_t;

/* anchor: the hand's wire exit points; lengths: anchor-to-grip-centre, m. The workspace
 * is the anchors' bounding box shrunk by the grip radius. */
spidar_pos_status_t spidar_position_solve(const float anchor[SPIDAR_WIRES_PER_HAND][3],
                                          const float lengths[SPIDAR_WIRES_PER_HAND],
                                          float grip_radius, spidar_pos_result_t *out);

#endif
