/* testutil.h - shared helpers for the Check unit tests: tolerance comparisons, published
 * values to their printed figures, source-tree paths, and a TAP-reporting main. */
#ifndef SPLANE_TESTUTIL_H
#define SPLANE_TESTUTIL_H

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* |x - want| <= tol (tol 0: exactly equal) */
#define assert_near(x, want, tol)                                                             \
    do {                                                                                      \
        double x_ = (x), w_ = (want), t_ = (tol);                                             \
        ck_assert_msg(fabs(x_ - w_) <= t_, "%s = %.17g, expected %.17g (tol %g)", #x, x_, w_,  \
                      t_);                                                                    \
    } while (0)

/* |x - want| <= pct % of |want| */
#define assert_pct(x, want, pct)                                                              \
    do {                                                                                      \
        double xp_ = (x), wp_ = (want);                                                       \
        ck_assert_msg(fabs(xp_ - wp_) <= (pct) / 100.0 * fabs(wp_), "%s = %.6g, want %.6g",    \
                      #x, xp_, wp_);                                                          \
    } while (0)

/* x agrees with a published value printed to sig significant figures: within half a unit
 * of its last printed digit. */
#define assert_sig(x, published, sig)                                                        \
    do {                                                                                      \
        double x_ = (x), p_ = (published);                                                    \
        double u_ = 0.5 * pow(10.0, floor(log10(fabs(p_))) - ((sig)-1));                      \
        ck_assert_msg(fabs(x_ - p_) <= u_ * (1 + 1e-9), "%s = %.6g, published %.*g",         \
                      #x, x_, (sig), p_);                                                     \
    } while (0)

/* A path in the source tree ($top_srcdir, set by make check). */
static inline const char *srcpath(const char *rel)
{
    static char buf[4][1024];
    static int k;
    const char *top = getenv("top_srcdir");
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", top ? top : ".", rel);
    return buf[k];
}

/* Loads the vehicle file rel (a path in the source tree) and builds its analysis into an;
 * fails the test otherwise. Defined where the test includes io/vehfile.h and
 * core/analysis.h (TESTUTIL_VEHICLES). */
#ifdef TESTUTIL_VEHICLES
static inline struct vehicle *load_veh(const char *rel, struct analysis *an)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath(rel), &v, NULL, NULL, &e) == 0, "%s: %s", e.where,
                  e.msg);
    ck_assert_int_eq(analysis_build(v, an, NULL), 0);
    return v;
}
#endif

/* Runs line in s as the prompt would ("test:1" its location); *text gets stdout and stderr
 * (allocated). Returns the status. Defined where the test includes cmd/cmd.h
 * (TESTUTIL_CMD). */
#ifdef TESTUTIL_CMD
#include <string.h>
static inline int run_line(struct session *s, const char *line, char **text)
{
    struct out o;
    struct out_buffer b;
    out_init_buffer(&o, &b, 0);
    int rc = cmd_exec_line(s, line, "test:1", &o);
    *text = b.data ? b.data : strdup("");
    return rc;
}
#endif

/* Runs the suite with TAP on stdout; exit status 0 when every test passed. */
static inline int run_suite(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_set_tap(sr, "-");
    srunner_run_all(sr, CK_SILENT);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif
