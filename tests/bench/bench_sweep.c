/* bench_sweep.c - a tracked sweep of `lat` over N values of Nbeta (0.5 -> 3,
 * N = 100,000 unless argv[2] says; argv[3] "floor": only the dgeev loop, for bench.sh to
 * time as a process) on the business jet against the single-thread floor, a
 * bare LAPACKE dgeev loop over the same matrices in the same run (eigenvalues only, and
 * with both eigenvector sets, which the tracking and the naming need); and sens of every
 * parameter of `lat` in eig-equivalents (one num_eig_solve of the 4x4 with vectors).
 * Medians of a few runs; the machine is shared, so the ratios are what counts. */
#include "cmd/cmd.h"
#include "cmd/session.h"
#include "core/sens.h"
#include "core/sweep.h"
#include "io/vehfile.h"
#include "num/linalg.h"

#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "benchutil.h"

/* The floor: dgeev over every matrix (row-major 4x4 each), job 'N' or 'V' for both
 * vector sets; returns the seconds taken. */
static double dgeev_loop(const double *mats, int n, char job)
{
    double ac[16], wr[4], wi[4], vl[16], vr[16], work[128], sink = 0;
    double t0 = now();
    for (int p = 0; p < n; p++) {
        const double *a = mats + 16 * p;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                ac[i + 4 * j] = a[i * 4 + j];
        LAPACKE_dgeev_work(LAPACK_COL_MAJOR, job, job, 4, ac, 4, wr, wi, vl, 4, vr, 4, work, 128);
        sink += wr[0];
    }
    double t = now() - t0;
    if (sink == 12345.678)
        printf(" ");
    return t;
}

