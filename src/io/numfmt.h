/* numfmt.h - a double as the shortest decimal text that reads back (strtod, correctly
 * rounded) as the same double, written without printf: for the sinks that write millions
 * of numbers (a sweep's CSV). Pure: no I/O, no allocation, no locale. */
#ifndef SPLANE_IO_NUMFMT_H
#define SPLANE_IO_NUMFMT_H

#include <stdint.h>

#define NUMFMT_MAX 32 /* bytes numfmt_shortest writes at most, with the NUL */

/* The shortest decimal digits of finite x != 0: |x| reads back from *digits x 10^*exp10
 * (no trailing zeros in *digits, at most 17 digits), and of the decimals of that many
 * digits that read back as x it is the nearest to x (ties to an even last digit). Returns
 * the number of digits. */
int numfmt_digits(double x, uint64_t *digits, int *exp10);

/* x into buf (NUMFMT_MAX bytes), NUL-terminated: the shortest round-trip digits, in fixed
 * notation when 1e-5 <= |x| < 1e16 ("0.125", "-3", "12345.678"), otherwise as d.ddde-XX
 * ("1.5e-07", "2e+16"; at least two exponent digits, as printf's %g); "0" and "-0"; "inf",
 * "-inf", "nan" for the values that are not finite (a sink that writes them differently
 * tests isfinite first). Returns the length. */
int numfmt_shortest(char *buf, double x);

#endif
