/* trim.c - steady flight (trim.h): straight flight from three equations in three unknowns,
 * the coordinated turn and the steady sideslip from the six force and moment equations
 * (one set of constraints, six_state), GSL hybrids; trim_solve picks which. Stevens & Lewis
 * §3.6 (steady-state flight; trim as minimization of the accelerations); the seed,
 * "Nominal and Actual Flight Paths". */
#include "config.h"

#include "core/trim.h"
#include "base/err.h"
#include "num/linalg.h"
#include "num/root.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct trim_ctx {
    const struct rigid_model *rm;
    const struct trim_spec *sp;
    double W;          /* weight m g: the thrust unknown is dT/W */
    double x[RB_NX], u[RB_NU], xd[RB_NX];
    struct rigid_air air;
};

static int trim_eqs(const double *z, double *f, void *ctx);

/* The state and inputs of the unknowns z = [alpha, dE, dT/W]: u = V cos(alpha),
 * w = V sin(alpha), theta = alpha + gamma (wings level, beta = 0; Stevens & Lewis §3.6). */
static void trim_state(struct trim_ctx *c, const double *z)
{
    memset(c->x, 0, sizeof c->x);
    memset(c->u, 0, sizeof c->u);
    c->x[RB_U] = c->sp->V * cos(z[0]);
    c->x[RB_W] = c->sp->V * sin(z[0]);
    c->x[RB_THETA] = z[0] + c->sp->gamma;
    c->x[RB_H] = c->sp->h;
    c->u[RB_DE] = z[1];
    c->u[RB_DT] = c->rm->engine ? z[2] : z[2] * c->W; /* throttle, or thrust/W */
    rigid_power_settle(c->rm, c->x, c->u); /* pow = TGEAR(throttle): pow' = 0 */
}

/* A first guess of a tabulated model (no lift-curve slope to invert): alpha where the
 * normal acceleration w' changes sign, from -10 to 50 deg by 0.5 deg with the elevator
 * neutral, then the elevator where q' does, from -25 to 25 deg (Stevens & Lewis §3.6 trim
 * from a scan of the tables' range). Leaves z as it was where no sign change is found. */
static void tab_guess(struct trim_ctx *c, double *z)
{
    const double D2R = M_PI / 180;
    double f[3], prev = NAN, w[3] = {0, 0, z[2]};
    for (double a = -10; a <= 50; a += 0.5) {
        w[0] = a * D2R;
        if (trim_eqs(w, f, c))
            continue;
        if (f[1] < 0 && prev > 0) {
            z[0] = w[0];
            break;
        }
        prev = f[1];
    }
    w[0] = z[0], prev = NAN;
    for (double e = -25; e <= 25; e += 0.5) {
        w[1] = e * D2R;
        if (trim_eqs(w, f, c))
            continue;
        if (!isnan(prev) && (f[2] > 0) != (prev > 0)) {
            z[1] = w[1];
            break;
        }
        prev = f[2];
    }
}

/* The straight trim of a coefficient build-up (rigid.c) but for one equation in alpha:
 * steady, q = 0 and alphadot = 0, so Cm = 0 gives dE(alpha) = -(Cma (alpha - alpha0) + Cmu
 * dV)/CmdE, the body-z equation w' = 0 reads qbar S (CL cos(alpha) + CD sin(alpha)) =
 * W cos(alpha + gamma), solved for alpha by Newton steps (a difference slope) from z[0], and
 * the body-x equation u' = 0 gives the thrust along x, T = W sin(alpha + gamma) + qbar S (CD
 * cos(alpha) - CL sin(alpha)) (Stevens & Lewis §3.6; Etkin & Reid §4.7 for the axes). At the
 * reference condition, W = qbar S (CL0 + CD0 tan(alpha0)), that is alpha = alpha0, dE = 0,
 * T cos(alpha0) = qbar S CD0: the root itself. z = [alpha, dE, T/W] where the steps converge
 * within |alpha| < 80 deg, else as it was. */
