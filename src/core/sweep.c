/* sweep.c - one parameter swept over a copy of the vehicle, the roots of each model
 * followed by continuity (core/track.c) with the step refined where they move fast, and
 * the values where a branch changes character located by bisection. No I/O. */
#include "config.h"

#include "core/sweep.h"
#include "base/err.h"
#include "base/interrupt.h"
#include "core/track.h"
#include "num/linalg.h"

#include <math.h>
#ifdef SPLANE_HAVE_PTHREAD
#include <pthread.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BISECT_MAX 60 /* bisection steps locating a change of character */

/* What sweep_run works on. */
struct ctx {
    struct vehicle *v;       /* the copy the parameter is set on */
    enum param_id id;        /* the parameter */
    int nm;                  /* models */
    char name[ANALYSIS_MAX_MODELS][MODEL_NAME_MAX];
    int fast[ANALYSIS_MAX_MODELS]; /* 1: lat or lon built directly, 2: lon, 0: analysis */
    struct analysis *an;     /* for the other models, NULL until needed */
    double an_p;             /* the value an was built at */
    int an_ok;               /* an holds a build at an_p */
    long nsolve;             /* eigen-solves */
    char why[120];           /* why the model of the last BUILD_MISSING does not exist */
    int cont;                /* 1: names with continuity along the sweep (names_continue) */
    double from, to;         /* the sweep's ends */
    int n, log;              /* its points, spacing */
};

/* The window of points a run keeps (a power of 2 above the lag of the names behind the
 * tracking, SWEEP_NAME_EVERY + 1): branch arrays of a running sweep hold point i at W(i). */
#define SWEEP_RING 128
#define W(i) ((i) & (SWEEP_RING - 1))

enum { FAST_NONE, FAST_LAT, FAST_LON };

#define BUILD_MISSING (-2) /* build: the model does not exist at that value */

/* Frees and clears *err (a BUILD_MISSING that is not an error where it happened). */
static void drop_err(char **err)
{
    if (err) {
        free(*err);
        *err = NULL;
    }
}

double sweep_value(double from, double to, int n, int logsp, int i)
{
    if (i == 0)
        return from;
    if (i == n - 1)
        return to;
    double t = (double)i / (n - 1);
    return logsp ? from * exp(t * log(to / from)) : from + t * (to - from);
}

/* Point i's value of c's sweep. */
static double value_at(const struct ctx *c, int i)
{
    return sweep_value(c->from, c->to, c->n, c->log, i);
}

void sweep_values(double from, double to, int n, int logsp, double *out)
{
    for (int i = 0; i < n; i++) {
        double t = (double)i / (n - 1);
        out[i] = logsp ? from * exp(t * log(to / from)) : from + t * (to - from);
    }
    out[0] = from;
    out[n - 1] = to;
}

/* Model k of c at parameter value p into *mo. Returns 0, or -1 with *err naming p, or
 * BUILD_MISSING with *err and c->why when the analysis leaves the model out there (an
 * approximation singular at p). */
static int build(struct ctx *c, double p, int k, struct model *mo, char **err)
{
    char *e = NULL;
    vehicle_set(c->v, c->id, p);
    int rc = 0;
    if (c->fast[k] == FAST_LAT) {
        struct lat_derivs d;
        rc = vehicle_lat_raw(c->v, &d, &e) || vehicle_lat_prime(c->v, &d, &e);
        if (!rc)
            analysis_lat_model(&d, mo);
    } else if (c->fast[k] == FAST_LON) {
        struct lon_derivs d;
        rc = vehicle_lon_raw(c->v, &d, &e);
        if (!rc)
            analysis_lon_model(&d, mo);
    } else {
        if (!c->an && !(c->an = malloc(sizeof *c->an)))
            return err_set(err, "out of memory");
        if (!c->an_ok || c->an_p != p) {
            c->an_ok = 0;
            rc = analysis_build(c->v, c->an, &e);
            c->an_ok = !rc;
            c->an_p = p;
        }
        if (!rc) {
            int i = analysis_find(c->an, c->name[k]);
            if (i < 0) {
                const char *why = analysis_why_missing(c->an, c->name[k]);
                snprintf(c->why, sizeof c->why, "%s", why ? why : "not built");
                err_set(err, "model '%s' does not exist at %s = %g%s%s", c->name[k],
                        param_table[c->id].name, p, why ? ": " : "", why ? why : "");
                return BUILD_MISSING;
            }
            *mo = c->an->model[i];
        }
    }
    if (rc) {
        err_set(err, "at %s = %g: %s", param_table[c->id].name, p, e ? e : "model failed");
        free(e);
        return -1;
    }
    return 0;
}

/* Model k solved at p into *e, with both eigenvector sets when vec. 0, or build's
 * -1 or BUILD_MISSING with *err. */
static int solve_at(struct ctx *c, double p, int k, struct model *mo, struct num_eig *e,
                    int vec, char **err)
{
    int rc = build(c, p, k, mo, err);
    if (rc)
        return rc;
    char *m = NULL;
    c->nsolve++;
    if (num_eig_solve(mo->a, mo->n, vec, e, &m)) {
        err_set(err, "at %s = %g, model %s: %s", param_table[c->id].name, p, mo->name,
                m ? m : "eigen-solve failed");
        free(m);
        return -1;
    }
    return 0;
}

/* The map from the roots of e0 (at p0) to those of e1 (at p1) of model k, the interval
 * halved (depth levels at most) while a root moves more than track_step_ok allows. */
static int advance(struct ctx *c, int k, const struct num_eig *e0, double p0,
                   const struct num_eig *e1, double p1, int depth, int *map, char **err)
{
    track_match(e0, e1, map);
    if (depth >= SWEEP_REFINE_DEPTH || track_step_ok(e0, e1, map))
        return 0;
    double pm = 0.5 * (p0 + p1);
    if (pm == p0 || pm == p1)
        return 0;
    struct model mo;
    struct num_eig em;
    int rc0 = solve_at(c, pm, k, &mo, &em, 1, err);
    if (rc0 == BUILD_MISSING) {
        drop_err(err); /* no model between: the match of the ends stands */
        return 0;
    }
    if (rc0)
        return -1;
    int m0[TRACK_MAX_N], m1[TRACK_MAX_N];
    int rc = advance(c, k, e0, p0, &em, pm, depth + 1, m0, err) ||
             advance(c, k, &em, pm, e1, p1, depth + 1, m1, err);
    num_eig_free(&em);
    if (rc)
        return -1;
    for (int i = 0; i < e0->n; i++)
        map[i] = m1[m0[i]];
    return 0;
}

/* The index of name in r's table, added if new (the last slot, "other", when full). */
static unsigned char name_id(struct sweep_result *r, const char *name)
{
    for (int i = 0; i < r->nname; i++)
        if (strcmp(r->names[i], name) == 0)
            return (unsigned char)i;
    if (r->nname == SWEEP_MAX_NAMES - 1 && strcmp(r->names[r->nname - 1], "other") != 0) {
        snprintf(r->names[r->nname++], MODE_NAME_MAX, "other");
        return (unsigned char)(r->nname - 1);
    }
    if (r->nname >= SWEEP_MAX_NAMES)
        return (unsigned char)(SWEEP_MAX_NAMES - 1);
    snprintf(r->names[r->nname], MODE_NAME_MAX, "%s", name);
    return (unsigned char)r->nname++;
}

