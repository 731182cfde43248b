/* test_track.c - primed derivatives from body-axis inertias against a
 * lateral model built by hand from the textbook formulas; lateral mode naming over ranges
 * of edits; root tracking (core/track.c) against known continuations. */
#include "core/analysis.h"
#include "core/track.h"
#include "io/vehfile.h"
#include "num/linalg.h"
#include "num/poly.h"
#include "testutil.h"

#include <string.h>

static void setv(struct vehicle *v, enum param_id id, double x)
{
    v->val[id] = x;
    v->isset[id] = 1;
}

/* ---- 1. primed derivatives decided on the stability-axis Ixz ----------------------- */

/* The coefficient-form vehicle of tests/data/coef.veh with the condition: V 100,
 * rho 0.9, alpha0 8 deg, body-axis Ixx 20000, Izz 45000, Ixz ixz_body. */
static struct vehicle *body_axes_vehicle(double ixz_body)
{
    struct vehicle *v = vehicle_new("body");
    setv(v, P_V, 100);
    setv(v, P_RHO, 0.9);
    setv(v, P_ALPHA0, 8);
    setv(v, P_S, 20);
    setv(v, P_B, 10);
    setv(v, P_MASS, 5000);
    setv(v, P_IXX, 20000);
    setv(v, P_IZZ, 45000);
    setv(v, P_IXZ, ixz_body);
    setv(v, P_AXES, VA_BODY);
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

/* The quartic s^4 + B s^3 + C s^2 + D s + E of that vehicle, computed here from the
 * textbook formulas alone (not through vehicle.c): inertias rotated to stability axes
 * (Etkin & Reid §4.7), dimensional derivatives (Etkin & Reid Table 4.5), primed L and N
 * (Etkin & Reid eq. 4.9,24), coefficients of doc/theory.md §1 (theta0 = 0). */
static void hand_quartic(double ixz_body, double c[5])
{
    double a = 8 * M_PI / 180, ix = 20000, iz = 45000, ixzb = ixz_body;
    double Ix = ix * cos(a) * cos(a) + iz * sin(a) * sin(a) - ixzb * sin(2 * a);
    double Iz = ix * sin(a) * sin(a) + iz * cos(a) * cos(a) + ixzb * sin(2 * a);
    double Ixz = 0.5 * (ix - iz) * sin(2 * a) + ixzb * cos(2 * a);
    double V = 100, m = 5000, S = 20, b = 10, qS = 0.5 * 0.9 * V * V * S, g = 9.80665;
    double Yb = qS * -0.6 / m / V, Yp = 0, Yr = qS * b * 0.4 / (2 * m * V) / V;
    double Lb = qS * b * -0.1 / Ix, Lp = qS * b * b * -0.5 / (2 * Ix * V);
    double Lr = qS * b * b * 0.1 / (2 * Ix * V);
    double Nb = qS * b * 0.12 / Iz, Np = qS * b * b * -0.03 / (2 * Iz * V);
    double Nr = qS * b * b * -0.2 / (2 * Iz * V);
    double G = 1 / (1 - Ixz * Ixz / (Ix * Iz));
    double L[3] = {Lb, Lp, Lr}, N[3] = {Nb, Np, Nr};
    for (int i = 0; i < 3; i++) {
        double l = L[i], n = N[i];
        L[i] = G * (l + Ixz / Ix * n);
        N[i] = G * (n + Ixz / Iz * l);
    }
    Lb = L[0], Lp = L[1], Lr = L[2], Nb = N[0], Np = N[1], Nr = N[2];
    c[0] = 1;
    c[1] = -(Yb + Lp + Nr);
    c[2] = Lp * Nr - Lr * Np + Nb + Yb * (Lp + Nr) - Lb * Yp - Nb * Yr;
    c[3] = Lb * Np - Lp * Nb - (g / V) * Lb - Yb * (Lp * Nr - Lr * Np) + Yp * (Lb * Nr - Lr * Nb) +
           Yr * (Lp * Nb - Lb * Np);
    c[4] = (g / V) * (Lb * Nr - Lr * Nb);
}

/* The characteristic polynomial of splane's lateral model of the vehicle. */
static void splane_quartic(const struct vehicle *v, double c[5], struct modes *ms)
{
    static struct analysis an;
    char *err = NULL;
    ck_assert_int_eq(analysis_build(v, &an, &err), 0);
    int k = analysis_find(&an, "lat");
    ck_assert_int_ge(k, 0);
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(an.model[k].a, an.model[k].n, 0, &e, NULL), 0);
    ck_assert_int_eq(e.n, 4);
    poly_from_roots(e.lambda, 4, c);
    num_eig_free(&e);
    *ms = an.modes[k];
}