static void coef_guess(const struct trim_ctx *c, double qS, double *z)
{
    const struct rigid_coef *k = &c->rm->c;
    double dV = (c->sp->V - c->rm->V0) / c->rm->V0, gam = c->sp->gamma, W = c->W;
    double a = z[0], de = 0, cl = 0, cd = 0;
    for (int it = 0; it < 30; it++) {
        double g[2];
        for (int j = 0; j < 2; j++) {
            double x = a + j * 1e-7, da = x - c->rm->alpha0;
            de = k->CmdE != 0 ? -(k->Cma * da + k->Cmu * dV) / k->CmdE : 0;
            cl = k->CL0 + k->CLa * da + k->CLu * dV + k->CLdE * de;
            cd = k->CD0 + k->CDa * da + k->CDu * dV + k->CDdE * de;
            g[j] = qS * (cl * cos(x) + cd * sin(x)) - W * cos(x + gam);
        }
        double slope = (g[1] - g[0]) / 1e-7, step = g[0] / slope;
        if (!isfinite(step) || !(fabs(a - step) < 80 * M_PI / 180))
            return;
        a -= step;
        if (fabs(step) <= 1e-15 * fmax(1, fabs(a)))
            break;
        if (it == 29)
            return;
    }
    double da = a - c->rm->alpha0;
    de = k->CmdE != 0 ? -(k->Cma * da + k->Cmu * dV) / k->CmdE : 0;
    cl = k->CL0 + k->CLa * da + k->CLu * dV + k->CLdE * de;
    cd = k->CD0 + k->CDa * da + k->CDu * dV + k->CDdE * de;
    z[0] = a, z[1] = de;
    z[2] = (W * sin(a + gam) + qS * (cd * cos(a) - cl * sin(a))) / W;
}

/* Residuals scaled to comparable sizes: u'/g, w'/g, q' cbar/g. */
static int trim_eqs(const double *z, double *f, void *ctx)
{
    struct trim_ctx *c = ctx;
    if (!(fabs(z[0]) < M_PI / 2))
        return -1;
    trim_state(c, z);
    if (rigid_deriv(c->rm, c->x, c->u, c->xd, &c->air))
        return -1;
    double g = c->rm->g;
    f[0] = c->xd[RB_U] / g;
    f[1] = c->xd[RB_W] / g;
    f[2] = c->xd[RB_Q] * c->rm->cbar / g;
    return 0;
}

/* "V = 502 ft/s, h = 60000 ft, gamma = 3 deg": the condition of sp (h and gamma when not 0)
 * into buf. */
static void trim_at(const struct rigid_model *rm, const struct trim_spec *sp, char *buf,
                    size_t len)
{
    int n = snprintf(buf, len, "V = %g %s", sp->V, rm->us ? "ft/s" : "m/s");
    if (sp->h != 0 && n >= 0 && (size_t)n < len)
        n += snprintf(buf + n, len - (size_t)n, ", h = %g %s", sp->h, rm->us ? "ft" : "m");
    if (sp->gamma != 0 && n >= 0 && (size_t)n < len)
        snprintf(buf + n, len - (size_t)n, ", gamma = %g deg", sp->gamma * 180 / M_PI);
}

/* x as "8801.2" or "-14890" (4 figures, no exponent below 1e15) into buf. */
static const char *trim_force(char *buf, size_t len, double x)
{
    snprintf(buf, len, fabs(x) >= 1e4 && fabs(x) < 1e15 ? "%.0f" : "%.4g", x);
    return buf;
}

/* What a straight flight of a tabulated model at the condition `at` lacks where the solver
 * found no trim (why, its message), or found one (z, why NULL) its engine cannot fly, said
 * as *err. The lift: the thrust along body x that holds the speed, T cos(alpha) = D +
 * W sin(gamma), carries T sin(alpha) of the weight (Stevens & Lewis §3.6, the steady
 * straight flight), so the weight needs CL + (CD + W sin(gamma)/(qbar S)) tan(alpha) =
 * W cos(gamma)/(qbar S); the largest the left side reaches within the tables' alpha and dE
 * breakpoints (scanned by about 0.5 and 2.5 deg) falls short of it where no thrust can
 * help. Else, with an engine, the thrust the root needs against that of throttle 1 (or 0) at
 * its state, Mach number and altitude. Returns -1 with *err when it finds what is lacking,
 * else 0. */
