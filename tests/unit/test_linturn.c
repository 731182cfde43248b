/* test_linturn.c - the linearization about any steady flight condition, the coordinated turn
 * included (src/core/linearize.c, doc/theory.md §7): the lon/lat coupling
 * blocks of full12 are zero in straight flight and clearly not in a 10 deg/s turn (coef6
 * and the F-16); in a turn lon6, lat6 (and the F-16's lon, lat) are missing with the
 * reason; full12's roots are mirror-symmetric in the turn's direction and tend to the
 * straight-flight roots as the turn rate goes to 0; and an independent check of the turn
 * Jacobian: full12's response against the nonlinear rigid body's for a small perturbation
 * about the turn differs by the second order in the amplitude; the steady sideslip alike;
 * and the nonlinear case of core/nlsim.h (the trim, the axis model, the run) set up and run
 * without the command layer. trim_solve (src/core/trim.c): each kind is its solver's trim,
 * bit for bit; the vehicle's rule (TRIM_AUTO) at its boundaries (turn and beta 0 or not); a
 * turn with a sideslip refused; the turn at rate 0 and the sideslip of 0 (the same six
 * equations) agree. */
#define TESTUTIL_VEHICLES
#include "core/analysis.h"
#include "core/linearize.h"
#include "core/nlsim.h"
#include "core/sim.h"
#include "io/vehfile.h"
#include "num/linalg.h"
#include "testutil.h"

#include <complex.h>
#include <string.h>

#define D2R (M_PI / 180)

static struct analysis an;   /* large: not on the stack */
static struct lin_result lin; /* likewise */

static struct vehicle *load_only(const char *rel)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath(rel), &v, NULL, NULL, &e) == 0, "%s: %s", e.where,
                  e.msg);
    vehfile_error_clear(&e);
    return v;
}

/* Trims v at [flight] V, h = 0, level, turning at turn deg/s, and linearizes it into lin
 * (the trim into *tr when not NULL) and *rm. */
static void lin_turn(const struct vehicle *v, double turn, struct rigid_model *rm,
                     struct trim_result *tr)
{
    struct trim_result t;
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, rm, &err) == 0, "%s", err);
    struct trim_request rq = {.at = sp, .turn = turn * D2R};
    ck_assert_msg(trim_solve(rm, &rq, &t, &err) == 0, "%s", err);
    ck_assert_msg(linearize(rm, t.x, t.u, &lin, &err) == 0, "%s", err);
    if (tr)
        *tr = t;
}

/* The roots of full12 (lin) into l; their count (12, or 13 with the engine's power). */
static int roots12(double complex *l)
{
    struct num_eig e = {0};
    char *err = NULL;
    ck_assert_msg(num_eig_solve(lin.full12.a, lin.full12.n, 0, &e, &err) == 0, "%s", err);
    for (int i = 0; i < e.n; i++)
        l[i] = e.lambda[i];
    int n = e.n;
    num_eig_free(&e);
    return n;
}

/* The largest distance between the roots a and b (n each), matched one to one, nearest
 * first. */
static double root_dist(const double complex *a, const double complex *b, int n)
{
    int used[MODEL_MAX_N] = {0};
    double worst = 0;
    for (int i = 0; i < n; i++) {
        int best = -1;
        for (int j = 0; j < n; j++)
            if (!used[j] && (best < 0 || cabs(b[j] - a[i]) < cabs(b[best] - a[i])))
                best = j;
        used[best] = 1;
        worst = fmax(worst, cabs(b[best] - a[i]));
    }
    return worst;
}

