/* bench_nonlin.c - in-process timings of the nonlinear engine on tests/data/coef6.veh
 * (or the vehicle named): trim + linearization, and a 60 s nonlinear response with 100 Hz
 * output (goal < 10 ms) with each stepper, after a 1 m/s sideslip perturbation
 * and during an elevator doublet (DT=... sets another output interval). Medians and
 * fastest of 21 runs, in CPU time: on a shared machine the fastest is the closer to the cost. */
#include "core/linearize.h"
#include "core/nlsim.h"
#include "core/trim.h"
#include "io/vehfile.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    /* CPU time of this process: on a shared, loaded machine wall time mostly measures the
     * other processes */
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

#define RUNS 21

int main(int argc, char **argv)
{
    const char *file = argc > 1 ? argv[1] : "tests/data/coef6.veh";
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    char *err = NULL;
    struct rigid_model rm;
    /* XCG: another c.g. (tabulated model) */
    if (!vehfile_load_ident(file, &v, NULL, NULL, &e) && getenv("XCG"))
        vehicle_set(v, P_XCG, atof(getenv("XCG")));
    if (!v || rigid_from_vehicle(v, &rm, &err)) {
        fprintf(stderr, "bench_nonlin: %s\n", err ? err : e.msg);
        return 1;
    }
    struct trim_spec ts = {vehicle_get(v, P_V), 0, 0};
    struct trim_result tr;
    static struct lin_result lin;
    double t[RUNS];
    for (int i = 0; i < RUNS; i++) {
        double t0 = now();
        if (trim_straight(&rm, &ts, &tr, &err) || linearize(&rm, tr.x, tr.u, &lin, &err)) {
            fprintf(stderr, "bench_nonlin: %s\n", err);
            return 1;
        }
        t[i] = now() - t0;
    }
    qsort(t, RUNS, sizeof *t, cmpd);
    printf("trim + linearize (%s): %.3f ms (%d solver iterations)\n", v->name, t[RUNS / 2] * 1e3,
           tr.iters);
    static const char *const mname[3] = {"rkf45", "rk8pd", "dopri5"};
    for (int meth = 0; meth < 3; meth++)
        for (int kind = 0; kind < 2; kind++) {
            struct nlsim_spec sp = {.tmax = 60, .dt = getenv("DT") ? atof(getenv("DT")) : 0.01, .method = (enum num_ode_method)meth,
                                    .rtol = 1e-8, .atol = 1e-8};
            if (kind == 0) {
                sp.kind = NLS_FREE;
                sp.dx0[RB_V] = 1;
            } else {
                sp.kind = NLS_DOUBLET, sp.input = RB_DE, sp.width = 1;
                sp.amp = getenv("AMP") ? atof(getenv("AMP")) : 0.01; /* rad */
            }
            struct nlsim_result res;
            int failed = 0;
            for (int i = 0; i < RUNS && !failed; i++) {
                double t0 = now();
                if (nlsim_run(&rm, tr.x, tr.u, &sp, &res, &err)) {
                    /* the response left the model's domain (the F-16 at xcg 0.35 pitches
                     * through the vertical): reported, the other cases still run */
                    printf("nonlinear 60 s, %s, %s: failed: %s\n", mname[meth],
                           kind ? "elevator doublet" : "v0 = 1", err);
                    free(err);
                    err = NULL;
                    failed = 1;
                    break;
                }
                t[i] = now() - t0;
                if (i < RUNS - 1)
                    nlsim_free(&res);
            }
            if (failed)
                continue;
            qsort(t, RUNS, sizeof *t, cmpd);
            printf("nonlinear 60 s at %g Hz, %s, %s: median %.2f ms, fastest %.2f ms (%ld "
                   "steps; goal < 10 ms)\n", 1 / sp.dt, mname[meth],
                   kind ? "elevator doublet" : "v0 = 1", t[RUNS / 2] * 1e3, t[0] * 1e3,
                   res.steps);
            nlsim_free(&res);
        }
    vehicle_free(v);
    return 0;
}
