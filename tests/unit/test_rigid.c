/* test_rigid.c - the nonlinear engine: the 1976 standard atmosphere against its table, the
 * rigid-body equations (torque-free body: energy and momenta conserved), trim of a
 * coefficient vehicle at its reference condition (returns alpha0), the linearization
 * against splane's analytic lon and lat models of the same coefficients, and nonlinear
 * against linear time responses for small perturbations. */
#include "core/analysis.h"
#include "core/atmos.h"
#include "core/linearize.h"
#include "core/nlsim.h"
#include "core/rigid.h"
#include "core/sim.h"
#include "core/trim.h"
#include "io/vehfile.h"
#include "num/linalg.h"
#include "testutil.h"

#include <complex.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>

/* U.S. Standard Atmosphere 1976, Table I (geometric altitude), printed to 5 figures */
START_TEST(atmos_1976_table)
{
    struct atmos a;
    char *err = NULL;
    static const double z[] = {0, 5000, 10000, 15000, 20000, 30000};
    static const double T[] = {288.15, 255.68, 223.25, 216.65, 216.65, 226.51};
    static const double rho[] = {1.2250, 0.73643, 0.41351, 0.19476, 0.088910, 0.018410};
    for (int i = 0; i < 6; i++) {
        ck_assert_int_eq(atmos_1976(z[i], 0, &a, &err), 0);
        assert_sig(a.T, T[i], 5);
        assert_sig(a.rho, rho[i], 5);
    }
    ck_assert_int_eq(atmos_1976(0, 0, &a, &err), 0);
    assert_sig(a.p, 101325, 6);
    assert_sig(a.a, 340.29, 5);
    /* US units: 0.0023769 slug/ft^3, 1116.45 ft/s at sea level */
    ck_assert_int_eq(atmos_1976(0, 1, &a, &err), 0);
    assert_sig(a.rho, 0.0023769, 5);
    assert_sig(a.a, 1116.45, 6);
    ck_assert_int_eq(atmos_1976(10000 / 0.3048, 1, &a, &err), 0);
    assert_sig(a.rho * 515.378818, 0.41351, 5);
    ck_assert_int_eq(atmos_1976(60000, 0, &a, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "outside"));
    free(err);
}
END_TEST

/* Stevens & Lewis's air-data computer (2nd ed., §3.6, ADC): the formulas at sea level,
 * 10,000 ft and 40,000 ft (above 35,000 ft the temperature is 390 R), SI the same air */
START_TEST(atmos_adc_formulas)
{
    struct atmos a;
    char *err = NULL;
    ck_assert_int_eq(atmos_adc(0, 1, &a, &err), 0);
    assert_near(a.rho, 2.377e-3, 1e-18);
    assert_near(a.a, sqrt(1.4 * 1716.3 * 519), 1e-10);
    assert_near(a.T, 519 * 5 / 9.0, 1e-12);
    assert_near(a.p, 1715 * 2.377e-3 * 519, 1e-9);
    ck_assert_int_eq(atmos_adc(10000, 1, &a, &err), 0);
    assert_near(a.rho, 2.377e-3 * pow(0.9297, 4.14), 1e-18);
    assert_near(a.a, sqrt(1.4 * 1716.3 * 519 * 0.9297), 1e-10);
    ck_assert_int_eq(atmos_adc(40000, 1, &a, &err), 0);
    assert_near(a.rho, 2.377e-3 * pow(0.7188, 4.14), 1e-18);
    assert_near(a.a, sqrt(1.4 * 1716.3 * 390), 1e-10);
    struct atmos si;
    ck_assert_int_eq(atmos_adc(40000 * 0.3048, 0, &si, &err), 0);
    assert_near(si.rho, a.rho * 515.378818, 1e-12);
    assert_near(si.a, a.a * 0.3048, 1e-10);
    assert_near(si.T, a.T, 1e-10);
    ck_assert_int_eq(atmos_adc(31000, 0, &a, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "air-data computer"));
    free(err);
}
END_TEST

static struct vehicle *load(const char *rel)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath(rel), &v, NULL, NULL, &e) == 0, "%s: %s", e.where,
                  e.msg);
    vehfile_error_clear(&e);
    return v;
}

/* The weight at which the reference condition is level flight with thrust along body x:
 * lift + T sin(alpha0) = W and T cos(alpha0) = D give W = qbar S (CL0 + CD0 tan(alpha0)). */
static double ref_weight(const struct vehicle *v)
{
    double V = vehicle_get(v, P_V), qS = 0.5 * vehicle_get(v, P_RHO) * V * V * vehicle_get(v, P_S);
    double a0 = vehicle_get(v, P_ALPHA0) * M_PI / 180;
    return qS * (vehicle_get(v, P_CL0) + vehicle_get(v, P_CD0) * tan(a0));
}

/* A torque-free body (no aerodynamics: S = 0; no gravity) spinning about x with a
 * wobble: rotational kinetic energy, |H| and the earth-axis velocity are conserved
 * (Euler's equations; Goldstein, Classical Mechanics, §5.6), so they test the rotational
 * equations with Ixz, the Euler-angle rates and the navigation equations. */
START_TEST(torque_free_conserves)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    rm.S = 0;
    rm.g = 0;
    double x0[RB_NX] = {0}, u0[RB_NU] = {0};
    x0[RB_U] = 100, x0[RB_V] = 3, x0[RB_W] = -5;
    x0[RB_P] = 2.0, x0[RB_Q] = 0.3, x0[RB_R] = -0.2;
    struct nlsim_spec sp = {.kind = NLS_FREE, .tmax = 20, .dt = 0.01,
                            .method = NUM_ODE_RK8PD, .rtol = 1e-11, .atol = 1e-11};
    struct nlsim_result res;
    ck_assert_msg(nlsim_run(&rm, x0, u0, &sp, &res, &err) == 0, "%s", err);
    double In[3][3] = {{rm.Ixx, 0, -rm.Ixz}, {0, rm.Iyy, 0}, {-rm.Ixz, 0, rm.Izz}};
    double E0 = 0, H0 = 0, vel0[3] = {0}, xd[RB_NX];
    for (int k = 0; k < res.npts; k += 100) {
        const double *x = res.x + (size_t)k * RB_NX;
        double w[3] = {x[RB_P], x[RB_Q], x[RB_R]}, Hb[3] = {0}, E = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                Hb[i] += In[i][j] * w[j];
        for (int i = 0; i < 3; i++)
            E += 0.5 * w[i] * Hb[i];
        double H = sqrt(Hb[0] * Hb[0] + Hb[1] * Hb[1] + Hb[2] * Hb[2]);
        ck_assert_int_eq(rigid_deriv(&rm, x, u0, xd, NULL), 0);
        if (k == 0) {
            E0 = E, H0 = H;
            vel0[0] = xd[RB_XN], vel0[1] = xd[RB_YE], vel0[2] = xd[RB_H];
        }
        assert_near(E / E0, 1, 1e-8);
        assert_near(H / H0, 1, 1e-8);
        assert_near(xd[RB_XN], vel0[0], 1e-6);
        assert_near(xd[RB_YE], vel0[1], 1e-6);
        assert_near(xd[RB_H], vel0[2], 1e-6);
    }
    /* the body did turn: phi went around */
    ck_assert(fabs(res.x[(size_t)(res.npts - 1) * RB_NX + RB_PHI]) > 1);
    nlsim_free(&res);
    vehicle_free(v);
}
END_TEST

/* coef6 at its reference weight, trimmed at its reference speed */
static void trim_ref(struct vehicle **vp, struct rigid_model *rm, struct trim_result *tr)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    vehicle_set(v, P_MASS, ref_weight(v) / vehicle_get(v, P_G));
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    ck_assert_msg(trim_straight(rm, &sp, tr, &err) == 0, "%s", err);
    *vp = v;
}

