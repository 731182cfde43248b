/* plot_sweep.c - gnuplot scripts of sweeps: root loci, mode quantities against the swept
 * parameter, contours over a grid of two. Pure text generation; strings from outside go
 * through plot_quote. */
#include "config.h"

#include "plot/plot_sweep.h"
#include "base/err.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const LCOL[] = {"#1f4e9c", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                   "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
#define NLCOL 10

static int ok(double x)
{
    return isfinite(x) && fabs(x) <= PLOT_MAX_ABS;
}

/* Characters of UTF-8 text. */
static int tlen(const char *s)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        n += (*p & 0xc0) != 0x80;
    return n;
}

/* The stride that draws at most PLOT_SWEEP_MAX_LINE points of n. */
static int line_stride(int n)
{
    int s = (n + PLOT_SWEEP_MAX_LINE - 1) / PLOT_SWEEP_MAX_LINE;
    return s < 1 ? 1 : s;
}

/* The point indices drawn of n: 0, s, 2s, ..., and n - 1. */
#define FOR_DRAWN(i, n, s)                                                                     \
    for (int i = 0, last_ = 0; !last_; last_ = i == (n) - 1, i = i + (s) < (n) ? i + (s) : (n) - 1)

/* Whether branch b has a point without its model (NAN: a gap of the sweep) after point i0
 * up to point i1: the line breaks there, even where the gap falls between drawn points. */
static int gap_between(const struct sweep_result *r, int b, int i0, int i1)
{
    for (int i = i0 + 1; i <= i1; i++)
        if (isnan(r->branch[b].re[i]))
            return 1;
    return 0;
}

/* The style of branch b: its colour index, whether solid (a full model's). */
static int branch_color(const struct plot_sweep_in *in, int b)
{
    const struct sweep_result *r = in->r;
    int m = r->branch[b].model;
    if (in->full[m]) {
        /* the full model's groups in order, across the full models */
        int gi = 0, seen[ANALYSIS_MAX_MODELS * MODEL_MAX_N] = {0};
        for (int a = 0; a < r->nbranch; a++) {
            if (!in->full[r->branch[a].model] || seen[in->grp[a]])
                continue;
            seen[in->grp[a]] = 1;
            if (in->grp[a] == in->grp[b])
                return gi % NLCOL;
            gi++;
        }
        return 0;
    }
    int ng = 0, seen[ANALYSIS_MAX_MODELS * MODEL_MAX_N] = {0};
    for (int a = 0; a < r->nbranch; a++)
        if (in->full[r->branch[a].model] && !seen[in->grp[a]]) {
            seen[in->grp[a]] = 1;
            ng++;
        }
    int k = 0;
    for (int mm = 0; mm < m; mm++)
        k += !in->full[mm];
    return (ng + k) % NLCOL;
}

/* The title of branch b's line in the key, or NULL when another line of its group or
 * model carries it. */
static const char *branch_key(const struct plot_sweep_in *in, int b, char *buf, size_t len)
{
    const struct sweep_result *r = in->r;
    int m = r->branch[b].model;
    for (int a = 0; a < b; a++)
        if (r->branch[a].model == m && (!in->full[m] || in->grp[a] == in->grp[b]))
            return NULL;
    if (in->full[m])
        snprintf(buf, len, "%s %s", r->model[m], in->ghead[in->grp[b]]);
    else
        snprintf(buf, len, "%s (approximation)", r->model[m]);
    return buf;
}

static void val_text(char *buf, size_t len, double x)
{
    snprintf(buf, len, "%.4g", x);
}

/* ---- the root locus -------------------------------------------------------------------- */

/* The frame of a locus plot: the plot area inside the canvas (pixels; characters for a text
 * plot, whose character is taken twice as tall as wide) and the view of the roots. */
struct locus_frame {
    int simple;             /* a text plot (gnuplot's dumb terminal) */
    double W, H;            /* the canvas */
    double cw, ch;          /* a character's width and height */
    double x0, x1, y0, y1;  /* the plot area */
    struct plot_view v;     /* the axes' ranges */
};

/* The labels placed so far on a locus (plot_place_label keeps them apart) and the points
 * they must not cover, in the plot area's units. */
struct locus_labels {
    struct plot_box placed[512];
    int np;
    double pts[1024][2];
    int npts;
};

/* The frame of the locus of r on po: every drawn point in view, equal scales. */
static void locus_frame(const struct plot_out *po, const struct sweep_result *r,
                        struct locus_frame *f)
{
    int simple = po->type == PT_DUMB;
    f->simple = simple;
    f->W = po->width, f->H = po->height;
    f->cw = simple ? 1 : po->type == PT_PDF ? 5.2 : 6.3;
    f->ch = simple ? 2 : po->type == PT_PDF ? 11 : 14;
    if (simple)
        f->H *= 2; /* a character is twice as tall as wide */
    f->x0 = simple ? 10 : 78, f->x1 = f->W - (simple ? 2 : 230);
    f->y0 = simple ? 6 : 4.2 * f->ch + 40, f->y1 = f->H - (simple ? 4 : 3.2 * f->ch);
    double aspect = (f->x1 - f->x0) / (f->y1 - f->y0);
    double xmin = 0, xmax = 0, ymax = 0;
    for (int b = 0; b < r->nbranch; b++)
        for (int i = 0; i < r->n; i++) {
            double re = r->branch[b].re[i], im = r->branch[b].im[i];
            if (!ok(re) || !ok(im))
                continue;
            xmin = fmin(xmin, re);
            xmax = fmax(xmax, re);
            ymax = fmax(ymax, fabs(im));
        }
    double bx[2] = {xmin, xmax}, by[2] = {ymax, -ymax};
    plot_splane_view(bx, by, 2, aspect, &f->v);
}

