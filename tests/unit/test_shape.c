/* test_shape.c - src/core/shape: mode shapes of the business jet (vehicles/bizjet.veh):
 * eigenvectors normalized to the chosen state and still eigenvectors, participation
 * summing to 1, the Dutch roll's |phi/beta| and phase against a direct eigen-solve and
 * against the kinematics phi' = p, and a state that does not move refused as reference. */
#include "core/analysis.h"
#include "core/shape.h"
#include "io/vehfile.h"
#include "num/linalg.h"
#include "testutil.h"

#include <string.h>

/* The bizjet's analysis and the index of its model "lat". */
static int bizjet(struct analysis *an)
{
    struct vehicle *v;
    struct vehfile_error e;
    ck_assert_int_eq(vehfile_load_ident(srcpath("vehicles/bizjet.veh"), &v, NULL, NULL, &e), 0);
    char *err = NULL;
    ck_assert_msg(analysis_build(v, an, &err) == 0, "%s", err ? err : "");
    vehicle_free(v);
    int k = analysis_find(an, "lat");
    ck_assert_int_ge(k, 0);
    return k;
}

/* Every shape of every bizjet model: v[ref] = 1 exactly, phase 0 there; A v = lambda v
 * (residual <= 1e-12 |lambda| |v|, a root at 0 against |v|); participation sums to 1 and
 * the default reference is the state of largest participation; kinds of the states. */
START_TEST(normalized_eigenvectors_and_participation)
{
    static struct analysis an;
    bizjet(&an);
    for (int i = 0; i < an.n; i++) {
        const struct model *mo = &an.model[i];
        struct mode_shape sh[MODEL_MAX_N];
        char *err = NULL;
        int ns = shape_compute(mo, &an.modes[i], -1, sh, MODEL_MAX_N, &err);
        ck_assert_msg(ns == an.modes[i].n, "%s: %s", mo->name, err ? err : "");
        for (int s = 0; s < ns; s++) {
            const struct mode_shape *h = &sh[s];
            ck_assert(creal(h->v[h->ref]) == 1 && cimag(h->v[h->ref]) == 0);
            assert_near(h->phase[h->ref], 0, 0);
            double sum = 0, norm = 0, res = 0;
            for (int k = 0; k < h->n; k++) {
                sum += h->part[k];
                ck_assert(h->part[k] <= h->part[h->ref] / (1 - SHAPE_TIE));
                /* a state before the reference is not within the tie of its participation */
                ck_assert(k >= h->ref || h->part[k] < h->part[h->ref] * (1 - SHAPE_TIE) ||
                          h->mag[k] <= 1e-12);
                norm += h->mag[k] * h->mag[k];
                assert_near(h->mag[k], cabs(h->v[k]), 1e-15);
                double complex row = 0;
                for (int j = 0; j < h->n; j++)
                    row += MODEL_A(mo, k, j) * h->v[j];
                res += pow(cabs(row - h->lambda * h->v[k]), 2);
            }
            assert_near(sum, 1, 1e-12);
            double scale = sqrt(norm) * (cabs(h->lambda) > 0 ? cabs(h->lambda) : 1);
            ck_assert_msg(sqrt(res) <= 1e-12 * scale, "%s %s: residual %g", mo->name, h->mode,
                          sqrt(res));
        }
    }
    ck_assert_int_eq(shape_state_kind("phi"), SHAPE_ANGLE);
    ck_assert_int_eq(shape_state_kind("beta"), SHAPE_ANGLE);
    ck_assert_int_eq(shape_state_kind("p"), SHAPE_RATE);
    ck_assert_int_eq(shape_state_kind("u"), SHAPE_OTHER);
}
END_TEST

/* A 2nd-order pair's participations tie (0.5 and 0.5 in theory, equal to the last bits or
 * not as the LAPACK build has it): the default reference is the model's first state, r of
 * the bizjet's dr, (r, beta). */
START_TEST(tied_participation_takes_the_first_state)
{
    static struct analysis an;
    bizjet(&an);
    int i = analysis_find(&an, "dr");
    ck_assert_int_ge(i, 0);
    struct mode_shape sh[MODEL_MAX_N];
    char *err = NULL;
    int ns = shape_compute(&an.model[i], &an.modes[i], -1, sh, MODEL_MAX_N, &err);
    ck_assert_int_eq(ns, 1);
    assert_near(sh[0].part[0], 0.5, 1e-12);
    assert_near(sh[0].part[1], 0.5, 1e-12);
    ck_assert_str_eq(an.model[i].state[sh[0].ref], "r");
}
END_TEST