START_TEST(coupling_blocks_straight_and_turn)
{
    static const char *const files[2] = {"tests/data/coef6.veh", "vehicles/f16.veh"};
    for (int f = 0; f < 2; f++) {
        struct vehicle *v = load_only(files[f]);
        if (f) /* the F-16's engine rotor couples the axes gyroscopically: off here */
            vehicle_set(v, P_HX, 0);
        struct rigid_model rm;
        lin_turn(v, 0, &rm, NULL);
        ck_assert_msg(lin.symmetric, "%s: straight flight not symmetric", files[f]);
        ck_assert_msg(lin.lonlat <= 1e-12 && lin.latlon <= 1e-12 && lin.coupling <= 1e-12,
                      "%s straight: blocks %g %g, coupling %g", files[f], lin.lonlat,
                      lin.latlon, lin.coupling);
        lin_turn(v, 10, &rm, NULL);
        ck_assert_msg(!lin.symmetric, "%s: a turn taken as symmetric", files[f]);
        ck_assert_msg(lin.lonlat > 0.1 && lin.latlon > 0.1 && lin.coupling > 0.01,
                      "%s turn: blocks %g %g, coupling %g", files[f], lin.lonlat, lin.latlon,
                      lin.coupling);
        /* the blocks are those of the scaled F: the norms of coupling's numerator */
        double all = hypot(lin.lonlat, lin.latlon) / lin.coupling;
        ck_assert_msg(all > hypot(lin.lonlat, lin.latlon), "%s", files[f]);
        ck_assert_int_eq(lin.lon.n, 0);
        ck_assert_int_eq(lin.lat.n, 0);
        vehicle_free(v);
    }
}
END_TEST

START_TEST(turn_models_missing_with_reason)
{
    struct vehicle *v = load_only("tests/data/coef6.veh");
    vehicle_set(v, P_TRIM_TURN, 10);
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    ck_assert_int_ge(analysis_find(&an, "full12"), 0);
    ck_assert_int_ge(analysis_find(&an, "lon"), 0); /* the analytic ones stay */
    ck_assert_int_ge(analysis_find(&an, "lat"), 0);
    for (int k = 0; k < 2; k++) {
        const char *name = k ? "lat6" : "lon6", *why = analysis_why_missing(&an, name);
        ck_assert_int_lt(analysis_find(&an, name), 0);
        ck_assert_msg(why && strstr(why, "a turn or a sideslip couples the axes (coupling 0.") &&
                          strstr(why, "use full12"),
                      "%s: %s", name, why ? why : "(none)");
    }
    ck_assert_msg(an.lin_coupling > 0.1, "coupling %g", an.lin_coupling);
    vehicle_set(v, P_TRIM_TURN, 0);
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    ck_assert_int_ge(analysis_find(&an, "lon6"), 0);
    vehicle_free(v);

    v = load_only("vehicles/f16.veh");
    vehicle_set(v, P_TRIM_TURN, 10);
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    ck_assert_int_ge(analysis_find(&an, "full12"), 0);
    for (int k = 0; k < 4; k++) {
        static const char *const names[4] = {"lon", "lat", "lon6", "lat6"};
        const char *why = analysis_why_missing(&an, names[k]);
        ck_assert_int_lt(analysis_find(&an, names[k]), 0);
        ck_assert_msg(why && strstr(why, "turn") && strstr(why, "full12"), "%s: %s", names[k],
                      why ? why : "(none)");
    }
    vehicle_free(v);
}
END_TEST

/* A left turn is the mirror image of a right one (a symmetric vehicle: the F-16 without its
 * engine rotor, nearly): full12's roots are the same; as the rate goes to 0 they tend to the
 * straight-flight roots, smoothly (even in the rate: the change falls ~4x as the rate
 * halves, but for the range/crossrange pair at +-j times the rate). */
