/* cmd_trim.c - 'trim': steady straight flight, a steady sideslip or a coordinated turn of
 * the vehicle's nonlinear model (core/rigid.h, trim_solve in core/trim.h); 'linearize': its
 * linear models about such a trim (core/linearize.h) against the analytic ones. Each report
 * is typed fields (numbers with their figures and units), its title and lines laid out
 * from them (res_title_fields, res_caption_fields in io/result.h), so JSON carries what the
 * text shows. Report only; the session is unchanged. */
#include "config.h"

#include "cmd/cmd.h"
#include "cmd/handlers.h"
#include "core/analysis.h"
#include "core/linearize.h"
#include "core/trim.h"
#include "io/numparse.h"
#include "io/out.h"
#include "base/strbuf.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define R2D (180.0 / M_PI) /* degrees per radian */

/* The value of setting key (V, h, gamma, turn, bank) by the number grammar (io/numparse.h):
 * V and h plain numbers in the vehicle's units, gamma and bank angles (deg unless suffixed
 * rad), returned in deg, turn a rate (deg/s unless suffixed rad/s), returned in deg/s. 0,
 * or -1 with a message naming the setting. */
static int number(struct cmd_ctx *c, const char *key, const char *s, double *out)
{
    struct num_rule r = {.kind = strcmp(key, "gamma") == 0 || strcmp(key, "bank") == 0 ||
                                         strcmp(key, "beta") == 0
                                     ? NUM_ANGLE
                                 : strcmp(key, "turn") == 0 ? NUM_RATE
                                                            : NUM_PLAIN,
                         .name = key};
    return cmd_parse_number(c, s, &r, out);
}

static int turn_result(struct cmd_ctx *c, const struct rigid_model *rm,
                       const struct trim_spec *sp, double psidot, const struct trim_result *tr);

/* The notes of where the trim tr lies beyond the model's data (a tabulated model's table
 * variables beyond their breakpoints; a coefficient build-up's alpha more than 10 deg from
 * alpha0, a control beyond 25 deg, in a turn: the build-up is linear, no stall, no control
 * limits; doc/theory.md §7): the JSON list 'extrapolated' of their names, and 'beyond', a
 * record each ({var, value, and lo, hi of the tables or from_alpha0}) whose caption is the
 * note. 0, or -1 out of memory. */
static int extrapolated(struct cmd_ctx *c, struct res *r, const struct rigid_model *rm,
                        const struct trim_result *tr, double h)
{
    struct res *ex = NULL, *by = NULL;
    if (rm->tabulated || tr->phi != 0) {
        ex = res_add(r, "extrapolated", NULL, RES_F_JSON, res_list());
        by = res_add(r, "beyond", NULL, 0, res_list());
    }
    if (rm->tabulated) { /* where the trim needs the tables beyond their breakpoints */
        double at[TV_COUNT] = {tr->alpha * R2D, tr->air.beta * R2D, tr->u[RB_DE] * R2D,
                               tr->u[RB_DA] * R2D, tr->u[RB_DR] * R2D, tr->air.mach, h,
                               tr->u[RB_DT]};
        static const char *const unit[TV_COUNT] = {"deg", "deg", "deg", "deg", "deg",
                                                   NULL, NULL, NULL};
        for (int i = 0; i < TV_COUNT; i++) {
            double lo, hi;
            rigid_tab_range(rm, i, &lo, &hi);
            if (isnan(lo) || (at[i] >= lo - 1e-9 && at[i] <= hi + 1e-9))
                continue;
            res_push(ex, res_str(tab_var_names[i]));
            struct res *e = res_push(by, res_rec());
            res_add(e, "var", NULL, RES_F_JSON, res_str(tab_var_names[i]));
            res_add(e, "value", NULL, RES_F_JSON, res_num_unit(at[i], 4, unit[i]));
            res_add(e, "lo", NULL, RES_F_JSON, res_num(lo, 4));
            res_add(e, "hi", NULL, RES_F_JSON, res_num(hi, 4));
            res_caption_fields(e, "note: {var} = {value} is beyond the tables' {lo} to {hi}: "
                                  "extrapolated");
        }
    } else if (tr->phi != 0) {
        double at[4] = {tr->alpha - rm->alpha0, tr->u[RB_DE], tr->u[RB_DA], tr->u[RB_DR]};
        static const char *const name[4] = {"alpha", "dE", "dA", "dR"};
        for (int i = 0; i < 4; i++) {
            if (fabs(at[i]) * R2D <= (i ? 25 : 10))
                continue;
            res_push(ex, res_str(name[i]));
            struct res *e = res_push(by, res_rec());
            res_add(e, "var", NULL, RES_F_JSON, res_str(name[i]));
            res_add(e, "value", NULL, RES_F_JSON,
                    res_num_unit((i ? at[i] : tr->alpha) * R2D, 4, "deg"));
            if (i == 0) {
                res_add(e, "from_alpha0", NULL, RES_F_JSON, res_num_unit(at[0] * R2D, 3, "deg"));
                res_caption_fields(e, "note: alpha = {value} is {from_alpha0} from the reference "
                                      "alpha0: the linear build-up has no stall");
            } else {
                res_caption_fields(e, "note: {var} = {value}: the linear build-up has no "
                                      "control limits");
            }
        }
    }
    if (!r)
        return cmd_fail(c, "out of memory");
    return 0;
}

