/* result.c - the result tree and its sinks: text (aligned and wrapped to a width, columns
 * dropped by priority when a table is too wide), JSON (jansson) and CSV (RFC 4180). */
#include "config.h"

#include "io/result.h"
#include "base/fsutil.h"
#include "io/numfmt.h"

#include <errno.h>
#include <math.h>
#ifdef SPLANE_HAVE_PTHREAD
#include <pthread.h>
#endif
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define RES_WIDTH_DEFAULT 80 /* columns of text when the sink says none */
#define RES_INDENT 2         /* spaces before a table, a field or a note */
#define RES_WRAP_MIN 16      /* the narrowest a wrapping column becomes */

/* ---- construction ------------------------------------------------------------------- */

/* A new node of kind k (zeroed), or NULL. */
static struct res *node(enum res_kind k)
{
    struct res *r = calloc(1, sizeof *r);
    if (r)
        r->kind = k;
    return r;
}

struct res *res_null(void) { return node(RES_NULL); }

struct res *res_bool(int b)
{
    struct res *r = node(RES_BOOL);
    if (r)
        r->i = b != 0;
    return r;
}

struct res *res_int(long long i)
{
    struct res *r = node(RES_INT);
    if (r)
        r->i = i;
    return r;
}

struct res *res_num(double x, int sig)
{
    struct res *r = node(RES_NUM);
    if (r) {
        r->x = x;
        r->sig = sig;
    }
    return r;
}

struct res *res_num_unit(double x, int sig, const char *unit)
{
    struct res *r = res_num(x, sig);
    if (r && unit && !(r->s = strdup(unit))) {
        free(r);
        return NULL;
    }
    return r;
}

struct res *res_str(const char *s)
{
    struct res *r = node(RES_STR);
    if (r && s && !(r->s = strdup(s))) {
        free(r);
        return NULL;
    }
    return r;
}

struct res *res_rec(void) { return node(RES_REC); }
struct res *res_list(void) { return node(RES_LIST); }
struct res *res_table(void)
{
    struct res *r = node(RES_TABLE);
    if (r && !(r->t = calloc(1, sizeof *r->t))) {
        free(r);
        return NULL;
    }
    return r;
}

struct res *res_poly(const double *c, int n, const char *var, int sig)
{
    struct res *r = node(RES_POLY);
    if (!r)
        return NULL;
    r->n = n;
    r->sig = sig;
    r->c = malloc(sizeof *r->c * (size_t)(n + 1));
    r->s = strdup(var);
    if (!r->c || !r->s) {
        res_free(r);
        return NULL;
    }
    memcpy(r->c, c, sizeof *r->c * (size_t)(n + 1));
    return r;
}

/* An allocated copy of n complex numbers (a non-NULL pointer even for none), or NULL. */
static double complex *cdup(const double complex *z, int n)
{
    double complex *d = malloc(sizeof *d * (size_t)(n > 0 ? n : 1));
    if (d && n > 0)
        memcpy(d, z, sizeof *d * (size_t)n);
    return d;
}

struct res *res_roots(const double complex *rt, int n, const char *var, int sig)
{
    struct res *r = node(RES_ROOTS);
    if (!r)
        return NULL;
    r->n = n;
    r->sig = sig;
    r->r = cdup(rt, n);
    r->s = strdup(var);
    if (!r->r || !r->s) {
        res_free(r);
        return NULL;
    }
    return r;
}

struct res *res_zpk(double gain, const double complex *z, int nz, const double complex *p,
                    int np, const char *var, int sig)
{
    struct res *r = node(RES_ZPK);
    if (!r)
        return NULL;
    r->x = gain;
    r->sig = sig;
    r->z = cdup(z, nz);
    r->nz = nz;
    r->r = cdup(p, np);
    r->n = np;
    r->s = strdup(var);
    if (!r->z || !r->r || !r->s) {
        res_free(r);
        return NULL;
    }
    return r;
}

static void free_lines(char **l, int n)
{
    for (int i = 0; i < n; i++)
        free(l[i]);
    free(l);
}

void res_free(struct res *r)
{
    if (!r)
        return;
    free(r->s);
    free(r->title);
    free_lines(r->caption, r->ncaption);
    free_lines(r->note, r->nnote);
    for (int i = 0; i < r->nfield; i++) {
        free(r->field[i].key);
        free(r->field[i].label);
        res_free(r->field[i].v);
    }
    free(r->field);
    for (int i = 0; i < r->nitem; i++)
        res_free(r->item[i]);
    free(r->item);
    if (r->t) {
        for (int j = 0; j < r->t->ncol; j++) {
            free(r->t->col[j].key);
            free(r->t->col[j].key2);
            free(r->t->col[j].head);
            free(r->t->col[j].unit);
        }
        for (int i = 0; i < r->t->nrow * r->t->ncol; i++)
            free(r->t->cell[i].s);
        free(r->t->col);
        free(r->t->cell);
        free(r->t->head_key);
        free(r->t->rest_key);
        free(r->t->note_label);
        res_spool_unref(r->t->spool);
        free(r->t->rset);
        free(r->t->rcols);
        free(r->t);
    }
    free(r->c);
    free(r->r);
    free(r->z);
    res_spool_unref(r->spool);
    free(r);
}

int res_failed(const struct res *r)
{
    if (!r || r->failed)
        return 1;
    for (int i = 0; i < r->nfield; i++)
        if (res_failed(r->field[i].v))
            return 1;
    for (int i = 0; i < r->nitem; i++)
        if (res_failed(r->item[i]))
            return 1;
    return 0;
}

struct res *res_sbstr(const struct strbuf *sb)
{
    return sb->oom ? NULL : res_str(sb_str(sb));
}

void res_sbcheck(struct res *r, const struct strbuf *sb)
{
    if (r && sb->oom)
        r->failed = 1;
}

void res_set_failed(struct res *r)
{
    if (r)
        r->failed = 1;
}

/* strdup of s, NULL for NULL; sets *bad when out of memory. */
static char *sdup(const char *s, int *bad)
{
    if (!s)
        return NULL;
    char *d = strdup(s);
    if (!d)
        *bad = 1;
    return d;
}

struct res *res_add(struct res *rec, const char *key, const char *label, int flags,
                    struct res *v)
{
    if (!rec || rec->kind != RES_REC || !v) {
        if (rec)
            rec->failed = 1;
        res_free(v);
        return NULL;
    }
    if (rec->nfield == rec->capf) {
        int cap = rec->capf ? 2 * rec->capf : 8;
        struct res_field *f = realloc(rec->field, sizeof *f * (size_t)cap);
        if (!f) {
            rec->failed = 1;
            res_free(v);
            return NULL;
        }
        rec->field = f;
        rec->capf = cap;
    }
    struct res_field *f = &rec->field[rec->nfield++];
    int bad = 0;
    f->key = sdup(key, &bad);
    f->label = sdup(label, &bad);
    f->flags = flags;
    f->v = v;
    rec->failed |= bad | v->failed;
    return v;
}

/* An allocated printf-style string, or NULL. */
static char *vfmt(const char *fmt, va_list ap)
{
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s)
        vsnprintf(s, (size_t)n + 1, fmt, ap2);
    va_end(ap2);
    return s;
}

/* Appends line (taken over) to *l (count *n); marks rec failed when out of memory. */
static void add_line(struct res *rec, char ***l, int *n, char *line)
{
    char **g = line ? realloc(*l, sizeof *g * (size_t)(*n + 1)) : NULL;
    if (!g) {
        free(line);
        rec->failed = 1;
        return;
    }
    g[(*n)++] = line;
    *l = g;
}

void res_title(struct res *rec, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *s = vfmt(fmt, ap);
    va_end(ap);
    if (!s)
        rec->failed = 1;
    free(rec->title);
    rec->title = s;
}

void res_title_whole(struct res *rec)
{
    if (rec)
        rec->title_whole = 1;
}

void res_caption(struct res *rec, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_line(rec, &rec->caption, &rec->ncaption, vfmt(fmt, ap));
    va_end(ap);
}

void res_note(struct res *rec, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_line(rec, &rec->note, &rec->nnote, vfmt(fmt, ap));
    va_end(ap);
}

static void fmt_value(struct strbuf *sb, const struct res *v);

/* The field at path (keys joined by '.', n bytes; a number indexes a list) under rec, or
 * NULL. */
