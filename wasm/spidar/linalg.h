/* Dense symmetric positive definite solves for the tiny systems of the position and
 * tension solvers (n <= 4), row-major. */
#ifndef SPIDAR_LINALG_H
#define SPIDAR_LINALG_H

#include <stdbool.h>

#define SPIDAR_LINALG_MAX_N 4

/* Solves A x = b by Cholesky; A (n*n) and b (n) are overwritten, b becomes x. Returns
 * false when a pivot falls below rel_tol times the largest diagonal entry, which is how
 * callers detect singular geometry. */
bool spidar_spd_solve(float *a, float *b, int n, float rel_tol);

#endif
