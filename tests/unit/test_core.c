/* test_core.c - src/core: metrics edge cases, primed derivatives, coefficient conversion
 * against hand-computed values, inertia rotation invariants, the lateral model's layout,
 * mode identification (split Dutch roll, integrators, coupled roll-spiral), the
 * approximations against their closed forms, and the business jet against Stengel. */
#include "core/analysis.h"
#include "core/sim.h"
#include "core/tf.h"
#include "io/vehfile.h"
#define TESTUTIL_VEHICLES
#include "testutil.h"

#include <string.h>

static void setv(struct vehicle *v, enum param_id id, double x)
{
    v->val[id] = x;
    v->isset[id] = 1;
}

START_TEST(metrics_stable_real)
{
    struct mode_metrics m;
    mode_metrics(-2.0, 1e-12, &m);
    assert_near(m.zeta, 1, 0);
    assert_near(m.wn, 2, 0);
    assert_near(m.tau, 0.5, 1e-15);
    assert_near(m.t_half, log(2) / 2, 1e-15);
    ck_assert(isnan(m.t_double) && isnan(m.period) && isnan(m.n_half));
}
END_TEST

START_TEST(metrics_unstable_real)
{
    struct mode_metrics m;
    mode_metrics(0.5, 1e-12, &m);
    assert_near(m.zeta, -1, 0);
    assert_near(m.tau, -2, 1e-15);
    assert_near(m.t_double, log(2) / 0.5, 1e-15);
    ck_assert(isnan(m.t_half));
}
END_TEST

START_TEST(metrics_zero_root)
{
    struct mode_metrics m;
    mode_metrics(1e-14, 1e-12, &m);
    assert_near(m.wn, 0, 0);
    assert_near(m.re, 0, 0);
    ck_assert(isnan(m.zeta) && isnan(m.tau) && isnan(m.t_half) && isnan(m.t_double));
}
END_TEST

START_TEST(metrics_pure_imaginary)
{
    struct mode_metrics m;
    mode_metrics(CMPLX(0, 2), 1e-12, &m);
    assert_near(m.zeta, 0, 0);
    assert_near(m.wn, 2, 0);
    assert_near(m.period, M_PI, 1e-15);
    ck_assert(isnan(m.tau) && isnan(m.t_half) && isnan(m.t_double) && isnan(m.n_half));
}
END_TEST

START_TEST(metrics_damped_pair)
{
    struct mode_metrics m;
    mode_metrics(CMPLX(-0.3, 4), 1e-12, &m);
    double wn = hypot(0.3, 4);
    assert_near(m.wn, wn, 1e-15);
    assert_near(m.zeta, 0.3 / wn, 1e-15);
    assert_near(m.period, 2 * M_PI / 4, 1e-15);
    assert_near(m.n_half, (log(2) / 0.3) / (2 * M_PI / 4), 1e-12);
}
END_TEST

START_TEST(repeated_roots_identified)
{
    struct model mo;
    model_init(&mo, "t", 2, 0, HINT_GENERIC, "", "");
    strcpy(mo.state[0], "u");
    strcpy(mo.state[1], "w");
    double a[4] = {-1, 0, 0, -1};
    memcpy(mo.a, a, sizeof a);
    struct modes ms;
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert_int_eq(ms.n, 2);
    assert_near(creal(ms.mode[0].lambda), -1, 1e-14);
    assert_near(creal(ms.mode[1].lambda), -1, 1e-14);
    ck_assert_str_eq(ms.mode[0].name, "real");
}
END_TEST

/* A coefficient-form vehicle with round numbers (hand computations in the tests). */
static struct vehicle *coef_vehicle(void)
{
    struct vehicle *v = vehicle_new("coef");
    setv(v, P_V, 100);
    setv(v, P_RHO, 1.225);
    setv(v, P_S, 20);
    setv(v, P_B, 10);
    setv(v, P_MASS, 5000);
    setv(v, P_IXX, 20000);
    setv(v, P_IZZ, 40000);
    setv(v, P_CYBETA, -0.6);
    setv(v, P_CYR, 0.4);
    setv(v, P_CLBETA, -0.1);
    setv(v, P_CLP, -0.5);
    setv(v, P_CLR, 0.1);
    setv(v, P_CNBETA, 0.12);
    setv(v, P_CNP, -0.03);
    setv(v, P_CNR, -0.2);
    setv(v, P_CLDA, 0.2);
    setv(v, P_CNDR, -0.1);
    return v;
}

START_TEST(coefficients_to_dimensional)
{
    /* qbar = 0.5 * 1.225 * 100^2 = 6125; qbar S = 122500 (by hand) */
    struct vehicle *v = coef_vehicle();
    struct lat_derivs d;
    ck_assert_int_eq(vehicle_lat_source(v), AXIS_COEFFICIENTS);
    ck_assert_int_eq(vehicle_lat_raw(v, &d, NULL), 0);
    assert_near(d.Yb, -14.7, 1e-12);
    assert_near(d.Yp, 0, 0);
    assert_near(d.Yr, 0.49, 1e-12);
    assert_near(d.Lb, -6.125, 1e-12);
    assert_near(d.Lp, -1.53125, 1e-12);
    assert_near(d.Lr, 0.30625, 1e-12);
    assert_near(d.Nb, 3.675, 1e-12);
    assert_near(d.Np, -0.0459375, 1e-12);
    assert_near(d.Nr, -0.30625, 1e-12);
    assert_near(d.LdA, 12.25, 1e-12);
    assert_near(d.NdR, -3.0625, 1e-12);
    vehicle_free(v);
}
END_TEST

START_TEST(coefficients_weight_us_units)
{
    struct vehicle *v = coef_vehicle();
    v->isset[P_MASS] = 0;
    setv(v, P_UNITS, VU_US);
    setv(v, P_WEIGHT, 5000 * 32.174); /* lbf: m = W/g = 5000 slug */
    assert_near(vehicle_get(v, P_G), 32.174, 0);
    assert_near(vehicle_mass(v), 5000, 1e-9);
    struct lat_derivs d;
    ck_assert_int_eq(vehicle_lat_raw(v, &d, NULL), 0);
    assert_near(d.Yb, -14.7, 1e-9);
    vehicle_free(v);
}
END_TEST

START_TEST(primed_derivatives)
{
    struct vehicle *v = coef_vehicle();
    setv(v, P_IXZ, 2000);
    struct lat_derivs d;
    ck_assert_int_eq(vehicle_lat_raw(v, &d, NULL), 0);
    ck_assert_int_eq(vehicle_lat_prime(v, &d, NULL), 0);
    /* G = 1/(1 - 2000^2/(20000*40000)) = 1/0.995; L'b = G(-6.125 + 0.1*3.675),
     * N'b = G(3.675 + 0.05*(-6.125)) (by hand) */
    assert_near(d.Lb, -5.7575 / 0.995, 1e-12);
    assert_near(d.Nb, 3.36875 / 0.995, 1e-12);
    assert_near(d.Yb, -14.7, 1e-12); /* Y is not primed */
    setv(v, P_PRIMED, 1);
    ck_assert_int_eq(vehicle_lat_raw(v, &d, NULL), 0);
    ck_assert_int_eq(vehicle_lat_prime(v, &d, NULL), 0);
    assert_near(d.Lb, -6.125, 1e-12);
    vehicle_free(v);
}
END_TEST