START_TEST(body_axes_primed_against_hand_model)
{
    /* body-axis Ixz = 0 but alpha0 = 8 deg: the stability-axis Ixz is
     * (20000 - 45000)/2 sin 16 deg = -3445.7, and the derivatives must be primed */
    struct vehicle *v = body_axes_vehicle(0);
    double ix, iz, ixz;
    ck_assert_int_eq(vehicle_inertia_stab(v, &ix, &iz, &ixz), 0);
    assert_near(ixz, -12500 * sin(16 * M_PI / 180), 1e-9);
    double want[5], got[5];
    hand_quartic(0, want);
    struct modes ms;
    splane_quartic(v, got, &ms);
    for (int i = 1; i < 5; i++)
        assert_near(got[i], want[i], 1e-9 * fmax(1, fabs(want[i])));
    /* continuity in the file's Ixz: 0 and 1e-9 give the same model */
    double near0[5];
    vehicle_free(v);
    v = body_axes_vehicle(1e-9);
    struct modes ms1;
    splane_quartic(v, near0, &ms1);
    for (int i = 1; i < 5; i++)
        assert_near(got[i], near0[i], 1e-9 * fmax(1, fabs(got[i])));
    const struct mode *dr = modes_find(&ms, "dutch_roll"), *dr1 = modes_find(&ms1, "dutch_roll");
    ck_assert_ptr_nonnull(dr);
    ck_assert_ptr_nonnull(dr1);
    assert_near(creal(dr->lambda), creal(dr1->lambda), 1e-9);
    assert_near(cimag(dr->lambda), cimag(dr1->lambda), 1e-9);
    vehicle_free(v);
    /* a nonzero body-axis Ixz too */
    v = body_axes_vehicle(1500);
    hand_quartic(1500, want);
    splane_quartic(v, got, &ms);
    for (int i = 1; i < 5; i++)
        assert_near(got[i], want[i], 1e-9 * fmax(1, fabs(want[i])));
    vehicle_free(v);
}
END_TEST

START_TEST(body_axes_without_inertias_is_an_error)
{
    /* derivative form, body axes at alpha0 = 8 deg, no Ixx/Izz: the stability-axis Ixz is
     * unknown, so the derivatives cannot be primed */
    struct vehicle *v = vehicle_new("d");
    setv(v, P_V, 100);
    setv(v, P_ALPHA0, 8);
    setv(v, P_AXES, VA_BODY);
    setv(v, P_NBETA, 2);
    setv(v, P_LP, -1);
    struct lat_derivs d;
    char *err = NULL;
    ck_assert_int_eq(vehicle_lat_raw(v, &d, NULL), 0);
    ck_assert_int_eq(vehicle_lat_prime(v, &d, &err), -1);
    ck_assert(strstr(err, "stability-axis Ixz") != NULL);
    free(err);
    /* primed = yes, or alpha0 = 0, need nothing */
    setv(v, P_ALPHA0, 0);
    ck_assert_int_eq(vehicle_lat_prime(v, &d, NULL), 0);
    setv(v, P_ALPHA0, 8);
    setv(v, P_PRIMED, 1);
    ck_assert_int_eq(vehicle_lat_prime(v, &d, NULL), 0);
    vehicle_free(v);
}
END_TEST

