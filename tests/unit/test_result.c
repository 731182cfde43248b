/* test_result.c - src/io/result: one result tree through the text, JSON and CSV sinks
 * (significant figures, alignment, columns left out by priority at a narrow width and kept
 * at a wide one, wrapping, grouped JSON, notes in every sink, CSV quoting and units;
 * numbers with units, a title and captions laid out from a record's own fields). */
#include "io/numfmt.h"
#include "io/out.h"
#include "io/result.h"
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A result like compare's: a title, a grouped table (mode, model, root, zeta, an optional
 * wide column), a note table and a note. */
static struct res *sample(void)
{
    struct res *r = res_rec();
    res_title(r, "veh: lat against its approximations");
    res_add(r, "model", NULL, RES_F_JSON, res_str("lat"));
    struct res *t = res_add(r, "rows", NULL, 0, res_table());
    res_group(t, "full", "approx");
    int cm = res_col(t, "mode", NULL, "mode", NULL, RES_C_STR, 0, 0, RES_COL_GROUP);
    int cr = res_col(t, "re", "im", "root", "1/s", RES_C_CPLX, 4, 0,
                     RES_COL_HEAD | RES_COL_REST);
    int cz = res_col(t, "zeta", NULL, "zeta", NULL, RES_C_NUM, 3, 0,
                     RES_COL_HEAD | RES_COL_REST);
    int cw = res_col(t, "wide", NULL, "a very wide optional column", "rad/s", RES_C_NUM, 4, 5,
                     RES_COL_REST);
    int cn = res_col(t, "model", NULL, "model", NULL, RES_C_STR, 0, 0, RES_COL_REST);
    res_col_after(t, cn, cm);
    int cp = res_col(t, "err_pct", NULL, "err%", NULL, RES_C_NUM, 0, 0, RES_COL_REST);
    res_col_fmt(t, cp, RES_FMT_PCT1);
    res_row(t);
    res_set_str(t, cm, "dutch_roll");
    res_set_str(t, cn, "lat");
    res_set_cplx(t, cr, -0.11597714, 1.3897384);
    res_set_num(t, cz, 0.083163415);
    res_row(t);
    res_set_str(t, cn, "dr, \"2nd\"");
    res_set_cplx(t, cr, -0.1323, 1.3785879);
    res_set_num(t, cz, NAN);
    res_set_num(t, cw, 1.2345678);
    res_set_num(t, cp, 14.868);
    struct res *na = res_add(r, "not_available", NULL, 0, res_table());
    res_as_notes(na, "not available");
    res_col(na, "model", NULL, "model", NULL, RES_C_STR, 0, 0, 0);
    res_col(na, "why", NULL, "why", NULL, RES_C_STR, 0, 0, 0);
    res_row(na);
    res_set_str(na, 0, "lanchester");
    res_set_str(na, 1, "it needs CL0 and CD0");
    res_note(r, "a note that is long enough to be wrapped at a narrow width of forty columns");
    ck_assert(!res_failed(r));
    return r;
}

/* The text of r at width columns (allocated). */
static char *text_of(const struct res *r, int width)
{
    struct out o;
    struct out_buffer b;
    out_init_buffer(&o, &b, 0);
    res_text(r, &o, width);
    char *s = strdup(b.data ? b.data : "");
    out_buffer_free(&b);
    return s;
}

/* The longest line of s in characters (UTF-8 code points). */
static int longest(const char *s)
{
    int m = 0, w = 0;
    for (; *s; s++) {
        if (*s == '\n') {
            w = 0;
            continue;
        }
        if (((unsigned char)*s & 0xC0) != 0x80 && ++w > m)
            m = w;
    }
    return m;
}