START_TEST(inertia_body_to_stability)
{
    struct vehicle *v = coef_vehicle();
    setv(v, P_IXZ, 2000);
    setv(v, P_AXES, VA_BODY);
    double ix, iz, ixz;
    setv(v, P_ALPHA0, 0);
    ck_assert_int_eq(vehicle_inertia_stab(v, &ix, &iz, &ixz), 0);
    assert_near(ix, 20000, 1e-9);
    assert_near(ixz, 2000, 1e-9);
    setv(v, P_ALPHA0, 10);
    ck_assert_int_eq(vehicle_inertia_stab(v, &ix, &iz, &ixz), 0);
    /* tensor invariants: trace and determinant of the x-z block */
    assert_near(ix + iz, 60000, 1e-9);
    assert_near(ix * iz - ixz * ixz, 20000.0 * 40000 - 2000.0 * 2000, 1e-3);
    ck_assert(ix < 20000 && ix > 19000); /* rotates toward Izz, minus Ixz sin 2a */
    vehicle_free(v);
}
END_TEST

START_TEST(lat_model_layout)
{
    struct lat_derivs d = {.V = 50, .g = 9.8, .theta0 = 0.1, .Yb = -10, .Yp = 1, .Yr = 2,
                           .Lb = -3, .Lp = -4, .Lr = 0.5, .Nb = 2, .Np = -0.1, .Nr = -0.3,
                           .YdR = 5, .LdA = 6, .NdR = -1};
    struct model mo;
    analysis_lat_model(&d, &mo);
    ck_assert_str_eq(mo.state[0], "r");
    ck_assert_str_eq(mo.state[3], "phi");
    assert_near(MODEL_A(&mo, 0, 0), -0.3, 0);
    assert_near(MODEL_A(&mo, 1, 0), 2.0 / 50 - 1, 1e-15);
    assert_near(MODEL_A(&mo, 1, 1), -10.0 / 50, 1e-15);
    assert_near(MODEL_A(&mo, 1, 3), 9.8 * cos(0.1) / 50, 1e-15);
    assert_near(MODEL_A(&mo, 3, 0), tan(0.1), 1e-15);
    assert_near(MODEL_A(&mo, 3, 2), 1, 0);
    assert_near(MODEL_B(&mo, 1, 1), 5.0 / 50, 1e-15);
    assert_near(MODEL_B(&mo, 2, 0), 6, 0);
}
END_TEST

/* The business jet through the vehicle file; published values (Stengel) to 3 figures. */
static void check_bizjet(const char *file)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath(file), &v, NULL, NULL, &e) == 0, "%s: %s", e.where,
                  e.msg);
    static struct analysis an;
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    const struct modes *lat = &an.modes[analysis_find(&an, "lat")];
    const struct mode *dr = modes_find(lat, "dutch_roll"), *roll = modes_find(lat, "roll"),
                      *sp = modes_find(lat, "spiral");
    ck_assert(dr && roll && sp);
    assert_sig(creal(sp->lambda), 0.00883, 3);
    assert_sig(creal(roll->lambda), -1.20, 3);
    assert_sig(creal(dr->lambda), -0.116, 3);
    assert_sig(cimag(dr->lambda), 1.39, 3);
    assert_sig(dr->m.zeta, 0.0832, 3);
    assert_sig(dr->m.wn, 1.39, 3);
    const struct mode *a = modes_find(&an.modes[analysis_find(&an, "dr")], "dutch_roll");
    ck_assert(a);
    assert_sig(creal(a->lambda), -0.132, 3);
    assert_sig(cimag(a->lambda), 1.38, 3);
    assert_sig(a->m.zeta, 0.0955, 3);
    assert_sig(a->m.wn, 1.38, 3);
    const struct modes *rs = &an.modes[analysis_find(&an, "rs")];
    assert_sig(creal(modes_find(rs, "roll")->lambda), -1.16, 3);
    assert_near(creal(modes_find(rs, "spiral")->lambda), 0, 1e-12);
    vehicle_free(v);
}

START_TEST(bizjet_derivatives_published)
{
    check_bizjet("vehicles/bizjet.veh");
}
END_TEST

START_TEST(bizjet_statespace_published)
{
    check_bizjet("vehicles/bizjet-ss.veh");
}
END_TEST

/* The bizjet lateral model built directly from Stengel's F. */
static void bizjet_model(struct model *mo)
{
    struct lat_derivs d = {.V = 9.80665 / 0.0958, .g = 9.80665, .Nr = -0.1079, .Nb = 1.9011,
                           .Np = 0.0566, .Lr = 0.2501, .Lb = -2.408, .Lp = -1.1616,
                           .NdR = -1.1196, .LdA = 2.3106};
    d.Yb = -0.1567 * d.V;
    analysis_lat_model(&d, mo);
}

