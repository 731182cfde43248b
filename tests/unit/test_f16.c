/* test_f16.c - the tabulated model: interpolation and extrapolation of core/table.h, the
 * vehicle file's [table.*] sections and their errors, and the F-16 of Stevens & Lewis
 * (vehicles/f16.veh) against their published trims: Table 3.6-2 (level flight at sea
 * level, xcg = 0.35, 130 to 800 ft/s) and Table 3.6-3 (502 ft/s, xcg = 0.35, 0.30, 0.38);
 * its engine's power lag (Appendix A: TGEAR, PDOT, RTAU) in the trim, the nonlinear
 * responses and the linearization. */
#include "core/linearize.h"
#include "core/modes.h"
#include "core/nlsim.h"
#include "core/rigid.h"
#include "core/table.h"
#include "core/trim.h"
#include "io/vehfile.h"
#include "testutil.h"

#include <string.h>

#define D2R (M_PI / 180)

/* one variable: interpolation inside, linear extrapolation outside (both ends), and a table
 * odd in its variable */
START_TEST(table_1d)
{
    struct tab t = {.nvar = 1, .var = {TV_ALPHA}, .n = {3}, .bp = {{0, 10, 20}},
                    .data = {1, 3, 4}, .per = 1};
    double x[TV_COUNT] = {0};
    x[TV_ALPHA] = 5;
    assert_near(tab_eval(&t, x), 2, 1e-15);
    x[TV_ALPHA] = 20;
    assert_near(tab_eval(&t, x), 4, 1e-15);
    x[TV_ALPHA] = -10; /* the first segment's slope 0.2 */
    assert_near(tab_eval(&t, x), -1, 1e-15);
    x[TV_ALPHA] = 30; /* the last segment's slope 0.1 */
    assert_near(tab_eval(&t, x), 5, 1e-15);
    t.sym[0] = -1;
    x[TV_ALPHA] = -5;
    assert_near(tab_eval(&t, x), -2, 1e-15);
    t.sym[0] = 1;
    assert_near(tab_eval(&t, x), 2, 1e-15);
    struct tab c = {.nvar = 0, .data = {0.25}};
    assert_near(tab_eval(&c, x), 0.25, 0);
}
END_TEST

/* two variables: bilinear, exact for f = 1 + 2 a + 3 b + 0.5 a b (and so its extrapolation) */
START_TEST(table_2d_bilinear)
{
    struct tab t = {.nvar = 2, .var = {TV_DE, TV_ALPHA}, .n = {3, 4},
                    .bp = {{-10, 0, 10}, {-5, 0, 5, 15}}, .per = 1};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            double a = t.bp[0][i], b = t.bp[1][j];
            t.data[i * 4 + j] = 1 + 2 * a + 3 * b + 0.5 * a * b;
        }
    static const double pts[][2] = {{-3, 2}, {7.5, 12}, {-20, -8}, {14, 30}, {0, 0}};
    for (int k = 0; k < 5; k++) {
        double x[TV_COUNT] = {0}, a = pts[k][0], b = pts[k][1];
        x[TV_DE] = a, x[TV_ALPHA] = b;
        assert_near(tab_eval(&t, x), 1 + 2 * a + 3 * b + 0.5 * a * b, 1e-12);
    }
}
END_TEST

static const char HEAD[] = "[vehicle]\ntype = aircraft\nunits = US\n";

/* Parses HEAD + body; expects an error at line (of the whole text) containing what. */
static void bad(const char *body, int line, const char *what)
{
    char text[4096], where[64];
    snprintf(text, sizeof text, "%s%s", HEAD, body);
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_parse(text, "t.veh", &v, &e) == -1, "accepted:\n%s", body);
    snprintf(where, sizeof where, "t.veh:%d", line);
    ck_assert_msg(strcmp(e.where, where) == 0 && strstr(e.msg, what),
                  "%s: %s (expected %s: ...%s...)", e.where, e.msg, where, what);
    vehfile_error_clear(&e);
}