/* The mode names of the roots of e (model mo) into ids, by root index. */
static void root_names(struct sweep_result *r, const struct model *mo, const struct num_eig *e,
                       unsigned char *ids)
{
    struct modes ms;
    modes_from_eig(mo, e, &ms);
    for (int i = 0; i < ms.n; i++) {
        unsigned char id = name_id(r, ms.mode[i].name);
        ids[ms.mode[i].root] = id;
        if (ms.mode[i].oscillatory)
            ids[ms.mode[i].root + 1] = id;
    }
}

/* Appends an event to r. Returns 0, or -1 when out of memory. */
static int add_event(struct sweep_result *r, int *cap, const struct sweep_event *ev)
{
    if (r->nevent == *cap) {
        int nc = *cap ? 2 * *cap : 16;
        struct sweep_event *ne = realloc(r->event, sizeof *ne * (size_t)nc);
        if (!ne)
            return -1;
        r->event = ne;
        *cap = nc;
    }
    r->event[r->nevent++] = *ev;
    return 0;
}

/* Whether root j of e is neutral: within the zero tolerance tol (modes_from_eig's). */
static int neutral(const struct num_eig *e, int j, double tol)
{
    return cabs(e->lambda[j]) <= tol;
}

/* The value in (p0, p1) where root j0 of e0 (at p0) changes between real and complex,
 * followed by bisection: each midpoint solved and tracked from the current lower end (a
 * neutral real root as any of the identical ones beside it). Within SWEEP_SNAP of the
 * step of an end, it is that end. */
static int bisect(struct ctx *c, int k, const struct num_eig *e0, double p0, int j0, double p1,
                  double *where, char **err)
{
    struct num_eig lo = {0}, mid;
    int jlo = j0, own = 0, rc = 0;
    const double a = p0, b = p1; /* the step's ends */
    const struct num_eig *plo = e0;
    int cplx0 = cimag(e0->lambda[j0]) != 0;
    for (int it = 0; it < BISECT_MAX; it++) {
        double pm = 0.5 * (p0 + p1);
        if (pm == p0 || pm == p1)
            break;
        struct model mo;
        int map[TRACK_MAX_N];
        int rs = solve_at(c, pm, k, &mo, &mid, 1, err);
        if (rs == BUILD_MISSING) {
            drop_err(err); /* no model there: the bracket so far */
            break;
        }
        if (rs) {
            rc = -1;
            break;
        }
        if (advance(c, k, plo, p0, &mid, pm, SWEEP_REFINE_DEPTH - 4, map, err)) {
            num_eig_free(&mid);
            rc = -1;
            break;
        }
        int jm = map[jlo], moved = (cimag(mid.lambda[jm]) != 0) != cplx0;
        /* a real root among identical neutral ones (integrators): which of them the match
         * follows is arbitrary, the change is where any of them changes */
        double tol = 1e-10 * fmax(model_norm(&mo), 1);
        for (int q = 0; !cplx0 && neutral(plo, jlo, tol) && q < plo->n; q++)
            if (neutral(plo, q, tol) && cimag(plo->lambda[q]) == 0 &&
                cimag(mid.lambda[map[q]]) != 0)
                moved = 1;
        if (!moved) {
            if (own)
                num_eig_free(&lo);
            lo = mid;
            own = 1;
            plo = &lo;
            jlo = jm;
            p0 = pm;
        } else {
            num_eig_free(&mid);
            p1 = pm;
        }
    }
    if (own)
        num_eig_free(&lo);
    *where = 0.5 * (p0 + p1);
    /* a change within rounding of an end is at that end (a pair that forms as soon as the
     * parameter leaves 0 forms at 0, not at 4e-19) */
    double snap = SWEEP_SNAP * fabs(b - a);
    if (fabs(*where - a) <= snap)
        *where = a;
    else if (fabs(*where - b) <= snap)
        *where = b;
    return rc;
}

/* The names ids (by branch, first..last-1, at point i) with continuity from the names old
 * (by branch, at an earlier point), mode by mode (a conjugate pair of branches or one real root): a mode whose
 * roots were all called NAME at pj keeps NAME while the model still has a mode of that
 * name and kind (pair or real) at i, the others take the names left, each its own first
 * (a split Dutch roll's dutch_roll_fast is not given to the spiral branch beside it). */
static void names_continue(const struct sweep_result *r, int first, int last, int i,
                           const unsigned char *old, unsigned char *ids)
{
    int nb = last - first, ng = 0;
    int grp[MODEL_MAX_N], gsize[MODEL_MAX_N], gb[MODEL_MAX_N][2];
    unsigned char gnew[MODEL_MAX_N], gold[MODEL_MAX_N], gout[MODEL_MAX_N];
    for (int b = 0; b < nb; b++)
        grp[b] = -1;
    for (int b = 0; b < nb; b++) {
        if (grp[b] >= 0)
            continue;
        const struct sweep_branch *x = &r->branch[first + b];
        gb[ng][0] = b;
        gsize[ng] = 1;
        grp[b] = ng;
        for (int a = b + 1; a < nb && x->im[W(i)] != 0; a++) {
            const struct sweep_branch *y = &r->branch[first + a];
            if (grp[a] < 0 && y->re[W(i)] == x->re[W(i)] && y->im[W(i)] == -x->im[W(i)]) {
                gb[ng][1] = a;
                gsize[ng] = 2;
                grp[a] = ng;
                break;
            }
        }
        gnew[ng] = ids[b];
        unsigned char o = old[b];
        if (gsize[ng] == 2 && old[gb[ng][1]] != o)
            o = SWEEP_NO_NAME; /* a pair formed of two modes: none to keep */
        gold[ng] = o;
        ng++;
    }
    int taken[MODEL_MAX_N] = {0}, done[MODEL_MAX_N] = {0};
    /* a mode keeps its name where a mode of the same kind has it now */
    for (int g = 0; g < ng; g++)
        for (int h = 0; h < ng && gold[g] != SWEEP_NO_NAME && !done[g]; h++)
            if (!taken[h] && gnew[h] == gold[g] && gsize[h] == gsize[g]) {
                gout[g] = gold[g];
                taken[h] = done[g] = 1;
            }
    /* its own name, when no other mode kept it */
    for (int g = 0; g < ng; g++)
        if (!done[g] && !taken[g]) {
            gout[g] = gnew[g];
            taken[g] = done[g] = 1;
        }
    /* a name left, of a mode of the same kind first */
    for (int pass = 0; pass < 2; pass++)
        for (int g = 0; g < ng; g++)
            for (int h = 0; h < ng && !done[g]; h++)
                if (!taken[h] && (pass || gsize[h] == gsize[g])) {
                    gout[g] = gnew[h];
                    taken[h] = done[g] = 1;
                }
    for (int g = 0; g < ng; g++) {
        if (!done[g])
            gout[g] = gnew[g];
        for (int m = 0; m < gsize[g]; m++)
            ids[gb[g][m]] = gout[g];
    }
}

/* Names branches first..last-1 (model k) at point i: a solve with vectors at the point's
 * value (modes_from_eig needs them), each branch's root found again as the nearest unused
 * root to its stored value (the same matrix: the roots agree to rounding); with old, with
 * continuity from those names (names_continue). */