static int trim_lacks(struct trim_ctx *c, const double *z, const char *at, const char *why,
                      char **err)
{
    const struct rigid_model *rm = c->rm;
    const double R2D = 180 / M_PI;
    const char *fu = rm->us ? "lbf" : "N";
    double f[3], w[3] = {0, 0, 0};
    if (!rm->tabulated || trim_eqs(w, f, c))
        return 0;
    double qS = c->air.qbar * rm->S, qbar = c->air.qbar, mach = c->air.mach;
    double sg = c->W * sin(c->sp->gamma) / qS, need = c->W * cos(c->sp->gamma) / qS;
    double alo, ahi, elo, ehi, best = -INFINITY, clb = 0, ab = 0, eb = 0;
    rigid_tab_range(rm, TV_ALPHA, &alo, &ahi);
    rigid_tab_range(rm, TV_DE, &elo, &ehi);
    if (isnan(alo) || !(ahi < 90) || !(alo > -90))
        alo = fmax(isnan(alo) ? -10 : alo, -80), ahi = fmin(isnan(ahi) ? 45 : ahi, 80);
    if (isnan(elo))
        elo = ehi = 0;
    int na = (int)ceil((ahi - alo) / 0.5), ne = (int)ceil((ehi - elo) / 2.5);
    for (int i = 0; i <= na; i++)
        for (int k = 0; k <= ne; k++) {
            w[0] = (alo + (ahi - alo) * i / (na ? na : 1)) / R2D;
            w[1] = (elo + (ehi - elo) * k / (ne ? ne : 1)) / R2D;
            if (trim_eqs(w, f, c))
                continue;
            double sup = c->air.CL + (c->air.CD + sg) * tan(w[0]);
            if (sup > best)
                best = sup, clb = c->air.CL, ab = w[0] * R2D, eb = w[1] * R2D;
        }
    char ex[160] = "";
    double hlo, hhi, mlo, mhi;
    rigid_tab_range(rm, TV_H, &hlo, &hhi);
    rigid_tab_range(rm, TV_MACH, &mlo, &mhi);
    if (!isnan(hlo) && (c->sp->h < hlo || c->sp->h > hhi))
        snprintf(ex, sizeof ex, "; h is beyond the tables' %g to %g %s: extrapolated", hlo, hhi,
                 rm->us ? "ft" : "m");
    else if (!isnan(mlo) && (mach < mlo || mach > mhi))
        snprintf(ex, sizeof ex, "; Mach %.3g is beyond the tables' %g to %g: extrapolated",
                 mach, mlo, mhi);
    if (isfinite(best) && need > best)
        return err_set(err, "no trim at %s (qbar %.4g %s): the weight needs CL %.4g, and the "
                            "most the tables give (alpha %g to %g deg, dE %g to %g deg) with "
                            "the thrust that holds the speed is %.4g (CL %.4g at alpha %.3g "
                            "deg, dE %.3g deg): the airplane lacks %.0f %% of the lift%s",
                       at, qbar, rm->us ? "lbf/ft^2" : "Pa", need, alo, ahi, elo, ehi, best,
                       clb, ab, eb, 100 * (1 - best / need), ex);
    if (why || !rm->engine || trim_eqs(z, f, c))
        return 0;
    /* the lift is there: the thrust the root needs against the engine's range */
    double T = c->air.thrust, D = c->air.CD * qbar * rm->S, a = z[0] * R2D;
    const char *beyond = a > ahi || a < alo ? ", beyond the tables" : "";
    double tl[2];
    for (int k = 0; k < 2; k++) {
        w[0] = z[0], w[1] = z[1], w[2] = k;
        if (trim_eqs(w, f, c))
            return 0;
        tl[k] = c->air.thrust;
    }
    char b[3][32];
    if (T > tl[1])
        return err_set(err, "no trim at %s (Mach %.3g): it needs %.3g times the engine's "
                            "maximum thrust: throttle 1 gives %s %s, the trim at alpha %.4g "
                            "deg%s needs %s %s against a drag of %s %s (the axial force "
                            "equation cannot be satisfied)%s",
                       at, mach, T / tl[1], trim_force(b[0], 32, tl[1]), fu, a, beyond,
                       trim_force(b[1], 32, T), fu, trim_force(b[2], 32, D), fu, ex);
    if (T < tl[0])
        return err_set(err, "no trim at %s (Mach %.3g): it needs less than the engine's idle "
                            "thrust: throttle 0 gives %s %s, the trim at alpha %.4g deg%s "
                            "needs %s %s against a drag of %s %s (the axial force equation "
                            "cannot be satisfied)%s",
                       at, mach, trim_force(b[0], 32, tl[0]), fu, a, beyond,
                       trim_force(b[1], 32, T), fu, trim_force(b[2], 32, D), fu, ex);
    return 0;
}

