/* test_sweep.c - sweeps of the business jet through the roll-spiral
 * coalescence and the Dutch-roll split (Nr down to -5), branches continuous and named after
 * one mode each, events where an independent count of real roots changes, the vehicle left
 * as it was, limits and errors, cancellation. */
#include "base/interrupt.h"
#include "core/sweep.h"
#include "io/vehfile.h"
#include "num/linalg.h"
#include "testutil.h"

#include <complex.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

static struct vehicle *load(const char *rel)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath(rel), &v, NULL, NULL, &e) == 0, "%s: %s", rel, e.msg);
    return v;
}

/* The number of real roots of the lat model of v with parameter id at x (no tracking:
 * an oracle independent of the sweep). */
static int real_roots_at(const struct vehicle *v0, enum param_id id, double x)
{
    struct vehicle *v = vehicle_clone(v0);
    vehicle_set(v, id, x);
    static struct analysis an;
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(an.model[0].a, 4, 0, &e, NULL), 0);
    int nr = 0;
    for (int j = 0; j < 4; j++)
        nr += cimag(e.lambda[j]) == 0;
    num_eig_free(&e);
    vehicle_free(v);
    return nr;
}

/* Whether every name of branch b lies in the NULL-terminated list ok. */
static int names_within(const struct sweep_result *r, int b, const char *const *ok)
{
    for (int i = 0; i < r->n; i++) {
        const char *nm = sweep_branch_name(r, b, i), *const *k;
        for (k = ok; *k && strcmp(*k, nm) != 0; k++)
            ;
        if (!*k)
            return 0;
    }
    return 1;
}

/* The Nr sweep -0.1079 -> -5 of the bizjet: roll and spiral coalesce into a roll_spiral
 * pair near Nr = -2.28, the Dutch roll splits near -3.17. Each branch keeps to one mode,
 * steps are small, and the events sit where the count of real roots changes. */
START_TEST(nr_sweep_through_split_and_coalescence)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    double nr0 = vehicle_get(v, P_NR);
    const char *lat[] = {"lat"};
    struct sweep_spec spec = {P_NR, -0.1079, -5, 400, 0, lat, 1};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_msg(sweep_run(v, &spec, &r, &err) == 0, "%s", err);
    ck_assert_double_eq(vehicle_get(v, P_NR), nr0); /* the vehicle as it was */
    ck_assert_int_eq(r.nbranch, 4);
    ck_assert_int_eq(r.n, 400);
    ck_assert_double_eq(r.value[0], -0.1079);
    ck_assert_double_eq(r.value[399], -5);
    static const char *const dr[] = {"dutch_roll", "dutch_roll_fast", "dutch_roll_slow", NULL};
    static const char *const roll[] = {"roll", "roll_spiral", NULL};
    static const char *const spiral[] = {"spiral", "roll_spiral", NULL};
    int ndr = 0, nroll = 0, nspiral = 0;
    for (int b = 0; b < 4; b++) {
        const char *n0 = sweep_branch_name(&r, b, 0);
        if (strcmp(n0, "dutch_roll") == 0) {
            ndr++;
            ck_assert_msg(names_within(&r, b, dr), "branch %d leaves the Dutch roll", b);
        } else if (strcmp(n0, "roll") == 0) {
            nroll++;
            ck_assert_msg(names_within(&r, b, roll), "branch %d leaves the roll", b);
        } else {
            ck_assert_str_eq(n0, "spiral");
            nspiral++;
            ck_assert_msg(names_within(&r, b, spiral), "branch %d leaves the spiral", b);
        }
        /* no jump: the step is 0.0123 in Nr; the roots move by less than 0.1 per step
         * except at the two double roots, where they move as the square root of the
         * distance (0.25 at most here); the modes lie more than 0.3 apart elsewhere */
        for (int i = 1; i < r.n; i++) {
            double d = cabs(CMPLX(r.branch[b].re[i] - r.branch[b].re[i - 1],
                                  r.branch[b].im[i] - r.branch[b].im[i - 1]));
            ck_assert_msg(d < 0.25, "branch %d jumps by %g at Nr = %g", b, d, r.value[i]);
        }
    }
    ck_assert_int_eq(ndr, 2);
    ck_assert_int_eq(nroll, 1);
    ck_assert_int_eq(nspiral, 1);
    /* the ends: a split Dutch roll and a roll_spiral pair */
    for (int b = 0; b < 4; b++) {
        const char *nm = sweep_branch_name(&r, b, r.n - 1);
        ck_assert(strncmp(nm, "dutch_roll_", 11) == 0 || strcmp(nm, "roll_spiral") == 0);
        if (strcmp(nm, "roll_spiral") == 0)
            ck_assert(r.branch[b].im[r.n - 1] != 0);
        else
            ck_assert(r.branch[b].im[r.n - 1] == 0);
    }
    /* four character events: two branches each at the coalescence and at the split */
    int nchar = 0;
    for (int q = 0; q < r.nevent; q++) {
        const struct sweep_event *ev = &r.event[q];
        if (ev->kind != SWEEP_EV_CHARACTER)
            continue;
        nchar++;
        ck_assert(ev->value < r.value[ev->point - 1] && ev->value > r.value[ev->point]);
        /* the oracle: the number of real roots changes across the value */
        double h = 1e-6;
        int above = real_roots_at(v, P_NR, ev->value + h);
        ck_assert_msg(above != real_roots_at(v, P_NR, ev->value - h), "no change of character at Nr = %.10g", ev->value);
        const char *to = r.names[ev->to_name];
        if (ev->to_complex)
            ck_assert_str_eq(to, "roll_spiral");
        else
            ck_assert(strncmp(to, "dutch_roll_", 11) == 0);
    }
    ck_assert_int_eq(nchar, 4);
    sweep_free(&r);
    vehicle_free(v);
}
END_TEST