START_TEST(approximations_closed_forms)
{
    struct vehicle *v = vehicle_new("b");
    v->nss = 1;
    bizjet_model(&v->ss[0]);
    static struct analysis an;
    ck_assert_int_eq(analysis_build(v, &an, NULL), 0);
    double Nr = -0.1079, Nb = 1.9011, Np = 0.0566, Lr = 0.2501, Lb = -2.408, Lp = -1.1616;
    double gV = 0.0958, YbV = -0.1567;
    /* dr: wn^2 = Nb (1 - Yr/V) + Nr Yb/V, 2 zeta wn = -(Nr + Yb/V) (Stengel) */
    const struct mode *dr = modes_find(&an.modes[analysis_find(&an, "dr")], "dutch_roll");
    double wn = sqrt(Nb + Nr * YbV);
    assert_near(dr->m.wn, wn, 1e-12);
    assert_near(dr->m.zeta, -(Nr + YbV) / (2 * wn), 1e-12);
    /* spiral, classic: (g/V)(Lb Nr - Lr Nb)/(Lp Nb - Lb Np) */
    double cl = gV * (Lb * Nr - Lr * Nb) / (Lp * Nb - Lb * Np);
    assert_near(an.model[analysis_find(&an, "spiral_cl")].a[0], cl, 1e-15);
    /* spiral -E/D with the quartic coefficients of doc/theory.md §1 (Yp = Yr = 0) */
    double D = Lb * Np - Lp * Nb - gV * Lb - YbV * (Lp * Nr - Lr * Np);
    double E = gV * (Lb * Nr - Lr * Nb);
    assert_near(an.model[analysis_find(&an, "spiral_ed")].a[0], -E / D, 1e-12);
    /* rsq roots of Nb s^2 + (Lb Np - Lp Nb - gV Lb) s + gV (Lb Nr - Lr Nb) */
    double qa = Nb, qb = Lb * Np - Lp * Nb - gV * Lb, qc = E;
    double disc = sqrt(qb * qb - 4 * qa * qc);
    const struct modes *rsq = &an.modes[analysis_find(&an, "rsq")];
    assert_near(creal(modes_find(rsq, "roll")->lambda), (-qb - disc) / (2 * qa), 1e-12);
    assert_near(creal(modes_find(rsq, "spiral")->lambda), (-qb + disc) / (2 * qa), 1e-12);
    /* rs_res = F_RS - F_DR^RS F_DR^-1 F_RS^DR, with the 2x2 inverse by hand */
    double f11 = Nr, f12 = Nb, f21 = -1, f22 = YbV, det = f11 * f22 - f12 * f21;
    double i11 = f22 / det, i12 = -f12 / det, i21 = -f21 / det, i22 = f11 / det;
    /* F_RS^DR = [Np 0; 0 gV]; F_DR^RS = [Lr Lb; 0 0]; row p of the product: */
    double x11 = i11 * Np, x12 = i12 * gV, x21 = i21 * Np, x22 = i22 * gV;
    double a11 = Lp - (Lr * x11 + Lb * x21), a12 = 0 - (Lr * x12 + Lb * x22);
    const struct model *rr = &an.model[analysis_find(&an, "rs_res")];
    assert_near(MODEL_A(rr, 0, 0), a11, 1e-12);
    assert_near(MODEL_A(rr, 0, 1), a12, 1e-12);
    assert_near(MODEL_A(rr, 1, 0), 1, 1e-15);
    assert_near(MODEL_A(rr, 1, 1), 0, 1e-15);
    /* dr_res: p fast, (r, beta, phi) slow: A* = A_ss - A_sp A_ps / L'p; the beta row has
     * no p term (Yp = 0) and stays as it was */
    const struct model *dres = &an.model[analysis_find(&an, "dr_res")];
    ck_assert_int_eq(dres->n, 3);
    ck_assert_str_eq(dres->state[2], "phi");
    assert_near(MODEL_A(dres, 0, 0), Nr - Np * Lr / Lp, 1e-12);
    assert_near(MODEL_A(dres, 0, 1), Nb - Np * Lb / Lp, 1e-12);
    assert_near(MODEL_A(dres, 0, 2), 0, 1e-15);
    assert_near(MODEL_A(dres, 1, 1), YbV, 1e-15);
    assert_near(MODEL_A(dres, 1, 2), gV, 1e-15);
    assert_near(MODEL_A(dres, 2, 0), -Lr / Lp, 1e-12);
    assert_near(MODEL_A(dres, 2, 1), -Lb / Lp, 1e-12);
    assert_near(MODEL_A(dres, 2, 2), 0, 1e-15);
    const struct modes *drm = &an.modes[analysis_find(&an, "dr_res")];
    ck_assert_ptr_nonnull(modes_find(drm, "dutch_roll"));
    ck_assert_ptr_nonnull(modes_find(drm, "spiral"));
    vehicle_free(v);
}
END_TEST

START_TEST(split_dutch_roll)
{
    struct model mo;
    model_init(&mo, "t", 2, 0, HINT_LAT, "", "");
    strcpy(mo.state[0], "r");
    strcpy(mo.state[1], "beta");
    /* s^2 + 1.5 s + 0.4: two stable real roots, fast and slow by |lambda| */
    double a[4] = {-1, -0.1, -1, -0.5};
    memcpy(mo.a, a, sizeof a);
    struct modes ms;
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert_int_eq(ms.n, 2);
    ck_assert_str_eq(ms.mode[0].name, "dutch_roll_fast");
    ck_assert_str_eq(ms.mode[1].name, "dutch_roll_slow");
    ck_assert(fabs(creal(ms.mode[0].lambda)) > fabs(creal(ms.mode[1].lambda)));
    /* s^2 + 1.2 s - 0.3: -1.41 and +0.21, the unstable one beside a stable one the
     * split mode's divergence, as the longitudinal ones (a directional divergence) */
    double b[4] = {-1, -0.5, -1, -0.2};
    memcpy(mo.a, b, sizeof b);
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert_int_eq(ms.n, 2);
    ck_assert_str_eq(ms.mode[0].name, "dutch_roll_fast");
    ck_assert_str_eq(ms.mode[1].name, "dutch_roll_divergence");
    ck_assert(creal(ms.mode[0].lambda) < 0 && creal(ms.mode[1].lambda) > 0);
    /* both unstable: fast and slow again */
    double c[4] = {1, -0.1, -1, 0.5}; /* s^2 - 1.5 s + 0.4: +1.15 and +0.35 */
    memcpy(mo.a, c, sizeof c);
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert_int_eq(ms.n, 2);
    ck_assert_str_eq(ms.mode[0].name, "dutch_roll_fast");
    ck_assert_str_eq(ms.mode[1].name, "dutch_roll_slow");
}
END_TEST

START_TEST(heading_integrator)
{
    struct model lat, mo;
    bizjet_model(&lat);
    model_init(&mo, "lat", 5, 0, HINT_LAT, "", "");
    for (int i = 0; i < 4; i++) {
        strcpy(mo.state[i], lat.state[i]);
        for (int j = 0; j < 4; j++)
            MODEL_A(&mo, i, j) = MODEL_A(&lat, i, j);
    }
    strcpy(mo.state[4], "psi");
    MODEL_A(&mo, 4, 0) = 1; /* psi' = r */
    struct modes ms;
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert_int_eq(ms.n, 4);
    ck_assert_str_eq(ms.mode[0].name, "dutch_roll");
    ck_assert_str_eq(ms.mode[1].name, "roll");
    ck_assert_str_eq(ms.mode[2].name, "spiral");
    ck_assert_str_eq(ms.mode[3].name, "heading");
    assert_near(ms.mode[3].m.wn, 0, 0);
    assert_sig(creal(ms.mode[2].lambda), 0.00883, 3);
}
END_TEST

START_TEST(coupled_roll_spiral)
{
    struct model mo;
    model_init(&mo, "rsq", 2, 0, HINT_RSQ, "", "");
    double a[4] = {-0.4, -1.0, 1, 0}; /* s^2 + 0.4 s + 1 */
    memcpy(mo.a, a, sizeof a);
    struct modes ms;
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert_int_eq(ms.n, 1);
    ck_assert_str_eq(ms.mode[0].name, "roll_spiral");
    assert_near(ms.mode[0].m.zeta, 0.2, 1e-12);
    /* a lateral model whose (p, phi) pair is oscillatory is named by participation */
    struct model lat;
    bizjet_model(&lat);
    MODEL_A(&lat, 2, 3) = -4.0; /* a roll-angle spring: p' = ... - 4 phi */
    ck_assert_int_eq(modes_identify(&lat, &ms, NULL), 0);
    ck_assert_ptr_nonnull(modes_find(&ms, "roll_spiral"));
    ck_assert_ptr_nonnull(modes_find(&ms, "dutch_roll"));
}
END_TEST