START_TEST(turn_roots_symmetric_and_continuous)
{
    static const char *const files[2] = {"tests/data/coef6.veh", "vehicles/f16.veh"};
    for (int f = 0; f < 2; f++) {
        struct vehicle *v = load_only(files[f]);
        if (f)
            vehicle_set(v, P_HX, 0);
        struct rigid_model rm;
        double complex l0[MODEL_MAX_N], lp[MODEL_MAX_N], lm[MODEL_MAX_N];
        lin_turn(v, 0, &rm, NULL);
        int n = roots12(l0);
        ck_assert_int_eq(n, f ? 13 : 12); /* the F-16's engine power lags the throttle */
        lin_turn(v, 10, &rm, NULL);
        roots12(lp);
        lin_turn(v, -10, &rm, NULL);
        roots12(lm);
        /* the F-16's control increments (Cl_dA, Cn_dR of alpha and beta; Stevens & Lewis
         * Table 3.5-1) are not quite odd in beta: its mirror image is nearly itself */
        double d = root_dist(lp, lm, n);
        ck_assert_msg(d <= (f ? 1e-3 : 1e-6), "%s: roots of the right and left turn differ by %g",
                      files[f], d);
        /* the pair at +-j w */
        int pair = 0;
        for (int i = 0; i < n; i++)
            if (fabs(creal(lp[i])) < 1e-9 && fabs(fabs(cimag(lp[i])) - 10 * D2R) < 1e-9)
                pair++;
        ck_assert_msg(pair == 2, "%s: no pair at +-j 10 deg/s", files[f]);
        double prev = NAN;
        for (double w = 2; w >= 0.25; w /= 2) {
            lin_turn(v, w, &rm, NULL);
            roots12(lp);
            /* the pair's distance to the double zero is w itself: take the others */
            double complex a[MODEL_MAX_N], b[MODEL_MAX_N];
            int na = 0, nb = 0;
            for (int i = 0; i < n; i++) {
                if (!(fabs(creal(lp[i])) < 1e-9 && fabs(fabs(cimag(lp[i])) - w * D2R) < 1e-9))
                    a[na++] = lp[i];
            }
            /* straight flight: the same roots without two of its zeros */
            int dropped = 0;
            for (int i = 0; i < n; i++)
                if (cabs(l0[i]) <= 1e-9 && dropped < 2)
                    dropped++;
                else
                    b[nb++] = l0[i];
            ck_assert_int_eq(na, n - 2);
            ck_assert_int_eq(nb, n - 2);
            double dw = root_dist(a, b, n - 2);
            if (!isnan(prev))
                ck_assert_msg(dw < prev / 3 && dw > prev / 5,
                              "%s: at %g deg/s the roots moved %g, at twice the rate %g",
                              files[f], w, dw, prev);
            prev = dw;
        }
        ck_assert_msg(prev < (f ? 2e-3 : 2e-4), "%s: at 0.25 deg/s the roots moved %g", files[f], prev);
        vehicle_free(v);
    }
}
END_TEST

/* full12 about the turn against the nonlinear rigid body for an initial perturbation a dx:
 * the largest difference over 4 s, each state scaled by its size in the linear response.
 * The nonlinear perturbation is taken from the trim's own trajectory (integrated alike),
 * with xN, yE along and across its heading (linearize.c). */