/* The Dutch roll of the 4th-order model (-0.116 +- 1.39j): |phi/beta| and its phase from
 * the shape against (1) the eigenvector of a direct num_eig_solve, ratio of its phi and
 * beta components (a ratio does not depend on the eigenvector's scale), and (2) the
 * kinematics phi' = p at theta0 = 0 (x = [r, beta, p, phi]), so phi/beta = (p/beta)/lambda.
 * Measured 0.9989 with phi leading beta by 40.1 deg: the Dutch roll moves phi as much as
 * beta (Stengel: "the Dutch roll strongly affects p and phi", doc/theory.md §6). The
 * ratio is the same whichever state the shape is normalized to. */
START_TEST(bizjet_dutch_roll_phi_beta)
{
    static struct analysis an;
    int k = bizjet(&an);
    const struct model *mo = &an.model[k];
    const struct mode *dr = modes_find(&an.modes[k], "dutch_roll");
    ck_assert_ptr_nonnull(dr);
    struct mode_shape sh[MODEL_MAX_N];
    char *err = NULL;
    int ns = shape_compute(mo, &an.modes[k], -1, sh, MODEL_MAX_N, &err);
    ck_assert_int_eq(ns, an.modes[k].n);
    const struct mode_shape *h = NULL;
    for (int s = 0; s < ns; s++)
        if (!strcmp(sh[s].mode, "dutch_roll"))
            h = &sh[s];
    ck_assert_ptr_nonnull(h);
    const struct shape_ratio *pb = NULL;
    for (int r = 0; r < h->nratio; r++)
        if (!strcmp(h->ratio[r].name, "phi/beta"))
            pb = &h->ratio[r];
    ck_assert_ptr_nonnull(pb);
    int ib = model_state(mo, "beta"), ip = model_state(mo, "p"), ih = model_state(mo, "phi");
    /* (1) a direct eigen-solve */
    struct num_eig e = {0};
    ck_assert_int_eq(num_eig_solve(mo->a, mo->n, 1, &e, NULL), NUM_OK);
    int j = -1;
    for (int q = 0; q < e.n; q++)
        if (cimag(e.lambda[q]) > 0 && (j < 0 || cabs(e.lambda[q] - dr->lambda) <
                                                    cabs(e.lambda[j] - dr->lambda)))
            j = q;
    ck_assert_int_ge(j, 0);
    double complex direct = e.vr[ih + e.n * j] / e.vr[ib + e.n * j];
    num_eig_free(&e);
    assert_near(pb->mag, cabs(direct), 1e-12);
    assert_near(pb->phase, carg(direct), 1e-12);
    /* (2) the kinematics */
    double complex kin = (h->v[ip] / h->v[ib]) / h->lambda;
    assert_near(pb->mag, cabs(kin), 1e-12);
    assert_near(pb->phase, carg(kin), 1e-12);
    assert_near(pb->mag, 0.9989, 0.0001);
    assert_near(pb->phase * 180 / M_PI, 40.07, 0.01);
    /* normalized to beta: v[beta] = 1 and v[phi] is the ratio itself */
    struct mode_shape sb[MODEL_MAX_N];
    ck_assert_int_eq(shape_compute(mo, &an.modes[k], ib, sb, MODEL_MAX_N, &err), ns);
    for (int s = 0; s < ns; s++)
        if (!strcmp(sb[s].mode, "dutch_roll")) {
            ck_assert_int_eq(sb[s].ref, ib);
            assert_near(cabs(sb[s].v[ih] - direct), 0, 1e-12);
        }
}
END_TEST

/* A state that does not move in a mode cannot be the reference: an error naming both
 * (A = diag(-1, -2): state x2 is still in the mode at -1); an index out of range too. */
START_TEST(reference_that_does_not_move_is_refused)
{
    struct model mo;
    model_init(&mo, "d", 2, 0, HINT_GENERIC, "diag", "test");
    static const char *const st[] = {"x1", "x2"};
    model_set_names(&mo, st, NULL);
    MODEL_A(&mo, 0, 0) = -1;
    MODEL_A(&mo, 1, 1) = -2;
    struct modes ms;
    char *err = NULL;
    ck_assert_int_eq(modes_identify(&mo, &ms, &err), 0);
    struct mode_shape sh[2];
    ck_assert_int_eq(shape_compute(&mo, &ms, -1, sh, 2, &err), 2);
    ck_assert_int_eq(shape_compute(&mo, &ms, 1, sh, 2, &err), SHAPE_NOT_MOVING);
    ck_assert_ptr_nonnull(strstr(err, "'x2' does not move"));
    free(err);
    err = NULL;
    ck_assert_int_eq(shape_compute(&mo, &ms, 2, sh, 2, &err), -1);
    ck_assert_ptr_nonnull(strstr(err, "out of range"));
    free(err);
}
END_TEST


