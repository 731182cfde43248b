/* nlsim.c - nonlinear time responses (nlsim.h): the rigid-body equations integrated segment
 * by segment between the input's switch times, output on a fixed grid; a vehicle's case set
 * up about its trim and reported in its linearized axis model's states. */
#include "config.h"

#include "core/nlsim.h"
#include "base/err.h"
#include "base/interrupt.h"
#include "num/linalg.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NLS_MAX_POINTS 200001

struct nls_ctx {
    const struct rigid_model *rm;
    double u[RB_NU]; /* inputs of the current segment */
};

/* The right-hand side: the rigid body with the quaternion attitude (rigid_deriv_quat). */
static int rhs(double t, const double *x, double *dxdt, void *ctx)
{
    (void)t;
    struct nls_ctx *c = ctx;
    return rigid_deriv_quat(c->rm, x, c->u, dxdt, NULL);
}

/* The Euler angles e = (phi, theta, psi) of the quaternion qt nearest to prev, the previous
 * output point's: the principal angles (phi, theta, psi) or the same attitude as (phi + pi,
 * pi - theta, psi + pi), each angle moved by whole turns to within pi of prev's, whichever
 * of the two is closer to prev. Through |theta| = 90 deg the principal angles jump (phi and
 * psi by pi, theta turns back); this track goes on through it, theta past +-90 deg, and
 * past +-180 deg phi and psi go on too (the two triples have the same direction cosines,
 * Stevens & Lewis, 2nd ed., §1.3: one attitude). */
static void euler_track(const double *qt, const double *prev, double *e)
{
    double a[2][3];
    rigid_quat_to_euler(qt, &a[0][0], &a[0][1], &a[0][2]);
    a[1][0] = a[0][0] + M_PI, a[1][1] = M_PI - a[0][1], a[1][2] = a[0][2] + M_PI;
    double best = INFINITY;
    for (int b = 0; b < 2; b++) {
        double d2 = 0;
        for (int i = 0; i < 3; i++) {
            a[b][i] = prev[i] + remainder(a[b][i] - prev[i], 2 * M_PI);
            d2 += (a[b][i] - prev[i]) * (a[b][i] - prev[i]);
        }
        if (d2 < best) {
            best = d2;
            memcpy(e, a[b], sizeof a[b]);
        }
    }
}

/* theta' = q cos(phi) - r sin(phi) (Stevens & Lewis §1.3), of either Euler triple. */
static double theta_rate(const double *x)
{
    return x[RB_Q] * cos(x[RB_PHI]) - x[RB_R] * sin(x[RB_PHI]);
}

/* Adds a pass of the vertical to res (the first NLS_MAX_VERT are kept, all counted). */
static void vertical_add(struct nlsim_result *res, double t, int up, double miss)
{
    if (res->nvert < NLS_MAX_VERT)
        res->vert[res->nvert] = (struct nlsim_vertical){t, up, miss};
    res->nvert++;
}

/* Records where theta of the continuous track passes an odd multiple of 90 deg between the
 * output points xa at ta and xb at tb: the time from the cubic Hermite interpolant of theta
 * and its rate at both ends (its error of 4th order in tb - ta), found by bisection. */
static void vertical_between(struct nlsim_result *res, double ta, const double *xa, double tb,
                             const double *xb)
{
    double th0 = xa[RB_THETA], th1 = xb[RB_THETA];
    double n0 = floor((th0 - M_PI / 2) / M_PI), n1 = floor((th1 - M_PI / 2) / M_PI);
    if (n0 == n1 || !isfinite(n0) || !isfinite(n1))
        return;
    double h = tb - ta, d0 = theta_rate(xa) * h, d1 = theta_rate(xb) * h;
    int dir = n1 > n0 ? 1 : -1;
    for (double n = n0; n != n1; n += dir) {
        double lev = M_PI / 2 + (dir > 0 ? n + 1 : n) * M_PI; /* the level passed */
        double lo = 0, hi = 1;
        for (int it = 0; it < 60; it++) {
            double sm = 0.5 * (lo + hi), s2 = sm * sm, s3 = s2 * sm;
            double th = (2 * s3 - 3 * s2 + 1) * th0 + (s3 - 2 * s2 + sm) * d0 +
                        (-2 * s3 + 3 * s2) * th1 + (s3 - s2) * d1;
            if ((th - lev) * dir < 0)
                lo = sm;
            else
                hi = sm;
        }
        /* +90 deg (nose up) at lev = 90 deg + 360 deg k, else -90 deg (nose down) */
        vertical_add(res, ta + 0.5 * (lo + hi) * h,
                     fabs(remainder(lev - M_PI / 2, 2 * M_PI)) < 1 ? 1 : -1, 0);
    }
}