/* The names of branches first..last-1 at point j (in the window) into buf; returns buf. */
static const unsigned char *names_of(const struct sweep_result *r, int first, int last, int j,
                                     unsigned char *buf)
{
    for (int b = first; b < last; b++)
        buf[b - first] = r->branch[b].name[W(j)];
    return buf;
}
static int names_at(struct ctx *c, struct sweep_result *r, int k, int first, int last, int i,
                    const unsigned char *old, char **err)
{
    struct model mo;
    struct num_eig e;
    if (solve_at(c, value_at(c, i), k, &mo, &e, 1, err))
        return -1;
    unsigned char ids[MODEL_MAX_N] = {0}, byb[MODEL_MAX_N];
    int used[MODEL_MAX_N] = {0};
    root_names(r, &mo, &e, ids);
    for (int b = first; b < last; b++) {
        double complex l = CMPLX(r->branch[b].re[W(i)], r->branch[b].im[W(i)]);
        int best = -1;
        for (int j = 0; j < e.n; j++)
            if (!used[j] && (best < 0 || cabs(e.lambda[j] - l) < cabs(e.lambda[best] - l)))
                best = j;
        used[best] = 1;
        byb[b - first] = ids[best];
    }
    num_eig_free(&e);
    if (old && c->cont)
        names_continue(r, first, last, i, old, byb);
    for (int b = first; b < last; b++)
        r->branch[b].name[W(i)] = byb[b - first];
    return 0;
}

static int name_upto(struct ctx *c, struct sweep_result *r, int k, int first, int last, int i,
                     int *named, int changed, char **err);

/* The map from the roots of e0 (point i - 1) to those of e1 (point i) of model k,
 * branches first..last-1 following roots at[] of e0, matched again by name where
 * continuity cannot tell: when two or more roots are neutral (zero within tol: integrators)
 * on one side and some of them are not on the other (a turn rate makes the range and
 * crossrange integrators a pair, psi staying zero), the distance between identical zero
 * roots decides nothing. The branches at those roots (their names at i - 1 final: named
 * here if not yet) take the roots at i that the match gave them, each first the one of its
 * own name (modes_from_eig at i: an integrator is named by the state its eigenvector
 * holds, name_integrators), the others in the match's order; not where those roots hold a
 * pair at both points (a new order could part one). *named and *changed as name_upto's
 * (the latter 0 after a naming). 0, or -1 with *err. */
static int match_neutral(struct ctx *c, struct sweep_result *r, int k, int first, int last,
                         int i, const struct num_eig *e0, const struct num_eig *e1,
                         const int *at, double tol, int *named, int *changed, int *map,
                         char **err)
{
    int nb = 0, n0 = 0, n1 = 0, mixed = 0, bb[MODEL_MAX_N];
    for (int b = first; b < last; b++) {
        int z0 = neutral(e0, at[b], tol), z1 = neutral(e1, map[at[b]], tol);
        n0 += z0;
        n1 += z1;
        mixed = mixed || z0 != z1;
        if (z0 || z1)
            bb[nb++] = b;
    }
    int pair0 = 0, pair1 = 0; /* a pair among the old roots, among the new */
    for (int m = 0; m < nb; m++) {
        pair0 = pair0 || cimag(e0->lambda[at[bb[m]]]) != 0;
        pair1 = pair1 || cimag(e1->lambda[map[at[bb[m]]]]) != 0;
    }
    /* with a pair on both sides a new order could part one: continuity's stands */
    if (!mixed || (n0 < 2 && n1 < 2) || (pair0 && pair1))
        return 0;
    if (*named < i - 1) {
        if (name_upto(c, r, k, first, last, i - 1, named, *changed, err))
            return -1;
        *changed = 0;
    }
    struct model mo;
    struct num_eig ev;
    if (solve_at(c, value_at(c, i), k, &mo, &ev, 1, err))
        return -1;
    unsigned char ids[MODEL_MAX_N] = {0}, nm1[MODEL_MAX_N];
    int used[MODEL_MAX_N] = {0};
    root_names(r, &mo, &ev, ids);
    for (int j = 0; j < e1->n; j++) { /* e1's roots named as the nearest of ev's */
        int best = -1;
        for (int q = 0; q < ev.n; q++)
            if (!used[q] &&
                (best < 0 || cabs(ev.lambda[q] - e1->lambda[j]) <
                                 cabs(ev.lambda[best] - e1->lambda[j])))
                best = q;
        used[best] = 1;
        nm1[j] = ids[best];
    }
    num_eig_free(&ev);
    int to[MODEL_MAX_N], took[MODEL_MAX_N] = {0}, done[MODEL_MAX_N] = {0};
    for (int m = 0; m < nb; m++)
        to[m] = map[at[bb[m]]];
    int nmap[MODEL_MAX_N];
    for (int m = 0; m < nb; m++) /* its own name first */
        for (int q = 0; q < nb && !done[m]; q++)
            if (!took[q] && nm1[to[q]] == r->branch[bb[m]].name[W(i - 1)]) {
                nmap[m] = to[q];
                took[q] = done[m] = 1;
            }
    for (int m = 0; m < nb; m++) /* the others in the match's order */
        for (int q = 0; q < nb && !done[m]; q++)
            if (!took[q]) {
                nmap[m] = to[q];
                took[q] = done[m] = 1;
            }
    for (int m = 0; m < nb; m++)
        map[at[bb[m]]] = nmap[m];
    return 0;
}

/* Events in order of point, then kind (character first), then branch. */
static int cmp_event(const void *pa, const void *pb)
{
    const struct sweep_event *a = pa, *b = pb;
    if (a->point != b->point)
        return a->point < b->point ? -1 : 1;
    if (a->kind != b->kind)
        return a->kind < b->kind ? -1 : 1;
    return (a->branch > b->branch) - (a->branch < b->branch);
}

void sweep_free(struct sweep_result *r)
{
    if (!r)
        return;
    for (int b = 0; r->branch && b < r->nbranch; b++) {
        free(r->branch[b].re);
        free(r->branch[b].name);
    }
    free(r->branch);
    free(r->event);
    free(r->gap);
    free(r->value);
    memset(r, 0, sizeof *r);
}

const char *sweep_branch_name(const struct sweep_result *r, int b, int i)
{
    unsigned char id = r->branch[b].name[i];
    return id == SWEEP_NO_NAME ? "-" : r->names[id];
}

const char *sweep_branch_mode(const struct sweep_result *r, int b)
{
    return sweep_branch_name(r, b, r->branch[b].first);
}

