/* plotshape.c - the phasor diagram of a mode shape: arrows from the origin in the complex
 * plane of the eigenvector normalized to a reference state (doc/theory.md §3), the phase
 * of each state against the reference and its relative size. Pure text generation; every
 * text from outside goes through plot_quote. */
#include "config.h"

#include "plot/plotshape.h"
#include "base/err.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const PCOLORS[] = {"#1f4e9c", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                      "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
#define NPCOLOR 9
#define PLOT_SHAFT_PTS 24 /* points along an arrow that labels avoid */

/* Characters of UTF-8 text. */
static int ulen(const char *s)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        n += (*p & 0xc0) != 0x80;
    return n;
}

static int finite_z(double complex z)
{
    return isfinite(creal(z)) && isfinite(cimag(z)) && cabs(z) <= PLOT_MAX_ABS;
}

/* "0.9989" with 4 significant figures, "0" for 0. */
static void num4(char *buf, size_t len, double x)
{
    snprintf(buf, len, "%.4g", fabs(x) < 1e-300 ? 0 : x);
    if (!strcmp(buf, "-0"))
        snprintf(buf, len, "0");
}

/* The box of size w x h just beyond the tip (rx, ry) along the direction (dx, dy), gap
 * away, into *out: 1 when it is inside the square area of side S and clear of the boxes
 * placed and the markers pts (but the tip's own), else 0. */
static int beyond_tip(const struct plot_box *placed, int nplaced, const double (*pts)[2],
                      int npts, double mr, double rx, double ry, double dx, double dy,
                      int has_dir, double w, double h, double S, double gap,
                      struct plot_box *out)
{
    if (!has_dir)
        return 0;
    double px = rx + gap * dx, py = ry + gap * dy;
    /* along the axes: beside the tip, above the line (not struck through by it) */
    struct plot_box b = {dx >= 0.3 ? px : dx <= -0.3 ? px - w : px - w / 2,
                         dy >= 0.3 ? py : dy <= -0.3 ? py - h : py + gap / 2, w, h};
    if (b.x < 0 || b.y < 0 || b.x + b.w > S || b.y + b.h > S)
        return 0;
    for (int i = 0; i < nplaced; i++)
        if (plot_box_overlap(&b, &placed[i]))
            return 0;
    for (int i = 0; i < npts; i++) {
        if (fabs(pts[i][0] - rx) < 1e-9 && fabs(pts[i][1] - ry) < 1e-9)
            continue;
        struct plot_box m = {pts[i][0] - mr, pts[i][1] - mr, 2 * mr, 2 * mr};
        if (plot_box_overlap(&b, &m))
            return 0;
    }
    *out = b;
    return 1;
}

/* The layout of a phasor plot (layout units: pixels, or for text character columns with rows
 * counting 2, square) and its ranges: the origin and every tip inside with room for the
 * labels, the same span on both axes. */
struct shape_frame {
    int dumb;                 /* a text plot (gnuplot's dumb terminal) */
    double cw, ch;            /* a character's width and height */
    double W, H;              /* the canvas */
    double side;              /* the square plot area's side */
    double x0, y0;            /* its lower left corner */
    double xl, yl, S;         /* the ranges [xl, xl + S] and [yl, yl + S] */
    double step;              /* the tick step of both axes */
};

/* The layout of the plot of the n phasors ph with ncaption caption lines on po; the tips
 * that are not finite counted in *left_out. */