/* The angle from theta to the nearest odd multiple of 90 deg (the nose's angle from the
 * vertical), rad. */
static double off_vertical(double theta)
{
    return fabs(remainder(theta - M_PI / 2, M_PI));
}

/* Whether the output point i is where the nose comes nearest the vertical without passing
 * it, within `within` (rad): a local minimum of off_vertical over points i-1, i, i+1 (no
 * pass between them); then 1 with *v at the vertex of the parabola through the three, else
 * 0. */
static int vertical_near(const struct nlsim_result *res, int i, double within,
                         struct nlsim_vertical *v)
{
    const double *x = res->x + (size_t)i * RB_NX;
    double d[3], th[3];
    for (int j = 0; j < 3; j++) {
        th[j] = x[(j - 1) * RB_NX + RB_THETA];
        d[j] = off_vertical(th[j]);
    }
    double n0 = floor((th[0] - M_PI / 2) / M_PI);
    if (!(d[1] < within) || !(d[1] < d[0]) || !(d[1] <= d[2]) ||
        floor((th[1] - M_PI / 2) / M_PI) != n0 || floor((th[2] - M_PI / 2) / M_PI) != n0)
        return 0;
    double h = res->dt, den = d[0] - 2 * d[1] + d[2], s = 0, m = d[1];
    if (den > 0) {
        s = 0.5 * (d[0] - d[2]) / den; /* in (-1/2, 1/2) */
        m = fmax(0, fmin(d[1], d[1] - 0.25 * (d[0] - d[2]) * s));
    }
    /* nose up when theta is nearer 90 deg + 360 deg k */
    v->up = fabs(remainder(th[1] - M_PI / 2, 2 * M_PI)) < M_PI / 2 ? 1 : -1;
    v->t = res->t[i] + s * h;
    v->miss = m;
    return 1;
}

/* num_ode_solve of rhs from (t0, x0) to the nout times tout, under one bound for the whole
 * response: *total counts the accepted steps of every integration of one nlsim_run (the
 * segments of a history, the refinements of the attitude's track), and each integration
 * may take only what is left of NUM_ODE_MAX_TOTAL, so a response too stiff to integrate
 * stops at about that many steps in all, whatever its segments ("too stiff: more than N
 * steps"). Returns num_ode_solve's code, with *why. */
static int nls_solve(struct nls_ctx *c, const struct num_ode_opts *opt, double t0,
                     const double *x0, const double *tout, int nout, double *xout, long *total,
                     char **why)
{
    struct num_ode_opts o = *opt;
    long left = NUM_ODE_MAX_TOTAL - *total;
    o.max_total = left > 1 ? left : 1;
    long st = 0;
    int rc = num_ode_solve(rhs, c, RQ_NX, t0, x0, tout, nout, xout, &o, &st, why);
    *total += st;
    const char *at = *why ? strstr(*why, "(at t = ") : NULL;
    if (rc == NUM_ENOCONV && at && strncmp(*why, "too stiff", 9) == 0) {
        char *msg = NULL;
        err_set(&msg, "too stiff: more than %ld steps %s", NUM_ODE_MAX_TOTAL, at);
        if (msg) {
            free(*why);
            *why = msg;
        }
    }
    return rc;
}

/* The Euler angles e (not ea) of the output point (tb, xb) tracked from those ea of (ta,
 * xa) with the inputs of ctx: euler_track, and where phi or psi move by more than 45 deg
 * from ta to tb, or theta passes +-90 deg, the interval halved (the state at its middle
 * integrated from xa) and each half tracked so: a fast swing of phi and psi near the
 * vertical is followed whatever the output interval, and only a jump that stays down to an
 * interval of hmin (the nose through the vertical itself) turns the track to the other
 * triple. The steps taken are added to *steps. Returns 0, or -1 with *why. */
