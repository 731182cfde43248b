/* nlsim.h - time responses of the nonlinear rigid body (core/rigid.h) by GSL's adaptive
 * Runge-Kutta integration (num/ode.h), from a trim plus an initial perturbation and/or an
 * input history on one input (step or doublet, as in core/sim.h); and a vehicle's nonlinear
 * case (trimmed, linearized, its response as perturbations in a linear model's states),
 * what 'sim nonlinear' and 'plot time nonlinear' run. Pure computation. */
#ifndef SPLANE_CORE_NLSIM_H
#define SPLANE_CORE_NLSIM_H

#include "core/linearize.h"
#include "core/modes.h"
#include "core/rigid.h"
#include "core/sim.h"
#include "core/trim.h"
#include "core/vehicle.h"
#include "num/ode.h"

#include <math.h>

enum nlsim_kind { NLS_FREE, NLS_STEP, NLS_DOUBLET };

struct nlsim_spec {
    double dx0[RB_NX];          /* initial perturbation added to the trim state */
    enum nlsim_kind kind;       /* input history on top of the trim inputs */
    int input;                  /* RB_DE .. RB_WD (step, doublet) */
    double amp;                 /* amplitude, the input's units */
    double du[RB_NU];           /* step, doublet: when not all 0, the direction the history
                                 * moves the inputs in (amp du: a gust's earth-axis wind,
                                 * nlsim_gust), and input is ignored */
    double width;               /* doublet: +amp on [0, w), -amp on [w, 2w), then 0 */
    double tmax;                /* end time, s */
    double dt;                  /* output interval, s */
    enum num_ode_method method; /* stepper */
    double rtol, atol;          /* local error bounds (0: 1e-9 relative, 1e-9 absolute) */
};

#define NLS_MAX_VERT 16 /* passes of the vertical a result keeps */
#define NLS_NEAR_VERT (5 * M_PI / 180) /* a near miss of the vertical: within 5 deg, rad */

/* The nose through the vertical (|theta| = 90 deg), or near it. */
struct nlsim_vertical {
    double t;    /* the pass, or the nearest approach (a near miss), s */
    int up;      /* +1: theta = 90 deg (nose up), -1: -90 deg (nose down) */
    double miss; /* 0: theta passes 90 deg (goes on past it); else a near miss: the least
                  * angle between the nose and the vertical (< NLS_NEAR_VERT), rad; phi and
                  * psi swing through about 180 deg there */
};

struct nlsim_result {
    int npts;  /* output points t = 0, dt, ..., tmax */
    double dt; /* output interval, s */
    double *t; /* npts times */
    double *x; /* npts-by-RB_NX absolute states, row-major; the Euler angles a continuous
                * track (nlsim_run) */
    long steps; /* integrator steps taken */
    int nvert;  /* passes and near misses of the vertical (all of them) */
    struct nlsim_vertical vert[NLS_MAX_VERT]; /* the first NLS_MAX_VERT of them, in time */
};

/* Integrates from x0 + dx0 with inputs u0 (+ the spec's input history), the attitude as a
 * quaternion (rigid_deriv_quat: nothing singular at the vertical). Switch times of the input
 * are integration boundaries (the integrator never steps across a jump). The Euler angles of
 * the output are continuous from x0 + dx0's own: past +-180 deg phi and psi go on, and
 * through |theta| = 90 deg theta goes on past it with phi and psi where they were (the
 * principal angles would turn theta back and jump phi and psi by 180 deg there), and near
 * it phi and psi swing as fast as they do (the track is refined between the output points
 * there, so it is the same whatever dt); the passes of theta through +-90 deg (+-270 deg,
 * ...) and the near misses within NLS_NEAR_VERT are in vert, their times interpolated
 * between the output points. Returns 0 with *res (free with nlsim_free), or -1 with *err
 * (bad spec, the state leaving the model's domain, e.g. no airspeed, integrator failure). */
int nlsim_run(const struct rigid_model *rm, const double *x0, const double *u0,
              const struct nlsim_spec *sp, struct nlsim_result *res, char **err);
void nlsim_free(struct nlsim_result *res);