static const struct res *field_at(const struct res *rec, const char *path, size_t n)
{
    while (rec && (rec->kind == RES_REC || rec->kind == RES_LIST)) {
        const char *dot = memchr(path, '.', n);
        size_t k = dot ? (size_t)(dot - path) : n;
        const struct res *v = NULL;
        if (rec->kind == RES_LIST) {
            char *end;
            long i = strtol(path, &end, 10);
            if (end == path + k && k > 0 && i >= 0 && i < rec->nitem)
                v = rec->item[i];
        }
        for (int i = 0; rec->kind == RES_REC && i < rec->nfield && !v; i++)
            if (rec->field[i].key && strlen(rec->field[i].key) == k &&
                memcmp(rec->field[i].key, path, k) == 0)
                v = rec->field[i].v;
        if (!dot)
            return v;
        rec = v, path = dot + 1, n -= k + 1;
    }
    return NULL;
}

/* tpl with its {PATH[:SIG][<FLOOR]} placeholders filled from rec's fields (res.h), or NULL
 * when out of memory. */
static char *fill_fields(const struct res *rec, const char *tpl)
{
    struct strbuf sb = {0};
    for (const char *p = tpl; *p;) {
        const char *o = strchr(p, '{'), *e = o ? strchr(o, '}') : NULL;
        if (!o || !e) {
            sb_puts(&sb, p);
            break;
        }
        sb_append(&sb, p, (size_t)(o - p));
        const char *colon = memchr(o, ':', (size_t)(e - o)), *lt = memchr(o, '<', (size_t)(e - o));
        const char *end = colon ? colon : lt ? lt : e;
        const struct res *v = field_at(rec, o + 1, (size_t)(end - o - 1));
        double floor = lt ? strtod(lt + 1, NULL) : 0;
        if (!v) {
            sb_printf(&sb, "?");
        } else if (v->kind == RES_NUM && lt && fabs(v->x) < floor) {
            sb_printf(&sb, "< %.*s", (int)(e - lt - 1), lt + 1);
        } else if (v->kind == RES_NUM && colon) {
            struct res w = *v;
            w.sig = atoi(colon + 1);
            fmt_value(&sb, &w);
        } else {
            fmt_value(&sb, v);
        }
        p = e + 1;
    }
    char *r = sb.oom ? NULL : strdup(sb_str(&sb));
    sb_free(&sb);
    return r;
}

void res_title_fields(struct res *rec, const char *tpl)
{
    if (!rec)
        return;
    char *s = fill_fields(rec, tpl);
    if (!s)
        rec->failed = 1;
    free(rec->title);
    rec->title = s;
}

void res_caption_fields(struct res *rec, const char *tpl)
{
    if (rec)
        add_line(rec, &rec->caption, &rec->ncaption, fill_fields(rec, tpl));
}

struct res *res_push(struct res *list, struct res *v)
{
    if (!list || !v) {
        if (list)
            list->failed = 1;
        res_free(v);
        return NULL;
    }
    if (list->nitem == list->capi) {
        int cap = list->capi ? 2 * list->capi : 8;
        struct res **g = realloc(list->item, sizeof *g * (size_t)cap);
        if (!g) {
            list->failed = 1;
            res_free(v);
            return NULL;
        }
        list->item = g;
        list->capi = cap;
    }
    list->item[list->nitem++] = v;
    list->failed |= v->failed;
    return v;
}

struct res *res_get(const struct res *rec, const char *key)
{
    for (int i = 0; rec && i < rec->nfield; i++)
        if (rec->field[i].key && strcmp(rec->field[i].key, key) == 0)
            return rec->field[i].v;
    return NULL;
}

int res_col(struct res *tab, const char *key, const char *key2, const char *head,
            const char *unit, enum res_ckind kind, int sig, int prio, int flags)
{
    struct res_table *t = tab->t;
    if (t->nrow) /* columns come before rows */
        return -1;
    struct res_col *c = realloc(t->col, sizeof *c * (size_t)(t->ncol + 1));
    if (!c) {
        tab->failed = 1;
        return -1;
    }
    t->col = c;
    c = &t->col[t->ncol];
    int bad = 0;
    *c = (struct res_col){.key = sdup(key, &bad), .key2 = sdup(key2, &bad),
                          .head = sdup(head, &bad), .unit = sdup(unit, &bad), .kind = kind,
                          .fmt = RES_FMT_SIG, .sig = sig, .right = kind != RES_C_STR,
                          .prio = prio, .flags = flags, .tpos = 2 * t->ncol};
    tab->failed |= bad;
    return t->ncol++;
}

void res_col_right(struct res *tab, int j)
{
    if (j >= 0 && j < tab->t->ncol)
        tab->t->col[j].right = 1;
}

void res_col_fmt(struct res *tab, int j, enum res_fmt fmt)
{
    if (j >= 0 && j < tab->t->ncol)
        tab->t->col[j].fmt = fmt;
}

void res_col_after(struct res *tab, int j, int after)
{
    struct res_table *t = tab->t;
    if (j >= 0 && j < t->ncol && after >= 0 && after < t->ncol)
        t->col[j].tpos = t->col[after].tpos + 1;
}

/* The column indices of t in text and CSV order, into ord (t->ncol entries). */
static void col_order(const struct res_table *t, int *ord)
{
    for (int j = 0; j < t->ncol; j++) {
        int k = j;
        while (k > 0 && t->col[ord[k - 1]].tpos > t->col[j].tpos) {
            ord[k] = ord[k - 1];
            k--;
        }
        ord[k] = j;
    }
}

int res_row(struct res *tab)
{
    struct res_table *t = tab->t;
    if (t->nrow == t->cap) {
        int cap = t->cap ? 2 * t->cap : 16;
        struct res_cell *c = realloc(t->cell, sizeof *c * (size_t)cap * (size_t)t->ncol);
        if (!c) {
            tab->failed = 1;
            return -1;
        }
        t->cell = c;
        t->cap = cap;
    }
    memset(&t->cell[t->nrow * t->ncol], 0, sizeof *t->cell * (size_t)t->ncol);
    return t->nrow++;
}

/* The cell (last row, column j), or NULL when there is none. */
static struct res_cell *last_cell(struct res *tab, int j)
{
    struct res_table *t = tab->t;
    if (t->nrow == 0 || j < 0 || j >= t->ncol)
        return NULL;
    return &t->cell[(t->nrow - 1) * t->ncol + j];
}

void res_set_num(struct res *tab, int j, double x)
{
    struct res_cell *c = last_cell(tab, j);
    if (c) {
        c->kind = isfinite(x) ? RES_CELL_NUM : RES_CELL_NULL;
        c->x = x;
    }
}

void res_set_str(struct res *tab, int j, const char *s)
{
    struct res_cell *c = last_cell(tab, j);
    if (c) {
        int bad = 0;
        free(c->s);
        c->s = sdup(s ? s : "", &bad);
        c->kind = bad ? RES_CELL_MISSING : RES_CELL_STR;
        tab->failed |= bad;
    }
}

void res_set_cplx(struct res *tab, int j, double re, double im)
{
    struct res_cell *c = last_cell(tab, j);
    if (c) {
        c->kind = RES_CELL_CPLX;
        c->x = re;
        c->y = im;
    }
}

void res_set_null(struct res *tab, int j)
{
    struct res_cell *c = last_cell(tab, j);
    if (c)
        c->kind = RES_CELL_NULL;
}

void res_group(struct res *tab, const char *head_key, const char *rest_key)
{
    int bad = 0;
    tab->t->head_key = sdup(head_key, &bad);
    tab->t->rest_key = sdup(rest_key, &bad);
    tab->failed |= bad;
}

void res_as_notes(struct res *tab, const char *label)
{
    int bad = 0;
    tab->t->note_label = sdup(label, &bad);
    tab->failed |= bad;
}

/* ---- text ----------------------------------------------------------------------------- */

/* Display width of a UTF-8 string (code points). */
static int dwidth(const char *s)
{
    int w = 0;
    for (; *s; s++)
        if (((unsigned char)*s & 0xC0) != 0x80)
            w++;
    return w;
}

/* Frees a strbuf of the text sink, noting on o when it was cut short for lack of memory. */
static void done(struct out *o, struct strbuf *sb)
{
    o->oom |= sb->oom;
    sb_free(sb);
}