static int track_refine(struct nls_ctx *c, const struct num_ode_opts *opt, double ta,
                        const double *xa, const double *ea, double tb, const double *xb,
                        double *e, double hmin, long *steps, char **why)
{
    euler_track(xb + RQ_Q0, ea, e);
    int pass = floor((e[1] - M_PI / 2) / M_PI) != floor((ea[1] - M_PI / 2) / M_PI);
    if ((!pass && fmax(fabs(e[0] - ea[0]), fabs(e[2] - ea[2])) <= M_PI / 4) ||
        tb - ta < hmin)
        return 0;
    double tm = 0.5 * (ta + tb), xm[RQ_NX], em[3];
    int rc = nls_solve(c, opt, ta, xa, &tm, 1, xm, steps, why);
    if (rc || track_refine(c, opt, ta, xa, ea, tm, xm, em, hmin, steps, why) ||
        track_refine(c, opt, tm, xm, em, tb, xb, e, hmin, steps, why))
        return -1;
    return 0;
}

void nlsim_free(struct nlsim_result *res)
{
    free(res->t);
    free(res->x);
    memset(res, 0, sizeof *res);
}

/* The inputs u of a segment of the history whose amplitude is a: u0 moved by a along the
 * spec's direction du (dir) or on its one input. */
static void seg_inputs(const struct nlsim_spec *sp, const double *u0, int dir, double a,
                       double *u)
{
    memcpy(u, u0, sizeof(double) * RB_NU);
    for (int j = 0; j < RB_NU && sp->kind != NLS_FREE && dir; j++)
        u[j] += a * sp->du[j];
    if (sp->kind != NLS_FREE && !dir)
        u[sp->input] += a;
}

/* 90 deg - |theta| at t, integrated from (ta, xa) with the inputs of c, into *f; the steps
 * taken added to *steps. Returns 0, or -1 with *why. */
static int off_vertical_at(struct nls_ctx *c, const struct num_ode_opts *opt, double ta,
                           const double *xa, double t, double *f, long *steps, char **why)
{
    double x[RQ_NX], ph, th, ps;
    if (nls_solve(c, opt, ta, xa, &t, 1, x, steps, why))
        return -1;
    rigid_quat_to_euler(x + RQ_Q0, &ph, &th, &ps);
    *f = M_PI / 2 - fabs(th);
    return 0;
}

/* The nearest approach of the nose to the vertical on [ta, tb], integrated from (ta, xa)
 * with the inputs of c: the minimum of 90 deg - |theta| by golden-section search (it has
 * one minimum there), its time *tm and angle *dm to 1e-6 of tb - ta; the steps taken added
 * to *steps. Returns 0, or -1 with *why. */
static int near_refine(struct nls_ctx *c, const struct num_ode_opts *opt, double ta,
                       const double *xa, double tb, double *tm, double *dm, long *steps,
                       char **why)
{
    const double gr = 0.5 * (sqrt(5.0) - 1);
    double a = ta, b = tb, t1 = b - gr * (b - a), t2 = a + gr * (b - a), f1, f2;
    if (off_vertical_at(c, opt, ta, xa, t1, &f1, steps, why) ||
        off_vertical_at(c, opt, ta, xa, t2, &f2, steps, why))
        return -1;
    for (int it = 0; it < 40 && b - a > 1e-6 * (tb - ta); it++) {
        if (f1 < f2) { /* the minimum in [a, t2] */
            b = t2, t2 = t1, f2 = f1;
            t1 = b - gr * (b - a);
            if (off_vertical_at(c, opt, ta, xa, t1, &f1, steps, why))
                return -1;
        } else {
            a = t1, t1 = t2, f1 = f2;
            t2 = a + gr * (b - a);
            if (off_vertical_at(c, opt, ta, xa, t2, &f2, steps, why))
                return -1;
        }
    }
    *tm = f1 < f2 ? t1 : t2;
    *dm = fmin(f1, f2);
    return 0;
}