START_TEST(table_file_errors)
{
    /* line 4 is the first of the body */
    bad("[table.CX]\nrows = dE -10 0 10\ncols = alpha 0 5\ndata = 1 2\n  3 4 5\n  6 7\n", 8,
        "ragged: data row 2 has 3 entries, expected 2");
    bad("[table.CX]\ncols = alpha 0 5 5 10\ndata = 1 2 3 4\n", 5,
        "breakpoints of alpha must increase: 5 follows 5");
    bad("[table.CX]\ncols = alpha 0 10 5\ndata = 1 2 3\n", 5, "must increase: 5 follows 10");
    bad("[table.CX]\ncols = alpha 0 5 10\ndata = 1 2\n", 6, "ragged: data row 1 has 2 entries, "
        "expected 3");
    bad("[table.CX]\nrows = dE -10 0 10\ncols = alpha 0 5\ndata = 1 2\n  3 4\n", 7,
        "2 data rows, expected 3");
    bad("[table.CX]\ncols = alpha 0 5\n", 4, "missing required value 'data' in [table.CX]");
    bad("[table.CX]\ncols = alpha 0\ndata = 1\n", 5, "at least 2 breakpoints");
    bad("[table.CX]\ncols = gamma 0 5\ndata = 1 2\n", 5, "must name its variable first");
    bad("[table.CX]\ncols = alpha 0 5\ndata = 1 x\n", 6, "table CX:");
    bad("[table.CQ]\ndata = 1\n", 4, "unknown table [table.CQ]");
    bad("[table.Cl]\nrows = beta -5 0 5\ncols = alpha 0 5\ndata = 1 2\n 3 4\n 5 6\nodd = beta\n",
        10, "given for beta >= 0 only");
    bad("[table.Cl]\ncols = alpha 0 5\ndata = 1 2\nodd = beta\n", 7, "does not depend on beta");
    bad("[table.CX]\ncols = alpha 0 5\ndata = 1 2\nper = 20\n", 7, "per is for the control");
    bad("[table.CX]\ncols = alpha 0 5\ncols = alpha 0 5\ndata = 1 2\n", 6, "duplicate key 'cols'");
    bad("[table.CX]\ncols = alpha 0 5\nfoo = 1\n", 6, "unknown key 'foo' in [table.CX]");
    bad("[table.CX]\ndata = 1\n[table.CX]\ndata = 2\n", 6, "duplicate section [table.CX]");
    /* 33 entries: one more than a row may have */
    char big[512] = "[table.CX]\ndata =";
    for (int i = 0; i < TAB_MAX_BP + 1; i++)
        strcat(big, " 1");
    strcat(big, "\n");
    bad(big, 5, "a data row has more than 32 entries");
    bad("[table.CX]\ndata = 1\nper = 2\n  3\n", 7, "unexpected indented line");
}
END_TEST

static struct vehicle *load_f16(void)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath("vehicles/f16.veh"), &v, NULL, NULL, &e) == 0,
                  "%s: %s", e.where, e.msg);
    vehfile_error_clear(&e);
    return v;
}

static void trim_f16(const struct vehicle *v, double V, struct trim_result *tr)
{
    struct rigid_model rm;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    ck_assert(rm.tabulated && rm.engine);
    struct trim_spec sp = {V, 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, tr, &err) == 0, "V = %g: %s", V, err);
    ck_assert(tr->residual < 1e-10);
}

/* Stevens & Lewis, Aircraft Control and Simulation, Table 3.6-2: trimmed level flight of
 * the F-16 model at sea level, xcg = 0.35: V (ft/s), throttle, alpha (deg), dE (deg), as
 * printed. The values were confirmed from two independent public transcriptions of the
 * table (3rd ed., p. 193, the same table number as the 2nd ed.). */
static const double TABLE_3_6_2[16][4] = {
    {130, .816, 45.6, 20.1},    {140, .736, 40.3, -1.36},   {150, .619, 34.6, .173},
    {170, .464, 27.2, .621},    {200, .287, 19.7, .723},    {260, .148, 11.6, -.090},
    {300, .122, 8.49, -.591},   {350, .107, 5.87, -.539},   {400, .108, 4.16, -.591},
    {440, .113, 3.19, -.671},   {500, .137, 2.14, -.756},   {540, .160, 1.63, -.798},
    {600, .200, 1.04, -.846},   {640, .230, .742, -.871},   {700, .282, .382, -.900},
    {800, .378, -.045, -.943},
};
/* the unit of the last printed digit of each entry (throttle, alpha, dE) */
static const double UNIT_3_6_2[16][3] = {
    {.001, .1, .1},   {.001, .1, .01},   {.001, .1, .001}, {.001, .1, .001},
    {.001, .1, .001}, {.001, .1, .001},  {.001, .01, .001}, {.001, .01, .001},
    {.001, .01, .001}, {.001, .01, .001}, {.001, .01, .001}, {.001, .01, .001},
    {.001, .01, .001}, {.001, .001, .001}, {.001, .001, .001}, {.001, .001, .001},
};

/* Every entry to its printed precision (half a unit of its last digit). The book's printed
 * trims are those of its model with the mass of its program's RM = 1.57e-3 1/slug (W =
 * 20490.4 lbf; the 2nd ed.'s listing has WEIGHT = 20500) and its air-data computer (rho0 =
 * 2.377e-3 slug/ft^3, a = sqrt(1.4 * 1716.3 * 519) ft/s at sea level): vehicles/f16.veh has
 * both. With W = 20500 and the 1976 atmosphere 32 of the 48 entries agreed (alpha 3.3e-5
 * rad high at 502 ft/s, dE 20.24 deg at 130 ft/s); with W = 20490.4 and the 1976
 * atmosphere 44; with the ADC's density but the 1976 speed of sound 47 (500 ft/s throttle
 * 0.13752). The largest margin left: 0.49 of a unit (500 ft/s throttle, 600 ft/s alpha).
 * The independent Octave model (tests/bench/octave-f16.m, the book's Fortran arithmetic)
 * gives the same 48 and agrees with splane to 3.5e-7 deg in alpha and 2e-6 deg in dE (130
 * ft/s), all of it the book's RTOD = 57.29578: with 180/pi the two agree to the 10 digits
 * printed. */
