/* plots.c - gnuplot scripts for the s-plane and time histories. Pure text generation from
 * engine results; every string that came from outside is quoted by plot_quote. */
#include "config.h"

#include "plot/plots.h"
#include "base/err.h"
#include "base/interrupt.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

int plot_type_for(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot)
        return -1;
    if (strcmp(dot, ".png") == 0)
        return PT_PNG;
    if (strcmp(dot, ".svg") == 0)
        return PT_SVG;
    if (strcmp(dot, ".pdf") == 0)
        return PT_PDF;
    return -1;
}

/* Appends the inside of a gnuplot single-quoted string for text: a quote doubled (the only
 * sequence gnuplot interprets there), a control character (which would end the command)
 * replaced by a space, every other byte as it is. */
static void quote_body(struct strbuf *sb, const char *text)
{
    for (const unsigned char *p = (const unsigned char *)text; *p; p++) {
        if (*p == '\'')
            sb_append(sb, "''", 2);
        else if (*p < 0x20 || *p == 0x7f)
            sb_append(sb, " ", 1);
        else
            sb_append(sb, (const char *)p, 1);
    }
}

void plot_quote(struct strbuf *sb, const char *text)
{
    sb_append(sb, "'", 1);
    quote_body(sb, text);
    sb_append(sb, "'", 1);
}

void plot_quote_path(struct strbuf *sb, const char *path)
{
    /* gnuplot 5.4 (term.c, term_set_output) opens "|cmd" with popen and expands a leading
     * "~/"; load and datafiles take "<cmd" too. "./" in front leaves only a file name. */
    sb_append(sb, path[0] == '/' ? "'" : "'./", path[0] == '/' ? 1 : 3);
    quote_body(sb, path);
    sb_append(sb, "'", 1);
}

/* Whether x can go into a gnuplot script: finite and within PLOT_MAX_ABS, so that the
 * ranges and grid computed from it stay finite too. */
static int plottable(double x)
{
    return isfinite(x) && fabs(x) <= PLOT_MAX_ABS;
}

/* Whether a root can be drawn (its coordinates and natural frequency plottable). */
static int root_ok(const struct mode_metrics *m)
{
    return plottable(m->re) && plottable(m->im) && plottable(m->wn);
}

int plot_path_ok(const char *path)
{
    for (const unsigned char *p = (const unsigned char *)path; *p; p++)
        if (*p < 0x20 || *p == 0x7f)
            return 0;
    return *path != 0;
}

/* set terminal / set output for po. */
static void terminal(struct strbuf *sb, const struct plot_out *po)
{
    /* one gnuplot serves the whole session: start every plot from a clean state */
    /* a script that failed in the middle of a multiplot leaves gnuplot in it */
    sb_printf(sb, "unset multiplot\nreset session\n");
    switch (po->type) {
    case PT_PNG:
        sb_printf(sb, "set terminal pngcairo size %d,%d noenhanced font 'Sans,10'\n",
                  po->width, po->height);
        break;
    case PT_SVG:
        sb_printf(sb, "set terminal svg size %d,%d noenhanced font 'Sans,10' background "
                      "'white'\n",
                  po->width, po->height);
        break;
    case PT_PDF:
        sb_printf(sb, "set terminal pdfcairo size %.2fin,%.2fin noenhanced font 'Sans,8'\n",
                  po->width / 100.0, po->height / 100.0);
        break;
    case PT_DUMB:
        sb_printf(sb, "set terminal dumb size %d,%d noenhanced\n", po->width, po->height);
        break;
    }
    sb_printf(sb, "set output ");
    plot_quote_path(sb, po->path);
    sb_printf(sb, "\nset encoding utf8\n");
}