START_TEST(text_sink)
{
    struct res *r = sample();
    char *wide = text_of(r, 132);
    ck_assert_str_eq(wide,
                     "veh: lat against its approximations\n"
                     "  mode        model                  root    zeta  a very wide "
                     "optional column rad/s   err%\n"
                     "  dutch_roll  lat          -0.116 ± 1.39j  0.0832\n"
                     "              dr, \"2nd\"  -0.1323 ± 1.379j       -              "
                     "                1.235  +14.9\n"
                     "  not available: lanchester (it needs CL0 and CD0)\n"
                     "  a note that is long enough to be wrapped at a narrow width of forty "
                     "columns\n");
    char *narrow = text_of(r, 60);
    ck_assert_msg(longest(narrow) <= 60, "%s", narrow);
    ck_assert_ptr_null(strstr(narrow, "a very wide optional column  ")); /* left out */
    ck_assert_ptr_nonnull(strstr(narrow, "(left out at 60 columns: a very wide optional "));
    ck_assert_ptr_nonnull(strstr(narrow, "+14.9")); /* priority 0 stays */
    char *n40 = text_of(r, 40);
    ck_assert_ptr_nonnull(strstr(n40, "  a note that is long enough to be\n    wrapped"));
    free(wide);
    free(narrow);
    free(n40);
    res_free(r);
}
END_TEST

START_TEST(json_sink)
{
    struct res *r = sample();
    json_t *j = res_json(r);
    char *s = json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(10));
    ck_assert_str_eq(s, "{\"model\":\"lat\",\"rows\":[{\"mode\":\"dutch_roll\",\"full\":{\"re\":"
                        "-0.11597714,\"im\":1.3897384,\"zeta\":0.083163415},\"approx\":[{\"re\":"
                        "-0.1323,\"im\":1.3785879,\"zeta\":null,\"wide\":1.2345678,\"model\":"
                        "\"dr, \\\"2nd\\\"\",\"err_pct\":14.868}]}],\"not_available\":[{"
                        "\"model\":\"lanchester\",\"why\":\"it needs CL0 and CD0\"}],\"notes\":"
                        "[\"a note that is long enough to be wrapped at a narrow width of "
                        "forty columns\"]}");
    free(s);
    json_decref(j);
    res_free(r);
}
END_TEST

START_TEST(csv_sink)
{
    struct res *r = sample();
    const struct res *tab[4];
    const char *name[4];
    ck_assert_int_eq(res_tables(r, tab, name, 4), 1); /* note tables are comments */
    ck_assert_str_eq(name[0], "lat");
    struct strbuf sb = {0};
    res_csv_table(tab[0], &sb);
    ck_assert_str_eq(sb_str(&sb),
                     "mode,model,re [1/s],im [1/s],zeta,wide [rad/s],err_pct\n"
                     "dutch_roll,lat,-0.11597714,1.3897384,0.083163415,,\n"
                     "dutch_roll,\"dr, \"\"2nd\"\"\",-0.1323,1.3785879,,1.2345678,14.868\n");
    sb_free(&sb);
    res_notes_text(r, "# ", &sb);
    ck_assert_str_eq(sb_str(&sb), "# not available: lanchester (it needs CL0 and CD0)\n"
                                  "# a note that is long enough to be wrapped at a narrow "
                                  "width of forty columns\n");
    sb_free(&sb);
    res_free(r);
}
END_TEST

/* A record of scalars, a polynomial and factored roots: labels line up, tf's forms. */
START_TEST(record_fields)
{
    struct res *r = res_rec();
    double num[] = {-2, 0, 1.5}, den[] = {1, 0.5, 0.25, 0};
    double complex z[] = {-0.5 + 0.8 * I, -0.5 - 0.8 * I}, p[] = {0, -2};
    res_add(r, "G", "G(s) =", RES_F_TEXT, res_zpk(-2, z, 2, p, 2, "s", 3));
    res_add(r, "num", "numerator", 0, res_poly(num, 2, "s", 4));
    res_add(r, "den", "den", 0, res_poly(den, 3, "s", 4));
    res_add(r, "zeros", NULL, RES_F_JSON, res_roots(z, 2, "s", 4));
    res_add(r, "n", "count", 0, res_int(3));
    res_add(r, "x", "missing", 0, res_num(NAN, 3));
    res_add(r, "b", NULL, RES_F_JSON, res_bool(1));
    char *t = text_of(r, 80);
    ck_assert_str_eq(t, "  G(s) =     -2 [(s+0.5)^2+0.8^2] / s(s+2)\n"
                        "  numerator: -2 s^2 + 1.5\n"
                        "  den:       s^3 + 0.5 s^2 + 0.25 s\n"
                        "  count:     3\n"
                        "  missing:   -\n");
    free(t);
    json_t *j = res_json(r);
    char *s = json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(10));
    ck_assert_str_eq(s, "{\"num\":[-2.0,0.0,1.5],\"den\":[1.0,0.5,0.25,0.0],\"zeros\":[{\"re\":"
                        "-0.5,\"im\":0.8},{\"re\":-0.5,\"im\":-0.8}],\"n\":3,\"x\":null,"
                        "\"b\":true}");
    free(s);
    json_decref(j);
    struct strbuf sb = {0};
    ck_assert_int_eq(res_csv_flat(r, &sb), 0);
    ck_assert_str_eq(sb_str(&sb), "key,value\nnum[0],-2\nnum[1],0\nnum[2],1.5\nden[0],1\n"
                                  "den[1],0.5\nden[2],0.25\nden[3],0\nzeros[0].re,-0.5\n"
                                  "zeros[0].im,0.8\nzeros[1].re,-0.5\nzeros[1].im,-0.8\nn,3\n"
                                  "x,\nb,true\n");
    sb_free(&sb);
    res_free(r);
}
END_TEST

