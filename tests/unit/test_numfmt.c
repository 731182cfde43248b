/* test_numfmt.c - the shortest round-trip number writer (src/io/numfmt.c). Plan: (1)
 * a million seeded random doubles (every bit pattern, and uniform in the magnitudes a
 * sweep writes; NUMFMT_RANDOM=N for more): each reads back with strtod as the same double, bit for bit, and as the
 * same double %.17g reads as; no decimal of one digit fewer reads back as it (the two
 * around it tried); of the decimals of its length it is the one printf rounds to whenever
 * that one reads back (the nearest); (2) the edges: 0 and -0, the subnormals (the smallest,
 * the largest), the smallest and largest normals, every power of ten that is a double,
 * powers of two, halfway digits, the largest integers, and the text's notation at the
 * switch between fixed and exponent form; (3) inf and nan. */
#include "config.h"

#include "io/numfmt.h"
#include "testutil.h"

#include <stdint.h>
#include <string.h>

/* xorshift64 with a fixed seed: the same numbers on every run */
static uint64_t rng = 88172645463325252ULL;
static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* The decimal of p digits nearest to ax > 0 (printf's rounding) as m 10^ex, m of p digits. */
static void decimal(double ax, int p, unsigned long long *m, int *ex)
{
    char q[48], mant[40];
    int k = 0;
    snprintf(q, sizeof q, "%.*e", p - 1, ax);
    for (const char *s = q; *s && *s != 'e'; s++)
        if (*s != '.')
            mant[k++] = *s;
    mant[k] = 0;
    *m = strtoull(mant, NULL, 10);
    *ex = atoi(strchr(q, 'e') + 1) - (p - 1);
}

/* Fails the test with the message when cond is false. (Check's ck_assert records every
 * call through its pipe: far too slow for millions.) */
#define CHECK(cond, ...)                                                                      \
    do {                                                                                      \
        if (!(cond))                                                                          \
            ck_abort_msg(__VA_ARGS__);                                                        \
    } while (0)

/* x's text: reads back as x (strtod, and as %.17g does), is shortest and nearest. */
static void check_one(double x)
{
    char buf[NUMFMT_MAX + 8];
    memset(buf, 'x', sizeof buf);
    int n = numfmt_shortest(buf, x);
    CHECK((int)strlen(buf) == n && n < NUMFMT_MAX, "%.17g: length %d", x, n);
    char *end;
    double y = strtod(buf, &end);
    CHECK(*end == 0 && same_bits(x, y), "%.17g written '%s', reads %.17g", x, buf, y);
    char p17[40];
    snprintf(p17, sizeof p17, "%.17g", x);
    CHECK(same_bits(strtod(p17, NULL), y), "%.17g: '%s' and %%.17g differ", x, buf);
    if (x == 0)
        return;
    uint64_t d;
    int e;
    int nd = numfmt_digits(x, &d, &e);
    CHECK(nd >= 1 && nd <= 17 && d % 10 != 0, "%.17g: %d digits %llu", x, nd,
          (unsigned long long)d);
    /* one digit fewer: neither decimal around |x| reads back as x */
    double ax = fabs(x);
    unsigned long long m;
    int ex;
    if (nd > 1) {
        decimal(ax, nd - 1, &m, &ex);
        for (int s = -1; s <= 1; s++) {
            char c[48];
            snprintf(c, sizeof c, "%llue%d", m + (unsigned long long)s, ex);
            CHECK(!same_bits(strtod(c, NULL), ax), "%.17g: '%s' is shorter than '%s'", x, c,
                  buf);
        }
    }
    /* the nearest decimal of nd digits (printf's), when it reads back, is the one written */
    decimal(ax, nd, &m, &ex);
    char c[48];
    snprintf(c, sizeof c, "%llue%d", m, ex);
    if (same_bits(strtod(c, NULL), ax))
        CHECK(m == d && ex == e, "%.17g: '%s', the nearest is '%s'", x, buf, c);
}

/* Random doubles a test case checks: 1,000,000 in all unless NUMFMT_RANDOM says (each
 * takes about ten strtod and printf calls). */
static long count(void)
{
    const char *s = getenv("NUMFMT_RANDOM");
    return s ? atol(s) / 2 : 500000;
}

START_TEST(random_bits)
{
    long n = 0, want_n = count();
    while (n < want_n) {
        uint64_t b = next();
        double x;
        memcpy(&x, &b, sizeof x);
        if (!isfinite(x))
            continue;
        check_one(x);
        n++;
    }
}
END_TEST

START_TEST(random_magnitudes)
{
    /* uniform in [-1000, 1000), and log-uniform over 1e-6 .. 1e6: what a sweep writes */
    for (long i = 0; i < count() / 2; i++) {
        check_one((double)(next() >> 11) / 9007199254740992.0 * 2000 - 1000);
        double t = (double)(next() >> 11) / 9007199254740992.0;
        check_one((next() & 1 ? -1 : 1) * pow(10, -6 + 12 * t));
    }
}
END_TEST

static void want(double x, const char *text)
{
    char buf[NUMFMT_MAX];
    numfmt_shortest(buf, x);
    CHECK(strcmp(buf, text) == 0, "%.17g written '%s', want '%s'", x, buf, text);
    check_one(x);
}

START_TEST(edges)
{
    want(0.0, "0");
    want(-0.0, "-0");
    want(5e-324, "5e-324");                    /* the smallest subnormal */
    want(-5e-324, "-5e-324");
    want(2.2250738585072009e-308, "2.225073858507201e-308"); /* the largest subnormal */
    want(2.2250738585072014e-308, "2.2250738585072014e-308"); /* the smallest normal */
    want(1.7976931348623157e308, "1.7976931348623157e+308");  /* the largest */
    want(0.1, "0.1");
    want(0.3, "0.3");
    want(0.1 + 0.2, "0.30000000000000004");
    want(1, "1");
    want(-3, "-3");
    want(100, "100");
    want(0.125, "0.125");
    want(12345.678, "12345.678");
    want(4.35, "4.35");
    want(1e-5, "0.00001");
    want(9.999999999999999e-6, "9.999999999999999e-06");
    want(1.5e-7, "1.5e-07");
    want(1e15, "1000000000000000");
    want(9999999999999998.0, "9999999999999998");
    want(1e16, "1e+16");
    want(1e22, "1e+22");
    want(1e23, "1e+23"); /* 9.999999999999999161e22: the interval holds 1e23 */
    want(9007199254740992.0, "9007199254740992");
    want(123456789012345680.0, "1.2345678901234568e+17");
    want(1e-300, "1e-300");
    want(1e100, "1e+100");
    /* every power of ten that is a double, and the subnormal ones */
    for (int e = -323; e <= 308; e++) {
        char s[16];
        snprintf(s, sizeof s, "1e%d", e);
        double x = strtod(s, NULL);
        check_one(x);
        uint64_t d;
        int ex;
        int nd = numfmt_digits(x, &d, &ex);
        CHECK(nd == 1 && d == 1 && ex == e, "1e%d: %llu e%d", e, (unsigned long long)d, ex);
    }
    /* powers of two (the interval narrower below), their neighbours, every subnormal
     * magnitude's first values */
    for (int e = -1074; e <= 1023; e++) {
        double x = ldexp(1, e);
        check_one(x);
        check_one(nextafter(x, 0));
        check_one(nextafter(x, INFINITY));
        check_one(-x);
    }
    for (int i = 1; i < 2000; i++)
        check_one(i * 5e-324);
    /* integers, halves and the decimals with few digits */
    for (int i = 1; i < 20000; i++) {
        check_one(i);
        check_one(i + 0.5);
        check_one(i / 1000.0);
        check_one(i * 1e-9);
    }
}
END_TEST

START_TEST(not_finite)
{
    char buf[NUMFMT_MAX];
    ck_assert_int_eq(numfmt_shortest(buf, INFINITY), 3);
    ck_assert_str_eq(buf, "inf");
    ck_assert_int_eq(numfmt_shortest(buf, -INFINITY), 4);
    ck_assert_str_eq(buf, "-inf");
    ck_assert_int_eq(numfmt_shortest(buf, NAN), 3);
    ck_assert_str_eq(buf, "nan");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("numfmt");
    TCase *tc = tcase_create("shortest");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, random_bits);
    tcase_add_test(tc, random_magnitudes);
    tcase_add_test(tc, edges);
    tcase_add_test(tc, not_finite);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