/* A finer sweep follows the same roots: at the shared values the branches agree. */
START_TEST(finer_sweep_same_branches)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *lat[] = {"lat"};
    struct sweep_spec a = {P_NR, -0.1079, -5, 21, 0, lat, 1}, b = a;
    b.n = 2001;
    struct sweep_result ra, rb;
    ck_assert_int_eq(sweep_run(v, &a, &ra, NULL), 0);
    ck_assert_int_eq(sweep_run(v, &b, &rb, NULL), 0);
    for (int i = 0; i < ra.n; i++)
        for (int k = 0; k < 4; k++) {
            assert_near(ra.value[i], rb.value[100 * i], 1e-12);
            assert_near(ra.branch[k].re[i], rb.branch[k].re[100 * i], 1e-9);
            assert_near(ra.branch[k].im[i], rb.branch[k].im[100 * i], 1e-9);
        }
    sweep_free(&ra);
    sweep_free(&rb);
    vehicle_free(v);
}
END_TEST

/* Every model swept (the approximations through the whole analysis), log spacing of V;
 * the metrics agree with the roots. */
START_TEST(all_models_log_spacing)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    struct sweep_spec spec = {P_V, 60, 240, 9, 1, NULL, 0};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_msg(sweep_run(v, &spec, &r, &err) == 0, "%s", err);
    ck_assert_int_gt(r.nmodel, 5);
    ck_assert_str_eq(r.model[0], "lat");
    assert_near(r.value[4], 120, 1e-9); /* the geometric mean */
    for (int b = 0; b < r.nbranch; b++)
        for (int i = 0; i < r.n; i++) {
            double re = r.branch[b].re[i], im = r.branch[b].im[i];
            assert_near(r.branch[b].wn[i], hypot(re, im), 1e-12);
            if (r.branch[b].wn[i] > 1e-9)
                assert_near(r.branch[b].zeta[i], -re / hypot(re, im), 1e-12);
        }
    sweep_free(&r);
    vehicle_free(v);
}
END_TEST