START_TEST(err_pct_convention)
{
    /* (a - f)/f: signed by the reference, so a value growing in magnitude reads > 0
     * whatever its sign (doc/theory.md §3) */
    assert_near(analysis_err_pct(1.1, 1.0), 10, 1e-12);
    assert_near(analysis_err_pct(-1.1, -1.0), 10, 1e-12);
    assert_near(analysis_err_pct(0.9, 1.0), -10, 1e-12);
    assert_near(analysis_err_pct(-0.9, -1.0), -10, 1e-12);
    /* the B747's rs roll against lat's: smaller in magnitude, -22.8 % */
    assert_near(analysis_err_pct(-0.434, -0.5625), -22.84, 0.005);
    /* Nr doubled: +100 %; a sign change beyond -100 %, either way */
    assert_near(analysis_err_pct(-0.2158, -0.1079), 100, 1e-9);
    assert_near(analysis_err_pct(-1.0, 1.0), -200, 1e-12);
    assert_near(analysis_err_pct(1.0, -1.0), -200, 1e-12);
    assert_near(analysis_err_pct(0.0, -1.0), -100, 1e-12);
    ck_assert(isnan(analysis_err_pct(1, 0)));
    ck_assert(isnan(analysis_err_pct(NAN, 1)));
}
END_TEST

START_TEST(check_values)
{
    char *err = NULL;
    ck_assert_int_eq(vehicle_check_value(P_V, -1, &err), -1);
    ck_assert(strstr(err, "positive") != NULL);
    free(err);
    ck_assert_int_eq(vehicle_check_value(P_NR, INFINITY, &err), -1);
    free(err);
    ck_assert_int_eq(vehicle_check_value(P_THETA0, 95, &err), -1);
    free(err);
    ck_assert_int_eq(vehicle_check_value(P_NR, -0.3, NULL), 0);
    ck_assert_str_eq(param_suggest("lateral", "Nbta"), "Nbeta");
    ck_assert_str_eq(param_suggest("lateral", "nr"), "Nr");
    ck_assert_ptr_null(param_suggest("lateral", "completelywrong"));
    ck_assert_ptr_eq(param_find("lateral", "Nb"), &param_table[P_NBETA]);
}
END_TEST

/* The bizjet state space from its file. */
static struct vehicle *load_ss(struct analysis *an)
{
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_load_ident(srcpath("vehicles/bizjet-ss.veh"), &v, NULL, NULL, &e) == 0,
                  "%s", e.msg);
    ck_assert_int_eq(analysis_build(v, an, NULL), 0);
    return v;
}

/* State name of model mo at sample k of r. */
static double at(const struct model *mo, const struct sim_result *r, int k, const char *st)
{
    return r->x[(size_t)k * r->n + model_state(mo, st)];
}

START_TEST(sim_bizjet_references)
{
    /* matrix-exponential references for the business jet (issue text, 1e-6) */
    static struct analysis an;
    struct vehicle *v = load_ss(&an);
    const struct model *lat = &an.model[analysis_find(&an, "lat")];
    struct sim_spec sp = {.kind = SIM_INITIAL, .nx0 = 1, .x0 = {0.1}, .tmax = 20, .dt = 0.01};
    strcpy(sp.x0_name[0], "beta");
    struct sim_result r;
    ck_assert_int_eq(sim_run(lat, &sp, &r, NULL), 0);
    ck_assert_int_eq(r.npts, 2001);
    assert_near(r.t[100], 1.0, 1e-12);
    assert_near(at(lat, &r, 100, "r"), 0.114766, 1e-6);
    assert_near(at(lat, &r, 100, "beta"), 0.0143264, 1e-6);
    assert_near(at(lat, &r, 100, "p"), -0.069822, 1e-6);
    assert_near(at(lat, &r, 100, "phi"), -0.0617301, 1e-6);
    assert_near(at(lat, &r, 1000, "r"), 0.0413166, 1e-6);
    assert_near(at(lat, &r, 1000, "beta"), 0.00676292, 1e-6);
    assert_near(at(lat, &r, 1000, "p"), -0.0364461, 1e-6);
    assert_near(at(lat, &r, 1000, "phi"), -0.0053536, 1e-6);
    sim_free(&r);
    const struct model *dr = &an.model[analysis_find(&an, "dr")];
    ck_assert_int_eq(sim_run(dr, &sp, &r, NULL), 0);
    assert_near(at(dr, &r, 200, "r"), 0.0396925, 1e-6);
    assert_near(at(dr, &r, 200, "beta"), -0.0716592, 1e-6);
    sim_free(&r);
    struct sim_spec st = {.kind = SIM_STEP, .amp = M_PI / 180, .tmax = 5, .dt = 0.01};
    strcpy(st.input, "dR");
    ck_assert_int_eq(sim_run(lat, &st, &r, NULL), 0);
    assert_near(at(lat, &r, 500, "r"), -0.013975, 1e-6);
    assert_near(at(lat, &r, 500, "beta"), 0.00467708, 1e-6);
    assert_near(at(lat, &r, 500, "p"), -0.0134986, 1e-6);
    assert_near(at(lat, &r, 500, "phi"), -0.0879206, 1e-6);
    sim_free(&r);
    vehicle_free(v);
}
END_TEST

START_TEST(sim_first_order_exact)
{
    /* x' = -a x + b u: step response b/a (1 - e^-at) at every sample, for any dt */
    struct model mo;
    model_init(&mo, "t", 1, 1, HINT_GENERIC, "", "");
    strcpy(mo.state[0], "u");
    strcpy(mo.input[0], "dE");
    mo.a[0] = -2;
    mo.b[0] = 3;
    struct sim_spec sp = {.kind = SIM_STEP, .amp = 1, .tmax = 3, .dt = 0.3};
    strcpy(sp.input, "dE");
    struct sim_result r;
    ck_assert_int_eq(sim_run(&mo, &sp, &r, NULL), 0);
    for (int k = 0; k < r.npts; k++)
        assert_near(r.x[k], 1.5 * (1 - exp(-2 * r.t[k])), 1e-14);
    sim_free(&r);
    /* impulse of area 2: x(t) = 2 b e^-at */
    sp.kind = SIM_IMPULSE;
    sp.amp = 2;
    ck_assert_int_eq(sim_run(&mo, &sp, &r, NULL), 0);
    for (int k = 0; k < r.npts; k++)
        assert_near(r.x[k], 6 * exp(-2 * r.t[k]), 1e-13);
    sim_free(&r);
    /* doublet 1 for 0.9 s each way: after 1.8 s, x decays from its value then */
    sp.kind = SIM_DOUBLET;
    sp.amp = 1;
    sp.width = 0.9;
    ck_assert_int_eq(sim_run(&mo, &sp, &r, NULL), 0);
    double x1 = 1.5 * (1 - exp(-1.8));                          /* at 0.9 s */
    double x2 = x1 * exp(-1.8) - 1.5 * (1 - exp(-1.8));         /* at 1.8 s */
    assert_near(r.x[3], x1, 1e-13);
    assert_near(r.x[6], x2, 1e-13);
    assert_near(r.x[9], x2 * exp(-1.8), 1e-13);
    sim_free(&r);
    char *err = NULL;
    sp.dt = 0;
    ck_assert_int_eq(sim_run(&mo, &sp, &r, &err), -1);
    free(err);
    strcpy(sp.input, "dX");
    sp.dt = 0.1;
    ck_assert_int_eq(sim_run(&mo, &sp, &r, &err), -1);
    ck_assert(strstr(err, "no input 'dX'") != NULL);
    free(err);
}
END_TEST