/* ---- 2. lateral mode names, by participation and by continuity ---------------------- */

/* Stengel's business jet (doc/theory.md §6), x = [r, beta, p, phi], with A(i, j) = x. */
static void bizjet(struct model *mo, int i, int j, double x)
{
    static const double F[16] = {-0.1079, 1.9011, 0.0566, 0, -1, -0.1567, 0, 0.0958,
                                 0.2501,  -2.408, -1.1616, 0, 0, 0,       1, 0};
    static const char *const st[] = {"r", "beta", "p", "phi"};
    model_init(mo, "lat", 4, 0, HINT_LAT, "", "");
    model_set_names(mo, st, NULL);
    memcpy(mo->a, F, sizeof F);
    if (i >= 0)
        MODEL_A(mo, i, j) = x;
}

static int has(const struct modes *ms, const char *name)
{
    return modes_find(ms, name) != NULL;
}

START_TEST(weak_weathercock_keeps_names)
{
    /* the case: Nbeta 0.02 (A(r, beta)); the pair is 0.0069 +- 0.31j with a
     * 0.46/0.54 (r, beta)/(p, phi) participation, -1.234 is plainly the roll */
    struct model mo;
    struct modes ms;
    bizjet(&mo, 0, 1, 0.02);
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    const struct mode *dr = modes_find(&ms, "dutch_roll"), *roll = modes_find(&ms, "roll");
    ck_assert_ptr_nonnull(dr);
    ck_assert_ptr_nonnull(roll);
    ck_assert_ptr_nonnull(modes_find(&ms, "spiral"));
    assert_near(creal(dr->lambda), 0.0069, 5e-5);
    assert_near(cimag(dr->lambda), 0.3101, 5e-5);
    assert_near(creal(roll->lambda), -1.2344, 5e-5);
    ck_assert(!has(&ms, "roll_spiral") && !has(&ms, "real"));
}
END_TEST

/* Follows the bizjet's modes while A(i, j) goes from its value to x1 in nstep steps, and
 * checks at every step that the names modes_identify gives agree with continuity: a mode
 * that stays of its kind keeps its name, a Dutch roll that splits becomes dutch_roll_fast
 * and _slow, a roll and spiral that couple become roll_spiral (and the reverses). Returns
 * how many character changes it saw. */
static int sweep(int i, int j, double x1, int nstep)
{
    struct model a, b;
    struct modes ma, mb;
    bizjet(&a, -1, 0, 0);
    double x0 = MODEL_A(&a, i, j);
    ck_assert_int_eq(modes_identify(&a, &ma, NULL), 0);
    ck_assert(has(&ma, "dutch_roll") && has(&ma, "roll") && has(&ma, "spiral"));
    int changes = 0;
    for (int k = 1; k <= nstep; k++) {
        bizjet(&b, i, j, x0 + (x1 - x0) * k / nstep);
        ck_assert_int_eq(modes_identify(&b, &mb, NULL), 0);
        struct mode_track tr;
        char *err = NULL;
        ck_assert_int_eq(track_modes(&a, &ma, &b, &mb, &tr, &err), 0);
        int merged[MODEL_MAX_N] = {0};
        for (int m = 0; m < ma.n; m++) {
            const char *was = ma.mode[m].name, *now = mb.mode[tr.to[m][0]].name;
            if (tr.to[m][1] >= 0) { /* a pair parted into two real roots */
                const char *other = mb.mode[tr.to[m][1]].name;
                int dr = !strcmp(was, "dutch_roll") &&
                         ((!strcmp(now, "dutch_roll_fast") && !strcmp(other, "dutch_roll_slow")) ||
                          (!strcmp(now, "dutch_roll_slow") && !strcmp(other, "dutch_roll_fast")));
                int rs = !strcmp(was, "roll_spiral") &&
                         ((!strcmp(now, "roll") && !strcmp(other, "spiral")) ||
                          (!strcmp(now, "spiral") && !strcmp(other, "roll")));
                ck_assert_msg(dr || rs, "A(%d,%d) = %g: %s parted into %s and %s", i, j,
                              MODEL_A(&b, i, j), was, now, other);
                changes++;
            } else if (ma.mode[m].oscillatory != mb.mode[tr.to[m][0]].oscillatory) {
                /* real roots that met in a pair (a pair never becomes one real root) */
                int ok = !ma.mode[m].oscillatory &&
                         ((!strcmp(was, "roll") || !strcmp(was, "spiral"))
                              ? !strcmp(now, "roll_spiral")
                              : !strncmp(was, "dutch_roll_", 11) && !strcmp(now, "dutch_roll"));
                ck_assert_msg(ok, "A(%d,%d) = %g: %s became %s", i, j, MODEL_A(&b, i, j), was,
                              now);
                changes += !merged[tr.to[m][0]]++;
            } else {
                ck_assert_msg(!strcmp(was, now), "A(%d,%d) = %g: %s became %s", i, j,
                              MODEL_A(&b, i, j), was, now);
            }
        }
        a = b;
        ma = mb;
    }
    return changes;
}