START_TEST(trim_reference_returns_alpha0)
{
    struct vehicle *v;
    struct rigid_model rm;
    struct trim_result tr;
    trim_ref(&v, &rm, &tr);
    double a0 = 4 * M_PI / 180;
    /* the first guess (the build-up solved for alpha) is the reference itself */
    ck_assert_int_eq(tr.iters, 0);
    assert_near(tr.alpha, a0, 1e-12);
    assert_near(tr.u[RB_DE], 0, 1e-12);
    /* thrust balances drag along the path: T cos(alpha0) = qbar S CD0 */
    assert_near(tr.u[RB_DT] * cos(a0) / (122500 * 0.05), 1, 1e-9);
    assert_near(tr.theta, a0, 1e-10);
    ck_assert(tr.residual < 1e-11);
    assert_near(tr.air.CL, 0.4, 1e-10);
    for (int i = 0; i <= RB_R; i++)
        assert_near(tr.xdot[i], 0, 1e-9);
    vehicle_free(v);
}
END_TEST

/* The stability-axis reference condition, alpha0 = 0, of tests/data/ref0.veh, whose CL0
 * carries the weight at its own V (to the 12 digits written; the lift it lacks, 2.857e-13
 * of qbar S, is made up by alpha = 2.857e-13/(CLa - CLdE Cma/CmdE) = 6.35e-14 rad): the
 * trim at exactly V is the reference to 1e-12 in at most one iteration (the first guess is
 * the root), and so is the trim 1e-6 m/s away; the vehicle has full12, lon6 and lat6 at
 * its own condition. A difference Jacobian stepped by sqrt(eps) |alpha| (1e-21 rad here)
 * took rounding noise for a slope and left the model's domain. */
START_TEST(trim_reference_alpha0_zero)
{
    struct vehicle *v = load("tests/data/ref0.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    double qS = 0.5 * 1.225 * 100 * 100 * 100;
    double want = (5000 * 9.80665 / qS - 0.080054285714) / (5 - 0.4 * -1.5 / -1.2);
    for (int k = 0; k < 3; k++) {
        struct trim_spec sp = {100 + (k == 0 ? 0 : k == 1 ? 1e-6 : -1e-6), 0, 0};
        ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "V %.9g: %s", sp.V, err);
        ck_assert_msg(tr.iters <= 1, "V %.9g: %d iterations", sp.V, tr.iters);
        ck_assert(tr.residual <= 1e-12);
        if (k)
            continue;
        assert_near(tr.alpha, want, 1e-15);
        assert_near(tr.alpha, 0, 1e-12);
        assert_near(tr.theta, 0, 1e-12);
        assert_near(tr.u[RB_DE], 0, 1e-12);
        assert_near(tr.u[RB_DT] / (qS * 0.02), 1, 1e-12); /* thrust = drag, qbar S CD0 */
        assert_near(tr.air.CL, 5000 * 9.80665 / qS, 1e-12);
    }
    static struct analysis an;
    ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s", err);
    static const char *const names[3] = {"full12", "lon6", "lat6"};
    for (int i = 0; i < 3; i++)
        ck_assert_msg(analysis_find(&an, names[i]) >= 0, "%s: %s", names[i],
                      analysis_why_missing(&an, names[i]) ? analysis_why_missing(&an, names[i])
                                                          : "not built");
    vehicle_free(v);
}
END_TEST

START_TEST(trim_file_weight_near_alpha0)
{
    /* at the file's m = 5000 kg the lift needed differs from CL0 qbar S by
     * dCL = W/(qbar S) - CL0 - CD0 tan(alpha0); to first order alpha - alpha0 =
     * dCL/CLa (the elevator's lift and the thrust's tilt change it by a few %) */
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {100, 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    double dCL = (ref_weight(v) > 0 ? (5000 * 9.80665 - ref_weight(v)) / 122500 : 0);
    double want = dCL / 5;
    ck_assert_msg(fabs((tr.alpha - 4 * M_PI / 180) / want - 1) < 0.1, "dalpha %g, want %g",
                  tr.alpha - 4 * M_PI / 180, want);
    vehicle_free(v);
}
END_TEST

/* The steady coordinated turn of coef6 (doc/theory.md §7): all six force and moment
 * equations hold, the turn is coordinated (no side force, beta what that needs), the body
 * rates are those of psi' = RATE with phi' = theta' = 0, the load factor of a level turn is
 * sqrt(1 + G^2) (G = psi' V/g) exactly, and 1/cos(phi) only approximately (the body axes
 * bank by tan(phi) = G/cos(alpha) at beta = 0); turn 0 is the straight trim. */
START_TEST(turn_trim_coef6)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    struct trim_result tr, t0;
    char *err = NULL;
    ck_assert_int_eq(rigid_from_vehicle(v, &rm, &err), 0);
    struct trim_spec sp = {100, 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &t0, &err) == 0, "%s", err);
    static const double rates[] = {0, 5, -5, 10, 20};
    for (int k = 0; k < 5; k++) {
        double pd = rates[k] * M_PI / 180;
        ck_assert_msg(trim_turn(&rm, &sp, pd, &tr, &err) == 0, "%g deg/s: %s", rates[k], err);
        double xd[RB_NX];
        ck_assert(rigid_deriv(&rm, tr.x, tr.u, xd, NULL) == 0);
        for (int i = RB_U; i <= RB_R; i++)
            ck_assert_msg(fabs(xd[i]) < 1e-8, "%g deg/s: %s' = %g", rates[k],
                          rigid_state_names[i], xd[i]);
        ck_assert(tr.residual < 1e-8);
        assert_near(xd[RB_PSI], pd, 1e-12);
        assert_near(xd[RB_PHI], 0, 1e-12);
        assert_near(xd[RB_THETA], 0, 1e-12);
        assert_near(xd[RB_H], 0, 1e-9); /* level */
        ck_assert(fabs(tr.air.F[1]) < 1e-8 * rm.m * rm.g); /* Y = 0: coordinated */
        assert_near(tr.air.CY, 0, 1e-10);
        double G = pd * 100 / rm.g;
        assert_near(tr.n, sqrt(1 + G * G), 1e-9);
        /* the constraint at beta: tan(phi) = G cos(beta)/(cos(alpha) (1 - G tan(alpha)
         * sin(beta))) */
        assert_near(tan(tr.phi), G * cos(tr.beta) /
                                     (cos(tr.alpha) * (1 - G * tan(tr.alpha) * sin(tr.beta))),
                    1e-12);
        /* 1/cos(phi) is the load factor but for the body axes' tilt by alpha: at beta = 0,
         * 1/cos^2(phi) - n^2 = G^2 tan^2(alpha), so 1/cos(phi) exceeds n by a fraction
         * below tan^2(alpha)/2 (a few % more for the small beta); straight flight has
         * n = 1 = 1/cos(phi) but for the rounding of |F|/W */
        double gap = 1 / (cos(tr.phi) * tr.n) - 1, ta2 = tan(tr.alpha) * tan(tr.alpha);
        ck_assert_msg(gap >= -4 * DBL_EPSILON && gap <= 0.55 * ta2, "%g deg/s: 1/cos(phi) = n (1 + %g)",
                      rates[k], gap);
        ck_assert(rates[k] == 0 || (tr.phi > 0) == (pd > 0));
        if (rates[k] == 0) {
            assert_near(tr.alpha, t0.alpha, 1e-10);
            assert_near(tr.u[RB_DE], t0.u[RB_DE], 1e-10);
            assert_near(tr.u[RB_DT], t0.u[RB_DT], 1e-6);
            assert_near(tr.beta, 0, 1e-12);
            assert_near(tr.u[RB_DA], 0, 1e-12);
        } else {
            ck_assert(fabs(tr.beta) > 1e-5 && fabs(tr.u[RB_DR]) > 1e-4); /* rudder in use */
            ck_assert(tr.alpha > t0.alpha);
        }
    }
    /* a climbing turn: the rate-of-climb constraint gives h' = V sin(gamma) */
    struct trim_spec sc = {110, 500, 3 * M_PI / 180};
    ck_assert_msg(trim_turn(&rm, &sc, 0.15, &tr, &err) == 0, "%s", err);
    double xc[RB_NX];
    ck_assert(rigid_deriv(&rm, tr.x, tr.u, xc, NULL) == 0);
    assert_near(xc[RB_H], 110 * sin(3 * M_PI / 180), 1e-9);
    assert_near(xc[RB_PSI], 0.15, 1e-12);
    assert_near(xc[RB_PHI], 0, 1e-12);
    assert_near(xc[RB_THETA], 0, 1e-12);
    ck_assert(fabs(tr.air.F[1]) < 1e-8 * rm.m * rm.g);
    for (int i = RB_U; i <= RB_R; i++)
        ck_assert(fabs(xc[i]) < 1e-8);
    /* the turn given its bank: phi as asked, and the trim of the turn rate it found */
    struct trim_result tb;
    ck_assert_msg(trim_bank(&rm, &sp, 30 * M_PI / 180, &tb, &err) == 0, "%s", err);
    assert_near(tb.phi, 30 * M_PI / 180, 1e-12);
    ck_assert(trim_turn(&rm, &sp, tb.xdot[RB_PSI], &tr, &err) == 0);
    assert_near(tr.phi, tb.phi, 1e-12);
    assert_near(tr.alpha, tb.alpha, 1e-12);
    assert_near(tb.n, 1 / cos(atan(tan(tb.phi) * cos(tb.alpha))), 1e-3); /* beta ~ 1e-3 */
    ck_assert_int_eq(trim_bank(&rm, &sp, 95 * M_PI / 180, &tb, &err), -1);
    free(err);
    err = NULL;
    /* without lateral aerodynamics (a vehicle without [lateral.coefficients]) the rolling
     * and yawing moments of the turn's rates cannot be balanced */
    struct rigid_coef *c = &rm.c;
    c->CYb = c->CYp = c->CYr = c->Clb = c->Clp = c->Clr = c->Cnb = c->Cnp = c->Cnr = 0;
    c->CYdA = c->CYdR = c->CldA = c->CldR = c->CndA = c->CndR = 0;
    ck_assert_int_eq(trim_turn(&rm, &sp, 0.1, &tr, &err), -1);
    ck_assert_msg(strstr(err, "no coordinated turn") && strstr(err, "could not be satisfied"),
                  "%s", err);
    free(err);
    vehicle_free(v);
}
END_TEST

