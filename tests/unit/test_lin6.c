/* test_lin6.c - the linearized session models full12, lon6 and lat6 (builder lin,
 * src/core/linearize.c; doc/theory.md §7): the cross-check over every
 * coefficient vehicle shipped or in tests/data (the roots of lat6 and lon6 are the analytic
 * lat and lon roots plus the heading/crossrange and range/height roots, to 1e-6 relative),
 * the F-16's (tabulated) blocks against its lon and lat, the names of the extra modes, and
 * that the models stay out of the default lists. */
#define TESTUTIL_VEHICLES
#include "core/analysis.h"
#include "core/linearize.h"
#include "io/vehfile.h"
#include "num/linalg.h"
#include "testutil.h"

#include <complex.h>
#include <dirent.h>
#include <string.h>

static struct analysis an; /* large: not on the stack */

/* The weight at which the reference condition (V, alpha0) is level flight with the thrust
 * along body x: L + T sin(alpha0) = W, T cos(alpha0) = D, so W = qbar S (CL0 + CD0
 * tan(alpha0)) (doc/theory.md §7). */
static double ref_weight(const struct vehicle *v)
{
    double V = vehicle_get(v, P_V), qS = 0.5 * vehicle_get(v, P_RHO) * V * V * vehicle_get(v, P_S);
    double a0 = vehicle_get(v, P_ALPHA0);
    a0 = isnan(a0) ? 0 : a0 * M_PI / 180;
    return qS * (vehicle_get(v, P_CL0) + vehicle_get(v, P_CD0) * tan(a0));
}

/* The roots of model name of *a (each of a pair, both signs) into l; their count. */
static int roots(const struct analysis *a, const char *name, double complex *l)
{
    int k = analysis_find(a, name);
    ck_assert_msg(k >= 0, "no model %s", name);
    struct num_eig e = {0};
    char *err = NULL;
    ck_assert_msg(num_eig_solve(a->model[k].a, a->model[k].n, 0, &e, &err) == 0, "%s", err);
    for (int i = 0; i < e.n; i++)
        l[i] = e.lambda[i];
    int n = e.n;
    num_eig_free(&e);
    return n;
}

/* The roots of big are those of small (each within rel of it, matched one to one) plus
 * nextra roots at extra (within 1e-6 relative: the engine's power lag) and the rest at the
 * origin (|lambda| <= 1e-9), two in all beyond small's and the extra ones. Returns the
 * largest relative difference of the matched roots; rel >= 1 only measures it (the roots
 * at the origin not required; the extra ones are). */
static double roots_plus(const struct analysis *a, const char *big, const char *small,
                         double rel, const char *veh, int nextra, double complex extra)
{
    double complex lb[MODEL_MAX_N], ls[MODEL_MAX_N];
    int nb = roots(a, big, lb), ns = roots(a, small, ls), used[MODEL_MAX_N] = {0};
    ck_assert_int_eq(nb, ns + 2 + nextra);
    for (int k = 0; k < nextra; k++) { /* the extra roots first: no small root takes them */
        int best = -1;
        for (int j = 0; j < nb; j++)
            if (!used[j] && (best < 0 || cabs(lb[j] - extra) < cabs(lb[best] - extra)))
                best = j;
        used[best] = 1;
        ck_assert_msg(cabs(lb[best] - extra) <= 1e-6 * cabs(extra),
                      "%s: %s has no root at %g%+gj (nearest %g%+gj)", veh, big, creal(extra),
                      cimag(extra), creal(lb[best]), cimag(lb[best]));
    }
    double worst = 0;
    for (int i = 0; i < ns; i++) {
        int best = -1;
        for (int j = 0; j < nb; j++)
            if (!used[j] && (best < 0 || cabs(lb[j] - ls[i]) < cabs(lb[best] - ls[i])))
                best = j;
        used[best] = 1;
        double d = cabs(lb[best] - ls[i]) / cabs(ls[i]);
        ck_assert_msg(d <= rel, "%s: %s root %g%+gj: nearest %s root %g%+gj, %g relative", veh,
                      small, creal(ls[i]), cimag(ls[i]), big, creal(lb[best]), cimag(lb[best]), d);
        worst = fmax(worst, d);
    }
    for (int j = 0; j < nb && rel < 1; j++)
        if (!used[j])
            ck_assert_msg(cabs(lb[j]) <= 1e-9, "%s: %s root %g%+gj left over is not at the origin",
                          veh, big, creal(lb[j]), cimag(lb[j]));
    return worst;
}