/* The data blocks of the branches ($b0, $b1, ...: a line broken where the model is missing
 * or a value is not plottable, counted in *left_out) and their first and last points where
 * their model exists ($start, $end). */
static void locus_branches(struct strbuf *sb, const struct sweep_result *r, long *left_out)
{
    int n = r->n, st = line_stride(n);
    for (int b = 0; b < r->nbranch; b++) {
        sb_printf(sb, "$b%d << EOD\n", b);
        int prev = 0, broken = 0;
        FOR_DRAWN(i, n, st)
        {
            double re = r->branch[b].re[i], im = r->branch[b].im[i];
            if (i > 0 && !broken && gap_between(r, b, prev, i)) {
                sb_printf(sb, "\n"); /* no model in between: the line breaks */
                broken = 1;
            }
            prev = i;
            if (isnan(re))
                continue;
            if (ok(re) && ok(im)) {
                sb_printf(sb, "%.8g %.8g\n", re, im);
                broken = 0;
            } else {
                (*left_out)++;
                sb_printf(sb, "\n");
                broken = 1;
            }
        }
        sb_printf(sb, "EOD\n");
    }
    /* the first and last points of each branch where its model exists */
    sb_printf(sb, "$start << EOD\n");
    for (int b = 0; b < r->nbranch; b++) {
        int f = r->branch[b].first;
        if (ok(r->branch[b].re[f]) && ok(r->branch[b].im[f]))
            sb_printf(sb, "%.8g %.8g\n", r->branch[b].re[f], r->branch[b].im[f]);
    }
    sb_printf(sb, "EOD\n$end << EOD\n");
    for (int b = 0; b < r->nbranch; b++) {
        int l = n - 1;
        while (l > 0 && isnan(r->branch[b].re[l]))
            l--;
        if (ok(r->branch[b].re[l]) && ok(r->branch[b].im[l]))
            sb_printf(sb, "%.8g %.8g\n", r->branch[b].re[l], r->branch[b].im[l]);
    }
    sb_printf(sb, "EOD\n");
}

/* The block of the roots now ($cur, a pair's both members); their count (a pair once). */
static int locus_current(struct strbuf *sb, const struct plot_sweep_in *in)
{
    const struct sweep_result *r = in->r;
    sb_printf(sb, "$cur << EOD\n");
    int ncur = 0;
    for (int m = 0; m < r->nmodel; m++) {
        const struct modes *ms = in->cur_modes[m];
        for (int k = 0; ms && k < ms->n; k++) {
            const struct mode_metrics *mm = &ms->mode[k].m;
            if (!ok(mm->re) || !ok(mm->im))
                continue;
            sb_printf(sb, "%.8g %.8g\n", mm->re, mm->im);
            if (mm->im > 0)
                sb_printf(sb, "%.8g %.8g\n", mm->re, -mm->im);
            ncur++;
        }
    }
    sb_printf(sb, "EOD\n");
    return ncur;
}

/* The block of the zeta rays of the Dutch-roll minimums ($z; MIL-F-8785C 3.3.1.1 Table VI),
 * long enough to leave the view. */
static void locus_rays(struct strbuf *sb, const struct plot_view *v)
{
    double L = 4 * fmax(-v->xl, fmax(v->yr, v->xr - v->xl));
    static const double zr[] = {0.08, 0.19};
    sb_printf(sb, "$z << EOD\n");
    for (int k = 0; k < 2; k++) {
        double w = sqrt(1 - zr[k] * zr[k]);
        sb_printf(sb, "%.6g %.6g\n0 0\n%.6g %.6g\n\n", -zr[k] * L, w * L, -zr[k] * L, -w * L);
    }
    sb_printf(sb, "EOD\n");
}

/* The title, the margins, the ranges and the axes' labels (time unit tu), and the key, grid
 * and unstable half-plane of the frame. */
static void locus_axes(struct strbuf *sb, const struct plot_sweep_in *in,
                       const struct locus_frame *f, const char *tu)
{
    const struct plot_view *v = &f->v;
    sb_printf(sb, "set title ");
    plot_quote(sb, in->title);
    sb_printf(sb, "\n");
    if (f->simple)
        sb_printf(sb, "set lmargin %d\nset rmargin %d\nset tmargin 2\nset bmargin 7\n",
                  (int)f->x0, (int)(f->W - f->x1));
    else
        sb_printf(sb, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n"
                      "set bmargin at screen %.5f\nset tmargin at screen %.5f\n",
                  f->x0 / f->W, f->x1 / f->W, f->y0 / f->H, f->y1 / f->H);
    sb_printf(sb, "set xrange [%.6g:%.6g]\nset yrange [%.6g:%.6g]\n", v->xl, v->xr, v->yl, v->yr);
    char xl[64], yl[64];
    snprintf(xl, sizeof xl, "real part σ (1/%s)", tu);
    snprintf(yl, sizeof yl, "imaginary part ω (rad/%s)", tu);
    sb_printf(sb, "set xlabel ");
    plot_quote(sb, xl);
    sb_printf(sb, "\nset ylabel ");
    plot_quote(sb, yl);
    sb_printf(sb, "\n");
    if (f->simple) {
        sb_printf(sb, "set key below\nset yzeroaxis lt 0\nset xzeroaxis lt 0\n");
        return;
    }
    sb_printf(sb, "set key at screen %.5f,%.5f left top Left reverse box opaque samplen 2.5 "
                  "spacing 1.15 font ',9'\n",
              (f->x1 + 12) / f->W, f->y1 / f->H);
    sb_printf(sb, "set object 1 rect from 0,%.6g to %.6g,%.6g behind fc rgb '#fde8e8' fs "
                  "solid 1.0 noborder\n",
              v->yl, v->xr, v->yr);
    sb_printf(sb, "set grid xtics ytics lc rgb '#e0e0e0' lt 1\n"
                  "set yzeroaxis lt 1 lc rgb '#404040' lw 1.2\n"
                  "set xzeroaxis lt 1 lc rgb '#a0a0a0' lw 0.8\n"
                  "set style textbox opaque noborder margins 0.5,0.5\n");
}