/* Checks spec against v and fills c's model list. Returns 0, or -1 with *err. */
static int check_spec(const struct vehicle *v, const struct sweep_spec *spec, struct ctx *c,
                      char **err)
{
    if ((int)spec->param < 0 || spec->param >= P_COUNT)
        return err_set(err, "sweep: no such parameter");
    const struct param *p = &param_table[spec->param];
    if (p->kind != PK_NUM)
        return err_set(err, "sweep: %s is not a number", p->name);
    if (!vehicle_param_applies(v, spec->param))
        return err_set(err, "sweep: [%s] %s does not apply to this vehicle (its models do not "
                            "come from [%s])", p->section, p->name, p->section);
    if (spec->n < 2 || spec->n > SWEEP_MAX_POINTS)
        return err_set(err, "sweep: %d points is not between 2 and %d", spec->n,
                       SWEEP_MAX_POINTS);
    if (vehicle_check_value(spec->param, spec->from, err) ||
        vehicle_check_value(spec->param, spec->to, err))
        return -1; /* the table's checks are sign and range conditions: every value
                    * between two acceptable ends is acceptable */
    if (spec->log && !(spec->from * spec->to > 0))
        return err_set(err, "sweep: log spacing needs two nonzero ends of one sign (got %g "
                            "and %g)", spec->from, spec->to);
    struct analysis *a = malloc(sizeof *a);
    if (!a)
        return err_set(err, "out of memory");
    if (analysis_build(v, a, err)) {
        free(a);
        return -1;
    }
    c->nm = 0;
    int n = spec->models ? spec->nmodels : a->n;
    for (int i = 0; i < n; i++) {
        const char *nm = spec->models ? spec->models[i] : a->model[i].name;
        if (!spec->models && a->linear[i])
            continue; /* the linearized models only when named (doc/theory.md §7) */
        int k = analysis_find(a, nm);
        if (k < 0 && analysis_why_missing(a, nm)) {
            /* an approximation the vehicle lacks at its value now: the sweep's points
             * decide (it is refused when it exists at none of them) */
            snprintf(c->name[c->nm], MODEL_NAME_MAX, "%s", nm);
            c->fast[c->nm++] = FAST_NONE;
            continue;
        }
        if (k < 0) {
            err_set(err, "sweep: no model '%s' in this vehicle", nm);
            free(a);
            return -1;
        }
        snprintf(c->name[c->nm], MODEL_NAME_MAX, "%s", nm);
        enum axis_source ls = vehicle_lat_source(v), os = vehicle_lon_source(v);
        int full = a->parent[k][0] == 0;
        c->fast[c->nm] = FAST_NONE;
        if (full && strcmp(nm, "lat") == 0 && (ls == AXIS_DERIVATIVES || ls == AXIS_COEFFICIENTS))
            c->fast[c->nm] = FAST_LAT;
        if (full && strcmp(nm, "lon") == 0 && (os == AXIS_DERIVATIVES || os == AXIS_COEFFICIENTS))
            c->fast[c->nm] = FAST_LON;
        c->nm++;
    }
    free(a);
    return 0;
}

/* Records point i as a point without model k (its branches first..last-1 NAN, no name),
 * in a gap of its own or the one that ended at i - 1, why from c. */
static void gap_at(struct sweep_result *r, const struct ctx *c, int k, int first, int last,
                   int i, int *gapcap)
{
    for (int b = first; b < last; b++) {
        struct sweep_branch *br = &r->branch[b];
        br->re[W(i)] = br->im[W(i)] = br->zeta[W(i)] = br->wn[W(i)] = NAN;
        br->name[W(i)] = SWEEP_NO_NAME;
    }
    for (int g = r->ngap - 1; g >= 0; g--)
        if (r->gap[g].model == k) {
            if (r->gap[g].to == i - 1) {
                r->gap[g].to = i;
                return;
            }
            break;
        }
    if (r->ngap >= SWEEP_MAX_GAPS) {
        r->gap_more++;
        return;
    }
    if (r->ngap == *gapcap) {
        int nc = *gapcap ? 2 * *gapcap : 4;
        if (nc > SWEEP_MAX_GAPS)
            nc = SWEEP_MAX_GAPS;
        struct sweep_gap *ng = realloc(r->gap, sizeof *ng * (size_t)nc);
        if (!ng) {
            r->gap_more++; /* counted, not described */
            return;
        }
        r->gap = ng;
        *gapcap = nc;
    }
    struct sweep_gap *g = &r->gap[r->ngap++];
    g->model = k;
    g->from = g->to = i;
    snprintf(g->why, sizeof g->why, "%s", c->why);
}

/* Names branches first..last-1 (model k) at point i and the points after *named (its
 * last naming) before i: carried over from i where the two namings agree and nothing
 * changed between (!changed), else each named. *named = i. 0, or -1 with *err. */
static int name_upto(struct ctx *c, struct sweep_result *r, int k, int first, int last, int i,
                     int *named, int changed, char **err)
{
    unsigned char o[MODEL_MAX_N] = {0};
    if (names_at(c, r, k, first, last, i, names_of(r, first, last, *named, o), err))
        return -1;
    int same = !changed;
    for (int b = first; b < last; b++)
        same = same && r->branch[b].name[W(i)] == r->branch[b].name[W(*named)];
    for (int j = *named + 1; j < i; j++) {
        if (!same) {
            if (names_at(c, r, k, first, last, j, names_of(r, first, last, j - 1, o), err))
                return -1;
            continue;
        }
        for (int b = first; b < last; b++)
            r->branch[b].name[W(j)] = r->branch[b].name[W(i)];
    }
    /* named again from the point before it, when the points between were */
    if (!same && i - 1 > *named &&
        names_at(c, r, k, first, last, i, names_of(r, first, last, i - 1, o), err))
        return -1;
    *named = i;
    return 0;
}

/* ---- the solves of the points, on a second thread when there is one -------------------- */

/* One model solved at one point: what the tracking takes from it. */
struct solved {
    int rc;           /* solve_at's: 0, -1 (err) or BUILD_MISSING (why) */
    struct num_eig e; /* the roots, without vectors */
    double norm;      /* model_norm of the model */
    char *err;        /* the error (rc -1) */
    char why[120];    /* why the model does not exist (BUILD_MISSING) */
};

#define PIPE_BLOCK 256 /* points solved at a time */
#define PIPE_SLOTS 4   /* blocks solved ahead of the tracking at most */

/* The points' solves of a run: block j (points j * PIPE_BLOCK ...) in slot j % PIPE_SLOTS,
 * solved by the worker thread (its own ctx) or, when the tracking comes to a block nobody
 * has taken, by the tracking itself. The same solves either way: the result does not
 * depend on the threads. */
struct pipe {
    struct ctx *main;              /* the tracking's */
    struct ctx work;               /* the worker's (its own vehicle and analysis) */
    struct solved *slot[PIPE_SLOTS]; /* PIPE_BLOCK * nm each */
    int done[PIPE_SLOTS];          /* the slot holds its block, solved */
    int next;                      /* the next block to take */
    int base;                      /* the oldest block the tracking holds */
    int cur;                       /* the block the tracking is on (-1: none yet) */
    int stop;                      /* the tracking is over: the worker stops */
    int threaded;
#ifdef SPLANE_HAVE_PTHREAD
    pthread_mutex_t mu;
    pthread_cond_t cv;
    pthread_t th;
#endif
};

/* Solves block j into s with c (the points from 1 on: point 0 and every model's first point
 * are solved with vectors by the tracking). */
static void pipe_solve(struct ctx *c, int j, struct solved *s)
{
    int i0 = j * PIPE_BLOCK;
    for (int d = 0; d < PIPE_BLOCK; d++) {
        int i = i0 + d;
        for (int k = 0; k < c->nm; k++) {
            struct solved *x = &s[d * c->nm + k];
            memset(x, 0, sizeof *x);
            if (i == 0 || i >= c->n) {
                x->rc = -1; /* not solved: never taken */
                continue;
            }
            if (core_interrupt) {
                x->rc = err_set(&x->err, "interrupted");
                continue;
            }
            struct model mo;
            x->rc = solve_at(c, value_at(c, i), k, &mo, &x->e, 0, &x->err);
            if (x->rc == 0)
                x->norm = model_norm(&mo);
            else if (x->rc == BUILD_MISSING) {
                snprintf(x->why, sizeof x->why, "%s", c->why);
                drop_err(&x->err);
            }
        }
    }
}

