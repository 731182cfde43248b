/* test_adiff.c - the analysis diff (core/analysis_diff.c) between two analyses of the
 * shipped vehicles: a mode that moves (bizjet, Nr x 1.5) and the models that do not; a
 * pair that splits and two real roots that merge (bizjet, Nr -5, both ways); models that
 * appear and go (a v-form state space given V; the linearized lon6 and lat6 in a turn,
 * with and without the linearized models); an edit's reach (full, only the literal
 * approximations, none); diff's followed modes; the screen's changed-metric test. */
#define TESTUTIL_VEHICLES
#include "core/analysis.h"
#include "core/analysis_diff.h"
#include "io/vehfile.h"
#include "testutil.h"

#include <string.h>

/* A vehicle as loaded (v0, its analysis an0) and edited (v1, an1), all allocated. */
struct pair {
    struct vehicle *v0, *v1;
    struct analysis *an0, *an1;
};

/* The vehicle file rel (in the source tree) as loaded, and with parameter id set to x. */
static struct pair edited(const char *rel, enum param_id id, double x)
{
    struct pair p = {0};
    p.an0 = calloc(1, sizeof *p.an0);
    p.an1 = calloc(1, sizeof *p.an1);
    ck_assert_ptr_nonnull(p.an0);
    ck_assert_ptr_nonnull(p.an1);
    p.v0 = load_veh(rel, p.an0);
    p.v1 = vehicle_clone(p.v0);
    ck_assert_ptr_nonnull(p.v1);
    vehicle_set(p.v1, id, x);
    ck_assert_int_eq(analysis_build(p.v1, p.an1, NULL), 0);
    return p;
}

static void pair_free(struct pair *p)
{
    vehicle_free(p->v0);
    vehicle_free(p->v1);
    free(p->an0);
    free(p->an1);
}

static struct analysis_diff *diff_of(const struct analysis *old, const struct analysis *an,
                                     int lin)
{
    struct analysis_diff *d = malloc(sizeof *d);
    ck_assert_ptr_nonnull(d);
    ck_assert_int_eq(analysis_diff_modes(old, an, lin, d), 0);
    return d;
}

/* The mode called name of model in an (failing the test when there is none). */
static const struct mode *mode_of(const struct analysis *an, const char *model, const char *name)
{
    int k = analysis_find(an, model);
    ck_assert_int_ge(k, 0);
    const struct mode *m = modes_find(&an->modes[k], name);
    ck_assert_msg(m != NULL, "%s has no mode %s", model, name);
    return m;
}

/* How many entries of d are of model (of the new analysis an). */
static int entries_of(const struct analysis_diff *d, const struct analysis *an, const char *model)
{
    int n = 0;
    for (int i = 0; i < d->n; i++)
        n += strcmp(an->model[d->mode[i].model].name, model) == 0;
    return n;
}

/* Whether model name is among the n models ks of an. */
static int has_model(const struct analysis *an, const int *ks, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(an->model[ks[i]].name, name) == 0)
            return 1;
    return 0;
}