int trim_straight(const struct rigid_model *rm, const struct trim_spec *sp,
                  struct trim_result *out, char **err)
{
    const char *ul = rm->us ? "ft/s" : "m/s";
    if (!(sp->V > 0) || !isfinite(sp->V))
        return err_set(err, "the airspeed must be positive (got %g)", sp->V);
    if (!isfinite(sp->h) || !(fabs(sp->gamma) < M_PI / 2))
        return err_set(err, "altitude and flight-path angle must be finite, |gamma| < 90 deg");
    struct trim_ctx c = {.rm = rm, .sp = sp, .W = rm->m * rm->g};
    /* density at the altitude for the first guess */
    double z0[3] = {rm->alpha0, 0, 0};
    trim_state(&c, z0);
    if (rigid_deriv(rm, c.x, c.u, c.xd, &c.air))
        return err_set(err, "the model cannot be evaluated at V = %g %s, h = %g %s", sp->V,
                       ul, sp->h, rm->us ? "ft" : "m");
    double z[3] = {rm->alpha0, 0, rm->c.CD0 / (rm->c.CL0 > 0 ? rm->c.CL0 : 1)};
    double qS = c.air.qbar * rm->S;
    if (rm->tabulated) {
        z[0] = 0, z[1] = 0, z[2] = rm->engine ? 0.3 : 0.1;
        tab_guess(&c, z);
    } else if (rm->c.CLa != 0 && qS > 0) {
        double a = rm->alpha0 + (c.W * cos(sp->gamma) / qS - rm->c.CL0) / rm->c.CLa;
        if (fabs(a) < 1.2)
            z[0] = a;
        coef_guess(&c, qS, z);
    }
    struct num_root_report rep;
    char *why = NULL;
    int rc = num_root_solve(trim_eqs, &c, 3, z, 1e-12, 200, &rep, &why);
    if (rc == 0 && trim_eqs(z, (double[3]){0}, &c))
        rc = -1;
    static const char *const EQ[3] = {"the axial force equation (u' = 0: thrust against drag)",
                                      "the normal force equation (w' = 0: lift against weight)",
                                      "the pitching moment equation (q' = 0: elevator)"};
    if (rc == NUM_ENOMEM || (rc > 0 && !why)) { /* no memory, or none for the message */
        free(why);
        return err_set(err, "out of memory");
    }
    char at[128];
    trim_at(rm, sp, at, sizeof at);
    if (rc) {
        double f[3] = {0, 0, 0};
        int worst = 0;
        if (trim_eqs(z, f, &c) == 0)
            for (int i = 1; i < 3; i++)
                if (fabs(f[i]) > fabs(f[worst]))
                    worst = i;
        int r = trim_lacks(&c, z, at, why ? why : "solver failed", err);
        if (r == 0)
            r = err_set(err, "no trim at %s: %s could not be satisfied (%s)", at, EQ[worst],
                        why ? why : "solver failed");
        free(why);
        return r;
    }
    free(why);
    if (rm->engine && !(z[2] >= 0 && z[2] <= 1))
        return trim_lacks(&c, z, at, NULL, err) ? -1
               : err_set(err, "no trim at %s: it needs the throttle at %g, beyond the engine's "
                              "range 0 to 1 (the axial force equation cannot be satisfied)",
                         at, z[2]);
    if (!rm->engine && z[2] < 0)
        return err_set(err, "no trim at %s: it needs a negative thrust (%g of the weight)", at,
                       z[2]);
    memset(out, 0, sizeof *out);
    trim_state(&c, z);
    rigid_deriv(rm, c.x, c.u, c.xd, &c.air);
    memcpy(out->x, c.x, sizeof c.x);
    memcpy(out->u, c.u, sizeof c.u);
    memcpy(out->xdot, c.xd, sizeof c.xd);
    out->alpha = z[0];
    out->theta = c.x[RB_THETA];
    out->residual = rep.resnorm;
    out->iters = rep.iters;
    out->air = c.air;
    out->n = hypot(hypot(c.air.F[0], c.air.F[1]), c.air.F[2]) / c.W;
    return 0;
}

/* ---- the steady coordinated turn ---------------------------------------------------- */

/* The continuation of a trim of the six equations from straight flight: the solution z
 * of eqs at *param = target, reached from z0 (at *param = 0) in 1, then 4, then 16 equal
 * steps of *param, each solved by GSL's hybrid finder (num/root.h) from the last. Returns
 * 0 with z; NUM_ENOMEM (or a failure without a message) for lack of memory; else nonzero
 * with *why (allocated) and *good the last value of the parameter that trimmed. */