static const char *const COLORS[] = {"#1f4e9c", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                     "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
static const int POINTS[] = {7, 6, 4, 8, 12, 2, 1, 3, 10};
#define NSTYLE 9

/* Round up to 1, 2 or 5 times a power of ten. */
static double nice_ceil(double x)
{
    if (!(x > 0))
        return 1;
    double p = pow(10, floor(log10(x)));
    double f = x / p;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
}

/* Characters of UTF-8 text (continuation bytes not counted). */
static int text_len(const char *s)
{
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        n += (*p & 0xc0) != 0x80;
    return n;
}

/* Copies text into buf cut to at most max characters (UTF-8 aware), "..." ending a cut
 * one: the dumb terminal drops a title that does not fit its width. */
static void fit_text(char *buf, size_t len, const char *text, int max)
{
    snprintf(buf, len, "%s", text);
    if (text_len(buf) <= max || max < 4)
        return;
    int n = 0;
    char *p = buf;
    for (; *p; p++)
        if ((*(unsigned char *)p & 0xc0) != 0x80 && ++n > max - 3)
            break;
    if ((size_t)(p - buf) + 4 <= len)
        memcpy(p, "...", 4);
}

/* Text metrics of a terminal, in its layout units: pixels for the graphics terminals,
 * character columns for the dumb terminal (whose rows count as 2 units: a character cell
 * is about twice as tall as wide, so units stay square). */
struct metrics {
    double cw; /* width of a label character */
    double ch; /* height of a text line */
    double mr; /* half size of a root marker */
};

static struct metrics metrics_for(const struct plot_out *po)
{
    switch (po->type) {
    case PT_DUMB: return (struct metrics){1, 2, 0.6};
    case PT_PDF: return (struct metrics){5.2, 11, 5};
    default: return (struct metrics){6.3, 14, 6};
    }
}

/* ---- layout: label placement, zoom, equal scaling, ticks ------------------------------ */

int plot_box_overlap(const struct plot_box *a, const struct plot_box *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h &&
           b->y < a->y + a->h;
}

/* The area two boxes share (0 when apart). */
static double overlap_area(const struct plot_box *a, const struct plot_box *b)
{
    double w = fmin(a->x + a->w, b->x + b->w) - fmax(a->x, b->x);
    double h = fmin(a->y + a->h, b->y + b->h) - fmax(a->y, b->y);
    return w > 0 && h > 0 ? w * h : 0;
}

/* How badly box c sits: area shared with placed boxes and markers, plus area outside the
 * W x H plot area (0: free). */
static double badness(const struct plot_box *c, const struct plot_box *placed, int nplaced,
                      const double (*pts)[2], int npts, double mr, double W, double H)
{
    double bad = 0;
    for (int i = 0; i < nplaced; i++)
        bad += overlap_area(c, &placed[i]);
    for (int i = 0; i < npts; i++) {
        struct plot_box m = {pts[i][0] - mr, pts[i][1] - mr, 2 * mr, 2 * mr};
        bad += overlap_area(c, &m);
    }
    /* outside the area: its share of the box, counted four times over */
    if (c->x < 0 || c->y < 0 || c->x + c->w > W || c->y + c->h > H) {
        struct plot_box area = {0, 0, W, H};
        bad += 4 * fmax(c->w * c->h - overlap_area(c, &area), 1e-3);
    }
    return bad;
}

int plot_place_label(const struct plot_box *placed, int nplaced, const double (*pts)[2],
                     int npts, double mr, double rx, double ry, double w, double h, double W,
                     double H, struct plot_box *out)
{
    double d = mr + 0.25 * h;
    /* beside the marker: right and left, a little above or below it, then centred */
    struct plot_box cand[6 + 2 * 8];
    int nc = 0;
    cand[nc++] = (struct plot_box){rx + d, ry + 0.15 * h, w, h};
    cand[nc++] = (struct plot_box){rx - d - w, ry + 0.15 * h, w, h};
    cand[nc++] = (struct plot_box){rx + d, ry - 1.15 * h, w, h};
    cand[nc++] = (struct plot_box){rx - d - w, ry - 1.15 * h, w, h};
    cand[nc++] = (struct plot_box){rx - w / 2, ry + d, w, h};
    cand[nc++] = (struct plot_box){rx - w / 2, ry - d - h, w, h};
    int beside = nc;
    /* stacked off it, alternately above and below (a leader line joins them), moved
     * sideways into the plot area where centring would leave it */
    double sx = rx - w / 2;
    if (sx + w > W)
        sx = W - w;
    if (sx < 0)
        sx = 0;
    for (int j = 1; j <= 8; j++) {
        cand[nc++] = (struct plot_box){sx, ry + d + j * 1.25 * h, w, h};
        cand[nc++] = (struct plot_box){sx, ry - d - h - j * 1.25 * h, w, h};
    }
    int best = 0;
    double bb = INFINITY;
    for (int i = 0; i < nc; i++) {
        double b = badness(&cand[i], placed, nplaced, pts, npts, mr, W, H);
        if (b <= 0) {
            best = i;
            break;
        }
        if (b < bb) {
            bb = b;
            best = i;
        }
    }
    *out = cand[best];
    return best >= beside;
}

int plot_zoom_scale(const double *wn, int n, double *zr)
{
    double w[PLOT_MAX_SERIES * MODEL_MAX_N];
    int m = 0;
    for (int i = 0; i < n && m < (int)(sizeof w / sizeof w[0]); i++)
        if (plottable(wn[i]) && wn[i] > 0) {
            /* insertion sort: a few hundred roots at most */
            int j = m++;
            while (j > 0 && w[j - 1] > wn[i]) {
                w[j] = w[j - 1];
                j--;
            }
            w[j] = wn[i];
        }
    int gap = -1;
    double ratio = 0;
    for (int i = 0; i + 1 < m; i++)
        if (w[i + 1] / w[i] > ratio) {
            ratio = w[i + 1] / w[i];
            gap = i;
        }
    if (gap < 0 || ratio < PLOT_ZOOM_RATIO)
        return 0;
    *zr = w[gap];
    return 1;
}

void plot_splane_view(const double *re, const double *im, int n, double aspect,
                      struct plot_view *v)
{
    double xmin = 0, xmax = 0, ymax = 0;
    for (int i = 0; i < n; i++) {
        if (!plottable(re[i]) || !plottable(im[i]))
            continue;
        xmin = fmin(xmin, re[i]);
        xmax = fmax(xmax, re[i]);
        ymax = fmax(ymax, fabs(im[i]));
    }
    double ext = fmax(xmax - xmin, 2 * ymax);
    if (!(ext > 0))
        ext = 1;
    double pad = 0.15 * ext;
    v->xl = xmin - pad;
    v->xr = xmax + pad;
    v->yr = ymax + pad;
    if (!(aspect > 0))
        aspect = 1;
    double wd = v->xr - v->xl, ht = 2 * v->yr;
    if (wd < aspect * ht) {
        /* room to spare across: most of it on the stable side */
        double extra = aspect * ht - wd;
        v->xl -= 0.85 * extra;
        v->xr += 0.15 * extra;
    } else {
        v->yr = wd / aspect / 2;
    }
    v->yl = -v->yr;
}

double plot_ticks(double lo, double hi, int maxticks, double *a, double *b)
{
    if (!plottable(lo) || !plottable(hi) || lo > hi) {
        lo = -1;
        hi = 1;
    }
    if (hi - lo < 1e-12 * fmax(1, fmax(fabs(lo), fabs(hi)))) {
        /* a flat trace: a range around it */
        double m = fabs(lo) > 0 ? 0.1 * fabs(lo) : 1;
        lo -= m;
        hi += m;
    }
    if (maxticks < 2)
        maxticks = 2;
    double step = nice_ceil((hi - lo) / (maxticks - 1));
    for (;;) {
        *a = floor(lo / step + 1e-9) * step;
        *b = ceil(hi / step - 1e-9) * step;
        if ((*b - *a) / step + 1 <= maxticks + 1e-9)
            break;
        step = nice_ceil(step * 1.01);
    }
    if (*b - *a < step)
        *b = *a + step;
    return step;
}

/* ---- the s-plane ---------------------------------------------------------------------- */

#define PLOT_MAX_ASPECT 1.6 /* widest s-plane plot area, width/height */

/* The roots of one model as a data block $rN (re, im; both members of a pair); roots that
 * cannot be plotted are counted in *left_out instead. */
static void roots_block(struct strbuf *sb, int k, const struct modes *ms, long *left_out)
{
    sb_printf(sb, "$r%d << EOD\n", k);
    for (int i = 0; i < ms->n; i++) {
        const struct mode_metrics *m = &ms->mode[i].m;
        if (!root_ok(m)) {
            *left_out += m->im > 0 ? 2 : 1;
            continue;
        }
        sb_printf(sb, "%.8g %.8g\n", m->re, m->im);
        if (m->im > 0)
            sb_printf(sb, "%.8g %.8g\n", m->re, -m->im);
    }
    sb_printf(sb, "EOD\n");
}

/* One panel of an s-plane figure. */
struct sp_panel {
    int row;              /* row of models it shows */
    int zoom;             /* 1: the zoomed panel near the origin */
    double zr;            /* zoom: largest wn of its roots; main panel: the zoom's, or 0 */
    double x0, y0, w, h;  /* plot area, layout units from the lower left of the page */
    struct plot_view v;   /* its ranges */
};

/* The style (colour, point type) of roots[k]: its place in its row. */
static int row_style(const struct plot_roots *roots, int k)
{
    int i = 0;
    for (int j = 0; j < k; j++)
        i += roots[j].row == roots[k].row;
    return i;
}

/* Whether root m belongs in panel p's view (main: every root; zoom: the small ones). */
static int in_scale(const struct sp_panel *p, const struct mode_metrics *m)
{
    return root_ok(m) && (!p->zoom || m->wn <= p->zr * (1 + 1e-9));
}

/* Whether the point (x, y) lies in the view. */
static int in_view(const struct plot_view *v, double x, double y)
{
    return x >= v->xl && x <= v->xr && y >= v->yl && y <= v->yr;
}

/* The figure's pages (dumb) or its page size: W x H layout units. */
struct sp_fig {
    const struct plot_out *po;
    struct metrics mt;
    double W, H;
    int simple;                        /* text terminal: no grid, letters for roots */
    const struct plot_roots *roots;
    int nroots;
    const struct plot_splane_extra *ex; /* plot_splane_ex's extras, or NULL */
};

static int hq_panel(const struct sp_fig *f, const struct sp_panel *p);

/* The mode labels, grid labels and leader lines of panel p into sb, placed so that no two
 * overlap and none covers a root: every mode of the row's first model, and the modes of
 * approximations that do not sit on a labelled root of the same name. */
static void panel_labels(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p)
{
    const struct plot_view *v = &p->v;
    const struct metrics *mt = &f->mt;
    double sx = p->w / (v->xr - v->xl), sy = p->h / (v->yr - v->yl);
#define PX(x) (((x) - v->xl) * sx)
#define PY(y) (((y) - v->yl) * sy)
    static double pts[PLOT_MAX_SERIES * MODEL_MAX_N * 2][2];
    int npts = 0;
    for (int k = 0; k < f->nroots; k++) {
        if (f->roots[k].row != p->row)
            continue;
        const struct modes *ms = f->roots[k].modes;
        for (int i = 0; i < ms->n; i++) {
            const struct mode_metrics *m = &ms->mode[i].m;
            if (!root_ok(m))
                continue;
            for (int s = 1; s >= (m->im > 0 ? -1 : 1); s -= 2)
                if (in_view(v, m->re, s * m->im)) {
                    pts[npts][0] = PX(m->re);
                    pts[npts++][1] = PY(s * m->im);
                }
        }
    }
    static struct plot_box placed[PLOT_MAX_SERIES * MODEL_MAX_N + 64];
    static double lroot[PLOT_MAX_SERIES * MODEL_MAX_N][2];
    static const char *lname[PLOT_MAX_SERIES * MODEL_MAX_N];
    int np = 0, nl = 0;
    int first = -1;
    for (int k = 0; k < f->nroots; k++) {
        if (f->roots[k].row != p->row)
            continue;
        if (first < 0)
            first = k;
        const struct modes *ms = f->roots[k].modes;
        for (int i = 0; i < ms->n; i++) {
            const struct mode_metrics *m = &ms->mode[i].m;
            if (!in_scale(p, m) || !in_view(v, m->re, m->im))
                continue;
            /* in the main panel the small roots are the zoom's to label */
            if (!p->zoom && p->zr > 0 && m->wn <= p->zr * (1 + 1e-9))
                continue;
            double rx = PX(m->re), ry = PY(m->im);
            const char *name = ms->mode[i].name;
            int dup = 0;
            for (int j = 0; j < nl && k != first; j++)
                if (strcmp(lname[j], name) == 0 &&
                    hypot(lroot[j][0] - rx, lroot[j][1] - ry) < 2.5 * mt->mr)
                    dup = 1;
            if (dup)
                continue;
            char text[2 * MODEL_NAME_MAX + 8];
            if (k == first)
                snprintf(text, sizeof text, "%s", name);
            else
                snprintf(text, sizeof text, "%s (%s)", name, f->roots[k].model);
            struct plot_box b;
            int off = plot_place_label(placed, np, (const double(*)[2])pts, npts, mt->mr, rx,
                                       ry, text_len(text) * mt->cw, mt->ch, p->w, p->h, &b);
            placed[np++] = b;
            lname[nl] = name;
            lroot[nl][0] = rx;
            lroot[nl++][1] = ry;
            const char *col = f->simple ? "" : COLORS[row_style(f->roots, k) % NSTYLE];
            double lx = v->xl + b.x / sx, ly = v->yl + (b.y + b.h / 2) / sy;
            sb_printf(sb, "set label ");
            plot_quote(sb, text);
            sb_printf(sb, " at %.6g,%.6g left", lx, ly);
            if (!f->simple)
                sb_printf(sb, " tc rgb '%s' font ',9' boxed front", col);
            sb_printf(sb, "\n");
            if (off && !f->simple) {
                double ax = b.x + b.w / 2, ay = b.y > ry ? b.y : b.y + b.h;
                sb_printf(sb, "set arrow from %.6g,%.6g to %.6g,%.6g nohead lw 0.6 lc rgb '%s'\n",
                          v->xl + ax / sx, v->yl + ay / sy, m->re, m->im, col);
            }
        }
    }
    if (f->simple)
        return;
    /* the grid's labels where they are free: zeta where a ray leaves the top (or left)
     * edge, wn below the real axis */
    static const double zetas[] = {0.02, 0.08, 0.19, 0.35, 0.5, 0.7};
    /* with the Dutch-roll regions drawn, their edges stand for the first three rays */
    for (int i = hq_panel(f, p) ? 3 : 0; i < 6; i++) {
        double z = zetas[i], w = sqrt(1 - z * z);
        char text[32];
        snprintf(text, sizeof text, "ζ=%g", z);
        double tw = text_len(text) * mt->cw * 0.9;
        /* beside the ray near the top edge, a line lower while that is taken */
        struct plot_box b;
        int free = 0;
        for (int j = 0; j < 3 && !free; j++) {
            double y = v->yr - (0.5 + 1.1 * j) * mt->ch / sy, x = -z / w * y;
            if (x < v->xl + 0.02 * (v->xr - v->xl)) {
                x = v->xl + 0.02 * (v->xr - v->xl);
                y = -w / z * x;
            }
            b = (struct plot_box){PX(x) - tw - 0.3 * mt->cw, PY(y) - mt->ch / 2, tw, mt->ch};
            if (b.x < 0)
                b.x = PX(x) + 0.3 * mt->cw;
            if (b.y + b.h > p->h)
                b.y = p->h - b.h;
            /* free with half a character to spare on each side: two labels never touch */
            struct plot_box pb = {fmax(b.x - 0.5 * mt->cw, 0), b.y, 0, b.h};
            pb.w = fmin(b.x + b.w + 0.5 * mt->cw, p->w) - pb.x;
            free = badness(&pb, placed, np, (const double(*)[2])pts, npts, mt->mr, p->w, p->h) <= 0;
            if (free)
                placed[np] = pb;
        }
        if (!free)
            continue;
        np++;
        sb_printf(sb, "set label '%s' at %.6g,%.6g left tc rgb '%s' font ',8' boxed front\n", text,
                  v->xl + b.x / sx, v->yl + (b.y + b.h / 2) / sy,
                  i < 3 ? "#b06000" : "#707070");
    }
    double R = fmax(-v->xl, v->yr), step = nice_ceil(R / 4);
    for (double w = step; w < R; w += step) {
        if (-w < v->xl)
            break;
        char text[48];
        snprintf(text, sizeof text, "ωn=%g", w);
        double tw = text_len(text) * mt->cw * 0.9;
        struct plot_box b = {PX(-w) - tw / 2, PY(0) - 1.3 * mt->ch, tw, mt->ch};
        if (badness(&b, placed, np, (const double(*)[2])pts, npts, mt->mr, p->w, p->h) > 0)
            continue;
        placed[np++] = b;
        sb_printf(sb, "set label '%s' at %.6g,%.6g left tc rgb '#707070' font ',8' boxed front\n", text,
                  v->xl + b.x / sx, v->yl + (b.y + b.h / 2) / sy);
    }
#undef PX
#undef PY
}

/* The grid of panel p as data block $gN: constant-wn arcs at nice radii (dotted), and the
 * constant-damping rays in $zN: the MIL-F-8785C Dutch-roll minimum damping ratios first
 * (doc/theory.md §4: 0.02 Level 2, 0.08 Level 1 Cat B and C, 0.19 Level 1 Cat A), then
 * 0.35, 0.5, 0.7 (index 2 in the block's second set). */
static void panel_grid(struct strbuf *sb, int n, const struct plot_view *v)
{
    double R = fmax(-v->xl, v->yr), L = 4 * fmax(R, v->xr - v->xl);
    static const double hq[] = {0.02, 0.08, 0.19}, other[] = {0.35, 0.5, 0.7};
    sb_printf(sb, "$z%d << EOD\n", n);
    for (int s = 0; s < 2; s++) {
        const double *z = s ? other : hq;
        for (int i = 0; i < 3; i++) {
            double w = sqrt(1 - z[i] * z[i]);
            sb_printf(sb, "%.6g %.6g\n0 0\n%.6g %.6g\n\n", -z[i] * L, w * L, -z[i] * L,
                      -w * L);
        }
        sb_printf(sb, "\n");
    }
    sb_printf(sb, "EOD\n$g%d << EOD\n", n);
    double step = nice_ceil(R / 4);
    for (double w = step; w < 1.5 * R; w += step) {
        for (int k = 0; k <= 90; k++) {
            double a = M_PI / 2 + M_PI * k / 90.0;
            sb_printf(sb, "%.6g %.6g\n", w * cos(a), w * sin(a));
        }
        sb_printf(sb, "\n");
    }
    sb_printf(sb, "NaN NaN\nEOD\n");
}

/* ---- the s-plane's extras (plot_splane_ex) -------------------------------------------- */

static const char *const HQ_FILL[3] = {"#dcefd6", "#f8f0c8", "#fbe0c8"};
static const char *const HQ_LINE[3] = {"#2e7d32", "#a08000", "#c05a10"};

/* Whether panel p draws the Dutch-roll level regions: asked for, a graphics terminal, and
 * the row's first model has a Dutch roll. */
static int hq_panel(const struct sp_fig *f, const struct sp_panel *p)
{
    if (!f->ex || !f->ex->hq.on || f->simple)
        return 0;
    for (int k = 0; k < f->nroots; k++)
        if (f->roots[k].row == p->row)
            return modes_find(f->roots[k].modes, "dutch_roll") != NULL;
    return 0;
}

/* The inner edge of Level L's region at angle phi from the negative real axis (|phi| <=
 * phimax): in polar form the region is zeta = cos(phi) >= zeta[L], and r >= wn[L] and
 * r cos(phi) >= zw[L] (zeta wn = -re; doc/theory.md §3); capped at R. */
static double hq_rmin(const struct plot_hq_regions *h, int L, double phi, double R)
{
    double w = isnan(h->wn[L]) ? 0 : h->wn[L], s = isnan(h->zw[L]) ? 0 : h->zw[L];
    double c = cos(phi), r = w;
    if (s > 0)
        r = c > s / R ? fmax(r, s / c) : R;
    return fmin(r, R);
}

static double hq_phimax(const struct plot_hq_regions *h, int L)
{
    double z = isnan(h->zeta[L]) ? 0 : h->zeta[L];
    return acos(fmin(1, fmax(0, z)));
}

/* Clips the polygon in[0..n-1] to the box [xl, xr] x [yl, yr] (Sutherland-Hodgman, one
 * edge at a time) into out (room for 2n + 8 points); returns the points left. */
static int clip_poly(const double (*in)[2], int n, double xl, double xr, double yl, double yr,
                     double (*out)[2], double (*tmp)[2])
{
    const double lim[4] = {xl, xr, yl, yr};
    int m = n;
    memcpy(out, in, sizeof *out * (size_t)n);
    for (int e = 0; e < 4 && m > 0; e++) {
        int ax = e / 2, lo = e % 2 == 0, k = 0;
        memcpy(tmp, out, sizeof *tmp * (size_t)m);
        for (int i = 0; i < m; i++) {
            const double *a = tmp[(i + m - 1) % m], *b = tmp[i];
            int ia = lo ? a[ax] >= lim[e] : a[ax] <= lim[e];
            int ib = lo ? b[ax] >= lim[e] : b[ax] <= lim[e];
            if (ia != ib) {
                double t = (lim[e] - a[ax]) / (b[ax] - a[ax]);
                out[k][0] = a[0] + t * (b[0] - a[0]);
                out[k][1] = a[1] + t * (b[1] - a[1]);
                out[k][ax] = lim[e];
                k++;
            }
            if (ib) {
                out[k][0] = b[0];
                out[k][1] = b[1];
                k++;
            }
        }
        m = k;
    }
    return m;
}

/* The regions of panel n as data blocks: $hqN_L the polygon of Level L's region (out to a
 * radius R beyond the view, clipped to the view), $hbN_L its boundary (the inner edge and
 * the zeta rays). The key names them. */
static void hq_regions(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p,
                       int n)
{
    const struct plot_hq_regions *h = &f->ex->hq;
    const struct plot_view *v = &p->v;
    double R = 4 * fmax(fmax(-v->xl, v->xr), fmax(-v->yl, v->yr));
    const int N = 240;
    for (int L = 0; L < 3; L++) {
        double pm = hq_phimax(h, L);
        /* the polygon: the inner edge, then back along radius R; clipped to a little more
         * than the view (gnuplot's own clipping of filled curves is not reliable) */
        static double poly[2 * 241][2], out[4 * 241 + 8][2], tmp[4 * 241 + 8][2];
        int np = 0;
        for (int i = 0; i <= N; i++) {
            double phi = -pm + 2 * pm * i / N, r = hq_rmin(h, L, phi, R);
            poly[np][0] = -r * cos(phi);
            poly[np++][1] = r * sin(phi);
        }
        for (int i = 0; i <= N; i++) {
            double phi = pm - 2 * pm * i / N;
            poly[np][0] = -R * cos(phi);
            poly[np++][1] = R * sin(phi);
        }
        double mx = 0.01 * (v->xr - v->xl), my = 0.01 * (v->yr - v->yl);
        int nc = clip_poly((const double(*)[2])poly, np, v->xl - mx, v->xr + mx, v->yl - my,
                           v->yr + my, out, tmp);
        sb_printf(sb, "$hq%d_%d << EOD\n", n, L);
        for (int i = 0; i < nc; i++)
            sb_printf(sb, "%.6g %.6g\n", out[i][0], out[i][1]);
        if (nc == 0)
            sb_printf(sb, "NaN NaN\n");
        sb_printf(sb, "EOD\n$hb%d_%d << EOD\n", n, L);
        /* the lower ray, the inner edge, the upper ray */
        sb_printf(sb, "%.6g %.6g\n", -R * cos(pm), -R * sin(pm));
        for (int i = 0; i <= N; i++) {
            double phi = -pm + 2 * pm * i / N, r = hq_rmin(h, L, phi, R);
            sb_printf(sb, "%.6g %.6g\n", -r * cos(phi), r * sin(phi));
        }
        sb_printf(sb, "%.6g %.6g\nEOD\n", -R * cos(pm), R * sin(pm));
    }
}

/* The ghost roots of panel p: for every model of its row with roots before the last edit,
 * a hollow marker where each root was and an arrow to the root it became ($bK data
 * blocks are written once by plot_splane_ex). */
static void ghost_arrows(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p)
{
    if (!f->ex || f->simple)
        return;
    const struct plot_view *v = &p->v;
    double tiny = 1e-3 * fmax(v->xr - v->xl, v->yr - v->yl);
    for (int k = 0; k < f->nroots; k++) {
        const struct plot_before *b = &f->ex->before[k];
        if (f->roots[k].row != p->row || !b->modes)
            continue;
        const struct modes *now = f->roots[k].modes;
        for (int i = 0; i < b->track.n && i < b->modes->n; i++) {
            const struct mode_metrics *m0 = &b->modes->mode[i].m;
            if (!in_scale(p, m0) || !in_view(v, m0->re, m0->im))
                continue;
            for (int j = 0; j < 2; j++) {
                int t = b->track.to[i][j];
                if (t < 0 || t >= now->n)
                    continue;
                const struct mode_metrics *m1 = &now->mode[t].m;
                if (!root_ok(m1) || !in_view(v, m1->re, m1->im))
                    continue;
                for (int s = 1; s >= -1; s -= 2) {
                    double y0 = s * m0->im, y1 = s * m1->im;
                    if (s < 0 && m0->im == 0 && m1->im == 0)
                        continue;
                    if (hypot(m1->re - m0->re, y1 - y0) < tiny)
                        continue;
                    sb_printf(sb, "set arrow from %.8g,%.8g to %.8g,%.8g head size screen "
                                  "0.012,25 lw 1.2 lc rgb '%s' front\n",
                              m0->re, y0, m1->re, y1, COLORS[row_style(f->roots, k) % NSTYLE]);
                }
            }
        }
    }
}

/* The roots before the last edit of roots[k] as data block $bK (both members of a pair),
 * the ones that moved only; returns how many. */
static int ghost_block(struct strbuf *sb, int k, const struct plot_roots *roots,
                       const struct plot_before *b)
{
    int cnt = 0;
    sb_printf(sb, "$b%d << EOD\n", k);
    for (int i = 0; b->modes && i < b->modes->n && i < b->track.n; i++) {
        const struct mode_metrics *m0 = &b->modes->mode[i].m;
        if (!root_ok(m0))
            continue;
        int moved = 0;
        for (int j = 0; j < 2; j++) {
            int t = b->track.to[i][j];
            if (t >= 0 && t < roots[k].modes->n) {
                const struct mode_metrics *m1 = &roots[k].modes->mode[t].m;
                moved |= hypot(m1->re - m0->re, fabs(m1->im) - fabs(m0->im)) >
                         1e-9 * fmax(1, m0->wn);
            }
        }
        if (!moved)
            continue;
        sb_printf(sb, "%.8g %.8g\n", m0->re, m0->im);
        cnt++;
        if (m0->im > 0)
            sb_printf(sb, "%.8g %.8g\n", m0->re, -m0->im);
    }
    sb_printf(sb, "NaN NaN\nEOD\n");
    return cnt;
}

/* Panel p's margins (the page is the panel alone in a text plot), its ranges and, in a
 * picture, x ticks as many as their labels fit. */
static void panel_frame(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p)
{
    const struct metrics *mt = &f->mt;
    if (f->simple) {
        /* margins in characters: the page is this panel alone */
        sb_printf(sb, "set lmargin %d\nset rmargin %d\nset tmargin %d\nset bmargin %d\n",
                  (int)lround(p->x0), (int)lround(f->W - p->x0 - p->w),
                  (int)lround((f->H - p->y0 - p->h) / mt->ch),
                  (int)lround(p->y0 / mt->ch));
    } else {
        sb_printf(sb, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n"
                      "set bmargin at screen %.5f\nset tmargin at screen %.5f\n"
                      "set size ratio -1\n",
                  p->x0 / f->W, (p->x0 + p->w) / f->W, p->y0 / f->H, (p->y0 + p->h) / f->H);
    }
    sb_printf(sb, "set xrange [%.6g:%.6g]\nset yrange [%.6g:%.6g]\n", p->v.xl, p->v.xr, p->v.yl,
              p->v.yr);
    if (!f->simple) {
        /* x ticks as many as their labels fit with two characters between them (gnuplot's
         * own choice ran "-0.012-0.01-0.008" together in a narrow zoom panel) */
        for (int maxt = 11; maxt >= 2; maxt--) {
            double a, b, step = plot_ticks(p->v.xl, p->v.xr, maxt, &a, &b);
            int nt = 0, lw = 0;
            for (double x = ceil(p->v.xl / step - 1e-9) * step; x <= p->v.xr + 1e-9 * step;
                 x += step) {
                char t[32];
                int l = snprintf(t, sizeof t, "%g", fabs(x) < 1e-9 * step ? 0 : x);
                lw = l > lw ? l : lw;
                nt++;
            }
            if (maxt == 2 || nt * (lw + 2) * 1.1 * mt->cw <= p->w) {
                sb_printf(sb, "set xtics %.6g\n", step);
                break;
            }
        }
    }
}

/* Panel p's axis labels (time unit tu), and in a picture its key beside it at (kx, ky)
 * (layout units) when key, the unstable half-plane, the zoom panel's outline and the axes. */
static void panel_axes(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p,
                       const char *tu, int key, double kx, double ky)
{
    char xl[64], yl[64];
    snprintf(xl, sizeof xl, "real part (1/%s)", tu);
    snprintf(yl, sizeof yl, "imaginary part (rad/%s)", tu);
    sb_printf(sb, "set xlabel ");
    plot_quote(sb, xl);
    sb_printf(sb, "\nset ylabel ");
    plot_quote(sb, yl);
    sb_printf(sb, "\n");
    if (f->simple) {
        sb_printf(sb, "unset key\nset yzeroaxis lt 0\nset xzeroaxis lt 0\n");
    } else {
        if (key)
            sb_printf(sb, "set key at screen %.5f,%.5f right top Left reverse box opaque "
                          "samplen 1.5 spacing 1.1\n",
                      kx / f->W, ky / f->H);
        else
            sb_printf(sb, "unset key\n");
        sb_printf(sb, "set object 1 rect from 0,%.6g to %.6g,%.6g behind fc rgb '#fde8e8' "
                      "fs solid 1.0 noborder\n",
                  p->v.yl, p->v.xr, p->v.yr);
        if (!p->zoom && p->zr > 0) {
            /* where the zoomed panel looks */
            double z = p->zr * 1.2;
            sb_printf(sb, "set object 2 rect from %.6g,%.6g to %.6g,%.6g front fs empty "
                          "border lc rgb '#505050' dt 2\n",
                      -z, -z, z, z);
        }
        /* labels on a white ground, so that grid lines do not strike them through */
        sb_printf(sb, "set style textbox opaque noborder margins 0.5,0.5\n");
        sb_printf(sb, "set yzeroaxis lt 1 lc rgb '#404040' lw 1.2\n"
                      "set xzeroaxis lt 1 lc rgb '#a0a0a0' lw 0.8\n");
    }
}

/* The captions below the figure: the regions or the rays, and the grid's arcs, the
 * markers and the hollow markers (time unit tu). */
static void panel_captions(struct strbuf *sb, const struct sp_fig *f, const char *tu)
{
    const struct metrics *mt = &f->mt;
    if (f->ex && f->ex->hq.on) {
        char cap[300];
        snprintf(cap, sizeof cap, "Shaded: the MIL-F-8785C Dutch-roll Level 1, 2, 3 regions "
                 "(ζ, ζωn, ωn minimums of 3.3.1.1), %s; white: worse than Level 3.",
                 f->ex->hq.label ? f->ex->hq.label : "");
        sb_printf(sb, "set label ");
        plot_quote(sb, cap);
        sb_printf(sb, " at screen 0.01,%.5f left font ',9'\n", 1.7 * mt->ch / f->H);
    } else {
        sb_printf(sb, "set label 'Dashed rays: ζ = 0.02, 0.08, 0.19, the MIL-F-8785C Dutch-roll "
                      "minimum damping of Level 2, Level 1 Cat B and C, Level 1 Cat A. Dotted: "
                      "ζ = 0.35, 0.5, 0.7' at screen 0.01,%.5f left font ',9'\n",
                  1.7 * mt->ch / f->H);
    }
    char cap[300];
    int ghosts = 0;
    for (int k = 0; f->ex && k < f->nroots; k++)
        ghosts |= f->ex->before[k].modes != NULL;
    /* with regions, a row without a Dutch roll still has the dashed rays */
    int rays = 0;
    for (int k = 0; f->ex && f->ex->hq.on && k < f->nroots; k++)
        rays |= row_style(f->roots, k) == 0 && !modes_find(f->roots[k].modes, "dutch_roll");
    const char *approx = row_style(f->roots, f->nroots - 1) > 0 ? " Other markers: "
                                                                  "approximations." : "";
    if (f->ex && f->ex->hq.on)
        snprintf(cap, sizeof cap, "%sDotted: ζ = 0.35, 0.5, 0.7, arcs of constant ωn "
                 "(rad/%s). Pink: unstable.%s%s",
                 rays ? "Dashed: ζ = 0.02, 0.08, 0.19 (rows without regions). " : "", tu,
                 approx, ghosts ? " Hollow: before the last edit." : "");
    else
        snprintf(cap, sizeof cap, "and arcs of constant ωn (rad/%s). Shaded: the unstable "
                 "right half-plane.%s%s", tu, approx,
                 ghosts ? " Hollow: the roots before the last edit." : "");
    sb_printf(sb, "set label ");
    plot_quote(sb, cap);
    sb_printf(sb, " at screen 0.01,%.5f left font ',9'\n", 0.6 * mt->ch / f->H);
}

/* A text plot's legend (tkey, one label per line) from the bottom left corner up. */
static void panel_text_key(struct strbuf *sb, const struct strbuf *tkey)
{
    const char *t = sb_str(tkey);
    int nlines = 1;
    for (const char *q = t; *q; q++)
        nlines += *q == '\n';
    for (int line = 0; *t; line++) {
        size_t len = strcspn(t, "\n");
        char buf[1024];
        snprintf(buf, sizeof buf, "%.*s", (int)(len < sizeof buf ? len : sizeof buf - 1), t);
        sb_printf(sb, "set label ");
        plot_quote(sb, buf);
        sb_printf(sb, " at character 1,%d left\n", nlines - line);
        t += len + (t[len] == '\n');
    }
}

/* Panel p's plot command (its index n): the regions (hq) or the rays and arcs, then the
 * roots of its row, with the roots before the last edit. */
static void panel_plot(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p,
                       int n, int hq)
{
    sb_printf(sb, "plot ");
    if (hq) {
        for (int L = 2; L >= 0; L--)
            sb_printf(sb, "$hq%d_%d u 1:2 w filledcurves closed fc rgb '%s' fs solid 1.0 "
                          "noborder t 'Dutch roll Level %d', \\\n     ",
                      n, L, HQ_FILL[L], L + 1);
        for (int L = 2; L >= 0; L--)
            sb_printf(sb, "$hb%d_%d u 1:2 w l dt 2 lw 1.2 lc rgb '%s' notitle, \\\n     ", n,
                      L, HQ_LINE[L]);
    }
    if (!f->simple && hq)
        sb_printf(sb, "$g%d u 1:2 w l dt 3 lc rgb '#b0b0b0' notitle, \\\n"
                      "     $z%d i 1 u 1:2 w l dt 3 lc rgb '#a0a0a0' notitle",
                  n, n);
    else if (!f->simple)
        sb_printf(sb, "$g%d u 1:2 w l dt 3 lc rgb '#b0b0b0' notitle, \\\n"
                      "     $z%d i 0 u 1:2 w l dt 2 lw 1.2 lc rgb '#d08020' t 'ζ 0.02, 0.08, "
                      "0.19', \\\n     $z%d i 1 u 1:2 w l dt 3 lc rgb '#a0a0a0' notitle",
                  n, n, n);
    int any = !f->simple;
    for (int k = 0; k < f->nroots; k++) {
        if (f->roots[k].row != p->row)
            continue;
        sb_printf(sb, "%s", any ? ", \\\n     " : "");
        any = 1;
        int st = row_style(f->roots, k);
        if (f->simple)
            sb_printf(sb, "$r%d u 1:2 w p pt %d notitle", k, k + 1);
        else {
            sb_printf(sb, "$r%d u 1:2 w p pt %d ps %.1f lw 2 lc rgb '%s' t ", k,
                      POINTS[st % NSTYLE], st == 0 ? 1.8 : 1.5, COLORS[st % NSTYLE]);
            plot_quote(sb, f->roots[k].model);
            if (f->ex && f->ex->before[k].modes) {
                char t[MODEL_NAME_MAX + 24];
                snprintf(t, sizeof t, "%s before the edit", f->roots[k].model);
                sb_printf(sb, ", \\\n     $b%d u 1:2 w p pt 6 ps 1.6 lw 1.5 lc rgb '%s' t ", k,
                          COLORS[st % NSTYLE]);
                plot_quote(sb, t);
            }
        }
    }
    sb_printf(sb, "\n");
}

/* Panel p (its index n) into sb: ranges, margins, axes, grid, labels and the roots of its
 * row; key: the row's legend beside it at (kx, ky) (layout units), caption: the grid's
 * explanation below the figure. */
static void splane_panel(struct strbuf *sb, const struct sp_fig *f, const struct sp_panel *p,
                         int n, const char *ptitle, int key, double kx, double ky, int caption,
                         const struct strbuf *tkey)
{
    int prime = 0;
    for (int k = 0; k < f->nroots; k++)
        if (f->roots[k].row == p->row) {
            prime = f->roots[k].prime;
            break;
        }
    const char *tu = prime ? "s'" : "s";
    if (!f->simple)
        panel_grid(sb, n, &p->v);
    int hq = hq_panel(f, p);
    sb_printf(sb, "set title ");
    plot_quote(sb, ptitle);
    sb_printf(sb, "\nunset object\nunset arrow\nunset label\n");
    if (hq)
        hq_regions(sb, f, p, n);
    panel_frame(sb, f, p);
    panel_axes(sb, f, p, tu, key, kx, ky);
    panel_labels(sb, f, p);
    ghost_arrows(sb, f, p);
    if (caption)
        panel_captions(sb, f, tu);
    if (f->simple)
        panel_text_key(sb, tkey);
    panel_plot(sb, f, p, n, hq);
}

/* The roots (re, im of the upper members) of row in panel p's scale into re, im; count. */
static int row_roots(const struct sp_fig *f, const struct sp_panel *p, double *re, double *im)
{
    int n = 0;
    for (int k = 0; k < f->nroots; k++) {
        if (f->roots[k].row != p->row)
            continue;
        /* the roots now and, after an edit, before it (the view shows where they moved) */
        for (int g = 0; g < 2; g++) {
            const struct modes *ms = g ? (f->ex ? f->ex->before[k].modes : NULL) : f->roots[k].modes;
            for (int i = 0; ms && i < ms->n; i++)
                if (in_scale(p, &ms->mode[i].m)) {
                    re[n] = ms->mode[i].m.re;
                    im[n++] = ms->mode[i].m.im;
                }
        }
    }
    return n;
}

/* The key of a text page: the letter of each model of row ('A' + k: the dumb terminal
 * draws point type k + 1 as that letter), in lines of at most W - 3 characters separated by
 * newlines, into key (emptied first). The number of lines. */
static int letter_key(struct strbuf *key, const struct plot_roots *roots, int nroots, int row,
                      double W)
{
    sb_free(key);
    int col = 6, lines = 1;
    sb_printf(key, "roots:");
    for (int k = 0; k < nroots; k++) {
        if (roots[k].row != row)
            continue;
        int len = 4 + text_len(roots[k].model);
        if (col + len > W - 3) {
            sb_printf(key, "\n      ");
            col = 6;
            lines++;
        }
        sb_printf(key, "  %c ", 'A' + k);
        sb_append(key, roots[k].model, strlen(roots[k].model));
        col += len;
    }
    return lines;
}

int plot_splane(struct strbuf *sb, const struct plot_out *po, const char *title,
                const struct plot_roots *roots, int nroots, long *left_out, char **err)
{
    return plot_splane_ex(sb, po, title, roots, nroots, NULL, left_out, err);
}

int plot_splane_ex(struct strbuf *sb, const struct plot_out *po, const char *title,
                   const struct plot_roots *roots, int nroots, const struct plot_splane_extra *ex,
                   long *left_out, char **err)
{
    *left_out = 0;
    if (nroots < 1 || nroots > PLOT_MAX_SERIES)
        return err_set(err, "an s-plane plot takes 1 to %d models, not %d", PLOT_MAX_SERIES,
                       nroots);
    terminal(sb, po);
    for (int k = 0; k < nroots; k++)
        roots_block(sb, k, roots[k].modes, left_out);
    if (ex && po->type != PT_DUMB)
        for (int k = 0; k < nroots; k++)
            if (ex->before[k].modes)
                ghost_block(sb, k, roots, &ex->before[k]);
    struct sp_fig f = {.po = po, .mt = metrics_for(po), .roots = roots, .nroots = nroots,
                       .simple = po->type == PT_DUMB, .ex = ex};
    const struct metrics *mt = &f.mt;
    f.W = po->width;
    f.H = f.simple ? 2.0 * po->height : po->height;
    int nrows = 0;
    for (int k = 0; k < nroots; k++)
        if (roots[k].row + 1 > nrows)
            nrows = roots[k].row + 1;
    if (nrows > PLOT_MAX_SERIES)
        nrows = PLOT_MAX_SERIES;
    /* the zoom of each row */
    double zr[PLOT_MAX_SERIES];
    int zoom[PLOT_MAX_SERIES];
    /* every root of a row, now and before an edit (row_roots) */
    static double re[2 * PLOT_MAX_SERIES * MODEL_MAX_N], im[2 * PLOT_MAX_SERIES * MODEL_MAX_N];
    for (int r = 0; r < nrows; r++) {
        int n = 0;
        for (int k = 0; k < nroots; k++)
            if (roots[k].row == r)
                for (int i = 0; i < roots[k].modes->n; i++)
                    if (root_ok(&roots[k].modes->mode[i].m))
                        re[n++] = roots[k].modes->mode[i].m.wn;
        zoom[r] = plot_zoom_scale(re, n, &zr[r]);
    }
    /* page layout: title on top, the caption below, the legends in a column on the right */
    int maxname = 0;
    for (int k = 0; k < nroots; k++)
        if (text_len(roots[k].model) > maxname)
            maxname = text_len(roots[k].model);
    for (int k = 0; ex && k < nroots; k++)
        if (ex->before[k].modes && text_len(roots[k].model) + 16 > maxname)
            maxname = text_len(roots[k].model) + 16; /* "MODEL before the edit" */
    if (maxname < 18)
        maxname = 18; /* the rays' entry, "Dutch roll Level 1" */
    double top = f.simple ? 2 * mt->ch : 2.6 * mt->ch, bottom = f.simple ? 0 : 2.6 * mt->ch;
    double kw = f.simple ? 0 : (maxname + 10) * mt->cw;
    double lm = f.simple ? 9 : 8 * mt->cw + 2.5 * mt->ch, rm = f.simple ? 2 : 1.5 * mt->cw;
    double tm = f.simple ? 0 : 1.9 * mt->ch, bm = f.simple ? 2 * mt->ch : 3.3 * mt->ch;
    /* text: the key of the letters below the page */
    struct strbuf key = {0};
    double rh = (f.H - top - bottom) / nrows;
    if (!f.simple) {
        sb_printf(sb, "set multiplot title ");
        plot_quote(sb, title);
        sb_printf(sb, "\n");
    }
    int np = 0;
    for (int r = 0; r < nrows; r++) {
        int cols = zoom[r] ? 2 : 1;
        double cw = (f.W - kw) / (f.simple ? 1 : cols);
        for (int c = 0; c < cols; c++) {
            struct sp_panel p = {.row = r, .zoom = c == 1, .zr = zoom[r] ? zr[r] : 0};
            /* text: the key of the letters on the page's last lines, below the axis label */
            double bmr = bm;
            if (f.simple)
                bmr += (letter_key(&key, roots, nroots, r, f.W) + 1) * mt->ch;
            double cx0 = f.simple ? 0 : c * cw, cy0 = f.simple ? 0 : f.H - top - (r + 1) * rh;
            double ch = f.simple ? f.H - top : rh;
            p.x0 = cx0 + lm;
            p.w = cw - lm - rm;
            p.y0 = cy0 + bmr;
            p.h = ch - tm - bmr;
            if (f.simple) {
                /* whole characters */
                p.h = floor(p.h / mt->ch) * mt->ch;
            } else if (p.w > PLOT_MAX_ASPECT * p.h) {
                /* a lone panel in a wide row: equal scales would fill it with empty left
                 * half-plane, so it keeps to the middle */
                double nw = PLOT_MAX_ASPECT * p.h;
                p.x0 += (p.w - nw) / 2;
                p.w = nw;
            }
            int n = row_roots(&f, &p, re, im);
            plot_splane_view(re, im, n, p.w / p.h, &p.v);
            char pt[600];
            const char *what = p.zoom ? "near the origin" : zoom[r] ? "all roots" : "";
            /* a row is named by its first model (its legend names the others) */
            const char *model_list = "";
            for (int k = 0; k < nroots; k++)
                if (roots[k].row == r) {
                    model_list = roots[k].model;
                    break;
                }
            char z[80] = "";
            if (p.zoom)
                snprintf(z, sizeof z, " (ωn ≤ %.3g)", zr[r]);
            if (f.simple) {
                /* the page's own part first: a long title is cut at the end */
                char t[800];
                snprintf(t, sizeof t, "%s%s%s%s%s%s", nrows > 1 ? model_list : "",
                         nrows > 1 ? ": " : "", what, z, *what || nrows > 1 ? " - " : "", title);
                fit_text(pt, sizeof pt, t, po->width - 2);
            } else if (nrows > 1) {
                snprintf(pt, sizeof pt, "%s%s%s%s", model_list, *what ? ": " : "", what, z);
            } else {
                snprintf(pt, sizeof pt, "%s%s", what, z);
            }
            int last = r == nrows - 1 && c == cols - 1;
            splane_panel(sb, &f, &p, np++, pt, c == 0, f.W - 0.5 * mt->cw,
                         f.H - top - r * rh - tm, last && !f.simple, &key);
        }
    }
    if (key.oom)
        sb->oom = 1;
    sb_free(&key);
    if (!f.simple)
        sb_printf(sb, "unset multiplot\n");
    sb_printf(sb, "unset output\n");
    return 0;
}

/* ---- time histories ------------------------------------------------------------------- */

const char *plot_state_unit(const char *state, int units_us, double *scale)
{
    static const char *const angles[] = {"beta", "phi", "psi", "theta", "alpha", NULL};
    static const char *const rates[] = {"p", "q", "r", NULL};
    for (int i = 0; angles[i]; i++)
        if (strcmp(state, angles[i]) == 0) {
            *scale = 180.0 / M_PI;
            return "deg";
        }
    for (int i = 0; rates[i]; i++)
        if (strcmp(state, rates[i]) == 0) {
            *scale = 180.0 / M_PI;
            return "deg/s";
        }
    *scale = 1;
    if (strcmp(state, "pow") == 0) /* engine power, % (core/rigid.h) */
        return "%";
    /* the positions of the linearized models (core/linearize.h): north, east, altitude */
    if (strcmp(state, "xN") == 0 || strcmp(state, "yE") == 0 || strcmp(state, "h") == 0)
        return units_us ? "ft" : "m";
    return units_us ? "ft/s" : "m/s";
}

const char *plot_state_symbol(const char *state)
{
    static const char *const names[][2] = {{"beta", "β"}, {"phi", "φ"}, {"psi", "ψ"},
                                           {"theta", "θ"}, {"alpha", "α"}};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(state, names[i][0]) == 0)
            return names[i][1];
    return state;
}