START_TEST(trim_impossible_is_an_error)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_int_eq(rigid_from_vehicle(v, &rm, &err), 0);
    struct trim_spec sp = {5, 0, 0}; /* CL = 161 needed */
    ck_assert_int_eq(trim_straight(&rm, &sp, &tr, &err), -1);
    ck_assert_msg(strstr(err, "no trim at V = 5 m/s"), "%s", err);
    free(err);
    err = NULL;
    /* a vehicle with lateral derivatives only is no nonlinear model */
    struct vehicle *w = load("tests/data/coef.veh");
    ck_assert_int_eq(rigid_from_vehicle(w, &rm, &err), -1);
    ck_assert_msg(strstr(err, "[longitudinal.coefficients]"), "%s", err);
    free(err);
    vehicle_free(w);
    vehicle_free(v);
}
END_TEST

/* The F-16 trimmed level at V ft/s, altitude h ft, climb gamma deg: rc, and *err (NULL on
 * success; the caller frees). */
static int f16_trim(const struct rigid_model *rm, double V, double h, double gamma,
                    struct trim_result *tr, char **err)
{
    struct trim_spec sp = {V, h, gamma * M_PI / 180};
    *err = NULL;
    return trim_straight(rm, &sp, tr, err);
}

/* The number after "needs " in a thrust verdict ("it needs 12.5 times ..."), else NAN. */
static double times_in(const char *err)
{
    const char *p = err ? strstr(err, "it needs ") : NULL;
    return p && strstr(p, " times the engine's maximum thrust") ? atof(p + 9) : NAN;
}

/* What the F-16 lacks where it does not trim (trim_straight's verdicts), each at its
 * boundary: the thrust at 40,000 ft below about 400 ft/s (bisected: just short of it the
 * trim needs 1.00 times the maximum thrust, just past it trims at a throttle of nearly 1);
 * the idle thrust in a descent of 4.9 deg at 400 ft/s (bisected in gamma: the trim's throttle
 * near 0 on one side, "less than the engine's idle thrust" on the other); the lift at 95
 * ft/s at sea level (CL 6.37 needed, W/(qbar S)); and at 502 ft/s and 60,000 ft, where the
 * solver's root has the throttle at -3.94 of the extrapolated tables, 12.5 times the
 * engine's maximum thrust (throttle 1: 705.6 lbf there) against T cos(alpha) = drag; a
 * coordinated turn's thrust alike (trim_verdict), at its boundary in the turn rate. */