/* The parameter's value at 1/4, 1/2 and 3/4 of the sweep along the full models' branches:
 * a dot and a label each, placed apart from each other and from the branches' ends (into
 * lb, which starts empty). */
static void locus_values(struct strbuf *sb, const struct plot_sweep_in *in,
                         const struct locus_frame *f, struct locus_labels *lb)
{
    const struct sweep_result *r = in->r;
    const struct plot_view *v = &f->v;
    int n = r->n;
    double sx = (f->x1 - f->x0) / (v->xr - v->xl), sy = (f->y1 - f->y0) / (v->yr - v->yl);
    lb->np = lb->npts = 0;
    for (int b = 0; b < r->nbranch && lb->npts < 1000; b++) {
        lb->pts[lb->npts][0] = (r->branch[b].re[0] - v->xl) * sx;
        lb->pts[lb->npts++][1] = (r->branch[b].im[0] - v->yl) * sy;
        lb->pts[lb->npts][0] = (r->branch[b].re[n - 1] - v->xl) * sx;
        lb->pts[lb->npts++][1] = (r->branch[b].im[n - 1] - v->yl) * sy;
    }
    static const double fr[] = {0.25, 0.5, 0.75};
    int nlab = 0;
    for (int b = 0; b < r->nbranch; b++) {
        if (!in->full[r->branch[b].model])
            continue;
        for (int k = 0; k < 3 && lb->np < 500; k++) {
            int i = (int)lround(fr[k] * (n - 1));
            double re = r->branch[b].re[i], im = r->branch[b].im[i];
            if (im < 0 || !ok(re) || !ok(im) || re < v->xl || re > v->xr || im > v->yr)
                continue;
            /* a real root drawn twice (both members of a split on the axis) once */
            char t[40];
            val_text(t, sizeof t, r->value[i]);
            double rx = (re - v->xl) * sx, ry = (im - v->yl) * sy;
            struct plot_box bx2;
            int off = plot_place_label(lb->placed, lb->np, (const double(*)[2])lb->pts, lb->npts,
                                       4, rx, ry, tlen(t) * f->cw * 0.9, f->ch * 0.9,
                                       f->x1 - f->x0, f->y1 - f->y0, &bx2);
            lb->placed[lb->np++] = bx2;
            const char *col = LCOL[branch_color(in, b)];
            sb_printf(sb, "set object %d circle at %.6g,%.6g size screen 0.0035 front fc rgb "
                          "'%s' fs solid noborder\n",
                      10 + nlab, re, im, col);
            sb_printf(sb, "set label %d '%s' at %.6g,%.6g left tc rgb '%s' font ',8' boxed "
                          "front\n",
                      10 + nlab, t, v->xl + bx2.x / sx, v->yl + (bx2.y + bx2.h / 2) / sy, col);
            if (off)
                sb_printf(sb, "set arrow from %.6g,%.6g to %.6g,%.6g nohead lw 0.5 lc rgb "
                              "'%s'\n",
                          v->xl + (bx2.x + bx2.w / 2) / sx,
                          v->yl + (bx2.y > ry ? bx2.y : bx2.y + bx2.h) / sy, re, im, col);
            nlab++;
        }
    }
}

/* The breakaway and break-in points of the full models' events ($ev): a cross on the real
 * axis, the value in a label below it joined to it, placed apart from those of lb. Returns
 * their count. */
static int locus_events(struct strbuf *sb, const struct plot_sweep_in *in,
                        const struct locus_frame *f, struct locus_labels *lb)
{
    const struct sweep_result *r = in->r;
    const struct plot_view *v = &f->v;
    double sx = (f->x1 - f->x0) / (v->xr - v->xl), sy = (f->y1 - f->y0) / (v->yr - v->yl);
    static char evt[64][64];
    static double evx[64][5];
    sb_printf(sb, "$ev << EOD\n");
    int nev = 0;
    for (int q = 0; q < r->nevent && lb->np < 500 && nev < 64; q++) {
        const struct sweep_event *e = &r->event[q];
        if (e->kind != SWEEP_EV_CHARACTER || !in->full[r->branch[e->branch].model] ||
            r->branch[e->branch].im[e->from_complex ? e->point - 1 : e->point] <= 0)
            continue;
        const struct sweep_branch *br = &r->branch[e->branch];
        double re = e->from_complex ? br->re[e->point - 1] : br->re[e->point];
        if (!ok(re))
            continue;
        sb_printf(sb, "%.8g 0\n", re);
        char t[64];
        snprintf(t, sizeof t, "%s = %.4g", in->param, e->value);
        double rx = (re - v->xl) * sx, ry = (0 - v->yl) * sy;
        struct plot_box bx2;
        plot_place_label(lb->placed, lb->np, (const double(*)[2])lb->pts, lb->npts, 5, rx,
                         ry - 2.2 * f->ch, tlen(t) * f->cw * 0.9, f->ch * 0.9, f->x1 - f->x0,
                         f->y1 - f->y0, &bx2);
        lb->placed[lb->np++] = bx2;
        /* the labels go after the block */
        snprintf(evt[nev], sizeof evt[nev], "%s", t);
        evx[nev][0] = v->xl + (bx2.x + bx2.w / 2) / sx;
        evx[nev][1] = v->yl + (bx2.y > ry ? bx2.y : bx2.y + bx2.h) / sy;
        evx[nev][2] = v->xl + bx2.x / sx;
        evx[nev][3] = v->yl + (bx2.y + bx2.h / 2) / sy;
        evx[nev][4] = re;
        nev++;
    }
    sb_printf(sb, "EOD\n");
    for (int k = 0; k < nev; k++) {
        sb_printf(sb, "set arrow from %.6g,%.6g to %.6g,0 nohead lw 0.6 lc rgb '#303030'\n",
                  evx[k][0], evx[k][1], evx[k][4]);
        sb_printf(sb, "set label ");
        plot_quote(sb, evt[k]);
        sb_printf(sb, " at %.6g,%.6g left tc rgb '#202020' font ',8' boxed front\n", evx[k][2],
                  evx[k][3]);
    }
    return nev;
}