static void pipe_clear(struct pipe *p, int t)
{
    for (int q = 0; q < PIPE_BLOCK * p->main->nm; q++) {
        num_eig_free(&p->slot[t][q].e);
        free(p->slot[t][q].err);
        p->slot[t][q].err = NULL;
    }
}

#ifdef SPLANE_HAVE_PTHREAD
static void *pipe_worker(void *arg)
{
    struct pipe *p = arg;
    pthread_mutex_lock(&p->mu);
    for (;;) {
        while (!p->stop && p->next - p->base >= PIPE_SLOTS)
            pthread_cond_wait(&p->cv, &p->mu);
        if (p->stop || p->next * PIPE_BLOCK >= p->main->n)
            break;
        int j = p->next++;
        pthread_mutex_unlock(&p->mu);
        pipe_solve(&p->work, j, p->slot[j % PIPE_SLOTS]);
        pthread_mutex_lock(&p->mu);
        p->done[j % PIPE_SLOTS] = 1;
        pthread_cond_broadcast(&p->cv);
    }
    pthread_mutex_unlock(&p->mu);
    return NULL;
}
#endif

/* Starts p for c (a worker thread when threads > 1 and it has the points). 0, or -1. */
static int pipe_start(struct pipe *p, struct ctx *c, const struct vehicle *v, int threads)
{
    memset(p, 0, sizeof *p);
    p->main = c;
    p->cur = -1;
    for (int t = 0; t < PIPE_SLOTS; t++)
        if (!(p->slot[t] = calloc((size_t)PIPE_BLOCK * (size_t)c->nm, sizeof(struct solved))))
            return -1;
#ifdef SPLANE_HAVE_PTHREAD
    if (threads < 2 || c->n < SWEEP_THREAD_MIN)
        return 0;
    p->work = *c;
    p->work.an = NULL;
    p->work.an_ok = 0;
    p->work.nsolve = 0;
    if (!(p->work.v = vehicle_clone(v)))
        return 0; /* one thread then */
    char *warm = NULL; /* what the threads would race to set up once: the message reserve */
    err_set(&warm, "-");
    free(warm);
    pthread_mutex_init(&p->mu, NULL);
    pthread_cond_init(&p->cv, NULL);
    p->threaded = pthread_create(&p->th, NULL, pipe_worker, p) == 0;
    if (!p->threaded) {
        pthread_mutex_destroy(&p->mu);
        pthread_cond_destroy(&p->cv);
        vehicle_free(p->work.v);
        p->work.v = NULL;
    }
#else
    (void)v;
    (void)threads;
#endif
    return 0;
}

/* The solve of model k at point i (i >= 1, in order of i), block by block: a new block
 * releases the ones before (waiting for the worker's solves of them, if any) and is solved
 * here when the worker has not taken it. */
static struct solved *pipe_get(struct pipe *p, int i, int k)
{
    int j = i / PIPE_BLOCK, t = j % PIPE_SLOTS;
    if (j != p->cur) {
        int mine;
#ifdef SPLANE_HAVE_PTHREAD
        if (p->threaded)
            pthread_mutex_lock(&p->mu);
#endif
        while (p->base < j) {
            int tb = p->base % PIPE_SLOTS;
            if (p->base >= p->next)
                p->next = p->base + 1; /* skipped: nobody solves it */
#ifdef SPLANE_HAVE_PTHREAD
            while (p->threaded && !p->done[tb])
                pthread_cond_wait(&p->cv, &p->mu);
#endif
            pipe_clear(p, tb);
            p->done[tb] = 0;
            p->base++;
        }
        mine = p->next <= j;
        if (mine)
            p->next = j + 1;
#ifdef SPLANE_HAVE_PTHREAD
        if (p->threaded) {
            pthread_cond_broadcast(&p->cv);
            pthread_mutex_unlock(&p->mu);
        }
#endif
        if (mine) {
            pipe_solve(p->main, j, p->slot[t]);
#ifdef SPLANE_HAVE_PTHREAD
            if (p->threaded)
                pthread_mutex_lock(&p->mu);
#endif
            p->done[t] = 1;
#ifdef SPLANE_HAVE_PTHREAD
            if (p->threaded)
                pthread_mutex_unlock(&p->mu);
#endif
        }
#ifdef SPLANE_HAVE_PTHREAD
        if (p->threaded) {
            pthread_mutex_lock(&p->mu);
            while (!p->done[t])
                pthread_cond_wait(&p->cv, &p->mu);
            pthread_mutex_unlock(&p->mu);
        }
#endif
        p->cur = j;
    }
    return &p->slot[t][(i % PIPE_BLOCK) * p->main->nm + k];
}

/* Stops the worker, frees p; the worker's solves counted into the tracking's. */
static void pipe_end(struct pipe *p)
{
#ifdef SPLANE_HAVE_PTHREAD
    if (p->threaded) {
        pthread_mutex_lock(&p->mu);
        p->stop = 1;
        pthread_cond_broadcast(&p->cv);
        pthread_mutex_unlock(&p->mu);
        pthread_join(p->th, NULL);
        pthread_mutex_destroy(&p->mu);
        pthread_cond_destroy(&p->cv);
        p->main->nsolve += p->work.nsolve;
        vehicle_free(p->work.v);
        free(p->work.an);
    }
#endif
    for (int t = 0; t < PIPE_SLOTS; t++)
        if (p->slot[t]) {
            pipe_clear(p, t);
            free(p->slot[t]);
        }
    memset(p, 0, sizeof *p);
}

/* ---- the tracking --------------------------------------------------------------------- */

/* Hands points up to `upto` (their names final) to fn, in order: the names of the changes
 * of character at them filled in, the changes of name between them found (not across a
 * gap). *emitted: the last point handed over; *evq: the first event whose names are not
 * filled. 0, or -1 with *err. */
static int emit_upto(struct ctx *c, struct sweep_result *r, int upto, int *emitted, int *evq,
                     int *evcap, sweep_point_fn fn, void *arg, char **err)
{
    double re[SWEEP_MAX_BRANCHES], im[SWEEP_MAX_BRANCHES], ze[SWEEP_MAX_BRANCHES],
        wn[SWEEP_MAX_BRANCHES];
    unsigned char nm[SWEEP_MAX_BRANCHES];
    for (int i = *emitted + 1; i <= upto; i++) {
        for (; *evq < r->nevent; (*evq)++) {
            struct sweep_event *ev = &r->event[*evq];
            if (ev->kind != SWEEP_EV_CHARACTER)
                continue;
            if (ev->point > i)
                break;
            ev->from_name = r->branch[ev->branch].name[W(ev->point - 1)];
            ev->to_name = r->branch[ev->branch].name[W(ev->point)];
        }
        for (int b = 0; b < r->nbranch; b++) {
            const struct sweep_branch *br = &r->branch[b];
            re[b] = br->re[W(i)];
            im[b] = br->im[W(i)];
            ze[b] = br->zeta[W(i)];
            wn[b] = br->wn[W(i)];
            nm[b] = br->name[W(i)];
            unsigned char n0 = i > 0 ? br->name[W(i - 1)] : SWEEP_NO_NAME;
            if (i > 0 && nm[b] != n0 && nm[b] != SWEEP_NO_NAME && n0 != SWEEP_NO_NAME) {
                struct sweep_event ev = {SWEEP_EV_NAME, b, i, value_at(c, i),
                                         br->im[W(i - 1)] != 0, im[b] != 0, n0, nm[b]};
                if (add_event(r, evcap, &ev))
                    return err_set(err, "out of memory");
            }
        }
        struct sweep_point pt = {i, value_at(c, i), re, im, ze, wn, nm};
        if (fn && fn(arg, r, &pt, err))
            return -1;
        *emitted = i;
    }
    return 0;
}