START_TEST(trim_f16_what_is_missing)
{
    struct vehicle *v = load("vehicles/f16.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    /* thrust at 40,000 ft: trims at 400, not at 350 ft/s */
    double lo = 350, hi = 400;
    ck_assert_int_eq(f16_trim(&rm, lo, 40000, 0, &tr, &err), -1);
    ck_assert_msg(times_in(err) > 1, "%s", err);
    free(err);
    ck_assert_msg(f16_trim(&rm, hi, 40000, 0, &tr, &err) == 0, "%s", err);
    while (hi - lo > 1e-3) {
        double mid = 0.5 * (lo + hi);
        int rc = f16_trim(&rm, mid, 40000, 0, &tr, &err);
        free(err);
        *(rc ? &lo : &hi) = mid;
    }
    ck_assert_int_eq(f16_trim(&rm, lo, 40000, 0, &tr, &err), -1);
    double k = times_in(err);
    ck_assert_msg(k >= 1 && k <= 1.001, "%s", err);
    ck_assert_msg(strstr(err, "no trim at V = 399.") && strstr(err, ", h = 40000 ft"), "%s",
                  err);
    free(err);
    ck_assert_msg(f16_trim(&rm, hi, 40000, 0, &tr, &err) == 0, "%s", err);
    ck_assert_msg(tr.u[RB_DT] > 0.999 && tr.u[RB_DT] <= 1, "throttle %g", tr.u[RB_DT]);
    /* the idle thrust: a descent at 400 ft/s trims at -4 deg, not at -5 deg */
    lo = -5, hi = -4;
    ck_assert_msg(f16_trim(&rm, 400, 0, hi, &tr, &err) == 0, "%s", err);
    ck_assert_int_eq(f16_trim(&rm, 400, 0, lo, &tr, &err), -1);
    ck_assert_msg(strstr(err, "less than the engine's idle thrust"), "%s", err);
    free(err);
    while (hi - lo > 1e-4) {
        double mid = 0.5 * (lo + hi);
        int rc = f16_trim(&rm, 400, 0, mid, &tr, &err);
        free(err);
        *(rc ? &lo : &hi) = mid;
    }
    ck_assert_int_eq(f16_trim(&rm, 400, 0, lo, &tr, &err), -1);
    ck_assert_msg(strstr(err, "less than the engine's idle thrust") && strstr(err, "gamma = "),
                  "%s", err);
    free(err);
    ck_assert_msg(f16_trim(&rm, 400, 0, hi, &tr, &err) == 0, "%s", err);
    ck_assert_msg(tr.u[RB_DT] >= 0 && tr.u[RB_DT] < 1e-3, "throttle %g", tr.u[RB_DT]);
    /* the lift at 95 ft/s: W/(qbar S) with the ADC's sea-level density */
    ck_assert_int_eq(f16_trim(&rm, 95, 0, 0, &tr, &err), -1);
    char want[64];
    snprintf(want, sizeof want, "the weight needs CL %.4g,",
             rm.m * rm.g / (0.5 * 2.377e-3 * 95 * 95 * rm.S));
    ck_assert_msg(strstr(err, want) && strstr(err, "of the lift"), "%s (want %s)", err, want);
    free(err);
    /* a coordinated turn at 502 ft/s: full throttle at about 20.8 deg/s (bisected), then
     * the thrust it lacks, 2.39 times the maximum at 30 deg/s */
    struct trim_spec ts = {502, 0, 0};
    ck_assert_int_eq(trim_turn(&rm, &ts, 30 * M_PI / 180, &tr, &err), -1);
    ck_assert_msg(fabs(times_in(err) - 2.39) < 0.005 && strstr(err, "turn rate 30 deg/s"), "%s",
                  err);
    free(err);
    lo = 10, hi = 30;
    ck_assert_msg(trim_turn(&rm, &ts, lo * M_PI / 180, &tr, &err) == 0, "%s", err);
    while (hi - lo > 1e-4) {
        double mid = 0.5 * (lo + hi);
        err = NULL;
        int rc = trim_turn(&rm, &ts, mid * M_PI / 180, &tr, &err);
        free(err);
        *(rc ? &hi : &lo) = mid;
    }
    err = NULL;
    ck_assert_int_eq(trim_turn(&rm, &ts, hi * M_PI / 180, &tr, &err), -1);
    k = times_in(err);
    ck_assert_msg(k >= 1 && k <= 1.001, "%s", err);
    free(err);
    err = NULL;
    ck_assert_msg(trim_turn(&rm, &ts, lo * M_PI / 180, &tr, &err) == 0, "%s", err);
    ck_assert_msg(tr.u[RB_DT] > 0.999 && tr.u[RB_DT] <= 1, "throttle %g", tr.u[RB_DT]);
    /* 60,000 ft: the thrust, in the extrapolated engine tables */
    ck_assert_int_eq(f16_trim(&rm, 502, 60000, 0, &tr, &err), -1);
    ck_assert_msg(fabs(times_in(err) - 12.5) < 0.05 && strstr(err, "throttle 1 gives 705.6 lbf") &&
                      strstr(err, "h is beyond the tables' 0 to 50000 ft"),
                  "%s", err);
    free(err);
    vehicle_free(v);
}
END_TEST

/* |a - b| <= rel |b| + abs entrywise over two models of the same layout */
static void same_model(const struct model *a, const struct model *b, double rel, double abs_)
{
    ck_assert_int_eq(a->n, b->n);
    for (int i = 0; i < a->n; i++) {
        ck_assert_str_eq(a->state[i], b->state[i]);
        for (int j = 0; j < a->n; j++) {
            double x = MODEL_A(a, i, j), y = MODEL_A(b, i, j);
            ck_assert_msg(fabs(x - y) <= rel * fabs(y) + abs_, "%s A(%s,%s) = %.12g, analytic %.12g",
                          a->name, a->state[i], a->state[j], x, y);
        }
    }
}

/* the B columns of a called names, against b */
static void same_input(const struct model *a, const struct model *b, const char *in, double rel,
                       double abs_)
{
    int ja = model_input(a, in), jb = model_input(b, in);
    ck_assert(ja >= 0 && jb >= 0);
    for (int i = 0; i < a->n; i++) {
        double x = MODEL_B(a, i, ja), y = MODEL_B(b, i, jb);
        ck_assert_msg(fabs(x - y) <= rel * fabs(y) + abs_, "%s B(%s,%s) = %.12g, analytic %.12g",
                      a->name, a->state[i], in, x, y);
    }
}

/* sorted eigenvalues of a model agree to rel */
static void same_roots(const struct model *a, const struct model *b, double rel)
{
    struct num_eig ea = {0}, eb = {0};
    char *err = NULL;
    ck_assert_int_eq(num_eig_solve(a->a, a->n, 0, &ea, &err), 0);
    ck_assert_int_eq(num_eig_solve(b->a, b->n, 0, &eb, &err), 0);
    for (int i = 0; i < eb.n; i++) {
        double best = INFINITY;
        for (int j = 0; j < ea.n; j++)
            best = fmin(best, cabs(ea.lambda[j] - eb.lambda[i]));
        ck_assert_msg(best <= rel * cabs(eb.lambda[i]), "%s root %g%+gj: nearest linearized %g away",
                      b->name, creal(eb.lambda[i]), cimag(eb.lambda[i]), best);
    }
    num_eig_free(&ea);
    num_eig_free(&eb);
}

/* The key cross-check: trimmed at the reference, the Jacobians of the nonlinear build-up
 * in stability axes are splane's analytic lon (Nelson §4.2) and lat (Stengel, primed with
 * the stability-axis Ixz) models of the same coefficients, entry by entry, to 1e-7
 * relative (+1e-9 absolute: entries the analytic model has as 0); their roots to 1e-7. */
START_TEST(linearized_matches_analytic)
{
    struct vehicle *v;
    struct rigid_model rm;
    struct trim_result tr;
    trim_ref(&v, &rm, &tr);
    struct lin_result lin;
    char *err = NULL;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    static struct analysis an;
    ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s", err);
    const struct model *lon = &an.model[analysis_find(&an, "lon")];
    const struct model *lat = &an.model[analysis_find(&an, "lat")];
    same_model(&lin.lon, lon, 1e-7, 1e-9);
    same_model(&lin.lat, lat, 1e-7, 1e-9);
    same_input(&lin.lon, lon, "dE", 1e-7, 1e-9);
    same_input(&lin.lat, lat, "dA", 1e-7, 1e-9);
    same_input(&lin.lat, lat, "dR", 1e-7, 1e-9);
    same_roots(&lin.lon, lon, 1e-7);
    same_roots(&lin.lat, lat, 1e-7);
    /* the 6-state blocks hold the same roots plus the position/heading ones (zero) */
    same_roots(&lin.lon6, lon, 1e-7);
    same_roots(&lin.lat6, lat, 1e-7);
    /* symmetric flight: no lon/lat coupling; small truncation */
    ck_assert_msg(lin.coupling < 1e-9, "coupling %g", lin.coupling);
    ck_assert_msg(lin.trunc < 1e-7, "truncation %g", lin.trunc);
    vehicle_free(v);
}
END_TEST

/* The largest |nonlinear - trim - linear| of the states idx over a 10 s response, and the
 * largest linear excursion. */
static void nl_vs_lin(const struct rigid_model *rm, const struct trim_result *tr,
                      const struct model *full, int state, double dx, int input, double amp,
                      const int *idx, int nidx, double *errmax, double *linmax)
{
    struct nlsim_spec ns = {.tmax = 10, .dt = 0.05, .method = NUM_ODE_RK8PD, .rtol = 1e-10,
                            .atol = 1e-10};
    struct sim_spec ls = {.tmax = 10, .dt = 0.05};
    if (state >= 0) {
        ns.kind = NLS_FREE;
        ns.dx0[state] = dx;
        ls.kind = SIM_INITIAL;
        ls.nx0 = 1;
        snprintf(ls.x0_name[0], MODEL_LABEL_MAX, "%s", rigid_state_names[state]);
        ls.x0[0] = dx;
    } else {
        ns.kind = NLS_DOUBLET, ns.input = input, ns.amp = amp, ns.width = 1;
        ls.kind = SIM_DOUBLET, ls.amp = amp, ls.width = 1;
        snprintf(ls.input, MODEL_LABEL_MAX, "%s", rigid_input_names[input]);
    }
    struct nlsim_result nr;
    struct sim_result lr;
    char *err = NULL;
    ck_assert_msg(nlsim_run(rm, tr->x, tr->u, &ns, &nr, &err) == 0, "%s", err);
    ck_assert_msg(sim_run(full, &ls, &lr, &err) == 0, "%s", err);
    ck_assert_int_eq(nr.npts, lr.npts);
    *errmax = *linmax = 0;
    for (int k = 0; k < nr.npts; k++)
        for (int i = 0; i < nidx; i++) {
            double d = nr.x[(size_t)k * RB_NX + idx[i]] - tr->x[idx[i]];
            double l = lr.x[(size_t)k * (size_t)full->n + idx[i]]; /* rigid_nx states */
            *errmax = fmax(*errmax, fabs(d - l));
            *linmax = fmax(*linmax, fabs(l));
        }
    nlsim_free(&nr);
    sim_free(&lr);
}

/* Small perturbations: the nonlinear response is the linear one plus higher orders in the
 * amplitude a. From beta0 = 0.29 deg (v = 0.5 m/s): the lateral states within 1e-4 of the
 * response's size, and O(a^3) (doubling a multiplies the difference by 8, 6 to 10: the
 * lateral states are odd in a by the vehicle's symmetry); the longitudinal states, which
 * the linear model leaves at 0, move by O(a^2) (ratio 4, 3 to 5). An elevator doublet of
 * 0.002 rad: within 2e-3, O(a^2). */
START_TEST(nonlinear_matches_linear_small)
{
    struct vehicle *v;
    struct rigid_model rm;
    struct trim_result tr;
    trim_ref(&v, &rm, &tr);
    struct lin_result lin;
    char *err = NULL;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    static const int lat[] = {RB_V, RB_P, RB_R, RB_PHI};
    static const int lon[] = {RB_U, RB_W, RB_Q, RB_THETA};
    double e1, l1, e2, l2;
    nl_vs_lin(&rm, &tr, &lin.full12, RB_V, 0.5, 0, 0, lat, 4, &e1, &l1);
    nl_vs_lin(&rm, &tr, &lin.full12, RB_V, 1.0, 0, 0, lat, 4, &e2, &l2);
    ck_assert_msg(e1 < 1e-4 * l1, "lateral: nonlinear - linear %g of %g", e1, l1);
    ck_assert_msg(e2 / e1 > 6 && e2 / e1 < 10, "lateral: ratio %g", e2 / e1);
    nl_vs_lin(&rm, &tr, &lin.full12, RB_V, 0.5, 0, 0, lon, 4, &e1, &l1);
    nl_vs_lin(&rm, &tr, &lin.full12, RB_V, 1.0, 0, 0, lon, 4, &e2, &l2);
    ck_assert(l1 == 0 && l2 == 0 && e1 > 0);
    ck_assert_msg(e2 / e1 > 3 && e2 / e1 < 5, "lateral into longitudinal: ratio %g", e2 / e1);
    nl_vs_lin(&rm, &tr, &lin.full12, -1, 0, RB_DE, 0.002, lon, 4, &e1, &l1);
    nl_vs_lin(&rm, &tr, &lin.full12, -1, 0, RB_DE, 0.004, lon, 4, &e2, &l2);
    ck_assert_msg(e1 < 2e-3 * l1, "longitudinal: nonlinear - linear %g of %g", e1, l1);
    ck_assert_msg(e2 / e1 > 3 && e2 / e1 < 5, "longitudinal: ratio %g", e2 / e1);
    vehicle_free(v);
}
END_TEST

/* ---- climbing flight ---------------------------------------------------------------
 * At gamma = 3 deg the reference condition is a steady climb when T cos(alpha0) = D +
 * W sin(gamma) and L + T sin(alpha0) = W cos(gamma), i.e. at the weight
 * W = qbar S (CL0 + CD0 tan(alpha0))/(cos(gamma) - sin(gamma) tan(alpha0)). Trimmed there,
 * alpha = alpha0, theta = alpha0 + gamma, h' = V sin(gamma), and the stability-axis models
 * are the analytic ones with theta0 = gamma (Nelson's and Stengel's theta0 is the
 * stability-axis attitude): this checks the attitude transformation with gamma0 != 0. */
START_TEST(climb_trim_and_linearization)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    double gam = 3 * M_PI / 180, a0 = 4 * M_PI / 180;
    double W = ref_weight(v) / (cos(gam) - sin(gam) * tan(a0));
    vehicle_set(v, P_MASS, W / vehicle_get(v, P_G));
    vehicle_set(v, P_THETA0, 3);
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {100, 0, gam};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    assert_near(tr.alpha, a0, 1e-10);
    assert_near(tr.u[RB_DE], 0, 1e-10);
    assert_near(tr.theta, a0 + gam, 1e-10);
    assert_near(tr.xdot[RB_H], 100 * sin(gam), 1e-9);
    struct lin_result lin;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    static struct analysis an;
    ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s", err);
    const struct model *lon = &an.model[analysis_find(&an, "lon")];
    const struct model *lat = &an.model[analysis_find(&an, "lat")];
    same_model(&lin.lon, lon, 1e-7, 1e-9);
    same_model(&lin.lat, lat, 1e-7, 1e-9);
    same_input(&lin.lat, lat, "dA", 1e-7, 1e-9);
    same_roots(&lin.lat, lat, 1e-7);
    same_roots(&lin.lat6, lat, 1e-7);
    vehicle_free(v);
}
END_TEST