/* A long factored form wraps between factors, never inside one. */
START_TEST(wrap_factors)
{
    double complex p[] = {-0.1826, -0.05425 + 0.6765 * I, -0.05425 - 0.6765 * I, -0.8952,
                          -0.3463, -0.05213 + 0.6764 * I, -0.05213 - 0.6764 * I};
    struct res *r = res_rec();
    res_add(r, "G", "G(s) =", 0, res_zpk(1, p, 7, p, 7, "s", 4));
    char *t = text_of(r, 60);
    ck_assert_msg(longest(t) <= 60, "%s", t);
    ck_assert_ptr_nonnull(strstr(t, "(s+0.8952)"));
    ck_assert_ptr_nonnull(strstr(t, "[(s+0.05425)^2+0.6765^2]"));
    ck_assert_ptr_nonnull(strstr(t, "\n         ")); /* continued under the value */
    free(t);
    res_free(r);
}
END_TEST

/* Adding to a NULL parent or a NULL value is safe and marks the failure. */
START_TEST(null_safety)
{
    struct res *r = res_rec();
    ck_assert_ptr_null(res_add(r, "a", NULL, 0, NULL));
    ck_assert(res_failed(r));
    ck_assert_ptr_null(res_add(NULL, "a", NULL, 0, res_int(1)));
    ck_assert_ptr_null(res_push(NULL, res_int(1)));
    ck_assert(res_failed(NULL));
    res_free(r);
    res_free(NULL);
}
END_TEST

/* res_num_unit and res_title_fields, res_caption_fields: the values of the record's fields
 * (nested paths, list items by index, RES_F_JSON ones too) as text shows them, with their
 * units; a number to other figures ({x:2}); "< FLOOR" below the floor and the value at it;
 * a path that names no field "?"; the JSON the same numbers, without units. */
START_TEST(lines_of_fields)
{
    struct res *r = res_rec();
    res_add(r, "vehicle", NULL, RES_F_JSON, res_str("coef6"));
    res_add(r, "V", NULL, RES_F_JSON, res_num_unit(100, 6, "m/s"));
    res_add(r, "residual", NULL, RES_F_JSON, res_num(4.27e-14, 6));
    res_add(r, "coupling", NULL, RES_F_JSON, res_num(0.0123456, 6));
    res_add(r, "iterations", NULL, RES_F_JSON, res_int(8));
    struct res *ct = res_add(r, "controls", NULL, RES_F_JSON, res_rec());
    res_add(ct, "dE_deg", NULL, 0, res_num_unit(-4.736310381, 6, "deg"));
    res_add(r, "gone", NULL, RES_F_JSON, res_num_unit(NAN, 6, "m"));
    res_add(r, "mach", "Mach", 0, res_num_unit(0.45, 4, NULL));
    struct res *ls = res_add(r, "modes", NULL, RES_F_JSON, res_list());
    res_add(res_push(ls, res_rec()), "re", NULL, 0, res_num(-1.5, 4));
    res_add(res_push(ls, res_rec()), "re", NULL, 0, res_num(-0.25, 4));
    res_title_fields(r, "{vehicle}: at V = {V} ({iterations} iterations, residual "
                        "{residual:2<1e-10})");
    res_caption_fields(r, "dE {controls.dE_deg}, coupling {coupling:2<1e-9}, "
                          "{coupling:3<0.0123456}, {nope}, {gone}, {modes.1.re} {modes.0.re} "
                          "{modes.2.re} {modes.x.re} {unclosed");
    ck_assert(!res_failed(r));
    char *t = text_of(r, 200);
    ck_assert_str_eq(t, "coef6: at V = 100 m/s (8 iterations, residual < 1e-10)\n"
                        "  dE -4.73631 deg, coupling 0.012, 0.0123, ?, -, -0.25 -1.5 ? ? "
                        "{unclosed\n"
                        "  Mach: 0.45\n");
    free(t);
    json_t *j = res_json(r);
    ck_assert(json_real_value(json_object_get(j, "V")) == 100);
    ck_assert(json_is_null(json_object_get(j, "gone")));
    json_decref(j);
    res_free(r);
}
END_TEST