static int trim_continue(num_root_fn eqs, void *ctx, double *param, double target,
                         const double *z0, double *z, struct num_root_report *rep,
                         double *good, char **why)
{
    double f[6];
    int rc = -1;
    for (int N = 1; N <= 16 && rc; N *= 4) {
        memcpy(z, z0, sizeof(double) * 6);
        *good = 0;
        for (int k = 1; k <= N; k++) {
            *param = target * k / N;
            free(*why);
            *why = NULL;
            rc = num_root_solve(eqs, ctx, 6, z, 1e-12, 200, rep, why);
            if (rc == 0 && eqs(z, f, ctx))
                rc = -1;
            if (rc)
                break;
            *good = *param;
        }
        if (rc == NUM_ENOMEM || (rc > 0 && !*why))
            break;
    }
    *param = target;
    return rc;
}

/* The error of a failed continuation (trim_continue's rc, why, good) of the trim called
 * what ("coordinated turn", "steady sideslip") at the condition `at`: the equation of
 * names[] with the largest residual at the last z, and how far it trims (good, in unit
 * after R2D); or the trim z that is no flight condition (a throttle beyond 0 to 1, a
 * negative thrust). Frees why. Returns -1 with *err, or 0 when z is a flight condition. */
static int trim_verdict(int rc, char *why, double good, const char *unit, num_root_fn eqs,
                        void *ctx, const struct rigid_air *air, const double *z,
                        const struct rigid_model *rm, const char *what, const char *at,
                        const char *const *names, char **err)
{
    if (rc == NUM_ENOMEM || (rc > 0 && !why)) {
        free(why);
        return err_set(err, "out of memory");
    }
    if (rc) {
        double f[6];
        int worst = 0;
        if (eqs(z, f, ctx) == 0)
            for (int i = 1; i < 6; i++)
                if (fabs(f[i]) > fabs(f[worst]))
                    worst = i;
        char upto[64] = "";
        if (good != 0)
            snprintf(upto, sizeof upto, "; it trims up to %.4g %s", good * 180 / M_PI, unit);
        int r = err_set(err, "no %s at %s: %s could not be satisfied (%s%s)", what, at,
                        names[worst], why ? why : "solver failed", upto);
        free(why);
        return r;
    }
    free(why);
    if (rm->engine && !(z[5] >= 0 && z[5] <= 1)) {
        /* the thrust the root needs (eqs fills *air) against throttle 1's or 0's there */
        double f[6], zl[6], T;
        memcpy(zl, z, sizeof zl);
        zl[5] = z[5] > 1 ? 1 : 0;
        if (eqs(z, f, ctx) == 0 && (T = air->thrust, eqs(zl, f, ctx) == 0)) {
            char b[2][32];
            if (z[5] > 1 && T > air->thrust)
                return err_set(err, "no %s at %s (Mach %.3g): it needs %.3g times the "
                                    "engine's maximum thrust: throttle 1 gives %s %s, the "
                                    "trim at alpha %.4g deg needs %s %s (the axial force "
                                    "equation cannot be satisfied)",
                               what, at, air->mach, T / air->thrust,
                               trim_force(b[0], 32, air->thrust), rm->us ? "lbf" : "N",
                               z[0] * 180 / M_PI, trim_force(b[1], 32, T),
                               rm->us ? "lbf" : "N");
            if (z[5] < 0 && T < air->thrust)
                return err_set(err, "no %s at %s (Mach %.3g): it needs less than the engine's "
                                    "idle thrust: throttle 0 gives %s %s, the trim at alpha "
                                    "%.4g deg needs %s %s (the axial force equation cannot "
                                    "be satisfied)",
                               what, at, air->mach, trim_force(b[0], 32, air->thrust),
                               rm->us ? "lbf" : "N", z[0] * 180 / M_PI,
                               trim_force(b[1], 32, T), rm->us ? "lbf" : "N");
        }
        return err_set(err, "no %s at %s: it needs the throttle at %g, beyond the engine's "
                            "range 0 to 1 (the axial force equation cannot be satisfied)",
                       what, at, z[5]);
    }
    if (!rm->engine && z[5] < 0)
        return err_set(err, "no %s at %s: it needs a negative thrust (%g of the weight)", what,
                       at, z[5]);
    return 0;
}

/* ---- the six equations: the steady coordinated turn and the steady straight sideslip --- */

struct six_ctx {
    const struct rigid_model *rm;
    const struct trim_spec *sp;
    int turn;     /* 1: a coordinated turn, z[1] the sideslip; 0: a sideslip, z[1] the bank */
    double param; /* this step's turn rate (rad/s) or sideslip (rad) (continuation) */
    double W;     /* weight m g: the thrust unknown is dT/W */
    double x[RB_NX], u[RB_NU], xd[RB_NX];
    struct rigid_air air;
};