/* The two caption lines under the plot: what the lines and markers are, and the rays
 * (ncur: whether the roots now are drawn). */
static void locus_caption(struct strbuf *sb, const struct plot_sweep_in *in,
                          const struct locus_frame *f, int ncur)
{
    const struct sweep_result *r = in->r;
    char cap[400];
    snprintf(cap, sizeof cap, "Lines: the roots as %s goes from %.4g to %.4g%s%s (○ start, ● "
             "end; dots: %s at 1/4, 1/2, 3/4 of the sweep; ×: a pair splits or forms). Dashed rays:",
             in->param, r->value[0], r->value[r->n - 1], *in->unit ? " " : "", in->unit,
             in->param);
    sb_printf(sb, "set label ");
    plot_quote(sb, cap);
    sb_printf(sb, " at screen 0.01,%.5f left font ',9'\n", (1.9 * f->ch) / f->H);
    snprintf(cap, sizeof cap, "ζ = 0.08 and 0.19, the MIL-F-8785C Level 1 Dutch-roll minimum "
             "damping (3.3.1.1, Table VI: Cat B and C; Cat A). Shaded: unstable.%s",
             ncur ? " ◇: the roots now." : "");
    sb_printf(sb, "set label ");
    plot_quote(sb, cap);
    sb_printf(sb, " at screen 0.01,%.5f left font ',9'\n", (0.7 * f->ch) / f->H);
}

/* The plot command: the rays, a line per branch (a full model's solid, an approximation's
 * dashed; one key entry per group), the start and end markers, the events' crosses (nev)
 * and the roots now (ncur). */
static void locus_plot(struct strbuf *sb, const struct plot_sweep_in *in, int simple, int nev,
                       int ncur)
{
    const struct sweep_result *r = in->r;
    sb_printf(sb, "plot ");
    if (!simple)
        sb_printf(sb, "$z u 1:2 w l dt 2 lw 1.2 lc rgb '#d08020' t 'ζ = 0.08, 0.19', \\\n     ");
    for (int b = 0; b < r->nbranch; b++) {
        int full = in->full[r->branch[b].model];
        char key[2 * MODEL_NAME_MAX + 3 * MODE_NAME_MAX + 32];
        const char *k = branch_key(in, b, key, sizeof key);
        if (simple)
            sb_printf(sb, "%s$b%d u 1:2 w l lt %d ", b ? ", \\\n     " : "", b,
                      branch_color(in, b) + 1);
        else
            sb_printf(sb, "%s$b%d u 1:2 w l lw %s dt %s lc rgb '%s' ", b ? ", \\\n     " : "", b,
                      full ? "2.5" : "1.5", full ? "1" : "(8,4)", LCOL[branch_color(in, b)]);
        if (k) {
            sb_printf(sb, "t ");
            plot_quote(sb, k);
        } else {
            sb_printf(sb, "notitle");
        }
    }
    int n = r->n;
    char t1[80], t2[80];
    snprintf(t1, sizeof t1, "%s = %.4g%s%s (start)", in->param, r->value[0], *in->unit ? " " : "",
             in->unit);
    snprintf(t2, sizeof t2, "%s = %.4g%s%s (end)", in->param, r->value[n - 1],
             *in->unit ? " " : "", in->unit);
    if (simple) {
        sb_printf(sb, ", \\\n     $start u 1:2 w p pt 1 t ");
        plot_quote(sb, t1);
        sb_printf(sb, ", \\\n     $end u 1:2 w p pt 2 t ");
        plot_quote(sb, t2);
    } else {
        sb_printf(sb, ", \\\n     $start u 1:2 w p pt 6 ps 1.4 lw 1.5 lc rgb '#202020' t ");
        plot_quote(sb, t1);
        sb_printf(sb, ", \\\n     $end u 1:2 w p pt 7 ps 1.2 lc rgb '#202020' t ");
        plot_quote(sb, t2);
    }
    if (nev > 0)
        sb_printf(sb, ", \\\n     $ev u 1:2 w p pt 2 ps 1.6 lw 2 lc rgb '#000000' t 'split or "
                      "coalescence'");
    if (ncur && in->has_cur) {
        char t3[80];
        snprintf(t3, sizeof t3, "now: %s = %.4g", in->param, in->cur);
        sb_printf(sb, ", \\\n     $cur u 1:2 w p pt %s t ", simple ? "3" : "12 ps 2 lw 2 lc rgb '#000000'");
        plot_quote(sb, t3);
    }
    sb_printf(sb, "\n");
}

