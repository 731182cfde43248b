/* poly.c - polynomial arithmetic; no knowledge of vehicles. */
#include "config.h"

#include "num/poly.h"

void poly_from_roots(const double complex *roots, int n, double *c)
{
    double complex acc[64];
    if (n > 63)
        n = 63;
    acc[0] = 1.0;
    for (int i = 1; i <= n; i++)
        acc[i] = 0.0;
    /* multiply by (s - r) one root at a time */
    for (int k = 0; k < n; k++)
        for (int i = k + 1; i >= 1; i--)
            acc[i] -= roots[k] * acc[i - 1];
    for (int i = 0; i <= n; i++)
        c[i] = creal(acc[i]);
}
