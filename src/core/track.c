/* track.c - root tracking by continuity: an assignment of old roots to new ones under the
 * rule that a conjugate pair moves as one, found by a bounded exhaustive search; a
 * continuation along the straight path between two matrices; and the mode-level reading
 * the edit report uses. No I/O. */
#include "config.h"

#include "core/track.h"
#include "base/err.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { R_REAL, R_UPPER, R_LOWER }; /* a real root, the im > 0 or the im < 0 member of a pair */

#define TRACK_NODE_LIMIT 200000L /* search nodes before the best assignment so far is kept */

struct search {
    int n;
    double cost[TRACK_MAX_N][TRACK_MAX_N]; /* cost of old root i becoming new root j */
    int fk[TRACK_MAX_N], fp[TRACK_MAX_N];  /* kind and pair partner (or -1) of old roots */
    int tk[TRACK_MAX_N], tp[TRACK_MAX_N];  /* the same of new roots */
    int cur[TRACK_MAX_N];                  /* new root of old root i so far, -1 if none */
    int by[TRACK_MAX_N];                   /* old root that took new root j, -1 if none */
    int best[TRACK_MAX_N];                 /* best complete assignment */
    double best_cost;                      /* its cost, INFINITY before the first */
    double rowmin[TRACK_MAX_N];            /* least cost of each old root, for the bound */
    long nodes;                            /* search nodes visited */
};

/* Kinds and partners of the n roots of e, from LAPACK's order (a pair's members adjacent,
 * the one with im > 0 first). */
static void classify(const struct num_eig *e, int *kind, int *partner)
{
    for (int j = 0; j < e->n; j++) {
        double im = cimag(e->lambda[j]);
        kind[j] = R_REAL;
        partner[j] = -1;
        if (im > 0 && j + 1 < e->n && cimag(e->lambda[j + 1]) < 0) {
            kind[j] = R_UPPER;
            partner[j] = j + 1;
        } else if (im < 0 && j > 0 && cimag(e->lambda[j - 1]) > 0) {
            kind[j] = R_LOWER;
            partner[j] = j - 1;
        }
    }
}

static void assign(struct search *s, int i, int j)
{
    s->cur[i] = j;
    s->by[j] = i;
}

static void unassign(struct search *s, int i)
{
    s->by[s->cur[i]] = -1;
    s->cur[i] = -1;
}

/* Depth-first search over old root i onward with cost acc so far. Old roots are taken in
 * order, so a pair's upper member is placed before its lower one. */
static void dfs(struct search *s, int i, double acc)
{
    while (i < s->n && s->cur[i] >= 0)
        i++; /* placed with its partner */
    if (i == s->n) {
        if (acc < s->best_cost) {
            s->best_cost = acc;
            memcpy(s->best, s->cur, sizeof s->best);
        }
        return;
    }
    double bound = acc;
    for (int k = i; k < s->n; k++)
        if (s->cur[k] < 0)
            bound += s->rowmin[k];
    if (bound >= s->best_cost)
        return;
    if (++s->nodes > TRACK_NODE_LIMIT && isfinite(s->best_cost))
        return;
    /* candidates, cheapest first */
    int cand[TRACK_MAX_N], nc = 0;
    for (int j = 0; j < s->n; j++) {
        if (s->by[j] >= 0)
            continue;
        int k = nc++;
        while (k > 0 && s->cost[i][cand[k - 1]] > s->cost[i][j]) {
            cand[k] = cand[k - 1];
            k--;
        }
        cand[k] = j;
    }
    for (int c = 0; c < nc; c++) {
        int j = cand[c], jp = s->tp[j];
        double cij = s->cost[i][j];
        if (s->fk[i] == R_REAL) {
            /* a real root goes to a real root, or joins a new pair: the upper member when
             * both are free (the lower costs the same), the remaining one when another real
             * root took the other */
            if (s->tk[j] == R_LOWER && s->by[jp] < 0)
                continue;
            assign(s, i, j);
            dfs(s, i + 1, acc + cij);
            unassign(s, i);
        } else if (s->fk[i] == R_UPPER) {
            int ip = s->fp[i];
            if (s->tk[j] != R_REAL) {
                /* the pair moves as one, onto a whole free pair */
                if (s->by[jp] >= 0)
                    continue;
                assign(s, i, j);
                assign(s, ip, jp);
                dfs(s, i + 1, acc + cij + s->cost[ip][jp]);
                unassign(s, ip);
                unassign(s, i);
            } else {
                /* the pair splits: its lower member must find another real root */
                assign(s, i, j);
                dfs(s, i + 1, acc + cij);
                unassign(s, i);
            }
        } else {
            /* a lower member whose upper went to a real root: another real root, of a
             * higher index (the two orders cost the same) */
            if (s->tk[j] != R_REAL || j < s->cur[s->fp[i]])
                continue;
            assign(s, i, j);
            dfs(s, i + 1, acc + cij);
            unassign(s, i);
        }
    }
}