int nlsim_run(const struct rigid_model *rm, const double *x0, const double *u0,
              const struct nlsim_spec *sp, struct nlsim_result *res, char **err)
{
    memset(res, 0, sizeof *res);
    if (!(sp->tmax > 0) || !(sp->dt > 0) || !isfinite(sp->tmax) || sp->dt > sp->tmax)
        return err_set(err, "nonlinear sim: need 0 < dt <= tmax (got dt %g, tmax %g)", sp->dt,
                       sp->tmax);
    double steps = floor(sp->tmax / sp->dt + 1e-9);
    if (steps + 1 > NLS_MAX_POINTS)
        return err_set(err, "nonlinear sim: too many time points (%.10g; at most %d)", steps + 1,
                       NLS_MAX_POINTS);
    int dir = 0; /* the history moves the inputs along sp->du */
    for (int j = 0; j < RB_NU; j++)
        dir |= sp->du[j] != 0;
    if (sp->kind != NLS_FREE &&
        ((!dir && (sp->input < 0 || sp->input >= RB_NU)) || !isfinite(sp->amp)))
        return err_set(err, "nonlinear sim: bad input");
    if (sp->kind == NLS_DOUBLET && !(sp->width > 0))
        return err_set(err, "nonlinear sim: doublet width must be positive");
    int npts = (int)steps + 1;
    res->t = malloc(sizeof(double) * (size_t)npts);
    res->x = malloc(sizeof(double) * (size_t)npts * RB_NX);
    if (!res->t || !res->x) {
        nlsim_free(res);
        return err_set(err, "out of memory");
    }
    res->npts = npts;
    res->dt = sp->dt;
    for (int k = 0; k < npts; k++)
        res->t[k] = k * sp->dt;
    /* segments: [0, w), [w, 2w), [2w, tmax] for a doublet, else one */
    double sw[3] = {sp->tmax, sp->tmax, sp->tmax}, amp[3] = {sp->amp, 0, 0};
    int nseg = 1;
    if (sp->kind == NLS_DOUBLET) {
        sw[0] = fmin(sp->width, sp->tmax), sw[1] = fmin(2 * sp->width, sp->tmax);
        amp[0] = sp->amp, amp[1] = -sp->amp, amp[2] = 0;
        nseg = 3;
    } else if (sp->kind == NLS_FREE) {
        amp[0] = 0;
    }
    struct num_ode_opts opt = {sp->method, sp->rtol > 0 ? sp->rtol : 1e-9,
                               sp->atol > 0 ? sp->atol : 1e-9, 0, 0, 0, &core_interrupt};
    struct nls_ctx c = {.rm = rm};
    /* the attitude integrated as a quaternion (rigid_deriv_quat): xq the integrator's
     * state, xo its state at the output points (turned into Euler angles at the end) */
    double *xo = malloc(sizeof(double) * (size_t)npts * RQ_NX);
    if (!xo) {
        nlsim_free(res);
        return err_set(err, "out of memory");
    }
    for (int i = 0; i < RB_NX; i++)
        res->x[i] = x0[i] + sp->dx0[i];
    rigid_state_to_quat(res->x, xo);
    double xq[RQ_NX], xe[RQ_NX], ecur[3], esw[3], hmin = 1e-7 * sp->dt;
    memcpy(xq, xo, sizeof xq);
    memcpy(ecur, res->x + RB_PHI, sizeof ecur);
    int k = 1; /* next output point */
    double t = 0;
    char *why = NULL;
    for (int s = 0; s < nseg && k < npts; s++) {
        if (!(sw[s] > t))
            continue;
        seg_inputs(sp, u0, dir, amp[s], c.u);
        /* output points inside (t, sw[s]] and the segment's end */
        int k1 = k;
        while (k1 < npts && res->t[k1] <= sw[s] * (1 + 1e-12))
            k1++;
        int nout = k1 - k;
        if (nout > 0 && nls_solve(&c, &opt, t, xq, res->t + k, nout, xo + (size_t)k * RQ_NX,
                                  &res->steps, &why))
            goto fail;
        /* the output points as rigid.h's states, the Euler angles tracked (track_refine)
         * from the segment's start on */
        double ta = t;
        for (int i = k; i < k1; i++) {
            const double *xi = xo + (size_t)i * RQ_NX;
            double *yi = res->x + (size_t)i * RB_NX;
            if (track_refine(&c, &opt, ta, xq, ecur, res->t[i], xi, yi + RB_PHI, hmin,
                             &res->steps, &why))
                goto fail;
            memcpy(ecur, yi + RB_PHI, sizeof ecur);
            rigid_state_from_quat(xi, yi);
            memcpy(yi + RB_PHI, ecur, sizeof ecur);
            memcpy(xq, xi, sizeof xq);
            ta = res->t[i];
        }
        double tend = nout > 0 ? res->t[k1 - 1] : t;
        memcpy(xe, xq, sizeof xe);
        if (tend < sw[s] && s + 1 < nseg) { /* carry on to the switch time itself */
            if (nls_solve(&c, &opt, tend, xq, &sw[s], 1, xe, &res->steps, &why) ||
                track_refine(&c, &opt, tend, xq, ecur, sw[s], xe, esw, hmin, &res->steps,
                             &why))
                goto fail;
            memcpy(ecur, esw, sizeof ecur);
            tend = sw[s];
        }
        memcpy(xq, xe, sizeof xq);
        t = tend;
        k = k1;
    }
    /* the passes of the vertical and the near misses, from the continuous track; a near
     * miss inside one segment of the history found again between its neighbours
     * (near_refine), so that its time and angle do not depend on dt */
    for (int i = 1; i < npts; i++) {
        const double *xi = res->x + (size_t)i * RB_NX;
        vertical_between(res, res->t[i - 1], xi - RB_NX, res->t[i], xi);
        struct nlsim_vertical v;
        /* a candidate: within 5 deg, or as far as the nose moves in half a dt beyond */
        if (i + 1 >= npts ||
            !vertical_near(res, i, NLS_NEAR_VERT + 0.5 * fabs(theta_rate(xi)) * sp->dt, &v))
            continue;
        int s = 0; /* the segment of t[i-1] .. t[i+1], if one */
        while (s + 1 < nseg && res->t[i - 1] >= sw[s])
            s++;
        if (res->t[i + 1] <= sw[s] * (1 + 1e-12)) {
            seg_inputs(sp, u0, dir, amp[s], c.u);
            if (near_refine(&c, &opt, res->t[i - 1], xo + (size_t)(i - 1) * RQ_NX,
                            res->t[i + 1], &v.t, &v.miss, &res->steps, &why))
                goto fail;
        }
        if (v.miss < NLS_NEAR_VERT)
            vertical_add(res, v.t, v.up, v.miss);
    }
    free(xo);
    return 0;
fail:
    free(xo);
    nlsim_free(res);
    int r = err_set(err, "nonlinear sim: %s", why ? why : "integration failed");
    free(why);
    return r;
}

