/* linalg.c - eigenvalues, eigenvectors and linear solves through LAPACKE.
 * Knows nothing about vehicles; LAPACK status codes stop here. */
#include "config.h"

#include "num/linalg.h"

#include <lapacke.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int num_fail(char **err, int status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        char buf[256];
        va_start(ap, fmt);
        vsnprintf(buf, sizeof buf, fmt, ap);
        va_end(ap);
        *err = strdup(buf);
    }
    return status;
}

/* LAPACK's error handler, replacing the library's own (LAPACK Users' Guide, "Error handling
 * and the diagnostic routine XERBLA": applications may supply their own). The reference
 * one writes to the terminal from inside the engine (and may STOP the program); this one
 * only records the routine and the argument, for num_lapack_error. The arguments are
 * checked before every call (check_matrix), so an illegal one is a bug the callers report
 * as "internal error" with the routine's name. */
static char xerbla_routine[16];
static int xerbla_arg;

void xerbla_(const char *srname, const int *info, size_t srname_len);
void xerbla_(const char *srname, const int *info, size_t srname_len)
{
    size_t n = srname_len < sizeof xerbla_routine - 1 ? srname_len : sizeof xerbla_routine - 1;
    while (n > 0 && srname[n - 1] == ' ')
        n--;
    memcpy(xerbla_routine, srname, n);
    xerbla_routine[n] = 0;
    xerbla_arg = *info;
}

int num_lapack_error(const char **routine)
{
    int arg = xerbla_arg;
    if (routine)
        *routine = xerbla_routine;
    xerbla_arg = 0;
    return arg;
}

/* An illegal argument reported by LAPACK routine (info < 0): a bug, with the routine and
 * the Fortran argument number from XERBLA when it saw the call. */
static int lapack_fail(char **err, const char *routine, int info)
{
    const char *r;
    int arg = num_lapack_error(&r);
    return num_fail(err, NUM_EINVAL, "internal error: %s argument %d", arg ? r : routine,
                    arg ? arg : -info);
}

/* Checks size and finiteness so LAPACKE_xerbla never prints; returns NUM_OK or a code. */
static int check_matrix(const double *a, int rows, int cols, char **err)
{
    if (rows < 1 || cols < 1 || rows > 4096 || cols > 4096)
        return num_fail(err, NUM_EINVAL, "matrix size %dx%d out of range", rows, cols);
    for (int i = 0; i < rows * cols; i++)
        if (!isfinite(a[i]))
            return num_fail(err, NUM_EINVAL, "matrix entry (%d,%d) is not finite", i / cols + 1,
                        i % cols + 1);
    return NUM_OK;
}

void num_eig_free(struct num_eig *e)
{
    if (!e)
        return;
    free(e->lambda);
    free(e->vr);
    free(e->vl);
    memset(e, 0, sizeof *e);
}

/* Unpacks LAPACK's real storage of eigenvectors (pairs as re/im columns) into complex
 * columns. */
static void unpack_vectors(int n, const double *wi, const double *v, double complex *out)
{
    for (int j = 0; j < n; j++) {
        if (wi[j] > 0.0 && j + 1 < n) {
            for (int k = 0; k < n; k++) {
                double re = v[k + n * j], im = v[k + n * (j + 1)];
                out[k + n * j] = CMPLX(re, im);
                out[k + n * (j + 1)] = CMPLX(re, -im);
            }
            j++;
        } else {
            for (int k = 0; k < n; k++)
                out[k + n * j] = v[k + n * j];
        }
    }
}