/* Refused with the limit or the reason named, *out zeroed. */
START_TEST(sweep_errors)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    struct sweep_spec spec = {P_NBETA, 0.5, 3, SWEEP_MAX_POINTS + 1, 0, NULL, 0};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "1000000"));
    free(err);
    err = NULL;
    spec.n = 1;
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    free(err);
    err = NULL;
    spec.n = SWEEP_MAX_POINTS; /* all the bizjet's models: too many samples */
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "samples"));
    ck_assert_ptr_null(r.branch);
    free(err);
    err = NULL;
    spec = (struct sweep_spec){P_NBETA, -1, 3, 10, 1, NULL, 0};
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "log"));
    free(err);
    err = NULL;
    spec = (struct sweep_spec){P_V, -1, 3, 10, 0, NULL, 0};
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "positive"));
    free(err);
    err = NULL;
    spec = (struct sweep_spec){P_CNBETA, 0.1, 0.2, 10, 0, NULL, 0};
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "does not apply"));
    free(err);
    err = NULL;
    const char *bad[] = {"nosuch"};
    spec = (struct sweep_spec){P_NBETA, 0.5, 3, 10, 0, bad, 1};
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "nosuch"));
    free(err);
    err = NULL;
    /* cancelled: the flag is checked per point */
    const char *lat[] = {"lat"};
    spec = (struct sweep_spec){P_NBETA, 0.5, 3, 1000, 0, lat, 1};
    core_interrupt = 1;
    ck_assert_int_eq(sweep_run(v, &spec, &r, &err), -1);
    core_interrupt = 0;
    ck_assert_str_eq(err, "interrupted");
    free(err);
    vehicle_free(v);
}
END_TEST

/* The names carried between namings are the names modes_identify gives at each point:
 * the oracle names every point of the Nr sweep on its own, each branch's root found as the
 * nearest root of a mode. */
START_TEST(names_at_every_point_as_modes_identify)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *lat[] = {"lat"};
    struct sweep_spec spec = {P_NR, -0.1079, -5, 300, 0, lat, 1};
    struct sweep_result r;
    ck_assert_int_eq(sweep_run(v, &spec, &r, NULL), 0);
    struct vehicle *c = vehicle_clone(v);
    static struct analysis an;
    for (int i = 0; i < r.n; i++) {
        vehicle_set(c, P_NR, r.value[i]);
        ck_assert_int_eq(analysis_build(c, &an, NULL), 0);
        const struct modes *ms = &an.modes[0];
        for (int b = 0; b < r.nbranch; b++) {
            double complex l = CMPLX(r.branch[b].re[i], fabs(r.branch[b].im[i]));
            int best = 0;
            for (int m = 1; m < ms->n; m++)
                if (cabs(ms->mode[m].lambda - l) < cabs(ms->mode[best].lambda - l))
                    best = m;
            ck_assert_msg(strcmp(ms->mode[best].name, sweep_branch_name(&r, b, i)) == 0,
                          "Nr = %g branch %d: %s, modes_identify %s", r.value[i], b,
                          sweep_branch_name(&r, b, i), ms->mode[best].name);
        }
    }
    vehicle_free(c);
    sweep_free(&r);
    vehicle_free(v);
}
END_TEST

/* The two-parameter grid: Dutch-roll zeta over Nbeta x Nr against modes_identify at each
 * grid point; NAN where the Dutch roll has split (no mode of that name); refusals. */
START_TEST(grid_of_dutch_roll_damping)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *lat[] = {"lat"};
    struct sweep_spec s1 = {P_NBETA, 0.5, 3, 6, 0, lat, 1};
    struct sweep_grid g;
    char *err = NULL;
    ck_assert_msg(sweep_grid_run(v, &s1, P_NR, -0.1, -5, 5, 0, "dutch_roll", "zeta", &g, &err) ==
                      0,
                  "%s", err);
    ck_assert_double_eq(vehicle_get(v, P_NR), -0.1079);
    struct vehicle *c = vehicle_clone(v);
    static struct analysis an;
    int nan = 0;
    for (int j = 0; j < g.n2; j++)
        for (int i = 0; i < g.n1; i++) {
            vehicle_set(c, P_NBETA, g.v1[i]);
            vehicle_set(c, P_NR, g.v2[j]);
            ck_assert_int_eq(analysis_build(c, &an, NULL), 0);
            const struct mode *md = modes_find(&an.modes[0], "dutch_roll");
            double q = g.q[j * g.n1 + i];
            if (!md) {
                ck_assert(isnan(q));
                nan++;
            } else {
                assert_near(q, md->m.zeta, 1e-9);
            }
        }
    ck_assert_int_gt(nan, 0); /* Nr = -5 with weak Nbeta splits it */
    sweep_grid_free(&g);
    ck_assert_int_eq(sweep_grid_run(v, &s1, P_NBETA, 1, 2, 5, 0, "dutch_roll", "zeta", &g, &err),
                     -1);
    free(err);
    err = NULL;
    ck_assert_int_eq(sweep_grid_run(v, &s1, P_NR, -1, -2, 5, 0, "dutch_roll", "nosuch", &g, &err),
                     -1);
    free(err);
    err = NULL;
    ck_assert_int_eq(sweep_grid_run(v, &s1, P_NR, -1, -2, SWEEP_MAX_POINTS, 0, "dutch_roll",
                                    "zeta", &g, &err),
                     -1);
    ck_assert_ptr_nonnull(strstr(err, "1000000"));
    ck_assert_ptr_null(g.q);
    free(err);
    vehicle_free(c);
    vehicle_free(v);
}
END_TEST

