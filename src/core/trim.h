/* trim.h - steady flight of the nonlinear model (core/rigid.h): straight (level or
 * climbing, wings level, no sideslip), a steady straight sideslip, or the steady
 * coordinated turn (given its rate or its bank), at a given airspeed and altitude; one
 * request (struct trim_request) and one entry point (trim_solve) for every caller. Pure
 * computation. */
#ifndef SPLANE_CORE_TRIM_H
#define SPLANE_CORE_TRIM_H

#include "core/rigid.h"

struct trim_spec {
    double V;     /* true airspeed, m/s or ft/s */
    double h;     /* altitude, m or ft */
    double gamma; /* flight-path angle, rad (0: level) */
};

struct trim_result {
    double x[RB_NX];    /* trimmed state (xN = yE = psi = 0) */
    double u[RB_NU];    /* trimmed inputs (dA = dR = 0, no wind; dT the throttle with an
                         * engine, else the thrust) */
    double alpha;       /* angle of attack, rad */
    double theta;       /* pitch attitude, rad */
    double beta, phi;   /* sideslip and bank, rad (0 in straight flight) */
    double n;           /* load factor: |aerodynamic + thrust force| / weight */
    double xdot[RB_NX]; /* derivatives at the trim: u', w', q' are the residuals (and v',
                         * p', r' in a turn) */
    double residual;    /* max of |u'|/g, |w'|/g, |q'| cbar/g (and |v'|/g, |p'| b/g,
                         * |r'| b/g in a turn): the solver's measure */
    int iters;          /* solver iterations */
    struct rigid_air air; /* airspeed, coefficients, forces at the trim */
};

/* The four solvers behind trim_solve (below), which every caller uses; they stay public for
 * the tests that pin their numbers. */

/* Trims rm in straight flight: solves u' = w' = q' = 0 (the symmetric equations; the
 * lateral ones hold with beta = p = r = phi = dA = dR = 0 for a symmetric vehicle) for
 * alpha, dE and the thrust dT (the throttle, 0 to 1, of a model with an engine) with GSL's
 * hybrid root finder (num/root.h), from the build-up solved for alpha (q = alphadot = 0,
 * Cm = 0; from alpha = alpha0 + (W cos(gamma)/(qbar S) - CL0)/CLa) or, for a tabulated
 * model, a scan of alpha and dE for sign changes of w' and q'. Returns 0 with *out, or -1
 * with *err saying which equation could not be satisfied (no convergence), or why the root
 * found is not a flight condition (|alpha| >= 90 deg, negative thrust, a throttle outside 0
 * to 1); a tabulated model's error says what it lacks there (the lift or the thrust, times
 * the maximum, with the drag) and the tables it extrapolates. */
int trim_straight(const struct rigid_model *rm, const struct trim_spec *sp,
                  struct trim_result *out, char **err);

/* Trims rm in a steady straight sideslip beta (rad; 0: trim_straight through the six
 * equations; doc/theory.md §7): the body rates 0, u' = v' = w' = p' = q' = r' = 0 solved
 * for alpha, the bank phi (gravity's side component against the side force), dE, dA, dR
 * and dT, theta from Stevens & Lewis's rate-of-climb constraint (§3.6; trim_turn's), from
 * the straight trim and by continuation in beta where a direct solve fails. Returns 0 with
 * *out, or -1 with *err naming the equation, as trim_turn's. */
int trim_sideslip(const struct rigid_model *rm, const struct trim_spec *sp, double beta,
                  struct trim_result *out, char **err);

/* Trims rm in a steady coordinated turn at the turn rate psidot (rad/s, positive a right
 * turn; 0: straight flight through the same
 * six equations), climbing at sp->gamma: solves u' = v' = w' = p' = q' = r' = 0 for alpha,
 * beta, dE, dA, dR and the thrust or throttle dT, with the bank phi from Stevens & Lewis's
 * turn-coordination constraint (no lateral specific force: the side force Y = 0, the ball
 * centred), theta from their rate-of-climb constraint, and the body rates p = -psidot
 * sin(theta), q = psidot sin(phi) cos(theta), r = psidot cos(phi) cos(theta) (Stevens &
 * Lewis, 2nd ed., §3.6; doc/theory.md §7). From the straight trim, continued in the turn
 * rate when a direct solve fails. Returns 0 with *out, or -1 with *err naming the equation
 * that could not be satisfied (or why the root is not a flight condition). */
int trim_turn(const struct rigid_model *rm, const struct trim_spec *sp, double psidot,
              struct trim_result *out, char **err);

/* The same turn given its bank phi (rad, |phi| < 90 deg) instead of its rate: the turn rate
 * whose trim_turn banks by phi, by secant steps from psidot = g tan(phi) cos(alpha)/V (the
 * constraint at beta = 0, level), to |phi error| < 1e-12 rad. Returns 0 with *out, or -1
 * with *err (trim_turn's, or no turn rate gives the bank). */
int trim_bank(const struct rigid_model *rm, const struct trim_spec *sp, double phi,
              struct trim_result *out, char **err);

/* What a caller trims: the kind of steady flight, and its condition. */
enum trim_kind {
    TRIM_AUTO,     /* from the values: a turn where turn != 0, a sideslip where beta != 0,
                    * else straight (the vehicle's [trim] condition) */
    TRIM_STRAIGHT, /* wings level, no sideslip (trim_straight) */
    TRIM_SIDESLIP, /* a steady straight sideslip of beta (trim_sideslip) */
    TRIM_TURN,     /* a coordinated turn at the rate turn (trim_turn; turn 0: straight flight
                    * through the six equations) */
    TRIM_BANK      /* the coordinated turn that banks by bank (trim_bank) */
};

struct trim_request {
    enum trim_kind kind;
    struct trim_spec at; /* airspeed, altitude, flight-path angle */
    double beta;         /* sideslip, rad (TRIM_SIDESLIP, TRIM_AUTO; 0 in a turn) */
    double turn;         /* turn rate, rad/s, positive a right turn (TRIM_TURN, TRIM_AUTO) */
    double bank;         /* bank, rad (TRIM_BANK only) */
};

/* The kind rq asks for (TRIM_AUTO resolved) into *kind. Returns 0, or -1 with *err when it
 * asks for a turn with a sideslip (a coordinated turn has the sideslip its side force
 * needs). */
int trim_kind(const struct trim_request *rq, enum trim_kind *kind, char **err);

/* Trims rm as rq asks (trim_kind): trim_straight, trim_sideslip, trim_turn or trim_bank.
 * Returns 0 with *out, or -1 with *err (trim_kind's, or the solver's). */
int trim_solve(const struct rigid_model *rm, const struct trim_request *rq,
               struct trim_result *out, char **err);

#endif
