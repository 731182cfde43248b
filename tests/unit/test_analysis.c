/* test_analysis.c - src/core/analysis (and the command-line words it is reached by): the
 * literal lateral approximations away from level flight (theta0 terms of the quartic)
 * against the 4th-order model, compare's error convention for real roots and pairs, the
 * time unit of prime-system twins, tables sized for every model a vehicle can give (a full
 * table an error, never a silent drop), and words over the parser's limit an error. */
#include "cmd/cmd.h"
#include "cmd/session.h"
#include "core/analysis.h"
#include "core/builders.h" /* analysis_slot, analysis_missing: white-box */
#include "io/vehfile.h"
#include "num/linalg.h"
#include "num/poly.h"
#define TESTUTIL_VEHICLES
#include "testutil.h"

#include <math.h>
#include <string.h>

/* The business jet (Stengel, MAE 331 lateral notes; doc/theory.md §6) at trim attitude th
 * (rad): its derivatives as published, the theta0 entries of F from the builder. */
static void bizjet_at(double th, struct model *mo)
{
    struct lat_derivs d = {.V = 9.80665 / 0.0958, .g = 9.80665, .theta0 = th, .Nr = -0.1079,
                           .Nb = 1.9011, .Np = 0.0566, .Lr = 0.2501, .Lb = -2.408,
                           .Lp = -1.1616, .NdR = -1.1196, .LdA = 2.3106};
    d.Yb = -0.1567 * d.V;
    analysis_lat_model(&d, mo);
}

/* The real root of the mode called name of model `model`. */
static double root_of(const struct analysis *an, const char *model, const char *name)
{
    int k = analysis_find(an, model);
    ck_assert_msg(k >= 0, "no model %s", model);
    const struct mode *md = modes_find(&an->modes[k], name);
    ck_assert_msg(md != NULL, "%s has no %s", model, name);
    return creal(md->lambda);
}

/* spiral_cl and rsq against the 4th-order model at theta0 = 0 ... 40 deg: before the
 * theta0 terms were kept, rsq's spiral was 77 % off at 20 deg (and spiral_cl 75 %); with
 * them the errors stay what they are in level flight (rsq ~1 %, spiral_cl ~12 %). */
START_TEST(theta0_literal_approximations_track_the_quartic)
{
    static const double deg[] = {0, 10, 20, 30, 40};
    for (size_t i = 0; i < sizeof deg / sizeof deg[0]; i++) {
        struct vehicle *v = vehicle_new("b");
        v->nss = 1;
        bizjet_at(deg[i] * M_PI / 180, &v->ss[0]);
        static struct analysis an;
        ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
        double full = root_of(&an, "lat", "spiral");
        double e_rsq = analysis_err_pct(root_of(&an, "rsq", "spiral"), full);
        double e_cl = analysis_err_pct(root_of(&an, "spiral_cl", "spiral"), full);
        double e_roll = analysis_err_pct(root_of(&an, "rsq", "roll"), root_of(&an, "lat", "roll"));
        ck_assert_msg(fabs(e_rsq) < 3, "theta0 %g: rsq spiral err %.1f %%", deg[i], e_rsq);
        ck_assert_msg(fabs(e_cl) < 15, "theta0 %g: spiral_cl err %.1f %%", deg[i], e_cl);
        ck_assert_msg(fabs(e_roll) < 3, "theta0 %g: rsq roll err %.1f %%", deg[i], e_roll);
        vehicle_free(v);
    }
}
END_TEST

/* The theta0 terms are the quartic's own: E = det F and D from the 4th-order eigenvalues
 * (poly_from_roots), independent of the symbolic expansion in analysis.c. spiral_cl * (L'p
 * N'b - L'b N'p) = E; rsq's roots multiply to E/N'b and add to -(D + Yb/V (L'p N'r - L'r
 * N'p))/N'b (D without its Y terms; Yp = Yr = 0 here). */