int nlsim_gust(const double *x0, double alpha, const char *name, double *wind)
{
    static const char *const names[6] = {"u_w", "v_w", "w_w", "w_n", "w_e", "w_d"};
    int k = -1;
    for (int i = 0; i < 6; i++)
        if (strcmp(name, names[i]) == 0)
            k = i;
    if (k < 0)
        return -1;
    wind[0] = wind[1] = wind[2] = 0;
    if (k >= 3) {
        wind[k - 3] = 1;
        return 0;
    }
    /* stability -> body axes, a rotation by alpha about y (Etkin & Reid §4.4):
     * x_b = cos(a) x_s - sin(a) z_s, z_b = sin(a) x_s + cos(a) z_s */
    double ca = cos(alpha), sa = sin(alpha);
    double wb[3] = {k == 0 ? ca : k == 2 ? -sa : 0, k == 1, k == 0 ? sa : k == 2 ? ca : 0};
    /* body -> earth: the transpose of rigid.c's earth -> body direction cosines of the
     * 3-2-1 Euler angles (Stevens & Lewis §1.3) */
    double sph, cph, sth, cth, sps, cps;
    sincos(x0[RB_PHI], &sph, &cph);
    sincos(x0[RB_THETA], &sth, &cth);
    sincos(x0[RB_PSI], &sps, &cps);
    const double C[3][3] = {
        {cth * cps, cth * sps, -sth},
        {sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth},
        {cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth},
    };
    for (int i = 0; i < 3; i++)
        wind[i] = C[0][i] * wb[0] + C[1][i] * wb[1] + C[2][i] * wb[2];
    return 0;
}

/* ---- a nonlinear response of a vehicle (nlsim_case) ------------------------------------ */

/* nc->gm: the axis model (nlsim_axis_model) with the winds as inputs after its controls,
 * the wind a field fixed in space whose components along the trim's axes enter as core/sim.h
 * defines the linear models' gusts: a gust u_w, v_w, w_w the model has a state u, beta or w
 * for as -A[:, j] g (-A[:, beta] g/V), an earth-axis wind w_n, w_e, w_d with a component
 * along the model's axes as those columns combined by its stability-axis components
 * (nlsim_gust; doc/theory.md §7). */
