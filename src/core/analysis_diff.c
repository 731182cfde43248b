/* analysis_diff.c - the changes from one analysis to another: moved, split and merged
 * modes followed by continuity, models that came and went, an edit's reach. Pure
 * computation: no terminal, no files, no text. */
#include "config.h"

#include "core/analysis_diff.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int analysis_diff_mode_moved(const struct mode *was, const struct mode *now)
{
    double dz = fabs(now->m.zeta - was->m.zeta), dw = fabs(now->m.wn - was->m.wn);
    int zmoved = isfinite(dz) ? dz > 1e-9 * fmax(fabs(was->m.zeta), 1e-12) : 0;
    int wmoved = dw > 1e-9 * fmax(was->m.wn, 1e-12);
    return zmoved || wmoved;
}

/* Appends an entry for model k of the new analysis to d (room is never short: each new
 * mode gives at most one entry). */
static void add_entry(struct analysis_diff *d, enum adiff_kind kind, int k, int full,
                      int linear, const struct mode *f0, const struct mode *f1,
                      const struct mode *t0, const struct mode *t1)
{
    if (d->n >= ADIFF_MAX_MODES)
        return;
    d->mode[d->n++] = (struct adiff_mode){
        .kind = kind, .model = k, .full = full, .linear = linear,
        .from = {f0, f1}, .to = {t0, t1},
    };
}

/* A mode o followed to m of the same kind: an entry when it moved or was renamed. */
static void add_moved(struct analysis_diff *d, int k, int full, int linear,
                      const struct mode *o, const struct mode *m)
{
    if (strcmp(o->name, m->name) != 0 || analysis_diff_mode_moved(o, m))
        add_entry(d, ADIFF_MOVED, k, full, linear, o, NULL, m, NULL);
}

/* The changes of model ko of old into model k of an. Returns 0 or NUM_ENOMEM. */
static int diff_model(struct analysis_diff *d, const struct analysis *old, int ko,
                      const struct analysis *an, int k, int full, int linear)
{
    const struct model *mo = &old->model[ko], *mn = &an->model[k];
    const struct modes *ms_old = &old->modes[ko], *ms = &an->modes[k];
    if (mo->n == mn->n && memcmp(mo->a, mn->a, sizeof mo->a[0] * (size_t)(mo->n * mo->n)) == 0)
        return 0; /* the same state matrix: the same roots, nothing moved (and nothing to track) */
    struct mode_track tr;
    char *err = NULL;
    int st = track_modes(mo, ms_old, mn, ms, &tr, &err);
    free(err);
    if (st == NUM_ENOMEM)
        return NUM_ENOMEM;
    if (st) {
        /* models of other states (cannot follow the roots): by name */
        for (int i = 0; i < ms->n; i++) {
            const struct mode *o = modes_find(ms_old, ms->mode[i].name);
            if (o && o->oscillatory == ms->mode[i].oscillatory)
                add_moved(d, k, full, linear, o, &ms->mode[i]);
        }
        return 0;
    }
    for (int i = 0; i < ms->n; i++) {
        int from[MODEL_MAX_N], nf = 0, split = -1;
        for (int j = 0; j < tr.n; j++)
            if (tr.to[j][0] == i || tr.to[j][1] == i)
                from[nf++] = j;
        if (nf == 1 && tr.to[from[0]][1] >= 0)
            split = from[0];
        if (split >= 0) {
            /* one entry, at the first of its two real roots */
            int j = tr.to[split][0] == i ? tr.to[split][1] : tr.to[split][0];
            if (j > i)
                add_entry(d, ADIFF_SPLIT, k, full, linear, &ms_old->mode[split], NULL,
                          &ms->mode[i], &ms->mode[j]);
        } else if (nf == 2) {
            add_entry(d, ADIFF_MERGE, k, full, linear, &ms_old->mode[from[0]],
                      &ms_old->mode[from[1]], &ms->mode[i], NULL);
        } else if (nf == 1) {
            add_moved(d, k, full, linear, &ms_old->mode[from[0]], &ms->mode[i]);
        }
    }
    return 0;
}

int analysis_diff_modes(const struct analysis *old, const struct analysis *an, int lin,
                        struct analysis_diff *d)
{
    d->n = d->nadded = d->nremoved = 0;
    int rc = 0;
    for (int k = 0; k < an->n; k++) {
        if (an->linear[k] && !lin)
            continue;
        int ko = analysis_find(old, an->model[k].name);
        if (ko >= 0 && diff_model(d, old, ko, an, k, analysis_parent(an, k) < 0 && !an->linear[k],
                                  an->linear[k]))
            rc = NUM_ENOMEM; /* the other models' changes still go in */
    }
    for (int k = 0; k < an->n; k++)
        if (analysis_find(old, an->model[k].name) < 0 && !(an->linear[k] && !lin))
            d->added[d->nadded++] = k;
    for (int k = 0; k < old->n; k++)
        if (analysis_find(an, old->model[k].name) < 0 && !(old->linear[k] && !lin))
            d->removed[d->nremoved++] = k;
    return rc;
}

/* Whether model a (of one analysis) and model b (of another) have the same matrices. */
static int same_model(const struct model *a, const struct model *b)
{
    if (a->n != b->n || a->m != b->m)
        return 0;
    for (int i = 0; i < a->n * a->n; i++)
        if (a->a[i] != b->a[i])
            return 0;
    for (int i = 0; i < a->n * a->m; i++)
        if (a->b[i] != b->b[i])
            return 0;
    return 1;
}

enum adiff_reach analysis_diff_reach(const struct analysis *old, const struct analysis *an,
                                     const char **names, int max, int *n)
{
    enum adiff_reach r = ADIFF_REACH_NONE;
    *n = 0;
    int lin = !old->lin_pending && !an->lin_pending; /* both have the linearized models */
    for (int pass = 0; pass < 2; pass++) {
        const struct analysis *x = pass ? old : an, *y = pass ? an : old;
        for (int k = 0; k < x->n; k++) {
            if (x->linear[k] && !lin)
                continue;
            int ky = analysis_find(y, x->model[k].name);
            if (ky >= 0 && (pass || same_model(&x->model[k], &y->model[ky])))
                continue;
            if (x->parent[k][0] == 0)
                return ADIFF_REACH_FULL;
            r = ADIFF_REACH_LITERAL;
            if (*n < max)
                names[(*n)++] = x->model[k].name;
        }
    }
    return r;
}

int analysis_diff_follow(const struct analysis *old, int ko, const struct analysis *an, int k,
                         struct adiff_pair *pairs, int *n, char **err)
{
    struct mode_track mt;
    *n = 0;
    int st = track_modes(&old->model[ko], &old->modes[ko], &an->model[k], &an->modes[k], &mt,
                         err);
    if (st)
        return st;
    for (int i = 0; i < mt.n; i++)
        for (int j = 0; j < 2; j++)
            if (mt.to[i][j] >= 0)
                pairs[(*n)++] = (struct adiff_pair){&old->modes[ko].mode[i],
                                                    &an->modes[k].mode[mt.to[i][j]]};
    return 0;
}

int analysis_diff_metric_changed(const struct analysis *prev, const char *model,
                                 const char *mode, double now, int which)
{
    int k = analysis_find(prev, model);
    if (k < 0)
        return 0;
    const struct mode *m = modes_find(&prev->modes[k], mode);
    if (!m)
        return 1;
    double old = which == 0 ? m->m.zeta : which == 1 ? m->m.wn : m->m.re;
    if (isnan(old) && isnan(now))
        return 0;
    return !(fabs(old - now) <= 1e-12 * fmax(fabs(old), 1e-12));
}