START_TEST(theta0_terms_from_the_quartic)
{
    double Nr = -0.1079, Nb = 1.9011, Np = 0.0566, Lr = 0.2501, Lb = -2.408, Lp = -1.1616;
    double YbV = -0.1567;
    struct vehicle *v = vehicle_new("b");
    v->nss = 1;
    bizjet_at(20 * M_PI / 180, &v->ss[0]);
    static struct analysis an;
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(v->ss[0].a, 4, 0, &e, NULL), 0);
    double c[5];
    poly_from_roots(e.lambda, 4, c);
    num_eig_free(&e);
    double D = c[3], E = c[4];
    double cl = an.model[analysis_find(&an, "spiral_cl")].a[0];
    assert_near(cl * (Lp * Nb - Lb * Np), E, 1e-12);
    const struct modes *q = &an.modes[analysis_find(&an, "rsq")];
    double r1 = creal(modes_find(q, "roll")->lambda), r2 = creal(modes_find(q, "spiral")->lambda);
    assert_near(r1 * r2, E / Nb, 1e-12);
    assert_near(r1 + r2, -(D + YbV * (Lp * Nr - Lr * Np)) / Nb, 1e-12);
    /* and the closed form: E = (g/V)[(Lb Nr - Lr Nb) cos th + (Lp Nb - Lb Np) sin th] */
    double th = 20 * M_PI / 180;
    assert_near(E, 0.0958 * ((Lb * Nr - Lr * Nb) * cos(th) + (Lp * Nb - Lb * Np) * sin(th)),
                1e-12);
    vehicle_free(v);
}
END_TEST

/* A one-state model x' = a x named name. */
static void scalar(struct model *mo, const char *name, double a, enum mode_hint hint)
{
    static const char *const st[] = {"x"};
    model_init(mo, name, 1, 0, hint, "", "");
    model_set_names(mo, st, NULL);
    mo->a[0] = a;
}

/* A two-state model with the roots of s^2 + b s + c, named name. */
static void quadratic(struct model *mo, const char *name, double b, double c,
                      enum mode_hint hint)
{
    static const char *const st[] = {"x1", "x2"};
    model_init(mo, name, 2, 0, hint, "", "");
    model_set_names(mo, st, NULL);
    double a[4] = {0, 1, -c, -b};
    memcpy(mo->a, a, sizeof a);
}

/* Builds an analysis by hand: model 0 full, the others approximating it. */
static void hand_analysis(struct analysis *an, int n)
{
    an->nmissing = an->overflow = 0;
    an->n = n;
    for (int i = 0; i < n; i++) {
        snprintf(an->parent[i], MODEL_NAME_MAX, "%s", i ? an->model[0].name : "");
        an->prime[i] = 0;
        ck_assert_int_eq(modes_identify(&an->model[i], &an->modes[i], NULL), 0);
    }
}

/* Real roots: the error of the root itself relative to |full| (a sign change beyond
 * -100 %, a root at 0 -100 %), no zeta error; pairs: zeta and wn; a pair against real
 * roots: zeta (+-1) and wn = |lambda|. */
START_TEST(compare_error_convention)
{
    static struct analysis an;
    static struct comparison cmp;
    scalar(&an.model[0], "full", 0.01, HINT_SPIRAL);
    scalar(&an.model[1], "flip", -0.01, HINT_SPIRAL);
    scalar(&an.model[2], "zero", 0.0, HINT_SPIRAL);
    scalar(&an.model[3], "near", 0.011, HINT_SPIRAL);
    hand_analysis(&an, 4);
    ck_assert_int_eq(analysis_compare(&an, "full", &cmp, NULL), 0);
    ck_assert_int_eq(cmp.n, 1);
    ck_assert_int_eq(cmp.row[0].na, 3);
    for (int j = 0; j < 3; j++) {
        ck_assert(cmp.row[0].a[j].on_root);
        ck_assert(isnan(cmp.row[0].a[j].err_zeta_pct));
    }
    assert_near(cmp.row[0].a[0].err_wn_pct, -200, 1e-9); /* |lambda| equal: 0 on wn */
    assert_near(cmp.row[0].a[1].err_wn_pct, -100, 1e-9);
    assert_near(cmp.row[0].a[2].err_wn_pct, 10, 1e-9);
    /* pairs: s^2 + 2 zeta wn s + wn^2 with (zeta, wn) = (0.1, 2) against (0.12, 1.9) */
    quadratic(&an.model[0], "full", 2 * 0.1 * 2, 4, HINT_PHUGOID);
    quadratic(&an.model[1], "pair", 2 * 0.12 * 1.9, 1.9 * 1.9, HINT_PHUGOID);
    /* real roots -1 and -3 named phugoid too: the pair against a real root */
    quadratic(&an.model[2], "reals", 4, 3, HINT_PHUGOID);
    hand_analysis(&an, 3);
    ck_assert_int_eq(analysis_compare(&an, "full", &cmp, NULL), 0);
    ck_assert_int_eq(cmp.row[0].na, 2);
    const struct cmp_approx *p = &cmp.row[0].a[0], *r = &cmp.row[0].a[1];
    ck_assert(!p->on_root && !r->on_root);
    assert_near(p->err_zeta_pct, 20, 1e-9);
    assert_near(p->err_wn_pct, -5, 1e-9);
    double wr = r->m.wn; /* one of the real roots, |lambda| */
    ck_assert(fabs(wr - 1) < 1e-9 || fabs(wr - 3) < 1e-9);
    assert_near(r->err_zeta_pct, (1 - 0.1) / 0.1 * 100, 1e-9);
    assert_near(r->err_wn_pct, (wr - 2) / 2 * 100, 1e-9);
}
END_TEST