static double lin_vs_nonlinear(const struct rigid_model *rm, const struct trim_result *tr,
                               const double *dx, double amp)
{
    int n = lin.full12.n; /* 12, or 13 with the engine's power (pow, the last) */
    struct sim_spec sp = {.kind = SIM_INITIAL, .tmax = 4, .dt = 0.1};
    struct nlsim_spec ns = {.method = NUM_ODE_RK8PD, .tmax = 4, .dt = 0.1, .kind = NLS_FREE};
    struct nlsim_spec n0 = ns;
    for (int j = 0; j < n; j++) {
        snprintf(sp.x0_name[sp.nx0], sizeof sp.x0_name[0], "%s", lin.full12.state[j]);
        sp.x0[sp.nx0++] = amp * dx[j];
        ns.dx0[j] = amp * dx[j];
    }
    struct sim_result ls;
    struct nlsim_result nr, rr;
    char *err = NULL;
    ck_assert_msg(sim_run(&lin.full12, &sp, &ls, &err) == 0, "%s", err);
    ck_assert_msg(nlsim_run(rm, tr->x, tr->u, &ns, &nr, &err) == 0, "%s", err);
    ck_assert_msg(nlsim_run(rm, tr->x, tr->u, &n0, &rr, &err) == 0, "%s", err);
    ck_assert_int_eq(ls.npts, nr.npts);
    double scale[RB_NX] = {0}, worst = 0;
    for (int k = 0; k < ls.npts; k++)
        for (int j = 0; j < n; j++)
            scale[j] = fmax(scale[j], fabs(ls.x[k * n + j]));
    for (int k = 0; k < ls.npts; k++) {
        double y[RB_NX];
        const double *x = nr.x + k * RB_NX, *x0 = rr.x + k * RB_NX;
        for (int j = 0; j < n; j++)
            y[j] = x[j] - x0[j];
        double c = cos(x0[RB_PSI]), s = sin(x0[RB_PSI]), dn = y[RB_XN], de = y[RB_YE];
        y[RB_XN] = c * dn + s * de;
        y[RB_YE] = -s * dn + c * de;
        for (int j = 0; j < n; j++)
            if (scale[j] > 1e-9 * amp)
                worst = fmax(worst, fabs(y[j] - ls.x[k * n + j]) / scale[j]);
    }
    sim_free(&ls);
    nlsim_free(&nr);
    nlsim_free(&rr);
    return worst;
}

START_TEST(turn_jacobian_against_nonlinear)
{
    static const char *const files[2] = {"tests/data/coef6.veh", "vehicles/f16.veh"};
    for (int f = 0; f < 2; f++) {
        struct vehicle *v = load_only(files[f]);
        struct rigid_model rm;
        struct trim_result tr;
        lin_turn(v, 10, &rm, &tr);
        double V = tr.air.V;
        /* sideslip, a roll rate, a pitch attitude and a climb: every axis */
        double dx[RB_NX] = {0.01 * V, 0.02 * V, 0.005 * V, 2 * D2R, 0.5 * D2R, 0, 1 * D2R,
                            1 * D2R, 0, 0, 0, 0};
        double e1 = lin_vs_nonlinear(&rm, &tr, dx, 0.1), e2 = lin_vs_nonlinear(&rm, &tr, dx, 0.05);
        double e4 = lin_vs_nonlinear(&rm, &tr, dx, 0.025);
        ck_assert_msg(e1 < 0.02, "%s: the linear response is off by %g of its size", files[f],
                      e1);
        ck_assert_msg(e1 / e2 > 1.9 && e1 / e2 < 2.1 && e2 / e4 > 1.9 && e2 / e4 < 2.1,
                      "%s: relative differences %g, %g, %g as the amplitude halves (second "
                      "order: the relative difference halves)",
                      files[f], e1, e2, e4);
        vehicle_free(v);
    }
}
END_TEST

/* The trims of trim_solve are its solvers' (bit for bit: the same trim_result); TRIM_AUTO,
 * the vehicle's rule, at its boundaries: turn and beta 0 is straight flight, a turn rate of
 * 1e-9 rad/s a turn, a sideslip of 1e-9 rad a sideslip, both not 0 refused, as a bank with
 * a sideslip; the turn at rate 0 and the sideslip of 0 solve the same six equations from
 * the same guess: the same trim as straight flight's. */
static int same_trim(const struct trim_result *a, const struct trim_result *b)
{
    return !memcmp(a->x, b->x, sizeof a->x) && !memcmp(a->u, b->u, sizeof a->u) &&
           !memcmp(a->xdot, b->xdot, sizeof a->xdot) && a->alpha == b->alpha &&
           a->theta == b->theta && a->beta == b->beta && a->phi == b->phi && a->n == b->n &&
           a->residual == b->residual && a->iters == b->iters && a->air.CL == b->air.CL &&
           a->air.CD == b->air.CD && a->air.thrust == b->air.thrust;
}