int plot_locus(struct strbuf *sb, const struct plot_out *po, const struct plot_sweep_in *in,
               long *left_out, char **err)
{
    const struct sweep_result *r = in->r;
    if (!r || r->nbranch < 1 || r->n < 2)
        return err_set(err, "plot locus: nothing to draw");
    *left_out = 0;
    plot_terminal(sb, po);
    struct locus_frame f;
    locus_frame(po, r, &f);
    /* data: one block per branch, the start and end markers, the current roots, the rays */
    locus_branches(sb, r, left_out);
    int ncur = locus_current(sb, in);
    locus_rays(sb, &f.v);
    locus_axes(sb, in, &f, in->prime ? "s'" : "s");
    int nev = 0;
    if (!f.simple) {
        static struct locus_labels lb;
        locus_values(sb, in, &f, &lb);
        nev = locus_events(sb, in, &f, &lb);
        locus_caption(sb, in, &f, ncur);
    }
    locus_plot(sb, in, f.simple, nev, ncur);
    return 0;
}

/* ---- quantities against the parameter -------------------------------------------------- */

/* The value of quantity q of branch b at point i (NAN where undefined). */
static double branch_q(const struct sweep_result *r, int b, int i, const char *q)
{
    const struct sweep_branch *br = &r->branch[b];
    struct mode md;
    memset(&md, 0, sizeof md);
    mode_metrics(CMPLX(br->re[i], fabs(br->im[i])), 0, &md.m);
    md.m.zeta = br->zeta[i];
    md.m.wn = br->wn[i];
    md.oscillatory = br->im[i] != 0;
    if (!md.oscillatory && strcmp(q, "zeta") == 0)
        return NAN; /* a real root's +-1 says nothing a plot of damping wants */
    double x = NAN;
    mode_quantity(&md, q, &x);
    return x;
}

/* Whether branch b at point i is the lower member of a pair (drawn by its mate). */
static int lower_member(const struct sweep_result *r, int b, int i)
{
    const struct sweep_branch *x = &r->branch[b];
    if (!(x->im[i] < 0))
        return 0;
    for (int a = 0; a < r->nbranch; a++)
        if (a != b && r->branch[a].model == x->model && r->branch[a].im[i] == -x->im[i] &&
            r->branch[a].re[i] == x->re[i])
            return 1;
    return 0;
}

static const char *q_label(const char *q, const char *tu, char *buf, size_t len)
{
    if (strcmp(q, "zeta") == 0)
        snprintf(buf, len, "damping ratio ζ");
    else if (strcmp(q, "wn") == 0)
        snprintf(buf, len, "natural frequency ωn (rad/%s)", tu);
    else if (strcmp(q, "wd") == 0 || strcmp(q, "im") == 0)
        snprintf(buf, len, "damped frequency ωd (rad/%s)", tu);
    else if (strcmp(q, "re") == 0)
        snprintf(buf, len, "real part σ (1/%s)", tu);
    else if (strcmp(q, "tau") == 0)
        snprintf(buf, len, "time constant τ (%s)", tu);
    else if (strcmp(q, "period") == 0)
        snprintf(buf, len, "period (%s)", tu);
    else if (strcmp(q, "t_half") == 0)
        snprintf(buf, len, "time to half (%s)", tu);
    else if (strcmp(q, "t_double") == 0)
        snprintf(buf, len, "time to double T2 (%s)", tu);
    else if (strcmp(q, "n_half") == 0)
        snprintf(buf, len, "cycles to half");
    else
        snprintf(buf, len, "%s", q);
    return buf;
}

/* What the data blocks of a plot of quantities hold: per quantity whether any branch has a
 * value (have), per branch (bhave), and the values' range. */
struct sweepq_data {
    int have[6];
    unsigned char bhave[6][ANALYSIS_MAX_MODELS * MODEL_MAX_N];
    double qlo[6], qhi[6];
};

/* The layout of the panels (one per quantity, stacked; pixels, or characters for a text
 * plot) and the sweep's range. */
struct sweepq_frame {
    int simple;                 /* a text plot (gnuplot's dumb terminal) */
    double H, ch;               /* the canvas's height, a character's */
    double top, bottom, keyw;   /* the margins above and below the panels, the key's width */
    double ph;                  /* a panel's height */
    double lo, hi;              /* the swept values' range */
    const char *tu;             /* the time unit, "s" or "s'" */
    char xl[80];                /* the parameter's axis label */
};

/* The data blocks $qI_B of quantity I of branch B against the parameter (a line broken where
 * the model is missing or the value undefined; a pair drawn by its upper member), and what
 * they hold into *d. */
static void sweepq_blocks(struct strbuf *sb, const struct plot_sweep_in *in,
                          struct sweepq_data *d)
{
    const struct sweep_result *r = in->r;
    int n = r->n, st = line_stride(n);
    memset(d, 0, sizeof *d);
    for (int qi = 0; qi < 6; qi++) {
        d->qlo[qi] = INFINITY;
        d->qhi[qi] = -INFINITY;
    }
    for (int qi = 0; qi < in->nquant; qi++)
        for (int b = 0; b < r->nbranch; b++) {
            sb_printf(sb, "$q%d_%d << EOD\n", qi, b);
            int gap = 0, prev = 0;
            FOR_DRAWN(i, n, st)
            {
                if (i > 0 && !gap && gap_between(r, b, prev, i)) {
                    sb_printf(sb, "\n"); /* no model in between: the line breaks */
                    gap = 1;
                }
                prev = i;
                double x = lower_member(r, b, i) ? NAN : branch_q(r, b, i, in->quant[qi]);
                if (ok(x)) {
                    sb_printf(sb, "%.8g %.8g\n", r->value[i], x);
                    gap = 0;
                    d->have[qi] = 1;
                    d->bhave[qi][b] = 1;
                    d->qlo[qi] = fmin(d->qlo[qi], x);
                    d->qhi[qi] = fmax(d->qhi[qi], x);
                } else if (!gap) {
                    sb_printf(sb, "\n");
                    gap = 1;
                }
            }
            sb_printf(sb, "EOD\n");
        }
}