/* A two-state lateral model (r, beta) x' = a x named name. */
static void lat2(struct model *mo, const char *name, const double *a)
{
    static const char *const st[] = {"r", "beta"};
    model_init(mo, name, 2, 0, HINT_LAT, "", "");
    model_set_names(mo, st, NULL);
    memcpy(mo->a, a, 4 * sizeof *a);
}

/* A split mode's root that one model names _slow and another _divergence is compared all
 * the same (the one root of the split each names otherwise), with its own name kept in
 * cmp_approx.mode; roots of the same name as ever. */
START_TEST(compare_split_roots_of_other_suffix)
{
    static struct analysis an;
    static struct comparison cmp;
    static const double stable[4] = {-1, -0.1, -1, -0.5};  /* -1.153, -0.347 */
    static const double diverge[4] = {-1, -0.5, -1, -0.2}; /* -1.412, +0.212 */
    lat2(&an.model[0], "full", stable);
    lat2(&an.model[1], "apx", diverge);
    lat2(&an.model[2], "same", stable);
    hand_analysis(&an, 3);
    ck_assert_int_eq(analysis_compare(&an, "full", &cmp, NULL), 0);
    ck_assert_int_eq(cmp.n, 2);
    ck_assert_str_eq(cmp.row[0].mode, "dutch_roll_fast");
    ck_assert_str_eq(cmp.row[1].mode, "dutch_roll_slow");
    for (int i = 0; i < 2; i++)
        ck_assert_int_eq(cmp.row[i].na, 2);
    ck_assert_str_eq(cmp.row[0].a[0].mode, "dutch_roll_fast");
    ck_assert_str_eq(cmp.row[1].a[0].mode, "dutch_roll_divergence");
    ck_assert_str_eq(cmp.row[1].a[1].mode, "dutch_roll_slow");
    double fs = cmp.row[1].full.re, ad = cmp.row[1].a[0].m.re;
    ck_assert(fs < 0 && ad > 0);
    assert_near(cmp.row[1].a[0].err_wn_pct, (ad - fs) / fs * 100, 1e-9); /* < -100 % */
    ck_assert(cmp.row[1].a[0].err_wn_pct < -100);
    /* and the other way round: the full model's divergence against the stable slow root */
    lat2(&an.model[0], "full", diverge);
    lat2(&an.model[1], "apx", stable);
    hand_analysis(&an, 2);
    ck_assert_int_eq(analysis_compare(&an, "full", &cmp, NULL), 0);
    ck_assert_str_eq(cmp.row[1].mode, "dutch_roll_divergence");
    ck_assert_int_eq(cmp.row[1].na, 1);
    ck_assert_str_eq(cmp.row[1].a[0].mode, "dutch_roll_slow");
    /* a root of another mode is never taken for it */
    scalar(&an.model[1], "other", -0.3, HINT_SPIRAL);
    hand_analysis(&an, 2);
    ck_assert_int_eq(analysis_compare(&an, "full", &cmp, NULL), 0);
    ck_assert_int_eq(cmp.row[0].na + cmp.row[1].na, 0);
}
END_TEST