START_TEST(sim_default_grid)
{
    static struct analysis an;
    struct vehicle *v = load_ss(&an);
    double tmax, dt;
    sim_defaults(&an.modes[analysis_find(&an, "lat")], &tmax, &dt);
    /* slowest stable mode: Dutch roll, 4/0.116 = 34.5 s; fastest: DR period 4.52 s / 20 */
    assert_near(tmax, 35, 0);
    assert_near(dt, 0.05, 1e-15);
    /* a divergence caps it at 5 times its time to double: a root at +0.1 /s, 5 ln 2 / 0.1 =
     * 34.7 s, against a stable pair that alone would take 4/0.01 = 400 s (120 s at most) */
    struct modes ms = {0};
    ms.n = 2;
    mode_metrics(CMPLX(-0.01, 0.05), 1e-12, &ms.mode[0].m);
    mode_metrics(0.1, 1e-12, &ms.mode[1].m);
    sim_defaults(&ms, &tmax, &dt);
    assert_near(tmax, 35, 0);
    ms.n = 1; /* the stable pair alone */
    sim_defaults(&ms, &tmax, &dt);
    assert_near(tmax, 120, 0);
    vehicle_free(v);
}
END_TEST

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The real poles (as positive numbers a of (s+a)) and the complex pair of a model, sorted. */
static void poles_of(const struct analysis *an, const char *model, double *reals, int *nr,
                     double complex *pair)
{
    const struct modes *ms = &an->modes[analysis_find(an, model)];
    *nr = 0;
    for (int i = 0; i < ms->n; i++) {
        if (ms->mode[i].oscillatory)
            *pair = ms->mode[i].lambda;
        else
            reals[(*nr)++] = -creal(ms->mode[i].lambda);
    }
    qsort(reals, (size_t)*nr, sizeof *reals, cmp_double);
}

START_TEST(ncsl_table8_poles)
{
    /* NCSL 287-76 Table 8 (dimensional): Delta_long ~ [(s+0.0592)^2+0.0219^2](s+0.0811)
     * (s+0.7018); Delta_lat ~ s[(s+0.0543)^2+0.6768^2](s+0.1826)(s+0.8949); within 0.2% */
    static struct analysis an;
    struct vehicle *v = load_veh("vehicles/ncsl-287-76.veh", &an);
    double re[5];
    int nr;
    double complex pr;
    poles_of(&an, "lon", re, &nr, &pr);
    ck_assert_int_eq(nr, 2);
    assert_pct(-creal(pr), 0.0592, 0.2);
    assert_pct(cimag(pr), 0.0219, 0.2);
    assert_pct(re[0], 0.0811, 0.2);
    assert_pct(re[1], 0.7018, 0.2);
    poles_of(&an, "lat", re, &nr, &pr);
    ck_assert_int_eq(nr, 3);
    assert_near(re[0], 0, 1e-12);
    assert_pct(re[1], 0.1826, 0.2);
    assert_pct(re[2], 0.8949, 0.2);
    assert_pct(-creal(pr), 0.0543, 0.2);
    assert_pct(cimag(pr), 0.6768, 0.2);
    /* the report's text: longitudinal wn ~ 0.063 rad/s, zeta ~ 0.94; lateral wn ~ 0.68 rad/s,
     * zeta ~ 0.08, period 2 pi/wd ~ 9.29 s */
    const struct mode *po = modes_find(&an.modes[analysis_find(&an, "lon")], "pitch_oscillation");
    ck_assert_ptr_nonnull(po);
    assert_sig(po->m.wn, 0.063, 2);
    assert_sig(po->m.zeta, 0.94, 2);
    const struct mode *ro = modes_find(&an.modes[analysis_find(&an, "lat")], "roll_oscillation");
    ck_assert_ptr_nonnull(ro);
    assert_sig(ro->m.wn, 0.68, 2);
    assert_sig(ro->m.zeta, 0.08, 1);
    assert_sig(ro->m.period, 9.29, 3);
    ck_assert_ptr_nonnull(modes_find(&an.modes[analysis_find(&an, "lat")], "heading"));
    vehicle_free(v);
}
END_TEST

/* Zeros of tf as positive numbers a of (s+a) (real ones), sorted, and a complex pair. */
static void zeros_of(const struct tf *t, double *re, int *nr, double complex *pair)
{
    *nr = 0;
    for (int i = 0; i < t->nz; i++) {
        if (cimag(t->zeros[i]) > 0)
            *pair = t->zeros[i];
        else if (cimag(t->zeros[i]) == 0)
            re[(*nr)++] = -creal(t->zeros[i]);
    }
    qsort(re, (size_t)*nr, sizeof *re, cmp_double);
}

START_TEST(ncsl_table8_transfer_functions)
{
    static struct analysis an;
    struct vehicle *v = load_veh("vehicles/ncsl-287-76.veh", &an);
    const struct model *lon = &an.model[analysis_find(&an, "lon")];
    const struct model *lat = &an.model[analysis_find(&an, "lat")];
    struct tf t;
    double z[6];
    int nz;
    double complex zp = 0;
    /* theta/dS = -0.1538 (s+0.0811)(s+0.2150)/Delta_long */
    ck_assert_int_eq(tf_siso(lon, model_state(lon, "theta"), 0, &t, NULL), 0);
    zeros_of(&t, z, &nz, &zp);
    ck_assert_int_eq(nz, 2);
    assert_pct(t.gain, -0.1538, 0.2);
    assert_pct(z[0], 0.0811, 0.2);
    assert_pct(z[1], 0.2150, 0.2);
    /* u/dS = -0.1514 (s+0.0302)(s+0.0826)(s+0.7074)/Delta_long (0.0302: 0.64%, doc/theory.md) */
    ck_assert_int_eq(tf_siso(lon, model_state(lon, "u"), 0, &t, NULL), 0);
    zeros_of(&t, z, &nz, &zp);
    ck_assert_int_eq(nz, 3);
    assert_pct(t.gain, -0.1514, 0.2);
    assert_pct(z[0], 0.0302, 0.7);
    assert_pct(z[1], 0.0826, 0.2);
    assert_pct(z[2], 0.7074, 0.2);
    /* w/dS zeros 1.1849 (and about 0.0811, 0.0159) */
    ck_assert_int_eq(tf_siso(lon, model_state(lon, "w"), 0, &t, NULL), 0);
    zeros_of(&t, z, &nz, &zp);
    ck_assert_int_eq(nz, 3);
    assert_pct(z[2], 1.1849, 0.2);
    assert_pct(z[1], 0.0811, 1);
    assert_pct(z[0], 0.0159, 1);
    /* psi/dR = -0.1725 [(s+0.0522)^2+0.6767^2](s+0.3462)/Delta_lat */
    ck_assert_int_eq(tf_siso(lat, model_state(lat, "psi"), 0, &t, NULL), 0);
    zeros_of(&t, z, &nz, &zp);
    ck_assert_int_eq(t.nz, 3);
    assert_pct(t.gain, -0.1725, 0.2);
    assert_pct(z[0], 0.3462, 0.2);
    assert_pct(-creal(zp), 0.0522, 0.3);
    assert_pct(cimag(zp), 0.6767, 0.2);
    /* phi/dR = 0.1727 s(s+0.9378)(s+0.6638)/Delta_lat (0.3%) */
    ck_assert_int_eq(tf_siso(lat, model_state(lat, "phi"), 0, &t, NULL), 0);
    zeros_of(&t, z, &nz, &zp);
    ck_assert_int_eq(nz, 3);
    assert_pct(t.gain, 0.1727, 0.3);
    assert_near(z[0], 0, 1e-9);
    assert_pct(z[1], 0.6638, 0.3);
    assert_pct(z[2], 0.9378, 0.3);
    /* v/dR = 0.6890 s[(s+0.0516)^2+0.6885^2](s+1.2176)/Delta_lat */
    ck_assert_int_eq(tf_siso(lat, model_state(lat, "v"), 0, &t, NULL), 0);
    zeros_of(&t, z, &nz, &zp);
    assert_pct(t.gain, 0.6890, 0.2);
    assert_pct(z[1], 1.2176, 0.2);
    assert_pct(cimag(zp), 0.6885, 0.2);
    ck_assert(isnan(t.dc_gain)); /* heading integrator */
    vehicle_free(v);
}
END_TEST

