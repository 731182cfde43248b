/* test_num.c - src/num: eigenvalues against analytic 2x2 cases and, for random matrices,
 * against an independent method (Faddeev-LeVerrier characteristic polynomial and
 * residuals); linear solves; polynomials from their roots; error codes. */
#include "num/expm.h"
#include "num/linalg.h"
#include "num/poly.h"
#include "testutil.h"

#include <lapacke.h>
#include <string.h>

/* Eigenvalues sorted by real, then imaginary part. */
static int cmpc(const void *a, const void *b)
{
    double complex x = *(const double complex *)a, y = *(const double complex *)b;
    if (creal(x) != creal(y))
        return creal(x) < creal(y) ? -1 : 1;
    return cimag(x) < cimag(y) ? -1 : cimag(x) > cimag(y);
}

START_TEST(eig_2x2_oscillator)
{
    /* x'' + 2 zeta wn x' + wn^2 x = 0: lambda = -zeta wn +- j wn sqrt(1 - zeta^2) */
    double wn = 2.0, z = 0.1;
    double a[4] = {0, 1, -wn * wn, -2 * z * wn};
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(a, 2, 1, &e, NULL), NUM_OK);
    qsort(e.lambda, 2, sizeof e.lambda[0], cmpc);
    assert_near(creal(e.lambda[1]), -z * wn, 1e-12);
    assert_near(cimag(e.lambda[1]), wn * sqrt(1 - z * z), 1e-12);
    assert_near(cimag(e.lambda[0]), -wn * sqrt(1 - z * z), 1e-12);
    num_eig_free(&e);
}
END_TEST

START_TEST(eig_2x2_real_and_repeated)
{
    double a[4] = {-1, 0, 0, -3};
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(a, 2, 0, &e, NULL), NUM_OK);
    qsort(e.lambda, 2, sizeof e.lambda[0], cmpc);
    assert_near(creal(e.lambda[0]), -3, 1e-14);
    assert_near(creal(e.lambda[1]), -1, 1e-14);
    ck_assert(e.vr == NULL);
    num_eig_free(&e);
    double j[4] = {-2, 1, 0, -2}; /* Jordan block: double root -2 */
    ck_assert_int_eq(num_eig_solve(j, 2, 1, &e, NULL), NUM_OK);
    assert_near(creal(e.lambda[0]), -2, 1e-7);
    assert_near(creal(e.lambda[1]), -2, 1e-7);
    num_eig_free(&e);
}
END_TEST

START_TEST(eig_vectors_normalized)
{
    double a[9] = {-1, 2, 0.5, -3, -0.2, 1, 0.1, 0.4, -2};
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(a, 3, 1, &e, NULL), NUM_OK);
    for (int j = 0; j < 3; j++) {
        double complex d = 0;
        double sum = 0;
        for (int k = 0; k < 3; k++) {
            d += conj(e.vl[k + 3 * j]) * e.vr[k + 3 * j];
            sum += num_eig_participation(&e, k, j);
            /* A v = lambda v and w^H A = lambda w^H */
            double complex av = 0, wa = 0;
            for (int m = 0; m < 3; m++) {
                av += a[k * 3 + m] * e.vr[m + 3 * j];
                wa += conj(e.vl[m + 3 * j]) * a[m * 3 + k];
            }
            ck_assert(cabs(av - e.lambda[j] * e.vr[k + 3 * j]) < 1e-12);
            ck_assert(cabs(wa - e.lambda[j] * conj(e.vl[k + 3 * j])) < 1e-12);
        }
        ck_assert(cabs(d - 1.0) < 1e-12);
        assert_near(sum, 1.0, 1e-12);
    }
    num_eig_free(&e);
}
END_TEST

/* Characteristic polynomial by Faddeev-LeVerrier: an algorithm independent of LAPACK's QR
 * iteration. c[0] = 1, c[k] = -tr(A M_k)/k with M_1 = I, M_{k+1} = A M_k + c_k I. */
static void leverrier(const double *a, int n, double *c)
{
    double m[64], am[64], t[64];
    memset(m, 0, sizeof m);
    for (int i = 0; i < n; i++)
        m[i * n + i] = 1;
    c[0] = 1;
    for (int k = 1; k <= n; k++) {
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double s = 0;
                for (int l = 0; l < n; l++)
                    s += a[i * n + l] * m[l * n + j];
                am[i * n + j] = s;
            }
        double tr = 0;
        for (int i = 0; i < n; i++)
            tr += am[i * n + i];
        c[k] = -tr / k;
        memcpy(t, am, sizeof t);
        for (int i = 0; i < n; i++)
            t[i * n + i] += c[k];
        memcpy(m, t, sizeof m);
    }
}