/* ---- wind -------------------------------------------------------------------------
 * The wind enters only through the air-relative velocity (doc/theory.md §7): the
 * linearized wind columns of the dynamics rows are minus the velocity columns rotated into
 * body axes, G(:, w_n) = -(cos(theta) F(:, u) + sin(theta) F(:, w)) and G(:, w_e) =
 * -F(:, v) at psi = phi = 0 (the navigation rows, which see the inertial velocity, differ);
 * and a trim flown in a steady wind (inertial velocity = air velocity + wind) stays
 * steady in the air while its ground speed carries the wind. */
START_TEST(wind_is_air_relative)
{
    struct vehicle *v;
    struct rigid_model rm;
    struct trim_result tr;
    trim_ref(&v, &rm, &tr);
    struct lin_result lin;
    char *err = NULL;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    const struct model *f = &lin.full12;
    double c = cos(tr.theta), s = sin(tr.theta);
    for (int i = 0; i <= RB_R; i++) {
        double want = -(c * MODEL_A(f, i, RB_U) + s * MODEL_A(f, i, RB_W));
        double scale = fabs(MODEL_A(f, i, RB_U)) + fabs(MODEL_A(f, i, RB_W)) + 1e-6;
        assert_near(MODEL_B(f, i, RB_WN), want, 1e-7 * scale);
        assert_near(MODEL_B(f, i, RB_WE), -MODEL_A(f, i, RB_V), 1e-7 * (fabs(MODEL_A(f, i, RB_V)) + 1e-6));
    }
    /* 10 m/s toward north (a tailwind) and 2 m/s down, held for 20 s */
    double x[RB_NX], u[RB_NU], xd[RB_NX];
    memcpy(x, tr.x, sizeof x);
    memcpy(u, tr.u, sizeof u);
    u[RB_WN] = 10, u[RB_WD] = 2;
    x[RB_U] += c * 10 - s * 2;
    x[RB_W] += s * 10 + c * 2;
    ck_assert_int_eq(rigid_deriv(&rm, x, u, xd, NULL), 0);
    for (int i = 0; i <= RB_PSI; i++)
        assert_near(xd[i], 0, 1e-9);
    assert_near(xd[RB_XN], 100 + 10, 1e-9);
    assert_near(xd[RB_H], -2, 1e-9);
    struct nlsim_spec sp = {.kind = NLS_FREE, .tmax = 20, .dt = 0.1};
    struct nlsim_result res;
    ck_assert_msg(nlsim_run(&rm, x, u, &sp, &res, &err) == 0, "%s", err);
    const double *xe = res.x + (size_t)(res.npts - 1) * RB_NX;
    assert_near(xe[RB_U], x[RB_U], 1e-6);
    assert_near(xe[RB_THETA], x[RB_THETA], 1e-8);
    assert_near(xe[RB_XN], 110 * 20, 1e-5);
    assert_near(xe[RB_H], -2 * 20, 1e-6);
    nlsim_free(&res);
    vehicle_free(v);
}
END_TEST

/* ---- gusts in the nonlinear model ------------------------------------------------------
 * A gust named as the linear models name theirs (core/sim.h: u_w, v_w, w_w along the
 * model's axes, here the stability axes of the trim), turned by nlsim_gust into the
 * nonlinear model's earth-axis wind through the trim attitude, gives the linear response
 * plus higher orders in the amplitude a: the longitudinal difference O(a^2) (halving a
 * quarters it: ratio 3 to 5), the lateral one O(a^3) (odd in a by the vehicle's symmetry:
 * ratio 6 to 10). The linear side: the stability-axis lon model's own gust columns (-A[:, u],
 * -A[:, w]; coef6, whose density is fixed, so the 4-state model is the whole first order),
 * lat6's v_w (-A[:, v], body y = stability y), or for the F-16, whose forces depend on h
 * (density, Mach), lon6 driven through its w_n, w_d columns by the gust's earth components. */