START_TEST(tf_two_by_two_analytic)
{
    /* A = [-1 2; 0 -3], b = [1; 1]: x1/u = (s+5)/((s+1)(s+3)), x2/u = 1/(s+3) */
    struct model mo;
    model_init(&mo, "t", 2, 1, HINT_GENERIC, "", "");
    strcpy(mo.state[0], "u");
    strcpy(mo.state[1], "w");
    strcpy(mo.input[0], "dE");
    double a[4] = {-1, 2, 0, -3}, b[2] = {1, 1};
    memcpy(mo.a, a, sizeof a);
    memcpy(mo.b, b, sizeof b);
    struct tf t;
    ck_assert_int_eq(tf_siso(&mo, 0, 0, &t, NULL), 0);
    ck_assert_int_eq(t.nz, 1);
    assert_near(creal(t.zeros[0]), -5, 1e-12);
    assert_near(t.gain, 1, 1e-15);
    assert_near(t.num[1], 5, 1e-12);
    assert_near(t.den[1], 4, 1e-12);
    assert_near(t.den[2], 3, 1e-12);
    assert_near(t.dc_gain, 5.0 / 3.0, 1e-12);
    ck_assert_int_eq(tf_siso(&mo, 1, 0, &t, NULL), 0);
    /* pole-zero cancellation of (s+1): the pencil finds the zero at -1 */
    ck_assert_int_eq(t.nz, 1);
    assert_near(creal(t.zeros[0]), -1, 1e-9);
    assert_near(t.dc_gain, 1.0 / 3.0, 1e-12);
    /* a double integrator's rate-to-position: no zeros, relative degree 2 */
    double a2[4] = {0, 1, 0, 0}, b2[2] = {0, 2};
    memcpy(mo.a, a2, sizeof a2);
    memcpy(mo.b, b2, sizeof b2);
    ck_assert_int_eq(tf_siso(&mo, 0, 0, &t, NULL), 0);
    ck_assert_int_eq(t.nz, 0);
    assert_near(t.gain, 2, 1e-15);
    ck_assert(isnan(t.dc_gain));
}
END_TEST

START_TEST(lon_coefficients_and_approximations)
{
    static struct analysis an;
    struct vehicle *v = load_veh("tests/data/loncoef.veh", &an);
    struct lon_derivs d;
    ck_assert_int_eq(vehicle_lon_raw(v, &d, NULL), 0);
    /* by hand: qbar S = 122500, qbar S cbar = 245000, cbar/2u0 = 0.01 */
    assert_near(d.Xu, -0.0245, 1e-12);
    assert_near(d.Xw, 0.0245, 1e-12);
    assert_near(d.Zu, -0.196, 1e-12);
    assert_near(d.Zw, -1.23725, 1e-12);
    assert_near(d.Zwd, -0.0049, 1e-12);
    assert_near(d.Zq, -1.47, 1e-12);
    assert_near(d.Mw, -0.196 / 3, 1e-12);
    assert_near(d.Mwd, -0.0049, 1e-12);
    assert_near(d.Mq, -49.0 / 30, 1e-12);
    assert_near(d.ZdE, -9.8, 1e-12);
    assert_near(d.MdE, -9.8, 1e-12);
    /* sp is the (w, q) block: its characteristic polynomial is the block's */
    const struct model *lon = &an.model[analysis_find(&an, "lon")];
    const struct mode *sp = modes_find(&an.modes[analysis_find(&an, "sp")], "short_period");
    double aww = MODEL_A(lon, 1, 1), awq = MODEL_A(lon, 1, 2), aqw = MODEL_A(lon, 2, 1),
           aqq = MODEL_A(lon, 2, 2);
    assert_near(sp->m.wn * sp->m.wn, aww * aqq - awq * aqw, 1e-12);
    assert_near(2 * sp->m.zeta * sp->m.wn, -(aww + aqq), 1e-12);
    /* with Zwdot = Zq = 0 it reduces to Nelson's wsp^2 = Za Mq/u0 - Ma,
     * 2 zeta wsp = -(Mq + Mad + Za/u0), Za = u0 Zw, Ma = u0 Mw, Mad = u0 Mwd */
    double u0 = 100, Za = u0 * d.Zw, Ma = u0 * d.Mw, Mad = u0 * d.Mwd;
    double wsp2 = Za * d.Mq / u0 - Ma;
    ck_assert(fabs(sp->m.wn * sp->m.wn - wsp2) / wsp2 < 0.03); /* Zwdot, Zq are small here */
    ck_assert(fabs(2 * sp->m.zeta * sp->m.wn + (d.Mq + Mad + Za / u0)) < 0.05);
    /* ph: wp^2 = -Zu g/(Zq + u0), 2 zeta wp = -Xu (theta0 = 0; Nelson: -Zu g/u0) */
    const struct mode *ph = modes_find(&an.modes[analysis_find(&an, "ph")], "phugoid");
    double g = 9.80665;
    assert_near(ph->m.wn * ph->m.wn, -d.Zu * g / (d.Zq + u0), 1e-12);
    assert_near(2 * ph->m.zeta * ph->m.wn, -d.Xu, 1e-12);
    /* Lanchester: wp = sqrt(2) g/u0, zeta = CD/(sqrt(2) CL) */
    const struct mode *la = modes_find(&an.modes[analysis_find(&an, "lanchester")], "phugoid");
    assert_near(la->m.wn, sqrt(2) * g / u0, 1e-12);
    assert_near(la->m.zeta, 0.05 / (sqrt(2) * 0.4), 1e-12);
    ck_assert_ptr_nonnull(modes_find(&an.modes[analysis_find(&an, "lon")], "short_period"));
    ck_assert_ptr_nonnull(modes_find(&an.modes[analysis_find(&an, "lon")], "phugoid"));
    vehicle_free(v);
}
END_TEST