/* CSV numbers are exactly printf's "%.10g" (the fast conversion of result.c and its
 * fallbacks): every magnitude from 1e-7 to 1e12, random mantissas, exact ties and
 * round-ups to the next power of ten, both signs, integers. */
START_TEST(csv_numbers_as_printf)
{
    struct res *t = res_table();
    res_col(t, "x", NULL, "x", NULL, RES_C_NUM, 10, 0, 0);
    static double xs[60000];
    int n = 0;
    unsigned long long s = 88172645463325252ULL;
    for (int e = -7; e <= 12; e++)
        for (int k = 0; k < 2500; k++) {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            double mant = 1 + (double)(s >> 11) / 9007199254740992.0 * 9;
            xs[n++] = (k & 1 ? -1 : 1) * mant * pow(10, e);
        }
    static const double edge[] = {0.5, 1.25, 2.5e-4, 9999999999.5, 9999999999.4, 0.99999999995,
                                  0.999999999949, 1e-4, 1e10, 123456789, 1234567890, 0.1, 0.3,
                                  1.0000000005, 1.0000000015, 100, 3e9, -0.000123456789012, 0.0, -0.0};
    for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++)
        xs[n++] = edge[i];
    for (int i = 0; i < n; i++) {
        res_row(t);
        res_set_num(t, 0, xs[i]);
    }
    struct strbuf sb = {0};
    res_csv_table(t, &sb);
    const char *p = strchr(sb_str(&sb), '\n') + 1;
    for (int i = 0; i < n; i++) {
        char want[64];
        snprintf(want, sizeof want, "%.10g", xs[i]);
        size_t len = strcspn(p, "\n");
        ck_assert_msg(strlen(want) == len && strncmp(p, want, len) == 0, "%.17g: '%.*s', not '%s'",
                      xs[i], (int)len, p, want);
        p += len + 1;
    }
    sb_free(&sb);
    res_free(t);
}
END_TEST

/* ---- spools: a table's rows in a temporary file -------------------------------------- */

/* The object cmd_result_json makes (src/cmd/cmd.c): {"cmd": name} and the fields. */
static json_t *cmd_like_json(const char *name, const struct res *r)
{
    json_t *j = json_object();
    json_object_set_new(j, "cmd", json_string(name));
    ck_assert_int_eq(res_json_into(r, j), 0);
    return j;
}

/* The numbers of row i, column j of the spool tests: every magnitude, signs, whole numbers,
 * exponents both ways, a NAN now and then. */
static double spool_x(int i, int j)
{
    static const double special[] = {0.0, -0.0, 1.0, -3.0, 1e-5, 1.5e-7, 1e20, -2.5e15,
                                     123456789012.0, 0.1, 1e-300, 7e300};
    if ((i + j) % 97 == 13)
        return NAN;
    if (i < 12)
        return special[(i + j) % 12];
    return (i % 2 ? -1 : 1) * pow(10.0, (i * 7 + j * 3) % 41 - 20) * (1 + 1e-3 * (i % 1000));
}

/* Collects what a streamed sink writes, counting the pieces. */
struct collect {
    struct strbuf sb;
    int pieces;
    size_t largest;
};

static int collect_piece(void *arg, const char *p, size_t n)
{
    struct collect *c = arg;
    sb_append(&c->sb, p, n);
    c->pieces++;
    if (n > c->largest)
        c->largest = n;
    return 0;
}

/* A record like a sweep's: fields before and after, a list of records holding columns of
 * the spool, the same numbers in the tree (RES_POLY: an array) for the JSON it must equal;
 * and a CSV table of the spool's rows and its twin with cells. */