START_TEST(a_mode_moves)
{
    struct pair p = edited("vehicles/bizjet.veh", P_NR, 0);
    vehicle_set(p.v1, P_NR, 1.5 * vehicle_get(p.v0, P_NR));
    ck_assert_int_eq(analysis_build(p.v1, p.an1, NULL), 0);
    struct analysis_diff *d = diff_of(p.an0, p.an1, 1);
    const struct mode *was = mode_of(p.an0, "lat", "dutch_roll");
    const struct mode *now = mode_of(p.an1, "lat", "dutch_roll");
    ck_assert(was->m.zeta != now->m.zeta); /* it did move */
    int found = 0;
    for (int i = 0; i < d->n; i++) {
        const struct adiff_mode *e = &d->mode[i];
        const char *model = p.an1->model[e->model].name;
        /* every entry is a root that moved, of a model with its flags */
        ck_assert_int_eq(e->full, analysis_parent(p.an1, e->model) < 0);
        ck_assert_int_eq(e->linear, 0);
        ck_assert_int_eq(e->kind, ADIFF_MOVED);
        ck_assert_ptr_null(e->from[1]);
        ck_assert_ptr_null(e->to[1]);
        ck_assert(analysis_diff_mode_moved(e->from[0], e->to[0]) ||
                  strcmp(e->from[0]->name, e->to[0]->name) != 0);
        if (strcmp(model, "lat") == 0 && strcmp(e->to[0]->name, "dutch_roll") == 0) {
            found++;
            ck_assert_ptr_eq(e->from[0], was); /* pointers into the two analyses */
            ck_assert_ptr_eq(e->to[0], now);
        }
    }
    ck_assert_int_eq(found, 1);
    /* the longitudinal models do not depend on Nr: nothing of theirs moved */
    ck_assert_int_eq(entries_of(d, p.an1, "lon"), 0);
    ck_assert_int_eq(entries_of(d, p.an1, "sp"), 0);
    ck_assert_int_eq(entries_of(d, p.an1, "ph"), 0);
    ck_assert_int_ge(entries_of(d, p.an1, "dr"), 1); /* the Dutch-roll approximation did */
    ck_assert_int_eq(d->nadded, 0);
    ck_assert_int_eq(d->nremoved, 0);
    const char *names[2 * ANALYSIS_MAX_MODELS];
    int n = -1;
    ck_assert_int_eq(analysis_diff_reach(p.an0, p.an1, names, 2 * ANALYSIS_MAX_MODELS, &n),
                     ADIFF_REACH_FULL);
    /* an analysis against itself: nothing */
    struct analysis_diff *same = diff_of(p.an0, p.an0, 1);
    ck_assert_int_eq(same->n, 0);
    ck_assert_int_eq(same->nadded + same->nremoved, 0);
    ck_assert_int_eq(analysis_diff_reach(p.an0, p.an0, names, 2 * ANALYSIS_MAX_MODELS, &n),
                     ADIFF_REACH_NONE);
    ck_assert_int_eq(n, 0);
    free(same);
    free(d);
    pair_free(&p);
}
END_TEST

/* The one entry of kind of model lat in d, failing the test when there is not exactly one. */
static const struct adiff_mode *lat_entry(const struct analysis_diff *d, const struct analysis *an,
                                          enum adiff_kind kind)
{
    const struct adiff_mode *r = NULL;
    for (int i = 0; i < d->n; i++)
        if (d->mode[i].kind == kind && strcmp(an->model[d->mode[i].model].name, "lat") == 0) {
            ck_assert_msg(r == NULL, "two entries of kind %d", (int)kind);
            r = &d->mode[i];
        }
    ck_assert_msg(r != NULL, "no entry of kind %d", (int)kind);
    return r;
}