/* sweep_run_threads on two threads gives what sweep_run gives: every value, every branch
 * (re, im, zeta, wn exactly: the same matrices solved the same way), the same names and the
 * same events, over the bizjet's Nr sweep through the coalescence and the split with the
 * seam between them, and over every model; an interrupted one fails as sweep_run does. */
START_TEST(two_threads_same_as_one)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    for (int all = 0; all < 2; all++) {
        const char *lat[] = {"lat"};
        struct sweep_spec spec = {P_NR, -0.1079, -5, SWEEP_THREAD_MIN + 1001, 0,
                                  all ? NULL : lat, all ? 0 : 1};
        struct sweep_result a, b;
        char *err = NULL;
        ck_assert_msg(sweep_run(v, &spec, &a, &err) == 0, "%s", err);
        ck_assert_msg(sweep_run_threads(v, &spec, 2, &b, &err) == 0, "%s", err);
        ck_assert_int_eq(a.n, b.n);
        ck_assert_int_eq(a.nbranch, b.nbranch);
        ck_assert_int_eq(a.nmodel, b.nmodel);
        for (int i = 0; i < a.n; i++)
            ck_assert(a.value[i] == b.value[i]);
        int names_differ = 0;
        for (int k = 0; k < a.nbranch; k++) {
            const struct sweep_branch *x = &a.branch[k], *y = &b.branch[k];
            ck_assert_int_eq(x->model, y->model);
            for (int i = 0; i < a.n; i++) {
                ck_assert_msg(x->re[i] == y->re[i] && x->im[i] == y->im[i],
                              "branch %d point %d: %g%+gj against %g%+gj", k, i, x->re[i],
                              x->im[i], y->re[i], y->im[i]);
                ck_assert(x->wn[i] == y->wn[i]);
                ck_assert(x->zeta[i] == y->zeta[i] || (isnan(x->zeta[i]) && isnan(y->zeta[i])));
                names_differ += strcmp(sweep_branch_name(&a, k, i), sweep_branch_name(&b, k, i)) != 0;
            }
        }
        ck_assert_int_eq(names_differ, 0);
        ck_assert_int_eq(a.nevent, b.nevent);
        for (int q = 0; q < a.nevent; q++) {
            ck_assert_int_eq(a.event[q].kind, b.event[q].kind);
            ck_assert_int_eq(a.event[q].branch, b.event[q].branch);
            ck_assert_int_eq(a.event[q].point, b.event[q].point);
            ck_assert(a.event[q].value == b.event[q].value);
            ck_assert_str_eq(a.names[a.event[q].to_name], b.names[b.event[q].to_name]);
        }
        /* the seam lies between the coalescence and the split of lat */
        int m = spec.n / 2, before = 0, after = 0;
        for (int q = 0; q < b.nevent; q++)
            if (b.event[q].kind == SWEEP_EV_CHARACTER && b.branch[b.event[q].branch].model == 0)
                b.event[q].point <= m ? before++ : after++;
        ck_assert_int_eq(before, 2);
        ck_assert_int_eq(after, 2);
        sweep_free(&a);
        sweep_free(&b);
    }
    /* cancelled: the tracking and the worker stop, the error is sweep_run's */
    const char *lat[] = {"lat"};
    struct sweep_spec spec = {P_NR, -0.1079, -5, SWEEP_THREAD_MIN * 2, 0, lat, 1};
    struct sweep_result r;
    char *err = NULL;
    core_interrupt = 1;
    ck_assert_int_eq(sweep_run_threads(v, &spec, 2, &r, &err), -1);
    core_interrupt = 0;
    ck_assert_str_eq(err, "interrupted");
    ck_assert_int_eq(r.n, 0);
    free(err);
    vehicle_free(v);
}
END_TEST