/* Writes text to o wrapped at width: the first line after first spaces of indent, the
 * others after cont spaces. Lines break at spaces, or between ')' or ']' and a following
 * '(' or '[' (factored polynomials); a word longer than a line stays whole. */
static void wrap_to(struct out *o, enum out_stream st, const char *text, int first, int cont,
                    int width)
{
    /* escaped before it is laid out, so that the widths are those shown (io/out.h) */
    char *esc = out_escape_needed(text, strlen(text)) ? out_escape(text, strlen(text), NULL)
                                                      : NULL;
    if (esc)
        text = esc; /* else out_write escapes it, or fails for lack of memory */
    struct strbuf line = {0};
    int ind = first, col = first;
    const char *p = text;
    sb_pad(&line, first);
    int empty = 1;
    while (*p) {
        const char *sp = p; /* the spaces before the piece, kept unless the line breaks */
        while (*p == ' ')
            p++;
        if (!*p)
            break;
        int nsp = (int)(p - sp);
        /* the next piece: up to a space, or up to a break between factors */
        const char *e = p;
        while (*e && *e != ' ') {
            if ((*e == ')' || *e == ']') && (e[1] == '(' || e[1] == '[')) {
                e++;
                break;
            }
            e++;
        }
        int pw = 0;
        for (const char *q = p; q < e; q++)
            if (((unsigned char)*q & 0xC0) != 0x80)
                pw++;
        int lead = empty ? 0 : nsp; /* a factor after a factor: no space */
        int w = pw + lead;
        if (!empty && col + w > width) {
            sb_append(&line, "\n", 1);
            sb_pad(&line, cont);
            ind = col = cont;
            w = pw;
            lead = 0; /* nothing before the piece on a new line */
        }
        sb_pad(&line, lead);
        sb_append(&line, p, (size_t)(e - p));
        col += w;
        empty = 0;
        p = e;
    }
    (void)ind;
    sb_append(&line, "\n", 1);
    if (line.oom) /* the text as it is rather than a hole in it */
        out_write(o, st, text, strlen(text)), out_write(o, st, "\n", 1);
    else
        out_write(o, st, sb_str(&line), line.len);
    done(o, &line);
    free(esc);
}

static void wrap(struct out *o, const char *text, int first, int cont, int width)
{
    wrap_to(o, OUT_STDOUT, text, first, cont, width);
}

void res_wrap_text(struct out *o, enum out_stream st, const char *text, int cont, int width)
{
    wrap_to(o, st, text, 0, cont, width > 0 ? width : RES_WIDTH_DEFAULT);
}

/* x as text with sig significant figures ("-" for NAN and infinities). */
static void fmt_num(struct strbuf *sb, double x, int sig)
{
    char b[48];
    sb_puts(sb, isfinite(x) ? out_num(b, sizeof b, x, sig) : "-");
}

/* "re ± imj" (or "re - imj", or "re" for a real number). */
static void fmt_cplx(struct strbuf *sb, double re, double im, int sig)
{
    fmt_num(sb, re, sig);
    if (im != 0) {
        sb_printf(sb, " %s ", im > 0 ? "±" : "-");
        fmt_num(sb, fabs(im), sig);
        sb_printf(sb, "j");
    }
}

/* "(v+a)", "v", "[(v+a)^2+b^2]" for roots (pairs adjacent, positive imaginary part first
 * or second), "1" for none: the NCSL report's factored form. */
static void fmt_factors(struct strbuf *sb, const double complex *r, int n, const char *v,
                        int sig)
{
    char a[48], b[48];
    if (n == 0)
        sb_printf(sb, "1");
    for (int i = 0; i < n; i++) {
        double re = creal(r[i]), im = cimag(r[i]);
        if (im != 0 && i + 1 < n && cimag(r[i + 1]) == -im) {
            sb_printf(sb, "[(%s%s%s)^2+%s^2]", v, -re >= 0 ? "+" : "-",
                      out_num(a, sizeof a, fabs(re), sig), out_num(b, sizeof b, fabs(im), sig));
            i++;
        } else if (re == 0 && im == 0) {
            sb_puts(sb, v);
        } else {
            sb_printf(sb, "(%s%s%s)", v, -re >= 0 ? "+" : "-", out_num(a, sizeof a, fabs(re), sig));
        }
    }
}

/* "c0 v^n + c1 v^(n-1) ... + cn" in the variable v. */
static void fmt_poly(struct strbuf *sb, const double *c, int n, const char *v, int sig)
{
    char a[48];
    int first = 1;
    for (int i = 0; i <= n; i++) {
        int p = n - i;
        double x = c[i];
        if (x == 0 && !(first && i == n))
            continue;
        int unit = fabs(x) == 1 && p > 0;
        sb_printf(sb, "%s%s", first ? (x < 0 ? "-" : "") : (x < 0 ? " - " : " + "),
                  unit ? "" : out_num(a, sizeof a, fabs(x), sig));
        if (p >= 1)
            sb_printf(sb, "%s%s", unit ? "" : " ", v);
        if (p >= 2)
            sb_printf(sb, "^%d", p);
        first = 0;
    }
    if (first)
        sb_printf(sb, "0");
}

/* A scalar-like value as one text string into sb. */
static void fmt_value(struct strbuf *sb, const struct res *v)
{
    switch (v->kind) {
    case RES_NULL: sb_printf(sb, "-"); break;
    case RES_BOOL: sb_puts(sb, v->i ? "yes" : "no"); break;
    case RES_INT: sb_printf(sb, "%lld", v->i); break;
    case RES_NUM:
        fmt_num(sb, v->x, v->sig);
        if (v->s && isfinite(v->x))
            sb_printf(sb, " %s", v->s);
        break;
    case RES_STR: sb_puts(sb, v->s ? v->s : ""); break;
    case RES_POLY: fmt_poly(sb, v->c, v->n, v->s, v->sig); break;
    case RES_ROOTS: fmt_factors(sb, v->r, v->n, v->s, v->sig); break;
    case RES_ZPK:
        fmt_num(sb, v->x, v->sig);
        sb_printf(sb, " ");
        fmt_factors(sb, v->z, v->nz, v->s, v->sig);
        sb_printf(sb, " / ");
        fmt_factors(sb, v->r, v->n, v->s, v->sig);
        break;
    default: break;
    }
}

/* A cell as text. */
static void fmt_cell(struct strbuf *sb, const struct res_col *col, const struct res_cell *c)
{
    switch (c->kind) {
    case RES_CELL_MISSING: break;
    case RES_CELL_NULL: sb_printf(sb, "-"); break;
    case RES_CELL_STR: {
        /* escaped before the columns are measured (io/out.h); out_write would do it after */
        char *esc = out_escape_needed(c->s, strlen(c->s)) ? out_escape(c->s, strlen(c->s), NULL)
                                                          : NULL;
        sb_puts(sb, esc ? esc : c->s);
        free(esc);
        break;
    }
    case RES_CELL_CPLX: fmt_cplx(sb, c->x, c->y, col->sig); break;
    case RES_CELL_NUM:
        if (col->fmt == RES_FMT_PCT1)
            sb_printf(sb, "%+.1f", fabs(c->x) < 0.05 ? 0.0 : c->x);
        else
            fmt_num(sb, c->x, col->sig);
        break;
    }
}

/* The text header of a column: "head unit" (complex columns: head alone). */
static void col_head(struct strbuf *sb, const struct res_col *c)
{
    sb_puts(sb, c->head ? c->head : c->key);
    if (c->unit && c->kind != RES_C_CPLX)
        sb_printf(sb, " %s", c->unit);
}

/* A note table's rows as "LABEL: c0 (c1, ...)" lines. */
static void note_rows(const struct res_table *t, struct strbuf *sb, int r)
{
    sb_printf(sb, "%s: ", t->note_label);
    for (int j = 0; j < t->ncol; j++) {
        struct res_cell *c = &t->cell[r * t->ncol + j];
        if (c->kind == RES_CELL_MISSING)
            continue;
        sb_puts(sb, j == 1 ? " (" : j > 1 ? ", " : "");
        fmt_cell(sb, &t->col[j], c);
    }
    if (t->ncol > 1)
        sb_printf(sb, ")");
}