START_TEST(trim_solve_one_entry)
{
    static const char *const files[2] = {"tests/data/coef6.veh", "vehicles/f16.veh"};
    for (int f = 0; f < 2; f++) {
        struct vehicle *v = load_only(files[f]);
        struct rigid_model rm;
        char *err = NULL;
        ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
        struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
        struct trim_result a, b;
        ck_assert(trim_straight(&rm, &sp, &a, &err) == 0);
        ck_assert(trim_solve(&rm, &(struct trim_request){.at = sp}, &b, &err) == 0);
        ck_assert_msg(same_trim(&a, &b), "%s: auto 0, 0 is not straight", files[f]);
        ck_assert(trim_solve(&rm, &(struct trim_request){TRIM_STRAIGHT, sp, 0, 0.1, 0}, &b,
                             &err) == 0);
        ck_assert_msg(same_trim(&a, &b), "%s: straight", files[f]);
        ck_assert(trim_turn(&rm, &sp, 1e-9, &a, &err) == 0);
        ck_assert(trim_solve(&rm, &(struct trim_request){.at = sp, .turn = 1e-9}, &b, &err) == 0);
        ck_assert_msg(same_trim(&a, &b) && b.phi != 0, "%s: auto turn", files[f]);
        ck_assert(trim_sideslip(&rm, &sp, 1e-9, &a, &err) == 0);
        ck_assert(trim_solve(&rm, &(struct trim_request){.at = sp, .beta = 1e-9}, &b, &err) == 0);
        ck_assert_msg(same_trim(&a, &b) && b.beta == 1e-9, "%s: auto sideslip",
                      files[f]);
        ck_assert(trim_bank(&rm, &sp, 20 * D2R, &a, &err) == 0);
        ck_assert(trim_solve(&rm, &(struct trim_request){.kind = TRIM_BANK, .at = sp,
                                                         .turn = 1, .bank = 20 * D2R},
                             &b, &err) == 0);
        ck_assert_msg(same_trim(&a, &b), "%s: bank", files[f]);
        /* the turn at rate 0 and the sideslip of 0: the six equations' straight flight */
        struct trim_result s0, t0, b0;
        ck_assert(trim_straight(&rm, &sp, &s0, &err) == 0);
        ck_assert(trim_solve(&rm, &(struct trim_request){.kind = TRIM_TURN, .at = sp}, &t0,
                             &err) == 0);
        ck_assert(trim_solve(&rm, &(struct trim_request){.kind = TRIM_SIDESLIP, .at = sp}, &b0,
                             &err) == 0);
        for (int i = 0; i < RB_NX; i++) {
            assert_near(t0.x[i], b0.x[i], 0);
            assert_near(t0.x[i], s0.x[i], 1e-9 * fmax(1, fabs(s0.x[i])));
        }
        for (int i = 0; i < RB_NU; i++)
            assert_near(t0.u[i], b0.u[i], 0);
        /* a turn has the sideslip its side force needs */
        static const struct trim_request bad[3] = {
            {.kind = TRIM_AUTO, .turn = 0.1, .beta = 0.05},
            {.kind = TRIM_TURN, .turn = 0, .beta = -1e-9},
            {.kind = TRIM_BANK, .bank = 0.3, .beta = 0.05}};
        for (int k = 0; k < 3; k++) {
            struct trim_request rq = bad[k];
            rq.at = sp;
            ck_assert_int_eq(trim_solve(&rm, &rq, &b, &err), -1);
            ck_assert_msg(err && strstr(err, "the sideslip must be 0 in a turn"), "%d: %s", k,
                          err ? err : "(none)");
            free(err);
            err = NULL;
        }
        vehicle_free(v);
    }
}
END_TEST

/* The steady straight sideslip ([trim] beta; trim_sideslip): the bank's weight
 * component balances the side force (v' = g sin(phi) cos(theta) + Y/m = 0 with p = r = 0,
 * the equations of doc/theory.md §7), a sideslip to the left is the mirror image of one to
 * the right (coef6: bank and lateral controls change sign, the same full12 roots), the
 * coupling blocks are not zero, lon6 and lat6 are missing, and full12 agrees with the
 * nonlinear response to the second order. */