START_TEST(f16_trim_table_3_6_2)
{
    struct vehicle *v = load_f16();
    for (int k = 0; k < 16; k++) {
        const double *b = TABLE_3_6_2[k], *u = UNIT_3_6_2[k];
        struct trim_result tr;
        trim_f16(v, b[0], &tr);
        double got[3] = {tr.u[RB_DT], tr.alpha / D2R, tr.u[RB_DE] / D2R};
        for (int i = 0; i < 3; i++) {
            double d = fabs(got[i] - b[i + 1]), tol = 0.5 * u[i] * (1 + 1e-9);
            ck_assert_msg(d <= tol, "V = %g: %s = %.6g, Table 3.6-2 %.4g (|d| = %.3g, bound "
                          "%.3g)", b[0], i == 0 ? "throttle" : i == 1 ? "alpha" : "dE", got[i],
                          b[i + 1], d, tol);
        }
        /* level flight: theta = alpha, no sideslip, the throttle inside its range */
        assert_near(tr.theta, tr.alpha, 1e-12);
        ck_assert(tr.u[RB_DT] > 0 && tr.u[RB_DT] < 1);
    }
    vehicle_free(v);
}
END_TEST

/* Stevens & Lewis Table 3.6-3, 502 ft/s, sea level: alpha (rad), throttle, dE (deg) at
 * xcg = 0.35, 0.30 and 0.38 (confirmed from one public transcription only), every entry to
 * its printed precision (half a unit of its last digit; with W = 20500 and the 1976
 * atmosphere alpha was 3.3e-5 to 3.7e-5 rad high). */
START_TEST(f16_trim_table_3_6_3)
{
    static const double book[3][4] = {
        {0.35, 0.03691, 0.1385, -0.7588},
        {0.30, 0.03936, 0.1485, -1.931},
        {0.38, 0.03544, 0.1325, -0.05590},
    };
    static const double half[3][3] = {
        {0.5e-5, 0.5e-4, 0.5e-4}, {0.5e-5, 0.5e-4, 0.5e-3}, {0.5e-5, 0.5e-4, 0.5e-5}};
    struct vehicle *v = load_f16();
    for (int k = 0; k < 3; k++) {
        vehicle_set(v, P_XCG, book[k][0]);
        struct trim_result tr;
        trim_f16(v, 502, &tr);
        double got[3] = {tr.alpha, tr.u[RB_DT], tr.u[RB_DE] / D2R};
        for (int i = 0; i < 3; i++)
            ck_assert_msg(fabs(got[i] - book[k][i + 1]) <= half[k][i] * (1 + 1e-9),
                          "xcg %g: quantity %d = %.7g, Table 3.6-3 %.4g", book[k][0], i, got[i],
                          book[k][i + 1]);
    }
    vehicle_free(v);
}
END_TEST

/* The check case of Stevens & Lewis's subroutine F (2nd ed., §3.6; the same in the public
 * transcriptions of the book's program): the state derivatives at VT = 500 ft/s, alpha 0.5,
 * beta -0.2, phi -1, theta 1, psi -1 rad, P 0.7, Q -0.8, R 0.9 rad/s, h 10,000 ft, POW 90 %,
 * throttle 0.9, dE 20, dA -15, dR -20 deg, xcg 0.4, printed to 7 digits: every term of the
 * build-up (sideslip, the three controls, damping, the c.g. shift, HX, the ADC and the
 * thrust at altitude, and the engine power's lag: POW' of POW = 90 % against the command
 * TGEAR(0.9) = 78.26 %). The book's numbers come from the 1st
 * ed.'s rounded inertia constants c1..c9, 2e-4 off the inertias' own, so the rate
 * derivatives P', Q', R' are compared with the book to 2.1e-4 and, to 1e-7, with the
 * independent Octave model with the inertias (tests/bench/octave-f16.m check, inertia=J,
 * to 10 digits); the others with the book to its 7 digits (single precision: within 5e-7;
 * measured: 2.5e-7 at most, phi'). */