/* The label unit of state in a plot: plot_state_unit's, or for a prime-system model
 * (NCSL 287-76: velocities / U0, time / (l/U0)) U0 for velocities and deg/s' for rates. */
static const char *time_unit_label(const char *state, int units_us, int prime, double *scale)
{
    const char *u = plot_state_unit(state, units_us, scale);
    if (!prime)
        return u;
    if (strcmp(u, "deg/s") == 0)
        return "deg/s'";
    if (strcmp(u, "deg") == 0)
        return u;
    return "U0";
}

double plot_time_points(int nseries, double npts, int nstates)
{
    return (double)nseries * npts * nstates;
}

int plot_time(struct strbuf *sb, const struct plot_out *po, const char *title,
              const struct plot_series *series, int nseries, const char *const *states,
              int nstates, int units_us, long *left_out, char **err)
{
    return plot_time_in(sb, po, title, series, nseries, states, nstates, units_us, NULL,
                        left_out, err);
}

/* The legend title of series k. */
static void series_title(struct strbuf *sb, const struct plot_series *series, int k)
{
    char t[96];
    /* the others approximate the first; "linear" beside "nonlinear" is its linearization */
    snprintf(t, sizeof t, "%s%s", series[k].model,
             k == 0 || strcmp(series[k].model, "linear") == 0 ? "" : " (approx.)");
    plot_quote(sb, t);
}