static void text_table(const struct res *tab, struct out *o, int width)
{
    const struct res_table *t = tab->t;
    if (t->note_label) {
        for (int r = 0; r < t->nrow; r++) {
            struct strbuf sb = {0};
            note_rows(t, &sb, r);
            wrap(o, sb_str(&sb), RES_INDENT, 2 * RES_INDENT, width);
            done(o, &sb);
        }
        return;
    }
    int nc = t->ncol;
    char **txt = calloc((size_t)(t->nrow + 1) * (size_t)(nc ? nc : 1), sizeof *txt);
    int *w = calloc((size_t)(nc ? nc : 1), sizeof *w), *show = calloc((size_t)(nc ? nc : 1), sizeof *show);
    if (!txt || !w || !show) {
        free(txt), free(w), free(show);
        o->oom = 1;
        return;
    }
    for (int j = 0; j < nc; j++) {
        show[j] = !(t->col[j].flags & RES_COL_JSON);
        for (int r = -1; r < t->nrow; r++) {
            struct strbuf sb = {0};
            if (r < 0)
                col_head(&sb, &t->col[j]);
            else
                fmt_cell(&sb, &t->col[j], &t->cell[r * nc + j]);
            txt[(r + 1) * nc + j] = strdup(sb_str(&sb));
            done(o, &sb);
            const char *s = txt[(r + 1) * nc + j];
            if (!s)
                o->oom = 1;
            else if (dwidth(s) > w[j])
                w[j] = dwidth(s);
        }
    }
    /* drop the optional columns of largest priority until the table fits; a wrapping
     * column (RES_COL_WRAP) narrows to what is left, down to RES_WRAP_MIN, first */
    struct strbuf dropped = {0};
    for (;;) {
        int total = RES_INDENT, nshow = 0, worst = -1;
        for (int j = 0; j < nc; j++)
            if (show[j]) {
                total += w[j] + (nshow++ ? 2 : 0);
                if (t->col[j].prio > 0 && (worst < 0 || t->col[j].prio >= t->col[worst].prio))
                    worst = j;
            }
        for (int j = 0; j < nc && total > width; j++)
            if (show[j] && (t->col[j].flags & RES_COL_WRAP) && w[j] > RES_WRAP_MIN) {
                int cut = total - width < w[j] - RES_WRAP_MIN ? total - width : w[j] - RES_WRAP_MIN;
                w[j] -= cut;
                total -= cut;
            }
        if (total <= width || worst < 0)
            break;
        show[worst] = 0;
        sb_printf(&dropped, "%s%s", dropped.len ? ", " : "", t->col[worst].head);
    }
    int last = -1, *ord = malloc(sizeof *ord * (size_t)(nc ? nc : 1));
    if (!ord) {
        nc = 0;
        o->oom = 1;
    } else
        col_order(t, ord);
    for (int jj = 0; jj < nc; jj++)
        if (show[ord[jj]])
            last = ord[jj];
    for (int r = 0; r <= t->nrow && nc; r++) {
        struct strbuf sb = {0};
        sb_pad(&sb, RES_INDENT);
        int first = 1;
        for (int jj = 0; jj < nc; jj++) {
            int j = ord[jj];
            if (!show[j])
                continue;
            const char *s = txt[r * nc + j] ? txt[r * nc + j] : "";
            int pad = w[j] - dwidth(s);
            if (!first)
                sb_printf(&sb, "  ");
            first = 0;
            if (j == last && (t->col[j].flags & RES_COL_WRAP) && pad < 0) {
                /* too long: break at spaces, the rest on lines of its own under it */
                int at = dwidth(sb_str(&sb));
                const char *p = s;
                while (*p) {
                    const char *e = p, *brk = NULL;
                    int n = 0;
                    for (; *e; e++) {
                        if (*e == ' ') {
                            if (n > w[j] && brk)
                                break; /* brk: the last space that fits */
                            brk = e;
                            if (n > w[j])
                                break; /* a word longer than the column */
                        }
                        if (((unsigned char)*e & 0xC0) != 0x80)
                            n++;
                    }
                    if (!*e && n <= w[j])
                        brk = e; /* the rest fits */
                    else if (!brk)
                        brk = e; /* one word longer than the column */
                    sb_append(&sb, p, (size_t)(brk - p));
                    p = brk;
                    while (*p == ' ')
                        p++;
                    if (*p) {
                        sb_append(&sb, "\n", 1);
                        sb_pad(&sb, at);
                    }
                }
                continue;
            }
            if (t->col[j].right) {
                sb_pad(&sb, pad);
                sb_puts(&sb, s);
            } else {
                sb_puts(&sb, s);
                sb_pad(&sb, j == last ? 0 : pad);
            }
        }
        while (sb.len > 0 && sb.s[sb.len - 1] == ' ')
            sb.s[--sb.len] = 0;
        sb_append(&sb, "\n", 1);
        out_write(o, OUT_STDOUT, sb_str(&sb), sb.len);
        done(o, &sb);
    }
    if (dropped.len) {
        struct strbuf sb = {0};
        sb_printf(&sb, "(left out at %d columns: %s; see --width)", width, sb_str(&dropped));
        wrap(o, sb_str(&sb), RES_INDENT, 2 * RES_INDENT, width);
        done(o, &sb);
    }
    done(o, &dropped);
    free(ord);
    for (int i = 0; i < (t->nrow + 1) * t->ncol; i++)
        free(txt[i]);
    free(txt);
    free(w);
    free(show);
}

static int scalar_kind(enum res_kind k)
{
    return k != RES_REC && k != RES_LIST && k != RES_TABLE;
}

static void text_node(const struct res *r, struct out *o, int width);

static void text_rec(const struct res *r, struct out *o, int width)
{
    if (r->title && r->title_whole) {
        out_write(o, OUT_STDOUT, r->title, strlen(r->title));
        out_write(o, OUT_STDOUT, "\n", 1);
    } else if (r->title) {
        wrap(o, r->title, 0, 2 * RES_INDENT, width);
    }
    for (int i = 0; i < r->ncaption; i++)
        wrap(o, r->caption[i], RES_INDENT, 2 * RES_INDENT, width);
    int lw = 0; /* the labels of scalar fields line up */
    for (int i = 0; i < r->nfield; i++)
        if (!(r->field[i].flags & (RES_F_JSON | RES_F_CSV)) && r->field[i].label &&
            scalar_kind(r->field[i].v->kind) && dwidth(r->field[i].label) > lw)
            lw = dwidth(r->field[i].label);
    for (int i = 0; i < r->nfield; i++) {
        const struct res_field *f = &r->field[i];
        if (f->flags & (RES_F_JSON | RES_F_CSV))
            continue;
        if (!scalar_kind(f->v->kind)) {
            text_node(f->v, o, width);
            continue;
        }
        if ((f->flags & RES_F_RAW) && f->v->kind == RES_STR) {
            if (f->v->s)
                out_write(o, OUT_STDOUT, f->v->s, strlen(f->v->s));
            continue;
        }
        struct strbuf sb = {0};
        if (f->label) {
            const char *l = f->label;
            size_t n = strlen(l);
            int eq = n && l[n - 1] == '=';
            sb_printf(&sb, "%s%s%*s", l, eq ? "" : ":", lw - dwidth(l) + (eq ? 2 : 1), "");
        }
        int cont = RES_INDENT + (f->label ? lw + 2 : 2);
        size_t at = sb.len;
        fmt_value(&sb, f->v);
        const char *over = f->v->kind == RES_ZPK ? strstr(sb_str(&sb) + at, " / ") : NULL;
        if (over && RES_INDENT + dwidth(sb_str(&sb)) > width) {
            /* a transfer function too long for one line: the poles under the zeros */
            struct strbuf den = {0};
            sb_puts(&den, over + 1);
            sb.s[over - sb.s] = 0;
            wrap(o, sb_str(&sb), RES_INDENT, cont, width);
            wrap(o, sb_str(&den), cont, cont, width);
            done(o, &den);
        } else {
            wrap(o, sb_str(&sb), RES_INDENT, cont, width);
        }
        done(o, &sb);
    }
    for (int i = 0; i < r->nnote; i++)
        wrap(o, r->note[i], RES_INDENT, 2 * RES_INDENT, width);
}

static void text_node(const struct res *r, struct out *o, int width)
{
    switch (r->kind) {
    case RES_REC: text_rec(r, o, width); break;
    case RES_LIST:
        for (int i = 0; i < r->nitem; i++)
            text_node(r->item[i], o, width);
        break;
    case RES_TABLE: text_table(r, o, width); break;
    default: {
        struct strbuf sb = {0};
        fmt_value(&sb, r);
        wrap(o, sb_str(&sb), RES_INDENT, 2 * RES_INDENT, width);
        done(o, &sb);
    }
    }
}

