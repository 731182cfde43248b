/* benchutil.h - the helpers of the make bench programs: a monotonic clock in seconds, the
 * median of a set of timings, the vehicle to measure. */
#ifndef SPLANE_BENCHUTIL_H
#define SPLANE_BENCHUTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "io/vehfile.h"

/* Seconds on the monotonic clock. */
static inline double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static inline int bench_cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The median of v[0..n-1] (sorts v). */
static inline double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, bench_cmpd);
    return v[n / 2];
}

/* The vehicle file the program measures (exits with its error when it does not load). */
static inline struct vehicle *bench_vehicle(const char *file)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    if (vehfile_load_ident(file, &v, NULL, NULL, &e)) {
        fprintf(stderr, "%s: %s\n", e.where, e.msg);
        exit(1);
    }
    return v;
}

#endif