START_TEST(f16_check_case_subroutine_f)
{
    static const double book[13] = {-75.23724, -0.8813491, -0.4759990, 2.505734, 0.3250820,
                                    2.145926, 12.62679, 0.9649671, 0.5809759, 342.4439,
                                    -266.7707, 248.1241, -58.68999};
    static const double octave_J[3] = {12.62426584, 0.9649046956, 0.580915711};
    struct vehicle *v = load_f16();
    vehicle_set(v, P_XCG, 0.4);
    struct rigid_model rm;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    double VT = 500, al = 0.5, be = -0.2;
    double x[RB_NX] = {VT * cos(al) * cos(be), VT * sin(be), VT * sin(al) * cos(be), 0.7, -0.8,
                       0.9, -1, 1, -1, 1000, 900, 10000, 90};
    double u[RB_NU] = {20 * D2R, -15 * D2R, -20 * D2R, 0.9, 0, 0, 0};
    double xd[RB_NX];
    ck_assert(rigid_deriv(&rm, x, u, xd, NULL) == 0);
    /* the book's VT', alpha', beta' of u', v', w' */
    double uu = x[RB_U], vv = x[RB_V], ww = x[RB_W], dum = uu * uu + ww * ww;
    double vtd = (uu * xd[RB_U] + vv * xd[RB_V] + ww * xd[RB_W]) / VT;
    double got[13] = {vtd, (uu * xd[RB_W] - ww * xd[RB_U]) / dum,
                      (VT * xd[RB_V] - vv * vtd) * cos(be) / dum, xd[RB_PHI], xd[RB_THETA],
                      xd[RB_PSI], xd[RB_P], xd[RB_Q], xd[RB_R], xd[RB_XN], xd[RB_YE], xd[RB_H],
                      xd[RB_POW]};
    ck_assert(rm.lag); /* vehicles/f16.veh: power_lag = yes */
    for (int i = 0; i < 13; i++) {
        double tol = (i >= 6 && i <= 8 ? 2.1e-4 : 5e-7) * fabs(book[i]);
        ck_assert_msg(fabs(got[i] - book[i]) <= tol, "xd(%d) = %.8g, book %.7g (|d| = %.2g > "
                      "%.2g)", i + 1, got[i], book[i], fabs(got[i] - book[i]), tol);
    }
    for (int i = 0; i < 3; i++) /* the book's RTOD = 57.29578 in Octave: 6e-8 */
        assert_near(got[6 + i], octave_J[i], 1e-7 * fabs(octave_J[i]));
    vehicle_free(v);
}
END_TEST

/* The coordinated turn of Stevens & Lewis: Table 3.6-3's fourth column (502 ft/s, sea
 * level, xcg = 0.30, turn rate 0.3 rad/s) and the trimmed state their Example 3.6-2 prints
 * (xcg = 0.35), both confirmed from one public transcription only (a Julia implementation's
 * tests). Order: alpha, beta, phi, theta, p, q, r (rad, rad/s), throttle, dE, dA, dR (deg).
 * Measured against the table (xcg 0.30, printed to 4 digits): every quantity to its printed
 * precision but dA (0.098887 against 0.09891: 2.3e-5, 4.6 units of the last digit); against
 * the Example's 7 digits (xcg 0.35): the state to 2e-7 (alpha 5e-10 rad), the controls less
 * well: throttle 8e-8, dE 1.8e-6 deg, dA 1.1e-5 deg,
 * dR 2.4e-6 deg. The printed turns are not exact roots of the book's model: evaluated in it
 * (tests/bench/octave-f16.m turnbook), the Example's printed state and controls leave a
 * roll acceleration P' = -4.9e-6 rad/s^2 (2.0e-7 with the 1st ed.'s rounded inertia
 * constants c1..c9, which the book's check case of subroutine F shows its numbers used;
 * Q' -2.0e-7, R' 5.0e-8) where the exact trim rounded to the same 7 digits leaves 1e-8
 * (Q' 5e-9, R' 6e-10); the table's column leaves P' = 3.3e-5 against 5.8e-7 for the exact
 * trim at 4 digits (3.8e-5 against 4.5e-6 with c1..c9): the lateral trim (beta, dA, dR) of
 * the book's minimization stopped at a cost. The tolerances are the differences above
 * rounded up. */
