/* analysis_diff.h - what changed from one analysis of a vehicle to another (before and
 * after an edit, or as loaded and now): the modes that moved, split or merged, each old
 * root followed to its new place by continuity (core/track.h), the models that appeared
 * or went, and which models an edit reaches. Pure computation, no I/O: the edit commands
 * (cmd/cmd_edit.c) and the screen turn it into what they show. */
#ifndef SPLANE_CORE_ANALYSIS_DIFF_H
#define SPLANE_CORE_ANALYSIS_DIFF_H

#include "core/analysis.h"
#include "core/track.h"

/* What happened to a mode. */
enum adiff_kind {
    ADIFF_MOVED, /* a mode became one of the same kind (pair or real root): its root moved
                  * (zeta or wn by more than a relative 1e-9), or its name changed */
    ADIFF_SPLIT, /* a pair became two real roots */
    ADIFF_MERGE  /* two real roots became a pair */
};

/* One mode's change. The pointers are into the two analyses given to analysis_diff_modes
 * (valid while they are). */
struct adiff_mode {
    enum adiff_kind kind;
    int model;                  /* index of its model in the new analysis */
    int full;                   /* that model is a full one: not an approximation, not a
                                 * linearized model (full12, lon6, lat6) */
    int linear;                 /* that model is a linearized one */
    const struct mode *from[2]; /* the mode before; from[1]: a merge's second real root,
                                 * else NULL */
    const struct mode *to[2];   /* the mode after; to[1]: a split's second real root, else
                                 * NULL */
};

/* Most entries of struct analysis_diff: a model's new modes are reported at most once each. */
#define ADIFF_MAX_MODES (ANALYSIS_MAX_MODELS * MODEL_MAX_N)

/* Every change from one analysis to another (analysis_diff_modes). */
struct analysis_diff {
    int n;                                 /* entries of mode */
    struct adiff_mode mode[ADIFF_MAX_MODES]; /* in the new analysis' order of models, each
                                            * model's in the order of its new modes; a split
                                            * at the first of its two real roots */
    int nadded;                            /* models of the new analysis the old lacks */
    int added[ANALYSIS_MAX_MODELS];        /* their indices in the new analysis */
    int nremoved;                          /* models of the old analysis the new lacks */
    int removed[ANALYSIS_MAX_MODELS];      /* their indices in the old analysis */
};

/* Whether mode now moved from was: zeta or wn by more than a relative 1e-9 (a zeta that
 * is not finite on both sides counts as unmoved). */
int analysis_diff_mode_moved(const struct mode *was, const struct mode *now);

/* The changes from analysis old to an into *d: for every model of an that old has too (the
 * linearized full12, lon6, lat6 only when lin is set, as both analyses need not have
 * them), each old mode followed into the new ones by track_modes, its moves, renames,
 * splits and merges; a model whose states differ (no continuity) by its modes' names. A
 * model whose state matrix is the same has no changes. Then the models that came and went
 * (the linearized ones only when lin is set). Returns 0, or NUM_ENOMEM when out of memory
 * (*d incomplete). */
int analysis_diff_modes(const struct analysis *old, const struct analysis *an, int lin,
                        struct analysis_diff *d);

/* What an edit from analysis old to an reaches. */
enum adiff_reach {
    ADIFF_REACH_NONE,    /* no model changes */
    ADIFF_REACH_LITERAL, /* only approximations change (their names in the list) */
    ADIFF_REACH_FULL     /* a full model changes, appears or goes */
};

/* What an edit from old to an reaches: ADIFF_REACH_FULL when a full model (lat, lon, a
 * state space, a prime-system twin; the linearized ones when both analyses have them)
 * changes its matrices, appears or goes; ADIFF_REACH_LITERAL when only approximations do,
 * whose names (into old or an) then go to names[0..*n-1] (at most max, in an's order,
 * then those only old has); ADIFF_REACH_NONE when no model changes. Every approximation
 * but the literal formulas is computed from a full model, so ADIFF_REACH_LITERAL means:
 * the full models do not depend on the edit. */
enum adiff_reach analysis_diff_reach(const struct analysis *old, const struct analysis *an,
                                     const char **names, int max, int *n);

/* One old mode followed to a new one (analysis_diff_follow). */
struct adiff_pair {
    const struct mode *from; /* the old mode */
    const struct mode *to;   /* what (one of) its roots became */
};

/* Every mode of model ko of old followed into model k of an (track_modes), in the old
 * modes' order, a pair split into two real roots as two entries: pairs[0..*n-1]
 * (2 * MODEL_MAX_N at most). Returns 0, or with *err allocated track_modes' status
 * (NUM_ENOMEM: out of memory; other states: the modes cannot be followed). */
int analysis_diff_follow(const struct analysis *old, int ko, const struct analysis *an, int k,
                         struct adiff_pair *pairs, int *n, char **err);

/* Whether the metric now (which: 0 zeta, 1 wn, 2 the real part) of mode of model differs
 * from that of the same names in prev by more than a relative 1e-12 (two NANs are
 * equal); a mode prev's model lacks has changed, a model prev lacks has not (the screen's
 * highlights). */
int analysis_diff_metric_changed(const struct analysis *prev, const char *model,
                                 const char *mode, double now, int which);

#endif
