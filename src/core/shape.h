/* shape.h - mode shapes: each mode's right eigenvector normalized to one state, magnitude
 * and phase per state, participation factors from the right and left eigenvectors, and the
 * classic ratios (|phi/beta| of the Dutch roll, ...). Pure computation in SI (angles in
 * rad, rates in rad/s); the caller converts for display by state_kind. */
#ifndef SPLANE_CORE_SHAPE_H
#define SPLANE_CORE_SHAPE_H

#include <complex.h>

#include "core/model.h"
#include "core/modes.h"

/* What a state is, for the caller's unit conversion. */
enum shape_kind {
    SHAPE_OTHER, /* a velocity, a position or a nondimensional state: shown as is */
    SHAPE_ANGLE, /* an angle, rad (beta, alpha, phi, theta, psi) */
    SHAPE_RATE   /* an angular rate, rad/s (p, q, r) */
};

#define SHAPE_MAX_RATIOS 4

/* A ratio of two components of a mode's eigenvector: num/den. */
struct shape_ratio {
    char name[2 * MODEL_LABEL_MAX + 2]; /* "phi/beta" */
    int num, den;                       /* state indices */
    double mag;                         /* |v_num / v_den|, SI units of num per den */
    double phase;                       /* arg(v_num / v_den), rad in (-pi, pi]: num leads
                                         * den by this angle */
};

struct mode_shape {
    char mode[MODE_NAME_MAX];           /* mode name */
    double complex lambda;              /* its root (im >= 0) */
    int n;                              /* number of states */
    int ref;                            /* the state normalized to 1 */
    double complex v[MODEL_MAX_N];      /* right eigenvector / its ref component */
    double mag[MODEL_MAX_N];            /* |v[k]|, SI units of state k per unit of ref */
    double phase[MODEL_MAX_N];          /* arg v[k], rad in (-pi, pi] (ref: 0) */
    double part[MODEL_MAX_N];           /* participation |l_k r_k|, normalized: sums to 1 */
    enum shape_kind kind[MODEL_MAX_N];  /* what each state is */
    int nratio;                         /* classic ratios that apply */
    struct shape_ratio ratio[SHAPE_MAX_RATIOS];
};

/* The kind of the state called name (beta, phi, ... angles; p, q, r rates). */
enum shape_kind shape_state_kind(const char *name);

/* Participations closer than this, relative, are a tie for the default reference state. */
#define SHAPE_TIE 1e-9
#define SHAPE_NOT_MOVING (-2) /* shape_compute: ref_state does not move in a mode */

/* The shapes of the modes ms of model mo (as modes_identify gave them), into out[] (at
 * most max). ref_state: the state to normalize every mode to, or -1 for each mode's state
 * of largest participation. Returns the number of shapes, or -1 with *err allocated (the
 * eigen-solve failed, out of memory, ref_state out of range), or SHAPE_NOT_MOVING with *err
 * (a mode in which ref_state does not move).
 * Ratios per mode: dutch_roll phi/beta, p/r, beta/r; roll_spiral phi/beta, p/r; phugoid
 * theta/u, q/u; short_period q/w or q/alpha, theta/w or theta/alpha, where the model has
 * both states and the denominator moves. */
int shape_compute(const struct model *mo, const struct modes *ms, int ref_state,
                  struct mode_shape *out, int max, char **err);

#endif
