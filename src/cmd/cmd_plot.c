/* cmd_plot.c - time responses (sim), plots (plot splane, plot time) and the plot options.
 * Builds scripts with src/plot and renders them through plotrun.h (files, dry runs, text
 * plots). */
#include "config.h"

#include "cmd/cmd_sweep.h"
#include "cmd/handlers.h"
#include "cmd/plotrun.h"
#include "core/linearize.h"
#include "core/nlsim.h"
#include "core/sim.h"
#include "core/trim.h"
#include "io/fsutil.h"
#include "io/numparse.h"
#include "plot/gnuplot.h"
#include "plot/plots.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

/* the plot descriptor's summary (end of this file) and the README name this limit */
_Static_assert(PLOT_MAX_SERIES == 25, "update the plot limits in the help text and README");

/* ---- the simulation spec ------------------------------------------------------------- */

/* Whether name is a wind: a gust along a model's axes (core/sim.h) or the wind toward north,
 * east or down, the disturbance inputs w_n w_e w_d of the linearized models (rigid.h). */
static int wind_named(const char *name)
{
    for (int j = RB_WN; j <= RB_WD; j++)
        if (strcmp(name, rigid_input_names[j]) == 0)
            return 1;
    return sim_gust_named(name);
}

/* The rule for a value typed for state or input name of model mo (io/numparse.h): angles
 * in deg, angular rates in deg/s (per s' in a prime system), both returned in rad and
 * rad/s; velocities and the throttle dT plain numbers. */
static struct num_rule value_rule(const struct cmd_ctx *c, const struct model *mo,
                                  const char *name, int is_input)
{
    struct num_rule r = {.kind = NUM_PLAIN, .name = name, .prime = mo->time_unit_s > 0, .si = 1};
    if (is_input) {
        /* control deflections are angles; dT is a throttle setting (per unit); a gust a
         * speed in the vehicle's unit */
        int per_v;
        if ((model_input(mo, name) < 0 && sim_gust_state(mo, name, &per_v) >= 0) ||
            wind_named(name)) {
            r.unit = vehicle_get(c->s->veh, P_UNITS) == VU_US ? "ft/s" : "m/s";
            return r;
        }
        r.kind = strcmp(name, "dT") == 0 ? NUM_PLAIN : NUM_ANGLE;
        return r;
    }
    double sc;
    const char *u = plot_state_unit(name, vehicle_get(c->s->veh, P_UNITS) == VU_US, &sc);
    if (strcmp(u, "deg") == 0)
        r.kind = NUM_ANGLE;
    else if (strcmp(u, "deg/s") == 0)
        r.kind = NUM_RATE;
    else
        r.unit = r.prime ? "U0" : u;
    return r;
}

/* The time after word w ("tmax", "dt", "the doublet width") of model mo: positive, in s
 * (s' in a prime system). 0 and *x, or -1 with c->err. */
static int parse_time(struct cmd_ctx *c, const struct model *mo, const char *w,
                      const char *text, double *x)
{
    struct num_rule r = {.kind = NUM_TIME, .name = w, .prime = mo->time_unit_s > 0,
                         .range = NR_POSITIVE};
    return cmd_parse_number(c, text, &r, x);
}

const char *const cmd_sim_kinds[] = {"initial", "step", "impulse", "doublet", NULL};

/* What follows the simulation spec on a plot command. */
struct spec_extra {
    char with[PLOT_MAX_SERIES - 1][MODEL_NAME_MAX]; /* approximations named after 'with' */
    int nwith;                                      /* -1: not given */
    const char *states[MODEL_MAX_N];                /* states to plot */
    int nstates;
    const char *file;                               /* output file or NULL */
};

/* The initial conditions STATE=VALUE from argv[*i] on. 0, or -1 with c->err. */
static int parse_x0(struct cmd_ctx *c, const struct model *mo, int argc, char **argv, int *i,
                    struct sim_spec *sp, const char *usage)
{
    for (; *i < argc && strchr(argv[*i], '='); (*i)++) {
        const char *w = argv[*i], *eq = strchr(w, '=');
        char name[MODEL_LABEL_MAX];
        size_t n = (size_t)(eq - w);
        if (n == 0 || n >= sizeof name)
            return cmd_fail(c, "bad initial condition '%s' (STATE=VALUE)", w);
        memcpy(name, w, n);
        name[n] = 0;
        if (model_state(mo, name) < 0)
            return cmd_fail(c, "model '%s' has no state '%s'", mo->name, name);
        double x;
        struct num_rule r = value_rule(c, mo, name, 0);
        if (cmd_parse_number(c, eq + 1, &r, &x))
            return -1;
        if (sp->nx0 >= MODEL_MAX_N)
            return cmd_fail(c, "too many initial conditions (at most %d)", MODEL_MAX_N);
        snprintf(sp->x0_name[sp->nx0], MODEL_LABEL_MAX, "%s", name);
        sp->x0[sp->nx0++] = x;
    }
    if (sp->nx0 == 0)
        return cmd_fail(c, "missing initial condition STATE=VALUE (usage: %s)", usage);
    return 0;
}

/* INPUT [AMPLITUDE] (and the doublet's WIDTH) from argv[*i] on. 0, or -1 with c->err. */
static int parse_input(struct cmd_ctx *c, const struct model *mo, int argc, char **argv, int *i,
                       struct sim_spec *sp, const char *usage)
{
    if (*i >= argc)
        return cmd_fail(c, "missing input name (usage: %s)", usage);
    /* a gust u_w, v_w, w_w: wind along the model's axes through its A matrix (core/sim.h),
     * for the linear models of a dimensional vehicle */
    int per_v, gust = model_input(mo, argv[*i]) < 0 && sim_gust_state(mo, argv[*i], &per_v) >= 0;
    if (gust && mo->time_unit_s > 0)
        return cmd_fail(c, "gust %s: not for a prime-system model ('%s'); use its dimensional "
                           "twin", argv[*i], mo->name);
    if (gust && per_v && !(vehicle_get(c->s->veh, P_V) > 0))
        return cmd_fail(c, "gust %s of '%s' needs the vehicle's speed V ([flight] V)", argv[*i],
                        mo->name);
    if (model_input(mo, argv[*i]) < 0 && !gust)
        return cmd_fail(c, "model '%s' has no input '%s'%s", mo->name, argv[*i],
                        sim_gust_named(argv[*i])
                            ? " (a gust needs a state u, v, w, beta or alpha to act through)"
                            : "");
    sp->gust_v = gust ? vehicle_get(c->s->veh, P_V) : 0;
    snprintf(sp->input, sizeof sp->input, "%s", argv[(*i)++]);
    sp->amp = 1;
    /* the amplitude is optional but for a doublet: a word that starts as a number, unless
     * it names a file (a '.' after the number: "1.png") */
    const char *a = *i < argc ? argv[*i] : "";
    size_t n = numparse_span(a);
    if (n > 0 && !strchr(a + n, '.')) {
        struct num_rule r = value_rule(c, mo, sp->input, 1);
        if (cmd_parse_number(c, a, &r, &sp->amp))
            return -1;
        (*i)++;
    } else if (sp->kind == SIM_DOUBLET) {
        return cmd_fail(c, "missing doublet amplitude (usage: sim doublet MODEL INPUT AMP WIDTH)");
    }
    if (sp->kind == SIM_DOUBLET) {
        if (*i >= argc)
            return cmd_fail(c, "missing doublet width in %s (usage: sim doublet MODEL INPUT AMP "
                               "WIDTH)",
                            mo->time_unit_s > 0 ? "s'" : "s");
        if (parse_time(c, mo, "the doublet width", argv[*i], &sp->width))
            return -1;
        (*i)++;
    }
    return 0;
}