/* What the tracking of a run (run_stream) holds from one point to the next. */
struct run {
    struct ctx c;                            /* the sweep's (the pipe's main) */
    struct sweep_result *out;                /* the summary and the branches' window */
    int first[ANALYSIS_MAX_MODELS + 1];      /* model k's branches: first[k]..first[k+1]-1 */
    int at[SWEEP_MAX_BRANCHES];              /* branch b follows root at[b] of prev */
    struct model mo[ANALYSIS_MAX_MODELS];    /* each model as last built */
    struct num_eig prev[ANALYSIS_MAX_MODELS]; /* model k's last roots (have[k]) */
    double norm[ANALYSIS_MAX_MODELS];        /* model_norm of each at its last point */
    int have[ANALYSIS_MAX_MODELS];           /* prev[k] holds model k's last roots */
    int ingap[ANALYSIS_MAX_MODELS];          /* the last point had no model k */
    int fin[ANALYSIS_MAX_MODELS];            /* the last point of model k whose names are final */
    int named[ANALYSIS_MAX_MODELS];          /* the last naming of model k */
    int changed[ANALYSIS_MAX_MODELS];        /* a change of character since that naming */
    unsigned char saved[ANALYSIS_MAX_MODELS][MODEL_MAX_N]; /* model k's names before its gap */
    int evcap, gapcap;                       /* room in out->event, out->gap */
    int emitted, evq;                        /* emit_upto's */
    int nowhere;                             /* 1: a model exists at no point (BUILD_MISSING) */
    sweep_point_fn fn;                       /* the consumer */
    void *arg;
};

/* The branches of u's models: one per root of each model at its first point where it
 * exists, their window allocated. 0, or -1 with *err (u->nowhere: a model that exists at
 * no point). */
static int run_layout(struct run *u, char **err)
{
    struct ctx *c = &u->c;
    struct sweep_result *out = u->out;
    for (int k = 0; k < c->nm; k++) {
        snprintf(out->model[k], MODEL_NAME_MAX, "%s", c->name[k]);
        int i0 = 0, b;
        char *e = NULL;
        while ((b = build(c, value_at(c, i0), k, &u->mo[k], &e)) == BUILD_MISSING &&
               i0 < c->n - 1) {
            drop_err(&e);
            i0++;
            if (core_interrupt)
                return err_set(err, "interrupted");
        }
        drop_err(&e);
        if (b == BUILD_MISSING) {
            u->nowhere = 1;
            return err_set(err, "sweep: model '%s' exists at no point of the sweep (%s)",
                           c->name[k], c->why);
        }
        if (b && build(c, value_at(c, i0), k, &u->mo[k], err))
            return -1; /* the error again, for the caller */
        u->first[k] = out->nbranch;
        out->nbranch += u->mo[k].n;
        u->fin[k] = -1;
    }
    u->first[c->nm] = out->nbranch;
    if (!(out->branch = calloc((size_t)out->nbranch, sizeof *out->branch)))
        return err_set(err, "out of memory");
    for (int b = 0; b < out->nbranch; b++) {
        struct sweep_branch *br = &out->branch[b];
        /* the window: re, im, zeta, wn in one block */
        if (!(br->re = malloc(sizeof(double) * 4 * SWEEP_RING)) ||
            !(br->name = malloc(SWEEP_RING)))
            return err_set(err, "out of memory");
        br->im = br->re + SWEEP_RING;
        br->zeta = br->im + SWEEP_RING;
        br->wn = br->zeta + SWEEP_RING;
    }
    for (int k = 0; k < c->nm; k++)
        for (int b = u->first[k]; b < u->first[k + 1]; b++) {
            out->branch[b].model = k;
            out->branch[b].root0 = u->at[b] = b - u->first[k];
        }
    return 0;
}

/* Model k's roots at point i into *cur: at its first point solved here with both
 * eigenvector sets, otherwise the pipe's solve. 0, -1 with *err, or BUILD_MISSING (the
 * model does not exist there: why in u->c.why). */
static int run_roots(struct run *u, struct pipe *pp, int i, int k, struct num_eig *cur,
                     char **err)
{
    struct ctx *c = &u->c;
    if (!u->have[k]) {
        int src = solve_at(c, value_at(c, i), k, &u->mo[k], cur, 1, err);
        if (!src)
            u->norm[k] = model_norm(&u->mo[k]);
        return src;
    }
    struct solved *x = pipe_get(pp, i, k);
    if (x->rc == 0) {
        *cur = x->e;
        memset(&x->e, 0, sizeof x->e); /* taken */
        u->norm[k] = x->norm;
    } else if (x->rc == BUILD_MISSING) {
        snprintf(c->why, sizeof c->why, "%s", x->why);
    } else {
        *err = x->err;
        x->err = NULL;
        if (!*err)
            err_set(err, "out of memory");
    }
    return x->rc;
}

/* Point i without model k: the points since its last naming named before the gap, its
 * names kept to go on from after it, the point recorded in a gap. 0, or -1 with *err. */
static int run_gap(struct run *u, int i, int k, char **err)
{
    int f = u->first[k], l = u->first[k + 1];
    drop_err(err);
    if (u->have[k] && !u->ingap[k] && u->named[k] < i - 1 &&
        name_upto(&u->c, u->out, k, f, l, i - 1, &u->named[k], u->changed[k], err))
        return -1;
    if (u->have[k] && !u->ingap[k])
        names_of(u->out, f, l, i - 1, u->saved[k]); /* to go on from after the gap */
    u->changed[k] = 0;
    gap_at(u->out, &u->c, k, f, l, i, &u->gapcap);
    u->ingap[k] = 1;
    u->fin[k] = i;
    return 0;
}

/* Model k's roots cur at point i matched to its last ones (the branches' roots at[]
 * moved on; across a gap by continuity with the last before it), every change of
 * character located (bisect) and recorded (*event_here = 1), cur then the last roots
 * (taken, also on failure). 0, or -1 with *err. */
