/* result.h - results are data, sinks render them. A command builds a small tree of typed
 * values (records of key -> value, lists, tables with typed columns, numbers with their
 * significant figures, polynomials and root lists, notes); the text sink (res_text), the
 * JSON sink (res_json) and the CSV sink (res_csv) turn the same tree into output, so the
 * forms cannot drift apart. Handlers never format; a sink never computes.
 *
 * Every command builds its result into c->result (a record: a field per JSON key, RES_F_JSON
 * for what text does not show, RES_F_TEXT for what only text shows; a table where it shows
 * one, columns keeping their JSON keys with a text header, unit, figures and a priority;
 * res_title for its heading line, res_note for its messages). cmd.c renders it for text and
 * --json (a command without one prints {"cmd": NAME} in JSON), 'export' writes it, and a
 * command that changes the session lays it out first (cmd_result_ready).
 *
 * Ownership: every res_* constructor returns a new node (NULL when out of memory); adding a
 * node to a record or list hands it over (a NULL node is ignored and marks the parent as
 * incomplete). res_free frees a tree. */
#ifndef SPLANE_IO_RESULT_H
#define SPLANE_IO_RESULT_H

#include <complex.h>
#include <jansson.h>
#include <stddef.h>

#include "io/out.h"
#include "base/strbuf.h"

enum res_kind {
    RES_NULL,  /* no value: JSON null, text "-" */
    RES_BOOL,  /* JSON true/false, text yes/no */
    RES_INT,   /* an integer */
    RES_NUM,   /* a double with the significant figures text shows (JSON keeps all), and
                * a unit text shows after it (res_num_unit; JSON the number alone) */
    RES_STR,   /* a string */
    RES_REC,   /* ordered key -> value */
    RES_LIST,  /* values in order */
    RES_TABLE, /* columns and rows of typed cells */
    RES_POLY,  /* polynomial coefficients, highest power first, in a variable */
    RES_ROOTS, /* complex roots (pairs adjacent): JSON [{re,im}], text factors (s+a)... */
    RES_ZPK,   /* gain, zeros, poles: text only, "K (s+a).../(s+b)..." */
    RES_SERIES /* one column of a spool (res_spool_col): JSON an array of numbers (null
                * for NAN); text shows nothing of it (a field of it is RES_F_JSON) */
};

/* Field flags of a record. */
#define RES_F_TEXT 1 /* only the text sink shows it */
#define RES_F_JSON 2 /* only JSON (and CSV) carry it */
#define RES_F_CSV 4  /* only CSV carries it (a table that export writes, text and JSON not) */
#define RES_F_RAW 8  /* a string the text sink writes as it is, not wrapped (a text plot) */

/* Column kinds, formats and flags of a table. */
enum res_ckind { RES_C_STR, RES_C_NUM, RES_C_CPLX /* re, im under key and key2 */,
                 RES_C_INT /* a number that is whole (a level, a count): a JSON integer */ };
enum res_fmt { RES_FMT_SIG, /* sig significant figures */
               RES_FMT_PCT1 /* signed, one decimal: +14.5 */ };
#define RES_COL_JSON 1  /* not in text (JSON and CSV only) */
#define RES_COL_GROUP 2 /* grouping column: a row with it present starts a group */
#define RES_COL_HEAD 4  /* grouped JSON: part of the group's head object */
#define RES_COL_REST 8  /* grouped JSON: part of each of the group's other objects */
#define RES_COL_WRAP 16 /* text: the last column, a string, wraps at spaces to fit the width
                         * (continuation lines under it) rather than being left out */

struct res_col {
    char *key;      /* JSON key (CSV header) */
    char *key2;     /* complex columns: the imaginary part's key */
    char *head;     /* text header */
    char *unit;     /* unit ("rad/s") or NULL: text header "head unit", CSV "key [unit]" */
    enum res_ckind kind;
    enum res_fmt fmt;
    int sig;        /* significant figures of text (RES_FMT_SIG) */
    int right;      /* 1: right-aligned in text */
    int prio;       /* 0: always shown; larger numbers are dropped first when too wide */
    int flags;      /* RES_COL_* */
    int tpos;       /* place in text and CSV (columns sort by it; JSON keeps the order of
                     * adding): 2 * index unless res_col_after moved it */
};

