/* Minimal test bookkeeping: CHECK records a failure with its location and carries on, so
 * one run reports every broken case; check_done() prints the tally and gives the exit code. */
#ifndef SPIDAR_CHECK_H
#define SPIDAR_CHECK_H

#include <stdbool.h>

#define CHECK(cond, ...) check_record((cond), __FILE__, __LINE__, __VA_ARGS__)

bool check_record(bool ok, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
int check_done(const char *suite);

/* Deterministic PRNG (xorshift64*) so fuzz and random cases replay exactly. */
typedef struct {
    unsigned long long s;
} rng_t;

rng_t rng_seed(unsigned long long seed);
unsigned rng_u32(rng_t *r);
unsigned rng_below(rng_t *r, unsigned n); /* uniform in [0, n) */
double rng_uniform(rng_t *r, double lo, double hi);

#endif