/* Prime-system twins run in s' = t U0/l; the dimensional models in s. */
START_TEST(prime_twins_time_unit)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath("vehicles/ncsl-287-76.veh"), &v, NULL, NULL, &e) == 0,
                  "%s", e.msg);
    static struct analysis an;
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    ck_assert_str_eq(analysis_time_unit(&an, analysis_find(&an, "lon")), "s");
    ck_assert_str_eq(analysis_time_unit(&an, analysis_find(&an, "lat")), "s");
    ck_assert_str_eq(analysis_time_unit(&an, analysis_find(&an, "lon_nd")), "s'");
    ck_assert_str_eq(analysis_time_unit(&an, analysis_find(&an, "lat_nd")), "s'");
    /* the roots scale by U0/l: a period in s' times l/U0 is the period in s */
    double l = 49.33, U0 = 10.13;
    const struct mode *d = modes_find(&an.modes[analysis_find(&an, "lat")], "roll_oscillation");
    const struct mode *p =
        modes_find(&an.modes[analysis_find(&an, "lat_nd")], "roll_oscillation");
    ck_assert(d && p);
    assert_near(p->m.period * l / U0, d->m.period, 1e-6 * d->m.period);
    vehicle_free(v);
}
END_TEST

/* Both axes from derivatives and four [statespace.*] sections: 18 models, all there (the
 * old table of 16 dropped ph_res without a word). */
START_TEST(tables_hold_every_model)
{
    ck_assert_int_ge(ANALYSIS_MAX_MODELS, 2 + 4 + VEH_MAX_SS + 8 + 4);
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(!vehfile_load_ident(srcpath("tests/data/many-models.veh"), &v, NULL, NULL, &e),
                  "%s", e.msg);
    ck_assert_int_eq(v->nss, VEH_MAX_SS);
    static struct analysis an;
    char *err = NULL;
    ck_assert_int_eq(analysis_build(v, &an, &err), 0);
    ck_assert_int_eq(an.n, 2 + VEH_MAX_SS + 8 + 3); /* lanchester is missing: no CL0 */
    ck_assert_int_ge(analysis_find(&an, "ph_res"), 0);
    ck_assert_int_ge(analysis_find(&an, "rs_res"), 0);
    ck_assert_str_eq(analysis_why_missing(&an, "lanchester"),
                     "it needs CL0 and CD0 ([longitudinal.coefficients])");
    vehicle_free(v);
}
END_TEST

/* A full table is recorded (and analysis_build fails on it), never a silent drop. */
START_TEST(full_table_is_an_error)
{
    static struct analysis an;
    memset(&an, 0, sizeof an);
    an.n = ANALYSIS_MAX_MODELS;
    ck_assert_ptr_null(analysis_slot(&an, "lat"));
    ck_assert(an.overflow);
    memset(&an, 0, sizeof an);
    for (int i = 0; i < ANALYSIS_MAX_MISSING; i++) {
        char name[16];
        snprintf(name, sizeof name, "m%d", i);
        analysis_missing(&an, name, "why %d", i);
    }
    ck_assert(!an.overflow);
    analysis_missing(&an, "m0", "again"); /* the same name again: the first reason stands */
    ck_assert(!an.overflow);
    ck_assert_str_eq(analysis_why_missing(&an, "m0"), "why 0");
    analysis_missing(&an, "one_more", "x");
    ck_assert(an.overflow);
}
END_TEST

/* Words up to 4095 characters pass whole; a longer one, quoted or not, is an error. */
START_TEST(long_words_are_an_error)
{
    static char line[2 * 4096 + 64];
    char *w[4], *err = NULL;
    const char *rest;
    memset(line, 0, sizeof line);
    strcpy(line, "echo ");
    memset(line + 5, 'a', 4095);
    ck_assert_int_eq(cmd_split(line, w, 4, &rest, &err), 2);
    ck_assert_uint_eq(strlen(w[1]), 4095);
    cmd_free_words(w, 2);
    line[5 + 4095] = 'b';
    ck_assert_int_eq(cmd_split(line, w, 4, &rest, &err), -1);
    ck_assert_str_eq(err, "word 2 is longer than 4095 characters (it starts "
                          "'aaaaaaaaaaaaaaaaaaaa...')");
    free(err);
    err = NULL;
    memset(line, 0, sizeof line);
    strcpy(line, "echo x \"");
    memset(line + 8, 'q', 5000);
    strcat(line, "\"");
    ck_assert_int_eq(cmd_split(line, w, 4, &rest, &err), -1);
    ck_assert(strstr(err, "word 3 is longer than 4095 characters") != NULL);
    free(err);
}
END_TEST