/* One block per series ($sK): t, then every requested state it has (in display units: scale
 * of time_unit_label), a missing or unplottable value NaN (counted in *left_out where the
 * model has the state); the range of each state over all series into lo, hi. 0, or -1 with
 * *err when interrupted. */
static int time_blocks(struct strbuf *sb, const struct plot_series *series, int nseries,
                       const char *const *states, int nstates, int units_us, int prime,
                       double *lo, double *hi, long *left_out, char **err)
{
    for (int j = 0; j < nstates; j++) {
        lo[j] = INFINITY;
        hi[j] = -INFINITY;
    }
    for (int k = 0; k < nseries; k++) {
        const struct sim_result *r = series[k].res;
        int idx[MODEL_MAX_N];
        double sc[MODEL_MAX_N];
        for (int j = 0; j < nstates; j++) {
            idx[j] = model_state(series[k].mo, states[j]);
            time_unit_label(states[j], units_us, prime, &sc[j]);
        }
        sb_printf(sb, "$s%d << EOD\n", k);
        for (int i = 0; i < r->npts; i++) {
            if ((i & 4095) == 0 && core_interrupt) /* up to 2,000,000 points: Ctrl-C stops it */
                return err_set(err, "interrupted");
            sb_printf(sb, "%.6g", r->t[i]);
            for (int j = 0; j < nstates; j++) {
                double v = idx[j] >= 0 ? r->x[(size_t)i * r->n + idx[j]] * sc[j] : NAN;
                if (plottable(v)) {
                    sb_printf(sb, " %.7g", v);
                    lo[j] = fmin(lo[j], v);
                    hi[j] = fmax(hi[j], v);
                } else {
                    /* a missing point (set datafile missing below) */
                    sb_printf(sb, " NaN");
                    if (idx[j] >= 0)
                        (*left_out)++;
                }
            }
            sb_printf(sb, "\n");
        }
        sb_printf(sb, "EOD\n");
    }
    return 0;
}

