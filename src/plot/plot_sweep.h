/* plot_sweep.h - gnuplot scripts of sweeps: the root locus in the s-plane,
 * quantities of the modes against the parameter, and contours of one quantity over a grid
 * of two parameters. Pure text generation from core/sweep.h results (no I/O); every text
 * from outside goes through plot_quote. */
#ifndef SPLANE_PLOT_PLOT_SWEEP_H
#define SPLANE_PLOT_PLOT_SWEEP_H

#include "core/sweep.h"
#include "base/strbuf.h"
#include "plot/plots.h"

#define PLOT_SWEEP_MAX_LINE 2000 /* points drawn of one branch (decimated, ends kept) */

/* What a sweep plot shows beside the sweep itself. */
struct plot_sweep_in {
    const char *title;
    const struct sweep_result *r;
    const int *grp;          /* group of each branch (cmdsweep_groups): drawn as one line style */
    const char *const *ghead; /* the name of each group ("dutch_roll", "roll+spiral") */
    const int *full;         /* per model of r: 1 for a full model, 0 an approximation */
    const char *param;       /* the parameter's name, "Nr" */
    const char *unit;        /* its unit ("1/s"; "" none) */
    int prime;               /* roots per s' (a prime-system model) */
    int has_cur;             /* the vehicle's current value is cur */
    double cur;
    const struct modes *cur_modes[ANALYSIS_MAX_MODELS]; /* current roots of each model (locus) */
    const char *const *quant; /* plot_sweep_q: the quantities, one panel each */
    int nquant;
    const double *zlines;    /* horizontal lines on a zeta panel or contour levels drawn bold */
    const char *const *zlabel;
    int nz;
    const char *zcaption;    /* what those lines are (a paragraph of MIL-F-8785C) */
};

/* The root locus: each branch a line (the full model's groups solid, each approximation
 * dashed in a colour of its own), open circles at FROM, filled ones at TO, the value of
 * the parameter written at a few points along the full model's branches, the breakaway
 * points of the events marked, the current roots as diamonds, constant-zeta rays of the
 * MIL-F-8785C Dutch-roll minimums, the unstable half-plane shaded, equal scales. */
int plot_locus(struct strbuf *sb, const struct plot_out *po, const struct plot_sweep_in *in,
               long *left_out, char **err);

/* One panel per quantity (mode_quantity names) of every branch against the parameter: a
 * pair drawn once, the current value a vertical line, on a zeta panel the zlines. */
int plot_sweep_q(struct strbuf *sb, const struct plot_out *po, const struct plot_sweep_in *in,
                 long *left_out, char **err);

/* The grid g as a colour map with contour lines, the zlines (levels) bold and labelled,
 * axes the two parameters (names and units p1, u1, p2, u2). */
int plot_contour(struct strbuf *sb, const struct plot_out *po, const char *title,
                 const struct sweep_grid *g, const char *p1, const char *u1, const char *p2,
                 const char *u2, const double *levels, const char *const *lablevel, int nlev,
                 const char *caption, int has_cur, double cur1, double cur2, long *left_out,
                 char **err);

#endif