/* An output path is never cut: the folder and a long file name whole. */
START_TEST(outpath_whole)
{
    struct session *s = session_new();
    static char dir[5000], file[3000];
    memset(dir, 'd', sizeof dir - 1);
    memset(file, 'f', sizeof file - 1);
    dir[0] = '/';
    s->outdir = strdup(dir);
    char *p = cmd_outpath(s, file);
    ck_assert_ptr_nonnull(p);
    ck_assert_uint_eq(strlen(p), strlen(dir) + 1 + strlen(file));
    ck_assert(strncmp(p, dir, strlen(dir)) == 0 && p[strlen(dir)] == '/');
    free(p);
    session_free(s);
}
END_TEST

/* ---- the linearized models on first use ------------------------------------------------
 * analysis_build_lazy leaves full12, lon6, lat6 out only when the vehicle trims (coef6,
 * the F-16), saying which will come (lin_avail); analysis_complete then gives exactly
 * analysis_build's analysis, in a turn too. A vehicle that does not trim (coef6 at V = 5)
 * or has no lateral coefficients (loncoef) has them missing at once; one without a
 * nonlinear model (bizjet) has nothing pending; the F-16 in a turn, whose one full model is
 * full12 (no lon and lat there), has it at once. */
START_TEST(lazy_then_complete_is_eager)
{
    static const struct {
        const char *file, *param;
        double val;
        int pending;
    } cases[] = {{"tests/data/coef6.veh", NULL, 0, 1},
                 {"tests/data/coef6.veh", "turn", 10, 1},
                 {"tests/data/coef6.veh", "V", 5, 0},
                 {"tests/data/loncoef.veh", NULL, 0, 0},
                 {"vehicles/f16.veh", NULL, 0, 1},
                 {"vehicles/f16.veh", "turn", 10, 0}, /* full12 its one model: at once */
                 {"vehicles/bizjet.veh", NULL, 0, 0}};
    static struct analysis eager, lazy;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        struct vehicle *v = load_veh(cases[c].file, &eager);
        if (cases[c].param) {
            const struct param *p = param_find(NULL, cases[c].param);
            ck_assert_ptr_nonnull(p);
            v->val[p->id] = cases[c].val;
            v->isset[p->id] = 1;
        }
        char *err = NULL;
        ck_assert_int_eq(analysis_build(v, &eager, &err), 0);
        ck_assert_int_eq(analysis_build_lazy(v, &lazy, &err), 0);
        ck_assert_msg(lazy.lin_pending == cases[c].pending, "case %zu", c);
        ck_assert_uint_eq(lazy.lin_avail, eager.lin_avail);
        if (lazy.lin_pending)
            ck_assert_int_lt(analysis_find(&lazy, "full12"), 0);
        ck_assert_int_eq(analysis_complete(v, &lazy, &err), 0);
        ck_assert_int_eq(lazy.lin_pending, 0);
        ck_assert_int_eq(lazy.n, eager.n);
        ck_assert_int_eq(lazy.nmissing, eager.nmissing);
        ck_assert(lazy.lin_coupling == eager.lin_coupling ||
                  (isnan(lazy.lin_coupling) && isnan(eager.lin_coupling)));
        for (int k = 0; k < eager.n; k++) {
            ck_assert_str_eq(lazy.model[k].name, eager.model[k].name);
            ck_assert_str_eq(lazy.parent[k], eager.parent[k]);
            ck_assert_int_eq(lazy.linear[k], eager.linear[k]);
            ck_assert(memcmp(&lazy.model[k], &eager.model[k], sizeof lazy.model[k]) == 0);
            ck_assert(memcmp(&lazy.modes[k], &eager.modes[k], sizeof lazy.modes[k]) == 0);
        }
        for (int i = 0; i < eager.nmissing; i++) {
            ck_assert_str_eq(lazy.missing[i].name, eager.missing[i].name);
            ck_assert_str_eq(lazy.missing[i].why, eager.missing[i].why);
        }
        vehicle_free(v);
    }
}
END_TEST

