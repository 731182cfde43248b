/* linearize.h - the linear models of the nonlinear rigid body (core/rigid.h) about a
 * trimmed condition: central-difference Jacobians F = df/dx, G = df/du (controls and wind),
 * the 12-state coupled model, its longitudinal and lateral-directional blocks in body axes,
 * and the 4th-order models in stability axes (the analytic builders' layouts). The seed
 * (Stengel, "Linearized Equations and Modes of Motion"), slides "Numerical Estimation of the
 * Jacobian Matrices" and "(12 x 12) system ... decoupled into two separate (6 x 6)
 * systems". Pure computation. */
#ifndef SPLANE_CORE_LINEARIZE_H
#define SPLANE_CORE_LINEARIZE_H

#include "core/model.h"
#include "core/rigid.h"
#include "core/trim.h"

struct lin_result {
    struct model full12; /* x = [u v w p q r phi theta psi xN yE h] (and pow with a power
                          * lag: rigid_nx states), all RB_NU inputs */
    struct model lon6;   /* body axes [u w q theta xN h (pow)] x [dE dT w_n w_d] */
    struct model lat6;   /* body axes [v p r phi psi yE] x [dA dR w_e] */
    struct model lon;    /* stability axes [u w q theta] x [dE dT] (Nelson's layout; a
                          * power lag residualized: pow at its equilibrium) */
    struct model lonp;   /* with a power lag, stability axes [u w q theta pow] x [dE dT]
                          * (named lon, for the nonlinear responses); else n = 0 */
    struct model lat;    /* stability axes [r beta p phi] x [dA dR] (Stengel's layout) */
    int symmetric;       /* 1: a wings-level trim without sideslip, lon and lat formed; 0:
                          * (a turn) the axes couple, lon and lat have n = 0 */
    double coupling;     /* Frobenius norm of the lon<->lat blocks of F (scaled, see
                          * linearize.c) over that of the whole scaled F: 0 when decoupled */
    double lonlat;       /* Frobenius norm of the scaled block of the lon rows [u w q theta
                          * xN h] in the lat columns [v p r phi psi yE] */
    double latlon;       /* that of the lat rows in the lon columns */
    double trunc;        /* Richardson estimate of the truncation error of the central
                          * differences, max over the entries, relative to max |F|,|G| */
    double hx[RB_NX];    /* the step used for each state */
    double hu[RB_NU];    /* the step used for each input */
};

/* Linearizes rm about the state x0 and inputs u0 (a trim: the derivatives need not vanish,
 * but the models are perturbations about it; a steady turn included, with psi = 0 at the
 * instant linearized). The stability-axis lon and lat only when the trim is wings-level and
 * sideslip-free (out->symmetric). Returns 0 with *out, or -1 with *err (the model cannot be
 * evaluated near x0). */
int linearize(const struct rigid_model *rm, const double *x0, const double *u0,
              struct lin_result *out, char **err);

/* The vehicle's flight condition, the point its linearized models are taken about: *sp
 * from [flight] V and [trim] h, gamma (rad), *turn the [trim] turn rate in rad/s, *beta
 * its sideslip in rad: the request {.at = *sp, .turn = *turn, .beta = *beta} of trim_solve
 * (core/trim.h). */
void lin_condition(const struct vehicle *v, struct trim_spec *sp, double *turn, double *beta);

/* What the 4th-order lon (stability axes [u w q theta], the altitude held at the trim's)
 * leaves out that lon6 (body axes, with h) keeps: the altitude's effect on u', w', q' where
 * the density (no [flight] rho: the atmosphere at h) or the thrust tables depend on h, and
 * the oscillatory and the real roots it moves. */
struct lin_alt_gap {
    int coupled;      /* 1: lon6's u', w' or q' depends on h (its A's h column), so lon is
                       * not lon6 without its range and height states */
    char osc[24];     /* lon's pair whose damped frequency moves most ("" without one) */
    double osc_wd_pct; /* (its damped frequency - lon6's same-named, else nearest, pair's)/
                        * lon6's, %; NAN without a pair in both */
    char real[24];    /* lon's real root that moves most ("" without one) */
    double real_pct;  /* |lambda_lon - lambda_lon6|/|lambda_lon6| for it against lon6's
                       * nearest real root (range, height and engine left out), %; NAN
                       * without one */
    double real_lon, real_lon6; /* that root in lon and in lon6, 1/s */
};

/* The gap between lon and lon6 (modes_identify of each, core/modes.h) into *out. Returns 0,
 * or -1 with *err (a model that cannot be solved). */
int lin_alt_gap(const struct model *lon, const struct model *lon6, struct lin_alt_gap *out,
                char **err);

#endif