/* rsq (the roll-spiral quadratic) does not exist at N'beta = 0: a sweep through it keeps
 * going, with a gap of NAN and no name at that point, a note of where and why, and the
 * branches resumed after it (a root on each side, no event across it); on two threads
 * with the seam in the gap, the same. A model that exists nowhere on the sweep is still
 * refused. */
START_TEST(gap_where_a_model_does_not_exist)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *m[] = {"rsq", "lat"};
    for (int pass = 0; pass < 2; pass++) {
        /* 0.5 - t: the middle point is exactly 0 (the seam of the threads too) */
        int n = pass ? SWEEP_THREAD_MIN + 1 : 5, mid = n / 2;
        struct sweep_spec spec = {P_NBETA, 0.5, -0.5, n, 0, m, 2};
        struct sweep_result r;
        char *err = NULL;
        ck_assert_msg(sweep_run_threads(v, &spec, 2, &r, &err) == 0, "%s", err);
        ck_assert(r.value[mid] == 0);
        ck_assert_int_eq(r.ngap, 1);
        ck_assert_int_eq(r.gap_more, 0);
        ck_assert_int_eq(r.gap[0].model, 0);
        ck_assert_int_eq(r.gap[0].from, mid);
        ck_assert_int_eq(r.gap[0].to, mid);
        ck_assert_str_eq(r.gap[0].why, "N'beta is zero");
        for (int b = 0; b < r.nbranch; b++) {
            const struct sweep_branch *x = &r.branch[b];
            ck_assert_int_eq(x->first, 0);
            for (int i = 0; i < n; i++) {
                int hole = x->model == 0 && i == mid;
                ck_assert_msg(isnan(x->re[i]) == hole && isnan(x->im[i]) == hole &&
                                  isnan(x->wn[i]) == hole,
                              "branch %d point %d: %g", b, i, x->re[i]);
                ck_assert_int_eq(x->name[i] == SWEEP_NO_NAME, hole);
                ck_assert_str_eq(sweep_branch_name(&r, b, i), hole ? "-" : r.names[x->name[i]]);
            }
        }
        /* both rsq roots real and finite on either side */
        for (int b = 0; b < 2; b++) {
            ck_assert(isfinite(r.branch[b].re[mid - 1]) && r.branch[b].im[mid - 1] == 0);
            ck_assert(isfinite(r.branch[b].re[mid + 1]) && r.branch[b].im[mid + 1] == 0);
        }
        for (int q = 0; q < r.nevent; q++)
            ck_assert_int_ne(r.branch[r.event[q].branch].model, 0);
        sweep_free(&r);
    }
    /* the other models of the same sweep are unaffected: lat as if swept alone */
    {
        struct sweep_spec s1 = {P_NBETA, 0.5, -0.5, 5, 0, m + 1, 1}, s2 = s1;
        s2.models = m;
        s2.nmodels = 2;
        struct sweep_result a, b;
        ck_assert_int_eq(sweep_run(v, &s1, &a, NULL), 0);
        ck_assert_int_eq(sweep_run(v, &s2, &b, NULL), 0);
        for (int i = 0; i < 5; i++)
            for (int k = 0; k < 4; k++)
                ck_assert(a.branch[k].re[i] == b.branch[2 + k].re[i]);
        ck_assert_int_eq(a.ngap, 0);
        sweep_free(&a);
        sweep_free(&b);
    }
    /* missing at the vehicle's value now (N'beta = 0) but not along the sweep: swept */
    vehicle_set(v, P_NBETA, 0);
    struct sweep_spec s4 = {P_NBETA, -1, 1, 5, 0, m, 1};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_msg(sweep_run(v, &s4, &r, &err) == 0, "%s", err);
    ck_assert_int_eq(r.ngap, 1);
    ck_assert_int_eq(r.gap[0].from, 2);
    ck_assert(isfinite(r.branch[0].re[0]) && isfinite(r.branch[0].re[4]));
    sweep_free(&r);
    /* nowhere on the sweep: N'beta = 0 throughout (Nr swept) */
    struct sweep_spec s3 = {P_NR, -0.5, -1, 5, 0, m, 1};
    ck_assert_int_eq(sweep_run(v, &s3, &r, &err), -1);
    ck_assert_msg(strstr(err, "rsq") && strstr(err, "N'beta is zero"), "%s", err);
    free(err);
    vehicle_free(v);
}
END_TEST