/* ---- parent links (the screen's comparison reads them) ---------------------------------
 * analysis_parent: each approximation of many-models.veh names its full model by index (the
 * lat ones lat, the lon ones lon), full models and state spaces -1; analysis_cmp_entry gives
 * what analysis_compare puts in its rows. */
START_TEST(parent_links_and_entries)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(!vehfile_load_ident(srcpath("tests/data/many-models.veh"), &v, NULL, NULL, &e),
                  "%s", e.msg);
    static struct analysis an;
    static struct comparison cmp;
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    int lat = analysis_find(&an, "lat"), lon = analysis_find(&an, "lon");
    ck_assert_int_ge(lat, 0);
    ck_assert_int_ge(lon, 0);
    ck_assert_int_eq(analysis_parent(&an, lat), -1);
    ck_assert_int_eq(analysis_parent(&an, lon), -1);
    ck_assert_int_eq(analysis_parent(&an, analysis_find(&an, "dr")), lat);
    ck_assert_int_eq(analysis_parent(&an, analysis_find(&an, "rs_res")), lat);
    ck_assert_int_eq(analysis_parent(&an, analysis_find(&an, "sp")), lon);
    ck_assert_int_eq(analysis_parent(&an, analysis_find(&an, "ph_res")), lon);
    int nchild = 0;
    for (int k = 0; k < an.n; k++) {
        int p = analysis_parent(&an, k);
        ck_assert_int_eq(p >= 0, an.parent[k][0] != 0);
        if (p >= 0) {
            ck_assert_str_eq(an.model[p].name, an.parent[k]);
            nchild++;
        }
    }
    ck_assert_int_eq(nchild, 8 + 3);
    /* the entries are the comparison's */
    ck_assert_int_eq(analysis_compare(&an, "lat", &cmp, NULL), 0);
    for (int r = 0; r < cmp.n; r++) {
        const struct mode *md = modes_find(&an.modes[lat], cmp.row[r].mode);
        ck_assert_ptr_nonnull(md);
        int na = 0;
        for (int k = 0; k < an.n; k++) {
            struct cmp_approx ca;
            if (analysis_parent(&an, k) != lat || analysis_cmp_entry(&an, md, k, &ca))
                continue;
            ck_assert_int_lt(na, cmp.row[r].na);
            const struct cmp_approx *c = &cmp.row[r].a[na++];
            ck_assert_str_eq(ca.model, c->model);
            ck_assert_int_eq(ca.on_root, c->on_root);
            ck_assert(isnan(ca.err_zeta_pct) ? isnan(c->err_zeta_pct)
                                             : ca.err_zeta_pct == c->err_zeta_pct);
            ck_assert(isnan(ca.err_wn_pct) ? isnan(c->err_wn_pct) : ca.err_wn_pct == c->err_wn_pct);
        }
        ck_assert_int_eq(na, cmp.row[r].na);
    }
    /* a mode the approximation does not have: no entry */
    struct cmp_approx none;
    const struct mode *dutch = modes_find(&an.modes[lat], "dutch_roll");
    ck_assert_ptr_nonnull(dutch);
    ck_assert_int_eq(analysis_cmp_entry(&an, dutch, analysis_find(&an, "rs"), &none), -1);
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("analysis");
    TCase *tc = tcase_create("analysis");
    tcase_add_test(tc, theta0_literal_approximations_track_the_quartic);
    tcase_add_test(tc, theta0_terms_from_the_quartic);
    tcase_add_test(tc, compare_error_convention);
    tcase_add_test(tc, compare_split_roots_of_other_suffix);
    tcase_add_test(tc, prime_twins_time_unit);
    tcase_add_test(tc, tables_hold_every_model);
    tcase_add_test(tc, full_table_is_an_error);
    tcase_add_test(tc, long_words_are_an_error);
    tcase_add_test(tc, outpath_whole);
    tcase_add_test(tc, parent_links_and_entries);
    tcase_add_test(tc, lazy_then_complete_is_eager);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