START_TEST(sideslip_trim_and_linearization)
{
    struct vehicle *v = load_only("tests/data/coef6.veh");
    struct rigid_model rm;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    struct trim_result tr, tm;
    ck_assert_msg(trim_sideslip(&rm, &sp, 5 * D2R, &tr, &err) == 0, "%s", err);
    ck_assert_msg(trim_sideslip(&rm, &sp, -5 * D2R, &tm, &err) == 0, "%s", err);
    double W = rm.m * rm.g;
    assert_near(tr.air.beta, 5 * D2R, 1e-12);
    ck_assert_msg(tr.phi > 1 * D2R && tr.phi < 20 * D2R, "bank %g deg", tr.phi / D2R);
    assert_near(tr.air.F[1] / W, -sin(tr.phi) * cos(tr.theta), 1e-10);
    assert_near(tr.x[RB_P], 0, 0);
    assert_near(tr.x[RB_Q], 0, 0);
    assert_near(tr.x[RB_R], 0, 0);
    assert_near(tm.phi, -tr.phi, 1e-9);
    assert_near(tm.u[RB_DA], -tr.u[RB_DA], 1e-9);
    assert_near(tm.u[RB_DR], -tr.u[RB_DR], 1e-9);
    assert_near(tm.alpha, tr.alpha, 1e-9);
    char *e2 = NULL;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &e2) == 0, "%s", e2);
    ck_assert_msg(!lin.symmetric && lin.lonlat > 0.05 && lin.latlon > 0.05,
                  "sideslip: symmetric %d, blocks %g %g", lin.symmetric, lin.lonlat, lin.latlon);
    double complex lp[MODEL_MAX_N], lm[MODEL_MAX_N];
    roots12(lp);
    double V = tr.air.V;
    double dx[RB_NX] = {0.01 * V, 0.02 * V, 0.005 * V, 2 * D2R, 0.5 * D2R, 0, 1 * D2R,
                        1 * D2R, 0, 0, 0, 0};
    double e1 = lin_vs_nonlinear(&rm, &tr, dx, 0.1), e2r = lin_vs_nonlinear(&rm, &tr, dx, 0.05);
    ck_assert_msg(e1 < 0.02 && e1 / e2r > 1.9 && e1 / e2r < 2.1,
                  "sideslip: relative differences %g, %g as the amplitude halves", e1, e2r);
    ck_assert_msg(linearize(&rm, tm.x, tm.u, &lin, &e2) == 0, "%s", e2);
    roots12(lm);
    ck_assert_msg(root_dist(lp, lm, 12) <= 1e-6, "roots of the two sideslips differ by %g",
                  root_dist(lp, lm, 12));
    vehicle_set(v, P_TRIM_BETA, 5);
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    ck_assert_int_ge(analysis_find(&an, "full12"), 0);
    const char *why = analysis_why_missing(&an, "lat6");
    ck_assert_msg(why && strstr(why, "sideslip couples the axes"), "%s", why ? why : "(none)");
    /* a coordinated turn has its own sideslip: both are refused */
    vehicle_set(v, P_TRIM_TURN, 3);
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    why = analysis_why_missing(&an, "full12");
    ck_assert_msg(why && strstr(why, "sideslip must be 0 in a turn"), "%s", why ? why : "(none)");
    vehicle_free(v);
}
END_TEST

/* The nonlinear case of core/nlsim.h, set up and run without the command layer: coef6
 * trimmed and linearized about the lat axis (the winds v_w, w_e added as inputs), a 0.5 deg
 * sideslip starting at beta(0) = 0.5 deg and following the linear lat response to second
 * order; in a turn the axes couple (full12's states); a state-space and an underwater
 * vehicle have no nonlinear model, said with their names. */
static struct nlsim_case nc; /* large: not on the stack */