static void wind_model(struct nlsim_case *nc)
{
    static const char *const w[6] = {"u_w", "v_w", "w_w", "w_n", "w_e", "w_d"};
    /* lon with the engine power state when the engine has a lag */
    const struct model *mo = nlsim_axis_model(nc);
    double e[3][3], col[6][MODEL_MAX_N];
    for (int k = 0; k < 3; k++)
        nlsim_gust(nc->tr.x, nc->tr.alpha, w[k], e[k]);
    int nw = 0;
    const char *name[6];
    for (int k = 0; k < 6 && mo->m + nw < MODEL_MAX_M; k++) {
        int any = 0;
        for (int i = 0; i < mo->n; i++)
            col[nw][i] = 0;
        for (int i = 0; i < 3; i++) {
            /* the stability-axis component i of wind k: 1 or 0 for a gust, else the earth
             * component of the unit gust i (the rotation is orthonormal) */
            double sc = k < 3 ? (i == k) : e[i][k - 3];
            int per_v, j = sim_gust_state(mo, w[i], &per_v);
            if (j < 0 || fabs(sc) < 1e-12)
                continue;
            any = 1;
            for (int r = 0; r < mo->n; r++)
                col[nw][r] -= MODEL_A(mo, r, j) * sc / (per_v ? nc->V : 1);
        }
        if (any)
            name[nw++] = w[k];
    }
    struct model *g = &nc->gm;
    *g = *mo;
    g->m = mo->m + nw;
    for (int r = 0; r < mo->n; r++) {
        for (int k = 0; k < mo->m; k++)
            MODEL_B(g, r, k) = MODEL_B(mo, r, k);
        for (int k = 0; k < nw; k++)
            MODEL_B(g, r, mo->m + k) = col[k][r];
    }
    for (int k = 0; k < nw; k++)
        snprintf(g->input[mo->m + k], MODEL_LABEL_MAX, "%s", name[k]);
}

/* The stability-axis roll and yaw angles of the Euler-angle perturbations (phi, psi) at the
 * trim: the rotation-vector map of linearize.c (Etkin & Reid §4.4, §4.7). */
static void case_axes(struct nlsim_case *nc)
{
    double al = nc->tr.alpha, th = nc->tr.x[RB_THETA], g0 = th - al;
    double c = cos(al), s = sin(al), st = sin(th), ct = cos(th), cg = cos(g0), sg = sin(g0);
    double ex[2] = {c, -c * st + s * ct}, ez[2] = {-s, s * st + c * ct};
    nc->ca = c, nc->sa = s;
    nc->V = nc->tr.air.V;
    nc->psis[0] = ez[0] / cg, nc->psis[1] = ez[1] / cg;
    nc->phis[0] = ex[0] + sg * nc->psis[0], nc->phis[1] = ex[1] + sg * nc->psis[1];
}

/* The perturbations from the trim, in the stability-axis model's states, of the absolute
 * rigid-body state x: lat [r_s beta p_s phi_s] with beta = asin(v/V) the sideslip, lon
 * [u_s w_s q theta] with u_s, w_s the velocity along and normal to the trim's stability x
 * axis less the trim's (Etkin & Reid §4.7). */
static void case_perturb(const struct nlsim_case *nc, const double *x, double *y)
{
    double c = nc->ca, s = nc->sa;
    if (nc->full) { /* absolute: nlsim_case_run subtracts the trim's trajectory */
        memcpy(y, x, sizeof(double) * (size_t)nc->mo->n); /* 12, or 13 with pow */
    } else if (nc->lat) {
        double V = sqrt(x[RB_U] * x[RB_U] + x[RB_V] * x[RB_V] + x[RB_W] * x[RB_W]);
        y[0] = -s * x[RB_P] + c * x[RB_R];
        y[1] = V > 0 ? asin(x[RB_V] / V) : NAN;
        y[2] = c * x[RB_P] + s * x[RB_R];
        y[3] = nc->phis[0] * x[RB_PHI] + nc->phis[1] * x[RB_PSI];
    } else {
        y[0] = c * x[RB_U] + s * x[RB_W] - nc->V;
        y[1] = -s * x[RB_U] + c * x[RB_W];
        y[2] = x[RB_Q];
        y[3] = x[RB_THETA] - nc->tr.x[RB_THETA];
        if (nc->mo->n > 4) /* the engine power of a model with a power lag */
            y[4] = x[RB_POW] - nc->tr.x[RB_POW];
    }
}

/* The body-axis initial perturbation dx of the spec's initial conditions (stability-axis
 * states): a sideslip beta turns the trim's velocity by beta at constant airspeed and angle
 * of attack; the rest as the inverse of case_perturb. */