static void shape_frame(const struct plot_out *po, int ncaption, const struct plot_phasor *ph,
                        int n, long *left_out, struct shape_frame *f)
{
    int dumb = po->type == PT_DUMB;
    f->dumb = dumb;
    double cw = dumb ? 1 : po->type == PT_PDF ? 5.2 : 6.3, ch = dumb ? 2 : po->type == PT_PDF ? 11 : 14;
    f->cw = cw, f->ch = ch;
    double W = po->width, H = dumb ? 2.0 * po->height : po->height;
    f->W = W, f->H = H;
    double top = dumb ? 2 * ch : (2.2 + ncaption) * ch + ch, bottom = dumb ? 2 * ch : 4.2 * ch;
    double left = dumb ? 10 : 11 * cw + 1.5 * ch, tablew = dumb ? 0 : 46 * cw;
    double side = fmin(H - top - bottom, W - left - tablew - 3 * cw);
    if (side < 10 * ch)
        side = 10 * ch;
    f->side = side;
    /* the ranges: the origin and every tip inside with room for the labels, the same span
     * on both axes (a square area: equal scales) */
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
    for (int j = 0; j < n; j++)
        if (finite_z(ph[j].z)) {
            xlo = fmin(xlo, creal(ph[j].z));
            xhi = fmax(xhi, creal(ph[j].z));
            ylo = fmin(ylo, cimag(ph[j].z));
            yhi = fmax(yhi, cimag(ph[j].z));
        } else {
            (*left_out)++;
        }
    double span = fmax(fmax(xhi - xlo, yhi - ylo), 1e-300);
    double S = 1.5 * span, cx = (xlo + xhi) / 2, cy = (ylo + yhi) / 2;
    f->S = S;
    f->xl = cx - S / 2, f->yl = cy - S / 2;
    double a, b;
    f->step = plot_ticks(f->xl, f->xl + S, dumb ? 6 : 8, &a, &b);
    f->x0 = left, f->y0 = bottom;
}

/* The plot area at fixed screen positions (square in pixels, so equal scales), its ranges,
 * ticks, axes and labels. */
static void shape_axes(struct strbuf *sb, const struct shape_frame *f)
{
    double W = f->W, H = f->H, x0 = f->x0, y0 = f->y0, xl = f->xl, yl = f->yl, S = f->S;
    sb_printf(sb, "set lmargin at screen %.6f\nset rmargin at screen %.6f\n", x0 / W,
              (x0 + f->side) / W);
    sb_printf(sb, "set bmargin at screen %.6f\nset tmargin at screen %.6f\n", y0 / H,
              (y0 + f->side) / H);
    sb_printf(sb, "set xrange [%.10g:%.10g]\nset yrange [%.10g:%.10g]\n", xl, xl + S, yl,
              yl + S);
    sb_printf(sb, "set xtics %.10g\nset ytics %.10g\n", f->step, f->step);
    sb_printf(sb, "unset key\nset xzeroaxis lt -1 lw 0.8\nset yzeroaxis lt -1 lw 0.8\n");
    if (!f->dumb)
        sb_printf(sb, "set grid lc rgb '#e4e4e4' lt 1\nset border lc rgb '#808080'\n");
    sb_printf(sb, "set xlabel ");
    plot_quote(sb, "real part");
    sb_printf(sb, "\nset ylabel ");
    plot_quote(sb, "imaginary part");
    sb_printf(sb, "\n");
}

/* The title (label 1, cut to a text plot's width) and the caption lines (labels 2, ...)
 * above the plot area at the page's left. */
static void shape_titles(struct strbuf *sb, const struct plot_out *po,
                         const struct shape_frame *f, const char *title,
                         const char *const *caption, int ncaption)
{
    int dumb = f->dumb;
    double W = f->W, H = f->H, cw = f->cw, ch = f->ch;
    sb_printf(sb, "set label 1 ");
    char t[700];
    snprintf(t, sizeof t, "%s", title);
    if (dumb && ulen(t) > po->width - 2) {
        /* cut to the width (the dumb terminal drops what does not fit) */
        int k = 0;
        char *p = t;
        for (; *p; p++)
            if ((*(unsigned char *)p & 0xc0) != 0x80 && ++k > po->width - 5)
                break;
        snprintf(p, sizeof t - (size_t)(p - t), "...");
    }
    plot_quote(sb, t);
    sb_printf(sb, " at screen %.6f,%.6f left front%s\n", (dumb ? 0 : cw) / W,
              (H - 1.2 * ch) / H, dumb ? "" : " font ',12'");
    for (int i = 0; i < ncaption && !dumb; i++) {
        sb_printf(sb, "set label %d ", 2 + i);
        plot_quote(sb, caption[i]);
        sb_printf(sb, " at screen %.6f,%.6f left front tc rgb '#404040'\n", cw / W,
                  (H - (2.4 + i) * ch) / H);
    }
}