int num_eig_solve(const double *a, int n, int want_vectors, struct num_eig *out, char **err)
{
    int st = check_matrix(a, n, n, err);
    if (st)
        return st;
    memset(out, 0, sizeof *out);
    size_t nn = (size_t)n * n;
    /* one block: column-major copy (dgeev destroys it), wr, wi, vl, vr, work */
    lapack_int lwork = 8 * n + 64;
    double *blk = malloc(sizeof(double) * (nn * 3 + 2 * (size_t)n + (size_t)lwork));
    if (!blk)
        return num_fail(err, NUM_ENOMEM, "out of memory");
    double *ac = blk, *wr = ac + nn, *wi = wr + n, *vl = wi + n, *vr = vl + nn, *work = vr + nn;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            ac[i + n * j] = a[i * n + j];
    char jobv = want_vectors ? 'V' : 'N';
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, jobv, jobv, n, ac, n, wr, wi, vl, n,
                                         vr, n, work, lwork);
    if (info > 0) {
        free(blk);
        return num_fail(err, NUM_ENOCONV, "eigenvalue iteration did not converge (dgeev info %d)",
                    (int)info);
    }
    if (info < 0) {
        free(blk);
        return lapack_fail(err, "DGEEV", (int)info);
    }
    out->n = n;
    out->lambda = malloc(sizeof(double complex) * n);
    if (want_vectors) {
        out->vr = malloc(sizeof(double complex) * nn);
        out->vl = malloc(sizeof(double complex) * nn);
    }
    if (!out->lambda || (want_vectors && (!out->vr || !out->vl))) {
        free(blk);
        num_eig_free(out);
        return num_fail(err, NUM_ENOMEM, "out of memory");
    }
    for (int j = 0; j < n; j++)
        out->lambda[j] = CMPLX(wr[j], wi[j]);
    if (want_vectors) {
        unpack_vectors(n, wi, vr, out->vr);
        unpack_vectors(n, wi, vl, out->vl);
        /* scale left vectors so that vl_j^H vr_j = 1 */
        for (int j = 0; j < n; j++) {
            double complex d = 0;
            for (int k = 0; k < n; k++)
                d += conj(out->vl[k + n * j]) * out->vr[k + n * j];
            if (cabs(d) > 0.0) {
                double complex s = 1.0 / conj(d);
                for (int k = 0; k < n; k++)
                    out->vl[k + n * j] *= s;
            }
        }
    }
    free(blk);
    return NUM_OK;
}

double num_eig_participation(const struct num_eig *e, int k, int j)
{
    int n = e->n;
    if (!e->vr || !e->vl || k < 0 || k >= n || j < 0 || j >= n)
        return 0.0;
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += cabs(conj(e->vl[i + n * j]) * e->vr[i + n * j]);
    if (!(sum > 0.0))
        return 0.0;
    return cabs(conj(e->vl[k + n * j]) * e->vr[k + n * j]) / sum;
}

int num_gen_eig(const double *a, const double *b, int n, double complex *alpha, double *beta,
                char **err)
{
    int st = check_matrix(a, n, n, err);
    if (st || (st = check_matrix(b, n, n, err)))
        return st;
    size_t nn = (size_t)n * n;
    lapack_int lwork = 8 * n + 64;
    double *w = malloc(sizeof(double) * (2 * nn + 3 * (size_t)n + (size_t)lwork));
    if (!w)
        return num_fail(err, NUM_ENOMEM, "out of memory");
    double *ac = w, *bc = ac + nn, *ar = bc + nn, *ai = ar + n, *be = ai + n, *work = be + n;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            ac[i + n * j] = a[i * n + j];
            bc[i + n * j] = b[i * n + j];
        }
    double dummy = 0;
    lapack_int info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', n, ac, n, bc, n, ar, ai, be,
                                         &dummy, 1, &dummy, 1, work, lwork);
    if (info != 0) {
        free(w);
        if (info < 0)
            return lapack_fail(err, "DGGEV", (int)info);
        return num_fail(err, NUM_ENOCONV, "QZ iteration did not converge (dggev info %d)", (int)info);
    }
    for (int j = 0; j < n; j++) {
        double complex al = CMPLX(ar[j], ai[j]);
        double s = sqrt(cabs(al) * cabs(al) + be[j] * be[j]);
        alpha[j] = s > 0 ? al / s : al;
        beta[j] = s > 0 ? be[j] / s : be[j];
    }
    free(w);
    return NUM_OK;
}

int num_solve(const double *a, int n, const double *b, int nrhs, double *x, char **err)
{
    int st = check_matrix(a, n, n, err);
    if (st)
        return st;
    if ((st = check_matrix(b, n, nrhs, err)))
        return st;
    size_t nn = (size_t)n * n;
    double *ac = malloc(sizeof(double) * (nn + (size_t)n * nrhs));
    lapack_int *ipiv = malloc(sizeof(lapack_int) * n);
    if (!ac || !ipiv) {
        free(ac);
        free(ipiv);
        return num_fail(err, NUM_ENOMEM, "out of memory");
    }
    double *bc = ac + nn;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            ac[i + n * j] = a[i * n + j];
        for (int j = 0; j < nrhs; j++)
            bc[i + n * j] = b[i * nrhs + j];
    }
    lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, n, nrhs, ac, n, ipiv, bc, n);
    if (info == 0)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < nrhs; j++)
                x[i * nrhs + j] = bc[i + n * j];
    free(ac);
    free(ipiv);
    if (info > 0)
        return num_fail(err, NUM_ESINGULAR, "matrix is singular (pivot %d is zero)", (int)info);
    if (info < 0)
        return lapack_fail(err, "DGESV", (int)info);
    return NUM_OK;
}