START_TEST(nlsim_case_without_the_commands)
{
    struct vehicle *v = load_only("tests/data/coef6.veh");
    char *err = NULL;
    ck_assert_msg(nlsim_case_init(&nc, v, 1, &err) == 0, "%s", err);
    ck_assert_int_eq(nc.full, 0);
    ck_assert_ptr_eq(nc.mo, &nc.gm);
    ck_assert_ptr_eq(nlsim_axis_model(&nc), &nc.lin.lat);
    ck_assert_int_eq(nc.mo->n, 4);
    ck_assert_int_eq(nc.mo->m, nc.lin.lat.m + 2);
    ck_assert_int_ge(model_input(nc.mo, "v_w"), 0);
    ck_assert_int_ge(model_input(nc.mo, "w_e"), 0);
    int jb = model_state(nc.mo, "beta");
    ck_assert_int_ge(jb, 0);
    memset(&nc.sp, 0, sizeof nc.sp);
    nc.sp.kind = SIM_INITIAL;
    nc.sp.nx0 = 1;
    snprintf(nc.sp.x0_name[0], MODEL_LABEL_MAX, "beta");
    nc.sp.x0[0] = 0.5 * D2R;
    ck_assert_msg(nlsim_case_defaults(&nc, &err) == 0, "%s", err);
    ck_assert(nc.sp.tmax > 0 && nc.sp.dt > 0 && nc.sp.dt < nc.sp.tmax);
    nc.sp.tmax = 5;
    nc.sp.dt = 0.05;
    struct sim_result nl, li;
    ck_assert_msg(nlsim_case_run(&nc, &nl, &err) == 0, "%s", err);
    ck_assert_msg(sim_run(nc.mo, &nc.sp, &li, &err) == 0, "%s", err);
    ck_assert_int_eq(nl.n, 4);
    ck_assert_int_eq(nl.npts, li.npts);
    ck_assert_double_eq_tol(nl.x[jb], 0.5 * D2R, 1e-12);
    double dmax = 0;
    for (int i = 0; i < nl.npts; i++)
        for (int j = 0; j < 4; j++) {
            double d = fabs(nl.x[(size_t)i * 4 + j] - li.x[(size_t)i * 4 + j]);
            dmax = d > dmax ? d : dmax;
        }
    ck_assert_msg(dmax < 0.05 * 0.5 * D2R, "nonlinear and linear differ by %g", dmax);
    ck_assert_int_eq(nc.nvert, 0);
    sim_free(&nl);
    sim_free(&li);
    /* a turn couples the axes: full12's states, whatever the axis asked */
    vehicle_set(v, P_TRIM_TURN, 3);
    ck_assert_msg(nlsim_case_init(&nc, v, 0, &err) == 0, "%s", err);
    ck_assert_int_eq(nc.full, 1);
    ck_assert_ptr_eq(nc.mo, &nc.lin.full12);
    vehicle_free(v);
    v = load_only("vehicles/bizjet-ss.veh");
    ck_assert_int_eq(nlsim_case_init(&nc, v, 1, &err), -1);
    ck_assert_msg(strstr(err, "is given as state-space matrices") && strstr(err, v->name) == err,
                  "%s", err);
    free(err);
    err = NULL;
    vehicle_free(v);
    v = load_only("vehicles/ncsl-287-76.veh");
    ck_assert_int_eq(nlsim_case_init(&nc, v, 1, &err), -1);
    ck_assert_msg(strstr(err, "is an underwater vehicle") && strstr(err, v->name) == err, "%s",
                  err);
    free(err);
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("linturn");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, coupling_blocks_straight_and_turn);
    tcase_add_test(tc, turn_models_missing_with_reason);
    tcase_add_test(tc, turn_roots_symmetric_and_continuous);
    tcase_add_test(tc, turn_jacobian_against_nonlinear);
    tcase_add_test(tc, sideslip_trim_and_linearization);
    tcase_add_test(tc, trim_solve_one_entry);
    tcase_add_test(tc, nlsim_case_without_the_commands);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