START_TEST(names_follow_continuity_over_edits)
{
    /* Nbeta down to -0.25: the Dutch roll slows to a pair with half its participation in
     * (p, phi) and stays the Dutch roll */
    ck_assert_int_eq(sweep(0, 1, -0.25, 200), 0);
    /* Nbeta down to 0.02 in one step: the same names */
    ck_assert_int_eq(sweep(0, 1, 0.02, 1), 0);
    /* weak roll damping Lp (A(p, p)) */
    ck_assert_int_eq(sweep(2, 2, -0.05, 60), 0);
    /* dihedral Lbeta (A(p, beta)) both ways */
    ck_assert_int_eq(sweep(2, 1, -8, 60), 0);
    ck_assert_int_eq(sweep(2, 1, 1, 60), 0);
}
END_TEST

START_TEST(names_through_character_changes)
{
    /* strong yaw damping Nr (A(r, r)) to -5: the roll and spiral couple (Nr ~ -2.3), then
     * the Dutch roll splits into two real roots (Nr ~ -3.3); every name on the way agrees
     * with continuity */
    ck_assert_int_eq(sweep(0, 0, -5, 200), 2);
    struct model mo;
    struct modes ms;
    bizjet(&mo, 0, 0, -5);
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert(has(&ms, "roll_spiral") && has(&ms, "dutch_roll_fast") &&
              has(&ms, "dutch_roll_slow"));
    /* Nbeta = -1 (directionally unstable): four real roots, the Dutch roll's unstable one
     * its divergence (a directional divergence). (Between Nbeta -0.25 and -0.3
     * the slow Dutch roll parts on the real axis beside the spiral, and participation no
     * longer tells the spiral from a Dutch-roll root; tracking does, names do not.) */
    bizjet(&mo, 0, 1, -1);
    ck_assert_int_eq(modes_identify(&mo, &ms, NULL), 0);
    ck_assert(has(&ms, "dutch_roll_fast") && has(&ms, "dutch_roll_divergence") &&
              has(&ms, "roll") && has(&ms, "spiral"));
    ck_assert(creal(modes_find(&ms, "dutch_roll_divergence")->lambda) > 0);
}
END_TEST

/* ---- 3. root tracking ---------------------------------------------------------------- */

/* The eigen-solution of the 2-by-2 matrix a (with vectors). */
static void eig2(const double a[4], struct num_eig *e)
{
    ck_assert_int_eq(num_eig_solve(a, 2, 1, e, NULL), 0);
}