/* The block of the input's exact shape ($in) to time tmax (sim.c input_at: a step from 0,
 * a doublet +amp on [0, w), -amp on [w, 2w), then 0). */
static void time_input_block(struct strbuf *sb, const struct plot_input *in, double tmax)
{
    sb_printf(sb, "$in << EOD\n");
    if (in->kind == SIM_STEP) {
        sb_printf(sb, "0 %.7g\n%.6g %.7g\n", in->amp, tmax, in->amp);
    } else {
        double w = in->width;
        sb_printf(sb, "0 %.7g\n%.6g %.7g\n%.6g %.7g\n%.6g %.7g\n%.6g 0\n%.6g 0\n", in->amp, w,
                  in->amp, w, -in->amp, 2 * w, -in->amp, 2 * w, fmax(tmax, 2 * w));
    }
    sb_printf(sb, "EOD\n");
}

/* The layout of a time plot: graphics the title, a legend line below it, the panels with
 * gaps that keep their tick labels apart, the time axis at the bottom; text a page per
 * panel (layout units: pixels, or characters for a text plot). */
struct time_frame {
    int simple;         /* a text plot (gnuplot's dumb terminal) */
    struct metrics mt;  /* the terminal's character and marker sizes */
    double W, H;        /* the canvas */
    int input;          /* an input panel above the states' */
    int npanel;         /* the panels, the input's included */
    int cap;            /* a caption line under the title */
    double top, bottom; /* the room above and below the panels */
    double gap;         /* between two panels */
    double lm, rm;      /* the left and right margins */
    double ph;          /* a panel's height */
    const char *tlabel; /* the time axis's label */
};