struct gust_lin {
    const struct model *mo; /* the linear model */
    int stab;               /* 1: mo is the stability-axis lon model [u w q theta] */
    int nin;                /* its inputs driven, with the gust's amplitude times coef */
    const char *in[3];
    double coef[3];
};

static void gust_vs_lin(const struct rigid_model *rm, const struct trim_result *tr,
                        const char *gust, enum sim_kind kind, double amp, double tmax,
                        const struct gust_lin *gl, double *errmax, double *linmax)
{
    struct nlsim_spec ns = {.tmax = tmax, .dt = 0.05, .method = NUM_ODE_RK8PD, .rtol = 1e-10,
                            .atol = 1e-10, .amp = amp, .width = 1, .input = -1};
    ns.kind = kind == SIM_DOUBLET ? NLS_DOUBLET : NLS_STEP;
    double w[3];
    ck_assert_int_eq(nlsim_gust(tr->x, tr->alpha, gust, w), 0);
    memcpy(ns.du + RB_WN, w, sizeof w);
    struct nlsim_result nr;
    char *err = NULL;
    ck_assert_msg(nlsim_run(rm, tr->x, tr->u, &ns, &nr, &err) == 0, "%s", err);
    const struct model *mo = gl->mo;
    double *lin = calloc((size_t)nr.npts * (size_t)mo->n, sizeof *lin);
    ck_assert_ptr_nonnull(lin);
    for (int k = 0; k < gl->nin; k++) {
        struct sim_spec ls = {.kind = kind, .amp = amp * gl->coef[k], .width = 1, .tmax = tmax,
                              .dt = 0.05, .gust_v = tr->air.V};
        snprintf(ls.input, MODEL_LABEL_MAX, "%s", gl->in[k]);
        struct sim_result lr;
        ck_assert_msg(sim_run(mo, &ls, &lr, &err) == 0, "%s", err);
        ck_assert_int_eq(lr.npts, nr.npts);
        for (size_t i = 0; i < (size_t)nr.npts * (size_t)mo->n; i++)
            lin[i] += lr.x[i];
        sim_free(&lr);
    }
    double ca = cos(tr->alpha), sa = sin(tr->alpha);
    *errmax = *linmax = 0;
    for (int k = 0; k < nr.npts; k++) {
        const double *x = nr.x + (size_t)k * RB_NX;
        for (int i = 0; i < mo->n && i < 4; i++) {
            double d;
            if (gl->stab) { /* [u_s w_s q theta] (Etkin & Reid §4.7) */
                double y[4] = {ca * x[RB_U] + sa * x[RB_W] - tr->air.V,
                               -sa * x[RB_U] + ca * x[RB_W], x[RB_Q],
                               x[RB_THETA] - tr->x[RB_THETA]};
                d = y[i];
            } else {
                int j = -1;
                for (int r = 0; r < RB_NX; r++)
                    if (strcmp(rigid_state_names[r], mo->state[i]) == 0)
                        j = r;
                ck_assert_int_ge(j, 0);
                d = x[j] - tr->x[j];
            }
            double l = lin[(size_t)k * mo->n + i];
            *errmax = fmax(*errmax, fabs(d - l));
            *linmax = fmax(*linmax, fabs(l));
        }
    }
    free(lin);
    nlsim_free(&nr);
}

/* the ratio of the differences at amplitudes 2a and a is within lo .. hi, the difference
 * at a within rel of the response */
static void gust_order(const struct rigid_model *rm, const struct trim_result *tr,
                       const char *gust, enum sim_kind kind, double a, double tmax,
                       const struct gust_lin *gl, double rel, double lo, double hi)
{
    double e1, l1, e2, l2;
    gust_vs_lin(rm, tr, gust, kind, a, tmax, gl, &e1, &l1);
    gust_vs_lin(rm, tr, gust, kind, 2 * a, tmax, gl, &e2, &l2);
    ck_assert_msg(l1 > 0 && e1 < rel * l1, "%s %g: nonlinear - linear %g of %g", gust, a, e1,
                  l1);
    ck_assert_msg(e2 / e1 > lo && e2 / e1 < hi, "%s: ratio %g (%g / %g)", gust, e2 / e1, e2,
                  e1);
}

START_TEST(gust_matches_linear_coef6)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    static struct lin_result lin;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    /* the earth-axis wind of the stability-axis gusts: level flight (gamma = 0), so u_w
     * points north and w_w down; v_w east */
    double w[3];
    ck_assert_int_eq(nlsim_gust(tr.x, tr.alpha, "u_w", w), 0);
    assert_near(w[0], 1, 1e-12);
    assert_near(w[1], 0, 1e-12);
    assert_near(w[2], 0, 1e-12);
    ck_assert_int_eq(nlsim_gust(tr.x, tr.alpha, "w_w", w), 0);
    assert_near(w[0], 0, 1e-12);
    assert_near(w[2], 1, 1e-12);
    ck_assert_int_eq(nlsim_gust(tr.x, tr.alpha, "v_w", w), 0);
    assert_near(w[1], 1, 1e-12);
    ck_assert_int_eq(nlsim_gust(tr.x, tr.alpha, "x_w", w), -1);
    struct gust_lin lu = {&lin.lon, 1, 1, {"u_w"}, {1}}, lw = {&lin.lon, 1, 1, {"w_w"}, {1}};
    struct gust_lin lv = {&lin.lat6, 0, 1, {"v_w"}, {1}};
    gust_order(&rm, &tr, "u_w", SIM_STEP, 1, 10, &lu, 2e-2, 3, 5);
    gust_order(&rm, &tr, "w_w", SIM_DOUBLET, 1, 10, &lw, 2e-2, 3, 5);
    gust_order(&rm, &tr, "v_w", SIM_STEP, 1, 10, &lv, 1e-3, 6, 10);
    vehicle_free(v);
}
END_TEST