/* Phases are in (-pi, pi] as shape.h says: a component opposite to the reference whose
 * imaginary part is -0 (carg gives -pi there) reads +pi. The underwater vehicle's lateral
 * and longitudinal models have such components (heave_pitch: u against w); and a 2x2
 * whose root -1 has the eigenvector (1, -1). */
START_TEST(phase_in_half_open_interval)
{
    struct vehicle *v;
    struct vehfile_error e;
    ck_assert_int_eq(vehfile_load_ident(srcpath("vehicles/ncsl-287-76.veh"), &v, NULL, NULL, &e),
                     0);
    static struct analysis an;
    char *err = NULL;
    ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s", err ? err : "");
    vehicle_free(v);
    int checked = 0;
    for (int i = 0; i < an.n; i++) {
        struct mode_shape sh[MODEL_MAX_N];
        int ns = shape_compute(&an.model[i], &an.modes[i], -1, sh, MODEL_MAX_N, &err);
        ck_assert_int_ge(ns, 1);
        for (int s = 0; s < ns; s++) {
            for (int k = 0; k < sh[s].n; k++, checked++)
                ck_assert_msg(sh[s].phase[k] > -M_PI && sh[s].phase[k] <= M_PI,
                              "%s %s state %d: phase %.17g", an.model[i].name, sh[s].mode, k,
                              sh[s].phase[k]);
            for (int r = 0; r < sh[s].nratio; r++)
                ck_assert(sh[s].ratio[r].phase > -M_PI && sh[s].ratio[r].phase <= M_PI);
        }
    }
    ck_assert_int_gt(checked, 20);
    /* x' = [-1 0; -1 -2] x: the root -1 has the eigenvector (1, -1) */
    struct model mo;
    model_init(&mo, "d", 2, 0, HINT_GENERIC, "diag", "test");
    static const char *const st[] = {"x1", "x2"};
    model_set_names(&mo, st, NULL);
    MODEL_A(&mo, 0, 0) = -1;
    MODEL_A(&mo, 1, 0) = -1;
    MODEL_A(&mo, 1, 1) = -2;
    struct modes ms;
    ck_assert_int_eq(modes_identify(&mo, &ms, &err), 0);
    struct mode_shape sh[2];
    ck_assert_int_eq(shape_compute(&mo, &ms, -1, sh, 2, &err), 2);
    int seen = 0;
    for (int s = 0; s < 2; s++)
        if (cabs(sh[s].lambda + 1) < 1e-12) {
            ck_assert_int_eq(sh[s].ref, 0);
            assert_near(sh[s].phase[1], M_PI, 1e-12);
            seen++;
        }
    ck_assert_int_eq(seen, 1);
}
END_TEST

/* The default reference is a state that moves, also for a defective root (tests/data/
 * jordan.veh: a triple root at Lp whose participation factors, l^H r ~ 0, are noise). */
START_TEST(default_reference_moves_for_a_defective_root)
{
    struct vehicle *v;
    struct vehfile_error e;
    ck_assert_int_eq(vehfile_load_ident(srcpath("tests/data/jordan.veh"), &v, NULL, NULL, &e), 0);
    static struct analysis an;
    char *err = NULL;
    ck_assert_msg(analysis_build(v, &an, &err) == 0, "%s", err ? err : "");
    vehicle_free(v);
    int k = analysis_find(&an, "lat");
    struct mode_shape sh[MODEL_MAX_N];
    int ns = shape_compute(&an.model[k], &an.modes[k], -1, sh, MODEL_MAX_N, &err);
    ck_assert_msg(ns == an.modes[k].n, "%s", err ? err : "");
    for (int s = 0; s < ns; s++)
        ck_assert(creal(sh[s].v[sh[s].ref]) == 1 && isfinite(sh[s].mag[0]));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("shape");
    TCase *tc = tcase_create("shape");
    tcase_add_test(tc, normalized_eigenvectors_and_participation);
    tcase_add_test(tc, tied_participation_takes_the_first_state);
    tcase_add_test(tc, bizjet_dutch_roll_phi_beta);
    tcase_add_test(tc, reference_that_does_not_move_is_refused);
    tcase_add_test(tc, phase_in_half_open_interval);
    tcase_add_test(tc, default_reference_moves_for_a_defective_root);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