/* The layout of the time plot of nseries series and nstates states on po (input: an input
 * panel; in: its caption, when not NULL; prime: times in s'). */
static void time_frame(const struct plot_out *po, const struct plot_series *series,
                       int nseries, int nstates, int input, const struct plot_input *in,
                       int prime, struct time_frame *f)
{
    int simple = po->type == PT_DUMB;
    f->simple = simple;
    f->tlabel = prime ? "time s' = t U0/l" : "time (s)";
    f->mt = metrics_for(po);
    const struct metrics *mt = &f->mt;
    f->W = po->width, f->H = simple ? 2.0 * po->height : po->height;
    f->input = input;
    f->npanel = nstates + input;
    double keyw = 0;
    for (int k = 0; k < nseries; k++)
        keyw += (text_len(series[k].model) + (k ? 10 : 0) + 9) * mt->cw;
    int keyrows = simple ? 1 : (int)ceil(keyw / (0.9 * f->W));
    /* a caption line under the title (graphics: a text plot's caller prints it after) */
    f->cap = !simple && in && in->caption;
    f->top = simple ? 2 * mt->ch : (2.4 + 1.4 * keyrows + 1.3 * f->cap) * mt->ch;
    f->bottom = simple ? (2 + 1.2 * keyrows) * mt->ch : 3.6 * mt->ch;
    f->gap = simple ? 0 : 1.3 * mt->ch;
    f->lm = simple ? 10 : 10 * mt->cw + 2.2 * mt->ch, f->rm = simple ? 2 : 3 * mt->cw;
    f->ph = simple ? floor((f->H - f->top - f->bottom) / mt->ch) * mt->ch
                   : (f->H - f->top - f->bottom - (f->npanel - 1) * f->gap) / f->npanel;
}