START_TEST(track_nearest_and_ties)
{
    struct num_eig e0, e1;
    int map[2];
    /* the same roots in the other order: nearest root */
    const double a0[4] = {-1, 0, 0, -3}, a1[4] = {-3.1, 0, 0, -0.9};
    eig2(a0, &e0);
    eig2(a1, &e1);
    ck_assert_int_eq(track_match(&e0, &e1, map), 0);
    ck_assert_int_eq(map[0], 1);
    ck_assert_int_eq(map[1], 0);
    num_eig_free(&e1);
    /* a near tie (-1 is 0.99 from -1.99 and 1.01 from -2.01): the eigenvectors decide, the
     * root along x1 stays along x1 */
    const double a2[4] = {-2.01, 0, 0, -1.99};
    eig2(a2, &e1);
    ck_assert_int_eq(track_match(&e0, &e1, map), 0);
    ck_assert(cabs(e1.lambda[map[0]] - -2.01) < 1e-12);
    ck_assert(cabs(e1.lambda[map[1]] - -1.99) < 1e-12);
    num_eig_free(&e1);
    /* without vectors the nearest root wins */
    eig2(a2, &e1);
    struct num_eig n0 = e0, n1 = e1;
    n0.vr = n1.vr = NULL;
    ck_assert_int_eq(track_match(&n0, &n1, map), 0);
    ck_assert(cabs(n1.lambda[map[0]] - -1.99) < 1e-12);
    num_eig_free(&e1);
    num_eig_free(&e0);
}
END_TEST

START_TEST(track_pairs_move_as_one)
{
    struct num_eig e0, e1;
    int map[2];
    /* -1 +- 1j splits into -1 +- 0.5: one member to each real root */
    const double a0[4] = {-1, 1, -1, -1}, a1[4] = {-1, 1, 0.25, -1};
    eig2(a0, &e0);
    eig2(a1, &e1);
    ck_assert_int_eq(track_match(&e0, &e1, map), 0);
    ck_assert(map[0] != map[1]);
    ck_assert(cimag(e1.lambda[map[0]]) == 0 && cimag(e1.lambda[map[1]]) == 0);
    /* and back: two real roots become one pair, as conjugates */
    ck_assert_int_eq(track_match(&e1, &e0, map), 0);
    ck_assert(map[0] != map[1]);
    ck_assert(cabs(e0.lambda[map[0]] - conj(e0.lambda[map[1]])) < 1e-12);
    num_eig_free(&e1);
    /* a pair to a pair keeps its orientation (upper to upper) */
    const double a2[4] = {-1.2, 1.1, -1.1, -1.2};
    eig2(a2, &e1);
    ck_assert_int_eq(track_match(&e0, &e1, map), 0);
    ck_assert(cimag(e1.lambda[map[0]]) > 0 && cimag(e1.lambda[map[1]]) < 0);
    num_eig_free(&e1);
    /* orders must agree */
    struct num_eig e3;
    const double a3[1] = {-1};
    ck_assert_int_eq(num_eig_solve(a3, 1, 1, &e3, NULL), 0);
    ck_assert_int_eq(track_match(&e0, &e3, map), -1);
    num_eig_free(&e3);
    num_eig_free(&e0);
}
END_TEST

START_TEST(track_path_follows_what_one_step_misses)
{
    /* Nr from -0.1079 to -5 at once: the nearest-root match of the end points pairs the
     * Dutch roll with the roll_spiral pair; the path follows the Dutch roll into its two
     * real roots and the roll and spiral into the pair (as the 200-step sweep above) */
    struct model a, b;
    struct modes ma, mb;
    bizjet(&a, -1, 0, 0);
    bizjet(&b, 0, 0, -5);
    ck_assert_int_eq(modes_identify(&a, &ma, NULL), 0);
    ck_assert_int_eq(modes_identify(&b, &mb, NULL), 0);
    struct num_eig e0, e1;
    ck_assert_int_eq(num_eig_solve(a.a, 4, 1, &e0, NULL), 0);
    ck_assert_int_eq(num_eig_solve(b.a, 4, 1, &e1, NULL), 0);
    int map[4];
    ck_assert_int_eq(track_match(&e0, &e1, map), 0);
    const struct mode *dr = modes_find(&ma, "dutch_roll");
    ck_assert(cimag(e1.lambda[map[dr->root]]) != 0); /* one step: to the pair */
    num_eig_free(&e0);
    num_eig_free(&e1);
    struct mode_track tr;
    ck_assert_int_eq(track_modes(&a, &ma, &b, &mb, &tr, NULL), 0);
    int k = (int)(dr - ma.mode);
    ck_assert_int_ge(tr.to[k][1], 0);
    ck_assert(!strncmp(mb.mode[tr.to[k][0]].name, "dutch_roll_", 11));
    ck_assert(!strncmp(mb.mode[tr.to[k][1]].name, "dutch_roll_", 11));
    int kr = (int)(modes_find(&ma, "roll") - ma.mode);
    int ks = (int)(modes_find(&ma, "spiral") - ma.mode);
    ck_assert_str_eq(mb.mode[tr.to[kr][0]].name, "roll_spiral");
    ck_assert_int_eq(tr.to[kr][0], tr.to[ks][0]);
}
END_TEST