START_TEST(a_pair_splits_two_roots_merge)
{
    /* Nr -5: the Dutch roll splits into two real roots while the roll and spiral couple
     * (tests/golden/edit-track.spl) */
    struct pair p = edited("vehicles/bizjet.veh", P_NR, -5);
    struct analysis_diff *d = diff_of(p.an0, p.an1, 1);
    const struct adiff_mode *s = lat_entry(d, p.an1, ADIFF_SPLIT);
    ck_assert_ptr_eq(s->from[0], mode_of(p.an0, "lat", "dutch_roll"));
    ck_assert_ptr_null(s->from[1]);
    ck_assert_ptr_eq(s->to[0], mode_of(p.an1, "lat", "dutch_roll_fast"));
    ck_assert_ptr_eq(s->to[1], mode_of(p.an1, "lat", "dutch_roll_slow"));
    ck_assert_int_eq(s->full, 1);
    const struct adiff_mode *m = lat_entry(d, p.an1, ADIFF_MERGE);
    ck_assert_ptr_eq(m->from[0], mode_of(p.an0, "lat", "roll"));
    ck_assert_ptr_eq(m->from[1], mode_of(p.an0, "lat", "spiral"));
    ck_assert_ptr_eq(m->to[0], mode_of(p.an1, "lat", "roll_spiral"));
    ck_assert_ptr_null(m->to[1]);
    ck_assert(m->to[0]->oscillatory);
    ck_assert_int_eq(entries_of(d, p.an1, "lat"), 2); /* and nothing else of lat */
    ck_assert(s < m); /* in the new modes' order: the split's first root comes first */
    free(d);
    /* and back (undo): the two real roots merge, the pair splits */
    d = diff_of(p.an1, p.an0, 1);
    m = lat_entry(d, p.an0, ADIFF_MERGE);
    ck_assert_ptr_eq(m->from[0], mode_of(p.an1, "lat", "dutch_roll_fast"));
    ck_assert_ptr_eq(m->from[1], mode_of(p.an1, "lat", "dutch_roll_slow"));
    ck_assert_ptr_eq(m->to[0], mode_of(p.an0, "lat", "dutch_roll"));
    s = lat_entry(d, p.an0, ADIFF_SPLIT);
    ck_assert_ptr_eq(s->from[0], mode_of(p.an1, "lat", "roll_spiral"));
    ck_assert_ptr_eq(s->to[0], mode_of(p.an0, "lat", "roll"));
    ck_assert_ptr_eq(s->to[1], mode_of(p.an0, "lat", "spiral"));
    ck_assert_int_eq(entries_of(d, p.an0, "lat"), 2);
    free(d);
    /* diff's view: every old mode followed, in the old modes' order, a split as two */
    int klo = analysis_find(p.an0, "lat"), kln = analysis_find(p.an1, "lat");
    struct adiff_pair pr[2 * MODEL_MAX_N];
    int np = 0;
    char *err = NULL;
    ck_assert_int_eq(analysis_diff_follow(p.an0, klo, p.an1, kln, pr, &np, &err), 0);
    ck_assert_int_eq(np, p.an0->modes[klo].n + 1);
    int dr = 0, rs = 0;
    for (int i = 0; i < np; i++) {
        if (i > 0)
            ck_assert(pr[i].from >= pr[i - 1].from); /* the old modes' order */
        if (strcmp(pr[i].from->name, "dutch_roll") == 0)
            dr += !pr[i].to->oscillatory;
        if (strcmp(pr[i].to->name, "roll_spiral") == 0)
            rs++;
    }
    ck_assert_int_eq(dr, 2);
    ck_assert_int_eq(rs, 2);
    pair_free(&p);
}
END_TEST

START_TEST(models_appear_and_go)
{
    /* a v-form state space: g/V needs V, so spiral_cl and rsq come with it */
    struct pair p = edited("tests/data/vform.veh", P_V, 100);
    ck_assert_int_lt(analysis_find(p.an0, "rsq"), 0);
    struct analysis_diff *d = diff_of(p.an0, p.an1, 1);
    ck_assert_int_eq(d->nadded, 2);
    ck_assert(has_model(p.an1, d->added, d->nadded, "spiral_cl"));
    ck_assert(has_model(p.an1, d->added, d->nadded, "rsq"));
    ck_assert_int_eq(d->nremoved, 0);
    free(d);
    d = diff_of(p.an1, p.an0, 1); /* undo: they go */
    ck_assert_int_eq(d->nadded, 0);
    ck_assert_int_eq(d->nremoved, 2);
    ck_assert(has_model(p.an1, d->removed, d->nremoved, "spiral_cl"));
    ck_assert(has_model(p.an1, d->removed, d->nremoved, "rsq"));
    free(d);
    pair_free(&p);
    /* a turn: lon6 and lat6 go (full12 couples the axes); they count only with lin */
    p = edited("tests/data/coef6.veh", P_TRIM_TURN, 10);
    ck_assert_int_ge(analysis_find(p.an0, "lat6"), 0);
    d = diff_of(p.an0, p.an1, 1);
    ck_assert(has_model(p.an0, d->removed, d->nremoved, "lon6"));
    ck_assert(has_model(p.an0, d->removed, d->nremoved, "lat6"));
    ck_assert(!has_model(p.an0, d->removed, d->nremoved, "full12"));
    for (int i = 0; i < d->n; i++)
        ck_assert_int_eq(d->mode[i].linear, p.an1->linear[d->mode[i].model]);
    int nlin = 0;
    for (int i = 0; i < d->n; i++)
        nlin += d->mode[i].linear;
    ck_assert_int_gt(nlin, 0); /* full12's modes moved */
    free(d);
    d = diff_of(p.an0, p.an1, 0);
    ck_assert(!has_model(p.an0, d->removed, d->nremoved, "lon6"));
    ck_assert(!has_model(p.an0, d->removed, d->nremoved, "lat6"));
    for (int i = 0; i < d->n; i++)
        ck_assert_int_eq(d->mode[i].linear, 0);
    free(d);
    pair_free(&p);
}
END_TEST