static double roots_plus_zeros(const struct analysis *a, const char *big, const char *small,
                               double rel, const char *veh)
{
    return roots_plus(a, big, small, rel, veh, 0, 0);
}

static struct vehicle *load_only(const char *path)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(path, &v, NULL, NULL, &e) == 0, "%s: %s", e.where, e.msg);
    vehfile_error_clear(&e);
    return v;
}

/* Every coefficient vehicle of vehicles/ and tests/data/: one with a nonlinear model
 * (coefficients of both axes, the inertias and geometry) gets full12, lon6 and lat6; at the
 * weight its reference condition carries (ref_weight) the trim at [flight] V is that
 * reference, and the roots of lat6 and lon6 are the analytic lat and lon roots plus two
 * at the origin (psi and yE; xN and h, with [flight] rho fixed) to 1e-6 relative. At
 * another weight they differ by construction: the linearized models are about the trim at
 * the vehicle's weight (alpha != alpha0), the analytic ones about the reference condition
 * (coef6 at its file's 5000 kg: 0.35 %, doc/theory.md §7). A coefficient vehicle without
 * a nonlinear model has the three as missing, with the reason. */
START_TEST(lin6_roots_are_analytic_plus_integrators)
{
    static const char *const dirs[] = {"vehicles", "tests/data"};
    int checked = 0, missing = 0;
    for (int d = 0; d < 2; d++) {
        DIR *dir = opendir(srcpath(dirs[d]));
        ck_assert_ptr_nonnull(dir);
        struct dirent *de;
        while ((de = readdir(dir))) {
            size_t len = strlen(de->d_name);
            if (len < 5 || strcmp(de->d_name + len - 4, ".veh") != 0)
                continue;
            char rel[512];
            snprintf(rel, sizeof rel, "%s/%s", dirs[d], de->d_name);
            struct vehicle *v = load_only(srcpath(rel));
            if (v->tabs || vehicle_lon_source(v) != AXIS_COEFFICIENTS) {
                vehicle_free(v);
                continue;
            }
            char *err = NULL;
            ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s: %s", rel, err);
            if (analysis_find(&an, "lon6") < 0) {
                const char *why = analysis_why_missing(&an, "lon6");
                ck_assert_msg(why && strstr(why, "the linearized models: "), "%s: %s", rel,
                              why ? why : "lon6 neither built nor missing");
                ck_assert_ptr_nonnull(analysis_why_missing(&an, "lat6"));
                ck_assert_ptr_nonnull(analysis_why_missing(&an, "full12"));
                missing++;
                vehicle_free(v);
                continue;
            }
            ck_assert_msg(!isnan(vehicle_get(v, P_RHO)), "%s: the cross-check needs rho", rel);
            /* at the file's weight: the trim is not the reference, the roots differ */
            double off = roots_plus_zeros(&an, "lon6", "lon", 1, rel);
            double wfile = vehicle_get(v, P_MASS) * vehicle_get(v, P_G);
            vehicle_set(v, P_MASS, ref_weight(v) / vehicle_get(v, P_G));
            ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s: %s", rel, err);
            roots_plus_zeros(&an, "lat6", "lat", 1e-6, rel);
            roots_plus_zeros(&an, "lon6", "lon", 1e-6, rel);
            if (fabs(wfile / ref_weight(v) - 1) > 1e-3) /* the difference is the weight's */
                ck_assert_msg(off > 1e-4, "%s: at the file weight the roots differ by %g", rel,
                              off);
            /* full12: the lon and lat roots together, decoupled (coupling 0) */
            double complex l12[MODEL_MAX_N], l6[MODEL_MAX_N];
            ck_assert_int_eq(roots(&an, "full12", l12), 12);
            int n6 = roots(&an, "lon6", l6);
            n6 += roots(&an, "lat6", l6 + n6);
            ck_assert_int_eq(n6, 12);
            for (int i = 0; i < 12; i++) {
                double best = INFINITY;
                for (int j = 0; j < 12; j++)
                    best = fmin(best, cabs(l12[j] - l6[i]));
                ck_assert_msg(best <= 1e-9 * fmax(1, cabs(l6[i])), "%s: full12 misses %g%+gj",
                              rel, creal(l6[i]), cimag(l6[i]));
            }
            ck_assert_msg(an.lin_coupling < 1e-12, "%s: coupling %g", rel, an.lin_coupling);
            checked++;
            vehicle_free(v);
        }
        closedir(dir);
    }
    ck_assert_int_ge(checked, 2); /* coef6; ref0, trimmed at alpha0 = 0 */
    ck_assert_int_ge(missing, 1); /* loncoef: no lateral coefficients */
}
END_TEST