/* The trim condition of 'trim' and 'linearize': the vehicle's ([flight] V, [trim] h, gamma,
 * beta, turn; lin_condition) with the settings the words gave (their template: V, h, gamma,
 * beta, turn, bank) over it, as the request *rq of trim_solve: TRIM_BANK when a bank is
 * given, else TRIM_AUTO (the vehicle's rule: a turn where the rate is not 0, a sideslip
 * where beta is not, else straight); *turn_given 1 when a turn rate was given. The numbers
 * are read in the order typed, so the first bad one is told. 0, or -1 with c->err
 * (trim_kind's when a turn has a sideslip). */
static int condition(struct cmd_ctx *c, struct trim_request *rq, int *turn_given)
{
    const struct vehicle *v = c->s->veh;
    const struct cmd_args *a = c->args;
    memset(rq, 0, sizeof *rq);
    lin_condition(v, &rq->at, &rq->turn, &rq->beta);
    rq->kind = TRIM_AUTO;
    *turn_given = 0;
    int nturn = 0;
    for (int i = 0; i < a->n; i++) {
        const char *k = strcmp(a->v[i].key, "v|V") == 0 ? "V" : a->v[i].key;
        double x = 0;
        if (number(c, k, a->v[i].val, &x))
            return -1;
        if (strcmp(k, "V") == 0)
            rq->at.V = x;
        else if (strcmp(k, "h") == 0)
            rq->at.h = x;
        else if (strcmp(k, "gamma") == 0)
            rq->at.gamma = x / R2D;
        else if (strcmp(k, "beta") == 0)
            rq->beta = x / R2D;
        else if (strcmp(k, "turn") == 0)
            rq->turn = x / R2D, *turn_given = 1, nturn++;
        else /* bank */
            rq->bank = x / R2D, rq->kind = TRIM_BANK, nturn++;
    }
    if (nturn > 1)
        return cmd_fail(c, "turn and bank are alternatives: give the turn rate or the bank");
    enum trim_kind kind = TRIM_AUTO;
    char *err = NULL;
    if (trim_kind(rq, &kind, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
        return -1;
    }
    return 0;
}

/* The trim's controls under r as the record 'controls': throttle and power_pct (the power
 * the throttle commands, %; with a lag the state pow) with an engine, thrust, dE_deg,
 * dA_deg, dR_deg. */
static void trim_controls(struct res *r, const struct rigid_model *rm,
                          const struct trim_result *tr)
{
    struct res *ct = res_add(r, "controls", NULL, RES_F_JSON, res_rec());
    if (rm->engine) {
        res_add(ct, "throttle", NULL, 0, res_num(tr->u[RB_DT], 6));
        res_add(ct, "power_pct", NULL, 0, res_num_unit(rigid_power_cmd(rm, tr->u), 6, "%"));
    }
    res_add(ct, "thrust", NULL, 0, res_num_unit(tr->air.thrust, 6, rm->us ? "lbf" : "N"));
    res_add(ct, "dE_deg", NULL, 0, res_num_unit(tr->u[RB_DE] * R2D, 6, "deg"));
    res_add(ct, "dA_deg", NULL, 0, res_num_unit(tr->u[RB_DA] * R2D, 6, "deg"));
    res_add(ct, "dR_deg", NULL, 0, res_num_unit(tr->u[RB_DR] * R2D, 6, "deg"));
}

/* The air at the trim under r: qbar, mach, rho and rho_source (where the density comes
 * from: [flight] rho, Stevens & Lewis's air-data computer or the 1976 atmosphere). */
static void trim_air(struct res *r, const struct rigid_model *rm, const struct trim_result *tr)
{
    res_add(r, "qbar", NULL, RES_F_JSON,
            res_num_unit(tr->air.qbar, 6, rm->us ? "lbf/ft^2" : "Pa"));
    res_add(r, "mach", NULL, RES_F_JSON, res_num(tr->air.mach, 4));
    res_add(r, "rho", NULL, RES_F_JSON,
            res_num_unit(tr->air.rho, 6, rm->us ? "slug/ft^3" : "kg/m^3"));
    res_add(r, "rho_source", NULL, RES_F_JSON,
            res_str(!isnan(rm->rho) ? "[flight] rho"
                    : rm->adc       ? "Stevens & Lewis's air-data computer"
                                    : "1976 standard atmosphere"));
}

int cmd_trim(struct cmd_ctx *c)
{
    const struct vehicle *v = c->s->veh;
    struct trim_request rq;
    int turn_given;
    if (condition(c, &rq, &turn_given))
        return -1;
    if (turn_given && rq.turn == 0 && rq.beta == 0)
        rq.kind = TRIM_TURN; /* 'trim turn 0': the six equations and the turn's report */
    enum trim_kind kind = TRIM_AUTO;
    struct rigid_model rm;
    struct trim_result tr;
    char *err = NULL;
    if (rigid_from_vehicle(v, &rm, &err) || trim_kind(&rq, &kind, &err) ||
        trim_solve(&rm, &rq, &tr, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
        return -1;
    }
    const struct trim_spec sp = rq.at;
    if (kind == TRIM_TURN)
        return turn_result(c, &rm, &sp, rq.turn, &tr);
    if (kind == TRIM_BANK)
        return turn_result(c, &rm, &sp, tr.xdot[RB_PSI], &tr);
    if (kind == TRIM_SIDESLIP) /* a steady sideslip: banked, beta, dA, dR not 0 */
        return turn_result(c, &rm, &sp, 0, &tr);
    const char *lu = rm.us ? "ft" : "m", *vu = rm.us ? "ft/s" : "m/s";
    struct res *r = c->result = res_rec();
    res_add(r, "vehicle", NULL, RES_F_JSON, res_str(v->name));
    res_add(r, "converged", NULL, RES_F_JSON, res_bool(1));
    res_add(r, "V", NULL, RES_F_JSON, res_num_unit(sp.V, 6, vu));
    res_add(r, "h", NULL, RES_F_JSON, res_num_unit(sp.h, 6, lu));
    res_add(r, "gamma_deg", NULL, RES_F_JSON, res_num_unit(sp.gamma * R2D, 6, "deg"));
    res_add(r, "alpha_deg", NULL, RES_F_JSON, res_num_unit(tr.alpha * R2D, 6, "deg"));
    res_add(r, "beta_deg", NULL, RES_F_JSON, res_num_unit(tr.air.beta * R2D, 6, "deg"));
    res_add(r, "theta_deg", NULL, RES_F_JSON, res_num_unit(tr.theta * R2D, 6, "deg"));
    trim_controls(r, &rm, &tr);
    res_add(r, "CL", NULL, RES_F_JSON, res_num(tr.air.CL, 6));
    res_add(r, "CD", NULL, RES_F_JSON, res_num(tr.air.CD, 6));
    trim_air(r, &rm, &tr);
    res_add(r, "residual", NULL, RES_F_JSON, res_num(tr.residual, 6));
    res_add(r, "iterations", NULL, RES_F_JSON, res_int(tr.iters));
    if (!r)
        return cmd_fail(c, "out of memory");
    res_title_fields(r, "{vehicle}: trimmed in straight flight at V = {V}, h = {h}, gamma = "
                        "{gamma_deg} ({iterations} iterations, residual {residual:2<1e-10})");
    res_caption_fields(r, "alpha {alpha_deg}, theta {theta_deg}, beta 0 deg");
    if (rm.engine)
        res_caption_fields(r, "dE {controls.dE_deg}, throttle {controls.throttle} (power "
                              "{controls.power_pct}, thrust {controls.thrust} along body x at "
                              "Mach {mach}), dA 0 deg, dR 0 deg");
    else
        res_caption_fields(r, "dE {controls.dE_deg}, thrust {controls.thrust} along body x, dA "
                              "0 deg, dR 0 deg");
    res_caption_fields(r, "CL {CL}, CD {CD}, qbar {qbar}, rho {rho} ({rho_source})");
    return extrapolated(c, r, &rm, &tr, sp.h);
}

/* The report of a coordinated turn, or of a steady sideslip (psidot 0, phi not 0): the
 * straight trim's keys (beta, dA and dR now nonzero), the turn's (turn_rate_deg_s,
 * phi_deg, n, p, q, r in rad/s, and where it turns n_level_turn = 1/cos(phi) and
 * turn_radius = V cos(gamma)/|psidot|), the six residual accelerations and their largest
 * (accel_max, angular_accel_max) and the trimmed state. */
static int turn_result(struct cmd_ctx *c, const struct rigid_model *rm,
                       const struct trim_spec *sp, double psidot, const struct trim_result *tr)
{
    const struct vehicle *v = c->s->veh;
    const char *lu = rm->us ? "ft" : "m", *vu = rm->us ? "ft/s" : "m/s";
    const double *x = tr->x, *xd = tr->xdot;
    int slip = psidot == 0 && tr->phi != 0; /* a steady sideslip */
    struct res *r = c->result = res_rec();
    res_add(r, "vehicle", NULL, RES_F_JSON, res_str(v->name));
    res_add(r, "flight", NULL, RES_F_JSON,
            res_str(slip ? "steady sideslip" : "coordinated turn"));
    res_add(r, "converged", NULL, RES_F_JSON, res_bool(1));
    res_add(r, "V", NULL, RES_F_JSON, res_num_unit(sp->V, 6, vu));
    res_add(r, "h", NULL, RES_F_JSON, res_num_unit(sp->h, 6, lu));
    res_add(r, "gamma_deg", NULL, RES_F_JSON, res_num_unit(sp->gamma * R2D, 6, "deg"));
    res_add(r, "turn_rate_deg_s", NULL, RES_F_JSON, res_num_unit(psidot * R2D, 6, "deg/s"));
    res_add(r, "alpha_deg", NULL, RES_F_JSON, res_num_unit(tr->alpha * R2D, 6, "deg"));
    res_add(r, "beta_deg", NULL, RES_F_JSON, res_num_unit(tr->beta * R2D, 6, "deg"));
    res_add(r, "theta_deg", NULL, RES_F_JSON, res_num_unit(tr->theta * R2D, 6, "deg"));
    res_add(r, "phi_deg", NULL, RES_F_JSON, res_num_unit(tr->phi * R2D, 6, "deg"));
    res_add(r, "n", NULL, RES_F_JSON, res_num(tr->n, 6));
    if (psidot != 0) { /* Stevens & Lewis §3.6: a level turn's n = 1/cos(phi), R = V/psidot */
        res_add(r, "n_level_turn", NULL, RES_F_JSON, res_num(1 / cos(tr->phi), 6));
        res_add(r, "turn_radius", NULL, RES_F_JSON,
                res_num_unit(sp->V * cos(sp->gamma) / fabs(psidot), 6, lu));
    }
    res_add(r, "p", NULL, RES_F_JSON, res_num(x[RB_P], 6));
    res_add(r, "q", NULL, RES_F_JSON, res_num(x[RB_Q], 6));
    res_add(r, "r", NULL, RES_F_JSON, res_num(x[RB_R], 6));
    trim_controls(r, rm, tr);
    res_add(r, "CL", NULL, RES_F_JSON, res_num(tr->air.CL, 6));
    res_add(r, "CD", NULL, RES_F_JSON, res_num(tr->air.CD, 6));
    res_add(r, "CY", NULL, RES_F_JSON, res_num(tr->air.CY, 3));
    trim_air(r, rm, tr);
    res_add(r, "residual", NULL, RES_F_JSON, res_num(tr->residual, 6));
    res_add(r, "iterations", NULL, RES_F_JSON, res_int(tr->iters));
    static const int RI[6] = {RB_U, RB_V, RB_W, RB_P, RB_Q, RB_R};
    static const char *const RN[6] = {"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"};
    struct res *rs = res_add(r, "residuals", NULL, RES_F_JSON, res_rec());
    for (int i = 0; i < 6; i++)
        res_add(rs, RN[i], NULL, 0, res_num(xd[RI[i]], 6));
    double famax = fmax(fmax(fabs(xd[RB_U]), fabs(xd[RB_V])), fabs(xd[RB_W]));
    double mmax = fmax(fmax(fabs(xd[RB_P]), fabs(xd[RB_Q])), fabs(xd[RB_R]));
    char au[16];
    snprintf(au, sizeof au, "%s/s^2", lu);
    res_add(r, "accel_max", NULL, RES_F_JSON, res_num_unit(famax, 2, au));
    res_add(r, "angular_accel_max", NULL, RES_F_JSON, res_num_unit(mmax, 2, "rad/s^2"));
    struct res *st = res_add(r, "state", NULL, RES_F_JSON, res_rec());
    for (int i = 0; i < rigid_nx(rm); i++)
        res_add(st, rigid_state_names[i], NULL, 0,
                res_num_unit(x[i], 6, i == RB_W ? vu : NULL)); /* "w 6.9 m/s" */
    if (!r)
        return cmd_fail(c, "out of memory");
    res_title_fields(r, slip ? "{vehicle}: trimmed in a {flight} at V = {V}, h = {h}, gamma = "
                               "{gamma_deg}, sideslip {beta_deg} ({iterations} iterations, "
                               "residual {residual:2<1e-10})"
                             : "{vehicle}: trimmed in a {flight} at V = {V}, h = {h}, gamma = "
                               "{gamma_deg}, turn rate {turn_rate_deg_s} ({iterations} "
                               "iterations, residual {residual:2<1e-10})");
    if (slip)
        res_caption_fields(r, "bank phi {phi_deg} (gravity's side component against the side "
                              "force), load factor n {n}: straight flight");
    else if (psidot != 0)
        res_caption_fields(r, "bank phi {phi_deg}, load factor n {n} (1/cos phi "
                              "{n_level_turn}), turn radius {turn_radius}");
    else
        res_caption_fields(r, "bank phi 0 deg, load factor n {n}: no turn (straight flight)");
    res_caption_fields(r, "alpha {alpha_deg}, beta {beta_deg}, theta {theta_deg}; p {p}, q {q}, "
                          "r {r} rad/s");
    if (rm->engine)
        res_caption_fields(r, "dE {controls.dE_deg}, dA {controls.dA_deg}, dR {controls.dR_deg}, "
                              "throttle {controls.throttle} (thrust {controls.thrust} at Mach "
                              "{mach}, power {controls.power_pct})");
    else
        res_caption_fields(r, "dE {controls.dE_deg}, dA {controls.dA_deg}, dR {controls.dR_deg}, "
                              "thrust {controls.thrust} along body x");
    /* the side force within rounding of 0 shows as 0 */
    static const char *const cy[2][2] = {
        {"CL {CL}, CD {CD}, CY {CY} (side force: the turn is coordinated), qbar {qbar}",
         "CL {CL}, CD {CD}, CY 0 (side force: the turn is coordinated), qbar {qbar}"},
        {"CL {CL}, CD {CD}, CY {CY} (side force: the bank's weight component balances it), "
         "qbar {qbar}",
         "CL {CL}, CD {CD}, CY 0 (side force: the bank's weight component balances it), qbar "
         "{qbar}"}};
    res_caption_fields(r, cy[slip][fabs(tr->air.CY) < 1e-10]);
    /* residual accelerations below 1e-10 show as "<= 1e-10" */
    struct strbuf tpl = {0};
    sb_printf(&tpl, "state: u {state.u}, v {state.v}, w {state.w}; residual accelerations "
                    "|u' v' w'| <= %s, |p' q' r'| <= %s",
              famax < 1e-10 ? (rm->us ? "1e-10 ft/s^2" : "1e-10 m/s^2") : "{accel_max}",
              mmax < 1e-10 ? "1e-10 rad/s^2" : "{angular_accel_max}");
    res_caption_fields(r, sb_str(&tpl));
    res_sbcheck(r, &tpl);
    sb_free(&tpl);
    return extrapolated(c, r, rm, tr, sp->h);
}

int cmd_lon_alt_note(struct res *r, const struct model *lon, const struct model *lon6)
{
    struct lin_alt_gap g;
    char *err = NULL, b[4][40];
    if (!r || !lon || !lon6 || lon->n == 0 || lon6->n == 0)
        return 0;
    if (lin_alt_gap(lon, lon6, &g, &err)) {
        /* out of memory: the result would lack its note, so it is incomplete (the command
         * fails with "out of memory"); a model that cannot be solved says so elsewhere */
        if (!err || strstr(err, "out of memory"))
            res_set_failed(r);
        free(err);
        return 0;
    }
    if (!g.coupled)
        return 0;
    struct strbuf sb = {0};
    sb_printf(&sb, "%s leaves out the altitude (held at the trim's), on which the density "
                   "and the thrust depend; lon6 keeps it:", lon->name);
    if (!isnan(g.osc_wd_pct))
        sb_printf(&sb, " %s's %s has a damped frequency %s %% %s than lon6's", lon->name,
                  g.osc, out_num(b[0], 40, fabs(g.osc_wd_pct), 2),
                  g.osc_wd_pct < 0 ? "lower" : "higher");
    if (!isnan(g.real_pct))
        sb_printf(&sb, "%s its %s root %s is %s %% from lon6's %s",
                  isnan(g.osc_wd_pct) ? "" : ",", g.real, out_num(b[1], 40, g.real_lon, 4),
                  out_num(b[2], 40, g.real_pct, 2), out_num(b[3], 40, g.real_lon6, 4));
    sb_printf(&sb, " (for the slow modes and responses longer than a few seconds, use "
                   "lon6)");
    res_note(r, "%s", sb_str(&sb));
    res_sbcheck(r, &sb);
    sb_free(&sb);
    return 0;
}

/* The largest |lambda_a - lambda_b|/|lambda_b| over the modes of ma found by name in mb,
 * or NAN when none is. */
static double max_root_diff(const struct modes *ma, const struct modes *mb)
{
    double d = NAN;
    for (int i = 0; i < ma->n; i++) {
        const struct mode *x = &ma->mode[i], *y = modes_find(mb, x->name);
        if (!y)
            continue;
        double e = cabs(x->lambda - y->lambda) / cabs(y->lambda);
        d = isnan(d) ? e : fmax(d, e);
    }
    return d;
}

/* The template (res_caption_fields) of the roots of model name under the result's
 * 'models' as one line "NAME (AXES): mode root, ..." into sb. */
static void roots_line(struct strbuf *sb, const char *name, const char *axes,
                       const struct modes *ms)
{
    sb_printf(sb, "%s (%s):", name, axes);
    for (int i = 0; i < ms->n; i++) {
        const char *m = name;
        if (ms->mode[i].oscillatory)
            /* no-break spaces (U+00A0) keep a pair whole where the text wraps */
            sb_printf(sb, " {models.%s.modes.%d.mode} {models.%s.modes.%d.re}\u00a0±\u00a0"
                          "{models.%s.modes.%d.im}j",
                      m, i, m, i, m, i);
        else
            sb_printf(sb, " {models.%s.modes.%d.mode} {models.%s.modes.%d.re}", m, i, m, i);
        sb_printf(sb, i + 1 < ms->n ? "," : "");
    }
}

/* The modes of ms as a JSON list of {mode, re, im} under o. */
static void roots_json(struct res *o, const struct modes *ms)
{
    struct res *arr = res_add(o, "modes", NULL, 0, res_list());
    for (int i = 0; i < ms->n; i++) {
        struct res *e = res_push(arr, res_rec());
        res_add(e, "mode", NULL, 0, res_str(ms->mode[i].name));
        res_add(e, "re", NULL, 0, res_num(ms->mode[i].m.re, 4));
        res_add(e, "im", NULL, 0, res_num(ms->mode[i].m.im, 4));
    }
}

/* The title and lines of linearize's report r from its fields: the trim (tr, turning at
 * psidot), the differences' quality, the condition the analytic models are of, the roots
 * of the nm models mine (ms, and diff from the analytic ones), what lon leaves out. */
static void linearize_lines(const struct cmd_ctx *c, struct res *r,
                            const struct rigid_model *rm, const struct trim_result *tr,
                            const struct lin_result *lin, double psidot,
                            const struct model *const *mine, const struct modes *ms,
                            const double *diff, int nm)
{
    if (psidot == 0 && tr->phi != 0)
        res_title_fields(r, "{vehicle}: linearized about the steady sideslip at V = {V}, h = {h}, "
                            "gamma = {gamma_deg}, sideslip {beta_deg} (bank {phi_deg}, alpha "
                            "{alpha_deg})");
    else if (tr->phi != 0)
        res_title_fields(r, "{vehicle}: linearized about the coordinated turn at V = {V}, h = "
                            "{h}, gamma = {gamma_deg}, turn rate {turn_rate_deg_s} (bank "
                            "{phi_deg}, alpha {alpha_deg})");
    else
        res_title_fields(r, "{vehicle}: linearized about the trim at V = {V}, h = {h}, gamma = "
                            "{gamma_deg} (alpha {alpha_deg})");
    res_caption_fields(r, rm->hx != 0
                              ? "central differences, truncation estimate {truncation<1e-9}; "
                                "lon/lat coupling {coupling<1e-9} (scaled blocks: lon rows in "
                                "lat columns {coupling_blocks.lon_lat<1e-9}, lat rows in lon "
                                "columns {coupling_blocks.lat_lon<1e-9}; 0 in symmetric flight "
                                "but for the engine rotor's angular momentum HX, which couples "
                                "pitch and yaw rates)"
                              : "central differences, truncation estimate {truncation<1e-9}; "
                                "lon/lat coupling {coupling<1e-9} (scaled blocks: lon rows in "
                                "lat columns {coupling_blocks.lon_lat<1e-9}, lat rows in lon "
                                "columns {coupling_blocks.lat_lon<1e-9}; 0 in symmetric "
                                "flight)");
    if (rm->tabulated)
        res_caption_fields(r, rm->lag && lin->symmetric
                                  ? "the tabulated model (doc/theory.md §9), the engine's power "
                                    "lag residualized in lon (the power at its command; full12 "
                                    "and lon6 have the state pow); throttle {controls.dT}, dE "
                                    "{controls.dE_deg}"
                              : rm->lag ? "the tabulated model (doc/theory.md §9), the engine's "
                                         "power lag as full12's state pow; throttle "
                                         "{controls.dT}, dE {controls.dE_deg}"
                              : rm->engine ? "the tabulated model (doc/theory.md §9), the "
                                            "engine's thrust static (no power lag); throttle "
                                            "{controls.dT}, dE {controls.dE_deg}"
                                          : "the tabulated model (doc/theory.md §9); throttle "
                                            "{controls.dT}, dE {controls.dE_deg}");
    else
        res_caption_fields(r, "the reference condition (alpha0 = {alpha0_deg}) is level flight "
                              "at W = {W_ref}; the vehicle weighs {weight}");
    for (int k = 0; k < nm; k++) {
        struct strbuf sb = {0};
        roots_line(&sb, mine[k]->name, k ? "stability axes" : "body axes", &ms[k]);
        if (k && rm->tabulated)
            sb_printf(&sb, c->args->n ? " (the tabulated vehicle's %s is that at its own condition)"
                                   : " (the vehicle's %s model: this linearization)",
                      mine[k]->name);
        else if (k && isnan(diff[k]))
            sb_printf(&sb, " (no analytic %s model to compare)", mine[k]->name);
        else if (k)
            sb_printf(&sb, "; against the analytic %s: roots differ by "
                           "{models.%s.max_root_diff_analytic<1e-6} relative at most",
                      mine[k]->name, mine[k]->name);
        res_caption_fields(r, sb_str(&sb));
        res_sbcheck(r, &sb);
        sb_free(&sb);
    }
    if (!lin->symmetric)
        res_caption(r, "lon, lat, lon6, lat6: no decoupled models exist with the wings not "
                       "level (the axes couple): full12 is the linearization here");
    else
        cmd_lon_alt_note(r, &lin->lon, &lin->lon6);
}

int cmd_linearize(struct cmd_ctx *c)
{
    const struct vehicle *v = c->s->veh;
    struct trim_request rq;
    int turn_given;
    if (condition(c, &rq, &turn_given))
        return -1;
    const struct trim_spec sp = rq.at;
    struct rigid_model rm;
    struct trim_result tr;
    static struct lin_result lin;
    char *err = NULL;
    if (rigid_from_vehicle(v, &rm, &err) || trim_solve(&rm, &rq, &tr, &err) ||
        linearize(&rm, tr.x, tr.u, &lin, &err)) {
        cmd_fail(c, "%s", err);
        free(err);
        return -1;
    }
    double psidot = tr.phi != 0 ? tr.xdot[RB_PSI] : 0; /* the turn rate trimmed */
    const struct model *mine[3] = {&lin.full12, &lin.lon, &lin.lat};
    int nm = lin.symmetric ? 3 : 1;
    double diff[3] = {NAN, NAN, NAN};
    struct modes ms[3];
    for (int k = 0; k < nm; k++) {
        int a = analysis_find(c->s->an, mine[k]->name);
        if (modes_identify(mine[k], &ms[k], &err)) {
            cmd_fail(c, "%s", err);
            free(err);
            return -1;
        }
        if (k)
            diff[k] = a >= 0 && !rm.tabulated ? max_root_diff(&ms[k], &c->s->an->modes[a]) : NAN;
    }
    const char *vu = rm.us ? "ft/s" : "m/s", *lu = rm.us ? "ft" : "m", *fu = rm.us ? "lbf" : "N";
    struct res *r = c->result = res_rec();
    res_add(r, "vehicle", NULL, RES_F_JSON, res_str(v->name));
    res_add(r, "V", NULL, RES_F_JSON, res_num_unit(sp.V, 6, vu));
    res_add(r, "h", NULL, RES_F_JSON, res_num_unit(sp.h, 6, lu));
    res_add(r, "gamma_deg", NULL, RES_F_JSON, res_num_unit(sp.gamma * R2D, 6, "deg"));
    res_add(r, "beta_deg", NULL, RES_F_JSON, res_num_unit(tr.beta * R2D, 6, "deg"));
    res_add(r, "turn_rate_deg_s", NULL, RES_F_JSON, res_num_unit(psidot * R2D, 6, "deg/s"));
    res_add(r, "phi_deg", NULL, RES_F_JSON, res_num_unit(tr.phi * R2D, 6, "deg"));
    res_add(r, "alpha_deg", NULL, RES_F_JSON, res_num_unit(tr.alpha * R2D, 6, "deg"));
    res_add(r, "coupling", NULL, RES_F_JSON, res_num(lin.coupling, 2));
    struct res *cb = res_add(r, "coupling_blocks", NULL, RES_F_JSON, res_rec());
    res_add(cb, "lon_lat", NULL, 0, res_num(lin.lonlat, 3));
    res_add(cb, "lat_lon", NULL, 0, res_num(lin.latlon, 3));
    res_add(r, "truncation", NULL, RES_F_JSON, res_num(lin.trunc, 2));
    res_add(r, "symmetric", NULL, RES_F_JSON, res_bool(lin.symmetric));
    /* the analytic models are those of the reference condition: level flight there carries
     * W = qbar S (CL0 + CD0 tan(alpha0)) (doc/theory.md §7) */
    double a0 = rm.alpha0, Wref = 0.5 * tr.air.rho * sp.V * sp.V * rm.S *
                                  (rm.c.CL0 + rm.c.CD0 * tan(a0));
    if (rm.tabulated) { /* the trim's throttle (or thrust) and elevator */
        struct res *ct = res_add(r, "controls", NULL, RES_F_JSON, res_rec());
        res_add(ct, "dT", NULL, 0, res_num(tr.u[RB_DT], 6));
        res_add(ct, "dE_deg", NULL, 0, res_num_unit(tr.u[RB_DE] * R2D, 6, "deg"));
    } else {
        res_add(r, "alpha0_deg", NULL, RES_F_JSON, res_num_unit(a0 * R2D, 6, "deg"));
        res_add(r, "W_ref", NULL, RES_F_JSON, res_num_unit(Wref, 6, fu));
        res_add(r, "weight", NULL, RES_F_JSON, res_num_unit(rm.m * rm.g, 6, fu));
    }
    struct res *mo = res_add(r, "models", NULL, RES_F_JSON, res_rec());
    for (int k = 0; k < nm; k++) {
        struct res *o = res_add(mo, mine[k]->name, NULL, 0, res_rec());
        roots_json(o, &ms[k]);
        if (k)
            res_add(o, "max_root_diff_analytic", NULL, 0, res_num(diff[k], 2));
    }
    if (!r)
        return cmd_fail(c, "out of memory");
    linearize_lines(c, r, &rm, &tr, &lin, psidot, mine, ms, diff, nm);
    return 0;
}

/* ---- descriptors (listed in cmd.c's cmd_commands) ------------------------------------ */

const struct cmd_desc cmd_desc_trim = {
    .name = "trim",
    .args = "[v|V SPEED] [h ALT] [gamma DEG] [beta DEG] [turn RATE] [bank DEG]",
    .summary = "Trim the nonlinear model of a coefficient or tabulated vehicle in straight "
               "flight, a steady sideslip or a coordinated turn (the session is unchanged).",
    .help = "The coefficient sections taken as a nonlinear build-up about the reference\n"
            "condition (doc/theory.md §7), thrust along the body x-axis as a trim unknown;\n"
            "or the [table.*] sections of a tabulated vehicle and its engine's throttle\n"
            "(doc/theory.md §9); --json then adds controls.throttle, controls.power_pct (the\n"
            "engine power the throttle commands, %: with a power lag, the state pow at its\n"
            "equilibrium) and 'extrapolated', the table variables the trim needs beyond\n"
            "their breakpoints.\n"
            "V or v (the vehicle's speed unit), h (its length unit), gamma (the climb angle;\n"
            "an angle, DEG: deg unless suffixed rad), beta and turn default to the\n"
            "vehicle's flight condition, [flight] V and [trim] h, gamma, beta, turn (0\n"
            "unless set: level at sea level).\n"
            "beta DEG (turn 0) trims a steady straight sideslip: the bank, alpha, dE, dA, dR\n"
            "and thrust from the six equations, the body rates 0 (doc/theory.md §7).\n"
            "turn RATE (deg/s unless suffixed rad/s; positive to the right) trims a steady\n"
            "coordinated turn (bank DEG instead: the turn that banks the body axes so): alpha, beta, dE, dA, dR and thrust from all six force and\n"
            "moment equations, the bank from Stevens & Lewis's turn-coordination constraint\n"
            "(no side force: the ball centred), p, q, r from the turn rate and the Euler\n"
            "angles (doc/theory.md §7); it reports the bank phi, the load factor n\n"
            "(|aerodynamic + thrust force|/weight) and the body rates; --json adds flight,\n"
            "turn_rate_deg_s, phi_deg, n, n_level_turn (1/cos phi) and turn_radius, p, q, r\n"
            "(rad/s), CY, residuals, accel_max, angular_accel_max and state.\n"
            "JSON of every trim: vehicle, V, h, gamma_deg, alpha_deg, beta_deg, theta_deg,\n"
            "controls, CL, CD, qbar, mach, rho, rho_source, residual, iterations; a turn's or\n"
            "a tabulated model's 'beyond' lists each extrapolation {var, value, lo, hi or\n"
            "from_alpha0}.\n"
            "A coefficient vehicle's build-up is linear (no stall, no control limits): a\n"
            "turn more than 10 deg of alpha from alpha0, or a control beyond 25 deg, is\n"
            "noted and listed in 'extrapolated'. Too tight a turn is an error naming the\n"
            "equation, or with an engine the thrust it lacks (how many times the maximum,\n"
            "throttle 1's thrust at the turn's Mach number). A tabulated vehicle that does\n"
            "not trim in straight flight is told what it lacks at the condition: the lift\n"
            "(the CL the weight needs against the most the tables' alpha and dE give, with\n"
            "the thrust that holds the speed), or the thrust (how many times the engine's\n"
            "maximum, throttle 1's thrust and the drag at the trim's Mach number and\n"
            "altitude; or less than idle, in a descent), and the tables it extrapolates.",
    .examples = (const char *const[]){"trim", "trim v 110", "trim v 100 h 1000 gamma 3",
                                      "trim turn 5", "trim bank 30", "trim beta 5", NULL},
    .run = cmd_trim,
    .flags = CMD_NEEDS_VEHICLE,
};

const struct cmd_desc cmd_desc_linearize = {
    .name = "linearize",
    .args = "[v|V SPEED] [h ALT] [gamma DEG] [beta DEG] [turn RATE] [bank DEG]",
    .summary = "Linearize the nonlinear model about a trim (straight, a sideslip or a "
               "coordinated turn): full12, lon and lat roots, coupling, difference from the "
               "analytic models.",
    .help = "Trims as 'trim' does (V, h, gamma, beta, turn default to the vehicle's [flight]\n"
            "V and [trim] h, gamma, beta, turn), then takes central-difference Jacobians of\n"
            "the 12-state rigid body there (13 with an engine power lag, residualized in the\n"
            "4th-order lon); reports the roots of full12 (body axes), the\n"
            "lon/lat coupling (the scaled norm of the off-diagonal blocks over the whole\n"
            "matrix's) and the two blocks' norms (lon rows in lat columns, lat rows in lon\n"
            "columns: 0 in symmetric flight), the truncation estimate, and in wings-level\n"
            "flight the roots of the 4th-order lon and lat (rotated to stability axes) and\n"
            "how far they are from the analytic models built from the same coefficients at\n"
            "the reference condition; a note where lon leaves out the altitude that lon6\n"
            "keeps (the density or the thrust depend on h: a tabulated vehicle in an\n"
            "atmosphere), with how far their pairs and real roots are apart (JSON\n"
            "'notes'). In a turn or a sideslip (wings not level) the\n"
            "4th-order and the 6-state models do not exist: the axes couple, full12 is the\n"
            "model. JSON: vehicle, V, h, gamma_deg, beta_deg, turn_rate_deg_s, phi_deg,\n"
            "alpha_deg, coupling, coupling_blocks {lon_lat, lat_lon}, truncation, symmetric,\n"
            "alpha0_deg, W_ref and weight (a coefficient vehicle's reference condition) or\n"
            "controls {dT, dE_deg} (a tabulated one's trim), models {full12, lon, lat: modes\n"
            "[{mode, re, im}], max_root_diff_analytic}. Report\n"
            "only: the session is unchanged ('set turn RATE' makes the session's models\n"
            "follow a turn).",
    .examples = (const char *const[]){"linearize", "linearize v 120 gamma 3", "linearize turn 10",
                                      "linearize bank 30", "linearize beta 5", NULL},
    .run = cmd_linearize,
    .flags = CMD_NEEDS_VEHICLE,
};