START_TEST(gust_matches_linear_f16)
{
    struct vehicle *v = load("vehicles/f16.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    static struct lin_result lin;
    ck_assert_msg(linearize(&rm, tr.x, tr.u, &lin, &err) == 0, "%s", err);
    double w[3];
    ck_assert_int_eq(nlsim_gust(tr.x, tr.alpha, "w_w", w), 0);
    /* the stability z axis in earth axes: (-sin gamma, 0, cos gamma), gamma = theta - alpha */
    double gam = tr.x[RB_THETA] - tr.alpha;
    assert_near(w[0], -sin(gam), 1e-12);
    assert_near(w[2], cos(gam), 1e-12);
    struct gust_lin lw = {&lin.lon6, 0, 2, {"w_n", "w_d"}, {w[0], w[2]}};
    struct gust_lin lv = {&lin.lat6, 0, 1, {"v_w"}, {1}};
    gust_order(&rm, &tr, "w_w", SIM_DOUBLET, 1, 10, &lw, 1e-2, 3, 5);
    gust_order(&rm, &tr, "v_w", SIM_STEP, 1, 10, &lv, 1e-3, 6, 10);
    vehicle_free(v);
}
END_TEST

/* ---- the dense-output stepper ---------------------------------------------------------
 * DOPRI5 (num/ode.h) steps by its error control alone and interpolates the 100 Hz outputs
 * inside its steps: over 60 s of the F-16 (a sideslip of 1 ft/s at xcg 0.35, an elevator
 * doublet at the stable xcg 0.30) its response at 1e-9 per step is within 1e-7 (ft, ft/s,
 * rad, rad/s) plus 1e-7 of each state's largest excursion of rk8pd's at 1e-12 stepping to
 * every output (the reference), with under a fifth of rk8pd's steps. The global error is that of
 * the tolerance (rk8pd, forced to steps of 0.01 s, is far more accurate than it asks). */
static double dev_from(const struct nlsim_result *a, const struct nlsim_result *ref,
                       const double *x0)
{
    double worst = 0;
    for (int i = 0; i < RB_NX; i++) {
        double m = 0, d = 0;
        for (int k = 0; k < ref->npts; k++) {
            double r = ref->x[(size_t)k * RB_NX + i];
            m = fmax(m, fabs(r - x0[i]));
            d = fmax(d, fabs(a->x[(size_t)k * RB_NX + i] - r));
        }
        worst = fmax(worst, d / (1 + m));
    }
    return worst;
}

START_TEST(dopri5_matches_rk8pd_f16)
{
    for (int c = 0; c < 2; c++) {
        struct vehicle *v = load("vehicles/f16.veh");
        if (c == 1)
            vehicle_set(v, P_XCG, 0.30);
        struct rigid_model rm;
        struct trim_result tr;
        char *err = NULL;
        ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
        struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
        ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
        struct nlsim_spec ns = {.tmax = 60, .dt = 0.01, .method = NUM_ODE_RK8PD, .rtol = 1e-12,
                                .atol = 1e-12};
        if (c == 0) {
            ns.kind = NLS_FREE, ns.dx0[RB_V] = 1;
        } else {
            ns.kind = NLS_DOUBLET, ns.input = RB_DE, ns.amp = 0.01, ns.width = 1;
        }
        struct nlsim_result ref, dp;
        ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &ref, &err) == 0, "%s", err);
        ns.rtol = ns.atol = 1e-9;
        ns.method = NUM_ODE_DOPRI5;
        ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &dp, &err) == 0, "%s", err);
        double e = dev_from(&dp, &ref, tr.x);
        ck_assert_msg(e < 1e-7, "case %d: dopri5 %g from the reference", c, e);
        ck_assert_msg(dp.steps < ref.steps / 5, "case %d: %ld steps (rk8pd %ld)", c, dp.steps,
                      ref.steps);
        /* a looser tolerance is visibly less accurate: the test can fail */
        struct nlsim_result lo;
        ns.rtol = ns.atol = 1e-5;
        ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &lo, &err) == 0, "%s", err);
        ck_assert_msg(dev_from(&lo, &ref, tr.x) > 1e-7, "case %d: 1e-5 %g", c,
                      dev_from(&lo, &ref, tr.x));
        nlsim_free(&ref);
        nlsim_free(&dp);
        nlsim_free(&lo);
        vehicle_free(v);
    }
}
END_TEST

/* ---- the attitude as a quaternion ------------------------------------------------------
 * nlsim integrates the attitude as a quaternion (rigid_deriv_quat; Stevens & Lewis, 2nd ed.,
 * §1.3): the Euler angles and the quaternion go one into the other, the body equations are
 * rigid_deriv's, the quaternion's rate is that of the Euler angles' quaternion along their
 * own rates, and the normalizing term pulls |q| back to 1. */
START_TEST(quat_kinematics_match_euler)
{
    const double D = M_PI / 180;
    static const double e[][3] = {{0, 0, 0},       {10, 20, 30},   {-170, -60, 170},
                                  {45, 89.9, -90}, {120, -89, 5},  {-30, 75, 179}};
    for (size_t i = 0; i < sizeof e / sizeof e[0]; i++) {
        double qt[4], ph, th, ps;
        rigid_quat_from_euler(e[i][0] * D, e[i][1] * D, e[i][2] * D, qt);
        assert_near(qt[0] * qt[0] + qt[1] * qt[1] + qt[2] * qt[2] + qt[3] * qt[3], 1, 1e-15);
        rigid_quat_to_euler(qt, &ph, &th, &ps);
        assert_near(ph, e[i][0] * D, 1e-9);
        assert_near(th, e[i][1] * D, 1e-9);
        assert_near(ps, e[i][2] * D, 1e-9);
        /* (phi + 180, 180 - theta, psi + 180) is the same attitude: q or -q */
        double q2[4];
        rigid_quat_from_euler((e[i][0] + 180) * D, (180 - e[i][1]) * D, (e[i][2] + 180) * D, q2);
        double sg = q2[0] * qt[0] + q2[1] * qt[1] + q2[2] * qt[2] + q2[3] * qt[3] < 0 ? -1 : 1;
        for (int j = 0; j < 4; j++)
            assert_near(sg * q2[j], qt[j], 1e-12);
    }
    /* rigid_deriv and rigid_deriv_quat at a state away from the trim */
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    double x[RB_NX] = {95, 4, 6, 0.3, -0.2, 0.1, 0.5, 0.7, -2.0, 10, 20, 300, 0};
    double u[RB_NU] = {0.02, -0.01, 0.03, 5000, 1, -2, 0.5};
    double xd[RB_NX], xq[RQ_NX], xqd[RQ_NX];
    ck_assert_int_eq(rigid_deriv(&rm, x, u, xd, NULL), 0);
    rigid_state_to_quat(x, xq);
    ck_assert_int_eq(rigid_deriv_quat(&rm, xq, u, xqd, NULL), 0);
    for (int j = 0; j < RB_PHI; j++)
        assert_near(xqd[j], xd[j], 1e-12 * (1 + fabs(xd[j])));
    for (int j = RB_XN; j < RB_NX; j++)
        assert_near(xqd[RQ_XN + j - RB_XN], xd[j], 1e-12 * (1 + fabs(xd[j])));
    /* q' = d/dt q(phi, theta, psi) along the Euler rates, central differences */
    double h = 1e-6, qp[4], qm[4];
    rigid_quat_from_euler(x[RB_PHI] + h * xd[RB_PHI], x[RB_THETA] + h * xd[RB_THETA],
                          x[RB_PSI] + h * xd[RB_PSI], qp);
    rigid_quat_from_euler(x[RB_PHI] - h * xd[RB_PHI], x[RB_THETA] - h * xd[RB_THETA],
                          x[RB_PSI] - h * xd[RB_PSI], qm);
    for (int j = 0; j < 4; j++)
        assert_near(xqd[RQ_Q0 + j], (qp[j] - qm[j]) / (2 * h), 1e-9);
    /* off |q| = 1: the same body derivatives (the attitude is q/|q|), and q . q' =
     * K (1 - |q|^2) |q|^2 (the kinematic part is normal to q) */
    for (int j = 0; j < 4; j++)
        xq[RQ_Q0 + j] *= 1.1;
    double xqd2[RQ_NX];
    ck_assert_int_eq(rigid_deriv_quat(&rm, xq, u, xqd2, NULL), 0);
    for (int j = 0; j < RB_PHI; j++)
        assert_near(xqd2[j], xd[j], 1e-12 * (1 + fabs(xd[j])));
    double n2 = 0, dot = 0;
    for (int j = 0; j < 4; j++)
        n2 += xq[RQ_Q0 + j] * xq[RQ_Q0 + j], dot += xq[RQ_Q0 + j] * xqd2[RQ_Q0 + j];
    assert_near(dot, RQ_NORM_GAIN * (1 - n2) * n2, 1e-14);
    vehicle_free(v);
}
END_TEST

/* A pitch-up through the vertical with the wings level (coef6, theta 80 deg, q 20 deg/s):
 * the nose passes straight up exactly (no lateral motion at all), theta goes on past 90
 * deg with phi and psi 0, the pass is found at the same time whatever dt, and the motion is
 * the same as the Euler-angle equations give it (theta' = q when phi = 0: theta(t) - theta(0)
 * is the integral of q, by the trapezoidal rule on a fine grid). */