START_TEST(f16_turn_table_3_6_3)
{
    static const double book[2][12] = {
        {0.30, 0.2485, 4.8e-4, 1.367, 0.05185, -0.01555, 0.2934, 0.06071, 0.8499, -6.256,
         0.09891, -0.4218},
        {0.35, 0.2392628, 0.0005061803, 1.366289, 0.05000808, -0.01499617, 0.2933811,
         0.06084932, 0.8349601, -1.481766, 0.09553108, -0.4118124},
    };
    static const double tol[2][11] = {
        {5e-5, 5e-6, 5e-4, 5e-6, 5e-6, 5e-5, 5e-6, 5e-5, 5e-4, 3e-5, 5e-5},
        {1e-9, 1e-7, 5e-7, 1e-7, 5e-8, 5e-8, 5e-8, 2e-7, 3e-6, 1.5e-5, 3e-6},
    };
    struct vehicle *v = load_f16();
    for (int k = 0; k < 2; k++) {
        vehicle_set(v, P_XCG, book[k][0]);
        struct rigid_model rm;
        struct trim_result tr;
        char *err = NULL;
        ck_assert(rigid_from_vehicle(v, &rm, &err) == 0);
        struct trim_spec sp = {502, 0, 0};
        ck_assert_msg(trim_turn(&rm, &sp, 0.3, &tr, &err) == 0, "%s", err);
        ck_assert(tr.residual < 1e-10);
        double got[11] = {tr.alpha, tr.beta, tr.phi, tr.theta, tr.x[RB_P], tr.x[RB_Q],
                          tr.x[RB_R], tr.u[RB_DT], tr.u[RB_DE] / D2R, tr.u[RB_DA] / D2R,
                          tr.u[RB_DR] / D2R};
        for (int i = 0; i < 11; i++)
            ck_assert_msg(fabs(got[i] - book[k][i + 1]) <= tol[k][i],
                          "xcg %g: quantity %d = %.7g, book %.7g (|d| = %.2g > %.2g)",
                          book[k][0], i, got[i], book[k][i + 1], fabs(got[i] - book[k][i + 1]),
                          tol[k][i]);
        assert_near(tr.xdot[RB_PSI], 0.3, 1e-12);
        assert_near(tr.xdot[RB_H], 0, 1e-9);
        ck_assert(fabs(tr.air.F[1]) < 1e-8 * rm.m * rm.g); /* coordinated: no side force */
    }
    /* too tight: 30 deg/s needs more than full throttle */
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert(rigid_from_vehicle(v, &rm, &err) == 0);
    struct trim_spec sp = {502, 0, 0};
    ck_assert_int_eq(trim_turn(&rm, &sp, 30 * D2R, &tr, &err), -1);
    ck_assert_msg(strstr(err, "throttle") && strstr(err, "axial force"), "%s", err);
    free(err);
    vehicle_free(v);
}
END_TEST

/* The linearization at 502 ft/s, xcg = 0.35: the symmetric equations of motion decouple but
 * for the engine's gyroscopic terms (HX = 160 slug ft^2/s couples q and r); without them
 * the coupling vanishes. */
START_TEST(f16_linearize_coupling)
{
    struct vehicle *v = load_f16();
    struct rigid_model rm;
    struct trim_result tr;
    static struct lin_result lin;
    char *err = NULL;
    ck_assert(rigid_from_vehicle(v, &rm, &err) == 0);
    struct trim_spec sp = {502, 0, 0};
    ck_assert(trim_straight(&rm, &sp, &tr, &err) == 0);
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    ck_assert(lin.coupling > 1e-5);
    rm.hx = 0;
    ck_assert(linearize(&rm, tr.x, tr.u, &lin, &err) == 0);
    ck_assert_msg(lin.coupling < 1e-9, "coupling %g", lin.coupling);
    vehicle_free(v);
}
END_TEST


/* The book's engine power lag, written out here from Stevens & Lewis, 2nd ed., Appendix A
 * (functions TGEAR, PDOT, RTAU) as the test's reference: the power P (%) toward the command
 * TGEAR(throttle). */
static double book_tgear(double thtl)
{
    return thtl <= 0.77 ? 64.94 * thtl : 217.38 * thtl - 117.38;
}

static double book_rtau(double dp)
{
    if (dp <= 25)
        return 1.0;
    if (dp >= 50)
        return 0.1;
    return 1.9 - 0.036 * dp;
}

static double book_pdot(double p3, double p1)
{
    double t, p2;
    if (p1 >= 50) {
        if (p3 >= 50)
            t = 5, p2 = p1;
        else
            p2 = 60, t = book_rtau(p2 - p3);
    } else {
        if (p3 >= 50)
            t = 5, p2 = 40;
        else
            p2 = p1, t = book_rtau(p2 - p3);
    }
    return t * (p2 - p3);
}

/* The power of the book's lag from p0 under the throttle thtl at times t[0..n-1] (classic
 * Runge-Kutta, 1e-4 s steps: its error, O(h^4), far below the tolerances below; the
 * right-hand side is discontinuous only where P crosses 50 %, an O(h) error of at most
 * 1e-4 * |the jump of P'| there). */
static void book_power(double p0, double thtl, const double *t, int n, double *out)
{
    const double h = 1e-4, c = book_tgear(thtl);
    double p = p0, tt = 0;
    for (int k = 0; k < n; k++) {
        while (tt < t[k] - 1e-12) {
            double hh = fmin(h, t[k] - tt);
            double k1 = book_pdot(p, c), k2 = book_pdot(p + hh / 2 * k1, c);
            double k3 = book_pdot(p + hh / 2 * k2, c), k4 = book_pdot(p + hh * k3, c);
            p += hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            tt += hh;
        }
        out[k] = p;
    }
}