static int run_match(struct run *u, int i, int k, struct num_eig *cur, int *event_here,
                     char **err)
{
    struct ctx *c = &u->c;
    int f = u->first[k], l = u->first[k + 1];
    if (!u->have[k]) {
        for (int b = f; b < l; b++)
            u->out->branch[b].first = i;
        u->prev[k] = *cur;
        u->have[k] = 1;
        return 0;
    }
    struct num_eig *prev = &u->prev[k];
    int map[TRACK_MAX_N];
    if (u->ingap[k]) {
        track_match(prev, cur, map);
    } else if (advance(c, k, prev, value_at(c, i - 1), cur, value_at(c, i), 0, map, err) ||
               match_neutral(c, u->out, k, f, l, i, prev, cur, u->at,
                             1e-10 * fmax(u->norm[k], 1), &u->named[k], &u->changed[k], map,
                             err)) {
        num_eig_free(cur);
        return -1;
    }
    for (int b = f; b < l && !u->ingap[k]; b++) {
        int j0 = u->at[b], j1 = map[j0];
        int was = cimag(prev->lambda[j0]) != 0, is = cimag(cur->lambda[j1]) != 0;
        if (was == is)
            continue;
        struct sweep_event ev = {SWEEP_EV_CHARACTER, b, i, 0, was, is, 0, 0};
        if (bisect(c, k, prev, value_at(c, i - 1), j0, value_at(c, i), &ev.value, err) ||
            (add_event(u->out, &u->evcap, &ev) && err_set(err, "out of memory"))) {
            num_eig_free(cur);
            return -1;
        }
        *event_here = u->changed[k] = 1;
    }
    for (int b = f; b < l; b++)
        u->at[b] = map[u->at[b]];
    num_eig_free(prev);
    *prev = *cur;
    return 0;
}

/* Model k's branches at point i from its last roots: re, im, zeta, wn in the window, with
 * rounding shown as 0, as modes_from_eig shows it: a root within the zero tolerance (a
 * neutral integrator's), and a real part within it. */
static void run_store(struct run *u, int i, int k)
{
    const struct num_eig *e = &u->prev[k];
    double tol = 1e-10 * fmax(u->norm[k], 1);
    for (int b = u->first[k]; b < u->first[k + 1]; b++) {
        struct sweep_branch *br = &u->out->branch[b];
        double complex lam = e->lambda[u->at[b]];
        struct mode_metrics mm;
        if (cabs(lam) <= tol)
            lam = 0;
        else if (fabs(creal(lam)) <= tol)
            lam = CMPLX(0.0, cimag(lam));
        mode_metrics(lam, tol, &mm);
        br->re[W(i)] = creal(lam);
        br->im[W(i)] = cimag(lam);
        br->zeta[W(i)] = mm.zeta;
        br->wn[W(i)] = mm.wn;
    }
}

/* Names model k's branches at point i when it is time: every SWEEP_NAME_EVERY points, at
 * the ends and after a change of character (event_here); between two namings that agree,
 * with no change between, the names carry over; otherwise every point between is named.
 * The first point of the model (fresh) and the first after a gap are named at once.
 * 0, or -1 with *err. */
static int run_names(struct run *u, int i, int k, int fresh, int event_here, char **err)
{
    int f = u->first[k], l = u->first[k + 1];
    if (u->ingap[k] || fresh) {
        if (names_at(&u->c, u->out, k, f, l, i, fresh ? NULL : u->saved[k], err))
            return -1;
        u->named[k] = i;
        u->changed[k] = 0;
        u->fin[k] = i;
    } else if (i == u->c.n - 1 || event_here || i - u->named[k] >= SWEEP_NAME_EVERY) {
        if (name_upto(&u->c, u->out, k, f, l, i, &u->named[k], u->changed[k], err))
            return -1;
        u->changed[k] = 0;
        u->fin[k] = i;
    }
    u->ingap[k] = 0;
    return 0;
}

/* Point i of every model tracked, named when it is time, and the points whose names are
 * final handed on (emit_upto). 0, or -1 with *err. */
static int run_point(struct run *u, struct pipe *pp, int i, char **err)
{
    for (int k = 0; k < u->c.nm; k++) {
        int event_here = 0, fresh = !u->have[k];
        struct num_eig cur;
        int src = run_roots(u, pp, i, k, &cur, err);
        if (src == BUILD_MISSING) {
            if (run_gap(u, i, k, err))
                return -1;
            continue;
        }
        if (src || run_match(u, i, k, &cur, &event_here, err))
            return -1;
        run_store(u, i, k);
        if (run_names(u, i, k, fresh, event_here, err))
            return -1;
    }
    int upto = i;
    for (int k = 0; k < u->c.nm; k++)
        upto = u->fin[k] < upto ? u->fin[k] : upto;
    return emit_upto(&u->c, u->out, upto, &u->emitted, &u->evq, &u->evcap, u->fn, u->arg,
                     err);
}

/* The sweep of spec over v, its points handed to fn as their names are final (see
 * sweep_stream); names with continuity (cont) or as modes_from_eig gives each point's.
 * 0, -1 with *err, or BUILD_MISSING (a model that exists at no point) with *err. */
static int run_stream(const struct vehicle *v, const struct sweep_spec *spec, int threads,
                      int cont, sweep_point_fn fn, void *arg, struct sweep_result *out,
                      char **err)
{
    memset(out, 0, sizeof *out);
    struct run *u = calloc(1, sizeof *u);
    if (!u)
        return err_set(err, "out of memory");
    struct ctx *c = &u->c;
    c->id = spec->param;
    c->cont = cont;
    c->from = spec->from;
    c->to = spec->to;
    c->n = spec->n;
    c->log = spec->log;
    if (check_spec(v, spec, c, err)) {
        free(u);
        return -1;
    }
    if (!(c->v = vehicle_clone(v))) {
        free(u);
        return err_set(err, "out of memory");
    }
    u->out = out;
    u->emitted = -1;
    u->fn = fn;
    u->arg = arg;
    out->param = spec->param;
    out->log = spec->log;
    out->n = spec->n;
    out->nmodel = c->nm;
    struct pipe pp;
    int rc = -1, piped = 0;
    if (run_layout(u, err))
        goto done;
    if (pipe_start(&pp, c, v, threads)) {
        err_set(err, "out of memory");
        goto done;
    }
    piped = 1;
    for (int i = 0; i < spec->n; i++) {
        if (i > 0 && core_interrupt) {
            err_set(err, "interrupted");
            goto done;
        }
        if (run_point(u, &pp, i, err))
            goto done;
    }
    if (out->nevent > 1)
        qsort(out->event, (size_t)out->nevent, sizeof *out->event, cmp_event);
    rc = 0;
done:
    if (rc)
        rc = u->nowhere ? BUILD_MISSING : -1;
    if (piped)
        pipe_end(&pp);
    for (int k = 0; k < c->nm; k++)
        if (u->have[k])
            num_eig_free(&u->prev[k]);
    out->nsolve = c->nsolve;
    vehicle_free(c->v);
    free(c->an);
    /* the window goes: a streamed result keeps the branches' models and first points */
    for (int b = 0; out->branch && b < out->nbranch; b++) {
        free(out->branch[b].re);
        free(out->branch[b].name);
        out->branch[b].re = out->branch[b].im = out->branch[b].zeta = out->branch[b].wn = NULL;
        out->branch[b].name = NULL;
    }
    if (rc)
        sweep_free(out);
    free(u);
    return rc;
}

int sweep_stream(const struct vehicle *v, const struct sweep_spec *spec, int nthreads,
                 sweep_point_fn fn, void *arg, struct sweep_result *out, char **err)
{
    return run_stream(v, spec, nthreads, 1, fn, arg, out, err) ? -1 : 0;
}

/* ---- every point kept: sweep_run ------------------------------------------------------- */

/* The whole result a collecting run fills. */
struct collect {
    struct sweep_result full; /* values and branch arrays of every point */
    int cap;                  /* points they hold */
};