enum res_cell_kind { RES_CELL_MISSING, RES_CELL_NULL, RES_CELL_NUM, RES_CELL_STR,
                     RES_CELL_CPLX };
struct res_cell {
    enum res_cell_kind kind;
    double x, y;   /* number; complex re, im */
    char *s;       /* string (allocated) */
};

struct res_spool;
struct res_table {
    int ncol, nrow, cap;
    struct res_spool *spool; /* not NULL: the rows are the spool's (res_table_spool), no
                              * cells; CSV writes them, text and JSON have none */
    struct res_col *col;   /* ncol columns */
    struct res_cell *cell; /* nrow * ncol cells, row-major */
    char *head_key;        /* grouped JSON: key of the head object ("full") */
    char *rest_key;        /* grouped JSON: key of the array of the others ("approx") */
    char *note_label;      /* not NULL: text shows rows as "LABEL: c0 (c1)" lines */
    int rlead;             /* a spool of roots (res_table_spool_roots): plain columns first */
    int nroot;             /* its roots, 4 spool columns each (0: not one) */
    int *rset;             /* nroot: the set (a model) of each root */
    unsigned char *rcols;  /* nroot: 1 where the root has CSV columns */
};

struct res;
struct res_field {
    char *key;   /* JSON key */
    char *label; /* text label, NULL: the value shows without a label */
    int flags;   /* RES_F_* */
    struct res *v;
};

struct res {
    enum res_kind kind;
    int failed;           /* an allocation under this node failed */
    long long i;          /* RES_INT, RES_BOOL */
    double x;             /* RES_NUM; RES_ZPK gain */
    int sig;              /* RES_NUM, RES_POLY, RES_ROOTS, RES_ZPK significant figures */
    char *s;              /* RES_STR; RES_POLY/ROOTS/ZPK variable ("s", "s'"); RES_NUM
                           * its unit or NULL */
    /* RES_REC */
    char *title;          /* text heading line (NULL: none) */
    int title_whole;      /* 1: the title stays one line however long (res_title_whole) */
    char **caption;       /* text legend lines under the title (ncaption) */
    int ncaption;
    char **note;          /* messages: text lines after the fields, JSON "notes" */
    int nnote;
    struct res_field *field;
    int nfield, capf;
    /* RES_LIST */
    struct res **item;
    int nitem, capi;
    /* RES_TABLE */
    struct res_table *t;
    /* RES_POLY: n+1 coefficients; RES_ROOTS: n roots; RES_ZPK: c = zeros (nz), r = poles */
    double *c;
    double complex *r, *z;
    int n, nz;
    /* RES_SERIES: column scol of spool */
    struct res_spool *spool;
    int scol;
};

struct res *res_null(void);
struct res *res_bool(int b);
struct res *res_int(long long i);
struct res *res_num(double x, int sig);
/* A number with its unit ("m/s"; NULL: none): text "VALUE UNIT", JSON the number. */
struct res *res_num_unit(double x, int sig, const char *unit);
struct res *res_str(const char *s);
struct res *res_rec(void);
struct res *res_list(void);
struct res *res_poly(const double *c, int n, const char *var, int sig);
struct res *res_roots(const double complex *r, int n, const char *var, int sig);
struct res *res_zpk(double gain, const double complex *z, int nz, const double complex *p,
                    int np, const char *var, int sig);
void res_free(struct res *r);
/* Whether an allocation anywhere in the tree failed (the result is incomplete). */
int res_failed(const struct res *r);
/* A string node of sb's text, or NULL when sb was cut short for lack of memory (res_add and
 * res_push then mark their record or list failed). */
struct res *res_sbstr(const struct strbuf *sb);
/* Marks r failed when sb, whose text goes into r's title, caption or a note, was cut short. */
void res_sbcheck(struct res *r, const struct strbuf *sb);
/* Marks r failed: something it should carry was lost for lack of memory. */
void res_set_failed(struct res *r);

/* Record: a field key (label for text, flags RES_F_*), taking v over; returns v. */
struct res *res_add(struct res *rec, const char *key, const char *label, int flags,
                    struct res *v);
/* Record: the title is one line, not wrapped at the width (a line the screen shows on its
 * status line, such as load's "loaded NAME from FILE: models ..."). */