/* The F-16's model, trimmed level at V, sea level. */
static void f16_trimmed(const struct vehicle *v, double V, struct rigid_model *rm,
                        struct trim_result *tr)
{
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, rm, &err) == 0, "%s", err);
    ck_assert(rm->engine && rm->lag && rigid_nx(rm) == 13);
    struct trim_spec sp = {V, 0, 0};
    ck_assert_msg(trim_straight(rm, &sp, tr, &err) == 0, "V = %g: %s", V, err);
}

/* The trim's power is the commanded one, pow = TGEAR(throttle), and pow' = 0 (Stevens &
 * Lewis's trim sets their 13th state so): 64.94 throttle at 502 ft/s (9.0 %) and 800 ft/s
 * (24.5 %), to rounding (the table power has 64.94 as its first slope, exactly), and
 * 217.38 throttle - 117.38 at 130 ft/s (60.0 %, afterburner) within the table's 0.0013 %
 * of the joined lines (vehicles/f16.veh); the thrust is that of the static model. */
START_TEST(f16_trim_power_is_commanded)
{
    struct vehicle *v = load_f16();
    static const double Vs[3] = {502, 800, 130};
    for (int i = 0; i < 3; i++) {
        struct rigid_model rm;
        struct trim_result tr;
        f16_trimmed(v, Vs[i], &rm, &tr);
        double thr = tr.u[RB_DT], P = tr.x[RB_POW];
        ck_assert_msg(fabs(P - book_tgear(thr)) <= (thr <= 0.77 ? 1e-12 * P : 1.3e-3),
                      "V = %g: pow %.9g, TGEAR(%.9g) = %.9g", Vs[i], P, thr, book_tgear(thr));
        ck_assert(fabs(P - rigid_power_cmd(&rm, tr.u)) <= 1e-12 * P);
        ck_assert_msg(tr.xdot[RB_POW] == 0, "V = %g: pow' = %g", Vs[i], tr.xdot[RB_POW]);
        /* the static model (no lag) trims the same: same throttle, same thrust */
        struct rigid_model rs = rm;
        struct trim_result ts;
        rs.lag = 0;
        struct trim_spec sp = {Vs[i], 0, 0};
        char *err = NULL;
        ck_assert(trim_straight(&rs, &sp, &ts, &err) == 0);
        ck_assert(ts.x[RB_POW] == 0 && rigid_nx(&rs) == 12);
        assert_near(ts.u[RB_DT], thr, 1e-12);
        assert_near(ts.air.thrust, tr.air.thrust, 1e-9 * tr.air.thrust);
    }
    vehicle_free(v);
}
END_TEST

/* A throttle step from the trim: the nonlinear model's power follows the book's lag. At
 * 502 ft/s (9.0 %) a step of 0.1 commands 15.49 %, a change under 25 %: 1/tau = RTAU = 1,
 * pow = Pc - (Pc - P0) e^-t (tau = 1 s); at 130 ft/s (60.0 %, afterburner) +0.05 commands
 * 70.9 %: tau = 0.2 s. Both within 1e-6 % of the exponential, and its time constant from
 * the response (t at 63.2 % of the change) within 1e-4 s. Through the 50 % threshold (up:
 * 9 % to 64.9 %, aimed at 60 % with RTAU(60 - P) until 50 %, then tau = 0.2 s; down: 60 %
 * to 0 %, aimed at 40 % with tau = 0.2 s until 50 %, then tau = 1 s) the power is the
 * book's lag integrated apart (within 2e-3 %, its crossing error). */