/* Panel qi's place, its axes' labels, the key (on the first panel) and the dotted line of
 * the parameter's value now. */
static void sweepq_panel_axes(struct strbuf *sb, const struct plot_out *po,
                              const struct plot_sweep_in *in, const struct sweepq_frame *f,
                              int qi)
{
    char yl[80];
    double H = f->H, ch = f->ch;
    sb_printf(sb, "unset arrow\nunset label\n");
    if (f->simple) {
        sb_printf(sb, "set origin 0,%.5f\nset size 1,%.5f\n", 1 - (qi + 1.0) / in->nquant,
                  1.0 / in->nquant);
    } else {
        double yb = f->bottom + (in->nquant - 1 - qi) * f->ph;
        sb_printf(sb, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n"
                      "set bmargin at screen %.5f\nset tmargin at screen %.5f\n",
                  80.0 / po->width, (po->width - f->keyw) / po->width, (yb + 0.6 * ch) / H,
                  (yb + f->ph - 0.6 * ch) / H);
    }
    sb_printf(sb, "set ylabel ");
    plot_quote(sb, q_label(in->quant[qi], f->tu, yl, sizeof yl));
    sb_printf(sb, "\n");
    if (qi == in->nquant - 1) {
        sb_printf(sb, "set xlabel ");
        plot_quote(sb, f->xl);
        sb_printf(sb, "\nset format x '%%g'\n");
    } else {
        sb_printf(sb, "unset xlabel\nset format x '%s'\n", f->simple ? "%g" : "");
    }
    if (f->simple || qi > 0)
        sb_printf(sb, "unset key\n");
    else
        sb_printf(sb, "set key at screen %.5f,%.5f left top Left reverse box opaque samplen "
                      "2.5 spacing 1.15 font ',9'\n",
                  (po->width - f->keyw + 12) / po->width, (H - f->top) / H);
    if (in->has_cur && in->cur >= f->lo && in->cur <= f->hi)
        sb_printf(sb, "set arrow from %.8g, graph 0 to %.8g, graph 1 nohead dt 3 lw 1.2 lc "
                      "rgb '#404040'\n",
                  in->cur, in->cur);
}

/* Panel qi's plot: its y scale (decades for times that grow without bound), the Level 1
 * zeta lines on a zeta panel, a line per branch (a key entry each on the first panel), or
 * an empty panel that says no mode has the quantity. */
static void sweepq_panel_plot(struct strbuf *sb, const struct plot_sweep_in *in,
                              const struct sweepq_frame *f, const struct sweepq_data *d, int qi)
{
    const struct sweep_result *r = in->r;
    const char *q = in->quant[qi];
    int simple = f->simple;
    if (!d->have[qi]) {
        /* nothing defined (the T2 of stable roots): an empty panel that says so */
        sb_printf(sb, "set yrange [0:1]\nset label 'no mode has this quantity over the "
                      "sweep' at graph 0.5,0.5 center\nplot -1 notitle\nset autoscale y\n");
        return;
    }
    /* times near a root at the origin grow without bound: decades on a log scale */
    int timeq = strcmp(q, "tau") == 0 || strcmp(q, "t_half") == 0 ||
                strcmp(q, "t_double") == 0 || strcmp(q, "period") == 0;
    if (timeq && d->qlo[qi] > 0 && d->qhi[qi] / d->qlo[qi] > 100)
        sb_printf(sb, "set logscale y\nset format y '%%g'\n");
    else
        sb_printf(sb, "unset logscale y\n");
    int zp = strcmp(q, "zeta") == 0 && in->nz > 0 && !simple;
    for (int k = 0; zp && k < in->nz; k++) {
        sb_printf(sb, "set label ");
        plot_quote(sb, in->zlabel[k]);
        sb_printf(sb, " at graph 0.99, first %.6g offset 0,0.6 right tc rgb '#a05000' font ',8' "
                      "front\n",
                  in->zlines[k]);
    }
    sb_printf(sb, "plot ");
    int any = 0;
    if (zp) {
        for (int k = 0; k < in->nz; k++) {
            sb_printf(sb, "%s%.6g w l dt 2 lw 1.5 lc rgb '#d08020' ", any ? ", " : "",
                      in->zlines[k]);
            if (k == 0) {
                sb_printf(sb, "t ");
                plot_quote(sb, "Level 1 ζ min");
            } else {
                sb_printf(sb, "notitle");
            }
            any = 1;
        }
    }
    for (int b = 0; b < r->nbranch; b++) {
        int full = in->full[r->branch[b].model];
        char key[2 * MODEL_NAME_MAX + 3 * MODE_NAME_MAX + 32];
        const char *k = qi == 0 ? branch_key(in, b, key, sizeof key) : NULL;
        /* a branch without data here still gets its key entry (an empty line) */
        char src[32];
        if (d->bhave[qi][b])
            snprintf(src, sizeof src, "$q%d_%d u 1:2", qi, b);
        else if (k)
            snprintf(src, sizeof src, "NaN");
        else
            continue;
        if (simple)
            sb_printf(sb, "%s%s w l lt %d ", any ? ", \\\n     " : "", src,
                      branch_color(in, b) + 1);
        else
            sb_printf(sb, "%s%s w l lw %s dt %s lc rgb '%s' ", any ? ", \\\n     " : "", src,
                      full ? "2.2" : "1.4", full ? "1" : "(8,4)", LCOL[branch_color(in, b)]);
        any = 1;
        if (k) {
            sb_printf(sb, "t ");
            plot_quote(sb, k);
        } else {
            sb_printf(sb, "notitle");
        }
    }
    sb_printf(sb, "\n");
}