static void case_initial(const struct nlsim_case *nc, double *dx)
{
    double y[5] = {0, 0, 0, 0, 0}, c = nc->ca, s = nc->sa;
    for (int i = 0; i < nc->sp.nx0 && !nc->full; i++)
        y[model_state(nc->mo, nc->sp.x0_name[i])] = nc->sp.x0[i];
    const double *x0 = nc->tr.x;
    memset(dx, 0, sizeof(double) * RB_NX);
    if (nc->full) { /* full12's states are the rigid body's */
        for (int i = 0; i < nc->sp.nx0; i++)
            dx[model_state(nc->mo, nc->sp.x0_name[i])] = nc->sp.x0[i];
    } else if (nc->lat) {
        double us = nc->V * cos(y[1]);
        dx[RB_U] = c * us - x0[RB_U];
        dx[RB_W] = s * us - x0[RB_W];
        dx[RB_V] = nc->V * sin(y[1]);
        dx[RB_P] = c * y[2] - s * y[0];
        dx[RB_R] = s * y[2] + c * y[0];
        /* [phis; psis] (phi, psi) = (phi_s, 0) */
        double det = nc->phis[0] * nc->psis[1] - nc->phis[1] * nc->psis[0];
        dx[RB_PHI] = y[3] * nc->psis[1] / det;
        dx[RB_PSI] = -y[3] * nc->psis[0] / det;
    } else {
        double us = nc->V + y[0], ws = y[1];
        dx[RB_U] = c * us - s * ws - x0[RB_U];
        dx[RB_W] = s * us + c * ws - x0[RB_W];
        dx[RB_Q] = y[2];
        dx[RB_THETA] = y[3];
        dx[RB_POW] = y[4];
    }
}

const struct model *nlsim_axis_model(const struct nlsim_case *nc)
{
    return nc->lat ? &nc->lin.lat : nc->lin.lonp.n ? &nc->lin.lonp : &nc->lin.lon;
}

int nlsim_case_init(struct nlsim_case *nc, const struct vehicle *v, int lat, char **err)
{
    nc->lat = lat;
    /* the vehicle's flight condition ([trim]; doc/theory.md §7) */
    lin_condition(v, &nc->ts, &nc->turn, &nc->beta);
    if (vehicle_get(v, P_TYPE) == VT_STATESPACE)
        return err_set(err, "%s is given as state-space matrices: it has no nonlinear model "
                            "(that needs [longitudinal.coefficients] or [table.*] sections)",
                       v->name);
    if (vehicle_get(v, P_TYPE) == VT_UNDERWATER)
        return err_set(err, "%s is an underwater vehicle: it has no nonlinear model (the "
                            "rigid body with aerodynamics is for aircraft)",
                       v->name);
    char *e = NULL;
    if (rigid_from_vehicle(v, &nc->rm, &e)) {
        err_set(err, "%s has no nonlinear model: %s", v->name, e ? e : "out of memory");
        free(e);
        return -1;
    }
    if (trim_solve(&nc->rm,
                   &(struct trim_request){.at = nc->ts, .turn = nc->turn, .beta = nc->beta},
                   &nc->tr, &e)) {
        err_set(err, "%s: no trim at its flight condition, so no nonlinear response: %s",
                v->name, e ? e : "out of memory");
        free(e);
        return -1;
    }
    if (linearize(&nc->rm, nc->tr.x, nc->tr.u, &nc->lin, err))
        return -1;
    case_axes(nc);
    nc->full = !nc->lin.symmetric;
    if (nc->full) {
        nc->mo = &nc->lin.full12;
    } else {
        wind_model(nc);
        nc->mo = &nc->gm;
    }
    return 0;
}

int nlsim_case_defaults(struct nlsim_case *nc, char **err)
{
    if (modes_identify(nc->mo, &nc->ms, err))
        return -1;
    sim_defaults(&nc->ms, &nc->sp.tmax, &nc->sp.dt);
    return 0;
}

/* nlsim_case_run (nlsim.h): the response integrated from the trim, its perturbations from
 * the trim (from the trim's own trajectory, integrated alike, where the axes couple). */