START_TEST(loop_passes_vertical_exactly)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    const double D = M_PI / 180;
    double tv[2];
    for (int c = 0; c < 2; c++) {
        struct nlsim_spec ns = {.tmax = 3, .dt = c ? 0.001 : 0.1, .method = NUM_ODE_DOPRI5,
                                .kind = NLS_FREE};
        ns.dx0[RB_THETA] = 80 * D - tr.x[RB_THETA];
        ns.dx0[RB_Q] = 20 * D;
        struct nlsim_result r;
        ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &r, &err) == 0, "%s", err);
        ck_assert_int_eq(r.nvert, 1);
        ck_assert_int_eq(r.vert[0].up, 1);
        ck_assert(r.vert[0].miss == 0);
        tv[c] = r.vert[0].t;
        double integral = 0, th0 = r.x[RB_THETA];
        for (int k = 0; k < r.npts; k++) {
            const double *x = r.x + (size_t)k * RB_NX;
            assert_near(x[RB_PHI], 0, 1e-12);
            assert_near(x[RB_PSI], 0, 1e-12);
            if (k > 0) {
                ck_assert(x[RB_THETA] > (x - RB_NX)[RB_THETA] - 1e-3 * D);
                integral += 0.5 * r.dt * (x[RB_Q] + (x - RB_NX)[RB_Q]);
                if (c == 1)
                    assert_near(x[RB_THETA] - th0, integral, 1e-6);
            }
        }
        ck_assert_msg(r.x[(size_t)(r.npts - 1) * RB_NX + RB_THETA] > 90.5 * D, "theta %g",
                      r.x[(size_t)(r.npts - 1) * RB_NX + RB_THETA] / D);
        nlsim_free(&r);
    }
    assert_near(tv[0], tv[1], 1e-5);
    assert_near(tv[0], 2.71, 0.01); /* sim nonlinear initial lon theta=76.04deg q=20deg/s */
    vehicle_free(v);
}
END_TEST

/* The F-16 from a sideslip of 30 deg (sim nonlinear initial lat beta=30deg): it pitches
 * down past the vertical, missing it by about half a degree at t = 4.16 s, where phi and
 * psi swing through 180 deg in about 0.1 s. The near miss and the Euler angles' track are
 * the same at dt 0.02 s and 0.5 s (the track refined where the angles move fast); phi and
 * psi never jump (no step of 90 deg or more) even at 0.02 s. */
START_TEST(f16_near_vertical_same_whatever_dt)
{
    struct vehicle *v = load("vehicles/f16.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    const double D = M_PI / 180;
    struct nlsim_result r[2];
    for (int c = 0; c < 2; c++) {
        struct nlsim_spec ns = {.tmax = 10, .dt = c ? 0.5 : 0.02, .method = NUM_ODE_DOPRI5,
                                .kind = NLS_FREE};
        /* a sideslip of 30 deg at the trim's airspeed and alpha (cmd_plot.c's nl_initial) */
        double V = tr.air.V, b = 30 * D, us = V * cos(b);
        ns.dx0[RB_U] = cos(tr.alpha) * us - tr.x[RB_U];
        ns.dx0[RB_W] = sin(tr.alpha) * us - tr.x[RB_W];
        ns.dx0[RB_V] = V * sin(b);
        ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &r[c], &err) == 0, "%s", err);
        ck_assert_int_eq(r[c].nvert, 1);
        ck_assert_int_eq(r[c].vert[0].up, -1);
        ck_assert_msg(r[c].vert[0].miss > 0.45 * D && r[c].vert[0].miss < 0.6 * D, "miss %g",
                      r[c].vert[0].miss / D);
        assert_near(r[c].vert[0].t, 4.16, 0.005);
    }
    assert_near(r[0].vert[0].t, r[1].vert[0].t, 1e-5);
    assert_near(r[0].vert[0].miss, r[1].vert[0].miss, 1e-6);
    for (int k = 0; k < r[1].npts; k++)
        for (int j = RB_PHI; j <= RB_PSI; j++)
            assert_near(r[1].x[(size_t)k * RB_NX + j], r[0].x[(size_t)k * 25 * RB_NX + j], 1e-6);
    for (int k = 1; k < r[0].npts; k++)
        for (int j = RB_PHI; j <= RB_PSI; j += 2)
            ck_assert(fabs(r[0].x[(size_t)k * RB_NX + j] - r[0].x[(size_t)(k - 1) * RB_NX + j]) <
                      90 * D);
    /* the swing: phi from about 0 before to about 180 deg after */
    assert_near(r[0].x[200 * RB_NX + RB_PHI], 0, 5 * D);
    assert_near(r[0].x[250 * RB_NX + RB_PHI], M_PI, 5 * D);
    nlsim_free(&r[0]);
    nlsim_free(&r[1]);
    vehicle_free(v);
}
END_TEST

/* The near-miss verdict at its bound NLS_NEAR_VERT (5 deg): coef6 pitched up to theta 80
 * deg at 20 deg/s with the wings rolled 24 deg passes 4.96 deg from straight up (a near
 * miss, the angle as a dense grid of dt 0.001 s finds it), rolled 25 deg more than 5 deg
 * from it (none); the verdict is the same at dt 0.1 s. */
START_TEST(near_miss_bound_coef6)
{
    struct vehicle *v = load("tests/data/coef6.veh");
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    ck_assert_msg(rigid_from_vehicle(v, &rm, &err) == 0, "%s", err);
    struct trim_spec sp = {vehicle_get(v, P_V), 0, 0};
    ck_assert_msg(trim_straight(&rm, &sp, &tr, &err) == 0, "%s", err);
    const double D = M_PI / 180;
    for (int c = 0; c < 2; c++) {
        double dense = INFINITY, tdense = 0;
        for (int g = 0; g < 2; g++) {
            struct nlsim_spec ns = {.tmax = 4, .dt = g ? 0.001 : 0.1, .method = NUM_ODE_DOPRI5,
                                    .kind = NLS_FREE};
            ns.dx0[RB_THETA] = 80 * D - tr.x[RB_THETA];
            ns.dx0[RB_Q] = 20 * D;
            ns.dx0[RB_PHI] = (c ? 25 : 24) * D;
            struct nlsim_result r;
            ck_assert_msg(nlsim_run(&rm, tr.x, tr.u, &ns, &r, &err) == 0, "%s", err);
            ck_assert_int_eq(r.nvert, c ? 0 : 1);
            for (int k = 0; g == 1 && k < r.npts; k++) {
                double th = r.x[(size_t)k * RB_NX + RB_THETA];
                double off = fabs(remainder(th - M_PI / 2, M_PI));
                if (off < dense)
                    dense = off, tdense = r.t[k];
            }
            if (c == 0) {
                ck_assert_int_eq(r.vert[0].up, 1);
                ck_assert_msg(r.vert[0].miss > 4.9 * D && r.vert[0].miss < NLS_NEAR_VERT,
                              "miss %g", r.vert[0].miss / D);
                if (g == 1) {
                    assert_near(r.vert[0].miss, dense, 1e-5 * D);
                    assert_near(r.vert[0].t, tdense, 0.002);
                }
            }
            nlsim_free(&r);
        }
        if (c == 1)
            ck_assert_msg(dense > NLS_NEAR_VERT, "dense %g", dense / D);
    }
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rigid");
    TCase *tc = tcase_create("rigid");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, atmos_1976_table);
    tcase_add_test(tc, atmos_adc_formulas);
    tcase_add_test(tc, torque_free_conserves);
    tcase_add_test(tc, trim_reference_returns_alpha0);
    tcase_add_test(tc, trim_file_weight_near_alpha0);
    tcase_add_test(tc, trim_reference_alpha0_zero);
    tcase_add_test(tc, trim_impossible_is_an_error);
    tcase_add_test(tc, trim_f16_what_is_missing);
    tcase_add_test(tc, turn_trim_coef6);
    tcase_add_test(tc, linearized_matches_analytic);
    tcase_add_test(tc, nonlinear_matches_linear_small);
    tcase_add_test(tc, climb_trim_and_linearization);
    tcase_add_test(tc, wind_is_air_relative);
    tcase_add_test(tc, gust_matches_linear_coef6);
    tcase_add_test(tc, gust_matches_linear_f16);
    tcase_add_test(tc, dopri5_matches_rk8pd_f16);
    tcase_add_test(tc, quat_kinematics_match_euler);
    tcase_add_test(tc, loop_passes_vertical_exactly);
    tcase_add_test(tc, f16_near_vertical_same_whatever_dt);
    tcase_add_test(tc, near_miss_bound_coef6);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
