#include "check.h"

#include <stdarg.h>
#include <stdio.h>

static long g_checks, g_failures;

bool check_record(bool ok, const char *file, int line, const char *fmt, ...)
{
    g_checks++;
    if (ok)
        return true;
    g_failures++;
    if (g_failures <= 50) { /* a systematic bug should not bury the summary */
        va_list ap;
        va_start(ap, fmt);
        fprintf(stderr, "%s:%d: FAIL: ", file, line);
        vfprintf(stderr, fmt, ap);
        fputc('\n', stderr);
        va_end(ap);
    }
    return false;
}

int check_done(const char *suite)
{
    printf("%s: %ld checks, %ld failures\n", suite, g_checks, g_failures);
    return g_failures == 0 ? 0 : 1;
}

rng_t rng_seed(unsigned long long seed)
{
    rng_t r = {seed ? seed : 0x9E3779B97F4A7C15ull};
    return r;
}

unsigned rng_u32(rng_t *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return (unsigned)((r->s * 0x2545F4914F6CDD1Dull) >> 32);
}

unsigned rng_below(rng_t *r, unsigned n) { return (unsigned)(((unsigned long long)rng_u32(r) * n) >> 32); }

double rng_uniform(rng_t *r, double lo, double hi) { return lo + (hi - lo) * (rng_u32(r) / 4294967296.0); }