/* The bank of a coordinated turn at alpha al, sideslip be and flight-path angle gamma
 * (sg = sin(gamma)), from Stevens & Lewis's turn-coordination constraint (2nd ed., §3.6)
 * with G = psidot V/g,
 *   tan(phi) = G cos(beta)/cos(alpha) ((a - b^2) + b tan(alpha) sqrt(c (1 - b^2) + G^2
 *              sin^2(beta))) / (a^2 - b^2 (1 + c tan^2(alpha))),
 *   a = 1 - G tan(alpha) sin(beta), b = sin(gamma)/cos(beta), c = 1 + G^2 cos^2(beta).
 * 0 with *phi, or -1 where the constraint has no solution. */
static int coordinated_bank(double al, double be, double G, double sg, double *phi)
{
    double ta = tan(al), sb = sin(be), cb = cos(be);
    double a = 1 - G * ta * sb, b = sg / cb, cc = 1 + G * G * cb * cb;
    double rad = cc * (1 - b * b) + G * G * sb * sb, den = a * a - b * b * (1 + cc * ta * ta);
    if (!(rad >= 0) || !(den > 0))
        return -1;
    *phi = atan(G * cb / cos(al) * ((a - b * b) + b * ta * sqrt(rad)) / den);
    return 0;
}

/* The state and inputs of z (Stevens & Lewis, 2nd ed., §3.6; doc/theory.md §7): in a turn
 * z = [alpha, beta, dE, dA, dR, dT/W] at the turn rate c->param, the bank from the
 * turn-coordination constraint (coordinated_bank); in a sideslip z = [alpha, phi, dE, dA,
 * dR, dT/W] at the sideslip c->param, the body rates 0. Both: u = V cos(alpha) cos(beta),
 * v = V sin(beta), w = V sin(alpha) cos(beta); the pitch attitude from the rate-of-climb
 * constraint,
 *   tan(theta) = (a b + sin(gamma) sqrt(a^2 - sin^2(gamma) + b^2)) / (a^2 - sin^2(gamma)),
 *   a = cos(alpha) cos(beta), b = sin(phi) sin(beta) + cos(phi) sin(alpha) cos(beta);
 * in a turn the body rates of a constant psidot with phi' = theta' = 0 (the Euler-angle
 * rates of rigid.c inverted): p = -psidot sin(theta), q = psidot sin(phi) cos(theta),
 * r = psidot cos(phi) cos(theta). -1 where the constraints have no solution. */
static int six_state(struct six_ctx *c, const double *z)
{
    double al = z[0], be, phi = 0, V = c->sp->V, sg = sin(c->sp->gamma), pd = 0;
    if (c->turn) {
        be = z[1], pd = c->param;
        if (!(fabs(al) < M_PI / 2) || !(fabs(be) < M_PI / 2) ||
            coordinated_bank(al, be, pd * V / c->rm->g, sg, &phi))
            return -1;
    } else {
        be = c->param, phi = z[1];
        if (!(fabs(al) < M_PI / 2) || !(fabs(phi) < M_PI / 2) || !(fabs(be) < M_PI / 2))
            return -1;
    }
    double a2 = cos(al) * cos(be), b2 = sin(phi) * sin(be) + cos(phi) * sin(al) * cos(be);
    double rad2 = a2 * a2 - sg * sg + b2 * b2, den2 = a2 * a2 - sg * sg;
    if (!(rad2 >= 0) || !(den2 > 0))
        return -1;
    double th = atan((a2 * b2 + sg * sqrt(rad2)) / den2);
    memset(c->x, 0, sizeof c->x);
    memset(c->u, 0, sizeof c->u);
    c->x[RB_U] = V * cos(al) * cos(be);
    c->x[RB_V] = V * sin(be);
    c->x[RB_W] = V * sin(al) * cos(be);
    if (c->turn) {
        c->x[RB_P] = -pd * sin(th);
        c->x[RB_Q] = pd * sin(phi) * cos(th);
        c->x[RB_R] = pd * cos(phi) * cos(th);
    }
    c->x[RB_PHI] = phi;
    c->x[RB_THETA] = th;
    c->x[RB_H] = c->sp->h;
    c->u[RB_DE] = z[2];
    c->u[RB_DA] = z[3];
    c->u[RB_DR] = z[4];
    c->u[RB_DT] = c->rm->engine ? z[5] : z[5] * c->W;
    rigid_power_settle(c->rm, c->x, c->u); /* pow = TGEAR(throttle): pow' = 0 */
    return 0;
}