int main(int argc, char **argv)
{
    const char *file = argc > 1 ? argv[1] : "vehicles/bizjet.veh";
    int n = argc > 2 ? atoi(argv[2]) : 100000;
    struct vehicle *v = bench_vehicle(file);
    /* the same matrices the sweep builds */
    double *vals = malloc(sizeof(double) * n), *mats = malloc(sizeof(double) * 16 * n);
    sweep_values(0.5, 3, n, 0, vals);
    struct vehicle *c = vehicle_clone(v);
    for (int p = 0; p < n; p++) {
        struct lat_derivs d;
        struct model mo;
        vehicle_set(c, P_NBETA, vals[p]);
        vehicle_lat_raw(c, &d, NULL);
        vehicle_lat_prime(c, &d, NULL);
        analysis_lat_model(&d, &mo);
        memcpy(mats + 16 * p, mo.a, sizeof(double) * 16);
    }
    vehicle_free(c);
    if (argc > 3 && strcmp(argv[3], "floor") == 0) {
        /* the floor as a whole process (bench.sh times it beside splane and Octave): the
         * same matrices' eigenvalues, dgeev alone, nothing written */
        double t = dgeev_loop(mats, n, 'N');
        printf("dgeev loop over %d matrices: %.1f ms\n", n, t * 1e3);
        free(vals);
        free(mats);
        vehicle_free(v);
        return 0;
    }
    enum { RUNS = 3 };
    double tn[RUNS], tv[RUNS], ts[RUNS];
    const char *lat[] = {"lat"};
    struct sweep_spec spec = {P_NBETA, 0.5, 3, n, 0, lat, 1};
    long nsolve = 0;
    int nev = 0;
    for (int r = 0; r < RUNS; r++) {
        tn[r] = dgeev_loop(mats, n, 'N');
        tv[r] = dgeev_loop(mats, n, 'V');
        struct sweep_result res;
        char *err = NULL;
        double t0 = now();
        if (sweep_run(v, &spec, &res, &err)) {
            fprintf(stderr, "sweep: %s\n", err);
            return 1;
        }
        ts[r] = now() - t0;
        nsolve = res.nsolve;
        nev = res.nevent;
        sweep_free(&res);
    }
    double mn = median(tn, RUNS), mv = median(tv, RUNS), ms = median(ts, RUNS);
    printf("sweep Nbeta 0.5 3 %d lat (bizjet), single thread, median of %d runs:\n", n, RUNS);
    printf("  dgeev loop, eigenvalues only (floor)     %8.1f ms  %9.0f points/s\n", mn * 1e3,
           n / mn);
    printf("  dgeev loop, both eigenvector sets        %8.1f ms  %9.0f points/s\n", mv * 1e3,
           n / mv);
    printf("  tracked sweep (%ld solves, %d events)  %8.1f ms  %9.0f points/s\n", nsolve, nev,
           ms * 1e3, n / ms);
    printf("  sweep rate / floor (values only)         %8.0f %%  (goal >= 50 %%)\n", 100 * mn / ms);
    printf("  sweep rate / floor (with vectors)        %8.0f %%\n", 100 * mv / ms);
    /* the same sweep on both cores (sweep_run_threads), and end to end as a person runs it:
     * the command, its result, the CSV of every point written to a file */
    double t2[RUNS], tc[RUNS];
    char dir[] = "/tmp/splane-bench.XXXXXX", line[1024], csv[600];
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    snprintf(csv, sizeof csv, "%s/sweep.csv", dir);
    struct session *ss = session_new();
    struct out o;
    struct out_buffer ob;
    out_init_buffer(&o, &ob, 0);
    snprintf(line, sizeof line, "load %s", file);
    if (!ss || cmd_exec_line(ss, line, "bench", &o)) {
        fprintf(stderr, "load: %s\n", ob.data ? ob.data : "?");
        return 1;
    }
    snprintf(line, sizeof line, "export -f csv %s sweep Nbeta 0.5 3 %d lat", csv, n);
    long csvsize = 0;
    for (int r = 0; r < RUNS; r++) {
        struct sweep_result res;
        char *err = NULL;
        double t0 = now();
        if (sweep_run_threads(v, &spec, 2, &res, &err)) {
            fprintf(stderr, "sweep: %s\n", err);
            return 1;
        }
        t2[r] = now() - t0;
        sweep_free(&res);
        t0 = now();
        if (cmd_exec_line(ss, line, "bench", &o)) {
            fprintf(stderr, "export: %s\n", ob.data ? ob.data : "?");
            return 1;
        }
        tc[r] = now() - t0;
        FILE *f = fopen(csv, "r");
        if (f) {
            fseek(f, 0, SEEK_END);
            csvsize = ftell(f);
            fclose(f);
        }
    }
    unlink(csv);
    rmdir(dir);
    out_buffer_free(&ob);
    session_free(ss);
    double m2 = median(t2, RUNS), mc = median(tc, RUNS);
    printf("  tracked sweep on two threads             %8.1f ms  %9.0f points/s\n", m2 * 1e3,
           n / m2);
    printf("  'export csv sweep.csv sweep Nbeta 0.5 3 %d lat', end to end (%.1f MB CSV):\n", n,
           csvsize / 1e6);
    printf("                                           %8.1f ms  %9.0f points/s\n", mc * 1e3,
           n / mc);
    printf("  end-to-end rate / floor (values only)    %8.0f %%  (goal >= 50 %%)\n", 100 * mn / mc);
    /* sens of every parameter of lat against one eig */
    enum { BATCHES = 21, PER = 500 };
    double te[BATCHES], tsn[BATCHES];
    static struct sens_result sr;
    static struct analysis an;
    analysis_build(v, &an, NULL);
    for (int b = 0; b < BATCHES; b++) {
        double t0 = now();
        for (int i = 0; i < PER; i++) {
            struct num_eig ev;
            num_eig_solve(an.model[0].a, 4, 1, &ev, NULL);
            num_eig_free(&ev);
        }
        te[b] = (now() - t0) / PER;
        t0 = now();
        for (int i = 0; i < PER; i++)
            sens_model(v, "lat", &sr, NULL);
        tsn[b] = (now() - t0) / PER;
    }
    double me = median(te, BATCHES), mse = median(tsn, BATCHES);
    printf("sens lat, all %d parameters (bizjet)      %8.2f us  = %.1f eig-equivalents (goal < "
           "20; one eig %.2f us)\n", sr.nparam, mse * 1e6, mse / me, me * 1e6);
    free(vals);
    free(mats);
    vehicle_free(v);
    return 0;
}