/* The mode names of the extra roots, and the models out of the default lists: modes,
 * compare and the edit reports without MODEL show lat and lon only. */
START_TEST(lin6_names_and_defaults)
{
    struct vehicle *v = load_veh("tests/data/coef6.veh", &an);
    static const char *const want[][6] = {
        {"lat6", "dutch_roll", "roll", "spiral", "heading", "crossrange"},
        {"lon6", "short_period", "phugoid", "range", "height", NULL},
    };
    for (int m = 0; m < 2; m++) {
        int k = analysis_find(&an, want[m][0]);
        ck_assert_int_ge(k, 0);
        for (int i = 1; i < 6 && want[m][i]; i++)
            ck_assert_msg(modes_find(&an.modes[k], want[m][i]), "%s has no %s", want[m][0],
                          want[m][i]);
        ck_assert(!analysis_is_full(&an, k) && analysis_is_any_full(&an, k));
    }
    int k = analysis_find(&an, "full12");
    static const char *const all[] = {"dutch_roll", "roll", "spiral", "short_period", "phugoid",
                                      "heading", "crossrange", "range", "height"};
    ck_assert_int_eq(an.modes[k].n, 9);
    for (int i = 0; i < 9; i++)
        ck_assert_msg(modes_find(&an.modes[k], all[i]), "full12 has no %s", all[i]);
    ck_assert(!analysis_is_full(&an, k));
    ck_assert(analysis_is_full(&an, analysis_find(&an, "lat")));
    ck_assert(analysis_is_full(&an, analysis_find(&an, "lon")));
    vehicle_free(v);
}
END_TEST

/* The F-16 (tabulated): its lon and lat are the linearization too, so lat6's roots are
 * lat's plus heading and crossrange; lon6 has the altitude h as a state, and the F-16's
 * forces depend on it (the density and the speed of sound of the 1976 atmosphere, the
 * engine tables in altitude): a height mode the 4th-order lon (no h) lacks, so its roots
 * differ by construction. Without that dependence (the h column of lon6's A zeroed) they
 * are lon's plus range and height at the origin. lon6 also has the engine's power lag
 * (state pow, residualized in lon): its root at -1/tau = -1 s^-1 at the trim's power (Stevens
 * & Lewis's RTAU = 1 below 25 % of power change), in both. The engine's angular momentum couples
 * lon and lat (coupling > 0). */
START_TEST(lin6_f16)
{
    struct vehicle *v = load_veh("vehicles/f16.veh", &an);
    roots_plus_zeros(&an, "lat6", "lat", 1e-6, "f16");
    int k = analysis_find(&an, "lon6");
    const struct mode *h = modes_find(&an.modes[k], "height");
    ck_assert_ptr_nonnull(h);
    ck_assert_msg(h->m.re < -1e-4 && h->m.re > -1e-2, "height root %g", h->m.re);
    ck_assert_msg(an.lin_coupling > 1e-5, "coupling %g", an.lin_coupling);
    double off = roots_plus(&an, "lon6", "lon", 1, "f16", 1, -1.0);
    ck_assert_msg(off > 1e-4 && off < 0.1, "f16: lon6 against lon %g", off);
    struct model *mo = &an.model[k];
    int jh = model_state(mo, "h");
    ck_assert_int_ge(jh, 0);
    for (int i = 0; i < mo->n; i++)
        MODEL_A(mo, i, jh) = 0;
    roots_plus(&an, "lon6", "lon", 1e-6, "f16 without the altitude's effect", 1, -1.0);
    vehicle_free(v);
}
END_TEST

