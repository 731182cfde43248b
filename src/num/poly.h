/* poly.h - real polynomials, coefficients highest power first. */
#ifndef SPLANE_NUM_POLY_H
#define SPLANE_NUM_POLY_H

#include <complex.h>

/* Coefficients c[0..n] (c[0] s^n + ... + c[n]) of the monic polynomial whose n roots are
 * given; complex roots must come in conjugate pairs, and the result's imaginary rounding is
 * dropped. */
void poly_from_roots(const double complex *roots, int n, double *c);

#endif
