/* shape.c - mode shapes from the right and left eigenvectors (num_eig_solve). Pure
 * computation; doc/theory.md §3 (participation: Perez-Arriaga, Verghese & Schweppe 1982;
 * the Dutch-roll |phi/beta| ratio: Etkin & Reid §6.6, MIL-F-8785C 3.3.1.1). */
#include "config.h"

#include "base/err.h"
#include "core/shape.h"
#include "num/linalg.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum shape_kind shape_state_kind(const char *name)
{
    static const char *const angles[] = {"beta", "alpha", "phi", "theta", "psi"};
    static const char *const rates[] = {"p", "q", "r"};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; i++)
        if (!strcmp(name, angles[i]))
            return SHAPE_ANGLE;
    for (size_t i = 0; i < sizeof rates / sizeof rates[0]; i++)
        if (!strcmp(name, rates[i]))
            return SHAPE_RATE;
    return SHAPE_OTHER;
}

/* arg z in (-pi, pi]: carg gives -pi for a negative real part with a -0 imaginary part. */
static double arg_half_open(double complex z)
{
    double a = carg(z);
    return a <= -M_PI ? M_PI : a;
}

/* The classic ratios: mode, numerator, denominator. */
static const struct {
    const char *mode, *num, *den;
} RATIOS[] = {
    {"dutch_roll", "phi", "beta"},   {"dutch_roll", "p", "r"},
    {"dutch_roll", "beta", "r"},     {"roll_spiral", "phi", "beta"},
    {"roll_spiral", "p", "r"},       {"phugoid", "theta", "u"},
    {"phugoid", "q", "u"},           {"short_period", "q", "w"},
    {"short_period", "q", "alpha"},  {"short_period", "theta", "w"},
    {"short_period", "theta", "alpha"},
};

/* Adds the classic ratios of sh's mode that model mo has. */
static void add_ratios(const struct model *mo, struct mode_shape *sh, double vmax)
{
    for (size_t i = 0; i < sizeof RATIOS / sizeof RATIOS[0]; i++) {
        if (strcmp(RATIOS[i].mode, sh->mode) || sh->nratio >= SHAPE_MAX_RATIOS)
            continue;
        int a = model_state(mo, RATIOS[i].num), b = model_state(mo, RATIOS[i].den);
        if (a < 0 || b < 0 || cabs(sh->v[b]) <= 1e-12 * vmax)
            continue;
        struct shape_ratio *ra = &sh->ratio[sh->nratio++];
        snprintf(ra->name, sizeof ra->name, "%s/%s", RATIOS[i].num, RATIOS[i].den);
        ra->num = a;
        ra->den = b;
        double complex q = sh->v[a] / sh->v[b];
        ra->mag = cabs(q);
        ra->phase = arg_half_open(q);
    }
}

int shape_compute(const struct model *mo, const struct modes *ms, int ref_state,
                  struct mode_shape *out, int max, char **err)
{
    if (ref_state >= mo->n) {
        err_set(err, "state index %d out of range (model '%s' has %d states)", ref_state,
                       mo->name, mo->n);
        return -1;
    }
    struct num_eig e = {0};
    if (num_eig_solve(mo->a, mo->n, 1, &e, err) != NUM_OK)
        return -1;
    int ns = 0;
    for (int i = 0; i < ms->n && ns < max; i++) {
        const struct mode *md = &ms->mode[i];
        int j = md->root;
        if (j < 0 || j >= e.n) {
            err_set(err, "mode '%s' has no root index", md->name);
            num_eig_free(&e);
            return -1;
        }
        struct mode_shape *sh = &out[ns];
        memset(sh, 0, sizeof *sh);
        snprintf(sh->mode, sizeof sh->mode, "%s", md->name);
        sh->lambda = md->lambda;
        sh->n = mo->n;
        const double complex *vr = e.vr + (size_t)mo->n * j;
        double vmax = 0, best = -1;
        int ref = ref_state;
        for (int k = 0; k < mo->n; k++)
            if (cabs(vr[k]) > vmax)
                vmax = cabs(vr[k]);
        for (int k = 0; k < mo->n; k++) {
            /* participation factor p_kj = |l_kj* r_kj|, normalized (num_eig_participation) */
            sh->part[k] = num_eig_participation(&e, k, j);
            sh->kind[k] = shape_state_kind(mo->state[k]);
            /* the default reference: of the states that move (a defective root's
             * participation, l^H r ~ 0, can favour one that does not) */
            if (cabs(vr[k]) > 1e-12 * vmax && sh->part[k] > best)
                best = sh->part[k];
        }
        /* the first moving state within SHAPE_TIE of the largest participation: a tie (a
         * 2nd-order pair's 0.5 and 0.5) goes to the model's order, not to the last bits of
         * the eigenvectors, which differ between LAPACK builds */
        for (int k = 0; ref_state < 0 && ref < 0 && k < mo->n; k++)
            if (cabs(vr[k]) > 1e-12 * vmax && sh->part[k] >= best * (1 - SHAPE_TIE))
                ref = k;
        if (ref < 0)
            ref = 0;
        if (!(cabs(vr[ref]) > 1e-12 * vmax)) {
            err_set(err, "state '%s' does not move in mode '%s': normalize to another state",
                           mo->state[ref], md->name);
            num_eig_free(&e);
            return SHAPE_NOT_MOVING;
        }
        sh->ref = ref;
        for (int k = 0; k < mo->n; k++) {
            sh->v[k] = k == ref ? 1.0 : vr[k] / vr[ref];
            sh->mag[k] = cabs(sh->v[k]);
            sh->phase[k] = arg_half_open(sh->v[k]);
        }
        add_ratios(mo, sh, vmax / cabs(vr[ref]));
        ns++;
    }
    num_eig_free(&e);
    return ns;
}