START_TEST(f16_power_lag_step)
{
    struct vehicle *v = load_f16();
    static const struct {
        double V, step, tmax, tau; /* tau 0: through the threshold, against the book's */
    } cs[] = {{502, 0.1, 5, 1.0}, {130, 0.05, 1.5, 0.2}, {502, 0.7, 8, 0}, {130, -0.81, 3, 0}};
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        struct rigid_model rm;
        struct trim_result tr;
        f16_trimmed(v, cs[i].V, &rm, &tr);
        struct nlsim_spec ns = {.kind = NLS_STEP, .input = RB_DT, .amp = cs[i].step,
                                .tmax = cs[i].tmax, .dt = 0.01, .method = NUM_ODE_RK8PD};
        struct nlsim_result nr;
        char *err = NULL;
        ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &nr, &err) == 0, "%s", err);
        double P0 = tr.x[RB_POW], thr = tr.u[RB_DT] + cs[i].step, Pc = book_tgear(thr);
        if (thr > 0.77) /* the table's power, within 0.0013 % of TGEAR's */
            Pc = rigid_power_cmd(&rm, (double[RB_NU]){[RB_DT] = thr});
        double *ref = malloc(sizeof(double) * (size_t)nr.npts);
        ck_assert_ptr_nonnull(ref);
        book_power(P0, thr, nr.t, nr.npts, ref);
        double worst = 0, t63 = NAN;
        for (int k = 0; k < nr.npts; k++) {
            double P = nr.x[(size_t)k * RB_NX + RB_POW], t = nr.t[k];
            if (cs[i].tau > 0) {
                double want = Pc - (Pc - P0) * exp(-t / cs[i].tau);
                worst = fmax(worst, fabs(P - want));
                /* the 1 - 1/e point, interpolated between output points */
                double f = (P - P0) / (Pc - P0), fe = 1 - exp(-1.0);
                if (k > 0 && isnan(t63) && f >= fe) {
                    double Pp = nr.x[(size_t)(k - 1) * RB_NX + RB_POW];
                    double fp = (Pp - P0) / (Pc - P0);
                    t63 = nr.t[k - 1] + (fe - fp) / (f - fp) * (t - nr.t[k - 1]);
                }
            } else {
                worst = fmax(worst, fabs(P - ref[k]));
            }
        }
        free(ref);
        double Pend = nr.x[(size_t)(nr.npts - 1) * RB_NX + RB_POW];
        nlsim_free(&nr);
        if (cs[i].tau > 0) {
            ck_assert_msg(worst < 1e-6, "case %zu: pow off the exponential by %g %%", i, worst);
            ck_assert_msg(fabs(t63 - cs[i].tau) < 1e-4, "case %zu: tau %g s, want %g s", i, t63,
                          cs[i].tau);
        } else {
            ck_assert_msg(worst < 2e-3, "case %zu: pow off the book's lag by %g %%", i, worst);
            /* and it has gone through the threshold to near the command */
            ck_assert_msg((P0 - 50) * (Pend - 50) < 0 && fabs(Pend - Pc) < 0.05 * fabs(Pc - P0),
                          "case %zu: pow %g -> %g, command %g", i, P0, Pend, Pc);
        }
    }
    vehicle_free(v);
}
END_TEST

/* A trim just below military power (a 31.228 deg climb at 502 ft/s: 49.9999 %): the
 * power lag's row comes from its law, within the branch of PDOT it is in (below 50 %: 1/tau
 * = RTAU(0) = 1), not from a difference across the law's jump at 50 %, which read an
 * engine root of -8e4 /s and took lon's thrust column to nothing. */
START_TEST(f16_linearized_below_military_power)
{
    struct vehicle *v = load_f16();
    struct rigid_model rm;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    static struct lin_result lin[2];
    static const double gam[2] = {31.228, 31.2};
    for (int k = 0; k < 2; k++) {
        struct trim_spec sp = {502, 0, gam[k] * D2R};
        struct trim_result tr;
        ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
        ck_assert(tr.x[RB_POW] < 50 && tr.x[RB_POW] > (k ? 49.9 : 49.999));
        ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin[k], &err) == 0, "%s", err);
        assert_near(MODEL_A(&lin[k].full12, RB_POW, RB_POW), -1, 1e-12);
        ck_assert_msg(lin[k].trunc < 1e-4, "truncation %g", lin[k].trunc); /* 0.17 across the jump */
    }
    int ju = model_state(&lin[0].lon, "u"), jt = model_input(&lin[0].lon, "dT");
    double b0 = MODEL_B(&lin[0].lon, ju, jt), b1 = MODEL_B(&lin[1].lon, ju, jt);
    ck_assert_msg(fabs(b0 - b1) < 1e-3 * fabs(b1), "B(u, dT) %g against %g", b0, b1);
    vehicle_free(v);
}
END_TEST

/* The linearization with the power lag (Stevens & Lewis linearize their F-16 with the 13th
 * state): full12 and lon6 carry pow, its root -1/tau, "engine": -1 at 502 ft/s (RTAU = 1
 * below 50 %), -5 at 130 ft/s (afterburner: 1/tau = 5); the power row holds dpow/dthrottle
 * = TGEAR's slope (64.94 below 0.77 of throttle) and nothing from the rigid states; the
 * 4th-order lon stays 4 states, the lag residualized: its dT column is the static
 * model's. */