int res_text(const struct res *r, struct out *o, int width)
{
    if (!r)
        return 0;
    int was = o->oom;
    o->oom = 0;
    text_node(r, o, width > 0 ? width : RES_WIDTH_DEFAULT);
    int bad = o->oom;
    o->oom |= was;
    return bad ? -1 : 0;
}

/* ---- JSON ----------------------------------------------------------------------------- */

/* Length of the valid UTF-8 sequence at s (1 to 4 bytes), or 0 when the bytes there are not
 * one (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF). */
static size_t utf8_len(const unsigned char *s)
{
    unsigned c = s[0];
    size_t n = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
    if (n == 0 || (n == 2 && c < 0xC2) || (n == 4 && c > 0xF4))
        return 0;
    for (size_t i = 1; i < n; i++)
        if ((s[i] & 0xC0) != 0x80)
            return 0;
    if (n == 3 && ((c == 0xE0 && s[1] < 0xA0) || (c == 0xED && s[1] >= 0xA0)))
        return 0; /* overlong, or a surrogate */
    if (n == 4 && ((c == 0xF0 && s[1] < 0x90) || (c == 0xF4 && s[1] >= 0x90)))
        return 0; /* overlong, or above U+10FFFF */
    return n;
}

json_t *res_jstr(const char *s)
{
    if (!s)
        return json_null();
    json_t *j = json_string(s);
    if (j)
        return j;
    /* not UTF-8 (a file name or a word typed in another encoding): each byte that does not
     * start a valid sequence becomes U+FFFD, so the field is there and the output valid */
    size_t n = strlen(s), k = 0;
    char *b = malloc(3 * n + 1);
    if (!b)
        return NULL;
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        size_t l = utf8_len(p);
        if (l) {
            memcpy(b + k, p, l);
            k += l;
            p += l;
        } else {
            memcpy(b + k, "\xEF\xBF\xBD", 3);
            k += 3;
            p++;
        }
    }
    j = json_stringn(b, k);
    free(b);
    return j;
}

static json_t *jnum(double x)
{
    return isfinite(x) ? json_real(x) : json_null();
}

/* Set when a JSON value could not be built or added (out of memory): res_json_into fails
 * instead of leaving a field out. */
static int jfail;

/* json_object_set_new, its failure noted in jfail (v is released either way). */
static void jset(json_t *o, const char *key, json_t *v)
{
    if (json_object_set_new(o, key, v))
        jfail = 1;
}

/* json_array_append_new, its failure noted in jfail. */
static void jappend(json_t *a, json_t *v)
{
    if (json_array_append_new(a, v))
        jfail = 1;
}

static json_t *jroot(double complex z)
{
    json_t *o = json_object();
    jset(o, "re", jnum(creal(z)));
    jset(o, "im", jnum(cimag(z)));
    return o;
}

/* Sets the JSON of cell c of column col into the object o (nothing for a missing one). */
static void jcell(json_t *o, const struct res_col *col, const struct res_cell *c)
{
    switch (c->kind) {
    case RES_CELL_MISSING: break;
    case RES_CELL_NULL:
        jset(o, col->key, json_null());
        if (col->kind == RES_C_CPLX && col->key2)
            jset(o, col->key2, json_null());
        break;
    case RES_CELL_NUM:
        if (col->kind == RES_C_INT && isfinite(c->x) && c->x == floor(c->x) && fabs(c->x) < 9e15)
            jset(o, col->key, json_integer((json_int_t)c->x));
        else
            jset(o, col->key, jnum(c->x));
        break;
    case RES_CELL_STR: jset(o, col->key, res_jstr(c->s)); break;
    case RES_CELL_CPLX:
        jset(o, col->key, jnum(c->x));
        if (col->key2)
            jset(o, col->key2, jnum(c->y));
        break;
    }
}

/* Row r's cells of the columns with any of the flags (0: every column) as an object. */
static json_t *jrow(const struct res_table *t, int r, int flags)
{
    json_t *o = json_object();
    for (int j = 0; j < t->ncol; j++)
        if (!flags || (t->col[j].flags & flags))
            jcell(o, &t->col[j], &t->cell[r * t->ncol + j]);
    return o;
}

static json_t *jtable(const struct res_table *t)
{
    json_t *a = json_array();
    int g = -1;
    for (int j = 0; j < t->ncol; j++)
        if (t->col[j].flags & RES_COL_GROUP)
            g = j;
    json_t *rest = NULL;
    for (int r = 0; r < t->nrow; r++) {
        if (g < 0 || !t->head_key || !t->rest_key) {
            jappend(a, jrow(t, r, 0));
            continue;
        }
        const struct res_cell *gc = &t->cell[r * t->ncol + g];
        if (gc->kind != RES_CELL_MISSING) { /* a new group: its head row */
            json_t *o = json_object();
            jcell(o, &t->col[g], gc);
            jset(o, t->head_key, jrow(t, r, RES_COL_HEAD));
            rest = json_array();
            jset(o, t->rest_key, rest);
            jappend(a, o);
        } else if (rest) {
            jappend(rest, jrow(t, r, RES_COL_REST));
        }
    }
    return a;
}

static json_t *jseries(const struct res *r);

json_t *res_json(const struct res *r)
{
    if (!r)
        return json_null();
    switch (r->kind) {
    case RES_NULL: return json_null();
    case RES_BOOL: return json_boolean(r->i);
    case RES_INT: return json_integer(r->i);
    case RES_NUM: return jnum(r->x);
    case RES_STR: return res_jstr(r->s);
    case RES_REC: {
        json_t *o = json_object();
        res_json_into(r, o);
        return o;
    }
    case RES_LIST: {
        json_t *a = json_array();
        for (int i = 0; i < r->nitem; i++)
            jappend(a, res_json(r->item[i]));
        return a;
    }
    case RES_TABLE: return jtable(r->t);
    case RES_POLY: {
        json_t *a = json_array();
        for (int i = 0; i <= r->n; i++)
            jappend(a, jnum(r->c[i]));
        return a;
    }
    case RES_ROOTS: {
        json_t *a = json_array();
        for (int i = 0; i < r->n; i++)
            jappend(a, jroot(r->r[i]));
        return a;
    }
    case RES_ZPK: return json_null();
    case RES_SERIES: return jseries(r);
    }
    return json_null();
}

int res_json_into(const struct res *r, json_t *dst)
{
    if (!r || r->kind != RES_REC || !dst)
        return -1;
    int outer = jfail; /* res_json_into nests: each level reports its own */
    jfail = 0;
    for (int i = 0; i < r->nfield; i++)
        if (!(r->field[i].flags & (RES_F_TEXT | RES_F_CSV)))
            jset(dst, r->field[i].key, res_json(r->field[i].v));
    if (r->nnote) {
        json_t *a = json_array();
        for (int i = 0; i < r->nnote; i++)
            jappend(a, res_jstr(r->note[i]));
        jset(dst, "notes", a);
    }
    int failed = jfail;
    jfail = outer || failed;
    return failed ? -1 : 0;
}

/* ---- CSV ------------------------------------------------------------------------------ */

static void tables_of(const struct res *r, const char *name, const struct res **tab,
                      const char **nm, int max, int *n)
{
    if (!r)
        return;
    if (r->kind == RES_TABLE && !r->t->note_label) {
        if (*n < max) {
            tab[*n] = r;
            nm[*n] = name;
        }
        (*n)++;
        return;
    }
    if (r->kind == RES_REC) {
        const struct res *m = res_get(r, "model");
        if (m && m->kind == RES_STR)
            name = m->s;
        for (int i = 0; i < r->nfield; i++)
            if (!(r->field[i].flags & RES_F_TEXT))
                tables_of(r->field[i].v, name, tab, nm, max, n);
    }
    if (r->kind == RES_LIST)
        for (int i = 0; i < r->nitem; i++)
            tables_of(r->item[i], name, tab, nm, max, n);
}

int res_tables(const struct res *r, const struct res **tab, const char **name, int max)
{
    int n = 0;
    tables_of(r, NULL, tab, name, max, &n);
    return n < max ? n : max;
}

