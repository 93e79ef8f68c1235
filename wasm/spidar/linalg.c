#include "linalg.h"

#include "fmath.h"

bool spidar_spd_solve(float *a, float *b, int n, float rel_tol)
{
    float scale = 0.0f;
    for (int i = 0; i < n; i++)
        if (a[i * n + i] > scale)
            scale = a[i * n + i];
    if (!(scale > 0.0f))
        return false;
    const float min_pivot = rel_tol * scale;
    /* In place: the lower triangle becomes L with A = L L^T. */
    for (int j = 0; j < n; j++) {
        float d = a[j * n + j];
        for (int k = 0; k < j; k++)
            d -= a[j * n + k] * a[j * n + k];
        if (!(d > min_pivot))
            return false;
        const float ljj = spidar_sqrtf(d);
        a[j * n + j] = ljj;
        for (int i = j + 1; i < n; i++) {
            float s = a[i * n + j];
            for (int k = 0; k < j; k++)
                s -= a[i * n + k] * a[j * n + k];
            a[i * n + j] = s / ljj;
        }
    }
    for (int i = 0; i < n; i++) { /* L y = b */
        float s = b[i];
        for (int k = 0; k < i; k++)
            s -= a[i * n + k] * b[k];
        b[i] = s / a[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) { /* L^T x = y */
        float s = b[i];
        for (int k = i + 1; k < n; k++)
            s -= a[k * n + i] * b[k];
        b[i] = s / a[i * n + i];
    }
    return true;
}