/* The arrows of the n phasors ph (the reference ref's bold) and their labels (numbered from
 * *lab on), placed apart (pixels of the plot area) and clear of the origin, every tip and
 * points along every shaft. */
static void shape_arrows(struct strbuf *sb, const struct shape_frame *f,
                         const struct plot_phasor *ph, int n, int ref, int *lab)
{
    int dumb = f->dumb;
    double xl = f->xl, yl = f->yl, S = f->S, side = f->side, cw = f->cw, ch = f->ch;
    double k = side / S, mr = dumb ? 0.6 : 4;
    /* what labels keep clear of: the origin, every tip, and points along every shaft */
    static double pts[1 + MODEL_MAX_N * (PLOT_SHAFT_PTS + 1)][2];
    int npts = 0;
    pts[npts][0] = -xl * k;
    pts[npts][1] = -yl * k;
    npts++;
    for (int j = 0; j < n; j++)
        if (finite_z(ph[j].z)) {
            pts[npts][0] = (creal(ph[j].z) - xl) * k;
            pts[npts][1] = (cimag(ph[j].z) - yl) * k;
            npts++;
        }
    for (int j = 0; j < n; j++)
        if (finite_z(ph[j].z))
            for (int i = 1; i <= PLOT_SHAFT_PTS; i++) {
                double fr = (double)i / (PLOT_SHAFT_PTS + 1);
                pts[npts][0] = (fr * creal(ph[j].z) - xl) * k;
                pts[npts][1] = (fr * cimag(ph[j].z) - yl) * k;
                npts++;
            }
    struct plot_box placed[MODEL_MAX_N];
    int np = 0, na = 0;
    for (int j = 0; j < n; j++) {
        if (!finite_z(ph[j].z))
            continue;
        double x = creal(ph[j].z), y = cimag(ph[j].z), m = cabs(ph[j].z);
        const char *col = PCOLORS[j % NPCOLOR];
        if (m > 1e-3 * S) {
            sb_printf(sb, "set arrow %d from 0,0 to %.10g,%.10g", ++na, x, y);
            if (dumb)
                sb_printf(sb, " head\n");
            else
                sb_printf(sb, " head filled size screen %.4f,20 lw %s lc rgb '%s' front\n",
                          fmin(0.015, 0.35 * m * k / f->W), j == ref ? "3" : "2", col);
        }
        char text[96], mg[40];
        num4(mg, sizeof mg, m);
        snprintf(text, sizeof text, "%s %s%s", plot_state_symbol(ph[j].state), mg,
                 j == ref ? " (ref)" : "");
        double rx = (x - xl) * k, ry = (y - yl) * k;
        /* the tip's label beyond the tip along the arrow when it is free there, else
         * where plot_place_label finds room (with a leader line when it stands off) */
        double bw = ulen(text) * cw + (dumb ? 1 : 4);
        struct plot_box bx;
        int off = 0;
        if (!beyond_tip(placed, np, pts, npts, mr, rx, ry, x / m, y / m, m > 1e-3 * S, bw, ch,
                        side, dumb ? 2 : 9, &bx))
            off = plot_place_label(placed, np, (const double(*)[2])pts, npts, mr, rx, ry, bw,
                                   ch, side, side, &bx);
        placed[np++] = bx;
        double lx = bx.x / k + xl, ly = (bx.y + bx.h / 2) / k + yl;
        sb_printf(sb, "set label %d ", ++*lab);
        plot_quote(sb, text);
        sb_printf(sb, " at %.10g,%.10g left front", lx, ly);
        if (!dumb)
            sb_printf(sb, " tc rgb '%s' font ',10'", col);
        sb_printf(sb, "\n");
        if (off && !dumb) {
            double ax = bx.x + bx.w / 2, ay = bx.y > ry ? bx.y : bx.y + bx.h;
            sb_printf(sb, "set arrow %d from %.10g,%.10g to %.10g,%.10g nohead lw 0.6 lc rgb "
                          "'%s' front\n",
                      ++na, ax / k + xl, ay / k + yl, x, y, col);
        }
    }
}