START_TEST(reach_of_an_edit)
{
    /* fixed state spaces: V moves only the literal approximations (g/V) */
    struct pair p = edited("vehicles/b747.veh", P_V, 500);
    const char *names[2 * ANALYSIS_MAX_MODELS];
    int n = 0;
    ck_assert_int_eq(analysis_diff_reach(p.an0, p.an1, names, 2 * ANALYSIS_MAX_MODELS, &n),
                     ADIFF_REACH_LITERAL);
    ck_assert_int_eq(n, 2);
    ck_assert_str_eq(names[0], "spiral_cl");
    ck_assert_str_eq(names[1], "rsq");
    /* the names are cut at max */
    ck_assert_int_eq(analysis_diff_reach(p.an0, p.an1, names, 1, &n), ADIFF_REACH_LITERAL);
    ck_assert_int_eq(n, 1);
    pair_free(&p);
    /* a model that appears is reached too */
    p = edited("tests/data/vform.veh", P_V, 100);
    ck_assert_int_eq(analysis_diff_reach(p.an0, p.an1, names, 2 * ANALYSIS_MAX_MODELS, &n),
                     ADIFF_REACH_LITERAL);
    ck_assert_int_eq(n, 2);
    pair_free(&p);
}
END_TEST

START_TEST(metric_changed)
{
    struct pair p = edited("vehicles/bizjet.veh", P_NR, -0.2);
    const struct mode *was = mode_of(p.an0, "lat", "dutch_roll");
    const struct mode *now = mode_of(p.an1, "lat", "dutch_roll");
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "dutch_roll", now->m.zeta, 0), 1);
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "dutch_roll", was->m.zeta, 0), 0);
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "dutch_roll", was->m.wn, 1), 0);
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "dutch_roll",
                                                  was->m.wn * (1 + 1e-11), 1), 1);
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "dutch_roll",
                                                  was->m.wn * (1 + 1e-13), 1), 0);
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "dutch_roll", was->m.re, 2), 0);
    /* a mode the old model lacks has changed; a model it lacks has not */
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "lat", "roll_spiral", 0.5, 0), 1);
    ck_assert_int_eq(analysis_diff_metric_changed(p.an0, "nosuch", "dutch_roll", 0.5, 0), 0);
    pair_free(&p);
}
END_TEST

START_TEST(mode_moved_threshold)
{
    struct mode a = {.oscillatory = 1, .m = {.zeta = 0.1, .wn = 2}};
    struct mode b = a;
    ck_assert_int_eq(analysis_diff_mode_moved(&a, &b), 0);
    b.m.wn = 2 * (1 + 2e-9);
    ck_assert_int_eq(analysis_diff_mode_moved(&a, &b), 1);
    b.m.wn = 2 * (1 + 0.5e-9);
    ck_assert_int_eq(analysis_diff_mode_moved(&a, &b), 0);
    b = a;
    b.m.zeta = 0.1 * (1 + 2e-9);
    ck_assert_int_eq(analysis_diff_mode_moved(&a, &b), 1);
    b.m.zeta = NAN; /* not finite: unmoved by zeta */
    ck_assert_int_eq(analysis_diff_mode_moved(&a, &b), 0);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("analysis_diff");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, a_mode_moves);
    tcase_add_test(tc, a_pair_splits_two_roots_merge);
    tcase_add_test(tc, models_appear_and_go);
    tcase_add_test(tc, reach_of_an_edit);
    tcase_add_test(tc, metric_changed);
    tcase_add_test(tc, mode_moved_threshold);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