/* One CSV field: quoted when it holds a comma, a quote, a line end or edge spaces. */
static void csv_field(struct strbuf *sb, const char *s)
{
    size_t n = strlen(s);
    if (!strpbrk(s, ",\"\r\n") && !(n && (s[0] == ' ' || s[n - 1] == ' '))) {
        sb_puts(sb, s);
        return;
    }
    sb_printf(sb, "\"");
    for (; *s; s++)
        sb_printf(sb, *s == '"' ? "\"\"" : "%c", *s);
    sb_printf(sb, "\"");
}

/* x as printf's "%.10g" writes it, into buf (at least 32 bytes): out_fmt_g (io/out.h),
 * fast for a sweep's CSV of millions of numbers. Returns the length. */
static int fmt_g10(char *buf, double x)
{
    return out_fmt_g(buf, 32, x, 10);
}

/* A number as CSV: ten significant figures (as JSON), empty for NAN. */
static void csv_num(struct strbuf *sb, double x)
{
    if (isfinite(x)) {
        char buf[32];
        int n = fmt_g10(buf, x);
        sb_append(sb, buf, (size_t)n);
    }
}

/* A header "key [unit]". */
static void csv_head(struct strbuf *sb, const char *key, const char *unit)
{
    struct strbuf h = {0};
    sb_puts(&h, key);
    if (unit)
        sb_printf(&h, " [%s]", unit);
    sb->oom |= h.oom;
    csv_field(sb, sb_str(&h));
    sb_free(&h);
}

/* A sink's text in pieces: appended to sb, handed to w (when not NULL) whenever it holds
 * RES_CHUNK bytes or more, and at the end (chunk_end). */
#define RES_CHUNK 65536
struct chunk {
    struct strbuf *sb;
    res_write_fn w;
    void *arg;
    int bad; /* w failed, a spool could not be read, or sb ran out of memory */
};

static void chunk_flush(struct chunk *ch, int force)
{
    if (ch->sb->oom)
        ch->bad = 1;
    if (!ch->w || ch->bad || ch->sb->len == 0 || (!force && ch->sb->len < RES_CHUNK))
        return;
    if (ch->w(ch->arg, ch->sb->s, ch->sb->len))
        ch->bad = 1;
    ch->sb->len = 0;
    ch->sb->s[0] = 0;
}

static int spool_rows_csv(struct res_spool *s, const struct res_table *t, const int *ord,
                          struct chunk *ch);

/* res_csv_table into ch. */
static void csv_table_to(const struct res *tab, struct chunk *ch)
{
    struct strbuf *sb = ch->sb;
    const struct res_table *t = tab->t;
    int *ord = malloc(sizeof *ord * (size_t)(t->ncol ? t->ncol : 1));
    if (!ord) {
        ch->bad = 1;
        return;
    }
    col_order(t, ord);
    for (int jj = 0; jj < t->ncol; jj++) {
        const struct res_col *c = &t->col[ord[jj]];
        if (jj)
            sb_printf(sb, ",");
        csv_head(sb, c->key, c->unit);
        if (c->kind == RES_C_CPLX && c->key2) {
            sb_printf(sb, ",");
            csv_head(sb, c->key2, c->unit);
        }
    }
    sb_append(sb, "\n", 1);
    if (t->spool) {
        if (spool_rows_csv(t->spool, t, ord, ch))
            ch->bad = 1;
        free(ord);
        return;
    }
    const struct res_cell *group = NULL;
    /* the rows: separators appended, not printed (a sweep's CSV has millions of cells) */
    for (int r = 0; r < t->nrow; r++) {
        for (int jj = 0; jj < t->ncol; jj++) {
            int j = ord[jj];
            const struct res_col *c = &t->col[j];
            const struct res_cell *v = &t->cell[r * t->ncol + j];
            if (c->flags & RES_COL_GROUP) {
                if (v->kind != RES_CELL_MISSING)
                    group = v;
                else if (group)
                    v = group;
            }
            if (jj)
                sb_append(sb, ",", 1);
            if (v->kind == RES_CELL_NUM)
                csv_num(sb, v->x);
            else if (v->kind == RES_CELL_STR)
                csv_field(sb, v->s);
            else if (v->kind == RES_CELL_CPLX)
                csv_num(sb, v->x);
            if (c->kind == RES_C_CPLX && c->key2) {
                sb_append(sb, ",", 1);
                if (v->kind == RES_CELL_CPLX)
                    csv_num(sb, v->y);
            }
        }
        sb_append(sb, "\n", 1);
        chunk_flush(ch, 0);
    }
    free(ord);
}

void res_csv_table(const struct res *tab, struct strbuf *sb)
{
    struct chunk ch = {sb, NULL, NULL, 0};
    csv_table_to(tab, &ch);
    if (ch.bad)
        sb->oom = 1;
}

int res_csv_table_stream(const struct res *tab, res_write_fn w, void *arg)
{
    struct strbuf sb = {0};
    struct chunk ch = {&sb, w, arg, 0};
    csv_table_to(tab, &ch);
    chunk_flush(&ch, 1);
    sb_free(&sb);
    return ch.bad ? -1 : 0;
}

/* Appends the "path,value" rows of the JSON value j. */
static void flat(struct strbuf *sb, const char *path, json_t *j)
{
    if (json_is_object(j)) {
        const char *k;
        json_t *v;
        json_object_foreach(j, k, v) {
            struct strbuf p = {0};
            sb_printf(&p, "%s%s%s", path, path[0] ? "." : "", k);
            sb->oom |= p.oom;
            flat(sb, sb_str(&p), v);
            sb_free(&p);
        }
    } else if (json_is_array(j)) {
        size_t i;
        json_t *v;
        json_array_foreach(j, i, v) {
            struct strbuf p = {0};
            sb_printf(&p, "%s[%zu]", path, i);
            sb->oom |= p.oom;
            flat(sb, sb_str(&p), v);
            sb_free(&p);
        }
    } else {
        csv_field(sb, path);
        sb_printf(sb, ",");
        if (json_is_string(j))
            csv_field(sb, json_string_value(j));
        else if (json_is_integer(j))
            sb_printf(sb, "%lld", (long long)json_integer_value(j));
        else if (json_is_real(j))
            csv_num(sb, json_real_value(j));
        else if (json_is_boolean(j))
            sb_puts(sb, json_is_true(j) ? "true" : "false");
        sb_append(sb, "\n", 1);
    }
}

int res_csv_flat(const struct res *r, struct strbuf *sb)
{
    json_t *j = res_json(r);
    if (!j) {
        sb->oom = 1;
        return -1;
    }
    sb_printf(sb, "key,value\n");
    flat(sb, "", j);
    json_decref(j);
    return sb->oom ? -1 : 0;
}

void res_notes_text(const struct res *r, const char *prefix, struct strbuf *sb)
{
    if (!r)
        return;
    if (r->kind == RES_TABLE && r->t->note_label)
        for (int i = 0; i < r->t->nrow; i++) {
            sb_puts(sb, prefix);
            note_rows(r->t, sb, i);
            sb_append(sb, "\n", 1);
        }
    if (r->kind == RES_REC) {
        for (int i = 0; i < r->nfield; i++)
            res_notes_text(r->field[i].v, prefix, sb);
        for (int i = 0; i < r->nnote; i++)
            sb_printf(sb, "%s%s\n", prefix, r->note[i]);
    }
    if (r->kind == RES_LIST)
        for (int i = 0; i < r->nitem; i++)
            res_notes_text(r->item[i], prefix, sb);
}

/* ---- spools --------------------------------------------------------------------------- */

#define SPOOL_BLOCK_BYTES 262144 /* a block of rows at most (16 rows at least) */

struct res_spool {
    FILE *f;        /* the unlinked temporary file */
    int ncol;       /* numbers a row */
    int brows;      /* rows a block */
    long nrow;      /* rows added */
    double *buf;    /* the block being filled (column j at buf + j * brows), or read */
    int nbuf;       /* rows in it */
    int sealed;     /* the last block written: rows are read back, no more added */
    int refs;
    int err;        /* errno of a failed write or read (0: none) */
};