/* Residuals scaled to comparable sizes: u'/g, v'/g, w'/g, p' b/g, q' cbar/g, r' b/g. */
static int six_eqs(const double *z, double *f, void *ctx)
{
    struct six_ctx *c = ctx;
    if (six_state(c, z) || rigid_deriv(c->rm, c->x, c->u, c->xd, &c->air))
        return -1;
    double g = c->rm->g, b = c->rm->b, cb = c->rm->cbar;
    f[0] = c->xd[RB_U] / g;
    f[1] = c->xd[RB_V] / g;
    f[2] = c->xd[RB_W] / g;
    f[3] = c->xd[RB_P] * b / g;
    f[4] = c->xd[RB_Q] * cb / g;
    f[5] = c->xd[RB_R] * b / g;
    return 0;
}

static const char *const TURN_EQ[6] = {
    "the axial force equation (u' = 0: thrust against drag)",
    "the side force equation (v' = 0: the coordinated turn's side force)",
    "the normal force equation (w' = 0: lift against weight and the turn)",
    "the rolling moment equation (p' = 0: aileron)",
    "the pitching moment equation (q' = 0: elevator)",
    "the yawing moment equation (r' = 0: rudder)"};

static const char *const SLIP_EQ[6] = {
    "the axial force equation (u' = 0: thrust against drag)",
    "the side force equation (v' = 0: the bank against the sideslip's side force)",
    "the normal force equation (w' = 0: lift against weight)",
    "the rolling moment equation (p' = 0: aileron against the dihedral effect)",
    "the pitching moment equation (q' = 0: elevator)",
    "the yawing moment equation (r' = 0: rudder against the weathercock stability)"};

/* The trim of the six equations (turn 1: at the turn rate param, rad/s; 0: at the sideslip
 * param, rad), continued in param from the straight trim (trim_continue). The straight
 * trim's error is this one's, but for a turn at a rate not 0 at a sane condition, which
 * starts from alpha0 instead. Returns 0 with *out, or -1 with *err (trim_verdict). */
static int trim_six(const struct rigid_model *rm, const struct trim_spec *sp, int turn,
                    double param, struct trim_result *out, char **err)
{
    const char *ul = rm->us ? "ft/s" : "m/s";
    const double R2D = 180 / M_PI;
    struct trim_result s0;
    char *e0 = NULL;
    /* the first guess: the straight trim */
    double z0[6] = {rm->alpha0, 0, 0, 0, 0, rm->engine ? 0.3 : 0.1};
    if (trim_straight(rm, sp, &s0, &e0) == 0) {
        z0[0] = s0.alpha, z0[2] = s0.u[RB_DE];
        z0[5] = rm->engine ? s0.u[RB_DT] : s0.u[RB_DT] / (rm->m * rm->g);
    } else if (!turn || param == 0 || (e0 && strstr(e0, "out of memory")) || !(sp->V > 0) ||
               !isfinite(sp->V) || !isfinite(sp->h) || !(fabs(sp->gamma) < M_PI / 2)) {
        if (err)
            *err = e0;
        else
            free(e0);
        return -1;
    }
    free(e0);
    struct six_ctx c = {.rm = rm, .sp = sp, .turn = turn, .W = rm->m * rm->g};
    double z[6], good = 0;
    struct num_root_report rep = {0};
    char *why = NULL;
    int rc = trim_continue(six_eqs, &c, &c.param, param, z0, z, &rep, &good, &why);
    char at[96];
    snprintf(at, sizeof at, turn ? "V = %g %s, turn rate %g deg/s" : "V = %g %s, sideslip %g deg",
             sp->V, ul, param * R2D);
    if (trim_verdict(rc, why, good, turn ? "deg/s" : "deg", six_eqs, &c, &c.air, z, rm,
                     turn ? "coordinated turn" : "steady sideslip", at, turn ? TURN_EQ : SLIP_EQ,
                     err))
        return -1;
    memset(out, 0, sizeof *out);
    c.param = param;
    six_state(&c, z);
    rigid_deriv(rm, c.x, c.u, c.xd, &c.air);
    memcpy(out->x, c.x, sizeof c.x);
    memcpy(out->u, c.u, sizeof c.u);
    memcpy(out->xdot, c.xd, sizeof c.xd);
    out->alpha = z[0];
    out->beta = turn ? z[1] : param;
    out->theta = c.x[RB_THETA];
    out->phi = c.x[RB_PHI];
    out->residual = rep.resnorm;
    out->iters = rep.iters;
    out->air = c.air;
    out->n = hypot(hypot(c.air.F[0], c.air.F[1]), c.air.F[2]) / c.W;
    return 0;
}