/* Panel j's label (j < 0: the input's) into lab and its y range [*a, *b] with tick step
 * *step: tick labels 1.6 lines apart at least, the input's flat top off the frame. */
static void time_panel_range(const struct time_frame *f, const struct plot_input *in,
                             const char *const *states, int units_us, int prime,
                             const double *lo, const double *hi, int j, char *lab, size_t len,
                             double *a, double *b, double *step)
{
    double lo_j, hi_j;
    if (j < 0) {
        snprintf(lab, len, "%s (%s)", in->name, in->unit ? in->unit : "deg");
        lo_j = fmin(0, fmin(in->amp, in->kind == SIM_DOUBLET ? -in->amp : 0));
        hi_j = fmax(0, fmax(in->amp, in->kind == SIM_DOUBLET ? -in->amp : 0));
    } else {
        double sc;
        const char *u = time_unit_label(states[j], units_us, prime, &sc);
        snprintf(lab, len, "%s (%s)", plot_state_symbol(states[j]), u);
        lo_j = lo[j];
        hi_j = hi[j];
    }
    /* tick labels 1.6 lines apart at least: a clear gap between two of them */
    int maxt = (int)floor(f->ph / (1.6 * f->mt.ch)) + 1;
    *step = plot_ticks(lo_j, hi_j, maxt, a, b);
    if (j < 0) {
        /* headroom beyond the ticks: the input's flat top never lies on the frame */
        double pad = 0.08 * (*b - *a);
        if (*b <= hi_j + 1e-12 * fabs(hi_j) && hi_j > 0)
            *b += pad;
        if (*a >= lo_j - 1e-12 * fabs(lo_j) && lo_j < 0)
            *a -= pad;
    }
}

