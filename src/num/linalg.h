/* linalg.h - dense linear algebra over LAPACKE: eigenproblems and linear solves.
 * The only module that sees LAPACK; callers get NUM_* codes and allocated messages. */
#ifndef SPLANE_NUM_LINALG_H
#define SPLANE_NUM_LINALG_H

#include <complex.h>

enum num_status {
    NUM_OK = 0,
    NUM_EINVAL,    /* bad argument: size, non-finite entry */
    NUM_ENOMEM,    /* allocation failed */
    NUM_ESINGULAR, /* matrix exactly singular */
    NUM_ENOCONV,   /* QR iteration did not converge; an integration's step bound */
    NUM_EINTR      /* the caller's cancel flag was seen (num/ode.h) */
};

/* Eigen-decomposition of a real square matrix. Vectors are stored column by column:
 * vr[k + n*j] is component k of the right eigenvector j (unit 2-norm), vl[k + n*j] of the
 * left eigenvector j, scaled so that vl_j^H vr_j = 1. Complex pairs appear consecutively,
 * the member with positive imaginary part first, as LAPACK returns them. */
struct num_eig {
    int n;                  /* order */
    double complex *lambda; /* n eigenvalues */
    double complex *vr;     /* n*n right eigenvectors, or NULL when not requested */
    double complex *vl;     /* n*n left eigenvectors, or NULL when not requested */
};

/* Eigenvalues (and, when want_vectors, right and left eigenvectors) of the n-by-n row-major
 * matrix a, which is not modified. On success fills *out (free with num_eig_free) and
 * returns NUM_OK; otherwise returns a code and, when err is not NULL, sets *err to an
 * allocated message the caller frees. */
int num_eig_solve(const double *a, int n, int want_vectors, struct num_eig *out, char **err);

/* Frees what num_eig_solve allocated; safe on a zeroed struct. */
void num_eig_free(struct num_eig *e);

/* Participation factor of state k in eigenvalue j: |vl_kj* vr_kj|, normalized so the factors
 * of one eigenvalue sum to 1 (Perez-Arriaga, Verghese & Schweppe 1982). Needs vectors. */
double num_eig_participation(const struct num_eig *e, int k, int j);

/* Generalized eigenvalues of the pencil (a, b), both n-by-n row-major and unchanged:
 * lambda_j = alpha[j]/beta[j], with beta[j] = 0 (or tiny) for infinite eigenvalues; beta is
 * scaled so that |alpha_j|^2 + beta_j^2 = 1 (the chordal form). QZ through LAPACK dggev. */
int num_gen_eig(const double *a, const double *b, int n, double complex *alpha, double *beta,
                char **err);

/* Solves A X = B for X, A n-by-n and B n-by-nrhs, both row-major; x receives X (n-by-nrhs,
 * row-major) and may alias neither input. Returns NUM_ESINGULAR for an exactly singular A. */
int num_solve(const double *a, int n, const double *b, int nrhs, double *x, char **err);

/* For the num layer's own use: sets *err (when err is not NULL) to an allocated
 * printf-formatted message and returns status. */
int num_fail(char **err, int status, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* The Fortran argument number that LAPACK last reported illegal through XERBLA (0: none
 * since the last call), and in *routine (when not NULL) the routine's name, e.g. "DGEEV".
 * Reading it clears it. */
int num_lapack_error(const char **routine);

#endif