START_TEST(eig_random_vs_independent)
{
    unsigned seed = 12345;
    for (int trial = 0; trial < 200; trial++) {
        int n = 2 + trial % 6;
        double a[64];
        for (int i = 0; i < n * n; i++) {
            seed = seed * 1103515245u + 12345u;
            a[i] = ((seed >> 8) % 20001) / 10000.0 - 1.0;
        }
        struct num_eig e;
        ck_assert_int_eq(num_eig_solve(a, n, 1, &e, NULL), NUM_OK);
        double c1[9], c2[9];
        poly_from_roots(e.lambda, n, c1);
        leverrier(a, n, c2);
        for (int k = 0; k <= n; k++)
            ck_assert_msg(fabs(c1[k] - c2[k]) < 1e-9 * (1 + fabs(c2[k])),
                          "trial %d n %d coefficient %d: %.12g vs %.12g", trial, n, k, c1[k],
                          c2[k]);
        /* every eigenpair satisfies A v = lambda v */
        for (int j = 0; j < n; j++)
            for (int k = 0; k < n; k++) {
                double complex av = 0;
                for (int m = 0; m < n; m++)
                    av += a[k * n + m] * e.vr[m + n * j];
                ck_assert(cabs(av - e.lambda[j] * e.vr[k + n * j]) < 1e-10);
            }
        num_eig_free(&e);
    }
}
END_TEST

START_TEST(eig_rejects_bad_input)
{
    double a[4] = {1, NAN, 0, 1};
    struct num_eig e;
    char *err = NULL;
    ck_assert_int_eq(num_eig_solve(a, 2, 0, &e, &err), NUM_EINVAL);
    ck_assert_ptr_nonnull(err);
    ck_assert(strstr(err, "(1,2)") != NULL);
    free(err);
    err = NULL;
    ck_assert_int_eq(num_eig_solve(a, 0, 0, &e, &err), NUM_EINVAL);
    free(err);
}
END_TEST

START_TEST(lapack_illegal_argument_returns)
{
    /* an illegal argument reaches the engine's XERBLA, not LAPACK's printing one: it
     * records DGEEV and argument 5 (LDA < N), and DGEEV returns */
    double a[4] = {1, 2, 3, 4}, wr[2], wi[2], work[16];
    ck_assert_int_eq(num_lapack_error(NULL), 0);
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', 2, a, 1, wr, wi, NULL, 1,
                                         NULL, 1, work, 16);
    ck_assert_int_eq(info, -6); /* LAPACKE counts matrix_layout as argument 1 */
    const char *routine = NULL;
    ck_assert_int_eq(num_lapack_error(&routine), 5);
    ck_assert_str_eq(routine, "DGEEV");
    ck_assert_int_eq(num_lapack_error(NULL), 0); /* read once */
}
END_TEST

START_TEST(solve_known_and_singular)
{
    double a[9] = {2, 1, 0, 1, 3, 1, 0, 1, 4}, x[3];
    double xt[3] = {1, -2, 3}, b[3];
    for (int i = 0; i < 3; i++)
        b[i] = a[i * 3] * xt[0] + a[i * 3 + 1] * xt[1] + a[i * 3 + 2] * xt[2];
    ck_assert_int_eq(num_solve(a, 3, b, 1, x, NULL), NUM_OK);
    for (int i = 0; i < 3; i++)
        assert_near(x[i], xt[i], 1e-13);
    double s[4] = {1, 2, 2, 4}, sb[2] = {1, 1}, sx[2];
    char *err = NULL;
    ck_assert_int_eq(num_solve(s, 2, sb, 1, sx, &err), NUM_ESINGULAR);
    ck_assert_ptr_nonnull(err);
    free(err);
}
END_TEST

/* Roots of c[0] s^n + ... + c[n] (c[0] != 0) as the eigenvalues of the companion matrix
 * (first row -c[1..n]/c[0], ones on the subdiagonal): the check of poly_from_roots. */
static void poly_roots(const double *c, int n, double complex *roots)
{
    double comp[16] = {0};
    ck_assert(n >= 1 && n <= 4 && c[0] != 0);
    for (int j = 0; j < n; j++)
        comp[j] = -c[j + 1] / c[0];
    for (int i = 1; i < n; i++)
        comp[i * n + i - 1] = 1.0;
    struct num_eig e;
    ck_assert_int_eq(num_eig_solve(comp, n, 0, &e, NULL), NUM_OK);
    memcpy(roots, e.lambda, sizeof(double complex) * (size_t)n);
    num_eig_free(&e);
}