/* Checks that tr moves every mode of ma into mb as a unit: a pair to one pair or to two
 * real roots, a real root to a real root or, with exactly one other real root, into a
 * pair. */
static void assert_whole(const struct modes *ma, const struct modes *mb,
                         const struct mode_track *tr, const char *model)
{
    for (int i = 0; i < ma->n; i++) {
        const struct mode *o = &ma->mode[i], *m = &mb->mode[tr->to[i][0]];
        if (tr->to[i][1] >= 0) {
            ck_assert_msg(o->oscillatory && !m->oscillatory &&
                              !mb->mode[tr->to[i][1]].oscillatory,
                          "%s: %s parted into %s and %s", model, o->name, m->name,
                          mb->mode[tr->to[i][1]].name);
            continue;
        }
        int nfrom = 0, real_from = 0;
        for (int k = 0; k < ma->n; k++)
            if (tr->to[k][0] == tr->to[i][0] || tr->to[k][1] == tr->to[i][0]) {
                nfrom++;
                real_from += !ma->mode[k].oscillatory;
            }
        if (m->oscillatory)
            ck_assert_msg(o->oscillatory ? nfrom == 1 : nfrom == 2 && real_from == 2,
                          "%s: %s became %s with %d others", model, o->name, m->name,
                          nfrom - 1);
        else
            ck_assert_msg(nfrom == 1, "%s: %s and %d others became real %s", model, o->name,
                          nfrom - 1, m->name);
    }
}

/* track_direct: the Bauer-Fike discs decide a small edit (and agree with the nearest
 * roots), the roots of every matrix on the path stay in their discs (the bound holds), and
 * a large edit or repeated roots are left to the path. */