static int collect_point(void *arg, const struct sweep_result *r, const struct sweep_point *pt,
                         char **err)
{
    struct collect *cl = arg;
    struct sweep_result *f = &cl->full;
    int n = r->n;
    if (!f->branch) {
        if ((double)n * r->nbranch > SWEEP_MAX_SAMPLES)
            return err_set(err, "sweep: %d points of %d branches exceed the limit of %d samples "
                                "(at most %d points here)",
                           n, r->nbranch, SWEEP_MAX_SAMPLES, SWEEP_MAX_SAMPLES / r->nbranch);
        if (!(f->value = malloc(sizeof(double) * (size_t)n)) ||
            !(f->branch = calloc((size_t)r->nbranch, sizeof *f->branch)))
            return err_set(err, "out of memory");
        f->nbranch = r->nbranch;
        for (int b = 0; b < r->nbranch; b++) {
            struct sweep_branch *br = &f->branch[b];
            if (!(br->re = malloc(sizeof(double) * 4 * (size_t)n)) ||
                !(br->name = malloc((size_t)n)))
                return err_set(err, "out of memory");
            br->im = br->re + n;
            br->zeta = br->im + n;
            br->wn = br->zeta + n;
        }
    }
    int i = pt->i;
    f->value[i] = pt->value;
    for (int b = 0; b < r->nbranch; b++) {
        struct sweep_branch *br = &f->branch[b];
        br->re[i] = pt->re[b];
        br->im[i] = pt->im[b];
        br->zeta[i] = pt->zeta[b];
        br->wn[i] = pt->wn[b];
        br->name[i] = pt->name[b];
    }
    return 0;
}

/* A collecting run: every point into *out. 0, or run_stream's -1 or BUILD_MISSING (a
 * model that exists at no point) with *err. */
static int run_collect(const struct vehicle *v, const struct sweep_spec *spec, int threads,
                       int cont, struct sweep_result *out, char **err)
{
    struct collect cl;
    memset(&cl, 0, sizeof cl);
    struct sweep_result s;
    int rc = run_stream(v, spec, threads, cont, collect_point, &cl, &s, err);
    if (rc) {
        sweep_free(&cl.full);
        memset(out, 0, sizeof *out);
        return rc;
    }
    /* the summary's, with the collected arrays */
    *out = s;
    for (int b = 0; b < s.nbranch; b++) {
        struct sweep_branch *x = &out->branch[b], *y = &cl.full.branch[b];
        x->re = y->re;
        x->im = y->im;
        x->zeta = y->zeta;
        x->wn = y->wn;
        x->name = y->name;
    }
    out->value = cl.full.value;
    free(cl.full.branch);
    return 0;
}

int sweep_run(const struct vehicle *v, const struct sweep_spec *spec, struct sweep_result *out,
              char **err)
{
    return run_collect(v, spec, 1, 1, out, err) ? -1 : 0;
}

int sweep_run_threads(const struct vehicle *v, const struct sweep_spec *spec, int nthreads,
                      struct sweep_result *out, char **err)
{
    return run_collect(v, spec, nthreads, 1, out, err) ? -1 : 0;
}

void sweep_grid_free(struct sweep_grid *g)
{
    if (!g)
        return;
    free(g->v1);
    free(g->v2);
    free(g->q);
    memset(g, 0, sizeof *g);
}

int sweep_grid_run(const struct vehicle *v, const struct sweep_spec *s1, enum param_id p2,
                   double from2, double to2, int n2, int log2, const char *mode,
                   const char *quantity, struct sweep_grid *out, char **err)
{
    memset(out, 0, sizeof *out);
    if (!s1->models || s1->nmodels != 1)
        return err_set(err, "sweep: a grid is of one model (got %d)",
                       s1->models ? s1->nmodels : 0);
    if ((int)p2 < 0 || p2 >= P_COUNT)
        return err_set(err, "sweep: no such parameter");
    if (p2 == s1->param)
        return err_set(err, "sweep: a grid needs two different parameters (%s twice)",
                       param_table[p2].name);
    if (!modes_known_name(mode))
        return err_set(err, "sweep: no mode called '%s'", mode);
    struct mode probe = {0};
    double x;
    if (mode_quantity(&probe, quantity, &x))
        return err_set(err, "sweep: no quantity '%s' of a mode", quantity);
    if (n2 < 2 || s1->n < 2 || (double)s1->n * n2 > SWEEP_MAX_POINTS)
        return err_set(err, "sweep: a grid of %d x %d points is not within 2 x 2 and %d "
                            "points in all", s1->n, n2, SWEEP_MAX_POINTS);
    /* p2 checked as sweep_run checks its parameter */
    struct sweep_spec s2 = {p2, from2, to2, n2, log2, s1->models, 1};
    struct ctx chk;
    memset(&chk, 0, sizeof chk);
    if (check_spec(v, &s2, &chk, err))
        return -1;
    int n1 = s1->n;
    out->p1 = s1->param;
    out->p2 = p2;
    out->n1 = n1;
    out->n2 = n2;
    snprintf(out->model, sizeof out->model, "%s", s1->models[0]);
    snprintf(out->mode, sizeof out->mode, "%s", mode);
    snprintf(out->quantity, sizeof out->quantity, "%s", quantity);
    out->v1 = malloc(sizeof(double) * (size_t)n1);
    out->v2 = malloc(sizeof(double) * (size_t)n2);
    out->q = malloc(sizeof(double) * (size_t)n1 * (size_t)n2);
    struct vehicle *c = vehicle_clone(v);
    if (!out->v1 || !out->v2 || !out->q || !c) {
        vehicle_free(c);
        sweep_grid_free(out);
        return err_set(err, "out of memory");
    }
    sweep_values(s1->from, s1->to, n1, s1->log, out->v1);
    sweep_values(from2, to2, n2, log2, out->v2);
    int rows = 0; /* rows where the model exists somewhere */
    char *why = NULL;
    for (int j = 0; j < n2; j++) {
        struct sweep_result r;
        vehicle_set(c, p2, out->v2[j]);
        int rc = run_collect(c, s1, 1, 0, &r, err); /* a mode by its name at each point */
        if (rc == BUILD_MISSING) {
            /* a row of no model (an approximation singular along it): NAN, as a gap */
            free(why);
            why = err ? *err : NULL;
            if (err)
                *err = NULL;
            for (int i = 0; i < n1; i++)
                out->q[(size_t)j * n1 + i] = NAN;
            continue;
        }
        if (rc) {
            free(why);
            vehicle_free(c);
            sweep_grid_free(out);
            return -1;
        }
        rows++;
        for (int i = 0; i < n1; i++) {
            double *q = &out->q[(size_t)j * n1 + i];
            *q = NAN;
            for (int b = 0; b < r.nbranch; b++) {
                const struct sweep_branch *br = &r.branch[b];
                if (br->im[i] < 0 || strcmp(sweep_branch_name(&r, b, i), mode) != 0)
                    continue;
                struct mode md = {0};
                mode_metrics(CMPLX(br->re[i], br->im[i]), 0, &md.m);
                md.m.zeta = br->zeta[i]; /* with the model's zero tolerance */
                md.m.wn = br->wn[i];
                mode_quantity(&md, quantity, q);
                break;
            }
        }
        sweep_free(&r);
    }
    vehicle_free(c);
    if (!rows) {
        sweep_grid_free(out);
        if (err)
            *err = why;
        else
            free(why);
        return -1;
    }
    free(why);
    return 0;
}