/* Sets up s for matching from to to (same order n <= TRACK_MAX_N): kinds, partners and the
 * cost of each old root becoming each new root, (|lambda_i - mu_j| + eps)(2 - s_ij). */
static void setup(struct search *s, const struct num_eig *from, const struct num_eig *to)
{
    static const struct search zero;
    int n = from->n;
    *s = zero;
    s->n = n;
    classify(from, s->fk, s->fp);
    classify(to, s->tk, s->tp);
    double scale = 1;
    for (int i = 0; i < n; i++)
        scale = fmax(scale, fmax(cabs(from->lambda[i]), cabs(to->lambda[i])));
    double eps = 1e-9 * scale; /* lets the eigenvectors decide between equal distances */
    int vec = from->vr && to->vr;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double sim = 0;
            if (vec) {
                double complex dot = 0;
                for (int k = 0; k < n; k++)
                    dot += conj(from->vr[k + n * i]) * to->vr[k + n * j];
                sim = fmin(cabs(dot), 1.0);
            }
            s->cost[i][j] = (cabs(from->lambda[i] - to->lambda[j]) + eps) * (2.0 - sim);
        }
}

/* The least-cost assignment of s that moves pairs as one, into map. Returns 0, or -1 if
 * there is none (cannot happen: the same-kind assignment always exists). */
static int solve(struct search *s, int *map)
{
    for (int i = 0; i < s->n; i++) {
        s->rowmin[i] = INFINITY;
        for (int j = 0; j < s->n; j++)
            s->rowmin[i] = fmin(s->rowmin[i], s->cost[i][j]);
        s->cur[i] = s->by[i] = -1;
    }
    s->best_cost = INFINITY;
    s->nodes = 0;
    dfs(s, 0, 0.0);
    if (!isfinite(s->best_cost))
        return -1;
    memcpy(map, s->best, sizeof(int) * (size_t)s->n);
    return 0;
}

int track_match(const struct num_eig *from, const struct num_eig *to, int *map)
{
    int n = from->n;
    if (n != to->n || n < 0 || n > TRACK_MAX_N)
        return -1;
    if (n == 0)
        return 0;
    struct search s;
    setup(&s, from, to);
    return solve(&s, map);
}

/* Whether map moves every pair of s as one: its members to one new pair or to two real
 * roots. */
static int pairs_whole(const struct search *s, const int *map)
{
    for (int i = 0; i < s->n; i++) {
        if (s->fk[i] != R_UPPER)
            continue;
        int a = map[i], b = map[s->fp[i]];
        if (s->tk[a] == R_REAL ? s->tk[b] != R_REAL : s->tp[a] != b)
            return 0;
    }
    return 1;
}

/* Whether every root of `from` moved less than half the distance from its new place to the
 * nearest other new root (or did not move at all): a step short enough to trust. */
static int step_ok(const struct num_eig *from, const struct num_eig *to, const int *map)
{
    int n = from->n;
    double scale = 1;
    for (int i = 0; i < n; i++)
        scale = fmax(scale, cabs(to->lambda[i]));
    for (int i = 0; i < n; i++) {
        double complex mu = to->lambda[map[i]];
        double d = cabs(mu - from->lambda[i]);
        if (d <= 1e-12 * scale)
            continue;
        double gap = INFINITY;
        for (int j = 0; j < n; j++)
            if (j != map[i])
                gap = fmin(gap, cabs(to->lambda[j] - mu));
        if (d > 0.5 * gap)
            return 0;
    }
    return 1;
}

int track_step_ok(const struct num_eig *from, const struct num_eig *to, const int *map)
{
    return step_ok(from, to, map);
}

/* track.h; the bound: Bauer and Fike, "Norms and exclusion theorems", Numer. Math. 2
 * (1960); Golub & Van Loan, Matrix Computations, 4th ed., Theorem 7.2.2. */
int track_direct(const struct num_eig *ea, const struct num_eig *eb, const double *a,
                 const double *b, int n, int *map)
{
    if (!ea->vr || !ea->vl)
        return 0;
    double e2 = 0, w2 = 0, f2 = 0;
    for (int k = 0; k < n * n; k++)
        e2 += (b[k] - a[k]) * (b[k] - a[k]);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double complex x = 0;
            for (int k = 0; k < n; k++)
                x += conj(ea->vl[k + n * i]) * ea->vr[k + n * j];
            x -= i == j;
            f2 += creal(x) * creal(x) + cimag(x) * cimag(x);
        }
    for (int k = 0; k < n * n; k++)
        w2 += creal(ea->vl[k]) * creal(ea->vl[k]) + cimag(ea->vl[k]) * cimag(ea->vl[k]);
    if (!(f2 < 0.25) || !isfinite(w2))
        return 0;
    /* r: the bound, doubled against the rounding of the eigen-solutions themselves */
    double r = 2 * sqrt((double)n) * sqrt(w2) / (1 - sqrt(f2)) * sqrt(e2);
    if (!isfinite(r))
        return 0;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++)
            if (!(cabs(ea->lambda[i] - ea->lambda[j]) > 2 * r))
                return 0;
    int taken[TRACK_MAX_N] = {0};
    for (int i = 0; i < n; i++) {
        int hit = -1;
        for (int j = 0; j < n; j++)
            if (cabs(eb->lambda[j] - ea->lambda[i]) <= r) {
                if (hit >= 0 || taken[j])
                    return 0;
                hit = j;
            }
        if (hit < 0)
            return 0;
        taken[hit] = 1;
        map[i] = hit;
    }
    return 1;
}

