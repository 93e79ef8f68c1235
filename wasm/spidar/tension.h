/* Wire tension distribution for one grip: the tensions t (4) within [t_min, t_max] whose
 * resultant Phi t best matches the desired force f, where column i of Phi is the unit
 * vector from the grip to anchor i. Solves the box-constrained QP
 *     min |f - Phi t|^2 + eps |t|^2 + c |t - t_prev|^2,   t_min <= t <= t_max
 * (the Springhead formulation) exactly, in a fixed number of operations. */
#ifndef SPIDAR_TENSION_H
#define SPIDAR_TENSION_H

#include <stdbool.h>

#include "protocol.h"

/* eps keeps the solution unique (Phi has a null space: all four wires pulling against
 * each other) and draws the pretension down to t_min; c damps tension jumps between
 * solves. Both are small against Phi^T Phi (eigenvalues ~4/3 at the frame centre): a
 * single solve from rest misses a feasible force by < 1 %, the device's tick-to-tick
 * solves by < 0.1 % (test_tension). The ratio eps / (eps + c) ~ 0.09 is the fraction of
 * excess pretension removed per solve. */
#define SPIDAR_TENSION_EPS 1e-5f
#define SPIDAR_TENSION_SMOOTH 1e-4f

/* Force is "clamped" when |Phi t - f| > max(CLAMP_REL * |f|, CLAMP_ABS). */
#define SPIDAR_TENSION_CLAMP_REL 0.01f
#define SPIDAR_TENSION_CLAMP_ABS 0.01f /* N */

#define SPIDAR_TENSION_MAX_FORCE 1000.0f    /* N per component; beyond is a host bug */
#define SPIDAR_TENSION_MIN_WIRE_LENGTH 1e-3f /* m; closer to an anchor, u_i is undefined */

typedef struct {
    float t[SPIDAR_WIRES_PER_HAND]; /* N, always finite and within bounds */
    float achieved[3];              /* Phi t, N */
    bool clamped;                   /* achieved differs from the desired force */
    bool fault;                     /* invalid input: t = t_min, nothing solved */
} spidar_tension_result_t;

void spidar_tension_solve(const float anchor[SPIDAR_WIRES_PER_HAND][3], const float pos[3],
                          const float force[3], const float t_prev[SPIDAR_WIRES_PER_HAND],
                          float t_min, float t_max, spidar_tension_result_t *out);

#endif