/* The earth-axis wind (w_n, w_e, w_d into wind[0..2]) of a unit gust `name` about the trim
 * state x0 of angle of attack alpha (rad): u_w, v_w, w_w are the wind along the trim's
 * stability axes (x along the trim's airspeed, y the body y axis, z normal to both in the
 * plane of symmetry: the axes of the linearized lon and lat models, whose gusts core/sim.h
 * defines), rotated to earth axes through the trim's Euler angles once, so that the wind is
 * a field fixed in space; w_n, w_e, w_d are the earth-axis components themselves
 * (doc/theory.md §7; Etkin & Reid, Dynamics of Flight, 3rd ed., §4.4, §13.4). Returns 0,
 * or -1 when name is none of these. */
int nlsim_gust(const double *x0, double alpha, const char *name, double *wind);

/* ---- a nonlinear response of a vehicle, reported as a linear model's states ----------- */

/* One nonlinear case: the vehicle's rigid body trimmed at its flight condition (as 'trim'
 * does), its linearization there (core/linearize.h), the axis model (the stability-axis lon
 * or lat, whose states the perturbations are reported in; full12 where the axes couple) and
 * the response's spec, parsed against that model. */
struct nlsim_case {
    struct rigid_model rm;  /* the vehicle's rigid body */
    struct trim_spec ts;    /* its flight condition (lin_condition) */
    double turn, beta;      /* the condition's turn rate, rad/s, and sideslip, rad */
    struct trim_result tr;  /* the trim there */
    struct lin_result lin;  /* the linearization at the trim */
    const struct model *mo; /* the axis model: &gm (&lin.full12 in a turn or sideslip) */
    struct model gm;        /* lin.lon (lin.lonp with a power lag) or lin.lat with the winds
                             * as inputs after its controls (nlsim_case_init) */
    int lat;                /* the axis: 1 lat, 0 lon */
    int full;               /* 1: wings not level, no lon or lat: full12's states, from the
                             * trim's trajectory */
    struct sim_spec sp;     /* the response, in mo's states and inputs (the caller's) */
    struct modes ms;        /* mo's modes (nlsim_case_defaults) */
    int nvert;              /* the response's passes and near misses of the vertical */
    struct nlsim_vertical vert[NLS_MAX_VERT]; /* the first of them (nlsim_run) */
    /* body <-> stability axes at the trim (linearize.c; Etkin & Reid §4.4, §4.7) */
    double V;               /* the trim's airspeed, the vehicle's unit */
    double ca, sa;          /* cos and sin of the trim's angle of attack */
    double phis[2], psis[2]; /* the stability-axis roll and yaw angles of (phi, psi) */
};

/* Sets up the case of vehicle v about axis lat (1 lat, 0 lon; ignored where the axes
 * couple): its rigid body (rigid_from_vehicle), trimmed at its flight condition
 * (lin_condition, trim_solve) and linearized there, nc->full where the trim is not
 * wings-level and sideslip-free, and the axis model nc->mo; nc->sp is left as it is.
 * Returns 0, or -1 with *err (a state-space or underwater vehicle, no rigid body, no trim,
 * no linearization), naming the vehicle. */
int nlsim_case_init(struct nlsim_case *nc, const struct vehicle *v, int lat, char **err);

/* The linearized axis model of nc before the winds are added as inputs: lin.lat, lin.lonp
 * (a power lag) or lin.lon. */
const struct model *nlsim_axis_model(const struct nlsim_case *nc);

/* nc->sp's default tmax and dt (sim_defaults) from the axis model's modes, into nc->ms.
 * 0, or -1 with *err. */
int nlsim_case_defaults(struct nlsim_case *nc, char **err);

/* Integrates the case's response to nc->sp (dopri5, the adaptive Dormand-Prince 5(4) with
 * error control and dense output, num/ode.h) and returns the perturbations in the axis
 * model's states in *out (a sim_result on sim's grid t = 0, dt, ..., tmax; free with
 * sim_free), the passes of the vertical in nc->nvert, nc->vert. An impulse of an input
 * starts the free response from dx = G amp, G = df/du at the trim by central differences,
 * as the linear impulse starts from B amp (core/sim.h). Returns 0, or -1 with *err
 * ("interrupted" after a signal). */
int nlsim_case_run(struct nlsim_case *nc, struct sim_result *out, char **err);

#endif