struct res_spool *res_spool_new(int ncol)
{
    if (ncol < 1) {
        errno = EINVAL;
        return NULL;
    }
    struct res_spool *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->ncol = ncol;
    s->brows = SPOOL_BLOCK_BYTES / (int)(sizeof(double) * (size_t)ncol);
    if (s->brows < 16)
        s->brows = 16;
    s->buf = malloc(sizeof(double) * (size_t)s->brows * (size_t)ncol);
    errno = 0;
    if (s->buf) {
        /* in the temporary folder, removed at once: nothing is left whatever happens */
        char path[4096];
        snprintf(path, sizeof path, "%s/splane-spool.XXXXXX", fs_tmpdir());
        int fd = mkstemp(path);
        if (fd >= 0) {
            unlink(path);
            if (!(s->f = fdopen(fd, "w+b"))) {
                int e = errno;
                close(fd);
                errno = e;
            }
        }
    }
    if (!s->f) {
        int e = errno ? errno : ENOMEM;
        free(s->buf);
        free(s);
        errno = e;
        return NULL;
    }
    s->refs = 1;
    return s;
}

/* Writes the block being filled at the end of the file. 0, or -1 with s->err. */
static int spool_flush(struct res_spool *s)
{
    for (int j = 0; j < s->ncol && !s->err && s->nbuf; j++)
        if (fwrite(s->buf + (size_t)j * s->brows, sizeof(double), (size_t)s->nbuf, s->f) !=
            (size_t)s->nbuf)
            s->err = errno ? errno : EIO;
    s->nbuf = 0;
    return s->err ? -1 : 0;
}

int res_spool_add(struct res_spool *s, const double *row)
{
    if (s->err || s->sealed) {
        errno = s->err ? s->err : EINVAL;
        return -1;
    }
    for (int j = 0; j < s->ncol; j++)
        s->buf[(size_t)j * s->brows + s->nbuf] = row[j];
    s->nrow++;
    if (++s->nbuf == s->brows && spool_flush(s)) {
        errno = s->err;
        return -1;
    }
    return 0;
}

/* No more rows: the last block written and the file flushed. 0, or -1 with s->err. */
static int spool_seal(struct res_spool *s)
{
    if (!s->sealed) {
        s->sealed = 1;
        if (spool_flush(s) == 0 && fflush(s->f) != 0)
            s->err = errno ? errno : EIO;
    }
    return s->err ? -1 : 0;
}

long res_spool_rows(const struct res_spool *s)
{
    return s ? s->nrow : 0;
}

void res_spool_unref(struct res_spool *s)
{
    if (!s || --s->refs > 0)
        return;
    fclose(s->f);
    free(s->buf);
    free(s);
}

/* Reads n numbers at offset off of the file into out. 0, or -1 with s->err. */
static int spool_read(struct res_spool *s, off_t off, double *out, size_t n)
{
    if (fseeko(s->f, off, SEEK_SET) != 0 || fread(out, sizeof(double), n, s->f) != n)
        s->err = ferror(s->f) && errno ? errno : EIO;
    return s->err ? -1 : 0;
}

/* The rows of block b (into *nb) and its offset in the file. */
static off_t spool_block(const struct res_spool *s, long b, int *nb)
{
    long left = s->nrow - b * s->brows;
    *nb = left < s->brows ? (int)left : s->brows;
    return (off_t)b * s->brows * s->ncol * (off_t)sizeof(double);
}

struct res *res_spool_col(struct res_spool *s, int j)
{
    if (!s || j < 0 || j >= s->ncol)
        return NULL;
    struct res *r = node(RES_SERIES);
    if (r) {
        r->spool = s;
        r->scol = j;
        s->refs++;
    }
    return r;
}

int res_table_spool(struct res *tab, struct res_spool *s)
{
    if (!tab || !s || tab->kind != RES_TABLE || tab->t->nrow || tab->t->spool ||
        tab->t->ncol != s->ncol) {
        if (tab)
            tab->failed = 1;
        return -1;
    }
    tab->t->spool = s;
    s->refs++;
    return 0;
}

void res_root_pairs(const double *row, int lead, int nroot, const int *set,
                    unsigned char *later)
{
    unsigned char paired[RES_MAX_ROOTS];
    memset(later, 0, (size_t)nroot);
    if (nroot > RES_MAX_ROOTS)
        return; /* beyond the limit: no pairs */
    memset(paired, 0, (size_t)nroot);
    for (int r = 0; r < nroot; r++) {
        double re = row[lead + 4 * r], im = row[lead + 4 * r + 1];
        if (paired[r] || im == 0 || isnan(im))
            continue;
        for (int q = r + 1; q < nroot; q++)
            if (!paired[q] && set[q] == set[r] && row[lead + 4 * q] == re &&
                row[lead + 4 * q + 1] == -im) {
                paired[r] = paired[q] = later[q] = 1;
                break;
            }
    }
}

int res_table_spool_roots(struct res *tab, struct res_spool *s, int lead, int nroot,
                          const int *set, const unsigned char *cols)
{
    int ncol = lead;
    for (int r = 0; r < nroot; r++)
        ncol += cols[r] ? 4 : 0;
    if (!tab || !s || tab->kind != RES_TABLE || tab->t->nrow || tab->t->spool || lead < 0 ||
        nroot < 1 || nroot > RES_MAX_ROOTS || tab->t->ncol != ncol ||
        s->ncol != lead + 4 * nroot) {
        if (tab)
            tab->failed = 1;
        return -1;
    }
    struct res_table *t = tab->t;
    if (!(t->rset = malloc(sizeof *t->rset * (size_t)nroot)) ||
        !(t->rcols = malloc((size_t)nroot))) {
        tab->failed = 1;
        return -1;
    }
    memcpy(t->rset, set, sizeof *t->rset * (size_t)nroot);
    memcpy(t->rcols, cols, (size_t)nroot);
    t->rlead = lead;
    t->nroot = nroot;
    t->spool = s;
    s->refs++;
    return 0;
}

int res_streams(const struct res *r)
{
    if (!r)
        return 0;
    if (r->kind == RES_SERIES || (r->kind == RES_TABLE && r->t->spool))
        return 1;
    for (int i = 0; i < r->nfield; i++)
        if (res_streams(r->field[i].v))
            return 1;
    for (int i = 0; i < r->nitem; i++)
        if (res_streams(r->item[i]))
            return 1;
    return 0;
}

/* A spooled number as CSV: the shortest text that reads back as the same double
 * (io/numfmt.h), empty for NAN; after a comma unless first. Into p; returns the end. */
static char *spool_num(char *p, double x, int first)
{
    if (!first)
        *p++ = ',';
    if (isfinite(x))
        p += numfmt_shortest(p, x);
    return p;
}

/* Rows from..to-1 of the block in s->buf (nb rows) as CSV text into out: columns in the
 * order ord, or for a spool of roots t's lead columns, then each root with columns once a
 * pair (res_root_pairs). row and line: room for one row's numbers and text. */
struct csv_rows {
    struct res_spool *s;
    const struct res_table *t;
    const int *ord;
    int nb, from, to;
    double *row;
    char *line;
    struct strbuf out;
};

static void csv_rows(struct csv_rows *w)
{
    const struct res_spool *s = w->s;
    const struct res_table *t = w->t;
    unsigned char later[RES_MAX_ROOTS];
    w->out.len = 0;
    for (int i = w->from; i < w->to; i++) {
        char *p = w->line;
        if (!t->nroot) {
            for (int jj = 0; jj < t->ncol; jj++)
                p = spool_num(p, s->buf[(size_t)w->ord[jj] * w->nb + i], jj == 0);
        } else {
            double *row = w->row;
            for (int j = 0; j < s->ncol; j++)
                row[j] = s->buf[(size_t)j * w->nb + i];
            res_root_pairs(row, t->rlead, t->nroot, t->rset, later);
            for (int j = 0; j < t->rlead; j++)
                p = spool_num(p, row[j], j == 0);
            for (int r = 0; r < t->nroot; r++) {
                if (!t->rcols[r])
                    continue;
                const double *x = row + t->rlead + 4 * r;
                if (later[r]) {
                    memcpy(p, ",,,,", 4); /* the pair is in its first root's columns */
                    p += 4;
                    continue;
                }
                if (x[1] == 0 && x[3] == fabs(x[0]) && isfinite(x[0])) {
                    /* a real root: wn is |re|, written again from re's text */
                    char *re = p + (p != w->line);
                    p = spool_num(p, x[0], p == w->line);
                    const char *mag = re + (*re == '-');
                    size_t len = (size_t)(p - mag);
                    memcpy(p, ",0", 2);
                    p = spool_num(p + 2, x[2], 0);
                    *p++ = ',';
                    memmove(p, mag, len);
                    p += len;
                    continue;
                }
                p = spool_num(p, x[0], p == w->line);
                p = spool_num(p, fabs(x[1]), 0);
                p = spool_num(p, x[2], 0);
                p = spool_num(p, x[3], 0);
            }
        }
        *p++ = '\n';
        sb_append(&w->out, w->line, (size_t)(p - w->line));
    }
}