/* The bizjet's Dutch roll splitting as N'beta goes negative (near -0.29): the two real roots
 * it splits into are the ones renamed (dutch_roll_slow, dutch_roll_fast); the spiral branch
 * beside them keeps its name though modes_from_eig gives dutch_roll_fast to its root. */
START_TEST(split_names_stay_on_their_branches)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *m[] = {"lat"};
    struct sweep_spec spec = {P_NBETA, -0.2, -0.4, 21, 0, m, 1};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_msg(sweep_run(v, &spec, &r, &err) == 0, "%s", err);
    int spiral = -1, split = 0;
    for (int b = 0; b < r.nbranch; b++)
        if (strcmp(sweep_branch_mode(&r, b), "spiral") == 0)
            spiral = b;
    ck_assert_int_ge(spiral, 0);
    for (int i = 0; i < r.n; i++)
        ck_assert_str_eq(sweep_branch_name(&r, spiral, i), "spiral");
    for (int q = 0; q < r.nevent; q++) {
        const struct sweep_event *e = &r.event[q];
        ck_assert_int_ne(e->branch, spiral);
        if (e->kind == SWEEP_EV_CHARACTER) {
            split++;
            ck_assert_str_eq(r.names[e->from_name], "dutch_roll");
            ck_assert(strncmp(r.names[e->to_name], "dutch_roll_", 11) == 0);
        }
    }
    ck_assert_int_eq(split, 2);
    sweep_free(&r);
    vehicle_free(v);
}
END_TEST

/* A consumer of sweep_stream that checks the order of the points and counts them. */
struct counted {
    int next;   /* the point expected */
    double sum; /* of every re, so that nothing is optimized away */
};

static int count_point(void *arg, const struct sweep_result *r, const struct sweep_point *pt,
                       char **err)
{
    struct counted *k = arg;
    (void)err;
    ck_assert_int_eq(pt->i, k->next);
    ck_assert(pt->value == sweep_value(-0.1079, -5, r->n, 0, pt->i));
    for (int b = 0; b < r->nbranch; b++)
        k->sum += pt->re[b];
    k->next++;
    return 0;
}

/* The peak resident memory of the process, kB (Linux: ru_maxrss). */
static long peak_kb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

/* sweep_stream keeps a window of points, not the sweep: 200,000 points of lat on two
 * threads raise the process's peak memory by less than 1 MB over a sweep of 20,000 (kept,
 * the 200,000 would take 26 MB); the points arrive in order, each once, and the stream's
 * summary equals sweep_run's. (Skipped under AddressSanitizer, whose quarantine keeps
 * freed memory, under valgrind, which would take minutes, and with SPLANE_TEST_QUICK.) */
START_TEST(stream_memory_bounded)
{
#if defined(__SANITIZE_ADDRESS__)
    return;
#endif
    const char *pre = getenv("LD_PRELOAD"); /* valgrind preloads its vgpreload_*.so */
    if (getenv("SPLANE_TEST_QUICK") || (pre && strstr(pre, "vgpreload")))
        return;
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *lat[] = {"lat"};
    struct sweep_spec spec = {P_NR, -0.1079, -5, 20000, 0, lat, 1};
    struct sweep_result r;
    char *err = NULL;
    struct counted k = {0, 0};
    ck_assert_msg(sweep_stream(v, &spec, 2, count_point, &k, &r, &err) == 0, "%s", err);
    ck_assert_int_eq(k.next, spec.n);
    ck_assert(r.branch[0].re == NULL);
    ck_assert_int_eq(r.nbranch, 4);
    /* the summary of the stream is sweep_run's */
    struct sweep_result full;
    ck_assert_int_eq(sweep_run(v, &spec, &full, NULL), 0);
    ck_assert_int_eq(full.nevent, r.nevent);
    for (int q = 0; q < r.nevent; q++) {
        ck_assert(full.event[q].value == r.event[q].value);
        ck_assert_int_eq(full.event[q].branch, r.event[q].branch);
        ck_assert_str_eq(full.names[full.event[q].to_name], r.names[r.event[q].to_name]);
    }
    sweep_free(&full);
    sweep_free(&r);
    long before = peak_kb();
    spec.n = 200000;
    k.next = 0;
    ck_assert_msg(sweep_stream(v, &spec, 2, count_point, &k, &r, &err) == 0, "%s", err);
    ck_assert_int_eq(k.next, spec.n);
    long after = peak_kb();
    ck_assert_msg(after - before < 1024, "peak %ld kB after 20,000 points, %ld kB after 200,000",
                  before, after);
    sweep_free(&r);
    vehicle_free(v);
}
END_TEST