int nlsim_case_run(struct nlsim_case *nc, struct sim_result *out, char **err)
{
    struct nlsim_spec ns = {.method = NUM_ODE_DOPRI5, .tmax = nc->sp.tmax, .dt = nc->sp.dt,
                            .kind = NLS_FREE};
    memset(out, 0, sizeof *out);
    if (nc->sp.kind == SIM_INITIAL) {
        case_initial(nc, ns.dx0);
    } else {
        int in = -1;
        for (int j = 0; j < RB_NU; j++)
            if (strcmp(rigid_input_names[j], nc->sp.input) == 0)
                in = j;
        /* the direction the input moves the rigid body's inputs in: one control, or the
         * earth-axis wind of a gust (nlsim_gust) */
        double dir[RB_NU] = {0}, w[3];
        if (nlsim_gust(nc->tr.x, nc->tr.alpha, nc->sp.input, w) == 0) { /* a wind */
            memcpy(dir + RB_WN, w, sizeof w);
            memcpy(ns.du, dir, sizeof dir);
        } else if (in >= 0) {
            dir[in] = 1;
        } else {
            return err_set(err, "nonlinear sim: no input '%s'", nc->sp.input);
        }
        ns.input = in;
        ns.amp = nc->sp.amp;
        ns.width = nc->sp.width;
        if (nc->sp.kind == SIM_STEP) {
            ns.kind = NLS_STEP;
        } else if (nc->sp.kind == SIM_DOUBLET) {
            ns.kind = NLS_DOUBLET;
        } else {
            double up[RB_NU], um[RB_NU], fp[RB_NX], fm[RB_NX];
            double h = 1e-6 * fmax(1, in >= 0 ? fabs(nc->tr.u[in]) : 0);
            for (int j = 0; j < RB_NU; j++)
                up[j] = nc->tr.u[j] + h * dir[j], um[j] = nc->tr.u[j] - h * dir[j];
            if (rigid_deriv(&nc->rm, nc->tr.x, up, fp, NULL) ||
                rigid_deriv(&nc->rm, nc->tr.x, um, fm, NULL))
                return err_set(err, "nonlinear sim: the model cannot be evaluated at the trim");
            for (int j = 0; j < RB_NX; j++)
                ns.dx0[j] = (fp[j] - fm[j]) / (2 * h) * nc->sp.amp;
        }
    }
    struct nlsim_result r;
    char *e = NULL;
    if (nlsim_run(&nc->rm, nc->tr.x, nc->tr.u, &ns, &r, &e)) {
        /* the integrator stalls where the vehicle departs: the angle of attack through
         * +-180 deg (the tables jump there), the airspeed lost; a signal stops it as any
         * command */
        if (e && strcmp(e, "nonlinear sim: interrupted") == 0)
            err_set(err, "interrupted");
        else
            err_set(err, "%s%s", e ? e : "out of memory",
                    e && strstr(e, "steps before") ? " (the vehicle has departed from the "
                                                     "trim's neighbourhood: lower tmax)"
                                                   : "");
        free(e);
        return -1;
    }
    nc->nvert = r.nvert;
    memcpy(nc->vert, r.vert, sizeof r.vert);
    /* with the wings not level the perturbations are from the trim's own trajectory (in a
     * turn psi, xN, yE move), integrated alike from the trim */
    struct nlsim_result r0 = {0};
    struct nlsim_spec n0 = {.method = ns.method, .tmax = ns.tmax, .dt = ns.dt, .kind = NLS_FREE};
    if (nc->full && nlsim_run(&nc->rm, nc->tr.x, nc->tr.u, &n0, &r0, err)) {
        nlsim_free(&r);
        return -1;
    }
    int n = nc->mo->n;
    out->n = n;
    out->npts = r.npts;
    out->dt = r.dt;
    out->t = r.t;
    out->x = malloc(sizeof(double) * (size_t)n * (size_t)r.npts);
    r.t = NULL;
    if (!out->x) {
        nlsim_free(&r);
        nlsim_free(&r0);
        sim_free(out);
        return err_set(err, "out of memory");
    }
    for (int k = 0; k < r.npts; k++) {
        double *y = out->x + (size_t)k * (size_t)n;
        case_perturb(nc, r.x + (size_t)k * RB_NX, y);
        if (nc->full) { /* less the trim's; xN, yE along and across its heading (linearize.c) */
            const double *x0 = r0.x + (size_t)k * RB_NX;
            for (int j = 0; j < n; j++)
                y[j] -= x0[j];
            double cp = cos(x0[RB_PSI]), sp = sin(x0[RB_PSI]), dn = y[RB_XN], de = y[RB_YE];
            y[RB_XN] = cp * dn + sp * de;
            y[RB_YE] = -sp * dn + cp * de;
        }
    }
    nlsim_free(&r);
    nlsim_free(&r0);
    return 0;
}