int trim_turn(const struct rigid_model *rm, const struct trim_spec *sp, double psidot,
              struct trim_result *out, char **err)
{
    if (!isfinite(psidot))
        return err_set(err, "the turn rate must be finite");
    return trim_six(rm, sp, 1, psidot, out, err);
}

int trim_sideslip(const struct rigid_model *rm, const struct trim_spec *sp, double beta,
                  struct trim_result *out, char **err)
{
    if (!(fabs(beta) < M_PI / 2))
        return err_set(err, "the sideslip must lie strictly between -90 and 90 deg");
    return trim_six(rm, sp, 0, beta, out, err);
}

int trim_bank(const struct rigid_model *rm, const struct trim_spec *sp, double phi,
              struct trim_result *out, char **err)
{
    if (!(fabs(phi) < M_PI / 2))
        return err_set(err, "the bank must be between -90 and 90 deg");
    struct trim_result tr;
    /* the first rate: level, beta = 0, at the straight trim's alpha */
    double ca = cos(rm->alpha0);
    if (phi != 0 && trim_straight(rm, sp, &tr, NULL) == 0)
        ca = cos(tr.alpha);
    double w0 = rm->g * tan(phi) * ca / sp->V, w1 = w0;
    if (!isfinite(w0))
        return err_set(err, "the airspeed must be positive (got %g)", sp->V);
    char *e = NULL;
    if (trim_turn(rm, sp, w0, &tr, &e))
        goto fail;
    double f0 = tr.phi - phi;
    /* phi grows with the rate (tan(phi) ~ psidot V/(g cos(alpha))): the second point from
     * the slope at the first */
    w1 = w0 - f0 * (w0 != 0 ? w0 / tan(tr.phi) * (1 + tan(tr.phi) * tan(tr.phi)) : 0);
    for (int it = 0; it < 40 && fabs(f0) > 1e-12; it++) {
        if (trim_turn(rm, sp, w1, &tr, &e))
            goto fail;
        double f1 = tr.phi - phi;
        if (fabs(f1) <= 1e-12 || f1 == f0)
            break;
        double w2 = w1 - f1 * (w1 - w0) / (f1 - f0);
        w0 = w1, f0 = f1, w1 = w2;
    }
    if (!(fabs(tr.phi - phi) <= 1e-10))
        return err_set(err, "no coordinated turn banks by %g deg at V = %g %s (the bank "
                            "reached %g deg)", phi * 180 / M_PI, sp->V, rm->us ? "ft/s" : "m/s",
                       tr.phi * 180 / M_PI);
    *out = tr;
    return 0;
fail: /* trim_turn's message, said of the bank asked for */
    if (!e || strstr(e, "out of memory")) {
        free(e);
        return err_set(err, "out of memory");
    }
    int r = err_set(err, "bank %g deg: %s", phi * 180 / M_PI, e);
    free(e);
    return r;
}

/* ---- the request --------------------------------------------------------------------- */

int trim_kind(const struct trim_request *rq, enum trim_kind *kind, char **err)
{
    enum trim_kind k = rq->kind;
    if (k == TRIM_AUTO)
        k = rq->turn != 0 ? TRIM_TURN : rq->beta != 0 ? TRIM_SIDESLIP : TRIM_STRAIGHT;
    if ((k == TRIM_TURN || k == TRIM_BANK) && rq->beta != 0)
        return err_set(err, "a coordinated turn has the sideslip its side force needs: the "
                            "sideslip must be 0 in a turn");
    *kind = k;
    return 0;
}

int trim_solve(const struct rigid_model *rm, const struct trim_request *rq,
               struct trim_result *out, char **err)
{
    enum trim_kind k = TRIM_STRAIGHT;
    if (trim_kind(rq, &k, err))
        return -1;
    switch (k) {
    case TRIM_SIDESLIP: return trim_sideslip(rm, &rq->at, rq->beta, out, err);
    case TRIM_TURN: return trim_turn(rm, &rq->at, rq->turn, out, err);
    case TRIM_BANK: return trim_bank(rm, &rq->at, rq->bank, out, err);
    default: return trim_straight(rm, &rq->at, out, err);
    }
}