static void spool_pair(int nrow, struct res **streamed, struct res **tree,
                       struct res **ctab, struct res **ttab)
{
    enum { NC = 3 };
    struct res_spool *sp = res_spool_new(NC);
    ck_assert_ptr_nonnull(sp);
    double *col[NC];
    for (int j = 0; j < NC; j++)
        col[j] = malloc(sizeof(double) * (size_t)nrow);
    for (int i = 0; i < nrow; i++) {
        double row[NC];
        for (int j = 0; j < NC; j++)
            row[j] = col[j][i] = spool_x(i, j);
        ck_assert_int_eq(res_spool_add(sp, row), 0);
    }
    ck_assert_int_eq((int)res_spool_rows(sp), nrow);
    for (int t = 0; t < 2; t++) {
        struct res *r = res_rec();
        res_title(r, "text only");
        res_add(r, "param", NULL, RES_F_JSON, res_str("Nr"));
        res_add(r, "values", NULL, RES_F_JSON,
                t ? res_poly(col[0], nrow - 1, "s", 6) : res_spool_col(sp, 0));
        struct res *bl = res_add(r, "branches", NULL, RES_F_JSON, res_list());
        for (int j = 1; j < NC; j++) {
            struct res *o = res_push(bl, res_rec());
            res_add(o, "mode", NULL, 0, res_str("dutch_roll"));
            res_add(o, "re", NULL, 0,
                    t ? res_poly(col[j], nrow - 1, "s", 6) : res_spool_col(sp, j));
        }
        res_add(r, "events", NULL, RES_F_JSON, res_list());
        res_add(r, "shown", NULL, RES_F_TEXT, res_str("text only"));
        res_note(r, "a note");
        struct res *tab = res_table();
        res_col(tab, "Nr", NULL, "Nr", "1/s", RES_C_NUM, 10, 0, 0);
        res_col(tab, "lat.dutch_roll.re", NULL, "re", "1/s", RES_C_NUM, 10, 0, 0);
        res_col(tab, "lat.dutch_roll.im", NULL, "im", "rad/s", RES_C_NUM, 10, 0, 0);
        if (t)
            for (int i = 0; i < nrow; i++) {
                res_row(tab);
                for (int j = 0; j < NC; j++)
                    res_set_num(tab, j, col[j][i]);
            }
        else
            ck_assert_int_eq(res_table_spool(tab, sp), 0);
        res_add(r, "series", NULL, RES_F_CSV, tab);
        ck_assert(!res_failed(r));
        *(t ? tree : streamed) = r;
        *(t ? ttab : ctab) = tab;
    }
    res_spool_unref(sp); /* the nodes hold it */
    for (int j = 0; j < NC; j++)
        free(col[j]);
}

/* The CSV rows text (nrow rows of nc numbers from spool_x): each field the shortest text
 * that reads back as the number, bit for bit (io/numfmt.h), empty for NAN. */
static void check_spooled_rows(const char *text, int nrow, int nc)
{
    const char *p = text;
    for (int i = 0; i < nrow; i++)
        for (int j = 0; j < nc; j++) {
            double want = spool_x(i, j);
            size_t n = strcspn(p, ",\n");
            char buf[64], fmt[NUMFMT_MAX];
            ck_assert_uint_lt(n, sizeof buf);
            memcpy(buf, p, n);
            buf[n] = 0;
            if (isnan(want)) {
                ck_assert_str_eq(buf, "");
            } else {
                numfmt_shortest(fmt, want);
                ck_assert_msg(strcmp(buf, fmt) == 0, "row %d col %d: '%s', want '%s'", i, j,
                              buf, fmt);
                double got = strtod(buf, NULL);
                ck_assert(memcmp(&got, &want, sizeof got) == 0);
            }
            ck_assert_int_eq(p[n], j == nc - 1 ? '\n' : ',');
            p += n + 1;
        }
    ck_assert_int_eq(*p, 0);
}

/* A spool of roots (res_table_spool_roots): a pair once, in its first root's columns with
 * |im|, the other's fields empty; a root without columns left out; pairs only within a
 * set, only of exact conjugates, each root in one pair (a double pair: two pairs). */