#ifdef SPLANE_HAVE_PTHREAD
static void *csv_rows_thread(void *arg)
{
    csv_rows(arg);
    return NULL;
}
#endif

/* The CSV rows of spool s (see csv_rows) into ch, block by block; each block's first half
 * formatted on a second thread when there is one (the text is the same either way). 0, or
 * -1. */
static int spool_rows_csv(struct res_spool *s, const struct res_table *t, const int *ord,
                          struct chunk *ch)
{
    if (spool_seal(s))
        return -1;
    long nblock = (s->nrow + s->brows - 1) / s->brows;
    /* each part: a row, and its text at most (every number NUMFMT_MAX and its comma) */
    struct csv_rows part[2];
    memset(part, 0, sizeof part);
    int bad = 0;
    for (int q = 0; q < 2; q++) {
        part[q].s = s;
        part[q].t = t;
        part[q].ord = ord;
        part[q].row = malloc(sizeof(double) * (size_t)s->ncol);
        part[q].line = malloc((size_t)s->ncol * (NUMFMT_MAX + 1) + 2);
        bad |= !part[q].row || !part[q].line;
    }
    for (long b = 0; b < nblock && !ch->bad && !bad; b++) {
        int nb;
        off_t off = spool_block(s, b, &nb);
        if (spool_read(s, off, s->buf, (size_t)nb * (size_t)s->ncol))
            break;
        int half = nb >= 256 ? nb / 2 : 0, threaded = 0;
        part[0].nb = part[1].nb = nb;
        part[0].from = 0;
        part[0].to = part[1].from = half;
        part[1].to = nb;
#ifdef SPLANE_HAVE_PTHREAD
        pthread_t th;
        threaded = half > 0 && pthread_create(&th, NULL, csv_rows_thread, &part[0]) == 0;
#endif
        if (!threaded)
            csv_rows(&part[0]);
        csv_rows(&part[1]);
#ifdef SPLANE_HAVE_PTHREAD
        if (threaded)
            pthread_join(th, NULL);
#endif
        for (int q = 0; q < 2; q++) {
            bad |= part[q].out.oom;
            if (part[q].out.len)
                sb_append(ch->sb, part[q].out.s, part[q].out.len);
        }
        chunk_flush(ch, 0);
    }
    for (int q = 0; q < 2; q++) {
        free(part[q].row);
        free(part[q].line);
        sb_free(&part[q].out);
    }
    return bad || ch->bad || s->err ? -1 : 0;
}

/* x as jansson writes a real with JSON_REAL_PRECISION(10) (its dtostr): "%.10g", ".0"
 * after a whole number, the exponent without '+' or leading zeros; null for NAN. Into buf
 * (at least 40 bytes); returns the length. */
static int jreal(char *buf, double x)
{
    if (!isfinite(x)) {
        memcpy(buf, "null", 5);
        return 4;
    }
    int n = fmt_g10(buf, x);
    if (!strchr(buf, '.') && !strchr(buf, 'e')) {
        memcpy(buf + n, ".0", 3);
        n += 2;
    }
    char *e = strchr(buf, 'e');
    if (e) {
        char *start = e + 1, *end = e + 2;
        if (*start == '-')
            start++;
        while (*end == '0')
            end++;
        if (end != start) {
            memmove(start, end, strlen(end) + 1);
            n -= (int)(end - start);
        }
    }
    return n;
}

/* Column j of spool s as a JSON array into ch. 0, or -1. */
static int spool_col_json(struct res_spool *s, int j, struct chunk *ch)
{
    if (spool_seal(s))
        return -1;
    sb_append(ch->sb, "[", 1);
    long nblock = (s->nrow + s->brows - 1) / s->brows;
    for (long b = 0; b < nblock && !ch->bad; b++) {
        int nb;
        off_t off = spool_block(s, b, &nb) + (off_t)j * nb * (off_t)sizeof(double);
        if (spool_read(s, off, s->buf, (size_t)nb))
            return -1;
        for (int i = 0; i < nb; i++) {
            char num[48];
            int len = 0;
            if (b || i)
                num[len++] = ',';
            len += jreal(num + len, s->buf[i]);
            sb_append(ch->sb, num, (size_t)len);
            chunk_flush(ch, 0);
        }
    }
    sb_append(ch->sb, "]", 1);
    return ch->bad ? -1 : 0;
}

/* A RES_SERIES's JSON array in a tree (res_json): its column read back whole. */
static json_t *jseries(const struct res *r)
{
    struct strbuf sb = {0};
    struct chunk ch = {&sb, NULL, NULL, 0};
    json_t *a = NULL;
    if (spool_col_json(r->spool, r->scol, &ch) == 0 && !sb.oom)
        a = json_loads(sb_str(&sb), JSON_DECODE_ANY, NULL);
    sb_free(&sb);
    if (!a)
        jfail = 1;
    return a;
}

/* The JSON text of v (built and dumped) into ch. */
static void jdump_to(struct chunk *ch, json_t *v)
{
    char *t = v ? json_dumps(v, JSON_COMPACT | JSON_ENCODE_ANY | JSON_REAL_PRECISION(10))
                : NULL;
    if (!t)
        ch->bad = 1;
    else
        sb_append(ch->sb, t, strlen(t));
    free(t);
    json_decref(v);
    chunk_flush(ch, 0);
}

static void jstream_value(struct chunk *ch, const struct res *v);

/* Record r's JSON object into ch: "cmd" first when cmd is not NULL, then its fields and
 * notes in the order res_json_into sets them. */
static void jstream_rec(struct chunk *ch, const struct res *r, const char *cmd)
{
    int n = 0;
    sb_append(ch->sb, "{", 1);
    if (cmd) {
        jdump_to(ch, json_string("cmd"));
        sb_append(ch->sb, ":", 1);
        jdump_to(ch, res_jstr(cmd));
        n++;
    }
    for (int i = 0; i < r->nfield && !ch->bad; i++) {
        if (r->field[i].flags & (RES_F_TEXT | RES_F_CSV))
            continue;
        if (n++)
            sb_append(ch->sb, ",", 1);
        jdump_to(ch, res_jstr(r->field[i].key));
        sb_append(ch->sb, ":", 1);
        jstream_value(ch, r->field[i].v);
    }
    if (r->nnote) {
        if (n++)
            sb_append(ch->sb, ",", 1);
        jdump_to(ch, json_string("notes"));
        sb_append(ch->sb, ":[", 2);
        for (int i = 0; i < r->nnote; i++) {
            if (i)
                sb_append(ch->sb, ",", 1);
            jdump_to(ch, res_jstr(r->note[i]));
        }
        sb_append(ch->sb, "]", 1);
    }
    sb_append(ch->sb, "}", 1);
}

static void jstream_value(struct chunk *ch, const struct res *v)
{
    if (ch->bad)
        return;
    if (v && v->kind == RES_SERIES) {
        if (spool_col_json(v->spool, v->scol, ch))
            ch->bad = 1;
    } else if (v && v->kind == RES_REC && res_streams(v)) {
        jstream_rec(ch, v, NULL);
    } else if (v && v->kind == RES_LIST && res_streams(v)) {
        sb_append(ch->sb, "[", 1);
        for (int i = 0; i < v->nitem; i++) {
            if (i)
                sb_append(ch->sb, ",", 1);
            jstream_value(ch, v->item[i]);
        }
        sb_append(ch->sb, "]", 1);
    } else {
        int outer = jfail;
        jfail = 0;
        json_t *j = res_json(v);
        if (jfail) {
            json_decref(j);
            j = NULL;
        }
        jfail = outer;
        jdump_to(ch, j);
    }
}

int res_json_stream(const char *cmd, const struct res *r, res_write_fn w, void *arg)
{
    if (!r || r->kind != RES_REC)
        return -1;
    struct strbuf sb = {0};
    struct chunk ch = {&sb, w, arg, 0};
    jstream_rec(&ch, r, cmd);
    sb_append(&sb, "\n", 1);
    chunk_flush(&ch, 1);
    sb_free(&sb);
    return ch.bad ? -1 : 0;
}