START_TEST(lon_split_short_period)
{
    /* a statically unstable airplane: Mw > 0 splits the short period into two real roots,
     * one unstable, reported honestly */
    struct lon_derivs d = {.V = 50, .g = 9.81, .Xu = -0.05, .Zu = -0.4, .Zw = -2,
                           .Mw = 0.3, .Mq = -1.5};
    struct model mo;
    analysis_lon_model(&d, &mo);
    struct modes ms;
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    /* named as one split mode: the stable half by its speed, the unstable one as the
     * divergence it is */
    const struct mode *f = modes_find(&ms, "short_period_fast"),
                      *s = modes_find(&ms, "short_period_divergence");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(s);
    ck_assert(creal(f->lambda) < 0 && creal(s->lambda) > 0);
    ck_assert_ptr_null(modes_find(&ms, "short_period_slow"));
    ck_assert_ptr_nonnull(modes_find(&ms, "phugoid"));
    /* Mw just below neutral, -0.001: the short period is split but both roots are stable,
     * -1.86 and -1.64 in the (w, q) block alone */
    d.Mw = -0.001;
    analysis_lon_model(&d, &mo);
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    f = modes_find(&ms, "short_period_fast");
    s = modes_find(&ms, "short_period_slow");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(s);
    ck_assert(creal(f->lambda) < creal(s->lambda) && creal(s->lambda) < 0);
    ck_assert_ptr_null(modes_find(&ms, "short_period_divergence"));
    for (int i = 0; i < ms.n; i++)
        ck_assert_str_ne(ms.mode[i].name, "real");
}
END_TEST

/* The verdict on a longitudinal pair alone, at its two boundaries: two thirds of its
 * participation in the short-period states (sp = 2 ph) or in the phugoid's (ph = 2 sp). */
START_TEST(lon_pair_name_boundaries)
{
    ck_assert_str_eq(modes_lon_pair_name(2, 1), "short_period");
    ck_assert_str_eq(modes_lon_pair_name(nextafter(2, 0), 1), "third_oscillatory");
    ck_assert_str_eq(modes_lon_pair_name(1, 2), "phugoid");
    ck_assert_str_eq(modes_lon_pair_name(1, nextafter(2, 0)), "third_oscillatory");
    ck_assert_str_eq(modes_lon_pair_name(0.441, 0.559), "third_oscillatory"); /* F-16 */
    ck_assert_str_eq(modes_lon_pair_name(0.999, 0.001), "short_period");
    ck_assert_str_eq(modes_lon_pair_name(0.06, 0.94), "phugoid");
    ck_assert_str_eq(modes_lon_pair_name(0, 0), "oscillatory"); /* in neither */
    ck_assert_str_eq(modes_lon_pair_name(1e-300, 0), "short_period");
    ck_assert(modes_known_name("third_oscillatory"));
    ck_assert(modes_known_name("short_period_divergence"));
    ck_assert(modes_known_name("phugoid_divergence"));
}
END_TEST

/* The names of a split mode's real roots at their boundaries: a root at 0 is not a
 * divergence, the least positive one is; on a tie of |re| the first is the fast one; one
 * root alone is fast unless slower than the third oscillatory pair. */
START_TEST(split_names_boundaries)
{
    char nm[2][MODE_NAME_MAX];
    double re[2] = {-2, -1};
    modes_split_names("short_period", 2, re, NAN, nm);
    ck_assert_str_eq(nm[0], "short_period_fast");
    ck_assert_str_eq(nm[1], "short_period_slow");
    re[0] = -1;
    modes_split_names("short_period", 2, re, NAN, nm);
    ck_assert_str_eq(nm[0], "short_period_fast");
    ck_assert_str_eq(nm[1], "short_period_slow");
    re[0] = -2, re[1] = 0.0;
    modes_split_names("short_period", 2, re, NAN, nm);
    ck_assert_str_eq(nm[0], "short_period_fast");
    ck_assert_str_eq(nm[1], "short_period_slow");
    re[1] = nextafter(0, 1);
    modes_split_names("short_period", 2, re, NAN, nm);
    ck_assert_str_eq(nm[0], "short_period_fast");
    ck_assert_str_eq(nm[1], "short_period_divergence");
    re[0] = 3, re[1] = -1; /* the divergence is the faster: the stable root is the slow */
    modes_split_names("short_period", 2, re, NAN, nm);
    ck_assert_str_eq(nm[0], "short_period_divergence");
    ck_assert_str_eq(nm[1], "short_period_slow");
    re[0] = 0.5, re[1] = 3; /* both unstable: by speed */
    modes_split_names("phugoid", 2, re, NAN, nm);
    ck_assert_str_eq(nm[0], "phugoid_slow");
    ck_assert_str_eq(nm[1], "phugoid_fast");
    re[0] = nextafter(0, 1);
    modes_split_names("phugoid", 1, re, 0.19, nm);
    ck_assert_str_eq(nm[0], "phugoid_divergence");
    re[0] = 0.0;
    modes_split_names("phugoid", 1, re, 0.19, nm);
    ck_assert_str_eq(nm[0], "phugoid_slow");
    re[0] = -0.19;
    modes_split_names("short_period", 1, re, 0.19, nm);
    ck_assert_str_eq(nm[0], "short_period_fast");
    re[0] = nextafter(-0.19, 0);
    modes_split_names("short_period", 1, re, 0.19, nm);
    ck_assert_str_eq(nm[0], "short_period_slow");
    modes_split_names("short_period", 1, re, NAN, nm);
    ck_assert_str_eq(nm[0], "short_period_fast");
}
END_TEST

START_TEST(b747_published_modes)
{
    /* Boeing 747 at 40,000 ft, M 0.8: Etkin & Reid, Dynamics of Flight, 3rd ed. (1996),
     * ch. 6, also J. How, MIT 16.333 notes: short period -0.3719 +- 0.8875j, phugoid
     * -0.003289 +- 0.06723j; spiral -0.0073, roll -0.5625, Dutch roll -0.0330 +- 0.9465j,
     * each to its printed figures. */
    static struct analysis an;
    struct vehicle *v = load_veh("vehicles/b747.veh", &an);
    const struct modes *lon = &an.modes[analysis_find(&an, "lon")];
    const struct mode *sp = modes_find(lon, "short_period"), *ph = modes_find(lon, "phugoid");
    ck_assert(sp && ph);
    assert_sig(creal(sp->lambda), -0.3719, 4);
    assert_sig(cimag(sp->lambda), 0.8875, 4);
    assert_sig(creal(ph->lambda), -0.003289, 4);
    assert_sig(cimag(ph->lambda), 0.06723, 4);
    const struct modes *lat = &an.modes[analysis_find(&an, "lat")];
    const struct mode *s = modes_find(lat, "spiral"), *r = modes_find(lat, "roll"),
                      *dr = modes_find(lat, "dutch_roll");
    ck_assert(s && r && dr);
    assert_sig(creal(s->lambda), -0.0073, 2);
    assert_sig(creal(r->lambda), -0.5625, 4);
    assert_sig(creal(dr->lambda), -0.0330, 3);
    assert_sig(cimag(dr->lambda), 0.9465, 4);
    /* with [flight] V the literal formulas that need g/V apply to the v form too */
    ck_assert_int_ge(analysis_find(&an, "spiral_cl"), 0);
    ck_assert_int_ge(analysis_find(&an, "rsq"), 0);
    vehicle_free(v);
}
END_TEST