void res_title_whole(struct res *rec);
/* Record: the title, a caption line, a note (printf-style; one line each). */
void res_title(struct res *rec, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void res_caption(struct res *rec, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void res_note(struct res *rec, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Record: the title, or a caption line, laid out from the record's own fields: tpl is
 * literal text in which {PATH} stands for the value of the field PATH (a key, or keys of
 * nested records joined by '.': {controls.dE_deg}; a number indexes a list:
 * {modes.0.re}) as the text sink shows a field (a
 * number to its figures, with its unit); {PATH:SIG} shows a number to SIG figures instead;
 * {PATH<FLOOR} (or {PATH:SIG<FLOOR}) shows "< FLOOR" for a number whose magnitude is
 * below FLOOR. The fields (RES_F_JSON ones included) must be added before; a path that
 * names none shows "?". The handler chooses the words, the result formats the values, so
 * text shows what JSON carries. */
void res_title_fields(struct res *rec, const char *tpl);
void res_caption_fields(struct res *rec, const char *tpl);
/* List: appends v (taken over); returns v. */
struct res *res_push(struct res *list, struct res *v);
/* The value of a record's field, or NULL. */
struct res *res_get(const struct res *rec, const char *key);

/* A new empty table node. */
struct res *res_table(void);
/* Adds a column (strings copied); returns its index or -1. */
int res_col(struct res *tab, const char *key, const char *key2, const char *head,
            const char *unit, enum res_ckind kind, int sig, int prio, int flags);
/* Column j right-aligned in text (a column that failed to be added, j < 0: nothing). */
void res_col_right(struct res *tab, int j);
/* The format of column j (RES_FMT_PCT1 for percentages). */
void res_col_fmt(struct res *tab, int j, enum res_fmt fmt);
/* Text and CSV show column j right after column after (JSON keeps the order of adding). */
void res_col_after(struct res *tab, int j, int after);
/* Starts a new row (all cells missing); returns its index or -1. */
int res_row(struct res *tab);
/* Sets a cell of the last row: a number (NAN: null), a string, a complex number, null. */
void res_set_num(struct res *tab, int j, double x);
void res_set_str(struct res *tab, int j, const char *s);
void res_set_cplx(struct res *tab, int j, double re, double im);
void res_set_null(struct res *tab, int j);
/* Grouped JSON (rows grouped by the RES_COL_GROUP column): head and rest keys. */
void res_group(struct res *tab, const char *head_key, const char *rest_key);
/* Text shows the rows as note lines "LABEL: c0 (c1)". */
void res_as_notes(struct res *tab, const char *label);

/* Writes text to stream st of o wrapped at width columns (0: 80) as the text sink wraps its
 * captions: breaks at spaces, continuation lines after cont spaces, a word longer than a
 * line whole. Out of memory it writes the text unwrapped (and marks o->oom). */
void res_wrap_text(struct out *o, enum out_stream st, const char *text, int cont, int width);

/* Renders r as text to o at width columns (0: 80). Returns 0, or -1 when out of memory: what
 * it wrote is then cut short, so a caller renders into a memory sink and writes that whole
 * or not at all (cmd_result_ready: never a table with a row or a cell left out). */
int res_text(const struct res *r, struct out *o, int width);
/* Renders r into the JSON object dst (a record's fields) or returns its JSON value. */
json_t *res_json(const struct res *r);
/* Adds a record's fields (and notes) to the JSON object dst. Returns 0, or -1 (also when
 * out of memory: a value that could not be built or added, never a field left out). */
int res_json_into(const struct res *r, json_t *dst);

/* The tables of r in order (depth first), with the "model" string of the record holding
 * each (or NULL); returns how many (at most max). */
int res_tables(const struct res *r, const struct res **tab, const char **name, int max);
/* One table as CSV (RFC 4180): a header row of the JSON keys ("key [unit]"), then the rows
 * (a grouping column repeats its value on every row of its group), appended to sb. */
void res_csv_table(const struct res *tab, struct strbuf *sb);
/* A result without tables as CSV "key,value" rows of its flattened JSON ("num[0]",
 * "zeros[1].im"), appended to sb. Returns 0 or -1 when out of memory. */
int res_csv_flat(const struct res *r, struct strbuf *sb);
/* The note lines of r and of every record under it (text "LABEL: c0 (c1)" of note tables
 * too), each appended to sb as prefix + line + "\n". */
void res_notes_text(const struct res *r, const char *prefix, struct strbuf *sb);
/* JSON string of s, always valid UTF-8 (bytes that are not become U+FFFD); null for NULL. */
json_t *res_jstr(const char *s);

/* ---- spools: rows of numbers in a temporary file -------------------------------------
 * A result too large to hold (a sweep's every point) keeps its rows in a spool: a
 * temporary file in fs_tmpdir() ($TMPDIR or /tmp), removed as soon as it is open (so it
 * goes with the process, whatever happens, and no name is ever left behind), that the
 * command writes row by row as they are computed, in blocks (each block's columns one
 * after the other, so that one column reads back in large pieces), and that the sinks read
 * back a block at a time: memory holds one block, whatever the number of rows. A spool is
 * shared by the nodes that show it (counted references). */

/* A new empty spool of ncol numbers a row, one reference; NULL with errno. */
struct res_spool *res_spool_new(int ncol);
/* Appends a row of ncol numbers. 0, or -1 with errno (the disk full: ENOSPC). */
int res_spool_add(struct res_spool *s, const double *row);
/* Rows added so far. */
long res_spool_rows(const struct res_spool *s);
/* Drops a reference (NULL: nothing); the last one closes the file. */
void res_spool_unref(struct res_spool *s);
/* A RES_SERIES node of column j of s (a reference taken), or NULL. */
struct res *res_spool_col(struct res_spool *s, int j);
/* Table tab's rows are those of s (its columns, added before, one per number of a row:
 * RES_C_NUM); a reference taken. Returns 0, or -1 (tab has rows, or columns that do not
 * match). */
int res_table_spool(struct res *tab, struct res_spool *s);
#define RES_MAX_ROOTS 1024 /* roots of a spool of roots at most (a sweep's branches: fewer) */
/* A spool of roots: rows of lead plain numbers, then nroot roots of 4 numbers each (re,
 * im, zeta, wn), set[r] the set (a model) root r belongs to. res_root_pairs marks in
 * later[] (nroot) the roots of such a row that are the second member of a conjugate pair:
 * each root in turn with im != 0 and not yet paired takes the first later root of its set,
 * not yet paired, with the same re and im negated. */
void res_root_pairs(const double *row, int lead, int nroot, const int *set,
                    unsigned char *later);
/* Table tab's rows are those of the spool of roots s (as res_table_spool), its CSV
 * written with each complex pair once: a root its row's res_root_pairs marks later is
 * written as empty fields, the first of the pair with |im| (sigma, omega >= 0, zeta, wn);
 * a root with cols[r] == 0 has no columns at all (the caller's choice: one that is the
 * later of a pair, or undefined, in every row). tab's columns (added before): lead, then 4
 * for each root with cols. Returns 0, or -1 (tab failed: rows, columns that do not match,
 * out of memory). */
int res_table_spool_roots(struct res *tab, struct res_spool *s, int lead, int nroot,
                          const int *set, const unsigned char *cols);
/* Whether r holds a spool anywhere (its JSON is then written by res_json_stream). */
int res_streams(const struct res *r);

/* Where a streamed sink writes: n bytes at p; 0, or -1 to stop (the writer's error). */
typedef int (*res_write_fn)(void *arg, const char *p, size_t n);
/* The JSON line of cmd_result_json ({"cmd": cmd, fields..., "notes"}, then a newline)
 * written through w in pieces of at most about 64 KB: a spool's columns are read back
 * block by block, every other value is built and dumped as res_json does, so the line is
 * byte for byte the one json_dumps (JSON_COMPACT, JSON_REAL_PRECISION(10)) gives for the
 * same tree. Returns 0, or -1 when out of memory, when a spool could not be read (errno
 * EIO) or when w failed: what was written is then cut short. */
int res_json_stream(const char *cmd, const struct res *r, res_write_fn w, void *arg);
/* res_csv_table through w in pieces (a spooled table's rows read back block by block).
 * Returns 0 or -1 as res_json_stream. */
int res_csv_table_stream(const struct res *tab, res_write_fn w, void *arg);

#endif