/* "with M,M": the approximations to draw beside the model. 0, or -1 with c->err. */
static int parse_with(struct cmd_ctx *c, const char *arg, struct spec_extra *ex)
{
    char *list = strdup(arg);
    if (!list)
        return cmd_fail(c, "out of memory");
    ex->nwith = 0;
    int rc = 0;
    char *save = NULL;
    for (char *t = strtok_r(list, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        if (ex->nwith >= PLOT_MAX_SERIES - 1) {
            rc = cmd_fail(c, "too many models after 'with' (at most %d besides the plotted "
                             "model)",
                          PLOT_MAX_SERIES - 1);
            break;
        }
        if (cmd_need_model(c, t) < 0) {
            rc = -1;
            break;
        }
        snprintf(ex->with[ex->nwith++], MODEL_NAME_MAX, "%s", t);
    }
    free(list);
    return rc;
}

/* The response kind named by w (initial, step, impulse, doublet) into sp->kind, resetting
 * sp and ex (when not NULL). 0, or -1 with c->err. */
static int spec_kind(struct cmd_ctx *c, const char *w, struct sim_spec *sp,
                     struct spec_extra *ex)
{
    memset(sp, 0, sizeof *sp);
    if (ex) {
        memset(ex, 0, sizeof *ex);
        ex->nwith = -1;
    }
    for (int i = 0; cmd_sim_kinds[i]; i++)
        if (strcmp(w, cmd_sim_kinds[i]) == 0) {
            sp->kind = (enum sim_kind)i;
            return 0;
        }
    return cmd_fail(c, "unknown response '%s' (initial, step, impulse or doublet)", w);
}

/* The words after a spec's response, from argv[i] on: tmax T and dt DT, and for plots
 * (ex != NULL) 'with', state names of mo and a file. A nonlinear response (axis: "lat" or
 * "lon", else NULL) is drawn 'with linear' only. 0, or -1 with c->err. */
static int spec_tail(struct cmd_ctx *c, const struct model *mo, int argc, char **argv, int i,
                     struct sim_spec *sp, struct spec_extra *ex, const char *usage,
                     const char *axis)
{
    for (; i < argc; i++) {
        const char *w = argv[i];
        if (strcmp(w, "tmax") == 0 || strcmp(w, "dt") == 0) {
            double x;
            if (i + 1 >= argc)
                return cmd_fail(c, "%s needs a positive time in %s", w,
                                mo->time_unit_s > 0 ? "s'" : "s");
            if (parse_time(c, mo, w, argv[i + 1], &x))
                return -1;
            *(w[0] == 't' ? &sp->tmax : &sp->dt) = x;
            i++;
        } else if (!ex) {
            return cmd_fail(c, "unexpected argument '%s' (usage: %s)", w, usage);
        } else if (strcmp(w, "with") == 0 && axis) {
            if (i + 1 >= argc || strcmp(argv[i + 1], "linear") != 0)
                return cmd_fail(c, "a nonlinear response is drawn 'with linear' (the "
                                   "linearization at the trim) only");
            ex->nwith = 1;
            i++;
        } else if (strcmp(w, "with") == 0) {
            if (i + 1 >= argc)
                return cmd_fail(c, "with needs model names (e.g. with dr,rs)");
            if (parse_with(c, argv[++i], ex))
                return -1;
        } else if (strchr(w, '.') || strchr(w, '/')) {
            if (ex->file)
                return cmd_fail(c, "two output files given ('%s', '%s')", ex->file, w);
            ex->file = w;
        } else if (model_state(mo, w) >= 0) {
            if (ex->nstates >= MODEL_MAX_N)
                return cmd_fail(c, "too many states to plot (at most %d)", MODEL_MAX_N);
            ex->states[ex->nstates++] = w;
        } else if (axis) {
            return cmd_fail(c, "'%s' is not a state of the %s axis, a file name or an option "
                               "(usage: %s)",
                            w, axis, usage);
        } else {
            return cmd_fail(c, "'%s' is not a state of '%s', a file name or an option (usage: "
                               "%s)",
                            w, mo->name, usage);
        }
    }
    return 0;
}

/* Parses "KIND MODEL ARGS... [tmax T] [dt DT]" from argv; for plots (ex != NULL) also
 * "with M,M", state names and a file. Returns the model index, or -1 with c->err. */
static int parse_spec(struct cmd_ctx *c, int argc, char **argv, struct sim_spec *sp,
                      struct spec_extra *ex)
{
    const char *usage = ex ? "plot time SIMSPEC [with MODEL,...] [STATE...] [FILE]"
                           : "sim initial|step|impulse|doublet MODEL ARGS... [tmax T] [dt DT]";
    if (argc < 2) {
        memset(sp, 0, sizeof *sp);
        return cmd_fail(c, "missing argument (usage: %s)", usage);
    }
    if (spec_kind(c, argv[0], sp, ex))
        return -1;
    int k = cmd_need_model(c, argv[1]);
    if (k < 0)
        return -1;
    const struct model *mo = &c->s->an->model[k];
    int i = 2;
    if (sp->kind == SIM_INITIAL ? parse_x0(c, mo, argc, argv, &i, sp, usage)
                                : parse_input(c, mo, argc, argv, &i, sp, usage))
        return -1;
    sim_defaults(&c->s->an->modes[k], &sp->tmax, &sp->dt);
    if (spec_tail(c, mo, argc, argv, i, sp, ex, usage, NULL))
        return -1;
    return k;
}

/* Whether the spec's input is a gust (core/sim.h), not one of the model's inputs, or a wind
 * input w_n w_e w_d (a speed). */
static int is_gust(const struct sim_spec *sp)
{
    return sp->kind != SIM_INITIAL && wind_named(sp->input);
}

/* The input panel of a time plot of sp (kind -1: none yet): a gust in the speed unit (us:
 * ft/s), the throttle dT a plain number, a control deflection in degrees. */
static struct plot_input input_panel(const struct sim_spec *sp, int us)
{
    if (is_gust(sp))
        return (struct plot_input){-1, sp->input, sp->amp, sp->width, us ? "ft/s" : "m/s", NULL};
    if (strcmp(sp->input, "dT") == 0)
        return (struct plot_input){-1, sp->input, sp->amp, sp->width, "-", NULL};
    return (struct plot_input){-1, sp->input, sp->amp * 180.0 / M_PI, sp->width, NULL, NULL};
}

/* "beta(0) = 5 deg", "dR step 1 deg" or "v_w step 3 m/s" for titles and summaries: angles
 * and rates in degrees, inputs (control deflections) in degrees, gusts in the speed unit
 * (us: ft/s); times in the unit tu ("s", "s'"). */
static void describe(const struct sim_spec *sp, const char *tu, int us, char *buf, size_t len)
{
    size_t pos = 0;
    buf[0] = 0;
    double k = 180.0 / M_PI;
    if (sp->kind == SIM_INITIAL) {
        for (int i = 0; i < sp->nx0 && pos < len; i++) {
            double sc;
            const char *u = plot_state_unit(sp->x0_name[i], 0, &sc);
            if (sc == 1)
                u = "";
            else if (strcmp(u, "deg/s") == 0 && strcmp(tu, "s'") == 0)
                u = "deg/s'";
            pos += (size_t)snprintf(buf + pos, len - pos, "%s%s(0) = %.4g%s%s", i ? ", " : "",
                                    sp->x0_name[i], sp->x0[i] * sc, *u ? " " : "", u);
        }
    } else {
        /* the throttle dT is a plain number, a gust a speed, other inputs deflections
         * (value_rule) */
        int plain = strcmp(sp->input, "dT") == 0, g = is_gust(sp);
        const char *u = g ? (us ? " ft/s" : " m/s") : plain ? "" : " deg";
        double a = g || plain ? sp->amp : sp->amp * k;
        if (sp->kind == SIM_DOUBLET)
            snprintf(buf, len, "%s doublet %.4g%s for 2 x %g %s", sp->input, a, u, sp->width,
                     tu);
        else
            snprintf(buf, len, "%s %s %.4g%s", sp->input, cmd_sim_kinds[sp->kind], a, u);
    }
}

/* The unit of state name in sim's JSON (SI): a prime-system model's (time_unit_s > 0)
 * velocities are fractions of U0 and its rates per unit s' = t U0/l (NCSL 287-76); else
 * m/s or ft/s, rad/s, rad. */
static const char *sim_unit(const struct model *mo, const char *name, int us)
{
    double sc;
    const char *u = plot_state_unit(name, us, &sc);
    if (strcmp(u, "deg") == 0)
        return "rad";
    if (strcmp(u, "deg/s") == 0)
        return mo->time_unit_s > 0 ? "rad/s'" : "rad/s";
    return mo->time_unit_s > 0 ? "U0" : u;
}

/* The unit of state name in sim's text table, where angles are in deg and rates in deg/s
 * (deg/s' in a prime system), as a person types them; *scale from the SI value. */
static const char *sim_text_unit(const struct model *mo, const char *name, int us,
                                 double *scale)
{
    const char *u = plot_state_unit(name, us, scale);
    if (strcmp(u, "deg/s") == 0 && mo->time_unit_s > 0)
        return "deg/s'";
    if (strcmp(u, "deg") == 0 || strcmp(u, "deg/s") == 0)
        return u;
    return mo->time_unit_s > 0 ? "U0" : u;
}

static int sim_nonlinear(struct cmd_ctx *c);

int cmd_sim(struct cmd_ctx *c)
{
    if (c->argc > 0 && strcmp(c->argv[0], "nonlinear") == 0)
        return sim_nonlinear(c);
    struct sim_spec sp;
    int k = parse_spec(c, c->argc, c->argv, &sp, NULL);
    if (k < 0)
        return -1;
    const struct model *mo = &c->s->an->model[k];
    /* a prime-system model runs in its own time s' = t U0/l: tmax, dt, the doublet width
     * and every time printed are in s' */
    int prime = mo->time_unit_s > 0;
    const char *tu = prime ? "s'" : "s";
    struct sim_result r;
    char *err = NULL;
    if (sim_run(mo, &sp, &r, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
        return -1;
    }
    int us = vehicle_get(c->s->veh, P_UNITS) == VU_US;
    /* the result: JSON keeps its SI arrays (t, states, units); the time table "series"
     * (deg, deg/s as a person types them) goes to JSON and CSV; text shows each state's
     * peak and final value */
    /* the arrays and the time table are for JSON and export (cmd_run_result runs the
     * handler without c->cmd); text at the executor shows only the peaks and needs none of
     * them (200001 points of 12 states would take hundreds of MB) */
    int bulk = !c->cmd || c->o->json;
    struct res *res = c->result = res_rec();
    res_add(res, "model", NULL, RES_F_JSON, res_str(mo->name));
    res_add(res, "kind", NULL, RES_F_JSON, res_str(cmd_sim_kinds[sp.kind]));
    res_add(res, "dt", NULL, RES_F_JSON, res_num(sp.dt, 6));
    res_add(res, "time_unit", NULL, RES_F_JSON, res_str(tu));
    if (prime)
        res_add(res, "time_unit_s", NULL, RES_F_JSON, res_num(mo->time_unit_s, 6));
    struct res *t = res_add(res, "t", NULL, RES_F_JSON, res_list());
    for (int i = 0; i < r.npts && bulk; i++)
        res_push(t, res_num(r.t[i], 6));
    struct res *st = res_add(res, "states", NULL, RES_F_JSON, res_rec());
    for (int j = 0; j < r.n; j++) {
        struct res *a = res_add(st, mo->state[j], NULL, 0, res_list());
        for (int i = 0; i < r.npts && bulk; i++)
            res_push(a, res_num(r.x[(size_t)i * r.n + j], 6));
    }
    /* JSON stays SI (rad, rad/s) and says so for every state */
    struct res *un = res_add(res, "units", NULL, RES_F_JSON, res_rec());
    for (int j = 0; j < r.n; j++)
        res_add(un, mo->state[j], NULL, 0, res_str(sim_unit(mo, mo->state[j], us)));
    char d[256], b[40];
    describe(&sp, tu, vehicle_get(c->s->veh, P_UNITS) == VU_US, d, sizeof d);
    if (res) {
        res_title(res, "%s: %s response of %s, %s; t = 0 to %g %s, dt = %g %s (%d points)",
                  c->s->veh->name, cmd_sim_kinds[sp.kind], mo->name, d, r.t[r.npts - 1], tu,
                  sp.dt, tu, r.npts);
        if (prime)
            res_caption(res, "prime system: time s' = t U0/l (1 s' = l/U0 = %s s), velocities "
                             "in U0, rates per s'",
                        out_num(b, sizeof b, mo->time_unit_s, 4));
    }
    struct res *pk = res_add(res, "peaks", NULL, RES_F_TEXT, res_table());
    struct res *se = res_add(res, "series", NULL, RES_F_JSON, res_table());
    if (!pk || !se) {
        sim_free(&r);
        return cmd_fail(c, "out of memory");
    }
    res_col(pk, "state", NULL, "state", NULL, RES_C_STR, 0, 0, 0);
    res_col(pk, "unit", NULL, "unit", NULL, RES_C_STR, 0, 0, 0);
    res_col(pk, "peak", NULL, "peak", NULL, RES_C_NUM, 5, 0, 0);
    res_col(pk, "t_peak", NULL, prime ? "t_peak s'" : "t_peak s", NULL, RES_C_NUM, 5, 1, 0);
    res_col(pk, "final", NULL, "final", NULL, RES_C_NUM, 5, 0, 0);
    res_col(se, "t", NULL, "t", tu, RES_C_NUM, 6, 0, 0);
    double *scale = malloc(sizeof *scale * (size_t)(r.n ? r.n : 1));
    if (!scale && res)
        res->failed = 1;
    for (int j = 0; j < r.n && scale; j++) {
        int ip = 0;
        for (int i = 1; i < r.npts; i++)
            if (fabs(r.x[(size_t)i * r.n + j]) > fabs(r.x[(size_t)ip * r.n + j]))
                ip = i;
        const char *u = sim_text_unit(mo, mo->state[j], us, &scale[j]);
        res_col(se, mo->state[j], NULL, mo->state[j], u, RES_C_NUM, 6, 0, 0);
        res_row(pk);
        res_set_str(pk, 0, mo->state[j]);
        res_set_str(pk, 1, u);
        res_set_num(pk, 2, r.x[(size_t)ip * r.n + j] * scale[j]);
        res_set_num(pk, 3, r.t[ip]);
        res_set_num(pk, 4, r.x[(size_t)(r.npts - 1) * r.n + j] * scale[j]);
    }
    for (int i = 0; i < r.npts && scale && bulk; i++) {
        if (res_row(se) < 0)
            break;
        res_set_num(se, 0, r.t[i]);
        for (int j = 0; j < r.n; j++)
            res_set_num(se, j + 1, r.x[(size_t)i * r.n + j] * scale[j]);
    }
    free(scale);
    sim_free(&r);
    return 0;
}

/* ---- plot splane, plot time ---------------------------------------------------------- */

/* "β(0) = 5 deg", "u(0) = 10 ft/s" or "dR step 1 deg" for plot titles: the state's symbol,
 * angles and rates in degrees, velocities in ft/s or m/s (us), a prime-system model's
 * (prime) in U0, its rates per s' and its times in s'. */
static void plot_describe(const struct sim_spec *sp, int us, int prime, char *buf, size_t len)
{
    size_t pos = 0;
    buf[0] = 0;
    const char *tu = prime ? "s'" : "s";
    if (sp->kind == SIM_INITIAL) {
        for (int i = 0; i < sp->nx0 && pos < len; i++) {
            double sc;
            const char *u = plot_state_unit(sp->x0_name[i], us, &sc);
            if (prime)
                u = strcmp(u, "deg/s") == 0 ? "deg/s'" : strcmp(u, "deg") == 0 ? u : "U0";
            pos += (size_t)snprintf(buf + pos, len - pos, "%s%s(0) = %.4g %s", i ? ", " : "",
                                    plot_state_symbol(sp->x0_name[i]), sp->x0[i] * sc, u);
        }
    } else {
        /* as the input panel takes it: the throttle a plain number */
        struct plot_input in = input_panel(sp, us);
        const char *u = !in.unit ? " deg" : strcmp(in.unit, "-") == 0 ? "" : in.unit;
        char ub[16];
        if (*u && *u != ' ')
            snprintf(ub, sizeof ub, " %s", u), u = ub;
        if (sp->kind == SIM_DOUBLET)
            snprintf(buf, len, "%s doublet %.4g%s for 2 x %g %s", sp->input, in.amp, u,
                     sp->width, tu);
        else
            snprintf(buf, len, "%s %s %.4g%s", sp->input, cmd_sim_kinds[sp->kind], in.amp, u);
    }
}


struct splane_arg {
    const char *title;
    struct plot_roots roots[PLOT_MAX_SERIES];
    int n;
    struct plot_splane_extra ex; /* hq regions, the roots before the last edit */
};

static int build_splane(struct strbuf *sb, const struct plot_out *po, void *arg,
                        long *left_out, char **err)
{
    struct splane_arg *a = arg;
    return plot_splane_ex(sb, po, a->title, a->roots, a->n, &a->ex, left_out, err);
}

/* The Dutch-roll regions of class cls and category cat into *h: the minimums of Levels
 * 1-3 as core/hq.c's table gives them (MIL-F-8785C 3.3.1.1). */
static void splane_hq(enum hq_class cls, enum hq_category cat, struct plot_hq_regions *h,
                      char *label, size_t len)
{
    struct hq_input in = {.n_alpha = NAN};
    struct hq_report rep;
    in.has[HQ_M_DUTCH_ROLL] = 1;
    in.m[HQ_M_DUTCH_ROLL] = (struct mode_metrics){.re = -1, .im = 1, .zeta = 0.7, .wn = 1.4};
    hq_grade(&in, cls, cat, &rep);
    h->on = 1;
    for (int L = 0; L < 3; L++) {
        h->zeta[L] = rep.r[HQ_DR_ZETA].lo[L];
        h->zw[L] = rep.r[HQ_DR_ZETA_WN].lo[L];
        h->wn[L] = rep.r[HQ_DR_WN].lo[L];
    }
    snprintf(label, len, "Class %s, Category %s", hq_class_name(cls), hq_category_name(cat));
    h->label = label;
}

/* The roots before the last edit (s->before, when the session has an edit to show) of
 * roots[k] into ex->before[k], followed by continuity (core/track.h); for a default plot
 * only the full models get them, for models named every one. */
static int splane_before(struct cmd_ctx *c, struct splane_arg *a, int named)
{
    const struct session *s = c->s;
    if (!s->has_before)
        return 0;
    const struct analysis *old = s->before, *an = s->an;
    for (int k = 0; k < a->n && old->lin_pending; k++) {
        /* a linearized model plotted: its roots before the edit are built now */
        int kn = analysis_find(an, a->roots[k].model);
        char *err = NULL;
        if (kn >= 0 && an->linear[kn] && analysis_complete(s->before_veh, s->before, &err)) {
            cmd_fail(c, "%s", err);
            free(err);
            return -1;
        }
    }
    for (int k = 0; k < a->n; k++) {
        int kn = analysis_find(an, a->roots[k].model), ko = analysis_find(old, a->roots[k].model);
        if (kn < 0 || ko < 0 || (!named && an->parent[kn][0]))
            continue;
        char *err = NULL;
        struct plot_before *b = &a->ex.before[k];
        int st = track_modes(&old->model[ko], &old->modes[ko], &an->model[kn], &an->modes[kn],
                             &b->track, &err);
        free(err);
        if (st == NUM_ENOMEM)
            return cmd_fail(c, "out of memory");
        if (st == 0) /* else other states: nothing to pair, no hollow markers */
            b->modes = &old->modes[ko];
    }
    return 0;
}

static int plot_splane_cmd(struct cmd_ctx *c)
{
    const struct analysis *an = c->s->an;
    static struct splane_arg a;
    memset(&a, 0, sizeof a);
    const char *file = NULL;
    int row = 0, hq = 0;
    char *hqw[4];
    int nhqw = 0;
    for (int i = 1; i < c->argc; i++) {
        const char *w = c->argv[i];
        enum hq_class hk;
        enum hq_category hg;
        if (strcmp(w, "hq") == 0 && analysis_find(an, "hq") < 0) {
            if (hq)
                return cmd_fail(c, "'hq' given twice");
            hq = 1;
            continue;
        }
        if (hq && nhqw < 4 && (hq_class_parse(w, &hk) == 0 || hq_category_parse(w, &hg) == 0)) {
            hqw[nhqw++] = c->argv[i];
            continue;
        }
        if (strchr(w, '.') || strchr(w, '/')) {
            if (file)
                return cmd_fail(c, "two output files given ('%s', '%s')", file, w);
            file = w;
            continue;
        }
        int k = cmd_need_model(c, w);
        if (k < 0)
            return -1;
        if (a.n >= PLOT_MAX_SERIES)
            return cmd_fail(c, "too many models (at most %d in one plot)", PLOT_MAX_SERIES);
        /* a full model after the first starts a row of its own */
        if (a.n > 0 && an->parent[k][0] == 0)
            row++;
        a.roots[a.n] = (struct plot_roots){an->model[k].name, &an->modes[k], row, an->prime[k]};
        a.n++;
    }
    int named = a.n > 0;
    if (hq) {
        enum hq_class cls = HQ_CLASS_I;
        enum hq_category cat = HQ_CAT_A;
        static char label[64];
        if (cmd_hq_args(c, nhqw, hqw, &cls, &cat))
            return -1;
        splane_hq(cls, cat, &a.ex.hq, label, sizeof label);
    }
    if (a.n == 0) {
        /* every full model (as modes and compare take them), each with its approximations,
         * a row of panels each */
        row = 0;
        for (int k = 0; k < an->n && a.n < PLOT_MAX_SERIES; k++) {
            if (!analysis_is_full(an, k))
                continue;
            const char *full = an->model[k].name;
            a.roots[a.n] = (struct plot_roots){full, &an->modes[k], row, an->prime[k]};
            a.n++;
            for (int i = 0; i < an->n && a.n < PLOT_MAX_SERIES; i++)
                if (strcmp(an->parent[i], full) == 0) {
                    a.roots[a.n] = (struct plot_roots){an->model[i].name, &an->modes[i], row,
                                                       an->prime[i]};
                    a.n++;
                }
            row++;
        }
        if (a.n == 0)
            a.roots[a.n++] = (struct plot_roots){an->model[0].name, &an->modes[0], 0,
                                                 an->prime[0]};
    }
    char title[512];
    size_t pos = (size_t)snprintf(title, sizeof title, "%s: s-plane (", c->s->veh->name);
    for (int i = 0; i < a.n && pos < sizeof title; i++)
        pos += (size_t)snprintf(title + pos, sizeof title - pos, "%s%s", i ? ", " : "",
                                a.roots[i].model);
    if (pos < sizeof title)
        snprintf(title + pos, sizeof title - pos, ")");
    a.title = title;
    if (splane_before(c, &a, named))
        return -1;
    int rc = plotrun_render(c, "splane", "root", file, build_splane, &a);
    if (rc == 0) {
        struct res *m = res_add(c->result, "models", NULL, RES_F_JSON, res_list());
        for (int i = 0; i < a.n; i++)
            res_push(m, res_str(a.roots[i].model));
    }
    return rc;
}

struct time_arg {
    const char *title;
    struct plot_series series[PLOT_MAX_SERIES];
    int n;
    const char *const *states;
    int nstates;
    int us;
    struct plot_input in; /* the input drawn above the states (kind -1: none) */
};

static int build_time(struct strbuf *sb, const struct plot_out *po, void *arg, long *left_out,
                      char **err)
{
    struct time_arg *a = arg;
    return plot_time_in(sb, po, a->title, a->series, a->n, a->states, a->nstates, a->us, &a->in,
                        left_out, err);
}

static int plot_time_nonlinear(struct cmd_ctx *c);

static int plot_time_cmd(struct cmd_ctx *c)
{
    if (c->argc > 1 && strcmp(c->argv[1], "nonlinear") == 0)
        return plot_time_nonlinear(c);
    struct sim_spec sp;
    struct spec_extra ex;
    int k = parse_spec(c, c->argc - 1, c->argv + 1, &sp, &ex);
    if (k < 0)
        return -1;
    const struct analysis *an = c->s->an;
    const struct model *full = &an->model[k];
    int idx[PLOT_MAX_SERIES], n = 0;
    idx[n++] = k;
    if (ex.nwith >= 0) {
        /* parse_with allows at most PLOT_MAX_SERIES - 1 */
        for (int i = 0; i < ex.nwith && n < PLOT_MAX_SERIES; i++) {
            int j = analysis_find(an, ex.with[i]);
            if (!sim_applies(&an->model[j], &sp))
                return cmd_fail(c, "model '%s' cannot take this response (it lacks the %s)",
                                ex.with[i], sp.kind == SIM_INITIAL ? "state" : "input");
            idx[n++] = j;
        }
    } else {
        for (int j = 0; j < an->n && n < PLOT_MAX_SERIES; j++)
            if (strcmp(an->parent[j], full->name) == 0 && sim_applies(&an->model[j], &sp))
                idx[n++] = j;
    }
    static struct sim_result res[PLOT_MAX_SERIES];
    struct time_arg a = {0};
    const char *states[MODEL_MAX_N];
    int ns = ex.nstates;
    for (int i = 0; i < ns; i++)
        states[i] = ex.states[i];
    if (ns == 0)
        for (ns = 0; ns < full->n; ns++)
            states[ns] = full->state[ns];
    /* the size limit before any simulation allocates: time points as sim_run counts them
     * (t = 0, dt, ..., tmax); a grid sim_run refuses is its error */
    double npts = sp.dt > 0 && sp.dt <= sp.tmax ? floor(sp.tmax / sp.dt + 1e-9) + 1 : 0;
    double pts = plot_time_points(n, npts, ns);
    if (npts <= SIM_MAX_POINTS && pts > PLOT_MAX_POINTS)
        return cmd_fail(c, "plot too large: %d model%s x %.0f time points x %d state%s = %.0f "
                           "points (at most %d points per plot): raise dt, lower tmax, or plot "
                           "fewer models or states",
                        n, n == 1 ? "" : "s", npts, ns, ns == 1 ? "" : "s", pts,
                        PLOT_MAX_POINTS);
    int rc = -1, nres = 0;
    for (int i = 0; i < n; i++) {
        char *err = NULL;
        if (sim_run(&an->model[idx[i]], &sp, &res[i], &err)) {
            cmd_fail(c, "%s: %s", an->model[idx[i]].name, err);
            free(err);
            goto done;
        }
        nres++;
        a.series[i].model = an->model[idx[i]].name;
        a.series[i].mo = &an->model[idx[i]];
        a.series[i].res = &res[i];
    }
    a.n = n;
    a.states = states;
    a.nstates = ns;
    a.us = vehicle_get(c->s->veh, P_UNITS) == VU_US;
    a.in = input_panel(&sp, a.us);
    if (sp.kind == SIM_STEP || sp.kind == SIM_DOUBLET)
        a.in.kind = (int)sp.kind;
    char d[256], title[600];
    plot_describe(&sp, a.us, full->time_unit_s > 0, d, sizeof d);
    size_t pos = (size_t)snprintf(title, sizeof title, "%s: %s response, %s (", c->s->veh->name,
                                  cmd_sim_kinds[sp.kind], d);
    for (int i = 0; i < n && pos < sizeof title; i++)
        pos += (size_t)snprintf(title + pos, sizeof title - pos, "%s%s", i ? " vs " : "",
                                a.series[i].model);
    if (pos < sizeof title)
        snprintf(title + pos, sizeof title - pos, ")");
    a.title = title;
    rc = plotrun_render(c, "time", "value", ex.file, build_time, &a);
    if (rc == 0) {
        struct res *m = res_add(c->result, "models", NULL, RES_F_JSON, res_list());
        for (int i = 0; i < n; i++)
            res_push(m, res_str(a.series[i].model));
    }
done:
    for (int i = 0; i < nres; i++)
        sim_free(&res[i]);
    return rc;
}

/* ---- nonlinear responses (sim nonlinear, plot time nonlinear) ------------------------- */

/* One nonlinear case: the vehicle's rigid body (core/rigid.h) trimmed at its reference
 * condition (as 'trim' does), its linearization there (core/linearize.h), the axis (the
 * stability-axis lon or lat model, whose states the perturbations are reported in) and the
 * spec parsed against that model. */
struct nl_case {
    struct rigid_model rm;
    struct trim_spec ts;
    struct trim_result tr;
    struct lin_result lin;
    const struct model *mo; /* &gm (&lin.full12 in a turn or sideslip) */
    struct model gm;        /* lin.lon or lin.lat with the winds as inputs (nl_wind_model) */
    int lat;
    int full; /* 1: wings not level, no lon or lat: full12's states, from the trim's
               * trajectory */
    struct sim_spec sp;
    int nvert; /* the response's passes and near misses of the vertical (nlsim.h) */
    struct nlsim_vertical vert[NLS_MAX_VERT];
    /* body <-> stability axes at the trim (linearize.c; Etkin & Reid §4.4, §4.7) */
    double V, ca, sa, phis[2], psis[2];
};

static const char *const nl_usage =
    "sim nonlinear initial|step|impulse|doublet [lon|lat] ARGS... [tmax T] [dt DT]";
static const char *const nl_plot_usage =
    "plot time nonlinear initial|step|impulse|doublet [lon|lat] ARGS... [with linear] "
    "[STATE...] [FILE]";

/* The axis a state or input name belongs to: 1 lat (r beta p phi, dA dR, the winds v_w
 * w_e), 0 lon (u w q theta, dE dT, u_w w_w w_n w_d), -1 neither. */
static int nl_axis_of(const char *w)
{
    static const char *const lat[] = {"r", "beta", "p", "phi", "dA", "dR", "v_w", "w_e", NULL};
    static const char *const lon[] = {"u",  "w",   "q",   "theta", "pow", "dE",
                                      "dT", "u_w", "w_w", "w_n",   "w_d", NULL};
    size_t n = strcspn(w, "=");
    for (int i = 0; lat[i]; i++)
        if (strlen(lat[i]) == n && strncmp(w, lat[i], n) == 0)
            return 1;
    for (int i = 0; lon[i]; i++)
        if (strlen(lon[i]) == n && strncmp(w, lon[i], n) == 0)
            return 0;
    return -1;
}

/* nc->gm: the axis model (lin.lon or lin.lat) with the winds as inputs after its controls,
 * the wind a field fixed in space whose components along the trim's axes enter as core/sim.h
 * defines the linear models' gusts: a gust u_w, v_w, w_w the model has a state u, beta or w
 * for as -A[:, j] g (-A[:, beta] g/V), an earth-axis wind w_n, w_e, w_d with a component
 * along the model's axes as those columns combined by its stability-axis components
 * (nlsim_gust; doc/theory.md §7). */
static void nl_wind_model(struct nl_case *nc)
{
    static const char *const w[6] = {"u_w", "v_w", "w_w", "w_n", "w_e", "w_d"};
    /* lon with the engine power state when the engine has a lag */
    const struct model *mo = nc->lat ? &nc->lin.lat : nc->lin.lonp.n ? &nc->lin.lonp : &nc->lin.lon;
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
static void nl_axes(struct nl_case *nc)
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
static void nl_perturb(const struct nl_case *nc, const double *x, double *y)
{
    double c = nc->ca, s = nc->sa;
    if (nc->full) { /* absolute: nl_run subtracts the trim's trajectory */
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
 * of attack; the rest as the inverse of nl_perturb. */
static void nl_initial(const struct nl_case *nc, double *dx)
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

/* Parses "KIND [lon|lat] ARGS... [tmax T] [dt DT]" (and for plots "with linear", states and
 * a file) into *nc, trimming and linearizing the vehicle's nonlinear model. 0, or -1 with
 * c->err. */
static int nl_parse(struct cmd_ctx *c, int argc, char **argv, struct nl_case *nc,
                    struct spec_extra *ex)
{
    const char *usage = ex ? nl_plot_usage : nl_usage;
    if (argc < 1) {
        memset(&nc->sp, 0, sizeof nc->sp);
        return cmd_fail(c, "missing response (usage: %s)", usage);
    }
    if (spec_kind(c, argv[0], &nc->sp, ex))
        return -1;
    int i = 1, ax = 1;
    nc->lat = 1;
    if (i < argc && (strcmp(argv[i], "lat") == 0 || strcmp(argv[i], "lon") == 0)) {
        nc->lat = argv[i][1] == 'a';
        i++;
    } else if (i < argc) {
        ax = nl_axis_of(argv[i]); /* < 0: an error unless the axes couple (below) */
        nc->lat = ax != 0;
    }
    const struct vehicle *v = c->s->veh;
    char *err = NULL;
    double turn, beta; /* the vehicle's flight condition ([trim]; doc/theory.md §7) */
    lin_condition(v, &nc->ts, &turn, &beta);
    if (vehicle_get(v, P_TYPE) == VT_STATESPACE)
        return cmd_fail(c, "%s is given as state-space matrices: it has no nonlinear model "
                           "(that needs [longitudinal.coefficients] or [table.*] sections)",
                        v->name);
    if (vehicle_get(v, P_TYPE) == VT_UNDERWATER)
        return cmd_fail(c, "%s is an underwater vehicle: it has no nonlinear model (the rigid "
                           "body with aerodynamics is for aircraft)",
                        v->name);
    if (rigid_from_vehicle(v, &nc->rm, &err)) {
        cmd_fail(c, "%s has no nonlinear model: %s", v->name, err);
        free(err);
        return -1;
    }
    if (lin_trim(&nc->rm, &nc->ts, turn, beta, &nc->tr, &err)) {
        cmd_fail(c, "%s: no trim at its flight condition, so no nonlinear response: %s",
                 v->name, err);
        free(err);
        return -1;
    }
    if (linearize(&nc->rm, nc->tr.x, nc->tr.u, &nc->lin, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
        return -1;
    }
    nl_axes(nc);
    nc->full = !nc->lin.symmetric;
    if (nc->full && i > 1)
        return cmd_fail(c, "%s trims with its wings not level ([trim] turn %g deg/s, beta %g "
                           "deg): the axes couple and the response is in full12's states, not "
                           "%s's (give no axis)",
                        v->name, turn * 180 / M_PI, beta * 180 / M_PI, argv[1]);
    if (!nc->full && ax < 0)
        return cmd_fail(c, "'%s' is neither lon nor lat, nor a state or input of them "
                           "(lat: r beta p phi, dA dR, winds v_w w_e; lon: u w q theta, "
                           "dE dT, winds u_w w_w w_n w_d)",
                        argv[1]);
    if (nc->full) {
        nc->mo = &nc->lin.full12;
    } else {
        nl_wind_model(nc);
        nc->mo = &nc->gm;
    }
    const struct model *mo = nc->mo;
    if (nc->sp.kind != SIM_INITIAL && i < argc && wind_named(argv[i]) &&
        model_input(mo, argv[i]) < 0) {
        if (nc->full)
            return cmd_fail(c, "wind %s: with the wings not level the response is in full12's "
                               "states, whose winds are w_n, w_e, w_d",
                            argv[i]);
        /* the winds with a part in this axis's states at the trim (nl_wind_model) */
        char list[64] = "";
        const struct model *am = nc->lat         ? &nc->lin.lat
                                 : nc->lin.lonp.n ? &nc->lin.lonp
                                                  : &nc->lin.lon;
        for (int k = am->m; k < mo->m; k++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", k > am->m ? " " : "",
                     mo->input[k]);
        return cmd_fail(c, "wind %s has no part in the %s axis's states at the trim (the %s "
                           "axis takes the winds %s)",
                        argv[i], mo->name, mo->name, list);
    }
    if (nc->sp.kind == SIM_INITIAL ? parse_x0(c, mo, argc, argv, &i, &nc->sp, usage)
                                   : parse_input(c, mo, argc, argv, &i, &nc->sp, usage))
        return -1;
    if (is_gust(&nc->sp))
        nc->sp.gust_v = nc->V;
    static struct modes ms;
    if (modes_identify(mo, &ms, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
        return -1;
    }
    sim_defaults(&ms, &nc->sp.tmax, &nc->sp.dt);
    if (spec_tail(c, mo, argc, argv, i, &nc->sp, ex, usage, mo->name))
        return -1;
    double npts = floor(nc->sp.tmax / nc->sp.dt + 1e-9) + 1;
    if (!(nc->sp.dt <= nc->sp.tmax))
        return cmd_fail(c, "dt (%g s) must not exceed tmax (%g s)", nc->sp.dt, nc->sp.tmax);
    if (npts > SIM_MAX_POINTS)
        return cmd_fail(c, "too many time points (%.10g; at most %d): raise dt or lower tmax",
                        npts, SIM_MAX_POINTS);
    return 0;
}

/* Integrates the case (dopri5, the adaptive Dormand-Prince 5(4) with error control and
 * dense output, num/ode.h) and returns the perturbations in the axis model's states in *out
 * (a sim_result of 4 states on sim's grid t = 0, dt, ..., tmax; free with sim_free). An
 * impulse of an input starts the free response from dx = G amp, G = df/du at the trim by
 * central differences, as the linear impulse starts from B amp (core/sim.h). 0, or -1 with
 * c->err. */
static int nl_run(struct cmd_ctx *c, struct nl_case *nc, struct sim_result *out)
{
    struct nlsim_spec ns = {.method = NUM_ODE_DOPRI5, .tmax = nc->sp.tmax, .dt = nc->sp.dt,
                            .kind = NLS_FREE};
    memset(out, 0, sizeof *out);
    if (nc->sp.kind == SIM_INITIAL) {
        nl_initial(nc, ns.dx0);
    } else {
        int in = -1;
        for (int j = 0; j < RB_NU; j++)
            if (strcmp(rigid_input_names[j], nc->sp.input) == 0)
                in = j;
        /* the direction the input moves the rigid body's inputs in: one control, or the
         * earth-axis wind of a gust (nlsim_gust) */
        double dir[RB_NU] = {0}, w[3];
        if (is_gust(&nc->sp) && nlsim_gust(nc->tr.x, nc->tr.alpha, nc->sp.input, w) == 0) {
            memcpy(dir + RB_WN, w, sizeof w);
            memcpy(ns.du, dir, sizeof dir);
        } else if (in >= 0) {
            dir[in] = 1;
        } else {
            return cmd_fail(c, "nonlinear sim: no input '%s'", nc->sp.input);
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
                return cmd_fail(c, "nonlinear sim: the model cannot be evaluated at the trim");
            for (int j = 0; j < RB_NX; j++)
                ns.dx0[j] = (fp[j] - fm[j]) / (2 * h) * nc->sp.amp;
        }
    }
    struct nlsim_result r;
    char *err = NULL;
    if (nlsim_run(&nc->rm, nc->tr.x, nc->tr.u, &ns, &r, &err)) {
        /* the integrator stalls where the vehicle departs: the angle of attack through
         * +-180 deg (the tables jump there), the airspeed lost; a signal stops it as any
         * command */
        if (strcmp(err, "nonlinear sim: interrupted") == 0)
            cmd_fail(c, "interrupted");
        else
            cmd_fail(c, "%s%s", err,
                     strstr(err, "steps before") ? " (the vehicle has departed from the trim's "
                                                   "neighbourhood: lower tmax)"
                                                 : "");
        free(err);
        return -1;
    }
    nc->nvert = r.nvert;
    memcpy(nc->vert, r.vert, sizeof r.vert);
    /* with the wings not level the perturbations are from the trim's own trajectory (in a
     * turn psi, xN, yE move), integrated alike from the trim */
    struct nlsim_result r0 = {0};
    struct nlsim_spec n0 = {.method = ns.method, .tmax = ns.tmax, .dt = ns.dt, .kind = NLS_FREE};
    if (nc->full && nlsim_run(&nc->rm, nc->tr.x, nc->tr.u, &n0, &r0, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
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
        return cmd_fail(c, "out of memory");
    }
    for (int k = 0; k < r.npts; k++) {
        double *y = out->x + (size_t)k * (size_t)n;
        nl_perturb(nc, r.x + (size_t)k * RB_NX, y);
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

/* The note on the i-th pass or near miss of the vertical of nc's response into buf: theta
 * through 90 deg (the Euler angles go on past it, continuous) or near it (phi and psi swing
 * through about 180 deg there, as the Euler angles do near their singularity; Stevens &
 * Lewis §1.3); greek: the plot's symbols. */
static void nl_vert_note(const struct nl_case *nc, int i, int greek, char *buf, size_t len)
{
    const struct nlsim_vertical *v = &nc->vert[i];
    const char *th = greek ? "θ" : "theta", *ph = greek ? "φ" : "phi", *ps = greek ? "ψ" : "psi";
    const char *deg = greek ? "°" : " deg";
    char t[40], m[40];
    out_num(t, sizeof t, v->t, 3);
    const char *way = v->up > 0 ? "up" : "down", *sg = v->up > 0 ? "" : "-";
    /* theta of the note is the attitude's; a lon or full12 response shows its change from
     * the trim, which is at the vertical when that is 90 deg less the trim's theta */
    char t0[40], rel[120] = "";
    if (!nc->lat)
        snprintf(rel, sizeof rel, ": trim %s%s + %s shown",
                 out_num(t0, sizeof t0, nc->tr.x[RB_THETA] * 180 / M_PI, 3), deg, th);
    if (v->miss == 0)
        snprintf(buf, len, "the nose passes straight %s (%s = %s90%s%s) at t = %s s: %s goes "
                           "on past it, %s and %s continuous (principal angles would jump "
                           "180%s)",
                 way, th, sg, deg, rel, t, th, ph, ps, deg);
    else
        snprintf(buf, len, "the nose comes within %s%s of straight %s (%s = %s90%s%s) at t = "
                           "%s s: %s and %s swing through 180%s there, as Euler angles do",
                 out_num(m, sizeof m, v->miss * 180 / M_PI, 2), deg, way, th, sg, deg, rel, t,
                 ph, ps, deg);
}

/* The notes on the vertical of nc's response on the record r (text and JSON "notes"): one a
 * pass or near miss, at most 4, then their count. */
static void nl_vert_notes(const struct nl_case *nc, struct res *r)
{
    char b[400];
    int n = nc->nvert < NLS_MAX_VERT ? nc->nvert : NLS_MAX_VERT;
    for (int i = 0; i < n && i < 4; i++) {
        nl_vert_note(nc, i, 0, b, sizeof b);
        res_note(r, "%s", b);
    }
    if (nc->nvert > 4)
        res_note(r, "and %d more passes or near misses of the vertical", nc->nvert - 4);
}

static int sim_nonlinear(struct cmd_ctx *c)
{
    static struct nl_case nc;
    if (nl_parse(c, c->argc - 1, c->argv + 1, &nc, NULL))
        return -1;
    struct sim_result r;
    if (nl_run(c, &nc, &r))
        return -1;
    const struct model *mo = nc.mo;
    const struct sim_spec *sp = &nc.sp;
    int us = nc.rm.us;
    int bulk = !c->cmd || c->o->json;
    struct res *res = c->result = res_rec();
    res_add(res, "model", NULL, RES_F_JSON, res_str(mo->name));
    res_add(res, "nonlinear", NULL, RES_F_JSON, res_bool(1));
    res_add(res, "kind", NULL, RES_F_JSON, res_str(cmd_sim_kinds[sp->kind]));
    res_add(res, "dt", NULL, RES_F_JSON, res_num(sp->dt, 6));
    res_add(res, "time_unit", NULL, RES_F_JSON, res_str("s"));
    res_add(res, "method", NULL, RES_F_JSON, res_str("dopri5"));
    struct res *tj = res_add(res, "trim", NULL, RES_F_JSON, res_rec());
    res_add(tj, "V", NULL, 0, res_num(nc.ts.V, 6));
    res_add(tj, "h", NULL, 0, res_num(nc.ts.h, 6));
    res_add(tj, "gamma_deg", NULL, 0, res_num(nc.ts.gamma * 180 / M_PI, 6));
    res_add(tj, "phi_deg", NULL, 0, res_num(nc.tr.phi * 180 / M_PI, 6));
    res_add(tj, "alpha_deg", NULL, 0, res_num(nc.tr.alpha * 180 / M_PI, 6));
    res_add(tj, "theta_deg", NULL, 0, res_num(nc.tr.theta * 180 / M_PI, 6));
    res_add(tj, "dE_deg", NULL, 0, res_num(nc.tr.u[RB_DE] * 180 / M_PI, 6));
    res_add(tj, nc.rm.engine ? "throttle" : "thrust", NULL, 0, res_num(nc.tr.u[RB_DT], 6));
    struct res *t = res_add(res, "t", NULL, RES_F_JSON, res_list());
    for (int i = 0; i < r.npts && bulk; i++)
        res_push(t, res_num(r.t[i], 6));
    struct res *st = res_add(res, "states", NULL, RES_F_JSON, res_rec());
    for (int j = 0; j < r.n; j++) {
        struct res *a = res_add(st, mo->state[j], NULL, 0, res_list());
        for (int i = 0; i < r.npts && bulk; i++)
            res_push(a, res_num(r.x[(size_t)i * r.n + j], 6));
    }
    struct res *un = res_add(res, "units", NULL, RES_F_JSON, res_rec());
    for (int j = 0; j < r.n; j++)
        res_add(un, mo->state[j], NULL, 0, res_str(sim_unit(mo, mo->state[j], us)));
    char d[256], b[3][40];
    describe(sp, "s", vehicle_get(c->s->veh, P_UNITS) == VU_US, d, sizeof d);
    if (res) {
        res_title(res, "%s: nonlinear %s response (%s%s), %s; t = 0 to %g s, dt = %g s (%d "
                       "points)",
                  c->s->veh->name, cmd_sim_kinds[sp->kind], mo->name, nc.full ? "" : " axis", d,
                  r.t[r.npts - 1], sp->dt, r.npts);
        res_caption(res, "the %s integrated by dopri5 (relative and absolute "
                         "error 1e-9 per step) from the trim at V = %s %s, alpha %s deg, theta "
                         "%s deg%s; perturbations from the trim%s, the states of the "
                         "linearized %s model",
                    nc.rm.lag ? "rigid body with the engine power lag (13 states)"
                              : "12-state rigid body",
                    out_num(b[0], 40, nc.ts.V, 6), us ? "ft/s" : "m/s",
                    out_num(b[1], 40, nc.tr.alpha * 180 / M_PI, 6),
                    out_num(b[2], 40, nc.tr.theta * 180 / M_PI, 6),
                    !nc.full                       ? ""
                    : nc.tr.xdot[RB_PSI] == 0 ? " in a steady sideslip"
                                                   : " in a coordinated turn",
                    nc.full ? "'s trajectory in body axes (xN, yE along and across its heading)"
                            : " in stability axes",
                    mo->name);
    }
    if (!nc.full && !nc.lat) /* the axis model lon without the altitude lon6 keeps */
        cmd_lon_alt_note(res, &nc.lin.lon, &nc.lin.lon6);
    struct res *pk = res_add(res, "peaks", NULL, RES_F_TEXT, res_table());
    struct res *se = res_add(res, "series", NULL, RES_F_JSON, res_table());
    if (!pk || !se) {
        sim_free(&r);
        return cmd_fail(c, "out of memory");
    }
    res_col(pk, "state", NULL, "state", NULL, RES_C_STR, 0, 0, 0);
    res_col(pk, "unit", NULL, "unit", NULL, RES_C_STR, 0, 0, 0);
    res_col(pk, "peak", NULL, "peak", NULL, RES_C_NUM, 5, 0, 0);
    res_col(pk, "t_peak", NULL, "t_peak s", NULL, RES_C_NUM, 5, 1, 0);
    res_col(pk, "final", NULL, "final", NULL, RES_C_NUM, 5, 0, 0);
    res_col(se, "t", NULL, "t", "s", RES_C_NUM, 6, 0, 0);
    double scale[MODEL_MAX_N];
    for (int j = 0; j < r.n; j++) {
        int ip = 0;
        for (int i = 1; i < r.npts; i++)
            if (fabs(r.x[(size_t)i * r.n + j]) > fabs(r.x[(size_t)ip * r.n + j]))
                ip = i;
        const char *u = sim_text_unit(mo, mo->state[j], us, &scale[j]);
        res_col(se, mo->state[j], NULL, mo->state[j], u, RES_C_NUM, 6, 0, 0);
        res_row(pk);
        res_set_str(pk, 0, mo->state[j]);
        res_set_str(pk, 1, u);
        res_set_num(pk, 2, r.x[(size_t)ip * r.n + j] * scale[j]);
        res_set_num(pk, 3, r.t[ip]);
        res_set_num(pk, 4, r.x[(size_t)(r.npts - 1) * r.n + j] * scale[j]);
    }
    for (int i = 0; i < r.npts && bulk; i++) {
        if (res_row(se) < 0)
            break;
        res_set_num(se, 0, r.t[i]);
        for (int j = 0; j < r.n; j++)
            res_set_num(se, j + 1, r.x[(size_t)i * r.n + j] * scale[j]);
    }
    sim_free(&r);
    nl_vert_notes(&nc, res);
    return 0;
}

static int plot_time_nonlinear(struct cmd_ctx *c)
{
    static struct nl_case nc;
    struct spec_extra ex;
    if (nl_parse(c, c->argc - 2, c->argv + 2, &nc, &ex))
        return -1;
    const struct model *mo = nc.mo;
    static struct sim_result res[2];
    int n = ex.nwith > 0 ? 2 : 1;
    const char *states[MODEL_MAX_N];
    int ns = ex.nstates;
    for (int i = 0; i < ns; i++)
        states[i] = ex.states[i];
    if (ns == 0)
        for (ns = 0; ns < mo->n; ns++)
            states[ns] = mo->state[ns];
    /* in a turn full12's w_n, w_e are along and across the turning heading (linearize.c):
     * as constant inputs a wind that turns with the aircraft, not the nonlinear response's
     * wind fixed in space (nlsim_gust); the two differ at first order */
    if (n == 2 && nc.full && nc.tr.xdot[RB_PSI] != 0 && nc.sp.kind != SIM_INITIAL &&
        (strcmp(nc.sp.input, "w_n") == 0 || strcmp(nc.sp.input, "w_e") == 0))
        return cmd_fail(c, "in a turn full12's %s is a wind along the turning heading, the "
                           "nonlinear response's a wind fixed in space: they are not the same "
                           "input, so there is no linear response to draw ('with linear' takes "
                           "w_d or a control here)",
                        nc.sp.input);
    double npts = floor(nc.sp.tmax / nc.sp.dt + 1e-9) + 1;
    double pts = plot_time_points(n, npts, ns);
    if (pts > PLOT_MAX_POINTS)
        return cmd_fail(c, "plot too large: %.0f points (at most %d per plot): raise dt, lower "
                           "tmax, or plot fewer states",
                        pts, PLOT_MAX_POINTS);
    if (nl_run(c, &nc, &res[0]))
        return -1;
    int rc = -1;
    char *err = NULL;
    if (n == 2 && sim_run(mo, &nc.sp, &res[1], &err)) {
        cmd_fail(c, "linear: %s", err);
        free(err);
        sim_free(&res[0]);
        return -1;
    }
    struct time_arg a = {0};
    a.series[0] = (struct plot_series){"nonlinear", mo, &res[0]};
    a.series[1] = (struct plot_series){"linear", mo, &res[1]};
    a.n = n;
    a.states = states;
    a.nstates = ns;
    a.us = nc.rm.us;
    a.in = input_panel(&nc.sp, a.us);
    if (nc.sp.kind == SIM_STEP || nc.sp.kind == SIM_DOUBLET)
        a.in.kind = (int)nc.sp.kind;
    char d[256], title[600];
    plot_describe(&nc.sp, a.us, 0, d, sizeof d);
    snprintf(title, sizeof title, "%s: nonlinear %s response (%s%s), %s%s", c->s->veh->name,
             cmd_sim_kinds[nc.sp.kind], mo->name, nc.full ? "" : " axis", d,
             n == 2 ? ", against the linearization at the trim" : "");
    a.title = title;
    /* the passes of the vertical: the caption under the title, and the result's notes */
    char cap[1200] = "", b[400];
    int nv = nc.nvert < NLS_MAX_VERT ? nc.nvert : NLS_MAX_VERT;
    for (int i = 0; i < nv && i < 2; i++) {
        nl_vert_note(&nc, i, 1, b, sizeof b);
        snprintf(cap + strlen(cap), sizeof cap - strlen(cap), "%s%s", i ? "; " : "", b);
    }
    if (nc.nvert > 2)
        snprintf(cap + strlen(cap), sizeof cap - strlen(cap), "; and %d more", nc.nvert - 2);
    a.in.caption = nc.nvert > 0 ? cap : NULL;
    rc = plotrun_render(c, "time", "value", ex.file, build_time, &a);
    if (rc == 0) {
        struct res *m = res_add(c->result, "models", NULL, RES_F_JSON, res_list());
        res_push(m, res_str("nonlinear"));
        if (n == 2)
            res_push(m, res_str("linear"));
        nl_vert_notes(&nc, c->result);
        if (n == 2 && !nc.full && !nc.lat) /* the linear lon without lon6's altitude */
            cmd_lon_alt_note(c->result, &nc.lin.lon, &nc.lin.lon6);
    }
    for (int i = 0; i < n; i++)
        sim_free(&res[i]);
    return rc;
}

int cmd_plot(struct cmd_ctx *c)
{
    const char *what = c->argv[0];
    if (strcmp(what, "shape") == 0)
        return cmd_plot_shape(c); /* cmd_shape.c */
    if (strcmp(what, "locus") == 0)
        return cmd_plot_locus(c);
    if (strcmp(what, "sweep") == 0)
        return cmd_plot_sweep(c);
    if (strcmp(what, "contour") == 0)
        return cmd_plot_contour(c);
    if (strcmp(what, "splane") != 0 && strcmp(what, "time") != 0)
        return cmd_fail(c, "unknown plot '%s' (usage: plot splane [MODEL...] [FILE] | plot "
                           "time SIMSPEC ... [FILE] | plot shape MODEL MODE [FILE] | plot "
                           "locus|sweep|contour SWEEP ... [FILE])",
                        what);
    return what[0] == 's' ? plot_splane_cmd(c) : plot_time_cmd(c);
}

/* ---- descriptors (listed in cmd.c's cmd_commands) ------------------------------------ */

const struct cmd_desc cmd_desc_sim = {
    .name = "sim",
    .min_args = 2,
    .max_args = -1,
    .args = "initial MODEL STATE=VALUE... [tmax T] [dt DT]"
            " | step|impulse MODEL INPUT [AMPLITUDE] [tmax T] [dt DT]"
            " | doublet MODEL INPUT AMPLITUDE WIDTH [tmax T] [dt DT]"
            " | nonlinear initial [AXIS] STATE=VALUE... [tmax T] [dt DT]"
            " | nonlinear step|impulse [AXIS] INPUT [AMPLITUDE] [tmax T] [dt DT]"
            " | nonlinear doublet [AXIS] INPUT AMPLITUDE WIDTH [tmax T] [dt DT]",
    .usage = "sim initial|step|impulse|doublet MODEL ARGS... [tmax T] [dt DT]",
    .summary = "Time response of a model to initial conditions, a step, an impulse or a doublet.",
    .help = "initial MODEL STATE=VALUE...: the free response from initial conditions.\n"
            "step|impulse MODEL INPUT [AMPLITUDE]: the response to a step or impulse of one\n"
            "input (amplitude 1 unless given). doublet MODEL INPUT AMPLITUDE WIDTH: +AMPLITUDE\n"
            "for WIDTH s, then -AMPLITUDE for WIDTH s. Angles (states, deflections) are in deg\n"
            "and rates in deg/s unless suffixed rad or rad/s. tmax, dt and WIDTH are in s\n"
            "(optional suffix s; s' for prime-system models) and default from the model's\n"
            "slowest and fastest modes (tmax: 5 times the time to double of a divergence at\n"
            "most). Prints each state's peak and final value in deg and\n"
            "deg/s; JSON gives rad and rad/s and names them in \"units\", and its \"series\"\n"
            "(what 'export csv FILE sim ...' writes) the time table in deg and deg/s.\n"
            "INPUT may also be a gust u_w, v_w or w_w: wind along the model's axes in the\n"
            "vehicle's speed unit, entering through the A column of the state u, v or beta, w\n"
            "or alpha it acts on (the air-relative state is the state minus the wind); the\n"
            "linearized full12, lon6, lat6 take the wind toward north, east, down as their\n"
            "inputs w_n, w_e, w_d (also a speed).\n"
            "nonlinear KIND [lon|lat] ...: the same responses of the vehicle's nonlinear\n"
            "model (coefficient or tabulated vehicles): the 12-state rigid body (13 with an\n"
            "engine power lag) trimmed as 'trim' does, integrated from the trim by dopri5\n"
            "(Dormand-Prince 5(4), adaptive steps with error control, 1e-9 per step, the\n"
            "output grid interpolated within them; a model too stiff to integrate in\n"
            "2,000,000 steps stops with 'too stiff'), reported as perturbations from the trim\n"
            "in the states of the stability-axis model linearized there (lat: r beta p phi;\n"
            "lon: u w q theta, and pow, the engine power in %, with a power lag) on the same\n"
            "time grid. The attitude is integrated as a quaternion, so the vertical is no\n"
            "singularity: the Euler angles come out as a continuous track (phi and psi run\n"
            "on past +-180 deg, theta past +-90 deg where the nose passes the vertical\n"
            "itself), and a pass of the vertical, or a miss within 5 deg where phi and psi\n"
            "swing through 180 deg, is a note with its time (JSON \"notes\"; the caption of\n"
            "'plot time nonlinear'). The axis defaults from the first state or\n"
            "input named; beta=B starts at sideslip B at the trim's airspeed and alpha; an\n"
            "impulse starts from df/du x AMPLITUDE. A gust u_w, w_w (lon) or v_w (lat) is\n"
            "the wind along the trim's stability axes, as the lon and lat models take it,\n"
            "w_n, w_d (lon) and w_e (lat) the wind toward north, down and east: a wind fixed\n"
            "in space (turned into earth axes through the trim's attitude), in the speed\n"
            "unit; the linear response takes the same wind through its A matrix, and the two\n"
            "agree to second order in the amplitude (in a turn full12 takes w_n, w_e along\n"
            "and across the turning heading: a wind turning with it, not the same input, so\n"
            "'with linear' refuses them there). 'plot time nonlinear ... with linear'\n"
            "draws the linear response over it. Where the forces depend on the altitude (a\n"
            "tabulated vehicle in an atmosphere: the F-16), the lon axis's model holds h at\n"
            "the trim's, which lon6 keeps: a note says how far their pairs and real roots\n"
            "are apart (doc/theory.md §9). The trim is at the vehicle's flight\n"
            "condition ([flight] V, [trim] h, gamma, beta, turn); in a turn or a sideslip\n"
            "there is no axis: the perturbations from the trim's trajectory are in full12's\n"
            "states. JSON has sim's keys and \"nonlinear\": true, \"method\" and \"trim\" (V,\n"
            "h, gamma_deg, phi_deg, alpha_deg, theta_deg, dE_deg, thrust or throttle).",
    .examples = (const char *const[]){"sim initial lat beta=5", "sim initial dr beta=0.02rad r=0 tmax 20s",
                                      "sim step lat dR 1deg", "sim impulse dr dR", "sim step lat v_w 1 tmax 60",
                                      "sim doublet lat dA 2deg 1 tmax 30 dt 0.05",
                                      "sim nonlinear initial lat beta=5deg tmax 20",
                                      "sim nonlinear doublet dE 2deg 1 tmax 10",
                                      "sim nonlinear step lat v_w 5 tmax 20", NULL},
    .run = cmd_sim,
    .flags = CMD_NEEDS_VEHICLE | CMD_RESULT,
};

const struct cmd_desc cmd_desc_plot = {
    .name = "plot",
    .min_args = 1,
    .max_args = -1,
    .args = "splane [MODEL...] [hq] [CLASS] [CATEGORY] [FILE]"
            " | time initial MODEL STATE=VALUE... [tmax T] [dt DT] [with COMPANION,...] [STATE...] [FILE]"
            " | time step|impulse MODEL INPUT [AMPLITUDE] [tmax T] [dt DT] [with COMPANION,...]"
            " [STATE...] [FILE]"
            " | time doublet MODEL INPUT AMPLITUDE WIDTH [tmax T] [dt DT] [with COMPANION,...]"
            " [STATE...] [FILE]"
            " | time nonlinear initial [AXIS] STATE=VALUE... [tmax T] [dt DT] [with linear]"
            " [STATE...] [FILE]"
            " | time nonlinear step|impulse [AXIS] INPUT [AMPLITUDE] [tmax T] [dt DT]"
            " [with linear] [STATE...] [FILE]"
            " | time nonlinear doublet [AXIS] INPUT AMPLITUDE WIDTH [tmax T] [dt DT]"
            " [with linear] [STATE...] [FILE]"
            " | shape MODEL MODE [norm STATE] [FILE]"
            " | locus PARAM VALUE VALUE [N] [log] [MODEL...] [FILE]"
            " | sweep PARAM VALUE VALUE [N] [log] QUANTITY... [MODEL...] [FILE]"
            " | contour PARAM VALUE VALUE [N] [log] PARAM VALUE VALUE [N] [log] [of] MODEL MODE"
            " QUANTITY [FILE]",
    .usage = "plot splane [MODEL...] [FILE] | plot time SIMSPEC [with MODEL,...] ...",
    .summary = "Plot the s-plane or time histories to FILE (.png .svg .pdf) or as text; limits: "
               "25 models, 2000000 points.",
    .help = "splane: the roots of the models named (default: every model) in the complex\n"
            "plane; 'plot splane [MODEL...] hq [CLASS] [CATEGORY] [FILE]' shades the\n"
            "Dutch-roll Level 1-3 regions of MIL-F-8785C (CLASS and CATEGORY as 'hq' takes\n"
            "them); after an edit, hollow markers and arrows show where each root was\n"
            "before it. time SIMSPEC: a response as 'sim' takes it\n"
            "(initial|step|impulse|doublet MODEL ...), with the approximations after 'with'\n"
            "drawn beside it and only the\n"
            "STATEs named. time nonlinear SIMSPEC: the nonlinear response as 'sim nonlinear'\n"
            "takes it, 'with linear' the linearized model's response to the same input drawn\n"
            "dashed over it. FILE (.png, .svg or .pdf) goes to the output folder (-o) unless it\n"
            "names a folder; without FILE the plot goes to the screen at a terminal, else it\n"
            "is printed as text. Session options: 'set plot.size WIDTHxHEIGHT' (pixels) and\n"
            "'set plot.dryrun on' (write FILE.gp, gnuplot's script, instead of rendering).\n"
            "shape MODEL MODE: the mode's phasors ('shape' has the numbers).\n"
            "locus NAME FROM TO [N] [log] [MODEL...]: the root locus of a sweep as 'sweep'\n"
            "runs it (default N 201; the full models unless MODELs are named): each branch a\n"
            "line, open circles at FROM, filled ones at TO, NAME's value at 1/4, 1/2 and 3/4,\n"
            "crosses where a pair splits or forms, diamonds at the roots now. sweep NAME FROM\n"
            "TO [N] [log] QUANTITY...: a panel per QUANTITY (re im wd wn zeta period tau\n"
            "t_half t_double|T2 n_half t_settle) against NAME. contour NAME1 A B [N1] NAME2 C D\n"
            "[N2] [of] MODEL MODE QUANTITY: a colour map with contours of the grid ('sweep ... of');\n"
            "for the Dutch roll's zeta the MIL-F-8785C Level 1 minimum (3.3.1.1) drawn bold.",
    .examples = (const char *const[]){"plot splane", "plot splane lat dr s.png",
                                      "plot splane lat hq II-L B dr.png",
                                      "plot time initial lat beta=5deg with dr tmax 20 beta.png",
                                      "plot time step lat dR 1deg with dr,dr_res beta r",
                                      "plot time doublet lat dA 2deg 1 p phi roll.svg",
                                      "plot time nonlinear initial lat beta=15deg tmax 10 with "
                                      "linear nl.png",
                                      "plot time nonlinear step lat v_w 10 tmax 20 with linear "
                                      "gust.png",
                                      "plot shape lat dutch_roll dr.png",
                                      "plot locus Nr -0.5 -5 lat dr locus.png",
                                      "plot sweep Nbeta 0.5 3 zeta wn lat sweep.svg",
                                      "plot contour Nr -0.1 -3 11 Nbeta 0.5 3 11 lat dutch_roll "
                                      "zeta zeta.png",
                                      NULL},
    .run = cmd_plot,
    .flags = CMD_NEEDS_VEHICLE,
};