/* The first change of character of r from real to complex (a coalescence), or NULL. */
static const struct sweep_event *coalescence(const struct sweep_result *r)
{
    for (int q = 0; q < r->nevent; q++)
        if (r->event[q].kind == SWEEP_EV_CHARACTER && r->event[q].to_complex)
            return &r->event[q];
    return NULL;
}

/* An event within rounding of a point is at that point: the bizjet's roll and spiral
 * coalesce at Nr = X (near -2.28); a step of 0.5 whose first (or last) point is X plus
 * 0.5e-9 of the step reports X as that point's value exactly (within SWEEP_SNAP = 1e-9),
 * one whose point is 2e-9 of the step away reports X itself, between the points. */
START_TEST(event_snaps_to_a_point_within_rounding)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *lat[] = {"lat"};
    struct sweep_spec spec = {P_NR, -0.1079, -5, 400, 0, lat, 1};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_msg(sweep_run(v, &spec, &r, &err) == 0, "%s", err);
    const struct sweep_event *ev = coalescence(&r);
    ck_assert_ptr_nonnull(ev);
    double x = ev->value, h = 0.5;
    ck_assert(x < -2 && x > -2.5);
    sweep_free(&r);
    /* Nr above X: real roots; the step from there down */
    static const double off[] = {0.5e-9, 2e-9};
    for (int t = 0; t < 2; t++)
        for (int end = 0; end < 2; end++) {
            double a = end ? x + h : x + off[t] * h, b = end ? x - off[t] * h : x - h;
            struct sweep_spec s2 = {P_NR, a, b, 2, 0, lat, 1};
            ck_assert_msg(sweep_run(v, &s2, &r, &err) == 0, "%s", err);
            ev = coalescence(&r);
            ck_assert_ptr_nonnull(ev);
            double pt = end ? b : a;
            if (t == 0)
                ck_assert_msg(ev->value == pt, "offset %g, end %d: %.17g, not %.17g", off[t],
                              end, ev->value, pt);
            else
                ck_assert_msg(ev->value != pt && fabs(ev->value - x) < 1e-12,
                              "offset %g, end %d: %.17g (X %.17g)", off[t], end, ev->value, x);
            sweep_free(&r);
        }
    vehicle_free(v);
}
END_TEST

/* The full 12-state model of coef6 in a turn from 0 to 10 deg/s: its four integrators
 * (range, crossrange, heading, height) are zero at turn 0; any turn rate makes range and
 * crossrange a pair +-j r (the frame turns), psi and h staying zero. Every neutral root and
 * real part is 0 exactly, not rounding (modes shows them so), the coalescence is at turn
 * = 0 exactly (the first point), of the range and crossrange branches, and the heading
 * and height branches keep their names throughout (the zero roots matched by name). */