/* The table beside the plot (labels numbered from *lab on): state, |x/ref|, unit, phase. */
static void shape_table(struct strbuf *sb, const struct shape_frame *f,
                        const struct plot_phasor *ph, int n, int *lab)
{
    double W = f->W, H = f->H, cw = f->cw, ch = f->ch;
    double tx = f->x0 + f->side + 3 * cw, ty = f->y0 + f->side - ch;
    static const char *const head[4] = {"state", "magnitude", "unit", "phase"};
    const double colx[4] = {0, 8 * cw, 20 * cw, 34 * cw};
    for (int c = 0; c < 4; c++) {
        sb_printf(sb, "set label %d ", ++*lab);
        plot_quote(sb, head[c]);
        sb_printf(sb, " at screen %.6f,%.6f left front font ',10'\n", (tx + colx[c]) / W,
                  ty / H);
    }
    for (int j = 0; j < n; j++) {
        double yy = ty - (j + 1.3) * ch;
        char mg[40], pa[48];
        const char *cell[4] = {plot_state_symbol(ph[j].state), mg, ph[j].unit, pa};
        if (finite_z(ph[j].z)) {
            num4(mg, sizeof mg, cabs(ph[j].z));
            double d = carg(ph[j].z) * 180 / M_PI;
            if (d <= -180 + 1e-9)
                d = 180;
            char dg[40];
            num4(dg, sizeof dg, fabs(d) < 5e-3 ? 0 : d);
            snprintf(pa, sizeof pa, "%s°", dg);
        } else {
            snprintf(mg, sizeof mg, "-");
            snprintf(pa, sizeof pa, "-");
        }
        for (int c = 0; c < 4; c++) {
            sb_printf(sb, "set label %d ", ++*lab);
            plot_quote(sb, cell[c]);
            sb_printf(sb, " at screen %.6f,%.6f left front tc rgb '%s' font ',10'\n",
                      (tx + colx[c]) / W, yy / H, PCOLORS[j % NPCOLOR]);
        }
    }
}

int plot_shape(struct strbuf *sb, const struct plot_out *po, const char *title,
               const char *const *caption, int ncaption, const struct plot_phasor *ph, int n,
               int ref, long *left_out, char **err)
{
    *left_out = 0;
    if (n < 1 || n > MODEL_MAX_N)
        return err_set(err, "a phasor plot takes 1 to %d states, not %d", MODEL_MAX_N, n);
    if (ref < 0 || ref >= n)
        return err_set(err, "the reference state %d is not one of the %d states", ref, n);
    struct shape_frame f;
    shape_frame(po, ncaption, ph, n, left_out, &f);
    plot_terminal(sb, po);
    shape_axes(sb, &f);
    shape_titles(sb, po, &f, title, caption, ncaption);
    int lab = 2 + ncaption;
    /* the unit circle: the reference's magnitude */
    if (!f.dumb)
        sb_printf(sb, "set object 1 circle at 0,0 size 1 fs empty border lc rgb '#a0a0a0' "
                      "dt 2 lw 1 back\n");
    shape_arrows(sb, &f, ph, n, ref, &lab);
    if (!f.dumb)
        shape_table(sb, &f, ph, n, &lab);
    /* nothing to plot but the decorations: a point at the origin */
    if (f.dumb)
        sb_printf(sb, "plot '-' using 1:2 with dots\n0 0\ne\n");
    else
        sb_printf(sb, "plot '-' using 1:2 with points pt 7 ps 0.6 lc rgb '#000000'\n0 0\ne\n");
    sb_printf(sb, "unset output\n");
    return 0;
}