int plot_sweep_q(struct strbuf *sb, const struct plot_out *po, const struct plot_sweep_in *in,
                 long *left_out, char **err)
{
    const struct sweep_result *r = in->r;
    if (!r || in->nquant < 1 || in->nquant > 6)
        return err_set(err, "plot sweep: 1 to 6 quantities");
    int simple = po->type == PT_DUMB, n = r->n;
    *left_out = 0;
    plot_terminal(sb, po);
    static struct sweepq_data d;
    sweepq_blocks(sb, in, &d);
    struct sweepq_frame f = {.simple = simple, .tu = in->prime ? "s'" : "s"};
    snprintf(f.xl, sizeof f.xl, "%s%s%s%s", in->param, *in->unit ? " (" : "", in->unit,
             *in->unit ? ")" : "");
    f.H = po->height;
    f.ch = simple ? 1 : 14;
    f.top = simple ? 2 : 3 * f.ch;
    f.bottom = simple ? 3 : 2 * f.ch + (in->zcaption ? f.ch : 0);
    f.keyw = simple ? 0 : 230;
    f.ph = (f.H - f.top - f.bottom) / in->nquant;
    sb_printf(sb, "set multiplot title ");
    plot_quote(sb, in->title);
    sb_printf(sb, "\n");
    if (r->log)
        sb_printf(sb, "set logscale x\n");
    if (!simple)
        sb_printf(sb, "set grid lc rgb '#e0e0e0' lt 1\n");
    f.lo = fmin(r->value[0], r->value[n - 1]), f.hi = fmax(r->value[0], r->value[n - 1]);
    /* the sweep's direction left to right */
    sb_printf(sb, "set xrange [%.8g:%.8g]\n", r->value[0], r->value[n - 1]);
    for (int qi = 0; qi < in->nquant; qi++) {
        sweepq_panel_axes(sb, po, in, &f, qi);
        sweepq_panel_plot(sb, in, &f, &d, qi);
    }
    if (in->has_cur && !simple) {
        char t[80];
        /* the dotted line is drawn only where the value lies within the sweep */
        if (in->cur >= f.lo && in->cur <= f.hi)
            snprintf(t, sizeof t, "dotted: %s now (%.4g)", in->param, in->cur);
        else
            snprintf(t, sizeof t, "%s now (%.4g): outside the sweep", in->param, in->cur);
        sb_printf(sb, "set label ");
        plot_quote(sb, t);
        sb_printf(sb, " at screen 0.01,%.5f left font ',9'\n", 0.7 * f.ch / f.H);
    }
    sb_printf(sb, "unset multiplot\n");
    return 0;
}

/* ---- contours over a grid -------------------------------------------------------------- */