START_TEST(spool_roots_pair_once)
{
    enum { NR = 6, NC = 1 + 4 * NR };
    /* roots 0..3 of set 0, 4..5 of set 1 */
    static const int set[NR] = {0, 0, 0, 0, 1, 1};
    static const double rows[4][NC] = {
        /* 0 and 1 a pair (1 has im > 0: 0 written with |im|), 2 and 3 real; 4 and 5 a pair */
        {0.5, -1, -2, 1, 0.4, -1, 2, 1, 0.4, -3, 0, 1, 3, -4, 0, 1, 4,
         -0.25, 1.5, 0.1, 1.6, -0.25, -1.5, 0.1, 1.6},
        /* a double pair: 0-1 and 2-3 (the same roots twice); 4 and 5 real, one NAN */
        {1, -1, 2, 0.4, 2.2, -1, -2, 0.4, 2.2, -1, 2, 0.4, 2.2, -1, -2, 0.4, 2.2,
         -0.5, 0, 1, 0.5, NAN, NAN, NAN, NAN},
        /* not conjugates: im equal (1, 3), re different (0, 2): no pair */
        {1.5, -1, 2, 0.4, 2.2, -1.1, -2, 0.4, 2.2, -1, 2, 0.4, 2.2, -1, 2, 0.4, 2.2,
         -0.5, 0, 1, 0.5, -0.25, 0, 1, 0.25},
        /* a pair across the sets (2 of set 0, 4 of set 1) is none */
        {2, -3, 0, 1, 3, -4, 0, 1, 4, -1, 1, 0.7, 1.4, -2, 0, 1, 2,
         -1, -1, 0.7, 1.4, -5, 0, 1, 5}};
    unsigned char later[NR];
    res_root_pairs(rows[0], 1, NR, set, later);
    ck_assert(!later[0] && later[1] && !later[2] && !later[3] && !later[4] && later[5]);
    res_root_pairs(rows[1], 1, NR, set, later);
    ck_assert(!later[0] && later[1] && !later[2] && later[3] && !later[4] && !later[5]);
    res_root_pairs(rows[2], 1, NR, set, later);
    for (int r = 0; r < NR; r++)
        ck_assert(!later[r]);
    res_root_pairs(rows[3], 1, NR, set, later);
    for (int r = 0; r < NR; r++)
        ck_assert(!later[r]);
    struct res_spool *sp = res_spool_new(NC);
    ck_assert_ptr_nonnull(sp);
    for (int i = 0; i < 4; i++)
        ck_assert_int_eq(res_spool_add(sp, rows[i]), 0);
    /* root 5 without columns */
    static const unsigned char cols[NR] = {1, 1, 1, 1, 1, 0};
    struct res *tab = res_table();
    res_col(tab, "v", NULL, "v", NULL, RES_C_NUM, 10, 0, 0);
    for (int r = 0; r < NR - 1; r++)
        for (int q = 0; q < 4; q++) {
            char key[16];
            snprintf(key, sizeof key, "r%d.%d", r, q);
            res_col(tab, key, NULL, key, NULL, RES_C_NUM, 10, 0, 0);
        }
    ck_assert_int_eq(res_table_spool_roots(tab, sp, 1, NR, set, cols), 0);
    struct strbuf sb = {0};
    res_csv_table(tab, &sb);
    const char *body = strchr(sb_str(&sb), '\n') + 1;
    ck_assert_str_eq(body, "0.5,-1,2,1,0.4,,,,,-3,0,1,3,-4,0,1,4,-0.25,1.5,0.1,1.6\n"
                           "1,-1,2,0.4,2.2,,,,,-1,2,0.4,2.2,,,,,-0.5,0,1,0.5\n"
                           "1.5,-1,2,0.4,2.2,-1.1,2,0.4,2.2,-1,2,0.4,2.2,-1,2,0.4,2.2,"
                           "-0.5,0,1,0.5\n"
                           "2,-3,0,1,3,-4,0,1,4,-1,1,0.7,1.4,-2,0,1,2,-1,1,0.7,1.4\n");
    sb_free(&sb);
    /* columns that do not match: refused */
    struct res *bad = res_table();
    res_col(bad, "v", NULL, "v", NULL, RES_C_NUM, 10, 0, 0);
    ck_assert_int_eq(res_table_spool_roots(bad, sp, 1, NR, set, cols), -1);
    ck_assert(res_failed(bad));
    res_free(bad);
    res_free(tab);
    res_spool_unref(sp);
}
END_TEST