START_TEST(track_direct_bound)
{
    struct model a, b;
    bizjet(&a, -1, 0, 0);
    struct num_eig ea, eb, et;
    ck_assert_int_eq(num_eig_solve(a.a, 4, 1, &ea, NULL), 0);
    int decided = 0;
    for (int k = 0; k < 4; k++)
        for (int l = 0; l < 4; l++) {
            double x = a.a[k * 4 + l];
            if (x == 0)
                continue;
            bizjet(&b, k, l, x * 1.02); /* a 2 % edit of one entry */
            ck_assert_int_eq(num_eig_solve(b.a, 4, 1, &eb, NULL), 0);
            int map[4] = {-1, -1, -1, -1}, near[4];
            if (track_direct(&ea, &eb, a.a, b.a, 4, map)) {
                decided++;
                ck_assert_int_eq(track_match(&ea, &eb, near), 0);
                for (int i = 0; i < 4; i++)
                    ck_assert_int_eq(map[i], near[i]);
                /* the discs: radius what each root of b is from its root of a, bounded by
                 * the theorem; every root along the path within it of some root of a */
                double e2 = 0, w2 = 0;
                for (int m = 0; m < 16; m++) {
                    e2 += (b.a[m] - a.a[m]) * (b.a[m] - a.a[m]);
                    w2 += creal(ea.vl[m]) * creal(ea.vl[m]) + cimag(ea.vl[m]) * cimag(ea.vl[m]);
                }
                double r = 2 * sqrt(w2) * sqrt(e2); /* sqrt(n) = 2; W^H V = I to rounding */
                double m[16];
                for (int s = 1; s <= 20; s++) {
                    for (int q = 0; q < 16; q++)
                        m[q] = a.a[q] + s / 20.0 * (b.a[q] - a.a[q]);
                    ck_assert_int_eq(num_eig_solve(m, 4, 0, &et, NULL), 0);
                    for (int j = 0; j < 4; j++) {
                        double d = INFINITY;
                        for (int i = 0; i < 4; i++)
                            d = fmin(d, cabs(et.lambda[j] - ea.lambda[i]));
                        ck_assert_msg(d <= r * (1 + 1e-9), "a root %.3g from a's roots, bound %.3g",
                                      d, r);
                    }
                    num_eig_free(&et);
                }
            }
            num_eig_free(&eb);
        }
    ck_assert_int_ge(decided, 6);
    /* the large edit the path is needed for: the bound does not decide */
    bizjet(&b, 0, 0, -5);
    ck_assert_int_eq(num_eig_solve(b.a, 4, 1, &eb, NULL), 0);
    int map[4];
    ck_assert_int_eq(track_direct(&ea, &eb, a.a, b.a, 4, map), 0);
    num_eig_free(&eb);
    num_eig_free(&ea);
    /* repeated roots (two integrators): never decided */
    double z[9] = {0, 1, 0, 0, 0, 0, 0, 0, -1}, z2[9] = {0, 1, 0, 0, 0, 0, 0, 0, -1.001};
    ck_assert_int_eq(num_eig_solve(z, 3, 1, &ea, NULL), 0);
    ck_assert_int_eq(num_eig_solve(z2, 3, 1, &eb, NULL), 0);
    int map3[3];
    ck_assert_int_eq(track_direct(&ea, &eb, z, z2, 3, map3), 0);
    num_eig_free(&ea);
    num_eig_free(&eb);
}
END_TEST

START_TEST(track_modes_moves_modes_whole)
{
    /* every model of the bizjet from the published Nr to -5 at once: on the straight path
     * dr_res's Dutch roll parts on the real axis and one half meets the spiral; at the end
     * points the pair still moves as one */
    struct vehicle *v = NULL;
    struct vehfile_error fe = {0};
    ck_assert_int_eq(vehfile_load_ident(srcpath("vehicles/bizjet.veh"), &v, NULL, NULL, &fe), 0);
    static struct analysis a, b;
    ck_assert_int_eq(analysis_build(v, &a, NULL), 0);
    double nr[] = {-5, -3, 0.5, -0.1079};
    for (int t = 0; t < 4; t++) {
        vehicle_set(v, P_NR, nr[t]);
        ck_assert_int_eq(analysis_build(v, &b, NULL), 0);
        for (int k = 0; k < b.n; k++) {
            int ka = analysis_find(&a, b.model[k].name);
            ck_assert_int_ge(ka, 0);
            struct mode_track tr;
            ck_assert_int_eq(track_modes(&a.model[ka], &a.modes[ka], &b.model[k], &b.modes[k],
                                         &tr, NULL),
                             0);
            assert_whole(&a.modes[ka], &b.modes[k], &tr, b.model[k].name);
        }
        a = b;
    }
    vehicle_free(v);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("track");
    TCase *tc = tcase_create("numbers");
    tcase_add_test(tc, body_axes_primed_against_hand_model);
    tcase_add_test(tc, body_axes_without_inertias_is_an_error);
    tcase_add_test(tc, weak_weathercock_keeps_names);
    tcase_add_test(tc, names_follow_continuity_over_edits);
    tcase_add_test(tc, names_through_character_changes);
    tcase_add_test(tc, track_nearest_and_ties);
    tcase_add_test(tc, track_pairs_move_as_one);
    tcase_add_test(tc, track_path_follows_what_one_step_misses);
    tcase_add_test(tc, track_direct_bound);
    tcase_add_test(tc, track_modes_moves_modes_whole);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