/* What the F-16's 4th-order lon leaves out (lin_alt_gap): lon6's u', w' depend on h (the
 * ADC's density, the engine tables), so lon's pair (third_oscillatory) and its unstable
 * real root (phugoid_divergence) are those of lon6 moved by the altitude (-0.1507 +-
 * 0.1153j against -0.1523 +- 0.1225j: a damped frequency 5.8 % lower; 0.09755 against
 * 0.1025: 4.9 %); with the h column of lon6 zeroed there is no gap, and one entry of 1e-12
 * in it is a coupling again; coef6, whose density is fixed, has none. */
START_TEST(lin6_alt_gap_f16)
{
    struct vehicle *v = load_veh("vehicles/f16.veh", &an);
    int kl = analysis_find(&an, "lon"), k6 = analysis_find(&an, "lon6");
    ck_assert(kl >= 0 && k6 >= 0);
    struct lin_alt_gap g;
    char *err = NULL;
    ck_assert_msg(lin_alt_gap(&an.model[kl], &an.model[k6], &g, &err) == 0, "%s", err);
    ck_assert_int_eq(g.coupled, 1);
    ck_assert_str_eq(g.osc, "third_oscillatory");
    const struct mode *pl = modes_find(&an.modes[kl], g.osc);
    const struct mode *p6 = modes_find(&an.modes[k6], g.osc);
    ck_assert(pl && p6);
    assert_near(g.osc_wd_pct, 100 * (pl->m.im - p6->m.im) / p6->m.im, 1e-9);
    ck_assert_msg(g.osc_wd_pct < -5.5 && g.osc_wd_pct > -6.1, "pair %g %%", g.osc_wd_pct);
    ck_assert_str_eq(g.real, "phugoid_divergence");
    ck_assert_msg(g.real_lon > 0.0975 && g.real_lon < 0.0976, "real %g", g.real_lon);
    ck_assert_msg(g.real_lon6 > 0.1025 && g.real_lon6 < 0.1026, "real %g", g.real_lon6);
    assert_near(g.real_pct, 100 * (g.real_lon6 - g.real_lon) / g.real_lon6, 1e-12);
    struct model m6 = an.model[k6];
    int jh = model_state(&m6, "h");
    for (int i = 0; i < m6.n; i++)
        MODEL_A(&m6, i, jh) = 0;
    ck_assert_int_eq(lin_alt_gap(&an.model[kl], &m6, &g, &err), 0);
    ck_assert_int_eq(g.coupled, 0);
    ck_assert_msg(fabs(g.osc_wd_pct) < 1e-6 && g.real_pct < 1e-6, "%g %g", g.osc_wd_pct,
                  g.real_pct);
    MODEL_A(&m6, model_state(&m6, "w"), jh) = 1e-12;
    ck_assert_int_eq(lin_alt_gap(&an.model[kl], &m6, &g, &err), 0);
    ck_assert_int_eq(g.coupled, 1);
    vehicle_free(v);
    v = load_veh("tests/data/coef6.veh", &an);
    kl = analysis_find(&an, "lon");
    k6 = analysis_find(&an, "lon6");
    ck_assert_int_eq(lin_alt_gap(&an.model[kl], &an.model[k6], &g, &err), 0);
    ck_assert_int_eq(g.coupled, 0);
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("lin6");
    TCase *tc = tcase_create("lin6");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, lin6_roots_are_analytic_plus_integrators);
    tcase_add_test(tc, lin6_names_and_defaults);
    tcase_add_test(tc, lin6_f16);
    tcase_add_test(tc, lin6_alt_gap_f16);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