/* The streamed JSON line is json_dumps's of the same tree byte for byte, in pieces of
 * about 64 KB, whether the rows fill one block of the spool or many; res_json of a spool
 * column (a tree) too; the CSV of the spooled table is that of the table with cells. */
START_TEST(spool_json_csv)
{
    static const int sizes[] = {1, 5, 12000};
    for (int k = 0; k < 3; k++) {
        int nrow = sizes[k];
        struct res *st, *tr, *ct, *tt;
        spool_pair(nrow, &st, &tr, &ct, &tt);
        ck_assert(res_streams(st));
        ck_assert(!res_streams(tr));
        json_t *j = cmd_like_json("sweep", tr);
        char *want = json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(10));
        json_decref(j);
        struct collect got = {{0}, 0, 0};
        ck_assert_int_eq(res_json_stream("sweep", st, collect_piece, &got), 0);
        ck_assert_uint_eq(got.sb.len, strlen(want) + 1);
        ck_assert(memcmp(got.sb.s, want, strlen(want)) == 0);
        ck_assert_int_eq(got.sb.s[got.sb.len - 1], '\n');
        if (nrow == 12000) {
            ck_assert_int_gt(got.pieces, 5); /* ~0.7 MB in pieces, 2 blocks */
            ck_assert_uint_lt(got.largest, 70000);
        }
        /* the tree's JSON of a spooled record: the same */
        j = cmd_like_json("sweep", st);
        char *again = json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(10));
        json_decref(j);
        ck_assert_str_eq(again, want);
        free(again);
        free(want);
        sb_free(&got.sb);
        /* CSV: in pieces and whole; the header that of the table with cells, every
         * number the shortest text that reads back as the spool's (empty for NAN) */
        struct strbuf a = {0}, b = {0};
        res_csv_table(tt, &a);
        res_csv_table(ct, &b);
        ck_assert(!a.oom && !b.oom);
        const char *sa = sb_str(&a), *sc = sb_str(&b);
        ck_assert(strchr(sa, '\n') - sa == strchr(sc, '\n') - sc);
        ck_assert(memcmp(sa, sc, (size_t)(strchr(sa, '\n') - sa)) == 0);
        check_spooled_rows(strchr(sc, '\n') + 1, nrow, 3);
        struct collect cc = {{0}, 0, 0};
        ck_assert_int_eq(res_csv_table_stream(ct, collect_piece, &cc), 0);
        ck_assert_str_eq(sb_str(&cc.sb), sc);
        sb_free(&a);
        sb_free(&b);
        sb_free(&cc.sb);
        res_free(st);
        res_free(tr);
    }
}
END_TEST

/* A writer that fails stops the stream with -1; a spool takes no row after it is read. */
static int fail_piece(void *arg, const char *p, size_t n)
{
    (void)arg;
    (void)p;
    (void)n;
    return -1;
}

START_TEST(spool_failures)
{
    struct res *st, *tr, *ct, *tt;
    spool_pair(1000, &st, &tr, &ct, &tt);
    ck_assert_int_eq(res_json_stream("sweep", st, fail_piece, NULL), -1);
    ck_assert_int_eq(res_csv_table_stream(ct, fail_piece, NULL), -1);
    double row[3] = {1, 2, 3};
    ck_assert_int_eq(res_spool_add(res_get(st, "values")->spool, row), -1);
    ck_assert_ptr_null(res_spool_new(0));
    ck_assert_ptr_null(res_spool_col(NULL, 0));
    ck_assert_int_eq(res_table_spool(tt, res_get(st, "values")->spool), -1); /* has rows */
    res_free(st);
    res_free(tr);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("result");
    TCase *tc = tcase_create("sinks");
    tcase_add_test(tc, text_sink);
    tcase_add_test(tc, json_sink);
    tcase_add_test(tc, csv_sink);
    tcase_add_test(tc, record_fields);
    tcase_add_test(tc, wrap_factors);
    tcase_add_test(tc, null_safety);
    tcase_add_test(tc, csv_numbers_as_printf);
    tcase_add_test(tc, lines_of_fields);
    tcase_add_test(tc, spool_json_csv);
    tcase_add_test(tc, spool_roots_pair_once);
    tcase_add_test(tc, spool_failures);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