START_TEST(f16_linearized_engine_root)
{
    struct vehicle *v = load_f16();
    static const double Vs[2] = {502, 130}, root[2] = {-1, -5};
    for (int c = 0; c < 2; c++) {
        struct rigid_model rm;
        struct trim_result tr;
        static struct lin_result lin, ls;
        char *err = NULL;
        f16_trimmed(v, Vs[c], &rm, &tr);
        ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
        const struct model *f = &lin.full12;
        ck_assert_int_eq(f->n, 13);
        int jp = model_state(f, "pow"), jt = model_input(f, "dT");
        ck_assert_int_eq(jp, RB_POW);
        ck_assert(jt >= 0);
        assert_near(MODEL_A(f, jp, jp), root[c], 1e-7);
        for (int j = 0; j < RB_POW; j++)
            ck_assert_msg(MODEL_A(f, jp, j) == 0, "A(pow, %s) = %g", f->state[j],
                          MODEL_A(f, jp, j));
        if (c == 0)
            assert_near(MODEL_B(f, jp, jt), -root[c] * 64.94, 1e-6);
        static struct modes ms;
        ck_assert(modes_identify(f, &ms, &err) == 0);
        const struct mode *e = modes_find(&ms, "engine");
        ck_assert_ptr_nonnull(e);
        assert_near(creal(e->lambda), root[c], 1e-7);
        assert_near(e->m.tau, -1 / root[c], 1e-6);
        ck_assert_int_eq(lin.lon6.n, 7);
        ck_assert(modes_identify(&lin.lon6, &ms, &err) == 0);
        ck_assert_ptr_nonnull(modes_find(&ms, "engine"));
        assert_near(creal(modes_find(&ms, "engine")->lambda), root[c], 1e-7);
        /* the 4th-order lon: no pow, no engine root, dT as the static model's */
        ck_assert_int_eq(lin.lon.n, 4);
        ck_assert_int_lt(model_state(&lin.lon, "pow"), 0);
        ck_assert(modes_identify(&lin.lon, &ms, &err) == 0);
        ck_assert_ptr_null(modes_find(&ms, "engine"));
        ck_assert_int_eq(lin.lonp.n, 5);
        struct rigid_model rs = rm;
        rs.lag = 0;
        ck_assert(linearize(&rs, tr.x, tr.u, &ls, &err) == 0);
        ck_assert_int_eq(ls.full12.n, 12);
        ck_assert_int_eq(ls.lonp.n, 0);
        int kt = model_input(&lin.lon, "dT");
        double bmax = 0;
        for (int i = 0; i < 4; i++)
            bmax = fmax(bmax, fabs(MODEL_B(&ls.lon, i, kt)));
        ck_assert(bmax > 0);
        for (int i = 0; i < 4; i++) {
            assert_near(MODEL_B(&lin.lon, i, kt), MODEL_B(&ls.lon, i, kt), 1e-6 * bmax);
            for (int j = 0; j < 4; j++)
                assert_near(MODEL_A(&lin.lon, i, j), MODEL_A(&ls.lon, i, j),
                            1e-9 * fmax(1, fabs(MODEL_A(&ls.lon, i, j))));
        }
    }
    vehicle_free(v);
}
END_TEST

/* A tabulated vehicle without power_lag keeps static thrust (12 states); the lag needs the
 * engine tables, and a power table of the throttle alone. */
START_TEST(f16_power_lag_key)
{
    struct vehicle *v = load_f16();
    struct rigid_model rm;
    char *err = NULL;
    vehicle_set(v, P_POWER_LAG, 0);
    ck_assert(rigid_from_vehicle(v, &rm, &err) == 0);
    ck_assert(rm.engine && !rm.lag && rigid_nx(&rm) == 12);
    double x[RB_NX] = {[RB_U] = 502, [RB_POW] = 77}, u[RB_NU] = {[RB_DT] = 0.2}, xd[RB_NX];
    struct rigid_air a1, a2;
    ck_assert(rigid_deriv(&rm, x, u, xd, &a1) == 0);
    ck_assert(xd[RB_POW] == 0); /* pow is not a state: ignored, no derivative */
    x[RB_POW] = 0;
    ck_assert(rigid_deriv(&rm, x, u, xd, &a2) == 0);
    ck_assert(a1.thrust == a2.thrust);
    vehicle_set(v, P_POWER_LAG, 1);
    ck_assert(rigid_from_vehicle(v, &rm, &err) == 0);
    ck_assert(rigid_deriv(&rm, x, u, xd, &a1) == 0);
    assert_near(xd[RB_POW], book_pdot(0, book_tgear(0.2)), 1e-9); /* 12.988 %/s */
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("f16");
    TCase *tc = tcase_create("f16");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, table_1d);
    tcase_add_test(tc, table_2d_bilinear);
    tcase_add_test(tc, table_file_errors);
    tcase_add_test(tc, f16_trim_table_3_6_2);
    tcase_add_test(tc, f16_trim_table_3_6_3);
    tcase_add_test(tc, f16_check_case_subroutine_f);
    tcase_add_test(tc, f16_linearize_coupling);
    tcase_add_test(tc, f16_turn_table_3_6_3);
    tcase_add_test(tc, f16_trim_power_is_commanded);
    tcase_add_test(tc, f16_power_lag_step);
    tcase_add_test(tc, f16_linearized_engine_root);
    tcase_add_test(tc, f16_linearized_below_military_power);
    tcase_add_test(tc, f16_power_lag_key);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