int track_path(const double *a, const double *b, int n, int *map, char **err)
{
    if (n < 0 || n > TRACK_MAX_N)
        return err_set(err, "track: order %d is not between 0 and %d", n, TRACK_MAX_N);
    const double h_max = 1.0 / 8, h_min = 1.0 / 4096;
    double m[TRACK_MAX_N * TRACK_MAX_N];
    int perm[TRACK_MAX_N], step[TRACK_MAX_N];
    struct num_eig ea, eb, e0, e1;
    int st = num_eig_solve(a, n, 1, &ea, err);
    if (st)
        return st;
    if ((st = num_eig_solve(b, n, 1, &eb, err))) {
        num_eig_free(&ea);
        return st;
    }
    if (track_direct(&ea, &eb, a, b, n, map)) {
        num_eig_free(&ea);
        num_eig_free(&eb);
        return 0;
    }
    if ((st = num_eig_solve(a, n, 1, &e0, err))) {
        num_eig_free(&ea);
        num_eig_free(&eb);
        return st;
    }
    for (int i = 0; i < n; i++)
        perm[i] = i;
    double t = 0, h = h_max;
    while (t < 1) {
        double t1 = t + h >= 1 - 1e-12 ? 1 : t + h;
        const double *at = b;
        if (t1 < 1) {
            for (int k = 0; k < n * n; k++)
                m[k] = a[k] + t1 * (b[k] - a[k]);
            at = m;
        }
        if (at == b && eb.lambda) { /* the end point's solution, solved for track_direct */
            e1 = eb;
            memset(&eb, 0, sizeof eb);
        } else if ((st = num_eig_solve(at, n, 1, &e1, err))) {
            num_eig_free(&ea);
            num_eig_free(&eb);
            num_eig_free(&e0);
            return st;
        }
        track_match(&e0, &e1, step);
        if (h > h_min && !step_ok(&e0, &e1, step)) {
            num_eig_free(&e1);
            h /= 2;
            continue;
        }
        for (int i = 0; i < n; i++)
            perm[i] = step[perm[i]];
        num_eig_free(&e0);
        e0 = e1;
        t = t1;
        h = fmin(2 * h, h_max);
    }
    /* The steps' composition can part a pair at the end points (it split on the way and
     * one half met another root): then the assignment of the end points that moves pairs
     * as one and agrees with the path on the most roots (the nearest among those) */
    struct search s;
    setup(&s, &ea, &e0);
    if (!pairs_whole(&s, perm)) {
        double cmax = 0;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                cmax = fmax(cmax, s.cost[i][j]);
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                s.cost[i][j] = (perm[i] == j ? 0 : 1) + 1e-3 * s.cost[i][j] / cmax;
        solve(&s, perm);
    }
    num_eig_free(&ea);
    num_eig_free(&eb);
    num_eig_free(&e0);
    memcpy(map, perm, sizeof(int) * (size_t)n);
    return 0;
}

/* The mode of ms one of whose roots is root j (a pair holds j and j + 1), or -1. */
static int mode_of_root(const struct modes *ms, int j)
{
    for (int i = 0; i < ms->n; i++) {
        const struct mode *md = &ms->mode[i];
        if (md->root == j || (md->oscillatory && md->root + 1 == j))
            return i;
    }
    return -1;
}

int track_modes(const struct model *a, const struct modes *ma, const struct model *b,
                const struct modes *mb, struct mode_track *out, char **err)
{
    if (a->n != b->n)
        return err_set(err, "track: models '%s' and '%s' differ in order", a->name, b->name);
    for (int k = 0; k < a->n; k++)
        if (strcmp(a->state[k], b->state[k]) != 0)
            return err_set(err, "track: models '%s' and '%s' have other states", a->name,
                           b->name);
    int map[TRACK_MAX_N];
    int st = track_path(a->a, b->a, a->n, map, err);
    if (st)
        return st;
    out->n = ma->n;
    for (int i = 0; i < ma->n; i++) {
        const struct mode *md = &ma->mode[i];
        int x = mode_of_root(mb, map[md->root]);
        int y = md->oscillatory ? mode_of_root(mb, map[md->root + 1]) : -1;
        if (x < 0 || (md->oscillatory && y < 0))
            return err_set(err, "track: a root of model '%s' has no mode", b->name);
        out->to[i][0] = x;
        out->to[i][1] = y == x ? -1 : y;
    }
    return 0;
}