int plot_contour(struct strbuf *sb, const struct plot_out *po, const char *title,
                 const struct sweep_grid *g, const char *p1, const char *u1, const char *p2,
                 const char *u2, const double *levels, const char *const *lablevel, int nlev,
                 const char *caption, int has_cur, double cur1, double cur2, long *left_out,
                 char **err)
{
    if (!g || g->n1 < 2 || g->n2 < 2)
        return err_set(err, "plot contour: a grid of at least 2 x 2 points");
    int simple = po->type == PT_DUMB;
    *left_out = 0;
    double qmin = INFINITY, qmax = -INFINITY;
    for (int j = 0; j < g->n2; j++)
        for (int i = 0; i < g->n1; i++) {
            double q = g->q[(size_t)j * g->n1 + i];
            if (ok(q)) {
                qmin = fmin(qmin, q);
                qmax = fmax(qmax, q);
            } else if (!isnan(q)) {
                (*left_out)++; /* NAN: no such mode there, drawn white */
            }
        }
    if (!(qmin <= qmax))
        return err_set(err, "no point of the grid has %s of %s", g->quantity,
                       g->mode);
    plot_terminal(sb, po);
    sb_printf(sb, "$grid << EOD\n");
    for (int j = 0; j < g->n2; j++) {
        for (int i = 0; i < g->n1; i++) {
            double q = g->q[(size_t)j * g->n1 + i];
            if (ok(q))
                sb_printf(sb, "%.8g %.8g %.8g\n", g->v1[i], g->v2[j], q);
            else
                sb_printf(sb, "%.8g %.8g NaN\n", g->v1[i], g->v2[j]);
        }
        sb_printf(sb, "\n");
    }
    sb_printf(sb, "EOD\n");
    /* the colour map as one box per point, out to half way to its neighbours: any spacing
     * (log too), and a point without a value (no such mode) left white */
    sb_printf(sb, "$cells << EOD\n");
    for (int j = 0; j < g->n2; j++)
        for (int i = 0; i < g->n1; i++) {
            double q = g->q[(size_t)j * g->n1 + i];
            if (!ok(q))
                continue;
            double xa = i > 0 ? 0.5 * (g->v1[i - 1] + g->v1[i]) : g->v1[i];
            double xb = i < g->n1 - 1 ? 0.5 * (g->v1[i] + g->v1[i + 1]) : g->v1[i];
            double ya = j > 0 ? 0.5 * (g->v2[j - 1] + g->v2[j]) : g->v2[j];
            double yb = j < g->n2 - 1 ? 0.5 * (g->v2[j] + g->v2[j + 1]) : g->v2[j];
            sb_printf(sb, "%.8g %.8g %.8g %.8g %.8g %.8g %.8g\n", g->v1[i], g->v2[j],
                      fmin(xa, xb), fmax(xa, xb), fmin(ya, yb), fmax(ya, yb), q);
        }
    sb_printf(sb, "EOD\n");
    /* the contour lines into tables first: the ordinary levels, then the bold ones */
    double step = 0;
    {
        double a, b;
        step = plot_ticks(qmin, qmax, 10, &a, &b);
    }
    sb_printf(sb, "set datafile missing 'NaN'\nset view map\nunset surface\nset contour base\n"
                  "set cntrparam linear\nset cntrparam levels incremental %.8g,%.8g,%.8g\n"
                  "set table $cont\nsplot $grid u 1:2:3 w l\nunset table\n",
                  floor(qmin / step) * step, step, ceil(qmax / step) * step);
    if (nlev > 0) {
        sb_printf(sb, "set cntrparam levels discrete ");
        for (int k = 0; k < nlev; k++)
            sb_printf(sb, "%s%.8g", k ? "," : "", levels[k]);
        sb_printf(sb, "\nset table $bold\nsplot $grid u 1:2:3 w l\nunset table\n");
    }
    sb_printf(sb, "unset contour\nset surface\n");
    sb_printf(sb, "set title ");
    plot_quote(sb, title);
    sb_printf(sb, "\n");
    char xl[80], yl[80];
    snprintf(xl, sizeof xl, "%s%s%s%s", p1, *u1 ? " (" : "", u1, *u1 ? ")" : "");
    snprintf(yl, sizeof yl, "%s%s%s%s", p2, *u2 ? " (" : "", u2, *u2 ? ")" : "");
    sb_printf(sb, "set xlabel ");
    plot_quote(sb, xl);
    sb_printf(sb, "\nset ylabel ");
    plot_quote(sb, yl);
    sb_printf(sb, "\n");
    double x0 = fmin(g->v1[0], g->v1[g->n1 - 1]), x1 = fmax(g->v1[0], g->v1[g->n1 - 1]);
    double y0 = fmin(g->v2[0], g->v2[g->n2 - 1]), y1 = fmax(g->v2[0], g->v2[g->n2 - 1]);
    (void)x0, (void)x1, (void)y0, (void)y1;
    /* each parameter in the direction of its sweep */
    sb_printf(sb, "set xrange [%.8g:%.8g]\nset yrange [%.8g:%.8g]\n", g->v1[0],
              g->v1[g->n1 - 1], g->v2[0], g->v2[g->n2 - 1]);
    if (!simple) {
        char cb[80];
        snprintf(cb, sizeof cb, "%s of %s", g->quantity, g->mode);
        sb_printf(sb, "set cblabel ");
        plot_quote(sb, cb);
        sb_printf(sb, "\nset cbrange [%.8g:%.8g]\n", qmin, qmax > qmin ? qmax : qmin + 1);
        sb_printf(sb, "set palette defined (0 '#313695', 0.25 '#74add1', 0.5 '#ffffbf', 0.75 "
                      "'#f46d43', 1 '#a50026')\n");
        sb_printf(sb, "set key outside top center horizontal samplen 2.5 font ',9'\n");
        sb_printf(sb, "set lmargin 10\nset rmargin 12\nset bmargin 6\n");
        if (caption) {
            sb_printf(sb, "set label 1 ");
            plot_quote(sb, caption);
            sb_printf(sb, " at screen 0.01,0.015 left font ',9'\n");
        }
        /* labels of the ordinary contour levels: at a point of each line, in the middle */
        sb_printf(sb, "set style textbox opaque noborder margins 0.5,0.5\n");
    } else {
        sb_printf(sb, "set key below\n");
    }
    sb_printf(sb, "plot ");
    if (!simple)
        sb_printf(sb, "$cells u 1:2:3:4:5:6:7 w boxxyerror fs solid 1.0 noborder fc palette "
                      "notitle, \\\n     ");
    sb_printf(sb, "$cont u 1:2 w l lw 1 lc rgb '%s' t 'contours, every %g', \\\n     "
                  "$cont u 1:2:(sprintf('%%g', $3)) every 40::20 w labels font ',8' %s "
                  "notitle",
              simple ? "black" : "#303030", step, simple ? "" : "boxed");
    if (nlev > 0) {
        sb_printf(sb, ", \\\n     $bold u 1:2:(sprintf('ζ = %%g', $3)) every 25::12 w labels "
                      "font ',9' %s notitle",
                  simple ? "" : "boxed");
        sb_printf(sb, ", \\\n     $bold u 1:2 w l lw 3 lc rgb '%s' t ",
                  simple ? "black" : "#000000");
        struct strbuf t = {0};
        for (int k = 0; k < nlev; k++)
            sb_printf(&t, "%s%s", k ? ", " : "", lablevel ? lablevel[k] : "level");
        plot_quote(sb, sb_str(&t));
        sb_free(&t);
    }
    if (has_cur && !simple) {
        char t[120];
        snprintf(t, sizeof t, "now (%s = %.4g, %s = %.4g)", p1, cur1, p2, cur2);
        sb_printf(sb, ", \\\n     '+' u (%.8g):(%.8g) every ::0::0 w p pt 12 ps 2.5 lw 2.5 lc rgb "
                      "'#000000' t ",
                  cur1, cur2);
        plot_quote(sb, t);
    }
    sb_printf(sb, "\n");
    return 0;
}