/* Value of the polynomial c at s (Horner). */
static double complex poly_eval(const double *c, int n, double complex s)
{
    double complex v = c[0];
    for (int i = 1; i <= n; i++)
        v = v * s + c[i];
    return v;
}

START_TEST(poly_roots_round_trip)
{
    double complex r[4] = {-1, -2, CMPLX(-0.5, 2), CMPLX(-0.5, -2)}, got[4];
    double c[5];
    poly_from_roots(r, 4, c);
    assert_near(c[0], 1, 0);
    assert_near(c[1], 4, 1e-14); /* -sum of roots */
    poly_roots(c, 4, got);
    qsort(got, 4, sizeof got[0], cmpc);
    qsort(r, 4, sizeof r[0], cmpc);
    for (int i = 0; i < 4; i++)
        ck_assert(cabs(got[i] - r[i]) < 1e-12);
    assert_near(creal(poly_eval(c, 4, -1)), 0, 1e-12);
}
END_TEST

START_TEST(expm_analytic)
{
    /* exp([0 w; -w 0] t) is a rotation; exp of a diagonal is elementwise; a nilpotent
     * Jordan block gives [1 t; 0 1]; a large norm exercises scaling and squaring. */
    double w = 3.0, t = 2.5, a[4] = {0, w * t, -w * t, 0}, e[4];
    ck_assert_int_eq(num_expm(a, 2, e, NULL), NUM_OK);
    /* ||A|| = 7.5 takes 4 squarings; each roughly doubles the rounding error */
    assert_near(e[0], cos(w * t), 1e-12);
    assert_near(e[1], sin(w * t), 1e-12);
    assert_near(e[2], -sin(w * t), 1e-12);
    double d[9] = {-1, 0, 0, 0, 0.5, 0, 0, 0, -40}, ed[9];
    ck_assert_int_eq(num_expm(d, 3, ed, NULL), NUM_OK);
    assert_near(ed[0], exp(-1), 1e-15);
    assert_near(ed[4], exp(0.5), 1e-13); /* 6 squarings for ||A|| = 40 */
    ck_assert(fabs(ed[8] - exp(-40)) < 1e-25);
    assert_near(ed[1], 0, 1e-15);
    double j[4] = {0, 7, 0, 0}, ej[4];
    ck_assert_int_eq(num_expm(j, 2, ej, NULL), NUM_OK);
    assert_near(ej[0], 1, 1e-15);
    assert_near(ej[1], 7, 1e-13);
    assert_near(ej[2], 0, 0);
    double z[1] = {0}, ez[1];
    ck_assert_int_eq(num_expm(z, 1, ez, NULL), NUM_OK);
    assert_near(ez[0], 1, 0);
}
END_TEST

START_TEST(expm_vs_eigen)
{
    /* exp(A) v = e^lambda v for each eigenpair of a random matrix */
    double a[9] = {-0.3, 1.2, 0.4, -0.8, -0.1, 0.9, 0.2, -0.5, -1.4}, e[9];
    ck_assert_int_eq(num_expm(a, 3, e, NULL), NUM_OK);
    struct num_eig ev;
    ck_assert_int_eq(num_eig_solve(a, 3, 1, &ev, NULL), NUM_OK);
    for (int jj = 0; jj < 3; jj++)
        for (int k = 0; k < 3; k++) {
            double complex s = 0;
            for (int m = 0; m < 3; m++)
                s += e[k * 3 + m] * ev.vr[m + 3 * jj];
            ck_assert(cabs(s - cexp(ev.lambda[jj]) * ev.vr[k + 3 * jj]) < 1e-13);
        }
    num_eig_free(&ev);
    double bad[1] = {NAN};
    char *err = NULL;
    ck_assert_int_eq(num_expm(bad, 1, e, &err), NUM_EINVAL);
    free(err);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("num");
    TCase *tc = tcase_create("linalg");
    tcase_add_test(tc, eig_2x2_oscillator);
    tcase_add_test(tc, eig_2x2_real_and_repeated);
    tcase_add_test(tc, eig_vectors_normalized);
    tcase_add_test(tc, eig_random_vs_independent);
    tcase_add_test(tc, eig_rejects_bad_input);
    tcase_add_test(tc, solve_known_and_singular);
    tcase_add_test(tc, lapack_illegal_argument_returns);
    tcase_add_test(tc, poly_roots_round_trip);
    tcase_add_test(tc, expm_analytic);
    tcase_add_test(tc, expm_vs_eigen);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