/* One root of model `name` of an analysis whose mode is `mode`. */
static double complex root_of(const struct analysis *an, const char *name, const char *mode)
{
    int i = analysis_find(an, name);
    ck_assert_msg(i >= 0, "no model %s", name);
    const struct mode *m = modes_find(&an->modes[i], mode);
    ck_assert_msg(m != NULL, "no mode %s in %s", mode, name);
    return m->lambda;
}

START_TEST(vform_equals_beta_form)
{
    /* The same airplane with v = V beta (V = 100) and with beta: the approximations that
     * need g/V (spiral_cl, rsq) and the block ones agree to rounding. */
    const char *vtext = "[flight]\nV = 100\n[statespace.lat]\nstates = v r p phi\n"
                        "A = -0.15 -100 0 9.8\n 0.02 -0.1 0.05 0\n -0.03 0.25 -1.1 0\n"
                        " 0 0 1 0\n";
    const char *btext = "[statespace.lat]\nstates = beta r p phi\n"
                        "A = -0.15 -1 0 0.098\n 2 -0.1 0.05 0\n -3 0.25 -1.1 0\n"
                        " 0 0 1 0\n";
    struct vehicle *vv = NULL, *vb = NULL;
    struct vehfile_error e = {0};
    ck_assert_msg(vehfile_parse(vtext, "v.veh", &vv, &e) == 0, "%s", e.msg);
    ck_assert_msg(vehfile_parse(btext, "b.veh", &vb, &e) == 0, "%s", e.msg);
    static struct analysis av, ab;
    ck_assert_int_eq(analysis_build(vv, &av, NULL), 0);
    ck_assert_int_eq(analysis_build(vb, &ab, NULL), 0);
    static const char *const cases[][2] = {{"spiral_cl", "spiral"}, {"rsq", "spiral"},
                                           {"rsq", "roll"},         {"dr", "dutch_roll"},
                                           {"lat", "spiral"},       {"lat", "roll"}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double complex a = root_of(&av, cases[k][0], cases[k][1]),
                       b = root_of(&ab, cases[k][0], cases[k][1]);
        assert_near(creal(a), creal(b), 1e-12);
        assert_near(fabs(cimag(a)), fabs(cimag(b)), 1e-12);
    }
    vehicle_free(vv);
    vehicle_free(vb);
}
END_TEST

START_TEST(mode_quantities_and_names)
{
    struct mode md = {0};
    md.lambda = -0.5 + 2.0 * I;
    md.oscillatory = 1;
    mode_metrics(md.lambda, 1e-9, &md.m);
    double x;
    /* every quantity is the metric of the same name */
    const double want[] = {md.m.re,  md.m.im,     md.m.im,       md.m.wn,       md.m.zeta,
                           md.m.period, md.m.tau, md.m.t_half, md.m.t_double, md.m.n_half,
                           md.m.t_settle};
    int n = 0;
    for (int i = 0; mode_quantity_names[i]; i++, n++) {
        ck_assert_int_eq(mode_quantity(&md, mode_quantity_names[i], &x), 0);
        if (isnan(want[i]))
            ck_assert(isnan(x));
        else
            assert_near(x, want[i], 0);
    }
    ck_assert_int_eq(n, 11);
    /* the 95 % settling time: three time constants, e^(sigma t) = e^-3 (NCSL 287-76) */
    ck_assert_int_eq(mode_quantity(&md, "t_settle", &x), 0);
    assert_near(x, 6.0, 1e-15);
    ck_assert_int_eq(mode_quantity(&md, "zeta", &x), 0);
    assert_near(x, 0.5 / sqrt(4.25), 1e-15);
    ck_assert_int_eq(mode_quantity(&md, "t_double", &x), 0);
    ck_assert(isnan(x)); /* a stable root does not double */
    ck_assert_int_eq(mode_quantity(&md, "damping", &x), -1);
    ck_assert(modes_known_name("dutch_roll"));
    ck_assert(modes_known_name("heave_pitch_slow"));
    ck_assert(modes_known_name("sway_yaw_oscillation"));
    ck_assert(modes_known_name("real"));
    ck_assert(!modes_known_name("dutch"));
    ck_assert(!modes_known_name("roll_"));
    ck_assert_str_eq(modes_suggest("dutchroll"), "dutch_roll");
    ck_assert_str_eq(modes_suggest("phugiod"), "phugoid");
    ck_assert_ptr_null(modes_suggest("wobble"));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("core");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, metrics_stable_real);
    tcase_add_test(tc, metrics_unstable_real);
    tcase_add_test(tc, metrics_zero_root);
    tcase_add_test(tc, metrics_pure_imaginary);
    tcase_add_test(tc, metrics_damped_pair);
    tcase_add_test(tc, repeated_roots_identified);
    tcase_add_test(tc, coefficients_to_dimensional);
    tcase_add_test(tc, coefficients_weight_us_units);
    tcase_add_test(tc, primed_derivatives);
    tcase_add_test(tc, inertia_body_to_stability);
    tcase_add_test(tc, lat_model_layout);
    tcase_add_test(tc, bizjet_derivatives_published);
    tcase_add_test(tc, bizjet_statespace_published);
    tcase_add_test(tc, approximations_closed_forms);
    tcase_add_test(tc, split_dutch_roll);
    tcase_add_test(tc, heading_integrator);
    tcase_add_test(tc, coupled_roll_spiral);
    tcase_add_test(tc, err_pct_convention);
    tcase_add_test(tc, check_values);
    tcase_add_test(tc, sim_bizjet_references);
    tcase_add_test(tc, sim_first_order_exact);
    tcase_add_test(tc, sim_default_grid);
    tcase_add_test(tc, ncsl_table8_poles);
    tcase_add_test(tc, ncsl_table8_transfer_functions);
    tcase_add_test(tc, tf_two_by_two_analytic);
    tcase_add_test(tc, lon_coefficients_and_approximations);
    tcase_add_test(tc, lon_split_short_period);
    tcase_add_test(tc, lon_pair_name_boundaries);
    tcase_add_test(tc, split_names_boundaries);
    tcase_add_test(tc, b747_published_modes);
    tcase_add_test(tc, vform_equals_beta_form);
    tcase_add_test(tc, mode_quantities_and_names);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