START_TEST(neutral_roots_of_a_turn)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    const char *m[] = {"full12"};
    struct sweep_spec spec = {P_TRIM_TURN, 0, 10, 11, 0, m, 1};
    struct sweep_result r;
    char *err = NULL;
    ck_assert_msg(sweep_run(v, &spec, &r, &err) == 0, "%s", err);
    ck_assert_int_eq(r.nbranch, 12);
    for (int b = 0; b < r.nbranch; b++)
        for (int i = 0; i < r.n; i++) {
            double re = r.branch[b].re[i], im = r.branch[b].im[i];
            ck_assert_msg((re == 0 || fabs(re) > 1e-8) && (im == 0 || fabs(im) > 1e-8),
                          "branch %d (%s) at point %d: %g%+gj", b, sweep_branch_mode(&r, b),
                          i, re, im);
        }
    int nchar = 0, seen[2] = {0};
    for (int q = 0; q < r.nevent; q++) {
        const struct sweep_event *ev = &r.event[q];
        const char *from = r.names[ev->from_name], *to = r.names[ev->to_name];
        /* an integrator's branch is never renamed as another integrator */
        if (ev->kind == SWEEP_EV_NAME)
            ck_assert_msg(!strstr("range crossrange heading height", to), "%s renamed %s",
                          from, to);
        if (ev->kind != SWEEP_EV_CHARACTER)
            continue;
        nchar++;
        ck_assert_msg(ev->value == 0, "%s: turn = %g", from, ev->value);
        ck_assert_int_eq(ev->point, 1);
        ck_assert_str_eq(to, "range_crossrange");
        ck_assert_msg(strcmp(from, "range") == 0 || strcmp(from, "crossrange") == 0, "%s", from);
        seen[strcmp(from, "range") == 0]++;
    }
    ck_assert_int_eq(nchar, 2);
    ck_assert_int_eq(seen[0], 1);
    ck_assert_int_eq(seen[1], 1);
    for (int b = 0; b < r.nbranch; b++) {
        const char *m0 = sweep_branch_mode(&r, b);
        if (strcmp(m0, "heading") && strcmp(m0, "height"))
            continue;
        for (int i = 0; i < r.n; i++)
            ck_assert_str_eq(sweep_branch_name(&r, b, i), m0);
    }
    sweep_free(&r);
    vehicle_free(v);
}
END_TEST

/* A grid across a value of its second parameter where the model exists at no point of
 * the first's sweep: rsq at N'beta = 0 is a row of NAN, the rows beside it are computed;
 * a grid where it exists nowhere is refused, with why. */
START_TEST(grid_row_without_the_model)
{
    struct vehicle *v = load("vehicles/bizjet.veh");
    const char *m[] = {"rsq"};
    struct sweep_spec s1 = {P_NR, -1, -2, 3, 0, m, 1};
    struct sweep_grid g;
    char *err = NULL;
    ck_assert_msg(sweep_grid_run(v, &s1, P_NBETA, -0.5, 0.5, 3, 0, "roll", "re", &g, &err) ==
                      0, "%s", err);
    for (int j = 0; j < 3; j++) {
        int nan = 0;
        for (int i = 0; i < 3; i++)
            nan += isnan(g.q[j * 3 + i]);
        ck_assert_msg(j == 1 ? nan == 3 : nan < 3, "row %d: %d NAN", j, nan);
    }
    sweep_grid_free(&g);
    vehicle_set(v, P_NBETA, 0);
    ck_assert_int_eq(sweep_grid_run(v, &s1, P_LBETA, 0, -1, 2, 0, "roll", "re", &g, &err), -1);
    ck_assert_msg(strstr(err, "rsq") && strstr(err, "N'beta is zero"), "%s", err);
    free(err);
    ck_assert_int_eq(sweep_grid_run(v, &s1, P_LBETA, 0, -1, 2, 0, "roll", "re", &g, NULL), -1);
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sweep");
    TCase *tc = tcase_create("sweep");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, nr_sweep_through_split_and_coalescence);
    tcase_add_test(tc, finer_sweep_same_branches);
    tcase_add_test(tc, all_models_log_spacing);
    tcase_add_test(tc, sweep_errors);
    tcase_add_test(tc, names_at_every_point_as_modes_identify);
    tcase_add_test(tc, grid_of_dutch_roll_damping);
    tcase_add_test(tc, two_threads_same_as_one);
    tcase_add_test(tc, gap_where_a_model_does_not_exist);
    tcase_add_test(tc, split_names_stay_on_their_branches);
    tcase_add_test(tc, stream_memory_bounded);
    tcase_add_test(tc, event_snaps_to_a_point_within_rounding);
    tcase_add_test(tc, neutral_roots_of_a_turn);
    tcase_add_test(tc, grid_row_without_the_model);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