/* Panel pi's frame (pi 0 at the top; j < 0 the input's): a text plot's page title and key
 * below, or a picture's margins, axis labels (the time axis on the last panel) and the
 * legend above the first. */
static void time_panel_frame(struct strbuf *sb, const struct plot_out *po,
                             const struct time_frame *f, const char *title, const char *lab,
                             int j, int pi)
{
    double W = f->W, H = f->H;
    if (f->simple) {
        char t[800];
        char ft[800];
        snprintf(t, sizeof t, "%s%s: %s", j < 0 ? "input " : "", lab, title);
        fit_text(ft, sizeof ft, t, po->width - 2);
        sb_printf(sb, "set title ");
        plot_quote(sb, ft);
        sb_printf(sb, "\nunset ylabel\nset xlabel ");
        plot_quote(sb, f->tlabel);
        sb_printf(sb, "\n");
        /* gnuplot's own margins leave the legend below room of its own */
        sb_printf(sb, "set key below\n");
        return;
    }
    double y1 = H - f->top - pi * (f->ph + f->gap), y0 = y1 - f->ph;
    sb_printf(sb, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n"
                  "set bmargin at screen %.5f\nset tmargin at screen %.5f\n",
              f->lm / W, 1 - f->rm / W, y0 / H, y1 / H);
    sb_printf(sb, "set ylabel ");
    plot_quote(sb, lab);
    sb_printf(sb, "\n");
    if (pi == f->npanel - 1) {
        sb_printf(sb, "set format x '%%g'\nset xlabel ");
        plot_quote(sb, f->tlabel);
        sb_printf(sb, "\n");
    } else {
        sb_printf(sb, "set format x ''\nunset xlabel\n");
    }
    if (pi == 0)
        sb_printf(sb, "set key at screen 0.5,%.5f center top horizontal samplen 3 "
                      "width 1\n",
                  (H - (2.0 + 1.3 * f->cap) * f->mt.ch) / H);
    else
        sb_printf(sb, "unset key\n");
}

/* Panel pi's plot command (j < 0: the input's line): each series's line of state j (one
 * dashed after the first), in the legend on the first panel (every page of a text plot),
 * a series without the state only for its legend entry. */
static void time_panel_plot(struct strbuf *sb, const struct time_frame *f,
                            const struct plot_series *series, int nseries,
                            const char *const *states, const struct plot_input *in, int j,
                            int pi)
{
    int simple = f->simple;
    sb_printf(sb, "plot ");
    int first = 1, keyed = simple || pi == 0;
    if (j < 0) {
        sb_printf(sb, "$in u 1:2 w l lw 1.5 lc rgb '#303030' %s", simple ? "t " : "notitle");
        if (simple) {
            char t[96];
            snprintf(t, sizeof t, "%s input", in->name);
            plot_quote(sb, t);
        }
        first = 0;
    }
    for (int k = 0; k < nseries; k++) {
        int has = j >= 0 && model_state(series[k].mo, states[j]) >= 0;
        if (!has && !(keyed && !simple))
            continue;
        sb_printf(sb, "%s", first ? "" : ", \\\n     ");
        if (has)
            sb_printf(sb, "$s%d u 1:%d", k, j + 2);
        else
            sb_printf(sb, "NaN"); /* only for its entry in the legend */
        if (simple)
            sb_printf(sb, " w l lt %d t ", k + 1);
        else
            sb_printf(sb, " w l lw 2 dt %d lc rgb '%s' %s", k == 0 ? 1 : 2, COLORS[k % NSTYLE],
                      keyed ? "t " : "notitle");
        if (keyed)
            series_title(sb, series, k);
        first = 0;
    }
    if (first)
        sb_printf(sb, "NaN notitle");
    sb_printf(sb, "\n");
}

int plot_time_in(struct strbuf *sb, const struct plot_out *po, const char *title,
                 const struct plot_series *series, int nseries, const char *const *states,
                 int nstates, int units_us, const struct plot_input *in, long *left_out,
                 char **err)
{
    *left_out = 0;
    if (nseries < 1 || nseries > PLOT_MAX_SERIES)
        return err_set(err, "a time plot takes 1 to %d models, not %d", PLOT_MAX_SERIES,
                       nseries);
    if (nstates < 1 || nstates > MODEL_MAX_N)
        return err_set(err, "a time plot takes 1 to %d states, not %d", MODEL_MAX_N, nstates);
    double pts = 0;
    for (int k = 0; k < nseries; k++) {
        if (series[k].res->npts < 1)
            return err_set(err, "model '%s' has no time points", series[k].model);
        pts += plot_time_points(1, series[k].res->npts, nstates);
    }
    if (pts > PLOT_MAX_POINTS)
        return err_set(err, "plot too large: %.0f points (at most %d points per plot)", pts,
                       PLOT_MAX_POINTS);
    terminal(sb, po);
    int prime = series[0].mo->time_unit_s > 0;
    double lo[MODEL_MAX_N], hi[MODEL_MAX_N];
    if (time_blocks(sb, series, nseries, states, nstates, units_us, prime, lo, hi, left_out,
                    err))
        return -1;
    double tmax = series[0].res->t[series[0].res->npts - 1];
    int input = in && (in->kind == SIM_STEP || in->kind == SIM_DOUBLET);
    if (input)
        time_input_block(sb, in, tmax);
    struct time_frame f;
    time_frame(po, series, nseries, nstates, input, in, prime, &f);
    sb_printf(sb, "set datafile missing 'NaN'\nset xrange [0:%.6g]\n%s\n", tmax,
              f.simple ? "unset grid" : "set grid");
    if (!f.simple) {
        sb_printf(sb, "set multiplot title ");
        plot_quote(sb, title);
        sb_printf(sb, "\n");
    }
    if (f.cap) { /* under the title, above the legend */
        char ft[800];
        fit_text(ft, sizeof ft, in->caption, (int)(0.95 * f.W / f.mt.cw));
        sb_printf(sb, "set label 99 ");
        plot_quote(sb, ft);
        sb_printf(sb, " at screen 0.5,%.5f center front\n", (f.H - 2.1 * f.mt.ch) / f.H);
    }
    for (int j = -input; j < nstates; j++) {
        int pi = j + input; /* panel index, 0 at the top */
        char lab[96];
        double a, b, step;
        time_panel_range(&f, in, states, units_us, prime, lo, hi, j, lab, sizeof lab, &a, &b,
                         &step);
        time_panel_frame(sb, po, &f, title, lab, j, pi);
        sb_printf(sb, "set yrange [%.6g:%.6g]\nset ytics %.6g\n", a, b, step);
        time_panel_plot(sb, &f, series, nseries, states, in, j, pi);
        if (f.cap && pi == 0)
            sb_printf(sb, "unset label 99\n"); /* drawn once, with the first panel */
    }
    if (!f.simple)
        sb_printf(sb, "unset multiplot\n");
    sb_printf(sb, "unset output\n");
    return 0;
}

/* ---- for builders in other files (plotshape.c) ---------------------------------------- */

void plot_terminal(struct strbuf *sb, const struct plot_out *po)
{
    terminal(sb, po);
}
